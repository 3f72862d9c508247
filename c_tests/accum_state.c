/* accum_state: the accumulation buffer's sizes and state: GL_ACCUM_*_BITS for each OSMesaCreateContextExt and
 * OSMesaCreateContextAttribs request, GL_ACCUM_CLEAR_VALUE through every glGet after clamped and NaN values,
 * glPushAttrib(GL_ACCUM_BUFFER_BIT), the errors of glAccum (a bad op before a missing buffer, no accumulation
 * buffer, inside glBegin/glEnd), glClear(GL_ACCUM_BUFFER_BIT) without a buffer, and a compiled bad op raised when
 * its list runs.
 * softgl-test: max-diff=0 coverage=0 */
#include "common.h"
#include <math.h>

#define OUT "accum"

static unsigned char buf[8 * 8 * 4];

static void clear_value(const char *label)
{
    GLfloat f[4] = {-777, -777, -777, -777};
    GLint v[4] = {-777, -777, -777, -777};
    GLboolean b[4] = {7, 7, 7, 7};
    GLdouble d[4] = {-777, -777, -777, -777};
    glGetFloatv(GL_ACCUM_CLEAR_VALUE, f);
    glGetIntegerv(GL_ACCUM_CLEAR_VALUE, v);
    glGetBooleanv(GL_ACCUM_CLEAR_VALUE, b);
    glGetDoublev(GL_ACCUM_CLEAR_VALUE, d);
    sg_text(OUT, "%s: f %.9g %.9g %.9g %.9g i %d %d %d %d b %d %d %d %d d %.9g %.9g %.9g %.9g\n", label, f[0], f[1],
            f[2], f[3], v[0], v[1], v[2], v[3], b[0], b[1], b[2], b[3], d[0], d[1], d[2], d[3]);
}

static void bits(const char *label)
{
    GLint v[4] = {-7, -7, -7, -7};
    glGetIntegerv(GL_ACCUM_RED_BITS, v);
    glGetIntegerv(GL_ACCUM_GREEN_BITS, v + 1);
    glGetIntegerv(GL_ACCUM_BLUE_BITS, v + 2);
    glGetIntegerv(GL_ACCUM_ALPHA_BITS, v + 3);
    sg_text(OUT, "%s: accum bits %d %d %d %d\n", label, v[0], v[1], v[2], v[3]);
}

int main(int argc, char **argv)
{
    static const int requests[] = {0, 1, 8, 16, 32, 64, 65, 1000};
    OSMesaContext c;
    unsigned i;
    sg_init(argc, argv);
    for (i = 0; i < sizeof requests / sizeof requests[0]; i++) {
        char n[64];
        c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, requests[i], NULL);
        if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 8, 8))
            sg_fail("context");
        snprintf(n, sizeof n, "Ext accum %d", requests[i]);
        bits(n);
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(c);
    }
    sg_text(OUT, "Ext accum -1: %s\n", OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, -1, NULL) ? "non-NULL" : "NULL");
    {
        int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_ACCUM_BITS, 16, 0};
        int none[] = {OSMESA_FORMAT, OSMESA_RGBA, 0};
        c = OSMesaCreateContextAttribs(attribs, NULL);
        OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 8, 8);
        bits("Attribs accum 16");
        sg_geti(OUT, "Attribs accum 16: GL_DEPTH_BITS, GL_STENCIL_BITS", GL_DEPTH_BITS, 1);
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(c);
        c = OSMesaCreateContextAttribs(none, NULL);
        OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 8, 8);
        bits("Attribs default");
        sg_geti(OUT, "Attribs default: GL_DEPTH_BITS", GL_DEPTH_BITS, 1);
        sg_geti(OUT, "Attribs default: GL_STENCIL_BITS", GL_STENCIL_BITS, 1);
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(c);
        c = OSMesaCreateContext(OSMESA_RGBA, NULL);
        OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 8, 8);
        bits("OSMesaCreateContext");
    }

    /* Without an accumulation buffer. */
    clear_value("default");
    glAccum(GL_LOAD, 1.0f);
    sg_err(OUT, "glAccum without a buffer");
    glAccum(0x1234, 1.0f);
    sg_err(OUT, "glAccum(bad op) without a buffer");
    glClearAccum(0.5f, 0.5f, 0.5f, 0.5f);
    glClear(GL_ACCUM_BUFFER_BIT);
    sg_err(OUT, "glClear(GL_ACCUM_BUFFER_BIT) without a buffer");
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);

    c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 8, 8);
    clear_value("default");
    glClearAccum(2.0f, -3.0f, 0.5f, NAN);
    clear_value("2 -3 0.5 nan");
    glClearAccum(0.25f, -0.25f, INFINITY, -INFINITY);
    clear_value("0.25 -0.25 inf -inf");
    glClearAccum(1e-9f, -0.999f, 0.333f, -0.0f);
    clear_value("small");
    {
        static const GLenum ops[] = {GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD, 0x0105, 0x0100 - 1, 0, GL_ONE};
        for (i = 0; i < sizeof ops / sizeof ops[0]; i++) {
            char n[64];
            glAccum(ops[i], 0.5f);
            snprintf(n, sizeof n, "glAccum(0x%x)", ops[i]);
            sg_err(OUT, n);
        }
    }
    glAccum(GL_ADD, NAN);
    glAccum(GL_MULT, INFINITY);
    glAccum(GL_LOAD, -1e30f);
    sg_err(OUT, "glAccum with NaN, inf, -1e30");
    glBegin(GL_POINTS);
    glAccum(GL_LOAD, 1.0f);
    glClearAccum(1, 1, 1, 1);
    glEnd();
    sg_err(OUT, "inside glBegin/glEnd");
    clear_value("after glBegin/glEnd");
    glClearAccum(0.5f, 0.5f, 0.5f, 0.5f);
    glPushAttrib(GL_ACCUM_BUFFER_BIT);
    glClearAccum(0, 0, 0, 0);
    glPopAttrib();
    clear_value("after pop ACCUM_BUFFER_BIT");
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glClearAccum(0.1f, 0.2f, 0.3f, 0.4f);
    glPopAttrib();
    clear_value("after pop COLOR_BUFFER_BIT");
    {
        GLuint l = glGenLists(1);
        glNewList(l, GL_COMPILE);
        glClearAccum(-0.5f, 0.75f, 0, 1);
        glAccum(0x1234, 1.0f);
        glEndList();
        sg_err(OUT, "compiling");
        clear_value("after compiling");
        glCallList(l);
        sg_err(OUT, "glCallList");
        clear_value("after glCallList");
    }
    return 0;
}
