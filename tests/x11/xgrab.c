/* xgrab: not a test program but a tool of the glxgears test. `xgrab NAME OUT.pam` waits
 * (up to 60 s) until a top-level window named NAME is viewable, reads it with XGetImage,
 * writes it to OUT.pam and then sends the window an Escape key press, which makes glxgears
 * leave its event loop and exit normally. Exit status 0 when all of that was done. */
#include "x11test.h"
#include <X11/keysym.h>
#include <unistd.h>

static Window find(Display *dpy, const char *name) {
    Window root_ret, parent, *kids = NULL, found = 0;
    unsigned n = 0, i;
    if (!XQueryTree(dpy, DefaultRootWindow(dpy), &root_ret, &parent, &kids, &n))
        return 0;
    for (i = 0; i < n && !found; i++) {
        char *wm = NULL;
        XWindowAttributes a;
        if (XFetchName(dpy, kids[i], &wm) && wm && strcmp(wm, name) == 0 &&
            XGetWindowAttributes(dpy, kids[i], &a) && a.map_state == IsViewable)
            found = kids[i];
        if (wm)
            XFree(wm);
    }
    if (kids)
        XFree(kids);
    return found;
}

int main(int argc, char **argv) {
    Display *dpy;
    Window win = 0;
    XWindowAttributes a;
    XEvent ev;
    struct x11t_image im;
    int tries;

    if (argc != 3)
        x11_fail("usage: xgrab WINDOW-NAME OUT.pam");
    dpy = XOpenDisplay(NULL);
    if (!dpy)
        x11_fail("cannot open display");
    for (tries = 0; tries < 600 && !win; tries++) {
        win = find(dpy, argv[1]);
        if (!win)
            usleep(100000);
    }
    if (!win)
        x11_fail("no viewable window named %s", argv[1]);
    XGetWindowAttributes(dpy, win, &a);
    im = x11_read_x(dpy, win, a.width, a.height);
    x11_write(argv[2], 1, &im);

    memset(&ev, 0, sizeof ev);
    ev.xkey.type = KeyPress;
    ev.xkey.display = dpy;
    ev.xkey.window = win;
    ev.xkey.root = DefaultRootWindow(dpy);
    ev.xkey.same_screen = True;
    ev.xkey.keycode = XKeysymToKeycode(dpy, XK_Escape);
    XSendEvent(dpy, win, True, KeyPressMask, &ev);
    XSync(dpy, False);
    XCloseDisplay(dpy);
    return 0;
}
