/* points_attenuation: point sizes derived by distance attenuation (spec 3.3 eq. 3.1) for points
 * off the eye's axis, where |z_e| (what Mesa uses for d, and softgl with it) and the Euclidean
 * eye distance give different sizes. The coefficients make every derived size a whole number
 * (size / |z_e| or size / sqrt(z_e^2)), so no size sits on a rounding boundary; one block also
 * clamps to POINT_SIZE_MIN/MAX. Non-antialiased points, positions off pixel centres and corners. */
#include "scene.h"

static void column(float x, float size) {
    static const float zs[5] = {-1, -2, -3, -4, -6};
    glPointSize(size);
    glBegin(GL_POINTS);
    for (int i = 0; i < 5; i++) {
        glColor3f(0.4f + 0.15f * i, 1 - 0.2f * i, 0.2f + 0.1f * i);
        glVertex3f(x, -8.3f + 3.9f * i, zs[i]);
    }
    glEnd();
}

static void draw(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-10, 10, -10, 10, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* d^2 only: derived size = size / |z_e|: 12, 6, 4, 3, 2. */
    const GLfloat quadratic[3] = {0, 0, 1};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
    column(-7.7f, 12);
    column(-3.1f, 12);
    /* The same sizes clamped to [POINT_SIZE_MIN, POINT_SIZE_MAX] = [3, 5]: 5, 5, 4, 3, 3. */
    glPointParameterf(GL_POINT_SIZE_MIN, 3);
    glPointParameterf(GL_POINT_SIZE_MAX, 5);
    column(1.3f, 12);
    glPointParameterf(GL_POINT_SIZE_MIN, 0);
    glPointParameterf(GL_POINT_SIZE_MAX, 64);
    /* Under a modelview translation the eye z decides: z_e = -2 .. -7 gives 24 / |z_e| =
     * 12, 8, 6, 4.8, 3.43 (rounded to 5 and 3). */
    glTranslatef(4.0f, 0.0f, -1.0f);
    column(1.6f, 24);
}

SCENE_MAIN(draw)
