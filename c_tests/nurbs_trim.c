/* nurbs_trim: the OpenGL Programming Guide's trim.c: surface.c's hill trimmed by an outer counter-clockwise
 * piecewise-linear square and an inner clockwise loop made of a NURBS curve (GLU_MAP1_TRIM_2) and a gluPwlCurve;
 * then a rational trim curve (GLU_MAP1_TRIM_3, a circle hole) and two holes, lit.
 *
 * The trimmed region is the same as GLU's; the triangles along the trim curves are not (GLU's monotone polygon
 * triangulation against softgl's cells clipped to the loops), and the trim curves are sampled differently, so
 * pixels along them are covered by one side only. Measured (max channel difference, share over 1 LSB, pixels
 * covered by one side only, PSNR): trim 94, 4.47 %, 132, 24.9 dB; circle_hole 94, 4.57 %, 19, 29.0 dB. The
 * tolerance below is the worst figures rounded.
 * softgl-test: max-diff=100 coverage=140 psnr=24.5 */
#include "nurbs_common.h"

#define W 160
#define H 160

int main(int argc, char **argv)
{
    sg_context c;
    GLUnurbs *n;
    GLfloat edge[5][2] = {{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}, {0.0f, 1.0f}, {0.0f, 0.0f}};
    GLfloat curve_pt[4][2] = {{0.25f, 0.5f}, {0.25f, 0.75f}, {0.75f, 0.75f}, {0.75f, 0.5f}};
    GLfloat curve_knots[8] = {0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat pwl_pt[3][2] = {{0.75f, 0.5f}, {0.5f, 0.25f}, {0.25f, 0.5f}};
    /* A circle of radius 0.15 about (0.5, 0.5), clockwise: rational quadratic, 9 points. */
    GLfloat circle[9][3];
    GLfloat circle_knots[12] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    int i;
    const float s = 0.70710678f;
    float cx[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1}, cy[9] = {0, -1, -1, -1, 0, 1, 1, 1, 0};
    for (i = 0; i < 9; i++) {
        float w = (i % 2) ? s : 1.0f;
        circle[i][0] = (0.5f + 0.15f * cx[i]) * w;
        circle[i][1] = (0.5f + 0.15f * cy[i]) * w;
        circle[i][2] = w;
    }
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    nc_init_surface();
    n = gluNewNurbsRenderer();
    gluNurbsCallback(n, GLU_NURBS_ERROR, (_GLUfuncptr)nc_error);
    gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, 25.0f);

    nc_setup_lit(W, H);
    gluBeginSurface(n);
    gluNurbsSurface(n, 8, nc_knots, 8, nc_knots, 4 * 3, 3, &nc_ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluBeginTrim(n);
    gluPwlCurve(n, 5, &edge[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(n);
    gluBeginTrim(n);
    gluNurbsCurve(n, 8, curve_knots, 2, &curve_pt[0][0], 4, GLU_MAP1_TRIM_2);
    gluPwlCurve(n, 3, &pwl_pt[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(n);
    gluEndSurface(n);
    sg_snapshot("trim", W, H);

    nc_setup_lit(W, H);
    gluBeginSurface(n);
    gluNurbsSurface(n, 8, nc_knots, 8, nc_knots, 4 * 3, 3, &nc_ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluBeginTrim(n);
    gluPwlCurve(n, 5, &edge[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(n);
    gluBeginTrim(n);
    gluNurbsCurve(n, 12, circle_knots, 3, &circle[0][0], 3, GLU_MAP1_TRIM_3);
    gluEndTrim(n);
    gluEndSurface(n);
    sg_snapshot("circle_hole", W, H);

    sg_text("errors", "no error above\n");
    gluDeleteNurbsRenderer(n);
    sg_destroy_context(&c);
    return 0;
}
