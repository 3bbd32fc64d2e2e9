/* glx_frontback: the front and back buffers of a double-buffered window (GLX 1.4 section
 * 3.3.10, GL 1.5 section 4.2.1). Frame A is drawn into GL_BACK and swapped; frame B is drawn
 * into GL_BACK: the window must show A, GL_BACK hold B and GL_FRONT hold A (what the window
 * shows). After a second swap the window and GL_FRONT show B. Last, a rectangle is drawn
 * straight into GL_FRONT and flushed: without a swap it is on the window, over frame B.
 * Output = back before the 2nd swap | window before it | window after it. The GL_FRONT
 * read-backs are compared with the window read-backs (XGetImage) in the program. */
#include "x11test.h"

#define W 100
#define H 80

static void frame_a(void) {
    glClearColor(0, 0, 0.8f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3ub(255, 40, 40);
    glBegin(GL_TRIANGLES);
    glVertex2i(10, 10);
    glVertex2i(90, 10);
    glVertex2i(50, 70);
    glEnd();
}

static void frame_b(void) {
    glClearColor(0, 0.6f, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3ub(255, 255, 0);
    glRecti(20, 20, 60, 60);
}

int main(int argc, char **argv) {
    const char *out = x11_output(argc, argv);
    struct x11t_image im[3], front, window;
    Display *dpy = x11_open();
    XVisualInfo *vi = x11_visual(dpy, 1);
    GLXContext ctx;
    Window win;
    GLint dbl = 0;

    win = x11_window(dpy, vi, 0, 0, W, H, "glx_frontback");
    ctx = x11_make_current(dpy, vi, win);
    x11_print_renderer();
    glGetIntegerv(GL_DOUBLEBUFFER, &dbl);
    x11_expect(dbl == GL_TRUE, "GL_DOUBLEBUFFER is true");
    x11_ortho(W, H);

    glDrawBuffer(GL_BACK);
    frame_a();
    glXSwapBuffers(dpy, win);
    frame_b();
    im[0] = x11_read_gl(GL_BACK, W, H);
    front = x11_read_gl(GL_FRONT, W, H);
    glXWaitGL();
    im[1] = x11_read_x(dpy, win, W, H);
    x11_expect_pixel(&im[0], 2, 2, 0x009900, "back holds frame B");
    x11_expect_pixel(&im[0], 40, 40, 0xffff00, "back holds frame B's square");
    x11_expect_pixel(&im[1], 2, 2, 0x0000cc, "the window shows frame A");
    x11_expect_pixel(&im[1], 50, 30, 0xff2828, "the window shows frame A's triangle");
    if (!x11_skipped("front_read"))
        x11_expect_same(&front, &im[1], "GL_FRONT is what the window shows (frame A)");

    glXSwapBuffers(dpy, win);
    front = x11_read_gl(GL_FRONT, W, H);
    glXWaitGL();
    im[2] = x11_read_x(dpy, win, W, H);
    x11_expect_same(&im[2], &im[0], "the window shows frame B after the swap");
    if (!x11_skipped("front_read"))
        x11_expect_same(&front, &im[2], "GL_FRONT is frame B after the swap");

    if (!x11_skipped("front_read")) {
        glDrawBuffer(GL_FRONT);
        glColor3ub(255, 255, 255);
        glRecti(70, 50, 95, 75);
        glFlush();
        front = x11_read_gl(GL_FRONT, W, H);
        glXWaitGL();
        window = x11_read_x(dpy, win, W, H);
        x11_expect_pixel(&front, 80, 60, 0xffffff, "front-buffer rectangle in GL_FRONT");
        x11_expect_pixel(&window, 80, 60, 0xffffff, "front-buffer rectangle on the window");
        x11_expect_pixel(&window, 40, 40, 0xffff00, "the rest of frame B is still on the window");
        x11_expect_same(&front, &window, "GL_FRONT is the window after drawing into it");
    }
    x11_check_gl("drawing");

    x11_close(dpy, ctx, win, vi);
    x11_write(out, 3, im);
    return 0;
}
