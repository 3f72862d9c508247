/* errors: glGetError after many bad calls, following the reference error table: bad enums (glMatrixMode, glBegin,
 * glEnable/glDisable/glIsEnabled, glShadeModel, glDepthFunc, glCullFace, glFrontFace, glPolygonMode, glHint,
 * glGetFloatv, glGetString), bad values (negative glViewport, glOrtho/glFrustum incl. the cast-to-float cases,
 * glPointSize, glLineWidth, glClear mask, glPixelStorei), stack overflow/underflow, glReadPixels with a bad format,
 * type or size, commands between glBegin and glEnd (including glGetError there, nested glBegin, and glEnd without
 * glBegin), and the sticky first error. After most failures the state is printed to show it is unchanged. One image
 * shows that a triangle with illegal commands between its vertices is still drawn completely.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "errors"
#define W 32
#define H 32

#define E(label, call)                                                                                                \
    do {                                                                                                              \
        call;                                                                                                         \
        sg_err(OUT, label);                                                                                           \
    } while (0)

/* Runs `call` between glBegin(GL_POINTS) and glEnd and prints the error seen after glEnd. */
#define IN_BEGIN(label, call)                                                                                         \
    do {                                                                                                              \
        glBegin(GL_POINTS);                                                                                           \
        glVertex2f(-2.0f, -2.0f);                                                                                     \
        call;                                                                                                         \
        glVertex2f(-2.0f, -2.0f);                                                                                     \
        glEnd();                                                                                                      \
        sg_err(OUT, "inside glBegin/glEnd: " label);                                                                  \
    } while (0)

static void geti(const char *label, GLenum pname, int n)
{
    sg_geti(OUT, label, pname, n);
}

int main(int argc, char **argv)
{
    static unsigned char px[W * H * 4];
    GLfloat f[16];
    GLint iv[4];
    GLboolean b;
    int i;

    sg_init(argc, argv);
    sg_make_context(W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    E("no error yet", (void)0);

    /* ---- bad enums ---- */
    E("glMatrixMode(0x1234)", glMatrixMode(0x1234));
    E("glMatrixMode(GL_COLOR)", glMatrixMode(GL_COLOR));
    geti("GL_MATRIX_MODE after the failures", GL_MATRIX_MODE, 1);
    E("glBegin(0x000F)", glBegin(0x000F));
    E("glEnd after the failed glBegin", glEnd());
    E("glBegin(0xFFFF)", glBegin(0xFFFF));
    E("glEnd after the failed glBegin", glEnd());
    E("glEnable(0x1234)", glEnable(0x1234));
    E("glDisable(0xBEEF)", glDisable(0xBEEF));
    b = glIsEnabled(0x1234);
    sg_text(OUT, "glIsEnabled(0x1234) returned %d\n", (int)b);
    sg_err(OUT, "glIsEnabled(0x1234)");
    E("glEnable(GL_LIGHT0 + 8)", glEnable(GL_LIGHT0 + 8));
    b = glIsEnabled(GL_LIGHT0 + 8);
    sg_text(OUT, "glIsEnabled(GL_LIGHT0 + 8) returned %d\n", (int)b);
    sg_err(OUT, "glIsEnabled(GL_LIGHT0 + 8)");
    E("glShadeModel(GL_LINE)", glShadeModel(GL_LINE));
    E("glShadeModel(0)", glShadeModel(0));
    geti("GL_SHADE_MODEL after the failures", GL_SHADE_MODEL, 1);
    E("glDepthFunc(GL_LINE)", glDepthFunc(GL_LINE));
    E("glDepthFunc(GL_NEVER - 1)", glDepthFunc(GL_NEVER - 1));
    E("glDepthFunc(GL_ALWAYS + 1)", glDepthFunc(GL_ALWAYS + 1));
    geti("GL_DEPTH_FUNC after the failures", GL_DEPTH_FUNC, 1);
    E("glCullFace(GL_CCW)", glCullFace(GL_CCW));
    E("glCullFace(GL_LEFT)", glCullFace(GL_LEFT));
    geti("GL_CULL_FACE_MODE after the failures", GL_CULL_FACE_MODE, 1);
    E("glFrontFace(GL_FRONT)", glFrontFace(GL_FRONT));
    E("glFrontFace(0)", glFrontFace(0));
    geti("GL_FRONT_FACE after the failures", GL_FRONT_FACE, 1);
    E("glPolygonMode(GL_FRONT, GL_FRONT)", glPolygonMode(GL_FRONT, GL_FRONT));
    E("glPolygonMode(GL_LEFT, GL_LINE)", glPolygonMode(GL_LEFT, GL_LINE));
    E("glPolygonMode(GL_FRONT_AND_BACK, GL_TRIANGLES)", glPolygonMode(GL_FRONT_AND_BACK, GL_TRIANGLES));
    geti("GL_POLYGON_MODE after the failures", GL_POLYGON_MODE, 2);
    E("glHint(GL_PERSPECTIVE_CORRECTION_HINT, 0x1234)", glHint(GL_PERSPECTIVE_CORRECTION_HINT, 0x1234));
    E("glHint(0x1234, GL_NICEST)", glHint(0x1234, GL_NICEST));
    geti("GL_PERSPECTIVE_CORRECTION_HINT after the failures", GL_PERSPECTIVE_CORRECTION_HINT, 1);
    for (i = 0; i < 16; i++)
        f[i] = -777.0f;
    glGetFloatv(0x1234, f);
    sg_err(OUT, "glGetFloatv(0x1234)");
    sg_floats(OUT, "glGetFloatv(0x1234) output (untouched)", f, 4);
    sg_text(OUT, "glGetString(0x1234) is %s\n", glGetString(0x1234) ? "non-NULL" : "NULL");
    sg_err(OUT, "glGetString(0x1234)");
    E("glPixelStorei(0x1234, 1)", glPixelStorei(0x1234, 1));

    /* ---- bad values ---- */
    E("glViewport(0, 0, -1, 5)", glViewport(0, 0, -1, 5));
    E("glViewport(3, 4, 5, -6)", glViewport(3, 4, 5, -6));
    geti("GL_VIEWPORT after the failures", GL_VIEWPORT, 4);
    E("glViewport(1, 2, 0, 0)", glViewport(1, 2, 0, 0));
    geti("GL_VIEWPORT after glViewport(1, 2, 0, 0)", GL_VIEWPORT, 4);
    glViewport(0, 0, W, H);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glTranslatef(0.25f, 0.5f, 0.75f);
    E("glOrtho(1, 1, 0, 1, 0, 1)", glOrtho(1, 1, 0, 1, 0, 1));
    E("glOrtho(0, 1, 2, 2, 0, 1)", glOrtho(0, 1, 2, 2, 0, 1));
    E("glOrtho(0, 1, 0, 1, 3, 3)", glOrtho(0, 1, 0, 1, 3, 3));
    E("glOrtho(1, 1 + 1e-9, 0, 1, 0, 1) (equal as floats)", glOrtho(1, 1 + 1e-9, 0, 1, 0, 1));
    E("glFrustum(-1, 1, -1, 1, 0, 10)", glFrustum(-1, 1, -1, 1, 0, 10));
    E("glFrustum(-1, 1, -1, 1, -1, 10)", glFrustum(-1, 1, -1, 1, -1, 10));
    E("glFrustum(-1, 1, -1, 1, 1, 0)", glFrustum(-1, 1, -1, 1, 1, 0));
    E("glFrustum(-1, 1, -1, 1, 1, -5)", glFrustum(-1, 1, -1, 1, 1, -5));
    E("glFrustum(2, 2, -1, 1, 1, 10)", glFrustum(2, 2, -1, 1, 1, 10));
    E("glFrustum(-1, 1, 3, 3, 1, 10)", glFrustum(-1, 1, 3, 3, 1, 10));
    E("glFrustum(-1, 1, -1, 1, 4, 4)", glFrustum(-1, 1, -1, 1, 4, 4));
    E("glFrustum(-1, 1, -1, 1, 1e-50, 10) (near is 0 as a float)", glFrustum(-1, 1, -1, 1, 1e-50, 10));
    sg_getf(OUT, "projection after the failures", GL_PROJECTION_MATRIX, 16);
    E("glFrustum(-1, 1, -1, 1, 10, 1) (near > far is legal)", glFrustum(-1, 1, -1, 1, 10, 1));
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);

    E("glPointSize(0)", glPointSize(0.0f));
    E("glPointSize(-1)", glPointSize(-1.0f));
    sg_getf(OUT, "GL_POINT_SIZE after the failures", GL_POINT_SIZE, 1);
    E("glLineWidth(-1)", glLineWidth(-1.0f));
    E("glLineWidth(0)", glLineWidth(0.0f));
    sg_getf(OUT, "GL_LINE_WIDTH after the failures", GL_LINE_WIDTH, 1);
    E("glClear(0x00000010)", glClear(0x00000010));
    E("glPixelStorei(GL_PACK_ALIGNMENT, 3)", glPixelStorei(GL_PACK_ALIGNMENT, 3));
    E("glPixelStorei(GL_PACK_ALIGNMENT, 0)", glPixelStorei(GL_PACK_ALIGNMENT, 0));
    E("glPixelStorei(GL_PACK_ROW_LENGTH, -1)", glPixelStorei(GL_PACK_ROW_LENGTH, -1));
    geti("GL_PACK_ALIGNMENT after the failures", GL_PACK_ALIGNMENT, 1);
    geti("GL_PACK_ROW_LENGTH after the failures", GL_PACK_ROW_LENGTH, 1);

    /* ---- stacks ---- */
    for (i = 0; i < 31; i++)
        glPushMatrix();
    E("31 pushes", (void)0);
    E("glPushMatrix on a full modelview stack", glPushMatrix());
    for (i = 0; i < 31; i++)
        glPopMatrix();
    E("31 pops", (void)0);
    E("glPopMatrix on a 1-deep stack", glPopMatrix());
    geti("GL_MODELVIEW_STACK_DEPTH", GL_MODELVIEW_STACK_DEPTH, 1);

    /* ---- glReadPixels ---- */
    memset(px, 0x11, sizeof px);
    /* An unknown format is INVALID_ENUM by the spec; Mesa 22.3 agrees for GL_TRIANGLES (0x0004) but answers
     * INVALID_OPERATION for some other values (0x1234, 0xFFFF, 0, GL_BYTE), a Mesa quirk left out of the test. */
    E("glReadPixels format GL_TRIANGLES", glReadPixels(0, 0, 4, 4, GL_TRIANGLES, GL_UNSIGNED_BYTE, px));
    E("glReadPixels format GL_COLOR_INDEX on an RGBA buffer",
      glReadPixels(0, 0, 4, 4, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, px));
    E("glReadPixels format GL_STENCIL_INDEX without a stencil buffer",
      glReadPixels(0, 0, 4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, px));
    E("glReadPixels type GL_BITMAP with GL_RGBA", glReadPixels(0, 0, 4, 4, GL_RGBA, GL_BITMAP, px));
    E("glReadPixels type 0x1234", glReadPixels(0, 0, 4, 4, GL_RGBA, 0x1234, px));
    E("glReadPixels width -1", glReadPixels(0, 0, -1, 4, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glReadPixels height -3", glReadPixels(0, 0, 4, -3, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("glReadPixels 0 x 0", glReadPixels(0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    sg_text(OUT, "buffer after the failed reads untouched: %s\n", px[0] == 0x11 && px[63] == 0x11 ? "yes" : "no");

    /* ---- between glBegin and glEnd ---- */
    glBegin(GL_POINTS);
    glVertex2f(-2.0f, -2.0f);
    glOrtho(0, 1, 0, 1, 0, 1);
    sg_err(OUT, "glGetError inside glBegin/glEnd after an illegal glOrtho");
    glEnd();
    sg_err(OUT, "glGetError after glEnd");
    IN_BEGIN("glOrtho", glOrtho(0, 1, 0, 1, 0, 1));
    IN_BEGIN("glFrustum", glFrustum(-1, 1, -1, 1, 1, 10));
    IN_BEGIN("glMatrixMode", glMatrixMode(GL_PROJECTION));
    IN_BEGIN("glLoadIdentity", glLoadIdentity());
    IN_BEGIN("glPushMatrix", glPushMatrix());
    IN_BEGIN("glPopMatrix", glPopMatrix());
    IN_BEGIN("glTranslatef", glTranslatef(1, 2, 3));
    IN_BEGIN("glShadeModel(GL_SMOOTH) (already smooth)", glShadeModel(GL_SMOOTH));
    IN_BEGIN("glEnable(GL_DEPTH_TEST)", glEnable(GL_DEPTH_TEST));
    IN_BEGIN("glDisable(GL_DEPTH_TEST)", glDisable(GL_DEPTH_TEST));
    IN_BEGIN("glDepthFunc", glDepthFunc(GL_ALWAYS));
    IN_BEGIN("glDepthRange", glDepthRange(0.2, 0.4));
    IN_BEGIN("glViewport", glViewport(0, 0, 8, 8));
    IN_BEGIN("glClear", glClear(GL_COLOR_BUFFER_BIT));
    IN_BEGIN("glClearColor", glClearColor(1, 0, 0, 1));
    IN_BEGIN("glColorMask", glColorMask(0, 0, 0, 0));
    IN_BEGIN("glCullFace", glCullFace(GL_FRONT));
    IN_BEGIN("glPointSize", glPointSize(4.0f));
    IN_BEGIN("glLineWidth", glLineWidth(4.0f));
    IN_BEGIN("glPolygonMode", glPolygonMode(GL_FRONT_AND_BACK, GL_LINE));
    IN_BEGIN("glGetFloatv", glGetFloatv(GL_CURRENT_COLOR, f));
    IN_BEGIN("glGetIntegerv", glGetIntegerv(GL_VIEWPORT, iv));
    IN_BEGIN("glFlush", glFlush());
    IN_BEGIN("glFinish", glFinish());
    IN_BEGIN("glReadPixels", glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    IN_BEGIN("glPixelStorei", glPixelStorei(GL_PACK_ALIGNMENT, 1));
    IN_BEGIN("glColor4f, glNormal3f (legal)", (glColor4f(1, 1, 1, 1), glNormal3f(0, 0, 1)));
    glBegin(GL_POINTS);
    b = glIsEnabled(GL_DEPTH_TEST);
    glEnd();
    sg_text(OUT, "glIsEnabled inside glBegin/glEnd returned %d\n", (int)b);
    sg_err(OUT, "inside glBegin/glEnd: glIsEnabled");
    geti("GL_MATRIX_MODE after the illegal calls", GL_MATRIX_MODE, 1);
    geti("GL_VIEWPORT after the illegal calls", GL_VIEWPORT, 4);
    geti("GL_DEPTH_FUNC after the illegal calls", GL_DEPTH_FUNC, 1);
    sg_getf(OUT, "GL_DEPTH_RANGE after the illegal calls", GL_DEPTH_RANGE, 2);
    sg_getf(OUT, "GL_COLOR_CLEAR_VALUE after the illegal calls", GL_COLOR_CLEAR_VALUE, 4);
    sg_getf(OUT, "GL_POINT_SIZE after the illegal calls", GL_POINT_SIZE, 1);
    sg_getf(OUT, "modelview after the illegal calls", GL_MODELVIEW_MATRIX, 16);
    sg_text(OUT, "GL_DEPTH_TEST enabled %d\n", (int)glIsEnabled(GL_DEPTH_TEST));

    /* A nested glBegin fails and the outer primitive stays open, so one glEnd closes it (the image below shows the
     * outer triangle is drawn). */
    E("nested glBegin, then one glEnd", (glBegin(GL_TRIANGLES), glBegin(GL_POINTS), glEnd()));
    E("glEnd without glBegin", glEnd());

    /* ---- the first error sticks ---- */
    glViewport(0, 0, -1, -1);
    glEnable(0x1234);
    glPopMatrix();
    sg_err(OUT, "INVALID_VALUE then INVALID_ENUM then STACK_UNDERFLOW: first glGetError");
    sg_err(OUT, "second glGetError");

    /* ---- a primitive continues past illegal commands ---- */
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-0.87f, -0.79f);
    glOrtho(0, 100, 0, 100, -1, 1);
    glShadeModel(GL_FLAT);
    glColor3f(0, 1, 0);
    glVertex2f(0.91f, -0.63f);
    glBegin(GL_POINTS);
    glColor3f(0, 0, 1);
    glVertex2f(0.03f, 0.89f);
    glEnd();
    sg_err(OUT, "after the triangle with illegal commands inside");
    geti("GL_SHADE_MODEL after it", GL_SHADE_MODEL, 1);
    sg_snapshot("triangle_survives_illegal_calls", W, H);
    return 0;
}
