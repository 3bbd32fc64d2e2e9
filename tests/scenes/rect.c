/* rect: glRect (spec 2.10) in its float, int, double and vector forms. A rectangle is the
 * polygon (x1,y1) (x2,y1) (x2,y2) (x1,y2), so reversing one pair of corners makes it clockwise:
 * with GL_CULL_FACE on, the clockwise ones (marked below) are culled, the others drawn. */
#include "scene.h"

static void draw(void) {
    glClearColor(0, 0, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    scene_ortho(0, 100, 0, 100);

    glColor3f(1, 0, 0);
    glRectf(5.3f, 5.2f, 30.7f, 30.1f);
    glColor3f(0, 1, 0);
    glRecti(60, 40, 35, 10); /* clockwise, drawn: culling is off */
    glColor3f(0, 0, 1);
    glRectd(95.5, 35.5, 65.25, 5.75); /* both reversed: counter-clockwise again */
    static const GLshort a[2] = {10, 45}, b[2] = {48, 70};
    glColor3f(1, 1, 0);
    glRectsv(a, b);

    glEnable(GL_CULL_FACE);
    glColor3f(1, 0, 1);
    glRectf(55.1f, 45.2f, 90.3f, 70.4f); /* drawn */
    glColor3f(1, 1, 1);
    glRectf(90.3f, 75.0f, 55.1f, 95.0f); /* clockwise: culled */
    glColor3f(0, 1, 1);
    glRectf(5.0f, 95.0f, 45.0f, 75.0f); /* clockwise: culled */
    glCullFace(GL_FRONT);
    glColor3f(1, 0.5f, 0);
    glRectf(12.0f, 92.0f, 38.0f, 78.0f); /* clockwise = back: drawn */
    glDisable(GL_CULL_FACE);

    /* A rect moved by the modelview matrix. */
    glTranslatef(50, 50, 0);
    glRotatef(30, 0, 0, 1);
    glColor3f(0.5f, 0.5f, 0.5f);
    glRectf(-4.1f, -4.3f, 4.2f, 4.4f);
}

SCENE_MAIN(draw)
