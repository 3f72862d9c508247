/* osmesa_depth: OSMesaGetDepthBuffer for contexts with 16 and 24 depth bits (from OSMesaCreateContextExt and from
 * OSMesaCreateContextAttribs) and without a depth buffer: width, height, bytesPerValue, and raw depth values at a
 * few pixels after clears to 1, 0 and 0.5 and after drawing quads at exactly representable depths. GL_DEPTH_BITS is
 * printed. OSMesaGetDepthBuffer returns a snapshot; the values are read after glFinish.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 32
#define H 24

static unsigned char colour[W * H * 4];

static unsigned long value(const void *p, int bpv, int x, int y)
{
    if (bpv == 2)
        return ((const unsigned short *)p)[y * W + x];
    if (bpv == 4)
        return (unsigned long)((const unsigned int *)p)[y * W + x];
    return 0xdeadUL;
}

static void dump(OSMesaContext ctx, const char *label)
{
    GLint w = -1, h = -1, bpv = -1;
    void *p = NULL;
    GLboolean ok;
    glFinish();
    ok = OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &p);
    sg_text("depth", "%s: OSMesaGetDepthBuffer -> %d, %dx%d, bytesPerValue %d, buffer %s\n", label, (int)ok, w, h,
            bpv, p ? "non-NULL" : "NULL");
    if (ok && p)
        sg_text("depth", "%s: (0,0) %lu  (5,5) %lu  (20,12) %lu  (31,23) %lu\n", label, value(p, bpv, 0, 0),
                value(p, bpv, 5, 5), value(p, bpv, 20, 12), value(p, bpv, 31, 23));
}

static void exercise(OSMesaContext ctx, const char *label)
{
    char l[128];
    GLint bits = -1;
    memset(colour, 0, sizeof colour);
    if (!OSMesaMakeCurrent(ctx, colour, GL_UNSIGNED_BYTE, W, H))
        sg_fail("OSMesaMakeCurrent");
    glGetIntegerv(GL_DEPTH_BITS, &bits);
    sg_text("depth", "%s: GL_DEPTH_BITS %d\n", label, bits);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, 0, 1); /* z_eye 0 -> depth 0, z_eye -1 -> depth 1 */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    snprintf(l, sizeof l, "%s clear 1", label);
    dump(ctx, l);
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    snprintf(l, sizeof l, "%s clear 0", label);
    dump(ctx, l);
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    snprintf(l, sizeof l, "%s clear 0.5", label);
    dump(ctx, l);

    /* depth 0 at (5,5) and 1 at (20,12): both exact in any precision */
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    sg_quad(2.3f, 2.3f, 9.7f, 9.7f, 0.0f);
    sg_quad(16.3f, 8.3f, 24.7f, 16.7f, -1.0f);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    snprintf(l, sizeof l, "%s quads at depth 0 and 1", label);
    dump(ctx, l);
}

int main(int argc, char **argv)
{
    OSMesaContext c16, c24, cattr, cnone;
    static const int attribs[] = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                                  OSMESA_ACCUM_BITS,   0,           OSMESA_PROFILE,    OSMESA_COMPAT_PROFILE,
                                  0};

    sg_init(argc, argv);
    c16 = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    c24 = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    cattr = OSMesaCreateContextAttribs(attribs, NULL);
    cnone = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!c16 || !c24 || !cattr || !cnone)
        sg_fail("context creation");

    exercise(c16, "depth 16");
    exercise(c24, "depth 24");
    exercise(cattr, "attribs depth 24");

    memset(colour, 0, sizeof colour);
    if (!OSMesaMakeCurrent(cnone, colour, GL_UNSIGNED_BYTE, W, H))
        sg_fail("OSMesaMakeCurrent");
    sg_geti("depth", "no depth: GL_DEPTH_BITS", GL_DEPTH_BITS, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    sg_err("depth", "no depth: glClear(COLOR|DEPTH)");
    dump(cnone, "no depth");

    OSMesaDestroyContext(c16);
    OSMesaDestroyContext(c24);
    OSMesaDestroyContext(cattr);
    OSMesaDestroyContext(cnone);
    return 0;
}
