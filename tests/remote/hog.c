/* hog: for crates/cli/tests/remote_faults.rs. An OSMesa client that makes the render server
 * hold memory: a 1024x1024 context with depth and stencil, four 1024x1024 RGBA textures, a
 * display list of 64k vertices; it draws with them, prints "ready" once the server has
 * rendered (glFinish), then keeps sending frames until it is killed (SIGKILL, mid-frame). */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

int main(void) {
    const int w = 1024, h = 1024;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    unsigned char *buf = calloc((size_t)w * h, 4), *tex = malloc((size_t)w * h * 4);
    if (!ctx || !buf || !tex || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h))
        return 1;
    for (int i = 0; i < w * h * 4; i++)
        tex[i] = (unsigned char)(i * 7);
    GLuint names[4];
    glGenTextures(4, names);
    for (int t = 0; t < 4; t++) {
        glBindTexture(GL_TEXTURE_2D, names[t]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    }
    glNewList(1, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 65536; i++)
        glVertex2f((float)(i % 97) / 97 - 0.5f, (float)(i % 89) / 89 - 0.5f);
    glEnd();
    glEndList();
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
    for (int frame = 0;; frame++) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glBindTexture(GL_TEXTURE_2D, names[frame % 4]);
        glCallList(1);
        glFinish();
        if (frame == 0) {
            printf("ready\n");
            fflush(stdout);
        }
    }
}
