/* fog_coord: GL_FOG_COORDINATE_SOURCE = GL_FOG_COORDINATE (spec 2.7, 3.10, GL 1.4): the fog
 * coordinate replaces the eye distance and is interpolated per fragment. A 2x2 grid:
 * (0) immediate mode, glFogCoordf per vertex of a smooth quad strip (LINEAR 0..8), including
 *     a coordinate of 0 next to one of 12 (clamped);
 * (1) a GL_FLOAT fog coordinate array drawn with glDrawArrays (GL_EXP, density 0.35), with
 *     negative coordinates in one half;
 * (2) a GL_DOUBLE fog coordinate array with a stride, drawn with glDrawElements (GL_EXP2),
 *     and a fan whose current fog coordinate is set once before glBegin;
 * (3) a display list holding glFogCoord calls and fog state, called under a perspective
 *     projection (the coordinate is interpolated perspective-correctly), then the source
 *     switched back to GL_FRAGMENT_DEPTH inside the same list for a second quad. */
#include "scene.h"

static void draw(void) {
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    static const float fogc[4] = {0.2f, 0.6f, 1, 1};
    glFogfv(GL_FOG_COLOR, fogc);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glEnable(GL_FOG);

    /* (0) */
    scene_cell(0, 0, 2, 2);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 8);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 6; i++) {
        float x = -0.9f + i * 0.3f;
        glColor3f(1, i / 6.0f, 0);
        glFogCoordf(i * 1.3f);
        glVertex2f(x, -0.9f);
        glColor3f(1, 1, 1);
        glFogCoordf(i == 3 ? 12.0f : 8.0f - i * 1.3f);
        glVertex2f(x, 0.9f);
    }
    glEnd();

    /* (1) */
    scene_cell(1, 0, 2, 2);
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.35f);
    {
        static float pos[12][2], fog[12], col[12][3];
        for (int i = 0; i < 6; i++) {
            float x = -0.9f + i * 0.36f;
            pos[2 * i][0] = x;
            pos[2 * i][1] = -0.9f;
            pos[2 * i + 1][0] = x;
            pos[2 * i + 1][1] = 0.9f;
            fog[2 * i] = (i - 2.5f) * 1.6f; /* -4 .. 4 */
            fog[2 * i + 1] = i * 0.9f;
            col[2 * i][0] = 1;
            col[2 * i][1] = 0.8f;
            col[2 * i][2] = 0;
            col[2 * i + 1][0] = 0;
            col[2 * i + 1][1] = 1;
            col[2 * i + 1][2] = 0.2f * i;
        }
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glEnableClientState(GL_FOG_COORDINATE_ARRAY);
        glVertexPointer(2, GL_FLOAT, 0, pos);
        glColorPointer(3, GL_FLOAT, 0, col);
        glFogCoordPointer(GL_FLOAT, 0, fog);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 12);
    }

    /* (2) */
    scene_cell(0, 1, 2, 2);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.3f);
    {
        /* x, y, fog coordinate, padding */
        static double verts[9][4];
        static float col[9][3];
        for (int j = 0; j < 3; j++)
            for (int i = 0; i < 3; i++) {
                int k = j * 3 + i;
                verts[k][0] = -0.9 + i * 0.9;
                verts[k][1] = -0.9 + j * 0.6;
                verts[k][2] = (i + j) * 1.4;
                col[k][0] = (float)(k & 1);
                col[k][1] = (float)((k >> 1) & 1);
                col[k][2] = (float)((k >> 2) & 1);
            }
        static const GLubyte idx[] = {0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4,
                                      3, 4, 7, 3, 7, 6, 4, 5, 8, 4, 8, 7};
        glVertexPointer(2, GL_DOUBLE, sizeof verts[0], verts);
        glColorPointer(3, GL_FLOAT, 0, col);
        glFogCoordPointer(GL_DOUBLE, sizeof verts[0], &verts[0][2]);
        glDrawElements(GL_TRIANGLES, 24, GL_UNSIGNED_BYTE, idx);
        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_COLOR_ARRAY);
        glDisableClientState(GL_FOG_COORDINATE_ARRAY);
    }
    glFogCoordf(2.5f);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 0);
    glVertex2f(0.5f, 0.6f);
    for (int i = 0; i <= 6; i++) {
        static const float ring[7][2] = {{0.8f, 0.6f},  {0.65f, 0.86f}, {0.35f, 0.86f}, {0.2f, 0.6f},
                                         {0.35f, 0.34f}, {0.65f, 0.34f}, {0.8f, 0.6f}};
        glVertex2fv(ring[i]);
    }
    glEnd();

    /* (3) */
    glViewport(128, 0, 128, 128);
    scene_frustum(-0.5, 0.5, -0.5, 0.5, 1, 30);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 1);
    glFogf(GL_FOG_END, 6);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0);
    glFogCoordf(0);
    glVertex3f(-1, -1, -1.5f);
    glFogCoordf(1);
    glVertex3f(1, -1, -1.5f);
    glColor3f(1, 1, 0);
    glFogCoordf(6);
    glVertex3f(1, -1, -25);
    glFogCoordf(4);
    glVertex3f(-1, -1, -25);
    glEnd();
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
    glFogf(GL_FOG_END, 20);
    glBegin(GL_QUADS);
    glColor3f(0, 1, 0);
    glFogCoordf(0); /* ignored: the eye distance is used */
    glVertex3f(-1, 0.3f, -1.5f);
    glVertex3f(1, 0.3f, -1.5f);
    glColor3f(1, 0, 1);
    glVertex3f(1, 0.3f, -25);
    glVertex3f(-1, 0.3f, -25);
    glEnd();
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glEndList();
    glCallList(list);
    glDeleteLists(list, 1);
}

SCENE_MAIN(draw)
