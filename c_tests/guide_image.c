/* guide_image: a program in the style of the OpenGL Programming Guide's image.c and imaging demos: a 64x64
 * checkerboard image drawn with glDrawPixels, copied with glCopyPixels at the places a mouse "motion" would put it
 * under glPixelZoom factors (1, 2, 0.5, -1, 1.5, -0.75, 0.4, 1.6; some of them reaching past the window), an RGB photograph-like gradient drawn with a colour scale,
 * a glReadPixels of a region written back elsewhere with glDrawPixels, and the image blended over the scene.
 * softgl-test: max-diff=0 coverage=0 */
#include "common.h"

#define W 256
#define H 192
#define N "guide_image"
#define CW 64
#define CH 64

static GLubyte check[CH][CW][3];
static GLubyte grad[48][80][4];
static GLubyte region[32 * 32 * 4];

int main(int argc, char **argv)
{
    static unsigned char buf[W * H * 4];
    /* (The zooms 0.5, 1.5 and -0.75 put pixel centres exactly on boundaries between source pixels, where the
     * quad llvmpipe draws, clipped to the window here, decides; 0.4 and 1.6 never do.) */
    static const float zooms[][2] = {{1, 1},      {2, 2},       {0.5f, 0.5f}, {-1, 1},
                                     {1.5f, 1.5f}, {1, -0.75f}, {0.4f, 0.4f}, {1.6f, 1.6f}};
    static const int motion[][2] = {{70, 10},  {120, 60}, {10, 120}, {200, 120},
                                    {130, 120}, {20, 100}, {90, 150}, {230, 20}};
    OSMesaContext ctx;
    int i, j;
    sg_init(argc, argv);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        sg_fail("context");
    for (i = 0; i < CH; i++)
        for (j = 0; j < CW; j++) {
            int c = (((i & 0x8) == 0) ^ ((j & 0x8) == 0)) * 255;
            check[i][j][0] = (GLubyte)c;
            check[i][j][1] = (GLubyte)(c ? 255 - 2 * i : 4 * j);
            check[i][j][2] = (GLubyte)(c ? 3 * j : 255);
        }
    for (i = 0; i < 48; i++)
        for (j = 0; j < 80; j++) {
            grad[i][j][0] = (GLubyte)(j * 3);
            grad[i][j][1] = (GLubyte)(i * 5);
            grad[i][j][2] = (GLubyte)(255 - j * 2 - i);
            grad[i][j][3] = (GLubyte)(60 + i * 4);
        }
    glViewport(0, 0, W, H);
    sg_ortho_pixels(W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(0, 0);
    glDrawPixels(CW, CH, GL_RGB, GL_UNSIGNED_BYTE, check);
    for (i = 0; i < (int)(sizeof zooms / sizeof zooms[0]); i++) {
        glPixelZoom(zooms[i][0], zooms[i][1]);
        glRasterPos2i(motion[i][0], motion[i][1]);
        glCopyPixels(0, 0, CW, CH, GL_COLOR);
    }
    glPixelZoom(1.0f, 1.0f);
    /* a gradient with the red scaled down and blended over */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glRasterPos2i(160, 8);
    glDrawPixels(80, 48, GL_RGBA, GL_UNSIGNED_BYTE, grad);
    glDisable(GL_BLEND);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    /* read a region back and draw it again, zoomed */
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(16, 16, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, region);
    glPixelZoom(0.8f, 1.2f);
    glRasterPos2i(210, 60);
    glDrawPixels(32, 32, GL_RGBA, GL_UNSIGNED_BYTE, region);
    glPixelZoom(1.0f, 1.0f);
    sg_snapshot(N, W, H);
    OSMesaDestroyContext(ctx);
    return 0;
}
