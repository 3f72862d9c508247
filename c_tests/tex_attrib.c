/* tex_attrib: glPushAttrib(GL_TEXTURE_BIT) / glPopAttrib on two units: the active unit, the target and texgen
 * enables, the bindings, the environment (mode, colour, COMBINE state, NV_texture_env_combine4's fourth term,
 * scales), the unit's GL_TEXTURE_LOD_BIAS (glTexEnv GL_TEXTURE_FILTER_CONTROL), the texgen modes and planes, the
 * bound objects' parameters (an object bound after the push too), GL_COORD_REPLACE (Mesa's point group), printed
 * after push / change / pop, from the initial state and from a changed one, and with GL_ALL_ATTRIB_BITS. Text only.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#ifndef GL_COMBINE4_NV
#define GL_COMBINE4_NV 0x8503
#define GL_SOURCE3_RGB_NV 0x8583
#define GL_OPERAND3_ALPHA_NV 0x859B
#endif
#ifndef GL_POINT_SPRITE
#define GL_POINT_SPRITE 0x8861
#define GL_COORD_REPLACE 0x8862
#endif

#define T "tex_attrib"

static void print_state(const char *label)
{
    static const GLenum targets[4] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP};
    static const GLenum bindings[4] = {GL_TEXTURE_BINDING_1D, GL_TEXTURE_BINDING_2D, GL_TEXTURE_BINDING_3D,
                                       GL_TEXTURE_BINDING_CUBE_MAP};
    static const GLenum gens[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};
    static const GLenum envi[] = {GL_TEXTURE_ENV_MODE, GL_COMBINE_RGB, GL_COMBINE_ALPHA, GL_SOURCE0_RGB,
                                  GL_SOURCE2_ALPHA, GL_OPERAND1_RGB, GL_OPERAND2_ALPHA, GL_SOURCE3_RGB_NV,
                                  GL_OPERAND3_ALPHA_NV, GL_RGB_SCALE, GL_ALPHA_SCALE};
    static const GLenum parami[] = {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S,
                                    GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R, GL_TEXTURE_BASE_LEVEL,
                                    GL_TEXTURE_MAX_LEVEL, GL_TEXTURE_COMPARE_MODE, GL_TEXTURE_COMPARE_FUNC,
                                    GL_DEPTH_TEXTURE_MODE, GL_GENERATE_MIPMAP};
    static const GLenum paramf[] = {GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD, GL_TEXTURE_LOD_BIAS,
                                    GL_TEXTURE_PRIORITY};
    GLint active = 0, v[16], u, i, k;
    GLfloat f[16];
    char l[64];
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    sg_text(T, "%s: active 0x%04x\n", label, (unsigned)active);
    for (u = 0; u < 2; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        for (i = 0; i < 4; i++) {
            v[i] = glIsEnabled(targets[i]);
            v[4 + i] = glIsEnabled(gens[i]);
            glGetIntegerv(bindings[i], &v[8 + i]);
        }
        snprintf(l, sizeof l, "  unit %d enables, gens, bindings", u);
        sg_ints(T, l, v, 12);
        for (i = 0; i < (GLint)(sizeof envi / sizeof envi[0]); i++) {
            v[i] = -1;
            glGetTexEnviv(GL_TEXTURE_ENV, envi[i], &v[i]);
        }
        snprintf(l, sizeof l, "  unit %d env", u);
        sg_ints(T, l, v, (int)(sizeof envi / sizeof envi[0]));
        glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, f);
        glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &f[4]);
        v[0] = -1;
        glGetTexEnviv(GL_POINT_SPRITE, GL_COORD_REPLACE, &v[0]);
        f[5] = (GLfloat)v[0];
        snprintf(l, sizeof l, "  unit %d env colour, lod bias, coord replace", u);
        sg_floats(T, l, f, 6);
        for (k = 0; k < 4; k++) {
            GLint mode = -1;
            glGetTexGeniv(GL_S + k, GL_TEXTURE_GEN_MODE, &mode);
            glGetTexGenfv(GL_S + k, GL_OBJECT_PLANE, f);
            glGetTexGenfv(GL_S + k, GL_EYE_PLANE, f + 4);
            f[8] = (GLfloat)mode;
            snprintf(l, sizeof l, "  unit %d texgen %d planes, mode", u, k);
            sg_floats(T, l, f, 9);
        }
        for (i = 0; i < (GLint)(sizeof parami / sizeof parami[0]); i++) {
            v[i] = -1;
            glGetTexParameteriv(GL_TEXTURE_2D, parami[i], &v[i]);
        }
        snprintf(l, sizeof l, "  unit %d 2d object", u);
        sg_ints(T, l, v, (int)(sizeof parami / sizeof parami[0]));
        for (i = 0; i < (GLint)(sizeof paramf / sizeof paramf[0]); i++)
            glGetTexParameterfv(GL_TEXTURE_2D, paramf[i], &f[i]);
        glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, &f[4]);
        glGetTexParameterfv(GL_TEXTURE_1D, GL_TEXTURE_MIN_LOD, &f[8]);
        snprintf(l, sizeof l, "  unit %d 2d object lod, priority, border; 1d min lod", u);
        sg_floats(T, l, f, 9);
    }
    glActiveTexture((GLenum)active);
    sg_err(T, "  error");
}

/* Changes everything GL_TEXTURE_BIT covers on units 0 and 1 (by `k`, so that two calls differ), ending on unit
 * `last`. */
static void change(int k, GLuint obj, int last)
{
    static const GLfloat plane[4] = {0.5f, -2.0f, 3.0f, 0.25f};
    GLfloat colour[4] = {0.1f * (float)k, 0.2f, 0.3f, 0.4f};
    GLfloat border[4] = {0.6f, 0.1f * (float)k, 0.0f, 1.0f};
    int u;
    for (u = 0; u < 2; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        glEnable(u ? GL_TEXTURE_3D : GL_TEXTURE_2D);
        glEnable(GL_TEXTURE_GEN_T);
        if (k > 1)
            glEnable(GL_TEXTURE_GEN_Q);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, k > 1 ? GL_COMBINE4_NV : GL_COMBINE);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, k > 1 ? GL_ADD_SIGNED : GL_INTERPOLATE);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_SUBTRACT);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PRIMARY_COLOR);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_ALPHA, k > 1 ? GL_TEXTURE1 : GL_TEXTURE0);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_ALPHA);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE3_RGB_NV, k > 1 ? GL_ZERO : GL_PREVIOUS);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND3_ALPHA_NV, GL_ONE_MINUS_SRC_ALPHA);
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, k > 1 ? 4.0f : 2.0f);
        glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 2.0f);
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, colour);
        glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0.75f * (float)k + (float)u);
        glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE);
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, k > 1 ? GL_SPHERE_MAP : GL_OBJECT_LINEAR);
        glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
        glTexGenfv(GL_T, GL_OBJECT_PLANE, plane);
        glTexGenfv(GL_Q, GL_EYE_PLANE, plane);
        if (u == 1)
            glBindTexture(GL_TEXTURE_2D, obj);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, k > 1 ? GL_NEAREST : GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, GL_MIRRORED_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, k);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 5 + k);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
        glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -2.5f * (float)k);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 7.0f);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 1.5f + (float)k);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 0.25f);
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
        glTexParameterf(GL_TEXTURE_1D, GL_TEXTURE_MIN_LOD, 3.0f + (float)k);
    }
    glActiveTexture(GL_TEXTURE0 + last);
    sg_err(T, "change error");
}

int main(int argc, char **argv)
{
    GLuint tex[3];
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(8, 8);
    glGenTextures(3, tex);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glActiveTexture(GL_TEXTURE0);
    print_state("initial");

    /* From the initial state: push, change everything, pop. */
    glPushAttrib(GL_TEXTURE_BIT);
    change(1, tex[1], 1);
    print_state("changed");
    glPopAttrib();
    print_state("popped");

    /* From a changed state (unit 1 active, its bias 1.75): push, change again (another object bound), pop. */
    change(1, tex[1], 1);
    print_state("before push");
    glPushAttrib(GL_TEXTURE_BIT);
    change(2, tex[2], 0);
    glPopAttrib();
    print_state("popped again");

    /* Only the unit's LOD bias changed, under GL_ALL_ATTRIB_BITS. */
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glActiveTexture(GL_TEXTURE0);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -3.0f);
    glActiveTexture(GL_TEXTURE1);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 5.0f);
    glPopAttrib();
    print_state("all bits popped");

    /* A bias changed under a group that does not save it. */
    glPushAttrib(GL_ENABLE_BIT);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 2.0f);
    glPopAttrib();
    print_state("enable bit popped");

    /* The saved object deleted before the pop. */
    glPushAttrib(GL_TEXTURE_BIT);
    glDeleteTextures(1, &tex[1]);
    glPopAttrib();
    print_state("deleted popped");
    sg_destroy_context(&c);
    return 0;
}
