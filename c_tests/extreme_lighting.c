/* extreme_lighting: lighting and colours at the ends of their ranges, where Mesa is stable (unit or zero normals,
 * finite attenuation, no cone-boundary ties).
 * Zero normal: glNormal3f(0,0,0) with and without GL_NORMALIZE and GL_RESCALE_NORMAL, combined with a specular
 * material of shininess 0 (n.l = 0, so no specular even though 0^0 = 1), a local viewer, a positional spot light,
 * separate specular colour and two-sided lighting on a back face: only emission and ambient remain.
 * Shininess 0 and 128: a strip whose normals sweep through the half vector, per-vertex lit.
 * Spot cutoff 90 (a half space; exponent 0 and 128) and 180 (no cone: exponent 128 and a spot direction pointing
 * away change nothing), on a fine grid whose vertices avoid the cone boundary.
 * Colours below 0 and above 1: unlit vertex colours (-1, 2, 0.5, 3), 1e30, -1e30 and inf are clamped per vertex
 * before interpolation; lit with material values > 1 and < 0, a negative light, a scene ambient of 10, and colour
 * material tracking (3, -2, 0.5, 1).
 * Huge but finite light values: diffuse 1e30 (saturates), attenuation 1e30 (everything dark but ambient), a light
 * 1e15 away.
 * Centre pixels are printed for every case.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#define OUT "lighting"
#define W 48
#define H 48

static void centre(const char *label)
{
    unsigned char px[4] = {0, 0, 0, 0};
    glReadPixels(W / 2, H / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sg_text(OUT, "%s: %d %d %d %d (error 0x%04x)\n", label, px[0], px[1], px[2], px[3], (unsigned)glGetError());
}

/* A quad over most of the window at z = 0, all four vertices with normal n, counter-clockwise unless `cw`. */
static void quad(GLfloat nx, GLfloat ny, GLfloat nz, int cw)
{
    static const GLfloat xy[4][2] = {{-0.9f, -0.9f}, {0.9f, -0.9f}, {0.9f, 0.9f}, {-0.9f, 0.9f}};
    int k;
    glBegin(GL_QUADS);
    glNormal3f(nx, ny, nz);
    for (k = 0; k < 4; k++) {
        int i = cw ? 3 - k : k;
        glVertex3f(xy[i][0], xy[i][1], 0.0f);
    }
    glEnd();
}

static void reset_lighting(void)
{
    static const GLfloat pos[4] = {0.3f, 0.4f, 1.0f, 0.0f};
    static const GLfloat white[4] = {1, 1, 1, 1};
    static const GLfloat black[4] = {0, 0, 0, 1};
    static const GLfloat amb[4] = {0.2f, 0.2f, 0.2f, 1};
    static const GLfloat dif[4] = {0.8f, 0.8f, 0.8f, 1};
    static const GLfloat dir[3] = {0, 0, -1};
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    glDisable(GL_COLOR_MATERIAL);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT0, GL_AMBIENT, black);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, black);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
}

static void shot(const char *name)
{
    sg_snapshot(name, W, H);
    centre(name);
}

static void zero_normal_cases(void)
{
    static const GLfloat spec[4] = {0.9f, 0.7f, 0.5f, 1};
    static const GLfloat emis[4] = {0.1f, 0.0f, 0.05f, 1};
    static const GLfloat spot_pos[4] = {0.2f, 0.1f, 2.0f, 1.0f};
    static const GLfloat back_dif[4] = {0.2f, 0.9f, 0.4f, 1};
    int mode;
    for (mode = 0; mode < 4; mode++) {
        char name[64];
        reset_lighting();
        if (mode & 1)
            glEnable(GL_NORMALIZE);
        if (mode & 2)
            glEnable(GL_RESCALE_NORMAL);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
        glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, emis);
        glClear(GL_COLOR_BUFFER_BIT);
        quad(0.0f, 0.0f, 0.0f, 0);
        snprintf(name, sizeof name, "zero_normal_%s%s", mode & 1 ? "normalize" : "plain", mode & 2 ? "_rescale" : "");
        shot(name);
    }
    /* With a local viewer, a positional spot light, separate specular, shininess 0. */
    reset_lighting();
    glEnable(GL_NORMALIZE);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glLightfv(GL_LIGHT0, GL_POSITION, spot_pos);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    quad(0.0f, 0.0f, 0.0f, 0);
    shot("zero_normal_spot_local_separate");
    /* Two-sided, a clockwise (back-facing) quad: -n is still 0. */
    reset_lighting();
    glEnable(GL_NORMALIZE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glMaterialfv(GL_BACK, GL_DIFFUSE, back_dif);
    glMaterialfv(GL_BACK, GL_AMBIENT, back_dif);
    glClear(GL_COLOR_BUFFER_BIT);
    quad(0.0f, 0.0f, 0.0f, 1);
    shot("zero_normal_two_side_back");
}

/* A strip across the window whose normals tilt from -60 to +60 degrees about y, so the highlight is swept. */
static void sweep(GLfloat shininess, const char *name)
{
    static const GLfloat spec[4] = {1.0f, 0.8f, 0.6f, 1};
    static const GLfloat dif[4] = {0.2f, 0.3f, 0.5f, 1};
    int i;
    reset_lighting();
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 40; i++) {
        double t = i / 40.0;
        double a = (t * 2.0 - 1.0) * 60.0 * 3.14159265358979323846 / 180.0 + 0.00731;
        glNormal3f((GLfloat)sin(a), 0.0f, (GLfloat)cos(a));
        glVertex3f((GLfloat)(t * 1.8 - 0.9), -0.9f, 0.0f);
        glVertex3f((GLfloat)(t * 1.8 - 0.9), 0.9f, 0.0f);
    }
    glEnd();
    shot(name);
}

/* A grid on the plane z = -1 lit by a spot at the origin whose axis lies in the plane's direction (+x), so the
 * cone boundary (90 degrees) crosses the grid at x = 0; grid x values avoid 0. */
static void spot_grid(GLfloat cutoff, GLfloat exponent, int away, const char *name)
{
    static const GLfloat pos[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    GLfloat dir[3] = {1.0f, 0.0f, 0.0f};
    int i, j;
    reset_lighting();
    if (away)
        dir[0] = -1.0f;
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (j = 0; j < 12; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= 12; i++) {
            GLfloat x = -0.9f + 1.8f * (GLfloat)i / 12.0f + 0.0137f;
            glNormal3f(0.0f, 0.0f, 1.0f);
            glVertex3f(x, -0.9f + 0.15f * (GLfloat)(j + 1), -0.5f);
            glVertex3f(x, -0.9f + 0.15f * (GLfloat)j, -0.5f);
        }
        glEnd();
    }
    shot(name);
}

static void unlit_colours(void)
{
    float zero = 0.0f;
    float inf = 1.0f / zero;
    glDisable(GL_LIGHTING);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor4f(-1.0f, 2.0f, 0.5f, 3.0f);
    glVertex2f(-0.9f, -0.9f);
    glColor4f(2.0f, -1.0f, 0.0f, -1.0f);
    glVertex2f(0.9f, -0.87f);
    glColor4f(0.5f, 0.5f, 3.0f, 1.0f);
    glVertex2f(-0.87f, 0.9f);
    glColor4f(1e30f, -1e30f, 1e30f, 1e30f);
    glVertex2f(0.9f, -0.81f);
    glColor4f(inf, -inf, 0.25f, inf);
    glVertex2f(0.9f, 0.9f);
    glColor4f(-0.5f, 1.5f, -inf, 1.0f);
    glVertex2f(-0.83f, 0.9f);
    glEnd();
    shot("unlit_out_of_range");
    glShadeModel(GL_FLAT);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glColor4f(5.0f, -5.0f, 0.5f, 1.0f);
    glVertex2f(-0.9f, -0.9f);
    glVertex2f(0.9f, -0.9f);
    glVertex2f(0.9f, 0.9f);
    glColor4f(-3.0f, 1e20f, 1.0001f, 2.0f);
    glVertex2f(-0.9f, 0.9f);
    glEnd();
    glShadeModel(GL_SMOOTH);
    shot("unlit_flat_out_of_range");
}

static void lit_colours(void)
{
    static const GLfloat big_dif[4] = {2.5f, 0.3f, -0.7f, 1};
    static const GLfloat neg_emis[4] = {-0.5f, 0.2f, 0.9f, 1};
    static const GLfloat neg_light[4] = {-1.0f, 0.5f, 2.0f, 1};
    static const GLfloat scene10[4] = {10.0f, -10.0f, 0.1f, 1};
    reset_lighting();
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, big_dif);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, neg_emis);
    glClear(GL_COLOR_BUFFER_BIT);
    quad(0.0f, 0.0f, 1.0f, 0);
    shot("lit_material_out_of_range");
    glLightfv(GL_LIGHT0, GL_DIFFUSE, neg_light);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, scene10);
    glClear(GL_COLOR_BUFFER_BIT);
    quad(0.0f, 0.0f, 1.0f, 0);
    shot("lit_negative_light_scene_ambient_10");
    reset_lighting();
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glColor4f(3.0f, -2.0f, 0.5f, 1.0f);
    glVertex2f(-0.9f, -0.9f);
    glColor4f(-1.0f, 4.0f, 0.25f, 2.0f);
    glVertex2f(0.9f, -0.9f);
    glColor4f(0.5f, 0.5f, -3.0f, -1.0f);
    glVertex2f(0.0f, 0.9f);
    glEnd();
    glDisable(GL_COLOR_MATERIAL);
    shot("lit_colour_material_out_of_range");
}

static void huge_light_values(void)
{
    static const GLfloat huge[4] = {1e30f, 0.25f, 0.0f, 1};
    static const GLfloat far_pos[4] = {0.0f, 0.0f, 1e15f, 1.0f};
    reset_lighting();
    glLightfv(GL_LIGHT0, GL_DIFFUSE, huge);
    glClear(GL_COLOR_BUFFER_BIT);
    quad(0.0f, 0.0f, 1.0f, 0);
    shot("light_diffuse_1e30");
    reset_lighting();
    glLightfv(GL_LIGHT0, GL_POSITION, far_pos);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1e30f);
    glClear(GL_COLOR_BUFFER_BIT);
    quad(0.0f, 0.0f, 1.0f, 0);
    shot("attenuation_1e30");
    reset_lighting();
    glLightfv(GL_LIGHT0, GL_POSITION, far_pos);
    glClear(GL_COLOR_BUFFER_BIT);
    quad(0.6f, 0.0f, 0.8f, 0);
    shot("light_1e15_away");
}

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    sg_make_context(W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    zero_normal_cases();
    sweep(0.0f, "shininess_0");
    sweep(128.0f, "shininess_128");
    sweep(127.9999f, "shininess_127_9999");
    spot_grid(90.0f, 0.0f, 0, "spot_90_exp_0");
    spot_grid(90.0f, 128.0f, 0, "spot_90_exp_128");
    spot_grid(180.0f, 128.0f, 0, "spot_180_exp_128");
    spot_grid(180.0f, 128.0f, 1, "spot_180_exp_128_away");
    unlit_colours();
    lit_colours();
    huge_light_values();
    sg_err(OUT, "final error");
    return 0;
}
