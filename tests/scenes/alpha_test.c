/* alpha_test: glAlphaFunc (spec 4.1.4), one function per cell of a 4x2 grid (NEVER, LESS,
 * EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS) with reference 0.5, on a quad whose alpha
 * ramps from 0 (left) to 1 (right), plus a bar of constant alpha 0.5 (passes EQUAL). */
#include "scene.h"

static void draw(void) {
    static const GLenum funcs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_ALPHA_TEST);
    for (int i = 0; i < 8; i++) {
        scene_cell(i % 4, i / 4, 4, 2);
        glAlphaFunc(funcs[i], 0.5f);
        glBegin(GL_QUADS);
        glColor4f(1, 0, 0, 0);
        glVertex2f(-0.9f, -0.6f);
        glColor4f(0, 1, 0, 1);
        glVertex2f(0.9f, -0.6f);
        glVertex2f(0.9f, 0.6f);
        glColor4f(1, 0, 0, 0);
        glVertex2f(-0.9f, 0.6f);
        glEnd();
        glColor4f(1, 1, 1, 0.5f);
        glRectf(-0.9f, 0.7f, 0.9f, 0.9f);
    }
    glDisable(GL_ALPHA_TEST);
}

SCENE_MAIN(draw)
