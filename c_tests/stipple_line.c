/* stipple_line: glLineStipple (GL_LINE_STIPPLE) as gallium's draw module cuts lines: independent lines (counter
 * reset at each), a strip and a loop (counter carried across segments, the loop's closing segment too), factors 1,
 * 3 and 256 (and clamping of 0 and 1000), slopes in every octant, smooth colours, wide lines, a polygon in
 * GL_LINE mode (counter carried around its boundary), quads in GL_LINE mode, a long strip of 1500 segments (set up
 * as llvmpipe would in one run, whatever the thread count), and GL_LINE_STIPPLE_PATTERN/REPEAT with GL_LINE_BIT
 * push/pop.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#define W 64
#define H 64

static void scene(const char *name)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINES);
    glColor3f(1, 0, 0); glVertex2f(2.3f, 3.7f);
    glColor3f(0, 1, 0); glVertex2f(61.1f, 9.2f);
    glColor3f(0, 0, 1); glVertex2f(4.6f, 6.1f);
    glColor3f(1, 1, 0); glVertex2f(13.2f, 60.7f);
    glColor3f(1, 0, 1); glVertex2f(60.4f, 61.3f);
    glColor3f(0, 1, 1); glVertex2f(20.2f, 22.9f);
    glColor3f(1, 1, 1); glVertex2f(58.5f, 30.5f);
    glColor3f(1, 0.5f, 0); glVertex2f(58.5f, 55.5f);
    glEnd();
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 7; i++) {
        glColor3f((GLfloat)i / 6.0f, 1.0f - (GLfloat)i / 6.0f, 0.5f);
        glVertex2f(18.0f + 5.3f * (GLfloat)i, 14.0f + (i & 1 ? 7.1f : 0.4f));
    }
    glEnd();
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 1, 1);
    glVertex2f(30.2f, 30.3f);
    glVertex2f(50.7f, 34.1f);
    glVertex2f(44.3f, 50.2f);
    glEnd();
    sg_snapshot(name, W, H);
}

int main(int argc, char **argv)
{
    int i;
    sg_init(argc, argv);
    sg_make_context(W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0, 0, 0, 1);

    sg_geti("state", "default pattern", GL_LINE_STIPPLE_PATTERN, 1);
    sg_geti("state", "default repeat", GL_LINE_STIPPLE_REPEAT, 1);
    sg_text("state", "default enabled %d\n", glIsEnabled(GL_LINE_STIPPLE));

    glEnable(GL_LINE_STIPPLE);
    glLineStipple(1, 0x0F0F);
    scene("f1_0f0f");
    glLineStipple(3, 0x3A5C);
    scene("f3_3a5c");
    glLineStipple(0, 0xAAAA);
    sg_geti("state", "repeat 0 clamps to", GL_LINE_STIPPLE_REPEAT, 1);
    scene("f0_aaaa");
    glLineStipple(1000, 0x00FF);
    sg_geti("state", "repeat 1000 clamps to", GL_LINE_STIPPLE_REPEAT, 1);
    scene("f1000_00ff");
    glLineStipple(2, 0x1C47);
    glLineWidth(3);
    scene("wide_f2");
    glLineWidth(1);

    /* Polygons and quads in GL_LINE mode. */
    glLineStipple(1, 0x33CF);
    glClear(GL_COLOR_BUFFER_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_POLYGON);
    glColor3f(1, 1, 0);
    for (i = 0; i < 7; i++)
        glVertex2f(32.0f + 26.0f * (GLfloat)cos(i * 0.897), 32.0f + 26.0f * (GLfloat)sin(i * 0.897));
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(0, 1, 1);
    glVertex2f(20.2f, 20.3f); glVertex2f(40.6f, 21.1f); glVertex2f(41.2f, 40.8f); glVertex2f(19.9f, 39.7f);
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 1);
    glVertex2f(5.1f, 5.2f); glVertex2f(15.3f, 6.4f); glVertex2f(9.7f, 14.9f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    sg_snapshot("polygon_lines", W, H);

    /* A long strip: 1500 short segments, more than the setup's parallel chunks. */
    glLineStipple(2, 0x6DB7);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 1500; i++) {
        GLfloat t = (GLfloat)i / 1500.0f;
        glColor3f(t, 1.0f - t, 0.5f);
        glVertex2f(32.0f + 29.0f * t * (GLfloat)cos(t * 40.0), 32.0f + 29.0f * t * (GLfloat)sin(t * 40.0));
    }
    glEnd();
    sg_snapshot("long_strip", W, H);

    glLineStipple(5, 0x1234);
    glPushAttrib(GL_LINE_BIT);
    glLineStipple(7, 0x4321);
    glDisable(GL_LINE_STIPPLE);
    glPopAttrib();
    sg_geti("state", "after pop pattern", GL_LINE_STIPPLE_PATTERN, 1);
    sg_geti("state", "after pop repeat", GL_LINE_STIPPLE_REPEAT, 1);
    sg_text("state", "after pop enabled %d\n", glIsEnabled(GL_LINE_STIPPLE));
    glBegin(GL_LINES);
    glLineStipple(1, 1);
    glEnd();
    sg_err("state", "glLineStipple inside begin/end");
    return 0;
}
