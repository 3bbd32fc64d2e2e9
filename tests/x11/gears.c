/* gears: the picture glxgears draws (Mesa's demo: three gears built into display lists of
 * GL_QUAD_STRIP and GL_QUADS with glMaterial inside the lists, one infinite light, flat
 * shaded teeth and a smooth inner cylinder, back faces culled, GL_NORMALIZE, depth test),
 * but at a fixed gear angle: glxgears turns its gears by the clock and has no option to stop
 * them, so its own frames cannot be compared. Same geometry, view (rotated 20 degrees about x
 * and 30 about y) and projection as glxgears in a 300x300 freeglut window. The back buffer is
 * read before glutSwapBuffers, the window with XGetImage after it: output = back | window. */
#include "x11test.h"
#include <math.h>

#define W 300
#define H 300
#define PI 3.14159265358979

static const char *out;
static GLuint gear1, gear2, gear3;

static void v3(double r, double a, double z) {
    glVertex3f((float)(r * cos(a)), (float)(r * sin(a)), (float)z);
}

/* A gear of `teeth` teeth between radii r0 (hole) and outer +- depth/2, `width` thick,
 * centred on z = 0. */
static void gear(double r0, double outer, double width, int teeth, double depth) {
    double r1 = outer - depth / 2, r2 = outer + depth / 2, da = 2 * PI / teeth / 4;
    double z = width * 0.5;

    glShadeModel(GL_FLAT);
    glNormal3f(0, 0, 1);
    glBegin(GL_QUAD_STRIP); /* front face */
    for (int i = 0; i <= teeth; i++) {
        double a = i * 2 * PI / teeth;
        v3(r0, a, z);
        v3(r1, a, z);
        if (i < teeth) {
            v3(r0, a, z);
            v3(r1, a + 3 * da, z);
        }
    }
    glEnd();
    glBegin(GL_QUADS); /* front sides of the teeth */
    for (int i = 0; i < teeth; i++) {
        double a = i * 2 * PI / teeth;
        v3(r1, a, z);
        v3(r2, a + da, z);
        v3(r2, a + 2 * da, z);
        v3(r1, a + 3 * da, z);
    }
    glEnd();

    glNormal3f(0, 0, -1);
    glBegin(GL_QUAD_STRIP); /* back face */
    for (int i = 0; i <= teeth; i++) {
        double a = i * 2 * PI / teeth;
        v3(r1, a, -z);
        v3(r0, a, -z);
        if (i < teeth) {
            v3(r1, a + 3 * da, -z);
            v3(r0, a, -z);
        }
    }
    glEnd();
    glBegin(GL_QUADS); /* back sides of the teeth */
    for (int i = 0; i < teeth; i++) {
        double a = i * 2 * PI / teeth;
        v3(r1, a + 3 * da, -z);
        v3(r2, a + 2 * da, -z);
        v3(r2, a + da, -z);
        v3(r1, a, -z);
    }
    glEnd();

    glBegin(GL_QUAD_STRIP); /* outward faces of the teeth */
    for (int i = 0; i < teeth; i++) {
        double a = i * 2 * PI / teeth;
        v3(r1, a, z);
        v3(r1, a, -z);
        double u = r2 * cos(a + da) - r1 * cos(a), v = r2 * sin(a + da) - r1 * sin(a);
        double len = sqrt(u * u + v * v);
        glNormal3f((float)(v / len), (float)(-u / len), 0);
        v3(r2, a + da, z);
        v3(r2, a + da, -z);
        glNormal3f((float)cos(a), (float)sin(a), 0);
        v3(r2, a + 2 * da, z);
        v3(r2, a + 2 * da, -z);
        u = r1 * cos(a + 3 * da) - r2 * cos(a + 2 * da);
        v = r1 * sin(a + 3 * da) - r2 * sin(a + 2 * da);
        glNormal3f((float)v, (float)-u, 0);
        v3(r1, a + 3 * da, z);
        v3(r1, a + 3 * da, -z);
        glNormal3f((float)cos(a), (float)sin(a), 0);
    }
    v3(r1, 0, z);
    v3(r1, 0, -z);
    glEnd();

    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUAD_STRIP); /* the hole's cylinder */
    for (int i = 0; i <= teeth; i++) {
        double a = i * 2 * PI / teeth;
        glNormal3f((float)-cos(a), (float)-sin(a), 0);
        v3(r0, a, -z);
        v3(r0, a, z);
    }
    glEnd();
}

static GLuint gear_list(const GLfloat *color, double r0, double outer, double width, int teeth) {
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, color);
    gear(r0, outer, width, teeth, 0.7);
    glEndList();
    return l;
}

static void place(GLuint list, float x, float y, float angle) {
    glPushMatrix();
    glTranslatef(x, y, 0);
    glRotatef(angle, 0, 0, 1);
    glCallList(list);
    glPopMatrix();
}

static void display(void) {
    static const GLfloat pos[4] = {5, 5, 10, 0};
    static const GLfloat red[4] = {0.8f, 0.1f, 0, 1}, green[4] = {0, 0.8f, 0.2f, 1};
    static const GLfloat blue[4] = {0.2f, 0.2f, 1, 1};
    const float angle = 37;
    struct x11t_image im[2];

    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    gear1 = gear_list(red, 1.0, 4.0, 1.0, 20);
    gear2 = gear_list(green, 0.5, 2.0, 2.0, 10);
    gear3 = gear_list(blue, 1.3, 2.0, 0.5, 10);
    glEnable(GL_NORMALIZE);

    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 5, 60);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -40);

    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(20, 1, 0, 0);
    glRotatef(30, 0, 1, 0);
    place(gear1, -3, -2, angle);
    place(gear2, 3.1f, -2, -2 * angle - 9);
    place(gear3, -3.1f, 4.2f, -2 * angle - 25);
    glPopMatrix();
    x11_check_gl("drawing");

    im[0] = x11_read_gl(GL_BACK, W, H);
    x11_expect_pixel(&im[0], 2, 2, 0x000000, "background");
    glutSwapBuffers();
    glXWaitGL();
    im[1] = x11_read_x(glXGetCurrentDisplay(), glXGetCurrentDrawable(), W, H);
    x11_expect_pixel(&im[1], 2, 2, 0x000000, "background in the window");
    x11_write(out, 2, im);
    exit(0);
}

int main(int argc, char **argv) {
    out = x11_output(argc, argv);
    return x11_glut_main(argc, argv, GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH, W, H, display);
}
