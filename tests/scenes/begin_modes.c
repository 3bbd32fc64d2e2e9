/* begin_modes: the ten glBegin modes (spec 2.6.1), one per cell of a 4x3 grid, each with
 * smoothly shaded per-vertex colours: POINTS (size 3), LINES, LINE_STRIP, LINE_LOOP,
 * TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN, QUADS, QUAD_STRIP, POLYGON. An incomplete last
 * primitive (spec 2.6.1: e.g. a 7th vertex of GL_LINES) must be ignored. */
#include "scene.h"
#include <math.h>

static const float palette[8][3] = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}, {1, 1, 1}, {1, 0.5f, 0},
};

/* A zigzag: even vertices low, odd ones high (strips and lines). */
static void zigzag(int n) {
    for (int i = 0; i < n; i++) {
        glColor3fv(palette[i % 8]);
        glVertex2f(-0.83f + i * (1.66f / (n - 1)), (i & 1) ? 0.61f : -0.57f);
    }
}

/* A convex ring of n vertices (loops and polygons); with a centre first and the first ring
 * vertex repeated at the end, a closed fan. */
static void ring(int n, int with_center) {
    if (with_center) {
        glColor3f(1, 1, 1);
        glVertex2f(0.013f, -0.021f);
    }
    for (int i = 0; i < n + with_center; i++) {
        float a = 0.3f + (i % n) * 6.2831853f / n;
        glColor3fv(palette[i % n % 8]);
        glVertex2f(0.81f * cosf(a), 0.77f * sinf(a));
    }
}

static void draw(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glPointSize(3);

    scene_cell(0, 0, 4, 3);
    glBegin(GL_POINTS);
    zigzag(8);
    glEnd();

    scene_cell(1, 0, 4, 3);
    glBegin(GL_LINES);
    zigzag(7);
    glEnd();

    scene_cell(2, 0, 4, 3);
    glBegin(GL_LINE_STRIP);
    zigzag(7);
    glEnd();

    scene_cell(3, 0, 4, 3);
    glBegin(GL_LINE_LOOP);
    ring(7, 0);
    glEnd();

    scene_cell(0, 1, 4, 3);
    glBegin(GL_TRIANGLES);
    zigzag(8);
    glEnd();

    scene_cell(1, 1, 4, 3);
    glBegin(GL_TRIANGLE_STRIP);
    zigzag(7);
    glEnd();

    scene_cell(2, 1, 4, 3);
    glBegin(GL_TRIANGLE_FAN);
    ring(7, 1);
    glEnd();

    scene_cell(3, 1, 4, 3);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0);
    glVertex2f(-0.9f, -0.9f);
    glColor3f(0, 1, 0);
    glVertex2f(-0.1f, -0.8f);
    glColor3f(0, 0, 1);
    glVertex2f(-0.2f, -0.1f);
    glColor3f(1, 1, 0);
    glVertex2f(-0.8f, -0.2f);
    glColor3f(0, 1, 1);
    glVertex2f(0.1f, 0.15f);
    glVertex2f(0.9f, 0.1f);
    glColor3f(1, 0, 1);
    glVertex2f(0.85f, 0.9f);
    glVertex2f(0.2f, 0.8f);
    glVertex2f(0.5f, -0.5f); /* incomplete: ignored */
    glEnd();

    scene_cell(0, 2, 4, 3);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 9; i++) { /* the 9th vertex is ignored */
        glColor3fv(palette[i % 8]);
        glVertex2f(-0.87f + (i / 2) * 0.55f, (i & 1) ? 0.63f - 0.1f * (i / 2) : -0.58f);
    }
    glEnd();

    scene_cell(1, 2, 4, 3);
    glBegin(GL_POLYGON);
    ring(6, 0);
    glEnd();

    /* Cell (2,2): a polygon with fewer than 3 vertices draws nothing. */
    scene_cell(2, 2, 4, 3);
    glBegin(GL_POLYGON);
    glVertex2f(-0.5f, -0.5f);
    glVertex2f(0.5f, 0.5f);
    glEnd();
}

SCENE_MAIN(draw)
