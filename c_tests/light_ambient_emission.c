/* light_ambient_emission: the terms that do not depend on the normal. Emission alone (lighting on, no light);
 * scene ambient times material ambient; the ambient parts of three lights adding up; a light's ambient is scaled by
 * its attenuation and by its spot factor (an ambient-only spotlight lights only inside its cone, on a plane; an
 * ambient-only point light with linear attenuation gives a gradient with distance); the alpha of the lit colour is
 * the material diffuse alpha (light, ambient and emission alphas are ignored), clamped to [0,1]. Images and centre
 * pixels (alpha included).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "ambient_emission"

static void plane(const char *name)
{
    clear();
    glNormal3f(0.0f, 0.0f, 1.0f);
    grid(-1.03, -0.97, 0.99, 1.01, 40, 0.0);
    sg_snapshot(name, 64, 64);
    print_pixel(OUT, name, 33, 31);
    print_pixel(OUT, name, 8, 52);
}

int main(int argc, char **argv)
{
    GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    GLfloat amb[4] = {0.3f, 0.2f, 0.1f, 0.0f};
    static const GLfloat alphas[6] = {0.25f, 0.4f, 0.6f, 1.5f, -0.5f, 0.0f};
    char name[64];
    int i;

    sg_init(argc, argv);
    setup_ortho(64, 64, -1.23, 1.19, -1.21, 1.17);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);

    /* emission only */
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    mat4(GL_FRONT, GL_EMISSION, 0.35f, 0.55f, 0.15f, 0.3f);
    clear();
    sphere(1.0, 32, 16);
    sg_snapshot("emission_only", 64, 64);
    print_pixel(OUT, "emission_only", 32, 32);

    /* scene ambient times material ambient, plus emission */
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    mat4(GL_FRONT, GL_AMBIENT, 0.9f, 0.6f, 1.3f, 0.2f);
    mat4(GL_FRONT, GL_EMISSION, 0.05f, 0.0f, 0.1f, 1.0f);
    clear();
    sphere(1.0, 32, 16);
    sg_snapshot("scene_ambient", 64, 64);
    print_pixel(OUT, "scene_ambient", 32, 32);

    /* three lights with ambient only (diffuse and specular 0), directional: the ambient parts add */
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    for (i = 0; i < 3; i++) {
        GLenum l = (GLenum)(GL_LIGHT0 + i);
        light4(l, GL_DIFFUSE, 0.0f, 0.0f, 0.0f, 1.0f);
        light4(l, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
        light4(l, GL_POSITION, (GLfloat)i - 1.0f, 0.5f, 1.0f, 0.0f);
        glEnable(l);
    }
    light4(GL_LIGHT0, GL_AMBIENT, 0.2f, 0.0f, 0.0f, 0.5f);
    light4(GL_LIGHT1, GL_AMBIENT, 0.0f, 0.25f, 0.0f, 0.0f);
    light4(GL_LIGHT2, GL_AMBIENT, 0.1f, 0.1f, 0.3f, 0.9f);
    clear();
    sphere(1.0, 32, 16);
    sg_snapshot("three_light_ambients", 64, 64);
    print_pixel(OUT, "three_light_ambients", 32, 32);
    glDisable(GL_LIGHT1);
    glDisable(GL_LIGHT2);

    /* an ambient-only spotlight: only inside the cone */
    light4(GL_LIGHT0, GL_AMBIENT, 0.6f, 0.7f, 0.5f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.073f, 0.047f, 1.5f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 25.4f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3.0f);
    plane("spot_ambient_only");

    /* an ambient-only point light with linear attenuation */
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 1.5f);
    light4(GL_LIGHT0, GL_POSITION, -1.1f, 0.9f, 0.3f, 1.0f);
    plane("attenuated_ambient_only");

    /* alpha = material diffuse alpha, clamped; the other alphas do not matter */
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 0.1f);
    light4(GL_LIGHT0, GL_AMBIENT, 0.1f, 0.1f, 0.1f, 0.7f);
    mat4(GL_FRONT, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 0.9f);
    mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f, 0.8f);
    for (i = 0; i < 6; i++) {
        mat4(GL_FRONT, GL_DIFFUSE, 0.6f, 0.4f, 0.8f, alphas[i]);
        snprintf(name, sizeof name, "alpha_%d", i);
        sg_text(OUT, "%s: diffuse alpha %.9g\n", name, (double)alphas[i]);
        plane(name);
    }
    return 0;
}
