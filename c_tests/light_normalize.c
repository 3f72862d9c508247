/* light_normalize: GL_NORMALIZE vs GL_RESCALE_NORMAL vs neither (and both), under uniform scales 2 and 0.5 and the
 * non-uniform scales (1,1,3) and (3,1,1). One image per scale with four spheres (top left: neither, top right:
 * RESCALE_NORMAL, bottom left: NORMALIZE, bottom right: both), unit normals in object space, a directional light
 * with specular. Then, with GL_FLAT and the default light and material, a small quad with one of three unit normals
 * is drawn under every scale and mode and its centre pixel printed (the reference's example: under (1,1,3) the
 * normal (1,0,1)/sqrt 2 gives 58 unnormalized, 154 with RESCALE and 75 with NORMALIZE).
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

#define OUT "normalize"

static void set_mode(int mode)
{
    if (mode & 1)
        glEnable(GL_RESCALE_NORMAL);
    else
        glDisable(GL_RESCALE_NORMAL);
    if (mode & 2)
        glEnable(GL_NORMALIZE);
    else
        glDisable(GL_NORMALIZE);
}

int main(int argc, char **argv)
{
    static const GLfloat scales[4][3] = {{2, 2, 2}, {0.5f, 0.5f, 0.5f}, {1, 1, 3}, {3, 1, 1}};
    static const char *scale_names[4] = {"scale2", "scale0_5", "scale_1_1_3", "scale_3_1_1"};
    static const char *mode_names[4] = {"neither", "rescale", "normalize", "both"};
    static const GLfloat centres[4][2] = {{-0.52f, 0.47f}, {0.49f, 0.51f}, {-0.48f, -0.53f}, {0.53f, -0.49f}};
    GLfloat normals[3][3];
    int s, m, k;

    normals[0][0] = (GLfloat)(1.0 / sqrt(2.0));
    normals[0][1] = 0.0f;
    normals[0][2] = (GLfloat)(1.0 / sqrt(2.0));
    normals[1][0] = 0.0f;
    normals[1][1] = 0.6f;
    normals[1][2] = 0.8f;
    normals[2][0] = 0.6f;
    normals[2][1] = -0.48f;
    normals[2][2] = 0.64f;

    sg_init(argc, argv);
    setup_ortho(128, 128, -1.03, 0.99, -0.98, 1.04);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    sg_text(OUT, "defaults: NORMALIZE %d RESCALE_NORMAL %d\n", (int)glIsEnabled(GL_NORMALIZE),
            (int)glIsEnabled(GL_RESCALE_NORMAL));

    /* images: spheres */
    light4(GL_LIGHT0, GL_POSITION, 0.4f, 0.5f, 1.0f, 0.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);
    for (s = 0; s < 4; s++) {
        /* object radius so that the scaled sphere fits a quadrant */
        double r = 0.4 / (scales[s][0] > scales[s][1] ? scales[s][0] : scales[s][1]);
        clear();
        for (m = 0; m < 4; m++) {
            set_mode(m);
            glPushMatrix();
            glTranslatef(centres[m][0], centres[m][1], 0.0f);
            glScalef(scales[s][0], scales[s][1], scales[s][2]);
            sphere(r, 40, 20);
            glPopMatrix();
        }
        sg_snapshot(scale_names[s], 128, 128);
    }

    /* sampled values: flat shading, default light (0,0,1,0) and material */
    glShadeModel(GL_FLAT);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);
    for (s = 0; s < 4; s++) {
        for (m = 0; m < 4; m++) {
            for (k = 0; k < 3; k++) {
                GLubyte p[4] = {0, 0, 0, 0};
                set_mode(m);
                clear();
                glPushMatrix();
                glScalef(scales[s][0], scales[s][1], scales[s][2]);
                glNormal3fv(normals[k]);
                glBegin(GL_QUADS);
                glVertex3f(-0.13f, -0.11f, 0.0f);
                glVertex3f(0.12f, -0.11f, 0.0f);
                glVertex3f(0.12f, 0.14f, 0.0f);
                glVertex3f(-0.13f, 0.14f, 0.0f);
                glEnd();
                glPopMatrix();
                glReadPixels(64, 64, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
                sg_text(OUT, "%s %s normal %d: %d %d %d %d\n", scale_names[s], mode_names[m], k, p[0], p[1], p[2],
                        p[3]);
            }
        }
    }
    /* the normal itself is stored unnormalized whatever the mode */
    set_mode(3);
    glNormal3f(0.0f, 3.0f, 4.0f);
    sg_getf(OUT, "GL_CURRENT_NORMAL after glNormal3f(0,3,4) with both enabled", GL_CURRENT_NORMAL, 3);
    return 0;
}
