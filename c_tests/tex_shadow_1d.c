/* tex_shadow_1d: a 1D depth texture compared (GL_TEXTURE_COMPARE_MODE GL_COMPARE_R_TO_TEXTURE) under every
 * GL_TEXTURE_COMPARE_FUNC, GL_DEPTH_TEXTURE_MODE GL_LUMINANCE / GL_INTENSITY / GL_ALPHA, GL_NEAREST and GL_LINEAR,
 * s running across each cell (past [0, 1], GL_REPEAT) and the reference coordinates t and r running up and down
 * it (which of them Mesa's fixed-function shader compares shows), magnified and minified; and the same texture
 * without comparison; and mipmapped. GL_REPLACE over a fixed fragment colour, the alpha kept in the image.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define CELL 16
#define W (8 * CELL)
#define H (7 * CELL)

static void cell(int col, int row, float s0, float s1)
{
    float x0 = (float)(col * CELL), y0 = (float)(row * CELL), x1 = x0 + CELL, y1 = y0 + CELL;
    glBegin(GL_QUADS);
    glTexCoord3f(s0, 0.0f, 1.0f); glVertex2f(x0, y0);
    glTexCoord3f(s1, 0.0f, 1.0f); glVertex2f(x1, y0);
    glTexCoord3f(s1, 1.0f, 0.0f); glVertex2f(x1, y1);
    glTexCoord3f(s0, 1.0f, 0.0f); glVertex2f(x0, y1);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL,
                                    GL_ALWAYS};
    static const GLenum modes[3] = {GL_LUMINANCE, GL_INTENSITY, GL_ALPHA};
    static GLfloat depth[64];
    GLuint tex;
    int i, f, m, l;
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    for (i = 0; i < 64; i++)
        depth[i] = (float)((i * 37) % 64) / 63.0f;
    depth[5] = 0.5f; /* exactly a reference value some pixels hit (GL_EQUAL) */
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_1D, tex);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT, 64, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glColor4f(0.25f, 0.5f, 0.75f, 0.375f);
    glClearColor(0.1f, 0.2f, 0.3f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_1D);
    for (m = 0; m < 3; m++) {
        glTexParameteri(GL_TEXTURE_1D, GL_DEPTH_TEXTURE_MODE, (GLint)modes[m]);
        for (l = 0; l < 2; l++) {
            GLint filter = l ? GL_LINEAR : GL_NEAREST;
            glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, filter);
            glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, filter);
            for (f = 0; f < 8; f++) {
                glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_COMPARE_FUNC, (GLint)funcs[f]);
                /* Magnified in the even columns (a quarter of the texture), minified in the odd ones. */
                if (f & 1)
                    cell(f, m * 2 + l, -0.2f, 1.3f);
                else
                    cell(f, m * 2 + l, 0.05f, 0.3f);
            }
        }
    }
    /* The last row: no comparison, the depth values through each mode, NEAREST and LINEAR. */
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    for (m = 0; m < 3; m++)
        for (l = 0; l < 2; l++) {
            GLint filter = l ? GL_LINEAR : GL_NEAREST;
            glTexParameteri(GL_TEXTURE_1D, GL_DEPTH_TEXTURE_MODE, (GLint)modes[m]);
            glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, filter);
            glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, filter);
            cell(m * 2 + l, 6, 0.1f, 0.4f);
        }
    glDisable(GL_TEXTURE_1D);
    sg_snapshot("shadow_1d", W, H);

    /* Mipmapped: uploaded levels of their own values, compared under NEAREST_MIPMAP_NEAREST and
     * LINEAR_MIPMAP_LINEAR, minified more and more along the row. */
    for (l = 0, i = 64; i >= 1; l++, i /= 2) {
        int k;
        for (k = 0; k < i; k++)
            depth[k] = (float)((k * 13 + l * 11) % 32) / 31.0f;
        glTexImage1D(GL_TEXTURE_1D, l, GL_DEPTH_COMPONENT, i, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    }
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_1D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_1D);
    glClear(GL_COLOR_BUFFER_BIT);
    for (l = 0; l < 2; l++) {
        glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, l ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_NEAREST);
        for (f = 0; f < 8; f++)
            cell(f, l, 0.0f, 0.5f * (float)(f + 1));
    }
    glDisable(GL_TEXTURE_1D);
    sg_snapshot("shadow_1d_mipmap", W, 2 * CELL);
    sg_err("errors", "end");
    sg_destroy_context(&c);
    return 0;
}
