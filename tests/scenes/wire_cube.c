/* wire_cube: the Red Book's wireframe cube (cube.c) drawn with GL primitives instead of
 * glutWireCube: a unit cube scaled (1, 2, 1), looked at from z = 5 through glFrustum, edges as
 * two GL_LINE_LOOPs and four GL_LINES, plus a second, rotated cube with coloured edges. */
/* An odd window size, not a multiple of any tile size: edge tiles and row strides. */
#define SCENE_W 301
#define SCENE_H 203
#include "scene.h"

static void cube_edges(void) {
    static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                  {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < 4; i++)
        glVertex3fv(v[i]);
    glEnd();
    glBegin(GL_LINE_LOOP);
    for (int i = 4; i < 8; i++)
        glVertex3fv(v[i]);
    glEnd();
    glBegin(GL_LINES);
    for (int i = 0; i < 4; i++) {
        glVertex3fv(v[i]);
        glVertex3fv(v[i + 4]);
    }
    glEnd();
}

static void draw(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    scene_frustum(-1, 1, -1, 1, 1.5, 20);
    glTranslatef(0, 0, -5); /* gluLookAt(0,0,5, 0,0,0, 0,1,0) */

    glPushMatrix();
    glScalef(0.5f, 1.0f, 0.5f);
    glColor3f(1, 1, 1);
    cube_edges();
    glPopMatrix();

    glTranslatef(1.4f, -0.9f, -1);
    glRotatef(33, 1, 1, 0);
    glRotatef(12, 0, 0, 1);
    glScalef(0.6f, 0.6f, 0.6f);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_LINES);
    for (int axis = 0; axis < 3; axis++) {
        for (int k = 0; k < 4; k++) {
            float a[3], b[3];
            int u = (axis + 1) % 3, w = (axis + 2) % 3;
            a[axis] = -1;
            b[axis] = 1;
            a[u] = b[u] = (k & 1) ? 1 : -1;
            a[w] = b[w] = (k & 2) ? 1 : -1;
            glColor3f(axis == 0, axis == 1, axis == 2);
            glVertex3fv(a);
            glColor3f(1, 1, 0);
            glVertex3fv(b);
        }
    }
    glEnd();
}

SCENE_MAIN(draw)
