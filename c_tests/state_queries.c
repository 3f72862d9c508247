/* state_queries: glGetBooleanv, glGetIntegerv, glGetFloatv and glGetDoublev on the same state, so the type
 * conversions show (colours, normals and depth values map to the full integer range, booleans come from non-zero;
 * matrices are not printed as integers, see all4), defaults and after changes: viewport, depth range, clear colour
 * and depth, current colour and normal, matrices, enables (glEnable/glDisable/glIsEnabled of GL_DEPTH_TEST,
 * GL_CULL_FACE, GL_NORMALIZE, GL_RESCALE_NORMAL, GL_DITHER), hints, modes, masks, buffer bit depths and the
 * GL_MAX_* limits. glGetString results are only checked for NULL.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "state"

static void all4(const char *label, GLenum pname, int n)
{
    GLboolean b[16];
    GLint iv[16];
    GLfloat fv[16];
    GLdouble dv[16];
    GLint bi[16];
    char l[160];
    int i;
    for (i = 0; i < 16; i++) {
        b[i] = 77;
        iv[i] = -777;
        fv[i] = -777.0f;
        dv[i] = -777.0;
    }
    glGetBooleanv(pname, b);
    glGetIntegerv(pname, iv);
    glGetFloatv(pname, fv);
    glGetDoublev(pname, dv);
    for (i = 0; i < 16; i++)
        bi[i] = b[i];
    snprintf(l, sizeof l, "%s boolean", label);
    sg_ints(OUT, l, bi, n);
    /* A matrix read as integers should be rounded (GL 2.1 section 6.1.2), but Mesa maps it like a colour
     * (1.0 -> 2147483647); that Mesa bug is not part of the comparison. */
    if (pname != GL_MODELVIEW_MATRIX && pname != GL_PROJECTION_MATRIX) {
        snprintf(l, sizeof l, "%s integer", label);
        sg_ints(OUT, l, iv, n);
    }
    snprintf(l, sizeof l, "%s float", label);
    sg_floats(OUT, l, fv, n);
    snprintf(l, sizeof l, "%s double", label);
    sg_doubles(OUT, l, dv, n);
}

static void enables(const char *label)
{
    sg_text(OUT, "%s: DEPTH_TEST %d CULL_FACE %d NORMALIZE %d RESCALE_NORMAL %d DITHER %d (error 0x%04x)\n", label,
            (int)glIsEnabled(GL_DEPTH_TEST), (int)glIsEnabled(GL_CULL_FACE), (int)glIsEnabled(GL_NORMALIZE),
            (int)glIsEnabled(GL_RESCALE_NORMAL), (int)glIsEnabled(GL_DITHER), (unsigned)glGetError());
}

static void everything(const char *label)
{
    char l[160];
#define Q(name, n)                                                                                                    \
    do {                                                                                                              \
        snprintf(l, sizeof l, "%s %s", label, #name);                                                                 \
        all4(l, name, n);                                                                                             \
    } while (0)
    Q(GL_VIEWPORT, 4);
    Q(GL_DEPTH_RANGE, 2);
    Q(GL_COLOR_CLEAR_VALUE, 4);
    Q(GL_DEPTH_CLEAR_VALUE, 1);
    Q(GL_CURRENT_COLOR, 4);
    Q(GL_CURRENT_NORMAL, 3);
    Q(GL_MODELVIEW_MATRIX, 16);
    Q(GL_PROJECTION_MATRIX, 16);
    Q(GL_DEPTH_TEST, 1);
    Q(GL_CULL_FACE, 1);
    Q(GL_NORMALIZE, 1);
    Q(GL_RESCALE_NORMAL, 1);
    Q(GL_DEPTH_FUNC, 1);
    Q(GL_DEPTH_WRITEMASK, 1);
    Q(GL_COLOR_WRITEMASK, 4);
    Q(GL_SHADE_MODEL, 1);
    Q(GL_CULL_FACE_MODE, 1);
    Q(GL_FRONT_FACE, 1);
    Q(GL_POLYGON_MODE, 2);
    Q(GL_POINT_SIZE, 1);
    Q(GL_LINE_WIDTH, 1);
    Q(GL_MATRIX_MODE, 1);
    Q(GL_MODELVIEW_STACK_DEPTH, 1);
    Q(GL_PROJECTION_STACK_DEPTH, 1);
    Q(GL_PERSPECTIVE_CORRECTION_HINT, 1);
    Q(GL_POINT_SMOOTH_HINT, 1);
    Q(GL_LINE_SMOOTH_HINT, 1);
    Q(GL_POLYGON_SMOOTH_HINT, 1);
    Q(GL_FOG_HINT, 1);
    Q(GL_PACK_ALIGNMENT, 1);
    Q(GL_PACK_ROW_LENGTH, 1);
    sg_text(OUT, "%s: glGetError 0x%04x\n", label, (unsigned)glGetError());
#undef Q
}

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    sg_make_context(80, 60);

    sg_text(OUT, "glGetString(GL_VENDOR) %s\n", glGetString(GL_VENDOR) ? "non-NULL" : "NULL");
    sg_text(OUT, "glGetString(GL_RENDERER) %s\n", glGetString(GL_RENDERER) ? "non-NULL" : "NULL");
    sg_text(OUT, "glGetString(GL_VERSION) %s\n", glGetString(GL_VERSION) ? "non-NULL" : "NULL");
    sg_text(OUT, "glGetString(GL_EXTENSIONS) %s\n", glGetString(GL_EXTENSIONS) ? "non-NULL" : "NULL");

    all4("GL_MAX_VIEWPORT_DIMS", GL_MAX_VIEWPORT_DIMS, 2);
    all4("GL_MAX_LIGHTS", GL_MAX_LIGHTS, 1);
    all4("GL_MAX_MODELVIEW_STACK_DEPTH", GL_MAX_MODELVIEW_STACK_DEPTH, 1);
    all4("GL_MAX_PROJECTION_STACK_DEPTH", GL_MAX_PROJECTION_STACK_DEPTH, 1);
    all4("GL_MAX_TEXTURE_STACK_DEPTH", GL_MAX_TEXTURE_STACK_DEPTH, 1);
    all4("GL_RED_BITS", GL_RED_BITS, 1);
    all4("GL_GREEN_BITS", GL_GREEN_BITS, 1);
    all4("GL_BLUE_BITS", GL_BLUE_BITS, 1);
    all4("GL_ALPHA_BITS", GL_ALPHA_BITS, 1);
    all4("GL_DEPTH_BITS", GL_DEPTH_BITS, 1);

    enables("default");
    everything("default");

    /* change everything */
    glViewport(3, -4, 50, 70);
    glDepthRange(0.25, 0.8);
    glClearColor(0.1f, 0.5f, -0.5f, 2.0f);
    glClearDepth(0.3);
    glColor4f(0.2f, 0.4f, 0.6f, 0.8f);
    glNormal3f(0.5f, -0.25f, 0.75f); /* in [-1,1]: Mesa's integer mapping overflows outside */
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1.5, 1.5, -1.0, 1.0, 2.0, 50.0);
    glPushMatrix();
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(10.4f, -2.5f, 3.5f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glPushMatrix();
    glPushMatrix();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_NORMALIZE);
    glEnable(GL_RESCALE_NORMAL);
    glDisable(GL_DITHER);
    glDepthFunc(GL_GEQUAL);
    glDepthMask(GL_FALSE);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glShadeModel(GL_FLAT);
    glCullFace(GL_FRONT_AND_BACK);
    glFrontFace(GL_CW);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    glPointSize(2.5f);
    glLineWidth(3.0f);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    glHint(GL_POINT_SMOOTH_HINT, GL_FASTEST);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    glHint(GL_POLYGON_SMOOTH_HINT, GL_FASTEST);
    glHint(GL_FOG_HINT, GL_NICEST);
    glPixelStorei(GL_PACK_ALIGNMENT, 2);
    glPixelStorei(GL_PACK_ROW_LENGTH, 17);
    enables("changed");
    everything("changed");

    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    glEnable(GL_DITHER);
    enables("disabled again");

    glFlush();
    sg_err(OUT, "glFlush");
    glFinish();
    sg_err(OUT, "glFinish");
    return 0;
}
