/* logic_ops: the sixteen glLogicOp ops (GL_COLOR_LOGIC_OP) of a smooth-shaded quad over a gradient, each with all
 * channels and with a colour mask; the logic op replaces blending while both are enabled, and blending resumes
 * when it is disabled. GL_LOGIC_OP_MODE printed after each.
 * softgl-test: max-diff=0 coverage=0 */
#include "common.h"

#define CELL 8
#define W (16 * CELL)
#define H (3 * CELL)

static const GLenum ops[16] = {
    GL_CLEAR, GL_AND, GL_AND_REVERSE, GL_COPY, GL_AND_INVERTED, GL_NOOP, GL_XOR, GL_OR,
    GL_NOR, GL_EQUIV, GL_INVERT, GL_OR_REVERSE, GL_COPY_INVERTED, GL_OR_INVERTED, GL_NAND, GL_SET,
};

static void quad(float x0, float y0, float x1, float y1, int src)
{
    glBegin(GL_QUADS);
    glColor4f(src ? 0.9f : 0.2f, 0.4f, src ? 0.1f : 0.8f, src ? 0.3f : 0.7f);
    glVertex2f(x0, y0);
    glColor4f(0.6f, src ? 1.0f : 0.1f, 0.5f, src ? 0.9f : 0.25f);
    glVertex2f(x1, y0);
    glColor4f(src ? 0.05f : 1.0f, 0.7f, 0.95f, 0.55f);
    glVertex2f(x1, y1);
    glColor4f(0.35f, src ? 0.15f : 0.9f, src ? 0.8f : 0.3f, src ? 0.0f : 1.0f);
    glVertex2f(x0, y1);
    glEnd();
}

int main(int argc, char **argv)
{
    int i, row;
    sg_init(argc, argv);
    sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    quad(0, 0, W, H, 0);

    glEnable(GL_COLOR_LOGIC_OP);
    /* Blending is on too: the logic op replaces it. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    for (row = 0; row < 2; row++) {
        if (row == 1)
            glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
        for (i = 0; i < 16; i++) {
            glLogicOp(ops[i]);
            if (row == 0)
                sg_geti("state", "GL_LOGIC_OP_MODE", GL_LOGIC_OP_MODE, 1);
            quad((float)(i * CELL), (float)(row * CELL), (float)(i * CELL + CELL), (float)(row * CELL + CELL), 1);
        }
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    /* Blending again once the logic op is off. */
    glDisable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    quad(0, 2 * CELL, W / 2, 3 * CELL, 1);
    glEnable(GL_INDEX_LOGIC_OP);
    glDisable(GL_BLEND);
    quad(W / 2, 2 * CELL, W, 3 * CELL, 1);
    sg_geti("state", "GL_COLOR_LOGIC_OP", GL_COLOR_LOGIC_OP, 1);
    sg_geti("state", "GL_INDEX_LOGIC_OP", GL_INDEX_LOGIC_OP, 1);
    sg_geti("state", "GL_LOGIC_OP", GL_LOGIC_OP, 1);
    sg_snapshot("logic", W, H);
    sg_err("state", "end");
    return 0;
}
