/* nurbs_color_restore: what a NURBS surface leaves behind. A surface with a GL_MAP2_COLOR_4 map is drawn lit
 * under GL_COLOR_MATERIAL (GL_AMBIENT_AND_DIFFUSE) with GL_AUTO_NORMAL, then GL_COLOR_MATERIAL is disabled and a
 * second, plain lit surface is drawn beside it; a third frame does the same with GL_AUTO_NORMAL off and a normal
 * map. GLU draws through GL's evaluators, whose evaluated colours and normals do not update the current ones (GL
 * 2.1 §5.1), so the current colour, the current normal and the tracked material are the program's afterwards
 * (written to state.txt) and the second surface is lit with the material the program gave.
 *
 * Mesa 22.3's evaluators do not always honour that: vbo_exec_EvalCoord2f saves and restores the current vertex
 * around each evaluation, but when the attributes set since the vbo last reset its vertex layout are not the
 * evaluated ones (e.g. glMaterialfv calls straight before the surface), the restore writes those attributes' floats
 * into the evaluated ones (measured: the current colour becomes the last glMaterialfv(GL_DIFFUSE) value, and the
 * tracked material with it, so the next surfaces are darker than the spec's). softgl follows the spec; this program
 * sets glColor and glNormal after a glBegin/glEnd, in the order Mesa lays the evaluated attributes out (the maps'
 * normal, colour, texture coordinates, then the automatic normal), where Mesa behaves as the spec says; the
 * current normal after the plain surface with automatic normals is not written (Mesa's is the colour's floats
 * there). See CONFORMANCE.md, "GLU's NURBS".
 *
 * The surfaces' facets are softgl's, not GLU's (as nurbs_surface.c's images), so the images differ along the
 * facets and most at the surfaces' far silhouettes (row 48), where the two tessellations cut the edge differently
 * against the black background. Measured (max channel difference, share of pixels over 1 LSB, pixels covered by
 * one side only, PSNR): auto_normal 168, 3.91 %, 12, 34.9 dB; normal_map 54, 3.29 %, 12, 37.4 dB; the sums of
 * each surface's red channel agree within 0.15 % (the lighting is the same; with Mesa's stale colour it is not).
 * softgl-test: max-diff=170 coverage=16 psnr=34 */
#include "nurbs_common.h"

#define W 200
#define H 120

static GLfloat col[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}}, {{0, 0, 1, 1}, {1, 1, 0, 1}}};
static GLfloat nrm[2][2][3] = {{{-0.5f, -0.5f, 1}, {-0.5f, 0.5f, 1}}, {{0.5f, -0.5f, 1}, {0.5f, 0.5f, 1}}};
static GLfloat ck[4] = {0, 0, 1, 1};

static void dump(const char *label, int normal)
{
    GLfloat v[4];
    sg_text("state", "%s\n", label);
    glGetFloatv(GL_CURRENT_COLOR, v);
    sg_floats("state", "  current colour", v, 4);
    glGetFloatv(GL_CURRENT_NORMAL, v);
    if (normal)
        sg_floats("state", "  current normal", v, 3);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, v);
    sg_floats("state", "  ambient", v, 4);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    sg_floats("state", "  diffuse", v, 4);
}

static void surface(GLUnurbs *n, int color, int normals)
{
    gluBeginSurface(n);
    gluNurbsSurface(n, 8, nc_knots, 8, nc_knots, 4 * 3, 3, &nc_ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    if (color)
        gluNurbsSurface(n, 4, ck, 4, ck, 2 * 4, 4, &col[0][0][0], 2, 2, GL_MAP2_COLOR_4);
    if (normals)
        gluNurbsSurface(n, 4, ck, 4, ck, 2 * 3, 3, &nrm[0][0][0], 2, 2, GL_MAP2_NORMAL);
    gluEndSurface(n);
}

static void frame(GLUnurbs *n, int auto_normal, const char *name)
{
    GLfloat ambient[] = {0.3f, 0.3f, 0.3f, 1.0f};
    nc_setup_lit(W, H);
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    if (!auto_normal)
        glDisable(GL_AUTO_NORMAL);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLdouble)W / (GLdouble)H, 3.0, 8.0);
    glMatrixMode(GL_MODELVIEW);
    /* A primitive first, then the current values: Mesa's evaluators restore these correctly. */
    glBegin(GL_POINTS);
    glVertex3f(100.0f, 100.0f, 100.0f);
    glEnd();
    if (auto_normal) {
        glColor4f(0.9f, 0.6f, 0.3f, 1.0f);
        glNormal3f(0.0f, 0.6f, 0.8f);
    } else {
        glNormal3f(0.0f, 0.6f, 0.8f);
        glColor4f(0.9f, 0.6f, 0.3f, 1.0f);
    }
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glPushMatrix();
    glTranslatef(-3.6f, 0.0f, 0.0f);
    surface(n, 1, !auto_normal);
    glPopMatrix();
    glDisable(GL_COLOR_MATERIAL);
    sg_text("state", "%s\n", name);
    dump("  after the colour-mapped surface", 1);
    glPushMatrix();
    glTranslatef(3.6f, 0.0f, 0.0f);
    surface(n, 0, !auto_normal);
    glPopMatrix();
    dump("  after the plain surface", !auto_normal);
    sg_snapshot(name, W, H);
}

int main(int argc, char **argv)
{
    sg_context c;
    GLUnurbs *n;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    nc_init_surface();
    n = gluNewNurbsRenderer();
    gluNurbsCallback(n, GLU_NURBS_ERROR, (_GLUfuncptr)nc_error);
    gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, 25.0f);
    frame(n, 1, "auto_normal");
    frame(n, 0, "normal_map");
    gluDeleteNurbsRenderer(n);
    sg_destroy_context(&c);
    return 0;
}
