/* glu_queries: GLU 1.3's strings and gluUnProject4. gluGetString for GLU_VERSION, GLU_EXTENSIONS and bad names;
 * gluCheckExtension (whole words only, spaces as the only separators, empty names and lists, prefixes and
 * suffixes); gluErrorString for every code Mesa's GLU knows (GL's, GLU's, the tessellator's and NURBS's) and
 * NULL for the others, scanned over 0..0x10000 and GLU's 100000..101000; gluUnProject4 and gluUnProject printed
 * to the last bit (%.17g: both invert P·M by the same cofactor expansion as Mesa's GLU) for perspective and
 * general matrices, near/far ranges, clip w of 1, 0.5 and 0, a singular matrix and a zero result w; and the
 * macros of glu.h.
 * softgl-test: max-diff=0 coverage=0 */
#include "common.h"

#define OUT "values"

static void check(const char *name, const char *list)
{
    sg_text(OUT, "gluCheckExtension(\"%s\", \"%s\") = %d\n", name, list,
            (int)gluCheckExtension((const GLubyte *)name, (const GLubyte *)list));
}

static void unproject4(const char *label, double x, double y, double z, double w, const GLdouble *m,
                       const GLdouble *p, const GLint *v, double n, double f)
{
    GLdouble o[4] = {-777.0, -777.0, -777.0, -777.0};
    GLint r = gluUnProject4(x, y, z, w, m, p, v, n, f, &o[0], &o[1], &o[2], &o[3]);
    sg_text(OUT, "gluUnProject4 %s: %d, %.17g %.17g %.17g %.17g\n", label, (int)r, o[0], o[1], o[2], o[3]);
}

static void unproject(const char *label, double x, double y, double z, const GLdouble *m, const GLdouble *p,
                      const GLint *v)
{
    GLdouble o[3] = {-777.0, -777.0, -777.0};
    GLint r = gluUnProject(x, y, z, m, p, v, &o[0], &o[1], &o[2]);
    sg_text(OUT, "gluUnProject %s: %d, %.17g %.17g %.17g\n", label, (int)r, o[0], o[1], o[2]);
}

int main(int argc, char **argv)
{
    static const GLdouble model[16] = {0.8, 0.36, -0.48, 0.0, -0.28, 0.96, 0.0, 0.0,
                                       0.55, 0.2, 0.81, 0.0, 0.5, -1.25, -6.0, 1.0};
    static const GLdouble proj[16] = {1.6, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0,
                                      0.05, -0.1, -1.04, -1.0, 0.0, 0.0, -2.04, 0.0};
    static const GLdouble general[16] = {1.3, -0.7, 0.2, 0.01, 0.4, 1.1, -0.3, 0.02,
                                         -0.2, 0.5, 0.9, -0.03, 0.7, -0.9, 1.7, 1.05};
    static const GLdouble identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    static const GLdouble singular[16] = {1, 2, 3, 4, 2, 4, 6, 8, 0, 1, 0, 0, 0, 0, 1, 0};
    static const GLint vp[4] = {10, 20, 300, 200};
    const GLubyte *ext;
    unsigned c;
    int known = 0;
    sg_init(argc, argv);

    sg_text(OUT, "GLU_VERSION: %s\n", (const char *)gluGetString(GLU_VERSION));
    ext = gluGetString(GLU_EXTENSIONS);
    sg_text(OUT, "GLU_EXTENSIONS: [%s]\n", (const char *)ext);
    sg_text(OUT, "gluGetString(0) is %s\n", gluGetString(0) ? "non-NULL" : "NULL");
    sg_text(OUT, "gluGetString(GL_VERSION) is %s\n", gluGetString(GL_VERSION) ? "non-NULL" : "NULL");
    sg_text(OUT, "gluGetString(GLU_VERSION + 2) is %s\n", gluGetString(GLU_VERSION + 2) ? "non-NULL" : "NULL");

    check("GLU_EXT_nurbs_tessellator", (const char *)ext);
    check("GLU_EXT_object_space_tess", (const char *)ext);
    check("GLU_EXT", (const char *)ext);
    check("GL_ARB_multitexture", "GL_ARB_multitexture GL_EXT_abgr");
    check("GL_EXT_abgr", "GL_ARB_multitexture GL_EXT_abgr");
    check("GL_EXT_abg", "GL_ARB_multitexture GL_EXT_abgr");
    check("GL_EXT_abgrx", "GL_ARB_multitexture GL_EXT_abgr");
    check("EXT_abgr", "GL_ARB_multitexture GL_EXT_abgr");
    check("b", "  a   b  ");
    check("b", "a\tb");
    check("a\tb", "a\tb");
    check("", "a b");
    check("", "");
    check("a", "");
    check("a b", "a b");

    for (c = 0; c < 0x10000; c++)
        if (gluErrorString(c)) {
            sg_text(OUT, "gluErrorString(0x%x) = %s\n", c, (const char *)gluErrorString(c));
            known++;
        }
    for (c = 100000; c < 101000; c++)
        if (gluErrorString(c)) {
            sg_text(OUT, "gluErrorString(%u) = %s\n", c, (const char *)gluErrorString(c));
            known++;
        }
    sg_text(OUT, "gluErrorString knows %d codes\n", known);

    unproject4("centre", 160.0, 120.0, 0.5, 1.0, model, proj, vp, 0.0, 1.0);
    unproject4("corner near", 10.0, 20.0, 0.0, 1.0, model, proj, vp, 0.0, 1.0);
    unproject4("range 0.2..0.7", 77.5, 201.25, 0.45, 1.0, model, proj, vp, 0.2, 0.7);
    unproject4("clip w 0.5", 250.0, 30.0, 0.9, 0.5, model, proj, vp, 0.0, 1.0);
    unproject4("general", 33.0, 44.0, 0.3, 1.0, general, proj, vp, 0.1, 0.9);
    unproject4("general identity projection", 123.0, 87.0, 0.25, 2.0, general, identity, vp, 0.0, 1.0);
    unproject4("singular", 1.0, 2.0, 0.5, 1.0, singular, identity, vp, 0.0, 1.0);
    unproject4("result w 0", 160.0, 120.0, 0.5, 0.0, identity, identity, vp, 0.0, 1.0);
    unproject4("near == far", 160.0, 120.0, 0.5, 1.0, model, proj, vp, 0.5, 0.5);
    unproject("centre", 160.0, 120.0, 0.5, model, proj, vp);
    unproject("general", 33.0, 44.0, 0.3, general, proj, vp);
    unproject("general identity projection", 123.0, 87.0, 0.25, general, identity, vp);
    unproject("singular", 1.0, 2.0, 0.5, singular, identity, vp);

#if defined(GLU_VERSION_1_1) && defined(GLU_VERSION_1_2) && defined(GLU_VERSION_1_3)
    sg_text(OUT, "GLU_VERSION_1_1..1_3 defined\n");
#endif
#if defined(GLU_EXT_object_space_tess) && defined(GLU_EXT_nurbs_tessellator)
    sg_text(OUT, "GLU_EXT_object_space_tess, GLU_EXT_nurbs_tessellator defined\n");
#endif
    sg_text(OUT, "GLU_TESS_MAX_COORD %g, GLU_ERROR %d, GLU_NURBS_ERROR37 %d, GLU_TESS_WINDING_ABS_GEQ_TWO %d\n",
            (double)GLU_TESS_MAX_COORD, GLU_ERROR, GLU_NURBS_ERROR37, GLU_TESS_WINDING_ABS_GEQ_TWO);
    {
        GLUquadricObj *q = gluNewQuadric();
        GLUtesselatorObj *t = NULL;
        GLUtriangulatorObj *tr = NULL;
        GLUnurbsObj *n = NULL;
        _GLUfuncptr f = NULL;
        sg_text(OUT, "types: %d\n", q != NULL && t == NULL && tr == NULL && n == NULL && f == NULL);
        gluDeleteQuadric(q);
    }
    return 0;
}
