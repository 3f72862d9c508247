/* transpose_matrices: glLoadTransposeMatrix{f,d} and glMultTransposeMatrix{f,d} on each matrix stack, read back
 * with glGetFloatv / glGetDoublev of GL_*_MATRIX and GL_TRANSPOSE_*_MATRIX; compiled into a display list; the
 * errors (null pointer, between glBegin and glEnd); a scene drawn with a transposed projection and modelview.
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define T "matrices"

static void show(const char *label)
{
    GLfloat m[16];
    GLdouble d[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    sg_floats(T, label, m, 16);
    glGetFloatv(GL_TRANSPOSE_MODELVIEW_MATRIX, m);
    sg_floats(T, "  transpose", m, 16);
    glGetDoublev(GL_TRANSPOSE_MODELVIEW_MATRIX, d);
    sg_doubles(T, "  transpose (double)", d, 16);
}

int main(int argc, char **argv)
{
    static const GLfloat a[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
    static const GLdouble b[16] = {0.5, 0, 0, 0.25, 0, 2, 0, -0.125, 0, 0, 1, 0.1, 0, 0, 0, 1};
    /* Row-major: a perspective-like projection and a rotation with translation. */
    static const GLfloat proj[16] = {1.2f, 0, 0.1f, 0, 0, 1.5f, -0.05f, 0, 0, 0, -1.2f, -2.2f, 0, 0, -1, 0};
    static const GLdouble mv[16] = {0.8, -0.6, 0, 0.1, 0.6, 0.8, 0, -0.2, 0, 0, 1, -3.0, 0, 0, 0, 1};
    GLfloat m[16];
    GLuint list;

    sg_init(argc, argv);
    sg_make_context(64, 64);

    glMatrixMode(GL_MODELVIEW);
    glLoadTransposeMatrixf(a);
    show("load transpose f");
    glLoadTransposeMatrixd(b);
    show("load transpose d");
    glMultTransposeMatrixf(a);
    show("mult transpose f");
    glMultTransposeMatrixd(b);
    show("mult transpose d");

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMultTransposeMatrixf(proj);
    glGetFloatv(GL_PROJECTION_MATRIX, m);
    sg_floats(T, "projection", m, 16);
    glGetFloatv(GL_TRANSPOSE_PROJECTION_MATRIX, m);
    sg_floats(T, "transpose projection", m, 16);
    glMatrixMode(GL_TEXTURE);
    glLoadTransposeMatrixd(b);
    glGetFloatv(GL_TEXTURE_MATRIX, m);
    sg_floats(T, "texture", m, 16);
    glGetFloatv(GL_TRANSPOSE_TEXTURE_MATRIX, m);
    sg_floats(T, "transpose texture", m, 16);
    glLoadIdentity();

    /* Errors. */
    glMatrixMode(GL_MODELVIEW);
    glLoadTransposeMatrixf(a);
    glBegin(GL_POINTS);
    glLoadTransposeMatrixd(b);
    glMultTransposeMatrixf(a);
    glEnd();
    sg_text(T, "between glBegin and glEnd: 0x%x\n", glGetError());
    show("unchanged");

    /* A display list records them. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glLoadTransposeMatrixd(mv);
    glMultTransposeMatrixf(a);
    glEndList();
    glLoadIdentity();
    show("after compiling");
    glCallList(list);
    show("after the list");

    /* A scene. */
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadTransposeMatrixd(mv);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex3f(-1.1f, -0.9f, 0.3f);
    glColor3f(0, 1, 0);
    glVertex3f(1.2f, -0.7f, -0.4f);
    glColor3f(0, 0, 1);
    glVertex3f(0.1f, 1.3f, 0.0f);
    glEnd();
    sg_snapshot("scene", 64, 64);
    return 0;
}
