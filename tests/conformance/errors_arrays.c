/* Errors of vertex arrays (spec 2.8): the *Pointer commands, glEnableClientState,
 * glInterleavedArrays, glArrayElement, glDrawArrays, glDrawElements, glDrawRangeElements,
 * glMultiDraw*, and the client attribute stack (6.1.14). */
#include "check.h"

int main(void) {
    check_start();
    static GLfloat data[64 * 4];
    static GLuint idx[4] = {0, 1, 2, 3};

    E("glVertexPointer.size_1", glVertexPointer(1, GL_FLOAT, 0, data));
    E("glVertexPointer.size_5", glVertexPointer(5, GL_FLOAT, 0, data));
    E("glVertexPointer.bad_type", glVertexPointer(3, GL_UNSIGNED_BYTE, 0, data));
    E("glVertexPointer.bad_type_enum", glVertexPointer(3, GL_TEXTURE_2D, 0, data));
    E("glVertexPointer.negative_stride", glVertexPointer(3, GL_FLOAT, -4, data));
    check_int("glVertexPointer.size_unchanged", GL_VERTEX_ARRAY_SIZE);
    check_int("glVertexPointer.stride_unchanged", GL_VERTEX_ARRAY_STRIDE);
    E("glVertexPointer.ok", glVertexPointer(2, GL_SHORT, 8, data));
    check_int("glVertexPointer.size", GL_VERTEX_ARRAY_SIZE);
    E("glNormalPointer.bad_type", glNormalPointer(GL_UNSIGNED_BYTE, 0, data));
    E("glNormalPointer.negative_stride", glNormalPointer(GL_FLOAT, -1, data));
    E("glNormalPointer.byte_ok", glNormalPointer(GL_BYTE, 0, data));
    E("glColorPointer.size_2", glColorPointer(2, GL_FLOAT, 0, data));
    E("glColorPointer.bad_type", glColorPointer(4, GL_TEXTURE_2D, 0, data));
    E("glColorPointer.negative_stride", glColorPointer(4, GL_FLOAT, -1, data));
    E("glColorPointer.ubyte_ok", glColorPointer(4, GL_UNSIGNED_BYTE, 0, data));
    E("glSecondaryColorPointer.size_4", glSecondaryColorPointer(4, GL_FLOAT, 0, data));
    E("glSecondaryColorPointer.bad_type", glSecondaryColorPointer(3, GL_TEXTURE_2D, 0, data));
    E("glSecondaryColorPointer.negative_stride", glSecondaryColorPointer(3, GL_FLOAT, -1, data));
    E("glSecondaryColorPointer.ok", glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 0, data));
    E("glIndexPointer.bad_type", glIndexPointer(GL_BYTE, 0, data));
    E("glIndexPointer.negative_stride", glIndexPointer(GL_INT, -1, data));
    E("glIndexPointer.ubyte_ok", glIndexPointer(GL_UNSIGNED_BYTE, 0, data));
    E("glTexCoordPointer.size_0", glTexCoordPointer(0, GL_FLOAT, 0, data));
    E("glTexCoordPointer.size_5", glTexCoordPointer(5, GL_FLOAT, 0, data));
    E("glTexCoordPointer.bad_type", glTexCoordPointer(2, GL_UNSIGNED_BYTE, 0, data));
    E("glTexCoordPointer.negative_stride", glTexCoordPointer(2, GL_FLOAT, -1, data));
    E("glTexCoordPointer.size_1_ok", glTexCoordPointer(1, GL_FLOAT, 0, data));
    E("glFogCoordPointer.bad_type", glFogCoordPointer(GL_INT, 0, data));
    E("glFogCoordPointer.negative_stride", glFogCoordPointer(GL_FLOAT, -1, data));
    E("glFogCoordPointer.double_ok", glFogCoordPointer(GL_DOUBLE, 0, data));
    E("glEdgeFlagPointer.negative_stride", glEdgeFlagPointer(-1, data));
    E("glEdgeFlagPointer.ok", glEdgeFlagPointer(0, data));

    E("glEnableClientState.bad", glEnableClientState(GL_TEXTURE_2D));
    E("glDisableClientState.bad", glDisableClientState(GL_LIGHTING));
    E("glEnableClientState.ok", glEnableClientState(GL_FOG_COORD_ARRAY));
    glDisableClientState(GL_FOG_COORD_ARRAY);
    BE("glEnableClientState.in_begin", glEnableClientState(GL_COLOR_ARRAY));
    check_int("glEnableClientState.unchanged", GL_COLOR_ARRAY);
    E("glInterleavedArrays.bad_format", glInterleavedArrays(GL_RGBA, 0, data));
    E("glInterleavedArrays.negative_stride", glInterleavedArrays(GL_V3F, -1, data));
    E("glInterleavedArrays.ok", glInterleavedArrays(GL_T2F_C4F_N3F_V3F, 0, data));
    check_int("glInterleavedArrays.texcoord_enabled", GL_TEXTURE_COORD_ARRAY);
    check_int("glInterleavedArrays.color_enabled", GL_COLOR_ARRAY);
    BE("glInterleavedArrays.in_begin", glInterleavedArrays(GL_V2F, 0, data));
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);

    glVertexPointer(3, GL_FLOAT, 0, data);
    glEnableClientState(GL_VERTEX_ARRAY);
    E("glDrawArrays.bad_mode", glDrawArrays(GL_POLYGON + 0x10, 0, 3));
    E("glDrawArrays.negative_count", glDrawArrays(GL_TRIANGLES, 0, -1));
    E("glDrawArrays.zero_ok", glDrawArrays(GL_TRIANGLES, 0, 0));
    E("glDrawArrays.ok", glDrawArrays(GL_TRIANGLES, 0, 3));
    BE("glDrawArrays.in_begin", glDrawArrays(GL_TRIANGLES, 0, 3));
    E("glDrawElements.bad_mode", glDrawElements(GL_POLYGON + 0x10, 3, GL_UNSIGNED_INT, idx));
    E("glDrawElements.negative_count", glDrawElements(GL_TRIANGLES, -1, GL_UNSIGNED_INT, idx));
    E("glDrawElements.bad_type", glDrawElements(GL_TRIANGLES, 3, GL_INT, idx));
    E("glDrawElements.float_type", glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, idx));
    E("glDrawElements.ok", glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, idx));
    BE("glDrawElements.in_begin", glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, idx));
    E("glDrawRangeElements.end_lt_start", glDrawRangeElements(GL_TRIANGLES, 3, 1, 3, GL_UNSIGNED_INT, idx));
    E("glDrawRangeElements.negative_count", glDrawRangeElements(GL_TRIANGLES, 0, 3, -1, GL_UNSIGNED_INT, idx));
    E("glDrawRangeElements.bad_mode", glDrawRangeElements(0x1234, 0, 3, 3, GL_UNSIGNED_INT, idx));
    E("glDrawRangeElements.bad_type", glDrawRangeElements(GL_TRIANGLES, 0, 3, 3, GL_SHORT, idx));
    E("glDrawRangeElements.ok", glDrawRangeElements(GL_TRIANGLES, 0, 3, 3, GL_UNSIGNED_INT, idx));
    BE("glDrawRangeElements.in_begin", glDrawRangeElements(GL_TRIANGLES, 0, 3, 3, GL_UNSIGNED_INT, idx));
    {
        GLint first[2] = {0, 3};
        GLsizei count[2] = {3, 3};
        GLsizei bad[2] = {3, -1};
        const GLvoid *ind[2] = {idx, idx};
        E("glMultiDrawArrays.ok", glMultiDrawArrays(GL_TRIANGLES, first, count, 2));
        E("glMultiDrawArrays.negative_primcount", glMultiDrawArrays(GL_TRIANGLES, first, count, -1));
        E("glMultiDrawArrays.negative_count", glMultiDrawArrays(GL_TRIANGLES, first, bad, 2));
        E("glMultiDrawArrays.bad_mode", glMultiDrawArrays(0x1234, first, count, 2));
        BE("glMultiDrawArrays.in_begin", glMultiDrawArrays(GL_TRIANGLES, first, count, 2));
        E("glMultiDrawElements.ok", glMultiDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, ind, 1));
        E("glMultiDrawElements.negative_primcount", glMultiDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, ind, -1));
        E("glMultiDrawElements.bad_type", glMultiDrawElements(GL_TRIANGLES, count, GL_INT, ind, 1));
        E("glMultiDrawElements.bad_mode", glMultiDrawElements(0x1234, count, GL_UNSIGNED_INT, ind, 1));
        BE("glMultiDrawElements.in_begin", glMultiDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, ind, 1));
    }
    E("glArrayElement.ok", glArrayElement(0));
    BE("glArrayElement.in_begin_ok", glArrayElement(1));

    /* Client attribute stack */
    BE("glPushClientAttrib.in_begin_ok_or_not", glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS));
    check_int("glPushClientAttrib.depth_after_begin", GL_CLIENT_ATTRIB_STACK_DEPTH);
    while (glGetError() != GL_NO_ERROR) {
    }
    {
        GLint depth = 0, cur = 0;
        glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &cur);
        for (int i = 0; i < cur; i++)
            glPopClientAttrib();
        glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &depth);
        for (int i = 0; i < depth; i++)
            glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
        E("glPushClientAttrib.overflow", glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT));
        check_int("glPushClientAttrib.overflow_depth", GL_CLIENT_ATTRIB_STACK_DEPTH);
        for (int i = 0; i < depth; i++)
            glPopClientAttrib();
        E("glPopClientAttrib.underflow", glPopClientAttrib());
        check_int("glPopClientAttrib.underflow_depth", GL_CLIENT_ATTRIB_STACK_DEPTH);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopClientAttrib();
    check_int("glPopClientAttrib.vertex_array_restored", GL_VERTEX_ARRAY);
    check_int("glPopClientAttrib.pixel_store_not_restored", GL_UNPACK_ALIGNMENT);
    return 0;
}
