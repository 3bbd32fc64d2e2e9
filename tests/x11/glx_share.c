/* glx_share: display lists and texture objects shared between contexts (GLX 1.4 section
 * 3.3.7: glXCreateContext's share_list). Context A compiles a list and creates a texture;
 * context B, created sharing with A, calls the list and draws with the texture; context C
 * shares nothing and must not see them. Then B deletes the list and A must see it gone.
 * Output = B's rendering | C's rendering (the same drawing code, on the same window). */
#include "x11test.h"

#define W 128
#define H 128

static void draw(GLuint list, GLuint tex) {
    x11_ortho(W, H);
    glClearColor(0.15f, 0.15f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(list); /* nothing when the list does not exist (spec 5.4) */
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glColor3ub(255, 255, 255);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex2i(64, 64);
    glTexCoord2f(1, 0);
    glVertex2i(120, 64);
    glTexCoord2f(1, 1);
    glVertex2i(120, 120);
    glTexCoord2f(0, 1);
    glVertex2i(64, 120);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    x11_check_gl("drawing");
}

int main(int argc, char **argv) {
    const char *out = x11_output(argc, argv);
    static GLubyte checker[4 * 4 * 3];
    struct x11t_image im[2];
    Display *dpy = x11_open();
    XVisualInfo *vi = x11_visual(dpy, 1);
    GLXContext a, b, c;
    GLuint list, tex;
    Window win;
    int i;

    win = x11_window(dpy, vi, 0, 0, W, H, "glx_share");
    a = glXCreateContext(dpy, vi, NULL, True);
    b = glXCreateContext(dpy, vi, a, True);
    c = glXCreateContext(dpy, vi, NULL, True);
    if (!a || !b || !c)
        x11_fail("glXCreateContext failed");

    if (!glXMakeCurrent(dpy, win, a))
        x11_fail("glXMakeCurrent(A) failed");
    x11_print_renderer();
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glColor3ub(255, 60, 0);
    glVertex2i(8, 8);
    glColor3ub(0, 200, 60);
    glVertex2i(120, 8);
    glColor3ub(60, 0, 255);
    glVertex2i(8, 120);
    glEnd();
    glEndList();
    for (i = 0; i < 16; i++) {
        GLubyte v = ((i ^ (i >> 2)) & 1) ? 255 : 40;
        checker[3 * i] = v, checker[3 * i + 1] = (GLubyte)(255 - v / 2), checker[3 * i + 2] = 0;
    }
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glFinish();
    x11_check_gl("compiling in A");

    if (!glXMakeCurrent(dpy, win, b))
        x11_fail("glXMakeCurrent(B) failed");
    x11_expect(glIsList(list) == GL_TRUE, "B sees A's display list");
    x11_expect(glIsTexture(tex) == GL_TRUE, "B sees A's texture");
    draw(list, tex);
    im[0] = x11_read_gl(GL_BACK, W, H);
    x11_expect_pixel(&im[0], 2, H - 3, 0x262626, "background in B");

    if (!glXMakeCurrent(dpy, win, c))
        x11_fail("glXMakeCurrent(C) failed");
    x11_expect(glIsList(list) == GL_FALSE, "C does not see A's display list");
    x11_expect(glIsTexture(tex) == GL_FALSE, "C does not see A's texture");
    draw(list, tex);
    im[1] = x11_read_gl(GL_BACK, W, H);
    x11_expect_pixel(&im[1], 20, 20, 0x262626, "no triangle in C");
    x11_expect_pixel(&im[1], 80, 80, 0xffffff, "untextured white quad in C");

    if (!glXMakeCurrent(dpy, win, b))
        x11_fail("glXMakeCurrent(B) failed");
    glDeleteLists(list, 1);
    glFinish();
    if (!glXMakeCurrent(dpy, win, a))
        x11_fail("glXMakeCurrent(A) failed");
    x11_expect(glIsList(list) == GL_FALSE, "A sees the list B deleted gone");
    x11_expect(glIsTexture(tex) == GL_TRUE, "the texture is still there for A");

    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, c);
    glXDestroyContext(dpy, b);
    x11_close(dpy, a, win, vi);
    x11_write(out, 2, im);
    return 0;
}
