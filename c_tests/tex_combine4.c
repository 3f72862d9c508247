/* tex_combine4: NV_texture_env_combine4 (GL_COMBINE4_NV, which Mesa 22 exposes on llvmpipe): on unit 1, over
 * unit 0 modulating a texture with the vertex colour, GL_ADD (a0·a1 + a2·a3) and GL_ADD_SIGNED (− 0.5) of four
 * sources each (its texture, the previous result, the primary colour, the constant, GL_TEXTURE0, GL_ZERO, GL_ONE)
 * with every operand, the scales, and the other functions under GL_COMBINE4_NV; the fourth source and operand's
 * initial values, queries and errors.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#ifndef GL_COMBINE4_NV
#define GL_COMBINE4_NV 0x8503
#define GL_SOURCE3_RGB_NV 0x8583
#define GL_SOURCE3_ALPHA_NV 0x858B
#define GL_OPERAND3_RGB_NV 0x8593
#define GL_OPERAND3_ALPHA_NV 0x859B
#endif

#define CELL 8
#define COLS 8
#define W (COLS * CELL)
#define T "combine4"

struct setting {
    GLenum rgb, alpha;
    GLenum src_rgb[4], op_rgb[4];
    GLenum src_a[4], op_a[4];
    float scale_rgb, scale_a;
};

#define C GL_SRC_COLOR
#define IC GL_ONE_MINUS_SRC_COLOR
#define A GL_SRC_ALPHA
#define IA GL_ONE_MINUS_SRC_ALPHA
static const struct setting settings[] = {
    {GL_ADD, GL_ADD, {GL_TEXTURE, GL_PREVIOUS, GL_PRIMARY_COLOR, GL_CONSTANT}, {C, C, C, C},
     {GL_TEXTURE, GL_PREVIOUS, GL_PRIMARY_COLOR, GL_CONSTANT}, {A, A, A, A}, 1, 1},
    {GL_ADD, GL_ADD, {GL_TEXTURE, GL_ONE, GL_PREVIOUS, GL_ZERO}, {C, C, IC, C},
     {GL_TEXTURE, GL_ONE, GL_PREVIOUS, GL_ZERO}, {A, A, IA, A}, 1, 1},
    {GL_ADD, GL_ADD, {GL_TEXTURE0, GL_CONSTANT, GL_TEXTURE, GL_PRIMARY_COLOR}, {IC, A, C, IA},
     {GL_TEXTURE0, GL_CONSTANT, GL_TEXTURE, GL_PRIMARY_COLOR}, {IA, A, A, IA}, 2, 4},
    {GL_ADD, GL_ADD, {GL_PREVIOUS, GL_TEXTURE, GL_PREVIOUS, GL_TEXTURE}, {C, A, IC, IA},
     {GL_PREVIOUS, GL_TEXTURE, GL_PREVIOUS, GL_TEXTURE}, {A, A, IA, IA}, 1, 2},
    {GL_ADD_SIGNED, GL_ADD_SIGNED, {GL_TEXTURE, GL_PREVIOUS, GL_PRIMARY_COLOR, GL_CONSTANT}, {C, C, C, C},
     {GL_TEXTURE, GL_PREVIOUS, GL_PRIMARY_COLOR, GL_CONSTANT}, {A, A, A, A}, 1, 1},
    {GL_ADD_SIGNED, GL_ADD_SIGNED, {GL_TEXTURE, GL_ONE, GL_PREVIOUS, GL_ONE}, {C, C, C, C},
     {GL_TEXTURE, GL_ONE, GL_PREVIOUS, GL_ONE}, {A, A, A, A}, 1, 1},
    {GL_ADD_SIGNED, GL_ADD_SIGNED, {GL_TEXTURE, GL_ZERO, GL_PREVIOUS, GL_CONSTANT}, {IC, IC, C, IA},
     {GL_TEXTURE, GL_ZERO, GL_PREVIOUS, GL_CONSTANT}, {IA, IA, A, IA}, 2, 1},
    {GL_ADD_SIGNED, GL_ADD_SIGNED, {GL_TEXTURE0, GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR}, {C, IC, A, C},
     {GL_TEXTURE0, GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR}, {A, IA, A, A}, 4, 2},
    {GL_ADD, GL_ADD_SIGNED, {GL_TEXTURE, GL_PRIMARY_COLOR, GL_TEXTURE0, GL_PREVIOUS}, {C, C, C, C},
     {GL_PREVIOUS, GL_ONE, GL_TEXTURE, GL_CONSTANT}, {A, A, A, IA}, 1, 1},
    {GL_ADD_SIGNED, GL_ADD, {GL_PRIMARY_COLOR, GL_ONE, GL_TEXTURE, GL_TEXTURE0}, {C, C, C, C},
     {GL_PRIMARY_COLOR, GL_ONE, GL_TEXTURE, GL_TEXTURE0}, {A, A, A, A}, 1, 1},
    /* The other functions under GL_COMBINE4_NV, with the fourth source set. */
    {GL_MODULATE, GL_REPLACE, {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT, GL_PRIMARY_COLOR}, {C, C, A, C},
     {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT, GL_PRIMARY_COLOR}, {A, A, A, A}, 1, 1},
    {GL_INTERPOLATE, GL_SUBTRACT, {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT, GL_PRIMARY_COLOR}, {C, C, A, C},
     {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT, GL_PRIMARY_COLOR}, {A, A, A, A}, 2, 1},
    {GL_DOT3_RGB, GL_MODULATE, {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT, GL_PRIMARY_COLOR}, {C, C, A, C},
     {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT, GL_PRIMARY_COLOR}, {A, A, A, A}, 1, 1},
    {GL_REPLACE, GL_ADD, {GL_PREVIOUS, GL_PREVIOUS, GL_CONSTANT, GL_PRIMARY_COLOR}, {C, C, A, C},
     {GL_TEXTURE, GL_PRIMARY_COLOR, GL_ZERO, GL_ZERO}, {A, A, A, A}, 1, 1},
};
#undef C
#undef IC
#undef A
#undef IA

#define N (int)(sizeof(settings) / sizeof(settings[0]))
#define H (((N + COLS - 1) / COLS) * CELL)

static GLubyte t0[4 * 4 * 4], t1[4 * 4 * 4];

static void env_query(const char *label)
{
    static const GLenum pnames[5] = {GL_TEXTURE_ENV_MODE, GL_SOURCE3_RGB_NV, GL_SOURCE3_ALPHA_NV, GL_OPERAND3_RGB_NV,
                                     GL_OPERAND3_ALPHA_NV};
    GLint v[5];
    GLfloat f = -1.0f;
    int i;
    for (i = 0; i < 5; i++) {
        v[i] = -1;
        glGetTexEnviv(GL_TEXTURE_ENV, pnames[i], &v[i]);
    }
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_SOURCE3_RGB_NV, &f);
    sg_text(T, "%s: 0x%04x 0x%04x 0x%04x 0x%04x 0x%04x %.9g error 0x%04x\n", label, (unsigned)v[0], (unsigned)v[1],
            (unsigned)v[2], (unsigned)v[3], (unsigned)v[4], (double)f, (unsigned)glGetError());
}

static void errors(void)
{
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND3_ALPHA_NV, GL_SRC_COLOR);
    sg_err(T, "operand3 alpha GL_SRC_COLOR");
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND3_RGB_NV, GL_ONE_MINUS_SRC_ALPHA);
    sg_err(T, "operand3 rgb GL_ONE_MINUS_SRC_ALPHA");
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND3_RGB_NV, GL_ZERO);
    sg_err(T, "operand3 rgb GL_ZERO");
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE3_RGB_NV, GL_ONE);
    sg_err(T, "source3 rgb GL_ONE");
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE3_ALPHA_NV, GL_TEXTURE7);
    sg_err(T, "source3 alpha GL_TEXTURE7");
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE3_ALPHA_NV, GL_TEXTURE0 + 8);
    sg_err(T, "source3 alpha GL_TEXTURE8");
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE3_RGB_NV, GL_SRC_COLOR);
    sg_err(T, "source3 rgb GL_SRC_COLOR");
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE3_RGB_NV + 1, GL_TEXTURE);
    sg_err(T, "source4 rgb");
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND3_ALPHA_NV + 1, GL_SRC_ALPHA);
    sg_err(T, "operand4 alpha");
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE4_NV + 1);
    sg_err(T, "mode GL_COMBINE4_NV + 1");
    env_query("after errors");
}

int main(int argc, char **argv)
{
    static const GLfloat constant[4] = {0.3f, 0.55f, 0.8f, 0.35f};
    GLuint tex[2];
    int i, k;
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    env_query("initial");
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
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE4_NV);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
    env_query("combine4");
    sg_ortho_pixels(W, H);
    glClear(GL_COLOR_BUFFER_BIT);
    for (i = 0; i < N; i++) {
        const struct setting *s = &settings[i];
        float x0 = (float)((i % COLS) * CELL), y0 = (float)((i / COLS) * CELL);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, (GLint)s->rgb);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, (GLint)s->alpha);
        for (k = 0; k < 4; k++) {
            glTexEnvi(GL_TEXTURE_ENV, k < 3 ? GL_SOURCE0_RGB + k : GL_SOURCE3_RGB_NV, (GLint)s->src_rgb[k]);
            glTexEnvi(GL_TEXTURE_ENV, k < 3 ? GL_OPERAND0_RGB + k : GL_OPERAND3_RGB_NV, (GLint)s->op_rgb[k]);
            glTexEnvi(GL_TEXTURE_ENV, k < 3 ? GL_SOURCE0_ALPHA + k : GL_SOURCE3_ALPHA_NV, (GLint)s->src_a[k]);
            glTexEnvi(GL_TEXTURE_ENV, k < 3 ? GL_OPERAND0_ALPHA + k : GL_OPERAND3_ALPHA_NV, (GLint)s->op_a[k]);
        }
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, s->scale_rgb);
        glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, s->scale_a);
        sg_err(T, "setting");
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
    sg_snapshot("combine4", W, H);
    env_query("last setting");
    errors();
    /* GL_COMBINE4_NV's state survives a switch to GL_COMBINE (which ignores the fourth term). */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    env_query("combine");
    sg_err(T, "end");
    sg_destroy_context(&c);
    return 0;
}
