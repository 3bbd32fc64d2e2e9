/* logic_op: glLogicOp with GL_COLOR_LOGIC_OP (spec 4.1.10), the sixteen operations in a 4x4
 * grid. The destination is four vertical bars (0x00, 0x55, 0xAA, 0xFF-ish mixes per channel)
 * and the source a quad with a horizontal colour step, so each cell shows the op's truth table. */
#include "scene.h"

static void draw(void) {
    static const GLenum ops[16] = {
        GL_CLEAR, GL_AND,   GL_AND_REVERSE, GL_COPY,          GL_AND_INVERTED, GL_NOOP,
        GL_XOR,   GL_OR,    GL_NOR,         GL_EQUIV,         GL_INVERT,       GL_OR_REVERSE,
        GL_COPY_INVERTED,   GL_OR_INVERTED, GL_NAND,          GL_SET};
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    for (int i = 0; i < 16; i++) {
        scene_cell(i % 4, i / 4, 4, 4);
        glDisable(GL_COLOR_LOGIC_OP);
        static const GLubyte dst[4][4] = {
            {0, 0, 0, 255}, {0x55, 0xAA, 0x0F, 255}, {0xAA, 0x55, 0xF0, 255}, {255, 255, 255, 255}};
        for (int b = 0; b < 4; b++) {
            glColor4ubv(dst[b]);
            glRectf(-1 + b * 0.5f, -1, -0.5f + b * 0.5f, 1);
        }
        glEnable(GL_COLOR_LOGIC_OP);
        glLogicOp(ops[i]);
        glColor4ub(0xCC, 0x33, 0x99, 0xFF);
        glRectf(-0.9f, -0.8f, 0.9f, 0.0f);
        glColor4ub(0x0F, 0xF0, 0x3C, 0xFF);
        glRectf(-0.9f, 0.1f, 0.9f, 0.8f);
    }
    glDisable(GL_COLOR_LOGIC_OP);
}

SCENE_MAIN(draw)
