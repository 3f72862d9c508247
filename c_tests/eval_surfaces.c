/* eval_surfaces: two-dimensional evaluators (GL 1.5 §5.1). The OpenGL Programming Guide's bezsurf.c (a 4x4
 * GL_MAP2_VERTEX_3 patch drawn as a grid of glEvalCoord2f line strips), glMapGrid2 and glEvalMesh2 in GL_LINE,
 * GL_POINT and GL_FILL (smooth, with a GL_MAP2_COLOR_4 map), partial and reversed grids, glEvalPoint2, the double
 * forms with strides that skip values, glEvalMesh2 before any glMapGrid2 (Mesa's grid steps are 0 then), orders
 * 1 x N, N x 1, 2 x 2, 3 x 5 and 7 x 2, a rational GL_MAP2_VERTEX_4 patch, polygon modes and culling of the
 * evaluated strips, and a depth-tested patch under a perspective projection.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 96
#define H 96

static GLfloat ctrl[4][4][3];

static void make_ctrl(void)
{
    int i, j;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            ctrl[i][j][0] = 2.0f * ((GLfloat)i - 1.5f);
            ctrl[i][j][1] = 2.0f * ((GLfloat)j - 1.5f);
            ctrl[i][j][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 7.0f : -3.0f;
        }
}

static void setup(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4.0, 4.0, -4.0, 4.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    sg_context c;
    int i, j;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    make_ctrl();

    /* bezsurf.c */
    setup();
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &ctrl[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glPushMatrix();
    glRotatef(85.0f, 1.0f, 1.0f, 1.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    for (j = 0; j <= 8; j++) {
        glBegin(GL_LINE_STRIP);
        for (i = 0; i <= 30; i++)
            glEvalCoord2f((GLfloat)i / 30.0f, (GLfloat)j / 8.0f);
        glEnd();
        glBegin(GL_LINE_STRIP);
        for (i = 0; i <= 30; i++)
            glEvalCoord2f((GLfloat)j / 8.0f, (GLfloat)i / 30.0f);
        glEnd();
    }
    glPopMatrix();
    sg_snapshot("bezsurf", W, H);

    /* glEvalMesh2 GL_LINE and GL_POINT with a colour map. */
    {
        static const GLfloat col[2][2][4] = {{{1.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 1.0f, 0.0f, 1.0f}},
                                             {{0.0f, 0.0f, 1.0f, 1.0f}, {1.0f, 1.0f, 0.0f, 1.0f}}};
        glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 8, 2, 0.0f, 1.0f, 4, 2, &col[0][0][0]);
    }
    glEnable(GL_MAP2_COLOR_4);
    setup();
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glMapGrid2f(10, 0.0f, 1.0f, 6, 0.0f, 1.0f);
    glEvalMesh2(GL_LINE, 0, 10, 0, 6);
    sg_snapshot("mesh2_line", W, H);
    setup();
    glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);
    glPointSize(2.0f);
    glMapGrid2f(12, 1.0f, 0.0f, 9, 0.0f, 1.0f); /* reversed along u */
    glEvalMesh2(GL_POINT, 0, 12, 0, 9);
    glPointSize(1.0f);
    sg_snapshot("mesh2_point", W, H);

    /* GL_FILL, smooth, over the whole grid and over part of a finer one; glEvalPoint2 points on top. */
    setup();
    glShadeModel(GL_SMOOTH);
    glRotatef(40.0f, 1.0f, 0.2f, 0.0f);
    glMapGrid2f(8, 0.0f, 1.0f, 8, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 8, 0, 8);
    sg_snapshot("mesh2_fill", W, H);
    setup();
    glMapGrid2f(20, 0.0f, 1.0f, 16, 1.0f, 0.0f);
    glEvalMesh2(GL_FILL, 3, 15, 2, 12);
    glDisable(GL_MAP2_COLOR_4);
    glColor3f(1.0f, 1.0f, 1.0f);
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (j = -2; j <= 18; j += 4)
        for (i = -2; i <= 22; i += 4)
            glEvalPoint2(i, j);
    glEnd();
    glPointSize(1.0f);
    sg_snapshot("mesh2_partial", W, H);

    /* Polygon modes and culling apply to the evaluated strips. */
    setup();
    glEnable(GL_MAP2_COLOR_4);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    glRotatef(150.0f, 1.0f, 0.0f, 0.0f);
    glMapGrid2f(6, 0.0f, 1.0f, 6, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 6, 0, 6);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_CULL_FACE);
    glTranslatef(0.5f, 0.5f, 0.0f);
    glScalef(0.4f, 0.4f, 0.4f);
    glEvalMesh2(GL_FILL, 0, 6, 0, 6);
    glDisable(GL_CULL_FACE);
    sg_snapshot("modes_cull", W, H);

    /* Double forms with strides that skip values; glEvalCoord2d/fv/dv; a mesh before any glMapGrid2 in a fresh
     * context draws every vertex at (u1, v1) (Mesa's grid steps are 0). */
    setup();
    {
        GLdouble pts[3][2][5];
        GLdouble uv[2];
        GLfloat uvf[2];
        for (i = 0; i < 3; i++)
            for (j = 0; j < 2; j++) {
                pts[i][j][0] = -3.5 + 3.5 * i;
                pts[i][j][1] = -3.0 + 6.0 * j + (i == 1 ? 1.5 : 0.0);
                pts[i][j][2] = 0.0;
                pts[i][j][3] = 99.0;
                pts[i][j][4] = -99.0;
            }
        glMap2d(GL_MAP2_VERTEX_3, 0.0, 2.0, 10, 3, -1.0, 1.0, 5, 2, &pts[0][0][0]);
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= 10; i++) {
            uv[0] = 0.2 * i;
            uv[1] = -1.0;
            uvf[0] = (GLfloat)uv[0];
            uvf[1] = 1.0f;
            glEvalCoord2dv(uv);
            if (i % 2)
                glEvalCoord2fv(uvf);
            else
                glEvalCoord2d(uv[0], 1.0);
        }
        glEnd();
        sg_getf("values", "grid2 domain", GL_MAP2_GRID_DOMAIN, 4);
        sg_geti("values", "grid2 segments", GL_MAP2_GRID_SEGMENTS, 2);
    }
    sg_snapshot("double", W, H);
    {
        sg_context d = sg_make_context(W, H);
        setup();
        glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &ctrl[0][0][0]);
        glEnable(GL_MAP2_VERTEX_3);
        sg_getf("values", "fresh grid2 domain", GL_MAP2_GRID_DOMAIN, 4);
        sg_geti("values", "fresh grid2 segments", GL_MAP2_GRID_SEGMENTS, 2);
        glPointSize(7.0f);
        glEvalMesh2(GL_POINT, 0, 3, 0, 3);
        glEvalMesh2(GL_FILL, 0, 3, 0, 3);
        glBegin(GL_POINTS);
        glEvalPoint2(1, 1); /* glEvalPoint2 computes its own steps */
        glEnd();
        sg_snapshot("no_grid", W, H);
        sg_destroy_context(&d);
        OSMesaMakeCurrent(c.ctx, c.buf, GL_UNSIGNED_BYTE, W, H);
    }

    /* Orders 1 x 4, 4 x 1, 2 x 2, 3 x 5, 7 x 2 (the curves along the lower order first), and a rational patch. */
    setup();
    glPointSize(1.0f);
    glDisable(GL_MAP2_COLOR_4);
    {
        static const int orders[5][2] = {{1, 4}, {4, 1}, {2, 2}, {3, 5}, {7, 2}};
        GLfloat p[7 * 5 * 3];
        int k;
        for (k = 0; k < 5; k++) {
            int uo = orders[k][0], vo = orders[k][1];
            for (i = 0; i < uo; i++)
                for (j = 0; j < vo; j++) {
                    GLfloat *q = &p[(i * vo + j) * 3];
                    q[0] = -3.8f + 1.5f * k + (uo > 1 ? 1.3f * (GLfloat)i / (GLfloat)(uo - 1) : 0.0f);
                    q[1] = -3.5f + (vo > 1 ? 7.0f * (GLfloat)j / (GLfloat)(vo - 1) : 0.0f) + ((i + j) % 2 ? 0.6f : -0.6f);
                    q[2] = 0.0f;
                }
            glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, vo * 3, uo, 0.0f, 1.0f, 3, vo, p);
            glColor3f(k % 2 ? 1.0f : 0.3f, 0.2f + 0.2f * k, 1.0f - 0.2f * k);
            glMapGrid2f(5, 0.0f, 1.0f, 12, 0.0f, 1.0f);
            glEvalMesh2(GL_FILL, 0, 5, 0, 12);
        }
    }
    sg_snapshot("orders", W, H);
    setup();
    {
        /* A quarter cylinder as a rational patch: u along the arc (weights 1, √2/2, 1), v along the axis. */
        const GLfloat s = 0.70710678f;
        GLfloat p[3][2][4];
        static const GLfloat col[2][2][4] = {{{1.0f, 0.2f, 0.2f, 1.0f}, {1.0f, 1.0f, 0.2f, 1.0f}},
                                             {{0.2f, 0.2f, 1.0f, 1.0f}, {0.2f, 1.0f, 1.0f, 1.0f}}};
        for (j = 0; j < 2; j++) {
            GLfloat y = j ? 3.0f : -3.0f;
            p[0][j][0] = 3.5f, p[0][j][1] = y, p[0][j][2] = 0.0f, p[0][j][3] = 1.0f;
            p[1][j][0] = 3.5f * s, p[1][j][1] = y * s, p[1][j][2] = 3.5f * s, p[1][j][3] = s;
            p[2][j][0] = 0.0f, p[2][j][1] = y, p[2][j][2] = 3.5f, p[2][j][3] = 1.0f;
        }
        glMap2f(GL_MAP2_VERTEX_4, 0.0f, 1.0f, 8, 3, 0.0f, 1.0f, 4, 2, &p[0][0][0]);
        glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 8, 2, 0.0f, 1.0f, 4, 2, &col[0][0][0]);
        glEnable(GL_MAP2_VERTEX_4);
        glEnable(GL_MAP2_COLOR_4);
        glRotatef(-60.0f, 0.0f, 1.0f, 0.0f);
        glMapGrid2f(12, 0.0f, 1.0f, 3, 0.0f, 1.0f);
        glEvalMesh2(GL_FILL, 0, 12, 0, 3);
        glDisable(GL_MAP2_VERTEX_4);
    }
    sg_snapshot("rational", W, H);

    /* Perspective and the depth test. */
    setup();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.0f, 0.0f, -14.0f);
    glRotatef(-65.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &ctrl[0][0][0]);
    glMapGrid2f(16, 0.0f, 1.0f, 16, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 16, 0, 16);
    glDisable(GL_MAP2_COLOR_4);
    glColor3f(0.0f, 0.0f, 0.0f);
    glEvalMesh2(GL_LINE, 0, 16, 0, 16);
    glDisable(GL_DEPTH_TEST);
    sg_snapshot("perspective", W, H);

    sg_destroy_context(&c);
    return 0;
}
