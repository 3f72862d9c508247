/* polygon_mode: glPolygonMode with different front and back modes (GL_FILL, GL_LINE, GL_POINT). The scene has a
 * CCW and a CW triangle, a CCW and a CW quad and a CCW pentagon, smooth-shaded. In GL_LINE mode a quad or polygon
 * shows only its outer edges (no diagonal). Also: GL_LINE with line width 2, GL_POINT with point size 3, GL_LINE
 * with flat shading (every edge takes the polygon's provoking colour) and GL_LINE with back faces culled.
 * GL_POLYGON_MODE is printed.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 96
#define H 96

static void c(int i)
{
    static const GLfloat col[5][3] = {{1, 0, 0}, {0, 1, 0}, {0.2f, 0.4f, 1}, {1, 1, 0}, {1, 0, 1}};
    glColor3fv(col[i % 5]);
}

static void scene(void)
{
    glBegin(GL_TRIANGLES);
    c(0); glVertex2f(4.13f, 52.27f); /* CCW */
    c(1); glVertex2f(40.71f, 55.41f);
    c(2); glVertex2f(19.37f, 90.83f);
    c(0); glVertex2f(50.29f, 53.17f); /* CW */
    c(1); glVertex2f(70.63f, 91.91f);
    c(2); glVertex2f(91.19f, 57.53f);
    glEnd();
    glBegin(GL_QUADS);
    c(0); glVertex2f(4.37f, 4.21f); /* CCW */
    c(1); glVertex2f(30.13f, 6.59f);
    c(2); glVertex2f(28.71f, 38.33f);
    c(3); glVertex2f(6.29f, 35.87f);
    c(0); glVertex2f(36.41f, 5.13f); /* CW */
    c(1); glVertex2f(35.77f, 40.29f);
    c(2); glVertex2f(58.23f, 42.61f);
    c(3); glVertex2f(60.59f, 7.37f);
    glEnd();
    glBegin(GL_POLYGON); /* CCW */
    c(0); glVertex2f(74.13f, 4.29f);
    c(1); glVertex2f(90.71f, 12.37f);
    c(2); glVertex2f(88.43f, 40.17f);
    c(3); glVertex2f(72.91f, 47.63f);
    c(4); glVertex2f(64.27f, 22.83f);
    glEnd();
}

static void draw(const char *name, GLenum front, GLenum back)
{
    GLint m[2] = {-7, -7};
    glPolygonMode(GL_FRONT, front);
    glPolygonMode(GL_BACK, back);
    glGetIntegerv(GL_POLYGON_MODE, m);
    sg_text("state", "%s: GL_POLYGON_MODE 0x%04x 0x%04x\n", name, (unsigned)m[0], (unsigned)m[1]);
    glClear(GL_COLOR_BUFFER_BIT);
    scene();
    sg_snapshot(name, W, H);
}

int main(int argc, char **argv)
{
    GLint m[2] = {-7, -7};

    sg_init(argc, argv);
    sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);

    glGetIntegerv(GL_POLYGON_MODE, m);
    sg_text("state", "default: GL_POLYGON_MODE 0x%04x 0x%04x\n", (unsigned)m[0], (unsigned)m[1]);

    draw("front_line_back_fill", GL_LINE, GL_FILL);
    draw("front_fill_back_line", GL_FILL, GL_LINE);
    draw("front_point_back_line", GL_POINT, GL_LINE);
    draw("front_line_back_point", GL_LINE, GL_POINT);
    draw("both_line", GL_LINE, GL_LINE);

    glLineWidth(2.0f);
    draw("both_line_width2", GL_LINE, GL_LINE);
    glLineWidth(1.0f);

    glPointSize(3.0f);
    draw("both_point_size3", GL_POINT, GL_POINT);
    glPointSize(1.0f);

    glShadeModel(GL_FLAT);
    draw("both_line_flat", GL_LINE, GL_LINE);
    glShadeModel(GL_SMOOTH);

    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    draw("line_cull_back", GL_LINE, GL_LINE);
    glDisable(GL_CULL_FACE);

    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glGetIntegerv(GL_POLYGON_MODE, m);
    sg_text("state", "GL_FRONT_AND_BACK fill: GL_POLYGON_MODE 0x%04x 0x%04x\n", (unsigned)m[0], (unsigned)m[1]);
    return 0;
}
