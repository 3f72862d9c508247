/* tex_image_util.h: helpers of the tex_image_* and tex_object_* programs: dumps of glGetTexImage bytes and of
 * level parameters into the text output. */
#ifndef SOFTGL_TEX_IMAGE_UTIL_H
#define SOFTGL_TEX_IMAGE_UTIL_H

#include "common.h"

/* Prints `n` bytes in hex: "LABEL: 00 01 ...". */
static SG_UNUSED void tx_bytes(const char *name, const char *label, const unsigned char *b, int n)
{
    char line[8192];
    size_t len = (size_t)snprintf(line, sizeof line, "%s:", label);
    int i;
    for (i = 0; i < n && len < sizeof line - 8; i++)
        len += (size_t)snprintf(line + len, sizeof line - len, " %02x", b[i]);
    sg_text(name, "%s\n", line);
}

/* Prints `n` floats as their bit patterns (exact): "LABEL: 3f800000 ...". */
static SG_UNUSED void tx_floatbits(const char *name, const char *label, const float *f, int n)
{
    char line[8192];
    size_t len = (size_t)snprintf(line, sizeof line, "%s:", label);
    int i;
    for (i = 0; i < n && len < sizeof line - 12; i++) {
        unsigned int u;
        memcpy(&u, &f[i], 4);
        len += (size_t)snprintf(line + len, sizeof line - len, " %08x", u);
    }
    sg_text(name, "%s\n", line);
}

/* Prints the level parameters of `target` level `level`: width height depth border internal r g b a l i d. */
static SG_UNUSED void tx_level(const char *name, const char *label, GLenum target, GLint level)
{
    static const GLenum q[] = {GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, 0x8071 /* GL_TEXTURE_DEPTH */,
                               GL_TEXTURE_BORDER, GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_RED_SIZE,
                               GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE, GL_TEXTURE_ALPHA_SIZE,
                               GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE, 0x884A /* DEPTH_SIZE */};
    GLint v[12];
    int i;
    for (i = 0; i < 12; i++) {
        v[i] = -777;
        glGetTexLevelParameteriv(target, level, q[i], &v[i]);
    }
    sg_ints(name, label, v, 12);
    sg_err(name, "  level query error");
}

#endif
