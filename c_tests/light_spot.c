/* light_spot: one spotlight alone (positional, cutoff < 180), on spheres and finely tessellated planes. Images: a
 * spot straight down onto a plane (a lit disc with exponent falloff, jagged at the per-vertex cone edge), a spot
 * from the left at a slant (an elliptic patch), a spot aimed at a sphere from the upper right so that only part of
 * the lit hemisphere is in the cone, and a spot aimed past the sphere (only ambient). No vertex's cosine to the spot
 * axis lies within 5e-5 of the cutoff's cosine. A few plane pixels are printed.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    setup_ortho(64, 64, -1.23, 1.19, -1.21, 1.17);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1.0f);

    /* straight down onto the plane from z = 1.5: cutoff 25, exponent 4 */
    light4(GL_LIGHT0, GL_POSITION, 0.073f, 0.047f, 1.5f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 25.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 4.0f);
    clear();
    glNormal3f(0.0f, 0.0f, 1.0f);
    grid(-1.03, -0.97, 0.99, 1.01, 48, 0.0);
    sg_snapshot("plane_spot_down", 64, 64);
    print_pixel("pixels", "plane_spot_down", 34, 33);
    print_pixel("pixels", "plane_spot_down", 45, 30);
    print_pixel("pixels", "plane_spot_down", 5, 60);

    /* a slanted spot from the left: an elliptic patch, coloured */
    light4(GL_LIGHT0, GL_POSITION, -1.6f, 0.202f, 1.1f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 1.5f, -0.25f, -1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.9f, 0.5f, 1.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 20.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f);
    clear();
    glNormal3f(0.0f, 0.0f, 1.0f);
    grid(-1.03, -0.97, 0.99, 1.01, 48, 0.0);
    sg_snapshot("plane_spot_slanted", 64, 64);
    print_pixel("pixels", "plane_spot_slanted", 30, 28);

    /* aimed at the sphere from the upper right; the cone covers part of the lit side */
    light4(GL_LIGHT0, GL_POSITION, 2.0f, 1.8f, 2.5f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, -2.0f, -1.8f, -2.5f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 13.7f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 1.0f);
    clear();
    sphere(1.0, 48, 24);
    sg_snapshot("sphere_spot_aimed", 64, 64);

    /* a wider cone with a higher exponent on a smaller sphere */
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 35.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 20.0f);
    clear();
    glPushMatrix();
    glTranslatef(0.11f, -0.07f, 0.0f);
    sphere(0.8, 48, 24);
    glPopMatrix();
    sg_snapshot("sphere_spot_wide_exp20", 64, 64);

    /* aimed past the sphere: ambient only */
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 1.0f, 0.0f, 0.0f, 0.0f);
    clear();
    sphere(1.0, 48, 24);
    sg_snapshot("sphere_spot_missed", 64, 64);
    print_pixel("pixels", "sphere_spot_missed", 40, 44);
    return 0;
}
