/* quadric_lists: quadrics compiled into display lists, as Mesa records GLU's GL calls: a smooth textured sphere,
 * a flat cylinder, a silhouette disk and a point partial disk compiled with GL_COMPILE (nothing drawn while
 * compiling; the current normal and texture coordinates untouched), called under different modelviews and
 * orientations, a list compiled with GL_COMPILE_AND_EXECUTE, a list that calls another, and an invalid call
 * while compiling (the callback is called at once; nothing is recorded). The current normal and texture
 * coordinates after each glCallList are those of the list's last calls.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include "quadric_common.h"

#define TILE 48
#define COLS 4
#define ROWS 2
#define OUT "values"

static int errors;

static void GLAPIENTRY on_error(GLenum code)
{
    errors++;
    sg_text(OUT, "callback: %u\n", (unsigned)code);
}

int main(int argc, char **argv)
{
    GLUquadric *q = gluNewQuadric();
    GLuint base;
    sg_init(argc, argv);
    sg_make_context(TILE * COLS, TILE * ROWS);
    qc_lights();
    gluQuadricCallback(q, GLU_ERROR, (_GLUfuncptr)on_error);
    base = glGenLists(6);

    glNormal3f(0.25f, 0.5f, 0.75f);
    glTexCoord2f(0.125f, 0.375f);
    glNewList(base, GL_COMPILE);
    gluQuadricTexture(q, GL_TRUE);
    gluSphere(q, 1.0, 14, 9);
    glEndList();
    glNewList(base + 1, GL_COMPILE);
    gluQuadricNormals(q, GLU_FLAT);
    glTranslatef(0.0f, 0.0f, -0.6f);
    gluCylinder(q, 0.9, 0.5, 1.2, 11, 3);
    glEndList();
    glNewList(base + 2, GL_COMPILE);
    gluQuadricDrawStyle(q, GLU_SILHOUETTE);
    gluQuadricNormals(q, GLU_NONE);
    gluDisk(q, 0.3, 1.1, 10, 3);
    gluSphere(q, -1.0, 8, 8); /* the callback now; nothing recorded */
    glEndList();
    glNewList(base + 3, GL_COMPILE);
    gluQuadricDrawStyle(q, GLU_POINT);
    gluQuadricNormals(q, GLU_SMOOTH);
    gluPartialDisk(q, 0.2, 1.1, 9, 3, 20.0, 220.0);
    glEndList();
    sg_err(OUT, "compiled");
    qc_print_current(OUT, "after compiling (unchanged)", 1);

    /* The quadric's state when a list is called does not matter: the calls are recorded. */
    gluQuadricDrawStyle(q, GLU_FILL);
    gluQuadricOrientation(q, GLU_INSIDE);
    qc_tile(0, 0, ROWS, TILE, 1.3);
    glCallList(base);
    qc_print_current(OUT, "sphere list", 1);
    qc_tile(1, 0, ROWS, TILE, 1.3);
    glCallList(base + 1);
    qc_print_current(OUT, "cylinder list", 1);
    qc_tile(2, 0, ROWS, TILE, 1.3);
    glCallList(base + 2);
    qc_print_current(OUT, "disk list", 1);
    qc_tile(3, 0, ROWS, TILE, 1.3);
    glCallList(base + 3);
    qc_print_current(OUT, "partial disk list", 1);

    /* Compile and execute: drawn while compiling, then again from the list under another rotation. */
    gluQuadricDrawStyle(q, GLU_LINE);
    gluQuadricNormals(q, GLU_SMOOTH);
    gluQuadricOrientation(q, GLU_OUTSIDE);
    qc_tile(0, 1, ROWS, TILE, 1.3);
    glNewList(base + 4, GL_COMPILE_AND_EXECUTE);
    gluSphere(q, 0.8, 10, 6);
    glEndList();
    qc_print_current(OUT, "compile and execute", 1);
    qc_tile(1, 1, ROWS, TILE, 1.3);
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
    glCallList(base + 4);
    /* A list calling lists, at two scales. */
    glNewList(base + 5, GL_COMPILE);
    glCallList(base + 1);
    glScalef(0.5f, 0.5f, 0.5f);
    glCallList(base + 4);
    glEndList();
    qc_tile(2, 1, ROWS, TILE, 1.3);
    glCallList(base + 5);
    qc_print_current(OUT, "nested lists", 1);
    qc_tile(3, 1, ROWS, TILE, 1.3);
    gluQuadricDrawStyle(q, GLU_FILL);
    gluQuadricOrientation(q, GLU_INSIDE);
    glRotatef(180.0f, 1.0f, 0.0f, 0.0f);
    glCallList(base + 1);
    sg_err(OUT, "called");
    sg_text(OUT, "callback calls: %d\n", errors);
    sg_snapshot("lists", TILE * COLS, TILE * ROWS);
    gluDeleteQuadric(q);
    return 0;
}
