/* tex_object_names: texture objects and parameters. glGenTextures (names after the largest ever used, deleted
 * names not reused), glBindTexture (creating names never generated, the first bind fixing the target, binding
 * another target's object: GL_INVALID_OPERATION, GL_TEXTURE_BINDING_* per target), glIsTexture (a generated name
 * that was never bound is no texture), glDeleteTextures (bindings revert to 0), glPrioritizeTextures (clamped,
 * unknown names skipped), glAreTexturesResident, every glTexParameter pname of GL 1.5 in the i, f, iv and fv forms
 * (values truncated, converted, clamped, refused) read back with glGetTexParameteriv / fv, per-object parameters
 * kept across binds, the limits (GL_MAX_TEXTURE_SIZE, 3D, cube map), and the errors of bad targets and pnames.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "tex_image_util.h"

#define OUT "tex_object_names"

static void params(const char *label)
{
    static const GLenum pn[] = {GL_TEXTURE_MAG_FILTER, GL_TEXTURE_MIN_FILTER, GL_TEXTURE_WRAP_S,
                                GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R, GL_TEXTURE_PRIORITY,
                                GL_TEXTURE_RESIDENT, GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD,
                                GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL, GL_TEXTURE_LOD_BIAS,
                                GL_TEXTURE_COMPARE_MODE, GL_TEXTURE_COMPARE_FUNC, GL_DEPTH_TEXTURE_MODE,
                                GL_GENERATE_MIPMAP};
    GLint iv[16];
    GLfloat fv[16], bc[4];
    GLint bci[4];
    unsigned i;
    for (i = 0; i < 16; i++) {
        iv[i] = -777;
        fv[i] = -777.0f;
        glGetTexParameteriv(GL_TEXTURE_2D, pn[i], &iv[i]);
        glGetTexParameterfv(GL_TEXTURE_2D, pn[i], &fv[i]);
    }
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bci);
    sg_text(OUT, "%s\n", label);
    sg_ints(OUT, "  iv", iv, 16);
    sg_floats(OUT, "  fv", fv, 16);
    sg_floats(OUT, "  border fv", bc, 4);
    sg_ints(OUT, "  border iv", bci, 4);
    sg_err(OUT, "  query error");
}

static void bindings(const char *label)
{
    GLint b[4];
    glGetIntegerv(GL_TEXTURE_BINDING_1D, b);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, b + 1);
    glGetIntegerv(GL_TEXTURE_BINDING_3D, b + 2);
    glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, b + 3);
    sg_ints(OUT, label, b, 4);
}

int main(int argc, char **argv)
{
    sg_context c;
    GLuint t[8], names[4];
    GLint v[4];
    GLfloat pr[4];
    GLboolean res[4];
    GLint bi[4] = {0x7fffffff, -0x7fffffff, 0x40000000, -1};
    GLfloat bf[4] = {2.0f, -0.5f, 0.25f, 1.0f};
    sg_init(argc, argv);
    c = sg_make_context(8, 8);

    glGetIntegerv(GL_MAX_TEXTURE_SIZE, v);
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, v + 1);
    glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, v + 2);
    sg_ints(OUT, "limits", v, 3);

    glGenTextures(3, t);
    sg_ints(OUT, "gen 3", (GLint *)t, 3);
    glDeleteTextures(1, t + 1);
    glGenTextures(1, t + 3);
    sg_ints(OUT, "gen after delete", (GLint *)t + 3, 1);
    sg_text(OUT, "is gen'd unbound %d, is 0 %d\n", glIsTexture(t[0]), glIsTexture(0));
    glBindTexture(GL_TEXTURE_2D, t[0]);
    sg_text(OUT, "is after bind %d\n", glIsTexture(t[0]));
    glBindTexture(GL_TEXTURE_1D, 40);
    sg_err(OUT, "bind never generated");
    sg_text(OUT, "is 40 %d\n", glIsTexture(40));
    glGenTextures(2, t + 4);
    sg_ints(OUT, "gen after 40", (GLint *)t + 4, 2);
    glBindTexture(GL_TEXTURE_2D, 40);
    sg_err(OUT, "bind 1D object to 2D");
    bindings("bindings");
    glBindTexture(GL_TEXTURE_3D, t[4]);
    glBindTexture(GL_TEXTURE_CUBE_MAP, t[5]);
    bindings("bindings 3d cube");
    glBindTexture(0x1234, 1);
    sg_err(OUT, "bind bad target");
    glBindTexture(GL_PROXY_TEXTURE_2D, 1);
    sg_err(OUT, "bind proxy target");
    glGenTextures(-1, t);
    sg_err(OUT, "gen -1");
    glDeleteTextures(-1, t);
    sg_err(OUT, "delete -1");

    /* Residency and priorities. */
    names[0] = t[0];
    names[1] = 40;
    names[2] = 999;
    res[0] = res[1] = res[2] = 7;
    sg_text(OUT, "resident known %d", glAreTexturesResident(2, names, res));
    sg_text(OUT, " -> %d %d\n", res[0], res[1]);
    sg_err(OUT, "  error");
    sg_text(OUT, "resident unknown %d", glAreTexturesResident(3, names, res));
    sg_text(OUT, " -> %d %d %d\n", res[0], res[1], res[2]);
    sg_err(OUT, "  error");
    names[2] = t[3]; /* generated, never bound */
    sg_text(OUT, "resident unbound %d\n", glAreTexturesResident(3, names, res));
    sg_err(OUT, "  error");
    pr[0] = 2.0f;
    pr[1] = -1.0f;
    pr[2] = 0.25f;
    names[2] = 999;
    glPrioritizeTextures(3, names, pr);
    sg_err(OUT, "prioritize");
    params("2D object after prioritize (2.0 -> clamped)");
    glBindTexture(GL_TEXTURE_1D, 40);
    glGetTexParameterfv(GL_TEXTURE_1D, GL_TEXTURE_PRIORITY, pr);
    sg_floats(OUT, "1D object priority", pr, 1);

    /* Parameters: defaults, every pname in each form. */
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glBindTexture(GL_TEXTURE_2D, 0);
    params("default object");
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLfloat)GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_BORDER);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -2.6f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 7);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2.7f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 9);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 1.75f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, 5);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 0.5f);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bf);
    sg_err(OUT, "set all");
    params("set");
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bi);
    params("border from ints");
    {
        GLfloat f1 = (GLfloat)GL_LINEAR;
        GLint i1 = GL_REPEAT;
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &f1);
        glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &i1);
        f1 = 3.5f;
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, &f1);
        i1 = 3;
        glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, &i1);
        sg_err(OUT, "vector forms");
    }
    params("vector forms");
    /* Refused values. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    sg_err(OUT, "mag mipmap filter");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT);
    sg_err(OUT, "min filter repeat");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR);
    sg_err(OUT, "wrap linear");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1);
    sg_err(OUT, "base level -1");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, -1);
    sg_err(OUT, "max level -1");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_LEQUAL);
    sg_err(OUT, "compare mode bad");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_NONE);
    sg_err(OUT, "compare func bad");
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RGBA);
    sg_err(OUT, "depth mode bad");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 1);
    sg_err(OUT, "scalar border colour");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WIDTH, 1);
    sg_err(OUT, "bad pname");
    glTexParameteri(GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    sg_err(OUT, "face target");
    glTexParameteri(GL_PROXY_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    sg_err(OUT, "proxy target");
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WIDTH, v);
    sg_err(OUT, "get bad pname");
    glGetTexParameteriv(0x1234, GL_TEXTURE_MIN_FILTER, v);
    sg_err(OUT, "get bad target");
    params("after refused values");
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, -3.0f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, -100.0f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 1e30f);
    params("priority -3, bias -100, min lod 1e30");

    /* Parameters belong to the object. */
    glBindTexture(GL_TEXTURE_2D, t[6]);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenTextures(1, t + 6);
    glBindTexture(GL_TEXTURE_2D, t[6]);
    params("fresh object");
    glBindTexture(GL_TEXTURE_2D, t[0]);
    params("first object again");
    glDeleteTextures(1, t);
    bindings("after deleting the bound 2D object");
    sg_text(OUT, "is deleted %d\n", glIsTexture(t[0]));
    params("default after delete");
    glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, v);
    sg_ints(OUT, "cube wrap r", v, 1);
    sg_err(OUT, "end");
    sg_destroy_context(&c);
    return 0;
}
