/* viewport_depthrange: the viewport and depth range transformations (spec 2.11.1). A viewport
 * sticking out of the window on the left and the top, one past the right edge, a tiny 7x5
 * viewport and a non-square one each show a smooth triangle covering their full clip volume
 * (clipped to the viewport, then cut by the window). In the middle, glDepthRange(1, 0) reverses
 * depth: of two overlapping depth-tested quads, the one further away in eye space wins. */
#include "scene.h"

static void full_triangle(void) {
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-1.3f, -1.2f);
    glColor3f(0, 1, 0);
    glVertex2f(1.4f, -1.1f);
    glColor3f(0, 0, 1);
    glVertex2f(-0.2f, 1.5f);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 1, 1);
    glVertex2f(-0.93f, -0.91f);
    glVertex2f(0.92f, -0.94f);
    glVertex2f(0.91f, 0.93f);
    glVertex2f(-0.94f, 0.92f);
    glEnd();
}

static void quad(float x0, float y0, float x1, float y1, float z) {
    scene_quad(x0, y0, x1, y1, z, z, z, z);
}

static void draw(void) {
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    scene_ortho(-1, 1, -1, 1);

    glViewport(-40, 176, 120, 100); /* off the left and top edges */
    full_triangle();
    glViewport(200, 150, 100, 90); /* off the right edge */
    full_triangle();
    glViewport(120, 230, 7, 5); /* tiny */
    full_triangle();
    glViewport(10, 10, 236, 40); /* wide */
    full_triangle();

    glViewport(60, 60, 140, 140);
    glEnable(GL_DEPTH_TEST);
    glDepthRange(1, 0);
    glColor3f(1, 0.5f, 0);
    quad(-0.8f, -0.8f, 0.3f, 0.3f, -0.5f); /* farther in eye space, depth 0.25 after reversal */
    glColor3f(0, 0.6f, 1);
    quad(-0.3f, -0.3f, 0.8f, 0.8f, 0.5f);  /* nearer, depth 0.75: loses the overlap (GL_LESS) */
    glDepthRange(0.25, 0.75);
    glColor3f(1, 1, 1);
    quad(-0.1f, -0.9f, 0.1f, 0.9f, 0.9f); /* compressed range: depth 0.275, hidden by orange */
    glDepthRange(0, 1);
    glDisable(GL_DEPTH_TEST);
}

SCENE_MAIN(draw)
