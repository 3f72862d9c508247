/* point_params: glPointParameter{f,i}[v] (GL 1.4) state and errors, and the point and line size ranges Mesa's
 * llvmpipe reports: GL_ALIASED_POINT_SIZE_RANGE, GL_SMOOTH_POINT_SIZE_RANGE/GRANULARITY,
 * GL_ALIASED_LINE_WIDTH_RANGE, GL_SMOOTH_LINE_WIDTH_RANGE/GRANULARITY; GL_POINT_BIT push/pop of the parameters.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#ifndef GL_POINT_SIZE_MIN
#define GL_POINT_SIZE_MIN 0x8126
#define GL_POINT_SIZE_MAX 0x8127
#define GL_POINT_FADE_THRESHOLD_SIZE 0x8128
#define GL_POINT_DISTANCE_ATTENUATION 0x8129
#endif

typedef void (*pf_f)(GLenum, GLfloat);
typedef void (*pf_fv)(GLenum, const GLfloat *);
typedef void (*pf_i)(GLenum, GLint);
typedef void (*pf_iv)(GLenum, const GLint *);

static void show(const char *label)
{
    char l[128];
    snprintf(l, sizeof l, "%s min", label);
    sg_getf("state", l, GL_POINT_SIZE_MIN, 1);
    snprintf(l, sizeof l, "%s max", label);
    sg_getf("state", l, GL_POINT_SIZE_MAX, 1);
    snprintf(l, sizeof l, "%s fade", label);
    sg_getf("state", l, GL_POINT_FADE_THRESHOLD_SIZE, 1);
    snprintf(l, sizeof l, "%s attenuation", label);
    sg_getf("state", l, GL_POINT_DISTANCE_ATTENUATION, 3);
}

int main(int argc, char **argv)
{
    static const GLfloat att[3] = {1.0f, 0.25f, 0.125f};
    static const GLint atti[3] = {2, 3, 4};
    GLfloat one = 3.5f;
    GLint onei = 6;
    pf_f f;
    pf_fv fv;
    pf_i i;
    pf_iv iv;
    sg_init(argc, argv);
    sg_make_context(8, 8);
    f = (pf_f)OSMesaGetProcAddress("glPointParameterf");
    fv = (pf_fv)OSMesaGetProcAddress("glPointParameterfv");
    i = (pf_i)OSMesaGetProcAddress("glPointParameteri");
    iv = (pf_iv)OSMesaGetProcAddress("glPointParameteriv");
    if (!f || !fv || !i || !iv)
        sg_fail("glPointParameter entry points");

    sg_getf("state", "GL_ALIASED_POINT_SIZE_RANGE", GL_ALIASED_POINT_SIZE_RANGE, 2);
    sg_getf("state", "GL_SMOOTH_POINT_SIZE_RANGE", GL_SMOOTH_POINT_SIZE_RANGE, 2);
    sg_getf("state", "GL_SMOOTH_POINT_SIZE_GRANULARITY", GL_SMOOTH_POINT_SIZE_GRANULARITY, 1);
    sg_getf("state", "GL_ALIASED_LINE_WIDTH_RANGE", GL_ALIASED_LINE_WIDTH_RANGE, 2);
    sg_getf("state", "GL_SMOOTH_LINE_WIDTH_RANGE", GL_SMOOTH_LINE_WIDTH_RANGE, 2);
    sg_getf("state", "GL_SMOOTH_LINE_WIDTH_GRANULARITY", GL_SMOOTH_LINE_WIDTH_GRANULARITY, 1);
    show("default");

    f(GL_POINT_SIZE_MIN, 2.0f);
    f(GL_POINT_SIZE_MAX, 40.0f);
    f(GL_POINT_FADE_THRESHOLD_SIZE, 1.5f);
    fv(GL_POINT_DISTANCE_ATTENUATION, att);
    sg_err("state", "valid f/fv");
    show("set f");
    i(GL_POINT_SIZE_MIN, 3);
    iv(GL_POINT_SIZE_MAX, &onei);
    fv(GL_POINT_FADE_THRESHOLD_SIZE, &one);
    iv(GL_POINT_DISTANCE_ATTENUATION, atti);
    sg_err("state", "valid i/iv");
    show("set i");
    f(GL_POINT_DISTANCE_ATTENUATION, 5.0f);
    sg_err("state", "scalar attenuation");
    show("scalar attenuation");

    f(GL_POINT_SIZE_MIN, -1.0f);
    sg_err("state", "negative min");
    f(GL_POINT_SIZE_MAX, -0.5f);
    sg_err("state", "negative max");
    i(GL_POINT_FADE_THRESHOLD_SIZE, -2);
    sg_err("state", "negative fade");
    f(GL_POINT_SIZE, 2.0f);
    sg_err("state", "GL_POINT_SIZE pname");
    f(0x1234, 2.0f);
    sg_err("state", "bad pname");
    show("after errors");

    glPushAttrib(GL_POINT_BIT);
    f(GL_POINT_SIZE_MIN, 9.0f);
    fv(GL_POINT_DISTANCE_ATTENUATION, att);
    glPopAttrib();
    show("after pop");
    glBegin(GL_POINTS);
    f(GL_POINT_SIZE_MIN, 1.0f);
    glEnd();
    sg_err("state", "inside begin/end");
    return 0;
}
