/* cull_frontface: facing and culling (spec 2.14.1, 3.5.1). Each cell of a 3x2 grid draws a
 * counter-clockwise red triangle (left) and a clockwise blue one (right): (0) culling off,
 * (1) cull GL_BACK, (2) cull GL_FRONT, (3) cull GL_FRONT_AND_BACK (nothing drawn),
 * (4) glFrontFace(GL_CW) + cull GL_BACK, (5) GL_CW + cull GL_FRONT, with a mirroring
 * glScale(-1,1,1) that flips the winding of both. Points and lines are never culled. */
#include "scene.h"

static void pair(void) {
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-0.9f, -0.6f);
    glVertex2f(-0.1f, -0.5f);
    glVertex2f(-0.5f, 0.7f);
    glColor3f(0, 0.3f, 1);
    glVertex2f(0.1f, -0.6f);
    glVertex2f(0.5f, 0.7f);
    glVertex2f(0.9f, -0.5f);
    glEnd();
    glBegin(GL_LINES);
    glColor3f(1, 1, 1);
    glVertex2f(-0.9f, 0.85f);
    glVertex2f(0.9f, 0.85f);
    glEnd();
}

static void draw(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    scene_cell(0, 0, 3, 2);
    pair();
    glEnable(GL_CULL_FACE);
    scene_cell(1, 0, 3, 2);
    glCullFace(GL_BACK);
    pair();
    scene_cell(2, 0, 3, 2);
    glCullFace(GL_FRONT);
    pair();
    scene_cell(0, 1, 3, 2);
    glCullFace(GL_FRONT_AND_BACK);
    pair();
    glFrontFace(GL_CW);
    scene_cell(1, 1, 3, 2);
    glCullFace(GL_BACK);
    pair();
    scene_cell(2, 1, 3, 2);
    glCullFace(GL_FRONT);
    glScalef(-1, 1, 1);
    pair();
    glFrontFace(GL_CCW);
    glDisable(GL_CULL_FACE);
}

SCENE_MAIN(draw)
