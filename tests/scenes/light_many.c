/* light_many: all eight lights at once on a sphere and a plane behind it (spec 2.14.1):
 * three infinite lights of different colours, three positional lights with constant, linear
 * and quadratic attenuation, two spot lights (exponents 0 and 20), each with ambient,
 * diffuse and specular terms; smooth shading, depth test, perspective. Light positions are
 * given under a rotated modelview, so their eye-space transformation at the time of glLight
 * matters. */
#include "light_mesh.h"

static void light(int i, const GLfloat *pos, GLfloat r, GLfloat g, GLfloat b) {
    GLenum l = GL_LIGHT0 + i;
    const GLfloat amb[] = {0.05f * r, 0.05f * g, 0.05f * b, 1};
    const GLfloat dif[] = {r, g, b, 1};
    const GLfloat spe[] = {0.5f * r + 0.3f, 0.5f * g + 0.3f, 0.5f * b + 0.3f, 1};
    glLightfv(l, GL_POSITION, pos);
    glLightfv(l, GL_AMBIENT, amb);
    glLightfv(l, GL_DIFFUSE, dif);
    glLightfv(l, GL_SPECULAR, spe);
    glEnable(l);
}

static void draw(void) {
    scene_frustum(-0.6, 0.6, -0.6, 0.6, 1.5, 20);
    glClearColor(0.05f, 0.05f, 0.08f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    const GLfloat none[] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);

    glPushMatrix();
    glRotatef(25, 0, 1, 0);
    const GLfloat d0[] = {1, 0.3f, 1, 0}, d1[] = {-1, 0.5f, 0.5f, 0}, d2[] = {0, -1, 0.4f, 0};
    light(0, d0, 0.5f, 0.15f, 0.1f);
    light(1, d1, 0.1f, 0.35f, 0.15f);
    light(2, d2, 0.1f, 0.1f, 0.4f);
    glPopMatrix();
    const GLfloat p3[] = {1.5f, 1.5f, -2, 1}, p4[] = {-1.5f, -1, -2.5f, 1}, p5[] = {0, 2, -4, 1};
    light(3, p3, 0.9f, 0.8f, 0.2f);
    glLightf(GL_LIGHT3, GL_CONSTANT_ATTENUATION, 1.5f);
    light(4, p4, 0.2f, 0.9f, 0.9f);
    glLightf(GL_LIGHT4, GL_CONSTANT_ATTENUATION, 0);
    glLightf(GL_LIGHT4, GL_LINEAR_ATTENUATION, 0.8f);
    light(5, p5, 0.9f, 0.4f, 0.9f);
    glLightf(GL_LIGHT5, GL_QUADRATIC_ATTENUATION, 0.3f);
    const GLfloat s6[] = {0, 0, 0, 1}, s7[] = {1, -1.5f, -3, 1};
    const GLfloat dir6[] = {0.15f, -0.1f, -1}, dir7[] = {-0.3f, 0.4f, -1};
    light(6, s6, 0.6f, 0.6f, 0.6f);
    glLightfv(GL_LIGHT6, GL_SPOT_DIRECTION, dir6);
    glLightf(GL_LIGHT6, GL_SPOT_CUTOFF, 12);
    light(7, s7, 0.8f, 0.3f, 0.0f);
    glLightfv(GL_LIGHT7, GL_SPOT_DIRECTION, dir7);
    glLightf(GL_LIGHT7, GL_SPOT_CUTOFF, 40);
    glLightf(GL_LIGHT7, GL_SPOT_EXPONENT, 20);

    const GLfloat amb[] = {0.3f, 0.3f, 0.3f, 1}, dif[] = {0.8f, 0.8f, 0.8f, 1};
    const GLfloat spe[] = {0.6f, 0.6f, 0.6f, 1};
    glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spe);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);

    glTranslatef(0, 0, -4);
    light_mesh_sphere(0.9f, 48, 32, 0);
    glTranslatef(0, 0, -1.5f);
    glScalef(3, 3, 1);
    glEnable(GL_NORMALIZE);
    const GLfloat plane[] = {0.25f, 0.25f, 0.3f, 1};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, plane);
    light_mesh_plane(48);
    scene_check("draw");
}

SCENE_MAIN(draw)
