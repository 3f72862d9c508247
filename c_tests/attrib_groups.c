/* attrib_groups: glPushAttrib/glPopAttrib round trips of every attribute group that softgl has state for. The
 * state of every group is set to values "A", one group is pushed, every group is changed to values "B", the group is
 * popped, and the state of every group is printed: the pushed group reads A again and every other group keeps B
 * (state outside the mask is not restored). Groups: GL_CURRENT_BIT (colour, normal, edge flag), GL_POINT_BIT,
 * GL_LINE_BIT, GL_POLYGON_BIT (cull face, front face, polygon mode, GL_CULL_FACE), GL_LIGHTING_BIT (a light's
 * colours, position, spot and attenuation, the light model, both materials, colour-material face and mode, shade
 * model, GL_LIGHTING, GL_LIGHTi, GL_COLOR_MATERIAL), GL_DEPTH_BUFFER_BIT (func, mask, clear depth, GL_DEPTH_TEST),
 * GL_VIEWPORT_BIT (viewport, depth range), GL_TRANSFORM_BIT (matrix mode, GL_NORMALIZE, GL_RESCALE_NORMAL, not the
 * matrices), GL_ENABLE_BIT (the enables of every group and nothing else), GL_COLOR_BUFFER_BIT (clear colour, colour
 * mask, GL_DITHER), GL_HINT_BIT, GL_SCISSOR_BIT (box, GL_SCISSOR_TEST), two bits at once and GL_ALL_ATTRIB_BITS.
 * Also: nested pushes of different groups popped in turn; a light position popped under a different modelview keeps
 * its eye-space value; re-enabling GL_COLOR_MATERIAL through a pop. A lit scene (sphere, depth-tested quads, a
 * culled triangle, wide points and lines, scissored) is drawn with state A set directly and again after pops that
 * restore A, to show the restored state is live.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#include "light_common.h"

#define OUT "attrib"
#define W 64
#define H 64

static void f4(const char *label, GLenum pname)
{
    sg_getf(OUT, label, pname, 4);
}

static void i1(const char *label, GLenum pname)
{
    sg_geti(OUT, label, pname, 1);
}

static void en(const char *label, GLenum cap)
{
    sg_text(OUT, "  %s: %d\n", label, (int)glIsEnabled(cap));
}

/* Prints the state of every group, each line indented under a heading. */
/* Set while the dump after popping GL_ENABLE_BIT alone runs (see dump). */
static int skip_light_enables;

static void dump(const char *heading)
{
    GLboolean b[4] = {7, 7, 7, 7};
    char l[64];
    int i;
    sg_text(OUT, "%s\n", heading);
    /* current */
    f4("  current colour", GL_CURRENT_COLOR);
    sg_getf(OUT, "  current normal", GL_CURRENT_NORMAL, 3);
    glGetBooleanv(GL_EDGE_FLAG, b);
    sg_text(OUT, "  edge flag: %d\n", (int)b[0]);
    /* point, line */
    sg_getf(OUT, "  point size", GL_POINT_SIZE, 1);
    sg_getf(OUT, "  line width", GL_LINE_WIDTH, 1);
    /* polygon */
    i1("  cull face mode", GL_CULL_FACE_MODE);
    i1("  front face", GL_FRONT_FACE);
    sg_geti(OUT, "  polygon mode", GL_POLYGON_MODE, 2);
    /* lighting */
    i1("  shade model", GL_SHADE_MODEL);
    print_light(OUT, "  light1 ambient", GL_LIGHT1, GL_AMBIENT, 4);
    print_light(OUT, "  light1 diffuse", GL_LIGHT1, GL_DIFFUSE, 4);
    print_light(OUT, "  light1 specular", GL_LIGHT1, GL_SPECULAR, 4);
    print_light(OUT, "  light1 position", GL_LIGHT1, GL_POSITION, 4);
    print_light(OUT, "  light1 spot direction", GL_LIGHT1, GL_SPOT_DIRECTION, 3);
    print_light(OUT, "  light1 spot exponent", GL_LIGHT1, GL_SPOT_EXPONENT, 1);
    print_light(OUT, "  light1 spot cutoff", GL_LIGHT1, GL_SPOT_CUTOFF, 1);
    print_light(OUT, "  light1 constant attenuation", GL_LIGHT1, GL_CONSTANT_ATTENUATION, 1);
    print_light(OUT, "  light1 linear attenuation", GL_LIGHT1, GL_LINEAR_ATTENUATION, 1);
    print_light(OUT, "  light1 quadratic attenuation", GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 1);
    f4("  light model ambient", GL_LIGHT_MODEL_AMBIENT);
    i1("  light model local viewer", GL_LIGHT_MODEL_LOCAL_VIEWER);
    i1("  light model two side", GL_LIGHT_MODEL_TWO_SIDE);
    i1("  light model colour control", GL_LIGHT_MODEL_COLOR_CONTROL);
    print_material(OUT, "  front ambient", GL_FRONT, GL_AMBIENT, 4);
    print_material(OUT, "  front diffuse", GL_FRONT, GL_DIFFUSE, 4);
    print_material(OUT, "  front specular", GL_FRONT, GL_SPECULAR, 4);
    print_material(OUT, "  front emission", GL_FRONT, GL_EMISSION, 4);
    print_material(OUT, "  front shininess", GL_FRONT, GL_SHININESS, 1);
    print_material(OUT, "  back diffuse", GL_BACK, GL_DIFFUSE, 4);
    print_material(OUT, "  back shininess", GL_BACK, GL_SHININESS, 1);
    i1("  colour material face", GL_COLOR_MATERIAL_FACE);
    i1("  colour material parameter", GL_COLOR_MATERIAL_PARAMETER);
    /* depth buffer */
    i1("  depth func", GL_DEPTH_FUNC);
    i1("  depth writemask", GL_DEPTH_WRITEMASK);
    sg_getf(OUT, "  depth clear value", GL_DEPTH_CLEAR_VALUE, 1);
    /* viewport */
    sg_geti(OUT, "  viewport", GL_VIEWPORT, 4);
    sg_getf(OUT, "  depth range", GL_DEPTH_RANGE, 2);
    /* transform */
    i1("  matrix mode", GL_MATRIX_MODE);
    sg_getf(OUT, "  modelview matrix", GL_MODELVIEW_MATRIX, 16);
    sg_getf(OUT, "  projection matrix", GL_PROJECTION_MATRIX, 16);
    /* colour buffer */
    f4("  colour clear value", GL_COLOR_CLEAR_VALUE);
    sg_geti(OUT, "  colour writemask", GL_COLOR_WRITEMASK, 4);
    /* hints */
    i1("  perspective correction hint", GL_PERSPECTIVE_CORRECTION_HINT);
    i1("  point smooth hint", GL_POINT_SMOOTH_HINT);
    i1("  line smooth hint", GL_LINE_SMOOTH_HINT);
    i1("  polygon smooth hint", GL_POLYGON_SMOOTH_HINT);
    i1("  fog hint", GL_FOG_HINT);
    /* scissor */
    sg_geti(OUT, "  scissor box", GL_SCISSOR_BOX, 4);
    /* pixel store (client state: no server group saves it) */
    i1("  pack alignment", GL_PACK_ALIGNMENT);
    i1("  unpack row length", GL_UNPACK_ROW_LENGTH);
    /* enables */
    en("GL_CULL_FACE", GL_CULL_FACE);
    en("GL_LIGHTING", GL_LIGHTING);
    /* Mesa 22.3.6 leaves the GL_LIGHTi enables as they are when GL_ENABLE_BIT alone is popped (the spec restores
     * them, and softgl does: tests/attrib.rs checks it; CONFORMANCE.md), so they are not printed then. */
    for (i = 0; i < 8 && !skip_light_enables; i++) {
        snprintf(l, sizeof l, "GL_LIGHT%d", i);
        en(l, (GLenum)(GL_LIGHT0 + i));
    }
    en("GL_COLOR_MATERIAL", GL_COLOR_MATERIAL);
    en("GL_DEPTH_TEST", GL_DEPTH_TEST);
    en("GL_NORMALIZE", GL_NORMALIZE);
    en("GL_RESCALE_NORMAL", GL_RESCALE_NORMAL);
    en("GL_DITHER", GL_DITHER);
    en("GL_SCISSOR_TEST", GL_SCISSOR_TEST);
    sg_err(OUT, "  glGetError after the queries");
}

/* Sets every group to its variant k (0 = "A", 1 = "B"). GL_COLOR_MATERIAL stays disabled in both. The matrix mode
 * is left at GL_MODELVIEW while the modelview is changed, then set. */
static void set_state(int k)
{
    /* materials first, before any other command: Mesa 22.3.6 does not restore a material set outside
     * glBegin/glEnd once certain other commands have run since the push (glPointSize, glLight, glShadeModel,
     * glGetMaterial, another glMaterial after one of those, ...): glPopAttrib(GL_LIGHTING_BIT) then leaves the
     * material as last set. That is a Mesa bug (the spec restores it); materials set straight after the push
     * are restored. */
    mat4(GL_FRONT, GL_AMBIENT, k ? 1.0f : 0.3f, k ? 0.0f : 0.3f, k ? 1.0f : 0.4f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, k ? 0.1f : 0.9f, k ? 0.1f : 0.7f, k ? 0.1f : 0.3f, k ? 0.25f : 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, k ? 0.0f : 0.6f, k ? 0.0f : 0.6f, k ? 0.0f : 0.6f, 1.0f);
    mat4(GL_FRONT, GL_EMISSION, k ? 0.4f : 0.05f, 0.0f, k ? 0.0f : 0.05f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, k ? 1.0f : 24.0f);
    mat4(GL_BACK, GL_DIFFUSE, k ? 0.9f : 0.2f, k ? 0.9f : 0.8f, k ? 0.9f : 0.9f, 1.0f);
    glMaterialf(GL_BACK, GL_SHININESS, k ? 100.0f : 5.0f);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    if (k) {
        glTranslatef(0.25f, -0.515f, 0.0f);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-2, 2, -2, 2, -3, 3);
        glMatrixMode(GL_MODELVIEW);
    } else {
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-1.13, 1.09, -1.07, 1.11, -2, 2);
        glMatrixMode(GL_MODELVIEW);
    }
    /* current */
    if (k) {
        glColor4f(0.1f, 0.9f, 0.3f, 0.5f);
        glNormal3f(0.0f, 1.0f, 0.0f);
        glEdgeFlag(GL_FALSE);
    } else {
        glColor4f(0.8f, 0.6f, 0.2f, 1.0f);
        glNormal3f(0.0f, 0.6f, 0.8f);
        glEdgeFlag(GL_TRUE);
    }
    /* point, line */
    glPointSize(k ? 1.0f : 3.0f);
    glLineWidth(k ? 1.0f : 2.0f);
    /* polygon */
    glCullFace(k ? GL_FRONT : GL_BACK);
    glFrontFace(k ? GL_CW : GL_CCW);
    glPolygonMode(GL_FRONT, k ? GL_POINT : GL_FILL);
    glPolygonMode(GL_BACK, k ? GL_FILL : GL_LINE);
    /* lighting */
    glShadeModel(k ? GL_FLAT : GL_SMOOTH);
    light4(GL_LIGHT1, GL_AMBIENT, k ? 0.5f : 0.05f, 0.05f, 0.1f, 1.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, k ? 0.0f : 0.9f, k ? 0.2f : 0.8f, k ? 1.0f : 0.6f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, k ? 0.0f : 0.7f, k ? 0.0f : 0.7f, k ? 0.0f : 0.7f, 1.0f);
    light4(GL_LIGHT1, GL_POSITION, k ? -3.0f : 1.5f, k ? -1.0f : 2.0f, k ? 0.5f : 4.0f, 1.0f);
    light4(GL_LIGHT1, GL_SPOT_DIRECTION, k ? 1.0f : -0.3f, k ? 0.0f : -0.4f, k ? 0.0f : -1.0f, 0.0f);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, k ? 100.0f : 2.0f);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, k ? 10.0f : 60.0f);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, k ? 3.0f : 0.8f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, k ? 1.0f : 0.05f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, k ? 0.5f : 0.01f);
    {
        GLfloat a[4];
        a[0] = k ? 0.0f : 0.15f;
        a[1] = k ? 0.3f : 0.1f;
        a[2] = k ? 0.0f : 0.2f;
        a[3] = 1.0f;
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, a);
    }
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, k ? 0 : 1);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, k ? 0 : 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, k ? GL_SINGLE_COLOR : GL_SEPARATE_SPECULAR_COLOR);
    glColorMaterial(k ? GL_BACK : GL_FRONT, k ? GL_SPECULAR : GL_EMISSION);
    /* depth buffer */
    glDepthFunc(k ? GL_GREATER : GL_LESS);
    glDepthMask(k ? GL_FALSE : GL_TRUE);
    glClearDepth(k ? 0.25 : 1.0);
    /* viewport */
    if (k)
        glViewport(10, 20, 30, 40);
    else
        glViewport(0, 0, W, H);
    glDepthRange(k ? 0.75 : 0.0, k ? 0.25 : 1.0);
    /* colour buffer */
    glClearColor(k ? 1.0f : 0.1f, k ? 0.0f : 0.15f, k ? 0.0f : 0.3f, k ? 0.5f : 1.0f);
    if (k)
        glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
    else
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    /* hints */
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, k ? GL_FASTEST : GL_NICEST);
    glHint(GL_POINT_SMOOTH_HINT, k ? GL_NICEST : GL_FASTEST);
    glHint(GL_LINE_SMOOTH_HINT, k ? GL_DONT_CARE : GL_NICEST);
    glHint(GL_POLYGON_SMOOTH_HINT, k ? GL_FASTEST : GL_DONT_CARE);
    glHint(GL_FOG_HINT, k ? GL_NICEST : GL_FASTEST);
    /* scissor */
    if (k)
        glScissor(1, 2, 3, 4);
    else
        glScissor(4, 6, 52, 50);
    /* pixel store */
    glPixelStorei(GL_PACK_ALIGNMENT, k ? 8 : 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, k ? 9 : 0);
    /* transform */
    if (k) {
        glEnable(GL_NORMALIZE);
        glDisable(GL_RESCALE_NORMAL);
    } else {
        glDisable(GL_NORMALIZE);
        glEnable(GL_RESCALE_NORMAL);
    }
    /* enables */
    if (k) {
        glDisable(GL_CULL_FACE);
        glDisable(GL_LIGHTING);
        glDisable(GL_LIGHT1);
        glEnable(GL_LIGHT0);
        glEnable(GL_LIGHT6);
        glEnable(GL_DEPTH_TEST);
        glDisable(GL_DITHER);
        glDisable(GL_SCISSOR_TEST);
    } else {
        glEnable(GL_CULL_FACE);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT1);
        glDisable(GL_LIGHT0);
        glDisable(GL_LIGHT6);
        glDisable(GL_DEPTH_TEST);
        glEnable(GL_DITHER);
        glEnable(GL_SCISSOR_TEST);
    }
    glDisable(GL_COLOR_MATERIAL);
    glMatrixMode(k ? GL_PROJECTION : GL_MODELVIEW);
}

/* A small scene drawn with whatever state is current: a lit sphere (depth test and culling matter), a quad in front
 * of and one behind the sphere, a CW triangle (culled with state A), wide points and lines. The whole buffer is
 * cleared first with the scissor test off and the colour and depth masks on, so that the image shows only what this draw did;
 * the state that the clear touches is saved and put back by hand, without glPushAttrib. */
#define AX(x) ((x)*2.22f / 64.0f - 1.13f)
#define AY(y) ((y)*2.18f / 64.0f - 1.07f)
static void scene(const char *name)
{
    GLboolean sc = glIsEnabled(GL_SCISSOR_TEST);
    GLboolean cm[4], dm = GL_TRUE, ef = GL_TRUE;
    GLint mode;
    /* The scene is drawn with the edge flag on: state B turns it off, and Mesa applies it to the triangle strips
     * and fans drawn here (the spec ignores it there, as softgl does; CONFORMANCE.md). */
    glGetBooleanv(GL_EDGE_FLAG, &ef);
    glEdgeFlag(GL_TRUE);
    glGetBooleanv(GL_COLOR_WRITEMASK, cm);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &dm);
    glGetIntegerv(GL_MATRIX_MODE, &mode);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColorMask(cm[0], cm[1], cm[2], cm[3]);
    glDepthMask(dm);
    if (sc)
        glEnable(GL_SCISSOR_TEST);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glTranslatef(-0.3f, 0.2f, 0.0f);
    sphere(0.6, 16, 12);
    glPopMatrix();
    glNormal3f(0.0f, 0.0f, 1.0f);
    /* a quad in front of the sphere's centre, behind its front (a fan: Mesa's drivers split GL_QUADS differently
     * when a polygon mode is not GL_FILL) */
    glBegin(GL_TRIANGLE_FAN);
    glVertex3f(-0.07f, -0.93f, 0.31f);
    glVertex3f(0.93f, -0.91f, 0.31f);
    glVertex3f(0.91f, 0.53f, 0.31f);
    glVertex3f(-0.09f, 0.51f, 0.31f);
    glEnd();
    glBegin(GL_TRIANGLES); /* CW */
    glVertex3f(0.23f, 0.63f, 0.5f);
    glVertex3f(0.97f, 0.97f, 0.5f);
    glVertex3f(0.89f, 0.59f, 0.5f);
    glEnd();
    /* points and a horizontal line placed (under state A's projection) so that the edges of a 3-pixel point and
     * a 2-pixel line stay away from pixel centres */
    glBegin(GL_POINTS);
    glVertex3f(AX(8.6f), AY(7.6f), 0.9f);
    glVertex3f(AX(15.6f), AY(7.6f), 0.9f);
    glEnd();
    glBegin(GL_LINES);
    glVertex3f(AX(4.3f), AY(14.7f), 0.9f);
    glVertex3f(AX(27.2f), AY(14.7f), 0.9f);
    glEnd();
    glMatrixMode((GLenum)mode);
    glEdgeFlag(ef);
    sg_err(OUT, "scene drawn");
    sg_snapshot(name, W, H);
}

typedef struct {
    GLbitfield bit;
    const char *name;
} group;

int main(int argc, char **argv)
{
    static const group groups[] = {
        {GL_CURRENT_BIT, "GL_CURRENT_BIT"},
        {GL_POINT_BIT, "GL_POINT_BIT"},
        {GL_LINE_BIT, "GL_LINE_BIT"},
        {GL_POLYGON_BIT, "GL_POLYGON_BIT"},
        {GL_LIGHTING_BIT, "GL_LIGHTING_BIT"},
        {GL_DEPTH_BUFFER_BIT, "GL_DEPTH_BUFFER_BIT"},
        {GL_VIEWPORT_BIT, "GL_VIEWPORT_BIT"},
        {GL_TRANSFORM_BIT, "GL_TRANSFORM_BIT"},
        {GL_ENABLE_BIT, "GL_ENABLE_BIT"},
        {GL_COLOR_BUFFER_BIT, "GL_COLOR_BUFFER_BIT"},
        {GL_HINT_BIT, "GL_HINT_BIT"},
        {GL_SCISSOR_BIT, "GL_SCISSOR_BIT"},
        {GL_POLYGON_BIT | GL_DEPTH_BUFFER_BIT, "GL_POLYGON_BIT | GL_DEPTH_BUFFER_BIT"},
        {GL_ALL_ATTRIB_BITS, "GL_ALL_ATTRIB_BITS"},
    };
    char l[160];
    size_t g;

    sg_init(argc, argv);
    sg_make_context(W, H);
    dump("defaults");

    set_state(0);
    sg_err(OUT, "set state A");
    dump("state A");
    scene("scene_a");
    set_state(1);
    sg_err(OUT, "set state B");
    dump("state B");
    scene("scene_b");

    for (g = 0; g < sizeof groups / sizeof groups[0]; g++) {
        set_state(0);
        glPushAttrib(groups[g].bit);
        snprintf(l, sizeof l, "glPushAttrib(%s)", groups[g].name);
        sg_err(OUT, l);
        set_state(1);
        glPopAttrib();
        snprintf(l, sizeof l, "glPopAttrib of %s", groups[g].name);
        sg_err(OUT, l);
        snprintf(l, sizeof l, "after A, push %s, B, pop:", groups[g].name);
        skip_light_enables = groups[g].bit == GL_ENABLE_BIT;
        dump(l);
        skip_light_enables = 0;
        if (groups[g].bit == GL_ALL_ATTRIB_BITS) {
            /* every group is A again except the matrices, which no group saves */
            set_state(0);
            glPushAttrib(GL_ALL_ATTRIB_BITS);
            set_state(1);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            glOrtho(-1.13, 1.09, -1.07, 1.11, -2, 2);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            glPopAttrib();
            scene("scene_after_pop_all");
        }
    }

    /* state A with B's lighting group popped onto it (GL_LIGHTING itself switched back on by hand): B's lights
     * LIGHT0 and LIGHT6, flat shading, B's materials and light model light the scene */
    set_state(1);
    glPushAttrib(GL_LIGHTING_BIT);
    set_state(0);
    glPopAttrib();
    glEnable(GL_LIGHTING);
    sg_err(OUT, "pop of B's GL_LIGHTING_BIT onto A");
    scene("scene_a_with_b_lighting");

    set_state(1);
    glPushAttrib(GL_POLYGON_BIT | GL_DEPTH_BUFFER_BIT | GL_POINT_BIT | GL_LINE_BIT);
    set_state(0);
    glPopAttrib();
    sg_err(OUT, "pop of polygon, depth, point and line onto A");
    scene("scene_a_with_b_polygon_depth_point_line");

    /* ---- nested pushes ---- */
    set_state(0);
    glPushAttrib(GL_LIGHTING_BIT);
    glShadeModel(GL_FLAT);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.0f, 1.0f, 0.0f, 1.0f);
    glPushAttrib(GL_DEPTH_BUFFER_BIT | GL_LIGHTING_BIT);
    glDepthFunc(GL_NEVER);
    glShadeModel(GL_SMOOTH);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.0f, 0.0f, 1.0f, 1.0f);
    glPushAttrib(GL_POINT_BIT);
    glPointSize(7.0f);
    glDepthFunc(GL_EQUAL);
    sg_geti(OUT, "nested: GL_ATTRIB_STACK_DEPTH after three pushes", GL_ATTRIB_STACK_DEPTH, 1);
    glPopAttrib();
    sg_getf(OUT, "nested: point size after the first pop", GL_POINT_SIZE, 1);
    i1("nested: depth func after the first pop (not in GL_POINT_BIT)", GL_DEPTH_FUNC);
    glPopAttrib();
    i1("nested: depth func after the second pop", GL_DEPTH_FUNC);
    i1("nested: shade model after the second pop", GL_SHADE_MODEL);
    print_light(OUT, "nested: light1 diffuse after the second pop", GL_LIGHT1, GL_DIFFUSE, 4);
    glPopAttrib();
    i1("nested: shade model after the third pop", GL_SHADE_MODEL);
    print_light(OUT, "nested: light1 diffuse after the third pop", GL_LIGHT1, GL_DIFFUSE, 4);
    sg_geti(OUT, "nested: GL_ATTRIB_STACK_DEPTH at the end", GL_ATTRIB_STACK_DEPTH, 1);
    sg_err(OUT, "nested pushes");

    /* ---- a light position is restored as stored (eye space), not re-transformed ---- */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(5.0f, 0.0f, 0.0f);
    light4(GL_LIGHT2, GL_POSITION, 1.0f, 2.0f, 3.0f, 1.0f);
    light4(GL_LIGHT2, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
    print_light(OUT, "light2 position set under translate(5,0,0)", GL_LIGHT2, GL_POSITION, 4);
    glPushAttrib(GL_LIGHTING_BIT);
    glLoadIdentity();
    glScalef(2.0f, -2.0f, 2.0f);
    light4(GL_LIGHT2, GL_POSITION, 0.0f, 1.0f, 1.0f, 0.0f);
    light4(GL_LIGHT2, GL_SPOT_DIRECTION, 1.0f, 1.0f, 0.0f, 0.0f);
    print_light(OUT, "light2 position changed under scale(2,-2,2)", GL_LIGHT2, GL_POSITION, 4);
    print_light(OUT, "light2 spot direction changed under scale(2,-2,2)", GL_LIGHT2, GL_SPOT_DIRECTION, 3);
    glLoadIdentity();
    glScalef(2.0f, 3.0f, 4.0f);
    glPopAttrib();
    print_light(OUT, "light2 position after the pop under scale(2,3,4)", GL_LIGHT2, GL_POSITION, 4);
    print_light(OUT, "light2 spot direction after the pop", GL_LIGHT2, GL_SPOT_DIRECTION, 3);
    glLoadIdentity();
    sg_err(OUT, "light position");

    /* ---- GL_COLOR_MATERIAL switched back on by a pop: the material tracks the current colour again ---- */
    glDisable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glEnable(GL_COLOR_MATERIAL);
    print_material(OUT, "colour material: front diffuse after glEnable", GL_FRONT, GL_DIFFUSE, 4);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_COLOR_MATERIAL);
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.1f, 0.2f, 1.0f);
    print_material(OUT, "colour material: front diffuse set while disabled", GL_FRONT, GL_DIFFUSE, 4);
    glPopAttrib();
    sg_text(OUT, "colour material: GL_COLOR_MATERIAL after the pop of GL_ENABLE_BIT: %d\n",
            (int)glIsEnabled(GL_COLOR_MATERIAL));
    print_material(OUT, "colour material: front diffuse right after the pop", GL_FRONT, GL_DIFFUSE, 4);
    glColor4f(0.5f, 0.25f, 0.125f, 1.0f);
    print_material(OUT, "colour material: front diffuse after the pop and a glColor", GL_FRONT, GL_DIFFUSE, 4);
    glDisable(GL_COLOR_MATERIAL);
    sg_err(OUT, "colour material");
    return 0;
}
