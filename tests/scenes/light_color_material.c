/* light_color_material: glColorMaterial (spec 2.14.3) in each mode — GL_EMISSION,
 * GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE — on spheres whose vertex
 * colours vary, drawn in a 3x2 grid; the sixth cell is GL_AMBIENT_AND_DIFFUSE for the back
 * face only (so the front keeps the material set with glMaterial) drawn from vertex arrays
 * with a colour array, with flat shading (each triangle the colour of its provoking vertex,
 * spec 2.14.7). A directional light with specular. */
#include "light_mesh.h"

#define SL 24
#define ST 16
static GLfloat pos[(ST + 1) * (SL + 1)][3];
static GLfloat col[(ST + 1) * (SL + 1)][4];
static GLuint idx[ST * SL * 6];

static void arrays_sphere(void) {
    for (int j = 0; j <= ST; j++)
        for (int i = 0; i <= SL; i++) {
            float phi = LIGHT_PI * j / ST, th = -2 * LIGHT_PI * i / SL;
            int v = j * (SL + 1) + i;
            pos[v][0] = sinf(phi) * cosf(th);
            pos[v][1] = cosf(phi);
            pos[v][2] = sinf(phi) * sinf(th);
            col[v][0] = 0.5f + 0.5f * pos[v][0];
            col[v][1] = 0.5f + 0.5f * pos[v][1];
            col[v][2] = 0.5f + 0.5f * pos[v][2];
            col[v][3] = 1;
        }
    int k = 0;
    for (int j = 0; j < ST; j++)
        for (int i = 0; i < SL; i++) {
            GLuint a = j * (SL + 1) + i, b = a + 1, c = a + SL + 2, d = a + SL + 1;
            GLuint t[6] = {a, d, b, b, d, c};
            for (int m = 0; m < 6; m++)
                idx[k++] = t[m];
        }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, pos);
    glColorPointer(4, GL_FLOAT, 0, col);
    glDrawElements(GL_TRIANGLES, k, GL_UNSIGNED_INT, idx);
}

static void draw(void) {
    glClearColor(0.15f, 0.15f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat lp[] = {0.5f, 1, 1, 0}, la[] = {0.2f, 0.2f, 0.2f, 1};
    const GLfloat ld[] = {0.6f, 0.6f, 0.6f, 1}, ls[] = {0.5f, 0.5f, 0.5f, 1};
    const GLfloat amb[] = {0.2f, 0.1f, 0.1f, 1}, dif[] = {0.3f, 0.3f, 0.6f, 1};
    const GLfloat spe[] = {0.5f, 0.5f, 0.5f, 1}, emi[] = {0, 0, 0, 1};
    const GLenum modes[5] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR,
                             GL_AMBIENT_AND_DIFFUSE};
    for (int cell = 0; cell < 6; cell++) {
        scene_cell(cell % 3, cell / 3, 3, 2);
        glLightfv(GL_LIGHT0, GL_POSITION, lp);
        glLightfv(GL_LIGHT0, GL_AMBIENT, la);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, ld);
        glLightfv(GL_LIGHT0, GL_SPECULAR, ls);
        /* Reset the material: colour material changed the previous cell's. */
        glDisable(GL_COLOR_MATERIAL);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb);
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spe);
        glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, emi);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 16);
        glRotatef(20, 1, 0, 0);
        glScalef(0.8f, 0.8f, 0.8f);
        if (cell < 5) {
            glShadeModel(GL_SMOOTH);
            glColorMaterial(GL_FRONT_AND_BACK, modes[cell]);
            glEnable(GL_COLOR_MATERIAL);
            light_mesh_sphere(1, 32, 20, 1);
        } else {
            glShadeModel(GL_FLAT);
            glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
            glEnable(GL_COLOR_MATERIAL);
            arrays_sphere();
        }
    }
    scene_check("draw");
}

SCENE_MAIN(draw)
