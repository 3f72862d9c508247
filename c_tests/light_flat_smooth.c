/* light_flat_smooth: lit primitives with a different normal at every vertex, under three coloured directional
 * lights, GL_FLAT vs GL_SMOOTH. Flat shading must take the lit colour of GL's provoking vertex: the last vertex of
 * each triangle, strip/fan triangle, quad and quad-strip quad, the FIRST vertex of a GL_POLYGON, the second vertex of
 * each line segment. Images for triangles, a triangle strip, a triangle fan, quads, a quad strip, a polygon and a
 * line strip, each flat and smooth. The vertex positions are the ones of flat_shading.c (pixel coordinates).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "flat_smooth"
#define W 64
#define H 64

static void normal_for(int i)
{
    double a = 1.3 * i + 0.4, t = 0.35 + 0.45 * ((i * 5) % 7) / 6.0;
    double nx = t * cos(a), ny = t * sin(a), len = sqrt(nx * nx + ny * ny + 1.0);
    glNormal3f((GLfloat)(nx / len), (GLfloat)(ny / len), (GLfloat)(1.0 / len));
}

static void draw(const char *name, GLenum mode, const GLfloat (*v)[2], int n)
{
    int s, i;
    char label[64];
    for (s = 0; s < 2; s++) {
        glShadeModel(s ? GL_SMOOTH : GL_FLAT);
        clear();
        glBegin(mode);
        for (i = 0; i < n; i++) {
            normal_for(i);
            glVertex2fv(v[i]);
        }
        glEnd();
        snprintf(label, sizeof label, "%s_%s", name, s ? "smooth" : "flat");
        sg_snapshot(label, W, H);
    }
}

int main(int argc, char **argv)
{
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
    static const GLfloat pts[8][2] = {
        {5.13f, 7.37f}, {20.61f, 9.22f}, {40.29f, 12.71f}, {58.83f, 30.17f},
        {33.41f, 50.63f}, {10.77f, 55.11f}, {48.19f, 58.43f}, {27.57f, 29.91f},
    };
    GLfloat none[4] = {0.05f, 0.05f, 0.05f, 1.0f};

    sg_init(argc, argv);
    sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    glEnable(GL_LIGHTING);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.4f, 0.4f, 0.4f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 6.0f);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 0.0f, 0.6f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.1f, 0.1f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    light4(GL_LIGHT1, GL_POSITION, 0.0f, 1.0f, 0.6f, 0.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.1f, 1.0f, 0.1f, 1.0f);
    light4(GL_LIGHT2, GL_POSITION, 0.9f, -0.5f, 0.6f, 0.0f);
    light4(GL_LIGHT2, GL_DIFFUSE, 0.1f, 0.2f, 1.0f, 1.0f);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHT2);

    draw("triangles", GL_TRIANGLES, tris, 6);
    draw("triangle_strip", GL_TRIANGLE_STRIP, strip, 7);
    draw("triangle_fan", GL_TRIANGLE_FAN, fan, 6);
    draw("quads", GL_QUADS, quads, 8);
    draw("quad_strip", GL_QUAD_STRIP, qstrip, 8);
    draw("polygon", GL_POLYGON, poly, 6);
    draw("line_strip", GL_LINE_STRIP, pts, 8);
    return 0;
}
