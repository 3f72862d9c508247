/* extreme_lookat: gluLookAt at degenerate input, as Mesa's GLU 9.0.2 computes it (forward, side and up in float;
 * normalize() skips a vector whose squared length is 0). Printed: the modelview matrix (and the GL error) for
 * eye == center (at the origin, at (1,2,3) and at 1e20), up parallel and antiparallel to the view direction, up
 * scaled by 1e-30 and 1e30 along it, up = 0, up tiny (1e-30, whose cross product's square underflows: side is left
 * unnormalized) and huge (1e30, whose square overflows: side becomes 0), eye-center distances 1e19 (r^2 = 1e38, still
 * finite), 1.8e19 and 1.9e19 (either side of the float overflow of r^2), 1e20 (forward becomes 0), 1e-20 (r^2 is a
 * float denormal) and 1e-25 (r^2 underflows to 0: forward stays unnormalized), and a NaN eye.
 * Images: a scene of two triangles through gluPerspective after each degenerate gluLookAt. eye == center maps every
 * vertex to the eye (w = 0 after the projection, outside the near plane), up = 0 or parallel collapses x and y to 0
 * (zero area), distance 1e20 gives the eye-at-centre matrix: nothing is drawn in any of them. A sane gluLookAt
 * draws the scene, for reference.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "lookat"
#define W 48
#define H 48

static void scene(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.3f, 0.2f);
    glVertex3f(-1.3f, -0.9f, 0.1f);
    glColor3f(0.2f, 1.0f, 0.4f);
    glVertex3f(1.1f, -1.2f, -0.2f);
    glColor3f(0.3f, 0.2f, 1.0f);
    glVertex3f(0.2f, 1.4f, 0.3f);
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex3f(-0.4f, -0.3f, 0.9f);
    glVertex3f(0.6f, -0.1f, 0.9f);
    glVertex3f(0.1f, 0.5f, 0.9f);
    glEnd();
}

static void look(const char *label, const char *image, double ex, double ey, double ez, double cx, double cy,
                 double cz, double ux, double uy, double uz)
{
    char l[240];
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(ex, ey, ez, cx, cy, cz, ux, uy, uz);
    snprintf(l, sizeof l, "%s (error 0x%04x)", label, (unsigned)glGetError());
    sg_getf(OUT, l, GL_MODELVIEW_MATRIX, 16);
    if (image) {
        glClear(GL_COLOR_BUFFER_BIT);
        scene();
        sg_snapshot(image, W, H);
    }
}

int main(int argc, char **argv)
{
    double nan = 0.0;
    sg_init(argc, argv);
    sg_make_context(W, H);
    nan = nan / nan;
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 1.0, 0.5, 50.0);

    look("sane: eye (0,0,5), up y", "sane", 0, 0, 5, 0, 0, 0, 0, 1, 0);
    look("eye == center at the origin", "eye_is_center", 0, 0, 0, 0, 0, 0, 0, 1, 0);
    look("eye == center at (1,2,3)", "eye_is_center_123", 1, 2, 3, 1, 2, 3, 0, 1, 0);
    look("eye == center at 1e20", NULL, 1e20, -1e20, 1e20, 1e20, -1e20, 1e20, 0, 1, 0);
    look("up parallel to the view", "up_parallel", 0, 0, 5, 0, 0, 0, 0, 0, -1);
    look("up antiparallel to the view", "up_antiparallel", 0, 0, 5, 0, 0, 0, 0, 0, 1);
    look("up parallel, scaled 1e-30", NULL, 0, 0, 5, 0, 0, 0, 0, 0, -1e-30);
    look("up parallel, scaled 1e30", NULL, 0, 0, 5, 0, 0, 0, 0, 0, 1e30);
    look("up parallel to an oblique view", NULL, 1, 2, 3, 4, 6, 15, 3, 4, 12);
    look("up zero", "up_zero", 0, 0, 5, 0, 0, 0, 0, 0, 0);
    look("up tiny (1e-30, side not normalized)", "up_tiny", 0, 0, 5, 0, 0, 0, 0, 1e-30, 0);
    look("up huge (1e30, side overflows to 0)", "up_huge", 0, 0, 5, 0, 0, 0, 0, 1e30, 0);
    look("distance 1e19", NULL, 0, 0, 1e19, 0, 0, 0, 0, 1, 0);
    look("distance 1.8e19", NULL, 0, 0, 1.8e19, 0, 0, 0, 0, 1, 0);
    look("distance 1.9e19", NULL, 0, 0, 1.9e19, 0, 0, 0, 0, 1, 0);
    look("distance 1e20", "distance_1e20", 0, 0, 1e20, 0, 0, 0, 0, 1, 0);
    look("distance 1e20 oblique", NULL, 3e19, -4e19, 1e20, 0, 0, 0, 0, 1, 0);
    look("distance 1e-20 (r^2 denormal)", NULL, 0, 0, 1e-20, 0, 0, 0, 0, 1, 0);
    look("distance 1e-25 (r^2 underflows)", NULL, 0, 0, 1e-25, 0, 0, 0, 0, 1, 0);
    look("distance 1e-25 oblique", NULL, 1e-25, 2e-25, 3e-25, 0, 0, 0, 0, 1, 0);
    look("NaN eye", "nan_eye", nan, 0, 5, 0, 0, 0, 0, 1, 0);
    look("NaN up", NULL, 0, 0, 5, 0, 0, 0, 0, nan, 0);
    sg_err(OUT, "final error");
    return 0;
}
