/* light_diffuse_row: the lecture's diffuse-reflection figure: a row of six spheres lit by one directional light of
 * intensity 1.0 with diffuse coefficients 0.0, 0.2, 0.4, 0.6, 0.8 and 1.0, no ambient and no specular (128x64), the
 * same row under a point light in front, and the same row flat-shaded. The centre pixel of each sphere is printed.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "diffuse_row"

static void row(const char *name)
{
    int i;
    char label[96];
    clear();
    for (i = 0; i < 6; i++) {
        GLfloat kd = 0.2f * (GLfloat)i;
        mat4(GL_FRONT, GL_DIFFUSE, kd, kd, kd, 1.0f);
        glPushMatrix();
        glTranslatef(-5.0f + 2.0f * (GLfloat)i + 0.011f, 0.017f, 0.0f);
        sphere(0.9, 32, 16);
        glPopMatrix();
    }
    sg_snapshot(name, 128, 64);
    for (i = 0; i < 6; i++) {
        snprintf(label, sizeof label, "%s kd=%.1f", name, 0.2 * i);
        print_pixel(OUT, label, (int)((-5.0 + 2.0 * i + 6.07) / 12.1 * 128.0), 33);
    }
}

int main(int argc, char **argv)
{
    GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 1.0f};

    sg_init(argc, argv);
    setup_ortho(128, 64, -6.07, 6.03, -3.01, 3.04);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    mat4(GL_FRONT, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.6f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    row("row_diffuse_directional");
    light4(GL_LIGHT0, GL_POSITION, 0.3f, 1.5f, 4.0f, 1.0f);
    row("row_diffuse_point_light");
    glShadeModel(GL_FLAT);
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.6f, 1.0f, 0.0f);
    row("row_diffuse_flat");
    return 0;
}
