/* polygon_offset: glPolygonOffset (spec 3.5.5). Left: a sloped, depth-tested filled polygon
 * drawn with GL_POLYGON_OFFSET_FILL (factor 1, units 1) and then its outline in GL_LINE mode
 * without offset: the outline is visible everywhere (without the offset it would z-fight).
 * Right: three coplanar quads after a grey one, with GL_LESS: offset (0,-4) pulls the first in
 * front (drawn), offset (0,4) pushes the second behind (hidden), the third with offset
 * (-2,0) on a sloped plane is drawn. Bottom: GL_POLYGON_OFFSET_LINE and _POINT. */
#include "scene.h"

/* A quad whose z goes from z0 on its bottom edge to z1 on its top edge. */
static void slab(float x0, float x1, float y0, float y1, float z0, float z1) {
    scene_quad(x0, y0, x1, y1, z0, z0, z1, z1);
}

static void draw(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    glViewport(0, 64, 128, 192);
    scene_frustum(-0.6, 0.6, -0.9, 0.9, 1, 8);
    glTranslatef(0, 0, -3);
    glRotatef(-55, 1, 0, 0);
    glRotatef(20, 0, 0, 1);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1, 1);
    glColor3f(0.2f, 0.4f, 0.9f);
    for (int i = 0; i < 3; i++)
        slab(-1, 1, -1.5f + i, -0.6f + i, 0, 0);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1, 1, 1);
    for (int i = 0; i < 3; i++)
        slab(-1, 1, -1.5f + i, -0.6f + i, 0, 0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    glViewport(128, 64, 128, 192);
    scene_ortho(-1, 1, -1.5, 1.5);
    glColor3f(0.5f, 0.5f, 0.5f);
    slab(-0.9f, 0.9f, -1.4f, 1.4f, 0.1f, 0.1f);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0, -4);
    glColor3f(0, 1, 0);
    slab(-0.8f, -0.1f, 0.5f, 1.3f, 0.1f, 0.1f);
    glPolygonOffset(0, 4);
    glColor3f(1, 0, 0);
    slab(0.1f, 0.8f, 0.5f, 1.3f, 0.1f, 0.1f);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glColor3f(0.6f, 0.6f, 0.3f);
    slab(-0.9f, 0.9f, -1.4f, 0.3f, 0.6f, -0.4f); /* sloped, through the grey quad */
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-2, 0);
    glColor3f(1, 0.5f, 0);
    slab(-0.6f, 0.6f, -1.4f, 0.3f, 0.6f, -0.4f); /* same plane, pulled forward */
    glDisable(GL_POLYGON_OFFSET_FILL);

    glViewport(0, 0, 256, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4, 4, -1, 1, -1, 1);
    glColor3f(0.3f, 0.3f, 0.3f);
    slab(-3.9f, 3.9f, -0.9f, 0.9f, 0, 0);
    glPolygonOffset(0, -4);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glEnable(GL_POLYGON_OFFSET_POINT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1, 1, 0);
    slab(-3.5f, -0.5f, -0.6f, 0.6f, 0, 0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(3);
    glColor3f(0, 1, 1);
    slab(0.5f, 3.5f, -0.6f, 0.6f, 0, 0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glDisable(GL_POLYGON_OFFSET_POINT);
    glDisable(GL_DEPTH_TEST);
}

SCENE_MAIN(draw)
