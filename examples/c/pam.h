/* pam.h: writes an OSMesa buffer (RGBA bytes, row 0 at the bottom: OSMESA_Y_UP) to a binary PAM file, top row
 * first. Shared by the example programs in examples/c/. Returns 0 on success, -1 if the file cannot be written. */
#ifndef SOFTGL_EXAMPLES_PAM_H
#define SOFTGL_EXAMPLES_PAM_H

#include <stdio.h>

static int write_pam(const char *path, const unsigned char *rgba, int w, int h)
{
    FILE *f = fopen(path, "wb");
    int y;
    if (!f) {
        perror(path);
        return -1;
    }
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", w, h);
    for (y = h - 1; y >= 0; y--)
        fwrite(rgba + (size_t)y * (size_t)w * 4, 1, (size_t)w * 4, f);
    fclose(f);
    return 0;
}

#endif
