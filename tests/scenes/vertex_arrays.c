/* vertex_arrays: vertex arrays (spec 2.8) in a 3x2 grid: (0) glDrawArrays of GL_TRIANGLES
 * with float colour and vertex arrays, starting at element 3; (1) glDrawElements of a strip
 * with GL_UNSIGNED_BYTE indices and an unsigned-byte colour array; (2) glDrawElements of
 * GL_QUADS with GL_UNSIGNED_SHORT indices into a strided array of structs; (3)
 * glInterleavedArrays(GL_C4UB_V2F) + glDrawArrays(GL_TRIANGLE_FAN); (4)
 * glInterleavedArrays(GL_C3F_V3F) + glDrawRangeElements with GL_UNSIGNED_INT indices;
 * (5) glArrayElement between glBegin/glEnd mixed with immediate glColor, and short vertices. */
#include "scene.h"

struct vtx {
    GLfloat pos[2];
    GLfloat pad;
    GLubyte rgba[4];
};

static void draw(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);

    static const GLfloat tri_v[18] = {9, 9, 9, 9, 9, 9, /* skipped by first = 3 */
                                      -0.9f, -0.8f, 0.8f, -0.7f, -0.1f, 0.9f,
                                      0.3f, 0.9f, 0.95f, 0.1f, 0.9f, 0.9f};
    static const GLfloat tri_c[27] = {1, 1, 1, 1, 1, 1, 1, 1, 1,
                                      1, 0, 0, 0, 1, 0, 0, 0, 1,
                                      1, 1, 0, 0, 1, 1, 1, 0, 1};
    scene_cell(0, 0, 3, 2);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, tri_v);
    glColorPointer(3, GL_FLOAT, 0, tri_c);
    glDrawArrays(GL_TRIANGLES, 3, 6);

    static const GLfloat strip_v[12] = {-0.9f, -0.9f, -0.8f, 0.8f, -0.2f, -0.7f,
                                        0.1f, 0.9f,  0.5f,  -0.8f, 0.9f, 0.7f};
    static const GLubyte strip_c[24] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255,
                                        255, 255, 0, 255, 0, 255, 255, 255, 255, 0, 255, 255};
    static const GLubyte strip_i[6] = {0, 1, 2, 3, 4, 5};
    scene_cell(1, 0, 3, 2);
    glVertexPointer(2, GL_FLOAT, 0, strip_v);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, strip_c);
    glDrawElements(GL_TRIANGLE_STRIP, 6, GL_UNSIGNED_BYTE, strip_i);

    /* How a quad's colours are interpolated is up to the implementation (spec 3.5.1) unless they
     * are an affine function of position, so they are computed from it. */
    static struct vtx quad_v[6] = {
        {{-0.9f, -0.9f}, 0, {0}}, {{0.9f, -0.85f}, 0, {0}}, {{0.85f, 0.1f}, 0, {0}},
        {{-0.85f, 0.05f}, 0, {0}}, {{0.8f, 0.9f}, 0, {0}}, {{-0.8f, 0.85f}, 0, {0}},
    };
    for (int i = 0; i < 6; i++) {
        float x = quad_v[i].pos[0], y = quad_v[i].pos[1];
        quad_v[i].rgba[0] = (GLubyte)(127.5f + 127 * x);
        quad_v[i].rgba[1] = (GLubyte)(127.5f + 127 * y);
        quad_v[i].rgba[2] = (GLubyte)(127.5f - 63 * x - 63 * y);
        quad_v[i].rgba[3] = 255;
    }
    static const GLushort quad_i[8] = {0, 1, 2, 3, 3, 2, 4, 5};
    scene_cell(2, 0, 3, 2);
    glVertexPointer(2, GL_FLOAT, sizeof(struct vtx), quad_v[0].pos);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(struct vtx), quad_v[0].rgba);
    glDrawElements(GL_QUADS, 8, GL_UNSIGNED_SHORT, quad_i);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);

    static const struct {
        GLubyte c[4];
        GLfloat v[2];
    } fan[7] = {{{255, 255, 255, 255}, {0.0f, 0.0f}},  {{255, 0, 0, 255}, {0.9f, 0.1f}},
                {{0, 255, 0, 255}, {0.3f, 0.85f}},    {{0, 0, 255, 255}, {-0.6f, 0.7f}},
                {{255, 255, 0, 255}, {-0.9f, -0.2f}}, {{0, 255, 255, 255}, {-0.2f, -0.9f}},
                {{255, 0, 255, 255}, {0.7f, -0.6f}}};
    scene_cell(0, 1, 3, 2);
    glInterleavedArrays(GL_C4UB_V2F, 0, fan);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 7);

    static const GLfloat c3v3[6 * 6] = {
        1, 0, 0, -0.9f, -0.9f, 0,  0, 1, 0, 0.9f, -0.9f, 0,  0, 0, 1, 0.0f, 0.0f, 0,
        1, 1, 0, 0.9f, 0.9f, 0,    0, 1, 1, -0.9f, 0.9f, 0,  1, 1, 1, -0.5f, 0.0f, 0,
    };
    static const GLuint c3v3_i[6] = {0, 1, 2, 2, 3, 4};
    scene_cell(1, 1, 3, 2);
    glInterleavedArrays(GL_C3F_V3F, 0, c3v3);
    glDrawRangeElements(GL_TRIANGLES, 0, 4, 6, GL_UNSIGNED_INT, c3v3_i);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);

    static const GLshort sv[8] = {-9, -9, 9, -8, 8, 9, -8, 8};
    scene_cell(2, 1, 3, 2);
    glScalef(0.1f, 0.1f, 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_SHORT, 0, sv);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0);
    glArrayElement(0);
    glColor3f(0, 1, 0);
    glArrayElement(1);
    glColor3f(0, 0, 1);
    glArrayElement(2);
    glColor3f(1, 1, 1);
    glArrayElement(3);
    glEnd();
    glDisableClientState(GL_VERTEX_ARRAY);
}

SCENE_MAIN(draw)
