/* flat_shading: glShadeModel(GL_FLAT) for every primitive type, so each image shows the provoking vertex: the last
 * vertex of each line segment, triangle and quad (a line loop's closing segment takes v0), and the FIRST vertex of a
 * GL_POLYGON. One image pairs flat and smooth on the same triangle. GL_SHADE_MODEL is printed before and after.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 64
#define H 64

static const GLubyte colours[8][3] = {
    {255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 0}, {0, 255, 255}, {255, 0, 255}, {255, 128, 64}, {153, 77, 230},
};

static void draw(const char *name, GLenum mode, const GLfloat (*v)[2], int n)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(mode);
    for (i = 0; i < n; i++) {
        glColor3ubv(colours[i % 8]);
        glVertex2fv(v[i]);
    }
    glEnd();
    sg_snapshot(name, W, H);
}

int main(int argc, char **argv)
{
    static const GLfloat pts[8][2] = {
        {5.13f, 7.37f}, {20.61f, 9.22f}, {40.29f, 12.71f}, {58.83f, 30.17f},
        {33.41f, 50.63f}, {10.77f, 55.11f}, {48.19f, 58.43f}, {27.57f, 29.91f},
    };
    static const GLfloat tris[6][2] = {
        {3.13f, 4.37f}, {60.21f, 8.69f}, {30.57f, 40.11f},
        {8.41f, 45.23f}, {55.17f, 36.83f}, {20.71f, 61.29f},
    };
    static const GLfloat strip[7][2] = {
        {4.13f, 6.29f}, {9.71f, 55.37f}, {22.43f, 10.17f}, {28.91f, 58.63f},
        {41.27f, 4.83f}, {47.59f, 52.21f}, {60.37f, 20.47f},
    };
    static const GLfloat fan[6][2] = {
        {31.37f, 30.61f}, {58.13f, 33.29f}, {50.71f, 56.43f}, {20.19f, 59.87f}, {4.53f, 35.11f}, {15.29f, 5.77f},
    };
    static const GLfloat quads[8][2] = {
        {4.13f, 5.29f}, {28.71f, 7.37f}, {26.43f, 29.17f}, {6.91f, 27.63f},
        {33.27f, 34.83f}, {60.59f, 36.21f}, {57.37f, 60.47f}, {35.17f, 58.39f},
    };
    static const GLfloat qstrip[8][2] = {
        {4.13f, 6.29f}, {5.71f, 57.37f}, {20.43f, 9.17f}, {22.91f, 52.63f},
        {40.27f, 5.83f}, {41.59f, 59.21f}, {59.37f, 12.47f}, {58.17f, 50.39f},
    };
    static const GLfloat poly[6][2] = {
        {20.13f, 4.29f}, {46.71f, 6.37f}, {60.43f, 30.17f}, {44.91f, 58.63f}, {18.27f, 57.83f}, {4.59f, 32.21f},
    };
    static const GLfloat pair[6][2] = {
        {2.13f, 3.37f}, {30.21f, 5.69f}, {14.57f, 60.11f}, {33.41f, 3.23f}, {61.17f, 5.83f}, {47.71f, 60.29f},
    };
    GLint mode = -1;

    sg_init(argc, argv);
    sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);

    glGetIntegerv(GL_SHADE_MODEL, &mode);
    sg_text("state", "initial GL_SHADE_MODEL: 0x%04x\n", (unsigned)mode);
    glShadeModel(GL_FLAT);
    glGetIntegerv(GL_SHADE_MODEL, &mode);
    sg_text("state", "after glShadeModel(GL_FLAT): 0x%04x\n", (unsigned)mode);

    draw("points", GL_POINTS, pts, 8);
    draw("lines", GL_LINES, pts, 8);
    draw("line_strip", GL_LINE_STRIP, pts, 8);
    draw("line_loop", GL_LINE_LOOP, pts, 8);
    draw("triangles", GL_TRIANGLES, tris, 6);
    draw("triangle_strip", GL_TRIANGLE_STRIP, strip, 7);
    draw("triangle_fan", GL_TRIANGLE_FAN, fan, 6);
    draw("quads", GL_QUADS, quads, 8);
    draw("quad_strip", GL_QUAD_STRIP, qstrip, 8);
    draw("polygon", GL_POLYGON, poly, 6);

    /* Left: flat, right: smooth, same vertex colours. The shade model may change between primitives. */
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    glColor3ub(255, 0, 0);
    glVertex2fv(pair[0]);
    glColor3ub(0, 255, 0);
    glVertex2fv(pair[1]);
    glColor3ub(0, 0, 255);
    glVertex2fv(pair[2]);
    glEnd();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3ub(255, 0, 0);
    glVertex2fv(pair[3]);
    glColor3ub(0, 255, 0);
    glVertex2fv(pair[4]);
    glColor3ub(0, 0, 255);
    glVertex2fv(pair[5]);
    glEnd();
    sg_snapshot("flat_vs_smooth", W, H);
    glGetIntegerv(GL_SHADE_MODEL, &mode);
    sg_text("state", "after glShadeModel(GL_SMOOTH): 0x%04x\n", (unsigned)mode);
    return 0;
}
