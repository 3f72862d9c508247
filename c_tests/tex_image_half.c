/* tex_image_half: GL_HALF_FLOAT client data (ARB_half_float_pixel, which Mesa 22 takes for glTexImage,
 * glTexSubImage and glGetTexImage): halves covering [−2, 2], ties of the 8-bit rounding, subnormals, infinities
 * and NaN into 8-bit, packed, 16-bit, 10-bit and depth internal formats, with the client formats of one to four
 * components (BGRA too), swapped bytes, 1D and 3D images, sub-images; read back as halves, bytes and floats;
 * and a texture of halves drawn. Text and one image.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "tex_image_util.h"

#ifndef GL_HALF_FLOAT
#define GL_HALF_FLOAT 0x140B
#endif

#define OUT "tex_image_half"

static GLushort halves[256];

static void dump(const char *label, GLenum target, GLenum format, GLenum type, int bytes)
{
    unsigned char out[1024];
    memset(out, 0xcd, sizeof out);
    glGetTexImage(target, 0, format, type, out);
    tx_bytes(OUT, label, out, bytes);
    sg_err(OUT, "  get error");
}

int main(int argc, char **argv)
{
    static const GLenum internals[] = {GL_RGBA8, GL_RGB5, GL_RGBA4, GL_RGB10_A2, GL_RGBA16, GL_LUMINANCE16,
                                       GL_LUMINANCE8_ALPHA8, GL_ALPHA, GL_INTENSITY, GL_RGB};
    static const GLenum sources[] = {GL_RGBA, GL_BGRA, GL_RGB, GL_BGR, GL_LUMINANCE_ALPHA, GL_LUMINANCE, GL_RED,
                                     GL_ALPHA};
    static const GLenum depths[] = {GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32};
    static const GLushort special[] = {0x0000, 0x8000, 0x0001, 0x03ff, 0x0400, 0x3c00, 0xbc00, 0x3800, 0x3801,
                                       0x37ff, 0x1c04, 0x1c08, 0x7c00, 0xfc00, 0x7e00, 0x3bff, 0x4000, 0x3555,
                                       0x2e66, 0x3a00};
    unsigned i, j;
    char l[128];
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(32, 16);
    /* A ramp over [−0.25, 1.25] between the special values. */
    for (i = 0; i < 256; i++)
        halves[i] = (GLushort)(0x3400 + i * 37);
    for (i = 0; i < sizeof special / sizeof special[0]; i++)
        halves[i * 7 % 256] = special[i];
    for (i = 0; i < 256; i += 5)
        halves[i] ^= 0x8000;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (i = 0; i < sizeof internals / sizeof internals[0]; i++)
        for (j = 0; j < sizeof sources / sizeof sources[0]; j++) {
            snprintf(l, sizeof l, "int %#x src %#x", internals[i], sources[j]);
            glTexImage2D(GL_TEXTURE_2D, 0, (GLint)internals[i], 4, 4, 0, sources[j], GL_HALF_FLOAT, halves + j * 7);
            sg_err(OUT, l);
            tx_level(OUT, "  level", GL_TEXTURE_2D, 0);
            dump("  rgba half", GL_TEXTURE_2D, GL_RGBA, GL_HALF_FLOAT, 16 * 8);
            if (j == 0) {
                dump("  rgba ub", GL_TEXTURE_2D, GL_RGBA, GL_UNSIGNED_BYTE, 16 * 4);
                dump("  la half", GL_TEXTURE_2D, GL_LUMINANCE_ALPHA, GL_HALF_FLOAT, 16 * 4);
                dump("  bgr half", GL_TEXTURE_2D, GL_BGR, GL_HALF_FLOAT, 16 * 6);
            }
        }
    /* Depth textures from halves, read back as halves and as floats. */
    for (i = 0; i < sizeof depths / sizeof depths[0]; i++) {
        snprintf(l, sizeof l, "depth %#x", depths[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)depths[i], 8, 4, 0, GL_DEPTH_COMPONENT, GL_HALF_FLOAT, halves);
        sg_err(OUT, l);
        dump("  depth half", GL_TEXTURE_2D, GL_DEPTH_COMPONENT, GL_HALF_FLOAT, 32 * 2);
        dump("  depth float", GL_TEXTURE_2D, GL_DEPTH_COMPONENT, GL_FLOAT, 32 * 4);
    }
    /* Sub-images of halves, with swapped bytes on the way in and out. */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 3, GL_RGBA, GL_HALF_FLOAT, halves + 40);
    sg_err(OUT, "sub image");
    dump("  rgba half", GL_TEXTURE_2D, GL_RGBA, GL_HALF_FLOAT, 16 * 8);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 3, 1, GL_RGB, GL_HALF_FLOAT, halves + 80);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    sg_err(OUT, "swapped sub image");
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
    dump("  rgba half swapped", GL_TEXTURE_2D, GL_RGBA, GL_HALF_FLOAT, 16 * 8);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
    dump("  rgba float", GL_TEXTURE_2D, GL_RGBA, GL_FLOAT, 16 * 16);
    /* 1D and 3D images. */
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 8, 0, GL_RGBA, GL_HALF_FLOAT, halves + 100);
    sg_err(OUT, "1d");
    dump("  1d rgba ub", GL_TEXTURE_1D, GL_RGBA, GL_UNSIGNED_BYTE, 8 * 4);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB5_A1, 2, 2, 2, 0, GL_BGRA, GL_HALF_FLOAT, halves + 130);
    sg_err(OUT, "3d");
    dump("  3d rgba half", GL_TEXTURE_3D, GL_RGBA, GL_HALF_FLOAT, 8 * 8);
    glTexSubImage3D(GL_TEXTURE_3D, 0, 1, 0, 1, 1, 2, 1, GL_LUMINANCE, GL_HALF_FLOAT, halves + 9);
    sg_err(OUT, "3d sub image");
    dump("  3d rgba half", GL_TEXTURE_3D, GL_RGBA, GL_HALF_FLOAT, 8 * 8);
    /* Errors: a packed format with halves, and the colour index / stencil formats. */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_COLOR_INDEX, GL_HALF_FLOAT, halves);
    sg_err(OUT, "color index");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_STENCIL_INDEX, GL_HALF_FLOAT, halves);
    sg_err(OUT, "stencil index");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_HALF_FLOAT + 1, halves);
    sg_err(OUT, "bad type");
    /* Drawn: an RGBA8 texture of halves, magnified with GL_LINEAR. */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_HALF_FLOAT, halves + 20);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    sg_ortho_pixels(32, 16);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(0, 0);
    glTexCoord2f(1, 0); glVertex2f(32, 0);
    glTexCoord2f(1, 1); glVertex2f(32, 16);
    glTexCoord2f(0, 1); glVertex2f(0, 16);
    glEnd();
    sg_snapshot("drawn", 32, 16);
    sg_err(OUT, "end");
    sg_destroy_context(&c);
    return 0;
}
