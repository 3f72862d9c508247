/* tess_star: a five-pointed star (one self-intersecting contour: five crossings, each needing the combine
 * callback) under each of the five winding rules, with the normal computed (the star then winds +1 at the
 * points and +2 in the centre) and with gluTessNormal(0, 0, -1) (windings -1 and -2); the combine requests are
 * printed sorted by position (their coordinates and weights, GLU's L1-distance weights in single precision).
 * Then the star without a combine callback: GLU_TESS_NEED_COMBINE_CALLBACK once, and nothing drawn.
 * softgl-test: max-diff=1 coverage=0 */
#include "tess_common.h"

#define W 96
#define H 96
#define PI 3.14159265358979323846

static GLdouble star[5][3];

static void draw(GLUtesselator *t, const char *name, GLenum rule)
{
    static const int five[1] = {5};
    glClear(GL_COLOR_BUFFER_BIT);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, rule);
    glColor3f(1.0f, 0.75f, 0.2f);
    tess_polygon(t, star, five, 1);
    sg_snapshot(name, W, H);
    tess_print_requests("requests", name);
}

int main(int argc, char **argv)
{
    static const GLenum rules[5] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                                    GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO};
    static const char *names[5] = {"odd", "nonzero", "positive", "negative", "abs_geq_two"};
    static const int five[1] = {5};
    char name[64];
    GLUtesselator *t;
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
    for (i = 0; i < 5; i++) {
        snprintf(name, sizeof name, "star_%s", names[i]);
        draw(t, name, rules[i]);
    }
    gluTessNormal(t, 0, 0, -1);
    for (i = 0; i < 5; i++) {
        snprintf(name, sizeof name, "down_%s", names[i]);
        draw(t, name, rules[i]);
    }
    gluTessNormal(t, 0, 0, 0);

    /* No combine callback: the error, once, and no primitive. */
    gluTessCallback(t, GLU_TESS_COMBINE, NULL);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO);
    glClear(GL_COLOR_BUFFER_BIT);
    sg_text("errors", "star without a combine callback:\n");
    tess_polygon(t, star, five, 1);
    sg_snapshot("no_combine", W, H);
    gluDeleteTess(t);
    sg_text("errors", "done\n");
    return 0;
}
