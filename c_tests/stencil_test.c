/* stencil_test: the stencil test (GL 1.5 §4.1.5) on fragments: every comparison against a striped stencil buffer
 * with a reference and a value mask, every op as the fail, depth-fail and depth-pass op (GL_INCR/GL_DECR
 * saturating, the _WRAP ops wrapping, GL_INVERT, GL_REPLACE) under a write mask, repeated so that saturation and
 * wrapping show, the ops with the depth test off, colour writes off (glColorMask) and glDrawBuffer(GL_NONE) while
 * the stencil is written, lines and points, GL_NEVER depth with stencil ops, and two programs in the style of the
 * OpenGL Programming Guide: an outline drawn where a stencilled object is not, and a mirror (a floor written to
 * the stencil, the reflected object drawn only where it is). Each colour image and the stencil buffer (read with
 * glReadPixels(GL_STENCIL_INDEX), written as grey) are compared with OSMesa.
 * softgl-test: max-diff=0 coverage=0 */
#include "common.h"

#define W 48
#define H 32

static unsigned char buf[W * H * 4];

/* Writes the stencil buffer as a grey image NAME_s. */
static void stencil_image(const char *name)
{
    unsigned char s[W * H], rgba[W * H * 4];
    char n[64];
    int i;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    for (i = 0; i < W * H; i++) {
        rgba[4 * i] = rgba[4 * i + 1] = rgba[4 * i + 2] = s[i];
        rgba[4 * i + 3] = 255;
    }
    snprintf(n, sizeof n, "%s_s", name);
    sg_write_image_ex(n, W, H, rgba, 0, 0);
}

/* Stencil columns of 6 pixels with the values 0, 1, 0x0F, 0x70, 0x80, 0xF0, 0xFE, 0xFF, written by drawing with
 * GL_REPLACE (colour writes off). */
static const int column_values[8] = {0, 1, 0x0F, 0x70, 0x80, 0xF0, 0xFE, 0xFF};

static void stripes(void)
{
    int c;
    GLboolean depth = glIsEnabled(GL_DEPTH_TEST);
    glDisable(GL_DEPTH_TEST);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilMask(0xFF);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    for (c = 0; c < 8; c++) {
        glStencilFunc(GL_ALWAYS, column_values[c], 0xFF);
        sg_quad((float)(6 * c), 0.0f, (float)(6 * c + 6), (float)H, 0.0f);
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    if (depth)
        glEnable(GL_DEPTH_TEST);
}

static void funcs(void)
{
    static const GLenum f[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    static const char *names[8] = {"never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always"};
    int i;
    for (i = 0; i < 8; i++) {
        char n[64];
        stripes();
        /* Top half: reference 0x70, all bits; bottom half: reference 0x7F under the value mask 0xF0. */
        glStencilFunc(f[i], 0x70, 0xFF);
        glColor3f(1.0f, 0.5f, 0.25f);
        sg_quad(0.0f, 16.0f, (float)W, (float)H, 0.0f);
        glStencilFunc(f[i], 0x7F, 0xF0);
        glColor3f(0.25f, 0.75f, 1.0f);
        sg_quad(0.0f, 0.0f, (float)W, 16.0f, 0.0f);
        snprintf(n, sizeof n, "func_%s", names[i]);
        sg_snapshot(n, W, H);
    }
    /* A reference beyond 255 is clamped; a negative one is 0. */
    stripes();
    glStencilFunc(GL_EQUAL, 300, 0xFF);
    glColor3f(0.0f, 1.0f, 0.0f);
    sg_quad(0.0f, 16.0f, (float)W, (float)H, 0.0f);
    glStencilFunc(GL_EQUAL, -5, 0xFF);
    glColor3f(1.0f, 0.0f, 1.0f);
    sg_quad(0.0f, 0.0f, (float)W, 16.0f, 0.0f);
    sg_snapshot("func_clamped_ref", W, H);
}

static const GLenum ops[8] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP};
static const char *op_names[8] = {"keep", "zero", "replace", "incr", "decr", "invert", "incr_wrap", "decr_wrap"};

/* Each op as the fail op (top band: GL_NEVER), the depth-fail op (middle: a nearer quad is already there) and the
 * depth-pass op (bottom), twice, then once more under the write mask 0x3C. */
static void op_tests(void)
{
    int i, pass;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    for (i = 0; i < 8; i++) {
        char n[64];
        stripes();
        /* The middle band's nearer quad (stencil untouched: KEEP; eye z 0.5 is window depth 0.25). */
        glStencilFunc(GL_ALWAYS, 0, 0xFF);
        glColor3f(0.2f, 0.2f, 0.2f);
        sg_quad(0.0f, 11.0f, (float)W, 21.0f, 0.5f);
        for (pass = 0; pass < 3; pass++) {
            glStencilMask(pass == 2 ? 0x3C : 0xFF);
            glColor3f(0.3f * (float)pass, 0.9f, 0.5f);
            glStencilOp(ops[i], GL_KEEP, GL_KEEP);
            glStencilFunc(GL_NEVER, 0x5A, 0xFF);
            sg_quad(0.0f, 21.0f, (float)W, (float)H, 0.0f);
            glStencilOp(GL_KEEP, ops[i], GL_KEEP);
            glStencilFunc(GL_ALWAYS, 0x5A, 0xFF);
            sg_quad(0.0f, 11.0f, (float)W, 21.0f, 0.0f);
            glStencilOp(GL_KEEP, GL_KEEP, ops[i]);
            sg_quad(0.0f, 0.0f, (float)W, 11.0f, 0.1f * (float)pass);
        }
        glStencilMask(0xFF);
        snprintf(n, sizeof n, "op_%s", op_names[i]);
        sg_snapshot(n, W, H);
        stencil_image(n);
    }
    /* With the depth test off every surviving fragment takes the depth-pass op. */
    glDisable(GL_DEPTH_TEST);
    stripes();
    glStencilFunc(GL_GEQUAL, 0x70, 0xFF);
    glStencilOp(GL_INVERT, GL_ZERO, GL_INCR);
    glColor3f(1.0f, 1.0f, 0.0f);
    sg_quad(3.0f, 3.0f, 45.0f, 29.0f, 0.7f);
    sg_snapshot("no_depth", W, H);
    stencil_image("no_depth");
    /* GL_NEVER as the depth function: the fragments passing the stencil test take the depth-fail op. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_NEVER);
    stripes();
    glStencilFunc(GL_LESS, 0x70, 0xFF);
    glStencilOp(GL_ZERO, GL_REPLACE, GL_INVERT);
    sg_quad(3.0f, 3.0f, 45.0f, 29.0f, 0.0f);
    sg_snapshot("depth_never", W, H);
    stencil_image("depth_never");
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
}

/* Stencil written while colour writes are off, or with no draw buffer; then lines and points through the test. */
static void masks_lines_points(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
    glColor3f(1.0f, 1.0f, 1.0f);
    sg_quad(4.0f, 4.0f, 20.0f, 28.0f, 0.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDrawBuffer(GL_NONE);
    glStencilFunc(GL_ALWAYS, 2, 0xFF);
    sg_quad(24.0f, 4.0f, 44.0f, 28.0f, 0.0f);
    glDrawBuffer(GL_FRONT);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glStencilFunc(GL_NOTEQUAL, 0, 0xFF);
    glColor3f(1.0f, 0.2f, 0.2f);
    glBegin(GL_LINES);
    for (i = 0; i < 8; i++) {
        glVertex2f(0.5f, 1.5f + 3.7f * (float)i);
        glVertex2f(47.5f, 3.5f + 3.1f * (float)i);
    }
    glEnd();
    glPointSize(3.0f);
    glStencilFunc(GL_EQUAL, 2, 0xFF);
    glColor3f(0.2f, 0.2f, 1.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 12; i++)
        glVertex2f(2.5f + 4.0f * (float)i, 16.5f + (float)(i % 3) * 3.0f);
    glEnd();
    glPointSize(1.0f);
    sg_snapshot("lines_points", W, H);
    stencil_image("lines_points");
}

static void disc(float cx, float cy, float r, float z)
{
    int i;
    glBegin(GL_TRIANGLE_FAN);
    glVertex3f(cx, cy, z);
    for (i = 0; i <= 24; i++) {
        float a = 6.2831853f * (float)i / 24.0f;
        glVertex3f(cx + r * cosf(a), cy + r * sinf(a), z);
    }
    glEnd();
}

/* An outline: the object writes 1, a larger copy is drawn where the stencil is not 1. Then a mirror: the floor
 * writes 1, the reflected (flipped) object is drawn only there, dimmed, then the floor blended over nothing
 * (plain), then the object itself, depth-tested. */
static void programs(void)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColor3f(0.9f, 0.6f, 0.2f);
    disc(24.0f, 16.0f, 9.3f, 0.0f);
    glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(1.0f, 1.0f, 1.0f);
    disc(24.0f, 16.0f, 11.1f, 0.0f);
    sg_snapshot("outline", W, H);
    stencil_image("outline");

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    /* The mirror (a band in the lower part) into the stencil only. */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    sg_quad(6.0f, 2.0f, 42.0f, 13.0f, 0.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    /* The reflection, only inside the mirror. */
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glPushMatrix();
    glTranslatef(0.0f, 26.0f, 0.0f);
    glScalef(1.0f, -1.0f, 1.0f);
    glColor3f(0.35f, 0.25f, 0.5f);
    disc(24.0f, 20.0f, 7.7f, -0.2f);
    glPopMatrix();
    /* The object above, everywhere. */
    glDisable(GL_STENCIL_TEST);
    glColor3f(0.7f, 0.5f, 1.0f);
    disc(24.0f, 20.0f, 7.7f, -0.2f);
    glDisable(GL_DEPTH_TEST);
    sg_snapshot("mirror", W, H);
    stencil_image("mirror");
}

int main(int argc, char **argv)
{
    OSMesaContext ctx;
    sg_init(argc, argv);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        sg_fail("context");
    sg_ortho_pixels(W, H);
    funcs();
    op_tests();
    masks_lines_points();
    programs();
    if (glGetError() != GL_NO_ERROR)
        sg_fail("GL error");
    OSMesaDestroyContext(ctx);
    return 0;
}
