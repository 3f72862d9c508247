/* depth_range: glDepthRange (default, a sub-range, reversed (1,0)) and glClearDepth. Each case draws a red quad
 * nearer than a green one (and a sloped blue quad crossing both) with GL_LESS, then saves the colour image and the
 * depth buffer (glReadPixels GL_DEPTH_COMPONENT/GL_FLOAT converted to grey bytes). With the range reversed the
 * farther quad wins. Depth values at a few pixels and GL_DEPTH_RANGE / GL_DEPTH_CLEAR_VALUE (including clamping of
 * out-of-range arguments) are printed.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 64
#define H 64

static void quad(GLfloat x0, GLfloat y0, GLfloat x1, GLfloat y1, GLfloat z0, GLfloat z1)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z0);
    glVertex3f(x1, y0, z1);
    glVertex3f(x1, y1, z1);
    glVertex3f(x0, y1, z0);
    glEnd();
}

static void depth_image(const char *name)
{
    static GLfloat d[W * H];
    static unsigned char px[W * H * 4];
    int i;
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, d);
    for (i = 0; i < W * H; i++) {
        GLfloat v = d[i] < 0.0f ? 0.0f : (d[i] > 1.0f ? 1.0f : d[i]);
        unsigned char g = (unsigned char)(v * 255.0f + 0.5f);
        px[4 * i + 0] = g;
        px[4 * i + 1] = g;
        px[4 * i + 2] = g;
        px[4 * i + 3] = 255;
    }
    sg_write_image_ex(name, W, H, px, 0, 0);
}

static void sample(const char *label)
{
    static const int xy[4][2] = {{1, 1}, {20, 30}, {40, 30}, {30, 55}};
    int i;
    for (i = 0; i < 4; i++) {
        GLfloat d = -1.0f;
        glReadPixels(xy[i][0], xy[i][1], 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d);
        sg_text("depth", "%s: depth at (%d,%d) = %.6g\n", label, xy[i][0], xy[i][1], (double)d);
    }
}

static void scene(const char *name)
{
    char n[64];
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(0.0f, 1.0f, 0.0f);
    quad(26.37f, 10.29f, 58.61f, 50.83f, -0.4f, -0.4f); /* far */
    glColor3f(1.0f, 0.0f, 0.0f);
    quad(6.21f, 18.13f, 44.77f, 40.71f, 0.4f, 0.4f); /* near */
    glColor3f(0.0f, 0.0f, 1.0f);
    quad(10.43f, 48.17f, 53.39f, 61.29f, 0.9f, -0.9f); /* sloped */
    sg_snapshot(name, W, H);
    snprintf(n, sizeof n, "%s_depth", name);
    depth_image(n);
    sample(name);
}

static void ranges(const char *label)
{
    GLfloat r[2] = {-7, -7};
    GLdouble dr[2] = {-7, -7};
    GLdouble c = -7;
    glGetFloatv(GL_DEPTH_RANGE, r);
    glGetDoublev(GL_DEPTH_RANGE, dr);
    glGetDoublev(GL_DEPTH_CLEAR_VALUE, &c);
    sg_text("state", "%s: GL_DEPTH_RANGE %.9g %.9g (double %.9g %.9g) GL_DEPTH_CLEAR_VALUE %.9g\n", label,
            (double)r[0], (double)r[1], dr[0], dr[1], c);
}

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    ranges("default");
    scene("range_0_1");

    glDepthRange(0.2, 0.7);
    ranges("glDepthRange(0.2, 0.7)");
    scene("range_02_07");

    glDepthRange(1.0, 0.0);
    ranges("glDepthRange(1, 0)");
    scene("range_reversed");

    glDepthRange(0.0, 1.0);
    glClearDepth(0.5);
    ranges("glClearDepth(0.5)");
    scene("clear_depth_05");

    glClearDepth(0.0);
    glDepthFunc(GL_GREATER);
    ranges("glClearDepth(0)");
    scene("clear_depth_0_greater");

    glDepthRange(-1.0, 2.0);
    glClearDepth(2.0);
    ranges("glDepthRange(-1, 2) glClearDepth(2)");
    glClearDepth(-3.0);
    ranges("glClearDepth(-3)");
    glDepthRange(0.75, 0.25);
    ranges("glDepthRange(0.75, 0.25)");
    return 0;
}
