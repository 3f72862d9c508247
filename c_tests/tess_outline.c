/* tess_outline: GLU_TESS_BOUNDARY_ONLY (GL_LINE_LOOPs around the region the winding rule selects) for the star
 * under ODD, NONZERO and ABS_GEQ_TWO, a square with a hole and two overlapping squares; and the edge-flag
 * callback (separate GL_TRIANGLES, boundary edges flagged) drawn with glPolygonMode(GL_LINE): only the region's
 * boundary appears, never an interior edge of the triangulation. The primitive types seen are printed (line loops,
 * separate triangles).
 * softgl-test: max-diff=1 coverage=0 */
#include "tess_common.h"

#define W 96
#define H 96
#define PI 3.14159265358979323846

static GLdouble star[5][3];
static GLdouble shapes[8][3] = {{10.37, 8.21, 0}, {85.63, 8.21, 0}, {85.63, 86.77, 0}, {10.37, 86.77, 0},
                                {30.29, 27.43, 0}, {30.29, 60.19, 0}, {62.71, 60.19, 0}, {62.71, 27.43, 0}};
static GLdouble overlap[8][3] = {{6.21, 8.33, 0}, {60.17, 8.33, 0}, {60.17, 65.71, 0}, {6.21, 65.71, 0},
                                 {30.39, 32.13, 0}, {88.63, 32.13, 0}, {88.63, 90.27, 0}, {30.39, 90.27, 0}};
static unsigned seen_types;

static void GLAPIENTRY begin_seen(GLenum type)
{
    seen_types |= 1u << type;
    glBegin(type);
}

static void draw(GLUtesselator *t, const char *name, GLdouble (*v)[3], const int *counts, int n, GLenum rule)
{
    glClear(GL_COLOR_BUFFER_BIT);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, rule);
    seen_types = 0;
    glColor3f(0.9f, 0.9f, 0.3f);
    tess_polygon(t, v, counts, n);
    sg_snapshot(name, W, H);
    /* Filled without edge flags, GLU's choice of fans and strips is not compared (softgl gives GL_TRIANGLES). */
    if (strncmp(name, "filled", 6) != 0)
        sg_text("types", "%s: primitives 0x%x\n", name, seen_types);
    tess_print_requests("requests", name);
}

int main(int argc, char **argv)
{
    static const int five[1] = {5}, two[2] = {4, 4};
    GLUtesselator *t;
    GLdouble v = -1;
    int i;

    sg_init(argc, argv);
    tess_view(W, H);
    tess_errors_to = "errors";
    for (i = 0; i < 5; i++) {
        double a = PI / 2 + i * 4 * PI / 5;
        star[i][0] = 48.37 + 41.13 * cos(a);
        star[i][1] = 46.61 + 41.13 * sin(a);
        star[i][2] = 0;
    }

    t = tess_new(0);
    gluTessCallback(t, GLU_TESS_BEGIN, (_GLUfuncptr)begin_seen);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
    gluGetTessProperty(t, GLU_TESS_BOUNDARY_ONLY, &v);
    sg_doubles("types", "GLU_TESS_BOUNDARY_ONLY", &v, 1);
    draw(t, "boundary_star_odd", star, five, 1, GLU_TESS_WINDING_ODD);
    draw(t, "boundary_star_nonzero", star, five, 1, GLU_TESS_WINDING_NONZERO);
    draw(t, "boundary_star_abs_geq_two", star, five, 1, GLU_TESS_WINDING_ABS_GEQ_TWO);
    draw(t, "boundary_hole", shapes, two, 2, GLU_TESS_WINDING_ODD);
    draw(t, "boundary_overlap_odd", overlap, two, 2, GLU_TESS_WINDING_ODD);
    draw(t, "boundary_overlap_nonzero", overlap, two, 2, GLU_TESS_WINDING_NONZERO);
    gluDeleteTess(t);

    /* Edge flags: separate triangles, the boundary drawn in GL_LINE mode. */
    t = tess_new(1);
    gluTessCallback(t, GLU_TESS_BEGIN, (_GLUfuncptr)begin_seen);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    draw(t, "edges_star_odd", star, five, 1, GLU_TESS_WINDING_ODD);
    draw(t, "edges_star_positive", star, five, 1, GLU_TESS_WINDING_POSITIVE);
    draw(t, "edges_hole", shapes, two, 2, GLU_TESS_WINDING_ODD);
    draw(t, "edges_overlap_nonzero", overlap, two, 2, GLU_TESS_WINDING_NONZERO);
    draw(t, "edges_overlap_abs_geq_two", overlap, two, 2, GLU_TESS_WINDING_ABS_GEQ_TWO);
    /* Removing the edge-flag callback brings back fans and strips; filled, the region is unchanged. */
    gluTessCallback(t, GLU_TESS_EDGE_FLAG, NULL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    draw(t, "filled_overlap_nonzero", overlap, two, 2, GLU_TESS_WINDING_NONZERO);
    gluDeleteTess(t);
    sg_text("errors", "done\n");
    return 0;
}
