/* Errors of pixel rectangles (spec 3.6, 3.7, 4.3): glPixelStore, glPixelTransfer, glPixelMap,
 * glPixelZoom, glDrawPixels, glReadPixels, glCopyPixels, glBitmap, glPolygonStipple. */
#include "check.h"

int main(void) {
    check_start();
    static GLubyte px[64 * 64 * 4];
    static GLfloat map[256];
    static GLushort umap[256];

    E("glPixelStore.bad_pname", glPixelStorei(GL_TEXTURE_2D, 1));
    E("glPixelStore.alignment_3", glPixelStorei(GL_UNPACK_ALIGNMENT, 3));
    E("glPixelStore.alignment_0", glPixelStorei(GL_PACK_ALIGNMENT, 0));
    E("glPixelStore.alignment_16", glPixelStorei(GL_PACK_ALIGNMENT, 16));
    check_int("glPixelStore.alignment_unchanged", GL_PACK_ALIGNMENT);
    E("glPixelStore.row_length_negative", glPixelStorei(GL_UNPACK_ROW_LENGTH, -1));
    E("glPixelStore.skip_rows_negative", glPixelStorei(GL_PACK_SKIP_ROWS, -1));
    E("glPixelStore.skip_pixels_negative", glPixelStorei(GL_UNPACK_SKIP_PIXELS, -1));
    E("glPixelStore.image_height_negative", glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, -1));
    E("glPixelStore.skip_images_negative", glPixelStorei(GL_PACK_SKIP_IMAGES, -1));
    E("glPixelStore.float_alignment_rounds", glPixelStoref(GL_UNPACK_ALIGNMENT, 7.6f));
    check_int("glPixelStore.float_alignment_value", GL_UNPACK_ALIGNMENT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    BE("glPixelStore.in_begin", glPixelStorei(GL_UNPACK_ALIGNMENT, 1));
    check_int("glPixelStore.in_begin_unchanged", GL_UNPACK_ALIGNMENT);

    E("glPixelTransfer.bad_pname", glPixelTransferf(GL_TEXTURE_2D, 1));
    E("glPixelTransfer.ok", glPixelTransferf(GL_RED_SCALE, 2));
    glPixelTransferf(GL_RED_SCALE, 1);
    E("glPixelTransfer.index_shift", glPixelTransferi(GL_INDEX_SHIFT, -3));
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    BE("glPixelTransfer.in_begin", glPixelTransferf(GL_RED_BIAS, 1));
    check_float("glPixelTransfer.in_begin_unchanged", GL_RED_BIAS);

    E("glPixelMap.bad_map", glPixelMapfv(GL_TEXTURE_2D, 2, map));
    E("glPixelMap.negative_size", glPixelMapfv(GL_PIXEL_MAP_R_TO_R, -1, map));
    E("glPixelMap.zero_size", glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, map));
    {
        GLint max = 0;
        glGetIntegerv(GL_MAX_PIXEL_MAP_TABLE, &max);
        E("glPixelMap.too_big", glPixelMapfv(GL_PIXEL_MAP_R_TO_R, max + 1, map));
    }
    E("glPixelMap.index_not_pow2", glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, map));
    E("glPixelMap.stencil_not_pow2", glPixelMapusv(GL_PIXEL_MAP_S_TO_S, 5, umap));
    E("glPixelMap.rgba_not_pow2_ok", glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 3, map));
    E("glPixelMap.index_pow2_ok", glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 4, map));
    BE("glPixelMap.in_begin", glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, map));
    check_int("glPixelMap.r_size_unchanged", GL_PIXEL_MAP_R_TO_R_SIZE);
    check_int("glPixelMap.g_size", GL_PIXEL_MAP_G_TO_G_SIZE);
    BE("glPixelZoom.in_begin", glPixelZoom(2, 2));
    check_float("glPixelZoom.unchanged", GL_ZOOM_X);

    /* DrawPixels */
    E("glDrawPixels.negative_width", glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glDrawPixels.negative_height", glDrawPixels(1, -1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glDrawPixels.bad_format", glDrawPixels(1, 1, GL_TEXTURE_2D, GL_UNSIGNED_BYTE, px));
    E("glDrawPixels.bad_type", glDrawPixels(1, 1, GL_RGBA, GL_TEXTURE_2D, px));
    E("glDrawPixels.bitmap_rgba", glDrawPixels(1, 1, GL_RGBA, GL_BITMAP, px));
    E("glDrawPixels.bitmap_index_ok", glDrawPixels(8, 1, GL_COLOR_INDEX, GL_BITMAP, px));
    E("glDrawPixels.packed_format_mismatch", glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, px));
    E("glDrawPixels.packed_rgba_mismatch", glDrawPixels(1, 1, GL_RGB, GL_UNSIGNED_INT_8_8_8_8, px));
    E("glDrawPixels.packed_bgra_ok", glDrawPixels(1, 1, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, px));
    E("glDrawPixels.stencil_ok", glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, px));
    E("glDrawPixels.depth_ok", glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, px));
    E("glDrawPixels.stencil_float_ok", glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_FLOAT, px));
    BE("glDrawPixels.in_begin", glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));

    /* ReadPixels */
    E("glReadPixels.negative_width", glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glReadPixels.negative_height", glReadPixels(0, 0, 1, -1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glReadPixels.bad_format", glReadPixels(0, 0, 1, 1, GL_TEXTURE_2D, GL_UNSIGNED_BYTE, px));
    E("glReadPixels.bad_type", glReadPixels(0, 0, 1, 1, GL_RGBA, GL_TEXTURE_2D, px));
    E("glReadPixels.bitmap_rgba", glReadPixels(0, 0, 1, 1, GL_RGBA, GL_BITMAP, px));
    E("glReadPixels.packed_format_mismatch", glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE_3_3_2, px));
    E("glReadPixels.packed_ok", glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, px));
    E("glReadPixels.color_index_rgba_ctx", glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, px));
    E("glReadPixels.depth_ok", glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, px));
    E("glReadPixels.stencil_ok", glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, px));
    E("glReadPixels.outside_ok", glReadPixels(100, 100, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, px));
    BE("glReadPixels.in_begin", glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));

    /* CopyPixels */
    E("glCopyPixels.negative_width", glCopyPixels(0, 0, -1, 1, GL_COLOR));
    E("glCopyPixels.negative_height", glCopyPixels(0, 0, 1, -1, GL_COLOR));
    E("glCopyPixels.bad_type", glCopyPixels(0, 0, 1, 1, GL_RGBA));
    E("glCopyPixels.depth_ok", glCopyPixels(0, 0, 1, 1, GL_DEPTH));
    E("glCopyPixels.stencil_ok", glCopyPixels(0, 0, 1, 1, GL_STENCIL));
    BE("glCopyPixels.in_begin", glCopyPixels(0, 0, 1, 1, GL_COLOR));

    /* Bitmap */
    E("glBitmap.negative_width", glBitmap(-1, 1, 0, 0, 1, 1, px));
    E("glBitmap.negative_height", glBitmap(1, -1, 0, 0, 1, 1, px));
    {
        GLfloat rp[4];
        glRasterPos2i(0, 0);
        glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
        float x0 = rp[0];
        E("glBitmap.zero_size_moves", glBitmap(0, 0, 0, 0, 3, 0, NULL));
        glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
        printf("glBitmap.moved_by %g\n", rp[0] - x0);
    }
    BE("glBitmap.in_begin", glBitmap(1, 1, 0, 0, 1, 1, px));

    /* No depth or stencil buffer */
    {
        GLubyte *other = malloc(64 * 64 * 4);
        OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
        OSMesaMakeCurrent(c, other, GL_UNSIGNED_BYTE, 64, 64);
        E("glCopyPixels.no_depth_buffer", glCopyPixels(0, 0, 1, 1, GL_DEPTH));
        E("glCopyPixels.no_stencil_buffer", glCopyPixels(0, 0, 1, 1, GL_STENCIL));
        E("glReadPixels.no_depth_buffer", glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, px));
        E("glReadPixels.no_stencil_buffer", glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, px));
        E("glDrawPixels.no_stencil_buffer", glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, px));
        E("glDrawPixels.no_depth_buffer", glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, px));
        OSMesaDestroyContext(c);
        free(other);
    }
    return 0;
}
