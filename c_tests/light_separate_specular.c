/* light_separate_specular: GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR vs GL_SEPARATE_SPECULAR_COLOR, with colours
 * above 1 and negative light colours. The primary and secondary colours are each clamped to [0,1] per vertex, then
 * added after rasterization and clamped again; with a single colour the sum is clamped at the vertex. Images: the
 * reference's example (diffuse 1.2 with a negative specular light of -0.5: single 0.74, separate 1.0) on a plane;
 * a sphere with a bright (1.5) specular light and a material diffuse above 1 plus a second light with negative
 * diffuse; a sphere with a negative specular light only (a dark highlight with a single colour, nothing with separate
 * specular); and a plane with a dome normal field, emission 0.5 red and a specular light (gradients in both colours).
 * Each scene in both modes. The control value and a few pixels are printed.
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

#define OUT "separate_specular"

static void both_modes(const char *name, int what)
{
    static const GLenum modes[2] = {GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR};
    static const char *mode_names[2] = {"single", "separate"};
    char label[80];
    int m;
    for (m = 0; m < 2; m++) {
        GLint v = -777;
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, (GLint)modes[m]);
        glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &v);
        snprintf(label, sizeof label, "%s_%s", name, mode_names[m]);
        sg_text(OUT, "%s: COLOR_CONTROL 0x%04x\n", label, (unsigned)v);
        clear();
        if (what == 0) {
            glNormal3f(0.0f, 0.0f, 1.0f);
            grid(-1.03, -0.97, 0.99, 1.01, 16, 0.0);
        } else if (what == 1) {
            sphere(1.0, 40, 20);
        } else {
            grid(-1.03, -0.97, 0.99, 1.01, 32, 1.1);
        }
        sg_snapshot(label, 64, 64);
        print_pixel(OUT, label, 33, 31);
        print_pixel(OUT, label, 42, 41);
        print_pixel(OUT, label, 20, 18);
    }
}

int main(int argc, char **argv)
{
    GLint v = -777;

    sg_init(argc, argv);
    setup_ortho(64, 64, -1.23, 1.19, -1.21, 1.17);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &v);
    sg_text(OUT, "default COLOR_CONTROL: 0x%04x\n", (unsigned)v);

    /* 1. diffuse 1.2, specular -0.5 at n.h = 1 */
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.2f, 1.2f, 1.2f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, -0.5f, -0.5f, -0.5f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    both_modes("plane_negative_specular", 0);

    /* 2. bright specular light, diffuse above 1, a second light with negative diffuse */
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.6f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 1.5f, 1.5f, 1.5f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 1.3f, 0.9f, 0.4f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glEnable(GL_LIGHT1);
    light4(GL_LIGHT1, GL_POSITION, -1.0f, -0.2f, 0.5f, 0.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, -0.6f, -0.5f, -0.2f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    both_modes("sphere_bright_specular", 1);

    /* 3. a negative specular light only, on a lit sphere */
    glDisable(GL_LIGHT1);
    light4(GL_LIGHT0, GL_SPECULAR, -0.9f, -0.7f, -0.9f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.8f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 8.0f);
    both_modes("sphere_negative_specular", 1);

    /* 4. emission 0.5 red, dome normals, specular light */
    light4(GL_LIGHT0, GL_POSITION, -0.3f, 0.2f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.9f, 0.9f, 1.2f, 1.0f);
    mat4(GL_FRONT, GL_EMISSION, 0.5f, 0.0f, 0.0f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.5f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);
    both_modes("plane_dome_emission", 2);
    return 0;
}
