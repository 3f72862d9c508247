/* extreme_subpixel: degenerate and sub-pixel triangles. Hundreds of triangles smaller than a pixel at pseudo-random
 * positions (a fixed LCG, so both builds draw the same ones): each covers the pixels whose centres it contains and
 * no other, so most draw nothing and a few draw one pixel. Needles 3-20 pixels long and 1e-3 to 0.3 pixels wide in
 * many directions. Zero-area triangles (three equal vertices, two equal vertices, three collinear vertices,
 * collinear after the 1/256-pixel snap) draw nothing. Thin fans and strips of triangles 0.01 to 0.1 pixel wide that
 * share their edges tile their outline without gaps or double hits (each triangle has its own colour, so a pixel
 * shows the last triangle that covered it, and coverage must match Mesa's).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#define W 64
#define H 64

static unsigned int seed = 12345u;

/* Uniform in [0, 1). */
static double rnd(void)
{
    seed = seed * 1664525u + 1013904223u;
    return (double)(seed >> 8) / 16777216.0;
}

/* Window coordinates (pixels) to NDC with the identity matrices. */
static void wv(double x, double y)
{
    glVertex2d(x / (W / 2.0) - 1.0, y / (H / 2.0) - 1.0);
}

static void colour(int i)
{
    glColor3ub((GLubyte)(37 + (i * 67) % 219), (GLubyte)(53 + (i * 131) % 203), (GLubyte)(71 + (i * 29) % 185));
}

int main(int argc, char **argv)
{
    int i, k;
    sg_init(argc, argv);
    sg_make_context(W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);

    /* Sub-pixel triangles. */
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 600; i++) {
        double x = 1.0 + rnd() * (W - 2), y = 1.0 + rnd() * (H - 2);
        double s = 0.05 + 0.85 * rnd();
        double a = rnd() * 6.283185307179586;
        colour(i);
        wv(x, y);
        wv(x + s * cos(a), y + s * sin(a));
        wv(x + s * cos(a + 2.1), y + s * sin(a + 2.1));
    }
    glEnd();
    sg_snapshot("subpixel", W, H);

    /* Needles. */
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 60; i++) {
        double x = 4.0 + rnd() * (W - 8), y = 4.0 + rnd() * (H - 8);
        double len = 3.0 + 17.0 * rnd();
        double wid = pow(10.0, -3.0 + 2.5 * rnd());
        double a = rnd() * 6.283185307179586;
        double dx = cos(a), dy = sin(a);
        colour(i);
        wv(x, y);
        wv(x + len * dx - wid * dy, y + len * dy + wid * dx);
        wv(x + len * dx + wid * dy, y + len * dy - wid * dx);
    }
    glEnd();
    sg_snapshot("needles", W, H);

    /* Zero-area triangles: nothing at all. */
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1);
    for (i = 0; i < 50; i++) {
        double x = 2.0 + rnd() * (W - 4), y = 2.0 + rnd() * (H - 4);
        double dx = rnd() * 20.0 - 10.0, dy = rnd() * 20.0 - 10.0;
        wv(x, y); /* three equal */
        wv(x, y);
        wv(x, y);
        wv(x, y); /* two equal */
        wv(x + dx, y + dy);
        wv(x + dx, y + dy);
        wv(x, y); /* collinear */
        wv(x + dx, y + dy);
        wv(x + 0.37 * dx, y + 0.37 * dy);
        wv(x, y); /* collinear after snapping to 1/256 pixel */
        wv(x + 20.0, y);
        wv(x + 10.0, y + 0.001);
    }
    glEnd();
    glShadeModel(GL_FLAT);
    sg_snapshot("zero_area", W, H);

    /* Fans and strips of very thin triangles sharing their edges. */
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLE_FAN);
    colour(0);
    wv(20.3, 21.7);
    for (k = 0; k <= 400; k++) {
        double a = 6.283185307179586 * k / 400.0 + 0.013;
        colour(k);
        wv(20.3 + 17.1 * cos(a), 21.7 + 15.3 * sin(a));
    }
    glEnd();
    glBegin(GL_TRIANGLE_STRIP);
    for (k = 0; k <= 600; k++) {
        double x = 38.2 + 0.04 * k;
        colour(k);
        wv(x, (k % 2 == 0) ? 3.3 : 61.1);
    }
    glEnd();
    sg_snapshot("thin_fan_strip", W, H);
    return 0;
}
