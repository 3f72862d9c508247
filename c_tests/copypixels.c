/* copypixels: glCopyPixels (GL 1.5 §4.3.3) of colour, depth and stencil: plain copies, overlapping copies in
 * every direction, zoomed (whole, negative and fractional) copies, copies through scale and bias, blending and
 * the depth test, from the back buffer selected with glReadBuffer, an invalid raster position, and the errors.
 * softgl-test: max-diff=0 coverage=0 */
#include "common.h"

#define W 96
#define H 72
#define N "copypixels"

int main(int argc, char **argv)
{
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx;
    int i;
    sg_init(argc, argv);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        sg_fail("context");
    sg_ortho_pixels(W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    /* a source pattern: coloured triangles, depth varying, stencil written */
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_INCR, GL_INCR, GL_INCR);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 6; i++) {
        float x = 2.0f + 4.0f * i, y = 2.0f + 2.0f * (i % 3);
        glColor4f(1.0f - 0.15f * i, 0.2f * i, 0.5f, 0.3f + 0.1f * i);
        glVertex3f(x, y, -0.8f + 0.3f * i);
        glColor4f(0.1f * i, 1.0f, 0.2f, 1.0f);
        glVertex3f(x + 12.0f, y + 3.0f, 0.5f - 0.2f * i);
        glColor4f(0.3f, 0.1f, 1.0f - 0.1f * i, 0.6f);
        glVertex3f(x + 3.0f, y + 14.0f, 0.0f);
    }
    glEnd();
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
    /* plain copy */
    glRasterPos2i(40, 2);
    glCopyPixels(0, 0, 32, 24, GL_COLOR);
    /* overlapping copies: right, left, up, down by a few pixels */
    glRasterPos2i(4, 0);
    glCopyPixels(0, 0, 30, 20, GL_COLOR);
    glRasterPos2i(40, 6);
    glCopyPixels(43, 2, 20, 20, GL_COLOR);
    glRasterPos2i(41, 3);
    glCopyPixels(40, 2, 20, 10, GL_COLOR);
    /* zoomed */
    glPixelZoom(2.0f, 1.0f);
    glRasterPos2i(0, 30);
    glCopyPixels(0, 0, 16, 12, GL_COLOR);
    glPixelZoom(-1.0f, -1.0f);
    glRasterPos2i(60, 50);
    glCopyPixels(0, 0, 16, 12, GL_COLOR);
    glPixelZoom(0.75f, 1.5f);
    glRasterPos2i(64, 30);
    glCopyPixels(0, 0, 24, 16, GL_COLOR);
    glPixelZoom(1.0f, 1.0f);
    /* through scale / bias and blending */
    glPixelTransferf(GL_GREEN_SCALE, 0.5f);
    glPixelTransferf(GL_BLUE_BIAS, 0.25f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glRasterPos2i(0, 52);
    glCopyPixels(4, 2, 28, 18, GL_COLOR);
    glDisable(GL_BLEND);
    glPixelTransferf(GL_GREEN_SCALE, 1.0f);
    glPixelTransferf(GL_BLUE_BIAS, 0.0f);
    /* depth and stencil copies */
    glRasterPos2i(40, 40);
    glCopyPixels(0, 0, 24, 20, GL_DEPTH);
    glRasterPos2i(30, 48);
    glCopyPixels(0, 0, 24, 20, GL_STENCIL);
    /* the depth test against the copied depth: a colour copy at the raster depth */
    glEnable(GL_DEPTH_TEST);
    glRasterPos3f(40.0f, 40.0f, 0.1f);
    glCopyPixels(0, 0, 24, 20, GL_COLOR);
    glDisable(GL_DEPTH_TEST);
    /* errors and no-ops */
    glCopyPixels(0, 0, -1, 4, GL_COLOR);
    sg_err(N, "negative width");
    glCopyPixels(0, 0, 4, 4, GL_RGBA);
    sg_err(N, "bad type");
    glReadBuffer(GL_NONE);
    glCopyPixels(0, 0, 4, 4, GL_COLOR);
    sg_err(N, "read buffer none");
    glReadBuffer(GL_FRONT);
    glDrawBuffer(GL_NONE);
    glCopyPixels(0, 0, 4, 4, GL_COLOR);
    sg_err(N, "draw buffer none");
    glDrawBuffer(GL_FRONT);
    glRasterPos2i(W + 3, 0);
    glCopyPixels(0, 0, 8, 8, GL_COLOR);
    sg_err(N, "invalid raster position");
    glBegin(GL_POINTS);
    glCopyPixels(0, 0, 4, 4, GL_COLOR);
    glEnd();
    sg_err(N, "in glBegin");
    sg_snapshot(N, W, H);
    sg_snapshot_depth_stencil("copypixels_depth_stencil", W, H, 40);
    OSMesaDestroyContext(ctx);
    return 0;
}
