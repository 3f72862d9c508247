/* tex_compressed_errors: glCompressedTexImage / SubImage / glGetCompressedTexImage errors in Mesa's order
 * (targets, formats, borders, levels, imageSize, sizes, block alignment of sub-images, format mismatches,
 * uncompressed images), proxies, null data, display lists, glGetTexLevelParameter on compressed and uncompressed
 * images, the generic GL_COMPRESSED_ALPHA / _INTENSITY formats (stored uncompressed, as Mesa) and
 * GL_TEXTURE_COMPRESSION_HINT.
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#ifndef GL_COMPRESSED_RGB_S3TC_DXT1_EXT
#define GL_COMPRESSED_RGB_S3TC_DXT1_EXT 0x83F0
#define GL_COMPRESSED_RGBA_S3TC_DXT5_EXT 0x83F3
#endif

#define T "errors"
#define DXT1 GL_COMPRESSED_RGB_S3TC_DXT1_EXT
#define DXT5 GL_COMPRESSED_RGBA_S3TC_DXT5_EXT
#define E(call)                                                                                                        \
    do {                                                                                                               \
        call;                                                                                                          \
        sg_text(T, "%s: 0x%x\n", #call, glGetError());                                                                 \
    } while (0)

static unsigned char d[4096];

static void level_params(const char *label, GLenum target, int level)
{
    GLint v[5] = {-7, -7, -7, -7, -7};
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &v[0]);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &v[1]);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_INTERNAL_FORMAT, &v[2]);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_COMPRESSED, &v[3]);
    sg_text(T, "%s: %d x %d internal 0x%x compressed %d (0x%x)", label, v[0], v[1], v[2], v[3], glGetError());
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &v[4]);
    sg_text(T, " image size %d (0x%x)\n", v[4], glGetError());
}

int main(int argc, char **argv)
{
    GLint v;
    int i;
    GLuint list;

    sg_init(argc, argv);
    sg_make_context(16, 16);
    for (i = 0; i < (int)sizeof d; i++)
        d[i] = (unsigned char)(i * 7);

    E(glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1, 8, 8, 0, 32, d));
    E(glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1, 8, 8, 0, 31, d));
    E(glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1, 8, 8, 0, 33, d));
    E(glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1, 8, 8, 1, 32, d));
    E(glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1, -8, 8, 0, 32, d));
    E(glCompressedTexImage2D(GL_TEXTURE_2D, -1, DXT1, 8, 8, 0, 32, d));
    E(glCompressedTexImage2D(GL_TEXTURE_2D, 20, DXT1, 8, 8, 0, 32, d));
    E(glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 8, 8, 0, 32, d));
    E(glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, 32, d));
    E(glCompressedTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 8, 8, 0, 32, d));
    E(glCompressedTexImage2D(0x1234, 0, DXT1, 8, 8, 0, 32, d));
    E(glCompressedTexImage2D(GL_TEXTURE_1D, 0, DXT1, 8, 8, 0, 32, d));
    E(glCompressedTexImage2D(GL_TEXTURE_CUBE_MAP, 0, DXT1, 8, 8, 0, 32, d));
    E(glCompressedTexImage2D(GL_PROXY_TEXTURE_2D, 0, DXT1, 8, 8, 0, 32, d));
    level_params("proxy", GL_PROXY_TEXTURE_2D, 0);
    E(glCompressedTexImage2D(GL_PROXY_TEXTURE_2D, 0, DXT1, 32768, 8, 0, 32768 / 4 * 2 * 8, NULL));
    level_params("proxy too wide", GL_PROXY_TEXTURE_2D, 0);
    E(glCompressedTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, DXT1, 8, 8, 0, 32, d));
    E(glCompressedTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, DXT1, 8, 4, 0, 16, d));
    E(glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1, 5, 3, 0, 16, d));
    E(glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1, 5, 3, 0, 8, d));
    E(glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1, 1, 1, 0, 8, d));
    E(glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1, 0, 0, 0, 0, d));
    E(glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1, 0, 0, 0, 0, NULL));
    E(glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1, 8, 8, 0, -1, d));
    E(glCompressedTexImage1D(GL_TEXTURE_1D, 0, DXT1, 8, 0, 16, d));
    E(glCompressedTexImage1D(GL_TEXTURE_2D, 0, DXT1, 8, 0, 16, d));
    E(glCompressedTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, 16, d));
    E(glCompressedTexImage3D(GL_TEXTURE_3D, 0, DXT1, 8, 8, 4, 0, 128, d));
    E(glCompressedTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 8, 8, 4, 0, 128, d));
    E(glCompressedTexImage3D(GL_TEXTURE_2D, 0, DXT1, 8, 8, 4, 0, 128, d));

    /* Sub-images of a 16x12 DXT5 image. */
    E(glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT5, 16, 12, 0, 16 * 12, d));
    level_params("dxt5", GL_TEXTURE_2D, 0);
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 8, 4, DXT5, 32, d));
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 8, 4, DXT5, 31, d));
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 2, 4, 8, 4, DXT5, 32, d));
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 6, 4, DXT5, 32, d));
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 12, 8, 4, 4, DXT5, 16, d));
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 12, 8, 4, 8, DXT5, 32, d));
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 12, 8, 8, 4, DXT5, 32, d));
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, -4, 8, 4, 4, DXT5, 16, d));
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 8, 4, DXT1, 16, d));
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 8, 4, GL_RGBA, 32, d));
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 8, 4, 0x1234, 32, d));
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 8, 4, DXT5, 32, d));
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 0, 0, DXT5, 0, d));
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 8, 4, DXT5, 32, NULL));
    E(glCompressedTexSubImage2D(GL_TEXTURE_1D, 0, 4, 4, 8, 4, DXT5, 32, d));
    E(glCompressedTexSubImage2D(0x1234, 0, 4, 4, 8, 4, DXT5, 32, d));
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 8, 4, DXT5, -1, d));
    E(glCompressedTexSubImage1D(GL_TEXTURE_1D, 0, 0, 4, DXT5, 16, d));
    E(glCompressedTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 4, 4, 1, DXT5, 16, d));
    E(glCompressedTexSubImage3D(GL_TEXTURE_2D, 0, 0, 0, 0, 4, 4, 1, DXT5, 16, d));

    /* Odd sizes: a sub-image reaching the edge may end inside a block. */
    E(glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1, 10, 6, 0, 48, d));
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 8, 4, 2, 2, DXT1, 8, d));
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 8, 4, 2, 1, DXT1, 8, d));
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 2, 2, DXT1, 8, d));
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 8, 0, 2, 6, DXT1, 16, d));
    level_params("dxt1 10x6", GL_TEXTURE_2D, 0);

    E(glGetCompressedTexImage(GL_TEXTURE_2D, 0, d));
    E(glGetCompressedTexImage(GL_TEXTURE_2D, 1, d));
    E(glGetCompressedTexImage(GL_TEXTURE_2D, -1, d));
    E(glGetCompressedTexImage(GL_TEXTURE_2D, 20, d));
    E(glGetCompressedTexImage(0x1234, 0, d));
    E(glGetCompressedTexImage(GL_PROXY_TEXTURE_2D, 0, d));
    E(glGetCompressedTexImage(GL_TEXTURE_CUBE_MAP, 0, d));
    E(glGetCompressedTexImage(GL_TEXTURE_1D, 0, d));
    E(glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 4, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, d));
    E(glGetCompressedTexImage(GL_TEXTURE_2D, 1, d));
    level_params("uncompressed level 1", GL_TEXTURE_2D, 1);
    E(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, d));
    E(glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, DXT1, 8, d));

    /* The generic formats Mesa stores uncompressed. */
    E(glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_ALPHA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, d));
    level_params("GL_COMPRESSED_ALPHA", GL_TEXTURE_2D, 0);
    E(glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_INTENSITY, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, d));
    level_params("GL_COMPRESSED_INTENSITY", GL_TEXTURE_2D, 0);

    {
        GLint formats[32], n = -7;
        glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &n);
        sg_text(T, "GL_NUM_COMPRESSED_TEXTURE_FORMATS %d:", n);
        if (n > 0 && n <= 32) {
            glGetIntegerv(GL_COMPRESSED_TEXTURE_FORMATS, formats);
            for (i = 0; i < n; i++)
                sg_text(T, " 0x%x", formats[i]);
        }
        sg_text(T, " (0x%x)\n", glGetError());
    }
    E(glGetIntegerv(GL_TEXTURE_COMPRESSION_HINT, &v));
    sg_text(T, "hint 0x%x\n", v);
    E(glHint(GL_TEXTURE_COMPRESSION_HINT, GL_NICEST));
    glGetIntegerv(GL_TEXTURE_COMPRESSION_HINT, &v);
    sg_text(T, "hint 0x%x\n", v);
    glBegin(GL_POINTS);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1, 8, 8, 0, 32, d);
    glEnd();
    sg_text(T, "between glBegin and glEnd: 0x%x\n", glGetError());

    /* Display lists record the call and its blocks; errors are raised when the list runs. */
    list = glGenLists(2);
    glNewList(list, GL_COMPILE);
    E(glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1, 4, 4, 0, 8, d));
    glEndList();
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v);
    sg_text(T, "after compiling: width %d\n", v);
    d[0] ^= 0xFF;
    E(glCallList(list));
    level_params("after the list", GL_TEXTURE_2D, 0);
    {
        unsigned char back[8];
        glGetCompressedTexImage(GL_TEXTURE_2D, 0, back);
        sg_text(T, "list blocks as compiled %d\n", back[0] == (unsigned char)(d[0] ^ 0xFF) && back[1] == d[1]);
    }
    glNewList(list + 1, GL_COMPILE);
    E(glCompressedTexImage2D(GL_TEXTURE_2D, 0, DXT1, 4, 4, 0, 7, d));
    glEndList();
    E(glCallList(list + 1));
    return 0;
}
