/* perspective_quad: a floor quad (two triangles) seen through glFrustum, stretching from near
 * to far, with a different colour at each corner, and a wall of alternating black/white bands. Colours must be
 * interpolated perspective-correctly (spec 3.5.1, equation 3.4): the far half of the floor
 * squeezes towards the horizon instead of being linear in screen space. */
#include "scene.h"

static void draw(void) {
    glClearColor(0.3f, 0.3f, 0.35f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    scene_frustum(-1, 1, -1, 1, 1, 40);
    glTranslatef(0, -1.5f, 0);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);

    /* The floor quad as two triangles: a quad's colours are only interpolated as the spec says
     * (equation 3.4) per triangle; how a quad is split is up to the implementation. */
    static const float floor_v[4][3] = {{-4, 0, -1.2f}, {4, 0, -1.2f}, {4, 0, -30}, {-4, 0, -30}};
    static const float floor_c[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}};
    static const int floor_i[6] = {0, 1, 2, 0, 2, 3};
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 6; i++) {
        glColor3fv(floor_c[floor_i[i]]);
        glVertex3fv(floor_v[floor_i[i]]);
    }
    glEnd();

    /* A wall on the left, receding: a black-to-white gradient along it and stripes (a triangle
     * strip with the vertices a quad strip would have). */
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 12; i++) {
        float z = -1.3f - i * 2.3f;
        float c = (i & 1) ? 1.0f : 0.0f;
        glColor3f(c, c, c);
        glVertex3f(-3.9f, 0.01f, z);
        glColor3f(c, 0.5f, 1 - c);
        glVertex3f(-3.9f, 3.2f, z);
    }
    glEnd();

    /* One big triangle in front of it all, with two black corners and one white corner. */
    glBegin(GL_TRIANGLES);
    glColor3f(0, 0, 0);
    glVertex3f(0.5f, 0.3f, -2);
    glColor3f(1, 1, 1);
    glVertex3f(3, 0.3f, -20);
    glColor3f(0, 0, 0);
    glVertex3f(1.4f, 3.7f, -2.5f);
    glEnd();
}

SCENE_MAIN(draw)
