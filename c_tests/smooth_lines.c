/* smooth_lines: GL_LINE_SMOOTH as Mesa 22.3's llvmpipe draws it (gallium's draw module turns each segment into a
 * rectangle half a pixel longer at both ends and of half width max(1, w/2 + 1/2), two triangles whose fragment
 * shader multiplies the alpha by the coverage across and along the line: with blending off the coverage shows in
 * the alpha written, and the rectangle's outer pixels keep their colour with alpha 0). Widths 0.5 to 9 in every
 * octant, segments shorter than a pixel, strips and loops, smooth colours under perspective with depth, flat
 * shading, the line stipple (cut before the rectangles are made), GL_LINE polygon mode with polygon offset,
 * the scissor; GL_LINE_SMOOTH with glIsEnabled, glGet, GL_LINE_BIT and GL_ENABLE_BIT push/pop, GL_LINE_SMOOTH_HINT
 * (no effect).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#define W 128
#define H 96

static void ortho(void)
{
    sg_ortho_pixels(W, H);
}

/* A star of 16 segments around (cx, cy), every octant, with smooth colours and alpha a. */
static void star(GLfloat cx, GLfloat cy, GLfloat r, GLfloat a)
{
    int i;
    glBegin(GL_LINES);
    for (i = 0; i < 16; i++) {
        GLfloat t = (GLfloat)i * 0.3927f + 0.11f;
        glColor4f(1.0f, (GLfloat)i / 15.0f, 0.2f, a);
        glVertex2f(cx + 2.1f * cosf(t), cy + 2.1f * sinf(t));
        glColor4f(0.1f, 0.4f, 1.0f, a * 0.5f);
        glVertex2f(cx + r * cosf(t), cy + r * sinf(t));
    }
    glEnd();
}

static void state(const char *label)
{
    char l[128];
    snprintf(l, sizeof l, "%s enabled", label);
    sg_text("state", "%s: %d\n", l, (int)glIsEnabled(GL_LINE_SMOOTH));
    snprintf(l, sizeof l, "%s get", label);
    sg_geti("state", l, GL_LINE_SMOOTH, 1);
    snprintf(l, sizeof l, "%s hint", label);
    sg_geti("state", l, GL_LINE_SMOOTH_HINT, 1);
}

int main(int argc, char **argv)
{
    static const GLfloat widths[6] = {0.5f, 1.0f, 1.5f, 2.0f, 3.4f, 9.0f};
    int i;
    sg_init(argc, argv);
    sg_make_context(W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    ortho();

    state("initial");
    glEnable(GL_LINE_SMOOTH);
    state("enabled");
    for (i = 0; i < 6; i++) {
        char name[32];
        glLineWidth(widths[i]);
        glClear(GL_COLOR_BUFFER_BIT);
        star(30.3f, 30.6f, 27.0f, 1.0f);
        star(93.2f, 62.1f, 30.0f, 0.6f);
        snprintf(name, sizeof name, "star_%d", i);
        sg_snapshot(name, W, H);
    }

    /* Short segments, a strip and a loop, axis-aligned lines on pixel centres and edges. */
    glLineWidth(1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINES);
    glColor4f(1, 1, 1, 1);
    glVertex2f(5.5f, 5.5f); glVertex2f(5.9f, 5.7f);
    glVertex2f(10.2f, 5.1f); glVertex2f(10.2f, 5.1f);
    glVertex2f(15.0f, 5.0f); glVertex2f(15.7f, 5.0f);
    glVertex2f(20.0f, 4.0f); glVertex2f(60.0f, 4.0f);
    glVertex2f(20.5f, 9.5f); glVertex2f(60.5f, 9.5f);
    glVertex2f(70.0f, 2.0f); glVertex2f(70.0f, 40.0f);
    glVertex2f(75.5f, 2.0f); glVertex2f(75.5f, 40.0f);
    glEnd();
    glLineWidth(2.6f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 9; i++) {
        glColor4f((GLfloat)i / 8.0f, 1.0f - (GLfloat)i / 8.0f, 0.5f, 0.9f);
        glVertex2f(8.0f + 7.3f * (GLfloat)i, 30.0f + ((i & 1) ? 11.7f : 0.3f));
    }
    glEnd();
    glLineWidth(1.3f);
    glBegin(GL_LINE_LOOP);
    glColor4f(1, 0.5f, 0, 0.8f);
    glVertex2f(85.2f, 10.3f);
    glVertex2f(120.7f, 24.1f);
    glVertex2f(101.3f, 50.2f);
    glVertex2f(90.0f, 30.0f);
    glEnd();
    sg_snapshot("shapes", W, H);

    /* Flat shading and the line stipple (the pieces each become a rectangle). */
    glShadeModel(GL_FLAT);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x3C7B);
    glLineWidth(2.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    star(48.3f, 46.6f, 44.0f, 0.8f);
    sg_snapshot("flat_stipple", W, H);
    glDisable(GL_LINE_STIPPLE);
    glShadeModel(GL_SMOOTH);

    /* The hint changes nothing; the scissor box cuts the rectangles. */
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    state("nicest");
    glEnable(GL_SCISSOR_TEST);
    glScissor(20, 15, 80, 60);
    glClear(GL_COLOR_BUFFER_BIT);
    glLineWidth(3.0f);
    star(60.2f, 45.5f, 40.0f, 1.0f);
    glDisable(GL_SCISSOR_TEST);
    sg_snapshot("nicest_scissor", W, H);
    glHint(GL_LINE_SMOOTH_HINT, GL_DONT_CARE);

    /* Perspective and depth: a lattice of lines through a filled quad; then GL_LINE polygon mode with offset. */
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(55.0, (double)W / H, 0.5, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, -0.3f, -5.0f);
    glRotatef(-58.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(17.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_LINE_SMOOTH);
    glBegin(GL_QUADS);
    glColor4f(0.3f, 0.3f, 0.35f, 1.0f);
    glVertex3f(-3.0f, -3.0f, 0.05f);
    glVertex3f(3.0f, -3.0f, -0.05f);
    glVertex3f(3.0f, 3.0f, 0.05f);
    glVertex3f(-3.0f, 3.0f, -0.05f);
    glEnd();
    glEnable(GL_LINE_SMOOTH);
    glLineWidth(1.5f);
    glBegin(GL_LINES);
    for (i = 0; i <= 12; i++) {
        GLfloat u = -3.0f + 0.5f * (GLfloat)i;
        glColor4f(1.0f, (GLfloat)i / 12.0f, 0.0f, 1.0f);
        glVertex3f(u, -3.0f, 0.0f);
        glColor4f(0.0f, (GLfloat)i / 12.0f, 1.0f, 0.5f);
        glVertex3f(u, 3.0f, 0.0f);
        glVertex3f(-3.0f, u, 0.0f);
        glColor4f(1.0f, 1.0f, 1.0f, 0.25f);
        glVertex3f(3.0f, u, 0.0f);
    }
    glEnd();
    sg_snapshot("perspective_depth", W, H);

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    glColor4f(0.2f, 0.4f, 0.6f, 1.0f);
    glVertex3f(-2.0f, -2.0f, 0.0f);
    glVertex3f(2.0f, -2.0f, 0.3f);
    glVertex3f(2.0f, 2.0f, 0.0f);
    glVertex3f(-2.0f, 2.0f, -0.3f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0f, -2.0f);
    glLineWidth(2.2f);
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.9f, 0.2f, 0.9f);
    glVertex3f(-2.0f, -2.0f, 0.0f);
    glVertex3f(2.0f, -2.0f, 0.3f);
    glVertex3f(2.0f, 2.0f, 0.0f);
    glVertex3f(-2.0f, 2.0f, -0.3f);
    glVertex3f(-1.0f, -1.0f, 0.0f);
    glVertex3f(1.0f, -1.0f, 0.1f);
    glVertex3f(1.0f, 1.0f, 0.0f);
    glVertex3f(-1.0f, 1.0f, -0.1f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_POLYGON_OFFSET_LINE);
    sg_snapshot("polygon_lines_offset", W, H);
    glDisable(GL_DEPTH_TEST);

    /* GL_LINE_BIT and GL_ENABLE_BIT save the flag. */
    ortho();
    glPushAttrib(GL_LINE_BIT);
    glDisable(GL_LINE_SMOOTH);
    glLineWidth(4.0f);
    state("pushed line bit, disabled");
    glPopAttrib();
    state("popped line bit");
    sg_getf("state", "popped line bit width", GL_LINE_WIDTH, 1);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_LINE_SMOOTH);
    glPopAttrib();
    state("popped enable bit");
    glClear(GL_COLOR_BUFFER_BIT);
    star(30.3f, 48.6f, 27.0f, 1.0f);
    glDisable(GL_LINE_SMOOTH);
    star(93.2f, 48.1f, 30.0f, 1.0f);
    state("disabled");
    sg_snapshot("after_pop", W, H);
    return 0;
}
