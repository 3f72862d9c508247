/* light_material_begin_end: glMaterial between glBegin and glEnd (allowed, no error). A triangle strip whose diffuse
 * colour changes between vertices (every vertex, every other vertex), smooth and flat (flat takes the provoking
 * vertex's lit colour, so the material in effect at that vertex); a quad strip changing specular and shininess per
 * vertex pair; emission changing inside a triangle fan; the back material changing inside a strip drawn back-facing
 * with two-sided lighting; and a GL_FRONT-only change that leaves the back untouched. glGetError after each glEnd
 * and glGetMaterialfv after the primitive (the last value sticks) are printed. Not asserted: per-vertex GL_BACK-only
 * ambient/diffuse/specular (Mesa 22.3.6 draws wrong colours there and llvmpipe and softpipe disagree); the
 * back-only strip changes the emission instead, and a FRONT_AND_BACK strip changes the diffuse; and FRONT-only
 * per-vertex changes on back faces after a FRONT_AND_BACK per-vertex primitive (Mesa then applies them to the back).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "material_begin_end"

static const GLfloat palette[6][4] = {
    {0.9f, 0.2f, 0.2f, 1.0f}, {0.2f, 0.8f, 0.3f, 1.0f}, {0.2f, 0.3f, 0.9f, 1.0f},
    {0.9f, 0.8f, 0.1f, 1.0f}, {0.7f, 0.2f, 0.8f, 1.0f}, {0.1f, 0.8f, 0.8f, 1.0f},
};

/* A horizontal strip of 2*(n+1) vertices from x = -1.03 to 0.99, y in [y0, y1], with dome normals. `every`:
 * glMaterial(face, pname) before every `every`-th vertex (0: never). back = 1 winds it CW with normals to -z. */
static void strip(double y0, double y1, int n, GLenum face, GLenum pname, int every, int back)
{
    int i, k, c = 0;
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= n; i++) {
        double x = -1.03 + 2.02 * i / n;
        for (k = 0; k < 2; k++) {
            double y = (k == back) ? y1 : y0;
            double nx = 0.8 * x, ny = 0.8 * y, len = sqrt(nx * nx + ny * ny + 1.0);
            GLfloat s = back ? -1.0f : 1.0f;
            if (every && (2 * i + k) % every == 0)
                glMaterialfv(face, pname, palette[c++ % 6]);
            glNormal3f(s * (GLfloat)(nx / len), s * (GLfloat)(ny / len), s * (GLfloat)(1.0 / len));
            glVertex3f((GLfloat)x, (GLfloat)y, 0.0f);
        }
    }
    glEnd();
    sg_err(OUT, "glGetError after the strip");
}

static void reset(void)
{
    mat4(GL_FRONT_AND_BACK, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);
}

int main(int argc, char **argv)
{
    int i;

    sg_init(argc, argv);
    setup_ortho(64, 64, -1.23, 1.19, -1.21, 1.17);
    glDisable(GL_CULL_FACE);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.2f, 0.3f, 1.0f, 0.0f);

    /* diffuse per vertex and per vertex pair, smooth and flat */
    clear();
    strip(0.51, 0.97, 9, GL_FRONT, GL_DIFFUSE, 1, 0);
    strip(0.01, 0.43, 9, GL_FRONT, GL_DIFFUSE, 2, 0);
    glShadeModel(GL_FLAT);
    strip(-0.47, -0.07, 9, GL_FRONT, GL_DIFFUSE, 1, 0);
    strip(-0.95, -0.55, 9, GL_FRONT, GL_DIFFUSE, 3, 0);
    glShadeModel(GL_SMOOTH);
    sg_snapshot("strip_diffuse_changes", 64, 64);
    print_material(OUT, "front diffuse after the strips", GL_FRONT, GL_DIFFUSE, 4);
    print_material(OUT, "back diffuse after the strips (FRONT only was set)", GL_BACK, GL_DIFFUSE, 4);

    /* specular and shininess per vertex pair in a quad strip */
    reset();
    mat4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.25f, 0.2f, 1.0f);
    clear();
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 8; i++) {
        double x = -1.03 + 2.02 * i / 8;
        GLfloat sh = (GLfloat)(i * 16);
        GLfloat sp[4];
        double len;
        sp[0] = 0.7f * palette[i % 6][0];
        sp[1] = 0.7f * palette[i % 6][1];
        sp[2] = 0.7f * palette[i % 6][2];
        sp[3] = 1.0f;
        glMaterialfv(GL_FRONT, GL_SPECULAR, sp);
        glMaterialf(GL_FRONT, GL_SHININESS, sh);
        len = sqrt(0.36 * x * x + 0.0225 + 1.0);
        glNormal3f((GLfloat)(0.6 * x / len), (GLfloat)(0.15 / len), (GLfloat)(1.0 / len));
        glVertex3f((GLfloat)x, 0.8f, 0.0f);
        glVertex3f((GLfloat)x, -0.8f, 0.0f);
    }
    glEnd();
    sg_err(OUT, "glGetError after the quad strip");
    sg_snapshot("quad_strip_specular_shininess", 64, 64);
    print_material(OUT, "front specular after the quad strip", GL_FRONT, GL_SPECULAR, 4);
    print_material(OUT, "front shininess after the quad strip", GL_FRONT, GL_SHININESS, 1);

    /* emission changing inside a fan */
    reset();
    mat4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1.0f);
    clear();
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_TRIANGLE_FAN);
    glMaterialfv(GL_FRONT, GL_EMISSION, palette[5]);
    glVertex3f(0.013f, -0.021f, 0.0f);
    for (i = 0; i <= 12; i++) {
        double a = 2 * PI * i / 12 + 0.07;
        GLfloat e[4];
        e[0] = palette[i % 6][0] * 0.6f;
        e[1] = palette[i % 6][1] * 0.6f;
        e[2] = palette[i % 6][2] * 0.6f;
        e[3] = 1.0f;
        glMaterialfv(GL_FRONT, GL_EMISSION, e);
        glVertex3f((GLfloat)(0.97 * cos(a)), (GLfloat)(0.97 * sin(a)), 0.0f);
    }
    glEnd();
    sg_err(OUT, "glGetError after the fan");
    sg_snapshot("fan_emission_changes", 64, 64);
    print_material(OUT, "front emission after the fan", GL_FRONT, GL_EMISSION, 4);

    /* the back material changing inside back-facing strips, two-sided lighting */
    reset();
    mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    clear();
    /* (per-vertex GL_BACK-only diffuse is not asserted: Mesa 22.3.6 renders it wrongly, see the header) */
    strip(0.31, 0.97, 9, GL_BACK, GL_EMISSION, 1, 1);
    /* FRONT-only changes on back faces: the back material stays. (Drawn before the FRONT_AND_BACK strip: after a
     * primitive with per-vertex FRONT_AND_BACK materials, Mesa 22.3.6 wrongly applies later FRONT-only per-vertex
     * changes to back faces too.) */
    strip(-0.95, -0.41, 9, GL_FRONT, GL_DIFFUSE, 1, 1);
    strip(-0.33, 0.23, 9, GL_FRONT_AND_BACK, GL_DIFFUSE, 2, 1);
    sg_snapshot("back_faces_back_material_changes", 64, 64);
    print_material(OUT, "front diffuse after the back strips", GL_FRONT, GL_DIFFUSE, 4);
    print_material(OUT, "back diffuse after the back strips", GL_BACK, GL_DIFFUSE, 4);
    print_material(OUT, "back emission after the back strips", GL_BACK, GL_EMISSION, 4);
    print_material(OUT, "front emission after the back strips", GL_FRONT, GL_EMISSION, 4);
    return 0;
}
