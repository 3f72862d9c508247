/* light_directional: one directional light (w = 0) alone, on a lit sphere and on finely tessellated planes.
 * Images: the default GL_LIGHT0 (from +z, white) on the default material; an oblique coloured light with ambient and
 * a specular highlight; a light from the upper left behind the sphere (a lit rim only); a flat plane facing the
 * viewer (a directional light does not depend on distance, so the plane is one colour); the same plane tilted by
 * glRotate (the normal goes through the inverse transpose); and a plane with a smoothly varying "dome" normal field
 * so that the diffuse and specular terms vary across it. A few pixels of the flat plane are printed.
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

#define W 64
#define H 64

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    setup_ortho(W, H, -1.23, 1.19, -1.21, 1.17);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);

    /* 1. everything default: LIGHT0 at (0,0,1,0), diffuse 1, material diffuse 0.8, scene ambient 0.2*0.2 */
    clear();
    sphere(1.0, 40, 20);
    sg_snapshot("sphere_default", W, H);

    /* 2. oblique coloured light with ambient and specular */
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 0.8f, 0.6f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.7f, 0.4f, 1.0f);
    light4(GL_LIGHT0, GL_AMBIENT, 0.1f, 0.15f, 0.2f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.9f, 0.9f, 1.0f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.7f, 0.6f, 0.9f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_AMBIENT, 0.5f, 0.5f, 0.5f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
    clear();
    sphere(1.0, 40, 20);
    sg_snapshot("sphere_oblique_specular", W, H);

    /* 3. light from behind, upper left: only a rim is lit */
    light4(GL_LIGHT0, GL_POSITION, -0.8f, 0.9f, -0.7f, 0.0f);
    clear();
    glPushMatrix();
    glTranslatef(0.037f, -0.021f, 0.0f);
    sphere(0.93, 40, 20);
    glPopMatrix();
    sg_snapshot("sphere_backlight_rim", W, H);

    /* 4. a flat plane facing the viewer, light (0.3,0.4,0.85): one colour everywhere */
    light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.4f, 0.85f, 0.0f);
    clear();
    glNormal3f(0.0f, 0.0f, 1.0f);
    grid(-1.03, -0.97, 0.99, 1.01, 24, 0.0);
    sg_snapshot("plane_flat", W, H);
    print_pixel("pixels", "plane_flat", 5, 5);
    print_pixel("pixels", "plane_flat", 31, 33);
    print_pixel("pixels", "plane_flat", 58, 57);

    /* 5. the same plane tilted 50 degrees about x and 20 about y */
    clear();
    glPushMatrix();
    glRotatef(50.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    grid(-1.03, -0.97, 0.99, 1.01, 24, 0.0);
    glPopMatrix();
    sg_snapshot("plane_tilted", W, H);
    print_pixel("pixels", "plane_tilted", 31, 33);

    /* 6. a plane with a dome-shaped normal field: diffuse gradient and a specular highlight */
    clear();
    grid(-1.03, -0.97, 0.99, 1.01, 32, 0.9);
    sg_snapshot("plane_dome_normals", W, H);

    /* 7. the dome plane with a light straight from the viewer and white everything */
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    clear();
    grid(-1.03, -0.97, 0.99, 1.01, 32, 1.3);
    sg_snapshot("plane_dome_front_light", W, H);
    return 0;
}
