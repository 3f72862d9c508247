/* mesh: shared edges. A jittered 8x7 grid drawn as triangle strips with a different flat colour per triangle, and
 * a fan of 28 thin triangles at many slopes around an off-centre point: every pixel must be covered by exactly the
 * same triangle as in Mesa (the edge rule for edges between pixel centres, with 8-bit sub-pixel snapping), and no
 * pixel may be left uncovered (the clear colour is magenta, so a gap shows). Also the same grid smooth-shaded.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 128
#define H 112
#define NX 8
#define NY 7

static GLfloat gx[NY + 1][NX + 1], gy[NY + 1][NX + 1];

/* deterministic jitter in [-0.5, 0.5) */
static GLfloat jitter(unsigned *s)
{
    *s = *s * 1103515245u + 12345u;
    return (GLfloat)((*s >> 8) & 0xFFFF) / 65536.0f - 0.5f;
}

static void flat_colour(int k)
{
    glColor3ub((GLubyte)(40 + (k * 67) % 200), (GLubyte)(30 + (k * 131) % 210), (GLubyte)(60 + (k * 29) % 190));
}

/* a colour per grid vertex, the same in both strips that share the vertex */
static void vertex_colour(int i, int j)
{
    flat_colour(7 * j + 3 * i + 5 * (i * j % 4));
}

static void grid(int flat)
{
    int i, j, k = 0;
    for (j = 0; j < NY; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= NX; i++) {
            if (flat)
                flat_colour(k++);
            else
                vertex_colour(i, j + 1);
            glVertex2f(gx[j + 1][i], gy[j + 1][i]);
            if (flat)
                flat_colour(k++);
            else
                vertex_colour(i, j);
            glVertex2f(gx[j][i], gy[j][i]);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    unsigned seed = 12345u;
    int i, j;

    sg_init(argc, argv);
    sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    glClearColor(1.0f, 0.0f, 1.0f, 1.0f);

    for (j = 0; j <= NY; j++) {
        for (i = 0; i <= NX; i++) {
            GLfloat jx = (i == 0 || i == NX) ? 0.0f : 9.0f * jitter(&seed);
            GLfloat jy = (j == 0 || j == NY) ? 0.0f : 9.0f * jitter(&seed);
            /* the outer ring stays a rectangle from (2.37, 3.19) to (125.61, 108.83) */
            gx[j][i] = 2.37f + (123.24f * (GLfloat)i) / (GLfloat)NX + jx;
            gy[j][i] = 3.19f + (105.64f * (GLfloat)j) / (GLfloat)NY + jy;
        }
    }

    glShadeModel(GL_FLAT);
    glClear(GL_COLOR_BUFFER_BIT);
    grid(1);
    sg_snapshot("grid_flat", W, H);

    glShadeModel(GL_SMOOTH);
    glClear(GL_COLOR_BUFFER_BIT);
    grid(0);
    sg_snapshot("grid_smooth", W, H);

    /* fan: the rim points lie on an ellipse, angles with an irrational-looking step */
    glShadeModel(GL_FLAT);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1);
    glVertex2f(57.31f, 49.17f);
    for (i = 0; i <= 28; i++) {
        int k = i % 28;
        /* precomputed unit-circle points would need libm; use a rational parametrisation instead */
        GLfloat t = -1.0f + 2.0f * (GLfloat)(k % 14) / 14.0f + 0.0371f;
        GLfloat cx = (1.0f - t * t) / (1.0f + t * t), cy = 2.0f * t / (1.0f + t * t);
        if (k >= 14) {
            cx = -cx;
            cy = -cy;
        }
        flat_colour(i);
        glVertex2f(57.31f + 52.7f * cx, 49.17f + 45.3f * cy);
    }
    glEnd();
    sg_snapshot("fan", W, H);
    return 0;
}
