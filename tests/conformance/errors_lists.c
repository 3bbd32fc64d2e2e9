/* Errors of display lists (spec 5.4): glNewList, glEndList, glGenLists, glDeleteLists,
 * glCallLists, glListBase, glIsList, and which commands are executed rather than compiled. */
#include "check.h"

int main(void) {
    check_start();
    GLuint base;

    E("glNewList.zero_name", glNewList(0, GL_COMPILE));
    E("glNewList.bad_mode", glNewList(1, GL_COMPILE + 2));
    E("glNewList.bad_mode_enum", glNewList(1, GL_TEXTURE_2D));
    check_int("glNewList.not_compiling", GL_LIST_INDEX);
    E("glEndList.without_newlist", glEndList());
    glNewList(5, GL_COMPILE);
    E("glNewList.nested", glNewList(6, GL_COMPILE));
    check_int("glNewList.index_kept", GL_LIST_INDEX);
    check_int("glNewList.mode_kept", GL_LIST_MODE);
    E("glEndList.ok", glEndList());
    printf("glIsList.nested_not_made %d\n", glIsList(6));
    printf("glIsList.made %d\n", glIsList(5));
    BE("glNewList.in_begin", glNewList(7, GL_COMPILE));
    BE("glEndList.in_begin", glEndList());
    printf("glIsList.in_begin_not_made %d\n", glIsList(7));

    E("glGenLists.negative", base = glGenLists(-1));
    printf("glGenLists.negative_returns %u\n", base);
    E("glGenLists.zero", base = glGenLists(0));
    printf("glGenLists.zero_returns %u\n", base);
    E("glGenLists.ok", base = glGenLists(3));
    printf("glGenLists.ok_nonzero %d\n", base != 0);
    printf("glIsList.generated %d\n", glIsList(base));
    BE("glGenLists.in_begin", (void)glGenLists(1));
    E("glDeleteLists.negative", glDeleteLists(base, -1));
    printf("glIsList.after_negative_delete %d\n", glIsList(base));
    E("glDeleteLists.zero_ok", glDeleteLists(base, 0));
    E("glDeleteLists.unused_ok", glDeleteLists(100000, 10));
    BE("glDeleteLists.in_begin", glDeleteLists(base, 1));
    printf("glIsList.after_in_begin_delete %d\n", glIsList(base));
    E("glDeleteLists.ok", glDeleteLists(base, 3));
    printf("glIsList.after_delete %d\n", glIsList(base));
    BE("glIsList.in_begin", (void)glIsList(5));

    {
        GLubyte names[2] = {5, 5};
        E("glCallLists.negative", glCallLists(-1, GL_UNSIGNED_BYTE, names));
        E("glCallLists.bad_type", glCallLists(2, GL_DOUBLE, names));
        E("glCallLists.bad_type_enum", glCallLists(2, GL_TEXTURE_2D, names));
        E("glCallLists.2_bytes_ok", glCallLists(1, GL_2_BYTES, names));
        E("glCallLists.zero_ok", glCallLists(0, GL_UNSIGNED_BYTE, names));
        E("glCallList.undefined_ok", glCallList(12345));
        BE("glCallList.in_begin_ok", glCallList(5));
        BE("glCallLists.in_begin_ok", glCallLists(1, GL_UNSIGNED_BYTE, names));
    }
    BE("glListBase.in_begin", glListBase(10));
    check_int("glListBase.unchanged", GL_LIST_BASE);
    E("glListBase.ok", glListBase(3));
    check_int("glListBase.value", GL_LIST_BASE);
    glListBase(0);

    /* A command with an error is compiled, and raises its error when the list is executed. */
    glNewList(20, GL_COMPILE);
    printf("glNewList.compile_error_deferred 0x%04x\n", (glEnable(0x1234), glGetError()));
    glEndList();
    E("glCallList.error_on_execute", glCallList(20));
    /* Commands executed immediately while compiling (5.4): their errors are immediate. */
    glNewList(21, GL_COMPILE);
    E("glNewList.genlists_immediate", (void)glGenLists(-1));
    E("glNewList.deletelists_immediate", glDeleteLists(1, -1));
    E("glNewList.readpixels_immediate", glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    E("glNewList.pixelstore_immediate", glPixelStorei(GL_UNPACK_ALIGNMENT, 3));
    E("glNewList.isenabled_immediate", (void)glIsEnabled(0x1234));
    E("glNewList.finish_compiled", glFinish());
    glEndList();
    E("glCallList.immediate_not_compiled", glCallList(21));
    /* GL_COMPILE_AND_EXECUTE reports the error once, when executing */
    glNewList(22, GL_COMPILE_AND_EXECUTE);
    E("glNewList.compile_and_execute_error", glEnable(0x1234));
    glEndList();
    E("glCallList.compile_and_execute_replay", glCallList(22));
    /* Recursion is bounded by GL_MAX_LIST_NESTING without error */
    glNewList(23, GL_COMPILE);
    glCallList(23);
    glEndList();
    E("glCallList.self_recursion", glCallList(23));
    /* glBegin in a list, glEnd outside */
    glNewList(24, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glEndList();
    glCallList(24);
    E("glEnd.after_list_begin", glEnd());
    return 0;
}
