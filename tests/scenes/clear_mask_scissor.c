/* clear_mask_scissor: glClear under the scissor test and colour masks (spec 4.2.3, 4.1.2,
 * 4.2.2), including a scissor box that sticks out of the window, then a triangle drawn with
 * scissor and a colour mask on. */
#include "scene.h"

static void draw(void) {
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    glEnable(GL_SCISSOR_TEST);
    glScissor(16, 16, 100, 100);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    /* Red is masked: the overlap with the red box keeps red, elsewhere it keeps 0.2. */
    glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
    glScissor(64, 64, 128, 64);
    glClearColor(1, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glScissor(200, 10, 40, 236);
    glClearColor(0, 1, 0, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* Partly outside the window. */
    glScissor(-20, 220, 80, 100);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    /* Only blue and alpha are written. */
    glColorMask(GL_FALSE, GL_FALSE, GL_TRUE, GL_TRUE);
    glScissor(10, 140, 60, 60);
    glClearColor(0.9f, 0.9f, 0.1f, 0.25f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* A triangle cut by the scissor box, drawn with green masked off. */
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glScissor(90, 150, 100, 80);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 256, -1, 1);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 1, 1, 1);
    glVertex2f(70.3f, 140.6f);
    glVertex2f(230.2f, 170.1f);
    glVertex2f(120.7f, 250.4f);
    glEnd();
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

SCENE_MAIN(draw)
