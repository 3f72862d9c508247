/* tess_fill: gluTess* polygons drawn filled in flat colours: a convex polygon, a concave one (one reflex vertex
 * and a deep notch), a square with a square hole given as two contours (the hole clockwise under ODD and NONZERO,
 * then counter-clockwise under ODD, NONZERO and ABS_GEQ_TWO), and two overlapping contours under each of the five
 * winding rules (the second contour reversed for NEGATIVE, with gluTessNormal(0, 0, 1)). Coordinates avoid pixel
 * centres: only the region matters, not which triangles tile it.
 * softgl-test: max-diff=1 coverage=0 */
#include "tess_common.h"

#define W 96
#define H 96

static GLdouble convex[6][3] = {{8.31, 6.17, 0}, {40.73, 9.41, 0}, {52.19, 30.37, 0},
                                {38.61, 50.83, 0}, {14.27, 46.69, 0}, {4.43, 27.11, 0}};
static GLdouble concave[9][3] = {{54.13, 4.37, 0}, {91.41, 6.29, 0}, {89.17, 44.63, 0}, {74.39, 20.21, 0},
                                 {70.11, 46.27, 0}, {61.23, 21.59, 0}, {56.77, 43.91, 0}, {50.37, 30.13, 0},
                                 {63.29, 14.71, 0}};
static GLdouble ring[8][3];
static GLdouble overlap[8][3] = {{6.21, 54.33, 0}, {40.17, 54.33, 0}, {40.17, 85.71, 0}, {6.21, 85.71, 0},
                                 {22.39, 62.13, 0}, {56.63, 62.13, 0}, {56.63, 92.27, 0}, {22.39, 92.27, 0}};

static void square(GLdouble (*v)[3], double x0, double y0, double x1, double y1, int ccw)
{
    double xs[4] = {x0, x1, x1, x0}, ys[4] = {y0, y0, y1, y1};
    int i;
    for (i = 0; i < 4; i++) {
        int k = ccw ? i : 3 - i;
        v[i][0] = xs[k];
        v[i][1] = ys[k];
        v[i][2] = 0;
    }
}

static void draw(GLUtesselator *t, const char *name, GLdouble (*v)[3], const int *counts, int n, GLenum rule)
{
    glClear(GL_COLOR_BUFFER_BIT);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, rule);
    glColor3f(0.2f, 0.8f, 0.4f);
    tess_polygon(t, v, counts, n);
    sg_snapshot(name, W, H);
    tess_print_requests("requests", name);
}

int main(int argc, char **argv)
{
    static const int six[1] = {6}, nine[1] = {9}, two[2] = {4, 4};
    GLUtesselator *t;
    int i;

    sg_init(argc, argv);
    tess_view(W, H);
    tess_errors_to = "errors";
    t = tess_new(0);

    /* Convex and concave side by side, in one image each and together. */
    draw(t, "convex", convex, six, 1, GLU_TESS_WINDING_ODD);
    draw(t, "concave", concave, nine, 1, GLU_TESS_WINDING_ODD);

    /* A square with a hole: outer CCW, the hole CW (the usual form), then CCW. */
    square(ring, 10.37, 8.21, 85.63, 86.77, 1);
    square(ring + 4, 30.29, 27.43, 62.71, 60.19, 0);
    draw(t, "hole_cw_odd", ring, two, 2, GLU_TESS_WINDING_ODD);
    draw(t, "hole_cw_nonzero", ring, two, 2, GLU_TESS_WINDING_NONZERO);
    square(ring + 4, 30.29, 27.43, 62.71, 60.19, 1);
    draw(t, "hole_ccw_odd", ring, two, 2, GLU_TESS_WINDING_ODD);
    draw(t, "hole_ccw_nonzero", ring, two, 2, GLU_TESS_WINDING_NONZERO);
    draw(t, "hole_ccw_abs_geq_two", ring, two, 2, GLU_TESS_WINDING_ABS_GEQ_TWO);

    /* Overlapping squares, both CCW, under each rule. */
    draw(t, "overlap_odd", overlap, two, 2, GLU_TESS_WINDING_ODD);
    draw(t, "overlap_nonzero", overlap, two, 2, GLU_TESS_WINDING_NONZERO);
    draw(t, "overlap_positive", overlap, two, 2, GLU_TESS_WINDING_POSITIVE);
    draw(t, "overlap_negative", overlap, two, 2, GLU_TESS_WINDING_NEGATIVE);
    draw(t, "overlap_abs_geq_two", overlap, two, 2, GLU_TESS_WINDING_ABS_GEQ_TWO);
    /* With the normal given and the second square reversed: windings +1 and -1, nothing where they overlap. */
    for (i = 0; i < 2; i++) {
        GLdouble tmp[3];
        memcpy(tmp, overlap[4 + i], sizeof tmp);
        memcpy(overlap[4 + i], overlap[7 - i], sizeof tmp);
        memcpy(overlap[7 - i], tmp, sizeof tmp);
    }
    gluTessNormal(t, 0, 0, 1);
    draw(t, "reversed_odd", overlap, two, 2, GLU_TESS_WINDING_ODD);
    draw(t, "reversed_positive", overlap, two, 2, GLU_TESS_WINDING_POSITIVE);
    draw(t, "reversed_negative", overlap, two, 2, GLU_TESS_WINDING_NEGATIVE);
    draw(t, "reversed_nonzero", overlap, two, 2, GLU_TESS_WINDING_NONZERO);
    /* The normal pointing down flips every winding. */
    gluTessNormal(t, 0, 0, -1);
    draw(t, "down_positive", overlap, two, 2, GLU_TESS_WINDING_POSITIVE);
    draw(t, "down_convex_negative", convex, six, 1, GLU_TESS_WINDING_NEGATIVE);
    draw(t, "down_convex_positive", convex, six, 1, GLU_TESS_WINDING_POSITIVE);
    gluDeleteTess(t);
    sg_text("errors", "done\n");
    return 0;
}
