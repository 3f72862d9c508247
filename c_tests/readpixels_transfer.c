/* readpixels_transfer: glReadPixels through the pixel transfer (GL 1.5 §4.3.2): colour scale and bias, GL_MAP_COLOR,
 * luminance of the transferred colour, depth scale and bias (float and integer reads), stencil index shift,
 * offset and GL_MAP_STENCIL; and glDrawPixels -> glReadPixels round trips of RGBA bytes, depth and stencil that
 * come back exact without a transfer. Values printed.
 * softgl-test: max-diff=0 coverage=0 */
#include "common.h"

#define W 16
#define H 8
#define N "readpixels_transfer"

static unsigned char img[W * H * 4], back[W * H * 4], st[W * H];
static GLfloat f[W * H * 4];
static GLuint u[W * H];

static void print_bytes(const char *label, const unsigned char *b, int n)
{
    int i;
    sg_text(N, "%s:", label);
    for (i = 0; i < n; i++)
        sg_text(N, " %d", b[i]);
    sg_text(N, "\n");
}

int main(int argc, char **argv)
{
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx;
    int i, same;
    GLfloat map[8];
    sg_init(argc, argv);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        sg_fail("context");
    sg_ortho_pixels(W, H);
    for (i = 0; i < W * H * 4; i++)
        img[i] = (unsigned char)((i * 37 + 5) % 256);
    for (i = 0; i < W * H; i++)
        st[i] = (unsigned char)(i * 13 % 256);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glRasterPos2i(0, 0);
    glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, back);
    same = memcmp(img, back, sizeof img) == 0;
    sg_text(N, "RGBA round trip exact: %d\n", same);
    for (i = 0; i < W * H; i++)
        f[i] = (float)i / (float)(W * H - 1);
    glDrawPixels(W, H, GL_DEPTH_COMPONENT, GL_FLOAT, f);
    glDrawPixels(W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, back);
    sg_text(N, "stencil round trip exact: %d\n", memcmp(st, back, W * H) == 0);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, u);
    sg_ints(N, "depth uint", (GLint *)u, 12);
    /* colour transfer */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.125f);
    glPixelTransferf(GL_BLUE_SCALE, 1.5f);
    glPixelTransferf(GL_ALPHA_BIAS, -0.25f);
    glReadPixels(0, 0, W, 2, GL_RGBA, GL_UNSIGNED_BYTE, back);
    print_bytes("scale/bias RGBA bytes", back, 64);
    glReadPixels(0, 0, 4, 1, GL_RGBA, GL_FLOAT, f);
    sg_floats(N, "scale/bias RGBA floats", f, 16);
    glReadPixels(0, 0, W, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, back);
    print_bytes("scale/bias luminance", back, W);
    for (i = 0; i < 8; i++)
        map[i] = (float)((i * 3) % 8) / 7.0f;
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 8, map);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 2, map + 3);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glReadPixels(0, 0, W, 2, GL_RGBA, GL_UNSIGNED_BYTE, back);
    print_bytes("mapped RGBA bytes", back, 64);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_GREEN_BIAS, 0.0f);
    glPixelTransferf(GL_BLUE_SCALE, 1.0f);
    glPixelTransferf(GL_ALPHA_BIAS, 0.0f);
    /* depth transfer */
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
    glReadPixels(0, 0, W, 1, GL_DEPTH_COMPONENT, GL_FLOAT, f);
    sg_floats(N, "depth scaled floats", f, 8);
    glReadPixels(0, 0, W, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, back);
    print_bytes("depth scaled ushort bytes", back, 16);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
    /* stencil transfer */
    glPixelTransferi(GL_INDEX_SHIFT, 1);
    glPixelTransferi(GL_INDEX_OFFSET, 3);
    glReadPixels(0, 0, W, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, back);
    print_bytes("stencil shift/offset", back, W);
    glPixelTransferi(GL_INDEX_SHIFT, -2);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    glReadPixels(0, 0, W, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, back);
    print_bytes("stencil shift -2", back, W);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    for (i = 0; i < 8; i++)
        map[i] = (float)(250 - 11 * i);
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 8, map);
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    glReadPixels(0, 0, W, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, back);
    print_bytes("stencil mapped", back, W);
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    sg_err(N, "error");
    OSMesaDestroyContext(ctx);
    return 0;
}
