/* read_depth: glReadPixels of GL_DEPTH_COMPONENT (spec 4.3.2) after drawing depth-tested,
 * perspective-projected overlapping shapes. The image written is the depth buffer as grey
 * (top 8 bits of the GL_UNSIGNED_INT depth), except that the left quarter is read back as
 * GL_FLOAT and shown in red (depth * 255), so both conversions are checked. */
#include "scene.h"

static GLuint depth_u[SCENE_W * SCENE_H];
static GLfloat depth_f[SCENE_W / 4 * SCENE_H];
static unsigned char out[SCENE_W * SCENE_H * 4];

static void draw(void) {
    glClearColor(0, 0, 0, 1);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    scene_frustum(-1, 1, -1, 1, 1, 5);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex3f(-0.9f, -0.9f, -1.2f);
    glVertex3f(0.9f, -0.8f, -4.5f);
    glVertex3f(0.0f, 0.9f, -2.0f);
    glColor3f(0, 1, 0);
    glVertex3f(-0.8f, 0.5f, -3.9f);
    glVertex3f(0.95f, 0.2f, -1.1f);
    glVertex3f(0.3f, -0.95f, -2.5f);
    glEnd();
    glDepthRange(0.2, 0.8);
    glBegin(GL_QUADS);
    glColor3f(0, 0, 1);
    glVertex3f(-0.7f, 0.6f, -1.5f);
    glVertex3f(-0.1f, 0.6f, -1.5f);
    glVertex3f(-0.1f, 0.95f, -1.5f);
    glVertex3f(-0.7f, 0.95f, -1.5f);
    glEnd();
    glDepthRange(0, 1);
    glDisable(GL_DEPTH_TEST);

    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, SCENE_W, SCENE_H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth_u);
    glReadPixels(0, 0, SCENE_W / 4, SCENE_H, GL_DEPTH_COMPONENT, GL_FLOAT, depth_f);
    scene_check("glReadPixels");
    for (int y = 0; y < SCENE_H; y++) {
        for (int x = 0; x < SCENE_W; x++) {
            unsigned char *p = out + ((size_t)y * SCENE_W + x) * 4;
            if (x < SCENE_W / 4) {
                float d = depth_f[y * (SCENE_W / 4) + x];
                p[0] = (unsigned char)(d * 255.0f + 0.5f);
                p[1] = p[2] = 0;
            } else {
                p[0] = p[1] = p[2] = (unsigned char)(depth_u[y * SCENE_W + x] >> 24);
            }
            p[3] = 255;
        }
    }
    scene_set_output(out);
}

SCENE_MAIN(draw)
