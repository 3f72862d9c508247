/* eval_curves: one-dimensional evaluators (GL 1.5 §5.1). The OpenGL Programming Guide's bezcurve.c (a cubic
 * GL_MAP1_VERTEX_3 curve drawn by a glEvalCoord1f loop in a line strip, with its control points), glMapGrid1 and
 * glEvalMesh1 in GL_LINE and GL_POINT with a colour map (over the grid's whole range, a partial range and a
 * reversed grid domain), glEvalPoint1, the double forms (glMap1d with a stride that skips values,
 * glEvalCoord1d/fv/dv), a rational GL_MAP1_VERTEX_4 quarter circle taking precedence over a VERTEX_3 map, a lit
 * curve with the current normal and with a GL_MAP1_NORMAL map, order 1 and a high-order (20) curve, and the current colour, normal and texture
 * coordinates printed after evaluation (evaluated values do not change them).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 96
#define H 96

static const GLfloat ctrl[4][3] = {{-4.0f, -4.0f, 0.0f}, {-2.0f, 4.0f, 0.0f}, {2.0f, -4.0f, 0.0f}, {4.0f, 4.0f, 0.0f}};

static void setup(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-5.0, 5.0, -5.0, 5.0, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* The current colour, normal (when `normal`) and texture coordinates. */
static void current(const char *label, int normal)
{
    char l[64];
    snprintf(l, sizeof l, "%s color", label);
    sg_getf("values", l, GL_CURRENT_COLOR, 4);
    snprintf(l, sizeof l, "%s normal", label);
    if (normal)
        sg_getf("values", l, GL_CURRENT_NORMAL, 3);
    snprintf(l, sizeof l, "%s texcoord", label);
    sg_getf("values", l, GL_CURRENT_TEXTURE_COORDS, 4);
}

int main(int argc, char **argv)
{
    sg_context c;
    int i;
    sg_init(argc, argv);
    c = sg_make_context(W, H);

    /* bezcurve.c */
    setup();
    glShadeModel(GL_FLAT);
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &ctrl[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 30; i++)
        glEvalCoord1f((GLfloat)i / 30.0f);
    glEnd();
    glPointSize(5.0f);
    glColor3f(1.0f, 1.0f, 0.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 4; i++)
        glVertex3fv(&ctrl[i][0]);
    glEnd();
    sg_snapshot("bezcurve", W, H);

    /* glEvalMesh1 with a quadratic colour map, smooth. */
    setup();
    glShadeModel(GL_SMOOTH);
    {
        static const GLfloat colors[3][4] = {{1.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 1.0f, 0.2f, 1.0f}, {0.1f, 0.3f, 1.0f, 1.0f}};
        glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 3, &colors[0][0]);
    }
    glEnable(GL_MAP1_COLOR_4);
    glColor3f(0.5f, 0.5f, 0.5f);
    glTexCoord2f(0.25f, 0.75f);
    glNormal3f(0.0f, 1.0f, 0.0f);
    glMapGrid1f(40, 0.0f, 1.0f);
    glEvalMesh1(GL_LINE, 0, 40);
    current("after mesh1 line", 1);
    glTranslatef(0.0f, 0.7f, 0.0f);
    glMapGrid1f(20, 1.0f, 0.0f); /* reversed domain */
    glPointSize(3.0f);
    glEvalMesh1(GL_POINT, 0, 20);
    sg_getf("values", "grid1 domain", GL_MAP1_GRID_DOMAIN, 2);
    sg_geti("values", "grid1 segments", GL_MAP1_GRID_SEGMENTS, 1);
    glTranslatef(0.0f, -1.6f, 0.0f);
    glMapGrid1f(30, 0.0f, 1.0f);
    glEvalMesh1(GL_LINE, 6, 21); /* part of the grid */
    glTranslatef(0.0f, -0.6f, 0.0f);
    glPointSize(1.0f);
    glBegin(GL_POINTS);
    for (i = -3; i <= 33; i += 2)
        glEvalPoint1(i); /* also beyond the grid's ends */
    glEnd();
    sg_snapshot("mesh1", W, H);
    glDisable(GL_MAP1_COLOR_4);

    /* Double forms: a map read with a stride of 5 (two values skipped), glEvalCoord1d/fv/dv. */
    setup();
    {
        static const GLdouble pts[] = {-4.5, 0.0, 0.0, 99.0, 99.0, -1.0, 4.5, 0.0, 99.0, 99.0,
                                       1.5, -4.5, 0.0, 99.0, 99.0, 4.5, 3.0, 0.0};
        GLdouble u;
        GLfloat uf;
        glMap1d(GL_MAP1_VERTEX_3, -1.0, 3.0, 5, 4, pts);
        glColor3f(0.2f, 1.0f, 0.6f);
        glBegin(GL_LINE_STRIP);
        for (i = 0; i <= 24; i++) {
            u = -1.0 + 4.0 * i / 24.0;
            uf = (GLfloat)u;
            if (i % 3 == 0)
                glEvalCoord1d(u);
            else if (i % 3 == 1)
                glEvalCoord1fv(&uf);
            else
                glEvalCoord1dv(&u);
        }
        glEnd();
    }
    /* A rational quarter circle (VERTEX_4 over VERTEX_3, both enabled), radius 4. */
    {
        const GLfloat s = 0.70710678f;
        const GLfloat q[3][4] = {{4.0f, 0.0f, 0.0f, 1.0f}, {4.0f * s, 4.0f * s, 0.0f, s}, {0.0f, 4.0f, 0.0f, 1.0f}};
        glMap1f(GL_MAP1_VERTEX_4, 0.0f, 1.0f, 4, 3, &q[0][0]);
        glEnable(GL_MAP1_VERTEX_4);
        glColor3f(1.0f, 0.5f, 0.0f);
        glMapGrid1f(16, 0.0f, 1.0f);
        glEvalMesh1(GL_LINE, 0, 16);
        glPointSize(3.0f);
        glColor3f(1.0f, 1.0f, 1.0f);
        glEvalMesh1(GL_POINT, 0, 16);
        glDisable(GL_MAP1_VERTEX_4);
    }
    sg_snapshot("double_rational", W, H);

    /* A lit curve: normals from a GL_MAP1_NORMAL map, then the current normal when the map is off. */
    setup();
    {
        static const GLfloat n[3][3] = {{-1.0f, 0.0f, 0.3f}, {0.0f, 0.0f, 1.0f}, {1.0f, 0.2f, 0.3f}};
        static const GLfloat pos[4] = {0.3f, 0.5f, 1.0f, 0.0f};
        glMap1f(GL_MAP1_NORMAL, 0.0f, 1.0f, 3, 3, &n[0][0]);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_NORMALIZE);
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        glLineWidth(3.0f);
        glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &ctrl[0][0]);
        glMapGrid1f(50, 0.0f, 1.0f);
        glEvalMesh1(GL_LINE, 0, 50); /* the current normal */
        /* The normal map stays enabled from here on: Mesa 22.3 corrupts the current normal in the first
         * evaluation after a normal map is disabled (CONFORMANCE.md; tests/eval.rs checks softgl there). */
        glEnable(GL_MAP1_NORMAL);
        glTranslatef(0.0f, 0.8f, 0.0f);
        glEvalMesh1(GL_LINE, 0, 50);
        current("after lit mesh1", 1);
        glDisable(GL_LIGHTING);
        glLineWidth(1.0f);
    }
    sg_snapshot("lit_normal_map", W, H);

    /* Order 1 (a constant: every vertex at the one point) and order 20 with a texture-coordinate map enabled. */
    setup();
    {
        static const GLfloat one[3] = {2.0f, 2.0f, 0.0f};
        GLfloat hi[20][3];
        static const GLfloat tex[2][2] = {{0.0f, 0.0f}, {1.0f, 0.5f}};
        for (i = 0; i < 20; i++) {
            hi[i][0] = -4.5f + 9.0f * (GLfloat)i / 19.0f;
            hi[i][1] = (i % 2 ? 4.0f : -4.0f) * (GLfloat)(i % 5) / 4.0f;
            hi[i][2] = 0.0f;
        }
        glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 1, one);
        glPointSize(4.0f);
        glColor3f(0.0f, 1.0f, 1.0f);
        glMapGrid1f(5, 0.0f, 1.0f);
        glEvalMesh1(GL_POINT, 0, 5);
        glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 20, &hi[0][0]);
        glMap1f(GL_MAP1_TEXTURE_COORD_2, 0.0f, 1.0f, 2, 2, &tex[0][0]);
        glEnable(GL_MAP1_TEXTURE_COORD_2);
        glColor3f(1.0f, 0.0f, 1.0f);
        glMapGrid1f(80, 0.0f, 1.0f);
        glEvalMesh1(GL_LINE, 0, 80);
        /* Not the normal: Mesa 22.3 leaves the current colour's value in it here (CONFORMANCE.md). */
        current("after order 20", 0);
    }
    sg_snapshot("orders", W, H);

    /* No vertex map enabled: glEvalCoord1 and glEvalMesh1 draw nothing. */
    setup();
    glDisable(GL_MAP1_VERTEX_3);
    glDisable(GL_MAP1_VERTEX_4);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);
    glEnd();
    glEvalMesh1(GL_POINT, 0, 80);
    sg_err("values", "after disabled maps");
    sg_snapshot("disabled", W, H);

    sg_destroy_context(&c);
    return 0;
}
