/* glut_2d: freeglut, single-buffered RGB window, 2D drawing in window coordinates: flat and
 * smooth glRect/quads, lines of widths 1 and 3 (strips and loops), points of sizes 1 and 5.
 * Drawn to the front buffer and glFlush'ed; output = glReadPixels(GL_FRONT) | the window. */
#include "x11test.h"

#define W 180
#define H 140

static const char *out;

static void display(void) {
    struct x11t_image im[2];
    int i;

    x11_ortho(W, H);
    glDrawBuffer(GL_FRONT);
    glClearColor(0.9f, 0.9f, 0.85f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3ub(200, 30, 30);
    glRecti(10, 10, 60, 50);
    glColor3ub(30, 160, 40);
    glRectf(40.0f, 30.0f, 100.0f, 80.0f);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    glColor3ub(0, 0, 255);
    glVertex2i(110, 10);
    glColor3ub(255, 255, 0);
    glVertex2i(170, 10);
    glColor3ub(255, 0, 255);
    glVertex2i(170, 60);
    glColor3ub(0, 255, 255);
    glVertex2i(110, 60);
    glEnd();

    glColor3ub(0, 0, 0);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 8; i++)
        glVertex2f(10.5f + 20 * i, (i & 1) ? 130.5f : 95.5f);
    glEnd();
    glLineWidth(3);
    glColor3ub(20, 60, 200);
    glBegin(GL_LINE_LOOP);
    glVertex2f(20.5f, 100.5f);
    glVertex2f(80.5f, 100.5f);
    glVertex2f(50.5f, 125.5f);
    glEnd();
    glLineWidth(1);
    glBegin(GL_LINES);
    glColor3ub(255, 0, 0);
    glVertex2f(100.5f, 70.5f);
    glColor3ub(0, 0, 255);
    glVertex2f(175.5f, 130.5f);
    glEnd();

    glBegin(GL_POINTS);
    glColor3ub(0, 0, 0);
    for (i = 0; i < 10; i++)
        glVertex2f(12.5f + 4 * i, 70.5f);
    glEnd();
    glPointSize(5);
    glBegin(GL_POINTS);
    for (i = 0; i < 5; i++) {
        glColor3ub((GLubyte)(50 * i), 100, (GLubyte)(250 - 50 * i));
        glVertex2f(110.5f + 12 * i, 80.5f);
    }
    glEnd();
    glFlush();
    x11_check_gl("drawing");

    im[0] = x11_read_gl(GL_FRONT, W, H);
    x11_expect_pixel(&im[0], 2, 2, 0xe6e6d9, "background");
    x11_expect_pixel(&im[0], 20, 20, 0xc81e1e, "red rectangle");
    x11_expect_pixel(&im[0], 80, 70, 0x1ea028, "green rectangle");
    glXWaitGL();
    im[1] = x11_read_x(glXGetCurrentDisplay(), glXGetCurrentDrawable(), W, H);
    x11_expect_pixel(&im[1], 20, 20, 0xc81e1e, "red rectangle in the window");
    x11_write(out, 2, im);
    exit(0);
}

int main(int argc, char **argv) {
    out = x11_output(argc, argv);
    return x11_glut_main(argc, argv, GLUT_RGB | GLUT_SINGLE, W, H, display);
}
