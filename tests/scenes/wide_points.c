/* wide_points: antialiased points (GL_POINT_SMOOTH, spec 3.3.1) of sizes 1 to 24 at
 * positions with different fractional parts, blended with SRC_ALPHA / ONE_MINUS_SRC_ALPHA so
 * each pixel shows how much of it the point's disc covers, over a grey band (the blend reads
 * the destination) and with colours per point. Aliased wide points are `points_sizes`. */
#include "scene.h"

static void draw(void) {
    static const float sizes[8] = {1, 1.5f, 2, 3.5f, 5, 8, 13, 24};
    static const float fracs[5] = {0.5f, 0.1f, 0.37f, 0.73f, 0.0f};
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    scene_ortho(0, 256, 0, 256);
    glColor3f(0.3f, 0.3f, 0.3f);
    glRectf(0, 100, 256, 140);

    glEnable(GL_POINT_SMOOTH);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (int i = 0; i < 8; i++) {
        glPointSize(sizes[i]);
        glBegin(GL_POINTS);
        for (int j = 0; j < 5; j++) {
            glColor4f(0.4f + 0.08f * i, j / 4.0f, 1 - j / 4.0f, 1);
            float x = 24 + j * 50 + fracs[j];
            float y = 14 + i * 31 + fracs[(j + i) % 5];
            glVertex2f(x, y);
        }
        glEnd();
    }
}

SCENE_MAIN(draw)
