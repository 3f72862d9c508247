/* texenv_state: glTexEnv's state and errors as text, against Mesa: the defaults of unit 0, every pname through
 * glTexEnvi/f/iv/fv read back with glGetTexEnviv/fv, the colour clamped and glTexEnviv's colour mapping, every
 * COMBINE function (the dot3 ones for RGB only), source (GL_TEXTUREn crossbar, GL_ZERO, GL_ONE), operand (the
 * colour ones for RGB only), scales (1, 2, 4 only), GL_REPLACE_EXT, the LOD bias and GL_COORD_REPLACE, bad
 * targets, pnames and values, glTexEnv between glBegin and glEnd, and in a display list. Not probed: Mesa's
 * NV_texture_env_combine4 (GL_COMBINE4_NV, GL_SOURCE3_*), which softgl lacks (GL_INVALID_ENUM).
 * softgl-test: max-diff=0 coverage=0 */
#include "common.h"

#define T "texenv_state"

static const GLenum pnames[] = {GL_TEXTURE_ENV_MODE, GL_COMBINE_RGB, GL_COMBINE_ALPHA, GL_SOURCE0_RGB,
                                GL_SOURCE1_RGB,      GL_SOURCE2_RGB, GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA,
                                GL_SOURCE2_ALPHA,    GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB,
                                GL_OPERAND0_ALPHA,   GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA, GL_RGB_SCALE,
                                GL_ALPHA_SCALE};

static void all(const char *label)
{
    GLint iv[4] = {0, 0, 0, 0};
    GLfloat fv[4] = {0, 0, 0, 0};
    sg_text(T, "-- %s\n", label);
    for (unsigned i = 0; i < sizeof pnames / sizeof pnames[0]; i++) {
        glGetTexEnviv(GL_TEXTURE_ENV, pnames[i], iv);
        glGetTexEnvfv(GL_TEXTURE_ENV, pnames[i], fv);
        sg_text(T, "%#x: %d %g\n", pnames[i], iv[0], fv[0]);
    }
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, fv);
    sg_floats(T, "color", fv, 4);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, iv);
    sg_ints(T, "color (int)", iv, 4);
    glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, fv);
    glGetTexEnviv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, iv);
    sg_text(T, "lod bias %g %d\n", fv[0], iv[0]);
    glGetTexEnviv(0x8861 /* GL_POINT_SPRITE */, 0x8862 /* GL_COORD_REPLACE */, iv);
    sg_text(T, "coord replace %d\n", iv[0]);
    sg_err(T, "queries");
}

/* Sets pname to each of vals, printing the error and the value read back. */
static void try_values(const char *label, GLenum pname, const GLint *vals, int n)
{
    for (int i = 0; i < n; i++) {
        GLint back = -1;
        glTexEnvi(GL_TEXTURE_ENV, pname, vals[i]);
        GLenum e = glGetError();
        glGetTexEnviv(GL_TEXTURE_ENV, pname, &back);
        sg_text(T, "%s %#x = %#x: error %#x, reads %#x\n", label, pname, vals[i], e, back);
    }
}

int main(int argc, char **argv)
{
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(8, 8);
    all("defaults");

    static const GLint modes[] = {GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD, GL_COMBINE, 0x8062 /* REPLACE_EXT */,
                                  GL_MODULATE, GL_SUBTRACT, GL_INTERPOLATE, 0, -1};
    try_values("mode", GL_TEXTURE_ENV_MODE, modes, sizeof modes / sizeof modes[0]);
    static const GLint funcs[] = {GL_REPLACE,     GL_MODULATE, GL_ADD,    GL_ADD_SIGNED, GL_INTERPOLATE,
                                  GL_SUBTRACT,    GL_DOT3_RGB, GL_DOT3_RGBA, 0x8740,     0x8741,
                                  0x8744,         0x8745,      0x8746,    GL_DECAL,      GL_BLEND,
                                  GL_COMBINE,     0};
    try_values("combine", GL_COMBINE_RGB, funcs, sizeof funcs / sizeof funcs[0]);
    try_values("combine", GL_COMBINE_ALPHA, funcs, sizeof funcs / sizeof funcs[0]);
    static const GLint sources[] = {GL_TEXTURE,  GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS, GL_TEXTURE0,
                                    GL_TEXTURE1, GL_TEXTURE7, GL_TEXTURE0 + 8,  GL_ZERO,     GL_ONE,
                                    GL_SRC_COLOR, 0x8579 /* 0x8579 */, -1};
    for (int k = 0; k < 3; k++) {
        try_values("source", GL_SOURCE0_RGB + k, sources, sizeof sources / sizeof sources[0]);
        try_values("source", GL_SOURCE0_ALPHA + k, sources, sizeof sources / sizeof sources[0]);
    }
    static const GLint operands[] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA,
                                     GL_ONE, GL_DST_COLOR};
    for (int k = 0; k < 3; k++) {
        try_values("operand", GL_OPERAND0_RGB + k, operands, 6);
        try_values("operand", GL_OPERAND0_ALPHA + k, operands, 6);
    }
    static const GLint scales[] = {2, 4, 1, 3, 0, 8, -1};
    try_values("scale", GL_RGB_SCALE, scales, 7);
    try_values("scale", GL_ALPHA_SCALE, scales, 7);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.5f);
    sg_err(T, "rgb scale 2.5");
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4.0f);
    sg_err(T, "rgb scale 4.0f");
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLfloat)GL_ADD + 0.75f);
    sg_err(T, "mode ADD + 0.75 (truncated)");
    all("after the values");

    GLfloat c4[4] = {2.0f, -1.0f, 0.25f, 0.5f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c4);
    sg_err(T, "color fv");
    all("color clamped");
    GLint i4[4] = {0x7fffffff, 0, 0x40000000, -0x7fffffff};
    glTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, i4);
    sg_err(T, "color iv");
    all("color iv");
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -2.75f);
    sg_err(T, "lod bias");
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE, 1.0f);
    sg_err(T, "filter control, bad pname");
    glTexEnvi(0x8861, 0x8862, GL_TRUE);
    sg_err(T, "coord replace true");
    glTexEnvi(0x8861, 0x8862, 2);
    sg_err(T, "coord replace 2");
    glTexEnvi(0x8861, GL_TEXTURE_ENV_MODE, GL_ADD);
    sg_err(T, "point sprite, bad pname");
    glTexEnvi(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_ADD);
    sg_err(T, "bad target");
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_LOD_BIAS, 1);
    sg_err(T, "bad pname");
    GLint iv[4];
    glGetTexEnviv(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, iv);
    sg_err(T, "get, bad target");
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_LOD_BIAS, iv);
    sg_err(T, "get, bad pname");
    all("after the errors");

    glBegin(GL_POINTS);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glEnd();
    sg_err(T, "between glBegin and glEnd");
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    glTexEnvi(GL_TEXTURE_ENV, GL_RGB_SCALE, 3);
    glEndList();
    sg_err(T, "compiled");
    all("after compiling");
    glCallList(list);
    sg_err(T, "list ran");
    all("after the list");
    /* Mesa 22's glPopAttrib(GL_TEXTURE_BIT) leaves the unit's LOD bias at 0 (observed): not probed here. */
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0.0f);
    glPushAttrib(GL_TEXTURE_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glPopAttrib();
    all("after push, change, pop");
    sg_destroy_context(&c);
    return 0;
}
