/* feedback_prims: glFeedbackBuffer and glRenderMode(GL_FEEDBACK) with points, lines (strip, loop, GL_LINES, with
 * and without the line stipple: all GL_LINE_TOKEN), triangles, strips, fans, quads, quad strips and polygons, in
 * every feedback type (GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE), under a perspective
 * projection (w != 1), clipped by the view volume (points outside dropped, lines cut, polygons cut into fans),
 * culled (GL_CULL_FACE, glFrontFace), in glPolygonMode GL_LINE (the edges with GL_LINE_RESET_TOKEN at each polygon
 * that starts a new stipple) and GL_POINT, zero-area triangles, glPassThrough, and the feedback buffer's
 * errors, queries and overflow (-1, the buffer filled up to its size). Every value is printed with %.9g.
 * No glEdgeFlag here: Mesa 22.3 writes no edge of any unfilled polygon in feedback once glEdgeFlag has been called
 * between glBegin and glEnd in its vertex buffer (see CONFORMANCE.md).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "feedback_prims"
#define W 40
#define H 30
#define N 2048

static GLfloat fb[N];

static void dump(const char *label, GLint n)
{
    int i;
    sg_text(OUT, "%s: %d\n", label, n);
    for (i = 0; i < n && i < N; i += 12)
        sg_floats(OUT, " ", fb + i, (n - i) < 12 ? (n - i) : 12);
}

static void scene(void)
{
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glBegin(GL_POINTS);
    glVertex3f(0.1f, 0.2f, 0.3f);
    glVertex3f(9.0f, 0.0f, 0.0f); /* outside */
    glColor3f(1, 0, 0);
    glVertex3f(-0.7f, 0.6f, -1.5f);
    glEnd();
    glBegin(GL_LINE_STRIP);
    glColor3f(0, 1, 0);
    glVertex3f(-0.9f, -0.8f, 0.2f);
    glColor3f(0, 0, 1);
    glVertex3f(0.3f, -0.4f, -0.6f);
    glColor3f(1, 1, 0);
    glVertex3f(2.5f, 0.9f, -0.1f); /* cut by x = w */
    glEnd();
    glBegin(GL_LINE_LOOP);
    glVertex3f(-0.5f, 0.1f, 0.0f);
    glVertex3f(-0.1f, 0.7f, 0.4f);
    glVertex3f(0.4f, 0.2f, -0.3f);
    glEnd();
    glBegin(GL_LINES);
    glVertex3f(-0.3f, -0.9f, 0.0f);
    glVertex3f(0.6f, -0.7f, 3.9f); /* cut by the near plane */
    glVertex3f(-2.0f, 0.0f, 0.0f);
    glVertex3f(-1.9f, 0.1f, 0.0f); /* outside */
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 1);
    glVertex3f(-0.8f, -0.2f, 0.1f);
    glColor3f(0, 1, 1);
    glVertex3f(-0.1f, -0.6f, -0.4f);
    glColor3f(1, 1, 1);
    glVertex3f(-0.3f, 0.5f, 0.6f);
    /* clockwise */
    glVertex3f(0.2f, 0.2f, 0.0f);
    glVertex3f(0.6f, 0.7f, 0.0f);
    glVertex3f(0.7f, 0.1f, 0.0f);
    /* through the right and top planes */
    glVertex3f(0.5f, 0.3f, 0.2f);
    glVertex3f(2.0f, 0.5f, 0.1f);
    glVertex3f(0.8f, 1.7f, -0.2f);
    /* zero area */
    glVertex3f(0.0f, 0.0f, 0.0f);
    glVertex3f(0.25f, 0.25f, 0.0f);
    glVertex3f(0.5f, 0.5f, 0.0f);
    glEnd();
    glBegin(GL_TRIANGLE_STRIP);
    glVertex3f(-0.9f, 0.8f, 0.0f);
    glVertex3f(-0.9f, 0.4f, 0.1f);
    glVertex3f(-0.5f, 0.8f, 0.2f);
    glVertex3f(-0.5f, 0.4f, 0.3f);
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glVertex3f(0.5f, -0.5f, 0.0f);
    glVertex3f(0.9f, -0.5f, -0.2f);
    glVertex3f(0.8f, -0.1f, -0.4f);
    glVertex3f(0.5f, 0.0f, -0.6f);
    glEnd();
    glBegin(GL_QUADS);
    glVertex3f(-0.2f, -0.3f, -0.5f);
    glVertex3f(0.3f, -0.3f, -0.5f);
    glVertex3f(0.3f, 0.1f, -0.7f);
    glVertex3f(-0.2f, 0.1f, -0.7f);
    glEnd();
    glBegin(GL_QUAD_STRIP);
    glVertex3f(-0.6f, -0.6f, 0.0f);
    glVertex3f(-0.6f, -0.3f, 0.0f);
    glVertex3f(-0.3f, -0.6f, 0.1f);
    glVertex3f(-0.3f, -0.3f, 0.1f);
    glVertex3f(0.0f, -0.6f, 0.2f);
    glVertex3f(0.0f, -0.3f, 0.2f);
    glEnd();
    glBegin(GL_POLYGON);
    glVertex3f(0.1f, 0.4f, 0.0f);
    glVertex3f(0.4f, 0.35f, 0.1f);
    glVertex3f(0.5f, 0.6f, 0.2f);
    glVertex3f(0.3f, 0.8f, 0.1f);
    glVertex3f(0.05f, 0.7f, 0.0f);
    glEnd();
    glPassThrough(42.5f);
}

static void run(const char *label, GLenum type)
{
    GLint n;
    glFeedbackBuffer(N, type, fb);
    glRenderMode(GL_FEEDBACK);
    scene();
    n = glRenderMode(GL_RENDER);
    dump(label, n);
}

int main(int argc, char **argv)
{
    sg_context c;
    GLint n, i;
    void *p = NULL;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.5, 0.5, -0.4, 0.4, 1.0, 8.0);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.0f, 0.0f, -2.5f);

    run("2d", GL_2D);
    run("3d", GL_3D);
    run("3d color", GL_3D_COLOR);
    run("3d color texture", GL_3D_COLOR_TEXTURE);
    run("4d color texture", GL_4D_COLOR_TEXTURE);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x0F0F);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    run("line mode, stipple", GL_3D);
    glDisable(GL_LINE_STIPPLE);
    run("line mode", GL_2D);
    glPolygonMode(GL_FRONT, GL_POINT);
    glPolygonMode(GL_BACK, GL_FILL);
    run("point front, fill back", GL_2D);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_CULL_FACE);
    run("cull back", GL_2D);
    glFrontFace(GL_CW);
    run("cull back, cw front", GL_2D);
    glCullFace(GL_FRONT_AND_BACK);
    run("cull both", GL_2D);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    run("cull back, line mode", GL_2D);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_CULL_FACE);

    /* errors and queries */
    sg_geti(OUT, "size", GL_FEEDBACK_BUFFER_SIZE, 1);
    sg_geti(OUT, "type", GL_FEEDBACK_BUFFER_TYPE, 1);
    glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
    sg_text(OUT, "pointer is buffer: %d\n", p == (void *)fb);
    glFeedbackBuffer(-1, GL_2D, fb);
    sg_err(OUT, "size -1");
    glFeedbackBuffer(10, 0x1234, fb);
    sg_err(OUT, "bad type");
    sg_geti(OUT, "  type", GL_FEEDBACK_BUFFER_TYPE, 1);
    glFeedbackBuffer(10, GL_3D, NULL);
    sg_err(OUT, "NULL");
    sg_geti(OUT, "  size", GL_FEEDBACK_BUFFER_SIZE, 1);
    n = glRenderMode(GL_FEEDBACK);
    sg_err(OUT, "enter without buffer");
    sg_geti(OUT, "  mode", GL_RENDER_MODE, 1);
    glPassThrough(1.0f);
    n = glRenderMode(GL_RENDER);
    sg_text(OUT, "  left: %d\n", n);
    glPassThrough(2.0f); /* ignored in GL_RENDER */
    sg_err(OUT, "pass through in render");

    /* overflow: 13 floats hold a pass-through and part of a polygon */
    for (i = 0; i < N; i++)
        fb[i] = -7.0f;
    glFeedbackBuffer(13, GL_3D, fb);
    glRenderMode(GL_FEEDBACK);
    glFeedbackBuffer(13, GL_3D, fb);
    sg_err(OUT, "glFeedbackBuffer in feedback");
    glPassThrough(3.0f);
    glBegin(GL_TRIANGLES);
    glVertex3f(0.0f, 0.0f, 0.0f);
    glVertex3f(0.3f, 0.0f, 0.0f);
    glVertex3f(0.0f, 0.3f, 0.0f);
    glEnd();
    glBegin(GL_POINTS);
    glVertex3f(0.0f, 0.0f, 0.0f);
    glEnd();
    n = glRenderMode(GL_RENDER);
    sg_text(OUT, "overflow: %d\n", n);
    sg_floats(OUT, " ", fb, 16);
    glFeedbackBuffer(2, GL_2D, fb);
    glRenderMode(GL_FEEDBACK);
    glPassThrough(5.0f);
    n = glRenderMode(GL_RENDER);
    sg_text(OUT, "exactly full: %d\n", n);
    sg_err(OUT, "end");
    sg_destroy_context(&c);
    return 0;
}
