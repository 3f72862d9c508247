/* light_spot: one spotlight alone (positional, cutoff < 180), on spheres and finely tessellated planes. Images: a
 * spot straight down onto a plane (a lit disc with exponent falloff, jagged at the per-vertex cone edge), a spot
 * from the left at a slant (an elliptic patch), a spot aimed at a sphere from the upper right so that only part of
 * the lit hemisphere is in the cone, and a spot aimed past the sphere (only ambient). No vertex's cosine to the spot
 * axis lies within 5e-5 of the cutoff's cosine. A few plane pixels are printed.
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

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    setup_ortho(64, 64, -1.23, 1.19, -1.21, 1.17);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1.0f);

    /* straight down onto the plane from z = 1.5: cutoff 25, exponent 4 */
    light4(GL_LIGHT0, GL_POSITION, 0.073f, 0.047f, 1.5f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 25.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 4.0f);
    clear();
    glNormal3f(0.0f, 0.0f, 1.0f);
    grid(-1.03, -0.97, 0.99, 1.01, 48, 0.0);
    sg_snapshot("plane_spot_down", 64, 64);
    print_pixel("pixels", "plane_spot_down", 34, 33);
    print_pixel("pixels", "plane_spot_down", 45, 30);
    print_pixel("pixels", "plane_spot_down", 5, 60);

    /* a slanted spot from the left: an elliptic patch, coloured */
    light4(GL_LIGHT0, GL_POSITION, -1.6f, 0.202f, 1.1f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 1.5f, -0.25f, -1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.9f, 0.5f, 1.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 20.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f);
    clear();
    glNormal3f(0.0f, 0.0f, 1.0f);
    grid(-1.03, -0.97, 0.99, 1.01, 48, 0.0);
    sg_snapshot("plane_spot_slanted", 64, 64);
    print_pixel("pixels", "plane_spot_slanted", 30, 28);

    /* aimed at the sphere from the upper right; the cone covers part of the lit side */
    light4(GL_LIGHT0, GL_POSITION, 2.0f, 1.8f, 2.5f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, -2.0f, -1.8f, -2.5f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 13.7f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 1.0f);
    clear();
    sphere(1.0, 48, 24);
    sg_snapshot("sphere_spot_aimed", 64, 64);

    /* a wider cone with a higher exponent on a smaller sphere */
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 35.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 20.0f);
    clear();
    glPushMatrix();
    glTranslatef(0.11f, -0.07f, 0.0f);
    sphere(0.8, 48, 24);
    glPopMatrix();
    sg_snapshot("sphere_spot_wide_exp20", 64, 64);

    /* aimed past the sphere: ambient only */
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 1.0f, 0.0f, 0.0f, 0.0f);
    clear();
    sphere(1.0, 48, 24);
    sg_snapshot("sphere_spot_missed", 64, 64);
    print_pixel("pixels", "sphere_spot_missed", 40, 44);
    return 0;
}
