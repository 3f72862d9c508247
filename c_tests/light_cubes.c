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

#include "light_common.h"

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
