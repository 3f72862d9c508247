/* tex_compressed_fxt1: random blocks of both FXT1 formats (8x4 blocks; random bits take the CC_HI, CC_CHROMA,
 * CC_MIXED and CC_ALPHA modes), in a 20x12 image (partial blocks on the right), drawn texel for
 * texel with GL_NEAREST and magnified with GL_LINEAR and GL_MODULATE over a blended background, and read back
 * with glGetTexImage (a checksum) and glGetCompressedTexImage (the blocks as given); the level parameters.
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#ifndef GL_COMPRESSED_RGB_FXT1_3DFX
#define GL_COMPRESSED_RGB_FXT1_3DFX 0x86B0
#define GL_COMPRESSED_RGBA_FXT1_3DFX 0x86B1
#endif
#define NF 2

#define W 128
#define H 96
#define TW 20
#define TH 12

static unsigned rng = 4242u;
static unsigned char rnd(void)
{
    rng = rng * 1103515245u + 12345u;
    return (unsigned char)(rng >> 16);
}

static void quad(float x0, float y0, float x1, float y1, float s1, float t1)
{
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex2f(x0, y0);
    glTexCoord2f(s1, 0);
    glVertex2f(x1, y0);
    glTexCoord2f(s1, t1);
    glVertex2f(x1, y1);
    glTexCoord2f(0, t1);
    glVertex2f(x0, y1);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLenum formats[NF] = {GL_COMPRESSED_RGB_FXT1_3DFX, GL_COMPRESSED_RGBA_FXT1_3DFX};
    static const char *names[NF] = {"fxt1_rgb", "fxt1_rgba"};
    static unsigned char blocks[5 * 3 * 16], back[5 * 3 * 16 + 16], texels[TW * TH * 4];
    int f, i;

    sg_init(argc, argv);
    sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);

    for (f = 0; f < NF; f++) {
        GLint v[8];
        int n = 3 * 3 * 16, same, sum; /* 8x4 blocks: 3 x 3 of them */
        char name[64];
        for (i = 0; i < n; i++)
            blocks[i] = rnd();
        glCompressedTexImage2D(GL_TEXTURE_2D, 0, formats[f], TW, TH, 0, n, blocks);
        sg_text("state", "%s: glCompressedTexImage2D 0x%x\n", names[f], glGetError());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v[0]);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED, &v[1]);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &v[2]);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &v[3]);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_GREEN_SIZE, &v[4]);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_BLUE_SIZE, &v[5]);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE, &v[6]);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v[7]);
        sg_text("state", "%s: internal 0x%x compressed %d size %d bits %d %d %d %d width %d\n", names[f], v[0], v[1],
                v[2], v[3], v[4], v[5], v[6], v[7]);
        memset(back, 0xAB, sizeof back);
        glGetCompressedTexImage(GL_TEXTURE_2D, 0, back);
        same = memcmp(back, blocks, (size_t)n) == 0 && back[n] == 0xAB;
        sg_text("state", "%s: glGetCompressedTexImage 0x%x, blocks as given %d\n", names[f], glGetError(), same);
        {
            glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
            sum = 0;
            for (i = 0; i < TW * TH * 4; i++)
                sum = (sum * 31 + texels[i]) & 0xFFFFFF;
            sg_text("state", "%s: glGetTexImage 0x%x, checksum %06x, first texel %d %d %d %d\n", names[f],
                    glGetError(), sum, texels[0], texels[1], texels[2], texels[3]);
        }

        glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_BLEND);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        quad(2, 2, 2 + TW, 2 + TH, 1, 1);
        /* Magnified with GL_LINEAR, modulated by a colour, blended. */
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glEnable(GL_BLEND);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glColor4f(0.9f, 0.8f, 1.0f, 1.0f);
        quad(30.0f, 3.5f, 30.0f + 4 * TW + 0.3f, 3.5f + 4 * TH + 0.7f, 1, 1);
        /* GL_ADD (the signed formats' negative values show). */
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
        glColor4f(0.5f, 0.5f, 0.5f, 1.0f);
        quad(2.0f, 56.0f, 2.0f + 3 * TW, 56.0f + 3 * TH, 1, 1);
        glColor4f(1, 1, 1, 1);
        snprintf(name, sizeof name, "%s", names[f]);
        sg_snapshot(name, W, H);
    }
    return 0;
}
