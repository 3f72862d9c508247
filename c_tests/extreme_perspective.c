/* extreme_perspective: gluPerspective at the edges of its range, compared with Mesa's GLU 9.0.2 and OSMesa.
 * Matrices (and the GL error after each call) for near 1e-6 / 1e-3 against far 1e6 / 1e12, fovy near 0 (1e-4,
 * 1e-300, where cot overflows the float conversion to inf and the product gives NaN entries; 1e-320, whose sine is a
 * denormal, not 0; 1e-323, whose angle underflows to 0, a no-op), 179.99, 180 and 360, aspect 0 (a silent no-op),
 * 1e-30 and 1e30, negative near and near > far.
 * Images, only where Mesa is stable (|clip| <= 1e6, distances the 24-bit depth buffer resolves by more than 100
 * steps): two quads 1% apart in depth for each near/far pair, drawn far-first and near-first, where the nearer must
 * win in both orders; a triangle seen through fovy 1e-4 degrees; geometry through fovy 179.99 (a field of view of
 * almost 180 degrees: a 1-unit triangle shrinks to a speck, only a 9000-unit one shows) and 180 (cot = 6e-17:
 * everything collapses to the centre and nothing is drawn); aspect 0 (the previous matrix stays); fovy 1e-300
 * (NaN matrix: nothing is drawn).
 * The exact question of which distances a 24-bit or 32-bit buffer can resolve is asked in tests/extremes.rs.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "perspective"
#define W 64
#define H 64

static void pm(const char *label)
{
    char l[200];
    snprintf(l, sizeof l, "%s (error 0x%04x)", label, (unsigned)glGetError());
    sg_getf(OUT, l, GL_PROJECTION_MATRIX, 16);
}

static void persp(const char *label, double fovy, double aspect, double n, double f)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(fovy, aspect, n, f);
    pm(label);
}

/* A square in eye space at depth -d with half-size s*d, one flat colour. */
static void square(double d, double s, GLfloat r, GLfloat g, GLfloat b)
{
    glColor3f(r, g, b);
    glBegin(GL_QUADS);
    glVertex3d(-s * d, -s * d, -d);
    glVertex3d(s * d, -s * d, -d);
    glVertex3d(s * d, s * d, -d);
    glVertex3d(-s * d, s * d, -d);
    glEnd();
}

/* A smooth-shaded triangle with corners (x, y) * scale at eye depth z. */
static void tri(double scale, double z)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.2f, 0.1f);
    glVertex3d(-0.83 * scale, -0.71 * scale, z);
    glColor3f(0.1f, 0.9f, 0.3f);
    glVertex3d(0.77 * scale, -0.37 * scale, z);
    glColor3f(0.2f, 0.3f, 1.0f);
    glVertex3d(-0.13 * scale, 0.89 * scale, z);
    glEnd();
}

int main(int argc, char **argv)
{
    static const double nears[2] = {1e-6, 1e-3};
    static const double fars[2] = {1e6, 1e12};
    /* Distances where d and 1.01 d are > 100 steps of a 24-bit buffer apart: the depth difference is about
     * 0.0099 * near / d. */
    static const double dists[2] = {1e-3, 1.0};
    char label[160];
    int i, j, order;

    sg_init(argc, argv);
    sg_make_context(W, H);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    for (i = 0; i < 2; i++)
        for (j = 0; j < 2; j++) {
            snprintf(label, sizeof label, "gluPerspective(60, 1, %g, %g)", nears[i], fars[j]);
            persp(label, 60.0, 1.0, nears[i], fars[j]);
        }
    persp("gluPerspective(1e-4, 1, 1, 100)", 1e-4, 1.0, 1.0, 100.0);
    persp("gluPerspective(1e-300, 1, 1, 100)", 1e-300, 1.0, 1.0, 100.0);
    persp("gluPerspective(179.99, 1, 1, 100)", 179.99, 1.0, 1.0, 100.0);
    persp("gluPerspective(180, 1, 1, 100)", 180.0, 1.0, 1.0, 100.0);
    persp("gluPerspective(360, 1, 1, 100)", 360.0, 1.0, 1.0, 100.0);
    persp("gluPerspective(60, 1e-30, 1, 100)", 60.0, 1e-30, 1.0, 100.0);
    persp("gluPerspective(60, 1e30, 1, 100)", 60.0, 1e30, 1.0, 100.0);
    persp("gluPerspective(60, 1, -1, 100) (negative near)", 60.0, 1.0, -1.0, 100.0);
    persp("gluPerspective(60, 1, 100, 1) (near > far)", 60.0, 1.0, 100.0, 1.0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glScalef(2.0f, 3.0f, 4.0f);
    gluPerspective(60.0, 0.0, 1.0, 100.0);
    pm("gluPerspective(60, 0, 1, 100) after glScale(2,3,4): unchanged");
    gluPerspective(1e-323, 1.0, 1.0, 100.0);
    pm("gluPerspective(1e-323, 1, 1, 100): the angle underflows, sin is 0, unchanged");
    glLoadIdentity();
    gluPerspective(1e-320, 1.0, 1.0, 100.0);
    pm("gluPerspective(1e-320, 1, 1, 100): sin is a denormal, not 0");

    /* Depth: the far quad (red, full view) and the near one (green, smaller) 1% apart, both orders. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    for (i = 0; i < 2; i++)
        for (j = 0; j < 2; j++)
            for (order = 0; order < 2; order++) {
                double d = dists[i];
                glMatrixMode(GL_PROJECTION);
                glLoadIdentity();
                gluPerspective(60.0, 1.0, nears[i], fars[j]);
                glMatrixMode(GL_MODELVIEW);
                glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
                if (order == 0) {
                    square(d * 1.01, 0.7, 1.0f, 0.0f, 0.0f);
                    square(d, 0.3, 0.0f, 1.0f, 0.0f);
                } else {
                    square(d, 0.3, 0.0f, 1.0f, 0.0f);
                    square(d * 1.01, 0.7, 1.0f, 0.0f, 0.0f);
                }
                snprintf(label, sizeof label, "depth_n%d_f%d_%s", i, j, order == 0 ? "far_first" : "near_first");
                sg_snapshot(label, W, H);
            }
    glDisable(GL_DEPTH_TEST);

    /* fovy 1e-4 degrees: cot = 1.15e6, so a triangle of size 5e-6 at z = -10 fills the view. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(1e-4, 1.0, 1.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT);
    tri(9e-6, -10.0);
    sg_snapshot("fovy_1e-4", W, H);

    /* fovy 179.99: cot = 8.7e-5; a triangle of size 5000 at z = -1 is needed to fill the view. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(179.99, 1.0, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT);
    tri(9000.0, -1.0);
    tri(1.0, -1.0); /* shrinks to a sub-pixel speck: nothing */
    sg_snapshot("fovy_179_99", W, H);

    /* fovy 180: cot = 6.1e-17, everything at the centre. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(180.0, 1.0, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT);
    tri(1e5, -1.0);
    tri(1.0, -1.0);
    sg_snapshot("fovy_180", W, H);

    /* aspect 0: gluPerspective does nothing, so the previous projection (a plain 45-degree one) draws. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 0.5, 100.0);
    gluPerspective(60.0, 0.0, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT);
    tri(1.0, -2.0);
    sg_snapshot("aspect_0", W, H);

    /* fovy 1e-300: the matrix has inf and NaN entries; nothing is drawn. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(1e-300, 1.0, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT);
    tri(1.0, -2.0);
    tri(1e-300, -2.0);
    sg_snapshot("fovy_1e-300", W, H);
    sg_err(OUT, "final error");
    return 0;
}
