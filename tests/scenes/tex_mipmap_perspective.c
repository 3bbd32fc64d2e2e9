/* tex_mipmap_perspective: two textured floors in perspective (spec 3.8.8). Left: a 64x64
 * checkerboard with GL_GENERATE_MIPMAP and LINEAR_MIPMAP_LINEAR, fading to grey towards the
 * horizon. Right: NEAREST_MIPMAP_NEAREST on levels given one colour each (level 0 the
 * checkerboard, then red, green, blue, yellow, magenta, cyan), so the level of detail chosen
 * along the floor shows as bands. Texture coordinates must be perspective-correct. */
#include "scene.h"

#define N 64

static unsigned char checker[N * N * 4];
static unsigned char level[N * N * 4];

static void make_checker(void) {
    for (int y = 0; y < N; y++) {
        for (int x = 0; x < N; x++) {
            int on = ((x / 8) ^ (y / 8)) & 1;
            unsigned char *p = &checker[(y * N + x) * 4];
            p[0] = on ? 255 : 20;
            p[1] = on ? 255 : 40;
            p[2] = on ? 240 : 90;
            p[3] = 255;
        }
    }
}

static void floor_quad(float x0, float x1) {
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex3f(x0, 0, -1.2f);
    glTexCoord2f(4, 0);
    glVertex3f(x1, 0, -1.2f);
    glTexCoord2f(4, 24);
    glVertex3f(x1, 0, -40);
    glTexCoord2f(0, 24);
    glVertex3f(x0, 0, -40);
    glEnd();
}

static void draw(void) {
    static const unsigned char colors[7][3] = {
        {0, 0, 0}, {255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 0}, {255, 0, 255}, {0, 255, 255}};
    GLuint tex[2];
    glClearColor(0.2f, 0.2f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    make_checker();
    glGenTextures(2, tex);

    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, N, N, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);

    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    for (int l = 0, s = N; s >= 1; l++, s /= 2) {
        const unsigned char *data = checker;
        if (l > 0) {
            for (int i = 0; i < s * s; i++) {
                memcpy(&level[i * 4], colors[l], 3);
                level[i * 4 + 3] = 255;
            }
            data = level;
        }
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    }
    scene_check("texture setup");

    scene_frustum(-1, 1, -1, 1, 1, 60);
    glTranslatef(0, -1.2f, 0);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    floor_quad(-4.2f, -0.1f);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    floor_quad(0.1f, 4.2f);
    glDeleteTextures(2, tex);
}

SCENE_MAIN(draw)
