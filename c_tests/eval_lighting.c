/* eval_lighting: lit evaluated surfaces (GL 1.5 §5.1, §2.14). Normals from a GL_MAP2_NORMAL map; GL_AUTO_NORMAL
 * (normals from the partial derivatives, taking precedence over the normal map) on patches of orders 2 x 2,
 * 3 x 3, 4 x 4, 6 x 6, 3 x 5, 5 x 3, 2 x 6 and 6 x 2 (every branch of Mesa's de Casteljau code), on a rational
 * GL_MAP2_VERTEX_4 patch (a sphere octant), with two-sided lighting and GL_COLOR_MATERIAL driven by a
 * GL_MAP2_COLOR_4 map, and the Programming Guide's bezmesh.c (a lit 4x4 patch, GL_AUTO_NORMAL, glMapGrid2 and
 * glEvalMesh2(GL_FILL)) drawn whole.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 96
#define H 96

static void setup(void)
{
    static const GLfloat pos[4] = {0.4f, 0.7f, 1.0f, 0.0f};
    static const GLfloat amb[4] = {0.15f, 0.15f, 0.15f, 1.0f};
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4.0, 4.0, -4.0, 4.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
}

/* A wavy patch of uo x vo points over [-s, s]², offset by (x, y). */
static void wavy(int uo, int vo, GLfloat x, GLfloat y, GLfloat s, GLfloat *p)
{
    int i, j;
    for (i = 0; i < uo; i++)
        for (j = 0; j < vo; j++) {
            GLfloat *q = &p[(i * vo + j) * 3];
            q[0] = x + s * (2.0f * (GLfloat)i / (GLfloat)(uo - 1) - 1.0f);
            q[1] = y + s * (2.0f * (GLfloat)j / (GLfloat)(vo - 1) - 1.0f);
            q[2] = 1.2f * s * (((i * 7 + j * 3) % 5) - 2.0f) / 2.0f;
        }
}

int main(int argc, char **argv)
{
    sg_context c;
    int i, j, k;
    GLfloat p[6 * 6 * 3];
    sg_init(argc, argv);
    c = sg_make_context(W, H);

    /* A flat patch lit by a GL_MAP2_NORMAL map (normals tilting across it), smooth and flat shaded. */
    setup();
    {
        static const GLfloat n[2][2][3] = {{{-0.8f, -0.5f, 1.0f}, {-0.8f, 0.6f, 1.0f}},
                                           {{0.9f, -0.5f, 1.0f}, {0.7f, 0.8f, 0.6f}}};
        static const GLfloat v[2][2][3] = {{{-3.8f, -3.8f, 0.0f}, {-3.8f, -0.2f, 0.0f}},
                                           {{3.8f, -3.8f, 0.0f}, {3.8f, -0.2f, 0.0f}}};
        glMap2f(GL_MAP2_NORMAL, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 2, &n[0][0][0]);
        glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 2, &v[0][0][0]);
        glEnable(GL_MAP2_NORMAL);
        glEnable(GL_MAP2_VERTEX_3);
        glEnable(GL_NORMALIZE);
        glMapGrid2f(8, 0.0f, 1.0f, 4, 0.0f, 1.0f);
        glEvalMesh2(GL_FILL, 0, 8, 0, 4);
        glShadeModel(GL_FLAT);
        glTranslatef(0.0f, 4.0f, 0.0f);
        glEvalMesh2(GL_FILL, 0, 8, 0, 4);
        glShadeModel(GL_SMOOTH);
        glDisable(GL_NORMALIZE);
    }
    sg_snapshot("normal_map", W, H);

    /* GL_AUTO_NORMAL on every order shape (the normal map stays enabled: the automatic normal wins). */
    setup();
    glEnable(GL_AUTO_NORMAL);
    {
        static const int orders[8][2] = {{2, 2}, {3, 3}, {4, 4}, {6, 6}, {3, 5}, {5, 3}, {2, 6}, {6, 2}};
        for (k = 0; k < 8; k++) {
            GLfloat x = -3.0f + 2.0f * (GLfloat)(k % 4), y = k < 4 ? 2.0f : -2.0f;
            wavy(orders[k][0], orders[k][1], x, y, 0.95f, p);
            glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, orders[k][1] * 3, orders[k][0], 0.0f, 1.0f, 3, orders[k][1], p);
            glMapGrid2f(10, 0.0f, 1.0f, 10, 0.0f, 1.0f);
            glEvalMesh2(GL_FILL, 0, 10, 0, 10);
        }
    }
    sg_snapshot("auto_normal_orders", W, H);

    /* A rational sphere octant (GL_MAP2_VERTEX_4, weights 1, √2/2, 1 in both directions) with GL_AUTO_NORMAL,
     * seen from two sides, and a reversed grid (the normals flip with the parametrisation). */
    setup();
    {
        const GLfloat s = 0.70710678f;
        const GLfloat arc[3][3] = {{1.0f, 0.0f, 1.0f}, {s, s, s}, {0.0f, 1.0f, 1.0f}}; /* (cos, sin, weight) */
        GLfloat q[3][3][4];
        for (i = 0; i < 3; i++)
            for (j = 0; j < 3; j++) {
                GLfloat r = 3.0f;
                /* point = (cos_u·cos_v, sin_u·cos_v, sin_v) in homogeneous form, weight w_u·w_v. */
                q[i][j][0] = r * arc[i][0] * arc[j][0];
                q[i][j][1] = r * arc[i][1] * arc[j][0];
                q[i][j][2] = r * arc[j][1] * (j == 1 ? arc[i][2] / s : arc[i][2]);
                q[i][j][3] = arc[i][2] * arc[j][2];
            }
        glMap2f(GL_MAP2_VERTEX_4, 0.0f, 1.0f, 12, 3, 0.0f, 1.0f, 4, 3, &q[0][0][0]);
        glEnable(GL_MAP2_VERTEX_4);
        glPushMatrix();
        glTranslatef(-1.5f, -1.5f, 0.0f);
        glRotatef(-30.0f, 1.0f, 0.0f, 0.0f);
        glMapGrid2f(12, 0.0f, 1.0f, 12, 0.0f, 1.0f);
        glEvalMesh2(GL_FILL, 0, 12, 0, 12);
        glPopMatrix();
        glPushMatrix();
        glTranslatef(2.0f, 1.0f, 0.0f);
        glScalef(0.6f, 0.6f, 0.6f);
        glRotatef(200.0f, 0.0f, 1.0f, 0.0f);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        glMapGrid2f(8, 1.0f, 0.0f, 8, 0.0f, 1.0f);
        glEvalMesh2(GL_FILL, 0, 8, 0, 8);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
        glPopMatrix();
        glDisable(GL_MAP2_VERTEX_4);
    }
    sg_snapshot("rational_auto_normal", W, H);

    /* GL_COLOR_MATERIAL driven by a colour map (the tracked material follows the current colour afterwards). */
    setup();
    {
        static const GLfloat col[2][2][4] = {{{1.0f, 0.1f, 0.1f, 1.0f}, {0.1f, 1.0f, 0.1f, 1.0f}},
                                             {{0.1f, 0.1f, 1.0f, 1.0f}, {1.0f, 1.0f, 0.1f, 1.0f}}};
        glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 8, 2, 0.0f, 1.0f, 4, 2, &col[0][0][0]);
        glEnable(GL_MAP2_COLOR_4);
        glEnable(GL_COLOR_MATERIAL);
        /* No glMaterial here: with a material set outside glBegin/glEnd, Mesa 22.3's evaluation under colour
         * material writes misaligned values into the tracked material (CONFORMANCE.md). */
        wavy(4, 4, 0.0f, 0.0f, 3.6f, p);
        glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 12, 4, 0.0f, 1.0f, 3, 4, p);
        glRotatef(-25.0f, 1.0f, 0.0f, 0.0f);
        glMapGrid2f(20, 0.0f, 1.0f, 20, 0.0f, 1.0f);
        glEvalMesh2(GL_FILL, 0, 20, 0, 20);
        sg_getf("values", "colour after colour-mapped mesh", GL_CURRENT_COLOR, 4);
        /* Not the tracked material: Mesa 22.3 leaves garbage in it after this mesh (CONFORMANCE.md). */
        glDisable(GL_COLOR_MATERIAL);
        glDisable(GL_MAP2_COLOR_4);
    }
    sg_snapshot("color_material", W, H);

    /* bezmesh.c, whole, in a fresh context. */
    {
        sg_context fresh = sg_make_context(W, H);
        static const GLfloat ctrlpoints[4][4][3] = {
            {{-1.5f, -1.5f, 4.0f}, {-0.5f, -1.5f, 2.0f}, {0.5f, -1.5f, -1.0f}, {1.5f, -1.5f, 2.0f}},
            {{-1.5f, -0.5f, 1.0f}, {-0.5f, -0.5f, 3.0f}, {0.5f, -0.5f, 0.0f}, {1.5f, -0.5f, -1.0f}},
            {{-1.5f, 0.5f, 4.0f}, {-0.5f, 0.5f, 0.0f}, {0.5f, 0.5f, 3.0f}, {1.5f, 0.5f, 4.0f}},
            {{-1.5f, 1.5f, -2.0f}, {-0.5f, 1.5f, -2.0f}, {0.5f, 1.5f, 0.0f}, {1.5f, 1.5f, -1.0f}}};
        static const GLfloat ambient[] = {0.2f, 0.2f, 0.2f, 1.0f};
        static const GLfloat position[] = {0.0f, 0.0f, 2.0f, 1.0f};
        static const GLfloat mat_diffuse[] = {0.6f, 0.6f, 0.6f, 1.0f};
        static const GLfloat mat_specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
        static const GLfloat mat_shininess[] = {50.0f};
        glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &ctrlpoints[0][0][0]);
        glEnable(GL_MAP2_VERTEX_3);
        glEnable(GL_AUTO_NORMAL);
        glDisable(GL_MAP2_NORMAL);
        glMapGrid2f(20, 0.0f, 1.0f, 20, 0.0f, 1.0f);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
        glLightfv(GL_LIGHT0, GL_POSITION, position);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
        glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
        glMaterialfv(GL_FRONT, GL_SHININESS, mat_shininess);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-4.0, 4.0, -4.0, 4.0, -4.0, 4.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glPushMatrix();
        glRotatef(85.0f, 1.0f, 1.0f, 1.0f);
        glEvalMesh2(GL_FILL, 0, 20, 0, 20);
        glPopMatrix();
        sg_snapshot("bezmesh", W, H);
        sg_destroy_context(&fresh);
    }

    sg_destroy_context(&c);
    return 0;
}
