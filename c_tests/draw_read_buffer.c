/* draw_read_buffer: glDrawBuffer and glReadBuffer on OSMesa's single-buffered surface: the error of every name
 * (GL_NONE, GL_FRONT_LEFT … GL_AUX3, past them, GL_COLOR_ATTACHMENTi, garbage) and the GL_DRAW_BUFFER /
 * GL_READ_BUFFER they leave; drawing and clearing with GL_NONE (no colour written, depth still tested and
 * written), then with the buffer names that alias the one colour buffer; reading with GL_NONE (colour reads fail,
 * depth reads work, GL_LOAD does nothing); glAccum(GL_RETURN) with GL_NONE; the attribute groups that save
 * them; display lists; glClearIndex and glIndexMask in RGBA (stored, queried, pushed with GL_COLOR_BUFFER_BIT).
 * softgl-test: max-diff=0 coverage=0 */
#include "common.h"

#define W 32
#define H 32
#define OUT "buffers"

static unsigned char buf[W * H * 4];

static void geti(const char *label, GLenum e)
{
    GLint v = -777;
    GLfloat f = -777;
    GLboolean b = 7;
    glGetIntegerv(e, &v);
    glGetFloatv(e, &f);
    glGetBooleanv(e, &b);
    sg_text(OUT, "%s: %d / %.9g / %d\n", label, v, f, b);
}

int main(int argc, char **argv)
{
    static const GLenum names[] = {GL_NONE, GL_FRONT_LEFT, GL_FRONT_RIGHT, GL_BACK_LEFT, GL_BACK_RIGHT, GL_FRONT,
                                   GL_BACK, GL_LEFT, GL_RIGHT, GL_FRONT_AND_BACK, GL_AUX0, GL_AUX1, GL_AUX2,
                                   GL_AUX3, 0x040D, 0x040F, 0x0410, 0x8CE0, 0x8CEF, 0x8CFF, 0x8D00, 0x1234, 1,
                                   0xFFFFFFFFu};
    static const GLenum aliases[] = {GL_BACK, GL_BACK_LEFT, GL_FRONT_AND_BACK, GL_LEFT, GL_FRONT_LEFT};
    OSMesaContext c;
    unsigned i;
    sg_init(argc, argv);
    c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H))
        sg_fail("context");
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);

    geti("GL_DRAW_BUFFER", GL_DRAW_BUFFER);
    geti("GL_READ_BUFFER", GL_READ_BUFFER);
    geti("GL_AUX_BUFFERS", GL_AUX_BUFFERS);
    geti("GL_DOUBLEBUFFER", GL_DOUBLEBUFFER);
    geti("GL_INDEX_BITS", GL_INDEX_BITS);
    for (i = 0; i < sizeof names / sizeof names[0]; i++) {
        GLint d = -777, r = -777;
        GLenum de, re;
        glDrawBuffer(names[i]);
        de = glGetError();
        glGetIntegerv(GL_DRAW_BUFFER, &d);
        glReadBuffer(names[i]);
        re = glGetError();
        glGetIntegerv(GL_READ_BUFFER, &r);
        sg_text(OUT, "0x%x: glDrawBuffer 0x%x -> 0x%x, glReadBuffer 0x%x -> 0x%x\n", names[i], de, d, re, r);
        glDrawBuffer(GL_FRONT);
        glReadBuffer(GL_FRONT);
    }
    glBegin(GL_POINTS);
    glDrawBuffer(GL_FRONT);
    glReadBuffer(GL_FRONT);
    glClearIndex(1);
    glIndexMask(1);
    glEnd();
    sg_err(OUT, "inside glBegin/glEnd");

    /* GL_NONE: a clear and a quad change no colour, but the quad still writes depth. */
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawBuffer(GL_NONE);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0, 1, 0);
    sg_quad(4, 4, 20, 20, 0.0f);
    glDrawBuffer(GL_FRONT);
    glColor3f(0, 0, 1);
    sg_quad(10, 10, 28, 28, 0.5f); /* behind the invisible quad where they overlap */
    sg_snapshot("none_then_front", W, H);
    {
        GLuint z = 0;
        glReadPixels(8, 8, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
        sg_text(OUT, "depth under the GL_NONE quad: %08x\n", z);
    }

    /* The aliases of the one colour buffer draw into it and read from it. */
    for (i = 0; i < sizeof aliases / sizeof aliases[0]; i++) {
        unsigned char px[8];
        char n[64];
        glDrawBuffer(GL_FRONT);
        glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDrawBuffer(aliases[i]);
        glClearColor(0.1f * i, 0.9f, 0.2f, 1.0f);
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, 0, 16, 32);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
        glColor3f(1, 0.2f * i, 0);
        sg_quad(8, 8, 24, 24, 0.0f);
        glReadBuffer(aliases[i]);
        glReadPixels(7, 12, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        sg_text(OUT, "alias 0x%x: err 0x%x read %d %d %d %d / %d %d %d %d\n", aliases[i], glGetError(), px[0], px[1],
                px[2], px[3], px[4], px[5], px[6], px[7]);
        glReadBuffer(GL_FRONT);
        snprintf(n, sizeof n, "alias_%x", aliases[i]);
        sg_snapshot(n, W, H);
    }
    glDrawBuffer(GL_FRONT);

    /* Reading with GL_NONE: colour fails (untouched), depth and stencil work, GL_LOAD loads nothing. */
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClearStencil(7);
    glClearAccum(0.5f, 0.5f, 0.5f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
    glReadBuffer(GL_NONE);
    {
        unsigned char px[4] = {1, 2, 3, 4}, st = 0;
        GLuint z = 1;
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        sg_text(OUT, "GL_NONE read colour: err 0x%x, %d %d %d %d\n", glGetError(), px[0], px[1], px[2], px[3]);
        glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
        sg_text(OUT, "GL_NONE read depth: err 0x%x, %08x\n", glGetError(), z);
        glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &st);
        sg_text(OUT, "GL_NONE read stencil: err 0x%x, %d\n", glGetError(), st);
        glAccum(GL_LOAD, 1.0f);
        glAccum(GL_ACCUM, 1.0f);
        sg_err(OUT, "GL_NONE glAccum(GL_LOAD), glAccum(GL_ACCUM)");
    }
    glReadBuffer(GL_FRONT);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_RETURN, 1.0f); /* the accumulation buffer still holds the clear value */
    sg_snapshot("accum_after_none_load", W, H);
    glDrawBuffer(GL_NONE);
    glAccum(GL_LOAD, 0.0f);
    glAccum(GL_RETURN, 1.0f);
    sg_err(OUT, "glAccum(GL_RETURN) with GL_NONE");
    glDrawBuffer(GL_FRONT);
    sg_snapshot("accum_return_none", W, H);

    /* The groups: the draw buffer in GL_COLOR_BUFFER_BIT, the read buffer in GL_PIXEL_MODE_BIT. */
    glDrawBuffer(GL_NONE);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glDrawBuffer(GL_BACK);
    glPopAttrib();
    geti("GL_DRAW_BUFFER after pop", GL_DRAW_BUFFER);
    glReadBuffer(GL_LEFT);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glReadBuffer(GL_NONE);
    glPopAttrib();
    geti("GL_READ_BUFFER after pop", GL_READ_BUFFER);
    glReadBuffer(GL_BACK);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glReadBuffer(GL_FRONT);
    glPopAttrib();
    geti("GL_READ_BUFFER after a COLOR_BUFFER_BIT pop", GL_READ_BUFFER);

    /* Display lists record glDrawBuffer and glReadBuffer, and an invalid name errs when the list runs. */
    {
        GLuint l = glGenLists(1);
        glNewList(l, GL_COMPILE);
        glDrawBuffer(GL_FRONT_LEFT);
        glReadBuffer(GL_FRONT_AND_BACK);
        glDrawBuffer(0x1234);
        glEndList();
        sg_err(OUT, "compiling");
        geti("GL_DRAW_BUFFER after compiling", GL_DRAW_BUFFER);
        glCallList(l);
        sg_err(OUT, "glCallList");
        geti("GL_DRAW_BUFFER after glCallList", GL_DRAW_BUFFER);
        geti("GL_READ_BUFFER after glCallList", GL_READ_BUFFER);
        glNewList(l, GL_COMPILE);
        glDrawBuffer(GL_AUX1);
        glEndList();
        glCallList(l);
        sg_err(OUT, "glCallList of glDrawBuffer(GL_AUX1)");
    }

    /* Colour index state in an RGBA context. */
    geti("GL_INDEX_CLEAR_VALUE", GL_INDEX_CLEAR_VALUE);
    geti("GL_INDEX_WRITEMASK", GL_INDEX_WRITEMASK);
    glClearIndex(3.7f);
    geti("glClearIndex(3.7)", GL_INDEX_CLEAR_VALUE);
    glClearIndex(-2.5f);
    geti("glClearIndex(-2.5)", GL_INDEX_CLEAR_VALUE);
    glIndexMask(0x1234);
    geti("glIndexMask(0x1234)", GL_INDEX_WRITEMASK);
    glClearIndex(1.5f);
    glIndexMask(5);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glClearIndex(0);
    glIndexMask(0);
    glPopAttrib();
    geti("GL_INDEX_CLEAR_VALUE after pop", GL_INDEX_CLEAR_VALUE);
    geti("GL_INDEX_WRITEMASK after pop", GL_INDEX_WRITEMASK);
    glDrawBuffer(GL_FRONT);
    glClearColor(0.6f, 0.1f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    sg_snapshot("index_state_no_effect", W, H);
    sg_err(OUT, "end");
    return 0;
}
