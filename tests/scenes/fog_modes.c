/* fog_modes: every fog mode on receding geometry (spec 3.10). A 2x2 grid of cells, each a
 * perspective view down a smooth-shaded floor and a wall that recede from z_e = -1.5 to
 * z_e = -30, drawn as single large quads (the eye distance is interpolated per fragment), plus
 * a tessellated wall of small triangles at varying depth:
 * (0) GL_LINEAR start 2 end 20, grey fog; (1) GL_EXP density 0.12, bluish fog;
 * (2) GL_EXP2 density 0.08, GL_FOG_HINT GL_NICEST; (3) GL_LINEAR start 25 end 4 (reversed:
 * farther is clearer), GL_FOG_HINT GL_FASTEST, with depth test and a modelview rotation so
 * that |z_e| differs from the distance along the floor. The wall has alpha 0.6: fog never
 * changes alpha (the image's alpha channel is compared too). */
#include "scene.h"

static void floor_and_wall(void) {
    glBegin(GL_QUADS);
    glColor3f(1, 0.2f, 0.2f);
    glVertex3f(-3, -1, -1.5f);
    glColor3f(1, 1, 0.2f);
    glVertex3f(3, -1, -1.5f);
    glColor3f(0.2f, 1, 0.2f);
    glVertex3f(3, -1, -30);
    glColor3f(0.2f, 0.2f, 1);
    glVertex3f(-3, -1, -30);
    /* the left wall */
    glColor4f(1, 1, 1, 0.6f);
    glVertex3f(-1.5f, -1, -1.5f);
    glVertex3f(-1.5f, -1, -30);
    glColor4f(1, 0.5f, 0, 0.6f);
    glVertex3f(-1.5f, 3, -30);
    glVertex3f(-1.5f, 3, -1.5f);
    glEnd();
    /* a strip of small triangles receding on the right */
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 24; i++) {
        float z = -2.0f - i * 1.1f;
        glColor3f((i % 3) / 2.0f, 1 - (i % 2), 0.5f + (i % 4) / 8.0f);
        glVertex3f(1.2f, -0.9f + 0.6f * (i & 1), z);
    }
    glEnd();
}

static void cell(int k) {
    static const float colours[4][4] = {
        {0.5f, 0.5f, 0.5f, 0.3f}, {0.3f, 0.4f, 0.9f, 1}, {0.9f, 0.9f, 0.8f, 0.7f}, {0, 0, 0, 0}};
    glViewport((k & 1) * 128, (k < 2) ? 128 : 0, 128, 128);
    scene_frustum(-0.6, 0.6, -0.6, 0.6, 1, 40);
    glRotatef(18, 1, 0, 0); /* look down at the floor */
    if (k == 3)
        glRotatef(25, 0, 1, 0);
    glFogfv(GL_FOG_COLOR, colours[k]);
    switch (k) {
    case 0:
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, 2);
        glFogf(GL_FOG_END, 20);
        break;
    case 1:
        glFogi(GL_FOG_MODE, GL_EXP);
        glFogf(GL_FOG_DENSITY, 0.12f);
        break;
    case 2:
        glHint(GL_FOG_HINT, GL_NICEST);
        glFogi(GL_FOG_MODE, GL_EXP2);
        glFogf(GL_FOG_DENSITY, 0.08f);
        break;
    default:
        glHint(GL_FOG_HINT, GL_FASTEST);
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, 25);
        glFogf(GL_FOG_END, 4);
        break;
    }
    glEnable(GL_FOG);
    floor_and_wall();
    glDisable(GL_FOG);
}

static void draw(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    for (int k = 0; k < 4; k++)
        cell(k);
}

SCENE_MAIN(draw)
