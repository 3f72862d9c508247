/* quadric_errors: GLU's quadric errors and degenerate arguments. The GLU_ERROR callback is called with
 * GLU_INVALID_ENUM for a bad draw style, normal mode, orientation or callback name (the state is kept), and with
 * GLU_INVALID_VALUE for slices < 2, stacks or loops < 1, negative radii or height, a cylinder of zero length, a
 * disk with outer <= 0 or inner > outer (nothing drawn), also with no current context; replacing and removing
 * the callback. Degenerate but valid arguments are drawn: a sphere of radius 0, a cylinder of height 0 (a flat
 * ring), a cone with base radius 0, a sweep of 0, a sphere of one stack, a disk of 2 slices and one loop, slices
 * and stacks past GLU's 239 (clamped), NaN sizes. A quadric drawn between glBegin and glEnd gives the GL errors
 * of its glBegin calls. The GL error after each group is printed.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include "quadric_common.h"

#define TILE 48
#define COLS 4
#define ROWS 3
#define OUT "values"

static int calls;

static void GLAPIENTRY on_error(GLenum code)
{
    calls++;
    sg_text(OUT, "  callback %d: %u (%s)\n", calls, (unsigned)code, (const char *)gluErrorString(code));
}

static void GLAPIENTRY other_callback(GLenum code)
{
    sg_text(OUT, "  other callback: %u\n", (unsigned)code);
}

static void step(const char *what)
{
    sg_text(OUT, "%s\n", what);
}

int main(int argc, char **argv)
{
    GLUquadric *q = gluNewQuadric();
    GLfloat nan_value;
    volatile float zero = 0.0f;
    sg_init(argc, argv);
    nan_value = zero / zero;

    /* Without a current context: the errors are still reported, the drawing does nothing. */
    gluQuadricCallback(q, GLU_ERROR, (_GLUfuncptr)on_error);
    step("no context: gluSphere(-1)");
    gluSphere(q, -1.0, 8, 8);
    step("no context: gluQuadricDrawStyle(0)");
    gluQuadricDrawStyle(q, 0);

    sg_make_context(TILE * COLS, TILE * ROWS);
    qc_lights();

    step("gluQuadricDrawStyle(GLU_SMOOTH)");
    gluQuadricDrawStyle(q, GLU_SMOOTH);
    step("gluQuadricNormals(GLU_FILL)");
    gluQuadricNormals(q, GLU_FILL);
    step("gluQuadricOrientation(GLU_NONE)");
    gluQuadricOrientation(q, GLU_NONE);
    step("gluQuadricCallback(GLU_TESS_BEGIN)");
    gluQuadricCallback(q, GLU_TESS_BEGIN, (_GLUfuncptr)other_callback);
    step("gluQuadricCallback(0x1234)");
    gluQuadricCallback(q, 0x1234, NULL);
    step("gluSphere(slices 1)");
    gluSphere(q, 1.0, 1, 8);
    step("gluSphere(stacks 0)");
    gluSphere(q, 1.0, 8, 0);
    step("gluSphere(slices -5)");
    gluSphere(q, 1.0, -5, 4);
    step("gluSphere(radius -0.5)");
    gluSphere(q, -0.5, 8, 4);
    step("gluCylinder(slices 1)");
    gluCylinder(q, 1.0, 1.0, 1.0, 1, 1);
    step("gluCylinder(stacks 0)");
    gluCylinder(q, 1.0, 1.0, 1.0, 4, 0);
    step("gluCylinder(base -1)");
    gluCylinder(q, -1.0, 1.0, 1.0, 4, 1);
    step("gluCylinder(top -1)");
    gluCylinder(q, 1.0, -1.0, 1.0, 4, 1);
    step("gluCylinder(height -1)");
    gluCylinder(q, 1.0, 1.0, -1.0, 4, 1);
    step("gluCylinder(zero length)");
    gluCylinder(q, 0.5, 0.5, 0.0, 4, 1);
    step("gluDisk(outer 0)");
    gluDisk(q, 0.0, 0.0, 8, 1);
    step("gluDisk(inner > outer)");
    gluDisk(q, 1.0, 0.5, 8, 1);
    step("gluDisk(inner -0.1)");
    gluDisk(q, -0.1, 0.5, 8, 1);
    step("gluDisk(loops 0)");
    gluDisk(q, 0.1, 0.5, 8, 0);
    step("gluPartialDisk(slices 0)");
    gluPartialDisk(q, 0.1, 0.5, 0, 1, 0.0, 90.0);
    step("gluPartialDisk(outer -1)");
    gluPartialDisk(q, 0.0, -1.0, 8, 1, 0.0, 90.0);
    sg_err(OUT, "GL error after the invalid calls");
    /* The state is unchanged by the bad enums: still GLU_FILL / GLU_SMOOTH / GLU_OUTSIDE. */

    /* Another callback, then none. */
    gluQuadricCallback(q, GLU_ERROR, (_GLUfuncptr)other_callback);
    step("other callback: gluSphere(slices 0)");
    gluSphere(q, 1.0, 0, 4);
    gluQuadricCallback(q, GLU_ERROR, NULL);
    step("no callback: gluSphere(slices 0), gluQuadricNormals(0)");
    gluSphere(q, 1.0, 0, 4);
    gluQuadricNormals(q, 0);
    gluQuadricCallback(q, GLU_ERROR, (_GLUfuncptr)on_error);

    /* Degenerate but valid: drawn. */
    gluQuadricTexture(q, GL_TRUE);
    qc_tile(0, 0, ROWS, TILE, 1.3);
    step("sphere radius 0");
    gluSphere(q, 0.0, 8, 6);
    qc_print_current(OUT, "sphere radius 0", 1);
    qc_tile(1, 0, ROWS, TILE, 1.3);
    step("cylinder height 0");
    gluCylinder(q, 0.4, 1.0, 0.0, 10, 2);
    qc_print_current(OUT, "cylinder height 0", 1);
    qc_tile(2, 0, ROWS, TILE, 1.3);
    step("cone base 0");
    gluCylinder(q, 0.0, 0.8, 1.0, 7, 1);
    qc_print_current(OUT, "cone base 0", 1);
    qc_tile(3, 0, ROWS, TILE, 1.3);
    step("partial sweep 0, then one stack sphere");
    gluPartialDisk(q, 0.2, 1.0, 6, 2, 45.0, 0.0);
    gluQuadricTexture(q, GL_FALSE);
    gluSphere(q, 0.9, 6, 1);
    qc_print_current(OUT, "sphere one stack", 1);
    gluQuadricTexture(q, GL_TRUE);
    qc_tile(0, 1, ROWS, TILE, 1.3);
    step("sphere 1000 x 1000 (clamped to 239)");
    gluSphere(q, 1.0, 1000, 1000);
    qc_print_current(OUT, "sphere 1000", 1);
    qc_tile(1, 1, ROWS, TILE, 1.3);
    step("cylinder 600 slices");
    glTranslatef(0.0f, 0.0f, -0.5f);
    gluCylinder(q, 1.0, 0.6, 1.0, 600, 3);
    qc_print_current(OUT, "cylinder 600", 1);
    qc_tile(2, 1, ROWS, TILE, 1.3);
    step("disk 2 slices, 1 loop");
    gluDisk(q, 0.0, 1.0, 2, 1);
    qc_print_current(OUT, "disk 2 slices", 1);
    qc_tile(3, 1, ROWS, TILE, 1.3);
    step("sphere NaN radius, disk NaN sweep");
    gluSphere(q, (double)nan_value, 6, 4);
    gluPartialDisk(q, 0.0, 1.0, 5, 1, 0.0, (double)nan_value);
    sg_err(OUT, "GL error after the degenerate calls");

    /* Inside glBegin/glEnd: each glBegin GLU issues is GL_INVALID_OPERATION. */
    qc_tile(0, 2, ROWS, TILE, 1.3);
    glBegin(GL_POINTS);
    gluSphere(q, 1.0, 6, 4);
    glEnd();
    sg_err(OUT, "a sphere inside glBegin/glEnd");
    qc_tile(1, 2, ROWS, TILE, 1.3);
    glBegin(GL_LINES);
    gluDisk(q, 0.5, 1.0, 8, 2);
    glEnd();
    sg_err(OUT, "a disk inside glBegin/glEnd");
    qc_tile(2, 2, ROWS, TILE, 1.3);
    gluQuadricDrawStyle(q, GLU_LINE);
    gluSphere(q, 1.0, 9, 5);
    sg_err(OUT, "afterwards");

    sg_snapshot("degenerate", TILE * COLS, TILE * ROWS);
    sg_text(OUT, "callback calls: %d\n", calls);
    gluDeleteQuadric(q);
    return 0;
}
