/* light_eight: all eight lights at once, with different colours and types: three directional, three point lights
 * with different attenuations and two spots. Images: all eight on a sphere and on a plane (flat normal and dome
 * normals), the even lights only, the odd lights only (disabled lights must not contribute), and lights 1..7 with
 * LIGHT0 disabled. GL_MAX_LIGHTS and each light's enable state are printed, and the centre pixels.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "eight"

static void setup_lights(void)
{
    int i;
    /* 0: white directional, upper left */
    light4(GL_LIGHT0, GL_POSITION, -0.5f, 0.6f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.35f, 0.35f, 0.35f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    /* 1: red directional from the right */
    light4(GL_LIGHT1, GL_POSITION, 1.0f, 0.15f, 0.3f, 0.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.6f, 0.05f, 0.05f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 0.6f, 0.0f, 0.0f, 1.0f);
    /* 2: green point, lower right, linear attenuation */
    light4(GL_LIGHT2, GL_POSITION, 0.9f, -0.8f, 1.3f, 1.0f);
    light4(GL_LIGHT2, GL_DIFFUSE, 0.05f, 0.7f, 0.1f, 1.0f);
    light4(GL_LIGHT2, GL_SPECULAR, 0.0f, 0.4f, 0.0f, 1.0f);
    glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, 0.3f);
    /* 3: blue point, left, quadratic attenuation, with ambient */
    light4(GL_LIGHT3, GL_POSITION, -1.2f, -0.4f, 0.9f, 1.0f);
    light4(GL_LIGHT3, GL_DIFFUSE, 0.1f, 0.2f, 0.9f, 1.0f);
    light4(GL_LIGHT3, GL_AMBIENT, 0.0f, 0.0f, 0.1f, 1.0f);
    glLightf(GL_LIGHT3, GL_CONSTANT_ATTENUATION, 0.5f);
    glLightf(GL_LIGHT3, GL_QUADRATIC_ATTENUATION, 0.4f);
    /* 4: yellow spot from above, aimed at the centre */
    light4(GL_LIGHT4, GL_POSITION, 0.05f, 1.6f, 1.5f, 1.0f);
    light4(GL_LIGHT4, GL_SPOT_DIRECTION, -0.05f, -1.6f, -1.5f, 0.0f);
    light4(GL_LIGHT4, GL_DIFFUSE, 0.7f, 0.6f, 0.0f, 1.0f);
    glLightf(GL_LIGHT4, GL_SPOT_CUTOFF, 27.3f);
    glLightf(GL_LIGHT4, GL_SPOT_EXPONENT, 6.0f);
    /* 5: cyan spot from the lower left */
    light4(GL_LIGHT5, GL_POSITION, -1.5f, -1.4f, 2.0f, 1.0f);
    light4(GL_LIGHT5, GL_SPOT_DIRECTION, 1.2f, 1.1f, -2.0f, 0.0f);
    light4(GL_LIGHT5, GL_DIFFUSE, 0.0f, 0.5f, 0.5f, 1.0f);
    light4(GL_LIGHT5, GL_SPECULAR, 0.0f, 0.6f, 0.6f, 1.0f);
    glLightf(GL_LIGHT5, GL_SPOT_CUTOFF, 28.9f);
    glLightf(GL_LIGHT5, GL_SPOT_EXPONENT, 1.0f);
    /* 6: magenta point, far in front */
    light4(GL_LIGHT6, GL_POSITION, 0.3f, 0.2f, 4.0f, 1.0f);
    light4(GL_LIGHT6, GL_DIFFUSE, 0.4f, 0.0f, 0.3f, 1.0f);
    glLightf(GL_LIGHT6, GL_LINEAR_ATTENUATION, 0.1f);
    /* 7: dim directional from below, specular only */
    light4(GL_LIGHT7, GL_POSITION, 0.2f, -1.0f, 0.4f, 0.0f);
    light4(GL_LIGHT7, GL_DIFFUSE, 0.0f, 0.0f, 0.0f, 1.0f);
    light4(GL_LIGHT7, GL_SPECULAR, 0.7f, 0.7f, 0.3f, 1.0f);
    for (i = 0; i < 8; i++)
        glEnable((GLenum)(GL_LIGHT0 + i));
}

static void enable_mask(unsigned mask)
{
    int i;
    char line[64];
    for (i = 0; i < 8; i++) {
        if (mask & (1u << i))
            glEnable((GLenum)(GL_LIGHT0 + i));
        else
            glDisable((GLenum)(GL_LIGHT0 + i));
        line[i] = glIsEnabled((GLenum)(GL_LIGHT0 + i)) ? '1' : '0';
    }
    line[8] = 0;
    sg_text(OUT, "enabled lights 0..7: %s\n", line);
}

static void draw(const char *name, int what)
{
    clear();
    if (what == 0) {
        sphere(1.0, 48, 24);
    } else if (what == 1) {
        glNormal3f(0.0f, 0.0f, 1.0f);
        grid(-1.03, -0.97, 0.99, 1.01, 40, 0.0);
    } else {
        grid(-1.03, -0.97, 0.99, 1.01, 40, 1.2);
    }
    sg_snapshot(name, 64, 64);
    print_pixel(OUT, name, 31, 33);
    print_pixel(OUT, name, 16, 48);
    print_pixel(OUT, name, 48, 16);
}

int main(int argc, char **argv)
{
    GLint maxl = -777;

    sg_init(argc, argv);
    setup_ortho(64, 64, -1.23, 1.19, -1.21, 1.17);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glGetIntegerv(GL_MAX_LIGHTS, &maxl);
    sg_text(OUT, "GL_MAX_LIGHTS: %d\n", (int)maxl);
    mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
    setup_lights();

    enable_mask(0xFFu);
    draw("sphere_all_eight", 0);
    draw("plane_all_eight", 1);
    draw("dome_all_eight", 2);
    enable_mask(0x55u);
    draw("sphere_even_lights", 0);
    draw("dome_even_lights", 2);
    enable_mask(0xAAu);
    draw("sphere_odd_lights", 0);
    draw("dome_odd_lights", 2);
    enable_mask(0xFEu);
    draw("sphere_lights_1_to_7", 0);
    return 0;
}
