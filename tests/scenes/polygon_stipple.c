/* polygon_stipple: glPolygonStipple (spec 3.5.2), the Red Book's checkered and halftone
 * patterns. The 32x32 pattern is aligned with window coordinates, so it does not move with
 * the polygons. Left: a checkerboard of 8x8 squares; right: a diamond pattern on a smooth
 * triangle; bottom: unstippled for comparison and a stippled glRect. */
#include "scene.h"

static void draw(void) {
    GLubyte checker[128], diamond[128];
    for (int y = 0; y < 32; y++) {
        for (int bx = 0; bx < 4; bx++) {
            checker[y * 4 + bx] = (((y / 8) + bx) & 1) ? 0xFF : 0x00;
            GLubyte b = 0;
            for (int bit = 0; bit < 8; bit++) {
                int x = bx * 8 + bit;
                int dx = x < 16 ? 15 - x : x - 16, dy = y < 16 ? 15 - y : y - 16;
                if (dx + dy < 14)
                    b |= 0x80 >> bit; /* the first pixel is the most significant bit */
            }
            diamond[y * 4 + bx] = b;
        }
    }
    glClearColor(0.1f, 0.1f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    scene_ortho(0, 256, 0, 256);

    glEnable(GL_POLYGON_STIPPLE);
    glPolygonStipple(checker);
    glColor3f(1, 1, 1);
    glRectf(10.5f, 110.3f, 120.2f, 245.6f);

    glPolygonStipple(diamond);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(130.4f, 110.2f);
    glColor3f(0, 1, 0);
    glVertex2f(250.6f, 120.3f);
    glColor3f(0, 0, 1);
    glVertex2f(190.2f, 250.1f);
    glEnd();

    glPolygonStipple(checker);
    glColor3f(1, 0.6f, 0);
    glRectf(140.3f, 10.1f, 245.2f, 95.7f);
    glDisable(GL_POLYGON_STIPPLE);
    glColor3f(1, 0.6f, 0);
    glRectf(10.3f, 10.1f, 120.2f, 95.7f);
}

SCENE_MAIN(draw)
