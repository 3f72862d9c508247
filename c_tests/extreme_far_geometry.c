/* extreme_far_geometry: triangles reaching far outside the viewport, with clip coordinates up to 1e5.
 * Identity matrices, so object coordinates are clip coordinates. For reaches of 10, 1e3 and 1e5: a smooth triangle
 * with one vertex inside the view and two far outside; a triangle around the whole viewport (every pixel drawn,
 * colours from the plane equation); a triangle whose depth runs from -reach to +reach, cut by the near and far
 * planes (depth-tested against a quad at z = 0.25). For reaches of 10 and 1e3: a sliver one pixel tall at the view,
 * running from inside it to the far distance, with the same colour along its short edge.
 * Beyond that the answer depends on the precision of the clipper, not on GL: Mesa clips in float, interpolating
 * from the outside vertex, so at 1e6 a clipped vertex is off by an ulp of 1e6 (0.06, two pixels here) and Mesa's
 * two drivers agree only because they share that clipper. tests/extremes.rs checks 1e6 .. FLT_MAX against an exact
 * f64 computation instead.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 64
#define H 64

static void vtx(GLfloat r, GLfloat g, GLfloat b, double x, double y, double z)
{
    glColor3f(r, g, b);
    glVertex3d(x, y, z);
}

int main(int argc, char **argv)
{
    static const double reach[3] = {10.0, 1e3, 1e5};
    static const char *names[3] = {"1e1", "1e3", "1e5"};
    char name[64];
    int i;

    sg_init(argc, argv);
    sg_make_context(W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    for (i = 0; i < 3; i++) {
        double s = reach[i];

        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        vtx(1.0f, 0.1f, 0.1f, -0.53, -0.37, 0.0);
        vtx(0.1f, 1.0f, 0.1f, 0.97 * s, -0.23 * s, 0.0);
        vtx(0.1f, 0.1f, 1.0f, 0.11 * s, 0.89 * s, 0.0);
        glEnd();
        snprintf(name, sizeof name, "one_inside_%s", names[i]);
        sg_snapshot(name, W, H);

        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        vtx(1.0f, 0.0f, 0.0f, -1.13 * s - 2.0, -0.91 * s - 2.0, 0.0);
        vtx(0.0f, 1.0f, 0.0f, 1.07 * s + 2.0, -1.03 * s - 2.0, 0.0);
        vtx(0.0f, 0.0f, 1.0f, 0.07 * s, 1.19 * s + 3.0, 0.0);
        glEnd();
        snprintf(name, sizeof name, "around_viewport_%s", names[i]);
        sg_snapshot(name, W, H);

        if (s <= 1e3) {
            glClear(GL_COLOR_BUFFER_BIT);
            glBegin(GL_TRIANGLES);
            vtx(1.0f, 0.6f, 0.0f, -0.71, -0.43, 0.0);
            vtx(1.0f, 0.6f, 0.0f, -0.71, -0.43 + 0.0313, 0.0);
            vtx(0.0f, 0.6f, 1.0f, 0.83 * s, 0.61 * s, 0.0);
            glEnd();
            snprintf(name, sizeof name, "sliver_%s", names[i]);
            sg_snapshot(name, W, H);
        }

        glEnable(GL_DEPTH_TEST);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glBegin(GL_QUADS);
        vtx(0.3f, 0.3f, 0.3f, -0.77, -0.81, 0.25);
        vtx(0.3f, 0.3f, 0.3f, 0.79, -0.81, 0.25);
        vtx(0.3f, 0.3f, 0.3f, 0.79, 0.73, 0.25);
        vtx(0.3f, 0.3f, 0.3f, -0.77, 0.73, 0.25);
        glEnd();
        glBegin(GL_TRIANGLES);
        vtx(1.0f, 0.2f, 0.2f, -0.87, -0.61, -0.93 * s);
        vtx(0.2f, 1.0f, 0.2f, 0.91, -0.47, 0.87 * s);
        vtx(0.2f, 0.2f, 1.0f, -0.13, 0.93, 0.31 * s);
        glEnd();
        glDisable(GL_DEPTH_TEST);
        snprintf(name, sizeof name, "depth_cut_%s", names[i]);
        sg_snapshot(name, W, H);
    }
    return 0;
}
