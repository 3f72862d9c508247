/* light_local_viewer: GL_LIGHT_MODEL_LOCAL_VIEWER with a strong specular highlight, under a perspective projection
 * with the objects 4 units in front of the eye. With an infinite viewer the half vector uses (0,0,1): a plane lit by
 * a directional light is one uniform colour, highlight included; with a local viewer the eye vector changes per
 * vertex and a highlight appears where the mirror direction meets the eye. Images for a plane and a sphere under a
 * directional light and a plane under a point light, each with LOCAL_VIEWER false and true. The state is printed,
 * and a few pixels.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "local_viewer"

static void scene(const char *name, int what)
{
    clear();
    glPushMatrix();
    glTranslatef(0.031f, -0.017f, -4.0f);
    if (what == 0) {
        glNormal3f(0.0f, 0.0f, 1.0f);
        grid(-1.53, -1.47, 1.49, 1.51, 48, 0.0);
    } else {
        sphere(1.0, 48, 24);
    }
    glPopMatrix();
    sg_snapshot(name, 64, 64);
    print_pixel(OUT, name, 20, 44);
    print_pixel(OUT, name, 32, 32);
    print_pixel(OUT, name, 44, 20);
}

int main(int argc, char **argv)
{
    GLboolean b = 7;
    GLint i = -777;
    GLfloat f = -777.0f;

    sg_init(argc, argv);
    sg_make_context(64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.41, 0.39, -0.42, 0.38, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.35f, 0.3f, 0.6f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 80.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.12f, 0.16f, 1.0f, 0.0f);

    glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, &b);
    sg_text(OUT, "default LOCAL_VIEWER: %d\n", (int)b);
    scene("plane_directional_infinite", 0);
    scene("sphere_directional_infinite", 1);

    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, &b);
    glGetIntegerv(GL_LIGHT_MODEL_LOCAL_VIEWER, &i);
    glGetFloatv(GL_LIGHT_MODEL_LOCAL_VIEWER, &f);
    sg_text(OUT, "after glLightModeli(TRUE): %d %d %.9g\n", (int)b, (int)i, f);
    scene("plane_directional_local", 0);
    scene("sphere_directional_local", 1);

    /* a point light up and to the right of the plane's centre */
    light4(GL_LIGHT0, GL_POSITION, 0.9f, 0.7f, -2.2f, 1.0f);
    scene("plane_point_local", 0);
    glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 0.0f);
    glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, &b);
    sg_text(OUT, "after glLightModelf(0): %d\n", (int)b);
    scene("plane_point_infinite", 0);
    return 0;
}
