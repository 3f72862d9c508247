/* query_occlusion: GL_SAMPLES_PASSED counts of partly hidden objects, printed to the text output: a triangle
 * fan behind, across and in front of a depth-tested wall; a stencil mask; the scissor; culled and clipped
 * triangles; lines and points; the alpha test; colour and depth writes off (the usual occlusion pass); several
 * queries in a row, one result read late; GL_ANY_SAMPLES_PASSED; queries in a display list. The image of the
 * whole scene is compared as well.
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <math.h>

#ifndef GL_ANY_SAMPLES_PASSED
#define GL_ANY_SAMPLES_PASSED 0x8C2F
#endif

#define W 96
#define H 80

static GLuint next_id = 1;

/* Starts a query on a fresh name. */
static GLuint begin(void)
{
    GLuint id = next_id++;
    glBeginQuery(GL_SAMPLES_PASSED, id);
    return id;
}

/* Ends the query and prints its result. */
static void report(const char *label, GLuint id)
{
    GLuint r = 12345;
    GLint avail = -1;
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectuiv(id, GL_QUERY_RESULT, &r);
    glGetQueryObjectiv(id, GL_QUERY_RESULT_AVAILABLE, &avail);
    sg_text("counts", "%s: %u available %d error 0x%x\n", label, r, avail, glGetError());
}

static void fan(GLfloat cx, GLfloat cy, GLfloat r, GLfloat z, int n)
{
    int i;
    glBegin(GL_TRIANGLE_FAN);
    glVertex3f(cx, cy, z);
    for (i = 0; i <= n; i++) {
        double a = 6.283185307179586 * i / n;
        glVertex3f(cx + r * (GLfloat)cos(a), cy + r * (GLfloat)sin(a), z);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    OSMesaContext ctx;
    unsigned char *buf = calloc(W * H, 4);
    GLuint id, ids[3], list;
    GLuint r;
    int i;

    sg_init(argc, argv);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        sg_fail("context");
    sg_ortho_pixels(W, H);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    /* Nothing drawn. */
    id = begin();
    report("empty", id);

    /* The wall: a quad at depth 0 (window 0.5) over the middle, counted itself. */
    id = begin();
    glColor3f(0.6f, 0.6f, 0.6f);
    sg_quad(30.3f, 10.7f, 70.6f, 69.2f, 0.0f);
    report("wall", id);

    /* Fans behind (hidden where the wall is), at and in front of the wall. */
    id = begin();
    glColor3f(1.0f, 0.0f, 0.0f);
    fan(28.4f, 40.1f, 17.3f, -0.5f, 29);
    report("fan behind", id);
    id = begin();
    glColor3f(0.0f, 1.0f, 0.0f);
    fan(50.2f, 25.6f, 9.7f, 0.0f, 17);
    report("fan at the wall, LESS", id);
    glDepthFunc(GL_LEQUAL);
    id = begin();
    fan(50.2f, 25.6f, 9.7f, 0.0f, 17);
    report("fan at the wall, LEQUAL", id);
    glDepthFunc(GL_LESS);
    id = begin();
    glColor3f(0.0f, 0.0f, 1.0f);
    fan(72.9f, 55.3f, 13.1f, 0.5f, 23);
    report("fan in front", id);

    /* A sloped quad crossing the wall's depth. */
    id = begin();
    glColor3f(1.0f, 1.0f, 0.0f);
    glBegin(GL_QUADS);
    glVertex3f(5.5f, 62.0f, -0.9f);
    glVertex3f(90.5f, 62.0f, 0.9f);
    glVertex3f(90.5f, 75.5f, 0.9f);
    glVertex3f(5.5f, 75.5f, -0.9f);
    glEnd();
    report("sloped quad", id);

    /* The occlusion pass: colour and depth writes off, the count is the same and nothing changes. */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    id = begin();
    fan(28.4f, 40.1f, 17.3f, -0.2f, 29);
    report("masked fan behind", id);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);

    /* The stencil test: a stencil mask of a small quad, then a big quad drawn where the stencil is (not) 1. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glDisable(GL_DEPTH_TEST);
    id = begin();
    glColor3f(0.3f, 0.0f, 0.3f);
    sg_quad(3.2f, 3.7f, 21.9f, 30.1f, 0.9f);
    report("stencil mask", id);
    glEnable(GL_DEPTH_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    id = begin();
    glColor3f(1.0f, 0.5f, 0.0f);
    sg_quad(1.0f, 1.0f, 40.0f, 20.0f, 0.95f);
    report("stencil EQUAL", id);
    glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
    id = begin();
    sg_quad(1.0f, 1.0f, 40.0f, 20.0f, 0.95f);
    report("stencil NOTEQUAL (depth: behind itself)", id);
    glDisable(GL_STENCIL_TEST);

    /* The scissor. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 12, 23, 17);
    id = begin();
    glColor3f(0.0f, 1.0f, 1.0f);
    sg_quad(0.0f, 0.0f, 96.0f, 80.0f, 0.99f);
    report("scissored", id);
    glDisable(GL_SCISSOR_TEST);

    /* Culled: a clockwise quad with back faces culled counts nothing; the counter-clockwise one counts. */
    glEnable(GL_CULL_FACE);
    id = begin();
    sg_quad(80.0f, 10.0f, 60.0f, 30.0f, 0.99f);
    report("culled", id);
    id = begin();
    sg_quad(60.0f, 10.0f, 80.0f, 30.0f, 0.99f);
    report("not culled", id);
    glDisable(GL_CULL_FACE);

    /* Clipped: outside the window, partly outside, behind the far plane. */
    id = begin();
    sg_quad(100.0f, 10.0f, 140.0f, 30.0f, 0.0f);
    report("outside", id);
    id = begin();
    sg_quad(85.5f, -20.0f, 130.0f, 8.25f, 0.99f);
    report("partly outside", id);
    id = begin();
    sg_quad(40.0f, 40.0f, 50.0f, 50.0f, -2.0f);
    report("beyond far", id);

    /* Lines and points. */
    glDisable(GL_DEPTH_TEST);
    id = begin();
    glBegin(GL_LINES);
    glVertex2f(2.5f, 77.5f);
    glVertex2f(93.1f, 66.2f);
    glVertex2f(10.2f, 2.2f);
    glVertex2f(10.2f, 60.7f);
    glEnd();
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 10; i++)
        glVertex2f(5.3f + 9.1f * i, 35.6f);
    glEnd();
    glPointSize(1.0f);
    report("lines and points", id);

    /* The alpha test discards before counting. */
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    id = begin();
    glBegin(GL_QUADS);
    glColor4f(1, 1, 1, 0.0f);
    glVertex2f(10.0f, 5.0f);
    glColor4f(1, 1, 1, 1.0f);
    glVertex2f(90.0f, 5.0f);
    glVertex2f(90.0f, 15.0f);
    glColor4f(1, 1, 1, 0.0f);
    glVertex2f(10.0f, 15.0f);
    glEnd();
    report("alpha test", id);
    glDisable(GL_ALPHA_TEST);
    glEnable(GL_DEPTH_TEST);

    /* Several queries, the results read after all of them, in reverse order. */
    glGenQueries(3, ids);
    for (i = 0; i < 3; i++) {
        glBeginQuery(GL_SAMPLES_PASSED, ids[i]);
        glColor3f(0.2f * i, 0.9f, 0.4f);
        fan(20.0f + 25.0f * i, 50.0f, 6.0f + 3.0f * i, 0.2f - 0.4f * i, 13 + i);
        glEndQuery(GL_SAMPLES_PASSED);
    }
    for (i = 2; i >= 0; i--) {
        r = 0;
        glGetQueryObjectuiv(ids[i], GL_QUERY_RESULT, &r);
        sg_text("counts", "batch %d: %u\n", i, r);
    }

    /* Reused: the second begin restarts the count. */
    glBeginQuery(GL_SAMPLES_PASSED, ids[0]);
    sg_quad(1.0f, 1.0f, 5.0f, 5.0f, 0.999f);
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectuiv(ids[0], GL_QUERY_RESULT, &r);
    sg_text("counts", "reused: %u\n", r);

    /* GL_ANY_SAMPLES_PASSED: 1 when any passes, 0 when none does. */
    glBeginQuery(GL_ANY_SAMPLES_PASSED, 500);
    sg_quad(40.0f, 40.0f, 44.0f, 44.0f, -0.9f);
    glEndQuery(GL_ANY_SAMPLES_PASSED);
    glGetQueryObjectuiv(500, GL_QUERY_RESULT, &r);
    sg_text("counts", "any hidden: %u\n", r);
    glBeginQuery(GL_ANY_SAMPLES_PASSED, 500);
    sg_quad(40.0f, 40.0f, 44.0f, 44.0f, 0.9f);
    glEndQuery(GL_ANY_SAMPLES_PASSED);
    glGetQueryObjectuiv(500, GL_QUERY_RESULT, &r);
    sg_text("counts", "any visible: %u\n", r);

    /* Pixel rectangles: glDrawPixels' and glBitmap's fragments are counted too (behind and in front of the wall). */
    {
        static unsigned char img[12 * 9 * 4], bits[4 * 12];
        for (i = 0; i < (int)sizeof img; i++)
            img[i] = (unsigned char)(i * 29);
        for (i = 0; i < (int)sizeof bits; i++)
            bits[i] = (unsigned char)(0x5A ^ (i * 37));
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        id = begin();
        glRasterPos3f(78.5f, 44.5f, 0.0f);
        glDrawPixels(12, 9, GL_RGBA, GL_UNSIGNED_BYTE, img);
        report("glDrawPixels partly behind a fan", id);
        id = begin();
        glRasterPos3f(60.5f, 5.5f, 0.5f);
        glBitmap(32, 12, 0, 0, 0, 0, bits);
        report("glBitmap", id);
    }

    /* In a display list: glBeginQuery and glEndQuery are recorded and run with the list. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBeginQuery(GL_SAMPLES_PASSED, 600);
    sg_quad(85.0f, 35.0f, 95.0f, 60.0f, 0.95f);
    glEndQuery(GL_SAMPLES_PASSED);
    glEndList();
    sg_text("counts", "list compiled: is query %d, error 0x%x\n", glIsQuery(600), glGetError());
    glCallList(list);
    r = 0;
    glGetQueryObjectuiv(600, GL_QUERY_RESULT, &r);
    sg_text("counts", "list: %u, error 0x%x\n", r, glGetError());

    sg_snapshot("scene", W, H);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
