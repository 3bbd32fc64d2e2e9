/* blend: blending (spec 4.1.7) in a 4x2 grid over a background of colour bars with varying
 * alpha: (0) SRC_ALPHA/ONE_MINUS_SRC_ALPHA, (1) ONE/ONE (saturating), (2) DST_COLOR/ZERO,
 * (3) CONSTANT_COLOR/ONE_MINUS_CONSTANT_COLOR with glBlendColor, (4) glBlendEquation(MIN),
 * (5) MAX, (6) FUNC_REVERSE_SUBTRACT with ONE/ONE, (7) glBlendFuncSeparate with a different
 * alpha factor (visible in the alpha channel). Each cell draws a smooth-shaded quad whose
 * alpha goes from 0 (left) to 1 (right). */
#include "scene.h"

static void background(void) {
    glDisable(GL_BLEND);
    static const float bars[4][4] = {
        {1, 0, 0, 1}, {0, 1, 0, 0.5f}, {0, 0, 1, 0.25f}, {1, 1, 1, 0}};
    for (int i = 0; i < 4; i++) {
        glColor4fv(bars[i]);
        glRectf(-1, -1 + i * 0.5f, 1, -0.5f + i * 0.5f);
    }
    glEnable(GL_BLEND);
}

static void overlay(void) {
    glBegin(GL_QUADS);
    glColor4f(1, 0.8f, 0, 0);
    glVertex2f(-0.8f, -0.9f);
    glColor4f(0, 0.8f, 1, 1);
    glVertex2f(0.8f, -0.9f);
    glVertex2f(0.8f, 0.9f);
    glColor4f(1, 0.8f, 0, 0);
    glVertex2f(-0.8f, 0.9f);
    glEnd();
}

static void draw(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    for (int i = 0; i < 8; i++) {
        scene_cell(i % 4, i / 4, 4, 2);
        background();
        glBlendEquation(GL_FUNC_ADD);
        switch (i) {
        case 0: glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA); break;
        case 1: glBlendFunc(GL_ONE, GL_ONE); break;
        case 2: glBlendFunc(GL_DST_COLOR, GL_ZERO); break;
        case 3:
            glBlendColor(0.25f, 0.5f, 0.75f, 0.5f);
            glBlendFunc(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR);
            break;
        case 4: glBlendEquation(GL_MIN); break;
        case 5: glBlendEquation(GL_MAX); break;
        case 6:
            glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
            glBlendFunc(GL_ONE, GL_ONE);
            break;
        case 7:
            glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
            break;
        }
        overlay();
    }
    glDisable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
}

SCENE_MAIN(draw)
