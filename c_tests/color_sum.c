/* color_sum: the secondary colour (glSecondaryColor3f, and glSecondaryColorPointer) added to the primary one under
 * GL_COLOR_SUM without lighting, smooth and flat, with sums above 1 (clamped only when written); GL_COLOR_SUM off
 * (no effect); lighting with GL_SINGLE_COLOR and GL_SEPARATE_SPECULAR_COLOR, with GL_COLOR_SUM on and off (the
 * lit secondary colour is added whenever it is separate); and the colour sum under linear fog (fog follows it).
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

#define W 64
#define H 64

typedef void (*sec3f_fn)(GLfloat, GLfloat, GLfloat);
typedef void (*secpointer_fn)(GLint, GLenum, GLsizei, const void *);
static sec3f_fn secondary3f;
static secpointer_fn secondary_pointer;

static const GLfloat tv[4][2] = {{-0.9f, -0.9f}, {0.9f, -0.8f}, {0.7f, 0.9f}, {-0.8f, 0.7f}};
static const GLfloat tc[4][3] = {{0.8f, 0.1f, 0.2f}, {0.1f, 0.7f, 0.1f}, {0.2f, 0.2f, 0.6f}, {0.5f, 0.5f, 0.1f}};
static const GLfloat ts[4][3] = {{0.1f, 0.6f, 0.9f}, {0.7f, 0.1f, 0.3f}, {0.6f, 0.9f, 0.2f}, {0.0f, 0.3f, 0.95f}};

static void quad(void)
{
    int i;
    glBegin(GL_QUADS);
    for (i = 0; i < 4; i++) {
        glColor3fv(tc[i]);
        secondary3f(ts[i][0], ts[i][1], ts[i][2]);
        glVertex2fv(tv[i]);
    }
    glEnd();
    glBegin(GL_LINES);
    glColor3f(0.2f, 0.2f, 0.2f);
    secondary3f(0.9f, 0.1f, 0.1f);
    glVertex2f(-0.9f, 0.95f);
    secondary3f(0.1f, 0.1f, 0.9f);
    glVertex2f(0.9f, 0.95f);
    glEnd();
}

static void quad_arrays(void)
{
    glVertexPointer(2, GL_FLOAT, 0, tv);
    glColorPointer(3, GL_FLOAT, 0, tc);
    secondary_pointer(3, GL_FLOAT, 0, ts);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDrawArrays(GL_QUADS, 0, 4);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
}

static void sphere(void)
{
    static const GLfloat pos[4] = {-1.0f, 1.0f, 2.0f, 0.0f};
    static const GLfloat spec[4] = {0.9f, 0.9f, 0.6f, 1.0f};
    static const GLfloat diff[4] = {0.2f, 0.3f, 0.8f, 1.0f};
    GLUquadric *q = gluNewQuadric();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diff);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);
    gluSphere(q, 0.8, 24, 16);
    glDisable(GL_LIGHTING);
    gluDeleteQuadric(q);
}

int main(int argc, char **argv)
{
    static const GLfloat fog_color[4] = {0.3f, 0.3f, 0.35f, 1.0f};
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    secondary3f = (sec3f_fn)OSMesaGetProcAddress("glSecondaryColor3f");
    secondary_pointer = (secpointer_fn)OSMesaGetProcAddress("glSecondaryColorPointer");
    if (!secondary3f || !secondary_pointer)
        sg_fail("glSecondaryColor entry points");
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);

    glClear(GL_COLOR_BUFFER_BIT);
    quad();
    sg_snapshot("off", W, H);
    glEnable(GL_COLOR_SUM);
    glClear(GL_COLOR_BUFFER_BIT);
    quad();
    sg_snapshot("smooth", W, H);
    glShadeModel(GL_FLAT);
    glClear(GL_COLOR_BUFFER_BIT);
    quad();
    sg_snapshot("flat", W, H);
    glShadeModel(GL_SMOOTH);
    glClear(GL_COLOR_BUFFER_BIT);
    quad_arrays();
    sg_snapshot("arrays", W, H);

    /* Fog after the colour sum: sums above 1 are fogged unclamped. */
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 2.0f);
    glFogCoordf(1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    quad();
    sg_snapshot("fogged", W, H);
    glDisable(GL_FOG);

    /* Lighting: the separate specular colour is added with or without GL_COLOR_SUM. */
    glEnable(GL_DEPTH_TEST);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    sphere();
    sg_snapshot("lit_single_sum", W, H);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    sphere();
    sg_snapshot("lit_separate_sum", W, H);
    glDisable(GL_COLOR_SUM);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    sphere();
    sg_snapshot("lit_separate", W, H);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    sphere();
    sg_snapshot("lit_single", W, H);
    sg_destroy_context(&c);
    return 0;
}
