/* light_point: one positional (point) light alone, w = 1, default attenuation (1,0,0), no spot. The direction to the
 * light changes per vertex, so a flat plane facing the viewer shows a bright spot under the light that falls off
 * with n.l. Images: a sphere lit from a near point on the upper right, a sphere with the light close in front (the
 * lit area is smaller than a hemisphere), a plane with the light above its centre, a plane with a coloured light
 * low and to the left (grazing) with a specular highlight, and a light placed between two spheres. A few plane pixels
 * are printed.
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

    /* a sphere, the light at (1.3, 1.1, 1.7) */
    light4(GL_LIGHT0, GL_POSITION, 1.3f, 1.1f, 1.7f, 1.0f);
    clear();
    sphere(1.0, 40, 20);
    sg_snapshot("sphere_upper_right", 64, 64);

    /* the light close in front of the sphere: only a cap faces it */
    light4(GL_LIGHT0, GL_POSITION, -0.21f, 0.17f, 1.63f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);
    clear();
    sphere(1.0, 40, 20);
    sg_snapshot("sphere_near_front", 64, 64);

    /* a plane facing +z, the light 0.6 above a point near its centre */
    mat4(GL_FRONT, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.113f, -0.071f, 0.6f, 1.0f);
    clear();
    glNormal3f(0.0f, 0.0f, 1.0f);
    grid(-1.03, -0.97, 0.99, 1.01, 40, 0.0);
    sg_snapshot("plane_light_above", 64, 64);
    print_pixel("pixels", "plane_light_above", 35, 31);
    print_pixel("pixels", "plane_light_above", 12, 50);
    print_pixel("pixels", "plane_light_above", 55, 9);

    /* a coloured light low and to the left, with specular */
    light4(GL_LIGHT0, GL_POSITION, -1.4f, 0.3f, 0.35f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.8f, 0.3f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.6f, 0.8f, 1.0f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 8.0f);
    clear();
    glNormal3f(0.0f, 0.0f, 1.0f);
    grid(-1.03, -0.97, 0.99, 1.01, 40, 0.0);
    sg_snapshot("plane_grazing_coloured", 64, 64);
    print_pixel("pixels", "plane_grazing_coloured", 8, 40);
    print_pixel("pixels", "plane_grazing_coloured", 50, 20);

    /* the light between two spheres: their facing sides are lit */
    light4(GL_LIGHT0, GL_POSITION, 0.02f, 0.31f, 0.4f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    clear();
    glPushMatrix();
    glTranslatef(-0.62f, 0.0f, 0.0f);
    sphere(0.5, 32, 16);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.64f, 0.03f, 0.0f);
    sphere(0.5, 32, 16);
    glPopMatrix();
    sg_snapshot("two_spheres_light_between", 64, 64);
    return 0;
}
