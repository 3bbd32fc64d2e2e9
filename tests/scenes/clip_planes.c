/* clip_planes: user clip planes (spec 2.11, 2.12). A plane is transformed into eye space by the
 * inverse of the modelview matrix current at glClipPlane; later modelview changes move the
 * geometry but not the plane. Colours (and lit colours) are interpolated at the new vertices.
 * (0) two planes set under a rotation, then a smooth triangle fan and a triangle strip drawn
 *     under another rotation; (1) lines, a line loop and points (size 3) against two planes;
 * (2) all six planes at once (a hexagonal window) on lit quads and a polygon (lighting with
 *     one directional light, smooth normals); (3) a display list that sets a plane and draws a
 *     quad strip, called twice under different modelview matrices (the plane follows each
 *     call's modelview at execution time). */
#include "scene.h"
#include <math.h>

static void fan(void) {
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1);
    glVertex2f(0, 0);
    for (int i = 0; i <= 12; i++) {
        float a = (float)i * 6.2831853f / 12;
        glColor3f(i & 1, (i >> 1) & 1, (i >> 2) & 1);
        glVertex2f(0.85f * cosf(a), 0.85f * sinf(a));
    }
    glEnd();
}

static void draw(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);

    /* (0) */
    scene_cell(0, 0, 2, 2);
    glPushMatrix();
    glRotatef(30, 0, 0, 1);
    static const GLdouble p0[4] = {1, 0, 0, 0.3};   /* x > -0.3 in the rotated frame */
    static const GLdouble p1[4] = {0, -1, 0, 0.5};  /* y < 0.5 */
    glClipPlane(GL_CLIP_PLANE0, p0);
    glClipPlane(GL_CLIP_PLANE1, p1);
    glPopMatrix();
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE1);
    glPushMatrix();
    glRotatef(-20, 0, 0, 1);
    fan();
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 8; i++) {
        glColor3f(1 - i / 7.0f, 0.5f, i / 7.0f);
        glVertex2f(-0.95f + i * 0.27f, (i & 1) ? -0.6f : -0.95f);
    }
    glEnd();
    glPopMatrix();
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_CLIP_PLANE1);

    /* (1) */
    scene_cell(1, 0, 2, 2);
    static const GLdouble p2[4] = {1, 1, 0, 0};     /* x + y > 0 */
    static const GLdouble p3[4] = {-1, 0, 0.5, 0.6}; /* x < 0.6 + z/2 */
    glClipPlane(GL_CLIP_PLANE2, p2);
    glClipPlane(GL_CLIP_PLANE3, p3);
    glEnable(GL_CLIP_PLANE2);
    glEnable(GL_CLIP_PLANE3);
    glBegin(GL_LINES);
    for (int i = 0; i < 10; i++) {
        float y = -0.9f + i * 0.2f;
        glColor3f(1, 0, i / 9.0f);
        glVertex3f(-0.95f, y, -0.5f);
        glColor3f(0, 1, 1 - i / 9.0f);
        glVertex3f(0.95f, y + 0.1f, 0.5f);
    }
    glEnd();
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 1, 0);
    glVertex2f(-0.8f, 0.8f);
    glColor3f(0, 1, 1);
    glVertex2f(0.8f, -0.8f);
    glColor3f(1, 0, 1);
    glVertex2f(0.85f, 0.85f);
    glEnd();
    glPointSize(3);
    glBegin(GL_POINTS);
    for (int i = 0; i < 9; i++)
        for (int j = 0; j < 9; j++) {
            glColor3f(1, 1, 1);
            glVertex2f(-0.8f + i * 0.2f, -0.8f + j * 0.2f);
        }
    glEnd();
    glDisable(GL_CLIP_PLANE2);
    glDisable(GL_CLIP_PLANE3);

    /* (2) */
    scene_cell(0, 1, 2, 2);
    for (int i = 0; i < 6; i++) {
        float a = (float)i * 6.2831853f / 6;
        GLdouble p[4] = {-cos(a), -sin(a), 0, 0.7}; /* keeps the side nearer the centre */
        glClipPlane(GL_CLIP_PLANE0 + i, p);
        glEnable(GL_CLIP_PLANE0 + i);
    }
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    static const float dir[4] = {0.4f, 0.5f, 1, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glBegin(GL_QUADS);
    for (int i = 0; i < 2; i++) {
        float x0 = -0.95f + i * 0.95f;
        glColor3f(1, 0.3f + 0.5f * i, 0.2f);
        glNormal3f(-0.6f, -0.3f, 0.7f);
        glVertex2f(x0, -0.95f);
        glNormal3f(0.6f, -0.3f, 0.7f);
        glVertex2f(x0 + 0.9f, -0.95f);
        glNormal3f(0.6f, 0.3f, 0.7f);
        glVertex2f(x0 + 0.9f, 0.1f);
        glNormal3f(-0.6f, 0.3f, 0.7f);
        glVertex2f(x0, 0.1f);
    }
    glEnd();
    glBegin(GL_POLYGON);
    for (int i = 0; i < 7; i++) {
        float a = (float)i * 6.2831853f / 7;
        glColor3f(0.3f, 0.5f + 0.07f * i, 1);
        glNormal3f(cosf(a), sinf(a), 1);
        glVertex2f(0.95f * cosf(a), 0.5f + 0.45f * sinf(a));
    }
    glEnd();
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_MATERIAL);
    for (int i = 0; i < 6; i++)
        glDisable(GL_CLIP_PLANE0 + i);

    /* (3) */
    glViewport(128, 0, 128, 128);
    scene_frustum(-0.5, 0.5, -0.5, 0.5, 1, 10);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    static const GLdouble p4[4] = {0.6, 1, 0, 0.1};
    glClipPlane(GL_CLIP_PLANE4, p4);
    glEnable(GL_CLIP_PLANE4);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 5; i++) {
        glColor3f(i / 5.0f, 1, 0);
        glVertex3f(-1 + i * 0.4f, -0.5f, 0);
        glColor3f(0, 0.2f, 1 - i / 5.0f);
        glVertex3f(-1 + i * 0.4f, 0.5f, 0);
    }
    glEnd();
    glDisable(GL_CLIP_PLANE4);
    glEndList();
    glTranslatef(-0.4f, 0.5f, -3);
    glRotatef(40, 0, 1, 0);
    glCallList(list);
    glLoadIdentity();
    glTranslatef(0.3f, -0.6f, -3.5f);
    glRotatef(-60, 1, 0, 0);
    glRotatef(90, 0, 0, 1);
    glCallList(list);
    glDeleteLists(list, 1);
}

SCENE_MAIN(draw)
