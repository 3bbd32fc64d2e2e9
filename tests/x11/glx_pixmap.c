/* glx_pixmap: rendering into X pixmaps (GLX 1.4 sections 3.3.5 and 3.5: glXCreateGLXPixmap
 * from a visual, glXCreatePixmap from an FBConfig), single-buffered with depth. Each pixmap
 * gets a scene with depth-tested overlapping quads and a smooth triangle; after glXWaitGL
 * the pixmap is read with XGetImage and must hold the same pixels as glReadPixels gives.
 * Output = glReadPixels of the pixmap made by glXCreateGLXPixmap | of the one made by
 * glXCreatePixmap. */
#include "x11test.h"

#define W 128
#define H 96

static void scene(float r, float g, float b) {
    x11_ortho(W, H);
    glClearColor(r, g, b, 1);
    glClearDepth(1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS); /* near (z = -0.5 in eye space is depth 0.25) */
    glColor3ub(230, 40, 40);
    glVertex3f(10, 10, 0.5f);
    glVertex3f(70, 10, 0.5f);
    glVertex3f(70, 60, 0.5f);
    glVertex3f(10, 60, 0.5f);
    glColor3ub(40, 40, 230); /* drawn later but farther: hidden where they overlap */
    glVertex3f(40, 30, -0.5f);
    glVertex3f(110, 30, -0.5f);
    glVertex3f(110, 85, -0.5f);
    glVertex3f(40, 85, -0.5f);
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor3ub(255, 255, 0);
    glVertex3f(80, 5, 0.9f);
    glColor3ub(0, 255, 0);
    glVertex3f(125, 5, 0.9f);
    glColor3ub(0, 255, 255);
    glVertex3f(100, 50, 0.9f);
    glEnd();
    glFinish();
    x11_check_gl("drawing");
}

/* Reads the current GLX pixmap with glReadPixels (into the output) and with XGetImage after
 * glXWaitGL, which must show the same pixels. */
static struct x11t_image read_both(Display *dpy, Pixmap pix, unsigned bg) {
    struct x11t_image gl = x11_read_gl(GL_FRONT, W, H), x;
    x11_expect_pixel(&gl, 2, H - 3, bg, "background");
    x11_expect_pixel(&gl, 60, 50, 0xe62828, "near quad in front of the far one");
    x11_expect_pixel(&gl, 100, 80, 0x2828e6, "far quad");
    glXWaitGL();
    if (!x11_skipped("pixmap_xgetimage")) {
        x = x11_read_x(dpy, pix, W, H);
        x11_expect_same(&gl, &x, "XGetImage of the pixmap after glXWaitGL is what GL drew");
    }
    return gl;
}

int main(int argc, char **argv) {
    const char *out = x11_output(argc, argv);
    static int vis_attrs[] = {GLX_RGBA, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                              GLX_DEPTH_SIZE, 16, None};
    static int fb_attrs[] = {GLX_DRAWABLE_TYPE, GLX_PIXMAP_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT,
                             GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                             GLX_DEPTH_SIZE, 16, GLX_DOUBLEBUFFER, False,
                             GLX_X_RENDERABLE, True, None};
    struct x11t_image im[2];
    Display *dpy = x11_open();
    XVisualInfo *vi, *vi2;
    GLXFBConfig *configs, config;
    GLXContext ctx, ctx2;
    GLXPixmap glxpix;
    GLXPixmap glxpix2;
    Pixmap pix, pix2;
    Window root;
    int n = 0, i;

    root = DefaultRootWindow(dpy);

    /* GLX 1.0 style: a visual, an X pixmap of its depth, glXCreateGLXPixmap. */
    vi = glXChooseVisual(dpy, DefaultScreen(dpy), vis_attrs);
    if (!vi)
        x11_fail("no single-buffered RGBA visual with depth");
    pix = XCreatePixmap(dpy, root, W, H, (unsigned)vi->depth);
    glxpix = glXCreateGLXPixmap(dpy, vi, pix);
    ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!glxpix || !ctx)
        x11_fail("glXCreateGLXPixmap or glXCreateContext failed");
    if (!glXMakeCurrent(dpy, glxpix, ctx))
        x11_fail("glXMakeCurrent on the GLX pixmap failed");
    x11_print_renderer();
    scene(0.2f, 0.2f, 0.2f);
    im[0] = read_both(dpy, pix, 0x333333);

    /* GLX 1.3 style: an FBConfig with GLX_PIXMAP_BIT, glXCreatePixmap, glXMakeContextCurrent. */
    configs = glXChooseFBConfig(dpy, DefaultScreen(dpy), fb_attrs, &n);
    if (!configs || n < 1)
        x11_fail("no FBConfig for pixmaps");
    /* The pixmap needs a depth: take the first (best) config that has an X visual. */
    for (i = 0, vi2 = NULL; i < n && !vi2; i++)
        vi2 = glXGetVisualFromFBConfig(dpy, configs[i]);
    if (!vi2)
        x11_fail("no pixmap FBConfig has a visual");
    config = configs[i - 1];
    pix2 = XCreatePixmap(dpy, root, W, H, (unsigned)vi2->depth);
    glxpix2 = glXCreatePixmap(dpy, config, pix2, NULL);
    ctx2 = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, NULL, True);
    if (!glxpix2 || !ctx2)
        x11_fail("glXCreatePixmap or glXCreateNewContext failed");
    if (!glXMakeContextCurrent(dpy, glxpix2, glxpix2, ctx2))
        x11_fail("glXMakeContextCurrent on the pixmap failed");
    x11_expect(glXGetCurrentDrawable() == glxpix2, "glXGetCurrentDrawable is the pixmap");
    scene(0.9f, 0.9f, 0.9f);
    im[1] = read_both(dpy, pix2, 0xe6e6e6);

    glXMakeContextCurrent(dpy, None, None, NULL);
    glXDestroyPixmap(dpy, glxpix2);
    glXDestroyGLXPixmap(dpy, glxpix);
    glXDestroyContext(dpy, ctx2);
    glXDestroyContext(dpy, ctx);
    XFreePixmap(dpy, pix2);
    XFreePixmap(dpy, pix);
    XFree(configs);
    XFree(vi2);
    XFree(vi);
    XCloseDisplay(dpy);
    x11_write(out, 2, im);
    return 0;
}
