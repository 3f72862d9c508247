/* light_shininess: the specular exponent. The lecture's plastic-to-metal figure: a row of seven spheres with
 * shininess 0, 1, 5, 10, 50, 100 and 128 (128x64), and each sphere alone (64x64). With shininess 0 the specular
 * factor is (n.h)^0 = 1 wherever n.l > 0, so the whole lit side gets the full specular colour, with a step at the
 * terminator. The 0^0 case exactly: a quad whose normal has n.l > 0 but n.h < 0, shininess 0 (full specular), 1e-6
 * (0), and shininess 0 with n.l < 0 (no specular); centre pixels printed. glGetMaterialfv(GL_SHININESS) is printed.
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

#define OUT "shininess"

static void quad_case(const char *name, GLfloat shin, GLfloat lx)
{
    GLfloat n = sqrtf(0.36f + 0.64f);
    glMaterialf(GL_FRONT, GL_SHININESS, shin);
    light4(GL_LIGHT0, GL_POSITION, lx, 0.0f, 0.0f, 0.0f);
    clear();
    glNormal3f(0.6f / n, 0.0f, -0.8f / n);
    glBegin(GL_QUADS);
    glVertex3f(-0.73f, -0.71f, 0.0f);
    glVertex3f(0.69f, -0.71f, 0.0f);
    glVertex3f(0.69f, 0.67f, 0.0f);
    glVertex3f(-0.73f, 0.67f, 0.0f);
    glEnd();
    sg_snapshot(name, 64, 64);
    print_pixel(OUT, name, 32, 32);
}

int main(int argc, char **argv)
{
    static const GLfloat shin[7] = {0.0f, 1.0f, 5.0f, 10.0f, 50.0f, 100.0f, 128.0f};
    char name[64];
    int i;

    sg_init(argc, argv);
    setup_ortho(128, 64, -7.07, 7.03, -3.51, 3.54);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.6f, 1.0f, 0.0f);
    mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.1f, 0.1f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.6f, 0.2f, 0.15f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);

    /* the row */
    clear();
    for (i = 0; i < 7; i++) {
        GLfloat v = -777.0f;
        glMaterialf(GL_FRONT, GL_SHININESS, shin[i]);
        glGetMaterialfv(GL_FRONT, GL_SHININESS, &v);
        sg_text(OUT, "GL_SHININESS: %.9g\n", v);
        glPushMatrix();
        glTranslatef(-6.0f + 2.0f * (GLfloat)i + 0.013f, 0.021f, 0.0f);
        sphere(0.95, 32, 16);
        glPopMatrix();
    }
    sg_snapshot("row_shininess_0_1_5_10_50_100_128", 128, 64);

    /* each alone */
    glViewport(0, 0, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.23, 1.19, -1.21, 1.17, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    for (i = 0; i < 7; i++) {
        glMaterialf(GL_FRONT, GL_SHININESS, shin[i]);
        clear();
        sphere(1.0, 48, 24);
        snprintf(name, sizeof name, "sphere_shininess_%d", (int)shin[i]);
        sg_snapshot(name, 64, 64);
        print_pixel(OUT, name, 40, 42);
        print_pixel(OUT, name, 20, 24);
    }

    /* 0^0: normal (0.6,0,-0.8), light along +x: n.l = 0.6, n.h = -0.14 */
    mat4(GL_FRONT, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    quad_case("quad_shininess0_nh_negative", 0.0f, 1.0f);
    quad_case("quad_shininess1e-6_nh_negative", 1e-6f, 1.0f);
    quad_case("quad_shininess1_nh_negative", 1.0f, 1.0f);
    quad_case("quad_shininess0_nl_negative", 0.0f, -1.0f);
    return 0;
}
