/* Deeper checks of objects and stacks (spec 2.9, 3.8.12, 4.1.6A, 6.1.12, 6.1.14): buffer
 * mapping state, texture objects of every target, cube map and border images, compressed
 * images, occlusion query names, glPushAttrib groups, evaluator queries and pixel maps. */
#include "check.h"

int main(void) {
    check_start();
    static GLubyte px[66 * 66 * 4 * 2];
    GLint iv[4] = {0};
    GLfloat fv[16] = {0};
    GLuint b, t[4], q;
    void *p = NULL;

    /* Buffers */
    glGenBuffers(1, &b);
    printf("glIsBuffer.generated_unbound %d\n", glIsBuffer(b));
    glBindBuffer(GL_ARRAY_BUFFER, b);
    glBufferData(GL_ARRAY_BUFFER, 32, px, GL_STREAM_READ);
    E("glMapBuffer.write_only", p = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY));
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, iv);
    printf("glMapBuffer.access 0x%04x\n", iv[0]);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, iv);
    printf("glMapBuffer.mapped %d\n", iv[0]);
    {
        void *q2 = NULL;
        E("glGetBufferPointerv.mapped", glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &q2));
        printf("glGetBufferPointerv.same_pointer %d\n", q2 == p);
    }
    E("glBufferData.while_mapped", glBufferData(GL_ARRAY_BUFFER, 16, NULL, GL_STATIC_DRAW));
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, iv);
    printf("glBufferData.unmaps %d\n", iv[0]);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, iv);
    printf("glBufferData.new_size %d\n", iv[0]);
    E("glUnmapBuffer.after_bufferdata", (void)glUnmapBuffer(GL_ARRAY_BUFFER));
    E("glBufferData.zero_size", glBufferData(GL_ARRAY_BUFFER, 0, NULL, GL_STATIC_DRAW));
    E("glMapBuffer.zero_size", p = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY));
    check_clear_errors();
    glUnmapBuffer(GL_ARRAY_BUFFER);
    check_clear_errors();
    E("glBufferSubData.zero_size_ok", glBufferSubData(GL_ARRAY_BUFFER, 0, 0, px));
    E("glBufferSubData.offset_past_zero_size", glBufferSubData(GL_ARRAY_BUFFER, 1, 0, px));
    glDeleteBuffers(1, &b);
    E("glBindBuffer.deleted_name_ok", glBindBuffer(GL_ARRAY_BUFFER, b));
    printf("glIsBuffer.rebound %d\n", glIsBuffer(b));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    E("glDeleteBuffers.zero_name_ok", glDeleteBuffers(1, (GLuint[]){0}));
    E("glDeleteBuffers.unused_name_ok", glDeleteBuffers(1, (GLuint[]){4242}));

    /* Textures of every target */
    glGenTextures(4, t);
    E("glBindTexture.cube_ok", glBindTexture(GL_TEXTURE_CUBE_MAP, t[0]));
    E("glBindTexture.cube_as_2d", glBindTexture(GL_TEXTURE_2D, t[0]));
    E("glBindTexture.cube_face_target", glBindTexture(GL_TEXTURE_CUBE_MAP_POSITIVE_X, t[1]));
    E("glBindTexture.zero_ok", glBindTexture(GL_TEXTURE_3D, 0));
    E("glTexImage2D.cube_border", glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_RGB, 6, 6, 1, GL_RGB, GL_UNSIGNED_BYTE, px));
    {
        GLint maxcube = 0;
        glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &maxcube);
        E("glTexImage2D.cube_too_big", glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_RGB, maxcube * 2, maxcube * 2, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL));
        E("glTexImage2D.proxy_cube_ok", glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL));
        glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, iv);
        printf("glTexImage2D.proxy_cube_width %d\n", iv[0]);
    }
    E("glGetTexLevelParameter.cube_face", glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_TEXTURE_BORDER, iv));
    printf("glGetTexLevelParameter.cube_face_border %d\n", iv[0]);
    E("glTexParameter.cube_wrap", glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE));
    E("glGetTexParameter.cube_face_target", glGetTexParameteriv(GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_WRAP_R, iv));
    E("glGetTexImage.cube_map_target", glGetTexImage(GL_TEXTURE_CUBE_MAP, 0, GL_RGB, GL_UNSIGNED_BYTE, px));
    E("glGetTexImage.cube_face_ok", glGetTexImage(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_RGB, GL_UNSIGNED_BYTE, px));
    E("glTexSubImage2D.cube_face_border", glTexSubImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, -1, -1, 6, 6, GL_RGB, GL_UNSIGNED_BYTE, px));
    E("glTexSubImage2D.cube_face_past_border", glTexSubImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, -2, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, px));
    E("glTexSubImage2D.cube_face_undefined", glTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, 0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, px));
    E("glCopyTexImage2D.cube_face", glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGB, 0, 0, 8, 8, 0));
    E("glCopyTexImage2D.cube_not_square", glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGB, 0, 0, 8, 4, 0));
    E("glCopyTexSubImage2D.cube_face_ok", glCopyTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, 0, 0, 0, 0, 8, 8));

    glBindTexture(GL_TEXTURE_2D, t[2]);
    E("glTexImage2D.level1_ok", glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexSubImage2D.level1", glTexSubImage2D(GL_TEXTURE_2D, 1, 1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexSubImage2D.level0_undefined", glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage2D.null_pixels_ok", glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA8, 4, 4, 0, GL_ALPHA, GL_UNSIGNED_BYTE, NULL));
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, iv);
    printf("glTexImage2D.internal_format 0x%04x\n", iv[0]);
    E("glTexImage2D.zero_size_ok", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, iv);
    printf("glTexImage2D.zero_width %d\n", iv[0]);
    E("glTexImage2D.depth_component_rgba_format", glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glTexImage2D.rgba_depth_format", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, px));
    E("glTexImage3D.depth_component", glTexImage3D(GL_TEXTURE_3D, 0, GL_DEPTH_COMPONENT, 4, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, px));
    E("glTexImage1D.depth_component_ok", glTexImage1D(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT16, 4, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, px));

    /* Compressed images */
    {
        GLint n = -1;
        glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &n);
        printf("glGet.num_compressed_formats_known %d\n", n >= 0);
        E("glCompressedTexImage2D.bad_target", glCompressedTexImage2D(GL_TEXTURE_3D, 0, GL_COMPRESSED_RGB, 4, 4, 0, 8, px));
        E("glCompressedTexImage1D.generic", glCompressedTexImage1D(GL_TEXTURE_1D, 0, GL_COMPRESSED_RGB, 4, 0, 8, px));
        E("glCompressedTexImage3D.generic", glCompressedTexImage3D(GL_TEXTURE_3D, 0, GL_COMPRESSED_RGB, 4, 4, 4, 0, 8, px));
        E("glCompressedTexSubImage2D.uncompressed_image", glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_COMPRESSED_RGB, 8, px));
        E("glGetCompressedTexImage.uncompressed", glGetCompressedTexImage(GL_TEXTURE_1D, 0, px));
        E("glGetCompressedTexImage.bad_target", glGetCompressedTexImage(GL_PROXY_TEXTURE_2D, 0, px));
        BE("glCompressedTexSubImage2D.in_begin", glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_COMPRESSED_RGB, 8, px));
    }
    glDeleteTextures(4, t);
    E("glDeleteTextures.zero_ok", glDeleteTextures(1, (GLuint[]){0}));
    E("glBindTexture.deleted_name_ok", glBindTexture(GL_TEXTURE_1D, t[0]));
    glBindTexture(GL_TEXTURE_1D, 0);

    /* Query names */
    glGenQueries(1, &q);
    printf("glIsQuery.generated_unused %d\n", glIsQuery(q));
    E("glBeginQuery.ungenerated_name", glBeginQuery(GL_SAMPLES_PASSED, 777));
    check_clear_errors();
    glEndQuery(GL_SAMPLES_PASSED);
    check_clear_errors();
    glBeginQuery(GL_SAMPLES_PASSED, q);
    {
        GLuint q2 = 0;
        E("glGenQueries.while_active", glGenQueries(1, &q2));
    }
    E("glDeleteQueries.active", glDeleteQueries(1, &q));
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, iv);
    printf("glDeleteQueries.active_current %d\n", iv[0] == (GLint)q);
    E("glEndQuery.after_delete", glEndQuery(GL_SAMPLES_PASSED));
    E("glGetQueryiv.null_current", glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, iv));
    printf("glGetQueryiv.no_current %d\n", iv[0]);

    /* Attribute groups */
    glPushAttrib(GL_ENABLE_BIT | GL_LINE_BIT);
    glLineWidth(3);
    glEnable(GL_LINE_STIPPLE);
    glPopAttrib();
    check_float("glPopAttrib.line_width", GL_LINE_WIDTH);
    check_int("glPopAttrib.line_stipple", GL_LINE_STIPPLE);
    glPushAttrib(GL_CURRENT_BIT);
    glColor3f(0.5f, 0.25f, 1);
    glPopAttrib();
    check_float4("glPopAttrib.current_color", GL_CURRENT_COLOR);
    glPushAttrib(GL_TRANSFORM_BIT);
    glMatrixMode(GL_TEXTURE);
    glEnable(GL_NORMALIZE);
    glPopAttrib();
    check_int("glPopAttrib.matrix_mode", GL_MATRIX_MODE);
    check_int("glPopAttrib.normalize", GL_NORMALIZE);
    glPushAttrib(GL_VIEWPORT_BIT | GL_SCISSOR_BIT);
    glViewport(1, 2, 3, 4);
    glScissor(5, 6, 7, 8);
    glPopAttrib();
    check_int4("glPopAttrib.viewport", GL_VIEWPORT);
    check_int4("glPopAttrib.scissor", GL_SCISSOR_BOX);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glPixelZoom(2, 3);
    glReadBuffer(GL_BACK);
    printf("glReadBuffer.back_missing 0x%04x\n", glGetError());
    glPopAttrib();
    check_float("glPopAttrib.zoom_x", GL_ZOOM_X);
    E("glPushAttrib.zero_mask_ok", glPushAttrib(0));
    glPopAttrib();

    /* Pixel maps */
    {
        GLfloat m[4] = {0.25f, 2.0f, -1.0f, 0.5f};
        GLushort us[4] = {0, 65535, 32768, 1};
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, m);
        E("glGetPixelMap.ok", glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, fv));
        printf("glPixelMap.r_clamped %g %g %g %g\n", fv[0], fv[1], fv[2], fv[3]);
        glPixelMapusv(GL_PIXEL_MAP_I_TO_I, 4, us);
        E("glGetPixelMap.i_to_i", glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I, fv));
        printf("glPixelMap.i_to_i %g %g\n", fv[1], fv[2]);
        E("glPixelMap.s_to_s_ok", glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 2, m));
        check_int("glPixelMap.s_to_s_size", GL_PIXEL_MAP_S_TO_S_SIZE);
    }

    /* Evaluator queries */
    {
        GLfloat ctrl[8] = {0, 0, 0, 1, 1, 1, 1, 1};
        glMap1f(GL_MAP1_VERTEX_4, 0.5f, 2, 4, 2, ctrl);
        E("glGetMap.coeff", glGetMapfv(GL_MAP1_VERTEX_4, GL_COEFF, fv));
        printf("glGetMap.coeff_values %g %g\n", fv[3], fv[4]);
        E("glGetMap.undefined_map_order", glGetMapiv(GL_MAP1_INDEX, GL_ORDER, iv));
        printf("glGetMap.undefined_map_order_value %d\n", iv[0]);
        E("glGetMap.map2_domain", glGetMapfv(GL_MAP2_NORMAL, GL_DOMAIN, fv));
        printf("glGetMap.map2_domain_value %g %g %g %g\n", fv[0], fv[1], fv[2], fv[3]);
        E("glMap1.index_ok", glMap1f(GL_MAP1_INDEX, 0, 1, 1, 2, ctrl));
        E("glMap1.texcoord1_stride_0", glMap1f(GL_MAP1_TEXTURE_COORD_1, 0, 1, 0, 2, ctrl));
    }
    return 0;
}
