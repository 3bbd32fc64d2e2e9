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

    /* Strings and errors. */
    {
        const char *version = (const char *)glGetString(GL_VERSION);
        CHECK(version != NULL && strncmp(version, "1.5", 3) == 0);
        CHECK(glGetString(0x1234) == NULL);
        CHECK(glGetError() == GL_INVALID_ENUM);
        CHECK(glGetError() == GL_NO_ERROR);
        glEnable(0x1234);
        CHECK(glGetError() == GL_INVALID_ENUM);
        glBegin(GL_POINTS);
        glClear(GL_COLOR_BUFFER_BIT);
        glEnd();
        CHECK(glGetError() == GL_INVALID_OPERATION);
    }

    /* State round trips through the C types. */
    {
        GLfloat c[4];
        GLint vp[4];
        GLboolean b;
        glClearColor(1.0f, 0.5f, 0.25f, 1.0f);
        glGetFloatv(GL_COLOR_CLEAR_VALUE, c);
        CHECK(c[0] == 1.0f && c[1] == 0.5f && c[2] == 0.25f && c[3] == 1.0f);
        glGetIntegerv(GL_VIEWPORT, vp);
        CHECK(vp[0] == 0 && vp[1] == 0 && vp[2] == W && vp[3] == H);
        glEnable(GL_DEPTH_TEST);
        glGetBooleanv(GL_DEPTH_TEST, &b);
        CHECK(b == GL_TRUE && glIsEnabled(GL_DEPTH_TEST) == GL_TRUE);
        glColor4ub(255, 0, 0, 255);
        glGetFloatv(GL_CURRENT_COLOR, c);
        CHECK(c[0] == 1.0f && c[1] == 0.0f && c[3] == 1.0f);
    }

    /* GLU (linked to libOpenGL.so.0) on top of softgl. */
    {
        GLdouble m[16];
        unsigned char tex[4 * 4 * 4];
        GLint w = -1;
        GLuint name = 0;
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(90.0, 1.0, 1.0, 3.0);
        glGetDoublev(GL_PROJECTION_MATRIX, m);
        /* f = cot(45 deg) = 1; m[10] = (far+near)/(near-far) = -2; m[14] = 2*far*near/(near-far) = -3 */
        CHECK(fabs(m[0] - 1.0) < 1e-6 && fabs(m[5] - 1.0) < 1e-6);
        CHECK(fabs(m[10] + 2.0) < 1e-6 && fabs(m[11] + 1.0) < 1e-6 && fabs(m[14] + 3.0) < 1e-6);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0);
        glGetDoublev(GL_MODELVIEW_MATRIX, m);
        CHECK(fabs(m[0] - 1.0) < 1e-6 && fabs(m[14] + 5.0) < 1e-6);
        glGenTextures(1, &name);
        CHECK(name != 0);
        glBindTexture(GL_TEXTURE_2D, name);
        memset(tex, 200, sizeof tex);
        CHECK(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, tex) == 0);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 2, GL_TEXTURE_WIDTH, &w);
        CHECK(w == 1);
        CHECK(glGetError() == GL_NO_ERROR);
    }
    /* The rendering reaches the application's buffer at glFinish. */
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    CHECK(buf[0] == 0 && buf[1] == 255 && buf[2] == 0 && buf[3] == 255);
    CHECK(buf[(W * H - 1) * 4 + 1] == 255);
    {
        unsigned char px[4] = {0};
        glReadPixels(W - 1, H - 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        CHECK(px[0] == 0 && px[1] == 255 && px[2] == 0 && px[3] == 255);
    }

    CHECK(OSMesaMakeCurrent(NULL, NULL, 0, 0, 0) == GL_TRUE);
    CHECK(OSMesaGetCurrentContext() == NULL);
    OSMesaDestroyContext(ctx);
    if (failures == 0)
        printf("smoke: ok\n");
    return failures != 0;
}
