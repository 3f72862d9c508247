/* light_color_material: every glColorMaterial mode (EMISSION, AMBIENT, DIFFUSE, SPECULAR, AMBIENT_AND_DIFFUSE) with
 * every face (FRONT, BACK, FRONT_AND_BACK), per-vertex colours. Two-sided lighting is on; each image has a
 * front-facing patch on the left and a back-facing patch (CW, normals toward the viewer after the flip) on the right,
 * both with a dome normal field, colour gradients and varying alpha, so the image shows which face's material
 * follows the colour. The base materials differ per face. After each glEnable(GL_COLOR_MATERIAL) the tracked
 * material of both faces is printed (it equals the current colour), and again after drawing (the last vertex
 * colour). Also: glMaterial on a tracked attribute is ignored while COLOR_MATERIAL is on, the material keeps the
 * colour after glDisable, colours outside [0,1] are stored unclamped, and COLOR_MATERIAL_FACE/PARAMETER read back.
 * Avoided Mesa bugs: glMaterial is never followed by glEnable(GL_COLOR_MATERIAL) without a query in between, and
 * BACK-only AMBIENT/DIFFUSE/SPECULAR/AMBIENT_AND_DIFFUSE are drawn one-sided (Mesa renders those back faces wrongly).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "color_material"

static void vertex_colour(double u, double v)
{
    glColor4f((GLfloat)(0.15 + 0.85 * u), (GLfloat)(0.9 - 0.7 * v), (GLfloat)(0.3 + 0.5 * u * v),
              (GLfloat)(0.4 + 0.6 * v));
}

/* A patch from x0 to x1 (y in [-0.97, 1.01]); back = 1: wound CW with normals toward -z, so that with two-sided
 * lighting the flipped normal faces the viewer. */
static void patch(double x0, double x1, int back)
{
    const int nx = 10, ny = 20;
    int i, j, k;
    for (j = 0; j < ny; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= nx; i++) {
            double u = (double)i / nx, x = x0 + (x1 - x0) * u, xc = x - 0.5 * (x0 + x1);
            for (k = 0; k < 2; k++) {
                int jj = back ? j + k : j + 1 - k;
                double v = (double)jj / ny, y = -0.97 + 1.98 * v;
                double nx_ = 1.4 * xc, ny_ = 0.9 * y, len = sqrt(nx_ * nx_ + ny_ * ny_ + 1.0);
                GLfloat s = back ? -1.0f : 1.0f;
                vertex_colour(u, v);
                glNormal3f(s * (GLfloat)(nx_ / len), s * (GLfloat)(ny_ / len), s * (GLfloat)(1.0 / len));
                glVertex3f((GLfloat)x, (GLfloat)y, 0.0f);
            }
        }
        glEnd();
    }
}

static void base_materials(void)
{
    mat4(GL_FRONT, GL_AMBIENT, 0.1f, 0.1f, 0.1f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.2f, 0.2f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    mat4(GL_BACK, GL_AMBIENT, 0.0f, 0.1f, 0.2f, 1.0f);
    mat4(GL_BACK, GL_DIFFUSE, 0.1f, 0.2f, 0.5f, 1.0f);
    mat4(GL_BACK, GL_SPECULAR, 0.5f, 0.2f, 0.2f, 1.0f);
    mat4(GL_BACK, GL_EMISSION, 0.0f, 0.0f, 0.05f, 1.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 8.0f);
    /* A query between glMaterial and glEnable(GL_COLOR_MATERIAL): without it Mesa 22.3 keeps the glMaterial value
     * after the glEnable until the colour next changes (see the reference's list of unstable cases). */
    {
        GLfloat v[4];
        glGetMaterialfv(GL_BACK, GL_SHININESS, v);
    }
}

static void print_tracked(const char *when, GLenum mode)
{
    char label[128];
    GLenum pn[2];
    int n = 1, k;
    pn[0] = mode;
    if (mode == GL_AMBIENT_AND_DIFFUSE) {
        pn[0] = GL_AMBIENT;
        pn[1] = GL_DIFFUSE;
        n = 2;
    }
    for (k = 0; k < n; k++) {
        snprintf(label, sizeof label, "  %s front 0x%04x", when, (unsigned)pn[k]);
        print_material(OUT, label, GL_FRONT, pn[k], 4);
        snprintf(label, sizeof label, "  %s back  0x%04x", when, (unsigned)pn[k]);
        print_material(OUT, label, GL_BACK, pn[k], 4);
    }
}

int main(int argc, char **argv)
{
    static const GLenum modes[5] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE};
    static const char *mode_names[5] = {"emission", "ambient", "diffuse", "specular", "ambient_and_diffuse"};
    static const GLenum faces[3] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
    static const char *face_names[3] = {"front", "back", "front_and_back"};
    GLint iv[2];
    GLfloat scene_ambient[4] = {0.4f, 0.4f, 0.4f, 1.0f};
    char name[96];
    int m, f, unstable;

    sg_init(argc, argv);
    setup_ortho(64, 64, -1.23, 1.19, -1.21, 1.17);
    glDisable(GL_CULL_FACE);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.2f, 0.3f, 1.0f, 0.0f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, scene_ambient);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);

    iv[0] = iv[1] = -777;
    glGetIntegerv(GL_COLOR_MATERIAL_FACE, &iv[0]);
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &iv[1]);
    sg_text(OUT, "defaults: face 0x%04x parameter 0x%04x enabled %d\n", (unsigned)iv[0], (unsigned)iv[1],
            (int)glIsEnabled(GL_COLOR_MATERIAL));

    /* reference: no colour material */
    base_materials();
    clear();
    patch(-1.03, -0.05, 0);
    patch(0.07, 0.99, 1);
    sg_snapshot("no_color_material", 64, 64);

    for (m = 0; m < 5; m++) {
        for (f = 0; f < 3; f++) {
            base_materials();
            glColor4f(0.9f, 0.6f, 0.3f, 0.8f);
            glColorMaterial(faces[f], modes[m]);
            glEnable(GL_COLOR_MATERIAL);
            iv[0] = iv[1] = -777;
            glGetIntegerv(GL_COLOR_MATERIAL_FACE, &iv[0]);
            glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &iv[1]);
            /* Mesa 22.3.6 renders back faces wrongly when only the BACK ambient, diffuse or specular tracks the
             * colour (only red is right, and llvmpipe and softpipe differ), so those cases are drawn one-sided: the
             * back material is then unused and the text shows it following the colour. */
            unstable = faces[f] == GL_BACK && modes[m] != GL_EMISSION;
            glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, unstable ? GL_FALSE : GL_TRUE);
            snprintf(name, sizeof name, "%s_%s%s", mode_names[m], face_names[f], unstable ? "_one_sided" : "");
            sg_text(OUT, "%s: face 0x%04x parameter 0x%04x\n", name, (unsigned)iv[0], (unsigned)iv[1]);
            print_tracked("after enable", modes[m]);
            clear();
            patch(-1.03, -0.05, 0);
            patch(0.07, 0.99, 1);
            sg_snapshot(name, 64, 64);
            print_tracked("after drawing", modes[m]);
            glDisable(GL_COLOR_MATERIAL);
        }
    }
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);

    /* glMaterial on a tracked attribute is ignored while COLOR_MATERIAL is on */
    base_materials();
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    print_material(OUT, "tracked diffuse after enable", GL_FRONT, GL_DIFFUSE, 4);
    mat4(GL_FRONT, GL_DIFFUSE, 0.1f, 0.2f, 0.3f, 1.0f);
    print_material(OUT, "after glMaterial(FRONT, DIFFUSE) while tracked", GL_FRONT, GL_DIFFUSE, 4);
    mat4(GL_FRONT, GL_SPECULAR, 0.7f, 0.6f, 0.5f, 1.0f);
    print_material(OUT, "untracked specular set while enabled", GL_FRONT, GL_SPECULAR, 4);
    glColor4f(2.0f, -1.0f, 0.5f, 1.0f);
    print_material(OUT, "after glColor4f(2,-1,0.5,1) front", GL_FRONT, GL_DIFFUSE, 4);
    print_material(OUT, "after glColor4f(2,-1,0.5,1) back", GL_BACK, GL_DIFFUSE, 4);
    clear();
    patch(-1.03, -0.05, 0);
    patch(0.07, 0.99, 1);
    glColor4f(0.6f, 0.7f, 0.8f, 1.0f);
    glDisable(GL_COLOR_MATERIAL);
    print_material(OUT, "after glDisable (last colour kept)", GL_FRONT, GL_DIFFUSE, 4);
    glColor4f(0.0f, 0.0f, 0.0f, 1.0f);
    print_material(OUT, "glColor after glDisable (no effect)", GL_FRONT, GL_DIFFUSE, 4);
    /* the material now stays fixed: the patches are drawn with one diffuse colour */
    clear();
    patch(-1.03, -0.05, 0);
    patch(0.07, 0.99, 1);
    sg_snapshot("after_disable_material_kept", 64, 64);
    return 0;
}
