/* dlist_errors: the errors of the display-list commands and errors inside lists. glNewList inside a list
 * (GL_INVALID_OPERATION, the outer list goes on), glEndList without glNewList (GL_INVALID_OPERATION), glNewList(0)
 * (GL_INVALID_VALUE), a bad mode (GL_INVALID_ENUM: no list is opened, commands run at once), glNewList between
 * glBegin and glEnd, glGenLists/glDeleteLists with negative counts. Commands with bad arguments recorded in
 * GL_COMPILE (glShadeModel(0x1234), glLightf with a spot exponent of 500, glOrtho with left == right, glEnable(0x1234),
 * glDepthFunc(0), glPointSize(-1), glMatrixMode(0x1234), glPushMatrix past the stack limit) raise their error when
 * the list runs, not when it is compiled: glGetError is printed after glEndList and after glCallList, and the
 * state is printed to show the bad commands did nothing while the good ones in the same list ran. Commands that
 * execute at once and are not recorded (GL 1.5 section 5.4): glGet*, glIsEnabled, glGetLightfv, glGetError,
 * glFinish, glFlush, glPixelStorei, glReadPixels, glGenLists, glDeleteLists, glIsList, inside GL_COMPILE and
 * GL_COMPILE_AND_EXECUTE lists. One image: a list with bad commands between its primitives draws all of them.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#include "light_common.h"

#define OUT "dlist_errors"
#define W 32
#define H 32

static void list_state(const char *label)
{
    GLint idx = -777, mode = -777;
    glGetIntegerv(GL_LIST_INDEX, &idx);
    glGetIntegerv(GL_LIST_MODE, &mode);
    sg_text(OUT, "%s: GL_LIST_INDEX %d GL_LIST_MODE 0x%04x\n", label, (int)idx, (unsigned)mode);
}

static void quad(GLfloat x0, GLfloat y0, GLfloat x1, GLfloat y1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

int main(int argc, char **argv)
{
    GLuint g;
    GLint iv;
    GLubyte p[4];
    int i;

    sg_init(argc, argv);
    sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);

    /* ---- errors of the list commands themselves ---- */
    glEndList();
    sg_err(OUT, "glEndList without glNewList");
    glNewList(0, GL_COMPILE);
    sg_err(OUT, "glNewList(0, GL_COMPILE)");
    list_state("after it");
    glNewList(5, 0x1234);
    sg_err(OUT, "glNewList(5, 0x1234)");
    glNewList(5, GL_COMPILE + 2);
    sg_err(OUT, "glNewList(5, GL_COMPILE + 2)");
    list_state("after the bad modes");
    glPointSize(2.0f);
    sg_getf(OUT, "glPointSize(2) right after: executed, no list open", GL_POINT_SIZE, 1);
    glEndList();
    sg_err(OUT, "glEndList after the failed glNewList");
    sg_text(OUT, "glIsList(5): %d\n", (int)glIsList(5));
    glNewList(0, 0x1234);
    sg_err(OUT, "glNewList(0, 0x1234) (both bad)");
    g = glGenLists(-5);
    sg_text(OUT, "glGenLists(-5) = %u\n", g);
    sg_err(OUT, "glGenLists(-5)");
    glDeleteLists(1, -5);
    sg_err(OUT, "glDeleteLists(1, -5)");

    /* glNewList inside a list: an error; the outer list keeps compiling */
    glNewList(6, GL_COMPILE);
    glPointSize(3.0f);
    glNewList(7, GL_COMPILE);
    sg_err(OUT, "glNewList(7) while compiling 6 (glGetError runs at once)");
    list_state("after the nested glNewList");
    glPointSize(4.0f);
    glEndList();
    sg_err(OUT, "glEndList (closes 6)");
    list_state("after it");
    sg_text(OUT, "glIsList(6) %d glIsList(7) %d\n", (int)glIsList(6), (int)glIsList(7));
    glEndList();
    sg_err(OUT, "a second glEndList");
    glCallList(6);
    sg_err(OUT, "glCallList(6)");
    sg_getf(OUT, "point size after list 6 (both of its glPointSize ran: 4)", GL_POINT_SIZE, 1);
    glPointSize(1.0f);

    /* glNewList between glBegin and glEnd */
    glBegin(GL_POINTS);
    glNewList(8, GL_COMPILE);
    glEnd();
    sg_err(OUT, "glNewList inside glBegin/glEnd");
    list_state("after it");
    sg_text(OUT, "glIsList(8): %d\n", (int)glIsList(8));

    /* ---- recorded errors are raised when the list runs ---- */
    glNewList(10, GL_COMPILE);
    glShadeModel(0x1234);
    glEndList();
    sg_err(OUT, "list 10 {glShadeModel(0x1234)} compiled");
    glCallList(10);
    sg_err(OUT, "list 10 called");
    sg_geti(OUT, "shade model after it", GL_SHADE_MODEL, 1);

    glNewList(11, GL_COMPILE);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 500.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0f);
    glEndList();
    sg_err(OUT, "list 11 {bad spot exponent, good cutoff} compiled");
    print_light(OUT, "light0 spot cutoff after compiling", GL_LIGHT0, GL_SPOT_CUTOFF, 1);
    glCallList(11);
    sg_err(OUT, "list 11 called");
    print_light(OUT, "light0 spot exponent after it (unchanged)", GL_LIGHT0, GL_SPOT_EXPONENT, 1);
    print_light(OUT, "light0 spot cutoff after it (set)", GL_LIGHT0, GL_SPOT_CUTOFF, 1);

    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glNewList(12, GL_COMPILE);
    glOrtho(1, 1, 0, 1, -1, 1);
    glOrtho(0, 2, 0, 2, -1, 1);
    glEndList();
    sg_err(OUT, "list 12 {glOrtho(1,1,...), glOrtho(0,2,0,2,-1,1)} compiled");
    sg_getf(OUT, "projection after compiling", GL_PROJECTION_MATRIX, 16);
    glLoadIdentity();
    glCallList(12);
    sg_err(OUT, "list 12 called on an identity projection");
    sg_getf(OUT, "projection after it (only the good glOrtho)", GL_PROJECTION_MATRIX, 16);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);

    glNewList(13, GL_COMPILE);
    glEnable(0x1234);
    glDepthFunc(0);
    glPointSize(-1.0f);
    glMatrixMode(0x1234);
    glEnable(GL_CULL_FACE);
    glEndList();
    sg_err(OUT, "list 13 {glEnable(0x1234), glDepthFunc(0), glPointSize(-1), glMatrixMode(0x1234), "
                "glEnable(GL_CULL_FACE)} compiled");
    glCallList(13);
    sg_err(OUT, "list 13 called (the first error)");
    sg_err(OUT, "glGetError again (one error flag)");
    sg_geti(OUT, "depth func after it", GL_DEPTH_FUNC, 1);
    sg_getf(OUT, "point size after it", GL_POINT_SIZE, 1);
    sg_geti(OUT, "matrix mode after it", GL_MATRIX_MODE, 1);
    sg_text(OUT, "GL_CULL_FACE after it: %d\n", (int)glIsEnabled(GL_CULL_FACE));
    glDisable(GL_CULL_FACE);
    glCallList(13);
    glCallList(10);
    sg_err(OUT, "lists 13 and 10 called again, one glGetError");

    /* a push past the stack limit inside a list */
    glNewList(14, GL_COMPILE);
    for (i = 0; i < 32; i++)
        glPushMatrix();
    glEndList();
    sg_err(OUT, "list 14 {32 x glPushMatrix} compiled");
    sg_geti(OUT, "modelview stack depth after compiling", GL_MODELVIEW_STACK_DEPTH, 1);
    glCallList(14);
    sg_err(OUT, "list 14 called");
    sg_geti(OUT, "modelview stack depth after it", GL_MODELVIEW_STACK_DEPTH, 1);
    for (i = 0; i < 31; i++)
        glPopMatrix();
    sg_err(OUT, "31 pops");

    /* ---- commands that run at once while a list is compiled ---- */
    glColor3f(0.0f, 0.0f, 1.0f);
    quad(0.25f, 0.25f, 31.75f, 31.75f);
    glGenLists(0);
    glNewList(20, GL_COMPILE);
    sg_text(OUT, "(compiling list 20)\n");
    glNewList(21, GL_COMPILE);
    glEndList(); /* list 21 is not defined: glNewList(21) failed; this closes list 20 */
    sg_err(OUT, "inside 20: glNewList(21) error read by glGetError, then glEndList closed 20");
    list_state("after it");
    glNewList(20, GL_COMPILE);
    glShadeModel(GL_FLAT);
    glEnable(GL_NORMALIZE);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.5f, 0.25f, 0.125f, 1.0f);
    glColor3f(1.0f, 0.0f, 0.0f);
    quad(0.25f, 0.25f, 31.75f, 31.75f);
    iv = -777;
    glGetIntegerv(GL_SHADE_MODEL, &iv);
    sg_text(OUT, "inside 20: GL_SHADE_MODEL 0x%04x (not yet flat)\n", (unsigned)iv);
    sg_text(OUT, "inside 20: glIsEnabled(GL_NORMALIZE) %d\n", (int)glIsEnabled(GL_NORMALIZE));
    print_light(OUT, "inside 20: light1 diffuse (not yet set)", GL_LIGHT1, GL_DIFFUSE, 4);
    sg_getf(OUT, "inside 20: current colour (blue: the red glColor is only recorded)", GL_CURRENT_COLOR, 4);
    list_state("inside 20");
    glFinish();
    glFlush();
    glPixelStorei(GL_PACK_ALIGNMENT, 2);
    sg_geti(OUT, "inside 20: pack alignment after glPixelStorei (set at once)", GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 3);
    sg_err(OUT, "inside 20: glPixelStorei(GL_PACK_ALIGNMENT, 3) fails at once");
    memset(p, 0, sizeof p);
    glReadPixels(16, 16, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    sg_text(OUT, "inside 20: glReadPixels reads at once: %d %d %d %d (blue: the red quad is only recorded)\n",
            p[0], p[1], p[2], p[3]);
    g = glGenLists(2);
    sg_text(OUT, "inside 20: glGenLists(2) returned a name: %d; glIsList of it %d and of it+1 %d\n", (int)(g != 0),
            (int)glIsList(g), (int)glIsList(g + 1));
    glDeleteLists(g, 2);
    sg_text(OUT, "inside 20: after glDeleteLists of them: glIsList %d %d\n", (int)glIsList(g), (int)glIsList(g + 1));
    sg_text(OUT, "inside 20: glIsList(6) %d, glDeleteLists(6, 1) now\n", (int)glIsList(6));
    glDeleteLists(6, 1);
    sg_text(OUT, "inside 20: glIsList(6) %d\n", (int)glIsList(6));
    sg_err(OUT, "inside 20");
    glEndList();
    sg_err(OUT, "list 20 compiled");
    sg_text(OUT, "glIsList(6) after compiling 20: %d\n", (int)glIsList(6));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glCallList(20);
    sg_err(OUT, "list 20 called");
    sg_geti(OUT, "shade model after the call", GL_SHADE_MODEL, 1);
    sg_text(OUT, "GL_NORMALIZE after the call: %d\n", (int)glIsEnabled(GL_NORMALIZE));
    print_light(OUT, "light1 diffuse after the call", GL_LIGHT1, GL_DIFFUSE, 4);
    sg_geti(OUT, "pack alignment after the call (4: glPixelStorei was not recorded)", GL_PACK_ALIGNMENT, 1);
    memset(p, 0, sizeof p);
    glReadPixels(16, 16, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    sg_text(OUT, "pixel after the call: %d %d %d %d (red)\n", p[0], p[1], p[2], p[3]);
    glDisable(GL_NORMALIZE);
    glShadeModel(GL_SMOOTH);

    /* the same queries in a compile-and-execute list see the executed state */
    glNewList(22, GL_COMPILE_AND_EXECUTE);
    glShadeModel(GL_FLAT);
    glColor3f(0.0f, 1.0f, 0.0f);
    quad(0.25f, 0.25f, 31.75f, 31.75f);
    iv = -777;
    glGetIntegerv(GL_SHADE_MODEL, &iv);
    sg_text(OUT, "inside 22 (compile and execute): GL_SHADE_MODEL 0x%04x\n", (unsigned)iv);
    sg_getf(OUT, "inside 22: current colour", GL_CURRENT_COLOR, 4);
    list_state("inside 22");
    /* glReadPixels here would show the quad just executed (the spec; softgl does, tests/lists.rs checks it), but
     * Mesa 22.3.6 has not drawn it yet and returns the old pixel (CONFORMANCE.md), so it is not read here. */
    glShadeModel(0x1234);
    sg_err(OUT, "inside 22: glShadeModel(0x1234) executed at once");
    glEndList();
    sg_err(OUT, "list 22 compiled");
    glShadeModel(GL_SMOOTH);
    glCallList(22);
    sg_err(OUT, "list 22 called: the recorded bad glShadeModel errs again");
    sg_geti(OUT, "shade model after it", GL_SHADE_MODEL, 1);
    glShadeModel(GL_SMOOTH);

    /* ---- a list with bad commands between its primitives draws every primitive ---- */
    glClear(GL_COLOR_BUFFER_BIT);
    glNewList(30, GL_COMPILE);
    glColor3f(1.0f, 0.5f, 0.0f);
    quad(2.25f, 2.25f, 13.75f, 13.75f);
    glShadeModel(0x1234);
    glColor3f(0.0f, 1.0f, 0.5f);
    quad(18.25f, 2.25f, 29.75f, 13.75f);
    glOrtho(0, 1, 0, 1, 3, 3);
    glColor3f(0.5f, 0.0f, 1.0f);
    quad(2.25f, 18.25f, 13.75f, 29.75f);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex2f(18.25f, 18.25f);
    glTranslatef(1.0f, 1.0f, 0.0f); /* between glBegin and glEnd: an error, the triangle goes on */
    glVertex2f(29.75f, 19.1f);
    glVertex2f(19.1f, 29.75f);
    glEnd();
    glEndList();
    sg_err(OUT, "list 30 compiled");
    glCallList(30);
    sg_err(OUT, "list 30 called");
    sg_getf(OUT, "modelview after list 30 (identity)", GL_MODELVIEW_MATRIX, 16);
    sg_snapshot("bad_commands_in_a_list", W, H);
    return 0;
}
