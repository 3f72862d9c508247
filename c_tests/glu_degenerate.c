/* glu_degenerate: GLU at degenerate input, as Mesa's GLU 9.0.2 handles it. gluPerspective with fovy 0, aspect 0
 * or near == far returns without touching the matrix; gluLookAt with eye == center or up parallel to the view
 * direction (or zero) gives the degenerate matrix; gluProject returns GL_FALSE when w == 0 and leaves the outputs
 * untouched, and GL_TRUE (mirrored) behind the eye; gluUnProject returns GL_FALSE for a singular matrix; gluPickMatrix
 * with a non-positive size does nothing; GLU calls inside glBegin/glEnd record GL_INVALID_OPERATION.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "degenerate"

static void base(void)
{
    glLoadIdentity();
    glTranslatef(0.5f, -0.25f, 2.0f);
    glScalef(1.5f, 2.0f, 0.75f);
}

static void pm(const char *label)
{
    char l[160];
    snprintf(l, sizeof l, "%s (error 0x%04x)", label, (unsigned)glGetError());
    sg_getf(OUT, l, GL_PROJECTION_MATRIX, 16);
}

static void mm(const char *label)
{
    char l[160];
    snprintf(l, sizeof l, "%s (error 0x%04x)", label, (unsigned)glGetError());
    sg_getf(OUT, l, GL_MODELVIEW_MATRIX, 16);
}

int main(int argc, char **argv)
{
    static const GLdouble ident[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    static const GLdouble singular[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1};
    GLdouble proj[16];
    static const GLint vp[4] = {0, 0, 100, 50};
    static const GLint zero_vp[4] = {0, 0, 0, 0};
    GLdouble x, y, z;
    GLint r;
    GLint ivp[4];

    sg_init(argc, argv);
    sg_make_context(16, 16);

    glMatrixMode(GL_PROJECTION);
    base();
    pm("base matrix");
    gluPerspective(0.0, 1.0, 1.0, 10.0);
    pm("gluPerspective(0,1,1,10): unchanged");
    gluPerspective(60.0, 0.0, 1.0, 10.0);
    pm("gluPerspective(60,0,1,10): unchanged");
    gluPerspective(60.0, 1.0, 3.0, 3.0);
    pm("gluPerspective(60,1,3,3): unchanged");
    glLoadIdentity();
    gluPerspective(180.0, 1.0, 1.0, 10.0);
    pm("gluPerspective(180,1,1,10)");
    glLoadIdentity();
    gluPerspective(-60.0, -2.0, 1.0, 10.0);
    pm("gluPerspective(-60,-2,1,10)");
    glLoadIdentity();
    gluPerspective(60.0, 1.0, 0.0, 10.0);
    pm("gluPerspective(60,1,0,10)");
    glLoadIdentity();
    gluPerspective(60.0, 1.0, 10.0, 1.0);
    pm("gluPerspective(60,1,10,1)");

    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(1.0, 2.0, 3.0, 1.0, 2.0, 3.0, 0.0, 1.0, 0.0);
    mm("gluLookAt eye == center");
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    mm("gluLookAt up parallel to the view direction");
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    mm("gluLookAt up zero");
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 3.0, 0.0);
    mm("gluLookAt up (0,3,0) not normalized");

    /* gluProject: with the perspective matrix, obj z = 0 (eye space) has w = 0 */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(90.0, 2.0, 1.0, 10.0);
    glGetDoublev(GL_PROJECTION_MATRIX, proj);
    x = y = z = -777.0;
    r = gluProject(0.5, 0.25, 0.0, ident, proj, vp, &x, &y, &z);
    sg_text(OUT, "gluProject w == 0: %d, outputs %.9g %.9g %.9g\n", (int)r, x, y, z);
    x = y = z = -777.0;
    r = gluProject(0.5, 0.25, 1.0, ident, proj, vp, &x, &y, &z);
    sg_text(OUT, "gluProject behind the eye: %d, %.9g %.9g %.9g\n", (int)r, x, y, z);
    x = y = z = -777.0;
    r = gluProject(0.5, 0.25, -2.0, ident, proj, vp, &x, &y, &z);
    sg_text(OUT, "gluProject in front: %d, %.9g %.9g %.9g\n", (int)r, x, y, z);
    x = y = z = -777.0;
    r = gluProject(0.5, 0.25, -2.0, ident, proj, zero_vp, &x, &y, &z);
    sg_text(OUT, "gluProject zero viewport: %d, %.9g %.9g %.9g\n", (int)r, x, y, z);

    x = y = z = -777.0;
    r = gluUnProject(10.0, 20.0, 0.5, singular, proj, vp, &x, &y, &z);
    sg_text(OUT, "gluUnProject singular modelview: %d, outputs %.9g %.9g %.9g\n", (int)r, x, y, z);
    x = y = z = -777.0;
    r = gluUnProject(10.0, 20.0, 0.5, ident, singular, vp, &x, &y, &z);
    sg_text(OUT, "gluUnProject singular projection: %d, outputs %.9g %.9g %.9g\n", (int)r, x, y, z);
    x = y = z = -777.0;
    r = gluUnProject(10.0, 20.0, 1.5, ident, proj, vp, &x, &y, &z);
    sg_text(OUT, "gluUnProject winz 1.5: %d, %.9g %.9g %.9g\n", (int)r, x, y, z);

    /* gluPickMatrix with a zero or negative size returns without changing the matrix */
    glGetIntegerv(GL_VIEWPORT, ivp);
    base();
    gluPickMatrix(5.0, 5.0, 0.0, 4.0, ivp);
    pm("gluPickMatrix delta x 0: unchanged");
    gluPickMatrix(5.0, 5.0, 4.0, -1.0, ivp);
    pm("gluPickMatrix delta y -1: unchanged");

    /* inside glBegin/glEnd the GL calls GLU makes fail */
    glLoadIdentity();
    glBegin(GL_POINTS);
    gluPerspective(60.0, 1.0, 1.0, 10.0);
    gluOrtho2D(0.0, 1.0, 0.0, 1.0);
    glEnd();
    pm("gluPerspective and gluOrtho2D inside glBegin/glEnd: unchanged");
    glGetError();
    return 0;
}
