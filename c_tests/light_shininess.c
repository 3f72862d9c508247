/* light_shininess: the specular exponent. The lecture's plastic-to-metal figure: a row of seven spheres with
 * shininess 0, 1, 5, 10, 50, 100 and 128 (128x64), and each sphere alone (64x64). With shininess 0 the specular
 * factor is (n.h)^0 = 1 wherever n.l > 0, so the whole lit side gets the full specular colour, with a step at the
 * terminator. The 0^0 case exactly: a quad whose normal has n.l > 0 but n.h < 0, shininess 0 (full specular), 1e-6
 * (0), and shininess 0 with n.l < 0 (no specular); centre pixels printed. glGetMaterialfv(GL_SHININESS) is printed.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "shininess"

static void quad_case(const char *name, GLfloat shin, GLfloat lx)
{
    GLfloat n = sqrtf(0.36f + 0.64f);
    glMaterialf(GL_FRONT, GL_SHININESS, shin);
    light4(GL_LIGHT0, GL_POSITION, lx, 0.0f, 0.0f, 0.0f);
    clear();
    glNormal3f(0.6f / n, 0.0f, -0.8f / n);
    glBegin(GL_QUADS);
    glVertex3f(-0.73f, -0.71f, 0.0f);
    glVertex3f(0.69f, -0.71f, 0.0f);
    glVertex3f(0.69f, 0.67f, 0.0f);
    glVertex3f(-0.73f, 0.67f, 0.0f);
    glEnd();
    sg_snapshot(name, 64, 64);
    print_pixel(OUT, name, 32, 32);
}

int main(int argc, char **argv)
{
    static const GLfloat shin[7] = {0.0f, 1.0f, 5.0f, 10.0f, 50.0f, 100.0f, 128.0f};
    char name[64];
    int i;

    sg_init(argc, argv);
    setup_ortho(128, 64, -7.07, 7.03, -3.51, 3.54);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.6f, 1.0f, 0.0f);
    mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.1f, 0.1f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.6f, 0.2f, 0.15f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);

    /* the row */
    clear();
    for (i = 0; i < 7; i++) {
        GLfloat v = -777.0f;
        glMaterialf(GL_FRONT, GL_SHININESS, shin[i]);
        glGetMaterialfv(GL_FRONT, GL_SHININESS, &v);
        sg_text(OUT, "GL_SHININESS: %.9g\n", v);
        glPushMatrix();
        glTranslatef(-6.0f + 2.0f * (GLfloat)i + 0.013f, 0.021f, 0.0f);
        sphere(0.95, 32, 16);
        glPopMatrix();
    }
    sg_snapshot("row_shininess_0_1_5_10_50_100_128", 128, 64);

    /* each alone */
    glViewport(0, 0, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.23, 1.19, -1.21, 1.17, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    for (i = 0; i < 7; i++) {
        glMaterialf(GL_FRONT, GL_SHININESS, shin[i]);
        clear();
        sphere(1.0, 48, 24);
        snprintf(name, sizeof name, "sphere_shininess_%d", (int)shin[i]);
        sg_snapshot(name, 64, 64);
        print_pixel(OUT, name, 40, 42);
        print_pixel(OUT, name, 20, 24);
    }

    /* 0^0: normal (0.6,0,-0.8), light along +x: n.l = 0.6, n.h = -0.14 */
    mat4(GL_FRONT, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    quad_case("quad_shininess0_nh_negative", 0.0f, 1.0f);
    quad_case("quad_shininess1e-6_nh_negative", 1e-6f, 1.0f);
    quad_case("quad_shininess1_nh_negative", 1.0f, 1.0f);
    quad_case("quad_shininess0_nl_negative", 0.0f, -1.0f);
    return 0;
}
