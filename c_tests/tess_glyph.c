/* tess_glyph: a whole program in the style of the OpenGL Programming Guide's tess.c: the outline of a letter B
 * (an outer contour and two counters, its bowls quadratic Bézier curves flattened into line segments) is
 * tessellated filled under GLU_TESS_WINDING_NONZERO (the counters run clockwise), then outlined with
 * GLU_TESS_BOUNDARY_ONLY on top of the fill, and drawn smooth-shaded with a colour per vertex (an affine
 * gradient, which any triangulation interpolates alike; the combine callback mixes colours as tess.c does).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 96
#define H 96
#define MAXV 256

typedef struct {
    GLdouble xyz[3];
    GLfloat rgb[3];
} vertex;

static vertex verts[MAXV];
static int nverts;
static int contour_start[4], ncontours;
static vertex made[MAXV];
static int nmade;

static void add(double x, double y)
{
    vertex *v = &verts[nverts++];
    v->xyz[0] = x;
    v->xyz[1] = y;
    v->xyz[2] = 0;
    v->rgb[0] = (GLfloat)(x / W);
    v->rgb[1] = (GLfloat)(y / H);
    v->rgb[2] = 0.6f;
}

static double cur_x, cur_y;

static void move_to(double x, double y)
{
    contour_start[ncontours++] = nverts;
    add(x, y);
    cur_x = x;
    cur_y = y;
}

static void line_to(double x, double y)
{
    add(x, y);
    cur_x = x;
    cur_y = y;
}

/* A quadratic Bézier from the current point, flattened into 8 segments. */
static void quad_to(double cx, double cy, double x, double y)
{
    int i;
    for (i = 1; i <= 8; i++) {
        double t = i / 8.0, u = 1 - t;
        add(u * u * cur_x + 2 * u * t * cx + t * t * x, u * u * cur_y + 2 * u * t * cy + t * t * y);
    }
    cur_x = x;
    cur_y = y;
}

/* Reverses the last contour (a counter, clockwise). */
static void reverse_last(void)
{
    int a = contour_start[ncontours - 1], b = nverts - 1;
    while (a < b) {
        vertex tmp = verts[a];
        verts[a++] = verts[b];
        verts[b--] = tmp;
    }
}

static void glyph_b(void)
{
    move_to(20.13, 8.37);
    line_to(52.31, 8.37);
    quad_to(76.93, 8.37, 76.93, 28.61);
    quad_to(76.93, 46.13, 56.21, 49.33);
    quad_to(72.43, 53.87, 72.43, 68.91);
    quad_to(72.43, 87.63, 50.11, 87.63);
    line_to(20.13, 87.63);

    move_to(32.41, 19.23);
    line_to(50.63, 19.23);
    quad_to(64.29, 19.23, 64.29, 30.77);
    quad_to(64.29, 42.31, 50.63, 42.31);
    line_to(32.41, 42.31);
    reverse_last();

    move_to(32.41, 56.17);
    line_to(48.23, 56.17);
    quad_to(60.13, 56.17, 60.13, 66.43);
    quad_to(60.13, 76.71, 48.23, 76.71);
    line_to(32.41, 76.71);
    reverse_last();
}

static int use_colour;

static void GLAPIENTRY cb_begin(GLenum type) { glBegin(type); }
static void GLAPIENTRY cb_end(void) { glEnd(); }
static void GLAPIENTRY cb_vertex(void *data)
{
    const vertex *v = (const vertex *)data;
    if (use_colour)
        glColor3fv(v->rgb);
    glVertex3dv(v->xyz);
}
static void GLAPIENTRY cb_combine(GLdouble c[3], void *d[4], GLfloat w[4], void **out)
{
    vertex *v = &made[nmade++ % MAXV];
    int i, k;
    for (k = 0; k < 3; k++)
        v->xyz[k] = c[k];
    for (k = 0; k < 3; k++) {
        v->rgb[k] = 0;
        for (i = 0; i < 4; i++)
            if (d[i])
                v->rgb[k] += w[i] * ((vertex *)d[i])->rgb[k];
    }
    *out = v;
}
static void GLAPIENTRY cb_error(GLenum code)
{
    sg_text("errors", "error %u\n", (unsigned)code);
}

static void tessellate(GLUtesselator *t)
{
    int c, i;
    gluTessBeginPolygon(t, NULL);
    for (c = 0; c < ncontours; c++) {
        int end = c + 1 < ncontours ? contour_start[c + 1] : nverts;
        gluTessBeginContour(t);
        for (i = contour_start[c]; i < end; i++)
            gluTessVertex(t, verts[i].xyz, &verts[i]);
        gluTessEndContour(t);
    }
    gluTessEndPolygon(t);
}

int main(int argc, char **argv)
{
    GLUtesselator *t;

    sg_init(argc, argv);
    sg_make_context(W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, W, 0, H);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glyph_b();

    t = gluNewTess();
    gluTessCallback(t, GLU_TESS_BEGIN, (_GLUfuncptr)cb_begin);
    gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)cb_vertex);
    gluTessCallback(t, GLU_TESS_END, (_GLUfuncptr)cb_end);
    gluTessCallback(t, GLU_TESS_COMBINE, (_GLUfuncptr)cb_combine);
    gluTessCallback(t, GLU_TESS_ERROR, (_GLUfuncptr)cb_error);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO);

    /* Filled, flat. */
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.85f, 0.3f, 0.25f);
    tessellate(t);
    sg_snapshot("filled", W, H);

    /* Outlined on top of the fill: the region's boundary as line loops. */
    glColor3f(1.0f, 1.0f, 1.0f);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
    tessellate(t);
    sg_snapshot("filled_outlined", W, H);

    /* The outline alone. */
    glClear(GL_COLOR_BUFFER_BIT);
    tessellate(t);
    sg_snapshot("outline", W, H);

    /* Smooth-shaded, a colour per vertex. */
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_FALSE);
    glShadeModel(GL_SMOOTH);
    use_colour = 1;
    glClear(GL_COLOR_BUFFER_BIT);
    tessellate(t);
    sg_snapshot("gradient", W, H);

    gluDeleteTess(t);
    sg_text("errors", "vertices %d in %d contours, %d combined, done\n", nverts, ncontours, nmade);
    return 0;
}
