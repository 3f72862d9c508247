/* attrib_stack: the server and client attribute stacks. GL_ATTRIB_STACK_DEPTH, GL_MAX_ATTRIB_STACK_DEPTH,
 * GL_CLIENT_ATTRIB_STACK_DEPTH and GL_MAX_CLIENT_ATTRIB_STACK_DEPTH (all four query types); pushes up to the maximum
 * (each with its own point size) and one more (GL_STACK_OVERFLOW, nothing pushed, state unchanged), pops back in
 * order and one more (GL_STACK_UNDERFLOW, state unchanged); glPushAttrib(0) pushes an entry that restores nothing;
 * glPushAttrib, glPopAttrib, glPushClientAttrib and glPopClientAttrib between glBegin and glEnd; glPushClientAttrib
 * with GL_CLIENT_PIXEL_STORE_BIT and GL_CLIENT_ALL_ATTRIB_BITS restoring every pack and unpack parameter (and not
 * server state), server pushes not saving pixel-store state, client stack overflow and underflow. A glReadPixels
 * through the restored pack parameters shows they are live.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "stack"

static void depths(const char *label)
{
    GLint d = -777, c = -777;
    glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &d);
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &c);
    sg_text(OUT, "%s: attrib depth %d, client attrib depth %d\n", label, (int)d, (int)c);
}

static void all4(const char *label, GLenum pname)
{
    GLboolean b = 77;
    GLint i = -777;
    GLfloat f = -777.0f;
    GLdouble d = -777.0;
    glGetBooleanv(pname, &b);
    glGetIntegerv(pname, &i);
    glGetFloatv(pname, &f);
    glGetDoublev(pname, &d);
    sg_text(OUT, "%s: boolean %d integer %d float %.9g double %.9g\n", label, (int)b, (int)i, (double)f, d);
}

static const GLenum store_names[12] = {
    GL_PACK_ALIGNMENT,   GL_PACK_ROW_LENGTH,   GL_PACK_SKIP_PIXELS,   GL_PACK_SKIP_ROWS,
    GL_PACK_SWAP_BYTES,  GL_PACK_LSB_FIRST,    GL_UNPACK_ALIGNMENT,   GL_UNPACK_ROW_LENGTH,
    GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST,
};

static void store(const char *label)
{
    GLint v[12];
    int i;
    for (i = 0; i < 12; i++) {
        v[i] = -777;
        glGetIntegerv(store_names[i], &v[i]);
    }
    sg_ints(OUT, label, v, 12);
}

/* Sets every pixel-store parameter: variant 0 are the defaults, 1 and 2 are others. */
static void set_store(int k)
{
    static const GLint vals[3][12] = {
        {4, 0, 0, 0, 0, 0, 4, 0, 0, 0, 0, 0},
        {2, 7, 1, 2, 1, 1, 8, 5, 3, 4, 1, 0},
        {1, 3, 2, 1, 0, 1, 2, 9, 0, 6, 0, 1},
    };
    int i;
    for (i = 0; i < 12; i++)
        glPixelStorei(store_names[i], vals[k][i]);
}

int main(int argc, char **argv)
{
    GLint max = -777, cmax = -777, i;
    GLfloat ps;
    GLubyte px[64];
    char l[128];

    sg_init(argc, argv);
    sg_make_context(16, 16);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 16, 0, 16, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    all4("GL_ATTRIB_STACK_DEPTH", GL_ATTRIB_STACK_DEPTH);
    all4("GL_MAX_ATTRIB_STACK_DEPTH", GL_MAX_ATTRIB_STACK_DEPTH);
    all4("GL_CLIENT_ATTRIB_STACK_DEPTH", GL_CLIENT_ATTRIB_STACK_DEPTH);
    all4("GL_MAX_CLIENT_ATTRIB_STACK_DEPTH", GL_MAX_CLIENT_ATTRIB_STACK_DEPTH);
    sg_err(OUT, "queries");
    glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &max);
    glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &cmax);
    if (max < 1 || max > 1000 || cmax < 1 || cmax > 1000)
        sg_fail("implausible stack limits");

    /* ---- server stack: fill it ---- */
    for (i = 0; i < max; i++) {
        glPointSize(1.0f + (GLfloat)i);
        glPushAttrib(GL_POINT_BIT);
        snprintf(l, sizeof l, "push %d with point size %d", (int)i + 1, (int)i + 1);
        sg_err(OUT, l);
    }
    depths("after filling the server stack");
    glPointSize(99.0f);
    glPushAttrib(GL_POINT_BIT | GL_CURRENT_BIT);
    sg_err(OUT, "one more glPushAttrib");
    depths("after the overflow");
    sg_getf(OUT, "point size after the overflow (set before it)", GL_POINT_SIZE, 1);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    sg_err(OUT, "glPushAttrib(GL_ALL_ATTRIB_BITS) on the full stack");
    for (i = max; i > 0; i--) {
        glPopAttrib();
        ps = -777.0f;
        glGetFloatv(GL_POINT_SIZE, &ps);
        sg_text(OUT, "pop %d: point size %.9g, error 0x%04x\n", (int)i, (double)ps, (unsigned)glGetError());
    }
    depths("after emptying the server stack");
    glPointSize(42.0f);
    glPopAttrib();
    sg_err(OUT, "glPopAttrib on the empty stack");
    sg_getf(OUT, "point size after the underflow", GL_POINT_SIZE, 1);
    depths("after the underflow");

    /* ---- glPushAttrib(0): an entry that restores nothing ---- */
    glPointSize(3.0f);
    glPushAttrib(0);
    sg_err(OUT, "glPushAttrib(0)");
    depths("after glPushAttrib(0)");
    glPointSize(5.0f);
    glPopAttrib();
    sg_err(OUT, "glPopAttrib of the empty entry");
    sg_getf(OUT, "point size after it", GL_POINT_SIZE, 1);
    depths("after popping it");

    /* ---- between glBegin and glEnd ---- */
    glPointSize(2.0f);
    glBegin(GL_POINTS);
    glPushAttrib(GL_POINT_BIT);
    glEnd();
    sg_err(OUT, "glPushAttrib inside glBegin/glEnd");
    depths("after it");
    glPushAttrib(GL_POINT_BIT);
    glPointSize(6.0f);
    glBegin(GL_POINTS);
    glPopAttrib();
    glEnd();
    sg_err(OUT, "glPopAttrib inside glBegin/glEnd");
    depths("after it");
    sg_getf(OUT, "point size after it (not popped)", GL_POINT_SIZE, 1);
    glPopAttrib();
    sg_getf(OUT, "point size after popping outside", GL_POINT_SIZE, 1);
    glBegin(GL_POINTS);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glEnd();
    sg_err(OUT, "glPushClientAttrib inside glBegin/glEnd");
    depths("after it");
    glBegin(GL_POINTS);
    glPopClientAttrib();
    glEnd();
    sg_err(OUT, "glPopClientAttrib inside glBegin/glEnd");
    depths("after it");

    /* ---- client stack: pixel store ---- */
    store("pixel store defaults");
    set_store(1);
    store("pixel store set 1");
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    sg_err(OUT, "glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT)");
    depths("after it");
    set_store(2);
    glPointSize(4.0f);
    store("pixel store set 2");
    glPopClientAttrib();
    sg_err(OUT, "glPopClientAttrib");
    store("pixel store after the pop (set 1)");
    sg_getf(OUT, "point size after the client pop (server state: not restored)", GL_POINT_SIZE, 1);
    depths("after it");

    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    sg_err(OUT, "glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS)");
    set_store(0);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    set_store(2);
    depths("two client pushes");
    glPopClientAttrib();
    store("after the inner pop (defaults)");
    glPopClientAttrib();
    store("after the outer pop (set 1)");
    sg_err(OUT, "nested client pushes");

    /* server state does not hold pixel store; client state does not hold server state */
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    set_store(2);
    glPopAttrib();
    store("pixel store after a server push/pop of GL_ALL_ATTRIB_BITS (set 2 kept)");
    glPushClientAttrib(0);
    sg_err(OUT, "glPushClientAttrib(0)");
    set_store(1);
    glPopClientAttrib();
    store("pixel store after a push/pop of client mask 0 (set 1 kept)");
    sg_err(OUT, "mixed stacks");

    /* client overflow and underflow */
    set_store(0);
    for (i = 0; i < cmax; i++) {
        glPixelStorei(GL_UNPACK_ALIGNMENT, (i & 1) ? 2 : 8);
        glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    }
    sg_err(OUT, "filling the client stack");
    depths("after filling the client stack");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    sg_err(OUT, "one more glPushClientAttrib");
    depths("after the client overflow");
    sg_geti(OUT, "unpack alignment after the overflow", GL_UNPACK_ALIGNMENT, 1);
    for (i = cmax; i > 0; i--)
        glPopClientAttrib();
    sg_err(OUT, "emptying the client stack");
    sg_geti(OUT, "unpack alignment after emptying it (the first pushed)", GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glPopClientAttrib();
    sg_err(OUT, "glPopClientAttrib on the empty client stack");
    sg_geti(OUT, "unpack alignment after the underflow", GL_UNPACK_ALIGNMENT, 1);
    depths("at the end");

    /* the restored pack parameters are live: a 3x2 read with row length 5, skip 1 pixel and 1 row, alignment 2 */
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(1.0f);
    glBegin(GL_POINTS); /* one point per pixel centre, each its own colour */
    for (i = 0; i < 16 * 16; i++) {
        glColor3ub((GLubyte)(16 * (i % 16)), (GLubyte)(16 * (i / 16)), 128);
        glVertex2f((GLfloat)(i % 16) + 0.5f, (GLfloat)(i / 16) + 0.5f);
    }
    glEnd();
    glPixelStorei(GL_PACK_ALIGNMENT, 2);
    glPixelStorei(GL_PACK_ROW_LENGTH, 5);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    set_store(0);
    glPopClientAttrib();
    memset(px, 0xEE, sizeof px);
    glReadPixels(5, 6, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "glReadPixels with the restored pack parameters");
    {
        GLint v[64];
        for (i = 0; i < 64; i++)
            v[i] = px[i];
        sg_ints(OUT, "bytes written (0xEE = 238 untouched)", v, 48);
    }
    return 0;
}
