/* memory.c: what a context, frames and display lists cost in memory, through the OSMesa / OpenGL 1.1 API.
 * Built against softgl and against Mesa's OSMesa by examples/bench_memory.rs. Every figure is in bytes: "heap"
 * is glibc's allocated bytes (mallinfo2: uordblks in the arenas + hblkhd in mmapped blocks), "rss" the resident
 * set (/proc/self/statm). Usage:
 *   memory context W H DEPTH STENCIL ACCUM
 *       a warm-up context at 16x16 first (the library's one-time set-up), then a second 16x16 context and a WxH
 *       one of the same buffers, each created, made current on its own buffer (allocated and touched before the
 *       measure: the caller's colour buffer is not counted) and cleared; prints
 *       "small HEAP RSS" and "large HEAP RSS", the growth over each context.
 *   memory frames N
 *       N frames of four lit spheres at 256x256 (depth 24); prints "frame F HEAP RSS" at frames 1, 100, 1000,
 *       10000, 100000 (those <= N), the totals.
 *   memory list N COLOR
 *       compiles a display list of N vertices (GL_TRIANGLES, glNormal3f + glVertex3f each, and glColor3f before
 *       each when COLOR is 1); prints "list HEAP RSS", the growth over glNewList ... glEndList. */
#define _GNU_SOURCE
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <malloc.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static long long heap(void)
{
    struct mallinfo2 m = mallinfo2();
    return (long long)m.uordblks + (long long)m.hblkhd;
}

static long long rss(void)
{
    long size = 0, resident = 0;
    FILE *f = fopen("/proc/self/statm", "r");
    if (!f || fscanf(f, "%ld %ld", &size, &resident) != 2) {
        perror("/proc/self/statm");
        exit(2);
    }
    fclose(f);
    return (long long)resident * sysconf(_SC_PAGESIZE);
}

/* A caller's colour buffer, its pages touched so that they are resident before any measure. */
static unsigned char *user_buffer(int w, int h)
{
    unsigned char *b = malloc((size_t)w * (size_t)h * 4);
    if (!b) {
        fprintf(stderr, "out of memory\n");
        exit(2);
    }
    memset(b, 1, (size_t)w * (size_t)h * 4);
    return b;
}

static OSMesaContext context(int w, int h, int depth, int stencil, int accum, unsigned char *buf)
{
    GLbitfield mask = GL_COLOR_BUFFER_BIT;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, accum, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "cannot make a %dx%d context (depth %d stencil %d accum %d)\n", w, h, depth, stencil, accum);
        exit(2);
    }
    if (depth) mask |= GL_DEPTH_BUFFER_BIT;
    if (stencil) mask |= GL_STENCIL_BUFFER_BIT;
    if (accum) mask |= GL_ACCUM_BUFFER_BIT;
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(mask);
    glFinish();
    return ctx;
}

/* A sphere of radius r at (cx, cy, cz) as `bands` triangle strips of 2 * (segments + 1) vertices. */
static void ball(float cx, float cy, float cz, float r, int segments, int bands)
{
    int b, s, k;
    for (b = 0; b < bands; b++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (s = 0; s <= segments; s++) {
            float lon = 6.2831853f * (float)s / (float)segments;
            for (k = 1; k >= 0; k--) {
                float lat = 3.14159265f * ((float)(b + k) / (float)bands - 0.5f);
                float n[3];
                n[0] = cosf(lat) * sinf(lon);
                n[1] = sinf(lat);
                n[2] = cosf(lat) * cosf(lon);
                glNormal3fv(n);
                glVertex3f(cx + r * n[0], cy + r * n[1], cz + r * n[2]);
            }
        }
        glEnd();
    }
}

static void frames(long n)
{
    static const GLfloat pos[4] = {1.0f, 2.0f, 3.0f, 0.0f}, white[4] = {1, 1, 1, 1};
    GLfloat diffuse[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    unsigned char *buf = user_buffer(256, 256);
    long f;
    int i;
    context(256, 256, 24, 0, 0, buf);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 32.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    for (f = 1; f <= n; f++) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glLoadIdentity();
        glTranslatef(0.0f, 0.0f, -8.0f);
        glRotatef((float)(f % 360), 0.0f, 1.0f, 0.0f);
        for (i = 0; i < 4; i++) {
            diffuse[0] = 0.2f + 0.2f * (float)i;
            diffuse[1] = 0.8f - 0.15f * (float)i;
            diffuse[2] = 0.5f;
            glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
            glPushMatrix();
            glRotatef(90.0f * (float)i, 0.0f, 0.0f, 1.0f);
            ball(1.6f, 0.0f, 0.0f, 0.9f, 24, 12);
            glPopMatrix();
        }
        glFinish();
        if (f == 1 || f == 100 || f == 1000 || f == 10000 || f == 100000)
            printf("frame %ld %lld %lld\n", f, heap(), rss());
    }
    if (buf[0] == 1 && buf[1] == 1 && buf[2] == 1) {
        fprintf(stderr, "the frames left the caller's buffer untouched\n");
        exit(2);
    }
}

static void list(long n, int color)
{
    unsigned char *buf = user_buffer(16, 16);
    long i;
    long long h0, r0;
    GLuint l;
    context(16, 16, 24, 0, 0, buf);
    l = glGenLists(1);
    /* A list compiled and freed first, so that the one-time costs of compiling are outside the measure. */
    glNewList(l, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(0.0f, 0.0f, 0.0f);
    glEnd();
    glEndList();
    glDeleteLists(l, 1);
    l = glGenLists(1);
    h0 = heap();
    r0 = rss();
    glNewList(l, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < n; i++) {
        float t = (float)i * 1e-3f;
        if (color) glColor3f(0.5f + 0.5f * sinf(t), 0.5f, 0.5f + 0.5f * cosf(t));
        glNormal3f(sinf(t), cosf(t), 0.3f);
        glVertex3f(cosf(t), sinf(t * 0.7f), 0.01f * (float)(i % 100));
    }
    glEnd();
    glEndList();
    printf("list %lld %lld\n", heap() - h0, rss() - r0);
    if (glGetError() != GL_NO_ERROR) {
        fprintf(stderr, "GL error compiling the list\n");
        exit(2);
    }
}

int main(int argc, char **argv)
{
    if (argc == 7 && !strcmp(argv[1], "context")) {
        int w = atoi(argv[2]), h = atoi(argv[3]), d = atoi(argv[4]), s = atoi(argv[5]), a = atoi(argv[6]);
        unsigned char *warm = user_buffer(16, 16), *small = user_buffer(16, 16), *large = user_buffer(w, h);
        long long h0, r0, h1, r1;
        context(16, 16, d, s, a, warm);
        h0 = heap();
        r0 = rss();
        context(16, 16, d, s, a, small);
        h1 = heap();
        r1 = rss();
        printf("small %lld %lld\n", h1 - h0, r1 - r0);
        context(w, h, d, s, a, large);
        printf("large %lld %lld\n", heap() - h1, rss() - r1);
        return 0;
    }
    if (argc == 3 && !strcmp(argv[1], "frames")) {
        frames(atol(argv[2]));
        return 0;
    }
    if (argc == 4 && !strcmp(argv[1], "list")) {
        list(atol(argv[2]), atoi(argv[3]));
        return 0;
    }
    fprintf(stderr, "usage: memory context W H DEPTH STENCIL ACCUM | frames N | list N COLOR\n");
    return 2;
}
