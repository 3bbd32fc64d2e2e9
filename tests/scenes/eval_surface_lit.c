/* eval_surface_lit: a lit bicubic Bézier patch (spec 5.1, 2.14.1). glMap2f MAP2_VERTEX_3
 * with 4x4 control points, GL_AUTO_NORMAL giving the normals, glEvalMesh2 GL_FILL on a 40x40
 * grid, one directional light with ambient, diffuse and specular terms, two-sided lighting,
 * smooth shading, depth test, seen in perspective. A second, rational patch (MAP2_VERTEX_4,
 * uneven weights) is drawn in wireframe (GL_LINE mesh) with lighting off.
 *
 * The grid is fine on purpose: spec 5.1 makes EvalMesh2 GL_FILL a sequence of QUAD_STRIPs,
 * and inside a polygon of more than three vertices the interpolation is only required to be
 * a convex combination (spec 3.5.1). Mesa draws the mesh as triangle strips (diagonal v1-v2
 * of each quad) while its own GL_QUAD_STRIP, like softgl's, splits the other way; on a 20x20
 * grid that moves 2.8% of the pixels by more than 2 levels, on 40x40 0.3%. */
#include "scene.h"

static void draw(void) {
    scene_frustum(-1, 1, -1, 1, 2, 12);
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);

    GLfloat pts[4][4][3];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            pts[i][j][0] = -1.5f + i;
            pts[i][j][1] = -1.5f + j;
            pts[i][j][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 1.6f : -0.4f;
        }
    pts[0][3][2] = 1.0f;
    pts[3][0][2] = -1.0f;
    /* u runs along the first index: ustride 12, vstride 3. */
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 4, 0, 1, 3, 4, &pts[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    /* In eye coordinates (identity modelview): from the upper right, in front. */
    const GLfloat pos[] = {1, 1.5f, 2, 0};
    const GLfloat amb[] = {0.1f, 0.1f, 0.1f, 1};
    const GLfloat white[] = {1, 1, 1, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    const GLfloat diffuse[] = {0.9f, 0.6f, 0.2f, 1};
    const GLfloat spec[] = {0.5f, 0.5f, 0.5f, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    /* EvalMesh2's quad strips run v first, then u: clockwise seen from the side the
     * automatic normal du x dv points to, so that side is the front only with GL_CW. */
    glFrontFace(GL_CW);

    glTranslatef(0, -0.3f, -6);
    glRotatef(-60, 1, 0, 0);
    glRotatef(25, 0, 0, 1);

    glMapGrid2f(40, 0, 1, 40, 0, 1);
    glEvalMesh2(GL_FILL, 0, 40, 0, 40);

    /* The rational patch: a bilinear sheet above the surface with weights 1, 2, 2, 1. */
    glDisable(GL_LIGHTING);
    const GLfloat w[4] = {1, 2, 2, 1};
    const GLfloat corner[4][3] = {{-1.2f, -1.2f, 1.3f}, {1.2f, -1.2f, 1.3f}, {-1.2f, 1.2f, 1.9f}, {1.2f, 1.2f, 1.1f}};
    GLfloat rat[4][4];
    for (int k = 0; k < 4; k++) {
        for (int c = 0; c < 3; c++)
            rat[k][c] = corner[k][c] * w[k];
        rat[k][3] = w[k];
    }
    /* corner k = 2 j + i: ustride 4, vstride 8. */
    glMap2f(GL_MAP2_VERTEX_4, -1, 1, 4, 2, -1, 1, 8, 2, &rat[0][0]);
    glEnable(GL_MAP2_VERTEX_4);
    glColor3f(0.4f, 0.9f, 1);
    glMapGrid2f(8, -1, 1, 8, -1, 1);
    glEvalMesh2(GL_LINE, 0, 8, 0, 8);
    scene_check("eval_surface_lit");
}

SCENE_MAIN(draw)
