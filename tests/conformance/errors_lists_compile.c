/* Display-list compilation of commands with errors (spec 5.4): in GL_COMPILE mode a command is
 * stored without being executed, so neither its error nor its effect appears until the list
 * is called; then it raises the same error as executed immediately. */
#include "check.h"

#define LISTED(name, stmt)                                                              \
    do {                                                                                \
        check_clear_errors();                                                           \
        glNewList(list, GL_COMPILE);                                                    \
        stmt;                                                                           \
        printf("%s.compile 0x%04x\n", name, glGetError());                              \
        glEndList();                                                                    \
        glCallList(list);                                                               \
        printf("%s.call 0x%04x\n", name, glGetError());                                 \
        list++;                                                                         \
    } while (0)

int main(void) {
    check_start();
    GLuint list = 100;
    static const GLdouble eq[4] = {0, 1, 0, 0};
    static GLubyte px[16];

    LISTED("glEnable.bad_cap", glEnable(0x1234));
    LISTED("glBlendFunc.bad_dst", glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE));
    LISTED("glLineWidth.zero", glLineWidth(0));
    LISTED("glPointSize.negative", glPointSize(-1));
    LISTED("glMatrixMode.bad", glMatrixMode(GL_TEXTURE_2D));
    LISTED("glPopMatrix.underflow", glPopMatrix());
    LISTED("glClipPlane.bad_plane", glClipPlane(GL_LIGHT0, eq));
    LISTED("glLightf.bad_pname", glLightf(GL_LIGHT0, GL_SHININESS, 1));
    LISTED("glMaterialf.bad_value", glMaterialf(GL_FRONT, GL_SHININESS, 200));
    LISTED("glTexParameteri.bad_value", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT));
    LISTED("glTexEnvi.bad_mode", glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LESS));
    LISTED("glTexImage2D.negative_width", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    LISTED("glDrawPixels.bad_format", glDrawPixels(1, 1, GL_TEXTURE_2D, GL_UNSIGNED_BYTE, px));
    LISTED("glCopyPixels.bad_type", glCopyPixels(0, 0, 1, 1, GL_RGBA));
    LISTED("glBitmap.negative", glBitmap(-1, 1, 0, 0, 0, 0, px));
    LISTED("glScissor.negative", glScissor(0, 0, -1, -1));
    LISTED("glViewport.negative", glViewport(0, 0, -1, 1));
    LISTED("glStencilOp.bad", glStencilOp(GL_LESS, GL_KEEP, GL_KEEP));
    LISTED("glDepthFunc.bad", glDepthFunc(GL_ZERO));
    LISTED("glFogi.bad_mode", glFogi(GL_FOG_MODE, GL_LESS));
    LISTED("glHint.bad", glHint(GL_FOG_HINT, GL_FOG));
    LISTED("glAccum.bad_op", glAccum(0x1234, 1));
    LISTED("glEvalMesh1.bad_mode", glEvalMesh1(GL_FILL, 0, 1));
    LISTED("glMapGrid1f.zero", glMapGrid1f(0, 0, 1));
    LISTED("glPushAttrib_pop_underflow", glPopAttrib());
    LISTED("glEnd.without_begin", glEnd());
    LISTED("glBindTexture.bad_target", glBindTexture(GL_TEXTURE_ENV, 1));
    LISTED("glActiveTexture.bad", glActiveTexture(GL_TEXTURE_2D));
    LISTED("glBeginQuery.zero_id", glBeginQuery(GL_SAMPLES_PASSED, 0));
    LISTED("glCallLists.bad_type", glCallLists(1, GL_DOUBLE, px));
    LISTED("glRasterPos_ok", glRasterPos2i(3, 3));
    LISTED("glNewList.inside_list", glNewList(1, GL_COMPILE));

    /* compiled commands do not change state in GL_COMPILE */
    glNewList(list, GL_COMPILE);
    glLineWidth(4);
    glEnable(GL_BLEND);
    glTranslatef(1, 2, 3);
    glEndList();
    check_float("glNewList.compile_line_width", GL_LINE_WIDTH);
    check_int("glNewList.compile_blend", GL_BLEND);
    {
        GLfloat m[16];
        glGetFloatv(GL_MODELVIEW_MATRIX, m);
        printf("glNewList.compile_matrix %g %g %g\n", m[12], m[13], m[14]);
    }
    glCallList(list);
    check_float("glCallList.line_width", GL_LINE_WIDTH);
    check_int("glCallList.blend", GL_BLEND);
    list++;
    /* GL_COMPILE_AND_EXECUTE does both */
    glLineWidth(1);
    glNewList(list, GL_COMPILE_AND_EXECUTE);
    glLineWidth(3);
    glEndList();
    check_float("glNewList.compile_and_execute_line_width", GL_LINE_WIDTH);
    /* a list replaced by a new one */
    glNewList(list, GL_COMPILE);
    glLineWidth(5);
    glEndList();
    glCallList(list);
    check_float("glNewList.replaced_list", GL_LINE_WIDTH);
    /* glListBase and glCallLists offsets */
    glListBase(list - 1);
    {
        GLubyte off[2] = {1, 0};
        glLineWidth(1);
        E("glCallLists.with_base", glCallLists(1, GL_UNSIGNED_BYTE, off));
        check_float("glCallLists.with_base_width", GL_LINE_WIDTH);
    }
    glListBase(0);
    return 0;
}
