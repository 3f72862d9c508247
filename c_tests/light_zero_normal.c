/* light_zero_normal: degenerate and integer normals with lighting. glNormal3f(0,0,0) leaves only emission and
 * ambient (n.l = 0, and no specular since n.l > 0 fails), without GL_NORMALIZE, with GL_RESCALE_NORMAL and with
 * GL_NORMALIZE (0/0 = NaN, which the max(x, 0) clamps drop: still ambient only). Integer normals map (2c+1)/(2^b-1):
 * glNormal3b(0,0,0) is (1/255, 1/255, 1/255), which GL_NORMALIZE turns into a full-length diagonal normal (lit);
 * glNormal3b(127,-128,0), glNormal3s and glNormal3i extremes are printed. Images: a zero-normal quad in each mode,
 * and spheres whose normals are quantized to bytes, shorts and ints (glNormal3bv/sv/iv). The current normal and
 * the centre pixel are printed for each case.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "zero_normal"

static void quad(const char *name)
{
    glBegin(GL_QUADS);
    glVertex3f(-0.83f, -0.79f, 0.0f);
    glVertex3f(0.81f, -0.79f, 0.0f);
    glVertex3f(0.81f, 0.77f, 0.0f);
    glVertex3f(-0.83f, 0.77f, 0.0f);
    glEnd();
    sg_snapshot(name, 64, 64);
    print_pixel(OUT, name, 32, 32);
}

static void set_mode(int mode)
{
    if (mode == 1)
        glEnable(GL_RESCALE_NORMAL);
    else
        glDisable(GL_RESCALE_NORMAL);
    if (mode == 2)
        glEnable(GL_NORMALIZE);
    else
        glDisable(GL_NORMALIZE);
}

static int clampi(double v, double lo, double hi)
{
    if (v < lo)
        v = lo;
    if (v > hi)
        v = hi;
    return (int)v;
}

/* sphere with normals quantized: kind 0 = byte, 1 = short, 2 = int */
static void quant_vertex(double lat, double lon, int kind)
{
    double n[3];
    int k;
    n[0] = cos(lat) * sin(lon);
    n[1] = sin(lat);
    n[2] = cos(lat) * cos(lon);
    if (kind == 0) {
        GLbyte b[3];
        for (k = 0; k < 3; k++)
            b[k] = (GLbyte)clampi(floor((n[k] * 255.0 - 1.0) / 2.0 + 0.5), -128, 127);
        glNormal3bv(b);
    } else if (kind == 1) {
        GLshort s[3];
        for (k = 0; k < 3; k++)
            s[k] = (GLshort)clampi(floor((n[k] * 65535.0 - 1.0) / 2.0 + 0.5), -32768, 32767);
        glNormal3sv(s);
    } else {
        GLint iv[3];
        for (k = 0; k < 3; k++)
            iv[k] = (GLint)clampi(floor(n[k] * 2147483647.0), -2147483647.0, 2147483647.0);
        glNormal3iv(iv);
    }
    glVertex3f((GLfloat)(n[0] * 0.97), (GLfloat)(n[1] * 0.97), (GLfloat)(n[2] * 0.97));
}

static void quant_sphere(int kind)
{
    int i, j;
    const int slices = 40, stacks = 20;
    for (j = 0; j < stacks; j++) {
        double a0 = PI * j / stacks - PI / 2, a1 = PI * (j + 1) / stacks - PI / 2;
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= slices; i++) {
            double p = 2 * PI * i / slices;
            quant_vertex(a1, p, kind);
            quant_vertex(a0, p, kind);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const char *modes[3] = {"plain", "rescale", "normalize"};
    char name[96];
    int m;

    sg_init(argc, argv);
    setup_ortho(64, 64, -1.23, 1.19, -1.21, 1.17);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.2f, 1.0f, 0.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    mat4(GL_FRONT, GL_EMISSION, 0.05f, 0.0f, 0.1f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);

    /* zero normal: ambient + emission only, whatever the mode (shininess 0 makes any specular obvious) */
    for (m = 0; m < 3; m++) {
        set_mode(m);
        clear();
        glNormal3f(0.0f, 0.0f, 0.0f);
        snprintf(name, sizeof name, "zero_normal_%s", modes[m]);
        quad(name);
    }
    sg_getf(OUT, "GL_CURRENT_NORMAL after glNormal3f(0,0,0)", GL_CURRENT_NORMAL, 3);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);

    /* integer forms of the zero normal: not zero */
    for (m = 0; m < 3; m += 2) {
        set_mode(m);
        clear();
        glNormal3b(0, 0, 0);
        snprintf(name, sizeof name, "normal3b_000_%s", modes[m]);
        quad(name);
        clear();
        glNormal3s(0, 0, 0);
        snprintf(name, sizeof name, "normal3s_000_%s", modes[m]);
        quad(name);
        clear();
        glNormal3i(0, 0, 0);
        snprintf(name, sizeof name, "normal3i_000_%s", modes[m]);
        quad(name);
    }
    glNormal3b(0, 0, 0);
    sg_getf(OUT, "glNormal3b(0,0,0)", GL_CURRENT_NORMAL, 3);
    glNormal3s(0, 0, 0);
    sg_getf(OUT, "glNormal3s(0,0,0)", GL_CURRENT_NORMAL, 3);
    glNormal3i(0, 0, 0);
    sg_getf(OUT, "glNormal3i(0,0,0)", GL_CURRENT_NORMAL, 3);
    glNormal3b(127, -128, 64);
    sg_getf(OUT, "glNormal3b(127,-128,64)", GL_CURRENT_NORMAL, 3);
    glNormal3s(32767, -32768, 16384);
    sg_getf(OUT, "glNormal3s(32767,-32768,16384)", GL_CURRENT_NORMAL, 3);
    glNormal3i(2147483647, -2147483647 - 1, 1073741824);
    sg_getf(OUT, "glNormal3i(INT_MAX,INT_MIN,2^30)", GL_CURRENT_NORMAL, 3);
    glNormal3d(0.1, -0.2, 0.3);
    sg_getf(OUT, "glNormal3d(0.1,-0.2,0.3)", GL_CURRENT_NORMAL, 3);

    /* lit quads with integer normals (no normalization): the mapped lengths show in the diffuse term */
    set_mode(0);
    mat4(GL_FRONT, GL_SPECULAR, 0.2f, 0.2f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
    clear();
    glNormal3b(20, 13, 127);
    quad("normal3b_20_13_127");
    clear();
    glNormal3b(20, 13, 60);
    quad("normal3b_20_13_60");
    clear();
    glNormal3s(5000, 3000, 30000);
    quad("normal3s_5000_3000_30000");
    clear();
    glNormal3i(400000000, 300000000, 2000000000);
    quad("normal3i_4e8_3e8_2e9");

    /* spheres with quantized normals */
    clear();
    quant_sphere(0);
    sg_snapshot("sphere_normal3bv", 64, 64);
    clear();
    quant_sphere(1);
    sg_snapshot("sphere_normal3sv", 64, 64);
    clear();
    quant_sphere(2);
    sg_snapshot("sphere_normal3iv", 64, 64);
    set_mode(2);
    clear();
    quant_sphere(0);
    sg_snapshot("sphere_normal3bv_normalize", 64, 64);
    return 0;
}
