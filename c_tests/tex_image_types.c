/* tex_image_types: every client type of glTexImage (BYTE ... FLOAT and the twelve packed types of GL 1.2 with
 * RGB/RGBA/BGRA) into GL_RGBA8, GL_RGB5 and the unsized GL_RGB / GL_RGBA (which choose packed formats for packed
 * types), BGR/BGRA and RED/GREEN/BLUE/ALPHA/LUMINANCE sources, the unpack state (alignment, row length, skip
 * pixels and rows, swap bytes; image height and skip images for 3D), the pack state and every type for
 * glGetTexImage, and depth textures of 16, 24 and 32 bits read back in every type. Text only.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "tex_image_util.h"

#define OUT "tex_image_types"

static unsigned char src[4096];

static void dump(const char *label, GLenum target, GLenum format, GLenum type, int bytes)
{
    unsigned char out[2048];
    memset(out, 0xcd, sizeof out);
    glGetTexImage(target, 0, format, type, out);
    tx_bytes(OUT, label, out, bytes);
    sg_err(OUT, "  get error");
}

int main(int argc, char **argv)
{
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT,
                                   GL_FLOAT};
    static const GLenum packed3[] = {GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_SHORT_5_6_5,
                                     GL_UNSIGNED_SHORT_5_6_5_REV};
    static const GLenum packed4[] = {GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_4_4_4_4_REV,
                                     GL_UNSIGNED_SHORT_5_5_5_1, GL_UNSIGNED_SHORT_1_5_5_5_REV,
                                     GL_UNSIGNED_INT_8_8_8_8, GL_UNSIGNED_INT_8_8_8_8_REV,
                                     GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV};
    static const GLenum internals[] = {GL_RGBA8, GL_RGB5, GL_RGB, GL_RGBA, GL_LUMINANCE_ALPHA};
    static const GLenum sources[] = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_RGB,
                                     GL_BGR, GL_RGBA, GL_BGRA};
    static const GLenum outs[] = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_RGB,
                                  GL_BGR, GL_RGBA, GL_BGRA};
    sg_context c;
    unsigned i, j, k;
    char l[128];
    sg_init(argc, argv);
    c = sg_make_context(8, 8);
    for (i = 0; i < sizeof src; i++)
        src[i] = (unsigned char)(i * 151 + 7 + (i >> 3));
    /* Floats in the source for the FLOAT type: a ramp with values out of [0, 1] too. */
    for (i = 0; i < 64; i++) {
        float f = (float)i / 50.0f - 0.1f;
        memcpy(src + 2048 + 4 * i, &f, 4);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (k = 0; k < sizeof internals / sizeof internals[0]; k++) {
        for (i = 0; i < sizeof types / sizeof types[0]; i++) {
            for (j = 0; j < sizeof sources / sizeof sources[0]; j += 3) {
                const unsigned char *p = types[i] == GL_FLOAT ? src + 2048 : src;
                snprintf(l, sizeof l, "int %#x type %#x src %#x", internals[k], types[i], sources[j]);
                glTexImage2D(GL_TEXTURE_2D, 0, (GLint)internals[k], 3, 2, 0, sources[j], types[i], p);
                sg_err(OUT, l);
                dump("  rgba ub", GL_TEXTURE_2D, GL_RGBA, GL_UNSIGNED_BYTE, 24);
            }
        }
        for (i = 0; i < 4; i++) {
            snprintf(l, sizeof l, "int %#x packed %#x rgb", internals[k], packed3[i]);
            glTexImage2D(GL_TEXTURE_2D, 0, (GLint)internals[k], 3, 2, 0, GL_RGB, packed3[i], src);
            sg_err(OUT, l);
            tx_level(OUT, "  level", GL_TEXTURE_2D, 0);
            dump("  rgba ub", GL_TEXTURE_2D, GL_RGBA, GL_UNSIGNED_BYTE, 24);
            dump("  rgba us", GL_TEXTURE_2D, GL_RGBA, GL_UNSIGNED_SHORT, 48);
            dump("  same", GL_TEXTURE_2D, GL_RGB, packed3[i], 12);
        }
        for (i = 0; i < 8; i++) {
            for (j = 0; j < 2; j++) {
                GLenum f = j ? GL_BGRA : GL_RGBA;
                snprintf(l, sizeof l, "int %#x packed %#x %s", internals[k], packed4[i], j ? "bgra" : "rgba");
                glTexImage2D(GL_TEXTURE_2D, 0, (GLint)internals[k], 3, 2, 0, f, packed4[i], src);
                sg_err(OUT, l);
                tx_level(OUT, "  level", GL_TEXTURE_2D, 0);
                dump("  rgba ub", GL_TEXTURE_2D, GL_RGBA, GL_UNSIGNED_BYTE, 24);
                dump("  rgba f", GL_TEXTURE_2D, GL_RGBA, GL_FLOAT, 96);
                dump("  same", GL_TEXTURE_2D, f, packed4[i], 24);
            }
        }
        /* Every readback format and type of this internal format's image. */
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)internals[k], 3, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, src + 100);
        for (i = 0; i < sizeof outs / sizeof outs[0]; i++)
            for (j = 0; j < sizeof types / sizeof types[0]; j++) {
                snprintf(l, sizeof l, "int %#x out %#x %#x", internals[k], outs[i], types[j]);
                dump(l, GL_TEXTURE_2D, outs[i], types[j], 96);
            }
        for (i = 0; i < 4; i++) {
            snprintf(l, sizeof l, "int %#x out packed %#x", internals[k], packed3[i]);
            dump(l, GL_TEXTURE_2D, GL_RGB, packed3[i], 12);
        }
        for (i = 0; i < 8; i++) {
            snprintf(l, sizeof l, "int %#x out packed %#x bgra", internals[k], packed4[i]);
            dump(l, GL_TEXTURE_2D, GL_BGRA, packed4[i], 24);
        }
    }

    /* Unpack state: alignment, row length, skips, swap bytes. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 3, 3, 0, GL_RGB, GL_UNSIGNED_BYTE, src);
    dump("align 8", GL_TEXTURE_2D, GL_RGB, GL_UNSIGNED_BYTE, 27);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 5);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 3, 3, 0, GL_RGB, GL_UNSIGNED_BYTE, src);
    dump("row length 5 skip 1 2", GL_TEXTURE_2D, GL_RGB, GL_UNSIGNED_BYTE, 27);
    /* Swapped bytes without skips (Mesa swaps the rows from the start of the buffer, ignoring the skips, then
     * reads the skipped-to rows: unswapped or uninitialised bytes; softgl follows the spec there). */
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16, 2, 2, 0, GL_RGBA, GL_UNSIGNED_SHORT, src);
    dump("swap us", GL_TEXTURE_2D, GL_RGBA, GL_UNSIGNED_SHORT, 32);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, src);
    dump("swap 8888", GL_TEXTURE_2D, GL_RGBA, GL_UNSIGNED_BYTE, 16);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, src);
    dump("swap 565", GL_TEXTURE_2D, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 8);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    /* 3D: image height and skip images. */
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 3);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, src);
    sg_err(OUT, "3d");
    tx_level(OUT, "3d level", GL_TEXTURE_3D, 0);
    dump("3d", GL_TEXTURE_3D, GL_RGBA, GL_UNSIGNED_BYTE, 32);
    {
        GLint v[4];
        glGetIntegerv(GL_UNPACK_IMAGE_HEIGHT, v);
        glGetIntegerv(GL_UNPACK_SKIP_IMAGES, v + 1);
        glPixelStorei(GL_PACK_IMAGE_HEIGHT, 3);
        glPixelStorei(GL_PACK_SKIP_IMAGES, 1);
        glGetIntegerv(GL_PACK_IMAGE_HEIGHT, v + 2);
        glGetIntegerv(GL_PACK_SKIP_IMAGES, v + 3);
        sg_ints(OUT, "image height / skip images", v, 4);
        glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, -1);
        sg_err(OUT, "negative image height");
    }
    dump("3d packed with image height 3 skip 1", GL_TEXTURE_3D, GL_RGBA, GL_UNSIGNED_BYTE, 32 + 48 + 16);
    glPixelStorei(GL_PACK_IMAGE_HEIGHT, 0);
    glPixelStorei(GL_PACK_SKIP_IMAGES, 0);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
    /* Pack state for glGetTexImage. */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 3, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, src);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glPixelStorei(GL_PACK_ROW_LENGTH, 4);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    dump("pack state", GL_TEXTURE_2D, GL_RGB, GL_UNSIGNED_BYTE, 64);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
    dump("pack swap", GL_TEXTURE_2D, GL_RGB, GL_UNSIGNED_SHORT, 128);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);

    /* Depth textures. */
    {
        static const GLenum depths[] = {GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24,
                                        GL_DEPTH_COMPONENT32};
        for (k = 0; k < 4; k++)
            for (i = 0; i < sizeof types / sizeof types[0]; i++) {
                const unsigned char *p = types[i] == GL_FLOAT ? src + 2048 : src;
                snprintf(l, sizeof l, "depth %#x from %#x", depths[k], types[i]);
                glTexImage2D(GL_TEXTURE_2D, 0, (GLint)depths[k], 3, 1, 0, GL_DEPTH_COMPONENT, types[i], p);
                sg_err(OUT, l);
                tx_level(OUT, "  level", GL_TEXTURE_2D, 0);
                for (j = 0; j < sizeof types / sizeof types[0]; j++) {
                    snprintf(l, sizeof l, "  out %#x", types[j]);
                    dump(l, GL_TEXTURE_2D, GL_DEPTH_COMPONENT, types[j], 12);
                }
            }
    }
    sg_destroy_context(&c);
    return 0;
}
