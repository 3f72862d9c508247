/* light_two_side: GL_LIGHT_MODEL_TWO_SIDE with a different back material. An open cylinder tilted toward the viewer
 * shows its outside (front faces) and, through the top opening, its inside (back faces). Two-sided: the inside uses
 * the back material with the normal flipped; one-sided: the inside uses the front material with the unflipped
 * (outward) normal. Also two-sided with GL_CULL_FACE culling back faces (outside only) and front faces (inside
 * only), with glFrontFace(GL_CW) (the roles swap), with a point light on the cylinder's axis (two-sided: the inside
 * is lit; one-sided: nothing facing the light), and a twisted ribbon that turns its back to the viewer halfway,
 * two- and one-sided. The cylinder is drawn without the depth test, far wall (back faces) first, so that no depth
 * ties decide what shows where the walls fold at the silhouette. GL_LIGHT_MODEL_TWO_SIDE is printed.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "two_side"
#define W 64
#define H 64

/* An open cylinder around the y axis, radius r, y in [-hh, hh], outward normals, CCW seen from outside. */
static void cylinder(double r, double hh, int seg)
{
    int i;
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= seg; i++) {
        double a = 2 * PI * i / seg + 0.037;
        GLfloat s = (GLfloat)sin(a), c = (GLfloat)cos(a);
        glNormal3f(s, 0.0f, c);
        glVertex3f((GLfloat)r * s, (GLfloat)hh, (GLfloat)r * c);
        glVertex3f((GLfloat)r * s, (GLfloat)-hh, (GLfloat)r * c);
    }
    glEnd();
}

/* A ribbon along x in [-1, 1], half width 0.3, twisted by 180 degrees about the x axis along its length. */
static void ribbon(int seg)
{
    int i;
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= seg; i++) {
        double x = -1.0 + 2.0 * i / seg, t = PI * i / seg * 0.999 + 0.2;
        GLfloat c = (GLfloat)cos(t), s = (GLfloat)sin(t);
        glNormal3f(0.0f, -s, c);
        glVertex3f((GLfloat)x, 0.3f * c, 0.3f * s);
        glVertex3f((GLfloat)x, -0.3f * c, -0.3f * s);
    }
    glEnd();
}

/* Draws the cylinder without the depth test, in two passes: the back faces (the far wall's inside) first, then the
 * front faces (the near wall's outside) over them. This is the correct visibility for this view and avoids depth
 * ties where the walls fold over at the silhouette. passes: 1 = back faces only, 2 = front faces only, 3 = both. */
static void draw_cylinder_passes(const char *name, int passes)
{
    int p;
    clear();
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    for (p = 0; p < 2; p++) {
        if (!(passes & (1 << p)))
            continue;
        glCullFace(p == 0 ? GL_FRONT : GL_BACK);
        glPushMatrix();
        glTranslatef(0.013f, -0.12f, 0.0f);
        glRotatef(38.0f, 1.0f, 0.0f, 0.0f);
        glRotatef(11.0f, 0.0f, 1.0f, 0.0f);
        cylinder(0.8, 0.55, 48);
        glPopMatrix();
    }
    glDisable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    sg_snapshot(name, W, H);
}

static void draw_cylinder(const char *name)
{
    draw_cylinder_passes(name, 3);
}

static void draw_ribbon(const char *name)
{
    clear();
    glPushMatrix();
    glRotatef(15.0f, 0.0f, 0.0f, 1.0f);
    ribbon(41);
    glPopMatrix();
    sg_snapshot(name, W, H);
}

int main(int argc, char **argv)
{
    GLboolean b = 7;

    sg_init(argc, argv);
    setup_ortho(W, H, -1.23, 1.19, -1.21, 1.17);
    glDisable(GL_CULL_FACE);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.2f, 0.5f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);

    mat4(GL_FRONT, GL_AMBIENT, 0.4f, 0.2f, 0.1f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.35f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    mat4(GL_BACK, GL_AMBIENT, 0.1f, 0.2f, 0.5f, 1.0f);
    mat4(GL_BACK, GL_DIFFUSE, 0.2f, 0.5f, 0.95f, 1.0f);
    mat4(GL_BACK, GL_SPECULAR, 0.3f, 0.9f, 0.3f, 1.0f);
    mat4(GL_BACK, GL_EMISSION, 0.05f, 0.0f, 0.1f, 1.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 10.0f);

    glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, &b);
    sg_text(OUT, "default TWO_SIDE: %d\n", (int)b);
    draw_cylinder("cylinder_one_side");
    draw_ribbon("ribbon_one_side");

    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, &b);
    sg_text(OUT, "after glLightModeli(TWO_SIDE, 1): %d\n", (int)b);
    draw_cylinder("cylinder_two_side");
    draw_ribbon("ribbon_two_side");

    draw_cylinder_passes("cylinder_two_side_cull_back", 2);
    draw_cylinder_passes("cylinder_two_side_cull_front", 1);

    /* GL_CW: the outside is now the back. The pass order is reversed too, since "front" now means the far wall. */
    glFrontFace(GL_CW);
    clear();
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glPushMatrix();
    glTranslatef(0.013f, -0.12f, 0.0f);
    glRotatef(38.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(11.0f, 0.0f, 1.0f, 0.0f);
    cylinder(0.8, 0.55, 48);
    glCullFace(GL_FRONT);
    cylinder(0.8, 0.55, 48);
    glPopMatrix();
    glDisable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    sg_snapshot("cylinder_two_side_front_face_cw", W, H);
    glFrontFace(GL_CCW);

    /* a point light on the axis, inside the cylinder, set under the cylinder's modelview */
    glPushMatrix();
    glTranslatef(0.013f, -0.12f, 0.0f);
    glRotatef(38.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(11.0f, 0.0f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.1f, 0.0f, 1.0f);
    glPopMatrix();
    draw_cylinder("cylinder_inner_light_two_side");
    glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0.0f);
    glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, &b);
    sg_text(OUT, "after glLightModelf(TWO_SIDE, 0): %d\n", (int)b);
    draw_cylinder("cylinder_inner_light_one_side");
    print_light(OUT, "inner light position", GL_LIGHT0, GL_POSITION, 4);
    return 0;
}
