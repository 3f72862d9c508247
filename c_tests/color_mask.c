/* color_mask: glColorMask on clears and on drawing, per channel, including alpha (the image keeps alpha, so a
 * masked alpha shows). GL_COLOR_WRITEMASK is printed after each change.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 64
#define H 64

static void tri(void)
{
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.8f, 0.6f, 0.4f);
    glVertex2f(4.13f, 5.37f);
    glColor4f(0.2f, 1.0f, 0.9f, 0.7f);
    glVertex2f(59.71f, 11.29f);
    glColor4f(0.9f, 0.3f, 1.0f, 1.0f);
    glVertex2f(27.43f, 60.61f);
    glEnd();
}

static void mask_state(const char *label)
{
    GLboolean m[4] = {7, 7, 7, 7};
    glGetBooleanv(GL_COLOR_WRITEMASK, m);
    sg_text("state", "%s: GL_COLOR_WRITEMASK %d %d %d %d\n", label, m[0], m[1], m[2], m[3]);
}

int main(int argc, char **argv)
{
    static const GLboolean masks[6][4] = {
        {1, 1, 1, 1}, {1, 0, 0, 1}, {0, 1, 0, 0}, {0, 0, 1, 1}, {1, 1, 1, 0}, {0, 0, 0, 0},
    };
    static const char *names[6] = {"rgba", "r_a", "g", "b_a", "rgb", "none"};
    int i;

    sg_init(argc, argv);
    sg_make_context(W, H);
    sg_ortho_pixels(W, H);

    mask_state("default");
    for (i = 0; i < 6; i++) {
        char n[64];
        /* Clear everything to a known colour with all channels writable... */
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glClearColor(0.25f, 0.5f, 0.75f, 0.6f);
        glClear(GL_COLOR_BUFFER_BIT);
        /* ...then clear to (0,0,0,0) and draw with the mask under test: masked channels keep the first clear. */
        glColorMask(masks[i][0], masks[i][1], masks[i][2], masks[i][3]);
        mask_state(names[i]);
        glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        tri();
        snprintf(n, sizeof n, "mask_%s", names[i]);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        sg_snapshot(n, W, H);
    }
    return 0;
}
