/* blend_transparent: a whole program in the style of the OpenGL Programming Guide's alpha3D: opaque lit objects
 * drawn first with the depth test, then transparent lit spheres and a pane sorted back to front and blended with
 * GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA over a read-only depth buffer (glDepthMask(GL_FALSE)), so that they hide
 * behind the opaque objects but not behind each other; then the depth mask restored and the scene redrawn from a
 * second viewpoint.
 * The default 1 LSB is needed and not from blending: the opaque pass alone is exact, the transparent objects
 * drawn unblended already differ by 1 in a few pixels (the lit two-sided spheres, as quadric_scene), and blended
 * they differ by at most 1 (339 and 285 of 7680 pixels, measured).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#include <math.h>

#define W 96
#define H 80

typedef struct {
    float x, y, z, r;
    float color[4];
} ball;

static ball balls[4] = {
    {-0.8f, 0.2f, -0.5f, 0.55f, {0.9f, 0.2f, 0.1f, 0.45f}},
    {0.5f, -0.1f, 0.3f, 0.5f, {0.1f, 0.8f, 0.3f, 0.6f}},
    {0.1f, 0.5f, -1.2f, 0.7f, {0.2f, 0.3f, 1.0f, 0.35f}},
    {-0.2f, -0.6f, 0.9f, 0.35f, {1.0f, 0.9f, 0.2f, 0.7f}},
};

static GLUquadric *q;

static void material(const float *c)
{
    static const float spec[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, c);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
}

static void opaque(void)
{
    static const float floor_c[4] = {0.6f, 0.6f, 0.55f, 1.0f}, box_c[4] = {0.7f, 0.4f, 0.8f, 1.0f};
    material(floor_c);
    glNormal3f(0, 1, 0);
    glBegin(GL_QUADS);
    glVertex3f(-2.5f, -1.0f, 2.0f);
    glVertex3f(2.5f, -1.0f, 2.0f);
    glVertex3f(2.5f, -1.0f, -2.5f);
    glVertex3f(-2.5f, -1.0f, -2.5f);
    glEnd();
    material(box_c);
    glPushMatrix();
    glTranslatef(0.2f, -0.3f, -0.2f);
    glRotatef(30.0f, 0, 1, 0);
    gluCylinder(q, 0.3, 0.3, 1.0, 16, 2);
    glPopMatrix();
}

/* Eye-space depth of a point under the current modelview, for sorting. */
static float eye_z(const float *mv, float x, float y, float z)
{
    return mv[2] * x + mv[6] * y + mv[10] * z + mv[14];
}

static void transparent(void)
{
    static const float pane_c[4] = {0.9f, 0.9f, 1.0f, 0.3f};
    float mv[16], z[5];
    int order[5], i, j, n = 5;
    glGetFloatv(GL_MODELVIEW_MATRIX, mv);
    for (i = 0; i < 4; i++)
        z[i] = eye_z(mv, balls[i].x, balls[i].y, balls[i].z);
    z[4] = eye_z(mv, 0.0f, 0.0f, 0.0f);
    for (i = 0; i < n; i++)
        order[i] = i;
    /* Back to front: the most negative eye z first. */
    for (i = 0; i < n; i++)
        for (j = i + 1; j < n; j++)
            if (z[order[j]] < z[order[i]]) {
                int t = order[i];
                order[i] = order[j];
                order[j] = t;
            }
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    for (i = 0; i < n; i++) {
        int k = order[i];
        if (k == 4) {
            material(pane_c);
            glNormal3f(0, 0, 1);
            glBegin(GL_QUADS);
            glVertex3f(-1.6f, -0.9f, 0.0f);
            glVertex3f(1.4f, -0.9f, 0.0f);
            glVertex3f(1.4f, 1.1f, 0.0f);
            glVertex3f(-1.6f, 1.1f, 0.0f);
            glEnd();
        } else {
            material(balls[k].color);
            glPushMatrix();
            glTranslatef(balls[k].x, balls[k].y, balls[k].z);
            gluSphere(q, balls[k].r, 18, 12);
            glPopMatrix();
        }
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
}

static void scene(float angle)
{
    static const float light_pos[4] = {1.0f, 2.0f, 3.0f, 0.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glTranslatef(0.0f, 0.0f, -6.0f);
    glRotatef(20.0f, 1, 0, 0);
    glRotatef(angle, 0, 1, 0);
    opaque();
    transparent();
}

int main(int argc, char **argv)
{
    GLboolean mask = 7;
    sg_init(argc, argv);
    sg_make_context(W, H);
    q = gluNewQuadric();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)W / H, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glShadeModel(GL_SMOOTH);

    scene(0.0f);
    sg_snapshot("front", W, H);
    scene(140.0f);
    sg_snapshot("turned", W, H);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &mask);
    sg_text("state", "GL_DEPTH_WRITEMASK %d\n", mask);
    sg_err("state", "end");
    gluDeleteQuadric(q);
    return 0;
}
