/* tex_image_formats: every internal format of GL 1.5 tables 3.16/3.17 (1-4, ALPHA/LUMINANCE/LUMINANCE_ALPHA/
 * INTENSITY/RGB/RGBA and their sized forms) specified from RGBA/UNSIGNED_BYTE, RGBA/FLOAT, RGB/FLOAT,
 * LUMINANCE_ALPHA/UNSIGNED_SHORT and RGBA/BYTE data of a 16-texel ramp, read back with glGetTexImage as
 * RGBA/UNSIGNED_BYTE, RGBA/FLOAT (bit patterns), RGBA/UNSIGNED_SHORT, LUMINANCE_ALPHA/UNSIGNED_BYTE, ALPHA/BYTE and
 * RGB/UNSIGNED_SHORT_5_6_5; each format's level parameters (sizes, internal format). Text only.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "tex_image_util.h"

#define OUT "tex_image_formats"
#define N 16

static const GLenum formats[] = {
    1, 2, 3, 4, GL_ALPHA, GL_ALPHA4, GL_ALPHA8, GL_ALPHA12, GL_ALPHA16, GL_LUMINANCE, GL_LUMINANCE4, GL_LUMINANCE8,
    GL_LUMINANCE12, GL_LUMINANCE16, GL_LUMINANCE_ALPHA, GL_LUMINANCE4_ALPHA4, GL_LUMINANCE6_ALPHA2,
    GL_LUMINANCE8_ALPHA8, GL_LUMINANCE12_ALPHA4, GL_LUMINANCE12_ALPHA12, GL_LUMINANCE16_ALPHA16, GL_INTENSITY,
    GL_INTENSITY4, GL_INTENSITY8, GL_INTENSITY12, GL_INTENSITY16, GL_RGB, GL_R3_G3_B2, GL_RGB4, GL_RGB5, GL_RGB8,
    GL_RGB10, GL_RGB12, GL_RGB16, GL_RGBA, GL_RGBA2, GL_RGBA4, GL_RGB5_A1, GL_RGBA8, GL_RGB10_A2, GL_RGBA12,
    GL_RGBA16};

static void readback(const char *label)
{
    unsigned char ub[N * 4];
    float f[N * 4];
    unsigned short us[N * 4];
    unsigned char la[N * 2];
    signed char a[N];
    unsigned short p565[N];
    char l[128];
    memset(ub, 0xcd, sizeof ub);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, ub);
    snprintf(l, sizeof l, "%s rgba ub", label);
    tx_bytes(OUT, l, ub, N * 4);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, f);
    snprintf(l, sizeof l, "%s rgba f", label);
    tx_floatbits(OUT, l, f, N * 4);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_SHORT, us);
    snprintf(l, sizeof l, "%s rgba us", label);
    tx_bytes(OUT, l, (unsigned char *)us, N * 8);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, la);
    snprintf(l, sizeof l, "%s la ub", label);
    tx_bytes(OUT, l, la, N * 2);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_ALPHA, GL_BYTE, a);
    snprintf(l, sizeof l, "%s a b", label);
    tx_bytes(OUT, l, (unsigned char *)a, N);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, p565);
    snprintf(l, sizeof l, "%s 565", label);
    tx_bytes(OUT, l, (unsigned char *)p565, N * 2);
    sg_err(OUT, "  readback error");
}

int main(int argc, char **argv)
{
    sg_context c;
    unsigned char ub[N * 4];
    float f[N * 4], f3[N * 3];
    unsigned short la16[N * 2];
    signed char sb[N * 4];
    unsigned i;
    int k;
    sg_init(argc, argv);
    c = sg_make_context(8, 8);
    for (k = 0; k < N * 4; k++) {
        ub[k] = (unsigned char)(k * 37 + 11);
        f[k] = (float)((k * 7919) % 1000) / 997.0f - 0.01f;
        sb[k] = (signed char)(k * 29 - 100);
    }
    for (k = 0; k < N * 3; k++)
        f3[k] = (float)((k * 613) % 1000) / 999.0f;
    for (k = 0; k < N * 2; k++)
        la16[k] = (unsigned short)(k * 4099 + 7);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (i = 0; i < sizeof formats / sizeof formats[0]; i++) {
        char l[64];
        snprintf(l, sizeof l, "fmt %#x ub", formats[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)formats[i], 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, ub);
        sg_err(OUT, l);
        tx_level(OUT, "  level", GL_TEXTURE_2D, 0);
        readback(l);
        snprintf(l, sizeof l, "fmt %#x f", formats[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)formats[i], 4, 4, 0, GL_RGBA, GL_FLOAT, f);
        sg_err(OUT, l);
        readback(l);
        snprintf(l, sizeof l, "fmt %#x rgb f", formats[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)formats[i], 4, 4, 0, GL_RGB, GL_FLOAT, f3);
        sg_err(OUT, l);
        readback(l);
        snprintf(l, sizeof l, "fmt %#x la us", formats[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)formats[i], 4, 4, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_SHORT, la16);
        sg_err(OUT, l);
        readback(l);
        snprintf(l, sizeof l, "fmt %#x b", formats[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)formats[i], 4, 4, 0, GL_RGBA, GL_BYTE, sb);
        sg_err(OUT, l);
        readback(l);
    }
    sg_destroy_context(&c);
    return 0;
}
