/* extreme_matrices: matrix stacks driven to overflow and underflow, and matrix commands with non-finite or
 * degenerate arguments.
 * Stacks: on each of MODELVIEW (32), PROJECTION (32) and TEXTURE (10), 40 pushes (each after a distinct
 * glTranslatef, so that the top shows which level it is) and 45 pops, with glGetError and the stack depth after
 * every call: the pushes past the limit give STACK_OVERFLOW and leave the top as it was, the pops past the bottom
 * give STACK_UNDERFLOW and leave depth 1 with the bottom matrix. The first error sticks across many failing calls
 * and across stacks; push/pop inside glBegin/glEnd give INVALID_OPERATION, change nothing, and the triangle goes on.
 * An image is drawn with the top matrix after the overflow and after the underflow.
 * Non-finite arguments on a fresh modelview stack, whose matrices are all affine so far: glTranslatef, glScalef and
 * glRotatef with inf and NaN, huge angles, tiny (< 1e-4, a no-op), zero, huge and infinite axes. Mesa multiplies
 * affine matrices with a 3x4 product that keeps the bottom row (0, 0, 0, 1) exactly, so inf * 0 gives no NaN
 * there; after a glMultMatrixf (whose matrix Mesa treats as general from then on, even after glLoadIdentity) the
 * full 4x4 product spreads NaN into the bottom row as well. Both are printed.
 * Mesa's matrix-type bookkeeping, which decides between the two products, observed (identical on llvmpipe and
 * softpipe) and printed in order, since each case inherits the flags the previous ones left: glLoadIdentity keeps
 * the flags of a glFrustum; a draw re-analyses the modelview but not the projection matrix; glMultMatrixf with the
 * identity and glLoadMatrixf with the current matrix are skipped (flags untouched); a singular modelview, once
 * analysed at a draw, takes the full product.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "matrices"
#define W 32
#define H 32

static const char *mode_name(GLenum m)
{
    return m == GL_MODELVIEW ? "MODELVIEW" : m == GL_PROJECTION ? "PROJECTION" : "TEXTURE";
}

static GLenum depth_pname(GLenum m)
{
    return m == GL_MODELVIEW ? GL_MODELVIEW_STACK_DEPTH
           : m == GL_PROJECTION ? GL_PROJECTION_STACK_DEPTH
                                : GL_TEXTURE_STACK_DEPTH;
}

static GLenum matrix_pname(GLenum m)
{
    return m == GL_MODELVIEW ? GL_MODELVIEW_MATRIX : m == GL_PROJECTION ? GL_PROJECTION_MATRIX : GL_TEXTURE_MATRIX;
}

static void stack(GLenum mode)
{
    GLint errs[64], depths[64];
    GLfloat m[16];
    char label[120];
    int k;
    glMatrixMode(mode);
    glLoadIdentity();
    for (k = 0; k < 40; k++) {
        glTranslatef(1.0f, 0.0f, 0.0f);
        glPushMatrix();
        errs[k] = (GLint)glGetError();
        glGetIntegerv(depth_pname(mode), &depths[k]);
    }
    snprintf(label, sizeof label, "%s 40 pushes: errors", mode_name(mode));
    sg_ints(OUT, label, errs, 40);
    snprintf(label, sizeof label, "%s 40 pushes: depths", mode_name(mode));
    sg_ints(OUT, label, depths, 40);
    glGetFloatv(matrix_pname(mode), m);
    sg_text(OUT, "%s top after the pushes: x translation %.9g\n", mode_name(mode), (double)m[12]);
    for (k = 0; k < 45; k++) {
        glPopMatrix();
        errs[k] = (GLint)glGetError();
        glGetIntegerv(depth_pname(mode), &depths[k]);
    }
    snprintf(label, sizeof label, "%s 45 pops: errors", mode_name(mode));
    sg_ints(OUT, label, errs, 45);
    snprintf(label, sizeof label, "%s 45 pops: depths", mode_name(mode));
    sg_ints(OUT, label, depths, 45);
    glGetFloatv(matrix_pname(mode), m);
    sg_text(OUT, "%s bottom after the pops: x translation %.9g\n", mode_name(mode), (double)m[12]);
    glLoadIdentity();
}

static void tri(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.2f, 0.1f);
    glVertex2f(-0.43f, -0.31f);
    glColor3f(0.1f, 0.9f, 0.3f);
    glVertex2f(0.37f, -0.17f);
    glColor3f(0.2f, 0.3f, 1.0f);
    glVertex2f(-0.03f, 0.49f);
    glEnd();
}

static void draw_small(void)
{
    glBegin(GL_TRIANGLES);
    glVertex2f(0.0f, 0.0f);
    glVertex2f(0.5f, 0.0f);
    glVertex2f(0.0f, 0.5f);
    glEnd();
}

static void flags_history(void)
{
    static const GLfloat I[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    GLfloat cur[16];
    float zero = 0.0f;
    float inf = 1.0f / zero;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 1e-40, 0, 1, 0, 1);
    sg_getf(OUT, "history: projection affine so far, glOrtho(0, 1e-40, ...)", GL_PROJECTION_MATRIX, 16);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glLoadIdentity();
    glOrtho(0, 1e-40, 0, 1, 0, 1);
    sg_getf(OUT, "history: glFrustum, glLoadIdentity, glOrtho", GL_PROJECTION_MATRIX, 16);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glLoadIdentity();
    draw_small();
    glOrtho(0, 1e-40, 0, 1, 0, 1);
    sg_getf(OUT, "history: glFrustum, glLoadIdentity, draw, glOrtho", GL_PROJECTION_MATRIX, 16);
    glLoadMatrixf(I);
    draw_small();
    glOrtho(0, 1e-40, 0, 1, 0, 1);
    sg_getf(OUT, "history: glLoadMatrixf(identity), draw, glOrtho", GL_PROJECTION_MATRIX, 16);
    glLoadIdentity();

    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    draw_small();
    glRotatef(inf, 0.0f, 0.0f, 1.0f);
    sg_getf(OUT, "history: modelview general since glMultMatrixf(diag(inf)), glLoadIdentity, draw, glRotatef(inf)",
            GL_MODELVIEW_MATRIX, 16);
    glLoadMatrixf(I);
    draw_small();
    glRotatef(inf, 0.0f, 0.0f, 1.0f);
    sg_getf(OUT, "history: glLoadMatrixf(identity), draw, glRotatef(inf)", GL_MODELVIEW_MATRIX, 16);
    glLoadMatrixf(I);
    draw_small();
    glMultMatrixf(I);
    glRotatef(inf, 0.0f, 0.0f, 1.0f);
    sg_getf(OUT, "history: glLoadMatrixf(identity), draw, glMultMatrixf(identity), glRotatef(inf)",
            GL_MODELVIEW_MATRIX, 16);
    glLoadIdentity();
    glTranslatef(1.0f, 2.0f, 3.0f);
    draw_small();
    glGetFloatv(GL_MODELVIEW_MATRIX, cur);
    glLoadMatrixf(cur);
    glRotatef(inf, 0.0f, 0.0f, 1.0f);
    sg_getf(OUT, "history: translate, draw, glLoadMatrixf(the current matrix), glRotatef(inf)", GL_MODELVIEW_MATRIX,
            16);
    glLoadIdentity();
    draw_small();
    glScalef(0.0f, 1.0f, 1.0f);
    draw_small();
    glRotatef(inf, 0.0f, 0.0f, 1.0f);
    sg_getf(OUT, "history: glScalef(0, 1, 1), draw, glRotatef(inf)", GL_MODELVIEW_MATRIX, 16);
    glLoadIdentity();
    draw_small();
    glScalef(0.0f, 1.0f, 1.0f);
    glRotatef(inf, 0.0f, 0.0f, 1.0f);
    sg_getf(OUT, "history: glScalef(0, 1, 1), glRotatef(inf) (no draw between)", GL_MODELVIEW_MATRIX, 16);
    glLoadIdentity();
    draw_small();
    sg_err(OUT, "history: error");
}

static void mv(const char *label)
{
    char l[200];
    snprintf(l, sizeof l, "%s (error 0x%04x)", label, (unsigned)glGetError());
    sg_getf(OUT, l, GL_MODELVIEW_MATRIX, 16);
}

/* Starts each case from the same affine matrix. */
static void base(void)
{
    glLoadIdentity();
    glTranslatef(0.25f, -0.5f, 2.0f);
    glScalef(1.5f, 0.75f, 2.0f);
}

int main(int argc, char **argv)
{
    float zero = 0.0f;
    float inf, nan;
    GLfloat mi[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    GLint d;
    int k;

    sg_init(argc, argv);
    sg_make_context(W, H);
    inf = 1.0f / zero;
    nan = zero / zero;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);

    /* Non-finite and degenerate arguments, modelview stack only ever affine (Mesa's 3x4 products). */
    glMatrixMode(GL_MODELVIEW);
    base();
    glTranslatef(inf, 0.0f, 0.0f);
    mv("glTranslatef(inf, 0, 0)");
    base();
    glTranslatef(nan, 1.0f, 2.0f);
    mv("glTranslatef(nan, 1, 2)");
    base();
    glTranslatef(3e38f, 3e38f, 3e38f);
    mv("glTranslatef(3e38, 3e38, 3e38)");
    base();
    glScalef(inf, 1.0f, 1.0f);
    mv("glScalef(inf, 1, 1)");
    base();
    glScalef(0.0f, 0.0f, 0.0f);
    glTranslatef(1.0f, 2.0f, 3.0f);
    mv("glScalef(0, 0, 0) then glTranslatef(1, 2, 3)");
    base();
    glScalef(nan, 1.0f, 1.0f);
    mv("glScalef(nan, 1, 1)");
    base();
    glRotatef(inf, 0.0f, 0.0f, 1.0f);
    mv("glRotatef(inf, 0, 0, 1)");
    base();
    glRotatef(nan, 1.0f, 0.0f, 0.0f);
    mv("glRotatef(nan, 1, 0, 0)");
    base();
    glRotatef(1e30f, 0.0f, 0.0f, 1.0f);
    mv("glRotatef(1e30, 0, 0, 1)");
    base();
    glRotatef(90.0f, 1e-5f, 1e-5f, 0.0f);
    mv("glRotatef(90, 1e-5, 1e-5, 0): axis shorter than 1e-4, no rotation");
    base();
    glRotatef(90.0f, 0.0f, 0.0f, 0.0f);
    mv("glRotatef(90, 0, 0, 0)");
    base();
    glRotatef(90.0f, 1e30f, 1e30f, 0.0f);
    mv("glRotatef(90, 1e30, 1e30, 0): the axis length overflows");
    base();
    glRotatef(90.0f, inf, 0.0f, 0.0f);
    mv("glRotatef(90, inf, 0, 0)");
    base();
    glRotatef(90.0f, inf, inf, 0.0f);
    mv("glRotatef(90, inf, inf, 0)");
    base();
    glRotatef(90.0f, nan, 1.0f, 0.0f);
    mv("glRotatef(90, nan, 1, 0)");

    /* glMultMatrixf with an inf entry: a general matrix, the full 4x4 product. */
    base();
    mi[0] = inf;
    glMultMatrixf(mi);
    mv("glMultMatrixf(diag(inf, 1, 1, 1))");
    base();
    glRotatef(inf, 0.0f, 0.0f, 1.0f);
    mv("glRotatef(inf, 0, 0, 1) after a glMultMatrixf on this stack");
    glLoadIdentity();

    /* Stacks. */
    stack(GL_MODELVIEW);
    stack(GL_PROJECTION);
    stack(GL_TEXTURE);

    /* The first error sticks across many failing calls on different stacks. */
    glMatrixMode(GL_TEXTURE);
    for (k = 0; k < 12; k++)
        glPushMatrix();
    glMatrixMode(GL_PROJECTION);
    for (k = 0; k < 3; k++)
        glPopMatrix();
    sg_err(OUT, "12 texture pushes then 3 projection pops: first glGetError");
    sg_err(OUT, "second glGetError");
    glMatrixMode(GL_TEXTURE);
    for (k = 0; k < 12; k++)
        glPopMatrix();
    sg_err(OUT, "12 texture pops");
    glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &d);
    sg_text(OUT, "texture depth: %d\n", (int)d);

    /* Overflow the modelview, then draw with its top; the failed pushes must not have moved it. */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (k = 0; k < 35; k++) {
        glPushMatrix();
        glTranslatef(0.01f, 0.005f, 0.0f);
    }
    sg_err(OUT, "35 modelview pushes with a translation after each");
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &d);
    sg_text(OUT, "modelview depth: %d\n", (int)d);
    sg_getf(OUT, "modelview top", GL_MODELVIEW_MATRIX, 16);
    glClear(GL_COLOR_BUFFER_BIT);
    tri();
    sg_snapshot("after_overflow", W, H);
    for (k = 0; k < 40; k++)
        glPopMatrix();
    sg_err(OUT, "40 modelview pops");
    sg_getf(OUT, "modelview bottom", GL_MODELVIEW_MATRIX, 16);
    glClear(GL_COLOR_BUFFER_BIT);
    tri();
    sg_snapshot("after_underflow", W, H);

    /* Inside glBegin/glEnd: INVALID_OPERATION, no change, the triangle continues. */
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.2f, 0.1f);
    glVertex2f(-0.83f, -0.71f);
    glPushMatrix();
    glColor3f(0.1f, 0.9f, 0.3f);
    glVertex2f(0.77f, -0.37f);
    glPopMatrix();
    glPopMatrix();
    glColor3f(0.2f, 0.3f, 1.0f);
    glVertex2f(-0.13f, 0.89f);
    glEnd();
    sg_err(OUT, "push and pops inside glBegin/glEnd");
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &d);
    sg_text(OUT, "modelview depth: %d\n", (int)d);
    sg_snapshot("inside_begin_end", W, H);
    flags_history();
    sg_err(OUT, "final error");
    return 0;
}
