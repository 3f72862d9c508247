/* light_two_side: GL_LIGHT_MODEL_TWO_SIDE with a different back material. An open cylinder tilted toward the viewer
 * shows its outside (front faces) and, through the top opening, its inside (back faces). Two-sided: the inside uses
 * the back material with the normal flipped; one-sided: the inside uses the front material with the unflipped
 * (outward) normal. Also two-sided with GL_CULL_FACE culling back faces (outside only) and front faces (inside
 * only), with glFrontFace(GL_CW) (the roles swap), with a point light on the cylinder's axis (two-sided: the inside
 * is lit; one-sided: nothing facing the light), and a twisted ribbon that turns its back to the viewer halfway,
 * two- and one-sided. The cylinder is drawn without the depth test, far wall (back faces) first, so that no depth
 * ties decide what shows where the walls fold at the silhouette. GL_LIGHT_MODEL_TWO_SIDE is printed.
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

#define OUT "two_side"
#define W 64
#define H 64

/* An open cylinder around the y axis, radius r, y in [-hh, hh], outward normals, CCW seen from outside. */
static void cylinder(double r, double hh, int seg)
{
    int i;
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= seg; i++) {
        double a = 2 * PI * i / seg + 0.037;
        GLfloat s = (GLfloat)sin(a), c = (GLfloat)cos(a);
        glNormal3f(s, 0.0f, c);
        glVertex3f((GLfloat)r * s, (GLfloat)hh, (GLfloat)r * c);
        glVertex3f((GLfloat)r * s, (GLfloat)-hh, (GLfloat)r * c);
    }
    glEnd();
}

/* A ribbon along x in [-1, 1], half width 0.3, twisted by 180 degrees about the x axis along its length. */
static void ribbon(int seg)
{
    int i;
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= seg; i++) {
        double x = -1.0 + 2.0 * i / seg, t = PI * i / seg * 0.999 + 0.2;
        GLfloat c = (GLfloat)cos(t), s = (GLfloat)sin(t);
        glNormal3f(0.0f, -s, c);
        glVertex3f((GLfloat)x, 0.3f * c, 0.3f * s);
        glVertex3f((GLfloat)x, -0.3f * c, -0.3f * s);
    }
    glEnd();
}

/* Draws the cylinder without the depth test, in two passes: the back faces (the far wall's inside) first, then the
 * front faces (the near wall's outside) over them. This is the correct visibility for this view and avoids depth
 * ties where the walls fold over at the silhouette. passes: 1 = back faces only, 2 = front faces only, 3 = both. */
static void draw_cylinder_passes(const char *name, int passes)
{
    int p;
    clear();
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    for (p = 0; p < 2; p++) {
        if (!(passes & (1 << p)))
            continue;
        glCullFace(p == 0 ? GL_FRONT : GL_BACK);
        glPushMatrix();
        glTranslatef(0.013f, -0.12f, 0.0f);
        glRotatef(38.0f, 1.0f, 0.0f, 0.0f);
        glRotatef(11.0f, 0.0f, 1.0f, 0.0f);
        cylinder(0.8, 0.55, 48);
        glPopMatrix();
    }
    glDisable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    sg_snapshot(name, W, H);
}

static void draw_cylinder(const char *name)
{
    draw_cylinder_passes(name, 3);
}

static void draw_ribbon(const char *name)
{
    clear();
    glPushMatrix();
    glRotatef(15.0f, 0.0f, 0.0f, 1.0f);
    ribbon(41);
    glPopMatrix();
    sg_snapshot(name, W, H);
}

int main(int argc, char **argv)
{
    GLboolean b = 7;

    sg_init(argc, argv);
    setup_ortho(W, H, -1.23, 1.19, -1.21, 1.17);
    glDisable(GL_CULL_FACE);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.2f, 0.5f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);

    mat4(GL_FRONT, GL_AMBIENT, 0.4f, 0.2f, 0.1f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.35f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    mat4(GL_BACK, GL_AMBIENT, 0.1f, 0.2f, 0.5f, 1.0f);
    mat4(GL_BACK, GL_DIFFUSE, 0.2f, 0.5f, 0.95f, 1.0f);
    mat4(GL_BACK, GL_SPECULAR, 0.3f, 0.9f, 0.3f, 1.0f);
    mat4(GL_BACK, GL_EMISSION, 0.05f, 0.0f, 0.1f, 1.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 10.0f);

    glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, &b);
    sg_text(OUT, "default TWO_SIDE: %d\n", (int)b);
    draw_cylinder("cylinder_one_side");
    draw_ribbon("ribbon_one_side");

    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, &b);
    sg_text(OUT, "after glLightModeli(TWO_SIDE, 1): %d\n", (int)b);
    draw_cylinder("cylinder_two_side");
    draw_ribbon("ribbon_two_side");

    draw_cylinder_passes("cylinder_two_side_cull_back", 2);
    draw_cylinder_passes("cylinder_two_side_cull_front", 1);

    /* GL_CW: the outside is now the back. The pass order is reversed too, since "front" now means the far wall. */
    glFrontFace(GL_CW);
    clear();
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glPushMatrix();
    glTranslatef(0.013f, -0.12f, 0.0f);
    glRotatef(38.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(11.0f, 0.0f, 1.0f, 0.0f);
    cylinder(0.8, 0.55, 48);
    glCullFace(GL_FRONT);
    cylinder(0.8, 0.55, 48);
    glPopMatrix();
    glDisable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    sg_snapshot("cylinder_two_side_front_face_cw", W, H);
    glFrontFace(GL_CCW);

    /* a point light on the axis, inside the cylinder, set under the cylinder's modelview */
    glPushMatrix();
    glTranslatef(0.013f, -0.12f, 0.0f);
    glRotatef(38.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(11.0f, 0.0f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.1f, 0.0f, 1.0f);
    glPopMatrix();
    draw_cylinder("cylinder_inner_light_two_side");
    glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0.0f);
    glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, &b);
    sg_text(OUT, "after glLightModelf(TWO_SIDE, 0): %d\n", (int)b);
    draw_cylinder("cylinder_inner_light_one_side");
    print_light(OUT, "inner light position", GL_LIGHT0, GL_POSITION, 4);
    return 0;
}
