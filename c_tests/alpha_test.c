/* alpha_test: glAlphaFunc's eight functions with references on a byte value, halfway between two, 0, 1 and out of
 * range (clamped), each over fragments whose alpha steps through the values around the reference (points at
 * exact alphas, and a smooth-shaded quad); then the alpha test with the depth test (failing fragments write no
 * depth), with smooth points (the coverage-scaled alpha is tested), with blending, and with glColorMask(all
 * false) (the test still decides the depth writes). State printed after each change.
 * softgl-test: max-diff=0 coverage=0 */
#include "common.h"

#define W 64
#define NREF 5
#define H (8 * NREF * 2 + 24)

static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
static const float refs[NREF] = {100.0f / 255.0f, 100.5f / 255.0f, 0.0f, 1.0f, 1.7f};

int main(int argc, char **argv)
{
    int f, r, i;
    sg_init(argc, argv);
    sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    glClearColor(0.0f, 0.0f, 0.2f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glEnable(GL_ALPHA_TEST);
    for (f = 0; f < 8; f++)
        for (r = 0; r < NREF; r++) {
            float y = (float)((f * NREF + r) * 2);
            float ref = refs[r] > 1.0f ? 1.0f : refs[r];
            glAlphaFunc(funcs[f], refs[r]);
            /* Row 1: points whose alpha steps by half a byte from 16 bytes below the reference. */
            glBegin(GL_POINTS);
            for (i = 0; i < W; i++) {
                float a = ref + ((float)i - 32.0f) * 0.5f / 255.0f;
                glColor4f(1.0f, 0.5f + 0.5f * (float)f / 8.0f, (float)r / NREF, a);
                glVertex2f((float)i + 0.5f, y + 0.5f);
            }
            glEnd();
            /* Row 2: a smooth alpha ramp across the reference. */
            glBegin(GL_QUADS);
            glColor4f(0.2f, 1.0f, 0.4f, ref - 0.1f);
            glVertex2f(0, y + 1);
            glColor4f(0.2f, 1.0f, 0.4f, ref + 0.1f);
            glVertex2f(W, y + 1);
            glVertex2f(W, y + 2);
            glColor4f(0.2f, 1.0f, 0.4f, ref - 0.1f);
            glVertex2f(0, y + 2);
            glEnd();
        }
    sg_geti("state", "GL_ALPHA_TEST_FUNC", GL_ALPHA_TEST_FUNC, 1);
    sg_getf("state", "GL_ALPHA_TEST_REF", GL_ALPHA_TEST_REF, 1);

    /* Depth: a half-transparent ramp in front (alpha test GL_GREATER 0.5) keeps the quad behind visible where it
     * fails. */
    {
        float y0 = (float)(8 * NREF * 2);
        glEnable(GL_DEPTH_TEST);
        glAlphaFunc(GL_GREATER, 0.5f);
        glBegin(GL_QUADS);
        glColor4f(1.0f, 1.0f, 0.0f, 0.0f);
        glVertex3f(0, y0, 0.5f);
        glColor4f(1.0f, 1.0f, 0.0f, 1.0f);
        glVertex3f(W, y0, 0.5f);
        glVertex3f(W, y0 + 8, 0.5f);
        glColor4f(1.0f, 1.0f, 0.0f, 0.0f);
        glVertex3f(0, y0 + 8, 0.5f);
        glEnd();
        /* The same with no colour written: only the depth shows, through the quad behind. */
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glBegin(GL_QUADS);
        glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
        glVertex3f(0, y0 + 8, 0.5f);
        glColor4f(1.0f, 1.0f, 1.0f, 0.0f);
        glVertex3f(W, y0 + 8, 0.5f);
        glVertex3f(W, y0 + 16, 0.5f);
        glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
        glVertex3f(0, y0 + 16, 0.5f);
        glEnd();
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glAlphaFunc(GL_ALWAYS, 0.0f);
        glColor4f(0.0f, 0.6f, 1.0f, 1.0f);
        glRectf(0, y0, W, y0 + 16);
        glDisable(GL_DEPTH_TEST);

        /* Smooth points (the alpha is scaled by the coverage before the test) and blending after the test. */
        glEnable(GL_POINT_SMOOTH);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glAlphaFunc(GL_GEQUAL, 0.3f);
        glPointSize(5.0f);
        glBegin(GL_POINTS);
        for (i = 0; i < 8; i++) {
            glColor4f(1.0f, 0.3f, 0.1f, 0.4f + 0.08f * (float)i);
            glVertex2f(4.0f + 7.7f * (float)i + 0.1f * (float)i, y0 + 20.3f);
        }
        glEnd();
        glDisable(GL_POINT_SMOOTH);
        glDisable(GL_BLEND);
    }
    glDisable(GL_ALPHA_TEST);
    sg_geti("state", "GL_ALPHA_TEST", GL_ALPHA_TEST, 1);
    sg_snapshot("alpha", W, H);
    sg_err("state", "end");
    return 0;
}
