/* Share lists (OSMesaCreateContextExt's sharelist, as GLX 1.4 sections 2.4 and 2.5): a second
 * context created sharing with the first calls a display list compiled in the first, sees its
 * texture and buffer objects (not its default texture, list base or query objects), and
 * deletes the list for both. Not an error check: each line prints values that must match. */
#include "check.h"

static GLubyte second_buffer[64 * 64 * 4];

static void print_pixel(const char *name, int x, int y) {
    GLubyte p[4] = {0, 0, 0, 0};
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    printf("%s %d %d %d %d\n", name, p[0], p[1], p[2], p[3]);
}

int main(void) {
    check_start();
    OSMesaContext a = OSMesaGetCurrentContext();
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glColor3f(1.0f, 0.0f, 0.0f);
    glRectf(-1.0f, -1.0f, 0.0f, 1.0f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glRectf(0.0f, -1.0f, 1.0f, 1.0f);
    glEndList();
    glListBase(3);

    GLubyte texels[16] = {10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150, 160};
    glBindTexture(GL_TEXTURE_2D, 5);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glBindTexture(GL_TEXTURE_2D, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);

    GLuint buf;
    glGenBuffers(1, &buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf);
    GLubyte bytes[4] = {1, 2, 3, 4};
    glBufferData(GL_ARRAY_BUFFER, 4, bytes, GL_STATIC_DRAW);

    GLuint query;
    glGenQueries(1, &query);
    glBeginQuery(GL_SAMPLES_PASSED, query);
    glEndQuery(GL_SAMPLES_PASSED);
    printf("a.error 0x%04x\n", glGetError());

    OSMesaContext b = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, a);
    printf("b.created %d\n", b != NULL);
    if (!b || !OSMesaMakeCurrent(b, second_buffer, GL_UNSIGNED_BYTE, 64, 64)) {
        return 1;
    }
    printf("b.is_list %d\n", glIsList(list));
    check_int("b.list_base", GL_LIST_BASE);
    glCallList(list);
    print_pixel("b.call_list.left", 10, 32);
    print_pixel("b.call_list.right", 50, 32);
    GLuint more = glGenLists(1);
    printf("b.gen_lists_skips_shared %d\n", more != list);

    printf("b.is_texture %d\n", glIsTexture(5));
    GLint width = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
    printf("b.default_texture_width %d\n", width);
    glBindTexture(GL_TEXTURE_2D, 5);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
    printf("b.shared_texture_width %d\n", width);
    GLubyte got[16] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, got);
    printf("b.shared_texels %d %d %d\n", got[0], got[7], got[15]);

    printf("b.is_buffer %d\n", glIsBuffer(buf));
    glBindBuffer(GL_ARRAY_BUFFER, buf);
    GLubyte back[4] = {0};
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, back);
    printf("b.buffer_data %d %d %d %d\n", back[0], back[1], back[2], back[3]);
    printf("b.is_query %d\n", glIsQuery(query));

    printf("b.error 0x%04x\n", glGetError());
    E("b.delete_lists", glDeleteLists(list, 1));

    OSMesaMakeCurrent(a, check_buffer, GL_UNSIGNED_BYTE, 64, 64);
    printf("a.is_list_after_delete_in_b %d\n", glIsList(list));
    printf("a.is_list_of_b %d\n", glIsList(more));
    print_pixel("a.untouched", 10, 32);

    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    OSMesaMakeCurrent(c, second_buffer, GL_UNSIGNED_BYTE, 64, 64);
    printf("c.unshared_is_list %d\n", glIsList(more));
    printf("c.unshared_is_texture %d\n", glIsTexture(5));
    printf("c.error 0x%04x\n", glGetError());

    /* The group outlives the context it came from. */
    OSMesaMakeCurrent(b, second_buffer, GL_UNSIGNED_BYTE, 64, 64);
    OSMesaDestroyContext(a);
    printf("b.is_list_after_destroying_a %d\n", glIsList(more));
    OSMesaDestroyContext(c);
    OSMesaDestroyContext(b);
    return 0;
}
