/* light_eight: all eight lights at once, with different colours and types: three directional, three point lights
 * with different attenuations and two spots. Images: all eight on a sphere and on a plane (flat normal and dome
 * normals), the even lights only, the odd lights only (disabled lights must not contribute), and lights 1..7 with
 * LIGHT0 disabled. GL_MAX_LIGHTS and each light's enable state are printed, and the centre pixels.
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

#define OUT "eight"

static void setup_lights(void)
{
    int i;
    /* 0: white directional, upper left */
    light4(GL_LIGHT0, GL_POSITION, -0.5f, 0.6f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.35f, 0.35f, 0.35f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    /* 1: red directional from the right */
    light4(GL_LIGHT1, GL_POSITION, 1.0f, 0.15f, 0.3f, 0.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.6f, 0.05f, 0.05f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 0.6f, 0.0f, 0.0f, 1.0f);
    /* 2: green point, lower right, linear attenuation */
    light4(GL_LIGHT2, GL_POSITION, 0.9f, -0.8f, 1.3f, 1.0f);
    light4(GL_LIGHT2, GL_DIFFUSE, 0.05f, 0.7f, 0.1f, 1.0f);
    light4(GL_LIGHT2, GL_SPECULAR, 0.0f, 0.4f, 0.0f, 1.0f);
    glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, 0.3f);
    /* 3: blue point, left, quadratic attenuation, with ambient */
    light4(GL_LIGHT3, GL_POSITION, -1.2f, -0.4f, 0.9f, 1.0f);
    light4(GL_LIGHT3, GL_DIFFUSE, 0.1f, 0.2f, 0.9f, 1.0f);
    light4(GL_LIGHT3, GL_AMBIENT, 0.0f, 0.0f, 0.1f, 1.0f);
    glLightf(GL_LIGHT3, GL_CONSTANT_ATTENUATION, 0.5f);
    glLightf(GL_LIGHT3, GL_QUADRATIC_ATTENUATION, 0.4f);
    /* 4: yellow spot from above, aimed at the centre */
    light4(GL_LIGHT4, GL_POSITION, 0.05f, 1.6f, 1.5f, 1.0f);
    light4(GL_LIGHT4, GL_SPOT_DIRECTION, -0.05f, -1.6f, -1.5f, 0.0f);
    light4(GL_LIGHT4, GL_DIFFUSE, 0.7f, 0.6f, 0.0f, 1.0f);
    glLightf(GL_LIGHT4, GL_SPOT_CUTOFF, 27.3f);
    glLightf(GL_LIGHT4, GL_SPOT_EXPONENT, 6.0f);
    /* 5: cyan spot from the lower left */
    light4(GL_LIGHT5, GL_POSITION, -1.5f, -1.4f, 2.0f, 1.0f);
    light4(GL_LIGHT5, GL_SPOT_DIRECTION, 1.2f, 1.1f, -2.0f, 0.0f);
    light4(GL_LIGHT5, GL_DIFFUSE, 0.0f, 0.5f, 0.5f, 1.0f);
    light4(GL_LIGHT5, GL_SPECULAR, 0.0f, 0.6f, 0.6f, 1.0f);
    glLightf(GL_LIGHT5, GL_SPOT_CUTOFF, 28.9f);
    glLightf(GL_LIGHT5, GL_SPOT_EXPONENT, 1.0f);
    /* 6: magenta point, far in front */
    light4(GL_LIGHT6, GL_POSITION, 0.3f, 0.2f, 4.0f, 1.0f);
    light4(GL_LIGHT6, GL_DIFFUSE, 0.4f, 0.0f, 0.3f, 1.0f);
    glLightf(GL_LIGHT6, GL_LINEAR_ATTENUATION, 0.1f);
    /* 7: dim directional from below, specular only */
    light4(GL_LIGHT7, GL_POSITION, 0.2f, -1.0f, 0.4f, 0.0f);
    light4(GL_LIGHT7, GL_DIFFUSE, 0.0f, 0.0f, 0.0f, 1.0f);
    light4(GL_LIGHT7, GL_SPECULAR, 0.7f, 0.7f, 0.3f, 1.0f);
    for (i = 0; i < 8; i++)
        glEnable((GLenum)(GL_LIGHT0 + i));
}

static void enable_mask(unsigned mask)
{
    int i;
    char line[64];
    for (i = 0; i < 8; i++) {
        if (mask & (1u << i))
            glEnable((GLenum)(GL_LIGHT0 + i));
        else
            glDisable((GLenum)(GL_LIGHT0 + i));
        line[i] = glIsEnabled((GLenum)(GL_LIGHT0 + i)) ? '1' : '0';
    }
    line[8] = 0;
    sg_text(OUT, "enabled lights 0..7: %s\n", line);
}

static void draw(const char *name, int what)
{
    clear();
    if (what == 0) {
        sphere(1.0, 48, 24);
    } else if (what == 1) {
        glNormal3f(0.0f, 0.0f, 1.0f);
        grid(-1.03, -0.97, 0.99, 1.01, 40, 0.0);
    } else {
        grid(-1.03, -0.97, 0.99, 1.01, 40, 1.2);
    }
    sg_snapshot(name, 64, 64);
    print_pixel(OUT, name, 31, 33);
    print_pixel(OUT, name, 16, 48);
    print_pixel(OUT, name, 48, 16);
}

int main(int argc, char **argv)
{
    GLint maxl = -777;

    sg_init(argc, argv);
    setup_ortho(64, 64, -1.23, 1.19, -1.21, 1.17);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glGetIntegerv(GL_MAX_LIGHTS, &maxl);
    sg_text(OUT, "GL_MAX_LIGHTS: %d\n", (int)maxl);
    mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
    setup_lights();

    enable_mask(0xFFu);
    draw("sphere_all_eight", 0);
    draw("plane_all_eight", 1);
    draw("dome_all_eight", 2);
    enable_mask(0x55u);
    draw("sphere_even_lights", 0);
    draw("dome_even_lights", 2);
    enable_mask(0xAAu);
    draw("sphere_odd_lights", 0);
    draw("dome_odd_lights", 2);
    enable_mask(0xFEu);
    draw("sphere_lights_1_to_7", 0);
    return 0;
}
