/* offset_hidden_line: a whole program in the style of the OpenGL Programming Guide's polygon-offset example
 * (chapter 6, "Polygon Offset"): a lit-looking wavy mesh drawn filled with GL_POLYGON_OFFSET_FILL pushing it back,
 * then its edges drawn as lines over it in black, so that only the visible edges show (hidden-line removal).
 * Drawn with a perspective camera from two angles, and without the offset for contrast (the lines then stitch).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#define W 160
#define H 120
#define N 16

static GLfloat height(int i, int j)
{
    GLfloat x = (GLfloat)i / N * 6.0f - 3.0f, y = (GLfloat)j / N * 6.0f - 3.0f;
    return 0.6f * (GLfloat)sin(x * 1.3) * (GLfloat)cos(y * 0.9);
}

static void mesh(void)
{
    int i, j;
    for (j = 0; j < N; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= N; i++) {
            GLfloat s = (GLfloat)i / N;
            glColor3f(0.3f + 0.6f * s, 0.5f + 0.4f * (GLfloat)j / N, 0.8f - 0.5f * s);
            glVertex3f((GLfloat)i / N * 6.0f - 3.0f, (GLfloat)j / N * 6.0f - 3.0f, height(i, j));
            glVertex3f((GLfloat)i / N * 6.0f - 3.0f, (GLfloat)(j + 1) / N * 6.0f - 3.0f, height(i, j + 1));
        }
        glEnd();
    }
}

static void display(GLfloat spin, int offset, const char *name)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -8.0f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(spin, 0.0f, 0.0f, 1.0f);
    if (offset) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 1.0f);
    }
    mesh();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glColor3f(0.0f, 0.0f, 0.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    mesh();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPopMatrix();
    sg_snapshot(name, W, H);
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLdouble)w / (GLdouble)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    sg_make_context(W, H);
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    reshape(W, H);
    display(30.0f, 1, "hidden_line_30");
    display(-115.0f, 1, "hidden_line_m115");
    display(30.0f, 0, "no_offset_30");
    return 0;
}
