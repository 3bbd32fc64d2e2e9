/* late_frame: for crates/cli/tests/remote_late_frame.rs. A plain GLX program that draws two
 * frames into a double-buffered 64x48 window named "late_frame" (red, then green), swaps
 * after each, prints "swapped", and then only waits in XNextEvent until a key press, making
 * no GL call. In remote mode swaps are pipelined (a swap's frame is read at the next swap),
 * so the green frame is still pending when the program goes to sleep: softgl's own thread
 * must show it (capi remote::glx, glx::present::side). Exit status 0 on a key press. */
#include <GL/glx.h>
#include <GL/gl.h>
#include <X11/Xlib.h>
#include <stdio.h>

int main(void) {
    int attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8,
                   GLX_BLUE_SIZE, 8, None};
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) {
        fprintf(stderr, "late_frame: no display\n");
        return 1;
    }
    XVisualInfo *vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    if (!vi) {
        fprintf(stderr, "late_frame: no double-buffered RGB visual\n");
        return 1;
    }
    Window root = RootWindow(dpy, vi->screen);
    XSetWindowAttributes swa = {0};
    swa.colormap = XCreateColormap(dpy, root, vi->visual, AllocNone);
    swa.event_mask = StructureNotifyMask | KeyPressMask;
    Window win = XCreateWindow(dpy, root, 0, 0, 64, 48, 0, vi->depth, InputOutput, vi->visual,
                               CWColormap | CWEventMask, &swa);
    XStoreName(dpy, win, "late_frame");
    XMapWindow(dpy, win);
    XEvent ev;
    do
        XNextEvent(dpy, &ev);
    while (ev.type != MapNotify);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!ctx || !glXMakeCurrent(dpy, win, ctx)) {
        fprintf(stderr, "late_frame: no context\n");
        return 1;
    }
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glXSwapBuffers(dpy, win);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glXSwapBuffers(dpy, win);
    printf("swapped\n");
    fflush(stdout);
    do
        XNextEvent(dpy, &ev);
    while (ev.type != KeyPress);
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XCloseDisplay(dpy);
    return 0;
}
