/* two_threads: two pthreads, each with its own context and buffer, render different animated scenes for 40 frames
 * at the same time; the last frame of each is saved. The current context is per thread: the main thread has none.
 * softgl-test: max-diff=1 coverage=0 */
#define _POSIX_C_SOURCE 200112L
#include <pthread.h>

#include "common.h"

#define W 64
#define H 64
#define FRAMES 40

typedef struct {
    int id;
    unsigned char buf[W * H * 4];
    int current_ok;
    int failed;
} job;

static void *worker(void *arg)
{
    job *j = (job *)arg;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    int f;
    if (!ctx || !OSMesaMakeCurrent(ctx, j->buf, GL_UNSIGNED_BYTE, W, H)) {
        j->failed = 1;
        return NULL;
    }
    j->current_ok = OSMesaGetCurrentContext() == ctx;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (j->id == 0) {
        glOrtho(-1, 1, -1, 1, -1, 1);
        glClearColor(0.0f, 0.1f, 0.0f, 1.0f);
    } else {
        gluPerspective(50.0, 1.0, 1.0, 10.0);
        glClearColor(0.1f, 0.0f, 0.1f, 1.0f);
        glEnable(GL_DEPTH_TEST);
        glShadeModel(GL_FLAT);
    }
    glMatrixMode(GL_MODELVIEW);
    for (f = 0; f < FRAMES; f++) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glLoadIdentity();
        if (j->id == 0) {
            glRotatef(3.0f * (GLfloat)f + 0.37f, 0.0f, 0.0f, 1.0f);
            glBegin(GL_TRIANGLES);
            glColor3f(1, 0, 0);
            glVertex2f(-0.71f, -0.63f);
            glColor3f(0, 1, 0);
            glVertex2f(0.83f, -0.41f);
            glColor3f(0, 0, 1);
            glVertex2f(-0.13f, 0.79f);
            glEnd();
        } else {
            glTranslatef(0.0f, 0.0f, -4.0f);
            glRotatef(4.0f * (GLfloat)f + 0.29f, 0.3f, 1.0f, 0.1f);
            glBegin(GL_QUADS);
            glColor3f(1, 1, 0);
            glVertex3f(-1, -1, 1); glVertex3f(1, -1, 1); glVertex3f(1, 1, 1); glVertex3f(-1, 1, 1);
            glColor3f(0, 1, 1);
            glVertex3f(1, -1, -1); glVertex3f(-1, -1, -1); glVertex3f(-1, 1, -1); glVertex3f(1, 1, -1);
            glColor3f(1, 0, 1);
            glVertex3f(1, -1, 1); glVertex3f(1, -1, -1); glVertex3f(1, 1, -1); glVertex3f(1, 1, 1);
            glColor3f(1, 1, 1);
            glVertex3f(-1, -1, -1); glVertex3f(-1, -1, 1); glVertex3f(-1, 1, 1); glVertex3f(-1, 1, -1);
            glEnd();
        }
        glFinish();
    }
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    return NULL;
}

int main(int argc, char **argv)
{
    static job jobs[2];
    pthread_t t[2];
    int i;

    sg_init(argc, argv);
    for (i = 0; i < 2; i++) {
        jobs[i].id = i;
        if (pthread_create(&t[i], NULL, worker, &jobs[i]) != 0)
            sg_fail("pthread_create");
    }
    for (i = 0; i < 2; i++)
        pthread_join(t[i], NULL);
    for (i = 0; i < 2; i++)
        if (jobs[i].failed)
            sg_fail("context in a thread");
    sg_text("threads", "thread 0 saw its own context current: %d\n", jobs[0].current_ok);
    sg_text("threads", "thread 1 saw its own context current: %d\n", jobs[1].current_ok);
    sg_text("threads", "main thread has no current context: %d\n", OSMesaGetCurrentContext() == NULL);
    sg_write_image_ex("thread0", W, H, jobs[0].buf, 0, 0);
    sg_write_image_ex("thread1", W, H, jobs[1].buf, 0, 0);
    return 0;
}
