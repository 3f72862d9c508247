/* osmesa_postprocess: OSMesaPostprocess's channel filters (pp_nored, pp_noblue) enabled before the first
 * OSMesaMakeCurrent run over the colour buffer at each glFinish (glReadPixels then sees them, later blending
 * starts from them); an unknown filter name does nothing; a second context without filters is untouched;
 * OSMesaColorClamp raises no error.
 * softgl-test: max-diff=0 coverage=0 */
#include "common.h"

static unsigned char buf[16 * 16 * 4], buf2[16 * 16 * 4];

static void scene(void)
{
    glClearColor(0.5f, 0.25f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.5f, 0.0f);
    glVertex2f(-1.0f, -1.0f);
    glColor3f(0.0f, 1.0f, 1.0f);
    glVertex2f(1.0f, -1.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(0.0f, 1.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    OSMesaContext a, b;
    unsigned char p[4];
    sg_init(argc, argv);
    a = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    b = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!a || !b)
        sg_fail("context");
    OSMesaPostprocess(a, "pp_nored", 1);
    OSMesaPostprocess(a, "pp_noblue", 1);
    OSMesaPostprocess(a, "pp_no_such_filter", 1);
    if (!OSMesaMakeCurrent(a, buf, GL_UNSIGNED_BYTE, 16, 16))
        sg_fail("make current");
    scene();
    glFinish();
    glReadPixels(8, 8, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    sg_text("osmesa_postprocess", "read after finish: %d %d %d %d\n", p[0], p[1], p[2], p[3]);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4f(0.25f, 0.0f, 0.25f, 0.0f);
    glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
    glReadPixels(8, 8, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    sg_text("osmesa_postprocess", "read before finish: %d %d %d %d\n", p[0], p[1], p[2], p[3]);
    glFinish();
    sg_write_image(sg_dir, "osmesa_postprocess_a", 16, 16, buf);
    OSMesaColorClamp(GL_FALSE);
    sg_err("osmesa_postprocess", "OSMesaColorClamp");
    if (!OSMesaMakeCurrent(b, buf2, GL_UNSIGNED_BYTE, 16, 16))
        sg_fail("make current b");
    scene();
    glFinish();
    sg_write_image(sg_dir, "osmesa_postprocess_b", 16, 16, buf2);
    OSMesaDestroyContext(a);
    OSMesaDestroyContext(b);
    return 0;
}
