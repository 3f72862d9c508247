/* imaging_subset: the ARB_imaging entry points as Mesa 22.3 has them (not exposed): every call
 * GL_INVALID_OPERATION with its output parameters untouched, also while a display list is compiled (nothing is
 * recorded) and between glBegin and glEnd; the imaging capabilities and glGet names GL_INVALID_ENUM; GL_ARB_imaging
 * not in GL_EXTENSIONS; glMatrixMode(GL_COLOR) GL_INVALID_ENUM; GL_MIN/GL_MAX blending and glBlendColor (GL 1.4
 * core) still work.
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define T "imaging"
#define E(call)                                                                                                        \
    do {                                                                                                               \
        call;                                                                                                          \
        sg_text(T, "%s: 0x%x\n", #call, glGetError());                                                                 \
    } while (0)

int main(int argc, char **argv)
{
    static unsigned char d[256];
    GLfloat f[4] = {-7, -7, -7, -7};
    GLint iv[4] = {-7, -7, -7, -7};
    GLint v = -7;
    GLuint list;
    const char *ext, *p;
    int has = 0;
    static const GLenum caps[] = {GL_COLOR_TABLE, GL_POST_CONVOLUTION_COLOR_TABLE, GL_POST_COLOR_MATRIX_COLOR_TABLE,
                                  GL_CONVOLUTION_1D, GL_CONVOLUTION_2D, GL_SEPARABLE_2D, GL_HISTOGRAM, GL_MINMAX};
    static const GLenum gets[] = {GL_MAX_CONVOLUTION_WIDTH, GL_MAX_CONVOLUTION_HEIGHT, GL_COLOR_MATRIX,
                                  GL_COLOR_MATRIX_STACK_DEPTH, GL_MAX_COLOR_MATRIX_STACK_DEPTH,
                                  GL_POST_CONVOLUTION_RED_SCALE, GL_POST_COLOR_MATRIX_RED_BIAS};
    unsigned i;

    sg_init(argc, argv);
    sg_make_context(16, 16);
    for (i = 0; i < sizeof d; i++)
        d[i] = (unsigned char)i;

    E(glColorTable(GL_COLOR_TABLE, GL_RGBA, 16, GL_RGBA, GL_UNSIGNED_BYTE, d));
    E(glColorTable(0x1234, GL_RGBA, -1, GL_RGBA, GL_UNSIGNED_BYTE, d));
    E(glColorSubTable(GL_COLOR_TABLE, 0, 4, GL_RGBA, GL_UNSIGNED_BYTE, d));
    E(glColorTableParameterfv(GL_COLOR_TABLE, GL_COLOR_TABLE_SCALE, f));
    E(glColorTableParameteriv(GL_COLOR_TABLE, GL_COLOR_TABLE_BIAS, iv));
    E(glCopyColorTable(GL_COLOR_TABLE, GL_RGBA, 0, 0, 16));
    E(glCopyColorSubTable(GL_COLOR_TABLE, 0, 0, 0, 16));
    E(glGetColorTable(GL_COLOR_TABLE, GL_RGBA, GL_UNSIGNED_BYTE, d));
    E(glGetColorTableParameterfv(GL_COLOR_TABLE, GL_COLOR_TABLE_WIDTH, f));
    E(glGetColorTableParameteriv(GL_COLOR_TABLE, GL_COLOR_TABLE_WIDTH, iv));
    E(glConvolutionFilter1D(GL_CONVOLUTION_1D, GL_RGBA, 4, GL_RGBA, GL_UNSIGNED_BYTE, d));
    E(glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_RGBA, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, d));
    E(glConvolutionParameterf(GL_CONVOLUTION_2D, GL_CONVOLUTION_BORDER_MODE, GL_REDUCE));
    E(glConvolutionParameterfv(GL_CONVOLUTION_2D, GL_CONVOLUTION_FILTER_SCALE, f));
    E(glConvolutionParameteri(GL_CONVOLUTION_2D, GL_CONVOLUTION_BORDER_MODE, GL_REDUCE));
    E(glConvolutionParameteriv(GL_CONVOLUTION_2D, GL_CONVOLUTION_FILTER_BIAS, iv));
    E(glCopyConvolutionFilter1D(GL_CONVOLUTION_1D, GL_RGBA, 0, 0, 4));
    E(glCopyConvolutionFilter2D(GL_CONVOLUTION_2D, GL_RGBA, 0, 0, 4, 4));
    E(glGetConvolutionFilter(GL_CONVOLUTION_2D, GL_RGBA, GL_UNSIGNED_BYTE, d));
    E(glGetConvolutionParameterfv(GL_CONVOLUTION_2D, GL_CONVOLUTION_WIDTH, f));
    E(glGetConvolutionParameteriv(GL_CONVOLUTION_2D, GL_CONVOLUTION_HEIGHT, iv));
    E(glGetSeparableFilter(GL_SEPARABLE_2D, GL_RGBA, GL_UNSIGNED_BYTE, d, d + 64, d + 128));
    E(glSeparableFilter2D(GL_SEPARABLE_2D, GL_RGBA, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, d, d + 64));
    E(glHistogram(GL_HISTOGRAM, 16, GL_RGBA, GL_FALSE));
    E(glHistogram(0x1234, 16, GL_RGBA, GL_FALSE));
    E(glGetHistogram(GL_HISTOGRAM, GL_TRUE, GL_RGBA, GL_UNSIGNED_BYTE, d));
    E(glGetHistogramParameterfv(GL_HISTOGRAM, GL_HISTOGRAM_WIDTH, f));
    E(glGetHistogramParameteriv(GL_HISTOGRAM, GL_HISTOGRAM_SINK, iv));
    E(glResetHistogram(GL_HISTOGRAM));
    E(glMinmax(GL_MINMAX, GL_RGBA, GL_FALSE));
    E(glGetMinmax(GL_MINMAX, GL_TRUE, GL_RGBA, GL_UNSIGNED_BYTE, d));
    E(glGetMinmaxParameterfv(GL_MINMAX, GL_MINMAX_FORMAT, f));
    E(glGetMinmaxParameteriv(GL_MINMAX, GL_MINMAX_SINK, iv));
    E(glResetMinmax(GL_MINMAX));
    sg_floats(T, "untouched floats", f, 4);
    sg_ints(T, "untouched ints", iv, 4);
    for (i = 0; i < 8; i++)
        sg_text(T, "bytes %u: %d\n", i, d[i * 32 + 1]);

    for (i = 0; i < sizeof caps / sizeof caps[0]; i++) {
        glEnable(caps[i]);
        sg_text(T, "glEnable(0x%04x): 0x%x,", caps[i], glGetError());
        sg_text(T, " glIsEnabled %d: 0x%x\n", glIsEnabled(caps[i]), glGetError());
    }
    for (i = 0; i < sizeof gets / sizeof gets[0]; i++) {
        glGetIntegerv(gets[i], &v);
        sg_text(T, "glGetIntegerv(0x%04x): 0x%x, %d\n", gets[i], glGetError(), v);
    }
    E(glMatrixMode(GL_COLOR));
    ext = (const char *)glGetString(GL_EXTENSIONS);
    for (p = ext; p && (p = strstr(p, "GL_ARB_imaging")) != NULL; p++)
        if (p[14] == ' ' || p[14] == 0)
            has = 1;
    sg_text(T, "GL_ARB_imaging listed: %d\n", has);

    glBegin(GL_POINTS);
    glColorTable(GL_COLOR_TABLE, GL_RGBA, 16, GL_RGBA, GL_UNSIGNED_BYTE, d);
    glEnd();
    sg_text(T, "between glBegin and glEnd: 0x%x\n", glGetError());

    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    E(glColorTable(GL_COLOR_TABLE, GL_RGBA, 16, GL_RGBA, GL_UNSIGNED_BYTE, d));
    E(glResetHistogram(GL_HISTOGRAM));
    E(glConvolutionParameteri(GL_CONVOLUTION_2D, GL_CONVOLUTION_BORDER_MODE, GL_REDUCE));
    glEndList();
    E(glCallList(list));

    /* The blending ARB_imaging also names is core (GL 1.4). */
    glClearColor(0.5f, 0.25f, 0.75f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    E(glBlendEquation(GL_MIN));
    glColor4f(0.25f, 0.5f, 1.0f, 1.0f);
    glRectf(-1, -1, 0, 1);
    E(glBlendEquation(GL_MAX));
    glRectf(0, -1, 1, 1);
    E(glBlendColor(0.2f, 0.4f, 0.6f, 0.8f));
    sg_snapshot("blend", 16, 16);
    return 0;
}
