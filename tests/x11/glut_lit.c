/* glut_lit: freeglut, double-buffered RGB + depth window. A lit teapot and a torus that
 * intersect it (depth test decides which is in front), smooth shading with a specular
 * highlight. The back buffer is read before glutSwapBuffers, the window with XGetImage after
 * it: output = back buffer | window. */
#include "x11test.h"

#define W 200
#define H 200

static const char *out;

static void display(void) {
    static const GLfloat pos[4] = {3, 4, 5, 0}, white[4] = {1, 1, 1, 1};
    static const GLfloat gold[4] = {0.8f, 0.6f, 0.2f, 1}, teal[4] = {0.1f, 0.6f, 0.7f, 1};
    struct x11t_image im[2];

    glViewport(0, 0, W, H);
    glClearColor(0.1f, 0.1f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glShadeModel(GL_SMOOTH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 3, 12);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glTranslatef(0, 0, -6);
    glRotatef(25, 1, 0, 0);
    glRotatef(-30, 0, 1, 0);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, gold);
    glutSolidTeapot(1.1);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, teal);
    glPushMatrix();
    glTranslatef(0.6f, -0.3f, 0.2f);
    glRotatef(70, 1, 0, 0);
    glutSolidTorus(0.25, 1.2, 24, 40);
    glPopMatrix();
    x11_check_gl("drawing");

    im[0] = x11_read_gl(GL_BACK, W, H);
    x11_expect_pixel(&im[0], 2, 2, 0x1a1a40, "background");
    glutSwapBuffers();
    glXWaitGL();
    im[1] = x11_read_x(glXGetCurrentDisplay(), glXGetCurrentDrawable(), W, H);
    x11_expect_pixel(&im[1], 2, 2, 0x1a1a40, "background in the window");
    x11_write(out, 2, im);
    exit(0);
}

int main(int argc, char **argv) {
    out = x11_output(argc, argv);
    return x11_glut_main(argc, argv, GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH, W, H, display);
}
