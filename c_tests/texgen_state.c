/* texgen_state: glTexGen's state and errors as text, against Mesa: the defaults, the modes each coordinate
 * accepts (GL_SPHERE_MAP only for S and T, GL_REFLECTION_MAP and GL_NORMAL_MAP not for Q), the planes through
 * every type variant, the eye plane transformed by the inverse of the modelview current at glTexGen (and not by a
 * later one), the integer and double queries, bad coordinates and pnames, between glBegin and glEnd, in a display
 * list. Modelviews are translations and scales, whose inverses softgl and Mesa compute alike.
 * softgl-test: max-diff=0 coverage=0 */
#include "common.h"

#define T "texgen_state"

static const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};

static void all(const char *label)
{
    sg_text(T, "-- %s\n", label);
    for (int c = 0; c < 4; c++) {
        GLint mode = -1, ip[4];
        GLfloat fp[4];
        GLdouble dp[4];
        glGetTexGeniv(coords[c], GL_TEXTURE_GEN_MODE, &mode);
        sg_text(T, "coord %d mode %#x\n", c, mode);
        glGetTexGenfv(coords[c], GL_OBJECT_PLANE, fp);
        sg_floats(T, "object", fp, 4);
        glGetTexGenfv(coords[c], GL_EYE_PLANE, fp);
        sg_floats(T, "eye", fp, 4);
        glGetTexGeniv(coords[c], GL_EYE_PLANE, ip);
        sg_ints(T, "eye (int)", ip, 4);
        glGetTexGendv(coords[c], GL_OBJECT_PLANE, dp);
        sg_doubles(T, "object (double)", dp, 4);
    }
    sg_err(T, "queries");
}

int main(int argc, char **argv)
{
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(8, 8);
    all("defaults");

    static const GLint modes[] = {GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP, GL_REFLECTION_MAP,
                                  GL_NORMAL_MAP,    GL_ADD,        0,             -1};
    for (int k = 0; k < 4; k++)
        for (unsigned m = 0; m < sizeof modes / sizeof modes[0]; m++) {
            GLint back = -1;
            glTexGeni(coords[k], GL_TEXTURE_GEN_MODE, modes[m]);
            GLenum e = glGetError();
            glGetTexGeniv(coords[k], GL_TEXTURE_GEN_MODE, &back);
            sg_text(T, "coord %d mode %#x: error %#x, reads %#x\n", k, modes[m], e, back);
        }
    glTexGenf(GL_S, GL_TEXTURE_GEN_MODE, (GLfloat)GL_EYE_LINEAR + 0.5f);
    sg_err(T, "mode as float + 0.5");
    glTexGend(GL_T, GL_TEXTURE_GEN_MODE, (GLdouble)GL_OBJECT_LINEAR);
    sg_err(T, "mode as double");

    GLfloat pf[4] = {1.5f, -2.0f, 0.25f, 3.0f};
    GLint pi[4] = {1, -2, 3, 2000000000};
    GLdouble pd[4] = {0.1, 0.2, -0.3, 1e10};
    glTexGenfv(GL_S, GL_OBJECT_PLANE, pf);
    glTexGeniv(GL_T, GL_OBJECT_PLANE, pi);
    glTexGendv(GL_R, GL_OBJECT_PLANE, pd);
    sg_err(T, "object planes");

    glMatrixMode(GL_MODELVIEW);
    glTranslatef(1.0f, -2.0f, 3.0f);
    glScalef(2.0f, 0.5f, 4.0f);
    glTexGenfv(GL_S, GL_EYE_PLANE, pf);
    glTexGeniv(GL_T, GL_EYE_PLANE, pi);
    glTexGendv(GL_Q, GL_EYE_PLANE, pd);
    sg_err(T, "eye planes under a modelview");
    glLoadIdentity();
    glTranslatef(5.0f, 5.0f, 5.0f);
    all("planes (the modelview changed after)");
    glTexGenfv(GL_R, GL_EYE_PLANE, pf);
    all("R's eye plane under a translation");

    glTexGeni(GL_S + 4, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    sg_err(T, "bad coord");
    glTexGeni(GL_S, GL_TEXTURE_GEN_S, GL_OBJECT_LINEAR);
    sg_err(T, "bad pname");
    GLfloat fv[4];
    glGetTexGenfv(GL_Q + 1, GL_EYE_PLANE, fv);
    sg_err(T, "get, bad coord");
    glGetTexGenfv(GL_S, GL_TEXTURE_ENV_MODE, fv);
    sg_err(T, "get, bad pname");

    glBegin(GL_POINTS);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnd();
    sg_err(T, "between glBegin and glEnd");
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEndList();
    sg_err(T, "compiled");
    glCallList(list);
    sg_err(T, "list ran");
    glPushAttrib(GL_TEXTURE_BIT);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glPopAttrib();
    all("after the list and a push/pop");
    sg_destroy_context(&c);
    return 0;
}
