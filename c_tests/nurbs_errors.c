/* nurbs_errors: GLU 1.3's NURBS errors through the GLU_NURBS_ERROR callback, as Mesa GLU 9.0.2 reports them: the
 * defaults of gluGetNurbsProperty, bad property values (GLU_INVALID_VALUE, GLU_INVALID_ENUM), the state machine's
 * missing begins and ends (GLU_NURBS_ERROR6, 7, 9, 13, 15, 17, 18, 19, 27), knot-vector errors (1 to 5, each
 * followed by the empty curve's 9), NULL control points (36), negative strides (34), unknown types (35), bad
 * gluPwlCurve arguments (22, 33), and gluNurbsCallback with an unknown `which`
 * (NULL objects crash Mesa's GLU; softgl's no-ops are tested by tests/glu_nurbs_ffi.rs).
 * softgl-test: max-diff=1 coverage=0 */
#include "nurbs_common.h"

static void props(GLUnurbs *n)
{
    GLenum p[] = {GLU_SAMPLING_METHOD, GLU_SAMPLING_TOLERANCE, GLU_PARAMETRIC_TOLERANCE, GLU_U_STEP, GLU_V_STEP,
                  GLU_DISPLAY_MODE, GLU_CULLING, GLU_AUTO_LOAD_MATRIX, GLU_NURBS_MODE, 12345};
    int i;
    for (i = 0; i < 10; i++) {
        GLfloat v = -7.0f;
        gluGetNurbsProperty(n, p[i], &v);
        sg_text(nc_out, "property %u = %.9g\n", p[i], v);
    }
}

int main(int argc, char **argv)
{
    sg_context c;
    GLUnurbs *n;
    GLfloat k[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    GLfloat cp[4][3] = {{0, 0, 0}, {1, 1, 0}, {2, -1, 0}, {3, 0, 0}};
    GLfloat pts[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 0}};
    sg_init(argc, argv);
    c = sg_make_context(16, 16);
    n = gluNewNurbsRenderer();
    gluNurbsCallback(n, GLU_NURBS_ERROR, (_GLUfuncptr)nc_error);
    sg_text(nc_out, "defaults\n");
    props(n);
    sg_text(nc_out, "bad values\n");
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, 5.0f);
    gluNurbsProperty(n, GLU_DISPLAY_MODE, 5.0f);
    gluNurbsProperty(n, GLU_NURBS_MODE, 5.0f);
    gluNurbsProperty(n, 4444, 1.0f);
    gluNurbsProperty(n, GLU_CULLING, 7.0f);
    gluNurbsProperty(n, GLU_AUTO_LOAD_MATRIX, 7.0f);
    gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, 12.5f);
    gluNurbsProperty(n, GLU_PARAMETRIC_TOLERANCE, 0.25f);
    gluNurbsProperty(n, GLU_U_STEP, 33.0f);
    gluNurbsProperty(n, GLU_V_STEP, 44.0f);
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, (GLfloat)GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(n, GLU_DISPLAY_MODE, (GLfloat)GLU_OUTLINE_PATCH);
    gluNurbsProperty(n, GLU_NURBS_MODE, (GLfloat)GLU_NURBS_TESSELLATOR);
    props(n);
    gluNurbsProperty(n, GLU_NURBS_MODE, (GLfloat)GLU_NURBS_RENDERER);
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, (GLfloat)GLU_PARAMETRIC_ERROR);
    props(n);
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, (GLfloat)GLU_OBJECT_PATH_LENGTH);
    props(n);
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, (GLfloat)GLU_OBJECT_PARAMETRIC_ERROR);
    props(n);
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, (GLfloat)GLU_PATH_LENGTH);
    gluNurbsProperty(n, GLU_DISPLAY_MODE, (GLfloat)GLU_FILL);
    sg_text(nc_out, "bad callback\n");
    gluNurbsCallback(n, 777, (_GLUfuncptr)nc_error);
    sg_text(nc_out, "state\n");
    gluEndSurface(n);
    gluEndCurve(n);
    gluEndTrim(n);
    gluBeginTrim(n);
    gluEndTrim(n);
    gluEndSurface(n);
    sg_text(nc_out, "nested\n");
    gluBeginSurface(n);
    gluBeginSurface(n);
    gluEndSurface(n);
    gluBeginCurve(n);
    gluBeginCurve(n);
    gluEndCurve(n);
    sg_text(nc_out, "pwl outside a trim\n");
    gluPwlCurve(n, 4, &pts[0][0], 2, GLU_MAP1_TRIM_2);
    gluPwlCurve(n, 4, &pts[0][0], 2, GL_MAP1_VERTEX_3);
    gluPwlCurve(n, -1, &pts[0][0], 2, GLU_MAP1_TRIM_2);
    gluPwlCurve(n, 4, &pts[0][0], 2, 999);
    sg_text(nc_out, "knots\n");
    gluBeginCurve(n); gluNurbsCurve(n, 8, k, 3, &cp[0][0], 0, GL_MAP1_VERTEX_3); gluEndCurve(n);
    gluBeginCurve(n); gluNurbsCurve(n, 8, k, 3, &cp[0][0], 25, GL_MAP1_VERTEX_3); gluEndCurve(n);
    gluBeginCurve(n); gluNurbsCurve(n, 7, k, 3, &cp[0][0], 4, GL_MAP1_VERTEX_3); gluEndCurve(n);
    {
        GLfloat kk[8] = {0, 0, 0, 0, 0, 0, 0, 0};
        gluBeginCurve(n); gluNurbsCurve(n, 8, kk, 3, &cp[0][0], 4, GL_MAP1_VERTEX_3); gluEndCurve(n);
    }
    {
        GLfloat kk[8] = {0, 0, 0, 0, 1, 0.5f, 1, 1};
        gluBeginCurve(n); gluNurbsCurve(n, 8, kk, 3, &cp[0][0], 2, GL_MAP1_VERTEX_3); gluEndCurve(n);
    }
    {
        GLfloat kk[8] = {0, 0, 0, 0, 0, 1, 1, 1};
        gluBeginCurve(n); gluNurbsCurve(n, 8, kk, 3, &cp[0][0], 3, GL_MAP1_VERTEX_3); gluEndCurve(n);
    }
    sg_text(nc_out, "data\n");
    gluBeginCurve(n); gluNurbsCurve(n, 8, k, 3, NULL, 4, GL_MAP1_VERTEX_3); gluEndCurve(n);
    gluBeginCurve(n); gluNurbsCurve(n, 8, k, -3, &cp[0][0], 4, GL_MAP1_VERTEX_3); gluEndCurve(n);
    gluBeginCurve(n); gluNurbsCurve(n, 8, k, 3, &cp[0][0], 4, 999); gluEndCurve(n);
    gluBeginSurface(n);
    gluNurbsSurface(n, 8, k, 8, k, -12, 3, &cp[0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluEndSurface(n);
    gluBeginSurface(n);
    gluNurbsSurface(n, 8, k, 8, k, 12, 3, &cp[0][0], 4, 4, 999);
    gluEndSurface(n);
    gluBeginSurface(n);
    gluNurbsSurface(n, 8, k, 8, k, 12, 3, &cp[0][0], 4, 5, GL_MAP2_VERTEX_3);
    gluEndSurface(n);
    sg_text(nc_out, "empty\n");
    gluBeginCurve(n); gluEndCurve(n);
    gluBeginSurface(n); gluEndSurface(n);
    sg_text(nc_out, "done\n");
    gluDeleteNurbsRenderer(n);
    sg_destroy_context(&c);
    return 0;
}
