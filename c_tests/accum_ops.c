/* accum_ops: the accumulation buffer in Mesa's arithmetic (signed 16-bit channels, C truncations): glClearAccum
 * and glClear(GL_ACCUM_BUFFER_BIT) inside a scissor box; GL_LOAD, GL_ACCUM, GL_ADD, GL_MULT and GL_RETURN, each
 * inside a scissor box, GL_RETURN under colour masks; values past the 16-bit range (wrapping) and a NaN; a motion
 * blur (eight draws accumulated with weight 1/8) and jittered antialiasing (four subpixel passes, 1/4 each).
 * softgl-test: max-diff=0 coverage=0 */
#include "common.h"
#include <math.h>

#define W 64
#define H 48

static unsigned char *buf;

static void make(int depth, int stencil, int accum)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, accum, NULL);
    if (!c)
        sg_fail("OSMesaCreateContextExt");
    buf = (unsigned char *)calloc(W * H, 4);
    if (!buf || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H))
        sg_fail("OSMesaMakeCurrent");
    sg_ortho_pixels(W, H);
}

/* A smooth-shaded picture covering the buffer: every channel takes many values, alpha too. */
static void picture(float shift)
{
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.1f, 0.3f, 0.9f);
    glVertex2f(0.0f + shift, 0.0f);
    glColor4f(0.2f, 0.9f, 0.05f, 0.4f);
    glVertex2f(W + shift, 3.0f);
    glColor4f(0.5f, 0.3f, 1.0f, 0.1f);
    glVertex2f(W * 0.4f + shift, H);
    glColor4f(0.0f, 0.6f, 0.8f, 1.0f);
    glVertex2f(0.0f + shift, H);
    glColor4f(0.95f, 0.95f, 0.2f, 0.7f);
    glVertex2f(W * 0.3f + shift, H * 0.2f);
    glColor4f(0.1f, 0.2f, 0.6f, 0.3f);
    glVertex2f(W * 0.7f + shift, H * 0.9f);
    glEnd();
}

static void clear_color(float r, float g, float b, float a)
{
    glClearColor(r, g, b, a);
    glClear(GL_COLOR_BUFFER_BIT);
}

int main(int argc, char **argv)
{
    int i;
    sg_init(argc, argv);
    make(24, 0, 16);

    /* Load a picture, then return it at several scales. */
    clear_color(0.2f, 0.2f, 0.2f, 1.0f);
    picture(0.0f);
    glAccum(GL_LOAD, 1.0f);
    clear_color(0, 0, 0, 0);
    glAccum(GL_RETURN, 1.0f);
    sg_snapshot("load_return", W, H);
    glAccum(GL_RETURN, 0.5f);
    sg_snapshot("return_half", W, H);
    glAccum(GL_RETURN, 1.7f);
    sg_snapshot("return_1_7", W, H);

    /* ADD and MULT inside scissor boxes, then RETURN under colour masks and a third box. */
    glAccum(GL_LOAD, 0.8f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(5, 4, 30, 20);
    glAccum(GL_ADD, 0.13f);
    glScissor(20, 10, 40, 30);
    glAccum(GL_MULT, 0.61f);
    glScissor(0, 30, 64, 10);
    glAccum(GL_ADD, -0.4f);
    glDisable(GL_SCISSOR_TEST);
    clear_color(0.1f, 0.5f, 0.9f, 0.5f);
    glAccum(GL_RETURN, 1.0f);
    sg_snapshot("add_mult_scissor", W, H);
    clear_color(0.1f, 0.5f, 0.9f, 0.5f);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glEnable(GL_SCISSOR_TEST);
    glScissor(8, 6, 44, 33);
    glAccum(GL_RETURN, 1.3f);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    sg_snapshot("return_masked", W, H);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
    glAccum(GL_RETURN, 0.6f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    sg_snapshot("return_masked2", W, H);

    /* Clearing the accumulation buffer inside a scissor box, with clamped and negative clear values. */
    glClearAccum(0.3f, -0.2f, 1.5f, 0.75f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glClearAccum(-2.0f, 0.9f, 0.123f, NAN);
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 10, 20, 20);
    glClear(GL_ACCUM_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glAccum(GL_ADD, 0.25f);
    glAccum(GL_RETURN, 1.0f);
    sg_snapshot("clear_scissor", W, H);

    /* Past the 16-bit range: LOAD 3 wraps, ACCUM adds past 1, MULT by a large factor, ADD 2, MULT by NaN. */
    clear_color(0, 0, 0, 0);
    picture(0.0f);
    glAccum(GL_LOAD, 3.0f);
    glAccum(GL_RETURN, 0.25f);
    sg_snapshot("wrap_load", W, H);
    glAccum(GL_LOAD, 0.7f);
    glAccum(GL_ACCUM, 0.7f);
    glAccum(GL_RETURN, 0.5f);
    sg_snapshot("wrap_accum", W, H);
    glAccum(GL_MULT, 37.0f);
    glAccum(GL_RETURN, 1.0f);
    sg_snapshot("wrap_mult", W, H);
    glAccum(GL_ADD, 2.0f);
    glAccum(GL_RETURN, 1.0f);
    sg_snapshot("wrap_add", W, H);
    glAccum(GL_LOAD, 0.5f);
    glAccum(GL_MULT, NAN);
    glAccum(GL_ADD, 0.5f);
    glAccum(GL_RETURN, 1.0f);
    sg_snapshot("nan_mult", W, H);

    /* Motion blur: eight positions, each accumulated with weight 1/8. */
    glClearAccum(0, 0, 0, 0);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < 8; i++) {
        clear_color(0.05f, 0.05f, 0.1f, 1.0f);
        picture(i * 2.5f - 9.0f);
        glAccum(i == 0 ? GL_LOAD : GL_ACCUM, 1.0f / 8.0f);
    }
    glAccum(GL_RETURN, 1.0f);
    sg_snapshot("motion_blur", W, H);

    /* Jittered antialiasing: four subpixel offsets of a rotated square, 1/4 each, with a depth test. */
    {
        static const float jit[4][2] = {{0.375f, 0.25f}, {0.125f, 0.75f}, {0.875f, 0.25f}, {0.625f, 0.75f}};
        glEnable(GL_DEPTH_TEST);
        glClear(GL_ACCUM_BUFFER_BIT);
        for (i = 0; i < 4; i++) {
            glClearColor(1, 1, 1, 1);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            glPushMatrix();
            glTranslatef(jit[i][0] - 0.5f, jit[i][1] - 0.5f, 0.0f);
            glTranslatef(W / 2.0f, H / 2.0f, 0.0f);
            glRotatef(23.0f, 0, 0, 1);
            glColor3f(0.1f, 0.2f, 0.7f);
            glBegin(GL_QUADS);
            glVertex3f(-15, -15, 0.5f);
            glVertex3f(15, -15, 0.5f);
            glVertex3f(15, 15, 0.5f);
            glVertex3f(-15, 15, 0.5f);
            glEnd();
            glColor3f(0.9f, 0.3f, 0.1f);
            glBegin(GL_TRIANGLES);
            glVertex3f(-25, -5, 0.0f);
            glVertex3f(25, -12, 0.0f);
            glVertex3f(0, 20, 0.9f);
            glEnd();
            glPopMatrix();
            glAccum(GL_ACCUM, 0.25f);
        }
        glAccum(GL_RETURN, 1.0f);
        glDisable(GL_DEPTH_TEST);
        sg_snapshot("jitter_aa", W, H);
    }

    /* Display lists record glAccum and glClearAccum; executing them gives the same picture. */
    {
        GLuint l = glGenLists(1);
        glNewList(l, GL_COMPILE);
        glClearAccum(0.1f, 0.2f, 0.3f, 0.4f);
        glClear(GL_ACCUM_BUFFER_BIT);
        glAccum(GL_ACCUM, 0.5f);
        glAccum(GL_MULT, 1.5f);
        glAccum(GL_RETURN, 1.0f);
        glEndList();
        clear_color(0, 0, 0, 0);
        picture(3.0f);
        sg_snapshot("list_before", W, H); /* nothing of the list ran at compile time */
        glCallList(l);
        sg_snapshot("list_after", W, H);
    }
    sg_err("errors", "after all");
    return 0;
}
