/* nurbs_trim_errors: trim loops GLU rejects while gluEndSurface draws: loops crossing each other and a loop
 * crossing itself (GLU_NURBS_ERROR28, "intersecting or misoriented trim curves"), NURBS trim curves that do not
 * meet the next curve of their loop (GLU_NURBS_ERROR31, "unconnected trim curves"); a consistent hole of a NURBS
 * curve and a gluPwlCurve first, for contrast. Each surface is drawn into its own image and state.txt says whether
 * anything was drawn. (A clockwise outermost loop, also 28, is left to src/glu/nurbs/tests.rs: after these
 * surfaces Mesa's GLU loops forever on it.)
 *
 * Mesa GLU 9.0.2 finds these errors (its subdivider longjmps with 28 or 31, seen in gdb) and draws nothing of the
 * surface, but its GLU_NURBS_ERROR callback is never called: the jump goes to a setjmp made in a helper function
 * whose frame has already returned (its mysetjmp is not inlined in Debian's build), which is undefined behaviour,
 * and the error is lost. softgl reports the error (src/glu/nurbs/tests.rs checks the codes) and also draws
 * nothing; so the callback here prints to stdout, which the comparison does not read.
 *
 * The consistent hole's facets are softgl's (see nurbs_trim.c). Measured (max channel difference, share of pixels
 * over 1 LSB, pixels covered by one side only, PSNR): hole 91, 10.6 %, 15, 27.3 dB; every rejected surface
 * identical (nothing drawn).
 * softgl-test: max-diff=95 coverage=20 psnr=27 */
#include "nurbs_common.h"
#include <stdio.h>

#define W 64
#define H 64

static GLfloat square[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
static GLfloat crossing[5][2] = {{0.5f, 0.5f}, {0.5f, 1.5f}, {1.5f, 1.5f}, {1.5f, 0.5f}, {0.5f, 0.5f}};
static GLfloat bowtie[5][2] = {{0.1f, 0.1f}, {0.9f, 0.9f}, {0.9f, 0.1f}, {0.1f, 0.9f}, {0.1f, 0.1f}};
static GLfloat arch_knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
static GLfloat arch[4][2] = {{0.2f, 0.5f}, {0.2f, 0.8f}, {0.8f, 0.8f}, {0.8f, 0.5f}};
static GLfloat closing[3][2] = {{0.8f, 0.5f}, {0.5f, 0.2f}, {0.2f, 0.5f}};
static GLfloat gap[3][2] = {{0.75f, 0.5f}, {0.5f, 0.2f}, {0.2f, 0.5f}};

static void print_error(GLenum e)
{
    printf("  error %u: %s\n", e, (const char *)gluErrorString(e));
}

#define PWL(n, p) gluPwlCurve(n, (GLint)(sizeof(p) / sizeof(p[0])), &p[0][0], 2, GLU_MAP1_TRIM_2)
#define ARCH(n) gluNurbsCurve(n, 8, arch_knots, 2, &arch[0][0], 4, GLU_MAP1_TRIM_2)

static void draw(GLUnurbs *n, int k)
{
    gluBeginSurface(n);
    gluNurbsSurface(n, 8, nc_knots, 8, nc_knots, 4 * 3, 3, &nc_ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluBeginTrim(n);
    switch (k) {
    case 0: /* consistent: the square, a hole of a NURBS arch closed by a gluPwlCurve */
    case 3: /* 31: the gluPwlCurve starts 0.05 from the arch's end */
    case 4: /* 31: the arch alone, open */
        PWL(n, square);
        gluEndTrim(n);
        gluBeginTrim(n);
        ARCH(n);
        if (k == 0)
            PWL(n, closing);
        else if (k == 3)
            PWL(n, gap);
        break;
    case 1: /* 28: a clockwise loop crossing the square */
        PWL(n, square);
        gluEndTrim(n);
        gluBeginTrim(n);
        PWL(n, crossing);
        break;
    case 2: /* 28: a loop crossing itself */
        PWL(n, bowtie);
        break;
    }
    gluEndTrim(n);
    gluEndSurface(n);
}

int main(int argc, char **argv)
{
    static const char *names[5] = {"hole", "crossing_loops", "self_crossing", "gap", "open_curve"};
    static unsigned char px[W * H * 4];
    sg_context c;
    GLUnurbs *n;
    int k, i, lit;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    nc_init_surface();
    n = gluNewNurbsRenderer();
    gluNurbsCallback(n, GLU_NURBS_ERROR, (_GLUfuncptr)print_error);
    gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, 25.0f);
    for (k = 0; k < 5; k++) {
        nc_setup_lit(W, H);
        printf("%s\n", names[k]);
        draw(n, k);
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
        for (i = 0, lit = 0; i < W * H; i++)
            lit += (px[4 * i] | px[4 * i + 1] | px[4 * i + 2]) != 0;
        sg_text("state", "%s: %s\n", names[k], lit ? "drawn" : "nothing drawn");
        sg_snapshot(names[k], W, H);
    }
    gluDeleteNurbsRenderer(n);
    sg_destroy_context(&c);
    return 0;
}
