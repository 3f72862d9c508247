/* point_attenuation: glPointParameter's distance attenuation as Mesa's fixed-function vertex program computes it
 * (GL 1.4 §3.3 with d = |eye z|, not the full eye distance: points far off the axis show the difference), clamped
 * to [max(GL_POINT_SIZE_MIN, 1), min(GL_POINT_SIZE_MAX, 255)]; glPointSize alone clamped to [GL_POINT_SIZE_MIN,
 * GL_POINT_SIZE_MAX] as Mesa's state tracker does; GL_POINT_FADE_THRESHOLD_SIZE without effect (the spec fades only
 * under multisampling, and llvmpipe never fades); the derived sizes under a rotated modelview and perspective, with
 * lighting on (eye position from the lighting), in GL_POINT polygon mode through the near plane (the clipper's
 * vertices take interpolated sizes), in a display list, with smooth points (radius half the derived size), and the
 * attenuation switched back to (1, 0, 0).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#ifndef GL_POINT_SIZE_MIN
#define GL_POINT_SIZE_MIN 0x8126
#define GL_POINT_SIZE_MAX 0x8127
#define GL_POINT_FADE_THRESHOLD_SIZE 0x8128
#define GL_POINT_DISTANCE_ATTENUATION 0x8129
#endif

#define W 96
#define H 96

typedef void (*pf_f)(GLenum, GLfloat);
typedef void (*pf_fv)(GLenum, const GLfloat *);
static pf_f point_f;
static pf_fv point_fv;

static void attenuation(GLfloat a, GLfloat b, GLfloat c)
{
    GLfloat v[3];
    v[0] = a;
    v[1] = b;
    v[2] = c;
    point_fv(GL_POINT_DISTANCE_ATTENUATION, v);
}

static void view(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, 1.0, 0.5, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.3f, -0.2f, -6.0f);
    glRotatef(23.0f, 0.3f, 1.0f, 0.1f);
}

/* A grid of points over depth and across the view, coloured by position. */
static void grid(void)
{
    int i, j;
    glBegin(GL_POINTS);
    for (j = 0; j < 6; j++) {
        for (i = 0; i < 7; i++) {
            GLfloat x = -3.3f + 1.1f * (GLfloat)i, z = 3.0f - 2.13f * (GLfloat)j;
            glColor4f((GLfloat)i / 6.0f, (GLfloat)j / 5.0f, 0.6f, 0.75f);
            glVertex3f(x, -0.8f + 0.37f * (GLfloat)(i % 3), z);
        }
    }
    glEnd();
}

static void scene(const char *name)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    grid();
    sg_snapshot(name, W, H);
}

int main(int argc, char **argv)
{
    static const GLfloat lpos[4] = {1.0f, 2.0f, 3.0f, 1.0f};
    GLuint list;
    sg_init(argc, argv);
    sg_make_context(W, H);
    point_f = (pf_f)OSMesaGetProcAddress("glPointParameterf");
    point_fv = (pf_fv)OSMesaGetProcAddress("glPointParameterfv");
    if (!point_f || !point_fv)
        sg_fail("glPointParameter entry points");
    glClearColor(0.1f, 0.1f, 0.1f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    view();

    /* Quadratic: size / d, from 40 down to the minimum 1. */
    glPointSize(40.0f);
    attenuation(0.0f, 0.0f, 1.0f);
    scene("quadratic");
    /* All three terms, a smaller size; then clamped to [2.5, 7]. */
    glPointSize(9.0f);
    attenuation(0.2f, 0.1f, 0.05f);
    scene("mixed");
    point_f(GL_POINT_SIZE_MIN, 2.5f);
    point_f(GL_POINT_SIZE_MAX, 7.0f);
    scene("mixed_clamped");
    /* The threshold changes nothing. */
    point_f(GL_POINT_FADE_THRESHOLD_SIZE, 30.0f);
    scene("fade_threshold");
    point_f(GL_POINT_FADE_THRESHOLD_SIZE, 1.0f);
    /* A maximum past the implementation's (255) and sizes that reach it; a negative factor (|q| is used). */
    point_f(GL_POINT_SIZE_MIN, 0.0f);
    point_f(GL_POINT_SIZE_MAX, 1000.0f);
    glPointSize(300.0f);
    attenuation(0.0f, 0.0f, 0.02f);
    glDisable(GL_DEPTH_TEST);
    scene("huge");
    glEnable(GL_DEPTH_TEST);
    glPointSize(6.0f);
    attenuation(-0.5f, 0.25f, 0.0f);
    scene("negative_factor");

    /* Linear only, lit by a positional light (the program's eye position). */
    attenuation(0.5f, 0.4f, 0.0f);
    glPointSize(12.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, lpos);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glEnable(GL_COLOR_MATERIAL);
    glNormal3f(0.2f, 0.3f, 0.9f);
    scene("lit");
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_MATERIAL);

    /* Without attenuation, glPointSize is clamped by GL_POINT_SIZE_MIN and MAX too. */
    attenuation(1.0f, 0.0f, 0.0f);
    glPointSize(1.0f);
    point_f(GL_POINT_SIZE_MIN, 4.0f);
    scene("size_min");
    glPointSize(20.0f);
    point_f(GL_POINT_SIZE_MIN, 0.0f);
    point_f(GL_POINT_SIZE_MAX, 3.0f);
    scene("size_max");
    point_f(GL_POINT_SIZE_MAX, 255.0f);

    /* GL_POINT polygon mode: a quad through the near plane, whose clipped vertices interpolate the size. */
    attenuation(0.0f, 0.3f, 0.01f);
    glPointSize(10.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glLoadIdentity();
    glRotatef(4.0f, 0.0f, 0.0f, 1.0f);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex3f(-0.05f, -0.1f, 1.0f);
    glColor3f(0, 1, 0); glVertex3f(0.06f, -0.1f, 1.0f);
    glColor3f(0, 0, 1); glVertex3f(1.2f, 0.5f, -8.0f);
    glColor3f(1, 1, 0); glVertex3f(-1.1f, 0.5f, -8.0f);
    glEnd();
    glPopMatrix();
    sg_snapshot("polygon_points", W, H);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* In a display list, then with smooth points (blending off: the coverage shows in alpha). */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    grid();
    glEndList();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glCallList(list);
    sg_snapshot("list", W, H);
    glEnable(GL_POINT_SMOOTH);
    glPointSize(14.0f);
    scene("smooth");
    glPointSize(3.0f);
    attenuation(0.0f, 0.0f, 0.09f);
    scene("smooth_small");
    glDisable(GL_POINT_SMOOTH);

    /* Back to the default: glPointSize alone. */
    attenuation(1.0f, 0.0f, 0.0f);
    glPointSize(3.0f);
    scene("default");
    return 0;
}
