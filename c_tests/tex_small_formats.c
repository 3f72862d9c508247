/* tex_small_formats: the packed and the 16-bit internal formats (GL_RGB565 from GL_RGB + GL_UNSIGNED_SHORT_5_6_5,
 * GL_RGBA4, GL_RGB5_A1, GL_RGB5, GL_R3_G3_B2, GL_LUMINANCE4_ALPHA4, GL_LUMINANCE4, GL_ALPHA4, GL_INTENSITY4,
 * GL_RGB10_A2, GL_RGBA16, GL_LUMINANCE16, and GL_RGB4, GL_RGB10, GL_RGB16, GL_LUMINANCE12_ALPHA4, GL_ALPHA16,
 * GL_INTENSITY16) minified, magnified and in perspective, with GL_NEAREST, GL_LINEAR,
 * GL_NEAREST_MIPMAP_NEAREST and GL_LINEAR_MIPMAP_LINEAR, wraps GL_REPEAT and GL_CLAMP_TO_EDGE (llvmpipe's 8-bit
 * fixed-point path for the formats of at most 8 bits a channel, its float path for the others), and GL_CLAMP_TO_BORDER
 * with GL_LINEAR (the float path for every format). A 16×16 texture of pseudo-random client values with a full
 * chain of uploaded levels, drawn with GL_REPLACE over a grey fragment colour.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define CELL 16
#define COLS 9
#define W (COLS * CELL)
#define H (3 * CELL)

static unsigned rng = 12345u;
static unsigned next(void)
{
    rng = rng * 1103515245u + 12345u;
    return rng >> 8;
}

static void plane(int col, int row)
{
    float x0 = (float)(col * CELL), y0 = (float)(row * CELL), x1 = x0 + CELL, y1 = y0 + CELL;
    glBegin(GL_QUADS);
    if (row == 0) { /* magnified about 3× */
        glTexCoord2f(-0.13f, 0.61f); glVertex2f(x0, y0);
        glTexCoord2f(0.21f, 0.61f); glVertex2f(x1, y0);
        glTexCoord2f(0.21f, 0.95f); glVertex2f(x1, y1);
        glTexCoord2f(-0.13f, 0.95f); glVertex2f(x0, y1);
    } else if (row == 1) { /* minified: about 2.6 texels a pixel */
        glTexCoord2f(-1.3f, -0.4f); glVertex2f(x0, y0);
        glTexCoord2f(1.3f, -0.4f); glVertex2f(x1, y0);
        glTexCoord2f(1.3f, 2.2f); glVertex2f(x1, y1);
        glTexCoord2f(-1.3f, 2.2f); glVertex2f(x0, y1);
    } else { /* perspective */
        glTexCoord4f(-0.7f, -0.5f, 0.0f, 1.0f); glVertex2f(x0, y0);
        glTexCoord4f(1.6f * 0.3f, -0.5f * 0.3f, 0.0f, 0.3f); glVertex2f(x1, y0);
        glTexCoord4f(1.6f * 0.3f, 1.8f * 0.3f, 0.0f, 0.3f); glVertex2f(x1, y1);
        glTexCoord4f(-0.7f, 1.8f, 0.0f, 1.0f); glVertex2f(x0, y1);
    }
    glEnd();
}

struct fmt {
    const char *name;
    GLint internal;
    GLenum format, type;
    int bytes; /* per pixel of client data */
};

int main(int argc, char **argv)
{
    static const struct fmt fmts[] = {
        {"rgb565", GL_RGB, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 2},
        {"rgba4", GL_RGBA4, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, 2},
        {"rgb5_a1", GL_RGB5_A1, GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, 2},
        {"rgb5", GL_RGB5, GL_RGBA, GL_UNSIGNED_BYTE, 4},
        {"r3_g3_b2", GL_R3_G3_B2, GL_RGB, GL_UNSIGNED_BYTE_3_3_2, 1},
        {"luminance4_alpha4", GL_LUMINANCE4_ALPHA4, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, 2},
        {"luminance4", GL_LUMINANCE4, GL_LUMINANCE, GL_UNSIGNED_BYTE, 1},
        {"alpha4", GL_ALPHA4, GL_ALPHA, GL_UNSIGNED_BYTE, 1},
        {"intensity4", GL_INTENSITY4, GL_LUMINANCE, GL_UNSIGNED_BYTE, 1},
        {"rgb10_a2", GL_RGB10_A2, GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, 4},
        {"rgba16", GL_RGBA16, GL_RGBA, GL_UNSIGNED_SHORT, 8},
        {"luminance16", GL_LUMINANCE16, GL_LUMINANCE, GL_UNSIGNED_SHORT, 2},
        {"rgb4", GL_RGB4, GL_RGBA, GL_UNSIGNED_BYTE, 4},
        {"rgb10", GL_RGB10, GL_RGBA, GL_UNSIGNED_SHORT, 8},
        {"rgb16", GL_RGB16, GL_RGB, GL_UNSIGNED_SHORT, 6},
        {"luminance12_alpha4", GL_LUMINANCE12_ALPHA4, GL_LUMINANCE_ALPHA, GL_UNSIGNED_SHORT, 4},
        {"alpha16", GL_ALPHA16, GL_ALPHA, GL_UNSIGNED_SHORT, 2},
        {"intensity16", GL_INTENSITY16, GL_LUMINANCE, GL_UNSIGNED_SHORT, 2},
    };
    static const GLenum mins[4] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR};
    static const GLfloat border[4] = {0.9f, 0.2f, 0.6f, 0.4f};
    static unsigned char data[16 * 16 * 8];
    int f, m, w, l, s, i;
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glColor4f(0.5f, 0.5f, 0.5f, 0.5f);
    glClearColor(0.1f, 0.2f, 0.3f, 0.0f);
    glEnable(GL_TEXTURE_2D);
    for (f = 0; f < (int)(sizeof fmts / sizeof fmts[0]); f++) {
        GLint got = 0;
        for (l = 0, s = 16; s >= 1; l++, s /= 2) {
            for (i = 0; i < s * s * fmts[f].bytes; i++)
                data[i] = (unsigned char)(next() & 255);
            glTexImage2D(GL_TEXTURE_2D, l, fmts[f].internal, s, s, 0, fmts[f].format, fmts[f].type, data);
        }
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &got);
        sg_text("formats", "%s: 0x%04x\n", fmts[f].name, (unsigned)got);
        glClear(GL_COLOR_BUFFER_BIT);
        for (w = 0; w < 2; w++) {
            GLint wrap = w ? GL_CLAMP_TO_EDGE : GL_REPEAT;
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
            for (m = 0; m < 4; m++) {
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)mins[m]);
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, m == 0 || m == 2 ? GL_NEAREST : GL_LINEAR);
                for (i = 0; i < 3; i++)
                    plane(w * 4 + m, i);
            }
        }
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        for (i = 0; i < 3; i++)
            plane(8, i);
        sg_snapshot(fmts[f].name, W, H);
    }
    sg_err("formats", "end");
    sg_destroy_context(&c);
    return 0;
}
