/* tex_mirror_clamp: EXT_texture_mirror_clamp's wrap modes (GL_MIRROR_CLAMP_EXT, GL_MIRROR_CLAMP_TO_EDGE_EXT,
 * GL_MIRROR_CLAMP_TO_BORDER_EXT, which Mesa 22 accepts for llvmpipe and lists in GL_EXTENSIONS) on s and t, with
 * GL_NEAREST and GL_LINEAR, on a magnified, a minified and a perspective plane whose coordinates run over
 * [-2, 2], for a 16×16 and a 12×10 texture with a border colour, and mipmapped (NEAREST_MIPMAP_NEAREST,
 * LINEAR_MIPMAP_LINEAR); and the wrap modes read back.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#ifndef GL_MIRROR_CLAMP_EXT
#define GL_MIRROR_CLAMP_EXT 0x8742
#define GL_MIRROR_CLAMP_TO_EDGE_EXT 0x8743
#define GL_MIRROR_CLAMP_TO_BORDER_EXT 0x8912
#endif

#define CELL 24
#define W (6 * CELL)
#define H (3 * CELL)

static void plane(int col, int row)
{
    float x0 = (float)(col * CELL), y0 = (float)(row * CELL), x1 = x0 + CELL, y1 = y0 + CELL;
    glBegin(GL_QUADS);
    if (row == 0) { /* magnified around the origin, where the mirror folds */
        glTexCoord2f(-0.4f, -0.3f); glVertex2f(x0, y0);
        glTexCoord2f(0.35f, -0.3f); glVertex2f(x1, y0);
        glTexCoord2f(0.35f, 0.45f); glVertex2f(x1, y1);
        glTexCoord2f(-0.4f, 0.45f); glVertex2f(x0, y1);
    } else if (row == 1) { /* minified over [-2, 2] */
        glTexCoord2f(-2.0f, -1.7f); glVertex2f(x0, y0);
        glTexCoord2f(2.0f, -1.7f); glVertex2f(x1, y0);
        glTexCoord2f(2.0f, 2.1f); glVertex2f(x1, y1);
        glTexCoord2f(-2.0f, 2.1f); glVertex2f(x0, y1);
    } else { /* perspective */
        glTexCoord4f(-1.5f, -1.2f, 0.0f, 1.0f); glVertex2f(x0, y0);
        glTexCoord4f(1.8f * 0.3f, -1.2f * 0.3f, 0.0f, 0.3f); glVertex2f(x1, y0);
        glTexCoord4f(1.8f * 0.3f, 1.6f * 0.3f, 0.0f, 0.3f); glVertex2f(x1, y1);
        glTexCoord4f(-1.5f, 1.6f, 0.0f, 1.0f); glVertex2f(x0, y1);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLenum wraps[3] = {GL_MIRROR_CLAMP_EXT, GL_MIRROR_CLAMP_TO_EDGE_EXT, GL_MIRROR_CLAMP_TO_BORDER_EXT};
    static const GLfloat border[4] = {0.9f, 0.2f, 0.6f, 0.5f};
    static GLubyte image[16 * 16 * 4];
    static const int sizes[2][2] = {{16, 16}, {12, 10}};
    int i, k, w, f, r;
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    for (k = 0; k < 2; k++) {
        int tw = sizes[k][0], th = sizes[k][1];
        char name[32];
        for (i = 0; i < tw * th; i++) {
            int x = i % tw, y = i / tw;
            image[4 * i + 0] = (GLubyte)(x * 255 / (tw - 1));
            image[4 * i + 1] = (GLubyte)(y * 255 / (th - 1));
            image[4 * i + 2] = (GLubyte)(((x + y) & 1) ? 230 : 20);
            image[4 * i + 3] = (GLubyte)(255 - x * 7);
        }
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, tw, th, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        glEnable(GL_TEXTURE_2D);
        glClear(GL_COLOR_BUFFER_BIT);
        for (w = 0; w < 3; w++) {
            GLint got[2] = {0, 0};
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)wraps[w]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)wraps[w]);
            glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &got[0]);
            glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, &got[1]);
            sg_text("wraps", "0x%04x: 0x%04x 0x%04x error 0x%04x\n", (unsigned)wraps[w], (unsigned)got[0],
                    (unsigned)got[1], (unsigned)glGetError());
            for (f = 0; f < 2; f++) {
                GLint filter = f ? GL_LINEAR : GL_NEAREST;
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
                for (r = 0; r < 3; r++)
                    plane(w * 2 + f, r);
            }
        }
        glDisable(GL_TEXTURE_2D);
        snprintf(name, sizeof name, "mirror_%dx%d", tw, th);
        sg_snapshot(name, W, H);
    }
    /* Mipmapped (generated levels of the 16×16 image): GL_NEAREST_MIPMAP_NEAREST and GL_LINEAR_MIPMAP_LINEAR. */
    for (i = 0; i < 16 * 16; i++) {
        int x = i % 16, y = i / 16;
        image[4 * i + 0] = (GLubyte)(x * 17);
        image[4 * i + 1] = (GLubyte)(y * 17);
        image[4 * i + 2] = (GLubyte)(((x + y) & 1) ? 230 : 20);
        image[4 * i + 3] = (GLubyte)(255 - x * 7);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glEnable(GL_TEXTURE_2D);
    glClear(GL_COLOR_BUFFER_BIT);
    for (w = 0; w < 3; w++) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)wraps[w]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)wraps[w]);
        for (f = 0; f < 2; f++) {
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, f ? GL_LINEAR : GL_NEAREST);
            for (r = 0; r < 3; r++)
                plane(w * 2 + f, r);
        }
    }
    glDisable(GL_TEXTURE_2D);
    sg_snapshot("mirror_mipmap", W, H);
    /* The modes on GL_TEXTURE_WRAP_R of a 3D texture, and a bad mode, read back. */
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_MIRROR_CLAMP_TO_BORDER_EXT);
    sg_err("wraps", "3d wrap r");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_MIRROR_CLAMP_EXT + 7);
    sg_err("wraps", "bad wrap");
    sg_err("wraps", "end");
    sg_destroy_context(&c);
    return 0;
}
