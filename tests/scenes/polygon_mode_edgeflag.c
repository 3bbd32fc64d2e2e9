/* polygon_mode_edgeflag: glPolygonMode (spec 3.5.4) and edge flags (spec 2.6.2). Cells of a
 * 2x2 grid: (0) front GL_LINE, back GL_FILL: a CCW hexagon outlined, a CW triangle filled;
 * (1) GL_POINT for both faces with point size 4; (2) a quad made of two triangles drawn as
 * GL_LINE with the shared diagonal's edge flags off, and a glRect in line mode; (3) edge flags
 * in a polygon and in a vertex array (glEdgeFlagPointer) in GL_LINE mode, front GL_LINE and
 * back GL_POINT with culling of nothing. */
#include "scene.h"

static void hexagon(float cx, float cy, float r) {
    static const float u[6][2] = {{1, 0}, {0.5f, 0.87f}, {-0.5f, 0.87f},
                                  {-1, 0}, {-0.5f, -0.87f}, {0.5f, -0.87f}};
    glBegin(GL_POLYGON);
    for (int i = 0; i < 6; i++) {
        glColor3f(1, i / 5.0f, 0);
        glVertex2f(cx + r * u[i][0], cy + r * u[i][1]);
    }
    glEnd();
}

static void cw_triangle(void) {
    glBegin(GL_TRIANGLES);
    glColor3f(0, 0.6f, 1);
    glVertex2f(0.1f, -0.85f);
    glVertex2f(0.5f, -0.1f);
    glVertex2f(0.9f, -0.8f);
    glEnd();
}

static void draw(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    scene_cell(0, 0, 2, 2);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_FILL);
    hexagon(-0.4f, 0.35f, 0.45f);
    cw_triangle();

    scene_cell(1, 0, 2, 2);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(4);
    hexagon(-0.4f, 0.35f, 0.45f);
    cw_triangle();
    glPointSize(1);

    scene_cell(0, 1, 2, 2);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1);
    glVertex2f(-0.8f, -0.8f);
    glVertex2f(0.1f, -0.75f);
    glEdgeFlag(GL_FALSE);
    glVertex2f(0.05f, 0.1f); /* the edge from here back to the first vertex is hidden */
    glEdgeFlag(GL_TRUE);
    glColor3f(0, 1, 0);
    glVertex2f(-0.8f, -0.8f);
    glEdgeFlag(GL_FALSE);
    glVertex2f(0.05f, 0.1f);
    glEdgeFlag(GL_TRUE);
    glVertex2f(-0.75f, 0.05f);
    glEnd();
    glColor3f(1, 0, 1);
    glRectf(0.26f, 0.27f, 0.86f, 0.81f); /* edges off pixel boundaries: no ties */

    scene_cell(1, 1, 2, 2);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    glBegin(GL_POLYGON);
    glColor3f(1, 1, 0);
    glVertex2f(-0.9f, 0.1f);
    glEdgeFlag(GL_FALSE);
    glVertex2f(-0.1f, 0.15f);
    glEdgeFlag(GL_TRUE);
    glVertex2f(-0.2f, 0.9f);
    glVertex2f(-0.85f, 0.8f);
    glEnd();
    static const GLfloat verts[6][2] = {{0.1f, -0.9f}, {0.9f, -0.9f}, {0.5f, -0.1f},
                                        {0.1f, 0.1f},  {0.5f, 0.9f},  {0.9f, 0.1f}};
    static const GLboolean flags[6] = {GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE};
    glColor3f(0, 1, 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, verts);
    glEdgeFlagPointer(0, flags);
    glDrawArrays(GL_TRIANGLES, 0, 6); /* the second triangle is clockwise: points */
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

SCENE_MAIN(draw)
