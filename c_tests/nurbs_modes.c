/* nurbs_modes: the surface's display modes GLU_OUTLINE_POLYGON and GLU_OUTLINE_PATCH, unlit, at 128 x 128.
 *
 * GLU_OUTLINE_PATCH (each Bézier patch's boundary, sampled as GLU samples its border) matches Mesa's image pixel
 * for pixel. GLU_OUTLINE_POLYGON: Mesa's GLU draws the same samples as in GLU_FILL, its interior grids by
 * glEvalMesh2(GL_LINE) (grid lines, no diagonals) and the rings joining each piece's boundary samples to its grid
 * as triangles in polygon mode GL_LINE; softgl draws its grid's lines (a feedback-mode probe of Mesa gave the same
 * u and v sample sets in both modes). KNOWN DEVIATION: softgl has no boundary rings (see CONFORMANCE.md), so the
 * ring triangles' edges along the pieces' borders (the surface's edges and the line across its middle where GLU
 * splits it) are Mesa's only. Measured: outline_polygon PSNR 15.7 dB, 445 pixels covered by one side only,
 * max-diff 0 where both draw (before grid lines, with softgl's triangles in GL_LINE: 11.1 dB, 1278).
 * softgl-test: max-diff=1 coverage=450 psnr=15.5 */
#include "nurbs_common.h"

#define W 128
#define H 128

static void ortho(void)
{
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4, 4, -4, 4, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    sg_context c;
    GLUnurbs *n;
    GLfloat k2[10] = {0, 0, 0, 0, 0.5f, 1, 1, 1, 1, 1};
    GLfloat cp[6][3] = {{-3, -3, 0}, {-2, 3, 0}, {0, -2, 0}, {1, 3, 0}, {2, -3, 0}, {3, 2, 0}};
    GLfloat ck[12] = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    GLfloat circle[9][4];
    GLfloat col[2][4] = {{1, 0, 0, 1}, {0, 0, 1, 1}};
    GLfloat colk[4] = {0, 0, 1, 1};
    float cx[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1}, cy[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
    int i;
    for (i = 0; i < 9; i++) {
        float w = (i % 2) ? 0.70710678f : 1.0f;
        circle[i][0] = 2.5f * cx[i] * w;
        circle[i][1] = 2.5f * cy[i] * w;
        circle[i][2] = 0;
        circle[i][3] = w;
    }
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    nc_init_surface();
    n = gluNewNurbsRenderer();
    gluNurbsCallback(n, GLU_NURBS_ERROR, (_GLUfuncptr)nc_error);

    ortho();
    glColor3f(1, 1, 1);
    gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, 25.0f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    gluNurbsProperty(n, GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON);
    gluBeginSurface(n);
    gluNurbsSurface(n, 8, nc_knots, 8, nc_knots, 4 * 3, 3, &nc_ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluEndSurface(n);
    sg_snapshot("outline_polygon", W, H);

    ortho();
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    gluNurbsProperty(n, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
    gluBeginSurface(n);
    gluNurbsSurface(n, 8, nc_knots, 8, nc_knots, 4 * 3, 3, &nc_ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluEndSurface(n);
    sg_snapshot("outline_patch", W, H);

    sg_text("errors", "no error above\n");
    gluDeleteNurbsRenderer(n);
    sg_destroy_context(&c);
    return 0;
}
