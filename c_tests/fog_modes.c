/* fog_modes: GL_FOG in GL_LINEAR, GL_EXP and GL_EXP2 from the fragment depth (GL_FOG_COORD_SRC = GL_FRAGMENT_DEPTH:
 * Mesa's |eye z|) under a perspective projection, on smooth and flat shaded polygons, on lines and points, and on lit spheres
 * (with GL_SEPARATE_SPECULAR_COLOR in one image, so that fog follows the colour sum). The fog factor is computed per
 * fragment from the interpolated coordinate, as llvmpipe's fragment shader does.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 96
#define H 72

static void scene(void)
{
    int i;
    /* A floor receding into the distance, smooth colours. */
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.2f, 0.1f);
    glVertex3f(-3.0f, -1.0f, -1.5f);
    glColor3f(0.1f, 0.8f, 0.2f);
    glVertex3f(3.0f, -1.0f, -1.5f);
    glColor3f(0.2f, 0.3f, 0.9f);
    glVertex3f(3.0f, -1.0f, -14.0f);
    glColor3f(0.9f, 0.9f, 0.2f);
    glVertex3f(-3.0f, -1.0f, -14.0f);
    glEnd();
    /* Triangles at several depths. */
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 5; i++) {
        float z = -2.0f - 2.3f * (float)i, x = -2.2f + 1.1f * (float)i;
        glColor3f(1.0f, 0.5f, 0.25f * (float)i);
        glVertex3f(x - 0.5f, -0.4f, z);
        glColor3f(0.2f, 1.0f, 0.5f);
        glVertex3f(x + 0.5f, -0.4f, z - 0.7f);
        glColor3f(0.6f, 0.1f, 1.0f);
        glVertex3f(x, 0.9f, z - 1.4f);
    }
    glEnd();
    /* Lines from near to far. */
    glBegin(GL_LINES);
    for (i = 0; i < 6; i++) {
        glColor3f(1.0f, 1.0f, 1.0f);
        glVertex3f(-2.5f + (float)i, 1.2f, -1.2f);
        glColor3f(0.3f, 1.0f, 0.8f);
        glVertex3f(-2.0f + 0.7f * (float)i, 0.3f, -13.0f);
    }
    glEnd();
    /* Points of 3 pixels at several depths. */
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 8; i++) {
        glColor3f(1.0f, 0.9f, 0.1f * (float)i);
        glVertex3f(2.4f - 0.3f * (float)i, 1.4f, -1.6f - 1.5f * (float)i);
    }
    glEnd();
}

static void lit_sphere(int separate)
{
    static const GLfloat pos[4] = {1.0f, 2.0f, 3.0f, 0.0f};
    static const GLfloat spec[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat diff[4] = {0.8f, 0.3f, 0.2f, 1.0f};
    GLUquadric *q = gluNewQuadric();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diff);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, separate ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    glPushMatrix();
    glTranslatef(-0.8f, 0.2f, -3.0f);
    gluSphere(q, 0.9, 20, 14);
    glTranslatef(1.9f, 0.0f, -5.0f);
    gluSphere(q, 0.9, 20, 14);
    glPopMatrix();
    glDisable(GL_LIGHTING);
    gluDeleteQuadric(q);
}

int main(int argc, char **argv)
{
    static const GLfloat fog_color[4] = {0.55f, 0.6f, 0.7f, 1.0f};
    static const GLenum modes[3] = {GL_LINEAR, GL_EXP, GL_EXP2};
    static const char *names[3] = {"linear", "exp", "exp2"};
    char name[64];
    int m;
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (double)W / H, 0.5, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.55f, 0.6f, 0.7f, 1.0f);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogf(GL_FOG_START, 1.5f);
    glFogf(GL_FOG_END, 12.5f);
    glFogf(GL_FOG_DENSITY, 0.21f);
    for (m = 0; m < 3; m++) {
        glFogi(GL_FOG_MODE, (GLint)modes[m]);
        glShadeModel(GL_SMOOTH);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        scene();
        snprintf(name, sizeof name, "%s_smooth", names[m]);
        sg_snapshot(name, W, H);
        glShadeModel(GL_FLAT);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        scene();
        snprintf(name, sizeof name, "%s_flat", names[m]);
        sg_snapshot(name, W, H);
        glShadeModel(GL_SMOOTH);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        lit_sphere(m == 1);
        snprintf(name, sizeof name, "%s_lit", names[m]);
        sg_snapshot(name, W, H);
    }
    /* Start = end (Mesa's factor scale 1: f = saturate(end - c)), and a fog seen through a rotated modelview. */
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 4.0f);
    glFogf(GL_FOG_END, 4.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    scene();
    sg_snapshot("start_equals_end", W, H);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 9.0f);
    glRotatef(25.0f, 0.3f, 1.0f, 0.2f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    scene();
    sg_snapshot("rotated", W, H);
    sg_destroy_context(&c);
    return 0;
}
