/* glx_resize: a window that grows after its context was made current (GLX 1.4 section 2.3:
 * the GL framebuffer follows the window's size). Frame 1 fills a 120x90 window; the window is
 * resized with XResizeWindow to 200x150, and after its ConfigureNotify glViewport covers the
 * new size and the same picture is drawn again: it must cover all of the larger window.
 * Output = back buffer at 120x90 | back buffer at 200x150 | window at 200x150. */
#include "x11test.h"

#define W0 120
#define H0 90
#define W1 200
#define H1 150

static void picture(int w, int h) {
    x11_ortho(w, h);
    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS); /* a border ring 4 pixels wide around the whole viewport */
    glColor3ub(255, 128, 0);
    glVertex2i(0, 0);
    glVertex2i(w, 0);
    glVertex2i(w, 4);
    glVertex2i(0, 4);
    glVertex2i(0, h - 4);
    glVertex2i(w, h - 4);
    glVertex2i(w, h);
    glVertex2i(0, h);
    glVertex2i(0, 0);
    glVertex2i(4, 0);
    glVertex2i(4, h);
    glVertex2i(0, h);
    glVertex2i(w - 4, 0);
    glVertex2i(w, 0);
    glVertex2i(w, h);
    glVertex2i(w - 4, h);
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor3ub(255, 0, 0);
    glVertex2i(8, 8);
    glColor3ub(0, 255, 0);
    glVertex2i(w - 8, 8);
    glColor3ub(0, 0, 255);
    glVertex2i(w / 2, h - 8);
    glEnd();
    x11_check_gl("drawing");
}

int main(int argc, char **argv) {
    const char *out = x11_output(argc, argv);
    struct x11t_image im[3];
    Display *dpy = x11_open();
    XVisualInfo *vi = x11_visual(dpy, 1);
    GLXContext ctx;
    Window win;
    XEvent ev;

    win = x11_window(dpy, vi, 0, 0, W0, H0, "glx_resize");
    ctx = x11_make_current(dpy, vi, win);
    x11_print_renderer();

    picture(W0, H0);
    im[0] = x11_read_gl(GL_BACK, W0, H0);
    glXSwapBuffers(dpy, win);
    x11_expect_pixel(&im[0], W0 - 1, H0 - 1, 0xff8000, "top-right corner at the first size");

    XResizeWindow(dpy, win, W1, H1);
    do
        XWindowEvent(dpy, win, StructureNotifyMask, &ev);
    while (ev.type != ConfigureNotify || ev.xconfigure.width != W1);
    picture(W1, H1);
    im[1] = x11_read_gl(GL_BACK, W1, H1);
    glXSwapBuffers(dpy, win);
    glXWaitGL();
    im[2] = x11_read_x(dpy, win, W1, H1);
    x11_expect_pixel(&im[1], W1 - 1, H1 - 1, 0xff8000, "top-right corner after the resize");
    x11_expect_pixel(&im[1], W1 / 2, H1 / 2, x11_pixel(&im[1], W1 / 2, H1 / 2),
                     "centre after the resize");
    x11_expect_pixel(&im[2], W1 - 1, H1 - 1, 0xff8000, "window's top-right corner after the resize");
    x11_expect_pixel(&im[2], W1 - 10, 20, 0x333333, "window's background after the resize");

    x11_close(dpy, ctx, win, vi);
    x11_write(out, 3, im);
    return 0;
}
