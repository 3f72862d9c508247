/* clip_planes: big smooth-shaded triangles crossing each of the six clip planes (left, right, bottom, top, near, far)
 * under an orthographic projection, one crossing all six at once, lines crossing the planes, and perspective
 * (gluPerspective) triangles crossing the near and the far plane. The colours at the new, clipped vertices show that
 * attributes are interpolated in clip space; the flat case shows that the provoking vertex keeps its colour even
 * when it is clipped away.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 64
#define H 64

typedef struct {
    GLfloat x, y, z;
} V3;

static void tri(const char *name, V3 a, V3 b, V3 c)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex3f(a.x, a.y, a.z);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex3f(b.x, b.y, b.z);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex3f(c.x, c.y, c.z);
    glEnd();
    sg_snapshot(name, W, H);
}

static void ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    V3 a, b, c;

    sg_init(argc, argv);
    sg_make_context(W, H);
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    ortho();

    a.x = -3.31f; a.y = -0.61f; a.z = 0.0f;
    b.x = 0.71f;  b.y = -0.43f; b.z = 0.0f;
    c.x = 0.29f;  c.y = 0.83f;  c.z = 0.0f;
    tri("left", a, b, c);

    a.x = 3.73f;  a.y = 0.17f;  a.z = 0.0f;
    b.x = -0.63f; b.y = -0.71f; b.z = 0.0f;
    c.x = -0.41f; c.y = 0.79f;  c.z = 0.0f;
    tri("right", a, b, c);

    a.x = 0.13f;  a.y = -2.87f; a.z = 0.0f;
    b.x = 0.77f;  b.y = 0.61f;  b.z = 0.0f;
    c.x = -0.69f; c.y = 0.53f;  c.z = 0.0f;
    tri("bottom", a, b, c);

    a.x = -0.23f; a.y = 4.19f;  a.z = 0.0f;
    b.x = -0.81f; b.y = -0.57f; b.z = 0.0f;
    c.x = 0.67f;  c.y = -0.73f; c.z = 0.0f;
    tri("top", a, b, c);

    /* glOrtho(..., -1, 1): z_ndc = -z_eye, so z_eye > 1 is in front of the near plane. */
    a.x = -0.83f; a.y = -0.77f; a.z = 2.63f;
    b.x = 0.79f;  b.y = -0.59f; b.z = -0.41f;
    c.x = 0.07f;  c.y = 0.87f;  c.z = -0.29f;
    tri("near_ortho", a, b, c);

    a.x = -0.83f; a.y = 0.71f;  a.z = 0.37f;
    b.x = 0.79f;  b.y = 0.63f;  b.z = -2.93f;
    c.x = -0.11f; c.y = -0.89f; c.z = 0.21f;
    tri("far_ortho", a, b, c);

    a.x = -2.13f; a.y = -1.71f; a.z = 1.93f;
    b.x = 2.57f;  b.y = -1.49f; b.z = -2.23f;
    c.x = 0.37f;  c.y = 2.91f;  c.z = 0.41f;
    tri("all_six", a, b, c);

    /* Lines crossing the planes. */
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINES);
    glColor3f(1, 0, 0); glVertex3f(-2.71f, -0.33f, 0.0f);
    glColor3f(0, 1, 0); glVertex3f(0.43f, 0.21f, 0.0f);
    glColor3f(1, 1, 0); glVertex3f(2.37f, 0.59f, 0.0f);
    glColor3f(0, 0, 1); glVertex3f(-0.27f, 0.11f, 0.0f);
    glColor3f(1, 0, 1); glVertex3f(0.19f, -3.07f, 0.0f);
    glColor3f(0, 1, 1); glVertex3f(-0.31f, 0.77f, 0.0f);
    glColor3f(1, 1, 1); glVertex3f(0.61f, 2.83f, 0.0f);
    glColor3f(1, 0, 0); glVertex3f(0.53f, -0.41f, 0.0f);
    glColor3f(0, 1, 0); glVertex3f(-0.71f, -0.83f, 1.77f);
    glColor3f(0, 0, 1); glVertex3f(0.73f, -0.69f, -0.37f);
    glColor3f(1, 1, 0); glVertex3f(-0.67f, 0.89f, 0.23f);
    glColor3f(1, 0, 1); glVertex3f(0.81f, 0.47f, -2.41f);
    glEnd();
    sg_snapshot("lines", W, H);

    /* Flat shading: the provoking vertex (the third) is outside the left plane. */
    glShadeModel(GL_FLAT);
    a.x = 0.71f;  a.y = -0.73f; a.z = 0.0f;
    b.x = 0.39f;  b.y = 0.81f;  b.z = 0.0f;
    c.x = -3.13f; c.y = 0.07f;  c.z = 0.0f;
    tri("left_flat", a, b, c);
    glShadeModel(GL_SMOOTH);

    /* Perspective: near 1, far 20. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    a.x = -0.13f; a.y = -0.21f; a.z = -0.31f;
    b.x = 2.71f;  b.y = -1.93f; b.z = -6.17f;
    c.x = -2.37f; c.y = 2.11f;  c.z = -5.83f;
    tri("near_perspective", a, b, c);

    a.x = 0.23f;  a.y = 1.97f;  a.z = 0.43f;
    b.x = 1.91f;  b.y = -1.37f; b.z = -4.71f;
    c.x = -1.63f; c.y = -0.97f; c.z = -3.29f;
    tri("near_behind_eye", a, b, c);

    a.x = -2.13f; a.y = -1.71f; a.z = -3.37f;
    b.x = 9.71f;  b.y = 4.33f;  b.z = -37.9f;
    c.x = -1.07f; c.y = 1.93f;  c.z = -4.11f;
    tri("far_perspective", a, b, c);

    glShadeModel(GL_FLAT);
    a.x = 1.37f;  a.y = -1.11f; a.z = -4.23f;
    b.x = -1.29f; b.y = 0.97f;  b.z = -3.61f;
    c.x = -1.41f; c.y = -1.87f; c.z = 2.17f;
    tri("near_flat", a, b, c);
    return 0;
}
