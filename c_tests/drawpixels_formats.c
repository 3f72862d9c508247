/* drawpixels_formats: glDrawPixels (GL 1.5 §3.6.4) of every colour format (RED, GREEN, BLUE, ALPHA, LUMINANCE,
 * LUMINANCE_ALPHA, RGB, RGBA, BGR, BGRA) in every type (UNSIGNED_BYTE, BYTE, UNSIGNED_SHORT, SHORT,
 * UNSIGNED_INT, INT, FLOAT and the packed types), each a 6x5 tile of varied values at a raster position with a
 * fractional part (rounded as Mesa rounds it), with unpack row length / skips / alignment on some, over a
 * background that blending shows; then errors and the raster-position cases (invalid: nothing drawn).
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define W 160
#define H 120
#define N "drawpixels_formats"

static unsigned char data[65536];

static void fill(int bytes)
{
    int i;
    for (i = 0; i < bytes; i++)
        data[i] = (unsigned char)((i * 73 + 19) ^ (i >> 2) * 151);
}

int main(int argc, char **argv)
{
    static unsigned char buf[W * H * 4];
    static const GLenum formats[] = {GL_RED,       GL_GREEN,           GL_BLUE, GL_ALPHA, GL_LUMINANCE,
                                     GL_LUMINANCE_ALPHA, GL_RGB, GL_RGBA, GL_BGR, GL_BGRA};
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT,
                                   GL_FLOAT};
    static const GLenum packed3[] = {GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_SHORT_5_6_5,
                                     GL_UNSIGNED_SHORT_5_6_5_REV};
    static const GLenum packed4[] = {GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_4_4_4_4_REV,
                                     GL_UNSIGNED_SHORT_5_5_5_1, GL_UNSIGNED_SHORT_1_5_5_5_REV,
                                     GL_UNSIGNED_INT_8_8_8_8,   GL_UNSIGNED_INT_8_8_8_8_REV,
                                     GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV};
    OSMesaContext ctx;
    unsigned f, t;
    int i;
    sg_init(argc, argv);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        sg_fail("context");
    sg_ortho_pixels(W, H);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    fill(sizeof data);
    /* floats in [-0.25, 1.25] for GL_FLOAT */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (f = 0; f < sizeof formats / sizeof formats[0]; f++) {
        for (t = 0; t < sizeof types / sizeof types[0]; t++) {
            if (types[t] == GL_FLOAT) {
                GLfloat *fl = (GLfloat *)(void *)data;
                for (i = 0; i < 6 * 5 * 4; i++)
                    fl[i] = -0.25f + 1.5f * (float)((i * 37) % 64) / 63.0f;
            } else {
                fill(sizeof data);
            }
            glRasterPos2f(2.0f + 7.0f * t + (t % 2 ? 0.5f : 0.3f), 2.0f + 6.0f * f + 0.49f);
            glDrawPixels(6, 5, formats[f], types[t], data);
        }
    }
    fill(sizeof data);
    for (t = 0; t < 4; t++) {
        glRasterPos2i(60 + 7 * (int)t, 2);
        glDrawPixels(6, 5, GL_RGB, packed3[t], data);
    }
    for (t = 0; t < 8; t++) {
        glRasterPos2i(60 + 7 * (int)t, 8);
        glDrawPixels(6, 5, GL_RGBA, packed4[t], data);
        glRasterPos2i(60 + 7 * (int)t, 14);
        glDrawPixels(6, 5, GL_BGRA, packed4[t], data);
    }
    /* unpack modes */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 13);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glRasterPos2i(60, 22);
    glDrawPixels(9, 7, GL_RGB, GL_UNSIGNED_BYTE, data);
    /* (GL_UNPACK_SWAP_BYTES is not compared: Mesa 22.3 draws garbage for swapped 16-bit images; tests/pixels.rs
     * checks softgl's against the spec) */
    glRasterPos2i(72, 22);
    glDrawPixels(9, 7, GL_RGBA, GL_UNSIGNED_SHORT, data);
    glRasterPos2i(84, 22);
    glDrawPixels(9, 7, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, data);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    /* blending shows alpha; images cut by the window edges */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glRasterPos2i(100, 22);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, data);
    glRasterPos2i(100, 32);
    glDrawPixels(8, 8, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, data);
    glDisable(GL_BLEND);
    glRasterPos2i(W - 5, H - 4);
    glDrawPixels(12, 12, GL_RGBA, GL_UNSIGNED_BYTE, data);
    glWindowPos2i(-6, 100);
    glDrawPixels(12, 12, GL_RGB, GL_UNSIGNED_BYTE, data);
    /* invalid raster position: nothing */
    glRasterPos2i(W + 10, 50);
    glDrawPixels(12, 12, GL_RGB, GL_UNSIGNED_BYTE, data);
    sg_err(N, "invalid raster position");
    glRasterPos2i(120, 60);
    glDrawPixels(-1, 4, GL_RGB, GL_UNSIGNED_BYTE, data);
    sg_err(N, "negative width");
    glDrawPixels(4, 4, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, data);
    sg_err(N, "RGB with 4444");
    glDrawPixels(4, 4, 0x1234, GL_UNSIGNED_BYTE, data);
    sg_err(N, "bad format");
    glDrawPixels(4, 4, GL_RGB, 0x1234, data);
    sg_err(N, "bad type");
    glDrawPixels(4, 4, GL_RGB, GL_BITMAP, data);
    sg_err(N, "RGB bitmap");
    glBegin(GL_POINTS);
    glDrawPixels(4, 4, GL_RGB, GL_UNSIGNED_BYTE, data);
    glEnd();
    sg_err(N, "in glBegin");
    glDrawPixels(4, 4, GL_RGB, GL_UNSIGNED_BYTE, NULL);
    sg_err(N, "NULL pixels");
    sg_snapshot(N, W, H);
    OSMesaDestroyContext(ctx);
    return 0;
}
