/* nurbs_surface: the OpenGL Programming Guide's surface.c (a bicubic 4 x 4 NURBS hill, lit, GL_AUTO_NORMAL and
 * GL_NORMALIZE, GLU_SAMPLING_TOLERANCE 25, GLU_FILL), at 160 x 160; the same surface through a display list,
 * with a GL_MAP2_COLOR_4 map under GL_COLOR_MATERIAL, and with GLU_SAMPLING_TOLERANCE 5 and the default 50.
 *
 * softgl's vertices are not GLU's (GLU rings each patch with a strip from its boundary samples to the interior
 * grid, softgl draws the interior grid's spacing throughout; see CONFORMANCE.md), so the images differ where the
 * facets do. Measured per image (max channel difference, share of pixels over 1 LSB, pixels covered by one side
 * only, PSNR against Mesa's image): surface 75, 1.86 %, 0, 40.2 dB; list 58, 2.07 %, 0, 43.8 dB; tolerance5 33,
 * 0.50 %, 0, 55.4 dB; tolerance50 85, 5.71 %, 17, 34.4 dB; color_map 82, 6.16 %, 17, 35.6 dB. softgl's vertices
 * are the f64 surface's, rounded to f32 only by GL (the unit tests check the evaluation against an independent
 * de Boor to 1e-12). The tolerance below is the worst figures rounded up.
 * softgl-test: max-diff=90 coverage=20 psnr=34 */
#include "nurbs_common.h"

#define W 160
#define H 160

static void draw(GLUnurbs *n, int color)
{
    static GLfloat col[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}}, {{0, 0, 1, 1}, {1, 1, 0, 1}}};
    static GLfloat ck[4] = {0, 0, 1, 1};
    gluBeginSurface(n);
    gluNurbsSurface(n, 8, nc_knots, 8, nc_knots, 4 * 3, 3, &nc_ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    if (color)
        gluNurbsSurface(n, 4, ck, 4, ck, 2 * 4, 4, &col[0][0][0], 2, 2, GL_MAP2_COLOR_4);
    gluEndSurface(n);
}

int main(int argc, char **argv)
{
    sg_context c;
    GLUnurbs *n;
    GLuint list;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    nc_init_surface();
    n = gluNewNurbsRenderer();
    gluNurbsCallback(n, GLU_NURBS_ERROR, (_GLUfuncptr)nc_error);
    gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, 25.0f);
    gluNurbsProperty(n, GLU_DISPLAY_MODE, GLU_FILL);

    nc_setup_lit(W, H);
    draw(n, 0);
    sg_snapshot("surface", W, H);

    nc_setup_lit(W, H);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    draw(n, 0);
    glEndList();
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    glCallList(list);
    sg_snapshot("list", W, H);

    nc_setup_lit(W, H);
    gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, 5.0f);
    draw(n, 0);
    sg_snapshot("tolerance5", W, H);

    nc_setup_lit(W, H);
    gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, 50.0f);
    draw(n, 0);
    sg_snapshot("tolerance50", W, H);

    nc_setup_lit(W, H);
    glEnable(GL_COLOR_MATERIAL);
    draw(n, 1);
    glDisable(GL_COLOR_MATERIAL);
    sg_snapshot("color_map", W, H);

    gluDeleteNurbsRenderer(n);
    sg_destroy_context(&c);
    return 0;
}
