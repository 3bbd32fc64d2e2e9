/* texgen_feedback: generated texture coordinates (spec 2.10.4) and the raster distance used by
 * fog (spec 2.13) read back through feedback and glGet, compared with Mesa value by value.
 * Each mode is set on s, t, r (q where allowed) under one modelview and evaluated under
 * another (eye planes are transformed at glTexGen time), with and without GL_NORMALIZE and a
 * texture matrix. Mesa only feeds back texture coordinates while a complete texture is
 * enabled, so one is bound. Values are printed to 4 decimals. */
#include "check.h"

static void point(const char *name, const float n[3], const float v[3]) {
    GLfloat fb[64];
    glFeedbackBuffer(64, GL_4D_COLOR_TEXTURE, fb);
    glRenderMode(GL_FEEDBACK);
    glNormal3fv(n);
    glBegin(GL_POINTS);
    glVertex3fv(v);
    glEnd();
    int count = glRenderMode(GL_RENDER);
    if (count != 13)
        printf("%s count %d\n", name, count);
    else
        printf("%s %.4f %.4f %.4f %.4f\n", name, fb[9], fb[10], fb[11], fb[12]);
}

static void gen(GLenum coord, GLint mode) {
    glTexGeni(coord, GL_TEXTURE_GEN_MODE, mode);
    glEnable(GL_TEXTURE_GEN_S + (coord - GL_S));
}

int main(void) {
    check_start();
    static const GLubyte white[4] = {255, 255, 255, 255};
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-10, 10, -10, 10, -10, 10);
    glMatrixMode(GL_MODELVIEW);

    static const GLint modes[5] = {GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP,
                                   GL_NORMAL_MAP, GL_REFLECTION_MAP};
    static const char *names[5] = {"object", "eye", "sphere", "normal", "reflection"};
    static const float normals[3][3] = {{0.6f, 0, 0.8f}, {-0.3f, 0.9f, 0.2f}, {0, 0, 1}};
    static const float verts[3][3] = {{0.5f, 0.3f, -1}, {-1.2f, 0.7f, -2.5f}, {0.1f, -0.4f, 0.6f}};
    static const GLfloat planes[4][4] = {
        {1, 0.5f, -0.25f, 0.1f}, {0, 2, 1, -1}, {0.3f, -0.7f, 0.2f, 0.5f}, {1, 1, 1, 1}};
    char name[96];
    for (int m = 0; m < 5; m++) {
        for (int normalize = 0; normalize < 2; normalize++) {
            for (int tm = 0; tm < 2; tm++) {
                glLoadIdentity();
                glRotatef(30, 1, 2, 0.5f);
                glTranslatef(0.5f, -0.25f, 1);
                for (int c = 0; c < 4; c++) {
                    glTexGenfv(GL_S + c, GL_OBJECT_PLANE, planes[c]);
                    glTexGenfv(GL_S + c, GL_EYE_PLANE, planes[(c + 1) % 4]);
                    glDisable(GL_TEXTURE_GEN_S + c);
                }
                gen(GL_S, modes[m]);
                gen(GL_T, modes[m]);
                if (modes[m] != GL_SPHERE_MAP)
                    gen(GL_R, modes[m]);
                if (modes[m] == GL_OBJECT_LINEAR || modes[m] == GL_EYE_LINEAR)
                    gen(GL_Q, modes[m]);
                if (normalize)
                    glEnable(GL_NORMALIZE);
                else
                    glDisable(GL_NORMALIZE);
                glMatrixMode(GL_TEXTURE);
                glLoadIdentity();
                if (tm) {
                    glTranslatef(0.25f, 0.5f, 0);
                    glRotatef(40, 0, 0, 1);
                    glScalef(2, 0.5f, 1.5f);
                }
                glMatrixMode(GL_MODELVIEW);
                /* the drawing modelview: non-uniform scale and rotation */
                glLoadIdentity();
                glRotatef(-50, 0.2f, 1, 0.3f);
                glScalef(2, 1.5f, 0.75f);
                glMultiTexCoord4f(GL_TEXTURE0, 0.7f, 0.6f, 0.5f, 0.9f);
                for (int p = 0; p < 3; p++) {
                    snprintf(name, sizeof name, "texgen.%s.normalize%d.texmatrix%d.point%d",
                             names[m], normalize, tm, p);
                    point(name, normals[p], verts[p]);
                }
            }
        }
    }

    /* The raster position's fog distance: the eye distance, or the fog coordinate. */
    glLoadIdentity();
    glRotatef(20, 0, 1, 0);
    glTranslatef(0.5f, 1, -3);
    glRasterPos3f(0.25f, -0.5f, 0.75f);
    check_float("raster_distance.eye", GL_CURRENT_RASTER_DISTANCE);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glFogCoordf(-2.5f);
    glRasterPos3f(0.25f, -0.5f, 0.75f);
    check_float("raster_distance.fog_coordinate", GL_CURRENT_RASTER_DISTANCE);
    glWindowPos2f(3, 4);
    check_float("raster_distance.window_pos_fog_coordinate", GL_CURRENT_RASTER_DISTANCE);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
    glWindowPos2f(3, 4);
    check_float("raster_distance.window_pos_depth", GL_CURRENT_RASTER_DISTANCE);
    E("texgen.no_error", (void)0);
    return 0;
}
