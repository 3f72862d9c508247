/* stipple_polygon: glPolygonStipple (GL_POLYGON_STIPPLE) anchored to window coordinates (row y mod 32 from the
 * bottom, column x mod 32, bit 7 of the first byte is column 0) on a framebuffer whose height is not a multiple of
 * 32, filled polygons only (lines and points are not stippled), the bitmap read through the unpack modes
 * (GL_UNPACK_LSB_FIRST, ALIGNMENT, ROW_LENGTH, SKIP_ROWS, SKIP_PIXELS) and written back by glGetPolygonStipple
 * through the pack modes, GL_POLYGON_STIPPLE_BIT push/pop, and the polygon offset with the stipple on (the draw
 * module then offsets the vertices).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 70
#define H 45

static GLubyte pattern[128];

static void dump(const char *label)
{
    GLubyte out[200];
    char line[600];
    size_t len = 0;
    int i;
    memset(out, 0x5A, sizeof out);
    glGetPolygonStipple(out);
    for (i = 0; i < 200; i++)
        len += (size_t)snprintf(line + len, sizeof line - len, "%02x", out[i]);
    sg_text("state", "%s: %s\n", label, line);
}

static void scene(const char *name)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(1.5f, 2.2f);
    glColor3f(0, 1, 0); glVertex2f(68.3f, 4.1f);
    glColor3f(0, 0, 1); glVertex2f(30.7f, 43.6f);
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(1, 1, 1);
    glVertex2f(50, 25); glVertex2f(69, 25); glVertex2f(69, 44); glVertex2f(50, 44);
    glEnd();
    glColor3f(1, 1, 0);
    glBegin(GL_LINES);
    glVertex2f(2.5f, 40.5f); glVertex2f(40.5f, 30.5f);
    glEnd();
    glPointSize(4);
    glBegin(GL_POINTS);
    glVertex2f(5, 20);
    glEnd();
    glPointSize(1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES);
    glColor3f(0, 1, 1);
    glVertex2f(10.5f, 10.5f); glVertex2f(25.5f, 12.5f); glVertex2f(15.5f, 30.5f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    sg_snapshot(name, W, H);
}

int main(int argc, char **argv)
{
    static GLubyte wide[8 * 40];
    int i;
    sg_init(argc, argv);
    sg_make_context(W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.1f, 0.1f, 0.1f, 1);

    dump("default");
    for (i = 0; i < 128; i++)
        pattern[i] = (GLubyte)((i * 37) ^ (i >> 2) ^ 0x5C);
    glPolygonStipple(pattern);
    dump("set");
    scene("disabled");
    glEnable(GL_POLYGON_STIPPLE);
    scene("stippled");

    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPolygonStipple(pattern);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    dump("lsb first");
    scene("lsb_first");

    for (i = 0; i < (int)sizeof wide; i++)
        wide[i] = (GLubyte)(i * 11 + (i >> 3));
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 40);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5);
    glPolygonStipple(wide);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    dump("row length 40, skips 3 and 5");
    glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    dump("packed lsb first, skip 3, alignment 1");
    glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    scene("unpack_modes");

    /* With the stipple on, the draw module offsets the filled triangles (per vertex, saturated). */
    glEnable(GL_DEPTH_TEST);
    glPolygonOffset(0, 2000);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glDepthFunc(GL_LESS);
    scene("with_offset");
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_DEPTH_TEST);

    glPushAttrib(GL_POLYGON_STIPPLE_BIT);
    glPolygonStipple(pattern);
    glPopAttrib();
    dump("after pop");
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_POLYGON_STIPPLE);
    glPopAttrib();
    sg_text("state", "enabled after pop: %d\n", glIsEnabled(GL_POLYGON_STIPPLE));
    glPolygonStipple(NULL);
    sg_err("state", "glPolygonStipple(NULL)");
    glGetPolygonStipple(NULL);
    sg_err("state", "glGetPolygonStipple(NULL)");
    glBegin(GL_TRIANGLES);
    glPolygonStipple(pattern);
    glEnd();
    sg_err("state", "glPolygonStipple inside begin/end");
    /* Compiled into a list: unpacked when compiled. */
    glNewList(1, GL_COMPILE);
    glPolygonStipple(pattern);
    glEndList();
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glCallList(1);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    dump("from a list");
    return 0;
}
