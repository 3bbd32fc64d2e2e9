/* shading_flat_smooth: GL_FLAT vs GL_SMOOTH (spec 2.14.7). Left column flat, right column
 * smooth; rows: a triangle strip, quads + a quad strip, a polygon. Every vertex has its own
 * colour, so flat cells show which vertex provokes each primitive (table 2.12: the last vertex
 * of a triangle/quad, vertex 1 of a polygon). */
#include "scene.h"

static const float colors[10][3] = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1},
    {1, 0, 1}, {1, 1, 1}, {1, 0.5f, 0}, {0.5f, 0, 1}, {0, 0.5f, 0.25f},
};

static void strip(void) {
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 7; i++) {
        glColor3fv(colors[i]);
        glVertex2f(-0.9f + i * 0.3f, (i & 1) ? 0.7f : -0.7f);
    }
    glEnd();
}

static void quads(void) {
    glBegin(GL_QUADS);
    for (int i = 0; i < 8; i++) {
        static const float xy[8][2] = {{-0.95f, 0.1f}, {-0.55f, 0.15f}, {-0.5f, 0.9f},
                                       {-0.9f, 0.85f}, {-0.35f, 0.1f}, {0.05f, 0.12f},
                                       {0.0f, 0.88f},  {-0.4f, 0.9f}};
        glColor3fv(colors[i]);
        glVertex2fv(xy[i]);
    }
    glEnd();
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 8; i++) {
        glColor3fv(colors[9 - i]);
        glVertex2f(-0.9f + (i / 2) * 0.6f, (i & 1) ? -0.1f : -0.9f);
    }
    glEnd();
}

static void polygon(void) {
    static const float xy[6][2] = {{-0.2f, -0.9f}, {0.7f, -0.6f}, {0.9f, 0.3f},
                                   {0.3f, 0.9f},   {-0.6f, 0.7f}, {-0.9f, -0.3f}};
    glBegin(GL_POLYGON);
    for (int i = 0; i < 6; i++) {
        glColor3fv(colors[(i + 2) % 10]);
        glVertex2fv(xy[i]);
    }
    glEnd();
}

static void draw(void) {
    glClearColor(0.15f, 0.15f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    void (*shapes[3])(void) = {strip, quads, polygon};
    for (int row = 0; row < 3; row++) {
        for (int col = 0; col < 2; col++) {
            scene_cell(col, row, 2, 3);
            glShadeModel(col == 0 ? GL_FLAT : GL_SMOOTH);
            shapes[row]();
        }
    }
}

SCENE_MAIN(draw)
