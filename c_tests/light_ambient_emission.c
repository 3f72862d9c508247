/* light_ambient_emission: the terms that do not depend on the normal. Emission alone (lighting on, no light);
 * scene ambient times material ambient; the ambient parts of three lights adding up; a light's ambient is scaled by
 * its attenuation and by its spot factor (an ambient-only spotlight lights only inside its cone, on a plane; an
 * ambient-only point light with linear attenuation gives a gradient with distance); the alpha of the lit colour is
 * the material diffuse alpha (light, ambient and emission alphas are ignored), clamped to [0,1]. Images and centre
 * pixels (alpha included).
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

#define OUT "ambient_emission"

static void plane(const char *name)
{
    clear();
    glNormal3f(0.0f, 0.0f, 1.0f);
    grid(-1.03, -0.97, 0.99, 1.01, 40, 0.0);
    sg_snapshot(name, 64, 64);
    print_pixel(OUT, name, 33, 31);
    print_pixel(OUT, name, 8, 52);
}

int main(int argc, char **argv)
{
    GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    GLfloat amb[4] = {0.3f, 0.2f, 0.1f, 0.0f};
    static const GLfloat alphas[6] = {0.25f, 0.4f, 0.6f, 1.5f, -0.5f, 0.0f};
    char name[64];
    int i;

    sg_init(argc, argv);
    setup_ortho(64, 64, -1.23, 1.19, -1.21, 1.17);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);

    /* emission only */
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    mat4(GL_FRONT, GL_EMISSION, 0.35f, 0.55f, 0.15f, 0.3f);
    clear();
    sphere(1.0, 32, 16);
    sg_snapshot("emission_only", 64, 64);
    print_pixel(OUT, "emission_only", 32, 32);

    /* scene ambient times material ambient, plus emission */
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    mat4(GL_FRONT, GL_AMBIENT, 0.9f, 0.6f, 1.3f, 0.2f);
    mat4(GL_FRONT, GL_EMISSION, 0.05f, 0.0f, 0.1f, 1.0f);
    clear();
    sphere(1.0, 32, 16);
    sg_snapshot("scene_ambient", 64, 64);
    print_pixel(OUT, "scene_ambient", 32, 32);

    /* three lights with ambient only (diffuse and specular 0), directional: the ambient parts add */
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    for (i = 0; i < 3; i++) {
        GLenum l = (GLenum)(GL_LIGHT0 + i);
        light4(l, GL_DIFFUSE, 0.0f, 0.0f, 0.0f, 1.0f);
        light4(l, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
        light4(l, GL_POSITION, (GLfloat)i - 1.0f, 0.5f, 1.0f, 0.0f);
        glEnable(l);
    }
    light4(GL_LIGHT0, GL_AMBIENT, 0.2f, 0.0f, 0.0f, 0.5f);
    light4(GL_LIGHT1, GL_AMBIENT, 0.0f, 0.25f, 0.0f, 0.0f);
    light4(GL_LIGHT2, GL_AMBIENT, 0.1f, 0.1f, 0.3f, 0.9f);
    clear();
    sphere(1.0, 32, 16);
    sg_snapshot("three_light_ambients", 64, 64);
    print_pixel(OUT, "three_light_ambients", 32, 32);
    glDisable(GL_LIGHT1);
    glDisable(GL_LIGHT2);

    /* an ambient-only spotlight: only inside the cone */
    light4(GL_LIGHT0, GL_AMBIENT, 0.6f, 0.7f, 0.5f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.073f, 0.047f, 1.5f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 25.4f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3.0f);
    plane("spot_ambient_only");

    /* an ambient-only point light with linear attenuation */
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 1.5f);
    light4(GL_LIGHT0, GL_POSITION, -1.1f, 0.9f, 0.3f, 1.0f);
    plane("attenuated_ambient_only");

    /* alpha = material diffuse alpha, clamped; the other alphas do not matter */
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 0.1f);
    light4(GL_LIGHT0, GL_AMBIENT, 0.1f, 0.1f, 0.1f, 0.7f);
    mat4(GL_FRONT, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 0.9f);
    mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f, 0.8f);
    for (i = 0; i < 6; i++) {
        mat4(GL_FRONT, GL_DIFFUSE, 0.6f, 0.4f, 0.8f, alphas[i]);
        snprintf(name, sizeof name, "alpha_%d", i);
        sg_text(OUT, "%s: diffuse alpha %.9g\n", name, (double)alphas[i]);
        plane(name);
    }
    return 0;
}
