/* light_attenuation: distance attenuation 1/(k0 + k1 d + k2 d^2) of a positional light, each term alone and combined:
 * default (1,0,0), constant 2, linear 0.5 alone (k0 = 0), quadratic 0.1 alone, (1,0.5,0.1) and (0.25,0.2,0.05). A
 * long plane (x in [-4,4]) with the light just beyond its left end and 0.6 above shows the fall-off with distance;
 * the light has an ambient part, which is attenuated too. The same on a sphere. Last, a directional light (w = 0)
 * with attenuation (0,0.5,0.1) set: attenuation does not apply, the plane is uniform. The attenuation values are read
 * back and a row of plane pixels is printed per case.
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

#define OUT "attenuation"

static void set_att(GLfloat k0, GLfloat k1, GLfloat k2)
{
    GLfloat v[3] = {-777.0f, -777.0f, -777.0f};
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, k0);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, k1);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, k2);
    glGetLightfv(GL_LIGHT0, GL_CONSTANT_ATTENUATION, &v[0]);
    glGetLightfv(GL_LIGHT0, GL_LINEAR_ATTENUATION, &v[1]);
    glGetLightfv(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, &v[2]);
    sg_floats(OUT, "attenuation", v, 3);
}

static void long_plane(const char *name)
{
    char label[64];
    int x;
    glViewport(0, 0, 128, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4.31, 4.23, -2.13, 2.11, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    clear();
    glNormal3f(0.0f, 0.0f, 1.0f);
    grid(-4.03, -0.97, 3.99, 1.01, 64, 0.0);
    snprintf(label, sizeof label, "plane_%s", name);
    sg_snapshot(label, 128, 64);
    for (x = 3; x < 128; x += 10)
        print_pixel(OUT, label, x, 31);
}

static void ball(const char *name)
{
    char label[64];
    glViewport(0, 0, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.23, 1.19, -1.21, 1.17, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    clear();
    sphere(1.0, 40, 20);
    snprintf(label, sizeof label, "sphere_%s", name);
    sg_snapshot(label, 64, 64);
}

static void both(const char *name, GLfloat k0, GLfloat k1, GLfloat k2)
{
    set_att(k0, k1, k2);
    light4(GL_LIGHT0, GL_POSITION, -4.5f, 0.13f, 0.6f, 1.0f);
    long_plane(name);
    light4(GL_LIGHT0, GL_POSITION, 1.8f, 1.2f, 2.5f, 1.0f);
    ball(name);
}

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    setup_ortho(128, 64, -4.31, 4.23, -2.13, 2.11);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_AMBIENT, 0.3f, 0.2f, 0.1f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.95f, 0.8f, 1.0f);
    mat4(GL_FRONT, GL_AMBIENT, 1.0f, 1.0f, 1.0f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.9f, 0.9f, 1.0f);
    {
        GLfloat none[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    }

    both("default", 1.0f, 0.0f, 0.0f);
    both("constant2", 2.0f, 0.0f, 0.0f);
    both("linear0_5", 0.0f, 0.5f, 0.0f);
    both("quadratic0_1", 0.0f, 0.0f, 0.1f);
    both("combined_1_0_5_0_1", 1.0f, 0.5f, 0.1f);
    both("combined_0_25_0_2_0_05", 0.25f, 0.2f, 0.05f);

    /* directional: no attenuation whatever the factors */
    set_att(0.0f, 0.5f, 0.1f);
    light4(GL_LIGHT0, GL_POSITION, -0.8f, 0.1f, 0.6f, 0.0f);
    long_plane("directional_ignores_attenuation");
    return 0;
}
