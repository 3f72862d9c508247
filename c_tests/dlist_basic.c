/* dlist_basic: display lists. glNewList(GL_COMPILE) draws nothing and changes no state until glCallList;
 * GL_COMPILE_AND_EXECUTE does both at once; glGenLists ranges (glGenLists(0) returns 0, ranges are contiguous and
 * unused), glIsList before and after glNewList/glEndList and glDeleteLists, glDeleteLists of ranges that include
 * undefined names (and a negative range: GL_INVALID_VALUE), a list redefined between calls, GL_LIST_INDEX /
 * GL_LIST_MODE / GL_LIST_BASE / GL_MAX_LIST_NESTING inside and outside a list, lists holding matrix commands
 * (glTranslate, glRotate, glScale, glPushMatrix/glPopMatrix, glLoadIdentity, glMultMatrix), lights, materials and
 * the light model, glBegin/glEnd with colours, normals and vertices, a primitive whose glBegin and glEnd are in two
 * lists, and one begun in immediate mode and finished by a list. Every drawing goes into its own cell of a 96x96
 * grid (6x6 cells of 16 pixels) with flat colours, so the image shows which lists drew.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#include "light_common.h"

#define OUT "dlist"
#define W 96
#define H 96

/* A 12x12 quad inside grid cell (cx, cy), edges a quarter pixel off the pixel centres. */
static void cell(int cx, int cy)
{
    GLfloat x = 16.0f * (GLfloat)cx + 2.25f, y = 16.0f * (GLfloat)cy + 2.25f;
    glBegin(GL_QUADS);
    glVertex2f(x, y);
    glVertex2f(x + 11.5f, y);
    glVertex2f(x + 11.5f, y + 11.5f);
    glVertex2f(x, y + 11.5f);
    glEnd();
}

/* A quad centred on the origin (for the matrix lists): 10x10 pixels. */
static void unit_quad(void)
{
    glBegin(GL_QUADS);
    glVertex2f(-4.75f, -4.75f);
    glVertex2f(4.75f, -4.75f);
    glVertex2f(4.75f, 4.75f);
    glVertex2f(-4.75f, 4.75f);
    glEnd();
}

static void list_state(const char *label)
{
    GLint idx = -777, mode = -777, base = -777;
    glGetIntegerv(GL_LIST_INDEX, &idx);
    glGetIntegerv(GL_LIST_MODE, &mode);
    glGetIntegerv(GL_LIST_BASE, &base);
    sg_text(OUT, "%s: GL_LIST_INDEX %d GL_LIST_MODE 0x%04x GL_LIST_BASE %d (error 0x%04x)\n", label, (int)idx,
            (unsigned)mode, (int)base, (unsigned)glGetError());
}

static void islist(const char *label, GLuint n)
{
    GLboolean b = glIsList(n);
    sg_text(OUT, "glIsList(%s): %d (error 0x%04x)\n", label, (int)b, (unsigned)glGetError());
}

static void pixel(const char *label, int x, int y)
{
    GLubyte p[4] = {0, 0, 0, 0};
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    sg_text(OUT, "%s (%d,%d): %d %d %d %d\n", label, x, y, p[0], p[1], p[2], p[3]);
}

int main(int argc, char **argv)
{
    GLuint a, b, c, z, lists[4];
    GLint v = -777;
    GLfloat mv[16];
    int i;

    sg_init(argc, argv);
    sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);

    glGetIntegerv(GL_MAX_LIST_NESTING, &v);
    sg_text(OUT, "GL_MAX_LIST_NESTING: %d\n", (int)v);
    list_state("defaults");
    sg_err(OUT, "queries");

    /* ---- glGenLists ---- */
    z = glGenLists(0);
    sg_text(OUT, "glGenLists(0) = %u\n", z);
    sg_err(OUT, "glGenLists(0)");
    a = glGenLists(3);
    sg_text(OUT, "glGenLists(3) = %u\n", a);
    sg_err(OUT, "glGenLists(3)");
    b = glGenLists(2);
    sg_text(OUT, "glGenLists(2) = first + %d\n", (int)b - (int)a);
    c = glGenLists(1);
    sg_text(OUT, "glGenLists(1) = first + %d\n", (int)c - (int)a);
    z = glGenLists(-1);
    sg_text(OUT, "glGenLists(-1) = %u\n", z);
    sg_err(OUT, "glGenLists(-1)");
    islist("0", 0);
    islist("first (reserved, not defined)", a);
    islist("first + 2 (reserved)", a + 2);
    islist("1000 (never generated)", 1000);

    /* ---- GL_COMPILE: nothing happens until the call ---- */
    glColor3f(0.5f, 0.5f, 0.5f);
    glPointSize(1.0f);
    glNewList(a, GL_COMPILE);
    list_state("inside glNewList(first, GL_COMPILE)");
    sg_geti(OUT, "  GL_MAX_LIST_NESTING inside", GL_MAX_LIST_NESTING, 1);
    islist("first, while it is being compiled", a);
    glColor3f(1.0f, 0.0f, 0.0f);
    glPointSize(4.0f);
    cell(0, 0);
    glEndList();
    sg_err(OUT, "compiling list first");
    list_state("after glEndList");
    islist("first, after glEndList", a);
    sg_getf(OUT, "current colour after compiling (unchanged)", GL_CURRENT_COLOR, 4);
    sg_getf(OUT, "point size after compiling (unchanged)", GL_POINT_SIZE, 1);
    glFinish();
    pixel("cell (0,0) after compiling: clear colour", 8, 8);
    glCallList(a);
    sg_err(OUT, "glCallList(first)");
    sg_getf(OUT, "current colour after the call", GL_CURRENT_COLOR, 4);
    sg_getf(OUT, "point size after the call", GL_POINT_SIZE, 1);
    pixel("cell (0,0) after the call: red", 8, 8);

    /* ---- GL_COMPILE_AND_EXECUTE ---- */
    glPointSize(1.0f);
    glNewList(a + 1, GL_COMPILE_AND_EXECUTE);
    list_state("inside glNewList(first + 1, GL_COMPILE_AND_EXECUTE)");
    glColor3f(0.0f, 1.0f, 0.0f);
    glPointSize(3.0f);
    cell(1, 0);
    glEndList();
    sg_err(OUT, "compile and execute");
    sg_getf(OUT, "current colour right after glEndList (changed)", GL_CURRENT_COLOR, 4);
    sg_getf(OUT, "point size right after glEndList (changed)", GL_POINT_SIZE, 1);
    pixel("cell (1,0) after compile and execute: green", 24, 8);
    /* and called again somewhere else */
    glPushMatrix();
    glTranslatef(0.0f, 16.0f, 0.0f);
    glCallList(a + 1);
    glPopMatrix();
    pixel("cell (1,1) after calling it again: green", 24, 24);

    /* ---- redefinition ---- */
    glNewList(a, GL_COMPILE);
    glColor3f(0.0f, 0.0f, 1.0f);
    cell(2, 0);
    glEndList();
    glCallList(a);
    sg_err(OUT, "redefined first and called it");
    pixel("cell (2,0): blue from the new definition", 40, 8);
    sg_getf(OUT, "current colour after the new definition", GL_CURRENT_COLOR, 4);

    /* an empty list */
    glNewList(a + 2, GL_COMPILE);
    glEndList();
    glCallList(a + 2);
    sg_err(OUT, "an empty list called");
    islist("first + 2, empty", a + 2);

    /* ---- glDeleteLists ---- */
    glDeleteLists(a + 2, 1);
    sg_err(OUT, "glDeleteLists(first + 2, 1)");
    islist("first + 2 after deleting it", a + 2);
    glCallList(a + 2);
    sg_err(OUT, "glCallList of a deleted list (no error, nothing)");
    glDeleteLists(a + 1, 500);
    sg_err(OUT, "glDeleteLists(first + 1, 500): a range with undefined names");
    islist("first + 1 after it", a + 1);
    islist("first after it (not in the range)", a);
    glDeleteLists(a, 0);
    sg_err(OUT, "glDeleteLists(first, 0)");
    islist("first after deleting 0 lists", a);
    glDeleteLists(a, -1);
    sg_err(OUT, "glDeleteLists(first, -1)");
    islist("first after the failure", a);
    glDeleteLists(0, 1);
    sg_err(OUT, "glDeleteLists(0, 1)");
    glCallList(12345);
    sg_err(OUT, "glCallList(12345), never defined");
    glCallList(0);
    sg_err(OUT, "glCallList(0)");
    /* a name that was never generated can be defined directly */
    glNewList(777, GL_COMPILE);
    glColor3f(1.0f, 1.0f, 0.0f);
    cell(3, 0);
    glEndList();
    islist("777 defined without glGenLists", 777);
    glCallList(777);
    sg_err(OUT, "list 777");
    z = glGenLists(2);
    sg_text(OUT, "glGenLists(2) after defining 777 is 777 or 778: %d\n", (int)(z == 777 || z == 778));

    /* ---- matrices inside lists ---- */
    glNewList(b, GL_COMPILE);
    glTranslatef(16.0f, 0.0f, 0.0f);
    glEndList();
    glNewList(b + 1, GL_COMPILE);
    glPushMatrix();
    glTranslatef(8.0f, 56.0f, 0.0f);
    glRotatef(45.0f, 0.0f, 0.0f, 1.0f);
    glScalef(1.0f, 0.5f, 1.0f);
    unit_quad();
    glPopMatrix();
    glEndList();
    sg_err(OUT, "matrix lists compiled");
    sg_getf(OUT, "modelview after compiling them (identity)", GL_MODELVIEW_MATRIX, 16);
    glColor3f(1.0f, 0.5f, 0.0f);
    glCallList(b + 1); /* cell (0,3) */
    glCallList(b);
    glCallList(b + 1); /* cell (1,3) */
    glCallList(b);
    glCallList(b + 1); /* cell (2,3) */
    sg_getf(OUT, "modelview after three calls of the push/pop list and two translates", GL_MODELVIEW_MATRIX, 16);
    glNewList(c, GL_COMPILE);
    glLoadIdentity();
    {
        static const GLfloat m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 72, 56, 0, 1};
        glMultMatrixf(m);
    }
    glEndList();
    glTranslatef(100.0f, 100.0f, 0.0f);
    glCallList(c);
    mv[12] = mv[13] = -777.0f;
    glGetFloatv(GL_MODELVIEW_MATRIX, mv);
    sg_text(OUT, "modelview translation after the glLoadIdentity/glMultMatrix list: %.9g %.9g\n", (double)mv[12],
            (double)mv[13]);
    glColor3f(0.5f, 0.0f, 1.0f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    unit_quad(); /* cell (4,3) */
    glLoadIdentity();
    sg_err(OUT, "matrix lists");

    /* ---- lights and materials inside lists ---- */
    glNewList(b, GL_COMPILE); /* replaces the translate list */
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.2f, 0.9f, 0.6f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 1.0f, 0.5f, 1.0f, 1.0f);
    mat4(GL_FRONT, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    {
        static const GLfloat amb[4] = {0.3f, 0.0f, 0.0f, 1.0f};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    }
    mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.25f, 1.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEndList();
    sg_err(OUT, "lighting list compiled");
    print_light(OUT, "light0 diffuse after compiling (default)", GL_LIGHT0, GL_DIFFUSE, 4);
    print_material(OUT, "front diffuse after compiling (default)", GL_FRONT, GL_DIFFUSE, 4);
    sg_text(OUT, "GL_LIGHTING after compiling: %d\n", (int)glIsEnabled(GL_LIGHTING));
    glCallList(b);
    sg_err(OUT, "lighting list called");
    print_light(OUT, "light0 diffuse after the call", GL_LIGHT0, GL_DIFFUSE, 4);
    print_material(OUT, "front diffuse after the call", GL_FRONT, GL_DIFFUSE, 4);
    print_material(OUT, "front emission after the call", GL_FRONT, GL_EMISSION, 4);
    sg_getf(OUT, "light model ambient after the call", GL_LIGHT_MODEL_AMBIENT, 4);
    sg_text(OUT, "GL_LIGHTING after the call: %d\n", (int)glIsEnabled(GL_LIGHTING));
    glNormal3f(0.0f, 0.0f, 1.0f);
    cell(0, 2);
    /* a lit primitive with its normals and material inside the list */
    glNewList(b + 1, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glNormal3f(0.0f, 0.6f, 0.8f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 1.0f, 1.0f, 1.0f);
    glVertex2f(18.25f, 34.25f);
    glVertex2f(29.75f, 35.1f);
    glVertex2f(18.6f, 45.75f);
    glEnd();
    glEndList();
    glNormal3f(0.0f, 0.0f, 1.0f);
    glCallList(b + 1); /* cell (1,2) */
    sg_getf(OUT, "current normal after the lit list", GL_CURRENT_NORMAL, 3);
    print_material(OUT, "front diffuse after the lit list", GL_FRONT, GL_DIFFUSE, 4);
    glDisable(GL_LIGHTING);
    sg_err(OUT, "lit lists");

    /* ---- glBegin/glEnd with colours inside a list, smooth-shaded ---- */
    glShadeModel(GL_SMOOTH);
    glNewList(b, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2f(34.25f, 34.25f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex2f(45.75f, 35.25f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex2f(39.6f, 45.75f);
    glEnd();
    glEndList();
    glCallList(b); /* cell (2,2) */
    sg_getf(OUT, "current colour after the smooth triangle list (last colour)", GL_CURRENT_COLOR, 4);
    glShadeModel(GL_FLAT);

    /* ---- many lists, deleted as a range ---- */
    lists[0] = glGenLists(4);
    for (i = 0; i < 4; i++) {
        lists[i] = lists[0] + (GLuint)i;
        glNewList(lists[i], GL_COMPILE);
        glColor3f(i & 1 ? 1.0f : 0.3f, i & 2 ? 1.0f : 0.3f, 0.6f);
        cell(i, 4);
        glEndList();
    }
    glDeleteLists(lists[1], 2);
    for (i = 0; i < 4; i++) {
        glCallList(lists[i]); /* cells (0,4) and (3,4) only */
        sg_text(OUT, "range list %d: glIsList %d\n", i, (int)glIsList(lists[i]));
    }
    sg_err(OUT, "range lists");

    /* ---- a primitive split over two lists. This comes last: in Mesa 22.3.6, the first list compiled after a
     * list that ends inside glBegin/glEnd (and the list that finishes it) replays with a stale vertex from that
     * list (its first quad becomes a sliver reaching to the split quad's last vertex), a Mesa bug that no later
     * list here should meet. ---- */
    glNewList(b, GL_COMPILE);
    glColor3f(0.0f, 1.0f, 1.0f);
    glBegin(GL_QUADS);
    glVertex2f(50.25f, 34.25f);
    glVertex2f(61.75f, 34.25f);
    glEndList();
    sg_err(OUT, "a list ending inside glBegin");
    glNewList(b + 1, GL_COMPILE);
    glVertex2f(61.75f, 45.75f);
    glVertex2f(50.25f, 45.75f);
    glEnd();
    glEndList();
    sg_err(OUT, "a list starting inside glBegin");
    glCallList(b);
    glCallList(b + 1); /* cell (3,2) */
    sg_err(OUT, "the two halves called");
    /* begun immediately, finished by the list */
    glColor3f(1.0f, 0.0f, 1.0f);
    glTranslatef(5.0f, 7.0f, 0.0f);
    glBegin(GL_QUADS);
    glVertex2f(66.25f, 34.25f);
    glVertex2f(77.75f, 34.25f);
    glCallList(c); /* list c holds glLoadIdentity and glMultMatrixf: not allowed inside glBegin/glEnd */
    glEnd();
    sg_err(OUT, "glCallList of a matrix list inside glBegin/glEnd");
    mv[12] = mv[13] = -777.0f;
    glGetFloatv(GL_MODELVIEW_MATRIX, mv);
    sg_text(OUT, "modelview translation after it: %.9g %.9g\n", (double)mv[12], (double)mv[13]);
    glLoadIdentity();
    glTranslatef(16.0f, 0.0f, 0.0f);
    glBegin(GL_QUADS);
    glVertex2f(50.25f, 34.25f);
    glVertex2f(61.75f, 34.25f);
    glCallList(b + 1); /* two vertices and glEnd: cell (4,2) */
    sg_err(OUT, "a primitive begun immediately and ended by a list");
    glBegin(GL_POINTS);
    glEnd();
    sg_err(OUT, "a new glBegin after the list's glEnd (so the primitive was closed)");
    glLoadIdentity();

    glFinish();
    sg_snapshot("dlist_grid", W, H);
    return 0;
}
