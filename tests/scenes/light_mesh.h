/* light_mesh.h: meshes for the lighting scenes (light_*.c), drawn as triangle strips so
 * that softgl and Mesa split them into the same triangles (quads may be split along either
 * diagonal, spec 3.5.1). Normals are given per vertex; colours too when `colored` is set. */
#ifndef SOFTGL_LIGHT_MESH_H
#define SOFTGL_LIGHT_MESH_H
#include "scene.h"
#include <math.h>

#define LIGHT_PI 3.14159265358979f

/* A deterministic colour for a point on the unit sphere. */
static void light_mesh_color(float x, float y, float z) {
    glColor4f(0.5f + 0.5f * x, 0.5f + 0.5f * y, 0.5f + 0.5f * z, 0.6f + 0.4f * y * y);
}

static void light_mesh_sphere_vertex(float phi, float th, float r, int colored) {
    float x = sinf(phi) * cosf(th), y = cosf(phi), z = sinf(phi) * sinf(th);
    if (colored)
        light_mesh_color(x, y, z);
    glNormal3f(x, y, z);
    glVertex3f(r * x, r * y, r * z);
}

/* A sphere of radius r around the origin: `stacks` strips of `slices` cells. */
SCENE_UNUSED static void light_mesh_sphere(float r, int slices, int stacks, int colored) {
    for (int j = 0; j < stacks; j++) {
        float p0 = LIGHT_PI * j / stacks, p1 = LIGHT_PI * (j + 1) / stacks;
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= slices; i++) {
            float th = -2 * LIGHT_PI * i / slices;
            light_mesh_sphere_vertex(p0, th, r, colored);
            light_mesh_sphere_vertex(p1, th, r, colored);
        }
        glEnd();
    }
}

/* The plane z = 0 over [-1,1]^2 facing +z, `n` x `n` cells. */
SCENE_UNUSED static void light_mesh_plane(int n) {
    glNormal3f(0, 0, 1);
    for (int j = 0; j < n; j++) {
        float y0 = -1 + 2.0f * j / n, y1 = -1 + 2.0f * (j + 1) / n;
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= n; i++) {
            float x = -1 + 2.0f * i / n;
            glVertex3f(x, y1, 0);
            glVertex3f(x, y0, 0);
        }
        glEnd();
    }
}

/* An open tube of radius r along y from -h to h, `slices` cells around, normals outwards;
 * only the angles [a0, a1) (radians) are drawn. */
SCENE_UNUSED static void light_mesh_tube(float r, float h, int slices, int rows, float a0, float a1) {
    for (int j = 0; j < rows; j++) {
        float y0 = -h + 2 * h * j / rows, y1 = -h + 2 * h * (j + 1) / rows;
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= slices; i++) {
            float a = a0 + (a1 - a0) * i / slices;
            float x = cosf(a), z = sinf(a);
            glNormal3f(x, 0, z);
            glVertex3f(r * x, y1, r * z);
            glVertex3f(r * x, y0, r * z);
        }
        glEnd();
    }
}
#endif
