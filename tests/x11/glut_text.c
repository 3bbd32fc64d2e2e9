/* glut_text: freeglut, double-buffered RGB window, text drawn with glutBitmapCharacter in
 * three bitmap fonts and colours (glRasterPos2i + glBitmap underneath), over a smooth-shaded
 * band. Output = back buffer before the swap | the window after it. */
#include "x11test.h"

#define W 240
#define H 120

static const char *out;

static void text(void *font, int x, int y, const char *s) {
    glRasterPos2i(x, y);
    while (*s)
        glutBitmapCharacter(font, *s++);
}

static void display(void) {
    struct x11t_image im[2];

    x11_ortho(W, H);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    glColor3ub(255, 220, 160);
    glVertex2i(0, 0);
    glVertex2i(W, 0);
    glColor3ub(160, 200, 255);
    glVertex2i(W, 40);
    glVertex2i(0, 40);
    glEnd();
    glColor3ub(0, 0, 0);
    text(GLUT_BITMAP_9_BY_15, 6, 100, "softgl 1.5 GLX");
    glColor3ub(180, 0, 0);
    text(GLUT_BITMAP_HELVETICA_18, 6, 70, "Hello, X11!");
    glColor3ub(0, 70, 160);
    text(GLUT_BITMAP_TIMES_ROMAN_24, 6, 12, "glBitmap {}");
    glColor3ub(0, 120, 0);
    text(GLUT_BITMAP_8_BY_13, 150, 50, "0123456789");
    x11_check_gl("drawing");

    im[0] = x11_read_gl(GL_BACK, W, H);
    x11_expect_pixel(&im[0], W - 2, H - 2, 0xffffff, "background");
    glutSwapBuffers();
    glXWaitGL();
    im[1] = x11_read_x(glXGetCurrentDisplay(), glXGetCurrentDrawable(), W, H);
    x11_expect_pixel(&im[1], W - 2, H - 2, 0xffffff, "background in the window");
    x11_write(out, 2, im);
    exit(0);
}

int main(int argc, char **argv) {
    out = x11_output(argc, argv);
    return x11_glut_main(argc, argv, GLUT_RGB | GLUT_DOUBLE, W, H, display);
}
