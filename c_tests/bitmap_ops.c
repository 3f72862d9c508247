/* bitmap_ops: glBitmap's fragments through the fragment pipeline (GL 1.5 §3.7, §4.1): the depth test against a
 * drawn quad with the raster position's depth (and depth writes seen by a later quad), the stencil test and its
 * ops, blending with the raster colour's alpha, the alpha test, the scissor test, the colour mask, the logic op,
 * and a lit raster colour; the depth and stencil buffers are read back. Each bitmap is followed by glFlush: Mesa's
 * state tracker caches bitmaps and draws the cache later, with whatever fragment state is current then (a Mesa
 * bug, CONFORMANCE.md); glFlush draws its cache.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define W 64
#define H 48
#define N "bitmap_ops"

static unsigned char bits[512];

static void glyph(float x, float y)
{
    glRasterPos3f(x, y, 0.0f);
    glBitmap(12, 10, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    glFlush();
}

int main(int argc, char **argv)
{
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx;
    int i;
    sg_init(argc, argv);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        sg_fail("context");
    for (i = 0; i < (int)sizeof bits; i++)
        bits[i] = (unsigned char)(0x5A ^ (i * 29));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    sg_ortho_pixels(W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    /* depth: a quad at z = 0 over the left half; bitmaps in front (z = 0.5 → window 0.25) and behind */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.3f, 0.3f, 0.3f);
    sg_quad(0, 0, 32, 24, 0.0f);
    glColor3f(1.0f, 0.0f, 0.0f);
    glRasterPos3f(4.0f, 4.0f, 0.5f);
    glBitmap(12, 10, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    glRasterPos3f(24.0f, 4.0f, -0.5f);
    glBitmap(12, 10, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    glFlush();
    glDepthFunc(GL_GREATER);
    glRasterPos3f(40.0f, 4.0f, -0.25f);
    glBitmap(12, 10, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    glFlush();
    glDepthFunc(GL_LESS);
    /* a later quad behind the first bitmap is hidden where its bits wrote depth */
    glColor3f(0.0f, 0.0f, 1.0f);
    sg_quad(2, 2, 14, 10, 0.4f);
    glDisable(GL_DEPTH_TEST);
    /* stencil: bitmap writes 1 where drawn; a quad then draws only where stencil == 1 */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColor3f(0.0f, 1.0f, 0.0f);
    glyph(2.0f, 28.0f);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glColor3f(1.0f, 1.0f, 0.0f);
    sg_quad(0, 26, 16, 40, 0.0f);
    glStencilFunc(GL_NOTEQUAL, 2, 0xFF);
    glColor3f(1.0f, 0.5f, 0.0f);
    glyph(6.0f, 31.0f);
    glDisable(GL_STENCIL_TEST);
    /* blending with the raster colour's alpha */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.2f, 0.9f, 0.6f, 0.4f);
    glyph(20.0f, 28.0f);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4f(0.5f, 0.1f, 0.1f, 1.0f);
    glyph(22.0f, 30.0f);
    glDisable(GL_BLEND);
    /* alpha test */
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glColor4f(1.0f, 1.0f, 1.0f, 0.4f);
    glyph(36.0f, 28.0f);
    glColor4f(0.0f, 1.0f, 1.0f, 0.6f);
    glyph(38.0f, 31.0f);
    glDisable(GL_ALPHA_TEST);
    /* scissor */
    glEnable(GL_SCISSOR_TEST);
    glScissor(52, 26, 7, 6);
    glColor3f(1.0f, 0.0f, 1.0f);
    glyph(50.0f, 28.0f);
    glDisable(GL_SCISSOR_TEST);
    /* colour mask and logic op */
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glColor3f(1.0f, 1.0f, 1.0f);
    glyph(2.0f, 38.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColor3f(0.8f, 0.6f, 0.4f);
    glyph(16.0f, 36.0f);
    glyph(19.0f, 38.0f);
    glDisable(GL_COLOR_LOGIC_OP);
    /* lit raster colour (directional light, identity modelview) */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glNormal3f(0.0f, 0.6f, 0.8f);
    glyph(34.0f, 38.0f);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.9f, 0.2f, 0.3f);
    glyph(48.0f, 38.0f);
    glDisable(GL_LIGHTING);
    sg_snapshot(N, W, H);
    sg_snapshot_depth_stencil("bitmap_ops_depth_stencil", W, H, 100);
    OSMesaDestroyContext(ctx);
    return 0;
}
