/* glx_threads: two threads, each with its own display connection, window and context,
 * rendering at the same time (GLX 1.4 section 2.5: a context is current to one thread; each
 * thread has its own current context). Both render 40 frames (a rotating fan, swapped each
 * time) starting together at a barrier, then a last, fixed frame that is read back before the
 * swap and from the window after it. Output = thread 0 back | window | thread 1 back | window. */
#include "x11test.h"
#include <pthread.h>

#define W 120
#define H 120
#define FRAMES 40

static pthread_barrier_t start;

struct job {
    int id;
    struct x11t_image im[2];
    const char *error;
};

static void fan(int id, int frame) {
    int i;
    glPushMatrix();
    glTranslatef(W / 2.0f, H / 2.0f, 0);
    glRotatef((float)(frame * 9 + id * 30), 0, 0, 1);
    glBegin(GL_TRIANGLE_FAN);
    glColor3ub(255, 255, 255);
    glVertex2f(0, 0);
    for (i = 0; i <= 6; i++) {
        float a = (float)i * 3.14159265f / 6;
        glColor3ub((GLubyte)(id ? 40 * i : 255), (GLubyte)(id ? 255 : 40 * i), (GLubyte)(120));
        glVertex2f(50 * __builtin_cosf(a), 50 * __builtin_sinf(a));
    }
    glEnd();
    glPopMatrix();
}

static void *render(void *arg) {
    static int attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8,
                          GLX_BLUE_SIZE, 8, None};
    struct job *job = arg;
    Display *dpy = XOpenDisplay(NULL);
    XVisualInfo *vi;
    GLXContext ctx;
    Window win;
    int f;

    if (!dpy) {
        job->error = "cannot open display";
        pthread_barrier_wait(&start);
        return NULL;
    }
    vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    win = vi ? x11_window(dpy, vi, job->id * (W + 10), 0, W, H, "glx_threads") : 0;
    ctx = vi ? glXCreateContext(dpy, vi, NULL, True) : NULL;
    if (!ctx || !glXMakeCurrent(dpy, win, ctx)) {
        job->error = "no visual, context or make-current";
        pthread_barrier_wait(&start);
        return NULL;
    }
    if (job->id == 0)
        x11_print_renderer();
    x11_expect(glXGetCurrentContext() == ctx, "the thread's own context is current");
    pthread_barrier_wait(&start);
    x11_ortho(W, H);
    for (f = 0; f <= FRAMES; f++) {
        glClearColor(job->id ? 0.1f : 0.3f, 0.1f, job->id ? 0.3f : 0.1f, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        fan(job->id, f == FRAMES ? 0 : f);
        if (f == FRAMES)
            job->im[0] = x11_read_gl(GL_BACK, W, H);
        glXSwapBuffers(dpy, win);
        x11_expect(glXGetCurrentContext() == ctx, "still the thread's own context");
    }
    glXWaitGL();
    job->im[1] = x11_read_x(dpy, win, W, H);
    x11_check_gl("rendering");
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XFree(vi);
    XCloseDisplay(dpy);
    return NULL;
}

int main(int argc, char **argv) {
    const char *out = x11_output(argc, argv);
    struct job jobs[2] = {{.id = 0}, {.id = 1}};
    struct x11t_image all[4];
    pthread_t t[2];
    int i;

    if (!XInitThreads())
        x11_fail("XInitThreads failed");
    pthread_barrier_init(&start, NULL, 2);
    for (i = 0; i < 2; i++)
        if (pthread_create(&t[i], NULL, render, &jobs[i]))
            x11_fail("pthread_create failed");
    for (i = 0; i < 2; i++)
        pthread_join(t[i], NULL);
    for (i = 0; i < 2; i++) {
        if (jobs[i].error)
            x11_fail("thread %d: %s", i, jobs[i].error);
        all[2 * i] = jobs[i].im[0];
        all[2 * i + 1] = jobs[i].im[1];
    }
    x11_expect_pixel(&all[0], 2, 2, 0x4d1a1a, "thread 0 background");
    x11_expect_pixel(&all[2], 2, 2, 0x1a1a4d, "thread 1 background");
    x11_expect_pixel(&all[1], 2, 2, 0x4d1a1a, "thread 0 window");
    x11_expect_pixel(&all[3], 2, 2, 0x1a1a4d, "thread 1 window");
    x11_write(out, 4, all);
    return 0;
}
