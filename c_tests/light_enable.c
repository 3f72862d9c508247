/* light_enable: glEnable / glDisable / glIsEnabled of GL_LIGHTING, GL_LIGHT0..7, GL_COLOR_MATERIAL, GL_NORMALIZE and
 * GL_RESCALE_NORMAL, read back with glIsEnabled, glGetBooleanv, glGetIntegerv and glGetFloatv after each change;
 * GL_LIGHT0+8 gives INVALID_ENUM for glEnable, glDisable and glIsEnabled (which returns 0); glEnable and glIsEnabled
 * inside Begin/End give INVALID_OPERATION (glIsEnabled returns 0 there). One image with four quads drawn under
 * different enables: lighting off (the current colour), lighting on with LIGHT0, lighting on with no light enabled
 * (emission + scene ambient only), and a light re-enabled after being disabled (its parameters kept).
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

#define OUT "enable"

static void state(const char *label, GLenum cap)
{
    GLboolean b = 7;
    GLint i = -777;
    GLfloat f = -777.0f;
    GLboolean e = glIsEnabled(cap);
    glGetBooleanv(cap, &b);
    glGetIntegerv(cap, &i);
    glGetFloatv(cap, &f);
    sg_text(OUT, "%s: IsEnabled %d Booleanv %d Integerv %d Floatv %.9g\n", label, (int)e, (int)b, (int)i, (double)f);
}

static void all_lights(const char *label)
{
    char line[16];
    int i;
    for (i = 0; i < 8; i++)
        line[i] = glIsEnabled((GLenum)(GL_LIGHT0 + i)) ? '1' : '0';
    line[8] = 0;
    sg_text(OUT, "%s: LIGHT0..7 %s\n", label, line);
}

static void quad(double x0, double y0, double x1, double y1)
{
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_QUADS);
    glVertex2f((GLfloat)x0, (GLfloat)y0);
    glVertex2f((GLfloat)x1, (GLfloat)y0);
    glVertex2f((GLfloat)x1, (GLfloat)y1);
    glVertex2f((GLfloat)x0, (GLfloat)y1);
    glEnd();
}

int main(int argc, char **argv)
{
    static const struct {
        GLenum cap;
        const char *name;
    } caps[5] = {{GL_LIGHTING, "GL_LIGHTING"},
                 {GL_COLOR_MATERIAL, "GL_COLOR_MATERIAL"},
                 {GL_NORMALIZE, "GL_NORMALIZE"},
                 {GL_RESCALE_NORMAL, "GL_RESCALE_NORMAL"},
                 {GL_LIGHT0, "GL_LIGHT0"}};
    char label[96];
    int i;
    GLboolean r;

    sg_init(argc, argv);
    sg_make_context(64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.23, 1.19, -1.21, 1.17, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    for (i = 0; i < 5; i++) {
        snprintf(label, sizeof label, "%s default", caps[i].name);
        state(label, caps[i].cap);
        glEnable(caps[i].cap);
        snprintf(label, sizeof label, "%s after glEnable", caps[i].name);
        state(label, caps[i].cap);
        glEnable(caps[i].cap);
        snprintf(label, sizeof label, "%s after a second glEnable", caps[i].name);
        state(label, caps[i].cap);
        glDisable(caps[i].cap);
        snprintf(label, sizeof label, "%s after glDisable", caps[i].name);
        state(label, caps[i].cap);
    }
    sg_err(OUT, "glGetError after the valid calls");
    /* enabling GL_COLOR_MATERIAL copied the current colour (1,1,1,1) into the ambient and diffuse */
    print_material(OUT, "front ambient after the COLOR_MATERIAL enable", GL_FRONT, GL_AMBIENT, 4);
    print_material(OUT, "back diffuse after the COLOR_MATERIAL enable", GL_BACK, GL_DIFFUSE, 4);
    for (i = 0; i < 8; i++) {
        glEnable((GLenum)(GL_LIGHT0 + i));
        snprintf(label, sizeof label, "after glEnable(GL_LIGHT%d)", i);
        all_lights(label);
    }
    for (i = 0; i < 8; i += 2) {
        glDisable((GLenum)(GL_LIGHT0 + i));
        snprintf(label, sizeof label, "after glDisable(GL_LIGHT%d)", i);
        all_lights(label);
    }
    for (i = 0; i < 8; i++) {
        snprintf(label, sizeof label, "GL_LIGHT%d", i);
        state(label, (GLenum)(GL_LIGHT0 + i));
    }
    sg_err(OUT, "glGetError after the light calls");

    glEnable(GL_LIGHT0 + 8);
    sg_err(OUT, "glEnable(GL_LIGHT0+8)");
    glDisable(GL_LIGHT0 + 8);
    sg_err(OUT, "glDisable(GL_LIGHT0+8)");
    r = glIsEnabled(GL_LIGHT0 + 8);
    sg_text(OUT, "glIsEnabled(GL_LIGHT0+8) returned %d\n", (int)r);
    sg_err(OUT, "glIsEnabled(GL_LIGHT0+8)");
    glEnable(GL_LIGHT0 - 1);
    sg_err(OUT, "glEnable(GL_LIGHT0-1)");
    all_lights("after the failures");

    glBegin(GL_POINTS);
    glEnable(GL_LIGHTING);
    glEnd();
    sg_err(OUT, "glEnable(GL_LIGHTING) inside glBegin/glEnd");
    state("GL_LIGHTING after the failed glEnable", GL_LIGHTING);
    glBegin(GL_POINTS);
    r = glIsEnabled(GL_LIGHT1);
    glEnd();
    sg_text(OUT, "glIsEnabled(GL_LIGHT1) inside glBegin/glEnd returned %d\n", (int)r);
    sg_err(OUT, "glIsEnabled inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glDisable(GL_LIGHT1);
    glEnd();
    sg_err(OUT, "glDisable(GL_LIGHT1) inside glBegin/glEnd");
    state("GL_LIGHT1 after the failed glDisable", GL_LIGHT1);

    /* the image */
    for (i = 0; i < 8; i++)
        glDisable((GLenum)(GL_LIGHT0 + i));
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    light4(GL_LIGHT3, GL_DIFFUSE, 0.2f, 0.9f, 0.3f, 1.0f);
    light4(GL_LIGHT3, GL_POSITION, 0.3f, 0.3f, 1.0f, 0.0f);
    mat4(GL_FRONT, GL_EMISSION, 0.13f, 0.0f, 0.0f, 1.0f);
    mat4(GL_FRONT, GL_AMBIENT, 0.7f, 0.6f, 0.9f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.6f, 0.6f, 0.6f, 1.0f);
    glColor3f(0.9f, 0.5f, 0.1f);
    /* top left: lighting off -> the colour (lights on do not matter) */
    glEnable(GL_LIGHT0);
    quad(-1.03, 0.07, -0.05, 0.99);
    /* top right: lighting on, LIGHT0 */
    glEnable(GL_LIGHTING);
    quad(0.07, 0.07, 0.99, 0.99);
    /* bottom left: lighting on, no light */
    glDisable(GL_LIGHT0);
    quad(-1.03, -0.97, -0.05, -0.05);
    /* bottom right: LIGHT3 disabled then enabled again: its parameters are kept */
    glEnable(GL_LIGHT3);
    glDisable(GL_LIGHT3);
    glEnable(GL_LIGHT3);
    quad(0.07, -0.97, 0.99, -0.05);
    sg_snapshot("enables_four_quads", 64, 64);
    print_pixel(OUT, "lighting off", 16, 48);
    print_pixel(OUT, "lighting on, LIGHT0", 48, 48);
    print_pixel(OUT, "lighting on, no light", 16, 16);
    print_pixel(OUT, "lighting on, LIGHT3 re-enabled", 48, 16);
    return 0;
}
