/* lines_flat: the provoking vertex of lines and points under GL_FLAT (spec 2.14.7, table
 * 2.12): each segment of GL_LINES, GL_LINE_STRIP and GL_LINE_LOOP takes the colour of its
 * second vertex (the closing segment of a loop takes the first vertex's), also when the line
 * is clipped; the same strips smooth-shaded below for comparison, and flat points. */
#include "scene.h"

static const float colors[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0.4f, 1},
                                   {1, 1, 0}, {1, 0, 1}, {0, 1, 1}};

static void strip(GLenum mode, float y) {
    glBegin(mode);
    for (int i = 0; i < 6; i++) {
        glColor3fv(colors[i]);
        glVertex2f(-0.93f + i * 0.37f, y + ((i & 1) ? 0.11f : -0.12f));
    }
    glEnd();
}

static void draw(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(5);
    for (int half = 0; half < 2; half++) {
        glViewport(0, half ? 0 : 128, 256, 128);
        scene_ortho(-1, 1, -1, 1);
        glShadeModel(half ? GL_SMOOTH : GL_FLAT);
        strip(GL_LINES, 0.7f);
        strip(GL_LINE_STRIP, 0.3f);
        strip(GL_LINE_LOOP, -0.15f);
        strip(GL_POINTS, -0.7f);
        /* A strip leaving the view volume on both sides. */
        glBegin(GL_LINE_STRIP);
        glColor3f(1, 1, 1);
        glVertex2f(-1.5f, -0.41f);
        glColor3f(1, 0, 0);
        glVertex2f(0.03f, -0.47f);
        glColor3f(0, 1, 0);
        glVertex2f(1.6f, -0.38f);
        glEnd();
    }
}

SCENE_MAIN(draw)
