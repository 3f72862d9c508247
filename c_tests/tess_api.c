/* tess_api: GLU 1.1's gluBeginPolygon / gluNextContour / gluEndPolygon with the GLU_BEGIN, GLU_VERTEX, GLU_END,
 * GLU_ERROR aliases (a square with a hole given as GLU_EXTERIOR then GLU_INTERIOR, and a bow tie that needs the
 * combine callback); then the *_DATA callbacks: gluTessBeginPolygon's pointer reaches each of them (its colour
 * drawn by the begin callback), a *_DATA callback is called instead of the plain one registered beside it, and
 * registering NULL restores the no-op default. What each callback saw is printed.
 * softgl-test: max-diff=1 coverage=0 */
#include "tess_common.h"

#define W 96
#define H 96

typedef struct {
    float color[3];
    int begins, vertices, ends, edge_flags, combines, wrong_data;
} poly_info;

static int plain_calls;

static void GLAPIENTRY begin_data(GLenum type, void *pd)
{
    poly_info *p = (poly_info *)pd;
    p->begins++;
    glColor3fv(p->color);
    glBegin(type);
}
static void GLAPIENTRY vertex_data(void *v, void *pd)
{
    ((poly_info *)pd)->vertices++;
    glVertex3dv((const GLdouble *)v);
}
static void GLAPIENTRY end_data(void *pd)
{
    ((poly_info *)pd)->ends++;
    glEnd();
}
static void GLAPIENTRY edge_flag_data(GLboolean f, void *pd)
{
    ((poly_info *)pd)->edge_flags++;
    glEdgeFlag(f);
}
static void GLAPIENTRY combine_data(GLdouble c[3], void *d[4], GLfloat w[4], void **out, void *pd)
{
    ((poly_info *)pd)->combines++;
    tess_combine(c, d, w, out);
}
static void GLAPIENTRY plain_vertex(void *v)
{
    plain_calls++;
    glVertex3dv((const GLdouble *)v);
}

static GLdouble ring[8][3] = {{10.37, 8.21, 0}, {85.63, 8.21, 0}, {85.63, 86.77, 0}, {10.37, 86.77, 0},
                              {30.29, 27.43, 0}, {62.71, 27.43, 0}, {62.71, 60.19, 0}, {30.29, 60.19, 0}};
static GLdouble bowtie[4][3] = {{8.43, 10.19, 0}, {88.71, 84.37, 0}, {87.29, 12.61, 0}, {9.17, 83.53, 0}};

static void report(const char *label, const poly_info *p)
{
    sg_text("callbacks", "%s: begin %s, vertex %s, end %s, edge flag %s, combine %s, balanced %s\n", label,
            p->begins ? "yes" : "no", p->vertices ? "yes" : "no", p->ends ? "yes" : "no",
            p->edge_flags ? "yes" : "no", p->combines ? "yes" : "no", p->begins == p->ends ? "yes" : "no");
}

int main(int argc, char **argv)
{
    GLUtriangulatorObj *old;
    GLUtesselator *t;
    poly_info info = {{0.3f, 0.6f, 1.0f}, 0, 0, 0, 0, 0, 0};
    int i;

    sg_init(argc, argv);
    tess_view(W, H);
    tess_errors_to = "errors";

    /* GLU 1.1. */
    old = gluNewTess();
    gluTessCallback(old, GLU_BEGIN, (_GLUfuncptr)tess_begin);
    gluTessCallback(old, GLU_VERTEX, (_GLUfuncptr)tess_vertex);
    gluTessCallback(old, GLU_END, (_GLUfuncptr)tess_end);
    gluTessCallback(old, GLU_ERROR, (_GLUfuncptr)tess_error);
    gluTessCallback(old, GLU_TESS_COMBINE, (_GLUfuncptr)tess_combine);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.9f, 0.4f, 0.2f);
    gluBeginPolygon(old);
    for (i = 0; i < 4; i++)
        gluTessVertex(old, ring[i], ring[i]);
    gluNextContour(old, GLU_EXTERIOR);
    gluNextContour(old, GLU_INTERIOR); /* an empty contour between: no effect */
    for (i = 4; i < 8; i++)
        gluTessVertex(old, ring[i], ring[i]);
    gluEndPolygon(old);
    sg_snapshot("glu11_hole", W, H);
    glClear(GL_COLOR_BUFFER_BIT);
    gluBeginPolygon(old);
    for (i = 0; i < 4; i++)
        gluTessVertex(old, bowtie[i], bowtie[i]);
    gluEndPolygon(old);
    sg_snapshot("glu11_bowtie", W, H);
    tess_print_requests("callbacks", "glu11_bowtie");
    gluDeleteTess(old);

    /* The *_DATA callbacks, with edge flags: separate triangles in the polygon's colour. */
    t = gluNewTess();
    gluTessCallback(t, GLU_TESS_BEGIN_DATA, (_GLUfuncptr)begin_data);
    gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)plain_vertex);
    gluTessCallback(t, GLU_TESS_VERTEX_DATA, (_GLUfuncptr)vertex_data);
    gluTessCallback(t, GLU_TESS_END_DATA, (_GLUfuncptr)end_data);
    gluTessCallback(t, GLU_TESS_EDGE_FLAG_DATA, (_GLUfuncptr)edge_flag_data);
    gluTessCallback(t, GLU_TESS_COMBINE_DATA, (_GLUfuncptr)combine_data);
    glClear(GL_COLOR_BUFFER_BIT);
    gluTessBeginPolygon(t, &info);
    gluTessBeginContour(t);
    for (i = 0; i < 4; i++)
        gluTessVertex(t, bowtie[i], bowtie[i]);
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    sg_snapshot("data_bowtie", W, H);
    report("data callbacks", &info);
    sg_text("callbacks", "plain vertex callback called: %s\n", plain_calls ? "yes" : "no");
    tess_print_requests("callbacks", "data_bowtie");

    /* NULL restores the defaults: without the vertex-data callback the plain one is called again; without the
     * begin/end-data ones the plain ones are (none registered: nothing), so glBegin/glEnd come from new ones. */
    memset(&info, 0, sizeof info);
    info.color[0] = 1.0f;
    gluTessCallback(t, GLU_TESS_VERTEX_DATA, NULL);
    gluTessCallback(t, GLU_TESS_EDGE_FLAG_DATA, NULL);
    gluTessCallback(t, GLU_TESS_COMBINE_DATA, NULL);
    gluTessCallback(t, GLU_TESS_COMBINE, (_GLUfuncptr)tess_combine);
    glClear(GL_COLOR_BUFFER_BIT);
    gluTessBeginPolygon(t, &info);
    gluTessBeginContour(t);
    for (i = 0; i < 8; i++) {
        if (i == 4) {
            gluTessEndContour(t);
            gluTessBeginContour(t);
        }
        gluTessVertex(t, ring[i], ring[i]);
    }
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    sg_snapshot("defaults_restored", W, H);
    report("after NULL", &info);
    sg_text("callbacks", "plain vertex callback called: %s\n", plain_calls ? "yes" : "no");
    gluDeleteTess(t);
    sg_text("errors", "done\n");
    return 0;
}
