/* tex_env_modes: the texture functions of spec 3.8.13 (tables 3.22-3.26). Columns: REPLACE,
 * MODULATE, DECAL, BLEND, ADD and two COMBINE setups; rows: RGBA, RGB, LUMINANCE_ALPHA,
 * LUMINANCE, INTENSITY and ALPHA textures of the same 4x4 image, magnified with NEAREST onto
 * quads with smooth vertex colours, blended over a striped background so alpha shows. */
#include "scene.h"

static unsigned char img[4 * 4 * 4];

static void setup_combine(int which) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    if (which == 0) {
        /* INTERPOLATE(texture, primary colour, constant alpha) x2; alpha SUBTRACT. */
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_CONSTANT);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_SUBTRACT);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PRIMARY_COLOR);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_TEXTURE);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    } else {
        /* DOT3_RGB of (1 - texture) and the primary colour; alpha ADD_SIGNED x4. */
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_ONE_MINUS_SRC_COLOR);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_ADD_SIGNED);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_TEXTURE);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_CONSTANT);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_ALPHA, GL_SRC_ALPHA);
        glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 4.0f);
    }
}

static void draw(void) {
    static const GLenum formats[6] = {GL_RGBA, GL_RGB, GL_LUMINANCE_ALPHA, GL_LUMINANCE,
                                      GL_INTENSITY, GL_ALPHA};
    static const GLenum modes[5] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD};
    static const float env_color[4] = {0.9f, 0.3f, 0.1f, 0.6f};
    for (int i = 0; i < 16; i++) {
        unsigned char *p = &img[i * 4];
        p[0] = (unsigned char)(i * 17);
        p[1] = (unsigned char)(255 - i * 13);
        p[2] = (unsigned char)((i & 3) * 80);
        p[3] = (unsigned char)(40 + (i >> 2) * 60);
    }
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    scene_ortho(0, 7, 0, 6);
    /* Background stripes. */
    glBegin(GL_QUADS);
    for (int i = 0; i < 14; i++) {
        float c = (i & 1) ? 0.8f : 0.25f;
        glColor3f(c, c * 0.8f, 0.5f);
        glVertex2f(i * 0.5f, 0);
        glVertex2f(i * 0.5f + 0.5f, 0);
        glVertex2f(i * 0.5f + 0.5f, 6);
        glVertex2f(i * 0.5f, 6);
    }
    glEnd();

    GLuint tex[6];
    glGenTextures(6, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int f = 0; f < 6; f++) {
        glBindTexture(GL_TEXTURE_2D, tex[f]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexImage2D(GL_TEXTURE_2D, 0, formats[f], 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
    scene_check("textures");
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glShadeModel(GL_SMOOTH);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
    for (int f = 0; f < 6; f++) {
        glBindTexture(GL_TEXTURE_2D, tex[f]);
        for (int m = 0; m < 7; m++) {
            /* DECAL is undefined for formats other than RGB and RGBA. */
            if (m == 2 && f > 1)
                continue;
            if (m < 5)
                glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modes[m]);
            else
                setup_combine(m - 5);
            float x = m + 0.05f, y = 5 - f + 0.05f;
            glBegin(GL_QUADS);
            glColor4f(1, 0.2f, 0.2f, 1);
            glTexCoord2f(0, 0);
            glVertex2f(x, y);
            glColor4f(0.2f, 1, 0.2f, 0.8f);
            glTexCoord2f(1, 0);
            glVertex2f(x + 0.9f, y);
            glColor4f(0.2f, 0.2f, 1, 0.6f);
            glTexCoord2f(1, 1);
            glVertex2f(x + 0.9f, y + 0.9f);
            glColor4f(1, 1, 1, 0.4f);
            glTexCoord2f(0, 1);
            glVertex2f(x, y + 0.9f);
            glEnd();
        }
    }
    scene_check("drawing");
    glDeleteTextures(6, tex);
}

SCENE_MAIN(draw)
