/* tex_image_errors: the errors of glTexImage{1,2,3}D, glTexSubImage*, glCopyTex*, glGetTexImage and
 * glGetTexLevelParameter in Mesa's order (target, level, border, negative sizes, format/type pairs, internal
 * formats, format against internal format, depth on 3D, sizes past the limits, non-square cube faces, sub-image
 * bounds, missing images), proxy textures (level parameters on success, zeros on failure, no error), borders
 * (stripped: the interior kept, GL_TEXTURE_BORDER 0), colour-index data, null pixels, zero-sized images, and
 * level parameters of missing images. Text only.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "tex_image_util.h"

#define OUT "tex_image_errors"

static unsigned char px[65536];

int main(int argc, char **argv)
{
    sg_context c;
    unsigned char out[4096];
    GLint v[4];
    int i;
    sg_init(argc, argv);
    c = sg_make_context(8, 8);
    for (i = 0; i < (int)sizeof px; i++)
        px[i] = (unsigned char)(i * 13 + (i >> 8));

    glTexImage2D(0x1234, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "bad target");
    glTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "1D target to TexImage2D");
    glTexImage1D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "2D target to TexImage1D");
    glTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "cube map target (not a face)");
    glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "level -1");
    glTexImage2D(GL_TEXTURE_2D, 15, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "level 15");
    glTexImage3D(GL_TEXTURE_3D, 12, GL_RGBA, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "3D level 12");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "border 2");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -1, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "width -1");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, 0x1234, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "bad format");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, 0x1234, px);
    sg_err(OUT, "bad type");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, px);
    sg_err(OUT, "565 with RGBA");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, px);
    sg_err(OUT, "4444 with RGB");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_BITMAP, px);
    sg_err(OUT, "bitmap with RGBA");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, 0x1234, GL_UNSIGNED_BYTE_3_3_2, px);
    sg_err(OUT, "bad format with 332");
    glTexImage2D(GL_TEXTURE_2D, 0, 5, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "internal format 5");
    glTexImage2D(GL_TEXTURE_2D, 0, 0, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "internal format 0");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "colour internal, depth data");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "depth internal, colour data");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "stencil data");
    glTexImage3D(GL_TEXTURE_3D, 0, GL_DEPTH_COMPONENT, 2, 2, 2, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "3D depth");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16385, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    sg_err(OUT, "width 16385");
    glTexImage2D(GL_TEXTURE_2D, 3, GL_RGBA, 2049, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    sg_err(OUT, "level 3 width 2049");
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2049, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    sg_err(OUT, "3D width 2049");
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGBA, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    sg_err(OUT, "cube face 4x2");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    sg_err(OUT, "border, width 1");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 3, 5, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "3x5 (no power of two needed)");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    sg_err(OUT, "16384 x 16384 (too large for llvmpipe with mipmaps)");

    /* Colour-index data and null pixels, zero sizes. */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "colour index");
    memset(out, 0xcd, 16);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    tx_bytes(OUT, "  texels", out, 16);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_COLOR_INDEX, GL_BITMAP, px);
    sg_err(OUT, "bitmap");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    sg_err(OUT, "null pixels");
    memset(out, 0xcd, 16);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    tx_bytes(OUT, "  texels", out, 16);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    sg_err(OUT, "0x0 level 1");

    /* Borders are stripped. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "2D border");
    tx_level(OUT, "  level", GL_TEXTURE_2D, 0);
    memset(out, 0xcd, 32);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    tx_bytes(OUT, "  texels", out, 32);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 6, 1, GL_RGB, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "1D border");
    tx_level(OUT, "  level", GL_TEXTURE_1D, 0);
    memset(out, 0xcd, 32);
    glGetTexImage(GL_TEXTURE_1D, 0, GL_RGB, GL_UNSIGNED_BYTE, out);
    tx_bytes(OUT, "  texels", out, 16);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_LUMINANCE, 4, 3, 4, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "3D border");
    tx_level(OUT, "  level", GL_TEXTURE_3D, 0);
    memset(out, 0xcd, 32);
    glGetTexImage(GL_TEXTURE_3D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, out);
    tx_bytes(OUT, "  texels", out, 8);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "2x2 with border");
    tx_level(OUT, "  level", GL_TEXTURE_2D, 0);

    /* Proxies. */
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGB5, 64, 32, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    sg_err(OUT, "proxy 2D ok");
    tx_level(OUT, "  level", GL_PROXY_TEXTURE_2D, 0);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 16385, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    sg_err(OUT, "proxy 2D too wide");
    tx_level(OUT, "  level", GL_PROXY_TEXTURE_2D, 0);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA16, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    sg_err(OUT, "proxy 2D 2 GiB");
    tx_level(OUT, "  level", GL_PROXY_TEXTURE_2D, 0);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA16, 16384, 8192, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    sg_err(OUT, "proxy 2D 1 GiB");
    tx_level(OUT, "  level", GL_PROXY_TEXTURE_2D, 0);
    glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA8, 2048, 2048, 112, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    tx_level(OUT, "proxy 3D 2048x2048x112", GL_PROXY_TEXTURE_3D, 0);
    glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA8, 2048, 2048, 128, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    tx_level(OUT, "proxy 3D 2048x2048x128", GL_PROXY_TEXTURE_3D, 0);
    glTexImage1D(GL_PROXY_TEXTURE_1D, 2, GL_LUMINANCE8_ALPHA8, 4096, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, NULL);
    tx_level(OUT, "proxy 1D level 2", GL_PROXY_TEXTURE_1D, 2);
    glTexImage1D(GL_PROXY_TEXTURE_1D, 2, GL_LUMINANCE8_ALPHA8, 4097, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, NULL);
    tx_level(OUT, "proxy 1D level 2 too wide", GL_PROXY_TEXTURE_1D, 2);
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_INTENSITY, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    tx_level(OUT, "proxy cube", GL_PROXY_TEXTURE_CUBE_MAP, 0);
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_INTENSITY, 16, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    tx_level(OUT, "proxy cube not square", GL_PROXY_TEXTURE_CUBE_MAP, 0);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, 0x1234, NULL);
    sg_err(OUT, "proxy bad type");
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 8, 8, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, NULL);
    tx_level(OUT, "proxy depth", GL_PROXY_TEXTURE_2D, 0);
    tx_level(OUT, "proxy 2D level 1 (never)", GL_PROXY_TEXTURE_2D, 1);

    /* Level parameters: missing images, bad targets and pnames, levels. */
    tx_level(OUT, "2D level 5 (missing)", GL_TEXTURE_2D, 5);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 5, GL_TEXTURE_ENV_MODE, v);
    sg_err(OUT, "missing level, bad pname");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_ENV_MODE, v);
    sg_err(OUT, "bad pname");
    glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, v);
    sg_err(OUT, "cube map target");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 15, GL_TEXTURE_WIDTH, v);
    sg_err(OUT, "level 15");
    glGetTexLevelParameteriv(GL_TEXTURE_3D, 12, GL_TEXTURE_WIDTH, v);
    sg_err(OUT, "3D level 12");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPONENTS, v);
    sg_ints(OUT, "components", v, 1);
    {
        GLfloat f = -1;
        glGetTexLevelParameterfv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &f);
        sg_floats(OUT, "width as float", &f, 1);
    }

    /* Sub-images. */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px + 1000);
    sg_err(OUT, "sub ok");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "sub past the right edge");
    glTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "sub x -1");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "sub width -1");
    glTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "sub missing level");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "sub depth data");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, 0x1234, px);
    sg_err(OUT, "sub bad type");
    glTexSubImage2D(GL_PROXY_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "sub proxy");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "sub empty");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 2, 2, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, px);
    sg_err(OUT, "sub 565 into RGBA8");
    memset(out, 0xcd, 64);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    tx_bytes(OUT, "  texels", out, 64);
    glTexSubImage1D(GL_TEXTURE_1D, 0, 1, 2, GL_RGB, GL_UNSIGNED_BYTE, px + 50);
    sg_err(OUT, "sub 1D");
    memset(out, 0xcd, 32);
    glGetTexImage(GL_TEXTURE_1D, 0, GL_RGB, GL_UNSIGNED_BYTE, out);
    tx_bytes(OUT, "  texels", out, 12);
    glTexSubImage1D(GL_TEXTURE_1D, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "sub 1D past the end");
    glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 1, 2, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, px + 77);
    sg_err(OUT, "sub 3D");
    memset(out, 0xcd, 32);
    glGetTexImage(GL_TEXTURE_3D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, out);
    tx_bytes(OUT, "  texels", out, 8);
    glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 2, 1, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, px);
    sg_err(OUT, "sub 3D past the back");

    /* glGetTexImage errors. */
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, out);
    sg_err(OUT, "get depth of colour");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_BITMAP, out);
    sg_err(OUT, "get bitmap");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, out);
    sg_err(OUT, "get 4444 rgb");
    glGetTexImage(GL_TEXTURE_2D, -1, GL_RGBA, GL_UNSIGNED_BYTE, out);
    sg_err(OUT, "get level -1");
    glGetTexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    sg_err(OUT, "get proxy");
    glGetTexImage(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    sg_err(OUT, "get cube map");
    memset(out, 0xcd, 8);
    glGetTexImage(GL_TEXTURE_2D, 7, GL_RGBA, GL_UNSIGNED_BYTE, out);
    sg_err(OUT, "get missing level");
    tx_bytes(OUT, "  untouched", out, 8);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 2, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, px);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    sg_err(OUT, "get colour of depth");

    /* glCopyTex* errors. */
    glCopyTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 0, 0, 2, 2, 0);
    sg_err(OUT, "copy bad internal format");
    glCopyTexImage2D(GL_TEXTURE_2D, 0, 3, 0, 0, 2, 2, 0);
    sg_err(OUT, "copy internal format 3");
    glCopyTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 0, 0, 2, 2, 0);
    sg_err(OUT, "copy proxy");
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 2, 2, 2);
    sg_err(OUT, "copy border 2");
    glCopyTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 0, 0, 2, 2, 0);
    sg_err(OUT, "copy level -1");
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, -2, 2, 0);
    sg_err(OUT, "copy width -2");
    glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_RGBA, 0, 0, 2, 4, 0);
    sg_err(OUT, "copy cube not square");
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 2, 2, 0);
    sg_err(OUT, "copy depth (24-bit depth buffer)");
    glCopyTexSubImage2D(GL_TEXTURE_2D, 5, 0, 0, 0, 0, 1, 1);
    sg_err(OUT, "copy sub missing level");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 3, 3, 0, 0, 2, 2);
    sg_err(OUT, "copy sub past the edge");
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, -1, 1);
    sg_err(OUT, "copy sub width -1");
    glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 2, 0, 0, 1, 1);
    sg_err(OUT, "copy sub 3D z past the back");
    glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 0, 0, 0, 1);
    sg_err(OUT, "copy sub 1D");

    /* Between glBegin and glEnd. */
    glBegin(GL_POINTS);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glEnd();
    sg_err(OUT, "inside begin/end");
    sg_destroy_context(&c);
    return 0;
}
