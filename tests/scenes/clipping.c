/* clipping: primitives crossing the view volume (spec 2.12): in a 2x2 grid, (0) triangles
 * crossing the near plane (one vertex behind the eye) and the far plane of a frustum, (1) a
 * triangle and a quad larger than an orthographic view volume on every side, lines crossing
 * it, and points just outside (not drawn, whatever their size), (2) a user clip plane
 * (glClipPlane, spec 2.11) cutting a fan, (3) a strip crossing near and far under a rotation.
 * Colours are interpolated at the new vertices. */
#include "scene.h"

static void draw(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);

    /* (0) */
    glViewport(0, 128, 128, 128);
    scene_frustum(-1, 1, -1, 1, 1, 10);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex3f(-1.7f, -1.5f, -3);
    glColor3f(0, 1, 0);
    glVertex3f(0.3f, -1.2f, 2); /* behind the eye */
    glColor3f(0, 0, 1);
    glVertex3f(0.6f, 1.7f, -3);
    glColor3f(1, 1, 0);
    glVertex3f(0.5f, 0.2f, -4);
    glColor3f(0, 1, 1);
    glVertex3f(3.0f, -1.0f, -15); /* beyond far */
    glColor3f(1, 0, 1);
    glVertex3f(4.5f, 2.5f, -15);
    glEnd();

    /* (1) */
    scene_cell(1, 0, 2, 2);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-3, -2.1f);
    glColor3f(0, 1, 0);
    glVertex2f(2.7f, -1.9f);
    glColor3f(0, 0, 1);
    glVertex2f(0.2f, 0.6f);
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(1, 1, 1);
    glVertex3f(-0.5f, 0.7f, -2); /* in front of near */
    glVertex3f(0.6f, 0.7f, 0);
    glColor3f(0, 0, 0);
    glVertex3f(0.6f, 0.9f, 2); /* beyond far */
    glVertex3f(-0.5f, 0.9f, 0);
    glEnd();
    glBegin(GL_LINES);
    glColor3f(1, 1, 0);
    glVertex2f(-2, 0.3f);
    glVertex2f(2, 0.45f);
    glColor3f(0, 1, 1);
    glVertex2f(-0.9f, -3);
    glVertex2f(-0.8f, 3);
    glEnd();
    glPointSize(9);
    glBegin(GL_POINTS);
    glColor3f(1, 1, 1);
    glVertex2f(-1.02f, 0);
    glVertex2f(0, 1.03f);
    glVertex3f(0.5f, 0.5f, 1.05f);
    glVertex2f(0.7f, -0.7f); /* inside: drawn */
    glEnd();

    /* (2) */
    scene_cell(0, 1, 2, 2);
    static const GLdouble plane[4] = {1, 1, 0, 0.2}; /* keeps x + y + 0.2 >= 0 */
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1);
    glVertex2f(0, 0);
    for (int i = 0; i <= 8; i++) {
        static const float ring[9][2] = {{0.9f, 0},   {0.6f, 0.6f},   {0, 0.9f},
                                         {-0.6f, 0.6f}, {-0.9f, 0},   {-0.6f, -0.6f},
                                         {0, -0.9f},  {0.6f, -0.6f},  {0.9f, 0}};
        glColor3f(i & 1, (i >> 1) & 1, (i >> 2) & 1);
        glVertex2fv(ring[i]);
    }
    glEnd();
    glDisable(GL_CLIP_PLANE0);

    /* (3) */
    glViewport(128, 0, 128, 128);
    scene_frustum(-0.5, 0.5, -0.5, 0.5, 1, 6);
    glTranslatef(0, 0, -3);
    glRotatef(70, 1, 0.2f, 0);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 6; i++) {
        glColor3f(i / 5.0f, 1 - i / 5.0f, (i & 1));
        glVertex3f((i & 1) ? 1.2f : -1.2f, -6 + i * 2.4f, 0);
    }
    glEnd();
}

SCENE_MAIN(draw)
