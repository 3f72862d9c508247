/* point_line_size: glPointSize 1, 2 and 3.5 and glLineWidth 1, 2 and 3 (aliased), with points at sub-pixel
 * positions and lines at several slopes (x-major, y-major, diagonal, horizontal, vertical), smooth-shaded.
 * GL_POINT_SIZE and GL_LINE_WIDTH are printed.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 64
#define H 64

static void points(GLfloat size, const char *name)
{
    int i, j;
    glPointSize(size);
    sg_getf("state", name, GL_POINT_SIZE, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    for (j = 0; j < 6; j++) {
        for (i = 0; i < 6; i++) {
            /* offsets cycle through the pixel so that different sub-pixel positions are covered */
            GLfloat x = 5.0f + 10.0f * (GLfloat)i + 0.13f + 0.15f * (GLfloat)j;
            GLfloat y = 5.0f + 10.0f * (GLfloat)j + 0.21f + 0.14f * (GLfloat)i;
            glColor3f((GLfloat)i / 5.0f, (GLfloat)j / 5.0f, 1.0f - (GLfloat)i / 5.0f);
            glVertex2f(x, y);
        }
    }
    glEnd();
    sg_snapshot(name, W, H);
}

static void lines(GLfloat width, const char *name)
{
    glLineWidth(width);
    sg_getf("state", name, GL_LINE_WIDTH, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINES);
    glColor3f(1, 0, 0); glVertex2f(3.13f, 5.37f);   /* x-major */
    glColor3f(0, 1, 0); glVertex2f(60.71f, 17.29f);
    glColor3f(0, 0, 1); glVertex2f(6.41f, 8.17f);   /* y-major */
    glColor3f(1, 1, 0); glVertex2f(19.63f, 59.83f);
    glColor3f(1, 0, 1); glVertex2f(25.27f, 22.39f); /* diagonal-ish */
    glColor3f(0, 1, 1); glVertex2f(58.91f, 57.13f);
    glColor3f(1, 1, 1); glVertex2f(23.19f, 61.33f); /* horizontal */
    glColor3f(1, 0, 0); glVertex2f(61.37f, 61.33f);
    glColor3f(0, 1, 0); glVertex2f(61.29f, 24.23f); /* vertical */
    glColor3f(0, 0, 1); glVertex2f(61.29f, 52.77f);
    glColor3f(1, 0.5f, 0); glVertex2f(47.83f, 4.41f); /* right to left, downwards */
    glColor3f(0, 0.5f, 1); glVertex2f(29.17f, 1.63f);
    glEnd();
    sg_snapshot(name, W, H);
}

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);

    sg_getf("state", "default GL_POINT_SIZE", GL_POINT_SIZE, 1);
    sg_getf("state", "default GL_LINE_WIDTH", GL_LINE_WIDTH, 1);
    points(1.0f, "points_1");
    points(2.0f, "points_2");
    points(3.5f, "points_3_5");
    lines(1.0f, "lines_1");
    lines(2.0f, "lines_2");
    lines(3.0f, "lines_3");
    return 0;
}
