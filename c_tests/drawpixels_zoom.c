/* drawpixels_zoom: glPixelZoom (GL 1.5 §3.6.5) with glDrawPixels: whole, negative, fractional and mixed factors,
 * at whole and fractional raster positions, images cut by the window edges, and the zoom state.
 * softgl-test: max-diff=0 coverage=0 */
#include "common.h"

#define W 160
#define H 120
#define N "drawpixels_zoom"

static unsigned char img[7 * 5 * 4];

int main(int argc, char **argv)
{
    static unsigned char buf[W * H * 4];
    static const float zooms[][2] = {{1, 1},     {2, 2},      {3, 1},     {-1, 1},    {1, -1},
                                     {-2, -3},   {0.5f, 0.5f}, {1.5f, 0.75f}, {0.3f, 2.2f}, {-0.5f, 1.25f},
                                     {2.5f, -1.5f}, {0.75f, 0.75f}};
    OSMesaContext ctx;
    unsigned i;
    GLfloat z[2];
    sg_init(argc, argv);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        sg_fail("context");
    for (i = 0; i < sizeof img; i++)
        img[i] = (unsigned char)(i % 4 == 3 ? 255 : (i * 47 + 31) % 256);
    sg_ortho_pixels(W, H);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (i = 0; i < sizeof zooms / sizeof zooms[0]; i++) {
        float x = 20.0f + 35.0f * (float)(i % 4) + (i % 3 ? 0.4f : 0.0f);
        float y = 20.0f + 36.0f * (float)(i / 4) + (i % 2 ? 0.6f : 0.0f);
        glPixelZoom(zooms[i][0], zooms[i][1]);
        glRasterPos2f(x, y);
        glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
    glGetFloatv(GL_ZOOM_X, z);
    glGetFloatv(GL_ZOOM_Y, z + 1);
    sg_floats(N, "zoom", z, 2);
    /* cut by the edges */
    glPixelZoom(4.0f, 4.0f);
    glRasterPos2i(W - 10, H - 10);
    glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(-4.0f, 3.0f);
    glRasterPos2i(8, 2);
    glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, img);
    sg_snapshot(N, W, H);
    OSMesaDestroyContext(ctx);
    return 0;
}
