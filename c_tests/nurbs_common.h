/* nurbs_common.h: helpers of the NURBS comparison programs (c_tests/nurbs_*.c): an error callback printing the
 * GLU error, the Programming Guide's surface.c control points, and its lighting. */
#ifndef SOFTGL_C_TESTS_NURBS_COMMON_H
#define SOFTGL_C_TESTS_NURBS_COMMON_H
#include "common.h"

static const char *nc_out = "errors";

/* The GLU_NURBS_ERROR callback: prints the code (GLU_NURBS_ERRORn as its n) and gluErrorString's text. */
static SG_UNUSED void nc_error(GLenum e)
{
    if (e >= GLU_NURBS_ERROR1 && e <= GLU_NURBS_ERROR37)
        sg_text(nc_out, "  error NURBS %d: %s\n", (int)(e - GLU_NURBS_ERROR1 + 1), (const char *)gluErrorString(e));
    else
        sg_text(nc_out, "  error %u: %s\n", e, (const char *)gluErrorString(e));
}

/* surface.c's 4 x 4 control points: a hill in the middle of a 6 x 6 square, (u, v) -> (x, y). */
static GLfloat nc_ctl[4][4][3];
static SG_UNUSED void nc_init_surface(void)
{
    int u, v;
    for (u = 0; u < 4; u++)
        for (v = 0; v < 4; v++) {
            nc_ctl[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
            nc_ctl[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
            nc_ctl[u][v][2] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 3.0f : -3.0f;
        }
}

static GLfloat nc_knots[8] = {0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f, 1.0f};

/* surface.c's view and lighting: GL_AUTO_NORMAL and GL_NORMALIZE, one light, a gray material. */
static SG_UNUSED void nc_setup_lit(int w, int h)
{
    GLfloat diffuse[] = {0.7f, 0.7f, 0.7f, 1.0f};
    GLfloat specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat shininess[] = {100.0f};
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLdouble)w / (GLdouble)h, 3.0, 8.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(330.0f, 1.0f, 0.0f, 0.0f);
    glScalef(0.5f, 0.5f, 0.5f);
}

#endif
