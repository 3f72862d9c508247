/* glu_funcs: GLU at ordinary inputs. Matrices from gluOrtho2D, gluPerspective, gluLookAt and gluPickMatrix
 * (printed, and a picked, zoomed-in render of a scene), gluProject and gluUnProject results and return values (with
 * a project/unproject round trip), gluErrorString for the GLU and GL error codes, and gluGetString (only whether it
 * is NULL: the strings differ between implementations).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "glu"
#define W 64
#define H 64

static void print_matrix(const char *label, GLenum which)
{
    sg_getf(OUT, label, which, 16);
}

static void error_string(const char *label, GLenum code)
{
    const GLubyte *s = gluErrorString(code);
    sg_text(OUT, "gluErrorString(%s) = %s\n", label, s ? (const char *)s : "NULL");
}

/* %.6f, with "-0.000000" (a round-trip error of either sign) printed as "0.000000" */
static const char *f6(char *buf, double v)
{
    snprintf(buf, 32, "%.6f", v);
    if (strcmp(buf, "-0.000000") == 0)
        strcpy(buf, "0.000000");
    return buf;
}

static void scene(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-0.83f, -0.77f);
    glColor3f(0, 1, 0);
    glVertex2f(0.91f, -0.59f);
    glColor3f(0, 0, 1);
    glVertex2f(0.07f, 0.87f);
    glEnd();
}

int main(int argc, char **argv)
{
    GLdouble model[16], proj[16];
    GLint vp[4];
    /* column-major, like glLoadMatrixd */
    static const GLdouble model_m[16] = {0.8, 0.36, -0.48, 0.0, -0.28, 0.96, 0.0, 0.0,
                                         0.55, 0.2, 0.81, 0.0, 0.5, -1.25, -6.0, 1.0};
    static const GLdouble proj_m[16] = {1.6, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0,
                                        0.05, -0.1, -1.04, -1.0, 0.0, 0.0, -2.04, 0.0};
    static const GLdouble objs[4][3] = {{0.0, 0.0, 0.0}, {1.25, -0.5, -2.0}, {-3.1, 2.7, 1.9}, {0.3, 0.2, -7.5}};
    int i;

    sg_init(argc, argv);
    sg_make_context(W, H);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(-3.0, 5.0, -2.0, 7.0);
    print_matrix("gluOrtho2D(-3,5,-2,7)", GL_PROJECTION_MATRIX);
    glLoadIdentity();
    gluPerspective(60.0, 1.5, 0.5, 100.0);
    print_matrix("gluPerspective(60,1.5,0.5,100)", GL_PROJECTION_MATRIX);
    glLoadIdentity();
    gluPerspective(30.0, 0.75, 2.0, 3.0);
    print_matrix("gluPerspective(30,0.75,2,3)", GL_PROJECTION_MATRIX);
    gluPerspective(90.0, 1.0, 1.0, 10.0);
    print_matrix("then gluPerspective(90,1,1,10) (multiplied)", GL_PROJECTION_MATRIX);

    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    print_matrix("gluLookAt(0,0,5, 0,0,0, 0,1,0)", GL_MODELVIEW_MATRIX);
    glLoadIdentity();
    gluLookAt(1.0, 2.0, 3.0, -0.5, 0.25, -1.0, 0.1, 1.0, -0.2);
    print_matrix("gluLookAt(1,2,3, -0.5,0.25,-1, 0.1,1,-0.2)", GL_MODELVIEW_MATRIX);
    glLoadIdentity();
    gluLookAt(0.0, 10.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -3.0);
    print_matrix("gluLookAt(0,10,0, 0,0,0, 0,0,-3)", GL_MODELVIEW_MATRIX);

    /* gluProject / gluUnProject with fixed double matrices (a perspective projection and a general modelview with
     * rotation, scale and translation), so that only GLU's own double arithmetic is compared. */
    for (i = 0; i < 16; i++) {
        model[i] = model_m[i];
        proj[i] = proj_m[i];
    }
    vp[0] = 10;
    vp[1] = 20;
    vp[2] = 200;
    vp[3] = 160;
    for (i = 0; i < 4; i++) {
        GLdouble wx = -777, wy = -777, wz = -777, ox = -777, oy = -777, oz = -777;
        GLint r1 = gluProject(objs[i][0], objs[i][1], objs[i][2], model, proj, vp, &wx, &wy, &wz);
        GLint r2;
        char b1[32], b2[32], b3[32];
        sg_text(OUT, "gluProject(%g,%g,%g) = %d: %.9g %.9g %.9g\n", objs[i][0], objs[i][1], objs[i][2], (int)r1, wx,
                wy, wz);
        r2 = gluUnProject(wx, wy, wz, model, proj, vp, &ox, &oy, &oz);
        sg_text(OUT, "  gluUnProject back = %d: %s %s %s\n", (int)r2, f6(b1, ox), f6(b2, oy), f6(b3, oz));
    }
    {
        GLdouble ox = -777, oy = -777, oz = -777;
        GLint r = gluUnProject(110.0, 100.0, 0.0, model, proj, vp, &ox, &oy, &oz);
        sg_text(OUT, "gluUnProject(viewport centre, z 0) = %d: %.9g %.9g %.9g\n", (int)r, ox, oy, oz);
        r = gluUnProject(10.0, 20.0, 1.0, model, proj, vp, &ox, &oy, &oz);
        sg_text(OUT, "gluUnProject(viewport corner, z 1) = %d: %.9g %.9g %.9g\n", (int)r, ox, oy, oz);
    }

    /* gluPickMatrix: a 12x10 pixel region around (40.5, 22.5) of the 64x64 viewport, scaled to fill it */
    glViewport(0, 0, W, H);
    glGetIntegerv(GL_VIEWPORT, vp);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPickMatrix(40.5, 22.5, 12.0, 10.0, vp);
    print_matrix("gluPickMatrix(40.5,22.5,12,10, 0,0,64,64)", GL_PROJECTION_MATRIX);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    scene();
    sg_snapshot("picked", W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    scene();
    sg_snapshot("unpicked", W, H);
    sg_err(OUT, "glGetError after the GLU calls");

    error_string("GLU_INVALID_ENUM", GLU_INVALID_ENUM);
    error_string("GLU_INVALID_VALUE", GLU_INVALID_VALUE);
    error_string("GLU_OUT_OF_MEMORY", GLU_OUT_OF_MEMORY);
    error_string("GL_NO_ERROR", GL_NO_ERROR);
    error_string("GL_INVALID_ENUM", GL_INVALID_ENUM);
    error_string("GL_INVALID_VALUE", GL_INVALID_VALUE);
    error_string("GL_INVALID_OPERATION", GL_INVALID_OPERATION);
    error_string("GL_STACK_OVERFLOW", GL_STACK_OVERFLOW);
    error_string("GL_STACK_UNDERFLOW", GL_STACK_UNDERFLOW);
    error_string("GL_OUT_OF_MEMORY", GL_OUT_OF_MEMORY);

    sg_text(OUT, "gluGetString(GLU_VERSION) is %s\n", gluGetString(GLU_VERSION) ? "non-NULL" : "NULL");
    sg_text(OUT, "gluGetString(GLU_EXTENSIONS) is %s\n", gluGetString(GLU_EXTENSIONS) ? "non-NULL" : "NULL");
    return 0;
}
