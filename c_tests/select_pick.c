/* select_pick: picking a small perspective scene with gluPickMatrix at a grid of 8 x 6 window points (and a 3 x 3
 * and a 1 x 1 pick region), as an editor does it: glSelectBuffer, glRenderMode(GL_SELECT), glInitNames, a name
 * hierarchy with glPushName/glLoadName/glPopName (a group of two quads, a triangle, a tilted quad partly behind the
 * near plane, a line, points, an unnamed object, a culled back face), then the hit records: count, names, min and
 * max depth as Mesa scales them (z · (float)0xffffffff converted to unsigned). Also glRasterPos isn't drawn here
 * (the raster position is another module's). One image: the scene rendered, to show what is picked.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "select_pick"
#define W 64
#define H 48

static void scene(void)
{
    glLoadName(1); /* replaced by the group */
    glPushName(10);
    glColor3f(1, 0, 0);
    sg_quad(-1.5f, -1.0f, -0.5f, 0.2f, -1.0f);
    glLoadName(11);
    glColor3f(0, 1, 0);
    sg_quad(-0.9f, -0.6f, 0.3f, 0.9f, -2.5f);
    glPopName();
    glLoadName(2);
    glColor3f(0, 0, 1);
    glBegin(GL_TRIANGLES);
    glVertex3f(0.2f, -1.2f, -0.3f);
    glVertex3f(1.6f, -0.9f, -1.7f);
    glVertex3f(0.9f, 0.8f, -0.9f);
    glEnd();
    glLoadName(3);
    glColor3f(1, 1, 0);
    glBegin(GL_QUADS); /* through the near plane (the eye is at z = 4, near 1) */
    glVertex3f(-1.4f, 0.4f, 3.5f);
    glVertex3f(-0.2f, 0.4f, 3.5f);
    glVertex3f(-0.2f, 1.3f, -3.0f);
    glVertex3f(-1.4f, 1.3f, -3.0f);
    glEnd();
    glLoadName(4);
    glPushName(40);
    glColor3f(1, 0, 1);
    glBegin(GL_LINES);
    glVertex3f(-1.8f, -1.4f, 0.5f);
    glVertex3f(1.8f, 1.1f, -2.0f);
    glEnd();
    glPopName();
    glLoadName(5);
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    glVertex3f(1.2f, 1.0f, 0.0f);
    glVertex3f(1.5f, 1.2f, -1.0f);
    glEnd();
    glLoadName(6); /* a back face, culled */
    glEnable(GL_CULL_FACE);
    glBegin(GL_TRIANGLES);
    glVertex3f(0.5f, 0.5f, 0.5f);
    glVertex3f(1.5f, 1.4f, 0.5f);
    glVertex3f(1.5f, 0.5f, 0.5f);
    glEnd();
    glDisable(GL_CULL_FACE);
    glPopName();
    /* unnamed: the name stack is empty, records have no names */
    glColor3f(0, 1, 1);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex3f(0.6f, -1.4f, 1.0f);
    glVertex3f(1.7f, -1.4f, 0.8f);
    glVertex3f(0.6f, -1.0f, 1.0f);
    glVertex3f(1.7f, -1.0f, 0.6f);
    glEnd();
}

static void projection(int pick, double x, double y, double size)
{
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (pick)
        gluPickMatrix(x, y, size, size, vp);
    gluPerspective(50.0, (double)W / H, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.3, 0.2, 4.0, 0.0, 0.0, -0.5, 0.0, 1.0, 0.0);
}

static void pick(double x, double y, double size)
{
    GLuint buf[256];
    GLint hits, i, k = 0;
    memset(buf, 0xAB, sizeof buf);
    glSelectBuffer(256, buf);
    glRenderMode(GL_SELECT);
    projection(1, x, y, size);
    glInitNames();
    glPushName(0);
    scene();
    hits = glRenderMode(GL_RENDER);
    sg_text(OUT, "pick %g %g %g: %d hits", x, y, size, hits);
    for (i = 0; i < hits; i++) {
        GLuint n = buf[k], j;
        sg_text(OUT, " [%u %u %u:", n, buf[k + 1], buf[k + 2]);
        for (j = 0; j < n; j++)
            sg_text(OUT, " %u", buf[k + 3 + j]);
        sg_text(OUT, "]");
        k += 3 + n;
    }
    sg_text(OUT, " next %u\n", buf[k]);
}

int main(int argc, char **argv)
{
    int i, j;
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    projection(0, 0, 0, 0);
    glInitNames();
    scene();
    sg_snapshot(OUT, W, H);
    for (j = 0; j < 6; j++)
        for (i = 0; i < 8; i++)
            pick(4.0 + 8.0 * i, 4.0 + 8.0 * j, 5.0);
    pick(20.5, 24.5, 3.0);
    pick(40.0, 30.0, 1.0);
    pick(32.0, 24.0, 64.0);
    sg_err(OUT, "end");
    sg_destroy_context(&c);
    return 0;
}
