/* extreme_glu_project: gluProject and gluUnProject at the edges, as Mesa's GLU 9.0.2 computes them in double.
 * gluProject: points behind the eye (GL_TRUE, mirrored, winz > 1), exactly on the eye plane (clip w == 0: GL_FALSE,
 * outputs untouched), w tiny (1e-12, 1e-300: huge but finite results), coordinates of 1e300 (finite) and 1.7e308
 * (clip z overflows to inf, still GL_TRUE), NaN and inf input (NaN out, GL_TRUE), zero and negative viewports, and
 * glDepthRange being ignored.
 * gluUnProject: singular modelview (a zero row, scale (1,1,0)), singular projection (zero matrix), invertible
 * matrices whose determinant under- or overflows double (scale 1e-100: det 1e-400 = 0, GL_FALSE; scale 1e100: det
 * inf, the inverse is all zeros, out.w == 0, GL_FALSE), a result with w == 0 (GL_FALSE), winz outside [0, 1], NaN
 * input and a zero viewport (GL_TRUE with non-finite output); and project -> unproject round trips with near 1e-6 /
 * far 1e12 projections, to 6 significant digits.
 * The return value is printed always, the outputs as %.9g for gluProject (the same sums in the same order) and as
 * %.6g for gluUnProject (the inverse may be computed by another expansion; digits beyond 6 are rounding noise).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "glu_project"

static const GLint vp[4] = {10, 20, 100, 50};
static GLdouble ident[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
static GLdouble proj[16];

static void project(const char *label, double x, double y, double z, const GLdouble *m, const GLdouble *p,
                    const GLint *v)
{
    GLdouble wx = -777.0, wy = -777.0, wz = -777.0;
    GLdouble out[3];
    GLint r = gluProject(x, y, z, m, p, v, &wx, &wy, &wz);
    out[0] = wx;
    out[1] = wy;
    out[2] = wz;
    sg_text(OUT, "gluProject %s: %d\n", label, (int)r);
    sg_doubles(OUT, "  window", out, 3);
}

static void fmt6(char *buf, size_t n, double v)
{
    if (v != v)
        snprintf(buf, n, "nan");
    else if (v == 0.0)
        snprintf(buf, n, "0");
    else
        snprintf(buf, n, "%.6g", v);
}

static void unproject(const char *label, double x, double y, double z, const GLdouble *m, const GLdouble *p,
                      const GLint *v)
{
    GLdouble ox = -777.0, oy = -777.0, oz = -777.0;
    char a[40], b[40], c[40];
    GLint r = gluUnProject(x, y, z, m, p, v, &ox, &oy, &oz);
    fmt6(a, sizeof a, ox);
    fmt6(b, sizeof b, oy);
    fmt6(c, sizeof c, oz);
    sg_text(OUT, "gluUnProject %s: %d, object %s %s %s\n", label, (int)r, a, b, c);
}

static void perspective(double fovy, double aspect, double n, double f, GLdouble *out)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(fovy, aspect, n, f);
    glGetDoublev(GL_PROJECTION_MATRIX, out);
}

static void round_trip(const char *label, double x, double y, double z, const GLdouble *m, const GLdouble *p)
{
    GLdouble wx = -777.0, wy = -777.0, wz = -777.0;
    char buf[200];
    GLint r = gluProject(x, y, z, m, p, vp, &wx, &wy, &wz);
    snprintf(buf, sizeof buf, "round trip %s (project %d, winz %.6f)", label, (int)r, wz);
    unproject(buf, wx, wy, wz, m, p, vp);
}

int main(int argc, char **argv)
{
    double zero = 0.0;
    double inf, nan;
    GLdouble m[16], p[16], near_far[16];
    static const GLint zero_vp[4] = {0, 0, 0, 0};
    static const GLint neg_vp[4] = {5, 5, -100, -50};
    int i;

    sg_init(argc, argv);
    sg_make_context(8, 8);
    inf = 1.0 / zero;
    nan = zero / zero;
    perspective(90.0, 2.0, 1.0, 10.0, proj);

    project("in front (z -2)", 0.5, 0.25, -2.0, ident, proj, vp);
    project("behind the eye (z +1)", 0.5, 0.25, 1.0, ident, proj, vp);
    project("behind the eye (z +1e6)", 0.5, 0.25, 1e6, ident, proj, vp);
    project("on the eye plane (w == 0)", 0.5, 0.25, 0.0, ident, proj, vp);
    project("on the eye plane far off axis (w == 0)", 1e300, -1e300, 0.0, ident, proj, vp);
    project("w = 1e-12", 0.5, 0.25, -1e-12, ident, proj, vp);
    project("w = -1e-12", 0.5, 0.25, 1e-12, ident, proj, vp);
    project("w = 1e-300", 0.5, 0.25, -1e-300, ident, proj, vp);
    project("coordinates 1e300", 1e300, 1e300, -1e300, ident, proj, vp);
    project("coordinates 1.7e308 (clip z overflows)", 1.7e308, 1.7e308, -1.7e308, ident, proj, vp);
    project("NaN x", nan, 0.25, -2.0, ident, proj, vp);
    project("inf x", inf, 0.25, -2.0, ident, proj, vp);
    project("-inf z", 0.5, 0.25, -inf, ident, proj, vp);
    project("zero viewport", 0.5, 0.25, -2.0, ident, proj, zero_vp);
    project("negative viewport", 0.5, 0.25, -2.0, ident, proj, neg_vp);
    glDepthRange(0.25, 0.5);
    project("with glDepthRange(0.25, 0.5), which GLU ignores", 0.5, 0.25, -2.0, ident, proj, vp);
    glDepthRange(0.0, 1.0);

    /* Singular and ill-scaled matrices. */
    for (i = 0; i < 16; i++)
        m[i] = ident[i];
    m[1] = m[5] = m[9] = m[13] = 0.0; /* second row zero */
    unproject("modelview with a zero row", 30.0, 40.0, 0.5, m, proj, vp);
    for (i = 0; i < 16; i++)
        m[i] = ident[i];
    m[10] = 0.0; /* scale (1, 1, 0) */
    unproject("modelview scale (1, 1, 0)", 30.0, 40.0, 0.5, m, proj, vp);
    for (i = 0; i < 16; i++)
        p[i] = 0.0;
    unproject("zero projection", 30.0, 40.0, 0.5, ident, p, vp);
    for (i = 0; i < 16; i++)
        m[i] = ident[i] * 1e-100;
    unproject("modelview scaled 1e-100 (det underflows)", 30.0, 40.0, 0.5, m, proj, vp);
    for (i = 0; i < 16; i++)
        m[i] = ident[i] * 1e100;
    unproject("modelview scaled 1e100 (det overflows)", 30.0, 40.0, 0.5, m, proj, vp);
    for (i = 0; i < 16; i++)
        m[i] = ident[i] * 1e-50;
    unproject("modelview scaled 1e-50 (det 1e-200)", 30.0, 40.0, 0.5, m, proj, vp);
    for (i = 0; i < 16; i++)
        p[i] = ident[i];
    p[11] = 1.0; /* clip w = z + w: the inverse gives object w = 1 - ndc z, which is 0 at winz 1 */
    unproject("result w == 0 (winz 1)", 60.0, 45.0, 1.0, ident, p, vp);
    unproject("result w == 1e-12 (winz 1 - 5e-13)", 60.0, 45.0, 1.0 - 5e-13, ident, p, vp);
    unproject("winz -1e6", 30.0, 40.0, -1e6, ident, proj, vp);
    unproject("winz 1e6", 30.0, 40.0, 1e6, ident, proj, vp);
    unproject("winz 0", 30.0, 40.0, 0.0, ident, proj, vp);
    unproject("winz 1", 30.0, 40.0, 1.0, ident, proj, vp);
    unproject("NaN winx", nan, 40.0, 0.5, ident, proj, vp);
    unproject("zero viewport", 30.0, 40.0, 0.5, ident, proj, zero_vp);

    /* Round trips through extreme near/far ratios. */
    perspective(60.0, 1.0, 1e-6, 1e12, near_far);
    round_trip("near 1e-6 far 1e12, z -1", 0.3, -0.2, -1.0, ident, near_far);
    round_trip("near 1e-6 far 1e12, z -1e-5", 3e-6, -2e-6, -1e-5, ident, near_far);
    perspective(60.0, 1.0, 1e-3, 1e6, near_far);
    round_trip("near 1e-3 far 1e6, z -10", 3.0, -2.0, -10.0, ident, near_far);
    round_trip("near 1e-3 far 1e6, z -0.01", 0.003, -0.002, -0.01, ident, near_far);
    sg_err(OUT, "final error");
    return 0;
}
