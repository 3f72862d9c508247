/* tex_env_modes: every texture environment mode of GL 1.5 table 3.22/3.23 (GL_REPLACE, GL_MODULATE, GL_DECAL,
 * GL_BLEND, GL_ADD) × every base format (GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB,
 * GL_RGBA), on cells with smooth translucent vertex colours and a texture environment colour; the colour buffer's
 * alpha is compared too. Then the same cells with a secondary colour (GL_COLOR_SUM) and linear fog after
 * texturing.
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define CELL 12
#define W (6 * CELL)
#define H (5 * CELL)

static GLubyte rgba[4 * 4 * 4];

int main(int argc, char **argv)
{
    static const GLenum formats[6] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA};
    static const GLenum modes[5] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD};
    static const GLfloat env[4] = {0.2f, 0.7f, 0.45f, 0.6f};
    GLuint tex[6];
    int i, f, m, pass;
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    for (i = 0; i < 16; i++) {
        rgba[4 * i + 0] = (GLubyte)(i * 16 + 8);
        rgba[4 * i + 1] = (GLubyte)(255 - i * 13);
        rgba[4 * i + 2] = (GLubyte)((i * 71) & 255);
        rgba[4 * i + 3] = (GLubyte)(40 + i * 12);
    }
    glGenTextures(6, tex);
    for (f = 0; f < 6; f++) {
        glBindTexture(GL_TEXTURE_2D, tex[f]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)formats[f], 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    }
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env);
    glEnable(GL_TEXTURE_2D);
    sg_ortho_pixels(W, H);
    glShadeModel(GL_SMOOTH);
    for (pass = 0; pass < 2; pass++) {
        if (pass == 1) {
            glEnable(GL_COLOR_SUM);
            glSecondaryColor3f(0.1f, 0.05f, 0.3f);
            glEnable(GL_FOG);
            glFogi(GL_FOG_MODE, GL_LINEAR);
            glFogf(GL_FOG_START, -1.0f);
            glFogf(GL_FOG_END, 1.5f);
        }
        glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
        glClear(GL_COLOR_BUFFER_BIT);
        for (f = 0; f < 6; f++) {
            glBindTexture(GL_TEXTURE_2D, tex[f]);
            for (m = 0; m < 5; m++) {
                float x0 = (float)(f * CELL), y0 = (float)(m * CELL);
                glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)modes[m]);
                glBegin(GL_QUADS);
                glColor4f(1.0f, 0.5f, 0.2f, 0.9f); glTexCoord2f(0.0f, 0.0f); glVertex2f(x0, y0);
                glColor4f(0.3f, 1.0f, 0.6f, 0.5f); glTexCoord2f(1.0f, 0.0f); glVertex2f(x0 + CELL, y0);
                glColor4f(0.5f, 0.2f, 1.0f, 0.2f); glTexCoord2f(1.0f, 1.0f); glVertex2f(x0 + CELL, y0 + CELL);
                glColor4f(0.9f, 0.9f, 0.9f, 1.0f); glTexCoord2f(0.0f, 1.0f); glVertex2f(x0, y0 + CELL);
                glEnd();
            }
        }
        sg_snapshot(pass == 0 ? "modes" : "modes_sum_fog", W, H);
    }
    sg_err("errors", "end");
    sg_destroy_context(&c);
    return 0;
}
