/* dlist_nesting: lists calling lists. A chain of three; a list calling one that is not defined when it is compiled
 * (nothing, no error) and then is (drawn: the call is by name); a called list redefined between calls; a nested
 * call in a GL_COMPILE_AND_EXECUTE list (run at once); glCallLists inside a list. A chain of 90 lists, each drawing
 * its own cell and calling the next, called from immediate mode: GL_MAX_LIST_NESTING (64) levels run and the rest
 * are silently skipped (no error); the same chain entered further down; a list that calls itself after a
 * translation, drawing one cell per level until the nesting limit stops it (the modelview shows how many levels
 * ran). Cells are 8x8 pixels, row-major from the bottom left.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "nesting"

static void colour_of(int n)
{
    glColor3ub((GLubyte)(60 + (n * 37) % 196), (GLubyte)(60 + (n * 71) % 196), (GLubyte)(60 + (n * 113) % 196));
}

/* A 5.5-pixel quad in cell (cx, cy) of 8-pixel cells. */
static void cell(int cx, int cy)
{
    GLfloat x = 8.0f * (GLfloat)cx + 1.25f, y = 8.0f * (GLfloat)cy + 1.25f;
    glBegin(GL_QUADS);
    glVertex2f(x, y);
    glVertex2f(x + 5.5f, y);
    glVertex2f(x + 5.5f, y + 5.5f);
    glVertex2f(x, y + 5.5f);
    glEnd();
}

static void setup(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClear(GL_COLOR_BUFFER_BIT);
}

/* Prints which cells of a cols x rows grid (cells 8 pixels) have a drawn centre. */
static void cells_drawn(const char *label, int cols, int rows)
{
    static GLubyte px[128 * 128 * 4];
    char line[2048];
    size_t len;
    int i, count = 0;
    glFinish();
    glReadPixels(0, 0, 8 * cols, 8 * rows, GL_RGBA, GL_UNSIGNED_BYTE, px);
    len = (size_t)snprintf(line, sizeof line, "%s: cells drawn:", label);
    for (i = 0; i < cols * rows; i++) {
        int x = 8 * (i % cols) + 4, y = 8 * (i / cols) + 4;
        const GLubyte *p = px + 4 * (y * 8 * cols + x);
        if (p[0] != 0 || p[1] != 0 || p[2] != 0) {
            count++;
            if (len < sizeof line - 16)
                len += (size_t)snprintf(line + len, sizeof line - len, " %d", i);
        }
    }
    sg_text(OUT, "%s (%d cells)\n", line, count);
}

int main(int argc, char **argv)
{
    GLint maxnest = -777;
    GLfloat mv[16];
    int k;

    sg_init(argc, argv);
    sg_make_context(96, 96);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glShadeModel(GL_FLAT);
    glGetIntegerv(GL_MAX_LIST_NESTING, &maxnest);
    sg_text(OUT, "GL_MAX_LIST_NESTING: %d\n", (int)maxnest);

    /* ---- small cases, 64x64 ---- */
    setup(64, 64);
    /* a chain of three: 10 draws cell 0, calls 11, then draws cell 2; 11 draws cell 1 and calls 12; 12 cell 3 */
    glNewList(12, GL_COMPILE);
    colour_of(12);
    cell(3, 0);
    glEndList();
    glNewList(11, GL_COMPILE);
    colour_of(11);
    cell(1, 0);
    glCallList(12);
    glEndList();
    glNewList(10, GL_COMPILE);
    colour_of(10);
    cell(0, 0);
    glCallList(11);
    cell(2, 0); /* in list 12's colour: the nested lists changed the current colour */
    glEndList();
    glCallList(10);
    sg_err(OUT, "chain 10 -> 11 -> 12");
    sg_getf(OUT, "current colour after the chain (list 12's)", GL_CURRENT_COLOR, 4);

    /* a list calling an undefined list */
    glNewList(20, GL_COMPILE);
    colour_of(20);
    cell(0, 1);
    glCallList(21);
    glEndList();
    sg_text(OUT, "glIsList(21) after compiling list 20: %d\n", (int)glIsList(21));
    glCallList(20);
    sg_err(OUT, "list 20 called while 21 is undefined");
    glNewList(21, GL_COMPILE);
    colour_of(21);
    cell(1, 1);
    glEndList();
    glPushMatrix();
    glTranslatef(0.0f, 8.0f, 0.0f);
    glCallList(20); /* row 2: both */
    glPopMatrix();
    sg_err(OUT, "list 20 called after 21 was defined");

    /* a called list redefined between calls */
    glNewList(31, GL_COMPILE);
    colour_of(31);
    cell(1, 3);
    glEndList();
    glNewList(30, GL_COMPILE);
    colour_of(30);
    cell(0, 3);
    glCallList(31);
    glEndList();
    glCallList(30);
    glNewList(31, GL_COMPILE);
    colour_of(32);
    cell(2, 3);
    glEndList();
    glCallList(30);
    sg_err(OUT, "list 31 redefined between two calls of 30");

    /* a nested call in a compile-and-execute list */
    glNewList(40, GL_COMPILE_AND_EXECUTE);
    glPushMatrix();
    glTranslatef(0.0f, 32.0f, 0.0f);
    glCallList(12); /* cell (3,4) now */
    glPopMatrix();
    glEndList();
    sg_err(OUT, "compile and execute with a nested call");
    glDeleteLists(12, 1);
    glPushMatrix();
    glTranslatef(8.0f, 0.0f, 0.0f);
    glCallList(40); /* 12 is gone: nothing */
    glPopMatrix();
    sg_err(OUT, "list 40 called after deleting 12");

    /* glCallLists inside a list, with the base in effect when the list runs */
    {
        static const GLubyte names[3] = {1, 2, 3};
        int i;
        for (i = 1; i <= 3; i++) {
            glNewList((GLuint)(50 + i), GL_COMPILE);
            colour_of(50 + i);
            cell(i - 1, 5);
            glEndList();
        }
        glNewList(50, GL_COMPILE);
        glCallLists(3, GL_UNSIGNED_BYTE, names);
        glEndList();
        glListBase(50);
        glCallList(50); /* cells (0..2, 5) */
        glListBase(51);
        glPushMatrix();
        glTranslatef(0.0f, 8.0f, 0.0f);
        glCallList(50); /* lists 52, 53 and 54 (undefined): cells (1,6) and (2,6) */
        glPopMatrix();
        glListBase(0);
        sg_err(OUT, "glCallLists inside a list");
    }
    cells_drawn("small cases", 8, 8);
    sg_snapshot("nesting_small", 64, 64);

    /* ---- a chain of 90 lists: list 100+i draws cell i and calls 100+i+1 ---- */
    setup(96, 96);
    for (k = 0; k < 90; k++) {
        glNewList((GLuint)(100 + k), GL_COMPILE);
        colour_of(k);
        cell(k % 12, k / 12);
        glCallList((GLuint)(100 + k + 1));
        glEndList();
    }
    sg_err(OUT, "chain of 90 compiled");
    glCallList(100);
    sg_err(OUT, "glCallList(100): the chain from the start");
    cells_drawn("chain from list 100", 12, 12);
    sg_snapshot("nesting_chain", 96, 96);

    /* called through glCallLists and from inside a list: the limit counts list levels, not API calls */
    setup(96, 96);
    {
        static const GLuint start[1] = {150};
        glCallLists(1, GL_UNSIGNED_INT, start);
    }
    sg_err(OUT, "glCallLists of list 150 (chain from cell 50)");
    cells_drawn("chain from list 150", 12, 12);
    glNewList(99, GL_COMPILE);
    glCallList(100);
    glEndList();
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(99);
    sg_err(OUT, "list 99 calling list 100");
    cells_drawn("chain from list 99 (one level more)", 12, 12);
    sg_snapshot("nesting_chain_from_99", 96, 96);

    /* ---- a list that calls itself ---- */
    setup(96, 96);
    glNewList(300, GL_COMPILE);
    colour_of(300);
    cell(0, 0);
    glTranslatef(8.0f, 0.0f, 0.0f);
    glCallList(300);
    glEndList();
    glPushMatrix();
    glCallList(300);
    mv[12] = -777.0f;
    glGetFloatv(GL_MODELVIEW_MATRIX, mv);
    sg_text(OUT, "self-calling list: modelview x translation %.9g = 8 x %d levels\n", (double)mv[12],
            (int)(mv[12] / 8.0f));
    glPopMatrix();
    sg_err(OUT, "self-calling list");
    /* two lists calling each other: 301 draws and translates, 302 only calls 301 */
    glNewList(301, GL_COMPILE);
    colour_of(301);
    cell(0, 2);
    glTranslatef(8.0f, 0.0f, 0.0f);
    glCallList(302);
    glEndList();
    glNewList(302, GL_COMPILE);
    glCallList(301);
    glEndList();
    glPushMatrix();
    glCallList(301);
    mv[12] = -777.0f;
    glGetFloatv(GL_MODELVIEW_MATRIX, mv);
    sg_text(OUT, "301 <-> 302: modelview x translation %.9g = 8 x %d runs of list 301\n", (double)mv[12],
            (int)(mv[12] / 8.0f));
    glPopMatrix();
    sg_err(OUT, "two lists calling each other");
    cells_drawn("self-calling lists", 12, 12);
    sg_snapshot("nesting_self", 96, 96);
    return 0;
}
