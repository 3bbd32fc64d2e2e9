/* quads_split: smooth-shaded GL_QUADS with a different colour at each corner, whose inner
 * colours depend on the diagonal a quad is split along (spec 2.6.1 leaves the split to the
 * implementation). Mesa's llvmpipe splits along q0-q2 (the fan q0 q1 q2, q0 q2 q3) in a draw
 * whose vertices all lie inside the clip volume, and along q1-q3 (q0 q1 q3, q1 q2 q3) in an
 * indexed draw, a display list, or a draw with any vertex outside it, even for that draw's
 * unclipped quads; softgl follows it. Also a quad strip and a polygon crossing the window edge. */
#include "scene.h"

static const float corner_c[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}};

/* A skewed quad with corners at (x, y) + the offsets, corner colours as above. */
static void quad(float x, float y) {
    static const float dx[4] = {0, 0.7f, 0.62f, 0.05f}, dy[4] = {0, 0.04f, 0.6f, 0.5f};
    for (int k = 0; k < 4; k++) {
        glColor3fv(corner_c[k]);
        glVertex2f(x + dx[k], y + dy[k]);
    }
}

static void draw(void) {
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    scene_ortho(-1, 1, -1, 1);
    glShadeModel(GL_SMOOTH);

    /* Bottom left: one draw, every vertex inside. */
    glBegin(GL_QUADS);
    quad(-0.95f, -0.95f);
    glEnd();

    /* Bottom right: one draw whose second quad crosses the right edge. */
    glBegin(GL_QUADS);
    quad(0.05f, -0.95f);
    quad(0.6f, -0.3f);
    glEnd();

    /* Top left: vertex arrays, DrawArrays (all inside) then DrawElements (all inside). */
    static float v[8][2], c[8][3];
    static const GLuint idx[4] = {4, 5, 6, 7};
    for (int k = 0; k < 4; k++) {
        static const float dx[4] = {0, 0.4f, 0.36f, 0.03f}, dy[4] = {0, 0.03f, 0.42f, 0.35f};
        v[k][0] = -0.95f + dx[k];
        v[k][1] = 0.05f + dy[k];
        v[k + 4][0] = -0.5f + dx[k];
        v[k + 4][1] = 0.5f + dy[k];
        memcpy(c[k], corner_c[k], sizeof c[k]);
        memcpy(c[k + 4], corner_c[3 - k], sizeof c[k]);
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glColorPointer(3, GL_FLOAT, 0, c);
    glDrawArrays(GL_QUADS, 0, 4);
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_INT, idx);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);

    /* Top left, middle: a display list of one quad, all inside (Mesa draws compiled quads
     * as indexed triangles: split along q1-q3). */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBegin(GL_QUADS);
    for (int k = 0; k < 4; k++) {
        static const float lx[4] = {-0.48f, -0.08f, -0.1f, -0.45f}, ly[4] = {0.05f, 0.08f, 0.44f, 0.4f};
        glColor3fv(corner_c[k]);
        glVertex2f(lx[k], ly[k]);
    }
    glEnd();
    glEndList();
    glCallList(list);

    /* Top right: a quad strip and a polygon, both crossing the top edge. */
    glBegin(GL_QUAD_STRIP);
    for (int k = 0; k < 4; k++) {
        glColor3fv(corner_c[k]);
        glVertex2f(0.05f + 0.15f * k, 0.1f + 0.02f * k);
        glColor3fv(corner_c[3 - k]);
        glVertex2f(0.1f + 0.15f * k, 1.1f - 0.1f * k);
    }
    glEnd();
    glBegin(GL_POLYGON);
    glColor3f(1, 0, 0);
    glVertex2f(0.6f, 0.2f);
    glColor3f(0, 1, 0);
    glVertex2f(0.95f, 0.3f);
    glColor3f(0, 0, 1);
    glVertex2f(0.9f, 1.2f);
    glColor3f(1, 1, 1);
    glVertex2f(0.7f, 1.05f);
    glColor3f(1, 0, 1);
    glVertex2f(0.55f, 0.6f);
    glEnd();
}

SCENE_MAIN(draw)
