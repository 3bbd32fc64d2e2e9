/* Shared by the error-conformance programs of tests/conformance: an OSMesa context on a 64x64
 * RGBA buffer and the macros that print one line per check, "<check-name> <value>".
 *
 * Each program is run on Mesa (scripts/gen-conformance.sh stores the output as <name>.mesa.txt)
 * and on softgl (crates/conformance/tests), and the outputs are compared line by line, with the
 * deviations of Mesa from the GL 1.5 spec listed in exceptions.txt. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static GLubyte check_buffer[64 * 64 * 4];


/* Makes a context with depth 24, stencil 8 and (if accum) a 16-bit accumulation buffer current
 * on a 64x64 RGBA buffer. */
static OSMesaContext check_context(int accum, GLubyte *buffer) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, accum ? 16 : 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 64, 64)) {
        fprintf(stderr, "no OSMesa context\n");
        exit(1);
    }
    return ctx;
}

static void check_start(void) { check_context(1, check_buffer); }

static void check_clear_errors(void) {
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; i++) {
    }
}

/* E(name, stmt): the error stmt raises. */
#define E(name, stmt)                                                                   \
    do {                                                                                \
        check_clear_errors();                                                           \
        stmt;                                                                           \
        printf("%s 0x%04x\n", name, glGetError());                                      \
    } while (0)

/* BE(name, stmt): the error stmt raises between glBegin(GL_POINTS) and glEnd. */
#define BE(name, stmt)                                                                  \
    do {                                                                                \
        check_clear_errors();                                                           \
        glBegin(GL_POINTS);                                                             \
        stmt;                                                                           \
        glEnd();                                                                        \
        printf("%s 0x%04x\n", name, glGetError());                                      \
    } while (0)

/* Readbacks of state a failing command must not have changed. */
static inline void check_int(const char *name, GLenum pname) {
    GLint v[4] = {0, 0, 0, 0};
    glGetIntegerv(pname, v);
    printf("%s %d\n", name, v[0]);
}

static inline void check_int4(const char *name, GLenum pname) {
    GLint v[4] = {0, 0, 0, 0};
    glGetIntegerv(pname, v);
    printf("%s %d %d %d %d\n", name, v[0], v[1], v[2], v[3]);
}

static inline void check_float(const char *name, GLenum pname) {
    GLfloat v[16] = {0};
    glGetFloatv(pname, v);
    printf("%s %g\n", name, v[0]);
}

static inline void check_float4(const char *name, GLenum pname) {
    GLfloat v[16] = {0};
    glGetFloatv(pname, v);
    printf("%s %g %g %g %g\n", name, v[0], v[1], v[2], v[3]);
}

static inline void check_value(const char *name, long v) { printf("%s %ld\n", name, v); }
