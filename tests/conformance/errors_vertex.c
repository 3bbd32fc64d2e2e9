/* Errors of glBegin/glEnd (spec 2.6.1) and the commands allowed between them, matrices
 * (2.11.2), raster position (2.13), rectangles (2.9) and evaluators (5.1), as their man pages
 * list them. */
#include "check.h"

int main(void) {
    check_start();
    static const GLfloat m16[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    static const GLfloat ctrl[4 * 4 * 4] = {0};

    /* Begin / End */
    E("glBegin.bad_mode", glBegin(GL_POLYGON + 1));
    check_clear_errors();
    E("glEnd.without_begin", glEnd());
    check_clear_errors();
    glBegin(GL_TRIANGLES);
    glBegin(GL_TRIANGLES);
    glEnd();
    printf("glBegin.nested 0x%04x\n", glGetError());
    E("glEnd.after_nested", glEnd());
    E("glBegin.bad_enum", glBegin(0x1234));
    E("glBegin.quads_ok", (glBegin(GL_QUADS), glEnd()));
    E("glBegin.polygon_ok", (glBegin(GL_POLYGON), glEnd()));
    /* glGetError itself is not allowed between Begin and End */
    check_clear_errors();
    glBegin(GL_POINTS);
    {
        GLenum inside = glGetError();
        glEnd();
        printf("glGetError.in_begin_returns 0x%04x\n", inside);
        printf("glGetError.in_begin_after 0x%04x\n", glGetError());
    }

    /* Commands allowed between Begin and End raise nothing */
    BE("glVertex.in_begin_ok", glVertex3f(0, 0, 0));
    BE("glColor.in_begin_ok", glColor4f(1, 0, 0, 1));
    BE("glSecondaryColor.in_begin_ok", glSecondaryColor3f(0, 1, 0));
    BE("glIndex.in_begin_ok", glIndexi(1));
    BE("glNormal.in_begin_ok", glNormal3f(0, 0, 1));
    BE("glFogCoord.in_begin_ok", glFogCoordf(1));
    BE("glTexCoord.in_begin_ok", glTexCoord2f(0, 0));
    BE("glMultiTexCoord.in_begin_ok", glMultiTexCoord2f(GL_TEXTURE1, 0, 0));
    BE("glEdgeFlag.in_begin_ok", glEdgeFlag(GL_FALSE));
    BE("glEvalCoord.in_begin_ok", glEvalCoord1f(0.5f));
    BE("glEvalPoint.in_begin_ok", glEvalPoint1(0));
    BE("glMaterial.in_begin_ok", glMaterialf(GL_FRONT, GL_SHININESS, 1));
    glColor4f(1, 1, 1, 1);
    glEdgeFlag(GL_TRUE);

    /* Matrices */
    E("glMatrixMode.bad_mode", glMatrixMode(GL_TEXTURE_2D));
    check_int("glMatrixMode.unchanged", GL_MATRIX_MODE);
    BE("glMatrixMode.in_begin", glMatrixMode(GL_PROJECTION));
    BE("glLoadIdentity.in_begin", glLoadIdentity());
    BE("glLoadMatrix.in_begin", glLoadMatrixf(m16));
    BE("glMultMatrix.in_begin", glMultMatrixf(m16));
    BE("glLoadTransposeMatrix.in_begin", glLoadTransposeMatrixf(m16));
    BE("glMultTransposeMatrix.in_begin", glMultTransposeMatrixf(m16));
    BE("glRotate.in_begin", glRotatef(30, 0, 0, 1));
    BE("glScale.in_begin", glScalef(2, 2, 2));
    BE("glTranslate.in_begin", glTranslatef(1, 1, 1));
    BE("glFrustum.in_begin", glFrustum(-1, 1, -1, 1, 1, 10));
    BE("glOrtho.in_begin", glOrtho(-1, 1, -1, 1, 1, 10));
    BE("glPushMatrix.in_begin", glPushMatrix());
    BE("glPopMatrix.in_begin", glPopMatrix());
    check_int("glPushMatrix.depth_unchanged", GL_MODELVIEW_STACK_DEPTH);
    {
        GLfloat m[16];
        glGetFloatv(GL_MODELVIEW_MATRIX, m);
        printf("glRotate.matrix_unchanged %g %g %g %g\n", m[0], m[1], m[12], m[15]);
    }
    E("glFrustum.near_zero", glFrustum(-1, 1, -1, 1, 0, 10));
    E("glFrustum.near_negative", glFrustum(-1, 1, -1, 1, -1, 10));
    E("glFrustum.far_negative", glFrustum(-1, 1, -1, 1, 1, -10));
    E("glFrustum.left_eq_right", glFrustum(1, 1, -1, 1, 1, 10));
    E("glFrustum.bottom_eq_top", glFrustum(-1, 1, 2, 2, 1, 10));
    E("glFrustum.near_eq_far", glFrustum(-1, 1, -1, 1, 5, 5));
    E("glOrtho.left_eq_right", glOrtho(1, 1, -1, 1, 1, 10));
    E("glOrtho.bottom_eq_top", glOrtho(-1, 1, 0, 0, 1, 10));
    E("glOrtho.near_eq_far", glOrtho(-1, 1, -1, 1, 3, 3));
    E("glOrtho.negative_near_ok", glOrtho(-1, 1, -1, 1, -3, 3));
    glLoadIdentity();
    {
        GLint depth = 0;
        glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &depth);
        for (int i = 1; i < depth; i++)
            glPushMatrix();
        E("glPushMatrix.overflow", glPushMatrix());
        check_int("glPushMatrix.overflow_depth", GL_MODELVIEW_STACK_DEPTH);
        for (int i = 1; i < depth; i++)
            glPopMatrix();
        E("glPopMatrix.underflow", glPopMatrix());
        check_int("glPopMatrix.underflow_depth", GL_MODELVIEW_STACK_DEPTH);
        glMatrixMode(GL_PROJECTION);
        glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &depth);
        for (int i = 1; i < depth; i++)
            glPushMatrix();
        E("glPushMatrix.projection_overflow", glPushMatrix());
        for (int i = 1; i < depth; i++)
            glPopMatrix();
        E("glPopMatrix.projection_underflow", glPopMatrix());
        glMatrixMode(GL_TEXTURE);
        glGetIntegerv(GL_MAX_TEXTURE_STACK_DEPTH, &depth);
        for (int i = 1; i < depth; i++)
            glPushMatrix();
        E("glPushMatrix.texture_overflow", glPushMatrix());
        for (int i = 1; i < depth; i++)
            glPopMatrix();
        E("glPopMatrix.texture_underflow", glPopMatrix());
        glMatrixMode(GL_COLOR);
        printf("glMatrixMode.color 0x%04x\n", glGetError());
        glMatrixMode(GL_MODELVIEW);
    }

    /* Rect / RasterPos / WindowPos */
    BE("glRect.in_begin", glRectf(0, 0, 1, 1));
    BE("glRasterPos.in_begin", glRasterPos2f(0, 0));
    BE("glWindowPos.in_begin", glWindowPos2f(0, 0));
    E("glRasterPos.ok", glRasterPos4f(0, 0, 0, 1));
    E("glWindowPos.ok", glWindowPos3f(5, 5, 0.5f));
    {
        GLint p[4];
        glGetIntegerv(GL_CURRENT_RASTER_POSITION, p);
        printf("glWindowPos.position %d %d\n", p[0], p[1]);
    }

    /* Evaluators */
    E("glMap1.bad_target", glMap1f(GL_TEXTURE_2D, 0, 1, 3, 2, ctrl));
    E("glMap1.u1_eq_u2", glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 2, ctrl));
    E("glMap1.stride_small", glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 2, ctrl));
    E("glMap1.order_zero", glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, ctrl));
    {
        GLint order = 0;
        glGetIntegerv(GL_MAX_EVAL_ORDER, &order);
        E("glMap1.order_too_big", glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, order + 1, ctrl));
        E("glMap2.vorder_too_big", glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, order + 1, ctrl));
    }
    BE("glMap1.in_begin", glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, ctrl));
    E("glMap1.ok", glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, 2, ctrl));
    E("glMap2.bad_target", glMap2f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, ctrl));
    E("glMap2.u1_eq_u2", glMap2f(GL_MAP2_VERTEX_3, 1, 1, 3, 2, 0, 1, 6, 2, ctrl));
    E("glMap2.v1_eq_v2", glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 1, 1, 6, 2, ctrl));
    E("glMap2.ustride_small", glMap2f(GL_MAP2_VERTEX_3, 0, 1, 2, 2, 0, 1, 6, 2, ctrl));
    E("glMap2.vstride_small", glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 1, 2, ctrl));
    E("glMap2.uorder_zero", glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 0, 0, 1, 6, 2, ctrl));
    E("glMap2.vorder_zero", glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 0, ctrl));
    BE("glMap2.in_begin", glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, ctrl));
    E("glMapGrid1.zero", glMapGrid1f(0, 0, 1));
    E("glMapGrid1.negative", glMapGrid1f(-1, 0, 1));
    E("glMapGrid2.un_zero", glMapGrid2f(0, 0, 1, 4, 0, 1));
    E("glMapGrid2.vn_zero", glMapGrid2f(4, 0, 1, 0, 0, 1));
    BE("glMapGrid.in_begin", glMapGrid1f(4, 0, 1));
    check_int("glMapGrid.un_unchanged", GL_MAP1_GRID_SEGMENTS);
    E("glEvalMesh1.bad_mode", glEvalMesh1(GL_FILL, 0, 1));
    E("glEvalMesh1.ok", glEvalMesh1(GL_LINE, 0, 1));
    E("glEvalMesh2.bad_mode", glEvalMesh2(GL_LINE_STRIP, 0, 1, 0, 1));
    E("glEvalMesh2.ok", glEvalMesh2(GL_FILL, 0, 1, 0, 1));
    BE("glEvalMesh1.in_begin", glEvalMesh1(GL_POINT, 0, 1));
    BE("glEvalMesh2.in_begin", glEvalMesh2(GL_POINT, 0, 1, 0, 1));
    {
        GLfloat v[16];
        GLint iv[4];
        E("glGetMap.bad_target", glGetMapfv(GL_TEXTURE_2D, GL_COEFF, v));
        E("glGetMap.bad_query", glGetMapfv(GL_MAP1_VERTEX_4, GL_TEXTURE_2D, v));
        E("glGetMap.order", glGetMapiv(GL_MAP1_VERTEX_4, GL_ORDER, iv));
        printf("glGetMap.order_value %d\n", iv[0]);
        E("glGetMap.domain", glGetMapfv(GL_MAP1_VERTEX_4, GL_DOMAIN, v));
        printf("glGetMap.domain_value %g %g\n", v[0], v[1]);
        BE("glGetMap.in_begin", glGetMapiv(GL_MAP1_VERTEX_4, GL_ORDER, iv));
    }
    return 0;
}
