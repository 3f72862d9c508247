/* point_attrib_sprite: GL_COORD_REPLACE (ARB_point_sprite, set per unit with glTexEnv(GL_POINT_SPRITE, ...)) and
 * the attribute stack: Mesa keeps it in the point group, so glPushAttrib(GL_POINT_BIT) / glPopAttrib restores it on
 * every unit, GL_TEXTURE_BIT alone leaves it as it is, and both together restore it; the point size and the active
 * unit beside it. Printed for units 0 and 2 after each pop. Text only.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#ifndef GL_POINT_SPRITE
#define GL_POINT_SPRITE 0x8861
#define GL_COORD_REPLACE 0x8862
#endif

#define T "point_attrib_sprite"

static void print_state(const char *label)
{
    GLint v[2] = {-1, -1}, active = -1;
    int k;
    sg_text(T, "-- %s\n", label);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    sg_ints(T, "GL_ACTIVE_TEXTURE", &active, 1);
    for (k = 0; k < 2; k++) {
        glActiveTexture(GL_TEXTURE0 + 2 * k);
        glGetTexEnviv(GL_POINT_SPRITE, GL_COORD_REPLACE, &v[k]);
    }
    glActiveTexture((GLenum)active);
    sg_ints(T, "coord replace, units 0 and 2", v, 2);
    sg_getf(T, "GL_POINT_SIZE", GL_POINT_SIZE, 1);
    sg_err(T, label);
}

/* Sets GL_COORD_REPLACE to `on` on units 0 and 2, the point size to `size`, and leaves unit 1 active. */
static void change(GLint on, GLfloat size)
{
    glActiveTexture(GL_TEXTURE2);
    glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, on);
    glActiveTexture(GL_TEXTURE0);
    glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, on);
    glActiveTexture(GL_TEXTURE1);
    glPointSize(size);
}

int main(int argc, char **argv)
{
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(8, 8);
    print_state("initial");

    glPushAttrib(GL_POINT_BIT);
    change(GL_TRUE, 4.0f);
    print_state("changed under GL_POINT_BIT");
    glPopAttrib();
    print_state("GL_POINT_BIT popped");

    glPushAttrib(GL_TEXTURE_BIT);
    change(GL_TRUE, 3.0f);
    glPopAttrib();
    print_state("GL_TEXTURE_BIT popped");

    glPushAttrib(GL_POINT_BIT | GL_TEXTURE_BIT);
    change(GL_FALSE, 5.0f);
    print_state("changed under both");
    glPopAttrib();
    print_state("both popped");

    /* A set value restored: on at the push, off after, on again at the pop. */
    glPushAttrib(GL_POINT_BIT);
    change(GL_FALSE, 2.0f);
    glPopAttrib();
    print_state("GL_POINT_BIT popped over a set value");

    glPushAttrib(GL_ALL_ATTRIB_BITS);
    change(GL_FALSE, 6.0f);
    glPopAttrib();
    print_state("GL_ALL_ATTRIB_BITS popped");
    sg_destroy_context(&c);
    return 0;
}
