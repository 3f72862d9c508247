/* tex_compressed_etc2: random blocks of each ETC2 / EAC format (RGB8, RGB8 with punch-through alpha, RGBA8 with
 * EAC alpha, R11, RG11 and their signed forms; random bits take ETC1's individual and differential modes and the
 * T, H and planar modes), in a 20x12 image (partial blocks on the right), drawn texel for
 * texel with GL_NEAREST and magnified with GL_LINEAR and GL_MODULATE over a blended background, and read back
 * with glGetTexImage (a checksum) and glGetCompressedTexImage (the blocks as given); the level parameters.
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#ifndef GL_COMPRESSED_RGB8_ETC2
#define GL_COMPRESSED_R11_EAC 0x9270
#define GL_COMPRESSED_SIGNED_R11_EAC 0x9271
#define GL_COMPRESSED_RG11_EAC 0x9272
#define GL_COMPRESSED_SIGNED_RG11_EAC 0x9273
#define GL_COMPRESSED_RGB8_ETC2 0x9274
#define GL_COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2 0x9276
#define GL_COMPRESSED_RGBA8_ETC2_EAC 0x9278
#endif
#define NF 7

#define W 128
#define H 96
#define TW 20
#define TH 12

static unsigned rng = 987654u;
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
    static const GLenum formats[NF] = {GL_COMPRESSED_RGB8_ETC2,       GL_COMPRESSED_RGB8_PUNCHTHROUGH_ALPHA1_ETC2,
                                       GL_COMPRESSED_RGBA8_ETC2_EAC,  GL_COMPRESSED_R11_EAC,
                                       GL_COMPRESSED_SIGNED_R11_EAC,  GL_COMPRESSED_RG11_EAC,
                                       GL_COMPRESSED_SIGNED_RG11_EAC};
    static const int block_bytes[NF] = {8, 8, 16, 8, 8, 16, 16};
    static const char *names[NF] = {"rgb8", "rgb8_a1", "rgba8", "r11", "signed_r11", "rg11", "signed_rg11"};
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
        int n = 5 * 3 * block_bytes[f], same, sum;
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
        if (f != 4 && f != 6) {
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
