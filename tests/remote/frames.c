/* frames: several OSMesa frames in which only part of the picture changes, and a buffer of
 * another size in between, for crates/cli/tests/remote_frames.rs: in remote mode a frame
 * brings only the tiles that changed, and the client writes only those into its
 * framebuffer; every frame must still equal the in-process one. Writes each frame's pixels
 * (RGBA, rows bottom to top) to stdout, one after the other. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

static void quad(float x0, float y0, float x1, float y1, float r, float g, float b) {
    glColor3f(r, g, b);
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

static int frame(OSMesaContext ctx, unsigned char *buf, int w, int h, int n) {
    if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h))
        return 0;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    /* Frames 0 and 1 clear; the others draw over what is there, one quad each. */
    if (n < 2) {
        glClearColor(0.2f, 0.3f, 0.4f, 1);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    float x = 10 + 37 * n, y = 5 + 23 * n;
    quad(x, y, x + 30, y + 20, n & 1, (n >> 1) & 1, 0.5f + 0.1f * n);
    glFinish();
    fwrite(buf, 4, (size_t)w * h, stdout);
    return 1;
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    unsigned char *a = calloc(200 * 150, 4), *b = calloc(90 * 70, 4);
    if (!ctx || !a || !b)
        return 1;
    int ok = 1;
    for (int n = 0; n < 5; n++)
        ok &= frame(ctx, a, 200, 150, n);
    ok &= frame(ctx, b, 90, 70, 5);
    for (int n = 6; n < 9; n++)
        ok &= frame(ctx, a, 200, 150, n);
    OSMesaDestroyContext(ctx);
    return ok ? 0 : 1;
}
