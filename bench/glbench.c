/* glbench: OpenGL workloads on OSMesa that time themselves.
 *
 * usage: glbench WORKLOAD [SECONDS]
 * Renders frames of WORKLOAD (each: glClear, the draw calls, glFinish) for at least SECONDS
 * (default 1) and 3 frames, after 2 warm-up frames, and prints one line:
 *   WORKLOAD fps=<frames per second> prims=<primitives per frame> size=<W>x<H>
 *            covered=<pixels of the last frame that are not black> renderer=<GL_RENDERER>
 * Workloads:
 *   immediate      20000 smooth triangles per frame, glColor3f + glVertex2f (512x512)
 *   drawarrays     the same triangles with glDrawArrays from client arrays
 *   drawelements   a 100x100 grid, shared vertices, glDrawElements with GL_UNSIGNED_INT
 *   fill_flat_z    8 full-screen quads back to front, flat shading, depth test (1024x768)
 *   fill_smooth_z  the same with Gouraud shading
 *   tri10          60000 triangles of 10 pixels each, smooth, depth test (1024x768)
 *   lit_immediate  a lit sphere of 40960 triangles (one directional light with specular,
 *                  smooth, depth test, perspective; 512x512), glNormal3fv + glVertex3fv
 *   lit_drawelements  the same sphere with glDrawElements from vertex and normal arrays
 *   lit_dlist      the same glNormal3fv + glVertex3fv calls compiled into a display list
 *                  once, called each frame
 *   textured       3 overlapping grids of 16x16 quads covering the window in perspective (a
 *                  tilted plane), 256x256 RGB texture, GL_LINEAR, GL_MODULATE with smooth
 *                  colours, GL_REPEAT, depth test (512x512), glTexCoord2f + glVertex3f
 *   gears          the picture glxgears draws (three lit gears from display lists, flat
 *                  shaded faces and teeth, smooth inner cylinders, back faces culled, depth
 *                  test, perspective) at 1024x768 and a fixed gear angle, without X
 *   blend          8 full-screen smooth quads with alpha 0.25-1, depth test, blending
 *                  GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA (1024x768)
 *   fog            the same quads opaque, in perspective depth, GL_LINEAR fog
 *   alphatest      the same quads with alpha test GL_GREATER 0.5
 *   stencil        the same quads with stencil test GL_EQUAL 0 and GL_INCR on depth pass
 *   lines          20000 smooth 1-pixel lines of 50-700 pixels, no depth test (1024x768)
 *   points         50000 smooth 3-pixel points (1024x768)
 *   drawpixels     4 glDrawPixels of a 512x512 GL_RGBA/GL_UNSIGNED_BYTE image (1024x768)
 *   readpixels     a full-screen quad, then glReadPixels of the whole window as
 *                  GL_RGBA/GL_UNSIGNED_BYTE (1024x768)
 *   texmip         a textured ground plane to the horizon, 256x256 RGBA with all mipmaps,
 *                  GL_LINEAR_MIPMAP_LINEAR, GL_MODULATE, depth test (1024x768)
 *   texnearest     the same plane with GL_NEAREST and GL_REPLACE
 *   texupload      a video player's frame: glTexSubImage2D of a whole 512x512 GL_RGBA /
 *                  GL_UNSIGNED_BYTE texture (two images, alternating) and one textured quad
 *                  covering the window, GL_LINEAR, GL_REPLACE (1024x768)
 * With GLBENCH_OUT=FILE the last frame's RGBA pixels are written to FILE (raw, W x H x 4).
 * Build: cc -O2 glbench.c -lOSMesa -lGL; run on softgl with LD_LIBRARY_PATH=<softgl>/build/lib.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int W = 512, H = 512;
static GLfloat *xy;   /* 2 floats per vertex */
static GLubyte *rgba; /* 4 bytes per vertex */
static GLuint *idx;
static GLfloat *xyz, *nrm; /* lit workloads: 3 floats per vertex each */
static int nverts, nidx, prims;
static GLuint lit_list;
static GLubyte *image; /* drawpixels: 512x512 RGBA; readpixels: the window */
static GLubyte *frames2[2]; /* texupload: two 512x512 RGBA images */

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static void *alloc(size_t n) {
    void *p = malloc(n);
    if (!p) {
        fprintf(stderr, "out of memory\n");
        exit(1);
    }
    return p;
}

static void color_of(int i, GLubyte *c) {
    c[0] = (GLubyte)(i * 37);
    c[1] = (GLubyte)(i * 91 + 50);
    c[2] = (GLubyte)(i * 13 + 100);
    c[3] = 255;
}

/* n x n cells of two triangles each, covering the window, as independent triangles. */
static void make_triangles(int n) {
    nverts = n * n * 6;
    prims = n * n * 2;
    xy = alloc(sizeof(GLfloat) * 2 * nverts);
    rgba = alloc(4 * (size_t)nverts);
    int v = 0;
    for (int j = 0; j < n; j++) {
        for (int i = 0; i < n; i++) {
            float x0 = (float)W * i / n, x1 = (float)W * (i + 1) / n;
            float y0 = (float)H * j / n, y1 = (float)H * (j + 1) / n;
            float c[6][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y0}, {x1, y1}, {x0, y1}};
            for (int k = 0; k < 6; k++, v++) {
                xy[2 * v] = c[k][0];
                xy[2 * v + 1] = c[k][1];
                color_of(v, rgba + 4 * v);
            }
        }
    }
}

/* A grid of (n+1)^2 shared vertices and n*n*2 indexed triangles. */
static void make_grid(int n) {
    nverts = (n + 1) * (n + 1);
    nidx = n * n * 6;
    prims = n * n * 2;
    xy = alloc(sizeof(GLfloat) * 2 * nverts);
    rgba = alloc(4 * (size_t)nverts);
    idx = alloc(sizeof(GLuint) * nidx);
    for (int j = 0; j <= n; j++) {
        for (int i = 0; i <= n; i++) {
            int v = j * (n + 1) + i;
            xy[2 * v] = (float)W * i / n;
            xy[2 * v + 1] = (float)H * j / n;
            color_of(v, rgba + 4 * v);
        }
    }
    int k = 0;
    for (int j = 0; j < n; j++) {
        for (int i = 0; i < n; i++) {
            GLuint a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
            GLuint t[6] = {a, b, c, a, c, d};
            memcpy(idx + k, t, sizeof t);
            k += 6;
        }
    }
}

/* Right triangles with legs of 4.47 pixels (area 10), packed over the window, with depth. */
static void make_tri10(int count) {
    nverts = count * 3;
    prims = count;
    xy = alloc(sizeof(GLfloat) * 2 * nverts);
    rgba = alloc(4 * (size_t)nverts);
    const float leg = 4.472136f;
    int per_row = (int)(W / leg);
    for (int t = 0; t < count; t++) {
        int cell = t % (per_row * (int)(H / leg));
        float x = (cell % per_row) * leg + 0.25f, y = (cell / per_row) * leg + 0.25f;
        float c[3][2] = {{x, y}, {x + leg, y}, {x, y + leg}};
        for (int k = 0; k < 3; k++) {
            int v = 3 * t + k;
            xy[2 * v] = c[k][0];
            xy[2 * v + 1] = c[k][1];
            color_of(v, rgba + 4 * v);
        }
    }
}

/* A unit sphere of `slices` x `stacks` cells (two triangles each, poles included), shared
 * vertices, indexed; normals are the positions. */
static void make_sphere(int slices, int stacks) {
    nverts = (slices + 1) * (stacks + 1);
    nidx = slices * stacks * 6;
    prims = slices * stacks * 2;
    xyz = alloc(sizeof(GLfloat) * 3 * nverts);
    nrm = alloc(sizeof(GLfloat) * 3 * nverts);
    idx = alloc(sizeof(GLuint) * nidx);
    for (int j = 0; j <= stacks; j++) {
        float phi = 3.14159265f * j / stacks;
        for (int i = 0; i <= slices; i++) {
            float th = 2 * 3.14159265f * i / slices;
            int v = j * (slices + 1) + i;
            float p[3] = {sinf(phi) * cosf(th), cosf(phi), sinf(phi) * sinf(th)};
            memcpy(xyz + 3 * v, p, sizeof p);
            memcpy(nrm + 3 * v, p, sizeof p);
        }
    }
    int k = 0;
    for (int j = 0; j < stacks; j++) {
        for (int i = 0; i < slices; i++) {
            GLuint a = j * (slices + 1) + i, b = a + 1, c = a + slices + 2, d = a + slices + 1;
            GLuint t[6] = {a, d, c, a, c, b}; /* counter-clockwise seen from outside */
            memcpy(idx + k, t, sizeof t);
            k += 6;
        }
    }
}

/* Perspective view of the sphere, one directional light with specular (shininess 32). */
static void lit_setup(void) {
    static const GLfloat pos[4] = {0.5f, 0.7f, 1.0f, 0.0f};
    static const GLfloat diffuse[4] = {0.8f, 0.5f, 0.3f, 1.0f};
    static const GLfloat specular[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glTranslatef(0, 0, -3);
    glRotatef(30, 1, 0.5f, 0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 32);
}

static void lit_calls(void) {
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < nidx; k++) {
        glNormal3fv(nrm + 3 * idx[k]);
        glVertex3fv(xyz + 3 * idx[k]);
    }
    glEnd();
}

static void frame_lit_immediate(void) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    lit_calls();
}

static void frame_lit_drawelements(void) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, nidx, GL_UNSIGNED_INT, idx);
}

static void frame_lit_dlist(void) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glCallList(lit_list);
}

/* textured: a 256x256 RGB checkerboard with gradients, bound with LINEAR filters. */
static void textured_setup(void) {
    GLubyte *t = alloc(256 * 256 * 3);
    for (int y = 0; y < 256; y++)
        for (int x = 0; x < 256; x++) {
            GLubyte *p = t + 3 * (y * 256 + x);
            int on = ((x >> 5) ^ (y >> 5)) & 1;
            p[0] = (GLubyte)(on ? 255 : x);
            p[1] = (GLubyte)(on ? y : 64);
            p[2] = (GLubyte)(on ? 128 : 255 - x);
        }
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 256, 256, 0, GL_RGB, GL_UNSIGNED_BYTE, t);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    free(t);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    prims = 3 * 16 * 16;
}

static void frame_textured(void) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    static const float depth[3] = {2.5f, 1.6f, 3.5f}; /* middle, front, back */
    for (int l = 0; l < 3; l++) {
        glLoadIdentity();
        glTranslatef(0.1f * l, 0, -depth[l]);
        glRotatef(-35.0f + 10.0f * l, 1, 0, 0);
        float ext = depth[l] * 1.6f;
        glBegin(GL_QUADS);
        for (int j = 0; j < 16; j++)
            for (int i = 0; i < 16; i++) {
                float x0 = -ext + 2 * ext * i / 16, x1 = -ext + 2 * ext * (i + 1) / 16;
                float y0 = -ext + 2 * ext * j / 16, y1 = -ext + 2 * ext * (j + 1) / 16;
                float s0 = 4.0f * i / 16, s1 = 4.0f * (i + 1) / 16;
                float t0 = 4.0f * j / 16, t1 = 4.0f * (j + 1) / 16;
                glColor3f(1.0f, 0.5f + 0.5f * i / 16, 0.5f + 0.5f * j / 16);
                glTexCoord2f(s0, t0);
                glVertex3f(x0, y0, 0);
                glColor3f(0.6f + 0.4f * l / 2, 1.0f, 0.8f);
                glTexCoord2f(s1, t0);
                glVertex3f(x1, y0, 0);
                glColor3f(1.0f, 1.0f, 1.0f);
                glTexCoord2f(s1, t1);
                glVertex3f(x1, y1, 0);
                glColor3f(0.7f, 0.8f + 0.2f * j / 16, 1.0f);
                glTexCoord2f(s0, t1);
                glVertex3f(x0, y1, 0);
            }
        glEnd();
    }
}

/* glxgears' gears (as tests/x11/gears.c): a gear of `teeth` teeth between radii r0 (hole) and
 * outer +- depth/2, `width` thick, centred on z = 0. */
static void gv(double r, double a, double z) {
    glVertex3f((float)(r * cos(a)), (float)(r * sin(a)), (float)z);
}

static void gear(double r0, double outer, double width, int teeth, double depth) {
    const double pi = 3.14159265358979;
    double r1 = outer - depth / 2, r2 = outer + depth / 2, da = 2 * pi / teeth / 4;
    double z = width * 0.5;
    glShadeModel(GL_FLAT);
    glNormal3f(0, 0, 1);
    glBegin(GL_QUAD_STRIP); /* front face */
    for (int i = 0; i <= teeth; i++) {
        double a = i * 2 * pi / teeth;
        gv(r0, a, z);
        gv(r1, a, z);
        if (i < teeth) {
            gv(r0, a, z);
            gv(r1, a + 3 * da, z);
        }
    }
    glEnd();
    glBegin(GL_QUADS); /* front sides of the teeth */
    for (int i = 0; i < teeth; i++) {
        double a = i * 2 * pi / teeth;
        gv(r1, a, z);
        gv(r2, a + da, z);
        gv(r2, a + 2 * da, z);
        gv(r1, a + 3 * da, z);
    }
    glEnd();
    glNormal3f(0, 0, -1);
    glBegin(GL_QUAD_STRIP); /* back face */
    for (int i = 0; i <= teeth; i++) {
        double a = i * 2 * pi / teeth;
        gv(r1, a, -z);
        gv(r0, a, -z);
        if (i < teeth) {
            gv(r1, a + 3 * da, -z);
            gv(r0, a, -z);
        }
    }
    glEnd();
    glBegin(GL_QUADS); /* back sides of the teeth */
    for (int i = 0; i < teeth; i++) {
        double a = i * 2 * pi / teeth;
        gv(r1, a + 3 * da, -z);
        gv(r2, a + 2 * da, -z);
        gv(r2, a + da, -z);
        gv(r1, a, -z);
    }
    glEnd();
    glBegin(GL_QUAD_STRIP); /* outward faces of the teeth */
    for (int i = 0; i < teeth; i++) {
        double a = i * 2 * pi / teeth;
        gv(r1, a, z);
        gv(r1, a, -z);
        double u = r2 * cos(a + da) - r1 * cos(a), v = r2 * sin(a + da) - r1 * sin(a);
        double len = sqrt(u * u + v * v);
        glNormal3f((float)(v / len), (float)(-u / len), 0);
        gv(r2, a + da, z);
        gv(r2, a + da, -z);
        glNormal3f((float)cos(a), (float)sin(a), 0);
        gv(r2, a + 2 * da, z);
        gv(r2, a + 2 * da, -z);
        u = r1 * cos(a + 3 * da) - r2 * cos(a + 2 * da);
        v = r1 * sin(a + 3 * da) - r2 * sin(a + 2 * da);
        glNormal3f((float)v, (float)-u, 0);
        gv(r1, a + 3 * da, z);
        gv(r1, a + 3 * da, -z);
        glNormal3f((float)cos(a), (float)sin(a), 0);
    }
    gv(r1, 0, z);
    gv(r1, 0, -z);
    glEnd();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUAD_STRIP); /* the hole's cylinder */
    for (int i = 0; i <= teeth; i++) {
        double a = i * 2 * pi / teeth;
        glNormal3f((float)-cos(a), (float)-sin(a), 0);
        gv(r0, a, -z);
        gv(r0, a, z);
    }
    glEnd();
}

static GLuint gear_lists[3];

static GLuint gear_list(const GLfloat *color, double r0, double outer, double width, int teeth) {
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, color);
    gear(r0, outer, width, teeth, 0.7);
    glEndList();
    return l;
}

/* glxgears' state: one infinite light, culling, normalize, its frustum for the window. */
static void gears_setup(void) {
    static const GLfloat pos[4] = {5, 5, 10, 0};
    static const GLfloat red[4] = {0.8f, 0.1f, 0, 1}, green[4] = {0, 0.8f, 0.2f, 1};
    static const GLfloat blue[4] = {0.2f, 0.2f, 1, 1};
    double h = (double)H / W;
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    gear_lists[0] = gear_list(red, 1.0, 4.0, 1.0, 20);
    gear_lists[1] = gear_list(green, 0.5, 2.0, 2.0, 10);
    gear_lists[2] = gear_list(blue, 1.3, 2.0, 0.5, 10);
    glEnable(GL_NORMALIZE);
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -h, h, 5, 60);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -40);
    prims = 0; /* not counted: quads and strips */
}

static void place_gear(GLuint list, float x, float y, float angle) {
    glPushMatrix();
    glTranslatef(x, y, 0);
    glRotatef(angle, 0, 0, 1);
    glCallList(list);
    glPopMatrix();
}

static void frame_gears(void) {
    const float angle = 37;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(20, 1, 0, 0);
    glRotatef(30, 0, 1, 0);
    place_gear(gear_lists[0], -3, -2, angle);
    place_gear(gear_lists[1], 3.1f, -2, -2 * angle - 9);
    place_gear(gear_lists[2], -3.1f, 4.2f, -2 * angle - 25);
    glPopMatrix();
}

/* blend, fog, alphatest, stencil: frame_fill's quads with alpha from 0.25 to 1. */
static void frame_fill_alpha(void) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (int q = 0; q < 8; q++) {
        float z = 0.9f - q * 0.2f; /* back to front: every fragment passes the depth test */
        glColor4f(1, q / 8.0f, 0, 0.25f);
        glVertex3f(0, 0, -z);
        glColor4f(0, 1, q / 8.0f, 0.5f);
        glVertex3f(W, 0, -z);
        glColor4f(q / 8.0f, 0, 1, 1.0f);
        glVertex3f(W, H, -z);
        glColor4f(1, 1, 1, 0.75f);
        glVertex3f(0, H, -z);
    }
    glEnd();
}

static void frame_lines(void) {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINES);
    for (int i = 0; i < 20000; i++) {
        float a = i * 0.001f;
        glColor3f(1, a - (int)a, 0.5f);
        glVertex2f(512 + 400 * cosf(a), 384 + 300 * sinf(a));
        glColor3f(0.2f, 0.4f, a - (int)a);
        glVertex2f(512 + 100 * cosf(a * 3), 384 + 100 * sinf(a * 7));
    }
    glEnd();
}

static void frame_points(void) {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    for (int i = 0; i < 50000; i++) {
        glColor3f(1, (i % 97) / 97.0f, 0.5f);
        glVertex2f((i * 37) % W + 0.5f, (i * 91) % H + 0.5f);
    }
    glEnd();
}

static void frame_drawpixels(void) {
    glClear(GL_COLOR_BUFFER_BIT);
    for (int i = 0; i < 4; i++) {
        glRasterPos2i(i * 160, i * 80);
        glDrawPixels(512, 512, GL_RGBA, GL_UNSIGNED_BYTE, image);
    }
}

static void texupload_setup(void) {
    for (int f = 0; f < 2; f++) {
        frames2[f] = alloc(512 * 512 * 4);
        for (long i = 0; i < 512L * 512 * 4; i++)
            frames2[f][i] = (GLubyte)((i * (7 + 4 * f)) ^ (i >> 11));
    }
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 512, 512, 0, GL_RGBA, GL_UNSIGNED_BYTE, frames2[0]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
}

static void frame_texupload(void) {
    static int n;
    glClear(GL_COLOR_BUFFER_BIT);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 512, 512, GL_RGBA, GL_UNSIGNED_BYTE, frames2[n++ & 1]);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex2f(0, 0);
    glTexCoord2f(1, 0);
    glVertex2f(W, 0);
    glTexCoord2f(1, 1);
    glVertex2f(W, H);
    glTexCoord2f(0, 1);
    glVertex2f(0, H);
    glEnd();
}

static void frame_readpixels(void) {
    frame_fill_alpha();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, image);
}

/* texmip, texnearest: a 200 x 200 ground plane seen from just above it, texture repeated 32
 * times across it. */
static void frame_ground(void) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    glColor3f(1, 0.8f, 0.6f);
    glTexCoord2f(0, 0);
    glVertex3f(-100, -1, -0.5f);
    glColor3f(0.6f, 1, 0.8f);
    glTexCoord2f(32, 0);
    glVertex3f(100, -1, -0.5f);
    glColor3f(0.8f, 0.6f, 1);
    glTexCoord2f(32, 32);
    glVertex3f(100, -1, -200);
    glColor3f(1, 1, 1);
    glTexCoord2f(0, 32);
    glVertex3f(-100, -1, -200);
    glEnd();
}

/* A 256x256 RGBA texture with every mipmap level (2x2 box filter), for the ground plane. */
static void ground_setup(int mip) {
    int n = 256;
    GLubyte *t = alloc(n * n * 4), *u = alloc(n * n * 4);
    for (int y = 0; y < n; y++)
        for (int x = 0; x < n; x++) {
            GLubyte *p = t + 4 * (y * n + x);
            int on = ((x >> 4) ^ (y >> 4)) & 1;
            p[0] = (GLubyte)(on ? 240 : x);
            p[1] = (GLubyte)(on ? y : 40);
            p[2] = (GLubyte)(on ? 60 : 255 - y);
            p[3] = 255;
        }
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    for (int level = 0; n >= 1; level++, n /= 2) {
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
        if (n == 1)
            break;
        int m = n / 2;
        for (int y = 0; y < m; y++)
            for (int x = 0; x < m; x++)
                for (int c = 0; c < 4; c++) {
                    const GLubyte *s = t + 4 * (2 * y * n + 2 * x) + c;
                    u[4 * (y * m + x) + c] = (GLubyte)((s[0] + s[4] + s[4 * n] + s[4 * n + 4] + 2) / 4);
                }
        GLubyte *sw = t;
        t = u;
        u = sw;
    }
    free(t);
    free(u);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mip ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mip ? GL_LINEAR : GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mip ? GL_MODULATE : GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.375, 0.375, 0.5, 250);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    prims = 2;
}

static void ortho(void) {
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void arrays_on(void) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, xy);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, rgba);
}

static void frame_immediate(void) {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (int v = 0; v < nverts; v++) {
        glColor3f(rgba[4 * v] / 255.0f, rgba[4 * v + 1] / 255.0f, rgba[4 * v + 2] / 255.0f);
        glVertex2f(xy[2 * v], xy[2 * v + 1]);
    }
    glEnd();
}

static void frame_drawarrays(void) {
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, nverts);
}

static void frame_drawelements(void) {
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, nidx, GL_UNSIGNED_INT, idx);
}

static void frame_fill(void) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (int q = 0; q < 8; q++) {
        float z = 0.9f - q * 0.2f; /* back to front: every fragment passes */
        glColor3f(1, q / 8.0f, 0);
        glVertex3f(0, 0, -z);
        glColor3f(0, 1, q / 8.0f);
        glVertex3f(W, 0, -z);
        glColor3f(q / 8.0f, 0, 1);
        glVertex3f(W, H, -z);
        glColor3f(1, 1, 1);
        glVertex3f(0, H, -z);
    }
    glEnd();
}

static void frame_tri10(void) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, nverts);
}

int main(int argc, char **argv) {
    if (argc < 2) {
        fprintf(stderr, "usage: glbench WORKLOAD [SECONDS]\n");
        return 2;
    }
    const char *name = argv[1];
    double seconds = argc > 2 ? atof(argv[2]) : 1.0;
    void (*frame)(void) = NULL;
    int depth = 0;
    int lit = !strncmp(name, "lit_", 4);
    static const char *big[] = {"fill_flat_z", "fill_smooth_z", "tri10", "gears", "blend", "fog",
                                "alphatest", "stencil", "lines", "points", "drawpixels",
                                "readpixels", "texmip", "texnearest", "texupload"};
    for (size_t i = 0; i < sizeof big / sizeof *big; i++)
        if (!strcmp(name, big[i]))
            W = 1024, H = 768;
    int fills = !strcmp(name, "blend") || !strcmp(name, "fog") || !strcmp(name, "alphatest") ||
                !strcmp(name, "stencil");
    if (!strcmp(name, "fill_flat_z") || !strcmp(name, "fill_smooth_z") || !strcmp(name, "tri10") ||
        !strcmp(name, "gears") || fills) {
        W = 1024;
        H = 768;
        depth = 1;
    }
    if (lit) {
        make_sphere(160, 128);
        depth = 1;
    }
    if (!strcmp(name, "immediate")) {
        make_triangles(100);
        frame = frame_immediate;
    } else if (!strcmp(name, "drawarrays")) {
        make_triangles(100);
        frame = frame_drawarrays;
    } else if (!strcmp(name, "drawelements")) {
        make_grid(100);
        frame = frame_drawelements;
    } else if (!strcmp(name, "fill_flat_z") || !strcmp(name, "fill_smooth_z")) {
        prims = 16;
        frame = frame_fill;
    } else if (!strcmp(name, "tri10")) {
        make_tri10(60000);
        frame = frame_tri10;
    } else if (!strcmp(name, "lit_immediate")) {
        frame = frame_lit_immediate;
    } else if (!strcmp(name, "lit_drawelements")) {
        frame = frame_lit_drawelements;
    } else if (!strcmp(name, "lit_dlist")) {
        frame = frame_lit_dlist;
    } else if (!strcmp(name, "textured")) {
        depth = 1;
        frame = frame_textured;
    } else if (!strcmp(name, "gears")) {
        frame = frame_gears;
    } else if (fills) {
        prims = 16;
        frame = frame_fill_alpha;
    } else if (!strcmp(name, "lines")) {
        prims = 20000;
        frame = frame_lines;
    } else if (!strcmp(name, "points")) {
        prims = 50000;
        frame = frame_points;
    } else if (!strcmp(name, "drawpixels")) {
        prims = 4;
        frame = frame_drawpixels;
    } else if (!strcmp(name, "readpixels")) {
        prims = 16;
        frame = frame_readpixels;
    } else if (!strcmp(name, "texupload")) {
        prims = 1;
        frame = frame_texupload;
    } else if (!strcmp(name, "texmip") || !strcmp(name, "texnearest")) {
        depth = 1;
        frame = frame_ground;
    } else {
        fprintf(stderr, "glbench: unknown workload %s\n", name);
        return 2;
    }

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, fills ? 8 : 0, 0, NULL);
    GLubyte *buf = alloc((size_t)W * H * 4);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "glbench: OSMesa setup failed\n");
        return 1;
    }
    ortho();
    glClearColor(0, 0, 0, 1);
    glShadeModel(strcmp(name, "fill_flat_z") ? GL_SMOOTH : GL_FLAT);
    if (depth) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
    }
    if (frame == frame_drawarrays || frame == frame_drawelements || frame == frame_tri10)
        arrays_on();
    if (frame == frame_textured)
        textured_setup();
    if (lit) {
        lit_setup();
        if (frame == frame_lit_drawelements) {
            glEnableClientState(GL_VERTEX_ARRAY);
            glEnableClientState(GL_NORMAL_ARRAY);
            glVertexPointer(3, GL_FLOAT, 0, xyz);
            glNormalPointer(GL_FLOAT, 0, nrm);
        } else if (frame == frame_lit_dlist) {
            lit_list = glGenLists(1);
            glNewList(lit_list, GL_COMPILE);
            lit_calls();
            glEndList();
        }
    }
    if (frame == frame_gears)
        gears_setup();
    if (frame == frame_texupload)
        texupload_setup();
    if (frame == frame_ground)
        ground_setup(!strcmp(name, "texmip"));
    if (frame == frame_drawpixels || frame == frame_readpixels) {
        image = alloc((size_t)W * H * 4);
        for (long i = 0; i < (long)W * H * 4; i++)
            image[i] = (GLubyte)((i * 7) ^ (i >> 11));
    }
    if (!strcmp(name, "blend")) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    } else if (!strcmp(name, "fog")) {
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0, W, 0, H, 0.05, 2); /* the quads at eye distance 0.1 to 1.7 */
        glMatrixMode(GL_MODELVIEW);
        glTranslatef(0, 0, -1.0f);
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, 0.0f);
        glFogf(GL_FOG_END, 2.0f);
        static const GLfloat fog_color[4] = {0.5f, 0.5f, 0.6f, 1};
        glFogfv(GL_FOG_COLOR, fog_color);
    } else if (!strcmp(name, "alphatest")) {
        glEnable(GL_ALPHA_TEST);
        glAlphaFunc(GL_GREATER, 0.5f);
    } else if (!strcmp(name, "stencil")) {
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_EQUAL, 0, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    } else if (!strcmp(name, "points")) {
        glPointSize(3);
    }

    for (int i = 0; i < 2; i++)
        frame();
    glFinish();
    int frames = 0;
    double start = now(), t;
    do {
        frame();
        glFinish();
        frames++;
        t = now() - start;
    } while (t < seconds || frames < 3);
    GLenum err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "glbench: GL error 0x%04x\n", err);
        return 3;
    }
    /* How many pixels the last frame covered: lets run.sh see a run that drew nothing. */
    long covered = 0;
    for (long i = 0; i < (long)W * H; i++)
        covered += (buf[4 * i] | buf[4 * i + 1] | buf[4 * i + 2]) != 0;
    /* GLBENCH_OUT=file: the last frame's RGBA pixels, raw, to compare implementations or
     * builds bit for bit. */
    const char *dump = getenv("GLBENCH_OUT");
    if (dump) {
        FILE *f = fopen(dump, "wb");
        if (!f || fwrite(buf, 4, (size_t)W * H, f) != (size_t)W * H || fclose(f)) {
            fprintf(stderr, "glbench: cannot write %s\n", dump);
            return 1;
        }
    }
    const char *renderer = (const char *)glGetString(GL_RENDERER);
    printf("%s fps=%.2f prims=%d size=%dx%d covered=%ld renderer=%s\n", name, frames / t, prims,
           W, H, covered, renderer ? renderer : "?");
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
