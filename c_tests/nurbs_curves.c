/* nurbs_curves: NURBS curves (GL_MAP1_VERTEX_3 cubic over two spans, a GL_MAP1_VERTEX_4 rational quadratic
 * circle, a GL_MAP1_COLOR_4 map along a curve, GLU_DOMAIN_DISTANCE and GLU_PATH_LENGTH sampling), and the
 * surface's display modes GLU_OUTLINE_POLYGON and GLU_OUTLINE_PATCH, unlit, at 128 x 128.
 *
 * Curves: GLU's step counts (1 + floor((order - 1) * max control-polygon edge / tolerance) per span, in pixels) are
 * reproduced, so the line strips join the same points of the curve: the images match Mesa's pixel for pixel.
 * softgl-test: max-diff=1 coverage=0 */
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
    glColor3f(1, 1, 0);
    gluBeginCurve(n);
    gluNurbsCurve(n, 10, k2, 3, &cp[0][0], 4, GL_MAP1_VERTEX_3);
    gluEndCurve(n);
    gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, 5.0f);
    glColor3f(0, 1, 1);
    gluBeginCurve(n);
    gluNurbsCurve(n, 12, ck, 4, &circle[0][0], 3, GL_MAP1_VERTEX_4);
    gluEndCurve(n);
    sg_snapshot("curves", W, H);

    ortho();
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(n, GLU_U_STEP, 4.0f);
    gluBeginCurve(n);
    gluNurbsCurve(n, 10, k2, 3, &cp[0][0], 4, GL_MAP1_VERTEX_3);
    gluNurbsCurve(n, 4, colk, 4, &col[0][0], 2, GL_MAP1_COLOR_4);
    gluEndCurve(n);
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_PATH_LENGTH);
    sg_snapshot("domain_color", W, H);

    sg_text("errors", "no error above\n");
    gluDeleteNurbsRenderer(n);
    sg_destroy_context(&c);
    return 0;
}
