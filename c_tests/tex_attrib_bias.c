/* tex_attrib_bias: the units' GL_TEXTURE_LOD_BIAS (glTexEnv GL_TEXTURE_FILTER_CONTROL) across glPushAttrib /
 * glPopAttrib(GL_TEXTURE_BIT) as Mesa 22 keeps it: saved only for the units below the highest one a texture was
 * ever bound to, so that a pop after a texture change sets the others' bias to 0; kept when nothing of the texture
 * group changed; restored for the units a texture was bound to (a binding to a higher unit between the pushes
 * counts from the next push on); units past the eighth untouched; GL_COORD_REPLACE left to the point group. The
 * biases printed after each pop, and drawn: a mipmapped quad whose level shows the bias. A fresh context each
 * (no texture bound before the first case).
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#ifndef GL_POINT_SPRITE
#define GL_POINT_SPRITE 0x8861
#define GL_COORD_REPLACE 0x8862
#endif

#define T "tex_attrib_bias"

static void biases(const char *label)
{
    GLfloat b[4];
    GLint active = 0, u;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    for (u = 0; u < 3; u++) {
        glActiveTexture(GL_TEXTURE0 + (u == 2 ? 9 : u));
        b[u] = -99.0f;
        glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &b[u]);
    }
    glActiveTexture((GLenum)active);
    b[3] = (GLfloat)(active - GL_TEXTURE0);
    sg_floats(T, label, b, 4);
}

static void set_bias(int unit, float bias)
{
    GLint active = 0;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    glActiveTexture(GL_TEXTURE0 + unit);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, bias);
    glActiveTexture((GLenum)active);
}

int main(int argc, char **argv)
{
    static GLubyte level[16 * 16 * 4];
    sg_context c;
    GLuint tex[2];
    int l, s, i;
    sg_init(argc, argv);
    c = sg_make_context(32, 16);

    /* No texture ever bound: unchanged group, then a change (the env mode), then the bias itself changed. */
    set_bias(0, 1.5f);
    set_bias(1, -2.0f);
    set_bias(9, 0.5f);
    glPushAttrib(GL_TEXTURE_BIT);
    glPopAttrib();
    biases("nothing bound, nothing changed");
    glPushAttrib(GL_TEXTURE_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glPopAttrib();
    biases("nothing bound, env mode changed");
    set_bias(0, 1.5f);
    set_bias(1, -2.0f);
    glPushAttrib(GL_TEXTURE_BIT);
    set_bias(0, 3.0f);
    set_bias(9, 4.0f);
    glPopAttrib();
    biases("nothing bound, bias changed");
    glPushAttrib(GL_TEXTURE_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glPopAttrib();
    biases("nothing bound, env mode changed and changed back");

    /* The default texture bound again (no change of binding), then a texture bound to unit 0. */
    set_bias(0, 1.5f);
    set_bias(1, -2.0f);
    glBindTexture(GL_TEXTURE_2D, 0);
    glPushAttrib(GL_TEXTURE_BIT);
    glEnable(GL_TEXTURE_2D);
    glPopAttrib();
    biases("default rebound, enable changed");
    set_bias(0, 1.5f);
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glPushAttrib(GL_TEXTURE_BIT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glPopAttrib();
    biases("unit 0 bound, parameter changed");
    /* Binding to unit 1 after the push: the pop still resets unit 1; the next push saves it. */
    set_bias(1, -2.0f);
    glPushAttrib(GL_TEXTURE_BIT);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glPopAttrib();
    biases("unit 1 bound after the push");
    set_bias(1, -2.0f);
    glPushAttrib(GL_TEXTURE_BIT);
    glActiveTexture(GL_TEXTURE1);
    set_bias(1, 0.25f);
    glPopAttrib();
    biases("unit 1 bound before the push");
    /* GL_COORD_REPLACE is the point group's. */
    glPushAttrib(GL_TEXTURE_BIT);
    glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE);
    glPopAttrib();
    i = -1;
    glGetTexEnviv(GL_POINT_SPRITE, GL_COORD_REPLACE, &i);
    sg_text(T, "coord replace after a texture pop: %d\n", i);
    sg_err(T, "error");
    /* Past the fixed-function units: glTexGen refused, the environment ignored (its query writes nothing),
     * GL_COORD_REPLACE refused, the bias kept per unit. */
    glActiveTexture(GL_TEXTURE9);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    sg_err(T, "unit 9 texgen");
    i = -5;
    glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &i);
    sg_text(T, "unit 9 get texgen: %d\n", i);
    sg_err(T, "unit 9 get texgen error");
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    sg_err(T, "unit 9 texenv");
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, 12345);
    sg_err(T, "unit 9 bad texenv");
    i = -5;
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &i);
    sg_text(T, "unit 9 get texenv: %d\n", i);
    sg_err(T, "unit 9 get texenv error");
    glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE);
    sg_err(T, "unit 9 coord replace");
    glActiveTexture(GL_TEXTURE1);
    biases("after unit 9");
    sg_destroy_context(&c);

    /* Drawn: a fresh context, a bias on unit 0 with no texture bound, a pop after a change, then a mipmapped
     * texture bound and drawn (the level shows the bias: 0 after the reset). */
    c = sg_make_context(32, 16);
    sg_ortho_pixels(32, 16);
    set_bias(0, 2.0f);
    glPushAttrib(GL_TEXTURE_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glPopAttrib();
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glGenTextures(1, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    for (l = 0, s = 16; s >= 1; l++, s /= 2) {
        for (i = 0; i < s * s; i++) {
            level[4 * i + 0] = (GLubyte)(l * 50);
            level[4 * i + 1] = (GLubyte)(250 - l * 50);
            level[4 * i + 2] = (GLubyte)(((i % s) ^ (i / s)) & 1 ? 200 : 40);
            level[4 * i + 3] = 255;
        }
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, level);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(0, 0);
    glTexCoord2f(1, 0); glVertex2f(16, 0);
    glTexCoord2f(1, 1); glVertex2f(16, 16);
    glTexCoord2f(0, 1); glVertex2f(0, 16);
    glEnd();
    /* And a bias that survives a pop (unit 0 now has a texture bound). */
    set_bias(0, 2.0f);
    glPushAttrib(GL_TEXTURE_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glPopAttrib();
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(16, 0);
    glTexCoord2f(1, 0); glVertex2f(32, 0);
    glTexCoord2f(1, 1); glVertex2f(32, 16);
    glTexCoord2f(0, 1); glVertex2f(16, 16);
    glEnd();
    biases("drawn context");
    sg_snapshot("drawn", 32, 16);
    sg_destroy_context(&c);
    return 0;
}
