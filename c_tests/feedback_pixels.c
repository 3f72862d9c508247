/* feedback_pixels: the pixel commands in feedback and selection mode (GL 1.5 §5.2, §5.3): glBitmap,
 * glDrawPixels and glCopyPixels write their tokens and the raster position's vertex in every feedback type
 * (and the bitmap still moves the raster position), an invalid raster position writes nothing, glRasterPos and
 * glWindowPos record hits in selection mode (an invalid one none), glClear draws nothing in either mode.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define N "feedback_pixels"

static GLfloat fb[1024];
static GLuint sel[256];
static unsigned char bits[8] = {0xFF, 0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0xFF};

static void dump_feedback(const char *label, GLint n)
{
    char l[64];
    snprintf(l, sizeof l, "%s (%d values)", label, n);
    sg_floats(N, l, fb, n < 0 ? 0 : n);
}

static void pixel_ops(void)
{
    static unsigned char img[4 * 4 * 4];
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glMultiTexCoord4f(GL_TEXTURE0, 0.1f, 0.2f, 0.3f, 1.0f);
    glRasterPos3f(3.0f, 4.0f, 0.5f);
    glBitmap(8, 8, 0.0f, 0.0f, 1.5f, 2.0f, bits);
    glBitmap(0, 0, 0.0f, 0.0f, 1.5f, 2.0f, NULL);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glCopyPixels(0, 0, 4, 4, GL_COLOR);
    glPassThrough(7.0f);
    glWindowPos3f(10.25f, 11.5f, 0.75f);
    glBitmap(8, 8, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    glRasterPos3f(40.0f, 4.0f, 0.5f); /* outside: invalid */
    glBitmap(8, 8, 0.0f, 0.0f, 1.0f, 1.0f, bits);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glCopyPixels(0, 0, 4, 4, GL_COLOR);
}

int main(int argc, char **argv)
{
    static unsigned char buf[32 * 24 * 4];
    static const GLenum types[] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE};
    OSMesaContext ctx;
    unsigned t;
    GLint n;
    GLfloat v[4];
    sg_init(argc, argv);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 32, 24))
        sg_fail("context");
    sg_ortho_pixels(32, 24);
    glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (t = 0; t < sizeof types / sizeof types[0]; t++) {
        char l[32];
        glFeedbackBuffer(1024, types[t], fb);
        glRenderMode(GL_FEEDBACK);
        pixel_ops();
        glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        n = glRenderMode(GL_RENDER);
        snprintf(l, sizeof l, "feedback type %u", t);
        dump_feedback(l, n);
        glGetFloatv(GL_CURRENT_RASTER_POSITION, v);
        sg_floats(N, "raster position after", v, 4);
    }
    glSelectBuffer(256, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(1);
    glRasterPos3f(3.0f, 4.0f, 0.5f);
    glLoadName(2);
    glRasterPos3f(40.0f, 4.0f, 0.5f);
    glLoadName(3);
    glWindowPos3f(1.0f, 2.0f, 0.25f);
    glBitmap(8, 8, 0.0f, 0.0f, 1.0f, 1.0f, bits);
    glLoadName(4);
    glBitmap(8, 8, 0.0f, 0.0f, 1.0f, 1.0f, bits);
    glClear(GL_COLOR_BUFFER_BIT);
    n = glRenderMode(GL_RENDER);
    sg_ints(N, "hits", &n, 1);
    sg_ints(N, "records", (GLint *)sel, 12);
    sg_err(N, "error");
    sg_snapshot(N, 32, 24);
    OSMesaDestroyContext(ctx);
    return 0;
}
