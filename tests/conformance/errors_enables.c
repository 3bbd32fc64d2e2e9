/* glEnable / glDisable / glIsEnabled of every capability of GL 1.5 (spec 2.11-4.1, state tables
 * 6.5-6.29) and of enums that are no capability, glEnableClientState of every array, and glHint
 * of every target: each prints its error and the value glIsEnabled / glGetIntegerv read back. */
#include "check.h"

static void cap(const char *name, GLenum c) {
    char buf[96];
    snprintf(buf, sizeof buf, "glEnable.%s", name);
    E(buf, glEnable(c));
    snprintf(buf, sizeof buf, "glIsEnabled.%s", name);
    check_clear_errors();
    GLboolean on = glIsEnabled(c);
    printf("%s %d 0x%04x\n", buf, on, glGetError());
    snprintf(buf, sizeof buf, "glDisable.%s", name);
    E(buf, glDisable(c));
    snprintf(buf, sizeof buf, "glIsEnabled.%s_after_disable", name);
    printf("%s %d\n", buf, glIsEnabled(c));
}

static void client(const char *name, GLenum a) {
    char buf[96];
    snprintf(buf, sizeof buf, "glEnableClientState.%s", name);
    E(buf, glEnableClientState(a));
    snprintf(buf, sizeof buf, "glIsEnabled.%s", name);
    printf("%s %d\n", buf, glIsEnabled(a));
    snprintf(buf, sizeof buf, "glDisableClientState.%s", name);
    E(buf, glDisableClientState(a));
}

static void hint(const char *name, GLenum target) {
    char buf[96];
    static const GLenum modes[3] = {GL_FASTEST, GL_NICEST, GL_DONT_CARE};
    for (int i = 0; i < 3; i++) {
        snprintf(buf, sizeof buf, "glHint.%s_%d", name, i);
        E(buf, glHint(target, modes[i]));
    }
    snprintf(buf, sizeof buf, "glHint.%s_value", name);
    check_int(buf, target);
}

int main(void) {
    check_start();
#define CAP(c) cap(#c, c)
    CAP(GL_ALPHA_TEST); CAP(GL_AUTO_NORMAL); CAP(GL_BLEND); CAP(GL_CLIP_PLANE0);
    CAP(GL_CLIP_PLANE5); CAP(GL_COLOR_LOGIC_OP); CAP(GL_COLOR_MATERIAL); CAP(GL_COLOR_SUM);
    CAP(GL_CULL_FACE); CAP(GL_DEPTH_TEST); CAP(GL_DITHER); CAP(GL_FOG); CAP(GL_INDEX_LOGIC_OP);
    CAP(GL_LIGHT0); CAP(GL_LIGHT7); CAP(GL_LIGHTING); CAP(GL_LINE_SMOOTH); CAP(GL_LINE_STIPPLE);
    CAP(GL_MAP1_COLOR_4); CAP(GL_MAP1_INDEX); CAP(GL_MAP1_NORMAL); CAP(GL_MAP1_TEXTURE_COORD_1);
    CAP(GL_MAP1_TEXTURE_COORD_2); CAP(GL_MAP1_TEXTURE_COORD_3); CAP(GL_MAP1_TEXTURE_COORD_4);
    CAP(GL_MAP1_VERTEX_3); CAP(GL_MAP1_VERTEX_4); CAP(GL_MAP2_COLOR_4); CAP(GL_MAP2_INDEX);
    CAP(GL_MAP2_NORMAL); CAP(GL_MAP2_TEXTURE_COORD_1); CAP(GL_MAP2_TEXTURE_COORD_2);
    CAP(GL_MAP2_TEXTURE_COORD_3); CAP(GL_MAP2_TEXTURE_COORD_4); CAP(GL_MAP2_VERTEX_3);
    CAP(GL_MAP2_VERTEX_4); CAP(GL_MULTISAMPLE); CAP(GL_NORMALIZE); CAP(GL_POINT_SMOOTH);
    CAP(GL_POLYGON_OFFSET_FILL); CAP(GL_POLYGON_OFFSET_LINE); CAP(GL_POLYGON_OFFSET_POINT);
    CAP(GL_POLYGON_SMOOTH); CAP(GL_POLYGON_STIPPLE); CAP(GL_RESCALE_NORMAL);
    CAP(GL_SAMPLE_ALPHA_TO_COVERAGE); CAP(GL_SAMPLE_ALPHA_TO_ONE); CAP(GL_SAMPLE_COVERAGE);
    CAP(GL_SCISSOR_TEST); CAP(GL_STENCIL_TEST); CAP(GL_TEXTURE_1D); CAP(GL_TEXTURE_2D);
    CAP(GL_TEXTURE_3D); CAP(GL_TEXTURE_CUBE_MAP); CAP(GL_TEXTURE_GEN_Q); CAP(GL_TEXTURE_GEN_R);
    CAP(GL_TEXTURE_GEN_S); CAP(GL_TEXTURE_GEN_T);
    /* not capabilities */
    CAP(GL_TEXTURE_ENV); CAP(GL_FRONT); CAP(GL_LINE); CAP(GL_POINT); CAP(GL_LIGHT_MODEL_TWO_SIDE);
    CAP(GL_SHADE_MODEL); CAP(GL_TEXTURE_GEN_MODE); CAP(GL_SELECT); CAP(GL_ZERO);
    /* client arrays */
#define CLIENT(a) client(#a, a)
    CLIENT(GL_VERTEX_ARRAY); CLIENT(GL_NORMAL_ARRAY); CLIENT(GL_COLOR_ARRAY);
    CLIENT(GL_SECONDARY_COLOR_ARRAY); CLIENT(GL_INDEX_ARRAY); CLIENT(GL_FOG_COORD_ARRAY);
    CLIENT(GL_TEXTURE_COORD_ARRAY); CLIENT(GL_EDGE_FLAG_ARRAY); CLIENT(GL_BLEND);
    CLIENT(GL_VERTEX_ARRAY_POINTER);
    /* texture coordinate arrays are per client active unit */
    glClientActiveTexture(GL_TEXTURE1);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    check_int("glEnableClientState.unit0_tex_array", GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE1);
    check_int("glEnableClientState.unit1_tex_array", GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    /* texture enables are per server active unit */
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    check_int("glEnable.unit0_texture_2d", GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    check_int("glEnable.unit1_texture_2d", GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    /* hints */
#define HINT(t) hint(#t, t)
    HINT(GL_FOG_HINT); HINT(GL_LINE_SMOOTH_HINT); HINT(GL_PERSPECTIVE_CORRECTION_HINT);
    HINT(GL_POINT_SMOOTH_HINT); HINT(GL_POLYGON_SMOOTH_HINT); HINT(GL_GENERATE_MIPMAP_HINT);
    HINT(GL_TEXTURE_COMPRESSION_HINT);
    E("glHint.bad_target_blend", glHint(GL_BLEND, GL_NICEST));
    E("glHint.bad_mode_zero", glHint(GL_FOG_HINT, 0));
    return 0;
}
