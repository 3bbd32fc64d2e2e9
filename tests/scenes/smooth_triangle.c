/* smooth_triangle: the Red Book's smooth-shaded triangle (red, green, blue corners,
 * GL_SMOOTH), on a dark grey clear, under glOrtho. Tests colour interpolation (spec 3.5.1). */
#include "scene.h"

static void draw(void) {
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    scene_ortho(0, 30, 0, 30);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(5, 5);
    glColor3f(0, 1, 0);
    glVertex2f(25, 5);
    glColor3f(0, 0, 1);
    glVertex2f(5, 25);
    glEnd();
}

SCENE_MAIN(draw)
