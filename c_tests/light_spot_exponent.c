/* light_spot_exponent: the spot exponent alone. The cone (cutoff 70 on the plane, 60 on the sphere) contains every
 * vertex, so only (cos angle)^exponent shapes the light: exponents 0 (uniform, like a point light), 0.5, 2, 30 and
 * 128, each on a finely tessellated plane under a spot pointing down and on a sphere under a spot in front of it.
 * A row of pixels through the plane's centre is printed for each exponent, and GL_SPOT_EXPONENT read back.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "spot_exponent"

int main(int argc, char **argv)
{
    static const GLfloat exps[5] = {0.0f, 0.5f, 2.0f, 30.0f, 128.0f};
    static const char *names[5] = {"exp0", "exp0_5", "exp2", "exp30", "exp128"};
    char name[64];
    int k, x;

    sg_init(argc, argv);
    setup_ortho(64, 64, -1.23, 1.19, -1.21, 1.17);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.85f, 0.6f, 1.0f);

    for (k = 0; k < 5; k++) {
        GLfloat e = -777.0f;
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exps[k]);
        glGetLightfv(GL_LIGHT0, GL_SPOT_EXPONENT, &e);
        sg_text(OUT, "%s: GL_SPOT_EXPONENT %.9g\n", names[k], e);

        /* plane: spot 1.2 above, pointing straight down */
        light4(GL_LIGHT0, GL_POSITION, 0.073f, 0.047f, 1.2f, 1.0f);
        light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 70.0f);
        clear();
        glNormal3f(0.0f, 0.0f, 1.0f);
        grid(-1.03, -0.97, 0.99, 1.01, 48, 0.0);
        snprintf(name, sizeof name, "plane_%s", names[k]);
        sg_snapshot(name, 64, 64);
        for (x = 6; x < 64; x += 8)
            print_pixel(OUT, name, x, 33);

        /* sphere: spot in front, slightly up and right, aimed at the centre */
        light4(GL_LIGHT0, GL_POSITION, 0.45f, 0.3f, 3.0f, 1.0f);
        light4(GL_LIGHT0, GL_SPOT_DIRECTION, -0.45f, -0.3f, -3.0f, 0.0f);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60.0f);
        clear();
        sphere(1.0, 48, 24);
        snprintf(name, sizeof name, "sphere_%s", names[k]);
        sg_snapshot(name, 64, 64);
    }
    return 0;
}
