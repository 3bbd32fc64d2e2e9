/* depth_funcs: the eight depth functions (spec 4.1.6), one per cell (4x2: NEVER, LESS, EQUAL,
 * LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS). In each cell a grey quad at depth 0.5 is drawn
 * with GL_ALWAYS, then with the cell's function a green quad sloping from depth 0.05 (left) to
 * 0.95 (right), and a red bar at exactly depth 0.5. Also glDepthMask(GL_FALSE) in the top half
 * of the last row's bars and glClearDepth. */
#include "scene.h"

/* A quad whose z goes from z0 on its left edge to z1 on its right edge. */
static void quad(float x0, float x1, float y0, float y1, float z0, float z1) {
    scene_quad(x0, y0, x1, y1, z0, z1, z1, z0);
}

static void draw(void) {
    static const GLenum funcs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    glClearColor(0, 0, 0, 1);
    glClearDepth(0.75);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    for (int i = 0; i < 8; i++) {
        scene_cell(i % 4, i / 4, 4, 2);
        /* glOrtho(-1,1,-1,1,-1,1): window depth = (1 - z) / 2, so z = 0 is depth 0.5. */
        glDepthFunc(GL_ALWAYS);
        glColor3f(0.4f, 0.4f, 0.4f);
        quad(-0.8f, 0.8f, -0.8f, 0.6f, 0, 0);
        glDepthFunc(funcs[i]);
        glColor3f(0, 0.9f, 0);
        quad(-0.95f, 0.95f, -0.4f, 0.2f, 0.9f, -0.9f);
        glColor3f(0.9f, 0, 0);
        quad(-0.1f, 0.1f, -0.9f, 0.9f, 0, 0);
        /* Outside the grey quad the depth buffer still holds the clear value 0.75. */
        glColor3f(0, 0.4f, 1);
        quad(-0.95f, 0.95f, 0.7f, 0.95f, 0.9f, -0.9f);
    }
    glDepthFunc(GL_LESS);
    glDepthMask(GL_FALSE);
    scene_cell(0, 0, 1, 1);
    glColor3f(1, 1, 0);
    quad(-1, 1, -0.02f, 0.02f, 0.99f, 0.99f); /* in front: drawn, depth not written */
    glDepthMask(GL_TRUE);
    glColor3f(1, 0, 1);
    quad(-1, 1, -0.01f, 0.01f, 0.98f, 0.98f); /* behind the yellow one, but its depth wasn't kept */
    glDisable(GL_DEPTH_TEST);
}

SCENE_MAIN(draw)
