/* eval_curve: one-dimensional evaluators (spec 5.1). Bézier curves of orders 2, 3, 4 and 6
 * drawn as line strips and points: glEvalMesh1 GL_LINE and GL_POINT on glMapGrid1 grids,
 * glBegin/glEvalCoord1f loops, glEvalPoint1, a colour map (MAP1_COLOR_4), a rational map
 * (MAP1_VERTEX_4 giving an exact quarter circle) defined with glMap1d and a stride larger
 * than a control point, and a domain other than [0, 1]. The control points are drawn as
 * grey points. */
#include "scene.h"

static void control_points(const GLfloat *p, int n, int k) {
    glColor3f(0.5f, 0.5f, 0.5f);
    glPointSize(3);
    glBegin(GL_POINTS);
    for (int i = 0; i < n; i++)
        glVertex2f(p[i * k], p[i * k + 1]);
    glEnd();
}

static void draw(void) {
    scene_ortho(0, 256, 0, 256);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    /* Order 2: a straight line, EvalMesh1 GL_LINE on 4 segments. */
    static const GLfloat line[] = {16, 16, 0, 120, 40, 0};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, line);
    glEnable(GL_MAP1_VERTEX_3);
    glColor3f(1, 0.2f, 0.2f);
    glMapGrid1f(4, 0, 1);
    glEvalMesh1(GL_LINE, 0, 4);

    /* Order 3 over the domain [-1, 3], as a glBegin/glEvalCoord1f line strip. */
    static const GLfloat quad[] = {140, 20, 190, 120, 240, 24};
    static const GLfloat quad3[] = {140, 20, 0, 190, 120, 0, 240, 24, 0};
    glMap1f(GL_MAP1_VERTEX_3, -1, 3, 3, 3, quad3);
    glColor3f(0.2f, 1, 0.2f);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= 20; i++)
        glEvalCoord1f(-1 + 4 * i / 20.0f);
    glEnd();
    control_points(quad, 3, 2);

    /* Order 4 with a colour map, yellow to cyan through magenta: a 30-segment strip, then
     * glEvalMesh1 GL_POINT on 6 segments. */
    static const GLfloat cubic[] = {20, 60, 0, 60, 200, 0, 110, 40, 0, 140, 150, 0};
    static const GLfloat colors[] = {1, 1, 0, 1, 1, 0, 1, 1, 1, 0, 1, 1, 0, 1, 1, 1};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, cubic);
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 4, colors);
    glEnable(GL_MAP1_COLOR_4);
    glMapGrid1f(30, 0, 1);
    glEvalMesh1(GL_LINE, 0, 30);
    glPointSize(5);
    glMapGrid1f(6, 0, 1);
    glEvalMesh1(GL_POINT, 0, 6);
    glDisable(GL_MAP1_COLOR_4);
    GLfloat cubic2d[8];
    for (int i = 0; i < 4; i++) {
        cubic2d[2 * i] = cubic[3 * i];
        cubic2d[2 * i + 1] = cubic[3 * i + 1];
    }
    control_points(cubic2d, 4, 2);

    /* Order 3 rational: the quarter circle of radius 80 around (160, 140), as
     * (x, y, 0, w) with weights 1, 1/sqrt(2), 1, given as doubles with stride 6 and over the
     * domain [2, 5]; MAP1_VERTEX_4 wins over the enabled MAP1_VERTEX_3. */
    const double h = 0.70710678118654752;
    const double arc[] = {240, 140, 0, 1, -7, -7, 240 * h, 220 * h, 0, h, -7, -7, 160, 220, 0, 1, -7, -7};
    glMap1d(GL_MAP1_VERTEX_4, 2, 5, 6, 3, arc);
    glEnable(GL_MAP1_VERTEX_4);
    glColor3f(0.3f, 0.5f, 1);
    glMapGrid1d(24, 2, 5);
    glEvalMesh1(GL_LINE, 0, 24);
    /* glEvalPoint1 on a coarser grid, beyond its ends too (positions -1 and 5 of 4). */
    glColor3f(1, 1, 1);
    glPointSize(4);
    glMapGrid1f(4, 2.75f, 4.25f);
    glBegin(GL_POINTS);
    for (int i = -1; i <= 5; i++)
        glEvalPoint1(i);
    glEnd();
    glDisable(GL_MAP1_VERTEX_4);

    /* Order 6 (degree 5): a wave along the bottom. */
    static const GLfloat wave[] = {16, 190, 0, 56, 250, 0, 96, 130, 0, 136, 250, 0, 176, 130, 0, 240, 200, 0};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 6, wave);
    glColor3f(1, 0.6f, 0.1f);
    glMapGrid1f(40, 0, 1);
    glEvalMesh1(GL_LINE, 0, 40);
    GLfloat wave2d[12];
    for (int i = 0; i < 6; i++) {
        wave2d[2 * i] = wave[3 * i];
        wave2d[2 * i + 1] = wave[3 * i + 1];
    }
    control_points(wave2d, 6, 2);
    scene_check("eval_curve");
}

SCENE_MAIN(draw)
