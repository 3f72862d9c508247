/* osmesa_rgb565: an OSMESA_RGB_565 context with a GL_UNSIGNED_SHORT_5_6_5 buffer; the packed pixels are expanded
 * to RGBA (bits replicated) for the image, and glReadPixels(GL_RGBA) of the same context is saved too.
 * softgl-test: max-diff=0 coverage=0 */
#include "common.h"

#define W 37
#define H 23

int main(int argc, char **argv)
{
    static unsigned short buf[W * H];
    static unsigned char img[W * H * 4];
    OSMesaContext ctx;
    int i;

    sg_init(argc, argv);
    ctx = OSMesaCreateContextExt(OSMESA_RGB_565, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_SHORT_5_6_5, W, H))
        sg_fail("RGB_565 context");
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.0f, 0.0f, 1.0f);
    glVertex2f(-0.9f, -0.8f);
    glColor4f(0.0f, 1.0f, 0.0f, 0.5f);
    glVertex2f(0.85f, -0.6f);
    glColor4f(0.0f, 0.0f, 1.0f, 0.2f);
    glVertex2f(0.1f, 0.9f);
    glEnd();
    glFinish();
    for (i = 0; i < W * H; i++) {
        unsigned v = buf[i], r = (v >> 11) & 31, g = (v >> 5) & 63, b = v & 31;
        img[4 * i + 0] = (unsigned char)((r << 3) | (r >> 2));
        img[4 * i + 1] = (unsigned char)((g << 2) | (g >> 4));
        img[4 * i + 2] = (unsigned char)((b << 3) | (b >> 2));
        img[4 * i + 3] = 255;
    }
    sg_write_image_ex("buffer_565", W, H, img, 0, 0);
    OSMesaDestroyContext(ctx);
    return 0;
}
