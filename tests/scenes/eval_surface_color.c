/* eval_surface_color: two-dimensional colour and texture-coordinate maps (spec 5.1).
 * Left: a flat patch whose colour comes from a 3x2 MAP2_COLOR_4 (glEvalMesh2 GL_FILL, 12x12
 * grid). Right: the texture coordinates of a MAP2_TEXTURE_COORD_2 (which wins over the also
 * enabled MAP2_TEXTURE_COORD_1) read back through feedback (GL_3D_COLOR_TEXTURE) from a
 * GL_POINT mesh and drawn, last, as points coloured (s, t, 0.5). Bottom: a display list that
 * holds its own glMap2 (control points copied at compile time) and a GL_LINE mesh, called
 * after the map was redefined; and a square in the current colour, set before the
 * evaluations, which they must not change (glColor4f: after a glColor3f, Mesa 22.3 loses the
 * current alpha around evaluator colour maps). */
#include "scene.h"

static GLfloat feedback[8192];

static void flat_patch(float x0, float y0, float x1, float y1) {
    const GLfloat p[] = {x0, y0, 0, x1, y0, 0, x0, y1, 0, x1, y1, 0};
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, p);
    glEnable(GL_MAP2_VERTEX_3);
}

static void draw(void) {
    scene_ortho(0, 256, 0, 256);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glColor4f(0.6f, 0.6f, 0.6f, 1);

    /* Colour map: 3 control points along u (red, green, blue) by 2 along v (dim, bright). */
    const GLfloat colors[2][3][4] = {
        {{0.6f, 0, 0, 1}, {0, 0.6f, 0, 1}, {0, 0, 0.6f, 1}},
        {{1, 0.5f, 0.5f, 1}, {0.5f, 1, 0.5f, 1}, {0.5f, 0.5f, 1, 1}},
    };
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 3, 0, 1, 12, 2, &colors[0][0][0]);
    glEnable(GL_MAP2_COLOR_4);
    flat_patch(8, 96, 120, 248);
    glMapGrid2f(12, 0, 1, 12, 0, 1);
    glEvalMesh2(GL_FILL, 0, 12, 0, 12);
    glDisable(GL_MAP2_COLOR_4);

    /* Texture coordinates through feedback: s = u^2-ish (order 3), t linear in v. */
    const GLfloat tc2[2][3][2] = {{{0, 0}, {0, 0}, {1, 0}}, {{0, 1}, {0, 1}, {1, 1}}};
    const GLfloat tc1[] = {0.9f};
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 2, 3, 0, 1, 6, 2, &tc2[0][0][0]);
    glMap2f(GL_MAP2_TEXTURE_COORD_1, 0, 1, 1, 1, 0, 1, 1, 1, tc1);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
    glEnable(GL_MAP2_TEXTURE_COORD_1);
    flat_patch(140, 100, 244, 244);
    glFeedbackBuffer(8192, GL_3D_COLOR_TEXTURE, feedback);
    glRenderMode(GL_FEEDBACK);
    glMapGrid2f(9, 0, 1, 9, 0, 1);
    glEvalMesh2(GL_POINT, 0, 9, 0, 9);
    int n = glRenderMode(GL_RENDER);
    glDisable(GL_MAP2_TEXTURE_COORD_2);
    glDisable(GL_MAP2_TEXTURE_COORD_1);
    glDisable(GL_MAP2_VERTEX_3);
    if (n <= 0) {
        fprintf(stderr, "eval_surface_color: feedback returned %d\n", n);
        exit(4);
    }
    /* A list with its own map: a yellow-to-white colour map and a flat patch. */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    const GLfloat listcol[] = {1, 1, 0, 1, 1, 1, 1, 1, 1, 1, 0, 1, 1, 1, 1, 1};
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 2, listcol);
    glEnable(GL_MAP2_COLOR_4);
    /* Grid lines through pixel centres: 10 columns 10 apart, 5 rows 16 apart. */
    flat_patch(140.5f, 8.5f, 240.5f, 88.5f);
    glMapGrid2f(10, 0, 1, 5, 0, 1);
    glEvalMesh2(GL_LINE, 0, 10, 0, 5);
    glEndList();
    /* Redefined after compilation: the list still uses its own. */
    const GLfloat black[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 2, black);
    glCallList(list);
    glDisable(GL_MAP2_COLOR_4);
    glDisable(GL_MAP2_VERTEX_3);

    /* The current colour is still the grey set before the evaluations. */
    glRectf(16, 16, 112, 80);

    /* The fed-back texture coordinates as colours. */
    glPointSize(6);
    glBegin(GL_POINTS);
    for (int i = 0; i + 11 < n; i += 12) {
        if (feedback[i] != GL_POINT_TOKEN) {
            fprintf(stderr, "eval_surface_color: token %g at %d\n", feedback[i], i);
            exit(4);
        }
        /* x, y, z, r, g, b, a, s, t, r, q */
        glColor3f(feedback[i + 8], feedback[i + 9], 0.5f);
        glVertex2f(feedback[i + 1], feedback[i + 2]);
    }
    glEnd();

    scene_check("eval_surface_color");
}

SCENE_MAIN(draw)
