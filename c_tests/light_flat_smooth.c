/* light_flat_smooth: lit primitives with a different normal at every vertex, under three coloured directional
 * lights, GL_FLAT vs GL_SMOOTH. Flat shading must take the lit colour of GL's provoking vertex: the last vertex of
 * each triangle, strip/fan triangle, quad and quad-strip quad, the FIRST vertex of a GL_POLYGON, the second vertex of
 * each line segment. Images for triangles, a triangle strip, a triangle fan, quads, a quad strip, a polygon and a
 * line strip, each flat and smooth. The vertex positions are the ones of flat_shading.c (pixel coordinates).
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

#define OUT "flat_smooth"
#define W 64
#define H 64

static void normal_for(int i)
{
    double a = 1.3 * i + 0.4, t = 0.35 + 0.45 * ((i * 5) % 7) / 6.0;
    double nx = t * cos(a), ny = t * sin(a), len = sqrt(nx * nx + ny * ny + 1.0);
    glNormal3f((GLfloat)(nx / len), (GLfloat)(ny / len), (GLfloat)(1.0 / len));
}

static void draw(const char *name, GLenum mode, const GLfloat (*v)[2], int n)
{
    int s, i;
    char label[64];
    for (s = 0; s < 2; s++) {
        glShadeModel(s ? GL_SMOOTH : GL_FLAT);
        clear();
        glBegin(mode);
        for (i = 0; i < n; i++) {
            normal_for(i);
            glVertex2fv(v[i]);
        }
        glEnd();
        snprintf(label, sizeof label, "%s_%s", name, s ? "smooth" : "flat");
        sg_snapshot(label, W, H);
    }
}

int main(int argc, char **argv)
{
    static const GLfloat tris[6][2] = {
        {3.13f, 4.37f}, {60.21f, 8.69f}, {30.57f, 40.11f},
        {8.41f, 45.23f}, {55.17f, 36.83f}, {20.71f, 61.29f},
    };
    static const GLfloat strip[7][2] = {
        {4.13f, 6.29f}, {9.71f, 55.37f}, {22.43f, 10.17f}, {28.91f, 58.63f},
        {41.27f, 4.83f}, {47.59f, 52.21f}, {60.37f, 20.47f},
    };
    static const GLfloat fan[6][2] = {
        {31.37f, 30.61f}, {58.13f, 33.29f}, {50.71f, 56.43f}, {20.19f, 59.87f}, {4.53f, 35.11f}, {15.29f, 5.77f},
    };
    static const GLfloat quads[8][2] = {
        {4.13f, 5.29f}, {28.71f, 7.37f}, {26.43f, 29.17f}, {6.91f, 27.63f},
        {33.27f, 34.83f}, {60.59f, 36.21f}, {57.37f, 60.47f}, {35.17f, 58.39f},
    };
    static const GLfloat qstrip[8][2] = {
        {4.13f, 6.29f}, {5.71f, 57.37f}, {20.43f, 9.17f}, {22.91f, 52.63f},
        {40.27f, 5.83f}, {41.59f, 59.21f}, {59.37f, 12.47f}, {58.17f, 50.39f},
    };
    static const GLfloat poly[6][2] = {
        {20.13f, 4.29f}, {46.71f, 6.37f}, {60.43f, 30.17f}, {44.91f, 58.63f}, {18.27f, 57.83f}, {4.59f, 32.21f},
    };
    static const GLfloat pts[8][2] = {
        {5.13f, 7.37f}, {20.61f, 9.22f}, {40.29f, 12.71f}, {58.83f, 30.17f},
        {33.41f, 50.63f}, {10.77f, 55.11f}, {48.19f, 58.43f}, {27.57f, 29.91f},
    };
    GLfloat none[4] = {0.05f, 0.05f, 0.05f, 1.0f};

    sg_init(argc, argv);
    sg_make_context(W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.4f, 0.4f, 0.4f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 6.0f);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 0.0f, 0.6f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.1f, 0.1f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    light4(GL_LIGHT1, GL_POSITION, 0.0f, 1.0f, 0.6f, 0.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.1f, 1.0f, 0.1f, 1.0f);
    light4(GL_LIGHT2, GL_POSITION, 0.9f, -0.5f, 0.6f, 0.0f);
    light4(GL_LIGHT2, GL_DIFFUSE, 0.1f, 0.2f, 1.0f, 1.0f);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHT2);

    draw("triangles", GL_TRIANGLES, tris, 6);
    draw("triangle_strip", GL_TRIANGLE_STRIP, strip, 7);
    draw("triangle_fan", GL_TRIANGLE_FAN, fan, 6);
    draw("quads", GL_QUADS, quads, 8);
    draw("quad_strip", GL_QUAD_STRIP, qstrip, 8);
    draw("polygon", GL_POLYGON, poly, 6);
    draw("line_strip", GL_LINE_STRIP, pts, 8);
    return 0;
}
