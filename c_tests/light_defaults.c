/* light_defaults: the initial lighting state, read back every way, and the integer conversions of the queries.
 * Every pname of all eight lights via glGetLightfv and glGetLightiv; both materials via glGetMaterialfv and
 * glGetMaterialiv; the light model via glGetFloatv / glGetIntegerv / glGetBooleanv / glGetDoublev; colour material
 * face and parameter, the current normal, GL_MAX_LIGHTS, the enables. Then set values and their integer forms:
 * colours map [-1,1] to the integer range as Mesa does, trunc((2^31-1) f) in double (0.5 -> 1073741823,
 * 1 -> 2147483647, -1 -> -2147483647, 1e-9 -> 2); shininess rounds half away from zero (12.5 -> 13, 13.5 -> 14);
 * positions, spot directions, exponents, cutoffs and attenuations truncate (2.7 -> 2, 45.5 -> 45). Colours outside
 * [-1,1] are not queried as integers (the conversion overflows in Mesa: x86 gives INT_MIN).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "defaults"

static const GLenum light_pnames[10] = {
    GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION,
    GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION,
};
static const char *light_names[10] = {
    "AMBIENT", "DIFFUSE", "SPECULAR", "POSITION", "SPOT_DIRECTION",
    "SPOT_EXPONENT", "SPOT_CUTOFF", "CONSTANT_ATTENUATION", "LINEAR_ATTENUATION", "QUADRATIC_ATTENUATION",
};
static const GLenum mat_pnames[5] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS};
static const char *mat_names[5] = {"AMBIENT", "DIFFUSE", "SPECULAR", "EMISSION", "SHININESS"};

static void light_all(const char *when, GLenum l)
{
    char label[128];
    int k;
    for (k = 0; k < 10; k++) {
        GLint iv[4] = {-777, -777, -777, -777};
        snprintf(label, sizeof label, "%s LIGHT%d %s fv", when, (int)(l - GL_LIGHT0), light_names[k]);
        print_light(OUT, label, l, light_pnames[k], 4);
        glGetLightiv(l, light_pnames[k], iv);
        snprintf(label, sizeof label, "%s LIGHT%d %s iv", when, (int)(l - GL_LIGHT0), light_names[k]);
        sg_ints(OUT, label, iv, 4);
    }
}

static void material_all(const char *when, GLenum face)
{
    char label[128];
    int k;
    for (k = 0; k < 5; k++) {
        GLint iv[4] = {-777, -777, -777, -777};
        snprintf(label, sizeof label, "%s %s %s fv", when, face == GL_FRONT ? "FRONT" : "BACK", mat_names[k]);
        print_material(OUT, label, face, mat_pnames[k], 4);
        glGetMaterialiv(face, mat_pnames[k], iv);
        snprintf(label, sizeof label, "%s %s %s iv", when, face == GL_FRONT ? "FRONT" : "BACK", mat_names[k]);
        sg_ints(OUT, label, iv, 4);
    }
}

static void model_all(const char *when)
{
    static const GLenum pn[4] = {GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE,
                                 GL_LIGHT_MODEL_COLOR_CONTROL};
    static const char *nm[4] = {"AMBIENT", "LOCAL_VIEWER", "TWO_SIDE", "COLOR_CONTROL"};
    static const int cnt[4] = {4, 1, 1, 1};
    char label[128];
    int k, i;
    for (k = 0; k < 4; k++) {
        GLboolean b[4] = {7, 7, 7, 7};
        GLdouble d[4] = {-777, -777, -777, -777};
        GLint bi[4];
        snprintf(label, sizeof label, "%s LIGHT_MODEL_%s float", when, nm[k]);
        sg_getf(OUT, label, pn[k], cnt[k]);
        snprintf(label, sizeof label, "%s LIGHT_MODEL_%s int", when, nm[k]);
        sg_geti(OUT, label, pn[k], cnt[k]);
        glGetBooleanv(pn[k], b);
        for (i = 0; i < 4; i++)
            bi[i] = b[i];
        snprintf(label, sizeof label, "%s LIGHT_MODEL_%s bool", when, nm[k]);
        sg_ints(OUT, label, bi, cnt[k]);
        glGetDoublev(pn[k], d);
        snprintf(label, sizeof label, "%s LIGHT_MODEL_%s double", when, nm[k]);
        sg_doubles(OUT, label, d, cnt[k]);
    }
}

int main(int argc, char **argv)
{
    int i;
    GLint iv[4];
    GLfloat f4[4];

    sg_init(argc, argv);
    sg_make_context(16, 16);

    /* ---------------- defaults ---------------- */
    for (i = 0; i < 8; i++)
        light_all("default", (GLenum)(GL_LIGHT0 + i));
    material_all("default", GL_FRONT);
    material_all("default", GL_BACK);
    model_all("default");
    sg_geti(OUT, "default GL_COLOR_MATERIAL_FACE", GL_COLOR_MATERIAL_FACE, 1);
    sg_geti(OUT, "default GL_COLOR_MATERIAL_PARAMETER", GL_COLOR_MATERIAL_PARAMETER, 1);
    sg_getf(OUT, "default GL_CURRENT_NORMAL", GL_CURRENT_NORMAL, 3);
    sg_geti(OUT, "default GL_CURRENT_NORMAL int", GL_CURRENT_NORMAL, 3);
    sg_geti(OUT, "GL_MAX_LIGHTS", GL_MAX_LIGHTS, 1);
    sg_geti(OUT, "default GL_SHADE_MODEL", GL_SHADE_MODEL, 1);
    sg_text(OUT, "default enables: LIGHTING %d COLOR_MATERIAL %d NORMALIZE %d RESCALE_NORMAL %d\n",
            (int)glIsEnabled(GL_LIGHTING), (int)glIsEnabled(GL_COLOR_MATERIAL), (int)glIsEnabled(GL_NORMALIZE),
            (int)glIsEnabled(GL_RESCALE_NORMAL));
    for (i = 0; i < 8; i++)
        sg_text(OUT, "default LIGHT%d enabled %d\n", i, (int)glIsEnabled((GLenum)(GL_LIGHT0 + i)));
    sg_err(OUT, "glGetError after the default queries");

    /* ---------------- set values, integer conversions ---------------- */
    light4(GL_LIGHT2, GL_AMBIENT, 0.5f, 1.0f, -1.0f, 0.0f);
    light4(GL_LIGHT2, GL_DIFFUSE, 0.25f, -0.5f, 0.75f, 0.9f);
    light4(GL_LIGHT2, GL_SPECULAR, 1e-9f, -1e-9f, 0.999999f, -0.3f);
    light4(GL_LIGHT2, GL_POSITION, 2.7f, -2.7f, 0.5f, 1.0f);
    light4(GL_LIGHT2, GL_SPOT_DIRECTION, 0.4f, -1.6f, 2.5f, 0.0f);
    glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 12.5f);
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 45.5f);
    glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, 0.7f);
    glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, 1.5f);
    glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, 2.5f);
    light_all("set", GL_LIGHT2);

    mat4(GL_FRONT, GL_AMBIENT, 0.5f, 1.0f, -1.0f, 0.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.25f, -0.5f, 0.75f, 0.9f);
    mat4(GL_FRONT, GL_SPECULAR, 0.1f, 0.3f, 0.7f, 0.9f);
    mat4(GL_FRONT, GL_EMISSION, 0.0f, -0.25f, 0.6f, -0.9f);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.5f);
    glMaterialf(GL_BACK, GL_SHININESS, 13.5f);
    material_all("set", GL_FRONT);
    material_all("set", GL_BACK);
    {
        static const GLfloat shin[6] = {0.4f, 0.5f, 1.5f, 2.5f, 127.5f, 12.49f};
        for (i = 0; i < 6; i++) {
            iv[0] = -777;
            glMaterialf(GL_BACK, GL_SHININESS, shin[i]);
            glGetMaterialiv(GL_BACK, GL_SHININESS, iv);
            sg_text(OUT, "glGetMaterialiv shininess %.9g -> %d\n", (double)shin[i], (int)iv[0]);
        }
    }

    f4[0] = 0.5f;
    f4[1] = 1.0f;
    f4[2] = -1.0f;
    f4[3] = 0.1f;
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, f4);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 5);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    model_all("set");
    glNormal3f(0.5f, -1.0f, 0.25f);
    sg_getf(OUT, "GL_CURRENT_NORMAL after glNormal3f(0.5,-1,0.25)", GL_CURRENT_NORMAL, 3);
    sg_geti(OUT, "GL_CURRENT_NORMAL int", GL_CURRENT_NORMAL, 3);
    sg_err(OUT, "glGetError at the end");
    return 0;
}
