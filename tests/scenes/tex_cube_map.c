/* tex_cube_map: a cube map (spec 3.8.6) with a different 2x2 pattern on each face, sampled
 * with NEAREST by directions given as (s, t, r) texture coordinates: six quads each looking
 * at one face straight on (the face's pattern fills the quad), and one quad whose directions
 * sweep across three faces, then a LINEAR, CLAMP_TO_EDGE sweep. */
#include "scene.h"

static void face_quad(float x, float y, const float d[4][3]) {
    glBegin(GL_QUADS);
    glTexCoord3fv(d[0]);
    glVertex2f(x, y);
    glTexCoord3fv(d[1]);
    glVertex2f(x + 0.9f, y);
    glTexCoord3fv(d[2]);
    glVertex2f(x + 0.9f, y + 0.9f);
    glTexCoord3fv(d[3]);
    glVertex2f(x, y + 0.9f);
    glEnd();
}

static void draw(void) {
    static const unsigned char base[6][3] = {{255, 0, 0}, {0, 255, 255}, {0, 255, 0},
                                             {255, 0, 255}, {0, 0, 255}, {255, 255, 0}};
    unsigned char img[2 * 2 * 4];
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
    for (int f = 0; f < 6; f++) {
        for (int i = 0; i < 4; i++) {
            /* Texel i gets the face colour scaled by (i + 1) / 4. */
            for (int c = 0; c < 3; c++)
                img[i * 4 + c] = (unsigned char)(base[f][c] * (i + 1) / 4);
            img[i * 4 + 3] = 255;
        }
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA, 2, 2, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, img);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    scene_check("cube map");
    glEnable(GL_TEXTURE_CUBE_MAP);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    scene_ortho(0, 4, 0, 4);
    /* Straight-on views of each face: the major axis fixed, the other two from -0.9 to 0.9. */
    for (int f = 0; f < 6; f++) {
        int axis = f / 2;
        float sign = (f & 1) ? -1.0f : 1.0f;
        float d[4][3];
        static const float corner[4][2] = {{-0.9f, -0.9f}, {0.9f, -0.9f}, {0.9f, 0.9f}, {-0.9f, 0.9f}};
        for (int v = 0; v < 4; v++) {
            d[v][axis] = sign;
            d[v][(axis + 1) % 3] = corner[v][0];
            d[v][(axis + 2) % 3] = corner[v][1];
        }
        face_quad((f % 3) * 1.0f + 0.05f, 3.05f - (f / 3), d);
    }
    /* Directions sweeping from +X over +Z to -X, and up into +Y. */
    static const float sweep[4][3] = {{1, -0.3f, 1.2f}, {-1, -0.3f, 1.2f}, {-1, 2.5f, 0.4f}, {1, 2.5f, 0.4f}};
    glBegin(GL_QUADS);
    for (int v = 0; v < 4; v++) {
        glTexCoord3fv(sweep[v]);
        glVertex2f(v == 0 || v == 3 ? 0.05f : 1.95f, v < 2 ? 0.05f : 1.95f);
    }
    glEnd();
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBegin(GL_QUADS);
    for (int v = 0; v < 4; v++) {
        glTexCoord3fv(sweep[v]);
        glVertex2f(v == 0 || v == 3 ? 2.05f : 3.95f, v < 2 ? 0.05f : 1.95f);
    }
    glEnd();
    glDeleteTextures(1, &tex);
}

SCENE_MAIN(draw)
