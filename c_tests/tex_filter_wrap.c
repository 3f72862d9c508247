/* tex_filter_wrap: every minification filter (with the matching magnification filter) × every wrap mode
 * (GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT, with a border colour) on a
 * magnified, a minified and a perspective plane whose coordinates run past [0, 1]; a 16×16 texture with distinct
 * texels and a full mipmap chain of its box-filtered levels (GL_GENERATE_MIPMAP).
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define CELL 24
#define W (5 * CELL)
#define H (3 * CELL)

static GLubyte image[16 * 16 * 4];

static void plane(int col, int row)
{
    float x0 = (float)(col * CELL), y0 = (float)(row * CELL), x1 = x0 + CELL, y1 = y0 + CELL;
    glBegin(GL_QUADS);
    if (row == 0) { /* magnified: 1.5 repeats over 24 pixels of a 16-texel texture */
        glTexCoord2f(-0.3f, -0.3f); glVertex2f(x0, y0);
        glTexCoord2f(0.4f, -0.3f); glVertex2f(x1, y0);
        glTexCoord2f(0.4f, 0.4f); glVertex2f(x1, y1);
        glTexCoord2f(-0.3f, 0.4f); glVertex2f(x0, y1);
    } else if (row == 1) { /* minified: 4 repeats over 24 pixels */
        glTexCoord2f(-1.6f, -1.3f); glVertex2f(x0, y0);
        glTexCoord2f(2.4f, -1.3f); glVertex2f(x1, y0);
        glTexCoord2f(2.4f, 2.7f); glVertex2f(x1, y1);
        glTexCoord2f(-1.6f, 2.7f); glVertex2f(x0, y1);
    } else { /* perspective: q varies along the plane */
        glTexCoord4f(-1.0f, -1.0f, 0.0f, 1.0f); glVertex2f(x0, y0);
        glTexCoord4f(2.0f * 0.25f, -1.0f * 0.25f, 0.0f, 0.25f); glVertex2f(x1, y0);
        glTexCoord4f(2.0f * 0.25f, 2.0f * 0.25f, 0.0f, 0.25f); glVertex2f(x1, y1);
        glTexCoord4f(-1.0f, 2.0f, 0.0f, 1.0f); glVertex2f(x0, y1);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLenum wraps[5] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};
    static const GLenum mins[6] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                   GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
    static const char *names[6] = {"nearest", "linear", "nearest_mipmap_nearest", "linear_mipmap_nearest",
                                   "nearest_mipmap_linear", "linear_mipmap_linear"};
    static const GLfloat border[4] = {0.9f, 0.2f, 0.6f, 1.0f};
    int i, f, w, r;
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    for (i = 0; i < 16 * 16; i++) {
        int x = i % 16, y = i / 16;
        image[4 * i + 0] = (GLubyte)(x * 17);
        image[4 * i + 1] = (GLubyte)(y * 17);
        image[4 * i + 2] = (GLubyte)(((x + y) & 1) ? 255 : 0);
        image[4 * i + 3] = 255;
    }
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    /* The default environment, GL_MODULATE, with the default white colour: the texture as sampled. */
    glEnable(GL_TEXTURE_2D);
    sg_ortho_pixels(W, H);
    for (f = 0; f < 6; f++) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mins[f]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (f == 0 || f == 2 || f == 4) ? GL_NEAREST : GL_LINEAR);
        glClear(GL_COLOR_BUFFER_BIT);
        for (w = 0; w < 5; w++) {
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wraps[w]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wraps[w]);
            for (r = 0; r < 3; r++)
                plane(w, r);
        }
        sg_snapshot(names[f], W, H);
    }
    sg_err("errors", "end");
    sg_destroy_context(&c);
    return 0;
}
