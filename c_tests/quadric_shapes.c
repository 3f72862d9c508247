/* quadric_shapes: every GLU quadric in every draw style (rows: fill, line, silhouette, point), normal mode and
 * orientation (columns: none, flat, smooth, each outside then inside), lit by a directional light with two-sided
 * lighting so that normals and their signs show: spheres (without texture coordinates: fans at the poles; with:
 * quad strips only), a cylinder, a cone (top radius 0), an inverted cone, a disk (inner radius 0: a fan), an
 * annulus, partial disks (a plain sweep, a negative sweep, a sweep of 500 degrees, which GLU makes 360, and a
 * zero-width ring), one image per quadric. After each call the current texture coordinates (the last glTexCoord2f
 * GLU issued; softgl does not texture yet, but keeps them) and the current normal are printed.
 * Mesa's GLU reads normal tables it never filled for GLU_FLAT with GLU_POINT or GLU_SILHOUETTE on spheres and
 * cylinders (stack garbage, see CONFORMANCE.md): those tiles are drawn unlit and their normal is not printed.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include "quadric_common.h"

#define TILE 40
#define COLS 6
#define ROWS 4
#define OUT "values"

enum shape { SPHERE, CYLINDER, DISK, PARTIAL };

struct quadric_case {
    const char *name;
    enum shape shape;
    double a, b, c;
    int slices, stacks;
    double start, sweep;
    int texture;
};

static const struct quadric_case cases[] = {
    {"sphere_notex", SPHERE, 1.0, 0, 0, 12, 8, 0, 0, 0},
    {"sphere_tex", SPHERE, 1.0, 0, 0, 10, 7, 0, 0, 1},
    {"cylinder", CYLINDER, 0.8, 0.8, 1.6, 10, 3, 0, 0, 1},
    {"cone", CYLINDER, 0.9, 0.0, 1.5, 14, 2, 0, 0, 1},
    {"cone_inverted", CYLINDER, 0.0, 1.0, 1.2, 9, 4, 0, 0, 1},
    {"disk", DISK, 0.0, 1.1, 0, 12, 3, 0, 0, 1},
    {"annulus", DISK, 0.45, 1.1, 0, 16, 2, 0, 0, 1},
    {"partial", PARTIAL, 0.3, 1.1, 0, 10, 3, 30.0, 250.0, 1},
    {"partial_negative", PARTIAL, 0.0, 1.1, 0, 8, 2, 90.0, -120.0, 1},
    {"partial_500", PARTIAL, 0.2, 1.1, 0, 9, 2, 45.0, 500.0, 1},
    {"partial_ring", PARTIAL, 0.9, 0.9, 0, 12, 2, 10.0, 300.0, 1},
};

static void draw(GLUquadric *q, const struct quadric_case *c)
{
    switch (c->shape) {
    case SPHERE:
        gluSphere(q, c->a, c->slices, c->stacks);
        break;
    case CYLINDER:
        glTranslatef(0.0f, 0.0f, (float)(-c->c / 2));
        gluCylinder(q, c->a, c->b, c->c, c->slices, c->stacks);
        break;
    case DISK:
        gluDisk(q, c->a, c->b, c->slices, c->stacks);
        break;
    case PARTIAL:
        gluPartialDisk(q, c->a, c->b, c->slices, c->stacks, c->start, c->sweep);
        break;
    }
}

int main(int argc, char **argv)
{
    GLUquadric *q;
    size_t k;
    int s, n, o;
    sg_init(argc, argv);
    sg_make_context(TILE * COLS, TILE * ROWS);
    qc_lights();
    q = gluNewQuadric();
    for (k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        const struct quadric_case *c = &cases[k];
        gluQuadricTexture(q, (GLboolean)c->texture);
        for (s = 0; s < 4; s++) {
            for (n = 0; n < 3; n++) {
                for (o = 0; o < 2; o++) {
                    char label[128];
                    int garbage = (c->shape == SPHERE || c->shape == CYLINDER) && qc_normals[n] == GLU_FLAT &&
                                  (qc_styles[s] == GLU_POINT || qc_styles[s] == GLU_SILHOUETTE);
                    qc_tile(n * 2 + o, s, ROWS, TILE, 1.3);
                    gluQuadricDrawStyle(q, qc_styles[s]);
                    gluQuadricNormals(q, qc_normals[n]);
                    gluQuadricOrientation(q, qc_orientations[o]);
                    if (garbage)
                        glDisable(GL_LIGHTING);
                    draw(q, c);
                    glEnable(GL_LIGHTING);
                    snprintf(label, sizeof label, "%s %s %s %s", c->name, qc_style_names[s], qc_normal_names[n],
                             qc_orientation_names[o]);
                    qc_print_current(OUT, label, !garbage);
                }
            }
        }
        sg_snapshot(c->name, TILE * COLS, TILE * ROWS);
    }
    sg_err(OUT, "errors");
    gluDeleteQuadric(q);
    return 0;
}
