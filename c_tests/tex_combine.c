/* tex_combine: GL_COMBINE (GL 1.3, GL_SUBTRACT of GL 1.4) on two units: unit 0 modulates a texture with the
 * vertex colour, unit 1 combines its own texture, the previous unit's result, the primary colour, the constant
 * colour and unit 0's texture (the GL_TEXTURE0 crossbar source of GL 1.4), one cell per setting: every
 * GL_COMBINE_RGB and GL_COMBINE_ALPHA function, every operand, GL_RGB_SCALE and GL_ALPHA_SCALE of 1, 2 and 4.
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define CELL 8
#define COLS 8
#define W (COLS * CELL)

struct setting {
    GLenum rgb, alpha;
    GLenum src_rgb[3], op_rgb[3];
    GLenum src_a[3], op_a[3];
    float scale_rgb, scale_a;
};

static const struct setting settings[] = {
    {GL_REPLACE, GL_REPLACE, {GL_TEXTURE, 0, 0}, {GL_SRC_COLOR, 0, 0}, {GL_TEXTURE, 0, 0}, {GL_SRC_ALPHA, 0, 0}, 1, 1},
    {GL_REPLACE, GL_REPLACE, {GL_PREVIOUS, 0, 0}, {GL_ONE_MINUS_SRC_COLOR, 0, 0}, {GL_PRIMARY_COLOR, 0, 0}, {GL_ONE_MINUS_SRC_ALPHA, 0, 0}, 2, 1},
    {GL_REPLACE, GL_REPLACE, {GL_CONSTANT, 0, 0}, {GL_SRC_ALPHA, 0, 0}, {GL_CONSTANT, 0, 0}, {GL_SRC_ALPHA, 0, 0}, 1, 4},
    {GL_REPLACE, GL_REPLACE, {GL_TEXTURE0, 0, 0}, {GL_ONE_MINUS_SRC_ALPHA, 0, 0}, {GL_TEXTURE0, 0, 0}, {GL_SRC_ALPHA, 0, 0}, 1, 1},
    {GL_MODULATE, GL_MODULATE, {GL_TEXTURE, GL_PREVIOUS, 0}, {GL_SRC_COLOR, GL_SRC_COLOR, 0}, {GL_TEXTURE, GL_PREVIOUS, 0}, {GL_SRC_ALPHA, GL_SRC_ALPHA, 0}, 1, 1},
    {GL_MODULATE, GL_MODULATE, {GL_TEXTURE, GL_CONSTANT, 0}, {GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, 0}, {GL_PRIMARY_COLOR, GL_TEXTURE, 0}, {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, 0}, 4, 2},
    {GL_ADD, GL_ADD, {GL_TEXTURE, GL_PREVIOUS, 0}, {GL_SRC_COLOR, GL_SRC_COLOR, 0}, {GL_TEXTURE, GL_PREVIOUS, 0}, {GL_SRC_ALPHA, GL_SRC_ALPHA, 0}, 1, 1},
    {GL_ADD, GL_ADD, {GL_PRIMARY_COLOR, GL_CONSTANT, 0}, {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, 0}, {GL_CONSTANT, GL_TEXTURE, 0}, {GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA, 0}, 2, 1},
    {GL_ADD_SIGNED, GL_ADD_SIGNED, {GL_TEXTURE, GL_PREVIOUS, 0}, {GL_SRC_COLOR, GL_SRC_COLOR, 0}, {GL_TEXTURE, GL_PREVIOUS, 0}, {GL_SRC_ALPHA, GL_SRC_ALPHA, 0}, 1, 1},
    {GL_ADD_SIGNED, GL_ADD_SIGNED, {GL_TEXTURE0, GL_CONSTANT, 0}, {GL_SRC_COLOR, GL_SRC_ALPHA, 0}, {GL_PRIMARY_COLOR, GL_TEXTURE, 0}, {GL_SRC_ALPHA, GL_SRC_ALPHA, 0}, 2, 4},
    {GL_INTERPOLATE, GL_INTERPOLATE, {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT}, {GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA}, {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT}, {GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA}, 1, 1},
    {GL_INTERPOLATE, GL_INTERPOLATE, {GL_PREVIOUS, GL_TEXTURE, GL_PRIMARY_COLOR}, {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_COLOR}, {GL_PREVIOUS, GL_TEXTURE, GL_PRIMARY_COLOR}, {GL_SRC_ALPHA, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA}, 2, 1},
    {GL_SUBTRACT, GL_SUBTRACT, {GL_TEXTURE, GL_PREVIOUS, 0}, {GL_SRC_COLOR, GL_SRC_COLOR, 0}, {GL_TEXTURE, GL_PREVIOUS, 0}, {GL_SRC_ALPHA, GL_SRC_ALPHA, 0}, 1, 1},
    {GL_SUBTRACT, GL_SUBTRACT, {GL_PREVIOUS, GL_TEXTURE0, 0}, {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, 0}, {GL_CONSTANT, GL_PRIMARY_COLOR, 0}, {GL_SRC_ALPHA, GL_SRC_ALPHA, 0}, 4, 2},
    {GL_DOT3_RGB, GL_MODULATE, {GL_TEXTURE, GL_PREVIOUS, 0}, {GL_SRC_COLOR, GL_SRC_COLOR, 0}, {GL_TEXTURE, GL_PREVIOUS, 0}, {GL_SRC_ALPHA, GL_SRC_ALPHA, 0}, 1, 1},
    {GL_DOT3_RGB, GL_REPLACE, {GL_TEXTURE, GL_CONSTANT, 0}, {GL_SRC_COLOR, GL_SRC_COLOR, 0}, {GL_PRIMARY_COLOR, 0, 0}, {GL_SRC_ALPHA, 0, 0}, 2, 1},
    {GL_DOT3_RGBA, GL_REPLACE, {GL_TEXTURE, GL_PREVIOUS, 0}, {GL_SRC_COLOR, GL_SRC_COLOR, 0}, {GL_TEXTURE, 0, 0}, {GL_SRC_ALPHA, 0, 0}, 1, 1},
    {GL_DOT3_RGBA, GL_REPLACE, {GL_PRIMARY_COLOR, GL_TEXTURE0, 0}, {GL_ONE_MINUS_SRC_COLOR, GL_SRC_COLOR, 0}, {GL_TEXTURE, 0, 0}, {GL_SRC_ALPHA, 0, 0}, 4, 1},
};

#define N (int)(sizeof(settings) / sizeof(settings[0]))
#define H (((N + COLS - 1) / COLS) * CELL)

static GLubyte t0[4 * 4 * 4], t1[4 * 4 * 4];

int main(int argc, char **argv)
{
    static const GLfloat constant[4] = {0.3f, 0.55f, 0.8f, 0.35f};
    GLuint tex[2];
    int i, k;
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    for (i = 0; i < 16; i++) {
        t0[4 * i + 0] = (GLubyte)(i * 16 + 5); t0[4 * i + 1] = (GLubyte)(200 - i * 9);
        t0[4 * i + 2] = (GLubyte)((i * 53) & 255); t0[4 * i + 3] = (GLubyte)(255 - i * 11);
        t1[4 * i + 0] = (GLubyte)((i * 97) & 255); t1[4 * i + 1] = (GLubyte)(i * 15);
        t1[4 * i + 2] = (GLubyte)(250 - i * 14); t1[4 * i + 3] = (GLubyte)(30 + i * 13);
    }
    glGenTextures(2, tex);
    for (k = 0; k < 2; k++) {
        glActiveTexture(GL_TEXTURE0 + k);
        glBindTexture(GL_TEXTURE_2D, tex[k]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, k ? t1 : t0);
        glEnable(GL_TEXTURE_2D);
    }
    glActiveTexture(GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
    sg_ortho_pixels(W, H);
    glClear(GL_COLOR_BUFFER_BIT);
    for (i = 0; i < N; i++) {
        const struct setting *s = &settings[i];
        float x0 = (float)((i % COLS) * CELL), y0 = (float)((i / COLS) * CELL);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, (GLint)s->rgb);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, (GLint)s->alpha);
        for (k = 0; k < 3; k++) {
            if (s->src_rgb[k]) {
                glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB + k, (GLint)s->src_rgb[k]);
                glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + k, (GLint)s->op_rgb[k]);
            }
            if (s->src_a[k]) {
                glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA + k, (GLint)s->src_a[k]);
                glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + k, (GLint)s->op_a[k]);
            }
        }
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, s->scale_rgb);
        glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, s->scale_a);
        glBegin(GL_QUADS);
        glColor4f(1.0f, 0.6f, 0.2f, 0.8f);
        glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 0.0f); glMultiTexCoord2f(GL_TEXTURE1, 1.0f, 0.0f);
        glVertex2f(x0, y0);
        glColor4f(0.2f, 0.9f, 0.5f, 0.4f);
        glMultiTexCoord2f(GL_TEXTURE0, 1.0f, 0.0f); glMultiTexCoord2f(GL_TEXTURE1, 1.0f, 1.0f);
        glVertex2f(x0 + CELL, y0);
        glColor4f(0.4f, 0.3f, 1.0f, 0.1f);
        glMultiTexCoord2f(GL_TEXTURE0, 1.0f, 1.0f); glMultiTexCoord2f(GL_TEXTURE1, 0.0f, 1.0f);
        glVertex2f(x0 + CELL, y0 + CELL);
        glColor4f(0.8f, 0.8f, 0.7f, 1.0f);
        glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 1.0f); glMultiTexCoord2f(GL_TEXTURE1, 0.0f, 0.0f);
        glVertex2f(x0, y0 + CELL);
        glEnd();
    }
    sg_snapshot("combine", W, H);
    sg_err("errors", "end");
    sg_destroy_context(&c);
    return 0;
}
