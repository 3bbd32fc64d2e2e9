/* light_two_side: an open tube with a gap towards the viewer, so that both its outside
 * (front faces, at the gap's edges) and its inside (back faces) show (spec 2.14.1): on the left two-sided
 * lighting (the back faces lit with the back material and the reversed normal), on the
 * right one-sided (back faces take the front colours computed with the outward normal). A
 * directional and a positional light, specular, smooth shading, depth test. */
#include "light_mesh.h"

static void half_tube(void) {
    glPushMatrix();
    glRotatef(25, 1, 0, 0);
    glRotatef(20, 0, 1, 0);
    light_mesh_tube(0.6f, 0.8f, 40, 8, LIGHT_PI * 0.8f, LIGHT_PI * 2.35f);
    glPopMatrix();
}

static void draw(void) {
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    const GLfloat front_d[] = {0.9f, 0.4f, 0.2f, 1}, back_d[] = {0.2f, 0.5f, 0.9f, 1};
    const GLfloat front_s[] = {0.8f, 0.8f, 0.8f, 1}, back_s[] = {0.3f, 0.9f, 0.3f, 1};
    const GLfloat back_e[] = {0.05f, 0.0f, 0.1f, 1};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front_d);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back_d);
    glMaterialfv(GL_FRONT, GL_SPECULAR, front_s);
    glMaterialfv(GL_BACK, GL_SPECULAR, back_s);
    glMaterialfv(GL_BACK, GL_EMISSION, back_e);
    glMaterialf(GL_FRONT, GL_SHININESS, 40);
    glMaterialf(GL_BACK, GL_SHININESS, 10);
    for (int side = 0; side < 2; side++) {
        glViewport(side * SCENE_W / 2, 0, SCENE_W / 2, SCENE_H);
        scene_frustum(-0.5, 0.5, -1, 1, 2, 10);
        const GLfloat d[] = {0.3f, 1, 0.6f, 0}, p[] = {-1, -0.5f, -1.5f, 1};
        const GLfloat red[] = {1, 0.8f, 0.8f, 1};
        glLightfv(GL_LIGHT0, GL_POSITION, d);
        glLightfv(GL_LIGHT1, GL_POSITION, p);
        glLightfv(GL_LIGHT1, GL_DIFFUSE, red);
        glLightfv(GL_LIGHT1, GL_SPECULAR, red);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, side == 0);
        glTranslatef(0, 0, -3.5f);
        half_tube();
    }
    scene_check("draw");
}

SCENE_MAIN(draw)
