/* quad_diagonal: which diagonal splits a quad. Smooth quads with only v0 red (the other vertices dark blue): Mesa's
 * llvmpipe splits GL_QUADS, GL_QUAD_STRIP and GL_POLYGON from the first vertex, (v0,v1,v2)+(v0,v2,v3), so the red
 * fades over the whole quad; a v1-v3 split would confine it to one triangle. Each quad is drawn with v0 at each of
 * the four corners, in both windings, and as a quad strip and a polygon; the quads are not parallelograms, so the two
 * splits differ visibly. Flat-shaded versions pin the provoking vertex of each half.
 * When the polygon mode of either face is not GL_FILL, llvmpipe goes through Mesa's draw pipeline, which splits a
 * filled GL_QUADS quad along v1-v3 instead ((v0,v1,v3)+(v1,v2,v3)); quad strips and polygons still split from the
 * first vertex. The *_back_line images pin that (front faces filled, back faces in GL_LINE mode). The draw
 * pipeline, and so the v1-v3 split, is also used when any vertex of the glBegin/glEnd batch lies outside the clip
 * volume: the *_clipped images show a quad crossing the left plane and one crossing the near plane.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 64
#define H 64

/* Corners counter-clockwise, slightly irregular. */
static const GLfloat corner[4][2] = {{6.13f, 5.37f}, {57.71f, 9.29f}, {52.43f, 58.61f}, {9.87f, 50.19f}};

static void vtx(int i, int red)
{
    if (red)
        glColor3f(1.0f, 0.0f, 0.0f);
    else
        glColor3f(0.0f, 0.0f, 0.4f);
    glVertex2fv(corner[i]);
}

int main(int argc, char **argv)
{
    char name[64];
    int start, i;

    sg_init(argc, argv);
    sg_make_context(W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);

    for (start = 0; start < 4; start++) {
        /* counter-clockwise from corner `start` */
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_QUADS);
        for (i = 0; i < 4; i++)
            vtx((start + i) % 4, i == 0);
        glEnd();
        snprintf(name, sizeof name, "quads_ccw_v0_%d", start);
        sg_snapshot(name, W, H);

        /* clockwise from corner `start` */
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_QUADS);
        for (i = 0; i < 4; i++)
            vtx((start + 4 - i) % 4, i == 0);
        glEnd();
        snprintf(name, sizeof name, "quads_cw_v0_%d", start);
        sg_snapshot(name, W, H);
    }

    /* Quad strip: vertex order v0, v1, v3, v2 of the quad (0,1,2,3). */
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUAD_STRIP);
    vtx(0, 1);
    vtx(1, 0);
    vtx(3, 0);
    vtx(2, 0);
    glEnd();
    sg_snapshot("quad_strip", W, H);

    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POLYGON);
    for (i = 0; i < 4; i++)
        vtx(i, i == 0);
    glEnd();
    sg_snapshot("polygon4", W, H);

    /* Polygon starting at corner 1, red there. */
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POLYGON);
    for (i = 0; i < 4; i++)
        vtx((i + 1) % 4, i == 0);
    glEnd();
    sg_snapshot("polygon4_v0_1", W, H);

    /* Only v2 red: the split from v0 keeps the v0-v2 diagonal as a shared edge. */
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (i = 0; i < 4; i++)
        vtx(i, i == 2);
    glEnd();
    sg_snapshot("quads_v2_red", W, H);

    /* Back faces in GL_LINE mode, front faces filled: the (front-facing) filled quad splits along v1-v3. */
    glPolygonMode(GL_BACK, GL_LINE);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (i = 0; i < 4; i++)
        vtx(i, i == 0);
    glEnd();
    sg_snapshot("quads_back_line", W, H);

    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (i = 0; i < 4; i++)
        vtx((i + 1) % 4, i == 0);
    glEnd();
    sg_snapshot("quads_v0_1_back_line", W, H);

    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUAD_STRIP);
    vtx(0, 1);
    vtx(1, 0);
    vtx(3, 0);
    vtx(2, 0);
    glEnd();
    sg_snapshot("quad_strip_back_line", W, H);

    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POLYGON);
    for (i = 0; i < 4; i++)
        vtx(i, i == 0);
    glEnd();
    sg_snapshot("polygon_back_line", W, H);

    glShadeModel(GL_FLAT);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (i = 0; i < 4; i++)
        vtx(i, i == 3);
    glEnd();
    sg_snapshot("quads_flat_v3_red_back_line", W, H);
    glShadeModel(GL_SMOOTH);
    glPolygonMode(GL_BACK, GL_FILL);

    /* A quad with v0 beyond the left edge of the window (x = -9.3): clipped, so split along v1-v3. */
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2f(-9.31f, 5.37f);
    vtx(1, 0);
    vtx(2, 0);
    vtx(3, 0);
    glEnd();
    sg_snapshot("quads_clipped_left", W, H);

    /* A perspective quad whose v0 is in front of the near plane. */
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluPerspective(60.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex3f(-0.83f, -0.71f, -0.53f);
    glColor3f(0.0f, 0.0f, 0.4f);
    glVertex3f(1.37f, -1.19f, -3.11f);
    glVertex3f(1.29f, 1.43f, -3.07f);
    glVertex3f(-1.21f, 1.17f, -2.93f);
    glEnd();
    sg_snapshot("quads_clipped_near", W, H);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);

    /* Flat: the quad takes its 4th vertex's colour (whole quad red); a polygon takes its first vertex. */
    glShadeModel(GL_FLAT);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (i = 0; i < 4; i++)
        vtx(i, i == 3);
    glEnd();
    sg_snapshot("quads_flat_v3_red", W, H);

    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POLYGON);
    for (i = 0; i < 4; i++)
        vtx(i, i == 0);
    glEnd();
    sg_snapshot("polygon_flat_v0_red", W, H);
    return 0;
}
