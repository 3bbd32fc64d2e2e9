/* Errors of buffer objects (spec 2.9): glBindBuffer, glBufferData, glBufferSubData,
 * glGetBufferSubData, glMapBuffer, glUnmapBuffer, glGetBufferParameteriv,
 * glGetBufferPointerv, glGenBuffers, glDeleteBuffers, glIsBuffer, and drawing from a mapped
 * buffer. */
#include "check.h"

int main(void) {
    check_start();
    GLuint b[2];
    GLubyte bytes[64] = {0};
    GLint v = -1;
    void *p;

    E("glGenBuffers.negative", glGenBuffers(-1, b));
    E("glGenBuffers.ok", glGenBuffers(2, b));
    BE("glGenBuffers.in_begin", glGenBuffers(1, b));
    E("glBindBuffer.bad_target", glBindBuffer(GL_TEXTURE_2D, b[0]));
    E("glBindBuffer.pixel_pack_ok", glBindBuffer(GL_PIXEL_PACK_BUFFER, 0));
    BE("glBindBuffer.in_begin", glBindBuffer(GL_ARRAY_BUFFER, b[0]));
    check_int("glBindBuffer.unchanged", GL_ARRAY_BUFFER_BINDING);
    printf("glIsBuffer.not_bound_yet %d\n", glIsBuffer(b[0]));

    E("glBufferData.no_buffer_bound", glBufferData(GL_ARRAY_BUFFER, 16, NULL, GL_STATIC_DRAW));
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    printf("glIsBuffer.bound %d\n", glIsBuffer(b[0]));
    E("glBufferData.bad_target", glBufferData(GL_TEXTURE_2D, 16, NULL, GL_STATIC_DRAW));
    E("glBufferData.bad_usage", glBufferData(GL_ARRAY_BUFFER, 16, NULL, GL_STATIC_DRAW + 3));
    E("glBufferData.bad_usage_enum", glBufferData(GL_ARRAY_BUFFER, 16, NULL, GL_TEXTURE_2D));
    E("glBufferData.negative_size", glBufferData(GL_ARRAY_BUFFER, -1, NULL, GL_STATIC_DRAW));
    E("glBufferData.huge_size", glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)1 << 62, NULL, GL_STATIC_DRAW));
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
    printf("glBufferData.size_unchanged %d\n", v);
    E("glBufferData.ok", glBufferData(GL_ARRAY_BUFFER, 64, bytes, GL_DYNAMIC_COPY));
    BE("glBufferData.in_begin", glBufferData(GL_ARRAY_BUFFER, 16, NULL, GL_STATIC_DRAW));
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
    printf("glBufferData.size %d\n", v);

    E("glBufferSubData.bad_target", glBufferSubData(GL_TEXTURE_2D, 0, 4, bytes));
    E("glBufferSubData.negative_offset", glBufferSubData(GL_ARRAY_BUFFER, -1, 4, bytes));
    E("glBufferSubData.negative_size", glBufferSubData(GL_ARRAY_BUFFER, 0, -4, bytes));
    E("glBufferSubData.past_end", glBufferSubData(GL_ARRAY_BUFFER, 60, 8, bytes));
    E("glBufferSubData.to_end_ok", glBufferSubData(GL_ARRAY_BUFFER, 60, 4, bytes));
    E("glBufferSubData.no_buffer_bound", glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, 4, bytes));
    BE("glBufferSubData.in_begin", glBufferSubData(GL_ARRAY_BUFFER, 0, 4, bytes));
    E("glGetBufferSubData.bad_target", glGetBufferSubData(GL_TEXTURE_2D, 0, 4, bytes));
    E("glGetBufferSubData.past_end", glGetBufferSubData(GL_ARRAY_BUFFER, 62, 4, bytes));
    E("glGetBufferSubData.negative_offset", glGetBufferSubData(GL_ARRAY_BUFFER, -2, 4, bytes));
    E("glGetBufferSubData.no_buffer_bound", glGetBufferSubData(GL_PIXEL_UNPACK_BUFFER, 0, 4, bytes));
    E("glGetBufferSubData.ok", glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, bytes));
    BE("glGetBufferSubData.in_begin", glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, bytes));

    E("glGetBufferParameteriv.bad_target", glGetBufferParameteriv(GL_TEXTURE_2D, GL_BUFFER_SIZE, &v));
    E("glGetBufferParameteriv.bad_pname", glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_TEXTURE_2D, &v));
    E("glGetBufferParameteriv.usage", glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE, &v));
    printf("glGetBufferParameteriv.usage_value 0x%04x\n", v);
    E("glGetBufferParameteriv.no_buffer_bound", glGetBufferParameteriv(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_SIZE, &v));
    BE("glGetBufferParameteriv.in_begin", glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v));
    E("glGetBufferPointerv.bad_target", glGetBufferPointerv(GL_TEXTURE_2D, GL_BUFFER_MAP_POINTER, &p));
    E("glGetBufferPointerv.bad_pname", glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &p));
    E("glGetBufferPointerv.no_buffer_bound", glGetBufferPointerv(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p));
    p = (void *)1;
    E("glGetBufferPointerv.unmapped", glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p));
    printf("glGetBufferPointerv.unmapped_null %d\n", p == NULL);
    BE("glGetBufferPointerv.in_begin", glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p));

    E("glMapBuffer.bad_target", (void)glMapBuffer(GL_TEXTURE_2D, GL_READ_ONLY));
    E("glMapBuffer.bad_access", (void)glMapBuffer(GL_ARRAY_BUFFER, GL_STATIC_DRAW));
    E("glMapBuffer.no_buffer_bound", (void)glMapBuffer(GL_ELEMENT_ARRAY_BUFFER, GL_READ_ONLY));
    BE("glMapBuffer.in_begin", (void)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE));
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &v);
    printf("glMapBuffer.not_mapped %d\n", v);
    E("glUnmapBuffer.not_mapped", (void)glUnmapBuffer(GL_ARRAY_BUFFER));
    E("glMapBuffer.ok", p = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE));
    printf("glMapBuffer.pointer_nonnull %d\n", p != NULL);
    E("glMapBuffer.already_mapped", (void)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE));
    E("glBufferSubData.mapped", glBufferSubData(GL_ARRAY_BUFFER, 0, 4, bytes));
    E("glGetBufferSubData.mapped", glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, bytes));
    glVertexPointer(2, GL_FLOAT, 0, (void *)0);
    glEnableClientState(GL_VERTEX_ARRAY);
    E("glDrawArrays.mapped_buffer", glDrawArrays(GL_POINTS, 0, 1));
    E("glArrayElement.mapped_buffer", (glBegin(GL_POINTS), glArrayElement(0), glEnd()));
    {
        GLuint i0 = 0;
        E("glDrawElements.mapped_buffer", glDrawElements(GL_POINTS, 1, GL_UNSIGNED_INT, &i0));
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    BE("glUnmapBuffer.in_begin", (void)glUnmapBuffer(GL_ARRAY_BUFFER));
    E("glUnmapBuffer.bad_target", (void)glUnmapBuffer(GL_TEXTURE_2D));
    E("glUnmapBuffer.ok", printf("glUnmapBuffer.returns %d\n", glUnmapBuffer(GL_ARRAY_BUFFER)));
    E("glUnmapBuffer.no_buffer_bound", (void)glUnmapBuffer(GL_ELEMENT_ARRAY_BUFFER));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, 4, NULL, GL_STATIC_DRAW);
    glEnableClientState(GL_VERTEX_ARRAY);
    E("glDrawElements.from_buffer_ok", glDrawElements(GL_POINTS, 1, GL_UNSIGNED_INT, 0));
    glDisableClientState(GL_VERTEX_ARRAY);

    E("glDeleteBuffers.negative", glDeleteBuffers(-1, b));
    BE("glDeleteBuffers.in_begin", glDeleteBuffers(2, b));
    printf("glIsBuffer.not_deleted %d\n", glIsBuffer(b[0]));
    E("glDeleteBuffers.ok", glDeleteBuffers(2, b));
    check_int("glDeleteBuffers.unbinds", GL_ARRAY_BUFFER_BINDING);
    printf("glIsBuffer.deleted %d\n", glIsBuffer(b[0]));
    BE("glIsBuffer.in_begin", (void)glIsBuffer(b[0]));
    return 0;
}
