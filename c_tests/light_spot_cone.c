/* light_spot_cone: the spotlight cone test. A spot 1.5 above a finely tessellated plane points down: with cutoff 60
 * the whole plane is inside the cone (exponent 0: the same as a point light), with the spot pointing up the whole
 * plane is outside (ambient only), with cutoff 30 a jagged disc is lit. Near the edge: an octagon whose vertices are
 * all 0.3 degrees inside the 30-degree cone is lit, one 0.3 degrees outside is dark, and a fan whose rim alternates
 * inside/outside shows the per-vertex test. Cutoff 90 lights a half space (exponent 0 and 2), on a plane and on a
 * sphere. Cutoff 180 turns the spot off entirely: a spot direction pointing away with exponent 128 gives the same
 * image as a plain point light. GL_SPOT_CUTOFF and the centre pixels are printed.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#define PI 3.14159265358979323846

static SG_UNUSED void sphere_vertex(double lat, double lon, double r)
{
    GLfloat n[3];
    n[0] = (GLfloat)(cos(lat) * sin(lon));
    n[1] = (GLfloat)sin(lat);
    n[2] = (GLfloat)(cos(lat) * cos(lon));
    glNormal3fv(n);
    glVertex3f((GLfloat)(r * n[0]), (GLfloat)(r * n[1]), (GLfloat)(r * n[2]));
}

/* A sphere of radius r at the origin: unit normals, one triangle strip per stack, CCW seen from outside. */
static SG_UNUSED void sphere(double r, int slices, int stacks)
{
    int i, j;
    for (j = 0; j < stacks; j++) {
        double a0 = PI * j / stacks - PI / 2, a1 = PI * (j + 1) / stacks - PI / 2;
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= slices; i++) {
            double p = 2 * PI * i / slices;
            sphere_vertex(a1, p, r);
            sphere_vertex(a0, p, r);
        }
        glEnd();
    }
}

/* An n x n grid of triangle strips in z = 0 from (x0,y0) to (x1,y1), CCW seen from +z. dome = 0: the current normal
 * is used; otherwise each vertex gets the unit normal normalize(dome*x, dome*y, 1). */
static SG_UNUSED void grid(double x0, double y0, double x1, double y1, int n, double dome)
{
    int i, j, k;
    for (j = 0; j < n; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= n; i++) {
            double x = x0 + (x1 - x0) * i / n;
            for (k = 1; k >= 0; k--) {
                double y = y0 + (y1 - y0) * (j + k) / n;
                if (dome != 0.0) {
                    double nx = dome * x, ny = dome * y, len = sqrt(nx * nx + ny * ny + 1.0);
                    glNormal3f((GLfloat)(nx / len), (GLfloat)(ny / len), (GLfloat)(1.0 / len));
                }
                glVertex3f((GLfloat)x, (GLfloat)y, 0.0f);
            }
        }
        glEnd();
    }
}

static SG_UNUSED void mat4(GLenum face, GLenum pname, GLfloat r, GLfloat g, GLfloat b, GLfloat a)
{
    GLfloat v[4];
    v[0] = r;
    v[1] = g;
    v[2] = b;
    v[3] = a;
    glMaterialfv(face, pname, v);
}

static SG_UNUSED void light4(GLenum l, GLenum pname, GLfloat x, GLfloat y, GLfloat z, GLfloat w)
{
    GLfloat v[4];
    v[0] = x;
    v[1] = y;
    v[2] = z;
    v[3] = w;
    glLightfv(l, pname, v);
}

/* Appends "LABEL (x,y): r g b a" with the framebuffer value at pixel (x,y) to DIR/FILE.txt. */
static SG_UNUSED void print_pixel(const char *file, const char *label, int x, int y)
{
    GLubyte p[4] = {0, 0, 0, 0};
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    sg_text(file, "%s (%d,%d): %d %d %d %d\n", label, x, y, p[0], p[1], p[2], p[3]);
}

/* Prints glGetLightfv(l, pname) (n values). Unwritten slots print as -777. */
static SG_UNUSED void print_light(const char *file, const char *label, GLenum l, GLenum pname, int n)
{
    GLfloat v[4] = {-777.0f, -777.0f, -777.0f, -777.0f};
    glGetLightfv(l, pname, v);
    sg_floats(file, label, v, n);
}

/* Prints glGetMaterialfv(face, pname) (n values). Unwritten slots print as -777. */
static SG_UNUSED void print_material(const char *file, const char *label, GLenum face, GLenum pname, int n)
{
    GLfloat v[4] = {-777.0f, -777.0f, -777.0f, -777.0f};
    glGetMaterialfv(face, pname, v);
    sg_floats(file, label, v, n);
}

/* Makes a w x h context with glOrtho(l, r, b, t, -10, 10), identity modelview, depth test, back-face culling and
 * lighting on. (Culling keeps a sphere's back half from competing with its front half in the depth test near the
 * silhouette, where the two depths are nearly equal.) */
static SG_UNUSED void setup_ortho(int w, int h, double l, double r, double b, double t)
{
    sg_make_context(w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(l, r, b, t, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
}

static SG_UNUSED void clear(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

#define OUT "spot_cone"

/* A polygon of k vertices on a circle of radius r around (cx, cy) in z = 0, normal +z. fan = 1: a triangle fan from
 * the centre whose rim alternates radius r and r2. */
static void ring(double cx, double cy, double r, double r2, int k, int fan)
{
    int i;
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(fan ? GL_TRIANGLE_FAN : GL_POLYGON);
    if (fan)
        glVertex3f((GLfloat)cx, (GLfloat)cy, 0.0f);
    for (i = 0; i <= (fan ? k : k - 1); i++) {
        double a = 2 * PI * (i % k) / k + 0.1, rr = (fan && (i % 2)) ? r2 : r;
        glVertex3f((GLfloat)(cx + rr * cos(a)), (GLfloat)(cy + rr * sin(a)), 0.0f);
    }
    glEnd();
}

static void plane(const char *name)
{
    clear();
    glNormal3f(0.0f, 0.0f, 1.0f);
    grid(-1.03, -0.97, 0.99, 1.01, 48, 0.0);
    sg_snapshot(name, 64, 64);
    print_pixel(OUT, name, 34, 33);
}

int main(int argc, char **argv)
{
    GLfloat f = -777.0f;
    const double h = 1.5, sx = 0.073, sy = 0.047;

    sg_init(argc, argv);
    setup_ortho(64, 64, -1.23, 1.19, -1.21, 1.17);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, (GLfloat)sx, (GLfloat)sy, (GLfloat)h, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);

    /* all inside: cutoff 60 (radius 2.6 at the plane) */
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60.0f);
    glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, &f);
    sg_text(OUT, "cutoff: %.9g\n", f);
    plane("inside_cutoff60_exp0");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3.0f);
    plane("inside_cutoff60_exp3");

    /* all outside: the spot points up */
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.2f, 1.0f, 0.0f);
    plane("outside_pointing_up");

    /* a jagged disc: cutoff 30 (radius 0.866) */
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.0f);
    plane("disc_cutoff30");

    /* near the edge of the 30-degree cone, not on it */
    clear();
    ring(sx, sy, h * tan(29.7 * PI / 180.0), 0.0, 8, 0);
    sg_snapshot("octagon_just_inside", 64, 64);
    print_pixel(OUT, "octagon_just_inside", 34, 33);
    clear();
    ring(sx, sy, h * tan(30.3 * PI / 180.0), 0.0, 8, 0);
    sg_snapshot("octagon_just_outside", 64, 64);
    print_pixel(OUT, "octagon_just_outside", 34, 33);
    clear();
    ring(sx, sy, h * tan(29.5 * PI / 180.0), h * tan(30.5 * PI / 180.0), 12, 1);
    sg_snapshot("fan_rim_alternating", 64, 64);

    /* cutoff 90: the half space x > 0.0137 in front of a spot pointing along +x */
    light4(GL_LIGHT0, GL_POSITION, 0.0137f, 0.0f, 0.5f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 1.0f, 0.0f, 0.0f, 0.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0f);
    glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, &f);
    sg_text(OUT, "cutoff: %.9g\n", f);
    plane("half_space_cutoff90_exp0");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f);
    plane("half_space_cutoff90_exp2");

    /* cutoff 90 on a sphere: a spot in front of it, level with y = 0.0311, pointing down, lights the lower part */
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0311f, 3.0f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, -1.0f, 0.0f, 0.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.0f);
    clear();
    sphere(1.0, 40, 20);
    sg_snapshot("sphere_cutoff90", 64, 64);

    /* cutoff 180: the spot direction and exponent no longer matter */
    light4(GL_LIGHT0, GL_POSITION, 1.5f, 0.9f, 2.2f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, 1.0f, 0.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, &f);
    sg_text(OUT, "cutoff: %.9g\n", f);
    plane("cutoff180_pointing_away");
    clear();
    sphere(1.0, 40, 20);
    sg_snapshot("sphere_cutoff180_pointing_away", 64, 64);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
    plane("point_light_reference");
    clear();
    sphere(1.0, 40, 20);
    sg_snapshot("sphere_point_light_reference", 64, 64);
    return 0;
}
