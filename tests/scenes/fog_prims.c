/* fog_prims: fog on points and lines (spec 3.10 applies to every fragment, 3.3/3.4): rows of
 * points (sizes 1 and 4) and lines receding in a perspective view from z_e = -1.5 to -28, in
 * three cells using GL_LINEAR, GL_EXP and GL_EXP2 with the eye distance as fog source, and a
 * fourth cell of points and a line strip with per-vertex glFogCoord values. Lines interpolate
 * the fog distance per fragment (perspective-correct). */
#include "scene.h"

static void band(float y) {
    glPointSize(1);
    glBegin(GL_POINTS);
    for (int i = 0; i < 40; i++) {
        float z = -1.5f - i * 0.7f;
        glColor3f(1, 1 - i / 40.0f, i / 40.0f);
        glVertex3f(-0.9f, y, z);
        glVertex3f(0.9f, y, z);
    }
    glEnd();
    glPointSize(4);
    glBegin(GL_POINTS);
    for (int i = 0; i < 12; i++) {
        float z = -1.5f - i * 2.3f;
        glColor3f(1, 1, 1);
        glVertex3f(-0.4f, y + 0.1f, z);
    }
    glEnd();
    glBegin(GL_LINES);
    glColor3f(1, 0.3f, 0);
    glVertex3f(-0.2f, y, -1.5f);
    glColor3f(1, 1, 0);
    glVertex3f(-0.2f, y, -28);
    glColor3f(0, 1, 0.3f);
    glVertex3f(0.5f, y - 0.05f, -1.2f);
    glVertex3f(0.2f, y + 0.2f, -28);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 1, 1);
    glVertex3f(0.3f, y + 0.05f, -2);
    glVertex3f(0.7f, y + 0.05f, -2);
    glColor3f(0, 1, 1);
    glVertex3f(0.7f, y + 0.05f, -16);
    glVertex3f(0.3f, y + 0.05f, -16);
    glEnd();
}

/* Cell k of the 2x2 grid with a perspective view. */
static void perspective_cell(int k) {
    glViewport((k & 1) * 128, (k < 2) ? 128 : 0, 128, 128);
    scene_frustum(-0.5, 0.5, -0.5, 0.5, 1, 40);
}

static void draw(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    static const float grey[4] = {0.35f, 0.3f, 0.45f, 1};
    glFogfv(GL_FOG_COLOR, grey);
    glEnable(GL_FOG);

    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 1);
    glFogf(GL_FOG_END, 22);
    perspective_cell(0);
    band(-0.3f);
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.1f);
    perspective_cell(1);
    band(-0.3f);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.07f);
    perspective_cell(2);
    band(-0.3f);

    /* fog coordinates on points and a line strip, orthographic */
    scene_cell(1, 1, 2, 2);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 10);
    glPointSize(3);
    glBegin(GL_POINTS);
    for (int i = 0; i < 20; i++) {
        glColor3f(1, 0.9f, 0.2f);
        glFogCoordf(i * 0.5f);
        glVertex2f(-0.95f + i * 0.1f, 0.5f);
    }
    glEnd();
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= 8; i++) {
        glColor3f(i & 1, 1, 1 - (i & 1));
        glFogCoordf((i % 3) * 4.5f);
        glVertex2f(-0.95f + i * 0.24f, -0.5f + (i & 1) * 0.6f);
    }
    glEnd();
}

SCENE_MAIN(draw)
