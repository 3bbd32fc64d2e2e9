/* Errors of the GL 1.5 state-setting commands (spec 2.5, 2.11-2.14, 3.3-3.6, 4.1-4.2, 5.x, 6.1.3)
 * as their man pages list them, and the GL_INVALID_OPERATION every one of them raises between
 * glBegin and glEnd. */
#include "check.h"

int main(void) {
    check_start();
    static const GLfloat f4[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    static const GLint i4[4] = {0, 0, 0, 1};
    static const GLdouble eq[4] = {1, 0, 0, 0};
    GLubyte stipple[128] = {0};

    /* Enable / Disable / IsEnabled */
    E("glEnable.bad_cap", glEnable(GL_TEXTURE_ENV));
    E("glDisable.bad_cap", glDisable(0x1234));
    E("glIsEnabled.bad_cap", (void)glIsEnabled(GL_TEXTURE_ENV));
    E("glEnable.ok", glEnable(GL_LIGHT7));
    E("glEnable.light8", glEnable(GL_LIGHT0 + 8));
    E("glEnable.vertex_array", glEnable(GL_VERTEX_ARRAY));
    BE("glEnable.in_begin", glEnable(GL_BLEND));
    BE("glDisable.in_begin", glDisable(GL_BLEND));
    BE("glIsEnabled.in_begin", (void)glIsEnabled(GL_BLEND));
    glDisable(GL_LIGHT7);
    check_int("glEnable.blend_unchanged", GL_BLEND);

    /* AlphaFunc */
    E("glAlphaFunc.bad_func", glAlphaFunc(GL_ADD, 0.5f));
    BE("glAlphaFunc.in_begin", glAlphaFunc(GL_LESS, 0.5f));
    check_int("glAlphaFunc.func_unchanged", GL_ALPHA_TEST_FUNC);
    E("glAlphaFunc.ref_clamped", glAlphaFunc(GL_LESS, 2.0f));
    check_float("glAlphaFunc.ref", GL_ALPHA_TEST_REF);
    glAlphaFunc(GL_ALWAYS, 0);

    /* Blend */
    E("glBlendFunc.bad_src", glBlendFunc(GL_LESS, GL_ONE));
    E("glBlendFunc.bad_dst", glBlendFunc(GL_ONE, GL_LESS));
    E("glBlendFunc.dst_saturate", glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE));
    E("glBlendFunc.src_color_src", glBlendFunc(GL_SRC_COLOR, GL_ONE));
    E("glBlendFunc.constant_color", glBlendFunc(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA));
    BE("glBlendFunc.in_begin", glBlendFunc(GL_ONE, GL_ONE));
    check_int("glBlendFunc.src_unchanged", GL_BLEND_SRC);
    glBlendFunc(GL_ONE, GL_ZERO);
    E("glBlendEquation.bad_mode", glBlendEquation(GL_ADD));
    E("glBlendEquation.max", glBlendEquation(GL_MAX));
    BE("glBlendEquation.in_begin", glBlendEquation(GL_MIN));
    check_int("glBlendEquation.unchanged", GL_BLEND_EQUATION);
    glBlendEquation(GL_FUNC_ADD);
    BE("glBlendColor.in_begin", glBlendColor(1, 1, 1, 1));
    check_float4("glBlendColor.unchanged", GL_BLEND_COLOR);
    E("glBlendFuncSeparate.bad", glBlendFuncSeparate(GL_ONE, GL_ONE, GL_LESS, GL_ONE));

    /* Clear and its values */
    E("glClear.bad_bit", glClear(0x00000001));
    E("glClear.bad_high_bit", glClear(GL_COLOR_BUFFER_BIT | 0x80000000u));
    E("glClear.all_ok", glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT));
    BE("glClear.in_begin", glClear(GL_COLOR_BUFFER_BIT));
    BE("glClearColor.in_begin", glClearColor(1, 0, 0, 1));
    check_float4("glClearColor.unchanged", GL_COLOR_CLEAR_VALUE);
    BE("glClearDepth.in_begin", glClearDepth(0.5));
    check_float("glClearDepth.unchanged", GL_DEPTH_CLEAR_VALUE);
    BE("glClearStencil.in_begin", glClearStencil(3));
    check_int("glClearStencil.unchanged", GL_STENCIL_CLEAR_VALUE);
    BE("glClearAccum.in_begin", glClearAccum(1, 1, 1, 1));
    check_float4("glClearAccum.unchanged", GL_ACCUM_CLEAR_VALUE);
    BE("glClearIndex.in_begin", glClearIndex(2));

    /* Accum */
    E("glAccum.bad_op", glAccum(GL_ADD + 0x100, 1.0f));
    E("glAccum.ok", glAccum(GL_ACCUM, 1.0f));
    E("glAccum.return", glAccum(GL_RETURN, 1.0f));
    BE("glAccum.in_begin", glAccum(GL_LOAD, 1.0f));

    /* ClipPlane */
    {
        GLint planes = 0;
        glGetIntegerv(GL_MAX_CLIP_PLANES, &planes);
        E("glClipPlane.beyond_max", glClipPlane(GL_CLIP_PLANE0 + planes, eq));
        E("glEnable.clip_plane_beyond_max", glEnable(GL_CLIP_PLANE0 + planes));
        E("glClipPlane.last_ok", glClipPlane(GL_CLIP_PLANE0 + planes - 1, eq));
    }
    E("glClipPlane.bad_enum", glClipPlane(GL_LIGHT0, eq));
    BE("glClipPlane.in_begin", glClipPlane(GL_CLIP_PLANE0, eq));

    /* Masks */
    BE("glColorMask.in_begin", glColorMask(0, 0, 0, 0));
    check_int4("glColorMask.unchanged", GL_COLOR_WRITEMASK);
    BE("glDepthMask.in_begin", glDepthMask(0));
    check_int("glDepthMask.unchanged", GL_DEPTH_WRITEMASK);
    BE("glStencilMask.in_begin", glStencilMask(0));
    check_int("glStencilMask.unchanged", GL_STENCIL_WRITEMASK);
    BE("glIndexMask.in_begin", glIndexMask(0));

    /* ColorMaterial */
    E("glColorMaterial.bad_face", glColorMaterial(GL_LEFT, GL_DIFFUSE));
    E("glColorMaterial.bad_mode", glColorMaterial(GL_FRONT, GL_SHININESS));
    E("glColorMaterial.bad_mode2", glColorMaterial(GL_FRONT, GL_POSITION));
    BE("glColorMaterial.in_begin", glColorMaterial(GL_FRONT, GL_AMBIENT));
    check_int("glColorMaterial.mode_unchanged", GL_COLOR_MATERIAL_PARAMETER);

    /* CullFace / FrontFace */
    E("glCullFace.bad_mode", glCullFace(GL_LEFT));
    BE("glCullFace.in_begin", glCullFace(GL_FRONT));
    check_int("glCullFace.unchanged", GL_CULL_FACE_MODE);
    E("glFrontFace.bad_mode", glFrontFace(GL_FRONT));
    BE("glFrontFace.in_begin", glFrontFace(GL_CW));
    check_int("glFrontFace.unchanged", GL_FRONT_FACE);

    /* Depth */
    E("glDepthFunc.bad_func", glDepthFunc(GL_ZERO));
    BE("glDepthFunc.in_begin", glDepthFunc(GL_GREATER));
    check_int("glDepthFunc.unchanged", GL_DEPTH_FUNC);
    BE("glDepthRange.in_begin", glDepthRange(0.2, 0.8));
    check_float4("glDepthRange.unchanged", GL_DEPTH_RANGE);
    E("glDepthRange.clamped", glDepthRange(-1, 2));
    check_float4("glDepthRange.clamped_value", GL_DEPTH_RANGE);
    glDepthRange(0, 1);

    /* DrawBuffer / ReadBuffer */
    E("glDrawBuffer.bad_enum", glDrawBuffer(GL_TEXTURE_2D));
    E("glDrawBuffer.aux0_missing", glDrawBuffer(GL_AUX0));
    E("glDrawBuffer.right_missing", glDrawBuffer(GL_RIGHT));
    E("glDrawBuffer.front_left_ok", glDrawBuffer(GL_FRONT_LEFT));
    glDrawBuffer(GL_FRONT);
    BE("glDrawBuffer.in_begin", glDrawBuffer(GL_FRONT));
    check_int("glDrawBuffer.unchanged", GL_DRAW_BUFFER);
    E("glReadBuffer.bad_enum", glReadBuffer(GL_TEXTURE_2D));
    E("glReadBuffer.none", glReadBuffer(GL_NONE));
    glReadBuffer(GL_FRONT);
    E("glReadBuffer.front_and_back", glReadBuffer(GL_FRONT_AND_BACK));
    glReadBuffer(GL_FRONT);
    E("glReadBuffer.aux1_missing", glReadBuffer(GL_AUX1));
    BE("glReadBuffer.in_begin", glReadBuffer(GL_FRONT));
    check_int("glReadBuffer.unchanged", GL_READ_BUFFER);

    /* Hint */
    E("glHint.bad_target", glHint(GL_FOG, GL_NICEST));
    E("glHint.bad_mode", glHint(GL_FOG_HINT, GL_FOG));
    BE("glHint.in_begin", glHint(GL_FOG_HINT, GL_NICEST));
    check_int("glHint.unchanged", GL_FOG_HINT);
    E("glHint.generate_mipmap", glHint(GL_GENERATE_MIPMAP_HINT, GL_FASTEST));
    E("glHint.texture_compression", glHint(GL_TEXTURE_COMPRESSION_HINT, GL_NICEST));

    /* Fog */
    E("glFog.bad_pname", glFogf(GL_FOG_COLOR + 0x100, 1));
    E("glFog.bad_mode", glFogi(GL_FOG_MODE, GL_LINEAR + 1));
    E("glFog.negative_density", glFogf(GL_FOG_DENSITY, -1));
    E("glFog.color_scalar", glFogf(GL_FOG_COLOR, 1));
    E("glFog.coord_src_bad", glFogi(GL_FOG_COORD_SRC, GL_FOG));
    E("glFog.coord_src_ok", glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD));
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    BE("glFog.in_begin", glFogf(GL_FOG_START, 3));
    check_float("glFog.start_unchanged", GL_FOG_START);
    check_float("glFog.density_unchanged", GL_FOG_DENSITY);

    /* Light / LightModel */
    E("glLight.bad_light", glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1));
    E("glLight.bad_pname", glLightf(GL_LIGHT0, GL_SHININESS, 1));
    E("glLight.spot_exponent_neg", glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1));
    E("glLight.spot_exponent_129", glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 129));
    E("glLight.spot_cutoff_91", glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 91));
    E("glLight.spot_cutoff_180", glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180));
    E("glLight.spot_cutoff_neg", glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, -1));
    E("glLight.attenuation_neg", glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -1));
    E("glLight.ambient_scalar", glLightf(GL_LIGHT0, GL_AMBIENT, 1));
    E("glLightfv.bad_pname", glLightfv(GL_LIGHT0, GL_SHININESS, f4));
    BE("glLight.in_begin", glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 5));
    {
        GLfloat v = -1;
        glGetLightfv(GL_LIGHT0, GL_SPOT_EXPONENT, &v);
        printf("glLight.spot_exponent_unchanged %g\n", v);
        glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, &v);
        printf("glLight.spot_cutoff_unchanged %g\n", v);
    }
    E("glLightModel.bad_pname", glLightModelf(GL_SHININESS, 1));
    E("glLightModel.bad_color_control", glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FRONT));
    E("glLightModel.ambient_scalar", glLightModelf(GL_LIGHT_MODEL_AMBIENT, 1));
    E("glLightModelfv.ok", glLightModelfv(GL_LIGHT_MODEL_AMBIENT, f4));
    BE("glLightModel.in_begin", glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1));
    check_int("glLightModel.two_side_unchanged", GL_LIGHT_MODEL_TWO_SIDE);

    /* Material (allowed between Begin and End) */
    E("glMaterial.bad_face", glMaterialf(GL_LEFT, GL_SHININESS, 1));
    E("glMaterial.bad_pname", glMaterialf(GL_FRONT, GL_SPOT_CUTOFF, 1));
    E("glMaterial.shininess_neg", glMaterialf(GL_FRONT, GL_SHININESS, -1));
    E("glMaterial.shininess_129", glMaterialf(GL_FRONT, GL_SHININESS, 129));
    E("glMaterialfv.bad_pname", glMaterialfv(GL_FRONT, GL_POSITION, f4));
    E("glMaterial.ambient_scalar", glMaterialf(GL_FRONT, GL_AMBIENT, 1));
    BE("glMaterial.in_begin_ok", glMaterialf(GL_FRONT, GL_SHININESS, 10));
    {
        GLfloat v = -1;
        glGetMaterialfv(GL_FRONT, GL_SHININESS, &v);
        printf("glMaterial.shininess %g\n", v);
    }

    /* Lines, points, polygons */
    E("glLineStipple.ok", glLineStipple(0, 0xffff));
    check_int("glLineStipple.factor_clamped", GL_LINE_STIPPLE_REPEAT);
    BE("glLineStipple.in_begin", glLineStipple(2, 0xf0f0));
    check_int("glLineStipple.pattern_unchanged", GL_LINE_STIPPLE_PATTERN);
    E("glLineWidth.zero", glLineWidth(0));
    E("glLineWidth.negative", glLineWidth(-1));
    BE("glLineWidth.in_begin", glLineWidth(2));
    check_float("glLineWidth.unchanged", GL_LINE_WIDTH);
    E("glPointSize.zero", glPointSize(0));
    E("glPointSize.negative", glPointSize(-2));
    BE("glPointSize.in_begin", glPointSize(3));
    check_float("glPointSize.unchanged", GL_POINT_SIZE);
    E("glPointParameter.bad_pname", glPointParameterf(GL_POINT_SIZE, 1));
    E("glPointParameter.min_neg", glPointParameterf(GL_POINT_SIZE_MIN, -1));
    E("glPointParameter.max_neg", glPointParameterf(GL_POINT_SIZE_MAX, -1));
    E("glPointParameter.fade_neg", glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, -1));
    E("glPointParameterfv.attenuation", glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, f4));
    BE("glPointParameter.in_begin", glPointParameterf(GL_POINT_SIZE_MIN, 2));
    check_float("glPointParameter.min_unchanged", GL_POINT_SIZE_MIN);
    E("glPolygonMode.bad_face", glPolygonMode(GL_LEFT, GL_LINE));
    E("glPolygonMode.bad_mode", glPolygonMode(GL_FRONT, GL_LINES));
    E("glPolygonMode.front_ok", glPolygonMode(GL_FRONT, GL_FILL));
    BE("glPolygonMode.in_begin", glPolygonMode(GL_FRONT_AND_BACK, GL_POINT));
    check_int4("glPolygonMode.unchanged", GL_POLYGON_MODE);
    BE("glPolygonOffset.in_begin", glPolygonOffset(1, 1));
    check_float("glPolygonOffset.unchanged", GL_POLYGON_OFFSET_FACTOR);
    BE("glPolygonStipple.in_begin", glPolygonStipple(stipple));
    BE("glShadeModel.in_begin", glShadeModel(GL_FLAT));
    E("glShadeModel.bad_mode", glShadeModel(GL_FLAT + 2));
    check_int("glShadeModel.unchanged", GL_SHADE_MODEL);

    /* LogicOp */
    E("glLogicOp.bad_op", glLogicOp(GL_ADD));
    BE("glLogicOp.in_begin", glLogicOp(GL_XOR));
    check_int("glLogicOp.unchanged", GL_LOGIC_OP_MODE);

    /* Scissor / Viewport */
    E("glScissor.negative_width", glScissor(0, 0, -1, 4));
    E("glScissor.negative_height", glScissor(0, 0, 4, -1));
    BE("glScissor.in_begin", glScissor(1, 1, 2, 2));
    check_int4("glScissor.unchanged", GL_SCISSOR_BOX);
    E("glViewport.negative_width", glViewport(0, 0, -1, 4));
    E("glViewport.negative_height", glViewport(0, 0, 4, -1));
    BE("glViewport.in_begin", glViewport(1, 1, 2, 2));
    check_int4("glViewport.unchanged", GL_VIEWPORT);
    E("glViewport.huge_clamped", glViewport(0, 0, 1 << 30, 1 << 30));
    glViewport(0, 0, 64, 64);

    /* Stencil */
    E("glStencilFunc.bad_func", glStencilFunc(GL_KEEP, 0, 0xff));
    BE("glStencilFunc.in_begin", glStencilFunc(GL_LESS, 1, 0xff));
    check_int("glStencilFunc.unchanged", GL_STENCIL_FUNC);
    E("glStencilOp.bad_fail", glStencilOp(GL_LESS, GL_KEEP, GL_KEEP));
    E("glStencilOp.bad_zfail", glStencilOp(GL_KEEP, GL_ONE, GL_KEEP));
    E("glStencilOp.bad_zpass", glStencilOp(GL_KEEP, GL_KEEP, GL_AND));
    E("glStencilOp.wrap_ok", glStencilOp(GL_INCR_WRAP, GL_DECR_WRAP, GL_INVERT));
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    BE("glStencilOp.in_begin", glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO));
    check_int("glStencilOp.unchanged", GL_STENCIL_FAIL);

    /* TexEnv / TexGen */
    E("glTexEnv.bad_target", glTexEnvi(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_MODULATE));
    E("glTexEnv.bad_pname", glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_2D, GL_MODULATE));
    E("glTexEnv.bad_mode", glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LESS));
    E("glTexEnv.combine_ok", glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE));
    E("glTexEnv.combine_rgb_bad", glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_LESS));
    E("glTexEnv.combine_alpha_dot3", glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB));
    E("glTexEnv.rgb_scale_3", glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0f));
    E("glTexEnv.alpha_scale_4", glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 4.0f));
    E("glTexEnv.operand_bad", glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR));
    E("glTexEnv.source_bad", glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_ONE));
    E("glTexEnv.lod_bias", glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1.0f));
    E("glTexEnv.filter_control_bad", glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE, 1.0f));
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    BE("glTexEnv.in_begin", glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL));
    {
        GLint v = 0;
        glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v);
        printf("glTexEnv.mode_unchanged 0x%04x\n", v);
    }
    E("glTexGen.bad_coord", glTexGeni(GL_TEXTURE_2D, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR));
    E("glTexGen.bad_pname", glTexGeni(GL_S, GL_TEXTURE_ENV_MODE, GL_OBJECT_LINEAR));
    E("glTexGen.bad_mode", glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR));
    E("glTexGen.sphere_on_r", glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
    E("glTexGen.sphere_on_q", glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
    E("glTexGen.normal_map_on_q", glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP));
    E("glTexGen.reflection_on_r", glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP));
    E("glTexGen.plane_scalar", glTexGenf(GL_S, GL_OBJECT_PLANE, 1));
    BE("glTexGen.in_begin", glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR));
    {
        GLint v = 0;
        glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &v);
        printf("glTexGen.mode_unchanged 0x%04x\n", v);
    }

    /* Multitexture units */
    {
        GLint units = 0;
        glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
        E("glActiveTexture.beyond_units", glActiveTexture(GL_TEXTURE0 + units));
        E("glActiveTexture.bad_enum", glActiveTexture(GL_TEXTURE_2D));
        E("glClientActiveTexture.beyond_units", glClientActiveTexture(GL_TEXTURE0 + units));
        E("glActiveTexture.last_ok", glActiveTexture(GL_TEXTURE0 + units - 1));
        glActiveTexture(GL_TEXTURE0);
        BE("glActiveTexture.in_begin", glActiveTexture(GL_TEXTURE1));
        check_int("glActiveTexture.unchanged", GL_ACTIVE_TEXTURE);
    }

    /* SampleCoverage */
    BE("glSampleCoverage.in_begin", glSampleCoverage(0.5f, GL_TRUE));
    check_float("glSampleCoverage.unchanged", GL_SAMPLE_COVERAGE_VALUE);

    /* Flush / Finish */
    BE("glFlush.in_begin", glFlush());
    BE("glFinish.in_begin", glFinish());

    /* Accum without an accumulation buffer */
    {
        GLubyte *other = malloc(64 * 64 * 4);
        OSMesaContext c = check_context(0, other);
        E("glAccum.no_accum_buffer", glAccum(GL_ACCUM, 1.0f));
        E("glClear.accum_without_buffer", glClear(GL_ACCUM_BUFFER_BIT));
        OSMesaDestroyContext(c);
        free(other);
    }
    (void)i4;
    return 0;
}
