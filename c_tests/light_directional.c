/* light_directional: one directional light (w = 0) alone, on a lit sphere and on finely tessellated planes.
 * Images: the default GL_LIGHT0 (from +z, white) on the default material; an oblique coloured light with ambient and
 * a specular highlight; a light from the upper left behind the sphere (a lit rim only); a flat plane facing the
 * viewer (a directional light does not depend on distance, so the plane is one colour); the same plane tilted by
 * glRotate (the normal goes through the inverse transpose); and a plane with a smoothly varying "dome" normal field
 * so that the diffuse and specular terms vary across it. A few pixels of the flat plane are printed.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define W 64
#define H 64

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    setup_ortho(W, H, -1.23, 1.19, -1.21, 1.17);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);

    /* 1. everything default: LIGHT0 at (0,0,1,0), diffuse 1, material diffuse 0.8, scene ambient 0.2*0.2 */
    clear();
    sphere(1.0, 40, 20);
    sg_snapshot("sphere_default", W, H);

    /* 2. oblique coloured light with ambient and specular */
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 0.8f, 0.6f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.7f, 0.4f, 1.0f);
    light4(GL_LIGHT0, GL_AMBIENT, 0.1f, 0.15f, 0.2f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.9f, 0.9f, 1.0f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.7f, 0.6f, 0.9f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_AMBIENT, 0.5f, 0.5f, 0.5f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
    clear();
    sphere(1.0, 40, 20);
    sg_snapshot("sphere_oblique_specular", W, H);

    /* 3. light from behind, upper left: only a rim is lit */
    light4(GL_LIGHT0, GL_POSITION, -0.8f, 0.9f, -0.7f, 0.0f);
    clear();
    glPushMatrix();
    glTranslatef(0.037f, -0.021f, 0.0f);
    sphere(0.93, 40, 20);
    glPopMatrix();
    sg_snapshot("sphere_backlight_rim", W, H);

    /* 4. a flat plane facing the viewer, light (0.3,0.4,0.85): one colour everywhere */
    light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.4f, 0.85f, 0.0f);
    clear();
    glNormal3f(0.0f, 0.0f, 1.0f);
    grid(-1.03, -0.97, 0.99, 1.01, 24, 0.0);
    sg_snapshot("plane_flat", W, H);
    print_pixel("pixels", "plane_flat", 5, 5);
    print_pixel("pixels", "plane_flat", 31, 33);
    print_pixel("pixels", "plane_flat", 58, 57);

    /* 5. the same plane tilted 50 degrees about x and 20 about y */
    clear();
    glPushMatrix();
    glRotatef(50.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    grid(-1.03, -0.97, 0.99, 1.01, 24, 0.0);
    glPopMatrix();
    sg_snapshot("plane_tilted", W, H);
    print_pixel("pixels", "plane_tilted", 31, 33);

    /* 6. a plane with a dome-shaped normal field: diffuse gradient and a specular highlight */
    clear();
    grid(-1.03, -0.97, 0.99, 1.01, 32, 0.9);
    sg_snapshot("plane_dome_normals", W, H);

    /* 7. the dome plane with a light straight from the viewer and white everything */
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    clear();
    grid(-1.03, -0.97, 0.99, 1.01, 32, 1.3);
    sg_snapshot("plane_dome_front_light", W, H);
    return 0;
}
