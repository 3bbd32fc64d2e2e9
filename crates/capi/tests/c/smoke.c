/* softgl C ABI smoke test: built against Mesa's headers, linked to softgl's build/lib, run by
 * crates/capi/tests/c_smoke.rs. Prints one line per failed check and exits non-zero if any. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static int failures;
#define CHECK(cond)                                                   \
    do {                                                              \
        if (!(cond)) {                                                \
            printf("FAIL %s:%d: %s\n", __FILE__, __LINE__, #cond);    \
            failures++;                                               \
        }                                                             \
    } while (0)

#define W 8
#define H 4

int main(void) {
    static unsigned char buf[W * H * 4];
    GLint v = -1;
    OSMesaContext ctx;

    /* Errors as Mesa: bad formats and versions give NULL, bad buffers GL_FALSE. */
    CHECK(OSMesaCreateContext(OSMESA_COLOR_INDEX, NULL) == NULL);
    {
        const int too_new[] = {OSMESA_CONTEXT_MAJOR_VERSION, 3, 0};
        CHECK(OSMesaCreateContextAttribs(too_new, NULL) == NULL);
    }
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    CHECK(ctx != NULL);
    CHECK(OSMesaMakeCurrent(ctx, NULL, GL_UNSIGNED_BYTE, W, H) == GL_FALSE);
    CHECK(OSMesaGetCurrentContext() == NULL);
    CHECK(OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H) == GL_TRUE);
    CHECK(OSMesaGetCurrentContext() == ctx);

    OSMesaGetIntegerv(OSMESA_WIDTH, &v);
    CHECK(v == W);
    OSMesaGetIntegerv(OSMESA_HEIGHT, &v);
    CHECK(v == H);
    OSMesaGetIntegerv(OSMESA_FORMAT, &v);
    CHECK(v == OSMESA_RGBA);
    OSMesaGetIntegerv(OSMESA_Y_UP, &v);
    CHECK(v == 1);

    /* Proc lookup: core names, aliases, unknown names. */
    CHECK(OSMesaGetProcAddress("glClearColor") == (OSMESAproc)glClearColor);
    CHECK(OSMesaGetProcAddress("glActiveTextureARB") != NULL);
    CHECK(OSMesaGetProcAddress("glBindBufferARB") != NULL);
    CHECK(OSMesaGetProcAddress("OSMesaMakeCurrent") != NULL);
    CHECK(OSMesaGetProcAddress("glNoSuchFunction") == NULL);

    /* Calls go through without crashing; GLU runs on top of libOpenGL.so.0. */
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(90.0, 1.0, 1.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0);
    glFinish();

    CHECK(OSMesaMakeCurrent(NULL, NULL, 0, 0, 0) == GL_TRUE);
    CHECK(OSMesaGetCurrentContext() == NULL);
    OSMesaDestroyContext(ctx);
    if (failures == 0)
        printf("smoke: ok\n");
    return failures != 0;
}
