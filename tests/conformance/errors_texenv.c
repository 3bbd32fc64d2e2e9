/* glTexEnv of every GL 1.5 parameter (spec 3.8.13, tables 3.20-3.21) with valid and invalid
 * values, each followed by the glGetTexEnviv readback. */
#include "check.h"

static void env(const char *name, GLenum pname, GLint value) {
    char buf[96];
    GLint v = -1;
    snprintf(buf, sizeof buf, "glTexEnv.%s", name);
    E(buf, glTexEnvi(GL_TEXTURE_ENV, pname, value));
    glGetTexEnviv(GL_TEXTURE_ENV, pname, &v);
    printf("glGetTexEnv.%s 0x%04x\n", name, v);
}

int main(void) {
    check_start();
#define ENV(pname, value) env(#pname "." #value, pname, value)
    ENV(GL_TEXTURE_ENV_MODE, GL_REPLACE); ENV(GL_TEXTURE_ENV_MODE, GL_ADD);
    ENV(GL_TEXTURE_ENV_MODE, GL_BLEND); ENV(GL_TEXTURE_ENV_MODE, GL_DECAL);
    ENV(GL_TEXTURE_ENV_MODE, GL_COMBINE); ENV(GL_TEXTURE_ENV_MODE, GL_SUBTRACT);
    ENV(GL_COMBINE_RGB, GL_REPLACE); ENV(GL_COMBINE_RGB, GL_MODULATE); ENV(GL_COMBINE_RGB, GL_ADD);
    ENV(GL_COMBINE_RGB, GL_ADD_SIGNED); ENV(GL_COMBINE_RGB, GL_INTERPOLATE);
    ENV(GL_COMBINE_RGB, GL_SUBTRACT); ENV(GL_COMBINE_RGB, GL_DOT3_RGB);
    ENV(GL_COMBINE_RGB, GL_DOT3_RGBA); ENV(GL_COMBINE_RGB, GL_DECAL); ENV(GL_COMBINE_RGB, GL_BLEND);
    ENV(GL_COMBINE_ALPHA, GL_SUBTRACT); ENV(GL_COMBINE_ALPHA, GL_INTERPOLATE);
    ENV(GL_COMBINE_ALPHA, GL_DOT3_RGBA); ENV(GL_COMBINE_ALPHA, GL_ADD_SIGNED);
    ENV(GL_SOURCE0_RGB, GL_TEXTURE); ENV(GL_SOURCE0_RGB, GL_TEXTURE1); ENV(GL_SOURCE1_RGB, GL_CONSTANT);
    ENV(GL_SOURCE2_RGB, GL_PRIMARY_COLOR); ENV(GL_SOURCE2_RGB, GL_PREVIOUS);
    ENV(GL_SOURCE0_ALPHA, GL_TEXTURE0); ENV(GL_SOURCE1_ALPHA, GL_ZERO);
    ENV(GL_SOURCE2_ALPHA, GL_TEXTURE_2D);
    ENV(GL_OPERAND0_RGB, GL_SRC_COLOR); ENV(GL_OPERAND0_RGB, GL_ONE_MINUS_SRC_COLOR);
    ENV(GL_OPERAND1_RGB, GL_SRC_ALPHA); ENV(GL_OPERAND2_RGB, GL_ONE_MINUS_SRC_ALPHA);
    ENV(GL_OPERAND2_RGB, GL_ONE); ENV(GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
    ENV(GL_OPERAND1_ALPHA, GL_ONE_MINUS_SRC_ALPHA); ENV(GL_OPERAND2_ALPHA, GL_SRC_COLOR);
    ENV(GL_OPERAND2_ALPHA, GL_ONE_MINUS_SRC_COLOR);
    {
        GLfloat f = 0;
        E("glTexEnv.rgb_scale_2", glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f));
        E("glTexEnv.rgb_scale_4", glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4.0f));
        E("glTexEnv.rgb_scale_0", glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 0.0f));
        E("glTexEnv.alpha_scale_1_5", glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1.5f));
        glGetTexEnvfv(GL_TEXTURE_ENV, GL_RGB_SCALE, &f);
        printf("glGetTexEnv.rgb_scale %g\n", f);
        glGetTexEnvfv(GL_TEXTURE_ENV, GL_ALPHA_SCALE, &f);
        printf("glGetTexEnv.alpha_scale %g\n", f);
        GLfloat c[4] = {2, -1, 0.5f, 1};
        E("glTexEnv.color", glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c));
        glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
        printf("glGetTexEnv.color_clamped %g %g %g %g\n", c[0], c[1], c[2], c[3]);
        E("glTexEnv.lod_bias_filter_control", glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -2.5f));
        glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &f);
        printf("glGetTexEnv.lod_bias %g\n", f);
        E("glGetTexEnv.filter_control_bad_pname", glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE, &f));
        E("glGetTexEnv.env_lod_bias", glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_LOD_BIAS, &f));
    }
    return 0;
}
