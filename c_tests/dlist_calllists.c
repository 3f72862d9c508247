/* dlist_calllists: glCallLists with every type (GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
 * GL_UNSIGNED_INT, GL_FLOAT, GL_2_BYTES, GL_3_BYTES, GL_4_BYTES) and glListBase, including negative bases and
 * offsets and names that are not lists (0, undefined, out of range after the base is added: skipped, no error).
 * Lists 1..64 each draw a small quad of their own colour in their own cell of an 8x8 grid (list n in cell n-1,
 * row-major from the bottom left), so each image shows which lists ran; the text lists the cells drawn. Also: a bad
 * type (GL_INVALID_ENUM, nothing drawn), n < 0 (GL_INVALID_VALUE), n = 0, and glListBase/glCallLists recorded in
 * a list.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "calllists"
#define W 64
#define H 64

static void colour_of(int n, GLubyte *c)
{
    c[0] = (GLubyte)(60 + (n * 37) % 196);
    c[1] = (GLubyte)(60 + (n * 71) % 196);
    c[2] = (GLubyte)(60 + (n * 113) % 196);
}

static void define_lists(void)
{
    int n;
    for (n = 1; n <= 64; n++) {
        GLubyte c[3];
        GLfloat x = 8.0f * (GLfloat)((n - 1) % 8) + 1.25f, y = 8.0f * (GLfloat)((n - 1) / 8) + 1.25f;
        colour_of(n, c);
        glNewList((GLuint)n, GL_COMPILE);
        glColor3ubv(c);
        glBegin(GL_QUADS);
        glVertex2f(x, y);
        glVertex2f(x + 5.5f, y);
        glVertex2f(x + 5.5f, y + 5.5f);
        glVertex2f(x, y + 5.5f);
        glEnd();
        glEndList();
    }
}

/* Prints the names of the cells whose centre is not the clear colour, then writes the image. */
static void finish(const char *name)
{
    static GLubyte px[W * H * 4];
    char line[1024];
    size_t len;
    int n;
    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
    len = (size_t)snprintf(line, sizeof line, "%s: lists drawn:", name);
    for (n = 1; n <= 64; n++) {
        int x = 8 * ((n - 1) % 8) + 4, y = 8 * ((n - 1) / 8) + 4;
        const GLubyte *p = px + 4 * (y * W + x);
        if (p[0] != 0 || p[1] != 0 || p[2] != 0)
            len += (size_t)snprintf(line + len, sizeof line - len, " %d", n);
    }
    sg_text(OUT, "%s\n", line);
    sg_snapshot(name, W, H);
}

static void start(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
}

static void base_and_error(const char *label)
{
    GLint b = -777;
    GLenum e = glGetError();
    glGetIntegerv(GL_LIST_BASE, &b);
    sg_text(OUT, "%s: error 0x%04x, GL_LIST_BASE %d\n", label, (unsigned)e, (int)b);
}

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glShadeModel(GL_FLAT);
    define_lists();
    sg_err(OUT, "lists 1..64 defined");
    base_and_error("default list base");

    {
        static const GLubyte v[7] = {1, 2, 3, 10, 64, 0, 200};
        start();
        glListBase(0);
        glCallLists(7, GL_UNSIGNED_BYTE, v);
        base_and_error("GL_UNSIGNED_BYTE {1,2,3,10,64,0,200} base 0");
        finish("ubyte");
    }
    {
        static const GLubyte v[4] = {4, 5, 2, 66};
        start();
        glListBase(-3);
        glCallLists(4, GL_UNSIGNED_BYTE, v);
        base_and_error("GL_UNSIGNED_BYTE {4,5,2,66} base -3 (2-3 = -1 is not a list)");
        finish("ubyte_negative_base");
    }
    {
        static const GLbyte v[5] = {-1, 5, 127, -128, 0};
        start();
        glListBase(10);
        glCallLists(5, GL_BYTE, v);
        base_and_error("GL_BYTE {-1,5,127,-128,0} base 10");
        finish("byte");
    }
    {
        static const GLshort v[4] = {-5, 20, 30000, -25};
        start();
        glListBase(25);
        glCallLists(4, GL_SHORT, v);
        base_and_error("GL_SHORT {-5,20,30000,-25} base 25");
        finish("short");
    }
    {
        static const GLushort v[4] = {60, 65535, 7, 65000};
        start();
        glListBase(0);
        glCallLists(4, GL_UNSIGNED_SHORT, v);
        base_and_error("GL_UNSIGNED_SHORT {60,65535,7,65000} base 0");
        finish("ushort");
    }
    {
        static const GLint v[5] = {-100, 50, 1000000, -110, -90};
        start();
        glListBase(110);
        glCallLists(5, GL_INT, v);
        base_and_error("GL_INT {-100,50,1000000,-110,-90} base 110");
        finish("int");
    }
    {
        static const GLuint v[4] = {11, 12, 0xFFFFFFFFu, 0x80000000u};
        start();
        glListBase(1);
        glCallLists(4, GL_UNSIGNED_INT, v);
        base_and_error("GL_UNSIGNED_INT {11,12,0xFFFFFFFF,0x80000000} base 1");
        finish("uint");
    }
    {
        static const GLfloat v[4] = {3.0f, -2.0f, 33.0f, 1000.0f};
        start();
        glListBase(5);
        glCallLists(4, GL_FLOAT, v);
        base_and_error("GL_FLOAT {3,-2,33,1000} base 5");
        finish("float");
    }
    {
        static const GLubyte v[8] = {0, 40, 0, 41, 1, 0, 0, 0};
        start();
        glListBase(0);
        glCallLists(4, GL_2_BYTES, v);
        base_and_error("GL_2_BYTES {0,40} {0,41} {1,0} {0,0} base 0");
        finish("two_bytes");
    }
    {
        static const GLubyte v[6] = {1, 2, 1, 3, 0, 4};
        start();
        glListBase(-256);
        glCallLists(3, GL_2_BYTES, v);
        base_and_error("GL_2_BYTES {1,2} {1,3} {0,4} base -256");
        finish("two_bytes_negative_base");
    }
    {
        static const GLubyte v[9] = {0, 0, 50, 0, 0, 51, 0, 1, 0};
        start();
        glListBase(0);
        glCallLists(3, GL_3_BYTES, v);
        base_and_error("GL_3_BYTES {0,0,50} {0,0,51} {0,1,0} base 0");
        finish("three_bytes");
    }
    {
        static const GLubyte v[12] = {1, 0, 0, 1, 0, 1, 1, 0, 9, 0, 0, 2};
        start();
        glListBase(-65536);
        glCallLists(4, GL_3_BYTES, v);
        base_and_error("GL_3_BYTES {1,0,0} {1,0,1} {1,0,9} {0,0,2} base -65536");
        finish("three_bytes_negative_base");
    }
    {
        static const GLubyte v[16] = {0, 0, 0, 52, 0, 0, 0, 53, 0, 0, 1, 1, 0, 0, 1, 0};
        start();
        glListBase(0);
        glCallLists(3, GL_4_BYTES, v);
        base_and_error("GL_4_BYTES {0,0,0,52} {0,0,0,53} {0,0,1,1} base 0");
        glListBase(-200);
        glCallLists(1, GL_4_BYTES, v + 12);
        base_and_error("GL_4_BYTES {0,0,1,0} base -200 (list 56)");
        finish("four_bytes");
    }

    /* ---- errors ---- */
    {
        static const GLubyte v[3] = {1, 2, 3};
        start();
        glListBase(0);
        glCallLists(3, 0x1234, v);
        base_and_error("glCallLists(3, 0x1234, ...)");
        glCallLists(3, GL_DOUBLE, v);
        base_and_error("glCallLists(3, GL_DOUBLE, ...)");
        glCallLists(-1, GL_UNSIGNED_BYTE, v);
        base_and_error("glCallLists(-1, GL_UNSIGNED_BYTE, ...)");
        glCallLists(0, GL_UNSIGNED_BYTE, v);
        base_and_error("glCallLists(0, GL_UNSIGNED_BYTE, ...)");
        glCallLists(0, 0x1234, v);
        base_and_error("glCallLists(0, 0x1234, ...)");
        glCallLists(-1, 0x1234, v);
        base_and_error("glCallLists(-1, 0x1234, ...)");
        finish("errors_nothing_drawn");
    }

    /* ---- glListBase and glCallLists recorded in a list ---- */
    {
        static GLubyte v[3] = {1, 2, 3};
        start();
        glListBase(7);
        glNewList(100, GL_COMPILE);
        glListBase(20);
        glCallLists(3, GL_UNSIGNED_BYTE, v); /* the names are copied now */
        glListBase(30);
        glEndList();
        base_and_error("list 100 compiled (base unchanged: 7)");
        v[0] = 9; /* too late: the list holds 1, 2, 3 */
        glCallList(100);
        base_and_error("list 100 called: lists 21, 22, 23 drawn, base now 30");
        glCallLists(1, GL_UNSIGNED_BYTE, v);
        base_and_error("glCallLists {9} with base 30: list 39");
        finish("recorded");
    }
    return 0;
}
