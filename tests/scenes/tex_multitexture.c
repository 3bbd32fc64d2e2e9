/* tex_multitexture: two texture units applied in order (spec 3.8.15, figure 3.11): unit 0 a
 * 2D checkerboard with MODULATE, unit 1 a 1D colour ramp with ADD (left), with COMBINE
 * INTERPOLATE by the previous alpha (middle), and with unit 0 disabled so unit 1 alone
 * textures (right). Bottom row: unit 1 cube-map enable takes precedence over its 2D one,
 * and an incomplete unit-0 texture disables unit 0 only. */
#include "scene.h"

static unsigned char checker[8 * 8 * 4];
static unsigned char ramp[8 * 4];

static void quad(float x, float y) {
    glBegin(GL_QUADS);
    glColor4f(0.9f, 0.9f, 0.9f, 1);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 0);
    glMultiTexCoord1f(GL_TEXTURE1, 0);
    glVertex2f(x, y);
    glColor4f(0.6f, 0.9f, 0.6f, 0.5f);
    glMultiTexCoord2f(GL_TEXTURE0, 2, 0);
    glMultiTexCoord1f(GL_TEXTURE1, 1);
    glVertex2f(x + 1.2f, y);
    glColor4f(0.9f, 0.6f, 0.9f, 0.2f);
    glMultiTexCoord2f(GL_TEXTURE0, 2, 2);
    glMultiTexCoord1f(GL_TEXTURE1, 1);
    glVertex2f(x + 1.2f, y + 1.2f);
    glColor4f(0.6f, 0.6f, 0.9f, 0.8f);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 2);
    glMultiTexCoord1f(GL_TEXTURE1, 0);
    glVertex2f(x, y + 1.2f);
    glEnd();
}

static void draw(void) {
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            int on = ((x / 2) ^ (y / 2)) & 1;
            unsigned char *p = &checker[(y * 8 + x) * 4];
            p[0] = p[1] = p[2] = on ? 255 : 60;
            p[3] = on ? 255 : 100;
        }
    for (int i = 0; i < 8; i++) {
        ramp[i * 4 + 0] = (unsigned char)(i * 36);
        ramp[i * 4 + 1] = (unsigned char)(100 - i * 12);
        ramp[i * 4 + 2] = (unsigned char)(255 - i * 36);
        ramp[i * 4 + 3] = 255;
    }
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    GLuint tex[3];
    glGenTextures(3, tex);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_1D, tex[1]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, ramp);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_1D);
    scene_check("textures");
    scene_ortho(0, 4.2f, 0, 2.8f);

    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    quad(0.1f, 1.5f);

    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PREVIOUS);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_PREVIOUS);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_ONE_MINUS_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PREVIOUS);
    quad(1.5f, 1.5f);

    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
    quad(2.9f, 1.5f);

    /* Unit 1: a cube map enabled too (all faces one colour) wins over its 1D texture. */
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[2]);
    static const unsigned char orange[4] = {255, 128, 0, 255};
    for (int f = 0; f < 6; f++)
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA, 1, 1, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, orange);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    quad(0.1f, 0.1f);
    glDisable(GL_TEXTURE_CUBE_MAP);

    /* Unit 0's texture made incomplete (a mipmap filter without mipmaps): unit 0 is off. */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glActiveTexture(GL_TEXTURE0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    quad(1.5f, 0.1f);
    glDeleteTextures(3, tex);
}

SCENE_MAIN(draw)
