/* GLX window test: clears a window through GLX 1.3 FBConfigs, reads the pixels back with
 * glReadPixels and with XGetImage (what was presented), draws to the front buffer, resizes
 * the window, and checks make-current rules across threads and the X errors of bad calls
 * (seen by an X error handler). Prints one line per failed check and
 * "glx_window: N checks, M failed"; exits 1 on any failure. */
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int checks, failed;
#define CHECK(cond, ...)                                                 \
    do {                                                                 \
        checks++;                                                        \
        if (!(cond)) {                                                   \
            failed++;                                                    \
            printf("FAIL line %d: ", __LINE__);                          \
            printf(__VA_ARGS__);                                         \
            printf("\n");                                                \
        }                                                                \
    } while (0)

static Display *dpy;
static GLXContext ctx;
static Window win;

static int near(int a, int b) { return abs(a - b) <= 1; }

/* The last X error (its code and GLX minor opcode), reset by expect_error. */
static int glx_error_base, last_error = -1, last_minor = -1;
static int record_error(Display *d, XErrorEvent *e) {
    (void)d;
    last_error = e->error_code;
    last_minor = e->minor_code;
    return 0;
}
static void expect_error(int code, int minor, const char *what) {
    CHECK(last_error == code && last_minor == minor, "%s: X error %d (minor %d), expected %d (minor %d)",
          what, last_error, last_minor, code, minor);
    last_error = last_minor = -1;
}

/* Checks every pixel of a w x h glReadPixels of the bound read buffer. */
static void check_gl_pixels(int w, int h, const int rgb[3], const char *what) {
    unsigned char *p = malloc((size_t)w * h * 4);
    int bad = 0;
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, p);
    for (int i = 0; i < w * h; i++)
        if (!near(p[4 * i], rgb[0]) || !near(p[4 * i + 1], rgb[1]) || !near(p[4 * i + 2], rgb[2]))
            bad++;
    CHECK(bad == 0, "%s: %d of %d pixels differ (first %d,%d,%d)", what, bad, w * h, p[0], p[1], p[2]);
    free(p);
}

static int channel(unsigned long px, unsigned long mask) {
    int shift = 0, bits = 0;
    while (mask && !(mask & 1)) { mask >>= 1; shift++; }
    while (mask & 1) { mask >>= 1; bits++; }
    return (int)(((px >> shift) & ((1ul << bits) - 1)) * 255 / ((1ul << bits) - 1));
}

/* Checks what the X server has in the window (the presented pixels). */
static void check_x_pixels(int w, int h, const int rgb[3], const char *what) {
    XImage *img = XGetImage(dpy, win, 0, 0, w, h, AllPlanes, ZPixmap);
    int bad = 0;
    CHECK(img != NULL, "%s: XGetImage failed", what);
    if (!img) return;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            unsigned long px = XGetPixel(img, x, y);
            if (!near(channel(px, img->red_mask), rgb[0]) ||
                !near(channel(px, img->green_mask), rgb[1]) ||
                !near(channel(px, img->blue_mask), rgb[2]))
                bad++;
        }
    CHECK(bad == 0, "%s: %d of %d presented pixels differ (first %06lx)", what, bad, w * h,
          XGetPixel(img, 0, 0));
    XDestroyImage(img);
}

static void *other_thread(void *arg) {
    (void)arg;
    /* ctx is current in the main thread: BadAccess, so False. */
    CHECK(!glXMakeCurrent(dpy, win, ctx), "a context current in another thread was made current");
    expect_error(BadAccess, 5 /* X_GLXMakeCurrent */, "make-current of a context current elsewhere");
    CHECK(glXGetCurrentContext() == NULL, "this thread has a current context");
    return NULL;
}

int main(void) {
    XInitThreads();
    dpy = XOpenDisplay(NULL);
    if (!dpy) { printf("FAIL: no display\n"); return 1; }
    int major = 0, minor = 0, event_base = 0;
    CHECK(glXQueryVersion(dpy, &major, &minor) && major == 1 && minor == 4, "version %d.%d", major, minor);
    CHECK(glXQueryExtension(dpy, &glx_error_base, &event_base), "no GLX");
    XSetErrorHandler(record_error);

    static const int attribs[] = {GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT,
                                  GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                                  GLX_DEPTH_SIZE, 24, GLX_DOUBLEBUFFER, True, None};
    int n = 0;
    GLXFBConfig *configs = glXChooseFBConfig(dpy, DefaultScreen(dpy), attribs, &n);
    CHECK(configs && n > 0, "no FBConfig");
    if (!configs) return 1;
    GLXFBConfig config = configs[0];
    XFree(configs);
    int v = 0;
    CHECK(glXGetFBConfigAttrib(dpy, config, GLX_DOUBLEBUFFER, &v) == Success && v == True, "doublebuffer %d", v);
    CHECK(glXGetFBConfigAttrib(dpy, config, GLX_DEPTH_SIZE, &v) == Success && v == 24, "depth %d", v);
    CHECK(glXGetFBConfigAttrib(dpy, config, 0x7777, &v) == GLX_BAD_ATTRIBUTE, "bad attribute accepted");
    int id = 0;
    glXGetFBConfigAttrib(dpy, config, GLX_FBCONFIG_ID, &id);
    const int by_id[] = {GLX_FBCONFIG_ID, id, None};
    configs = glXChooseFBConfig(dpy, DefaultScreen(dpy), by_id, &n);
    CHECK(configs && n == 1 && configs[0] == config, "GLX_FBCONFIG_ID lookup gave %d configs", n);
    XFree(configs);

    XVisualInfo *vi = glXGetVisualFromFBConfig(dpy, config);
    CHECK(vi != NULL, "no visual");
    if (!vi) return 1;
    XSetWindowAttributes swa;
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    swa.event_mask = StructureNotifyMask;
    swa.border_pixel = 0;
    win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, 64, 48, 0, vi->depth, InputOutput,
                        vi->visual, CWColormap | CWEventMask | CWBorderPixel, &swa);
    XMapWindow(dpy, win);
    XEvent ev;
    do XNextEvent(dpy, &ev); while (ev.type != MapNotify);
    XFree(vi);

    CHECK(glXCreateNewContext(dpy, (GLXFBConfig)(size_t)3, GLX_RGBA_TYPE, NULL, True) == NULL,
          "context of a bad config");
    expect_error(glx_error_base + 9 /* GLXBadFBConfig */, 24 /* X_GLXCreateNewContext */, "bad config");
    CHECK(glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, (GLXContext)(size_t)77, True) == NULL,
          "context sharing with a bad context");
    expect_error(glx_error_base + 0 /* GLXBadContext */, 24, "bad share context");
    ctx = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, NULL, True);
    CHECK(ctx != NULL, "no context");
    CHECK(glXIsDirect(dpy, ctx), "not direct");
    CHECK(glXQueryContext(dpy, ctx, GLX_FBCONFIG_ID, &v) == Success && v == id, "context config %d", v);
    CHECK(glXMakeContextCurrent(dpy, win, win, ctx), "make current failed");
    CHECK(glXGetCurrentContext() == ctx && glXGetCurrentDrawable() == win &&
          glXGetCurrentReadDrawable() == win && glXGetCurrentDisplay() == dpy, "current state");
    CHECK(strstr((const char *)glGetString(GL_VENDOR), "softgl") != NULL, "vendor %s", glGetString(GL_VENDOR));

    /* Back buffer: cleared, read back, swapped, presented. */
    const int magenta[3] = {255, 0, 64};
    glClearColor(1.0f, 0.0f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    check_gl_pixels(64, 48, magenta, "back buffer after clear");
    glXSwapBuffers(dpy, win);
    XSync(dpy, False);
    check_x_pixels(64, 48, magenta, "window after swap");
    glXSwapBuffers(dpy, 0x7654321);
    expect_error(glx_error_base + 2 /* GLXBadDrawable */, 11 /* X_GLXSwapBuffers */, "swap of a bad drawable");

    /* Front buffer: a glFlush presents it. */
    const int green[3] = {0, 255, 0};
    glDrawBuffer(GL_FRONT);
    glReadBuffer(GL_FRONT);
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
    XSync(dpy, False);
    check_gl_pixels(64, 48, green, "front buffer after clear");
    check_x_pixels(64, 48, green, "window after front-buffer flush");

    /* Resize: noticed at glViewport. */
    XResizeWindow(dpy, win, 80, 60);
    do XNextEvent(dpy, &ev); while (ev.type != ConfigureNotify);
    glViewport(0, 0, 80, 60);
    const int blue[3] = {0, 0, 255};
    glDrawBuffer(GL_BACK);
    glReadBuffer(GL_BACK);
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    check_gl_pixels(80, 60, blue, "back buffer after resize");
    glXSwapBuffers(dpy, win);
    XSync(dpy, False);
    check_x_pixels(80, 60, blue, "window after resize and swap");

    /* glXCopyContext: the colour-buffer group (clear colour) reaches a second context, and
     * a display list of the first is shared with a context created with it as share list. */
    glNewList(7, GL_COMPILE);
    glClearColor(0.0f, 1.0f, 1.0f, 1.0f);
    glEndList();
    GLXContext ctx2 = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, ctx, True);
    CHECK(ctx2 != NULL, "no sharing context");
    glXCopyContext(dpy, ctx, ctx2, GL_COLOR_BUFFER_BIT);
    CHECK(last_error == -1, "glXCopyContext: X error %d", last_error);
    glXCopyContext(dpy, ctx2, ctx, GL_COLOR_BUFFER_BIT);
    expect_error(BadAccess, 10 /* X_GLXCopyContext */, "copy into a current context");
    CHECK(glXMakeCurrent(dpy, win, ctx2), "make current ctx2");
    GLfloat cc[4] = {0};
    glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
    CHECK(cc[0] == 0.0f && cc[1] == 0.0f && cc[2] == 1.0f, "copied clear colour %g %g %g", cc[0], cc[1], cc[2]);
    CHECK(glIsList(7), "display list not shared");
    glCallList(7);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
    CHECK(cc[0] == 0.0f && cc[1] == 1.0f && cc[2] == 1.0f, "shared list's clear colour %g %g %g", cc[0], cc[1], cc[2]);
    CHECK(glXMakeCurrent(dpy, win, ctx), "make current ctx again");
    glXDestroyContext(dpy, ctx2);

    pthread_t t;
    pthread_create(&t, NULL, other_thread, NULL);
    pthread_join(t, NULL);

    /* Deferred destruction: the context stays current until released. */
    glXDestroyContext(dpy, ctx);
    CHECK(glXGetCurrentContext() == ctx, "destroyed current context no longer current");
    glClear(GL_COLOR_BUFFER_BIT);
    CHECK(glGetError() == GL_NO_ERROR, "destroyed-but-current context unusable");
    CHECK(!glXMakeCurrent(dpy, win, NULL), "NULL context with a drawable accepted");
    expect_error(BadMatch, 5, "NULL context with a drawable");
    CHECK(glXMakeCurrent(dpy, None, NULL), "release failed");
    CHECK(glXGetCurrentContext() == NULL && glXGetCurrentDrawable() == None, "still current");
    CHECK(!glXMakeCurrent(dpy, win, ctx), "destroyed context made current");
    expect_error(glx_error_base + 0, 5, "destroyed context");
    glXDestroyContext(dpy, ctx);
    expect_error(glx_error_base + 0, 4 /* X_GLXDestroyContext */, "destroying twice");
    CHECK(last_error == -1, "unexpected X error %d", last_error);

    XDestroyWindow(dpy, win);
    XCloseDisplay(dpy);
    printf("glx_window: %d checks, %d failed\n", checks, failed);
    return failed != 0;
}
