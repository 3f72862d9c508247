/* light_attenuation: distance attenuation 1/(k0 + k1 d + k2 d^2) of a positional light, each term alone and combined:
 * default (1,0,0), constant 2, linear 0.5 alone (k0 = 0), quadratic 0.1 alone, (1,0.5,0.1) and (0.25,0.2,0.05). A
 * long plane (x in [-4,4]) with the light just beyond its left end and 0.6 above shows the fall-off with distance;
 * the light has an ambient part, which is attenuated too. The same on a sphere. Last, a directional light (w = 0)
 * with attenuation (0,0.5,0.1) set: attenuation does not apply, the plane is uniform. The attenuation values are read
 * back and a row of plane pixels is printed per case.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "attenuation"

static void set_att(GLfloat k0, GLfloat k1, GLfloat k2)
{
    GLfloat v[3] = {-777.0f, -777.0f, -777.0f};
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, k0);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, k1);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, k2);
    glGetLightfv(GL_LIGHT0, GL_CONSTANT_ATTENUATION, &v[0]);
    glGetLightfv(GL_LIGHT0, GL_LINEAR_ATTENUATION, &v[1]);
    glGetLightfv(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, &v[2]);
    sg_floats(OUT, "attenuation", v, 3);
}

static void long_plane(const char *name)
{
    char label[64];
    int x;
    glViewport(0, 0, 128, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4.31, 4.23, -2.13, 2.11, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    clear();
    glNormal3f(0.0f, 0.0f, 1.0f);
    grid(-4.03, -0.97, 3.99, 1.01, 64, 0.0);
    snprintf(label, sizeof label, "plane_%s", name);
    sg_snapshot(label, 128, 64);
    for (x = 3; x < 128; x += 10)
        print_pixel(OUT, label, x, 31);
}

static void ball(const char *name)
{
    char label[64];
    glViewport(0, 0, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.23, 1.19, -1.21, 1.17, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    clear();
    sphere(1.0, 40, 20);
    snprintf(label, sizeof label, "sphere_%s", name);
    sg_snapshot(label, 64, 64);
}

static void both(const char *name, GLfloat k0, GLfloat k1, GLfloat k2)
{
    set_att(k0, k1, k2);
    light4(GL_LIGHT0, GL_POSITION, -4.5f, 0.13f, 0.6f, 1.0f);
    long_plane(name);
    light4(GL_LIGHT0, GL_POSITION, 1.8f, 1.2f, 2.5f, 1.0f);
    ball(name);
}

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    setup_ortho(128, 64, -4.31, 4.23, -2.13, 2.11);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_AMBIENT, 0.3f, 0.2f, 0.1f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.95f, 0.8f, 1.0f);
    mat4(GL_FRONT, GL_AMBIENT, 1.0f, 1.0f, 1.0f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.9f, 0.9f, 1.0f);
    {
        GLfloat none[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    }

    both("default", 1.0f, 0.0f, 0.0f);
    both("constant2", 2.0f, 0.0f, 0.0f);
    both("linear0_5", 0.0f, 0.5f, 0.0f);
    both("quadratic0_1", 0.0f, 0.0f, 0.1f);
    both("combined_1_0_5_0_1", 1.0f, 0.5f, 0.1f);
    both("combined_0_25_0_2_0_05", 0.25f, 0.2f, 0.05f);

    /* directional: no attenuation whatever the factors */
    set_att(0.0f, 0.5f, 0.1f);
    light4(GL_LIGHT0, GL_POSITION, -0.8f, 0.1f, 0.6f, 0.0f);
    long_plane("directional_ignores_attenuation");
    return 0;
}
