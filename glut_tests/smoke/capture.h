/* A capture of one's own for the smoke programs: glReadPixels of the current window written as a PAM file
 * (rows top first) to $SMOKE_CAPTURE (with %d replaced by a counter), used to compare real freeglut under Xvfb
 * with softgl's GLUT. Part of softgl's tests (glut_tests/smoke). */
#include <stdio.h>
#include <stdlib.h>
#include <GL/gl.h>
static int smoke_counter = 0;
static void smoke_capture(int w, int h) {
    const char *pat = getenv("SMOKE_CAPTURE");
    char path[512];
    unsigned char *px;
    FILE *f;
    int y;
    if (!pat) return;
    snprintf(path, sizeof path, pat, smoke_counter++);
    px = malloc((size_t)w * h * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    f = fopen(path, "wb");
    if (!f) { free(px); return; }
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", w, h);
    for (y = h - 1; y >= 0; y--) fwrite(px + (size_t)y * w * 4, 4, w, f);
    fclose(f);
    free(px);
}
