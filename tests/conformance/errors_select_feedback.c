/* Errors of selection and feedback (spec 5.2, 5.3): glSelectBuffer, glFeedbackBuffer,
 * glRenderMode, the name stack and glPassThrough. */
#include "check.h"

int main(void) {
    check_start();
    static GLuint sel[64];
    static GLfloat fb[256];

    E("glRenderMode.bad_mode", (void)glRenderMode(GL_RENDER + 3));
    check_int("glRenderMode.unchanged", GL_RENDER_MODE);
    E("glRenderMode.select_without_buffer", (void)glRenderMode(GL_SELECT));
    check_int("glRenderMode.select_without_buffer_mode", GL_RENDER_MODE);
    E("glRenderMode.feedback_without_buffer", (void)glRenderMode(GL_FEEDBACK));
    check_int("glRenderMode.feedback_without_buffer_mode", GL_RENDER_MODE);
    glRenderMode(GL_RENDER);
    BE("glRenderMode.in_begin", (void)glRenderMode(GL_RENDER));

    E("glSelectBuffer.negative", glSelectBuffer(-1, sel));
    E("glSelectBuffer.ok", glSelectBuffer(64, sel));
    BE("glSelectBuffer.in_begin", glSelectBuffer(64, sel));
    E("glRenderMode.select", (void)glRenderMode(GL_SELECT));
    E("glSelectBuffer.while_selecting", glSelectBuffer(64, sel));
    E("glFeedbackBuffer.while_selecting", glFeedbackBuffer(256, GL_3D, fb));
    E("glPopName.underflow", glPopName());
    E("glLoadName.empty_stack", glLoadName(3));
    E("glInitNames.ok", glInitNames());
    E("glPushName.ok", glPushName(1));
    E("glLoadName.ok", glLoadName(2));
    check_int("glPushName.depth", GL_NAME_STACK_DEPTH);
    {
        GLint max = 0;
        glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, &max);
        for (int i = 1; i < max; i++)
            glPushName(i);
        E("glPushName.overflow", glPushName(99));
        check_int("glPushName.overflow_depth", GL_NAME_STACK_DEPTH);
    }
    BE("glPushName.in_begin", glPushName(5));
    BE("glPopName.in_begin", glPopName());
    BE("glLoadName.in_begin", glLoadName(5));
    BE("glInitNames.in_begin", glInitNames());
    E("glRenderMode.select_back", (void)glRenderMode(GL_RENDER));
    E("glSelectBuffer.after_select", glSelectBuffer(64, sel));

    /* Outside selection mode the name stack commands are ignored */
    E("glPushName.render_mode_ignored", glPushName(1));
    E("glPopName.render_mode_ignored", glPopName());
    check_int("glPushName.render_mode_depth", GL_NAME_STACK_DEPTH);

    /* Selection buffer overflow: glRenderMode returns -1 */
    {
        GLuint small[2];
        glSelectBuffer(2, small);
        glRenderMode(GL_SELECT);
        glInitNames();
        glPushName(1);
        glPushName(2);
        glPushName(3);
        glBegin(GL_POINTS);
        glVertex2f(0, 0);
        glEnd();
        GLint hits = glRenderMode(GL_RENDER);
        printf("glRenderMode.select_overflow_hits %d\n", hits);
        printf("glRenderMode.select_overflow_error 0x%04x\n", glGetError());
    }

    E("glFeedbackBuffer.negative", glFeedbackBuffer(-1, GL_3D, fb));
    E("glFeedbackBuffer.bad_type", glFeedbackBuffer(256, GL_RGBA, fb));
    E("glFeedbackBuffer.bad_type2", glFeedbackBuffer(256, GL_4D_COLOR_TEXTURE + 1, fb));
    E("glFeedbackBuffer.ok", glFeedbackBuffer(256, GL_4D_COLOR_TEXTURE, fb));
    BE("glFeedbackBuffer.in_begin", glFeedbackBuffer(256, GL_3D, fb));
    E("glRenderMode.feedback", (void)glRenderMode(GL_FEEDBACK));
    E("glFeedbackBuffer.while_feedback", glFeedbackBuffer(256, GL_3D, fb));
    E("glSelectBuffer.while_feedback", glSelectBuffer(64, sel));
    E("glPassThrough.ok", glPassThrough(1.0f));
    BE("glPassThrough.in_begin", glPassThrough(2.0f));
    {
        GLint n = glRenderMode(GL_RENDER);
        printf("glRenderMode.feedback_values %d\n", n);
        printf("glPassThrough.token %g %g\n", fb[0], fb[1]);
    }
    /* Feedback overflow */
    {
        GLfloat tiny[1];
        glFeedbackBuffer(1, GL_2D, tiny);
        glRenderMode(GL_FEEDBACK);
        glPassThrough(1);
        glPassThrough(2);
        printf("glRenderMode.feedback_overflow %d\n", glRenderMode(GL_RENDER));
        printf("glRenderMode.feedback_overflow_error 0x%04x\n", glGetError());
    }
    /* Leaving a mode that was never entered returns 0 */
    printf("glRenderMode.render_returns %d\n", glRenderMode(GL_RENDER));
    return 0;
}
