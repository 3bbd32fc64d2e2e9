/* light_spot_edge: spot lights on a finely tessellated plane (spec eq. 2.5): cutoff 20 with
 * exponent 0 (the cone's edge is a hard step at the vertices), cutoff 30 with exponent 8,
 * cutoff 90 with exponent 2, and an attenuated positional light of cutoff 180; diffuse only,
 * smooth shading. The 100x100 grid puts many vertices just inside and just outside the
 * first cone's edge. */
#include "light_mesh.h"

static void spot(int i, const GLfloat *pos, const GLfloat *dir, float cut, float exp,
                 GLfloat r, GLfloat g, GLfloat b) {
    GLenum l = GL_LIGHT0 + i;
    const GLfloat dif[] = {r, g, b, 1}, none[] = {0, 0, 0, 1};
    glLightfv(l, GL_POSITION, pos);
    glLightfv(l, GL_SPOT_DIRECTION, dir);
    glLightf(l, GL_SPOT_CUTOFF, cut);
    glLightf(l, GL_SPOT_EXPONENT, exp);
    glLightfv(l, GL_DIFFUSE, dif);
    glLightfv(l, GL_SPECULAR, none);
    glEnable(l);
}

static void draw(void) {
    scene_ortho(-1, 1, -1, 1);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    const GLfloat none[] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    /* Light 0 at (-0.5, 0.5, 1) straight down -z: tan(20°) = 0.364 in the plane z = 0. */
    const GLfloat p0[] = {-0.5f, 0.5f, 1, 1}, d0[] = {0, 0, -1};
    spot(0, p0, d0, 20, 0, 1, 0.2f, 0.2f);
    const GLfloat p1[] = {0.5f, 0.5f, 0.8f, 1}, d1[] = {0.2f, -0.3f, -1};
    spot(1, p1, d1, 30, 8, 0.2f, 1, 0.2f);
    const GLfloat p2[] = {0, -0.4f, 0.3f, 1}, d2[] = {0, -1, -0.5f};
    spot(2, p2, d2, 90, 2, 0.3f, 0.3f, 1);
    const GLfloat p3[] = {0.6f, -0.6f, 0.2f, 1}, d3[] = {0, 0, -1};
    spot(3, p3, d3, 180, 0, 1, 1, 0.5f);
    glLightf(GL_LIGHT3, GL_CONSTANT_ATTENUATION, 0.2f);
    glLightf(GL_LIGHT3, GL_QUADRATIC_ATTENUATION, 6);
    const GLfloat white[] = {1, 1, 1, 1};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, white);
    glMaterialfv(GL_FRONT, GL_AMBIENT, none);
    light_mesh_plane(100);
    scene_check("draw");
}

SCENE_MAIN(draw)
