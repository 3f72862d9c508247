/* osmesa_buffer: the OSMesa user buffer. The images are read from the buffer passed to OSMesaMakeCurrent after
 * glFinish, not with glReadPixels: default layout (OSMESA_Y_UP=1, row 0 at the bottom); OSMESA_Y_UP=0 (row 0 at the
 * top); OSMESA_ROW_LENGTH larger than the width (the bytes between rows stay untouched); a viewport smaller than the
 * buffer; and a second OSMesaMakeCurrent with a different size on the same context. OSMesaGetIntegerv and
 * OSMesaGetColorBuffer results are printed.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 60
#define H 44
#define ROWLEN 72
#define SENTINEL 0x5A

static unsigned char buffer[ROWLEN * 80 * 4];

static void scene(void)
{
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 1, 0, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(0.031f, 0.043f); /* bottom left: red */
    glColor3f(0, 1, 0);
    glVertex2f(0.973f, 0.117f);
    glColor3f(0, 0, 1);
    glVertex2f(0.137f, 0.961f); /* top left: blue */
    glEnd();
    glFinish();
}

static void osmesa_ints(const char *label)
{
    static const GLint pnames[8] = {OSMESA_WIDTH,     OSMESA_HEIGHT, OSMESA_FORMAT,    OSMESA_TYPE,
                                    OSMESA_ROW_LENGTH, OSMESA_Y_UP,  OSMESA_MAX_WIDTH, OSMESA_MAX_HEIGHT};
    static const char *names[8] = {"WIDTH", "HEIGHT", "FORMAT", "TYPE", "ROW_LENGTH", "Y_UP", "MAX_WIDTH",
                                   "MAX_HEIGHT"};
    int i;
    for (i = 0; i < 8; i++) {
        GLint v = -777;
        OSMesaGetIntegerv(pnames[i], &v);
        sg_text("osmesa", "%s: OSMESA_%s %d\n", label, names[i], v);
    }
}

static void color_buffer(OSMesaContext ctx, const char *label)
{
    GLint w = -1, h = -1, format = -1;
    void *p = NULL;
    GLboolean ok = OSMesaGetColorBuffer(ctx, &w, &h, &format, &p);
    sg_text("osmesa", "%s: OSMesaGetColorBuffer -> %d, %dx%d format 0x%04x, pointer is the user buffer: %s\n", label,
            (int)ok, w, h, (unsigned)format, p == (void *)buffer ? "yes" : "no");
}

static int count_untouched(int rowlen, int w, int h)
{
    /* bytes past the w pixels of each row, up to rowlen, and after the last row */
    int x, y, n = 0;
    for (y = 0; y < h; y++)
        for (x = w * 4; x < rowlen * 4; x++)
            if (buffer[y * rowlen * 4 + x] != SENTINEL)
                n++;
    for (x = rowlen * 4 * h; x < rowlen * 4 * h + 256; x++)
        if (buffer[x] != SENTINEL)
            n++;
    return n;
}

int main(int argc, char **argv)
{
    OSMesaContext ctx;

    sg_init(argc, argv);
    ctx = OSMesaCreateContext(OSMESA_RGBA, NULL);
    if (!ctx)
        sg_fail("OSMesaCreateContext");

    /* 1. default: Y_UP = 1, tight rows */
    memset(buffer, SENTINEL, sizeof buffer);
    if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H))
        sg_fail("OSMesaMakeCurrent");
    sg_text("osmesa", "current context is ctx: %s\n", OSMesaGetCurrentContext() == ctx ? "yes" : "no");
    osmesa_ints("default");
    color_buffer(ctx, "default");
    {
        GLint vp[4] = {-1, -1, -1, -1};
        glGetIntegerv(GL_VIEWPORT, vp);
        sg_ints("osmesa", "viewport after the first OSMesaMakeCurrent", vp, 4);
    }
    scene();
    sg_write_image_ex("y_up_default", W, H, buffer, 0, 0);
    sg_text("osmesa", "default: bytes written past the buffer %d\n", count_untouched(W, W, H));

    /* 2. Y_UP = 0: row 0 of the buffer is the top of the image */
    memset(buffer, SENTINEL, sizeof buffer);
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    osmesa_ints("Y_UP 0");
    scene();
    sg_write_image_ex("y_up_0", W, H, buffer, 0, 1);
    /* glReadPixels is unaffected: bottom row first */
    sg_snapshot("y_up_0_readpixels", W, H);

    /* 3. ROW_LENGTH 72 with Y_UP back to 1 */
    memset(buffer, SENTINEL, sizeof buffer);
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, ROWLEN);
    osmesa_ints("ROW_LENGTH 72");
    scene();
    sg_write_image_ex("row_length_72", W, H, buffer, ROWLEN * 4, 0);
    sg_text("osmesa", "ROW_LENGTH 72: bytes written outside the %dx%d pixels %d\n", W, H,
            count_untouched(ROWLEN, W, H));

    /* 4. ROW_LENGTH and Y_UP 0 together */
    memset(buffer, SENTINEL, sizeof buffer);
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    scene();
    sg_write_image_ex("row_length_72_y_up_0", W, H, buffer, ROWLEN * 4, 1);
    sg_text("osmesa", "ROW_LENGTH 72 Y_UP 0: bytes written outside the %dx%d pixels %d\n", W, H,
            count_untouched(ROWLEN, W, H));
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 0);

    /* 5. a viewport covering only part of the buffer */
    memset(buffer, SENTINEL, sizeof buffer);
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    scene();
    glViewport(7, 5, 31, 23);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0);
    glVertex2f(-0.3f, 0.13f);
    glVertex2f(0.81f, -0.47f);
    glVertex2f(0.57f, 1.71f);
    glEnd();
    glFinish();
    sg_write_image_ex("sub_viewport", W, H, buffer, 0, 0);
    glViewport(0, 0, W, H);

    /* 6. the same context made current on a buffer of another size */
    memset(buffer, SENTINEL, sizeof buffer);
    if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 40, 70))
        sg_fail("OSMesaMakeCurrent 40x70");
    osmesa_ints("40x70");
    color_buffer(ctx, "40x70");
    {
        GLint vp[4] = {-1, -1, -1, -1};
        glGetIntegerv(GL_VIEWPORT, vp);
        sg_ints("osmesa", "viewport after OSMesaMakeCurrent with a new size", vp, 4);
    }
    glViewport(0, 0, 40, 70);
    scene();
    sg_write_image_ex("resized_40x70", 40, 70, buffer, 0, 0);

    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    sg_text("osmesa", "after OSMesaMakeCurrent(NULL): current context is NULL: %s\n",
            OSMesaGetCurrentContext() == NULL ? "yes" : "no");
    OSMesaDestroyContext(ctx);
    return 0;
}
