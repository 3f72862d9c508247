/* osmesa_formats: the same scene rendered into OSMESA_RGBA, OSMESA_BGRA and OSMESA_ARGB buffers
 * (GL_UNSIGNED_BYTE). (OSMESA_RGB is checked by tests/formats.rs instead: Mesa 22.3's llvmpipe renders RGB
 * buffers corrupt, in vertical stripes, even through glReadPixels; see CONFORMANCE.md.)
 * Each user buffer is converted to RGBA for the image, and glReadPixels
 * (GL_RGBA) of each context is saved too: it must not depend on the buffer format. The scene has translucent vertex
 * alphas and a clear alpha of 0.6 so that the alpha channel position is visible. OSMesaGetColorBuffer's format and
 * OSMesaGetIntegerv(OSMESA_FORMAT) are printed.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 48
#define H 40

static void scene(void)
{
    glViewport(0, 0, W, H);
    sg_ortho_pixels(W, H);
    glClearColor(0.1f, 0.35f, 0.7f, 0.6f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.0f, 0.0f, 1.0f);
    glVertex2f(2.13f, 3.29f);
    glColor4f(0.0f, 1.0f, 0.0f, 0.5f);
    glVertex2f(45.71f, 8.37f);
    glColor4f(1.0f, 1.0f, 0.0f, 0.0f);
    glVertex2f(13.43f, 37.61f);
    glEnd();
    glBegin(GL_QUADS);
    glColor4f(1.0f, 1.0f, 1.0f, 0.25f);
    glVertex2f(30.17f, 22.33f);
    glVertex2f(46.29f, 23.41f);
    glVertex2f(45.83f, 38.19f);
    glVertex2f(29.61f, 37.07f);
    glEnd();
    glFinish();
}

int main(int argc, char **argv)
{
    static const GLenum formats[3] = {OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB};
    static const char *names[3] = {"rgba", "bgra", "argb"};
    static unsigned char buf[W * H * 4];
    static unsigned char img[W * H * 4];
    int f, i;

    sg_init(argc, argv);
    for (f = 0; f < 3; f++) {
        char n[64];
        GLint w = -1, h = -1, fmt = -1, ifmt = -1;
        void *p = NULL;
        OSMesaContext ctx = OSMesaCreateContextExt(formats[f], 16, 0, 0, NULL);
        if (!ctx)
            sg_fail("OSMesaCreateContextExt");
        memset(buf, 0x33, sizeof buf);
        if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
            sg_fail("OSMesaMakeCurrent");
        scene();
        OSMesaGetColorBuffer(ctx, &w, &h, &fmt, &p);
        OSMesaGetIntegerv(OSMESA_FORMAT, &ifmt);
        sg_text("formats", "%s: OSMesaGetColorBuffer %dx%d format 0x%04x user buffer %s; OSMESA_FORMAT 0x%04x\n",
                names[f], w, h, (unsigned)fmt, p == (void *)buf ? "yes" : "no", (unsigned)ifmt);
        for (i = 0; i < W * H; i++) {
            const unsigned char *s = buf + 4 * i;
            unsigned char *d = img + 4 * i;
            switch (formats[f]) {
            case OSMESA_RGBA: d[0] = s[0]; d[1] = s[1]; d[2] = s[2]; d[3] = s[3]; break;
            case OSMESA_BGRA: d[0] = s[2]; d[1] = s[1]; d[2] = s[0]; d[3] = s[3]; break;
            case OSMESA_ARGB: d[0] = s[1]; d[1] = s[2]; d[2] = s[3]; d[3] = s[0]; break;
            }
        }
        snprintf(n, sizeof n, "buffer_%s", names[f]);
        sg_write_image_ex(n, W, H, img, 0, 0);
        snprintf(n, sizeof n, "readpixels_%s", names[f]);
        sg_snapshot(n, W, H);
        OSMesaDestroyContext(ctx);
    }
    return 0;
}
