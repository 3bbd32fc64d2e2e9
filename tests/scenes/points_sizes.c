/* points_sizes: non-antialiased points (spec 3.3) of sizes 1 to 10 and 13, at positions with
 * different fractional parts, so the square of each size lands where the spec's rounding says
 * (odd sizes centred on the pixel containing the point, even ones on the nearest pixel corner).
 * Sizes are also changed between glBegin/glEnd pairs and the colour varies per point. */
#include "scene.h"

static void draw(void) {
    static const float sizes[11] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 13};
    static const float fracs[5] = {0.5f, 0.1f, 0.37f, 0.73f, 0.95f};
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    scene_ortho(0, 256, 0, 256);
    for (int i = 0; i < 11; i++) {
        glPointSize(sizes[i]);
        glBegin(GL_POINTS);
        for (int j = 0; j < 5; j++) {
            glColor3f(0.3f + 0.07f * i, j / 4.0f, 1 - j / 4.0f);
            float x = 20 + j * 45 + fracs[j];
            float y = 10 + i * 22.5f + fracs[(j + i) % 5];
            glVertex2f(x, y);
        }
        glEnd();
    }
    /* A point on the window edge is drawn in part. */
    glPointSize(8);
    glBegin(GL_POINTS);
    glColor3f(1, 1, 1);
    glVertex2f(254.6f, 128.2f);
    glVertex2f(0.7f, 200.4f);
    glEnd();
}

SCENE_MAIN(draw)
