/* eval_state: evaluator state and errors (GL 1.5 §5.1, §6.1.14). glGetMap{f,d,i}v of every map's defaults and of
 * maps defined with strides (glGetMapiv's rounding included), GL_MAX_EVAL_ORDER, the grid queries, glIsEnabled and
 * glGetBooleanv of every map enable and GL_AUTO_NORMAL, glMap/glMapGrid/glEvalMesh/glGetMap errors in Mesa's
 * order (a failing glMap keeps the old map), the commands illegal between glBegin and glEnd,
 * glPushAttrib(GL_EVAL_BIT) and GL_ENABLE_BIT (enables and grids are saved, maps are not), and evaluators in
 * display lists (points copied at compile time, errors raised when the list runs, GL_COMPILE_AND_EXECUTE).
 * softgl-test: max-diff=0 coverage=0 */
#include "common.h"

#define W 64
#define H 64

static const GLenum targets[18] = {
    GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_2,
    GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4, GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4,
    GL_MAP2_COLOR_4, GL_MAP2_INDEX, GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_2,
    GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4, GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4};

static void print_map(const char *label, GLenum t)
{
    GLfloat f[64];
    GLdouble d[4];
    GLint order[2] = {-777, -777}, n, i;
    char l[96];
    for (i = 0; i < 64; i++)
        f[i] = -777.0f;
    glGetMapiv(t, GL_ORDER, order);
    snprintf(l, sizeof l, "%s 0x%04x order", label, (unsigned)t);
    sg_ints("values", l, order, t >= GL_MAP2_COLOR_4 ? 2 : 1);
    glGetMapdv(t, GL_DOMAIN, d);
    snprintf(l, sizeof l, "%s 0x%04x domain", label, (unsigned)t);
    sg_doubles("values", l, d, t >= GL_MAP2_COLOR_4 ? 4 : 2);
    n = order[0] * (t >= GL_MAP2_COLOR_4 ? order[1] : 1) * 4;
    glGetMapfv(t, GL_COEFF, f);
    snprintf(l, sizeof l, "%s 0x%04x coeff", label, (unsigned)t);
    sg_floats("values", l, f, n < 64 ? n : 64);
}

static void enables(const char *label)
{
    GLint v[19];
    GLboolean b;
    int i;
    char l[96];
    for (i = 0; i < 18; i++)
        v[i] = glIsEnabled(targets[i]);
    v[18] = glIsEnabled(GL_AUTO_NORMAL);
    snprintf(l, sizeof l, "%s enabled", label);
    sg_ints("values", l, v, 19);
    glGetBooleanv(GL_MAP2_VERTEX_3, &b);
    snprintf(l, sizeof l, "%s get MAP2_VERTEX_3", label);
    sg_text("values", "%s: %d\n", l, (int)b);
    snprintf(l, sizeof l, "%s grid1", label);
    sg_getf("values", l, GL_MAP1_GRID_DOMAIN, 2);
    snprintf(l, sizeof l, "%s grid2", label);
    sg_getf("values", l, GL_MAP2_GRID_DOMAIN, 4);
    snprintf(l, sizeof l, "%s segments", label);
    sg_geti("values", l, GL_MAP2_GRID_SEGMENTS, 2);
}

int main(int argc, char **argv)
{
    sg_context c;
    int i;
    static GLfloat line[2][3] = {{-0.9f, -0.5f, 0.0f}, {0.9f, 0.5f, 0.0f}};
    static const GLfloat grid4[4][4][3] = {
        {{-0.8f, -0.8f, 0.0f}, {-0.8f, -0.3f, 0.5f}, {-0.8f, 0.3f, -0.5f}, {-0.8f, 0.8f, 0.0f}},
        {{-0.3f, -0.8f, 0.5f}, {-0.3f, -0.3f, 1.0f}, {-0.3f, 0.3f, 0.0f}, {-0.3f, 0.8f, -0.5f}},
        {{0.3f, -0.8f, -0.5f}, {0.3f, -0.3f, 0.0f}, {0.3f, 0.3f, 1.0f}, {0.3f, 0.8f, 0.5f}},
        {{0.8f, -0.8f, 0.0f}, {0.8f, -0.3f, -0.5f}, {0.8f, 0.3f, 0.5f}, {0.8f, 0.8f, 0.0f}}};
    sg_init(argc, argv);
    c = sg_make_context(W, H);

    sg_geti("values", "max eval order", GL_MAX_EVAL_ORDER, 1);
    for (i = 0; i < 18; i++)
        print_map("default", targets[i]);
    enables("default");

    /* Maps with strides, and glGetMapiv's rounding (lroundf, truncated to 32 bits). */
    {
        static const GLdouble pts[] = {2.5, -2.5, 0.5, -0.5, 7.0, 7.0, 1e10, 3e9, -3e9, 1.49999, 7.0, 7.0};
        GLint iv[8];
        glMap1d(GL_MAP1_COLOR_4, -1.5, 2.5, 6, 2, pts);
        print_map("map1d", GL_MAP1_COLOR_4);
        glGetMapiv(GL_MAP1_COLOR_4, GL_COEFF, iv);
        sg_ints("values", "map1d coeff iv", iv, 8);
        glGetMapiv(GL_MAP1_COLOR_4, GL_DOMAIN, iv);
        sg_ints("values", "map1d domain iv", iv, 2);
        glMap2f(GL_MAP2_TEXTURE_COORD_2, 1.0f, 0.0f, 8, 2, -2.0f, 3.0f, 3, 3, &grid4[0][0][0]);
        print_map("map2f", GL_MAP2_TEXTURE_COORD_2);
        glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &grid4[0][0][0]);
        print_map("map2f", GL_MAP2_VERTEX_3);
    }
    sg_err("values", "after valid maps");

    /* Errors, in Mesa's order; the maps keep their values. */
    glMap1f(GL_MAP1_VERTEX_3, 1.0f, 1.0f, 3, 2, &line[0][0]);
    sg_err("values", "map1 u1 == u2");
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 0, &line[0][0]);
    sg_err("values", "map1 order 0");
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 31, &line[0][0]);
    sg_err("values", "map1 order 31");
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 2, NULL);
    sg_err("values", "map1 null points");
    glMap1f(GL_MAP1_GRID_DOMAIN, 0.0f, 1.0f, 3, 2, &line[0][0]);
    sg_err("values", "map1 bad target");
    glMap1f(GL_MAP1_GRID_DOMAIN, 0.0f, 0.0f, 3, 2, &line[0][0]);
    sg_err("values", "map1 bad target and u1 == u2");
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 3, 1, &line[0][0]);
    sg_err("values", "map1 stride < 4");
    glMap1f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 2, &line[0][0]);
    sg_err("values", "map1 of a 2-D target");
    glMap1f(GL_MAP2_VERTEX_4, 0.0f, 1.0f, 3, 2, &line[0][0]);
    sg_err("values", "map1 of a 2-D target, stride < 4");
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 2, 0.5f, 0.5f, 6, 2, &grid4[0][0][0]);
    sg_err("values", "map2 v1 == v2");
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 31, 0.0f, 1.0f, 6, 2, &grid4[0][0][0]);
    sg_err("values", "map2 uorder 31");
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 2, 0.0f, 1.0f, 6, 0, &grid4[0][0][0]);
    sg_err("values", "map2 vorder 0");
    glMap2f(GL_TEXTURE_2D, 0.0f, 1.0f, 3, 2, 0.0f, 1.0f, 6, 2, &grid4[0][0][0]);
    sg_err("values", "map2 bad target");
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 2, 2, 0.0f, 1.0f, 6, 2, &grid4[0][0][0]);
    sg_err("values", "map2 ustride < 3");
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, -3, 2, &grid4[0][0][0]);
    sg_err("values", "map2 vstride < 3");
    glMap2f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 2, &grid4[0][0][0]);
    sg_err("values", "map2 of a 1-D target");
    print_map("after errors", GL_MAP2_VERTEX_3);
    glMapGrid1f(0, 0.0f, 1.0f);
    sg_err("values", "grid1 un 0");
    glMapGrid2f(3, 0.0f, 1.0f, -1, 0.0f, 1.0f);
    sg_err("values", "grid2 vn -1");
    glMapGrid2d(0, 0.0, 1.0, 0, 0.0, 1.0);
    sg_err("values", "grid2 un 0");
    glEvalMesh1(GL_FILL, 0, 1);
    sg_err("values", "mesh1 GL_FILL");
    glEvalMesh2(GL_LINE_STRIP, 0, 1, 0, 1);
    sg_err("values", "mesh2 bad mode");
    glGetMapfv(GL_MAP1_GRID_DOMAIN, GL_COEFF, NULL);
    sg_err("values", "getmap bad target");
    {
        GLfloat f[4];
        glGetMapfv(GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_3, f);
        sg_err("values", "getmap bad query");
    }
    enables("after errors");

    /* Between glBegin and glEnd: glEvalCoord and glEvalPoint are legal, the others are not. */
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);
    glEvalPoint2(0, 0);
    glEnd();
    sg_err("values", "eval inside begin");
    glBegin(GL_POINTS);
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 2, &line[0][0]);
    glEnd();
    sg_err("values", "map1 inside begin");
    glBegin(GL_POINTS);
    glMapGrid1f(4, 0.0f, 1.0f);
    glEnd();
    sg_err("values", "mapgrid inside begin");
    glBegin(GL_POINTS);
    glEvalMesh2(GL_FILL, 0, 1, 0, 1);
    glEnd();
    sg_err("values", "mesh inside begin");
    glBegin(GL_POINTS);
    {
        GLint o[2];
        glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER, o);
    }
    glEnd();
    sg_err("values", "getmap inside begin");

    /* glPushAttrib(GL_EVAL_BIT): enables and grids come back, maps do not. */
    glMapGrid1f(5, 0.0f, 2.0f);
    glMapGrid2f(6, -1.0f, 1.0f, 7, 0.5f, 0.25f);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
    glPushAttrib(GL_EVAL_BIT);
    glDisable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP2_VERTEX_4);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_MAP1_INDEX);
    glMapGrid1f(9, 3.0f, 4.0f);
    glMapGrid2f(2, 0.0f, 1.0f, 3, 0.0f, 1.0f);
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 4.0f, 3, 2, &line[0][0]);
    enables("pushed and changed");
    glPopAttrib();
    enables("popped eval bit");
    print_map("popped eval bit", GL_MAP1_VERTEX_3);
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_AUTO_NORMAL);
    glDisable(GL_MAP2_TEXTURE_COORD_2);
    glMapGrid1f(3, 0.0f, 3.0f);
    glPopAttrib();
    enables("popped enable bit");
    glDisable(GL_MAP2_TEXTURE_COORD_2);

    /* Display lists: glMap's points are copied when the list is compiled. */
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    line[0][0] = -0.9f;
    line[1][0] = 0.9f;
    glNewList(1, GL_COMPILE);
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 2, &line[0][0]);
    glMapGrid1f(8, 0.0f, 1.0f);
    glEnable(GL_MAP1_VERTEX_3);
    glColor3f(1.0f, 0.5f, 0.0f);
    glEvalMesh1(GL_LINE, 0, 8);
    /* The colour outside glBegin: Mesa 22.3 loses a glColor compiled between glBegin and glEnd together with
     * glEvalCoord or glEvalPoint (CONFORMANCE.md). */
    glColor3f(0.0f, 1.0f, 1.0f);
    glBegin(GL_POINTS);
    for (i = 0; i <= 8; i += 2)
        glEvalPoint1(i);
    glEvalCoord1f(-0.1f);
    glEnd();
    glMap1f(GL_MAP1_VERTEX_3, 2.0f, 2.0f, 3, 2, &line[0][0]); /* raised when the list runs */
    glEvalMesh1(GL_FILL, 0, 8);
    glEndList();
    print_map("compiled, not run", GL_MAP1_VERTEX_3);
    line[0][1] = 0.9f; /* changing the array does not change the list */
    glDisable(GL_MAP1_VERTEX_3);
    glCallList(1);
    sg_err("values", "list errors");
    print_map("after list", GL_MAP1_VERTEX_3);
    sg_geti("values", "grid1 segments after list", GL_MAP1_GRID_SEGMENTS, 1);
    glNewList(2, GL_COMPILE_AND_EXECUTE);
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &grid4[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glMapGrid2f(6, 0.0f, 1.0f, 6, 0.0f, 1.0f);
    glColor3f(0.4f, 0.4f, 1.0f);
    glEvalMesh2(GL_LINE, 0, 6, 0, 6);
    glEndList();
    print_map("compile and execute", GL_MAP2_VERTEX_3);
    glTranslatef(0.05f, 0.05f, 0.0f);
    glCallList(2);
    sg_snapshot("lists", W, H);
    sg_err("values", "end");

    sg_destroy_context(&c);
    return 0;
}
