/* tess_errors: the tessellator's errors as its error callbacks receive them (printed with gluErrorString): calls
 * out of order (each missing call reported and made, a missing gluTessEndPolygon discarding the polygon),
 * coordinates beyond GLU_TESS_MAX_COORD, bad gluTessProperty values (a non-integer winding rule, a tolerance
 * outside [0, 1], an unknown property), gluGetTessProperty's values, an unknown gluTessCallback `which`, the
 * error-data callback receiving the polygon data, and gluDeleteTess in the middle of a polygon.
 * softgl-test: max-diff=1 coverage=0 */
#include "tess_common.h"

#define OUT "errors"

static int polygon_tag = 42;

static void GLAPIENTRY error_data(GLenum code, void *pd)
{
    sg_text(OUT, "error-data %u, polygon data %s\n", (unsigned)code,
            pd == &polygon_tag ? "ours" : pd ? "other" : "NULL");
}

static void step(const char *what)
{
    sg_text(OUT, "%s\n", what);
}

static void get(GLUtesselator *t, const char *label, GLenum which)
{
    GLdouble v = -7;
    gluGetTessProperty(t, which, &v);
    sg_doubles(OUT, label, &v, 1);
}

int main(int argc, char **argv)
{
    GLdouble p[3] = {1, 2, 3}, big[3] = {1e151, -2e200, 0};
    GLUtesselator *t;
    int i;

    sg_init(argc, argv);
    sg_make_context(8, 8);
    tess_errors_to = OUT;
    t = tess_new(0);

    step("gluTessEndPolygon while dormant");
    gluTessEndPolygon(t);
    step("gluTessEndContour while dormant");
    gluTessEndContour(t);
    step("gluTessVertex in a polygon, outside a contour");
    gluTessVertex(t, p, p);
    step("gluTessBeginPolygon inside a contour");
    gluTessBeginPolygon(t, NULL);
    step("gluTessEndPolygon");
    gluTessEndPolygon(t);
    step("gluTessBeginContour while dormant");
    gluTessBeginContour(t);
    step("gluTessBeginContour inside a contour");
    gluTessBeginContour(t);
    step("gluTessEndPolygon inside a contour");
    gluTessEndPolygon(t);
    step("a vertex too large");
    gluTessBeginPolygon(t, NULL);
    gluTessBeginContour(t);
    gluTessVertex(t, big, big);
    gluTessEndContour(t);
    gluTessEndPolygon(t);

    step("properties");
    get(t, "default winding rule", GLU_TESS_WINDING_RULE);
    get(t, "default boundary only", GLU_TESS_BOUNDARY_ONLY);
    get(t, "default tolerance", GLU_TESS_TOLERANCE);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE);
    get(t, "winding rule", GLU_TESS_WINDING_RULE);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, 100130.5);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, -3);
    get(t, "winding rule after bad values", GLU_TESS_WINDING_RULE);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, 7); /* an integer naming no rule: libtess sets BOUNDARY_ONLY */
    get(t, "boundary only after winding rule 7", GLU_TESS_BOUNDARY_ONLY);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, 0);
    get(t, "boundary only", GLU_TESS_BOUNDARY_ONLY);
    gluTessProperty(t, GLU_TESS_TOLERANCE, 0.25);
    gluTessProperty(t, GLU_TESS_TOLERANCE, 1.5);
    gluTessProperty(t, GLU_TESS_TOLERANCE, -0.5);
    get(t, "tolerance", GLU_TESS_TOLERANCE);
    gluTessProperty(t, GL_TRIANGLES, 1);
    get(t, "unknown property", GL_TRIANGLES);
    step("unknown callback");
    gluTessCallback(t, 100099, (_GLUfuncptr)tess_error);
    gluTessCallback(t, GLU_TESS_COMBINE_DATA + 2, NULL);

    step("error-data callback, with polygon data");
    gluTessCallback(t, GLU_TESS_ERROR_DATA, (_GLUfuncptr)error_data);
    gluTessBeginPolygon(t, &polygon_tag);
    gluTessVertex(t, p, p);
    gluTessEndContour(t);
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    gluTessEndContour(t);
    step("error callbacks removed: nothing printed");
    gluTessCallback(t, GLU_TESS_ERROR_DATA, NULL);
    gluTessCallback(t, GLU_TESS_ERROR, NULL);
    gluTessEndContour(t);
    gluTessProperty(t, 12345, 0);
    gluTessCallback(t, GLU_TESS_ERROR, (_GLUfuncptr)tess_error);

    step("gluErrorString of the tessellator errors");
    for (i = GLU_TESS_ERROR1; i <= GLU_TESS_ERROR8; i++) {
        const GLubyte *s = gluErrorString((GLenum)i);
        sg_text(OUT, "%d: %s\n", i, s ? (const char *)s : "NULL");
    }

    step("gluDeleteTess inside a contour");
    gluTessBeginPolygon(t, NULL);
    gluTessBeginContour(t);
    gluTessVertex(t, p, p);
    gluDeleteTess(t);
    step("done");
    return 0;
}
