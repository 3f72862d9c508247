/* depth_funcs: each of the eight glDepthFunc functions. A red quad A at constant depth is drawn first (GL_LESS);
 * then, with the function under test, three horizontal green/cyan/magenta bands B, each crossing A's edges: one
 * behind A, one at exactly A's depth (constant z, so the same stored value) and one in front. Where a band leaves A
 * it is compared with the cleared depth 1.0. glDepthMask(GL_FALSE) and glDepthFunc state are checked too.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 64
#define H 64

/* z is eye z; glOrtho(...,-1,1) maps it to window depth (1 - z)/2, so larger z is nearer. */
static void scene(GLenum func)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDepthFunc(GL_LESS);
    glColor3f(1.0f, 0.0f, 0.0f);
    sg_quad(16.37f, 10.29f, 47.61f, 53.83f, 0.2f);
    glDepthFunc(func);
    glColor3f(0.0f, 1.0f, 0.0f);
    sg_quad(6.21f, 40.13f, 57.77f, 50.71f, -0.3f); /* behind A */
    glColor3f(0.0f, 1.0f, 1.0f);
    sg_quad(6.21f, 26.13f, 57.77f, 36.71f, 0.2f); /* same depth as A */
    glColor3f(1.0f, 0.0f, 1.0f);
    sg_quad(6.21f, 12.13f, 57.77f, 22.71f, 0.6f); /* in front of A */
}

int main(int argc, char **argv)
{
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    static const char *names[8] = {"never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always"};
    GLint v = -1;
    GLboolean mask = 7;
    int i;

    sg_init(argc, argv);
    sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClearDepth(1.0);

    glGetIntegerv(GL_DEPTH_FUNC, &v);
    sg_text("state", "default GL_DEPTH_FUNC: 0x%04x, enabled %d\n", (unsigned)v, (int)glIsEnabled(GL_DEPTH_TEST));

    /* Depth test disabled: the bands are simply drawn over A in order. */
    scene(GL_NEVER);
    sg_snapshot("disabled", W, H);

    glEnable(GL_DEPTH_TEST);
    for (i = 0; i < 8; i++) {
        scene(funcs[i]);
        sg_snapshot(names[i], W, H);
        glGetIntegerv(GL_DEPTH_FUNC, &v);
        sg_text("state", "%s: GL_DEPTH_FUNC 0x%04x\n", names[i], (unsigned)v);
    }

    /* glDepthMask(GL_FALSE): a near white quad is drawn without writing depth, so a farther yellow quad drawn after
     * it with GL_LESS still shows through where it overlaps; then with the mask back on, a blue quad at the white
     * quad's depth is drawn with GL_LESS and passes (the white one left no depth). */
    glDepthFunc(GL_LESS);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDepthMask(GL_FALSE);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &mask);
    sg_text("state", "GL_DEPTH_WRITEMASK after glDepthMask(GL_FALSE): %d\n", (int)mask);
    glColor3f(1, 1, 1);
    sg_quad(8.13f, 8.29f, 40.61f, 40.77f, 0.7f);
    glDepthMask(GL_TRUE);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &mask);
    sg_text("state", "GL_DEPTH_WRITEMASK after glDepthMask(GL_TRUE): %d\n", (int)mask);
    glColor3f(1, 1, 0);
    sg_quad(24.37f, 24.41f, 56.83f, 56.19f, -0.5f);
    glColor3f(0, 0, 1);
    sg_quad(4.17f, 30.23f, 20.59f, 60.71f, 0.7f);
    sg_snapshot("depth_mask", W, H);

    /* glDepthMask(GL_FALSE) also masks the depth clear: a quad written at depth 0.15 survives a masked
     * glClear(GL_DEPTH_BUFFER_BIT), so the farther magenta quad drawn afterwards fails where they overlap. */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(0, 1, 0);
    sg_quad(10.43f, 10.37f, 50.29f, 50.61f, 0.7f);
    glDepthMask(GL_FALSE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDepthMask(GL_TRUE);
    glColor3f(1, 0, 1);
    sg_quad(3.21f, 3.19f, 60.77f, 60.83f, 0.1f);
    sg_snapshot("masked_depth_clear", W, H);
    return 0;
}
