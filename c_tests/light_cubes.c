/* light_cubes: the lecture's scene of 540 cubes (an 18 x 30 grid, each cube turned about its vertical axis), seen in
 * perspective from above at 256x192, rendered four ways: wireframe (every edge, no hidden-line removal, unlit),
 * hidden surfaces removed (depth test and back-face culling, one unlit colour per face direction), flat-shaded
 * (lighting with a point light and a directional light, GL_FLAT: each face takes its 4th vertex's colour) and
 * Gouraud-shaded with a specular highlight (GL_SMOOTH, local viewer). Vertex positions and normals are computed in
 * double in the program; the camera is a glLoadMatrixf; every cube is its own glBegin/glEnd and lies well inside
 * the view volume (no clipping).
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

#define OUT "cubes"
#define W 256
#define H 192
#define NX 30
#define NZ 18

static const int face_vi[6][4] = {
    {0, 1, 3, 2}, /* -x */
    {4, 6, 7, 5}, /* +x */
    {0, 4, 5, 1}, /* -y */
    {2, 3, 7, 6}, /* +y */
    {0, 2, 6, 4}, /* -z */
    {1, 5, 7, 3}, /* +z */
};
static const double face_n[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};

/* corner k of cube (i, j): bit 2 = x, bit 1 = y, bit 0 = z */
static void cube_frame(int i, int j, double *c, double *s, double *cx, double *cz, double *h)
{
    double a = (double)((i * 37 + j * 61) % 90) * PI / 180.0 + 0.05;
    *c = cos(a);
    *s = sin(a);
    *cx = -14.5 + (double)i + 0.013;
    *cz = -1.0 - 1.05 * (double)j;
    *h = 0.28 + 0.04 * (double)((i + 2 * j) % 3);
}

static void corner(int i, int j, int k, GLfloat *out)
{
    double c, s, cx, cz, h;
    double x, y, z;
    cube_frame(i, j, &c, &s, &cx, &cz, &h);
    x = (k & 4) ? 0.3 : -0.3;
    y = (k & 2) ? 2.0 * h : 0.0;
    z = (k & 1) ? 0.3 : -0.3;
    out[0] = (GLfloat)(cx + c * x + s * z);
    out[1] = (GLfloat)y;
    out[2] = (GLfloat)(cz - s * x + c * z);
}

static void camera(void)
{
    /* rotate 55 degrees about x, then translate (0.017, -12, -30): column-major */
    double ca = cos(55.0 * PI / 180.0), sa = sin(55.0 * PI / 180.0);
    GLfloat m[16];
    m[0] = 1.0f; m[1] = 0.0f; m[2] = 0.0f; m[3] = 0.0f;
    m[4] = 0.0f; m[5] = (GLfloat)ca; m[6] = (GLfloat)sa; m[7] = 0.0f;
    m[8] = 0.0f; m[9] = (GLfloat)-sa; m[10] = (GLfloat)ca; m[11] = 0.0f;
    m[12] = 0.017f; m[13] = -12.0f; m[14] = -30.0f; m[15] = 1.0f;
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(m);
}

static void draw_faces(int colour_by_face)
{
    static const GLfloat face_col[6][3] = {
        {0.55f, 0.35f, 0.3f}, {0.75f, 0.5f, 0.4f}, {0.2f, 0.2f, 0.2f},
        {0.95f, 0.9f, 0.7f}, {0.4f, 0.3f, 0.5f}, {0.6f, 0.45f, 0.65f},
    };
    int i, j, f, v;
    for (j = 0; j < NZ; j++) {
        for (i = 0; i < NX; i++) {
            double c, s, cx, cz, h;
            cube_frame(i, j, &c, &s, &cx, &cz, &h);
            glBegin(GL_QUADS);
            for (f = 0; f < 6; f++) {
                double nx = face_n[f][0], nz = face_n[f][2];
                if (colour_by_face)
                    glColor3fv(face_col[f]);
                glNormal3f((GLfloat)(c * nx + s * nz), (GLfloat)face_n[f][1], (GLfloat)(-s * nx + c * nz));
                for (v = 0; v < 4; v++) {
                    GLfloat p[3];
                    corner(i, j, face_vi[f][v], p);
                    glVertex3fv(p);
                }
            }
            glEnd();
        }
    }
}

static void draw_edges(void)
{
    static const int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                     {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    int i, j, e;
    for (j = 0; j < NZ; j++) {
        for (i = 0; i < NX; i++) {
            glBegin(GL_LINES);
            for (e = 0; e < 12; e++) {
                GLfloat p[3], q[3];
                corner(i, j, edges[e][0], p);
                corner(i, j, edges[e][1], q);
                glVertex3fv(p);
                glVertex3fv(q);
            }
            glEnd();
        }
    }
}

int main(int argc, char **argv)
{
    GLfloat model_ambient[4] = {0.15f, 0.15f, 0.18f, 1.0f};

    sg_init(argc, argv);
    sg_make_context(W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.55, 0.55, -0.5507, 0.2743, 1.0, 100.0);
    camera();
    glClearColor(0.05f, 0.05f, 0.12f, 1.0f);

    /* 1. wireframe */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(0.9f, 0.9f, 0.8f);
    draw_edges();
    sg_snapshot("cubes_wireframe", W, H);

    /* 2. hidden surfaces removed, unlit, one colour per face direction */
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_faces(1);
    sg_snapshot("cubes_hidden_surface", W, H);

    /* lights, set under the camera: a point light above the middle of the grid and a dim directional light */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    light4(GL_LIGHT0, GL_POSITION, 2.1f, 5.3f, -7.2f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.9f, 0.75f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.03f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.002f);
    light4(GL_LIGHT1, GL_POSITION, -0.6f, 0.5f, 0.4f, 0.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.25f, 0.3f, 0.45f, 1.0f);
    mat4(GL_FRONT, GL_AMBIENT, 0.6f, 0.5f, 0.4f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.55f, 0.4f, 1.0f);

    /* 3. flat */
    glShadeModel(GL_FLAT);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_faces(0);
    sg_snapshot("cubes_flat", W, H);

    /* 4. Gouraud with specular, local viewer */
    glShadeModel(GL_SMOOTH);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    mat4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_faces(0);
    sg_snapshot("cubes_gouraud_specular", W, H);
    return 0;
}
