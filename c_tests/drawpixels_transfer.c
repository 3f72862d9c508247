/* drawpixels_transfer: glDrawPixels through the pixel transfer (GL 1.5 §3.6.5): colour scale and bias, GL_MAP_COLOR
 * with the R/G/B/A maps (of several sizes, set through glPixelMapfv/uiv/usv), colour indices through the I_TO_*
 * maps with index shift and offset (also GL_BITMAP colour indices), depth images with depth scale and bias against the
 * depth test, stencil images with shift, offset, GL_MAP_STENCIL, the writemask and the scissor box; the
 * transfer state and the maps read back, and glPixelMap's and glPixelTransfer's errors.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define W 96
#define H 64
#define N "drawpixels_transfer"

static unsigned char rgba[8 * 6 * 4], idx[8 * 6], bits[6];
static GLfloat depth[8 * 6];

int main(int argc, char **argv)
{
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx;
    int i;
    GLfloat v[16];
    GLuint u[16];
    GLushort us[16];
    GLint n;
    sg_init(argc, argv);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        sg_fail("context");
    for (i = 0; i < (int)sizeof rgba; i++)
        rgba[i] = (unsigned char)((i * 53 + 7) % 256);
    for (i = 0; i < 48; i++) {
        idx[i] = (unsigned char)(i * 5 % 23);
        depth[i] = (float)(i % 8) / 7.0f;
    }
    for (i = 0; i < 6; i++)
        bits[i] = (unsigned char)(0xA5 ^ (i * 0x33));
    sg_ortho_pixels(W, H);
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClearDepth(0.5);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    /* scale and bias */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.25f);
    glPixelTransferf(GL_BLUE_SCALE, 2.0f);
    glPixelTransferf(GL_BLUE_BIAS, -0.5f);
    glPixelTransferf(GL_ALPHA_SCALE, 0.0f);
    glPixelTransferf(GL_ALPHA_BIAS, 1.0f);
    glRasterPos2i(2, 2);
    glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glGetFloatv(GL_RED_SCALE, v);
    glGetFloatv(GL_GREEN_BIAS, v + 1);
    glGetFloatv(GL_BLUE_SCALE, v + 2);
    glGetFloatv(GL_BLUE_BIAS, v + 3);
    sg_floats(N, "scale/bias", v, 4);
    /* colour maps */
    for (i = 0; i < 16; i++)
        v[i] = (float)((i * 7) % 16) / 15.0f;
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 16, v);
    for (i = 0; i < 4; i++)
        u[i] = 0xFFFFFFFFu / 3u * (unsigned)(3 - i);
    glPixelMapuiv(GL_PIXEL_MAP_G_TO_G, 4, u);
    for (i = 0; i < 2; i++)
        us[i] = (GLushort)(65535 - 40000 * i);
    glPixelMapusv(GL_PIXEL_MAP_B_TO_B, 2, us);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_GREEN_BIAS, 0.0f);
    glPixelTransferf(GL_BLUE_SCALE, 1.0f);
    glPixelTransferf(GL_BLUE_BIAS, 0.0f);
    glPixelTransferf(GL_ALPHA_SCALE, 1.0f);
    glPixelTransferf(GL_ALPHA_BIAS, 0.0f);
    glRasterPos2i(22, 2);
    glDrawPixels(8, 6, GL_RGB, GL_UNSIGNED_BYTE, rgba);
    glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, &n);
    sg_ints(N, "R_TO_R size", &n, 1);
    glGetPixelMapfv(GL_PIXEL_MAP_G_TO_G, v);
    sg_floats(N, "G_TO_G", v, 4);
    glGetPixelMapuiv(GL_PIXEL_MAP_R_TO_R, u);
    sg_ints(N, "R_TO_R ui", (GLint *)u, 4);
    glGetPixelMapusv(GL_PIXEL_MAP_B_TO_B, us);
    sg_text(N, "B_TO_B us: %u %u\n", us[0], us[1]);
    /* colour indices */
    for (i = 0; i < 32; i++) {
        v[i % 16] = (float)i / 31.0f;
        if (i % 16 == 15) {
            GLenum m = i < 16 ? GL_PIXEL_MAP_I_TO_R : GL_PIXEL_MAP_I_TO_G;
            glPixelMapfv(m, 16, v);
        }
    }
    v[0] = 1.0f;
    v[1] = 0.25f;
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 2, v);
    v[0] = 1.0f;
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 1, v);
    glRasterPos2i(32, 2);
    glDrawPixels(8, 6, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx);
    glRasterPos2i(42, 2);
    glDrawPixels(8, 6, GL_COLOR_INDEX, GL_SHORT, rgba);
    glRasterPos2i(62, 2);
    glDrawPixels(8, 6, GL_COLOR_INDEX, GL_BITMAP, bits);
    /* depth images against the depth test (cleared depth 0.5) */
    glEnable(GL_DEPTH_TEST);
    glColor3f(1.0f, 0.5f, 0.0f);
    glRasterPos2i(2, 12);
    glDrawPixels(8, 6, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    glColor3f(0.0f, 1.0f, 0.5f);
    glRasterPos2i(12, 12);
    glDrawPixels(8, 6, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, rgba);
    glRasterPos2i(22, 12);
    glDrawPixels(8, 6, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, rgba);
    /* colour images at the raster depth: behind and in front of the depth image */
    glRasterPos3f(12.0f, 14.0f, 0.2f);
    glDrawPixels(8, 3, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glDisable(GL_DEPTH_TEST);
    /* stencil images */
    glRasterPos2i(2, 24);
    glDrawPixels(8, 6, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, idx);
    glRasterPos2i(12, 24);
    glDrawPixels(8, 6, GL_STENCIL_INDEX, GL_UNSIGNED_SHORT, rgba);
    for (i = 0; i < 8; i++)
        v[i] = (float)(200 - 9 * i);
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 8, v);
    glStencilMask(0x0F);
    glEnable(GL_SCISSOR_TEST);
    glScissor(33, 25, 5, 3);
    glRasterPos2i(32, 24);
    glDrawPixels(8, 6, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, rgba);
    glDisable(GL_SCISSOR_TEST);
    glStencilMask(0xFF);
    /* (GL_STENCIL_INDEX / GL_BITMAP is not compared: Mesa 22.3 loops forever printing "Unsupported
     * format/type"; softgl draws the bits as indices 0 and 1) */
    /* errors */
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, v);
    sg_err(N, "I_TO_R size 3");
    glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 3, v);
    sg_err(N, "I_TO_I size 3");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, v);
    sg_err(N, "size 0");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 257, v);
    sg_err(N, "size 257");
    glPixelMapfv(0x1234, 2, v);
    sg_err(N, "bad map");
    glGetPixelMapfv(0x1234, v);
    sg_err(N, "get bad map");
    glPixelTransferf(0x1234, 1.0f);
    sg_err(N, "bad transfer pname");
    glPixelTransferf(GL_INDEX_SHIFT, -2.7f);
    glGetIntegerv(GL_INDEX_SHIFT, &n);
    sg_ints(N, "index shift", &n, 1);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glGetPixelMapfv(GL_PIXEL_MAP_S_TO_S, v);
    sg_floats(N, "S_TO_S", v, 8);
    glGetIntegerv(GL_MAX_PIXEL_MAP_TABLE, &n);
    sg_ints(N, "max table", &n, 1);
    sg_snapshot(N, W, H);
    sg_snapshot_depth_stencil("drawpixels_transfer_depth_stencil", W, H, 1);
    OSMesaDestroyContext(ctx);
    return 0;
}
