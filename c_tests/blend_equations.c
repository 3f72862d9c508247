/* blend_equations: the five blend equations (GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN,
 * GL_MAX), each with several factor pairs and blend colours, and glBlendEquationSeparate with every colour x alpha
 * pair, over a gradient; then blending's state as glGet returns it (defaults, after each command, glPushAttrib
 * with GL_COLOR_BUFFER_BIT and GL_ENABLE_BIT, a display list) and Mesa's errors (bad enums, between glBegin and
 * glEnd).
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define NE 5
#define CELL 10
#define W (NE * CELL)
#define H (NE * CELL)

static const GLenum eqs[NE] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};

static void gradient(void)
{
    glDisable(GL_BLEND);
    glBegin(GL_QUADS);
    glColor4f(0.1f, 0.9f, 0.4f, 0.8f);
    glVertex2f(0, 0);
    glColor4f(0.7f, 0.2f, 0.3f, 0.1f);
    glVertex2f(W, 0);
    glColor4f(1.0f, 1.0f, 0.0f, 0.6f);
    glVertex2f(W, H);
    glColor4f(0.3f, 0.0f, 0.9f, 0.35f);
    glVertex2f(0, H);
    glEnd();
}

static void cell(int i, int j)
{
    float x0 = (float)(i * CELL), y0 = (float)(j * CELL), x1 = x0 + CELL, y1 = y0 + CELL;
    glBegin(GL_QUADS);
    glColor4f(0.95f, 0.45f, 0.05f, 0.15f);
    glVertex2f(x0, y0);
    glColor4f(0.2f, 0.9f, 0.7f, 0.5f);
    glVertex2f(x1, y0);
    glColor4f(0.05f, 0.3f, 1.0f, 0.95f);
    glVertex2f(x1, y1);
    glColor4f(0.6f, 0.1f, 0.55f, 0.75f);
    glVertex2f(x0, y1);
    glEnd();
}

static void state(const char *label)
{
    sg_text("state", "-- %s\n", label);
    sg_geti("state", "GL_BLEND", GL_BLEND, 1);
    sg_geti("state", "GL_BLEND_SRC", GL_BLEND_SRC, 1);
    sg_geti("state", "GL_BLEND_DST", GL_BLEND_DST, 1);
    sg_geti("state", "GL_BLEND_SRC_RGB", GL_BLEND_SRC_RGB, 1);
    sg_geti("state", "GL_BLEND_DST_RGB", GL_BLEND_DST_RGB, 1);
    sg_geti("state", "GL_BLEND_SRC_ALPHA", GL_BLEND_SRC_ALPHA, 1);
    sg_geti("state", "GL_BLEND_DST_ALPHA", GL_BLEND_DST_ALPHA, 1);
    sg_geti("state", "GL_BLEND_EQUATION", GL_BLEND_EQUATION, 1);
    sg_geti("state", "GL_BLEND_EQUATION_ALPHA", GL_BLEND_EQUATION_ALPHA, 1);
    sg_getf("state", "GL_BLEND_COLOR", GL_BLEND_COLOR, 4);
    sg_geti("state", "GL_BLEND_COLOR (int)", GL_BLEND_COLOR, 4);
    sg_geti("state", "GL_COLOR_LOGIC_OP", GL_COLOR_LOGIC_OP, 1);
    sg_geti("state", "GL_INDEX_LOGIC_OP", GL_INDEX_LOGIC_OP, 1);
    sg_geti("state", "GL_LOGIC_OP_MODE", GL_LOGIC_OP_MODE, 1);
    sg_geti("state", "GL_ALPHA_TEST", GL_ALPHA_TEST, 1);
    sg_geti("state", "GL_ALPHA_TEST_FUNC", GL_ALPHA_TEST_FUNC, 1);
    sg_getf("state", "GL_ALPHA_TEST_REF", GL_ALPHA_TEST_REF, 1);
    sg_geti("state", "GL_ALPHA_TEST_REF (int)", GL_ALPHA_TEST_REF, 1);
    sg_geti("state", "GL_DITHER", GL_DITHER, 1);
    sg_text("state", "glIsEnabled blend %d alpha %d clo %d ilo %d\n", glIsEnabled(GL_BLEND), glIsEnabled(GL_ALPHA_TEST),
            glIsEnabled(GL_COLOR_LOGIC_OP), glIsEnabled(GL_INDEX_LOGIC_OP));
}

static void errors(void)
{
    GLuint list;
    glBlendFunc(0x1234, GL_ONE);
    sg_err("state", "glBlendFunc(bad, ONE)");
    glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE);
    sg_err("state", "glBlendFunc(ONE, SRC_ALPHA_SATURATE)");
    glBlendFunc(GL_SRC1_ALPHA, GL_ONE_MINUS_SRC1_COLOR);
    sg_err("state", "glBlendFunc(SRC1_ALPHA, ONE_MINUS_SRC1_COLOR)");
    state("SRC1 factors");
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ALPHA);
    sg_err("state", "glBlendFuncSeparate(.., GL_ALPHA)");
    glBlendEquation(GL_LOGIC_OP);
    sg_err("state", "glBlendEquation(GL_LOGIC_OP)");
    glBlendEquation(0);
    sg_err("state", "glBlendEquation(0)");
    glBlendEquationSeparate(GL_MIN, GL_BLEND_EQUATION);
    sg_err("state", "glBlendEquationSeparate(MIN, bad)");
    glLogicOp(GL_SET + 1);
    sg_err("state", "glLogicOp(bad)");
    glAlphaFunc(GL_NEVER - 1, 0.5f);
    sg_err("state", "glAlphaFunc(bad)");
    glBegin(GL_TRIANGLES);
    glBlendFunc(GL_ONE, GL_ONE);
    glBlendColor(1, 1, 1, 1);
    glLogicOp(GL_XOR);
    glEnd();
    sg_err("state", "blend commands between glBegin and glEnd");
    glBegin(GL_TRIANGLES);
    glBlendFunc(0x1234, GL_ONE);
    glEnd();
    sg_err("state", "glBlendFunc(bad) between glBegin and glEnd");
    state("after errors");

    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBlendFuncSeparate(GL_DST_COLOR, GL_SRC_COLOR, GL_ONE, GL_ONE_MINUS_DST_ALPHA);
    glBlendEquationSeparate(GL_FUNC_REVERSE_SUBTRACT, GL_MAX);
    glBlendColor(0.125f, 0.25f, 0.5f, 1.0f);
    glAlphaFunc(GL_NOTEQUAL, 0.75f);
    glLogicOp(GL_NAND);
    glEnable(GL_COLOR_LOGIC_OP);
    glBlendFunc(GL_ONE, 0x1234);
    glEndList();
    sg_err("state", "glEndList");
    state("list compiled, not run");
    glCallList(list);
    sg_err("state", "glCallList");
    state("list run");
}

int main(int argc, char **argv)
{
    int i, j;
    sg_init(argc, argv);
    sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    state("defaults");

    /* Each equation (rows) with five factor pairs and blend colours (columns). */
    {
        static const GLenum pairs[NE][2] = {
            {GL_ONE, GL_ONE},
            {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA},
            {GL_DST_COLOR, GL_SRC_COLOR},
            {GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA},
            {GL_SRC_ALPHA_SATURATE, GL_DST_ALPHA},
        };
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        gradient();
        glEnable(GL_BLEND);
        for (j = 0; j < NE; j++)
            for (i = 0; i < NE; i++) {
                glBlendEquation(eqs[j]);
                glBlendFunc(pairs[i][0], pairs[i][1]);
                glBlendColor(0.2f * (float)i, 0.9f - 0.15f * (float)j, 0.5f, 0.1f + 0.2f * (float)i);
                cell(i, j);
            }
        sg_snapshot("equations", W, H);
    }
    state("after the equations");

    /* glBlendEquationSeparate: colour equation by column, alpha equation by row. */
    glDisable(GL_BLEND);
    glClear(GL_COLOR_BUFFER_BIT);
    gradient();
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_ALPHA);
    glBlendColor(0.8f, 0.4f, 0.6f, 0.3f);
    for (j = 0; j < NE; j++)
        for (i = 0; i < NE; i++) {
            glBlendEquationSeparate(eqs[i], eqs[j]);
            cell(i, j);
        }
    sg_snapshot("separate", W, H);
    state("after glBlendEquationSeparate");

    /* Attribute groups. */
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glDisable(GL_BLEND);
    glBlendFunc(GL_ZERO, GL_ZERO);
    glBlendEquation(GL_FUNC_ADD);
    glBlendColor(1, 1, 1, 1);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_LESS, 0.25f);
    glLogicOp(GL_INVERT);
    glEnable(GL_INDEX_LOGIC_OP);
    glDisable(GL_DITHER);
    state("changed under GL_COLOR_BUFFER_BIT");
    glPopAttrib();
    state("popped GL_COLOR_BUFFER_BIT");
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_BLEND);
    glEnable(GL_ALPHA_TEST);
    glEnable(GL_COLOR_LOGIC_OP);
    glBlendFunc(GL_ONE, GL_ONE);
    glPopAttrib();
    state("popped GL_ENABLE_BIT");

    glBlendColor(-1.0f, 2.0f, 0.3f, 0.7f);
    glAlphaFunc(GL_GEQUAL, 1.5f);
    state("clamped values");
    glAlphaFunc(GL_GEQUAL, -0.5f);
    sg_getf("state", "GL_ALPHA_TEST_REF after -0.5", GL_ALPHA_TEST_REF, 1);

    errors();
    return 0;
}
