/* scene.h: the shared harness of the image-test scenes.
 *
 * A scene defines `static void draw(void)` and ends with SCENE_MAIN(draw). main() creates an
 * OSMesa context (RGBA, 24-bit depth, 8-bit stencil, 16-bit accumulation) rendering into a
 * SCENE_W x SCENE_H (default 256x256) RGBA8 buffer, calls draw(), calls glFinish(), checks
 * glGetError() and writes the buffer to argv[1] as a PAM file (P7, RGB_ALPHA, rows top to
 * bottom). A scene may replace the image it writes with scene_set_output() (e.g. to show a
 * depth read-back). Any GL error or failed setup exits non-zero with a message on stderr.
 *
 * The same source is built against Mesa (references, scripts/gen-refs.sh) and against softgl
 * (crates/imagetest), so it must only use GL 1.5 + OSMesa and be fully deterministic.
 */
#ifndef SOFTGL_SCENE_H
#define SOFTGL_SCENE_H

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SCENE_UNUSED __attribute__((unused))

#ifndef SCENE_W
#define SCENE_W 256
#endif
#ifndef SCENE_H
#define SCENE_H 256
#endif

static unsigned char scene_color[SCENE_W * SCENE_H * 4];
static unsigned char scene_replaced[SCENE_W * SCENE_H * 4];
static int scene_use_replaced = 0;

/* Writes `rgba` (SCENE_W x SCENE_H, rows bottom to top like GL) instead of the colour buffer. */
SCENE_UNUSED static void scene_set_output(const unsigned char *rgba) {
    memcpy(scene_replaced, rgba, sizeof scene_replaced);
    scene_use_replaced = 1;
}

/* Stops the scene when a GL error is pending, naming the step that caused it. */
static void scene_check(const char *where) {
    GLenum err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "GL error 0x%04x after %s\n", err, where);
        exit(3);
    }
}

/* Loads a projection matrix (glOrtho with near -1, far 1, or glFrustum) and an identity
 * modelview matrix, leaving GL_MODELVIEW the current matrix mode. */
SCENE_UNUSED static void scene_ortho(double l, double r, double b, double t) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(l, r, b, t, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

SCENE_UNUSED static void scene_frustum(double l, double r, double b, double t, double n, double f) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(l, r, b, t, n, f);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* A GL_QUADS quad (x0,y0) (x1,y0) (x1,y1) (x0,y1), counter-clockwise, with the z value given
 * for each of those corners in that order, in the current colour. */
SCENE_UNUSED static void scene_quad(float x0, float y0, float x1, float y1, float z00, float z10,
                                    float z11, float z01) {
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z00);
    glVertex3f(x1, y0, z10);
    glVertex3f(x1, y1, z11);
    glVertex3f(x0, y1, z01);
    glEnd();
}

/* Sets a viewport cell (column cx, row cy from the top) of a cols x rows grid, with an
 * orthographic projection of [-1,1]^3 in it: scenes that show several cases use one cell each. */
SCENE_UNUSED static void scene_cell(int cx, int cy, int cols, int rows) {
    int w = SCENE_W / cols, h = SCENE_H / rows;
    glViewport(cx * w, SCENE_H - (cy + 1) * h, w, h);
    scene_ortho(-1, 1, -1, 1);
}

static int scene_write_pam(const char *path, const unsigned char *rgba) {
    FILE *f = fopen(path, "wb");
    if (!f) {
        perror(path);
        return 0;
    }
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n",
            SCENE_W, SCENE_H);
    for (int y = SCENE_H - 1; y >= 0; y--) {
        if (fwrite(rgba + (size_t)y * SCENE_W * 4, 4, SCENE_W, f) != SCENE_W) {
            perror(path);
            fclose(f);
            return 0;
        }
    }
    return fclose(f) == 0;
}

static int scene_main(int argc, char **argv, void (*draw)(void)) {
    if (argc != 2) {
        fprintf(stderr, "usage: %s OUT.pam\n", argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    if (!ctx) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        return 4;
    }
    memset(scene_color, 0x55, sizeof scene_color);
    if (!OSMesaMakeCurrent(ctx, scene_color, GL_UNSIGNED_BYTE, SCENE_W, SCENE_H)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        return 4;
    }
    scene_check("OSMesaMakeCurrent");
    if (getenv("SCENE_PRINT_RENDERER"))
        fprintf(stderr, "GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));
    draw();
    glFinish();
    scene_check("draw");
    int ok = scene_write_pam(argv[1], scene_use_replaced ? scene_replaced : scene_color);
    OSMesaDestroyContext(ctx);
    return ok ? 0 : 1;
}

#define SCENE_MAIN(draw_fn) \
    int main(int argc, char **argv) { return scene_main(argc, argv, draw_fn); }

#endif
