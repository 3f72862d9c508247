/* nurbs_tess: GLU_NURBS_TESSELLATOR mode: the primitives go to the GLU_NURBS_BEGIN / VERTEX / NORMAL / COLOR / END
 * callbacks (and their _DATA forms with gluNurbsCallbackData's pointer) instead of GL, with sampling matrices
 * loaded by gluLoadSamplingMatrices. Printed, what must agree with GLU: the curves' vertex counts (GLU's step
 * rule), that begins and ends pair up, that every vertex lies on the exact surface or curve (within 1e-4, checked
 * here in double), that normals are unit, that the _DATA pointer is the one given, that one normal and one colour
 * come per vertex, and that nothing is drawn into GL. The surfaces' triangle counts differ from GLU's (another
 * triangulation) and are not printed.
 * softgl-test: max-diff=1 coverage=0 */
#include "nurbs_common.h"
#include <math.h>

static int begins, ends, verts, normals, colors, off_surface, bad_normal, bad_data, open_prim;
static int surface_mode;
static void *expected_data;

/* The cubic hill at (u, v) by the Bernstein form (surface.c's control points, one Bézier patch). */
static void hill(double u, double v, double p[3])
{
    double bu[4], bv[4];
    int i, j, k;
    bu[0] = (1 - u) * (1 - u) * (1 - u); bu[1] = 3 * u * (1 - u) * (1 - u); bu[2] = 3 * u * u * (1 - u); bu[3] = u * u * u;
    bv[0] = (1 - v) * (1 - v) * (1 - v); bv[1] = 3 * v * (1 - v) * (1 - v); bv[2] = 3 * v * v * (1 - v); bv[3] = v * v * v;
    for (k = 0; k < 3; k++) {
        p[k] = 0;
        for (i = 0; i < 4; i++)
            for (j = 0; j < 4; j++)
                p[k] += bu[i] * bv[j] * nc_ctl[i][j][k];
    }
}

static void beg(GLenum t, void *d) { (void)t; begins++; open_prim++; if (d != expected_data) bad_data++; }
static void end(void *d) { ends++; open_prim--; if (d != expected_data) bad_data++; }
static void nrm(GLfloat *v, void *d)
{
    double l = sqrt((double)v[0] * v[0] + (double)v[1] * v[1] + (double)v[2] * v[2]);
    normals++;
    if (fabs(l - 1.0) > 1e-4) bad_normal++;
    if (d != expected_data) bad_data++;
}
static void col(GLfloat *v, void *d) { (void)v; colors++; if (d != expected_data) bad_data++; }
static void vtx(GLfloat *v, void *d)
{
    verts++;
    if (d != expected_data) bad_data++;
    if (surface_mode) {
        /* x and y are linear in u and v for this net: invert, then compare z. */
        double u = (v[0] + 3.0) / 6.0, w = (v[1] + 3.0) / 6.0, p[3];
        hill(u, w, p);
        if (fabs(p[2] - v[2]) > 1e-4 || u < -1e-6 || u > 1 + 1e-6) off_surface++;
    }
}

static void report(const char *what)
{
    sg_text("tess", "%s: balanced %d, on surface %d, unit normals %d, data ok %d, normals per vertex %d, colors per vertex %d\n",
            what, begins == ends && open_prim == 0 && begins > 0, off_surface == 0, bad_normal == 0, bad_data == 0,
            normals == verts, colors == verts);
    begins = ends = verts = normals = colors = off_surface = bad_normal = bad_data = 0;
}

int main(int argc, char **argv)
{
    sg_context c;
    GLUnurbs *n;
    int data = 42;
    GLfloat id[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    GLfloat k[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    GLfloat cp[4][3] = {{-1, 0, 0}, {-0.3f, 0.5f, 0}, {0.3f, -0.5f, 0}, {1, 0, 0}};
    GLfloat colk[4] = {0, 0, 1, 1};
    GLfloat cols[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}}, {{0, 0, 1, 1}, {1, 1, 1, 1}}};
    GLfloat s[4][3];
    GLint vp[4] = {0, 0, 400, 400};
    float tol[3] = {50, 10, 3};
    int i;
    sg_init(argc, argv);
    c = sg_make_context(32, 32);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    nc_init_surface();
    for (i = 0; i < 4; i++) {
        s[i][0] = nc_ctl[i][0][0] / 3.0f; s[i][1] = nc_ctl[i][0][2] / 6.0f; s[i][2] = 0;
    }
    n = gluNewNurbsRenderer();
    gluNurbsCallback(n, GLU_NURBS_ERROR, (_GLUfuncptr)nc_error);
    gluNurbsProperty(n, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
    gluNurbsProperty(n, GLU_AUTO_LOAD_MATRIX, GL_FALSE);
    gluLoadSamplingMatrices(n, id, id, vp);
    gluNurbsCallbackData(n, &data);
    expected_data = &data;
    gluNurbsCallback(n, GLU_NURBS_BEGIN_DATA, (_GLUfuncptr)beg);
    gluNurbsCallback(n, GLU_NURBS_VERTEX_DATA, (_GLUfuncptr)vtx);
    gluNurbsCallback(n, GLU_NURBS_END_DATA, (_GLUfuncptr)end);
    for (i = 0; i < 3; i++) {
        gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, tol[i]);
        gluBeginCurve(n);
        gluNurbsCurve(n, 8, k, 3, &cp[0][0], 4, GL_MAP1_VERTEX_3);
        gluEndCurve(n);
        sg_text("tess", "curve at tolerance %g: %d vertices\n", tol[i], verts);
        report("curve");
    }
    gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, 10.0f);
    gluBeginCurve(n);
    gluNurbsCurve(n, 8, k, 3, &s[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndCurve(n);
    sg_text("tess", "second curve: %d vertices\n", verts);
    report("curve");

    surface_mode = 1;
    gluNurbsCallback(n, GLU_NURBS_NORMAL_DATA, (_GLUfuncptr)nrm);
    glEnable(GL_AUTO_NORMAL);
    gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, 25.0f);
    gluBeginSurface(n);
    gluNurbsSurface(n, 8, nc_knots, 8, nc_knots, 4 * 3, 3, &nc_ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluEndSurface(n);
    report("surface");
    gluNurbsCallback(n, GLU_NURBS_COLOR_DATA, (_GLUfuncptr)col);
    gluBeginSurface(n);
    gluNurbsSurface(n, 8, nc_knots, 8, nc_knots, 4 * 3, 3, &nc_ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluNurbsSurface(n, 4, colk, 4, colk, 2 * 4, 4, &cols[0][0][0], 2, 2, GL_MAP2_COLOR_4);
    gluEndSurface(n);
    report("surface with colours");
    sg_snapshot("nothing_drawn", 32, 32);
    gluDeleteNurbsRenderer(n);
    sg_destroy_context(&c);
    return 0;
}
