/* two_contexts: two contexts of different sizes in one thread, switched back and forth with OSMesaMakeCurrent. Each
 * keeps its own state (clear colour, matrices, viewport, shade model, depth test) and its own buffer: drawing in one
 * never shows in the other. OSMesaGetCurrentContext is checked after each switch; the images are the user buffers
 * after glFinish, and glReadPixels of each.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define AW 64
#define AH 48
#define BW 40
#define BH 56

static unsigned char abuf[AW * AH * 4];
static unsigned char bbuf[BW * BH * 4];

static void which(OSMesaContext a, OSMesaContext b, const char *label)
{
    OSMesaContext c = OSMesaGetCurrentContext();
    sg_text("contexts", "%s: current is %s\n", label, c == a ? "A" : (c == b ? "B" : (c ? "other" : "NULL")));
}

static void state(const char *label)
{
    char l[128];
    snprintf(l, sizeof l, "%s GL_COLOR_CLEAR_VALUE", label);
    sg_getf("contexts", l, GL_COLOR_CLEAR_VALUE, 4);
    snprintf(l, sizeof l, "%s GL_VIEWPORT", label);
    sg_geti("contexts", l, GL_VIEWPORT, 4);
    snprintf(l, sizeof l, "%s GL_PROJECTION_MATRIX", label);
    sg_getf("contexts", l, GL_PROJECTION_MATRIX, 16);
    snprintf(l, sizeof l, "%s GL_SHADE_MODEL", label);
    sg_geti("contexts", l, GL_SHADE_MODEL, 1);
    sg_text("contexts", "%s GL_DEPTH_TEST enabled %d\n", label, (int)glIsEnabled(GL_DEPTH_TEST));
}

int main(int argc, char **argv)
{
    OSMesaContext a, b;

    sg_init(argc, argv);
    a = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    b = OSMesaCreateContext(OSMESA_RGBA, NULL);
    if (!a || !b)
        sg_fail("context creation");
    which(a, b, "before any OSMesaMakeCurrent");

    /* A: blue clear, smooth, ortho 0..AW */
    if (!OSMesaMakeCurrent(a, abuf, GL_UNSIGNED_BYTE, AW, AH))
        sg_fail("make current A");
    which(a, b, "after making A current");
    glClearColor(0.0f, 0.0f, 0.5f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, AW, 0, AH, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(3.13f, 4.29f);
    glColor3f(0, 1, 0);
    glVertex2f(40.71f, 6.37f);
    glColor3f(1, 1, 1);
    glVertex2f(12.43f, 44.61f);
    glEnd();

    /* B: dark red clear, flat, depth test, different projection */
    if (!OSMesaMakeCurrent(b, bbuf, GL_UNSIGNED_BYTE, BW, BH))
        sg_fail("make current B");
    which(a, b, "after making B current");
    state("B fresh");
    glClearColor(0.4f, 0.0f, 0.0f, 1.0f);
    glShadeModel(GL_FLAT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(0, 1, 1);
    glVertex3f(-0.87f, -0.71f, 0.3f);
    glColor3f(1, 0, 1);
    glVertex3f(0.79f, -0.83f, 0.3f);
    glColor3f(1, 1, 0);
    glVertex3f(0.13f, 0.91f, 0.3f);
    glEnd();

    /* back to A: its state is as it was left, and it continues drawing into its own buffer */
    if (!OSMesaMakeCurrent(a, abuf, GL_UNSIGNED_BYTE, AW, AH))
        sg_fail("make current A again");
    which(a, b, "after switching back to A");
    state("A");
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0);
    glVertex2f(33.17f, 24.83f);
    glColor3f(0, 1, 1);
    glVertex2f(61.29f, 27.41f);
    glColor3f(1, 0, 1);
    glVertex2f(50.67f, 45.19f);
    glEnd();
    glFinish();
    sg_write_image_ex("a_buffer", AW, AH, abuf, 0, 0);
    sg_snapshot("a_readpixels", AW, AH);

    /* B again: a triangle behind the first (depth test still on in B) */
    if (!OSMesaMakeCurrent(b, bbuf, GL_UNSIGNED_BYTE, BW, BH))
        sg_fail("make current B again");
    which(a, b, "after switching back to B");
    state("B");
    glBegin(GL_TRIANGLES);
    glColor3f(0, 0, 1);
    glVertex3f(-0.41f, 0.97f, -0.5f);
    glColor3f(0, 1, 0);
    glVertex3f(-0.93f, -0.13f, -0.5f);
    glColor3f(1, 1, 1);
    glVertex3f(0.89f, 0.27f, -0.5f);
    glEnd();
    glFinish();
    sg_write_image_ex("b_buffer", BW, BH, bbuf, 0, 0);
    sg_snapshot("b_readpixels", BW, BH);

    /* Destroying B leaves A intact. */
    OSMesaDestroyContext(b);
    if (!OSMesaMakeCurrent(a, abuf, GL_UNSIGNED_BYTE, AW, AH))
        sg_fail("make current A after destroying B");
    which(a, NULL, "after destroying B");
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.5f, 0);
    glVertex2f(10.37f, 30.11f);
    glVertex2f(55.13f, 3.29f);
    glVertex2f(60.71f, 40.83f);
    glEnd();
    glFinish();
    sg_write_image_ex("a_after_destroying_b", AW, AH, abuf, 0, 0);
    OSMesaDestroyContext(a);
    return 0;
}
