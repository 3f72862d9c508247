/* blend_factors: every source x destination factor pair of glBlendFunc (the fifteen GL 1.4 factors, so
 * GL_SRC_ALPHA_SATURATE and the constant-colour ones too) as a grid of cells, each a smooth-shaded quad of varying
 * colour and alpha blended over a gradient of varying colour and alpha, with a blend colour. The image keeps
 * alpha, so the alpha channel's blending shows. A second image repeats the grid with glBlendFuncSeparate (the
 * alpha factors reversed), and a third with a read colour mask.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define NF 15
#define CELL 9
#define W (NF * CELL)
#define H (NF * CELL)

static const GLenum factors[NF] = {
    GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA,
    GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA_SATURATE, GL_CONSTANT_COLOR,
    GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA,
};

/* The destination: a gradient over the whole image, drawn without blending. */
static void gradient(void)
{
    glDisable(GL_BLEND);
    glBegin(GL_QUADS);
    glColor4f(0.9f, 0.1f, 0.3f, 0.2f);
    glVertex2f(0, 0);
    glColor4f(0.2f, 0.8f, 0.1f, 0.9f);
    glVertex2f(W, 0);
    glColor4f(0.4f, 0.6f, 1.0f, 0.55f);
    glVertex2f(W, H);
    glColor4f(0.05f, 0.35f, 0.7f, 1.0f);
    glVertex2f(0, H);
    glEnd();
}

/* The source of cell (i, j): colours varying across the cell, alpha from 0 to 1. */
static void cell(int i, int j)
{
    float x0 = (float)(i * CELL), y0 = (float)(j * CELL), x1 = x0 + CELL, y1 = y0 + CELL;
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.5f, 0.0f, 0.0f);
    glVertex2f(x0, y0);
    glColor4f(0.3f, 1.0f, 0.6f, 0.45f);
    glVertex2f(x1, y0);
    glColor4f(0.0f, 0.2f, 0.9f, 1.0f);
    glVertex2f(x1, y1);
    glColor4f(0.75f, 0.25f, 0.5f, 0.7f);
    glVertex2f(x0, y1);
    glEnd();
}

static void grid(int separate)
{
    int i, j;
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    gradient();
    glEnable(GL_BLEND);
    for (j = 0; j < NF; j++)
        for (i = 0; i < NF; i++) {
            if (separate)
                glBlendFuncSeparate(factors[i], factors[j], factors[j], factors[i]);
            else
                glBlendFunc(factors[i], factors[j]);
            cell(i, j);
        }
    glDisable(GL_BLEND);
}

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    glBlendColor(0.3f, 0.65f, 0.9f, 0.4f);

    grid(0);
    sg_snapshot("func", W, H);
    grid(1);
    sg_snapshot("separate", W, H);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    grid(0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    sg_snapshot("masked", W, H);
    sg_text("state", "error 0x%04x\n", (unsigned)glGetError());
    return 0;
}
