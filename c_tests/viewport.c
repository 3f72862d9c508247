/* viewport: glViewport sub-rectangles, viewports that hang off each side of the buffer or are larger than it
 * (clipping is to the viewport's NDC cube, then pixels outside the buffer are dropped), a 0x0 viewport (nothing
 * drawn), several viewports into one image, and the GL_VIEWPORT state including Mesa's clamping of x/y to
 * [-32768, 32767] and of the size to GL_MAX_VIEWPORT_DIMS.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 96
#define H 80

static void scene(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-0.93f, -0.87f);
    glColor3f(0, 1, 0);
    glVertex2f(0.97f, -0.61f);
    glColor3f(0, 0, 1);
    glVertex2f(-0.29f, 0.95f);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 1, 1);
    glVertex2f(-0.97f, -0.97f);
    glVertex2f(0.97f, -0.97f);
    glVertex2f(0.97f, 0.97f);
    glVertex2f(-0.97f, 0.97f);
    glEnd();
}

static void vp(const char *name, int x, int y, int w, int h)
{
    glViewport(0, 0, W, H);
    glClear(GL_COLOR_BUFFER_BIT);
    glViewport(x, y, w, h);
    scene();
    sg_snapshot(name, W, H);
}

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    sg_make_context(W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);

    vp("full", 0, 0, W, H);
    vp("inner", 13, 7, 41, 57);
    vp("off_left_bottom", -37, -21, 90, 70);
    vp("off_right_top", 40, 30, 90, 70);
    vp("larger_than_buffer", -50, -40, 200, 170);
    vp("zero_size", 10, 10, 0, 0);

    /* four viewports into one image */
    glViewport(0, 0, W, H);
    glClear(GL_COLOR_BUFFER_BIT);
    glViewport(0, 0, 48, 40);
    scene();
    glViewport(48, 0, 48, 40);
    glShadeModel(GL_FLAT);
    scene();
    glShadeModel(GL_SMOOTH);
    glViewport(0, 40, 30, 40);
    scene();
    glViewport(50, 45, 46, 35);
    glMatrixMode(GL_MODELVIEW);
    glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
    scene();
    glLoadIdentity();
    sg_snapshot("four", W, H);

    glViewport(100000, -100000, 8, 8);
    sg_geti("viewport", "glViewport(100000, -100000, 8, 8)", GL_VIEWPORT, 4);
    glViewport(-5, 3, 20000, 30000);
    sg_geti("viewport", "glViewport(-5, 3, 20000, 30000)", GL_VIEWPORT, 4);
    sg_err("viewport", "glGetError");
    return 0;
}
