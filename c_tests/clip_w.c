/* clip_w: homogeneous vertices from glVertex4f with identity matrices. All w < 0: nothing is drawn (no point
 * satisfies -w <= x,y,z <= w). Mixed signs of w: only the w > 0 part (the "external triangle") shows. w > 0 but
 * not 1: the projection divides by w and colours are interpolated perspective-correctly. Also points and lines with
 * negative w.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 64
#define H 64

static void tri4(const char *name, const GLfloat *a, const GLfloat *b, const GLfloat *c)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex4fv(a);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex4fv(b);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex4fv(c);
    glEnd();
    sg_snapshot(name, W, H);
}

int main(int argc, char **argv)
{
    static const GLfloat neg_a[4] = {0.31f, 0.43f, 0.0f, -1.0f};
    static const GLfloat neg_b[4] = {-0.67f, 0.29f, 0.0f, -1.0f};
    static const GLfloat neg_c[4] = {0.11f, -0.73f, 0.0f, -1.0f};
    /* The same triangle with all four coordinates negated (-v is the same projective point, w > 0). */
    static const GLfloat pos_a[4] = {-0.31f, -0.43f, 0.0f, 1.0f};
    static const GLfloat pos_b[4] = {0.67f, -0.29f, 0.0f, 1.0f};
    static const GLfloat pos_c[4] = {-0.11f, 0.73f, 0.0f, 1.0f};
    static const GLfloat mix_a[4] = {-0.53f, -0.61f, 0.0f, 1.0f};
    static const GLfloat mix_b[4] = {0.71f, -0.37f, 0.0f, 1.0f};
    static const GLfloat mix_c[4] = {0.13f, 0.29f, 0.0f, -0.5f};
    static const GLfloat mix2_a[4] = {-0.23f, 0.17f, 0.11f, 0.6f};
    static const GLfloat mix2_b[4] = {0.37f, 0.41f, -0.2f, -0.8f};
    static const GLfloat mix2_c[4] = {0.29f, -0.53f, 0.05f, -0.3f};
    static const GLfloat var_a[4] = {-1.13f, -0.97f, 0.0f, 1.5f};
    static const GLfloat var_b[4] = {0.23f, -0.17f, 0.0f, 0.35f};
    static const GLfloat var_c[4] = {-0.41f, 2.37f, 0.0f, 3.1f};

    sg_init(argc, argv);
    sg_make_context(W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    tri4("all_negative_w", neg_a, neg_b, neg_c);
    tri4("negated_positive_w", pos_a, pos_b, pos_c);
    tri4("mixed_w", mix_a, mix_b, mix_c);
    tri4("mixed_w_two_negative", mix2_a, mix2_b, mix2_c);
    tri4("varying_positive_w", var_a, var_b, var_c);

    /* Points and lines: the w < 0 ones vanish, the mixed line keeps its w > 0 part. */
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    glColor3f(1, 1, 1);
    glVertex4f(0.31f, 0.43f, 0.0f, -1.0f);
    glColor3f(1, 1, 0);
    glVertex4f(-0.31f, -0.43f, 0.0f, 1.0f);
    glColor3f(0, 1, 1);
    glVertex4f(0.5f, -0.6f, 0.0f, 2.0f);
    glEnd();
    glBegin(GL_LINES);
    glColor3f(1, 0, 0);
    glVertex4f(-0.77f, 0.63f, 0.0f, 1.0f);
    glColor3f(0, 1, 0);
    glVertex4f(0.61f, 0.29f, 0.0f, -0.7f);
    glColor3f(0, 0, 1);
    glVertex4f(-0.57f, -0.81f, 0.0f, -1.0f);
    glColor3f(1, 0, 1);
    glVertex4f(0.83f, -0.17f, 0.0f, -1.0f);
    glEnd();
    sg_snapshot("points_lines", W, H);
    return 0;
}
