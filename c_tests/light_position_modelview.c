/* light_position_modelview: GL_POSITION and GL_SPOT_DIRECTION are transformed by the modelview current at the
 * glLightfv call and stored in eye coordinates; changing the modelview afterwards must not move the light. Cases:
 * a directional light set under a 60-degree rotation, then the sphere drawn under identity (lit from the right) and
 * under another rotation (the light stays, the sphere turns); a point light set under a translation, then a plane
 * drawn under a different translation and rotation; the reference's T(1,2,3)*R90z*S2 mapping (1,0,0,1) to (1,4,3,1);
 * a position with w = 0.5 (stored undivided, lit as if divided); a light set while the matrix mode is PROJECTION
 * (only the modelview applies); a spot direction set under a rotation (x by -70) and under a non-uniform scale
 * (upper 3x3, no normalization: (0,1,1) under scale(1,4,1) is (0,4,1)), with images. glGetLightfv(GL_POSITION /
 * GL_SPOT_DIRECTION) is printed after each.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "position_modelview"

static void show(const char *label)
{
    char l[128];
    snprintf(l, sizeof l, "%s: GL_POSITION", label);
    print_light(OUT, l, GL_LIGHT0, GL_POSITION, 4);
    snprintf(l, sizeof l, "%s: GL_SPOT_DIRECTION", label);
    print_light(OUT, l, GL_LIGHT0, GL_SPOT_DIRECTION, 4);
}

static void plane(void)
{
    glNormal3f(0.0f, 0.0f, 1.0f);
    grid(-1.03, -0.97, 0.99, 1.01, 40, 0.0);
}

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    setup_ortho(64, 64, -1.23, 1.19, -1.21, 1.17);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    show("default");

    /* 1. directional (0,0,1,0) under a 60-degree rotation about y: eye direction (sin 60, 0, cos 60) */
    glPushMatrix();
    glRotatef(60.0f, 0.0f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
    glPopMatrix();
    show("directional under rotate(60,y)");
    clear();
    sphere(1.0, 40, 20);
    sg_snapshot("directional_rotated_sphere_identity", 64, 64);
    clear();
    glPushMatrix();
    glRotatef(-75.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    sphere(1.0, 40, 20);
    glPopMatrix();
    sg_snapshot("directional_rotated_sphere_turned", 64, 64);
    show("after drawing under another modelview");

    /* 2. point light (0,0,0,1) under translate(-0.6, 0.5, 0.7) */
    glPushMatrix();
    glTranslatef(-0.6f, 0.5f, 0.7f);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 0.0f, 1.0f);
    glPopMatrix();
    show("point under translate(-0.6,0.5,0.7)");
    clear();
    plane();
    sg_snapshot("point_translated_plane_identity", 64, 64);
    clear();
    glPushMatrix();
    glTranslatef(0.3f, -0.2f, -0.3f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-15.0f, 0.0f, 1.0f, 0.0f);
    plane();
    glPopMatrix();
    sg_snapshot("point_translated_plane_moved", 64, 64);

    /* 3. the reference's example: T(1,2,3) R90z S2 maps (1,0,0,1) to (1,4,3,1) */
    glPushMatrix();
    glTranslatef(1.0f, 2.0f, 3.0f);
    glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
    glScalef(2.0f, 2.0f, 2.0f);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 0.0f, 0.0f, 1.0f);
    glPopMatrix();
    show("(1,0,0,1) under T(1,2,3) R90z S2");

    /* 4. w = 0.5: (0.4, 0.3, 0.6, 0.5) is stored as given and lights from (0.8, 0.6, 1.2) */
    light4(GL_LIGHT0, GL_POSITION, 0.4f, 0.3f, 0.6f, 0.5f);
    show("w = 0.5");
    clear();
    plane();
    sg_snapshot("position_w_half_plane", 64, 64);
    light4(GL_LIGHT0, GL_POSITION, 0.8f, 0.6f, 1.2f, 1.0f);
    clear();
    plane();
    sg_snapshot("position_w_one_same_point_plane", 64, 64);

    /* 5. set while the matrix mode is PROJECTION: the modelview (a rotation) applies, not the projection */
    glPushMatrix();
    glRotatef(-50.0f, 0.0f, 1.0f, 0.0f);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glTranslatef(5.0f, 0.0f, 0.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
    show("directional set in PROJECTION mode under modelview rotate(-50,y)");
    clear();
    sphere(1.0, 40, 20);
    sg_snapshot("set_in_projection_mode_sphere", 64, 64);

    /* 6. spot direction (0,0,-1) under rotate(-70, x): (0, -sin 70, -cos 70), pointing down at the plane */
    light4(GL_LIGHT0, GL_POSITION, 0.05f, 1.4f, 0.35f, 1.0f);
    glPushMatrix();
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
    glPopMatrix();
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 35.3f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f);
    show("spot direction (0,0,-1) under rotate(-70,x)");
    clear();
    plane();
    sg_snapshot("spot_direction_rotated_plane", 64, 64);
    clear();
    glPushMatrix();
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    plane();
    glPopMatrix();
    sg_snapshot("spot_direction_rotated_plane_turned", 64, 64);

    /* 7. spot direction (0,1,1) under scale(1,4,1): stored (0,4,1), not normalized */
    glPushMatrix();
    glScalef(1.0f, 4.0f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 1.0f, 1.0f, 0.0f);
    glPopMatrix();
    show("spot direction (0,1,1) under scale(1,4,1)");
    /* a spot below the plane's bottom edge pointing up and slightly forward lights a patch */
    light4(GL_LIGHT0, GL_POSITION, 0.02f, -1.5f, 0.45f, 1.0f);
    glPushMatrix();
    glScalef(1.0f, 4.0f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.5f, -0.4f, 0.0f);
    glPopMatrix();
    show("spot direction (0,0.5,-0.4) under scale(1,4,1)");
    clear();
    plane();
    sg_snapshot("spot_direction_scaled_plane", 64, 64);
    return 0;
}
