/* lines_stipple: width-1 lines (spec 3.4.1) at many slopes in a star, and line stipple
 * (spec 3.4.2): patterns 0x0F0F, 0xAAAA x2, 0x00FF x3 on strips (the counter runs on across
 * segments), independent lines (it restarts at each segment) and a loop. Colours interpolate
 * along the lines. */
#include "scene.h"
#include <math.h>

static void draw(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    scene_ortho(0, 256, 0, 256);
    glShadeModel(GL_SMOOTH);

    glBegin(GL_LINES);
    for (int i = 0; i < 24; i++) {
        float a = i * 6.2831853f / 24 + 0.05f;
        glColor3f(1, 1, 1);
        glVertex2f(64.3f + 8 * cosf(a), 192.6f + 8 * sinf(a));
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0.2f);
        glVertex2f(64.3f + 58 * cosf(a), 192.6f + 58 * sinf(a));
    }
    glEnd();

    glEnable(GL_LINE_STIPPLE);
    static const struct { GLint factor; GLushort pattern; } st[3] = {
        {1, 0x0F0F}, {2, 0xAAAA}, {3, 0x00FF}};
    for (int k = 0; k < 3; k++) {
        glLineStipple(st[k].factor, st[k].pattern);
        float y = 140 - k * 14.3f;
        glBegin(GL_LINE_STRIP);
        glColor3f(1, 0, 0);
        glVertex2f(135.2f, y);
        glColor3f(0, 1, 0);
        glVertex2f(170.7f, y + 10.4f);
        glColor3f(0, 0, 1);
        glVertex2f(210.1f, y - 0.3f);
        glColor3f(1, 1, 0);
        glVertex2f(250.4f, y + 6.2f);
        glEnd();

        glBegin(GL_LINES);
        glColor3f(1, 1, 1);
        for (int s = 0; s < 4; s++) {
            glVertex2f(10.5f + s * 30, 95.3f - k * 14);
            glVertex2f(33.8f + s * 30, 99.6f - k * 14);
        }
        glEnd();
    }

    glLineStipple(2, 0x3F07);
    glBegin(GL_LINE_LOOP);
    glColor3f(0, 1, 1);
    glVertex2f(140.3f, 170.2f);
    glVertex2f(245.6f, 180.7f);
    glVertex2f(230.1f, 248.4f);
    glVertex2f(150.8f, 240.9f);
    glEnd();
    glDisable(GL_LINE_STIPPLE);

    /* Steep, shallow, horizontal and vertical lines ending on pixel centres and edges. */
    glBegin(GL_LINES);
    glColor3f(1, 0.5f, 0);
    glVertex2f(20.5f, 10.5f);
    glVertex2f(120.5f, 10.5f);
    glVertex2f(20.5f, 20.0f);
    glVertex2f(120.0f, 20.0f);
    glVertex2f(130.5f, 5.5f);
    glVertex2f(130.5f, 45.5f);
    glVertex2f(140.2f, 5.1f);
    glVertex2f(150.9f, 55.3f);
    glVertex2f(160.1f, 30.2f);
    glVertex2f(250.7f, 48.9f);
    glVertex2f(160.0f, 10.0f);
    glVertex2f(250.0f, 40.0f);
    glEnd();
}

SCENE_MAIN(draw)
