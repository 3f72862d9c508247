/* light_local_viewer: GL_LIGHT_MODEL_LOCAL_VIEWER with a strong specular highlight, under a perspective projection
 * with the objects 4 units in front of the eye. With an infinite viewer the half vector uses (0,0,1): a plane lit by
 * a directional light is one uniform colour, highlight included; with a local viewer the eye vector changes per
 * vertex and a highlight appears where the mirror direction meets the eye. Images for a plane and a sphere under a
 * directional light and a plane under a point light, each with LOCAL_VIEWER false and true. The state is printed,
 * and a few pixels.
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

#define OUT "local_viewer"

static void scene(const char *name, int what)
{
    clear();
    glPushMatrix();
    glTranslatef(0.031f, -0.017f, -4.0f);
    if (what == 0) {
        glNormal3f(0.0f, 0.0f, 1.0f);
        grid(-1.53, -1.47, 1.49, 1.51, 48, 0.0);
    } else {
        sphere(1.0, 48, 24);
    }
    glPopMatrix();
    sg_snapshot(name, 64, 64);
    print_pixel(OUT, name, 20, 44);
    print_pixel(OUT, name, 32, 32);
    print_pixel(OUT, name, 44, 20);
}

int main(int argc, char **argv)
{
    GLboolean b = 7;
    GLint i = -777;
    GLfloat f = -777.0f;

    sg_init(argc, argv);
    sg_make_context(64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.41, 0.39, -0.42, 0.38, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.35f, 0.3f, 0.6f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 80.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.12f, 0.16f, 1.0f, 0.0f);

    glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, &b);
    sg_text(OUT, "default LOCAL_VIEWER: %d\n", (int)b);
    scene("plane_directional_infinite", 0);
    scene("sphere_directional_infinite", 1);

    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, &b);
    glGetIntegerv(GL_LIGHT_MODEL_LOCAL_VIEWER, &i);
    glGetFloatv(GL_LIGHT_MODEL_LOCAL_VIEWER, &f);
    sg_text(OUT, "after glLightModeli(TRUE): %d %d %.9g\n", (int)b, (int)i, f);
    scene("plane_directional_local", 0);
    scene("sphere_directional_local", 1);

    /* a point light up and to the right of the plane's centre */
    light4(GL_LIGHT0, GL_POSITION, 0.9f, 0.7f, -2.2f, 1.0f);
    scene("plane_point_local", 0);
    glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 0.0f);
    glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, &b);
    sg_text(OUT, "after glLightModelf(0): %d\n", (int)b);
    scene("plane_point_infinite", 0);
    return 0;
}
