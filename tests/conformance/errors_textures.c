/* Errors of textures (spec 3.8): glTexImage1D/2D/3D, glTexSubImage*, glCopyTexImage*,
 * glCopyTexSubImage*, glTexParameter, glGetTexParameter, glGetTexLevelParameter,
 * glGetTexImage, glBindTexture, glGenTextures, glDeleteTextures, glPrioritizeTextures,
 * glAreTexturesResident, glIsTexture, glCompressedTexImage*. */
#include "check.h"

int main(void) {
    check_start();
    static GLubyte px[64 * 64 * 4 * 4];
    GLint iv[4];
    GLfloat fv[4];
    GLuint t[3];
    GLint max = 0, max3d = 0, maxcube = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
    glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &maxcube);

    E("glGenTextures.negative", glGenTextures(-1, t));
    E("glGenTextures.ok", glGenTextures(3, t));
    BE("glGenTextures.in_begin", glGenTextures(1, t));
    E("glBindTexture.bad_target", glBindTexture(GL_TEXTURE_ENV, t[0]));
    E("glBindTexture.ok", glBindTexture(GL_TEXTURE_2D, t[0]));
    E("glBindTexture.wrong_target", glBindTexture(GL_TEXTURE_1D, t[0]));
    E("glBindTexture.wrong_target_3d", glBindTexture(GL_TEXTURE_3D, t[0]));
    BE("glBindTexture.in_begin", glBindTexture(GL_TEXTURE_2D, t[1]));
    check_int("glBindTexture.unchanged", GL_TEXTURE_BINDING_2D);
    printf("glIsTexture.bound %d\n", glIsTexture(t[0]));
    printf("glIsTexture.unbound %d\n", glIsTexture(t[2]));
    BE("glIsTexture.in_begin", (void)glIsTexture(t[0]));

    /* TexImage2D */
    E("glTexImage2D.bad_target", glTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage2D.cube_face_ok", glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage2D.cube_not_square", glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGBA, 4, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage2D.cube_map_target", glTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage2D.bad_format", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_TEXTURE_2D, GL_UNSIGNED_BYTE, px));
    E("glTexImage2D.bad_type", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_TEXTURE_2D, px));
    E("glTexImage2D.bitmap_rgba", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_BITMAP, px));
    E("glTexImage2D.color_index_format", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, px));
    E("glTexImage2D.stencil_format", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, px));
    E("glTexImage2D.level_negative", glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    {
        int log2max = 0;
        while ((1 << (log2max + 1)) <= max)
            log2max++;
        E("glTexImage2D.level_too_big", glTexImage2D(GL_TEXTURE_2D, log2max + 1, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    }
    E("glTexImage2D.internalformat_0", glTexImage2D(GL_TEXTURE_2D, 0, 0, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage2D.internalformat_5", glTexImage2D(GL_TEXTURE_2D, 0, 5, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage2D.internalformat_bad_enum", glTexImage2D(GL_TEXTURE_2D, 0, GL_TEXTURE_2D, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage2D.internalformat_3_ok", glTexImage2D(GL_TEXTURE_2D, 0, 3, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage2D.negative_width", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -1, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage2D.too_wide", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, max * 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    E("glTexImage2D.npot", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 3, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage2D.npot_border", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage2D.border_ok", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage2D.border_2", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 2, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage2D.packed_mismatch", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE_3_3_2, px));
    E("glTexImage2D.packed_rgba_mismatch", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, px));
    E("glTexImage2D.depth_ok", glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, px));
    E("glTexImage2D.proxy_too_big_ok", glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, max * 2, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, iv);
    printf("glTexImage2D.proxy_width_zero %d\n", iv[0]);
    E("glTexImage2D.ok", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    BE("glTexImage2D.in_begin", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, iv);
    printf("glTexImage2D.width_unchanged %d\n", iv[0]);

    /* TexImage1D / 3D */
    glBindTexture(GL_TEXTURE_1D, t[1]);
    E("glTexImage1D.bad_target", glTexImage1D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage1D.level_negative", glTexImage1D(GL_TEXTURE_1D, -1, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage1D.npot", glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 5, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage1D.border_2", glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage1D.bad_format", glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 0, GL_RED + 0x100, GL_UNSIGNED_BYTE, px));
    E("glTexImage1D.ok", glTexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE, 4, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, px));
    BE("glTexImage1D.in_begin", glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    glBindTexture(GL_TEXTURE_3D, t[2]);
    E("glTexImage3D.bad_target", glTexImage3D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage3D.negative_depth", glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, -1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage3D.npot_depth", glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage3D.too_deep", glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 1, 1, max3d * 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    E("glTexImage3D.border_2", glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage3D.ok", glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    BE("glTexImage3D.in_begin", glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));

    /* TexSubImage */
    E("glTexSubImage2D.bad_target", glTexSubImage2D(GL_TEXTURE_1D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexSubImage2D.undefined_level", glTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexSubImage2D.level_negative", glTexSubImage2D(GL_TEXTURE_2D, -1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexSubImage2D.xoffset_negative", glTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexSubImage2D.past_width", glTexSubImage2D(GL_TEXTURE_2D, 0, 7, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexSubImage2D.past_height", glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 7, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexSubImage2D.negative_width", glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexSubImage2D.bad_format", glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_TEXTURE_2D, GL_UNSIGNED_BYTE, px));
    E("glTexSubImage2D.bad_type", glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_TEXTURE_2D, px));
    E("glTexSubImage2D.packed_mismatch", glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, px));
    E("glTexSubImage2D.ok", glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px));
    BE("glTexSubImage2D.in_begin", glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexSubImage1D.bad_target", glTexSubImage1D(GL_TEXTURE_2D, 0, 0, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexSubImage1D.past_width", glTexSubImage1D(GL_TEXTURE_1D, 0, 3, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE, px));
    E("glTexSubImage1D.ok", glTexSubImage1D(GL_TEXTURE_1D, 0, 3, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, px));
    BE("glTexSubImage1D.in_begin", glTexSubImage1D(GL_TEXTURE_1D, 0, 0, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, px));
    E("glTexSubImage3D.bad_target", glTexSubImage3D(GL_TEXTURE_2D, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexSubImage3D.past_depth", glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 3, 1, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexSubImage3D.ok", glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 3, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    BE("glTexSubImage3D.in_begin", glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));

    /* CopyTexImage / CopyTexSubImage */
    E("glCopyTexImage2D.bad_target", glCopyTexImage2D(GL_TEXTURE_3D, 0, GL_RGBA, 0, 0, 4, 4, 0));
    E("glCopyTexImage2D.level_negative", glCopyTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 0, 0, 4, 4, 0));
    E("glCopyTexImage2D.bad_internalformat", glCopyTexImage2D(GL_TEXTURE_2D, 0, 5, 0, 0, 4, 4, 0));
    E("glCopyTexImage2D.bad_internalformat_enum", glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_TEXTURE_2D, 0, 0, 4, 4, 0));
    E("glCopyTexImage2D.negative_width", glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, -4, 4, 0));
    E("glCopyTexImage2D.npot", glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 5, 4, 0));
    E("glCopyTexImage2D.border_2", glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 8, 8, 2));
    E("glCopyTexImage2D.depth_ok", glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 4, 4, 0));
    E("glCopyTexImage2D.ok", glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 8, 8, 0));
    BE("glCopyTexImage2D.in_begin", glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0));
    E("glCopyTexImage1D.bad_target", glCopyTexImage1D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 0));
    E("glCopyTexImage1D.npot", glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, 3, 0));
    E("glCopyTexImage1D.bad_internalformat", glCopyTexImage1D(GL_TEXTURE_1D, 0, 0, 0, 0, 4, 0));
    E("glCopyTexImage1D.component_count", glCopyTexImage1D(GL_TEXTURE_1D, 0, 3, 0, 0, 4, 0));
    E("glCopyTexImage2D.component_count", glCopyTexImage2D(GL_TEXTURE_2D, 0, 4, 0, 0, 4, 4, 0));
    E("glCopyTexImage2D.cube_component_count", glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 0, 1, 0, 0, 4, 4, 0));
    E("glCopyTexImage1D.ok", glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, 4, 0));
    BE("glCopyTexImage1D.in_begin", glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, 4, 0));
    E("glCopyTexSubImage2D.bad_target", glCopyTexSubImage2D(GL_TEXTURE_1D, 0, 0, 0, 0, 0, 1, 1));
    E("glCopyTexSubImage2D.undefined_level", glCopyTexSubImage2D(GL_TEXTURE_2D, 2, 0, 0, 0, 0, 1, 1));
    E("glCopyTexSubImage2D.past_width", glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 7, 0, 0, 0, 2, 1));
    E("glCopyTexSubImage2D.yoffset_negative", glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, -1, 0, 0, 1, 1));
    E("glCopyTexSubImage2D.ok", glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 0, 0, 2, 2));
    BE("glCopyTexSubImage2D.in_begin", glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 1, 1));
    E("glCopyTexSubImage1D.bad_target", glCopyTexSubImage1D(GL_TEXTURE_2D, 0, 0, 0, 0, 1));
    E("glCopyTexSubImage1D.past_width", glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 3, 0, 0, 2));
    E("glCopyTexSubImage1D.ok", glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 0, 0, 0, 2));
    BE("glCopyTexSubImage1D.in_begin", glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 0, 0, 0, 1));
    E("glCopyTexSubImage3D.bad_target", glCopyTexSubImage3D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 0, 1, 1));
    E("glCopyTexSubImage3D.past_depth", glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 4, 0, 0, 1, 1));
    E("glCopyTexSubImage3D.ok", glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 3, 0, 0, 1, 1));
    BE("glCopyTexSubImage3D.in_begin", glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 0, 1, 1));

    /* TexParameter */
    E("glTexParameter.bad_target", glTexParameteri(GL_TEXTURE_ENV, GL_TEXTURE_MIN_FILTER, GL_LINEAR));
    E("glTexParameter.bad_pname", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_LINEAR));
    E("glTexParameter.bad_min_filter", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT));
    E("glTexParameter.bad_mag_filter", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR));
    E("glTexParameter.bad_wrap", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR));
    E("glTexParameter.wrap_mirrored_ok", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT));
    E("glTexParameter.wrap_border_ok", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_BORDER));
    E("glTexParameter.base_level_negative", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1));
    E("glTexParameter.max_level_negative", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, -1));
    E("glTexParameter.compare_mode_bad", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_LESS));
    E("glTexParameter.compare_func_bad", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_NEVER + 8));
    E("glTexParameter.compare_func_ok", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL));
    E("glTexParameter.depth_mode_bad", glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RGBA));
    E("glTexParameter.border_color_scalar", glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 1));
    E("glTexParameter.priority_ok", glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 2));
    E("glTexParameter.lod_bias_ok", glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 1));
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, fv);
    printf("glTexParameter.lod_bias_value %g\n", fv[0]);
    E("glTexParameter.generate_mipmap_ok", glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE));
    E("glTexParameter.cube_map_ok", glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST));
    BE("glTexParameter.in_begin", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR));
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, iv);
    printf("glTexParameter.min_filter_unchanged 0x%04x\n", iv[0]);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, fv);
    printf("glTexParameter.priority_clamped %g\n", fv[0]);
    E("glGetTexParameter.bad_target", glGetTexParameteriv(GL_TEXTURE_ENV, GL_TEXTURE_MIN_FILTER, iv));
    E("glGetTexParameter.bad_pname", glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WIDTH, iv));
    E("glGetTexParameter.resident_ok", glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_RESIDENT, iv));
    BE("glGetTexParameter.in_begin", glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, iv));
    E("glGetTexLevelParameter.bad_target", glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, iv));
    E("glGetTexLevelParameter.bad_pname", glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_MIN_FILTER, iv));
    E("glGetTexLevelParameter.level_negative", glGetTexLevelParameteriv(GL_TEXTURE_2D, -1, GL_TEXTURE_WIDTH, iv));
    E("glGetTexLevelParameter.level_too_big", glGetTexLevelParameteriv(GL_TEXTURE_2D, 40, GL_TEXTURE_WIDTH, iv));
    E("glGetTexLevelParameter.proxy_ok", glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_DEPTH, iv));
    BE("glGetTexLevelParameter.in_begin", glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, iv));
    E("glGetTexImage.bad_target", glGetTexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glGetTexImage.level_negative", glGetTexImage(GL_TEXTURE_2D, -1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glGetTexImage.bad_format", glGetTexImage(GL_TEXTURE_2D, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, px));
    E("glGetTexImage.bad_type", glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_BITMAP, px));
    E("glGetTexImage.packed_mismatch", glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE_3_3_2, px));
    E("glGetTexImage.ok", glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glGetTexImage.depth_of_color", glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, px));
    {
        /* Depth images read back as DEPTH_COMPONENT (ARB_depth_texture), and only so. */
        GLfloat d[4] = {0.0f, 0.25f, 0.5f, 1.0f}, got[4] = {-1, -1, -1, -1};
        GLuint dt;
        glGenTextures(1, &dt);
        glBindTexture(GL_TEXTURE_2D, dt);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d);
        E("glGetTexImage.depth_ok", glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, got));
        printf("glGetTexImage.depth_values %g %g %g %g\n", got[0], got[1], got[2], got[3]);
        E("glGetTexImage.color_of_depth", glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
        glBindTexture(GL_TEXTURE_2D, t[0]);
        glDeleteTextures(1, &dt);
    }
    BE("glGetTexImage.in_begin", glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));

    /* Residency and priorities */
    {
        GLboolean res[3];
        GLclampf pri[3] = {0.5f, 0.5f, 0.5f};
        GLuint bad[2] = {t[0], 0};
        E("glAreTexturesResident.negative", (void)glAreTexturesResident(-1, t, res));
        E("glAreTexturesResident.zero_name", (void)glAreTexturesResident(2, bad, res));
        E("glAreTexturesResident.unused_name", (void)glAreTexturesResident(1, (GLuint[]){9999}, res));
        BE("glAreTexturesResident.in_begin", (void)glAreTexturesResident(1, t, res));
        E("glPrioritizeTextures.negative", glPrioritizeTextures(-1, t, pri));
        E("glPrioritizeTextures.ok", glPrioritizeTextures(3, t, pri));
        BE("glPrioritizeTextures.in_begin", glPrioritizeTextures(3, t, pri));
    }

    /* Compressed textures: no generic compressed format as the image's format */
    E("glCompressedTexImage2D.generic_format", glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 4, 4, 0, 16, px));
    E("glCompressedTexImage2D.uncompressed_format", glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 16, px));
    BE("glCompressedTexImage2D.in_begin", glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 4, 4, 0, 16, px));
    E("glTexImage2D.generic_compressed_ok", glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, px));
    E("glGetCompressedTexImage.level_negative", glGetCompressedTexImage(GL_TEXTURE_2D, -1, px));
    BE("glGetCompressedTexImage.in_begin", glGetCompressedTexImage(GL_TEXTURE_2D, 0, px));

    E("glDeleteTextures.negative", glDeleteTextures(-1, t));
    BE("glDeleteTextures.in_begin", glDeleteTextures(3, t));
    printf("glIsTexture.not_deleted %d\n", glIsTexture(t[0]));
    E("glDeleteTextures.ok", glDeleteTextures(3, t));
    check_int("glDeleteTextures.unbinds", GL_TEXTURE_BINDING_2D);
    (void)maxcube;
    return 0;
}
