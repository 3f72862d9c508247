/* extreme_clip_w: triangles through a perspective projection (glFrustum(-1,1,-1,1,1,10), clip w = -z_eye) with
 * vertices behind the eye (w < 0), exactly on the eye plane (w = 0) and in front, so that the near plane cuts them;
 * and glVertex4f vertices with object w = 0 (directions: clip w = -z, but beyond the far plane, so nothing) and
 * mixed object w under the same projection. Only the part in front of the near plane is drawn, with
 * perspective-correct colours. Every projection here is non-degenerate: triangles whose plane passes through the
 * eye (degenerate projections, which the reference lists as unstable in Mesa) are checked in tests/extremes.rs
 * against the exact answer, nothing drawn.
 * Also lines and points with w <= 0, and a strip whose vertices alternate in front of and behind the eye.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 64
#define H 64

static void v(GLfloat r, GLfloat g, GLfloat b, GLfloat x, GLfloat y, GLfloat z)
{
    glColor3f(r, g, b);
    glVertex3f(x, y, z);
}

static void v4(GLfloat r, GLfloat g, GLfloat b, GLfloat x, GLfloat y, GLfloat z, GLfloat w)
{
    glColor3f(r, g, b);
    glVertex4f(x, y, z, w);
}

static void begin_shot(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

int main(int argc, char **argv)
{
    int i;
    sg_init(argc, argv);
    sg_make_context(W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);

    /* Two vertices in front, one behind the eye. */
    begin_shot();
    glBegin(GL_TRIANGLES);
    v(1, 0.1f, 0.1f, -1.7f, -1.3f, -3.1f);
    v(0.1f, 1, 0.1f, 1.9f, -0.7f, -2.3f);
    v(0.1f, 0.1f, 1, 0.3f, 1.1f, 2.7f);
    glEnd();
    sg_snapshot("one_behind", W, H);

    /* One vertex in front, two behind. */
    begin_shot();
    glBegin(GL_TRIANGLES);
    v(1, 0.1f, 0.1f, -0.3f, -0.2f, -2.9f);
    v(0.1f, 1, 0.1f, 2.3f, -1.1f, 1.7f);
    v(0.1f, 0.1f, 1, -0.9f, 2.1f, 3.3f);
    glEnd();
    sg_snapshot("two_behind", W, H);

    /* One vertex exactly on the eye plane (w = 0), off axis. */
    begin_shot();
    glBegin(GL_TRIANGLES);
    v(1, 0.1f, 0.1f, -1.3f, -0.9f, -2.7f);
    v(0.1f, 1, 0.1f, 1.1f, -1.2f, -3.3f);
    v(0.1f, 0.1f, 1, 0.7f, 1.9f, 0.0f);
    glEnd();
    sg_snapshot("one_on_eye_plane", W, H);

    /* Two vertices on the eye plane. */
    begin_shot();
    glBegin(GL_TRIANGLES);
    v(1, 0.1f, 0.1f, -0.2f, 0.1f, -4.1f);
    v(0.1f, 1, 0.1f, 1.9f, -1.3f, 0.0f);
    v(0.1f, 0.1f, 1, -1.1f, 2.3f, 0.0f);
    glEnd();
    sg_snapshot("two_on_eye_plane", W, H);

    /* Behind the eye entirely: nothing. */
    begin_shot();
    glBegin(GL_TRIANGLES);
    v(1, 1, 1, -1.7f, -1.3f, 0.5f);
    v(1, 1, 1, 1.9f, -0.7f, 2.3f);
    v(1, 1, 1, 0.3f, 1.1f, 0.7f);
    glEnd();
    sg_snapshot("all_behind", W, H);

    /* glVertex4f with w = 0 (directions) and w < 0 under the perspective projection. */
    begin_shot();
    glBegin(GL_TRIANGLES);
    v4(1, 0.1f, 0.1f, -0.31f, -0.23f, -1.0f, 0.0f);
    v4(0.1f, 1, 0.1f, 0.37f, -0.19f, -1.0f, 0.0f);
    v4(0.1f, 0.1f, 1, 0.03f, 0.41f, -1.0f, 0.0f);
    glEnd();
    sg_snapshot("points_at_infinity", W, H);

    begin_shot();
    glBegin(GL_TRIANGLES);
    v4(1, 0.1f, 0.1f, -0.9f, -0.7f, -2.5f, 1.0f);
    v4(0.1f, 1, 0.1f, 0.7f, -0.5f, -1.0f, 0.0f);
    v4(0.1f, 0.1f, 1, 0.2f, 0.9f, 1.5f, -0.5f);
    glEnd();
    sg_snapshot("mixed_homogeneous", W, H);

    /* A strip alternating in front of and behind the eye. */
    begin_shot();
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 10; i++) {
        GLfloat x = -1.8f + 0.4f * (GLfloat)i;
        GLfloat z = (i % 2 == 0) ? -2.3f - 0.1f * (GLfloat)i : 0.9f + 0.07f * (GLfloat)i;
        v((GLfloat)i / 9.0f, 1.0f - (GLfloat)i / 9.0f, 0.5f, x, (i % 2 == 0) ? -1.1f : 1.3f, z);
    }
    glEnd();
    sg_snapshot("strip_across_eye", W, H);

    /* Lines and points with w <= 0. */
    begin_shot();
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    v(1, 1, 1, 0.3f, 0.2f, 1.0f);
    v(1, 1, 0, -0.3f, -0.2f, -2.0f);
    v(0, 1, 1, 0.5f, 0.5f, 0.0f);
    v4(1, 0, 1, 0.1f, -0.3f, -1.0f, 0.0f);
    glEnd();
    glBegin(GL_LINES);
    v(1, 0, 0, -1.3f, 0.9f, -2.2f);
    v(0, 1, 0, 0.9f, -0.4f, 1.9f);
    v(0, 0, 1, -0.7f, -1.1f, -1.9f);
    v(1, 0, 1, 1.2f, 0.8f, 0.0f);
    v(1, 1, 0, 0.3f, 0.3f, 0.5f);
    v(0, 1, 1, -0.3f, 0.4f, 2.5f);
    glEnd();
    sg_snapshot("lines_points", W, H);
    return 0;
}
