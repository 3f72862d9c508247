/* light_spot_exponent: the spot exponent alone. The cone (cutoff 70 on the plane, 60 on the sphere) contains every
 * vertex, so only (cos angle)^exponent shapes the light: exponents 0 (uniform, like a point light), 0.5, 2, 30 and
 * 128, each on a finely tessellated plane under a spot pointing down and on a sphere under a spot in front of it.
 * A row of pixels through the plane's centre is printed for each exponent, and GL_SPOT_EXPONENT read back.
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

#define OUT "spot_exponent"

int main(int argc, char **argv)
{
    static const GLfloat exps[5] = {0.0f, 0.5f, 2.0f, 30.0f, 128.0f};
    static const char *names[5] = {"exp0", "exp0_5", "exp2", "exp30", "exp128"};
    char name[64];
    int k, x;

    sg_init(argc, argv);
    setup_ortho(64, 64, -1.23, 1.19, -1.21, 1.17);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.85f, 0.6f, 1.0f);

    for (k = 0; k < 5; k++) {
        GLfloat e = -777.0f;
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exps[k]);
        glGetLightfv(GL_LIGHT0, GL_SPOT_EXPONENT, &e);
        sg_text(OUT, "%s: GL_SPOT_EXPONENT %.9g\n", names[k], e);

        /* plane: spot 1.2 above, pointing straight down */
        light4(GL_LIGHT0, GL_POSITION, 0.073f, 0.047f, 1.2f, 1.0f);
        light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 70.0f);
        clear();
        glNormal3f(0.0f, 0.0f, 1.0f);
        grid(-1.03, -0.97, 0.99, 1.01, 48, 0.0);
        snprintf(name, sizeof name, "plane_%s", names[k]);
        sg_snapshot(name, 64, 64);
        for (x = 6; x < 64; x += 8)
            print_pixel(OUT, name, x, 33);

        /* sphere: spot in front, slightly up and right, aimed at the centre */
        light4(GL_LIGHT0, GL_POSITION, 0.45f, 0.3f, 3.0f, 1.0f);
        light4(GL_LIGHT0, GL_SPOT_DIRECTION, -0.45f, -0.3f, -3.0f, 0.0f);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60.0f);
        clear();
        sphere(1.0, 48, 24);
        snprintf(name, sizeof name, "sphere_%s", names[k]);
        sg_snapshot(name, 64, 64);
    }
    return 0;
}
