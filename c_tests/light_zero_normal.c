/* light_zero_normal: degenerate and integer normals with lighting. glNormal3f(0,0,0) leaves only emission and
 * ambient (n.l = 0, and no specular since n.l > 0 fails), without GL_NORMALIZE, with GL_RESCALE_NORMAL and with
 * GL_NORMALIZE (0/0 = NaN, which the max(x, 0) clamps drop: still ambient only). Integer normals map (2c+1)/(2^b-1):
 * glNormal3b(0,0,0) is (1/255, 1/255, 1/255), which GL_NORMALIZE turns into a full-length diagonal normal (lit);
 * glNormal3b(127,-128,0), glNormal3s and glNormal3i extremes are printed. Images: a zero-normal quad in each mode,
 * and spheres whose normals are quantized to bytes, shorts and ints (glNormal3bv/sv/iv). The current normal and
 * the centre pixel are printed for each case.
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

#define OUT "zero_normal"

static void quad(const char *name)
{
    glBegin(GL_QUADS);
    glVertex3f(-0.83f, -0.79f, 0.0f);
    glVertex3f(0.81f, -0.79f, 0.0f);
    glVertex3f(0.81f, 0.77f, 0.0f);
    glVertex3f(-0.83f, 0.77f, 0.0f);
    glEnd();
    sg_snapshot(name, 64, 64);
    print_pixel(OUT, name, 32, 32);
}

static void set_mode(int mode)
{
    if (mode == 1)
        glEnable(GL_RESCALE_NORMAL);
    else
        glDisable(GL_RESCALE_NORMAL);
    if (mode == 2)
        glEnable(GL_NORMALIZE);
    else
        glDisable(GL_NORMALIZE);
}

static int clampi(double v, double lo, double hi)
{
    if (v < lo)
        v = lo;
    if (v > hi)
        v = hi;
    return (int)v;
}

/* sphere with normals quantized: kind 0 = byte, 1 = short, 2 = int */
static void quant_vertex(double lat, double lon, int kind)
{
    double n[3];
    int k;
    n[0] = cos(lat) * sin(lon);
    n[1] = sin(lat);
    n[2] = cos(lat) * cos(lon);
    if (kind == 0) {
        GLbyte b[3];
        for (k = 0; k < 3; k++)
            b[k] = (GLbyte)clampi(floor((n[k] * 255.0 - 1.0) / 2.0 + 0.5), -128, 127);
        glNormal3bv(b);
    } else if (kind == 1) {
        GLshort s[3];
        for (k = 0; k < 3; k++)
            s[k] = (GLshort)clampi(floor((n[k] * 65535.0 - 1.0) / 2.0 + 0.5), -32768, 32767);
        glNormal3sv(s);
    } else {
        GLint iv[3];
        for (k = 0; k < 3; k++)
            iv[k] = (GLint)clampi(floor(n[k] * 2147483647.0), -2147483647.0, 2147483647.0);
        glNormal3iv(iv);
    }
    glVertex3f((GLfloat)(n[0] * 0.97), (GLfloat)(n[1] * 0.97), (GLfloat)(n[2] * 0.97));
}

static void quant_sphere(int kind)
{
    int i, j;
    const int slices = 40, stacks = 20;
    for (j = 0; j < stacks; j++) {
        double a0 = PI * j / stacks - PI / 2, a1 = PI * (j + 1) / stacks - PI / 2;
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= slices; i++) {
            double p = 2 * PI * i / slices;
            quant_vertex(a1, p, kind);
            quant_vertex(a0, p, kind);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const char *modes[3] = {"plain", "rescale", "normalize"};
    char name[96];
    int m;

    sg_init(argc, argv);
    setup_ortho(64, 64, -1.23, 1.19, -1.21, 1.17);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.2f, 1.0f, 0.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    mat4(GL_FRONT, GL_EMISSION, 0.05f, 0.0f, 0.1f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);

    /* zero normal: ambient + emission only, whatever the mode (shininess 0 makes any specular obvious) */
    for (m = 0; m < 3; m++) {
        set_mode(m);
        clear();
        glNormal3f(0.0f, 0.0f, 0.0f);
        snprintf(name, sizeof name, "zero_normal_%s", modes[m]);
        quad(name);
    }
    sg_getf(OUT, "GL_CURRENT_NORMAL after glNormal3f(0,0,0)", GL_CURRENT_NORMAL, 3);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);

    /* integer forms of the zero normal: not zero */
    for (m = 0; m < 3; m += 2) {
        set_mode(m);
        clear();
        glNormal3b(0, 0, 0);
        snprintf(name, sizeof name, "normal3b_000_%s", modes[m]);
        quad(name);
        clear();
        glNormal3s(0, 0, 0);
        snprintf(name, sizeof name, "normal3s_000_%s", modes[m]);
        quad(name);
        clear();
        glNormal3i(0, 0, 0);
        snprintf(name, sizeof name, "normal3i_000_%s", modes[m]);
        quad(name);
    }
    glNormal3b(0, 0, 0);
    sg_getf(OUT, "glNormal3b(0,0,0)", GL_CURRENT_NORMAL, 3);
    glNormal3s(0, 0, 0);
    sg_getf(OUT, "glNormal3s(0,0,0)", GL_CURRENT_NORMAL, 3);
    glNormal3i(0, 0, 0);
    sg_getf(OUT, "glNormal3i(0,0,0)", GL_CURRENT_NORMAL, 3);
    glNormal3b(127, -128, 64);
    sg_getf(OUT, "glNormal3b(127,-128,64)", GL_CURRENT_NORMAL, 3);
    glNormal3s(32767, -32768, 16384);
    sg_getf(OUT, "glNormal3s(32767,-32768,16384)", GL_CURRENT_NORMAL, 3);
    glNormal3i(2147483647, -2147483647 - 1, 1073741824);
    sg_getf(OUT, "glNormal3i(INT_MAX,INT_MIN,2^30)", GL_CURRENT_NORMAL, 3);
    glNormal3d(0.1, -0.2, 0.3);
    sg_getf(OUT, "glNormal3d(0.1,-0.2,0.3)", GL_CURRENT_NORMAL, 3);

    /* lit quads with integer normals (no normalization): the mapped lengths show in the diffuse term */
    set_mode(0);
    mat4(GL_FRONT, GL_SPECULAR, 0.2f, 0.2f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
    clear();
    glNormal3b(20, 13, 127);
    quad("normal3b_20_13_127");
    clear();
    glNormal3b(20, 13, 60);
    quad("normal3b_20_13_60");
    clear();
    glNormal3s(5000, 3000, 30000);
    quad("normal3s_5000_3000_30000");
    clear();
    glNormal3i(400000000, 300000000, 2000000000);
    quad("normal3i_4e8_3e8_2e9");

    /* spheres with quantized normals */
    clear();
    quant_sphere(0);
    sg_snapshot("sphere_normal3bv", 64, 64);
    clear();
    quant_sphere(1);
    sg_snapshot("sphere_normal3sv", 64, 64);
    clear();
    quant_sphere(2);
    sg_snapshot("sphere_normal3iv", 64, 64);
    set_mode(2);
    clear();
    quant_sphere(0);
    sg_snapshot("sphere_normal3bv_normalize", 64, 64);
    return 0;
}
