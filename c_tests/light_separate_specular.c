/* light_separate_specular: GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR vs GL_SEPARATE_SPECULAR_COLOR, with colours
 * above 1 and negative light colours. The primary and secondary colours are each clamped to [0,1] per vertex, then
 * added after rasterization and clamped again; with a single colour the sum is clamped at the vertex. Images: the
 * reference's example (diffuse 1.2 with a negative specular light of -0.5: single 0.74, separate 1.0) on a plane;
 * a sphere with a bright (1.5) specular light and a material diffuse above 1 plus a second light with negative
 * diffuse; a sphere with a negative specular light only (a dark highlight with a single colour, nothing with separate
 * specular); and a plane with a dome normal field, emission 0.5 red and a specular light (gradients in both colours).
 * Each scene in both modes. The control value and a few pixels are printed.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "separate_specular"

static void both_modes(const char *name, int what)
{
    static const GLenum modes[2] = {GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR};
    static const char *mode_names[2] = {"single", "separate"};
    char label[80];
    int m;
    for (m = 0; m < 2; m++) {
        GLint v = -777;
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, (GLint)modes[m]);
        glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &v);
        snprintf(label, sizeof label, "%s_%s", name, mode_names[m]);
        sg_text(OUT, "%s: COLOR_CONTROL 0x%04x\n", label, (unsigned)v);
        clear();
        if (what == 0) {
            glNormal3f(0.0f, 0.0f, 1.0f);
            grid(-1.03, -0.97, 0.99, 1.01, 16, 0.0);
        } else if (what == 1) {
            sphere(1.0, 40, 20);
        } else {
            grid(-1.03, -0.97, 0.99, 1.01, 32, 1.1);
        }
        sg_snapshot(label, 64, 64);
        print_pixel(OUT, label, 33, 31);
        print_pixel(OUT, label, 42, 41);
        print_pixel(OUT, label, 20, 18);
    }
}

int main(int argc, char **argv)
{
    GLint v = -777;

    sg_init(argc, argv);
    setup_ortho(64, 64, -1.23, 1.19, -1.21, 1.17);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &v);
    sg_text(OUT, "default COLOR_CONTROL: 0x%04x\n", (unsigned)v);

    /* 1. diffuse 1.2, specular -0.5 at n.h = 1 */
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.2f, 1.2f, 1.2f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, -0.5f, -0.5f, -0.5f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    both_modes("plane_negative_specular", 0);

    /* 2. bright specular light, diffuse above 1, a second light with negative diffuse */
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.6f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 1.5f, 1.5f, 1.5f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 1.3f, 0.9f, 0.4f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glEnable(GL_LIGHT1);
    light4(GL_LIGHT1, GL_POSITION, -1.0f, -0.2f, 0.5f, 0.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, -0.6f, -0.5f, -0.2f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    both_modes("sphere_bright_specular", 1);

    /* 3. a negative specular light only, on a lit sphere */
    glDisable(GL_LIGHT1);
    light4(GL_LIGHT0, GL_SPECULAR, -0.9f, -0.7f, -0.9f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.8f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 8.0f);
    both_modes("sphere_negative_specular", 1);

    /* 4. emission 0.5 red, dome normals, specular light */
    light4(GL_LIGHT0, GL_POSITION, -0.3f, 0.2f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.9f, 0.9f, 1.2f, 1.0f);
    mat4(GL_FRONT, GL_EMISSION, 0.5f, 0.0f, 0.0f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.5f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);
    both_modes("plane_dome_emission", 2);
    return 0;
}
