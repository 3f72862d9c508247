/* extreme_ortho_frustum: glOrtho and glFrustum with equal, invalid, denormal, huge and non-finite planes. Mesa casts
 * the double arguments to float before it validates them and builds the matrix in float by a full matrix multiply
 * (so an inf entry turns 0 entries into NaN). Printed for each call: the GL error and the projection matrix, which a
 * failing call leaves unchanged.
 * glOrtho: planes equal only after the cast (1 vs 1+1e-9, 5 vs 5+1e-7, 0 vs 1e-46) give INVALID_VALUE; 1e-45 (the
 * smallest float denormal) is accepted and gives an inf/NaN matrix; spans of 2e38 are finite, spans of 6e38
 * overflow; inf and NaN planes are accepted; near > far is accepted.
 * glFrustum: near 1e-50 (0 as a float), 0, -1, far 0, far -1e-50 (-0 as a float), far 1e-50 with near 1, near == far
 * after the cast, left == right after the cast give INVALID_VALUE; near 1e-40 (a float denormal) is accepted, and
 * so are near > far, NaN near, NaN left and inf far.
 * Both inside glBegin/glEnd: INVALID_OPERATION, the matrix unchanged and the triangle still drawn.
 * Images: near > far in glOrtho reverses the depth order of two quads; a glOrtho of +-1e30 shows a triangle whose
 * object coordinates are 1e29 but whose clip coordinates are small; a NaN glOrtho draws nothing; glFrustum's
 * denormal near plane (1e-40) with a triangle scaled to match.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "ortho_frustum"
#define W 48
#define H 48

static void pm(const char *label)
{
    char l[240];
    snprintf(l, sizeof l, "%s: error 0x%04x", label, (unsigned)glGetError());
    sg_getf(OUT, l, GL_PROJECTION_MATRIX, 16);
}

/* Each case starts from the same non-identity matrix, so that an unchanged matrix shows. */
static void base(void)
{
    glLoadIdentity();
    glTranslatef(0.25f, -0.5f, 0.125f);
    glScalef(1.5f, 0.75f, 2.0f);
}

#define ORTHO(label, l, r, b, t, n, f)                                                                                \
    do {                                                                                                               \
        base();                                                                                                        \
        glOrtho(l, r, b, t, n, f);                                                                                     \
        pm("glOrtho" label);                                                                                           \
    } while (0)

#define FRUSTUM(label, l, r, b, t, n, f)                                                                              \
    do {                                                                                                               \
        base();                                                                                                        \
        glFrustum(l, r, b, t, n, f);                                                                                   \
        pm("glFrustum" label);                                                                                         \
    } while (0)

static void tri(GLfloat s, GLfloat z)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.2f, 0.1f);
    glVertex3f(-0.83f * s, -0.71f * s, z);
    glColor3f(0.1f, 0.9f, 0.3f);
    glVertex3f(0.77f * s, -0.37f * s, z);
    glColor3f(0.2f, 0.3f, 1.0f);
    glVertex3f(-0.13f * s, 0.89f * s, z);
    glEnd();
}

static void quad(GLfloat x0, GLfloat y0, GLfloat x1, GLfloat y1, GLfloat z, GLfloat r, GLfloat g, GLfloat b)
{
    glColor3f(r, g, b);
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

int main(int argc, char **argv)
{
    double zero = 0.0;
    double inf, nan;
    sg_init(argc, argv);
    sg_make_context(W, H);
    inf = 1.0 / zero;
    nan = zero / zero;
    glMatrixMode(GL_PROJECTION);

    ORTHO("(1, 1+1e-9, 0, 1, 0, 1) equal as floats", 1, 1 + 1e-9, 0, 1, 0, 1);
    ORTHO("(0, 1, 5, 5+1e-7, 0, 1) equal as floats", 0, 1, 5, 5 + 1e-7, 0, 1);
    ORTHO("(0, 1, 0, 1, 1e-46, 0) equal as floats", 0, 1, 0, 1, 1e-46, 0);
    ORTHO("(0, 1, 0, 1, -1, -1)", 0, 1, 0, 1, -1, -1);
    ORTHO("(1, 1+1e-6, 0, 1, 0, 1) distinct floats", 1, 1 + 1e-6, 0, 1, 0, 1);
    ORTHO("(0, 1, 0, 1, 1e-45, 0) denormal span", 0, 1, 0, 1, 1e-45, 0);
    ORTHO("(0, 1e-40, 0, 1, 0, 1) denormal span", 0, 1e-40, 0, 1, 0, 1);
    ORTHO("(-1e38, 1e38, -1e38, 1e38, -1e38, 1e38)", -1e38, 1e38, -1e38, 1e38, -1e38, 1e38);
    ORTHO("(3e38, -3e38, 0, 1, 0, 1) span overflows", 3e38, -3e38, 0, 1, 0, 1);
    ORTHO("(1e39, 0, 0, 1, 0, 1) plane overflows the float", 1e39, 0, 0, 1, 0, 1);
    ORTHO("(0, inf, 0, 1, 0, 1)", 0, inf, 0, 1, 0, 1);
    ORTHO("(-inf, inf, 0, 1, 0, 1)", -inf, inf, 0, 1, 0, 1);
    ORTHO("(nan, 1, 0, 1, 0, 1)", nan, 1, 0, 1, 0, 1);
    ORTHO("(0, 1, 0, 1, nan, nan)", 0, 1, 0, 1, nan, nan);
    ORTHO("(-1, 1, -1, 1, 1, -1) near > far", -1, 1, -1, 1, 1, -1);

    FRUSTUM("(-1, 1, -1, 1, 1e-50, 10) near 0 as a float", -1, 1, -1, 1, 1e-50, 10);
    FRUSTUM("(-1, 1, -1, 1, 0, 10)", -1, 1, -1, 1, 0, 10);
    FRUSTUM("(-1, 1, -1, 1, -1, 10)", -1, 1, -1, 1, -1, 10);
    FRUSTUM("(-1, 1, -1, 1, 1, 0)", -1, 1, -1, 1, 1, 0);
    FRUSTUM("(-1, 1, -1, 1, 1, -1e-50) far -0 as a float", -1, 1, -1, 1, 1, -1e-50);
    FRUSTUM("(-1, 1, -1, 1, 1, 1e-50) far 0 as a float", -1, 1, -1, 1, 1, 1e-50);
    FRUSTUM("(-1, 1, -1, 1, 1, 1+1e-9) near == far as floats", -1, 1, -1, 1, 1, 1 + 1e-9);
    FRUSTUM("(1, 1+1e-9, -1, 1, 1, 10) left == right as floats", 1, 1 + 1e-9, -1, 1, 1, 10);
    FRUSTUM("(-1, 1, 2, 2, 1, 10)", -1, 1, 2, 2, 1, 10);
    FRUSTUM("(-1, 1, -1, 1, 1e-40, 10) denormal near", -1, 1, -1, 1, 1e-40, 10);
    FRUSTUM("(-1, 1, -1, 1, 1e-45, 1e-44) denormal near and far", -1, 1, -1, 1, 1e-45, 1e-44);
    FRUSTUM("(-1, 1, -1, 1, 10, 1) near > far", -1, 1, -1, 1, 10, 1);
    FRUSTUM("(-1, 1, -1, 1, nan, 10)", -1, 1, -1, 1, nan, 10);
    FRUSTUM("(nan, 1, -1, 1, 1, 10)", nan, 1, -1, 1, 1, 10);
    FRUSTUM("(-1, 1, -1, 1, 1, inf)", -1, 1, -1, 1, 1, inf);
    FRUSTUM("(-1e38, 1e38, -1, 1, 1e38, 3e38)", -1e38, 1e38, -1, 1, 1e38, 3e38);

    /* Inside glBegin/glEnd: INVALID_OPERATION, unchanged, and the triangle continues. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.2f, 0.1f);
    glVertex3f(-0.83f, -0.71f, 0.0f);
    glOrtho(1, 1, 0, 1, 0, 1);
    glColor3f(0.1f, 0.9f, 0.3f);
    glVertex3f(0.77f, -0.37f, 0.0f);
    glFrustum(-1, 1, -1, 1, 1e-50, 10);
    glColor3f(0.2f, 0.3f, 1.0f);
    glVertex3f(-0.13f, 0.89f, 0.0f);
    glEnd();
    sg_err(OUT, "glOrtho and glFrustum (both also invalid) inside glBegin/glEnd");
    sg_getf(OUT, "modelview after them", GL_MODELVIEW_MATRIX, 16);
    sg_snapshot("inside_begin_end", W, H);

    /* near > far: -2/(f-n) flips sign, so the quad at z = +0.5 (in front by default) is now behind. */
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, 1, -1);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    quad(-0.8f, -0.8f, 0.3f, 0.3f, 0.5f, 1.0f, 0.0f, 0.0f);
    quad(-0.3f, -0.3f, 0.8f, 0.8f, -0.5f, 0.0f, 1.0f, 0.0f);
    sg_snapshot("ortho_near_gt_far", W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    quad(-0.8f, -0.8f, 0.3f, 0.3f, 0.5f, 1.0f, 0.0f, 0.0f);
    quad(-0.3f, -0.3f, 0.8f, 0.8f, -0.5f, 0.0f, 1.0f, 0.0f);
    sg_snapshot("ortho_near_lt_far", W, H);
    glDisable(GL_DEPTH_TEST);

    /* Huge planes, huge object coordinates, small clip coordinates. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1e30, 1e30, -1e30, 1e30, -1e30, 1e30);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT);
    tri(9e29f, 5e29f);
    sg_snapshot("ortho_1e30", W, H);

    /* NaN planes: a NaN matrix, nothing drawn. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(nan, 1, 0, 1, 0, 1);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT);
    tri(1.0f, 0.0f);
    sg_snapshot("ortho_nan", W, H);

    /* A denormal near plane: x and y are scaled by 1e-40, so the triangle is scaled by 1e40 / 1e40 to show. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1e-40, 1e-40, -1e-40, 1e-40, 1e-40, 10);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT);
    tri(1.0f, -1.0f);
    sg_snapshot("frustum_denormal_near", W, H);
    sg_err(OUT, "final error");
    return 0;
}
