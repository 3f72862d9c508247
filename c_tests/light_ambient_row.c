/* light_ambient_row: the lecture's ambient-reflection figure: a row of five spheres with ambient coefficients 0.0,
 * 0.1, 0.3, 0.5 and 0.7 and a small diffuse coefficient 0.04, ambient intensity 1.0 (GL_LIGHT_MODEL_AMBIENT) and a
 * directional light of intensity 1.0 (128x64). Also the same with the ambient coming from the light's GL_AMBIENT
 * instead of the light model, and with both (they add). The centre pixel of each sphere is printed.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "ambient_row"

static void row(const char *name)
{
    static const GLfloat ka[5] = {0.0f, 0.1f, 0.3f, 0.5f, 0.7f};
    int i;
    char label[96];
    clear();
    for (i = 0; i < 5; i++) {
        mat4(GL_FRONT, GL_AMBIENT, ka[i], ka[i], ka[i], 1.0f);
        glPushMatrix();
        glTranslatef(-4.0f + 2.0f * (GLfloat)i + 0.011f, 0.017f, 0.0f);
        sphere(0.9, 32, 16);
        glPopMatrix();
    }
    sg_snapshot(name, 128, 64);
    for (i = 0; i < 5; i++) {
        snprintf(label, sizeof label, "%s ka=%.1f", name, (double)ka[i]);
        print_pixel(OUT, label, (int)((-4.0 + 2.0 * i + 5.07) / 10.1 * 128.0), 33);
        print_pixel(OUT, label, (int)((-4.0 + 2.0 * i + 5.07) / 10.1 * 128.0) - 6, 28);
    }
}

int main(int argc, char **argv)
{
    GLfloat one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 1.0f};

    sg_init(argc, argv);
    setup_ortho(128, 64, -5.07, 5.03, -2.51, 2.54);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_DIFFUSE, 0.04f, 0.04f, 0.04f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.6f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);

    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, one);
    row("row_ambient_light_model");
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glLightfv(GL_LIGHT0, GL_AMBIENT, one);
    row("row_ambient_from_light");
    light4(GL_LIGHT0, GL_AMBIENT, 0.5f, 0.5f, 0.5f, 1.0f);
    {
        GLfloat half[4] = {0.5f, 0.5f, 0.5f, 1.0f};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, half);
    }
    row("row_ambient_both_halves");
    return 0;
}
