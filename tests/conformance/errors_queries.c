/* Errors of the state queries (spec 6.1) and occlusion queries (4.1.6A, 6.1.12): glGet*,
 * glGetString, glGetLight, glGetMaterial, glGetTexEnv, glGetTexGen, glGetClipPlane,
 * glGetPointerv, glGetPolygonStipple, glGenQueries, glBeginQuery, glEndQuery, glGetQuery*,
 * and the server attribute stack glPushAttrib/glPopAttrib. */
#include "check.h"

int main(void) {
    check_start();
    GLint iv[16];
    GLfloat fv[16];
    GLdouble dv[16];
    GLboolean bv[16];
    GLubyte stipple[128];
    void *p;

    E("glGetIntegerv.bad_pname", glGetIntegerv(GL_TEXTURE_ENV, iv));
    E("glGetFloatv.bad_pname", glGetFloatv(0x1234, fv));
    E("glGetDoublev.bad_pname", glGetDoublev(GL_FOG_COORD, dv));
    E("glGetBooleanv.bad_pname", glGetBooleanv(GL_LINEAR, bv));
    BE("glGetIntegerv.in_begin", glGetIntegerv(GL_VIEWPORT, iv));
    BE("glGetFloatv.in_begin", glGetFloatv(GL_VIEWPORT, fv));
    BE("glGetDoublev.in_begin", glGetDoublev(GL_VIEWPORT, dv));
    BE("glGetBooleanv.in_begin", glGetBooleanv(GL_BLEND, bv));
    E("glGetString.bad_name", (void)glGetString(GL_TEXTURE_2D));
    printf("glGetString.bad_name_null %d\n", glGetString(GL_TEXTURE_2D) == NULL);
    check_clear_errors();
    BE("glGetString.in_begin", (void)glGetString(GL_VENDOR));
    E("glGetString.version_ok", (void)glGetString(GL_VERSION));

    E("glGetLight.bad_light", glGetLightfv(GL_LIGHT0 + 8, GL_AMBIENT, fv));
    E("glGetLight.bad_pname", glGetLightfv(GL_LIGHT0, GL_SHININESS, fv));
    BE("glGetLight.in_begin", glGetLightfv(GL_LIGHT0, GL_AMBIENT, fv));
    E("glGetMaterial.bad_face", glGetMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, fv));
    E("glGetMaterial.bad_pname", glGetMaterialfv(GL_FRONT, GL_SPOT_CUTOFF, fv));
    BE("glGetMaterial.in_begin", glGetMaterialfv(GL_FRONT, GL_AMBIENT, fv));
    E("glGetTexEnv.bad_target", glGetTexEnviv(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, iv));
    E("glGetTexEnv.bad_pname", glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_2D, iv));
    BE("glGetTexEnv.in_begin", glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, iv));
    E("glGetTexGen.bad_coord", glGetTexGeniv(GL_TEXTURE_2D, GL_TEXTURE_GEN_MODE, iv));
    E("glGetTexGen.bad_pname", glGetTexGeniv(GL_S, GL_TEXTURE_ENV_MODE, iv));
    BE("glGetTexGen.in_begin", glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, iv));
    {
        GLint planes = 0;
        glGetIntegerv(GL_MAX_CLIP_PLANES, &planes);
        E("glGetClipPlane.beyond_max", glGetClipPlane(GL_CLIP_PLANE0 + planes, dv));
        E("glGetClipPlane.bad_enum", glGetClipPlane(GL_LIGHT0, dv));
    }
    BE("glGetClipPlane.in_begin", glGetClipPlane(GL_CLIP_PLANE0, dv));
    E("glGetPointerv.bad_pname", glGetPointerv(GL_VERTEX_ARRAY, &p));
    E("glGetPointerv.ok", glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p));
    E("glGetPointerv.select", glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p));
    E("glGetPolygonStipple.ok", glGetPolygonStipple(stipple));
    BE("glGetPolygonStipple.in_begin", glGetPolygonStipple(stipple));
    E("glGetPixelMap.bad_map", glGetPixelMapfv(GL_TEXTURE_2D, fv));
    BE("glGetPixelMap.in_begin", glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, fv));
    {
        /* glGetError clears the flag */
        glEnable(0x1234);
        GLenum first = glGetError();
        printf("glGetError.first 0x%04x\n", first);
        printf("glGetError.cleared 0x%04x\n", glGetError());
        /* the first error is kept until queried */
        glEnable(0x1234);
        glLineWidth(-1);
        printf("glGetError.keeps_first 0x%04x\n", glGetError());
        check_clear_errors();
    }

    /* Occlusion queries */
    {
        GLuint q[2];
        GLuint u = 7;
        E("glGenQueries.negative", glGenQueries(-1, q));
        E("glGenQueries.ok", glGenQueries(2, q));
        BE("glGenQueries.in_begin", glGenQueries(1, q));
        E("glBeginQuery.bad_target", glBeginQuery(GL_TEXTURE_2D, q[0]));
        E("glBeginQuery.zero_id", glBeginQuery(GL_SAMPLES_PASSED, 0));
        E("glEndQuery.not_active", glEndQuery(GL_SAMPLES_PASSED));
        E("glEndQuery.bad_target", glEndQuery(GL_TEXTURE_2D));
        E("glBeginQuery.ok", glBeginQuery(GL_SAMPLES_PASSED, q[0]));
        E("glBeginQuery.already_active", glBeginQuery(GL_SAMPLES_PASSED, q[1]));
        E("glGetQueryObject.active", glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &u));
        E("glGetQueryiv.current", glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, iv));
        printf("glGetQueryiv.current_is_q0 %d\n", (GLuint)iv[0] == q[0]);
        BE("glBeginQuery.in_begin", glBeginQuery(GL_SAMPLES_PASSED, q[1]));
        BE("glEndQuery.in_begin", glEndQuery(GL_SAMPLES_PASSED));
        E("glEndQuery.ok", glEndQuery(GL_SAMPLES_PASSED));
        E("glGetQueryObject.result", glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &u));
        printf("glGetQueryObject.result_value %u\n", u);
        E("glGetQueryObject.available", glGetQueryObjectuiv(q[0], GL_QUERY_RESULT_AVAILABLE, &u));
        printf("glGetQueryObject.available_value %u\n", u);
        E("glGetQueryObject.bad_pname", glGetQueryObjectuiv(q[0], GL_CURRENT_QUERY, &u));
        E("glGetQueryObject.zero_id", glGetQueryObjectuiv(0, GL_QUERY_RESULT, &u));
        E("glGetQueryObject.unused_id", glGetQueryObjectiv(12345, GL_QUERY_RESULT, iv));
        E("glGetQueryObject.never_begun", glGetQueryObjectuiv(q[1], GL_QUERY_RESULT, &u));
        BE("glGetQueryObject.in_begin", glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &u));
        E("glGetQueryiv.bad_target", glGetQueryiv(GL_TEXTURE_2D, GL_QUERY_COUNTER_BITS, iv));
        E("glGetQueryiv.bad_pname", glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, iv));
        E("glGetQueryiv.counter_bits", glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, iv));
        printf("glGetQueryiv.counter_bits_at_least_32 %d\n", iv[0] >= 32);
        BE("glGetQueryiv.in_begin", glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, iv));
        printf("glIsQuery.generated %d\n", glIsQuery(q[0]));
        BE("glIsQuery.in_begin", (void)glIsQuery(q[0]));
        E("glDeleteQueries.negative", glDeleteQueries(-1, q));
        BE("glDeleteQueries.in_begin", glDeleteQueries(2, q));
        E("glDeleteQueries.ok", glDeleteQueries(2, q));
        printf("glIsQuery.deleted %d\n", glIsQuery(q[0]));
    }

    /* Server attribute stack */
    {
        GLint depth = 0;
        glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &depth);
        for (int i = 0; i < depth; i++)
            glPushAttrib(GL_ENABLE_BIT);
        E("glPushAttrib.overflow", glPushAttrib(GL_ENABLE_BIT));
        check_int("glPushAttrib.overflow_depth", GL_ATTRIB_STACK_DEPTH);
        for (int i = 0; i < depth; i++)
            glPopAttrib();
        E("glPopAttrib.underflow", glPopAttrib());
        check_int("glPopAttrib.underflow_depth", GL_ATTRIB_STACK_DEPTH);
        BE("glPushAttrib.in_begin", glPushAttrib(GL_ALL_ATTRIB_BITS));
        BE("glPopAttrib.in_begin", glPopAttrib());
        check_int("glPushAttrib.in_begin_depth", GL_ATTRIB_STACK_DEPTH);
        glPushAttrib(GL_COLOR_BUFFER_BIT);
        glEnable(GL_BLEND);
        glEnable(GL_LIGHTING);
        glPopAttrib();
        check_int("glPopAttrib.blend_restored", GL_BLEND);
        check_int("glPopAttrib.lighting_not_restored", GL_LIGHTING);
        glDisable(GL_LIGHTING);
    }
    return 0;
}
