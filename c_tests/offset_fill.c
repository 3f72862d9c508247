/* offset_fill: glPolygonOffset on filled, line-mode and point-mode polygons with 16-, 24- and 32-bit depth
 * requests (OSMesa gives 24 bits for 32), read back as depth values: the offset llvmpipe's setup adds per fragment
 * (filled, no draw-module stage), the per-vertex offset of gallium's draw module (line and point modes, and filled
 * triangles while GL_POLYGON_STIPPLE puts the draw module in charge; GL_LINE_STIPPLE does not), its clamping, negative values, and the state:
 * GL_POLYGON_OFFSET_FACTOR/UNITS, the three enables, GL_POLYGON_BIT and GL_ENABLE_BIT push/pop.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 32
#define H 32

static void depth_dump(const char *name, const char *label)
{
    static GLuint d[W * H];
    int x, y;
    glFinish();
    memset(d, 0, sizeof d);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, d);
    sg_text(name, "%s\n", label);
    for (y = 0; y < H; y += 3) {
        char line[W * 10 + 8];
        size_t len = 0;
        for (x = 0; x < W; x += 2)
            len += (size_t)snprintf(line + len, sizeof line - len, " %08x", d[y * W + x]);
        sg_text(name, "%s\n", line);
    }
}

/* A tilted, perspective triangle pair (a quad strip) whose depth varies in x and y. */
static void tilted(void)
{
    glBegin(GL_TRIANGLE_STRIP);
    glColor3f(1, 0, 0); glVertex3f(-0.9f, -0.8f, -1.3f);
    glColor3f(0, 1, 0); glVertex3f(0.85f, -0.9f, -2.6f);
    glColor3f(0, 0, 1); glVertex3f(-0.8f, 0.9f, -1.9f);
    glColor3f(1, 1, 0); glVertex3f(0.9f, 0.85f, -3.1f);
    glEnd();
}

static void run(int bits, const char *name)
{
    static const GLfloat cases[][2] = {{1, 1}, {2, 4}, {-1, -2}, {0, 100000}, {0, -100000}, {0.5f, 0}, {0, 3}, {0, 1500}, {3, -3000}};
    char label[128];
    unsigned i;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, bits, 0, 0, NULL);
    unsigned char *buf = (unsigned char *)calloc(W * H, 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        sg_fail("context");
    sg_geti(name, "GL_DEPTH_BITS", GL_DEPTH_BITS, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 4);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glPolygonOffset(cases[i][0], cases[i][1]);
        glEnable(GL_POLYGON_OFFSET_FILL);
        tilted();
        snprintf(label, sizeof label, "fill factor %g units %g", cases[i][0], cases[i][1]);
        depth_dump(name, label);
        /* With the polygon stipple enabled (all ones) the draw module offsets the vertices instead; the line
         * stipple leaves it to llvmpipe. */
        glClear(GL_DEPTH_BUFFER_BIT);
        glEnable(GL_POLYGON_STIPPLE);
        tilted();
        glDisable(GL_POLYGON_STIPPLE);
        glEnable(GL_LINE_STIPPLE);
        glTranslatef(0.3f, 0, 0);
        tilted();
        glLoadIdentity();
        glDisable(GL_LINE_STIPPLE);
        snprintf(label, sizeof label, "fill (draw module) factor %g units %g", cases[i][0], cases[i][1]);
        depth_dump(name, label);
        glDisable(GL_POLYGON_OFFSET_FILL);
        /* Line and point modes: offset only under their own enables. */
        glClear(GL_DEPTH_BUFFER_BIT);
        glEnable(GL_POLYGON_OFFSET_LINE);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        tilted();
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
        glPointSize(3);
        tilted();
        glEnable(GL_POLYGON_OFFSET_POINT);
        glDisable(GL_POLYGON_OFFSET_LINE);
        glTranslatef(0.1f, 0.05f, 0);
        tilted();
        glLoadIdentity();
        glPointSize(1);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glDisable(GL_POLYGON_OFFSET_POINT);
        snprintf(label, sizeof label, "line/point factor %g units %g", cases[i][0], cases[i][1]);
        depth_dump(name, label);
    }
    /* Hidden surfaces: an offset copy behind (positive offset) loses against the plain one under GL_LESS. */
    glDepthFunc(GL_LESS);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    tilted();
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1, -1);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.9f, -0.8f, -1.3f);
    glVertex3f(0.85f, -0.9f, -2.6f);
    glVertex3f(-0.8f, 0.9f, -1.9f);
    glEnd();
    glDisable(GL_POLYGON_OFFSET_FILL);
    snprintf(label, sizeof label, "%s_image", name);
    sg_snapshot(label, W, H);
    OSMesaDestroyContext(ctx);
    free(buf);
}

int main(int argc, char **argv)
{
    GLboolean b[3];
    sg_init(argc, argv);
    run(16, "depth16");
    run(24, "depth24");
    run(32, "depth32");

    sg_make_context(8, 8);
    sg_getf("state", "default factor", GL_POLYGON_OFFSET_FACTOR, 1);
    sg_getf("state", "default units", GL_POLYGON_OFFSET_UNITS, 1);
    glPolygonOffset(2.5f, -3.25f);
    sg_getf("state", "factor", GL_POLYGON_OFFSET_FACTOR, 1);
    sg_getf("state", "units", GL_POLYGON_OFFSET_UNITS, 1);
    sg_geti("state", "units as int", GL_POLYGON_OFFSET_UNITS, 1);
    glPushAttrib(GL_POLYGON_BIT);
    glPolygonOffset(7, 8);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPopAttrib();
    sg_getf("state", "after pop factor", GL_POLYGON_OFFSET_FACTOR, 1);
    sg_getf("state", "after pop units", GL_POLYGON_OFFSET_UNITS, 1);
    b[0] = glIsEnabled(GL_POLYGON_OFFSET_FILL);
    b[1] = glIsEnabled(GL_POLYGON_OFFSET_LINE);
    b[2] = glIsEnabled(GL_POLYGON_OFFSET_POINT);
    sg_text("state", "enables after pop: %d %d %d\n", b[0], b[1], b[2]);
    glEnable(GL_POLYGON_OFFSET_POINT);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_POLYGON_OFFSET_POINT);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1, 1);
    glPopAttrib();
    b[0] = glIsEnabled(GL_POLYGON_OFFSET_FILL);
    b[2] = glIsEnabled(GL_POLYGON_OFFSET_POINT);
    sg_text("state", "enables after enable pop: %d %d\n", b[0], b[2]);
    sg_getf("state", "factor kept by enable pop", GL_POLYGON_OFFSET_FACTOR, 1);
    sg_geti("state", "GL_POLYGON_OFFSET_POINT as get", GL_POLYGON_OFFSET_POINT, 1);
    glBegin(GL_TRIANGLES);
    glPolygonOffset(1, 1);
    glEnd();
    sg_err("state", "glPolygonOffset inside begin/end");
    return 0;
}
