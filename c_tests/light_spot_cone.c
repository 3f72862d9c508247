/* light_spot_cone: the spotlight cone test. A spot 1.5 above a finely tessellated plane points down: with cutoff 60
 * the whole plane is inside the cone (exponent 0: the same as a point light), with the spot pointing up the whole
 * plane is outside (ambient only), with cutoff 30 a jagged disc is lit. Near the edge: an octagon whose vertices are
 * all 0.3 degrees inside the 30-degree cone is lit, one 0.3 degrees outside is dark, and a fan whose rim alternates
 * inside/outside shows the per-vertex test. Cutoff 90 lights a half space (exponent 0 and 2), on a plane and on a
 * sphere. Cutoff 180 turns the spot off entirely: a spot direction pointing away with exponent 128 gives the same
 * image as a plain point light. GL_SPOT_CUTOFF and the centre pixels are printed.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "spot_cone"

/* A polygon of k vertices on a circle of radius r around (cx, cy) in z = 0, normal +z. fan = 1: a triangle fan from
 * the centre whose rim alternates radius r and r2. */
static void ring(double cx, double cy, double r, double r2, int k, int fan)
{
    int i;
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(fan ? GL_TRIANGLE_FAN : GL_POLYGON);
    if (fan)
        glVertex3f((GLfloat)cx, (GLfloat)cy, 0.0f);
    for (i = 0; i <= (fan ? k : k - 1); i++) {
        double a = 2 * PI * (i % k) / k + 0.1, rr = (fan && (i % 2)) ? r2 : r;
        glVertex3f((GLfloat)(cx + rr * cos(a)), (GLfloat)(cy + rr * sin(a)), 0.0f);
    }
    glEnd();
}

static void plane(const char *name)
{
    clear();
    glNormal3f(0.0f, 0.0f, 1.0f);
    grid(-1.03, -0.97, 0.99, 1.01, 48, 0.0);
    sg_snapshot(name, 64, 64);
    print_pixel(OUT, name, 34, 33);
}

int main(int argc, char **argv)
{
    GLfloat f = -777.0f;
    const double h = 1.5, sx = 0.073, sy = 0.047;

    sg_init(argc, argv);
    setup_ortho(64, 64, -1.23, 1.19, -1.21, 1.17);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, (GLfloat)sx, (GLfloat)sy, (GLfloat)h, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);

    /* all inside: cutoff 60 (radius 2.6 at the plane) */
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60.0f);
    glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, &f);
    sg_text(OUT, "cutoff: %.9g\n", f);
    plane("inside_cutoff60_exp0");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3.0f);
    plane("inside_cutoff60_exp3");

    /* all outside: the spot points up */
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.2f, 1.0f, 0.0f);
    plane("outside_pointing_up");

    /* a jagged disc: cutoff 30 (radius 0.866) */
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.0f);
    plane("disc_cutoff30");

    /* near the edge of the 30-degree cone, not on it */
    clear();
    ring(sx, sy, h * tan(29.7 * PI / 180.0), 0.0, 8, 0);
    sg_snapshot("octagon_just_inside", 64, 64);
    print_pixel(OUT, "octagon_just_inside", 34, 33);
    clear();
    ring(sx, sy, h * tan(30.3 * PI / 180.0), 0.0, 8, 0);
    sg_snapshot("octagon_just_outside", 64, 64);
    print_pixel(OUT, "octagon_just_outside", 34, 33);
    clear();
    ring(sx, sy, h * tan(29.5 * PI / 180.0), h * tan(30.5 * PI / 180.0), 12, 1);
    sg_snapshot("fan_rim_alternating", 64, 64);

    /* cutoff 90: the half space x > 0.0137 in front of a spot pointing along +x */
    light4(GL_LIGHT0, GL_POSITION, 0.0137f, 0.0f, 0.5f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 1.0f, 0.0f, 0.0f, 0.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0f);
    glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, &f);
    sg_text(OUT, "cutoff: %.9g\n", f);
    plane("half_space_cutoff90_exp0");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f);
    plane("half_space_cutoff90_exp2");

    /* cutoff 90 on a sphere: a spot in front of it, level with y = 0.0311, pointing down, lights the lower part */
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0311f, 3.0f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, -1.0f, 0.0f, 0.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.0f);
    clear();
    sphere(1.0, 40, 20);
    sg_snapshot("sphere_cutoff90", 64, 64);

    /* cutoff 180: the spot direction and exponent no longer matter */
    light4(GL_LIGHT0, GL_POSITION, 1.5f, 0.9f, 2.2f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, 1.0f, 0.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, &f);
    sg_text(OUT, "cutoff: %.9g\n", f);
    plane("cutoff180_pointing_away");
    clear();
    sphere(1.0, 40, 20);
    sg_snapshot("sphere_cutoff180_pointing_away", 64, 64);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
    plane("point_light_reference");
    clear();
    sphere(1.0, 40, 20);
    sg_snapshot("sphere_point_light_reference", 64, 64);
    return 0;
}
