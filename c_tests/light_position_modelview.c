/* light_position_modelview: GL_POSITION and GL_SPOT_DIRECTION are transformed by the modelview current at the
 * glLightfv call and stored in eye coordinates; changing the modelview afterwards must not move the light. Cases:
 * a directional light set under a 60-degree rotation, then the sphere drawn under identity (lit from the right) and
 * under another rotation (the light stays, the sphere turns); a point light set under a translation, then a plane
 * drawn under a different translation and rotation; the reference's T(1,2,3)*R90z*S2 mapping (1,0,0,1) to (1,4,3,1);
 * a position with w = 0.5 (stored undivided, lit as if divided); a light set while the matrix mode is PROJECTION
 * (only the modelview applies); a spot direction set under a rotation (x by -70) and under a non-uniform scale
 * (upper 3x3, no normalization: (0,1,1) under scale(1,4,1) is (0,4,1)), with images. glGetLightfv(GL_POSITION /
 * GL_SPOT_DIRECTION) is printed after each.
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

#define OUT "position_modelview"

static void show(const char *label)
{
    char l[128];
    snprintf(l, sizeof l, "%s: GL_POSITION", label);
    print_light(OUT, l, GL_LIGHT0, GL_POSITION, 4);
    snprintf(l, sizeof l, "%s: GL_SPOT_DIRECTION", label);
    print_light(OUT, l, GL_LIGHT0, GL_SPOT_DIRECTION, 4);
}

static void plane(void)
{
    glNormal3f(0.0f, 0.0f, 1.0f);
    grid(-1.03, -0.97, 0.99, 1.01, 40, 0.0);
}

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    setup_ortho(64, 64, -1.23, 1.19, -1.21, 1.17);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    show("default");

    /* 1. directional (0,0,1,0) under a 60-degree rotation about y: eye direction (sin 60, 0, cos 60) */
    glPushMatrix();
    glRotatef(60.0f, 0.0f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
    glPopMatrix();
    show("directional under rotate(60,y)");
    clear();
    sphere(1.0, 40, 20);
    sg_snapshot("directional_rotated_sphere_identity", 64, 64);
    clear();
    glPushMatrix();
    glRotatef(-75.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    sphere(1.0, 40, 20);
    glPopMatrix();
    sg_snapshot("directional_rotated_sphere_turned", 64, 64);
    show("after drawing under another modelview");

    /* 2. point light (0,0,0,1) under translate(-0.6, 0.5, 0.7) */
    glPushMatrix();
    glTranslatef(-0.6f, 0.5f, 0.7f);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 0.0f, 1.0f);
    glPopMatrix();
    show("point under translate(-0.6,0.5,0.7)");
    clear();
    plane();
    sg_snapshot("point_translated_plane_identity", 64, 64);
    clear();
    glPushMatrix();
    glTranslatef(0.3f, -0.2f, -0.3f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-15.0f, 0.0f, 1.0f, 0.0f);
    plane();
    glPopMatrix();
    sg_snapshot("point_translated_plane_moved", 64, 64);

    /* 3. the reference's example: T(1,2,3) R90z S2 maps (1,0,0,1) to (1,4,3,1) */
    glPushMatrix();
    glTranslatef(1.0f, 2.0f, 3.0f);
    glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
    glScalef(2.0f, 2.0f, 2.0f);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 0.0f, 0.0f, 1.0f);
    glPopMatrix();
    show("(1,0,0,1) under T(1,2,3) R90z S2");

    /* 4. w = 0.5: (0.4, 0.3, 0.6, 0.5) is stored as given and lights from (0.8, 0.6, 1.2) */
    light4(GL_LIGHT0, GL_POSITION, 0.4f, 0.3f, 0.6f, 0.5f);
    show("w = 0.5");
    clear();
    plane();
    sg_snapshot("position_w_half_plane", 64, 64);
    light4(GL_LIGHT0, GL_POSITION, 0.8f, 0.6f, 1.2f, 1.0f);
    clear();
    plane();
    sg_snapshot("position_w_one_same_point_plane", 64, 64);

    /* 5. set while the matrix mode is PROJECTION: the modelview (a rotation) applies, not the projection */
    glPushMatrix();
    glRotatef(-50.0f, 0.0f, 1.0f, 0.0f);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glTranslatef(5.0f, 0.0f, 0.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
    show("directional set in PROJECTION mode under modelview rotate(-50,y)");
    clear();
    sphere(1.0, 40, 20);
    sg_snapshot("set_in_projection_mode_sphere", 64, 64);

    /* 6. spot direction (0,0,-1) under rotate(-70, x): (0, -sin 70, -cos 70), pointing down at the plane */
    light4(GL_LIGHT0, GL_POSITION, 0.05f, 1.4f, 0.35f, 1.0f);
    glPushMatrix();
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
    glPopMatrix();
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 35.3f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f);
    show("spot direction (0,0,-1) under rotate(-70,x)");
    clear();
    plane();
    sg_snapshot("spot_direction_rotated_plane", 64, 64);
    clear();
    glPushMatrix();
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    plane();
    glPopMatrix();
    sg_snapshot("spot_direction_rotated_plane_turned", 64, 64);

    /* 7. spot direction (0,1,1) under scale(1,4,1): stored (0,4,1), not normalized */
    glPushMatrix();
    glScalef(1.0f, 4.0f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 1.0f, 1.0f, 0.0f);
    glPopMatrix();
    show("spot direction (0,1,1) under scale(1,4,1)");
    /* a spot below the plane's bottom edge pointing up and slightly forward lights a patch */
    light4(GL_LIGHT0, GL_POSITION, 0.02f, -1.5f, 0.45f, 1.0f);
    glPushMatrix();
    glScalef(1.0f, 4.0f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.5f, -0.4f, 0.0f);
    glPopMatrix();
    show("spot direction (0,0.5,-0.4) under scale(1,4,1)");
    clear();
    plane();
    sg_snapshot("spot_direction_scaled_plane", 64, 64);
    return 0;
}
