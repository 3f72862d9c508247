/* light_errors: the error table of the reference for glLight*, glGetLight*, glMaterial*, glGetMaterial*,
 * glLightModel* and glColorMaterial. Each call is followed by glGetError, and after the failing calls the state they
 * would have changed is printed to show it is unchanged (and that glGet* output parameters are left untouched).
 * Covered: bad light (GL_LIGHT0+8, GL_LIGHT0-1) and bad pnames; the light is checked before the pname and the value;
 * spot exponent / cutoff / attenuation ranges including -0 (accepted, stored as -0), 128.0001, 90.0001, 179.99,
 * 180.0001, inf and NaN (NaN is accepted: Mesa's checks are `x < lo || x > hi`); glLightf/glLighti with a vector
 * pname (accepted, stores (v,0,0,0)); integer light and material forms; glLight inside Begin/End
 * (INVALID_OPERATION); material face checked before the value; shininess 128.001, 129, inf, -0, NaN; glMaterial
 * errors inside Begin/End still INVALID_VALUE / INVALID_ENUM; glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.3);
 * LOCAL_VIEWER/TWO_SIDE 0.5, -2 and NaN mean TRUE; COLOR_CONTROL with an invalid value; unclamped model ambient;
 * glColorMaterial with GL_SHININESS and other bad enums; glGetMaterialfv with GL_FRONT_AND_BACK; and the sticky
 * first error. Not tested: glMaterialf with a vector pname (Mesa reads past the scalar), and setting -0 over a stored
 * +0 (Mesa returns early when the new value equals the old one, so +0 stays; -0 is always set over a nonzero value).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "errors"

#define E(label, call)                                                                                                \
    do {                                                                                                              \
        call;                                                                                                         \
        sg_err(OUT, label);                                                                                           \
    } while (0)

/* Runs `call` between glBegin(GL_POINTS) and glEnd (no glGetError inside) and prints the error seen after glEnd. */
#define IN_BEGIN(label, call)                                                                                         \
    do {                                                                                                              \
        glBegin(GL_POINTS);                                                                                           \
        glVertex2f(-5.0f, -5.0f);                                                                                     \
        call;                                                                                                         \
        glEnd();                                                                                                      \
        sg_err(OUT, "inside glBegin/glEnd: " label);                                                                  \
    } while (0)

static void lf(const char *label, GLenum l, GLenum pname, int n)
{
    print_light(OUT, label, l, pname, n);
}

static void mf(const char *label, GLenum face, GLenum pname, int n)
{
    print_material(OUT, label, face, pname, n);
}

/* Prints one light scalar with a raw %.9g, so that a stored -0 shows as -0. */
static void raw_light(const char *label, GLenum l, GLenum pname)
{
    GLfloat v = -777.0f;
    glGetLightfv(l, pname, &v);
    if (v != v)
        sg_text(OUT, "%s: nan\n", label);
    else
        sg_text(OUT, "%s: %.9g\n", label, (double)v);
}

static void raw_material(const char *label, GLenum face, GLenum pname)
{
    GLfloat v = -777.0f;
    glGetMaterialfv(face, pname, &v);
    if (v != v)
        sg_text(OUT, "%s: nan\n", label);
    else
        sg_text(OUT, "%s: %.9g\n", label, (double)v);
}

static void bools(const char *label)
{
    GLboolean b[2] = {7, 7};
    GLint c = -777;
    glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, &b[0]);
    glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, &b[1]);
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &c);
    sg_text(OUT, "%s: LOCAL_VIEWER %d TWO_SIDE %d COLOR_CONTROL 0x%04x\n", label, (int)b[0], (int)b[1], (unsigned)c);
}

static void cm_state(const char *label)
{
    GLint f = -777, p = -777;
    glGetIntegerv(GL_COLOR_MATERIAL_FACE, &f);
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &p);
    sg_text(OUT, "%s: COLOR_MATERIAL_FACE 0x%04x PARAMETER 0x%04x enabled %d\n", label, (unsigned)f, (unsigned)p,
            (int)glIsEnabled(GL_COLOR_MATERIAL));
}

int main(int argc, char **argv)
{
    const GLfloat f_inf = (GLfloat)HUGE_VAL;
    const GLfloat f_nan = (GLfloat)(HUGE_VAL - HUGE_VAL);
    const GLfloat neg0 = -0.0f;
    GLfloat v4[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    GLfloat f4[4];
    GLint i4[4];

    sg_init(argc, argv);
    sg_make_context(16, 16);
    E("no error yet", (void)0);

    /* ---------------- glLight: enums ---------------- */
    E("glLightf(GL_LIGHT0+8, GL_SPOT_EXPONENT, 1)", glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1.0f));
    E("glLightf(GL_LIGHT0-1, GL_SPOT_EXPONENT, 1)", glLightf(GL_LIGHT0 - 1, GL_SPOT_EXPONENT, 1.0f));
    E("glLightf(GL_LIGHT0+8, 0x1234, 1)", glLightf(GL_LIGHT0 + 8, 0x1234, 1.0f));
    E("glLightf(GL_LIGHT0+8, GL_SPOT_EXPONENT, 500) (light checked first)",
      glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 500.0f));
    E("glLightfv(GL_LIGHT0+8, GL_DIFFUSE, v)", glLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, v4));
    E("glLightfv(GL_LIGHT0, 0x1234, v)", glLightfv(GL_LIGHT0, 0x1234, v4));
    E("glLightf(GL_LIGHT0, GL_SHININESS, 1)", glLightf(GL_LIGHT0, GL_SHININESS, 1.0f));
    E("glLightfv(GL_LIGHT0, GL_EMISSION, v)", glLightfv(GL_LIGHT0, GL_EMISSION, v4));
    E("glLighti(GL_LIGHT7, GL_AMBIENT_AND_DIFFUSE, 1)", glLighti(GL_LIGHT7, GL_AMBIENT_AND_DIFFUSE, 1));
    E("glLightiv(GL_LIGHT0+8, GL_POSITION, i)", glLightiv(GL_LIGHT0 + 8, GL_POSITION, i4));
    lf("LIGHT0 diffuse after the failures", GL_LIGHT0, GL_DIFFUSE, 4);
    lf("LIGHT7 ambient after the failures", GL_LIGHT7, GL_AMBIENT, 4);
    lf("LIGHT7 diffuse after the failures", GL_LIGHT7, GL_DIFFUSE, 4);
    raw_light("LIGHT7 spot exponent after the failures", GL_LIGHT7, GL_SPOT_EXPONENT);

    /* ---------------- glLight: spot exponent range [0, 128] ---------------- */
    E("glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 5)", glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 5.0f));
    E("glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, -1)", glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, -1.0f));
    E("glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, -0.0001)", glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, -0.0001f));
    E("glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 128.0001)", glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 128.0001f));
    E("glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, f_inf)", glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, f_inf));
    E("glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, -f_inf)", glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, -f_inf));
    raw_light("spot exponent after the failures (5)", GL_LIGHT1, GL_SPOT_EXPONENT);
    E("glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 128)", glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 128.0f));
    raw_light("spot exponent", GL_LIGHT1, GL_SPOT_EXPONENT);
    E("glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 0)", glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 0.0f));
    raw_light("spot exponent", GL_LIGHT1, GL_SPOT_EXPONENT);
    E("glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 7)", glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 7.0f));
    E("glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, -0)", glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, neg0));
    raw_light("spot exponent (-0 stored)", GL_LIGHT1, GL_SPOT_EXPONENT);
    E("glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, NaN)", glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, f_nan));
    raw_light("spot exponent (NaN stored)", GL_LIGHT1, GL_SPOT_EXPONENT);
    E("glLighti(GL_LIGHT1, GL_SPOT_EXPONENT, 129)", glLighti(GL_LIGHT1, GL_SPOT_EXPONENT, 129));
    E("glLighti(GL_LIGHT1, GL_SPOT_EXPONENT, 64)", glLighti(GL_LIGHT1, GL_SPOT_EXPONENT, 64));
    raw_light("spot exponent", GL_LIGHT1, GL_SPOT_EXPONENT);

    /* ---------------- glLight: spot cutoff [0, 90] and 180 ---------------- */
    E("glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 45)", glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 45.0f));
    E("glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, -1)", glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, -1.0f));
    E("glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 90.0001)", glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 90.0001f));
    E("glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 100)", glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 100.0f));
    E("glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 179.99)", glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 179.99f));
    E("glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 180.0001)", glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 180.0001f));
    E("glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, f_inf)", glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, f_inf));
    E("glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, -f_inf)", glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, -f_inf));
    raw_light("spot cutoff after the failures (45)", GL_LIGHT1, GL_SPOT_CUTOFF);
    E("glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 90)", glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 90.0f));
    raw_light("spot cutoff", GL_LIGHT1, GL_SPOT_CUTOFF);
    E("glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 0)", glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 0.0f));
    raw_light("spot cutoff", GL_LIGHT1, GL_SPOT_CUTOFF);
    E("glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 10)", glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 10.0f));
    E("glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, -0)", glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, neg0));
    raw_light("spot cutoff (-0 stored)", GL_LIGHT1, GL_SPOT_CUTOFF);
    E("glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 180)", glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 180.0f));
    raw_light("spot cutoff", GL_LIGHT1, GL_SPOT_CUTOFF);
    E("glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, NaN)", glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, f_nan));
    raw_light("spot cutoff (NaN stored)", GL_LIGHT1, GL_SPOT_CUTOFF);
    E("glLighti(GL_LIGHT1, GL_SPOT_CUTOFF, 91)", glLighti(GL_LIGHT1, GL_SPOT_CUTOFF, 91));
    E("glLighti(GL_LIGHT1, GL_SPOT_CUTOFF, 30)", glLighti(GL_LIGHT1, GL_SPOT_CUTOFF, 30));
    raw_light("spot cutoff", GL_LIGHT1, GL_SPOT_CUTOFF);

    /* ---------------- glLight: attenuation >= 0 ---------------- */
    E("glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, 2)", glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, 2.0f));
    E("glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, -0.001)",
      glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, -0.001f));
    E("glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, -f_inf)", glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, -f_inf));
    raw_light("constant attenuation after the failures (2)", GL_LIGHT2, GL_CONSTANT_ATTENUATION);
    E("glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, 0.5)", glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, 0.5f));
    E("glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, -1)", glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, -1.0f));
    raw_light("linear attenuation after the failure (0.5)", GL_LIGHT2, GL_LINEAR_ATTENUATION);
    E("glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, 0.1)", glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, 0.1f));
    E("glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, -1e-30)",
      glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, -1e-30f));
    raw_light("quadratic attenuation after the failure (0.1)", GL_LIGHT2, GL_QUADRATIC_ATTENUATION);
    E("glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, -0)", glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, neg0));
    raw_light("linear attenuation (-0 stored)", GL_LIGHT2, GL_LINEAR_ATTENUATION);
    E("glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, NaN)", glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, f_nan));
    raw_light("quadratic attenuation (NaN stored)", GL_LIGHT2, GL_QUADRATIC_ATTENUATION);
    E("glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, f_inf)", glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, f_inf));
    raw_light("constant attenuation", GL_LIGHT2, GL_CONSTANT_ATTENUATION);
    E("glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, 1e6)", glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, 1e6f));
    raw_light("constant attenuation", GL_LIGHT2, GL_CONSTANT_ATTENUATION);
    E("glLighti(GL_LIGHT2, GL_LINEAR_ATTENUATION, -1)", glLighti(GL_LIGHT2, GL_LINEAR_ATTENUATION, -1));
    E("glLighti(GL_LIGHT2, GL_LINEAR_ATTENUATION, 3)", glLighti(GL_LIGHT2, GL_LINEAR_ATTENUATION, 3));
    raw_light("linear attenuation", GL_LIGHT2, GL_LINEAR_ATTENUATION);

    /* ---------------- glLightf/glLighti with a vector pname: accepted, (v,0,0,0) ---------------- */
    E("glLightf(GL_LIGHT3, GL_AMBIENT, 0.5)", glLightf(GL_LIGHT3, GL_AMBIENT, 0.5f));
    lf("LIGHT3 ambient", GL_LIGHT3, GL_AMBIENT, 4);
    E("glLightf(GL_LIGHT3, GL_DIFFUSE, 0.25)", glLightf(GL_LIGHT3, GL_DIFFUSE, 0.25f));
    lf("LIGHT3 diffuse", GL_LIGHT3, GL_DIFFUSE, 4);
    E("glLightf(GL_LIGHT3, GL_SPECULAR, 2)", glLightf(GL_LIGHT3, GL_SPECULAR, 2.0f));
    lf("LIGHT3 specular", GL_LIGHT3, GL_SPECULAR, 4);
    E("glLightf(GL_LIGHT3, GL_POSITION, 3)", glLightf(GL_LIGHT3, GL_POSITION, 3.0f));
    lf("LIGHT3 position", GL_LIGHT3, GL_POSITION, 4);
    E("glLightf(GL_LIGHT3, GL_SPOT_DIRECTION, 4)", glLightf(GL_LIGHT3, GL_SPOT_DIRECTION, 4.0f));
    lf("LIGHT3 spot direction", GL_LIGHT3, GL_SPOT_DIRECTION, 3);
    E("glLighti(GL_LIGHT3, GL_POSITION, 5)", glLighti(GL_LIGHT3, GL_POSITION, 5));
    lf("LIGHT3 position", GL_LIGHT3, GL_POSITION, 4);

    /* ---------------- integer vector forms ---------------- */
    i4[0] = 2147483647;
    i4[1] = 0;
    i4[2] = -2147483647 - 1;
    i4[3] = 1073741823;
    E("glLightiv(GL_LIGHT4, GL_DIFFUSE, {INT_MAX, 0, INT_MIN, 2^30-1})", glLightiv(GL_LIGHT4, GL_DIFFUSE, i4));
    lf("LIGHT4 diffuse", GL_LIGHT4, GL_DIFFUSE, 4);
    i4[0] = 1;
    i4[1] = -2;
    i4[2] = 3;
    i4[3] = 1;
    E("glLightiv(GL_LIGHT4, GL_POSITION, {1,-2,3,1})", glLightiv(GL_LIGHT4, GL_POSITION, i4));
    lf("LIGHT4 position", GL_LIGHT4, GL_POSITION, 4);
    E("glLightiv(GL_LIGHT4, GL_SPOT_DIRECTION, {1,-2,3})", glLightiv(GL_LIGHT4, GL_SPOT_DIRECTION, i4));
    lf("LIGHT4 spot direction", GL_LIGHT4, GL_SPOT_DIRECTION, 3);
    i4[0] = 200;
    E("glLightiv(GL_LIGHT4, GL_SPOT_EXPONENT, {200})", glLightiv(GL_LIGHT4, GL_SPOT_EXPONENT, i4));
    raw_light("LIGHT4 spot exponent", GL_LIGHT4, GL_SPOT_EXPONENT);

    /* ---------------- glLight inside glBegin/glEnd ---------------- */
    IN_BEGIN("glLightfv(GL_LIGHT5, GL_DIFFUSE, v)", glLightfv(GL_LIGHT5, GL_DIFFUSE, v4));
    lf("LIGHT5 diffuse (unchanged)", GL_LIGHT5, GL_DIFFUSE, 4);
    IN_BEGIN("glLightf(GL_LIGHT5, GL_SPOT_EXPONENT, 500)", glLightf(GL_LIGHT5, GL_SPOT_EXPONENT, 500.0f));
    IN_BEGIN("glLightf(GL_LIGHT0+8, GL_SPOT_EXPONENT, 1)", glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1.0f));
    IN_BEGIN("glGetLightfv(GL_LIGHT5, GL_DIFFUSE)", glGetLightfv(GL_LIGHT5, GL_DIFFUSE, f4));
    E("glGetError again after the Begin/End errors", (void)0);

    /* ---------------- glGetLight errors: params untouched ---------------- */
    f4[0] = f4[1] = f4[2] = f4[3] = -777.0f;
    E("glGetLightfv(GL_LIGHT0+8, GL_DIFFUSE)", glGetLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, f4));
    sg_floats(OUT, "  params", f4, 4);
    E("glGetLightfv(GL_LIGHT0, 0x1234)", glGetLightfv(GL_LIGHT0, 0x1234, f4));
    E("glGetLightfv(GL_LIGHT0, GL_SHININESS)", glGetLightfv(GL_LIGHT0, GL_SHININESS, f4));
    sg_floats(OUT, "  params", f4, 4);
    i4[0] = i4[1] = i4[2] = i4[3] = -777;
    E("glGetLightiv(GL_LIGHT0-1, GL_AMBIENT)", glGetLightiv(GL_LIGHT0 - 1, GL_AMBIENT, i4));
    E("glGetLightiv(GL_LIGHT0, GL_EMISSION)", glGetLightiv(GL_LIGHT0, GL_EMISSION, i4));
    sg_ints(OUT, "  params", i4, 4);
    glBegin(GL_POINTS);
    glGetLightiv(GL_LIGHT0, GL_DIFFUSE, i4);
    glEnd();
    sg_err(OUT, "glGetLightiv inside glBegin/glEnd");
    sg_ints(OUT, "  params", i4, 4);

    /* ---------------- glMaterial ---------------- */
    E("glMaterialf(0, GL_SHININESS, 500) (face checked first)", glMaterialf(0, GL_SHININESS, 500.0f));
    E("glMaterialf(GL_LEFT, GL_SHININESS, 10)", glMaterialf(GL_LEFT, GL_SHININESS, 10.0f));
    E("glMaterialfv(GL_FRONT, 0x1234, v)", glMaterialfv(GL_FRONT, 0x1234, v4));
    E("glMaterialf(GL_FRONT, GL_SPOT_EXPONENT, 1)", glMaterialf(GL_FRONT, GL_SPOT_EXPONENT, 1.0f));
    E("glMaterialfv(GL_BACK, GL_POSITION, v)", glMaterialfv(GL_BACK, GL_POSITION, v4));
    E("glMaterialiv(GL_FRONT_AND_BACK, GL_SPOT_CUTOFF, i)", glMaterialiv(GL_FRONT_AND_BACK, GL_SPOT_CUTOFF, i4));
    E("glMaterialf(GL_FRONT, GL_SHININESS, 10)", glMaterialf(GL_FRONT, GL_SHININESS, 10.0f));
    E("glMaterialf(GL_FRONT, GL_SHININESS, -1)", glMaterialf(GL_FRONT, GL_SHININESS, -1.0f));
    E("glMaterialf(GL_FRONT, GL_SHININESS, 128.001)", glMaterialf(GL_FRONT, GL_SHININESS, 128.001f));
    E("glMaterialf(GL_FRONT, GL_SHININESS, 129)", glMaterialf(GL_FRONT, GL_SHININESS, 129.0f));
    E("glMaterialf(GL_FRONT, GL_SHININESS, f_inf)", glMaterialf(GL_FRONT, GL_SHININESS, f_inf));
    E("glMateriali(GL_FRONT, GL_SHININESS, 200)", glMateriali(GL_FRONT, GL_SHININESS, 200));
    f4[0] = 300.0f;
    E("glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, {300})", glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, f4));
    raw_material("front shininess after the failures (10)", GL_FRONT, GL_SHININESS);
    raw_material("back shininess after the failures (0)", GL_BACK, GL_SHININESS);
    E("glMaterialf(GL_FRONT, GL_SHININESS, 128)", glMaterialf(GL_FRONT, GL_SHININESS, 128.0f));
    raw_material("front shininess", GL_FRONT, GL_SHININESS);
    E("glMaterialf(GL_BACK, GL_SHININESS, -0)", glMaterialf(GL_BACK, GL_SHININESS, neg0));
    raw_material("back shininess (-0 stored)", GL_BACK, GL_SHININESS);
    E("glMaterialf(GL_BACK, GL_SHININESS, NaN)", glMaterialf(GL_BACK, GL_SHININESS, f_nan));
    raw_material("back shininess (NaN stored)", GL_BACK, GL_SHININESS);
    E("glMateriali(GL_FRONT_AND_BACK, GL_SHININESS, 20)", glMateriali(GL_FRONT_AND_BACK, GL_SHININESS, 20));
    raw_material("front shininess", GL_FRONT, GL_SHININESS);
    raw_material("back shininess", GL_BACK, GL_SHININESS);
    i4[0] = 2147483647;
    i4[1] = 0;
    i4[2] = -2147483647 - 1;
    i4[3] = 2147483647;
    E("glMaterialiv(GL_BACK, GL_DIFFUSE, {INT_MAX, 0, INT_MIN, INT_MAX})", glMaterialiv(GL_BACK, GL_DIFFUSE, i4));
    mf("back diffuse", GL_BACK, GL_DIFFUSE, 4);
    mf("front diffuse (unchanged)", GL_FRONT, GL_DIFFUSE, 4);
    f4[0] = 0.1f;
    f4[1] = 0.2f;
    f4[2] = 0.3f;
    f4[3] = 0.4f;
    E("glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, v)",
      glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, f4));
    mf("front ambient", GL_FRONT, GL_AMBIENT, 4);
    mf("back diffuse", GL_BACK, GL_DIFFUSE, 4);
    f4[0] = 2.0f;
    f4[1] = -1.0f;
    f4[2] = 0.5f;
    f4[3] = 1.5f;
    E("glMaterialfv(GL_FRONT, GL_EMISSION, {2,-1,0.5,1.5}) (not clamped)", glMaterialfv(GL_FRONT, GL_EMISSION, f4));
    mf("front emission", GL_FRONT, GL_EMISSION, 4);

    /* glMaterial errors inside glBegin/glEnd: still INVALID_VALUE / INVALID_ENUM */
    IN_BEGIN("glMaterialf(GL_FRONT, GL_SHININESS, 200)", glMaterialf(GL_FRONT, GL_SHININESS, 200.0f));
    IN_BEGIN("glMaterialf(0, GL_SHININESS, 5)", glMaterialf(0, GL_SHININESS, 5.0f));
    IN_BEGIN("glMaterialfv(GL_FRONT, 0x1234, v)", glMaterialfv(GL_FRONT, 0x1234, v4));
    IN_BEGIN("glMaterialf(GL_FRONT, GL_SHININESS, 64) (valid)", glMaterialf(GL_FRONT, GL_SHININESS, 64.0f));
    raw_material("front shininess after the Begin/End calls (64)", GL_FRONT, GL_SHININESS);

    /* ---------------- glGetMaterial errors ---------------- */
    f4[0] = f4[1] = f4[2] = f4[3] = -777.0f;
    E("glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE)", glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, f4));
    sg_floats(OUT, "  params", f4, 4);
    E("glGetMaterialfv(0, GL_DIFFUSE)", glGetMaterialfv(0, GL_DIFFUSE, f4));
    E("glGetMaterialfv(GL_FRONT, 0x1234)", glGetMaterialfv(GL_FRONT, 0x1234, f4));
    E("glGetMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)", glGetMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, f4));
    E("glGetMaterialfv(GL_BACK, GL_SPOT_EXPONENT)", glGetMaterialfv(GL_BACK, GL_SPOT_EXPONENT, f4));
    sg_floats(OUT, "  params", f4, 4);
    i4[0] = i4[1] = i4[2] = i4[3] = -777;
    E("glGetMaterialiv(GL_FRONT_AND_BACK, GL_SHININESS)", glGetMaterialiv(GL_FRONT_AND_BACK, GL_SHININESS, i4));
    sg_ints(OUT, "  params", i4, 4);
    glBegin(GL_POINTS);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, f4);
    glEnd();
    sg_err(OUT, "glGetMaterialfv inside glBegin/glEnd");
    sg_floats(OUT, "  params", f4, 4);

    /* ---------------- glLightModel ---------------- */
    bools("light model defaults");
    E("glLightModelf(0x1234, 1)", glLightModelf(0x1234, 1.0f));
    E("glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FRONT)",
      glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FRONT));
    E("glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, 0)", glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, 0));
    E("glLightModelfv(GL_SHININESS, v)", glLightModelfv(GL_SHININESS, v4));
    bools("after the failures (unchanged)");
    E("glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, (float)GL_SEPARATE_SPECULAR_COLOR)",
      glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, (GLfloat)GL_SEPARATE_SPECULAR_COLOR));
    bools("after COLOR_CONTROL separate");
    E("glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR)",
      glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR));
    E("glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 0.5)", glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 0.5f));
    bools("LOCAL_VIEWER 0.5");
    E("glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 0)", glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 0.0f));
    E("glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, -2)", glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, -2.0f));
    bools("LOCAL_VIEWER -2");
    E("glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0)", glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0));
    E("glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, NaN)", glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, f_nan));
    bools("LOCAL_VIEWER NaN");
    E("glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, -0)", glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, neg0));
    bools("LOCAL_VIEWER -0");
    E("glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0.5)", glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0.5f));
    bools("TWO_SIDE 0.5");
    E("glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0)", glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0));
    E("glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, -2)", glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, -2));
    bools("TWO_SIDE -2");
    E("glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0)", glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0.0f));
    E("glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, NaN)", glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, f_nan));
    bools("TWO_SIDE NaN");
    E("glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.3)", glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.3f));
    sg_getf(OUT, "GL_LIGHT_MODEL_AMBIENT", GL_LIGHT_MODEL_AMBIENT, 4);
    f4[0] = 2.0f;
    f4[1] = -1.0f;
    f4[2] = 0.5f;
    f4[3] = 1.0f;
    E("glLightModelfv(GL_LIGHT_MODEL_AMBIENT, {2,-1,0.5,1}) (not clamped)",
      glLightModelfv(GL_LIGHT_MODEL_AMBIENT, f4));
    sg_getf(OUT, "GL_LIGHT_MODEL_AMBIENT", GL_LIGHT_MODEL_AMBIENT, 4);
    i4[0] = 2147483647;
    i4[1] = 0;
    i4[2] = -2147483647 - 1;
    i4[3] = 1073741823;
    E("glLightModeliv(GL_LIGHT_MODEL_AMBIENT, {INT_MAX, 0, INT_MIN, 2^30-1})",
      glLightModeliv(GL_LIGHT_MODEL_AMBIENT, i4));
    sg_getf(OUT, "GL_LIGHT_MODEL_AMBIENT", GL_LIGHT_MODEL_AMBIENT, 4);
    IN_BEGIN("glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1)", glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1));
    bools("after the Begin/End call (unchanged)");

    /* ---------------- glColorMaterial ---------------- */
    cm_state("color material defaults");
    E("glColorMaterial(GL_FRONT, GL_SHININESS)", glColorMaterial(GL_FRONT, GL_SHININESS));
    E("glColorMaterial(GL_LEFT, GL_DIFFUSE)", glColorMaterial(GL_LEFT, GL_DIFFUSE));
    E("glColorMaterial(0, GL_DIFFUSE)", glColorMaterial(0, GL_DIFFUSE));
    E("glColorMaterial(GL_BACK, 0x1234)", glColorMaterial(GL_BACK, 0x1234));
    E("glColorMaterial(GL_BACK, GL_POSITION)", glColorMaterial(GL_BACK, GL_POSITION));
    E("glColorMaterial(0x1234, GL_SHININESS)", glColorMaterial(0x1234, GL_SHININESS));
    cm_state("after the failures (unchanged)");
    E("glColorMaterial(GL_BACK, GL_SPECULAR)", glColorMaterial(GL_BACK, GL_SPECULAR));
    cm_state("after glColorMaterial(GL_BACK, GL_SPECULAR)");
    IN_BEGIN("glColorMaterial(GL_FRONT, GL_EMISSION)", glColorMaterial(GL_FRONT, GL_EMISSION));
    cm_state("after the Begin/End call (unchanged)");

    /* ---------------- the sticky first error ---------------- */
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 100.0f);
    glLightf(GL_LIGHT0 + 8, GL_SPOT_CUTOFF, 10.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 500.0f);
    sg_err(OUT, "INVALID_VALUE, INVALID_ENUM, INVALID_VALUE in a row: first");
    sg_err(OUT, "then");
    return 0;
}
