/* stencil: the stencil test (spec 4.1.5). A ring of triangles writes 1 with GL_REPLACE
 * (colour writes masked off); then a full-screen quad is drawn green where stencil == 1 and a
 * second one red where stencil != 1 in the lower half. Overlapping quads count up with
 * GL_INCR (and saturate) and are shown by testing stencil >= 2 and >= 3; glStencilMask
 * keeps bit 0 from being cleared, and GL_INVERT / GL_DECR / GL_ZERO are applied in strips. */
#include "scene.h"
#include <math.h>

static void full(float y0, float y1) {
    glRectf(-1, y0, 1, y1);
}

static void draw(void) {
    glClearColor(0, 0, 0, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    scene_ortho(-1, 1, -1, 1);
    glEnable(GL_STENCIL_TEST);

    /* Mark a star shape with 1. */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 5; i++) {
        float a = i * 6.2831853f / 5 + 0.2f;
        glVertex2f(-0.45f, 0.45f);
        glVertex2f(-0.45f + 0.5f * cosf(a), 0.45f + 0.5f * sinf(a));
        glVertex2f(-0.45f + 0.5f * cosf(a + 0.6f), 0.45f + 0.5f * sinf(a + 0.6f));
    }
    glEnd();

    /* Count overlaps on the right with INCR. */
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    for (int i = 0; i < 4; i++)
        glRectf(0.05f + 0.1f * i, 0.05f + 0.08f * i, 0.6f + 0.1f * i, 0.6f + 0.08f * i);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glColor3f(0, 1, 0);
    full(0, 1);
    glStencilFunc(GL_LEQUAL, 2, 0xFF); /* 2 <= stencil */
    glColor3f(0, 0, 1);
    full(0, 1);
    glStencilFunc(GL_LEQUAL, 3, 0xFF);
    glColor3f(1, 1, 0);
    full(0, 1);
    glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
    glColor3f(0.3f, 0, 0);
    full(-1, 0);

    /* Bottom half: masked writes and other ops, shown with stencil comparisons. */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilFunc(GL_ALWAYS, 0xF0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glRectf(-0.9f, -0.9f, 0.9f, -0.1f); /* 0xF0 */
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
    glRectf(-0.9f, -0.9f, -0.5f, -0.1f); /* 0x0F */
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);
    glRectf(-0.4f, -0.9f, 0.0f, -0.1f); /* 0xEF */
    glStencilMask(0x0F);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
    glRectf(0.1f, -0.9f, 0.5f, -0.1f); /* only the low bits cleared: 0xF0 stays */
    glStencilMask(0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
    glRectf(0.6f, -0.9f, 0.9f, -0.5f); /* 0 */
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    static const struct { GLint ref; float r, g, b; } shows[4] = {
        {0x0F, 1, 0.5f, 0}, {0xEF, 0, 1, 1}, {0xF0, 1, 0, 1}, {0x00, 1, 1, 1}};
    for (int i = 0; i < 4; i++) {
        glStencilFunc(GL_EQUAL, shows[i].ref, 0xFF);
        glColor3f(shows[i].r, shows[i].g, shows[i].b);
        full(-0.95f, -0.05f);
    }
    /* The mask on the comparison: only the high nibble of 0xF0 is compared. */
    glStencilFunc(GL_EQUAL, 0xFF, 0xF0);
    glColor3f(0.5f, 0.5f, 1);
    full(-0.3f, -0.2f);
    glDisable(GL_STENCIL_TEST);
}

SCENE_MAIN(draw)
