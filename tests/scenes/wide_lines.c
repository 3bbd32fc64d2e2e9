/* wide_lines: aliased wide lines (spec 3.4.2) of widths 2 to 7 in a star of slopes (x-major
 * ones widen vertically, y-major ones horizontally), a wide stippled strip, and antialiased
 * lines (GL_LINE_SMOOTH, spec 3.4.3) of widths 1, 2.5 and 5 blended with
 * SRC_ALPHA / ONE_MINUS_SRC_ALPHA, so their coverage shows as the colour's weight. */
#include "scene.h"
#include <math.h>

static void star(float cx, float cy, float r0, float r1, int n, float phase) {
    glBegin(GL_LINES);
    for (int i = 0; i < n; i++) {
        float a = i * 6.2831853f / n + phase;
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0.6f);
        glVertex2f(cx + r0 * cosf(a), cy + r0 * sinf(a));
        glColor3f(1, 1, 1);
        glVertex2f(cx + r1 * cosf(a), cy + r1 * sinf(a));
    }
    glEnd();
}

static void draw(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    scene_ortho(0, 256, 0, 256);
    glShadeModel(GL_SMOOTH);

    /* Aliased: widths 2..7, one star each. */
    for (int k = 0; k < 6; k++) {
        glLineWidth(2.0f + k);
        star(32.3f + (k % 3) * 64.0f, 222.6f - (k / 3) * 62.0f, 6, 28, 10, 0.07f * k + 0.05f);
    }

    /* A wide stippled strip: the pattern repeats along the line, each fragment as wide as
     * the line. */
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x0F3F);
    glLineWidth(4);
    glBegin(GL_LINE_STRIP);
    glColor3f(1, 0.5f, 0);
    glVertex2f(198.2f, 240.4f);
    glVertex2f(250.7f, 200.3f);
    glVertex2f(210.1f, 160.8f);
    glEnd();
    glDisable(GL_LINE_STIPPLE);

    /* Antialiased, blended. */
    glEnable(GL_LINE_SMOOTH);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    static const float widths[3] = {1.0f, 2.5f, 5.0f};
    for (int k = 0; k < 3; k++) {
        glLineWidth(widths[k]);
        star(42.4f + k * 84.0f, 50.7f, 5, 36, 12, 0.11f + 0.2f * k);
    }
    /* Axis-aligned smooth lines, through pixel centres and between them. */
    glLineWidth(3);
    glBegin(GL_LINES);
    glColor3f(0, 1, 1);
    glVertex2f(180.5f, 120.5f);
    glVertex2f(250.5f, 120.5f);
    glVertex2f(180.0f, 110.0f);
    glVertex2f(250.0f, 110.0f);
    glVertex2f(240.5f, 95.0f);
    glVertex2f(240.5f, 60.0f);
    glEnd();
}

SCENE_MAIN(draw)
