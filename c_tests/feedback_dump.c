/* feedback_dump: a feedback dump in the style of the OpenGL Programming Guide: a line strip and points drawn in
 * GL_FEEDBACK mode (GL_3D_COLOR) between glPassThrough markers, under a lit and a flat-shaded pass, and the buffer
 * parsed token by token and printed as the program would print it (token names, then each vertex's x, y, z and
 * colour). The same scene is drawn to the image in GL_RENDER mode.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "feedback_dump"
#define W 100
#define H 100

static void geometry(GLenum mode)
{
    int i;
    glBegin(GL_LINE_STRIP);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(30.0f, 30.0f, 0.0f);
    glVertex3f(50.0f, 60.0f, 0.0f);
    glVertex3f(70.0f, 40.0f, 0.0f);
    glEnd();
    if (mode == GL_FEEDBACK)
        glPassThrough(1.0f);
    glBegin(GL_POINTS);
    glVertex3f(-100.0f, -100.0f, -100.0f); /* clipped away */
    glEnd();
    if (mode == GL_FEEDBACK)
        glPassThrough(2.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 3; i++)
        glVertex3f(15.0f + 30.0f * i, 80.0f - 5.0f * i, 0.25f * i);
    glEnd();
    glBegin(GL_TRIANGLES);
    glVertex3f(10.0f, 5.0f, 0.0f);
    glVertex3f(40.0f, 8.0f, 0.0f);
    glVertex3f(25.0f, 20.0f, 0.0f);
    glEnd();
}

static void print_buffer(GLint size, const GLfloat *buf)
{
    GLint count = size;
    while (count) {
        GLfloat token = buf[size - count];
        int k, n = 0;
        count--;
        if (token == GL_PASS_THROUGH_TOKEN) {
            sg_text(OUT, "GL_PASS_THROUGH_TOKEN\n  %.9g\n", buf[size - count]);
            count--;
            continue;
        }
        if (token == GL_POINT_TOKEN) {
            sg_text(OUT, "GL_POINT_TOKEN\n");
            n = 1;
        } else if (token == GL_LINE_TOKEN || token == GL_LINE_RESET_TOKEN) {
            sg_text(OUT, token == GL_LINE_TOKEN ? "GL_LINE_TOKEN\n" : "GL_LINE_RESET_TOKEN\n");
            n = 2;
        } else if (token == GL_POLYGON_TOKEN) {
            n = (int)buf[size - count];
            count--;
            sg_text(OUT, "GL_POLYGON_TOKEN %d\n", n);
        } else {
            sg_text(OUT, "unknown token %.9g\n", token);
            return;
        }
        for (k = 0; k < n; k++) {
            sg_floats(OUT, "  vertex", buf + (size - count), 7);
            count -= 7;
        }
    }
}

int main(int argc, char **argv)
{
    GLfloat buf[1024];
    GLint size;
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 100.0, 0.0, 100.0, 0.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glPointSize(3.0f);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    geometry(GL_RENDER);
    sg_snapshot(OUT, W, H);

    glFeedbackBuffer(1024, GL_3D_COLOR, buf);
    (void)glRenderMode(GL_FEEDBACK);
    geometry(GL_FEEDBACK);
    size = glRenderMode(GL_RENDER);
    sg_text(OUT, "lit: %d values\n", size);
    print_buffer(size, buf);

    glDisable(GL_LIGHTING);
    glShadeModel(GL_FLAT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1.0f, 0.5f, 0.25f);
    (void)glRenderMode(GL_FEEDBACK);
    geometry(GL_FEEDBACK);
    size = glRenderMode(GL_RENDER);
    sg_text(OUT, "flat, line mode: %d values\n", size);
    print_buffer(size, buf);
    sg_err(OUT, "end");
    sg_destroy_context(&c);
    return 0;
}
