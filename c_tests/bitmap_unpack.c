/* bitmap_unpack: glBitmap (GL 1.5 §3.7) under every unpack setting that applies to bitmaps (alignment 1/2/4/8,
 * row length, skip rows, skip pixels within and past a byte, LSB first, swap bytes which does not apply), with
 * fractional origins and raster positions (Mesa's floor(x + 1e-4 - xorig)), moves, bitmaps cut by the window
 * edges, an invalid raster position (nothing drawn, no move), a NULL bitmap that only moves, and a display list
 * that keeps the bits unpacked at compile time. The raster position is printed after each call.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define W 96
#define H 64
#define N "bitmap_unpack"

static unsigned char bits[4096];

static void pos(const char *label)
{
    GLfloat v[4];
    GLint valid;
    char l[96];
    glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, v);
    snprintf(l, sizeof l, "%s valid=%d", label, valid);
    sg_floats(N, l, v, 2);
}

int main(int argc, char **argv)
{
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx;
    int i, a;
    GLuint list;
    sg_init(argc, argv);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        sg_fail("context");
    for (i = 0; i < (int)sizeof bits; i++)
        bits[i] = (unsigned char)((i * 37 + 11) ^ (i >> 3) * 91);
    sg_ortho_pixels(W, H);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    /* alignments, with 13-pixel rows (2 bytes) */
    for (a = 0; a < 4; a++) {
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1 << a);
        glColor3f(1.0f, 0.3f * a, 0.0f);
        glRasterPos2i(2 + 16 * a, 2);
        glBitmap(13, 9, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    /* row length, skip rows, skip pixels (3, 8, 11) */
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 29);
    glColor3f(0.0f, 1.0f, 0.5f);
    for (a = 0; a < 3; a++) {
        int skips[3] = {3, 8, 11};
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, skips[a]);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, a + 1);
        glRasterPos2i(2 + 16 * a, 14);
        glBitmap(11, 10, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    }
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    /* LSB first, and swap bytes (ignored for bitmaps) */
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glColor3f(0.2f, 0.4f, 1.0f);
    glRasterPos2i(50, 14);
    glBitmap(16, 10, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    glRasterPos2i(70, 14);
    glBitmap(16, 10, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    /* fractional origins and raster positions, moves: a row of "glyphs" */
    glColor3f(1.0f, 1.0f, 0.0f);
    glRasterPos2f(2.6f, 27.99996f);
    pos("glyph start");
    for (i = 0; i < 8; i++) {
        glBitmap(7, 9, 0.5f * i, 0.25f, 7.75f, 0.5f, bits + 40 * i);
        pos("after glyph");
    }
    /* cut by the window edges: raster positions inside, bitmaps reaching out */
    glColor3f(1.0f, 0.0f, 1.0f);
    glRasterPos2i(0, 40);
    glBitmap(16, 8, 5.0f, 0.0f, 0.0f, 0.0f, bits + 100);
    glRasterPos2i(W - 1, H - 1);
    glBitmap(16, 16, 0.0f, 0.0f, 0.0f, 0.0f, bits + 200);
    glRasterPos2i(60, 60);
    glBitmap(16, 16, 0.0f, -10.0f, 0.0f, 0.0f, bits + 300);
    /* a raster position moved off the window by a bitmap stays valid and keeps drawing */
    glRasterPos2i(80, 40);
    glBitmap(0, 0, 0.0f, 0.0f, 30.0f, 0.0f, NULL);
    pos("moved off by NULL bitmap");
    glBitmap(8, 8, 0.0f, 0.0f, -28.0f, 0.0f, bits);
    glBitmap(8, 8, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    pos("moved back");
    /* invalid raster position: nothing, no move */
    glRasterPos2i(W + 5, 10);
    pos("invalid");
    glBitmap(8, 8, 0.0f, 0.0f, 3.0f, 3.0f, bits);
    pos("after bitmap on invalid");
    sg_err(N, "no error");
    glBitmap(-1, 8, 0.0f, 0.0f, 3.0f, 3.0f, bits);
    sg_err(N, "negative width");
    /* display list: bits unpacked at compile time, raster position moves at execution */
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glColor3f(0.5f, 1.0f, 1.0f);
    glRasterPos2i(40, 44);
    glBitmap(12, 6, 0.0f, 0.0f, 13.0f, 0.0f, bits + 500);
    glBitmap(12, 6, 0.0f, 0.0f, 13.0f, 0.0f, bits + 520);
    glEndList();
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glCallList(list);
    pos("after list");
    glRasterPos2i(40, 52);
    glBitmap(12, 6, 0.0f, 0.0f, 13.0f, 0.0f, bits + 500);
    glBegin(GL_POINTS);
    glBitmap(8, 8, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    glEnd();
    sg_err(N, "in glBegin");
    sg_snapshot(N, W, H);
    OSMesaDestroyContext(ctx);
    return 0;
}
