/* light_viewer_specular: the specular term's dependence on the light model (spec 2.14.1,
 * eq. 2.3 and the colour control): four spheres close to the eye, in a 2x2 grid — top row
 * an infinite viewer, bottom row a local viewer; left column GL_SINGLE_COLOR (specular added
 * to the primary colour and clamped per vertex), right column GL_SEPARATE_SPECULAR_COLOR
 * (the secondary colour, added after shading, so a bright diffuse term and the highlight
 * saturate differently). One positional and one directional light, shininess 12 and 80. */
#include "light_mesh.h"

static void draw(void) {
    glClearColor(0, 0, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    const GLfloat dif[] = {0.9f, 0.5f, 0.1f, 1}, spe[] = {0.7f, 0.7f, 1, 1};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, dif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spe);
    for (int cell = 0; cell < 4; cell++) {
        int cx = cell % 2, cy = cell / 2;
        glViewport(cx * SCENE_W / 2, SCENE_H / 2 - cy * SCENE_H / 2, SCENE_W / 2, SCENE_H / 2);
        scene_frustum(-0.5, 0.5, -0.5, 0.5, 1, 10);
        const GLfloat p0[] = {1, 1, 0, 1}, d1[] = {-1, 0.2f, 1, 0}, half[] = {0.5f, 0.5f, 0.5f, 1};
        glLightfv(GL_LIGHT0, GL_POSITION, p0);
        glLightfv(GL_LIGHT1, GL_POSITION, d1);
        glLightfv(GL_LIGHT1, GL_DIFFUSE, half);
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, cy == 1);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                      cx == 1 ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
        glTranslatef(0, 0, -2.2f);
        glMaterialf(GL_FRONT, GL_SHININESS, 12);
        glPushMatrix();
        glTranslatef(-0.45f, 0, 0);
        light_mesh_sphere(0.4f, 40, 24, 0);
        glPopMatrix();
        glMaterialf(GL_FRONT, GL_SHININESS, 80);
        glTranslatef(0.45f, 0, 0);
        light_mesh_sphere(0.4f, 40, 24, 0);
    }
    scene_check("draw");
}

SCENE_MAIN(draw)
