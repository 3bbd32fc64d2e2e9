/* light_material_begin_end: glMaterial between glBegin and glEnd (spec 2.14.2: a vertex is
 * lit with the material current when it is specified). Rows of triangle strips whose
 * vertices change the diffuse or emission colour every few vertices, flat shaded (each
 * triangle shows its provoking vertex's material) on the left and smooth on the right; the
 * lower half replays the same strips from a display list, and one strip is long enough to be
 * drawn in several batches. */
#include "light_mesh.h"

static void strips(void) {
    for (int row = 0; row < 4; row++) {
        int n = row == 3 ? 1200 : 24;
        float y0 = -0.9f + row * 0.45f;
        GLenum pname = row % 2 ? GL_EMISSION : GL_DIFFUSE;
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i < n; i++) {
            if (i % 3 == 0) {
                const GLfloat c[] = {(i / 3 % 4) / 3.0f, (i / 3 % 3) / 2.0f, row / 3.0f, 1};
                glMaterialfv(GL_FRONT_AND_BACK, pname, c);
            }
            glVertex2f(-0.95f + 1.9f * i / (n - 1), y0 + (i % 2) * 0.35f);
        }
        glEnd();
        const GLfloat black[] = {0, 0, 0, 1}, grey[] = {0.5f, 0.5f, 0.5f, 1};
        glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, black);
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, grey);
    }
}

static void draw(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat none[] = {0, 0, 0, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, none);
    glNormal3f(0, 0, 1);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    strips();
    glEndList();
    for (int cell = 0; cell < 4; cell++) {
        scene_cell(cell % 2, cell / 2, 2, 2);
        glShadeModel(cell % 2 ? GL_SMOOTH : GL_FLAT);
        if (cell < 2)
            strips();
        else
            glCallList(list);
    }
    scene_check("draw");
}

SCENE_MAIN(draw)
