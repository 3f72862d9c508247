/* list_texcoords: display lists whose glBegin/glEnd runs carry texture coordinates, secondary colours and fog
 * coordinates (softgl compiles such runs into vertex blocks): a textured, lit GLU sphere and a multitextured
 * quad strip (glMultiTexCoord on two units, glSecondaryColor under GL_COLOR_SUM, glFogCoord under GL_FOG with
 * GL_FOG_COORD_SRC = GL_FOG_COORD) compiled into lists and called several times: under different rotations,
 * with both units texturing, with only unit 0, with none (then fog alone), with current coordinates that the
 * strip's first vertices inherit (unit 1 is set only from its third vertex on) changed between calls, from a
 * GL_COMPILE_AND_EXECUTE list and from a list calling another. After every call the current texture
 * coordinates of units 0-2, the secondary colour and the fog coordinate are printed: the list's last values.
 * Nothing is set between the last glVertex and glEnd: Mesa 22's lists then leave garbage current values (its
 * vbo_save reads them with the wrong layout; observed, not reproduced).
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define TILE 56
#define COLS 4
#define ROWS 3
#define OUT "values"

static GLubyte checker[16 * 16 * 3];
static GLubyte spot[8 * 8];

static void print_current(const char *label)
{
    GLfloat t[4], s[4], f;
    char line[96];
    int u;
    sg_text(OUT, "%s\n", label);
    for (u = 0; u < 3; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
        snprintf(line, sizeof line, "  unit %d", u);
        sg_floats(OUT, line, t, 4);
    }
    glActiveTexture(GL_TEXTURE0);
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, s);
    sg_floats(OUT, "  secondary", s, 4);
    glGetFloatv(GL_CURRENT_FOG_COORD, &f);
    sg_floats(OUT, "  fog", &f, 1);
}

/* Tile (col, row), row 0 at the top: viewport, scissored clear, a perspective view. */
static void tile(int col, int row)
{
    int x = col * TILE, y = (ROWS - 1 - row) * TILE;
    glViewport(x, y, TILE, TILE);
    glScissor(x, y, TILE, TILE);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(0.1f, 0.05f * (float)((col + row) % 2), 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
}

/* The strip: unit 0 from the first vertex, unit 1 from the third (the first two take the current coordinates),
 * a secondary colour and a fog coordinate per vertex, the colour set once before the first vertex. */
static void strip(void)
{
    int k;
    glBegin(GL_QUAD_STRIP);
    glColor3f(0.85f, 0.75f, 0.65f);
    for (k = 0; k <= 8; k++) {
        float x = -1.2f + 0.3f * (float)k, s = (float)k / 8.0f;
        glMultiTexCoord2f(GL_TEXTURE0, 2.0f * s, 0.0f);
        if (k > 0)
            glMultiTexCoord2f(GL_TEXTURE1, s, 0.1f);
        glSecondaryColor3f(0.3f * s, 0.0f, 0.4f - 0.3f * s);
        glFogCoordf(8.0f * s);
        glVertex3f(x, -0.9f + 0.1f * s, 0.3f * s);
        glMultiTexCoord2f(GL_TEXTURE0, 2.0f * s, 1.5f);
        glSecondaryColor3f(0.0f, 0.3f * s, 0.2f);
        glFogCoordf(5.0f - 4.0f * s);
        /* Unit 2 (never textured) only at the last vertex: left current. */
        if (k == 8)
            glMultiTexCoord4f(GL_TEXTURE2, 0.5f, 0.25f, 0.125f, 2.0f);
        glVertex3f(x + 0.05f, 0.9f, -0.2f * s);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    GLUquadric *q = gluNewQuadric();
    GLuint tex[2], base;
    int i;
    static const GLfloat fog_color[4] = {0.6f, 0.7f, 0.8f, 1.0f};
    static const GLfloat lpos[4] = {0.5f, 0.8f, 1.0f, 0.0f};
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(TILE * COLS, TILE * ROWS);
    for (i = 0; i < 16 * 16; i++) {
        int on = ((i % 16) / 4 + (i / 16) / 4) % 2;
        checker[3 * i + 0] = (GLubyte)(on ? 230 : 40);
        checker[3 * i + 1] = (GLubyte)(on ? 200 : 90);
        checker[3 * i + 2] = (GLubyte)(on ? 60 : 160);
    }
    for (i = 0; i < 8 * 8; i++) {
        int x = i % 8 - 4, y = i / 8 - 4;
        spot[i] = (GLubyte)(250 - 12 * (x * x + y * y));
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(2, tex);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 8, 8, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, spot);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_DEPTH_TEST);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 9.0f);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glLightfv(GL_LIGHT0, GL_POSITION, lpos);
    glEnable(GL_LIGHT0);

    base = glGenLists(4);
    glMultiTexCoord2f(GL_TEXTURE1, 0.75f, 0.75f);
    gluQuadricTexture(q, GL_TRUE);
    glNewList(base, GL_COMPILE);
    gluSphere(q, 1.1, 16, 10);
    glEndList();
    glNewList(base + 1, GL_COMPILE);
    strip();
    glEndList();
    print_current("after compiling (unchanged)");

    /* The sphere, lit, with unit 0 textured, under three rotations. */
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_LIGHTING);
    for (i = 0; i < 3; i++) {
        tile(i, 0);
        glRotatef(-60.0f + 50.0f * (float)i, 1.0f, 0.3f, 0.0f);
        glCallList(base);
    }
    print_current("sphere");
    /* The sphere without texturing (the coordinates are still left current). */
    glDisable(GL_TEXTURE_2D);
    tile(3, 0);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glCallList(base);
    glDisable(GL_LIGHTING);

    /* The strip: both units, colour sum and fog; unit 1's first two vertices inherit (0.75, 0.75) and then
     * (0.2, 0.9), the value set between the calls. */
    glEnable(GL_COLOR_SUM);
    glEnable(GL_FOG);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glMultiTexCoord2f(GL_TEXTURE1, 0.75f, 0.75f);
    tile(0, 1);
    glCallList(base + 1);
    print_current("strip, two units");
    glMultiTexCoord2f(GL_TEXTURE1, 0.2f, 0.9f);
    tile(1, 1);
    glRotatef(35.0f, 0.0f, 1.0f, 0.0f);
    glCallList(base + 1);
    print_current("strip, two units, unit 1 changed");
    /* Only unit 1 texturing. */
    glDisable(GL_TEXTURE_2D);
    glMultiTexCoord2f(GL_TEXTURE1, 0.0f, 0.0f);
    tile(2, 1);
    glCallList(base + 1);
    /* No unit: colour sum and fog only. */
    glActiveTexture(GL_TEXTURE1);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    tile(3, 1);
    glRotatef(-40.0f, 1.0f, 0.0f, 0.0f);
    glCallList(base + 1);
    print_current("strip, no unit");
    /* Nothing reads the extras: the coordinates are still left current. */
    glDisable(GL_COLOR_SUM);
    glDisable(GL_FOG);
    glMultiTexCoord2f(GL_TEXTURE0, 9.0f, 9.0f);
    glSecondaryColor3f(1.0f, 1.0f, 1.0f);
    glFogCoordf(-1.0f);
    tile(0, 2);
    glCallList(base + 1);
    print_current("strip, nothing reads them");

    /* GL_COMPILE_AND_EXECUTE with unit 0 textured and fog, then a list calling both lists, lit sphere. */
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_FOG);
    tile(1, 2);
    glNewList(base + 2, GL_COMPILE_AND_EXECUTE);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    strip();
    glEndList();
    tile(2, 2);
    glCallList(base + 2);
    print_current("compile and execute, called");
    glNewList(base + 3, GL_COMPILE);
    glCallList(base + 1);
    glEnable(GL_LIGHTING);
    glScalef(0.5f, 0.5f, 0.5f);
    glCallList(base);
    glDisable(GL_LIGHTING);
    glEndList();
    tile(3, 2);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glCallList(base + 3);
    print_current("nested");
    sg_err(OUT, "errors");
    sg_snapshot("lists", TILE * COLS, TILE * ROWS);
    gluDeleteQuadric(q);
    sg_destroy_context(&c);
    return 0;
}
