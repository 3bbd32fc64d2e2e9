/* matrix_stack: transformations (spec 2.11.2): glPushMatrix/glPopMatrix, glRotate, glTranslate,
 * glScale, glLoadMatrix, glMultMatrix and the transpose forms, in a little solar system of
 * squares: a sun, planets rotating around it, moons around the planets; and a sheared square
 * from glMultMatrixf, one from glLoadTransposeMatrixf. */
/* An odd window size, not a multiple of any tile size: edge tiles and row strides. */
#define SCENE_W 250
#define SCENE_H 190
#include "scene.h"

static void square(float r, float g, float b) {
    glColor3f(r, g, b);
    glRectf(-1, -1, 1, 1);
}

static void draw(void) {
    glClearColor(0, 0, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    scene_ortho(-10, 10, -10, 10);

    glPushMatrix();
    glRotatef(15, 0, 0, 1);
    square(1, 1, 0);
    for (int p = 0; p < 4; p++) {
        glPushMatrix();
        glRotatef(40 + 90 * p, 0, 0, 1);
        glTranslatef(3 + p * 1.3f, 0, 0);
        glPushMatrix();
        glScalef(0.5f, 0.5f, 1);
        square(0.2f * p, 0.5f, 1 - 0.2f * p);
        glPopMatrix();
        glRotatef(-30 * p, 0, 0, 1);
        glTranslatef(0.9f, 0, 0);
        glScalef(0.2f, 0.2f, 1);
        square(1, 1, 1);
        glPopMatrix();
    }
    glPopMatrix();

    static const GLfloat shear[16] = {1, 0, 0, 0, 0.6f, 1, 0, 0, 0, 0, 1, 0, -7, 7, 0, 1};
    glPushMatrix();
    glMultMatrixf(shear);
    square(1, 0, 0);
    glPopMatrix();

    /* Row-major: translation in the last column. */
    static const GLfloat t[16] = {1.5f, 0, 0, 7, 0, 0.8f, 0, -7, 0, 0, 1, 0, 0, 0, 0, 1};
    glLoadTransposeMatrixf(t);
    square(0, 1, 0);
    static const GLdouble m[16] = {0.7, 0.7, 0, 0, -0.7, 0.7, 0, 0, 0, 0, 1, 0, -7, -7, 0, 1};
    glLoadMatrixd(m);
    square(0, 1, 1);
    glLoadIdentity();
    static const GLfloat tm[16] = {1, 0, 0, 0, 0, 1, 0, 8, 0, 0, 1, 0, 0, 0, 0, 1};
    glMultTransposeMatrixf(tm);
    glScalef(2, 0.5f, 1);
    square(1, 0.5f, 0);
}

SCENE_MAIN(draw)
