/* display_lists: display lists (spec 5.4). A list with a triangle; a list that calls it
 * three times under transforms inside glPushMatrix/glPopMatrix (nesting); GL_COMPILE_AND_EXECUTE
 * (drawn once while compiled, and once more when called); glCallLists with glListBase and
 * GL_UNSIGNED_BYTE / GL_SHORT offsets; state changes in a list (glColor, glShadeModel) that
 * persist after the call; calling a list that does not exist does nothing; glDeleteLists. */
#include "scene.h"

static void draw(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    scene_ortho(0, 8, 0, 8);

    GLuint base = glGenLists(6);
    glNewList(base, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(0.1f, 0.1f);
    glColor3f(0, 1, 0);
    glVertex2f(0.9f, 0.15f);
    glColor3f(0, 0, 1);
    glVertex2f(0.45f, 0.9f);
    glEnd();
    glEndList();

    glNewList(base + 1, GL_COMPILE);
    for (int i = 0; i < 3; i++) {
        glPushMatrix();
        glTranslatef(1.1f * i, 0, 0);
        glScalef(1, 1 + 0.5f * i, 1);
        glCallList(base);
        glPopMatrix();
    }
    glEndList();

    /* Rows from the bottom: 0 the plain list; 1 the nested list. */
    glCallList(base);
    glTranslatef(0, 1.2f, 0);
    glCallList(base + 1);

    /* Row 3: compile-and-execute draws now (at x=0), the call draws it again at x=4. */
    glLoadIdentity();
    glTranslatef(0, 3.5f, 0);
    glNewList(base + 2, GL_COMPILE_AND_EXECUTE);
    glShadeModel(GL_FLAT);
    glColor3f(1, 1, 0);
    glRectf(0.2f, 0.2f, 3.4f, 0.9f);
    glEndList();
    glTranslatef(4, 0, 0);
    glCallList(base + 2);

    /* The list left GL_FLAT and yellow behind: this triangle is flat yellow-then-last-colour. */
    glLoadIdentity();
    glTranslatef(0, 4.6f, 0);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.2f, 0.1f);
    glVertex2f(1.8f, 0.2f);
    glColor3f(0, 1, 1);
    glVertex2f(1.0f, 0.9f);
    glEnd();
    glShadeModel(GL_SMOOTH);

    /* Row 5: glCallLists with a base, byte offsets (0 and 2 are lists, 9 is not) and shorts. */
    glNewList(base + 3, GL_COMPILE);
    glTranslatef(1.3f, 0, 0);
    glEndList();
    glLoadIdentity();
    glTranslatef(0, 5.8f, 0);
    glListBase(base);
    static const GLubyte ubytes[6] = {0, 3, 9, 3, 0, 3};
    glCallLists(6, GL_UNSIGNED_BYTE, ubytes);
    static const GLshort shorts[2] = {0, 3};
    glCallLists(2, GL_SHORT, shorts);
    glListBase(0);

    /* Row 7: a deleted list draws nothing; a list holding a list call made before its target
     * existed draws the target as it is when called. */
    glDeleteLists(base + 1, 1);
    glLoadIdentity();
    glTranslatef(0, 7, 0);
    glCallList(base + 1);
    glNewList(base + 4, GL_COMPILE);
    glCallList(base + 5);
    glEndList();
    glNewList(base + 5, GL_COMPILE);
    glColor3f(1, 0, 1);
    glRectf(4.2f, 0.1f, 7.8f, 0.8f);
    glEndList();
    glCallList(base + 4);
}

SCENE_MAIN(draw)
