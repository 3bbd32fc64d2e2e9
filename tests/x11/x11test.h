/* x11test.h: the shared harness of the X11 test programs (the .c files of tests/x11).
 *
 * Each program opens windows or pixmaps on the X server named by DISPLAY (a private Xvfb the
 * test starts), renders something fully deterministic through GLX (freeglut or plain Xlib),
 * reads it back with glReadPixels and, for what was presented, with XGetImage, and writes all
 * the read-backs side by side as one PAM file to argv[1] (P7, RGB_ALPHA, rows top to bottom,
 * alpha always 255 since the windows have no alpha channel). It also checks a few values
 * itself (x11_expect) and exits non-zero with a message on stderr when one is wrong, so a
 * program fails loudly even before its image is compared.
 *
 * The same binary runs on Mesa (llvmpipe: the references, scripts/gen-x11-refs.sh) and on
 * softgl (LD_LIBRARY_PATH=build/lib, crates/imagetest/tests/x11_programs.rs). It prints
 * "renderer=<GL_RENDERER>" on stdout so the test can check which one it ran on.
 */
#ifndef SOFTGL_X11TEST_H
#define SOFTGL_X11TEST_H

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/freeglut.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define X11T_UNUSED __attribute__((unused))

/* An RGBA8 image, rows top to bottom. */
struct x11t_image {
    int w, h;
    unsigned char *rgba;
};

X11T_UNUSED static void x11_fail(const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "x11test: ");
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
    va_end(ap);
    exit(1);
}

/* Stops the program when a GL error is pending, naming the step that caused it. */
X11T_UNUSED static void x11_check_gl(const char *where) {
    GLenum err = glGetError();
    if (err != GL_NO_ERROR)
        x11_fail("GL error 0x%04x after %s", err, where);
}

/* How many x11_expect / x11_expect_pixel checks failed. A failed check is reported at once
 * but does not stop the program: the image is still written (so it can be compared and looked
 * at), and then x11_write exits with status 1. */
static int x11_failed_checks;

X11T_UNUSED static void x11_expect(int ok, const char *what) {
    if (!ok) {
        fprintf(stderr, "x11test: check failed: %s\n", what);
        x11_failed_checks++;
    }
}

X11T_UNUSED static struct x11t_image x11_image_new(int w, int h) {
    struct x11t_image im = {w, h, calloc((size_t)w * h, 4)};
    if (!im.rgba)
        x11_fail("out of memory");
    return im;
}

/* The pixel at (x, y) counted from the bottom-left, like GL, as 0xRRGGBB. */
X11T_UNUSED static unsigned x11_pixel(const struct x11t_image *im, int x, int y) {
    const unsigned char *p = im->rgba + ((size_t)(im->h - 1 - y) * im->w + x) * 4;
    return (unsigned)p[0] << 16 | (unsigned)p[1] << 8 | p[2];
}

/* Checks that the pixel at GL coordinates (x, y) of `im` is `rgb` within 8 levels per
 * channel: used for values the program knows exactly (clear colours, flat rectangles). */
X11T_UNUSED static void x11_expect_pixel(const struct x11t_image *im, int x, int y, unsigned rgb,
                                         const char *what) {
    unsigned got = x11_pixel(im, x, y);
    int c;
    for (c = 0; c < 3; c++) {
        int a = (int)(got >> (8 * c) & 255), b = (int)(rgb >> (8 * c) & 255);
        if (a - b > 8 || b - a > 8) {
            fprintf(stderr, "x11test: check failed: %s: pixel (%d,%d) is #%06x, expected #%06x\n",
                    what, x, y, got, rgb);
            x11_failed_checks++;
            return;
        }
    }
}

/* Checks that two read-backs of the same buffer agree within 2 levels per channel (e.g.
 * XGetImage of a pixmap and glReadPixels of it): the one that is not in the output image is
 * compared with the one that is, so it is checked against Mesa's reference too. */
X11T_UNUSED static void x11_expect_same(const struct x11t_image *a, const struct x11t_image *b,
                                        const char *what) {
    size_t i, n = (size_t)a->w * a->h * 4;
    if (a->w != b->w || a->h != b->h) {
        x11_expect(0, what);
        return;
    }
    for (i = 0; i < n; i++) {
        int d = (int)a->rgba[i] - (int)b->rgba[i];
        if (d > 2 || d < -2) {
            int px = (int)(i / 4);
            fprintf(stderr,
                    "x11test: check failed: %s: pixel (%d,%d) from the top differs in channel %d "
                    "(%d vs %d)\n",
                    what, px % a->w, px / a->w, (int)(i % 4), a->rgba[i], b->rgba[i]);
            x11_failed_checks++;
            return;
        }
    }
}

/* True when check group `name` is switched off by X11TEST_SKIP (a comma-separated list).
 * Only the reference run on Mesa does that, for the few things llvmpipe's GLX is known to
 * get wrong (the groups are listed with the reasons in crates/imagetest/src/x11.rs); those
 * read-backs are never part of the output image. */
X11T_UNUSED static int x11_skipped(const char *name) {
    const char *s = getenv("X11TEST_SKIP");
    size_t n = strlen(name);
    while (s && *s) {
        if (strncmp(s, name, n) == 0 && (s[n] == ',' || s[n] == 0))
            return 1;
        s = strchr(s, ',');
        if (s)
            s++;
    }
    return 0;
}

/* glReadPixels of (0,0,w,h) from `buffer` (GL_FRONT, GL_BACK) of the current context. */
X11T_UNUSED static struct x11t_image x11_read_gl(GLenum buffer, int w, int h) {
    struct x11t_image im = x11_image_new(w, h);
    unsigned char *rgb = malloc((size_t)w * h * 3);
    int x, y;
    if (!rgb)
        x11_fail("out of memory");
    glReadBuffer(buffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    x11_check_gl("glReadPixels");
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            const unsigned char *s = rgb + ((size_t)(h - 1 - y) * w + x) * 3;
            unsigned char *d = im.rgba + ((size_t)y * w + x) * 4;
            d[0] = s[0], d[1] = s[1], d[2] = s[2], d[3] = 255;
        }
    free(rgb);
    return im;
}

static int x11_mask_shift(unsigned long mask) {
    int s = 0;
    if (!mask)
        return 0;
    while (!(mask & 1))
        mask >>= 1, s++;
    return s;
}

static unsigned char x11_channel(unsigned long pixel, unsigned long mask) {
    unsigned long v = (pixel & mask) >> x11_mask_shift(mask), max = mask >> x11_mask_shift(mask);
    return max ? (unsigned char)((v * 255 + max / 2) / max) : 0;
}

/* XGetImage of (0,0,w,h) of a window or pixmap with a TrueColor visual. */
X11T_UNUSED static struct x11t_image x11_read_x(Display *dpy, Drawable d, int w, int h) {
    struct x11t_image im = x11_image_new(w, h);
    XImage *xi;
    int x, y;
    XSync(dpy, False);
    xi = XGetImage(dpy, d, 0, 0, (unsigned)w, (unsigned)h, AllPlanes, ZPixmap);
    if (!xi)
        x11_fail("XGetImage of drawable 0x%lx failed", (unsigned long)d);
    if (!xi->red_mask && !xi->green_mask && !xi->blue_mask) {
        /* A pixmap has no visual, so XGetImage leaves the masks 0: use the screen's. */
        Visual *v = DefaultVisual(dpy, DefaultScreen(dpy));
        xi->red_mask = v->red_mask, xi->green_mask = v->green_mask, xi->blue_mask = v->blue_mask;
    }
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            unsigned long p = XGetPixel(xi, x, y);
            unsigned char *o = im.rgba + ((size_t)y * w + x) * 4;
            o[0] = x11_channel(p, xi->red_mask);
            o[1] = x11_channel(p, xi->green_mask);
            o[2] = x11_channel(p, xi->blue_mask);
            o[3] = 255;
        }
    XDestroyImage(xi);
    return im;
}

/* Writes `n` images side by side (top-aligned, a black background where one is shorter) to
 * `path` as PAM; then exits with status 1 if a check failed. */
X11T_UNUSED static void x11_write(const char *path, int n, const struct x11t_image *ims) {
    int i, w = 0, h = 0, x0 = 0, y;
    unsigned char *row;
    FILE *f;
    for (i = 0; i < n; i++) {
        w += ims[i].w;
        if (ims[i].h > h)
            h = ims[i].h;
    }
    row = malloc((size_t)w * 4);
    f = fopen(path, "wb");
    if (!row || !f)
        x11_fail("cannot write %s", path);
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", w, h);
    for (y = 0; y < h; y++) {
        memset(row, 0, (size_t)w * 4);
        for (i = 0, x0 = 0; i < n; x0 += ims[i].w, i++) {
            int k;
            if (y < ims[i].h)
                memcpy(row + (size_t)x0 * 4, ims[i].rgba + (size_t)y * ims[i].w * 4,
                       (size_t)ims[i].w * 4);
            else
                for (k = 0; k < ims[i].w; k++)
                    row[(size_t)(x0 + k) * 4 + 3] = 255;
        }
        if (fwrite(row, 4, (size_t)w, f) != (size_t)w)
            x11_fail("cannot write %s", path);
    }
    if (fclose(f) != 0)
        x11_fail("cannot write %s", path);
    free(row);
    if (x11_failed_checks)
        x11_fail("%d check(s) failed (image written to %s)", x11_failed_checks, path);
}

/* Prints which GL the current context runs on (the test checks it). */
X11T_UNUSED static void x11_print_renderer(void) {
    const GLubyte *r = glGetString(GL_RENDERER);
    printf("renderer=%s\n", r ? (const char *)r : "(null)");
    fflush(stdout);
}

/* The output path, argv[1]; exits with a usage message when it is missing. */
X11T_UNUSED static const char *x11_output(int argc, char **argv) {
    if (argc < 2)
        x11_fail("usage: %s OUT.pam", argv[0]);
    return argv[1];
}

/* A simple window of size w x h at (x, y) for visual `vi`, mapped, and waited for until it is
 * viewable (its first Expose). */
X11T_UNUSED static Window x11_window(Display *dpy, XVisualInfo *vi, int x, int y, int w, int h,
                                     const char *name) {
    Window root = RootWindow(dpy, vi->screen), win;
    XSetWindowAttributes a;
    XEvent ev;
    a.colormap = XCreateColormap(dpy, root, vi->visual, AllocNone);
    a.background_pixel = 0;
    a.border_pixel = 0;
    a.event_mask = ExposureMask | StructureNotifyMask;
    win = XCreateWindow(dpy, root, x, y, (unsigned)w, (unsigned)h, 0, vi->depth, InputOutput,
                        vi->visual, CWColormap | CWBackPixel | CWBorderPixel | CWEventMask, &a);
    XStoreName(dpy, win, name);
    XMapWindow(dpy, win);
    do
        XWindowEvent(dpy, win, ExposureMask, &ev);
    while (ev.type != Expose);
    return win;
}

/* The display named by DISPLAY; the program fails without one. */
X11T_UNUSED static Display *x11_open(void) {
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy)
        x11_fail("cannot open display %s", getenv("DISPLAY") ? getenv("DISPLAY") : "(unset)");
    return dpy;
}

/* An RGB visual with 8 bits per channel, double-buffered or not (glXChooseVisual: without
 * GLX_DOUBLEBUFFER only single-buffered visuals match); the program fails without one. */
X11T_UNUSED static XVisualInfo *x11_visual(Display *dpy, int doublebuffer) {
    int attrs[] = {GLX_RGBA, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                   doublebuffer ? GLX_DOUBLEBUFFER : None, None};
    XVisualInfo *vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    if (!vi)
        x11_fail("no %s-buffered RGB visual", doublebuffer ? "double" : "single");
    return vi;
}

/* A direct context for `vi`, made current on `win`. */
X11T_UNUSED static GLXContext x11_make_current(Display *dpy, XVisualInfo *vi, Window win) {
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!ctx || !glXMakeCurrent(dpy, win, ctx))
        x11_fail("glXCreateContext or glXMakeCurrent failed");
    return ctx;
}

/* Releases and destroys `ctx`, destroys `win`, closes the display. */
X11T_UNUSED static void x11_close(Display *dpy, GLXContext ctx, Window win, XVisualInfo *vi) {
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XFree(vi);
    XCloseDisplay(dpy);
}

/* The main() of the freeglut programs: a window of w x h at (0,0) with display mode `mode`
 * named `name`, the renderer printed, and `display` as its display callback (which writes the
 * output and exits). */
X11T_UNUSED static int x11_glut_main(int argc, char **argv, unsigned mode, int w, int h,
                                     void (*display)(void)) {
    glutInit(&argc, argv);
    glutInitDisplayMode(mode);
    glutInitWindowPosition(0, 0);
    glutInitWindowSize(w, h);
    glutCreateWindow(argv[0]);
    x11_print_renderer();
    glutDisplayFunc(display);
    glutMainLoop();
    return 1;
}

/* Some shared drawing: an ortho projection of (0,w) x (0,h), identity modelview. */
X11T_UNUSED static void x11_ortho(int w, int h) {
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

#endif
