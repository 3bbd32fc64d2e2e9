/* tex_3d_slices: a 4x4x4 3D texture (spec 3.8.1, 3.8.8) sampled at several r: four quads at
 * fixed r (slice centres and between slices) with LINEAR, one quad whose r runs from 0 to 1
 * across it with NEAREST, and one with REPEAT along r from -1 to 2 with LINEAR. */
#include "scene.h"

static unsigned char vol[4 * 4 * 4 * 4];

static void quad_r(float x, float y, float w, float h, float r0, float r1) {
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, r0);
    glVertex2f(x, y);
    glTexCoord3f(1, 0, r1);
    glVertex2f(x + w, y);
    glTexCoord3f(1, 1, r1);
    glVertex2f(x + w, y + h);
    glTexCoord3f(0, 1, r0);
    glVertex2f(x, y + h);
    glEnd();
}

static void draw(void) {
    for (int k = 0; k < 4; k++)
        for (int j = 0; j < 4; j++)
            for (int i = 0; i < 4; i++) {
                unsigned char *p = &vol[((k * 4 + j) * 4 + i) * 4];
                p[0] = (unsigned char)(i * 85);
                p[1] = (unsigned char)(j * 85);
                p[2] = (unsigned char)(k * 85);
                p[3] = 255;
            }
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_3D, tex);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, vol);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    scene_check("3D texture");
    glEnable(GL_TEXTURE_3D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    scene_ortho(0, 4, 0, 3);
    static const float rs[4] = {0.125f, 0.375f, 0.5f, 0.875f};
    for (int i = 0; i < 4; i++)
        quad_r(i + 0.05f, 2.05f, 0.9f, 0.9f, rs[i], rs[i]);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    quad_r(0.05f, 1.05f, 3.9f, 0.9f, 0.01f, 0.99f);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_REPEAT);
    quad_r(0.05f, 0.05f, 3.9f, 0.9f, -1, 2);
    glDeleteTextures(1, &tex);
}

SCENE_MAIN(draw)
