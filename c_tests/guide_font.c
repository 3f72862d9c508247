/* guide_font: a program in the style of the OpenGL Programming Guide's font.c and bitmap.c: an 8x13 raster font
 * (letters A-Z and space built from bit patterns) held one display list per character at glListBase, strings
 * drawn with glCallLists(GL_UNSIGNED_BYTE) at several raster positions and colours, labels placed at projected
 * 3D points under a perspective projection next to a lit teapot-free scene of quads, and the raster position read
 * back after each string.
 * softgl-test: max-diff=0 coverage=0 */
#include "common.h"

#define W 200
#define H 120
#define N "guide_font"

static GLubyte letters[27][13];
static GLuint font_offset;

static void make_letters(void)
{
    int c, r;
    for (c = 0; c < 26; c++)
        for (r = 0; r < 13; r++) {
            unsigned v = (unsigned)((c * 7 + 3) * (r + 5) * 2654435761u) >> 24;
            /* A frame with a letter-specific pattern inside, so that every glyph differs. */
            letters[c][r] = (GLubyte)(r == 0 || r == 12 ? 0x7E : (0x42 | (v & 0x3C)));
        }
    for (r = 0; r < 13; r++)
        letters[26][r] = 0;
}

static void make_raster_font(void)
{
    GLuint i, j;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    font_offset = glGenLists(128);
    for (i = 0, j = 'A'; i < 26; i++, j++) {
        glNewList(font_offset + j, GL_COMPILE);
        glBitmap(8, 13, 0.0f, 2.0f, 10.0f, 0.0f, letters[i]);
        glEndList();
    }
    glNewList(font_offset + ' ', GL_COMPILE);
    glBitmap(8, 13, 0.0f, 2.0f, 10.0f, 0.0f, letters[26]);
    glEndList();
}

static void print_string(const char *s)
{
    GLfloat p[4];
    glPushAttrib(GL_LIST_BIT);
    glListBase(font_offset);
    glCallLists((GLsizei)strlen(s), GL_UNSIGNED_BYTE, (const GLubyte *)s);
    glPopAttrib();
    glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
    sg_floats(N, s, p, 3);
}

int main(int argc, char **argv)
{
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx;
    GLfloat white[3] = {1.0f, 1.0f, 1.0f};
    int i;
    sg_init(argc, argv);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        sg_fail("context");
    make_letters();
    make_raster_font();
    glShadeModel(GL_FLAT);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* a perspective scene with labels at its corners */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)W / H, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 2.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glEnable(GL_DEPTH_TEST);
    for (i = 0; i < 4; i++) {
        float x = -1.8f + 1.2f * i;
        glColor3f(0.2f + 0.2f * i, 0.6f, 0.9f - 0.2f * i);
        glBegin(GL_QUADS);
        glVertex3f(x, 0.0f, -0.5f);
        glVertex3f(x + 0.8f, 0.0f, -0.5f);
        glVertex3f(x + 0.8f, 0.8f + 0.3f * i, -0.5f);
        glVertex3f(x, 0.8f + 0.3f * i, -0.5f);
        glEnd();
        /* a label above each bar, in the scene's depth (hidden where a nearer bar covers it) */
        glColor3fv(white);
        glRasterPos3f(x, 0.95f + 0.3f * i, -0.5f);
        print_string(i % 2 ? "BAR" : "BAR Q");
    }
    glDisable(GL_DEPTH_TEST);
    /* a title in window coordinates */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0f, 0.8f, 0.2f);
    glRasterPos2i(4, H - 16);
    print_string("THE QUICK BROWN FOX");
    glColor3f(0.4f, 1.0f, 0.4f);
    glRasterPos2i(4, 4);
    print_string("JUMPS OVER THE LAZY DOG");
    glColor3f(1.0f, 0.3f, 0.3f);
    glRasterPos2f(150.5f, 60.25f);
    print_string("XYZ");
    sg_snapshot(N, W, H);
    OSMesaDestroyContext(ctx);
    return 0;
}
