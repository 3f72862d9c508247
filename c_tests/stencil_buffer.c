/* stencil_buffer: the stencil buffer's storage and state, without the stencil test (which softgl does not apply to
 * fragments yet): the buffers OSMesaCreateContextExt makes for each request (GL_DEPTH_BITS, GL_STENCIL_BITS; a
 * 16-bit depth request with stencil becomes Z24_S8), every glGet of the stencil group with its defaults, clamping
 * and masks, glPushAttrib(GL_STENCIL_BUFFER_BIT / GL_ENABLE_BIT), the errors (bad enums, inside glBegin/glEnd),
 * glClear(GL_STENCIL_BUFFER_BIT) under glStencilMask and the scissor box, glReadPixels(GL_STENCIL_INDEX) with every
 * type and the pack modes, depth reads unaffected by the stencil plane, OSMesaGetDepthBuffer's Z24_S8 words, and
 * display lists recording the stencil commands.
 * softgl-test: max-diff=0 coverage=0 */
#include "common.h"

#define W 8
#define H 6
#define OUT "stencil"

static unsigned char buf[W * H * 4];

static OSMesaContext make(int depth, int stencil)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H))
        sg_fail("context");
    return c;
}

static void state(const char *label)
{
    static const struct {
        GLenum e;
        const char *n;
    } q[] = {
        {GL_STENCIL_BITS, "BITS"},
        {GL_STENCIL_TEST, "TEST"},
        {GL_STENCIL_FUNC, "FUNC"},
        {GL_STENCIL_REF, "REF"},
        {GL_STENCIL_VALUE_MASK, "VALUE_MASK"},
        {GL_STENCIL_FAIL, "FAIL"},
        {GL_STENCIL_PASS_DEPTH_FAIL, "ZFAIL"},
        {GL_STENCIL_PASS_DEPTH_PASS, "ZPASS"},
        {GL_STENCIL_WRITEMASK, "WRITEMASK"},
        {GL_STENCIL_CLEAR_VALUE, "CLEAR"},
    };
    unsigned i;
    sg_text(OUT, "%s:", label);
    for (i = 0; i < sizeof q / sizeof q[0]; i++) {
        GLint v = -777;
        GLfloat f = -777;
        GLboolean b = 7;
        glGetIntegerv(q[i].e, &v);
        glGetFloatv(q[i].e, &f);
        glGetBooleanv(q[i].e, &b);
        sg_text(OUT, " %s=%d/%.9g/%d", q[i].n, v, f, b);
    }
    sg_text(OUT, " isEnabled=%d\n", glIsEnabled(GL_STENCIL_TEST));
    sg_err(OUT, "  state error");
}

static void dump(const char *label, int x, int y, int w, int h, GLenum type, int bytes)
{
    unsigned char o[512];
    int i;
    memset(o, 0xAA, sizeof o);
    glReadPixels(x, y, w, h, GL_STENCIL_INDEX, type, o);
    sg_text(OUT, "%s: err 0x%x:", label, glGetError());
    for (i = 0; i < bytes; i++)
        sg_text(OUT, " %02x", o[i]);
    sg_text(OUT, "\n");
}

int main(int argc, char **argv)
{
    static const int depths[] = {0, 16, 24, 32};
    static const int stencils[] = {0, 1, 8, 16};
    OSMesaContext c;
    unsigned i, j;
    sg_init(argc, argv);

    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            GLint d = -1, s = -1;
            c = make(depths[i], stencils[j]);
            glGetIntegerv(GL_DEPTH_BITS, &d);
            glGetIntegerv(GL_STENCIL_BITS, &s);
            sg_text(OUT, "request depth %d stencil %d: GL_DEPTH_BITS %d GL_STENCIL_BITS %d\n", depths[i], stencils[j],
                    d, s);
            OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
            OSMesaDestroyContext(c);
        }
    c = OSMesaCreateContext(OSMESA_RGBA, NULL);
    OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H);
    sg_geti(OUT, "OSMesaCreateContext GL_STENCIL_BITS", GL_STENCIL_BITS, 1);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);

    /* State without a stencil buffer: the reference clamps to 0. */
    c = make(24, 0);
    glStencilFunc(GL_EQUAL, 5, 0x0F);
    state("no stencil, ref 5");
    {
        unsigned char o[4];
        glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, o);
        sg_err(OUT, "glReadPixels(GL_STENCIL_INDEX) without a stencil buffer");
        glClearStencil(3);
        glClear(GL_STENCIL_BUFFER_BIT);
        sg_err(OUT, "glClear(GL_STENCIL_BUFFER_BIT) without a stencil buffer");
    }
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);

    c = make(24, 8);
    state("defaults");
    glStencilFunc(GL_NEVER + 8, 1, 1);
    sg_err(OUT, "glStencilFunc(bad func)");
    glStencilFunc(GL_EQUAL, 300, 0x1234);
    state("func EQUAL 300 0x1234");
    glStencilFunc(GL_LESS, -5, 0xFFFFFFFFu);
    state("func LESS -5 ~0");
    glStencilFunc(GL_GREATER, 77, 0x7FFFFFFF);
    state("func GREATER 77");
    glStencilOp(GL_INCR_WRAP, GL_DECR_WRAP, GL_INVERT);
    state("op INCR_WRAP DECR_WRAP INVERT");
    glStencilOp(GL_ZERO, GL_REPLACE, GL_INCR);
    state("op ZERO REPLACE INCR");
    glStencilOp(GL_DECR, GL_KEEP, GL_KEEP);
    state("op DECR KEEP KEEP");
    glStencilOp(GL_ZERO, GL_REPLACE, 0x1234);
    sg_err(OUT, "glStencilOp(bad zpass)");
    glStencilOp(GL_KEEP, GL_NEVER, GL_KEEP);
    sg_err(OUT, "glStencilOp(GL_NEVER)");
    glStencilMask(0x1F3);
    glClearStencil(300);
    glEnable(GL_STENCIL_TEST);
    state("mask 0x1F3 clear 300 enabled");
    glStencilMask(0xFFFFFFFFu);
    glClearStencil(-1);
    state("mask ~0 clear -1");

    /* Attribute groups. */
    glStencilFunc(GL_EQUAL, 3, 0xF);
    glStencilMask(0x7);
    glClearStencil(5);
    glPushAttrib(GL_STENCIL_BUFFER_BIT);
    glStencilFunc(GL_ALWAYS, 1, 1);
    glStencilMask(1);
    glClearStencil(1);
    glDisable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glPopAttrib();
    state("after pop STENCIL_BUFFER_BIT");
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_STENCIL_TEST);
    glPopAttrib();
    state("after pop ENABLE_BIT");

    /* Inside glBegin/glEnd. */
    glBegin(GL_POINTS);
    glStencilFunc(GL_LESS, 1, 1);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilMask(1);
    glClearStencil(1);
    glEnd();
    sg_err(OUT, "stencil commands inside glBegin/glEnd");
    state("after glBegin/glEnd");

    /* Clearing: the low 8 bits of the clear value, under the write mask and the scissor box. */
    glStencilMask(0xFF);
    glClearStencil(0x1A5);
    glClear(GL_STENCIL_BUFFER_BIT);
    glStencilMask(0x0F);
    glClearStencil(0x33);
    glEnable(GL_SCISSOR_TEST);
    glScissor(2, 0, 3, 1);
    glClear(GL_STENCIL_BUFFER_BIT);
    glStencilMask(0xF0);
    glScissor(5, 3, 10, 10);
    glClearStencil(0x5C);
    glClear(GL_STENCIL_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    glStencilMask(0xFF);
    glScissor(6, 1, 2, 1);
    glClearStencil(0xFE);
    glClear(GL_STENCIL_BUFFER_BIT);
    glScissor(-3, 4, 5, 100);
    glClearStencil(0x11);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    sg_err(OUT, "clears");

    dump("UNSIGNED_BYTE", 0, 0, W, H, GL_UNSIGNED_BYTE, W * H);
    dump("BYTE", 0, 0, W, 2, GL_BYTE, 16);
    dump("UNSIGNED_SHORT", 0, 0, W, 2, GL_UNSIGNED_SHORT, 32);
    dump("SHORT", 0, 3, W, 1, GL_SHORT, 16);
    dump("UNSIGNED_INT", 0, 0, 4, 2, GL_UNSIGNED_INT, 32);
    dump("INT", 4, 3, 4, 2, GL_INT, 32);
    dump("FLOAT", 2, 0, 4, 2, GL_FLOAT, 32);
    dump("bad type", 0, 0, 1, 1, 0x1234, 4);
    dump("negative width", 0, 0, -1, 1, GL_UNSIGNED_BYTE, 4);
    glPixelStorei(GL_PACK_SWAP_BYTES, 1);
    dump("UNSIGNED_SHORT swapped", 0, 0, 4, 1, GL_UNSIGNED_SHORT, 8);
    dump("INT swapped", 0, 0, 2, 1, GL_INT, 8);
    glPixelStorei(GL_PACK_SWAP_BYTES, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 5);
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    dump("UNSIGNED_BYTE skip/row length/alignment 1", 1, 1, 3, 3, GL_UNSIGNED_BYTE, 24);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    dump("past the edge", 6, 4, 4, 3, GL_UNSIGNED_BYTE, 12);
    dump("all outside", -10, -10, 2, 2, GL_UNSIGNED_BYTE, 8);

    /* Depth reads are not affected by the stencil plane, nor stencil clears by depth clears. */
    {
        GLuint z[2] = {0, 0};
        GLfloat f = -1;
        GLushort us = 0;
        GLint w = 0, h = 0, bpv = 0;
        void *p = NULL;
        glClearDepth(0.5);
        glClear(GL_DEPTH_BUFFER_BIT);
        glReadPixels(0, 0, 2, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z);
        glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &f);
        glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, &us);
        sg_text(OUT, "depth: %08x %08x %.9g %04x\n", z[0], z[1], f, us);
        dump("stencil after a depth clear", 0, 0, 4, 1, GL_UNSIGNED_BYTE, 4);
        if (OSMesaGetDepthBuffer(c, &w, &h, &bpv, &p)) {
            const GLuint *q = (const GLuint *)p;
            sg_text(OUT, "OSMesaGetDepthBuffer %dx%d bpv %d: %08x %08x %08x\n", w, h, bpv, q[0], q[2], q[W + 6]);
        }
    }

    /* glDepthMask(GL_FALSE) keeps the depth but not the stencil from a combined clear. */
    {
        GLuint z = 0;
        glDepthMask(GL_FALSE);
        glClearDepth(0.25);
        glClearStencil(0x42);
        glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        glDepthMask(GL_TRUE);
        glReadPixels(1, 1, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
        sg_text(OUT, "depth kept under glDepthMask(GL_FALSE): %08x\n", z);
        dump("stencil cleared under glDepthMask(GL_FALSE)", 0, 0, 4, 1, GL_UNSIGNED_BYTE, 4);
        glStencilMask(0);
        glClearStencil(0x99);
        glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        glStencilMask(0xFF);
        glReadPixels(1, 1, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
        sg_text(OUT, "depth cleared under glStencilMask(0): %08x\n", z);
        dump("stencil kept under glStencilMask(0)", 0, 0, 4, 1, GL_UNSIGNED_BYTE, 4);
    }

    /* Display lists record the stencil commands. */
    {
        GLuint l = glGenLists(1);
        glNewList(l, GL_COMPILE);
        glStencilFunc(GL_NOTEQUAL, 9, 0x3C);
        glStencilOp(GL_REPLACE, GL_INCR_WRAP, GL_DECR);
        glStencilMask(0x0F);
        glClearStencil(0x77);
        glClear(GL_STENCIL_BUFFER_BIT);
        glStencilOp(GL_KEEP, GL_KEEP, 0x1234);
        glEndList();
        state("after compiling");
        glCallList(l);
        sg_err(OUT, "glCallList (a compiled bad glStencilOp)");
        state("after glCallList");
        dump("after glCallList", 0, 0, 4, 1, GL_UNSIGNED_BYTE, 4);
    }
    return 0;
}
