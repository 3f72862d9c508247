/* viewing: a gluPerspective + gluLookAt scene of four overlapping, interpenetrating coloured cubes with the depth
 * test on (GL_LEQUAL), from two eye positions; the resulting matrices are printed. Each cube face has per-vertex
 * colours, so both depth resolution and perspective-correct colour interpolation are visible. In view3_wide the
 * green cube crosses the bottom of the viewport, so (see quad_diagonal) Mesa draws its quads through the draw
 * pipeline, split along v1-v3; the other cubes stay inside and split from v0.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 128
#define H 128

static void cube(GLfloat r, GLfloat g, GLfloat b)
{
    static const GLfloat v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                    {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    int i, k;
    glBegin(GL_QUADS);
    for (i = 0; i < 6; i++) {
        for (k = 0; k < 4; k++) {
            const GLfloat *p = v[f[i][k]];
            GLfloat shade = 0.45f + 0.1f * (GLfloat)i + 0.05f * (GLfloat)k;
            glColor3f(r * shade, g * shade, b * shade + 0.1f * (GLfloat)k);
            glVertex3fv(p);
        }
    }
    glEnd();
}

static void scene(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    cube(1.0f, 0.3f, 0.2f);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.37f, 0.41f, -1.13f);
    glRotatef(27.0f, 0.3f, 1.0f, 0.2f);
    glScalef(0.8f, 1.3f, 0.7f);
    cube(0.2f, 1.0f, 0.3f);
    glPopMatrix();

    glPushMatrix();
    glTranslated(-1.21, 0.93, 0.57);
    glRotated(-41.0, 1.0, 0.2, 0.1);
    glScaled(0.6, 0.6, 0.6);
    cube(0.3f, 0.4f, 1.0f);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.23f, -1.17f, 1.31f);
    glRotatef(63.0f, 0.0f, 0.0f, 1.0f);
    glScalef(1.4f, 0.35f, 0.45f);
    cube(1.0f, 1.0f, 0.2f);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    sg_make_context(W, H);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLdouble)W / (GLdouble)H, 1.5, 40.0);
    sg_getf("matrices", "gluPerspective(45, 1, 1.5, 40)", GL_PROJECTION_MATRIX, 16);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(4.3, 3.1, 6.7, 0.1, -0.2, 0.0, 0.0, 1.0, 0.0);
    sg_getf("matrices", "gluLookAt(4.3,3.1,6.7, 0.1,-0.2,0, 0,1,0)", GL_MODELVIEW_MATRIX, 16);
    scene();
    sg_snapshot("view1", W, H);

    glLoadIdentity();
    gluLookAt(-5.9, -2.3, 3.7, 0.3, 0.1, -0.4, 0.2, 0.9, 0.3);
    sg_getf("matrices", "gluLookAt(-5.9,-2.3,3.7, 0.3,0.1,-0.4, 0.2,0.9,0.3)", GL_MODELVIEW_MATRIX, 16);
    scene();
    sg_snapshot("view2", W, H);

    /* a wide, short viewport with the matching aspect */
    glViewport(0, 32, W, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 2.0, 2.0, 20.0);
    sg_getf("matrices", "gluPerspective(50, 2, 2, 20)", GL_PROJECTION_MATRIX, 16);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.4, 4.1, 2.3, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    scene();
    sg_snapshot("view3_wide", W, H);
    return 0;
}
