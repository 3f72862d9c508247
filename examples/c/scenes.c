/* scenes.c: the figures softgl's main job renders, written against the standard OpenGL 1.1 / GLU / OSMesa API.
 * Built against softgl (and, when installed, against Mesa's OSMesa for comparison) by examples/gallery.rs.
 * Usage: scenes OUTPUT_DIR   -- writes one binary PAM (top row first) per figure. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pam.h"

#define W 320
#define H 240

static unsigned char buf[W * H * 4];
static const char *dir;

static void save(const char *name)
{
    char path[1024];
    glFinish();
    snprintf(path, sizeof path, "%s/%s.pam", dir, name);
    if (write_pam(path, buf, W, H))
        exit(2);
}

/* A unit cube centred at the origin with a colour per vertex (corner colour = its position in RGB space). */
static void cube(void)
{
    static const GLfloat v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                    {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    int i, k;
    glBegin(GL_QUADS);
    for (i = 0; i < 6; i++)
        for (k = 0; k < 4; k++) {
            const GLfloat *p = v[f[i][k]];
            glColor3f(0.5f + 0.45f * p[0], 0.5f + 0.45f * p[1], 0.5f + 0.45f * p[2]);
            glVertex3fv(p);
        }
    glEnd();
}

static void wire_cube(void)
{
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    cube();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

static void begin_frame(void)
{
    glClearColor(0.08f, 0.09f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* A row of cubes seen in orthographic (left) and perspective (right) projection. */
static void projections(void)
{
    int half, i;
    begin_frame();
    for (half = 0; half < 2; half++) {
        glViewport(half * W / 2, 0, W / 2, H);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        if (half == 0)
            glOrtho(-4.0, 4.0, -6.0, 6.0, 1.0, 40.0);
        else
            gluPerspective(40.0, (double)(W / 2) / H, 1.0, 40.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        gluLookAt(6.0, 5.0, 9.0, 0.0, 0.0, -4.0, 0.0, 1.0, 0.0);
        for (i = 0; i < 4; i++) {
            glPushMatrix();
            glTranslatef(0.0f, 0.0f, -4.0f * (GLfloat)i + 2.0f);
            glScalef(0.8f, 0.8f, 0.8f);
            cube();
            glPopMatrix();
        }
    }
    glViewport(0, 0, W, H);
    save("projections");
}

/* One-, two- and three-point perspective of the same cube (one, two, three vanishing points). */
static void vanishing_points(void)
{
    int k;
    begin_frame();
    for (k = 0; k < 3; k++) {
        glViewport(k * W / 3, 0, W / 3, H);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(60.0, (double)(W / 3) / H, 0.5, 30.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslatef(0.0f, 0.0f, -4.0f);
        if (k >= 1)
            glRotatef(35.0f, 0.0f, 1.0f, 0.0f);
        if (k >= 2)
            glRotatef(28.0f, 1.0f, 0.0f, 0.0f);
        wire_cube();
    }
    glViewport(0, 0, W, H);
    save("vanishing_points");
}

/* The three orthographic views of CAD: front, top and side of an L-shaped part. */
static void cad_views(void)
{
    static const GLfloat rot[3][4] = {{0, 1, 0, 0}, {90, 1, 0, 0}, {-90, 0, 1, 0}};
    int k;
    begin_frame();
    for (k = 0; k < 3; k++) {
        glViewport(k * W / 3, H / 4, W / 3, W / 3);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-2.2, 2.2, -2.2, 2.2, -10.0, 10.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glRotatef(rot[k][0], rot[k][1], rot[k][2], rot[k][3]);
        glPushMatrix();
        glScalef(1.5f, 0.5f, 1.0f);
        glTranslatef(0.0f, -1.0f, 0.0f);
        cube();
        glPopMatrix();
        glPushMatrix();
        glTranslatef(-1.0f, 0.5f, 0.0f);
        glScalef(0.5f, 1.0f, 1.0f);
        cube();
        glPopMatrix();
    }
    glViewport(0, 0, W, H);
    save("cad_views");
}

/* Every primitive type, smooth-shaded, then the same flat-shaded. */
static void primitives(void)
{
    static const GLenum modes[10] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES,
                                     GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
    int m, i, flat;
    begin_frame();
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 10.0, 0.0, 4.0);
    glMatrixMode(GL_MODELVIEW);
    glPointSize(3.0f);
    glLineWidth(2.0f);
    for (flat = 0; flat < 2; flat++) {
        glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
        for (m = 0; m < 10; m++) {
            GLfloat x0 = (GLfloat)m + 0.1f, y0 = flat ? 0.2f : 2.2f;
            glBegin(modes[m]);
            for (i = 0; i < 6; i++) {
                GLfloat a = 6.2831853f * (GLfloat)i / 6.0f;
                glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), (GLfloat)i / 5.0f);
                if (modes[m] == GL_QUAD_STRIP || modes[m] == GL_TRIANGLE_STRIP)
                    glVertex2f(x0 + 0.8f * (GLfloat)(i / 2) / 2.0f, y0 + 1.6f * (GLfloat)(i % 2));
                else
                    glVertex2f(x0 + 0.4f + 0.38f * cosf(a), y0 + 0.8f + 0.75f * sinf(a));
            }
            glEnd();
        }
    }
    glShadeModel(GL_SMOOTH);
    glPointSize(1.0f);
    glLineWidth(1.0f);
    save("primitives");
}

/* A unit sphere of `slices` x `stacks` quads with per-vertex normals. */
static void sphere(int slices, int stacks)
{
    int i, j;
    for (j = 0; j < stacks; j++) {
        float t0 = 3.14159265f * (float)j / (float)stacks - 1.5707963f;
        float t1 = 3.14159265f * (float)(j + 1) / (float)stacks - 1.5707963f;
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= slices; i++) {
            float p = 6.2831853f * (float)i / (float)slices;
            float x0 = cosf(t0) * cosf(p), y0 = sinf(t0), z0 = cosf(t0) * sinf(p);
            float x1 = cosf(t1) * cosf(p), y1 = sinf(t1), z1 = cosf(t1) * sinf(p);
            glNormal3f(x1, y1, z1);
            glVertex3f(x1, y1, z1);
            glNormal3f(x0, y0, z0);
            glVertex3f(x0, y0, z0);
        }
        glEnd();
    }
}

/* A row of lit spheres, sphere k given material (ambient a[k], diffuse d[k], specular s[k], shininess n[k]). */
static void sphere_row(const char *name, int count, const float *a, const float *d, const float *s, const float *n)
{
    static const GLfloat light_pos[4] = {-1.0f, 1.0f, 1.5f, 0.0f};
    static const GLfloat white[4] = {1, 1, 1, 1};
    int k;
    begin_frame();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    /* Spheres 2.2 apart in a viewport of the same aspect as the ortho box (count : 1). */
    glOrtho(-1.1, 2.2 * (double)count - 1.1, -1.1, 1.1, -5.0, 5.0);
    glViewport(0, H / 2 - W / (count * 2), W, W / count);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT0, GL_AMBIENT, white);
    {
        GLfloat none[4] = {0, 0, 0, 1};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    }
    for (k = 0; k < count; k++) {
        GLfloat amb[4] = {a[k], a[k], a[k], 1}, dif[4] = {d[k], d[k] * 0.6f, d[k] * 0.3f, 1};
        GLfloat spe[4] = {s[k], s[k], s[k], 1};
        glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
        glMaterialfv(GL_FRONT, GL_SPECULAR, spe);
        glMaterialf(GL_FRONT, GL_SHININESS, n[k]);
        glPushMatrix();
        glTranslatef(2.2f * (float)k, 0.0f, 0.0f);
        glScalef(0.9f, 0.9f, 0.9f);
        sphere(32, 16);
        glPopMatrix();
    }
    glDisable(GL_LIGHTING);
    glDisable(GL_NORMALIZE);
    {
        GLfloat def[4] = {0.2f, 0.2f, 0.2f, 1}, black[4] = {0, 0, 0, 1};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, def);
        glLightfv(GL_LIGHT0, GL_AMBIENT, black);
    }
    glViewport(0, 0, W, H);
    save(name);
}

static void lecture_spheres(void)
{
    static const float zero[6] = {0, 0, 0, 0, 0, 0};
    static const float diffuse[6] = {0.0f, 0.2f, 0.4f, 0.6f, 0.8f, 1.0f};
    static const float ambient[5] = {0.0f, 0.1f, 0.3f, 0.5f, 0.7f};
    static const float small_diffuse[5] = {0.04f, 0.04f, 0.04f, 0.04f, 0.04f};
    static const float spec[6] = {0.8f, 0.8f, 0.8f, 0.8f, 0.8f, 0.8f};
    static const float shine[6] = {5.0f, 10.0f, 30.0f, 60.0f, 100.0f, 128.0f};
    static const float half[6] = {0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f};
    sphere_row("diffuse_coefficients", 6, zero, diffuse, zero, zero);
    sphere_row("ambient_coefficients", 5, ambient, small_diffuse, zero, zero);
    sphere_row("shininess", 6, zero, half, spec, shine);
}

/* 540 cubes (6 x 9 x 10) in perspective, drawn four ways. */
static void cubes540(const char *name, int style)
{
    static const GLfloat light_pos[4] = {0.4f, 0.8f, 1.0f, 0.0f};
    static const GLfloat spec[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    static const GLfloat grey[4] = {0.6f, 0.65f, 0.8f, 1.0f};
    static const GLfloat n[6][3] = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {0, 1, 0}, {1, 0, 0}, {-1, 0, 0}};
    static const GLfloat v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                    {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    int x, y, z, i, k;
    begin_frame();
    if (style == 0)
        glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)W / H, 1.0, 60.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(24.0, 19.0, 37.0, 0.0, -1.0, 0.0, 0.0, 1.0, 0.0);
    if (style >= 2) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, grey);
        if (style == 3) {
            glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
            glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
        }
    }
    glShadeModel(style == 2 ? GL_FLAT : GL_SMOOTH);
    if (style == 0)
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    for (x = 0; x < 6; x++)
        for (y = 0; y < 9; y++)
            for (z = 0; z < 10; z++) {
                glPushMatrix();
                glTranslatef(2.2f * ((float)x - 2.5f), 2.2f * ((float)y - 4.0f), 2.2f * ((float)z - 4.5f));
                glScalef(0.7f, 0.7f, 0.7f);
                glBegin(GL_QUADS);
                for (i = 0; i < 6; i++) {
                    if (style < 2)
                        glColor3f(0.3f + 0.1f * (float)i, 0.9f - 0.1f * (float)i, 0.5f + 0.08f * (float)x);
                    for (k = 0; k < 4; k++) {
                        const GLfloat *p = v[f[i][k]];
                        /* smooth: the corner's averaged normal; flat: the face normal */
                        if (style == 3)
                            glNormal3f(p[0] * 0.577f, p[1] * 0.577f, p[2] * 0.577f);
                        else
                            glNormal3fv(n[i]);
                        glVertex3fv(p);
                    }
                }
                glEnd();
                glPopMatrix();
            }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    {
        GLfloat black[4] = {0, 0, 0, 1};
        glMaterialfv(GL_FRONT, GL_SPECULAR, black);
        glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);
    }
    save(name);
}

/* Point, spot (exponent and cutoff), directional and attenuated point light side by side, each on a floor with
 * a sphere. */
static void light_types(void)
{
    static const GLfloat grey[4] = {0.75f, 0.75f, 0.8f, 1.0f}, spec[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    static const GLfloat black[4] = {0, 0, 0, 1}, down[3] = {0.0f, -1.0f, 0.0f};
    int k, i, j, n = 40;
    begin_frame();
    for (k = 0; k < 4; k++) {
        GLfloat pos[4] = {0.0f, 2.5f, 0.0f, 1.0f};
        glViewport(k * W / 4, H / 8, W / 4, 3 * H / 4);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(60.0, (double)(W / 4) / (3 * H / 4), 0.5, 30.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        gluLookAt(0.0, 3.5, 4.0, 0.0, -0.5, 0.0, 0.0, 1.0, 0.0);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_NORMALIZE);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.0f);
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.0f);
        if (k == 2) { /* directional, from above-left */
            pos[0] = -1.0f; pos[1] = 2.0f; pos[2] = 1.0f; pos[3] = 0.0f;
        }
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        if (k == 1) { /* spot: cutoff 30, exponent 10 */
            glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, down);
            glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
            glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 10.0f);
        }
        if (k == 3) /* point light with quadratic attenuation */
            glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.3f);
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, grey);
        glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
        glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
        glNormal3f(0.0f, 1.0f, 0.0f);
        for (j = 0; j < n; j++) {
            float z0 = -3.0f + 6.0f * (float)j / (float)n, z1 = -3.0f + 6.0f * (float)(j + 1) / (float)n;
            glBegin(GL_QUAD_STRIP);
            for (i = 0; i <= n; i++) {
                float x = -3.0f + 6.0f * (float)i / (float)n;
                glVertex3f(x, -0.5f, z1);
                glVertex3f(x, -0.5f, z0);
            }
            glEnd();
        }
        glPushMatrix();
        glTranslatef(0.8f, 0.0f, -0.5f);
        glScalef(0.5f, 0.5f, 0.5f);
        sphere(24, 12);
        glPopMatrix();
    }
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.0f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.0f);
    {
        GLfloat def[4] = {0.2f, 0.2f, 0.2f, 1}, light0[4] = {0.0f, 0.0f, 1.0f, 0.0f};
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, def);
        glLoadIdentity();
        glLightfv(GL_LIGHT0, GL_POSITION, light0);
    }
    glDisable(GL_LIGHTING);
    glDisable(GL_NORMALIZE);
    glViewport(0, 0, W, H);
    save("light_types");
}

/* Blinn-Phong per vertex (Gouraud) against per-pixel Phong (GL_WIN_phong_shading) on a coarse sphere. The
 * extension's enum is defined here when the GL headers lack it; Mesa does not have the extension, so its
 * rendering of the right half is Gouraud again. */
#ifndef GL_PHONG_WIN
#define GL_PHONG_WIN 0x80EA
#endif
static void gouraud_vs_phong(void)
{
    static const GLfloat light_pos[4] = {-1.0f, 1.0f, 1.5f, 0.0f}, white[4] = {1, 1, 1, 1};
    static const GLfloat dif[4] = {0.2f, 0.35f, 0.8f, 1.0f}, spec[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    int k;
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    int has_phong = ext && strstr(ext, "GL_WIN_phong_shading") != NULL;
    begin_frame();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.4, 2.4, -1.8, 1.8, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, dif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    for (k = 0; k < 2; k++) {
        glShadeModel(k == 1 && has_phong ? GL_PHONG_WIN : GL_SMOOTH);
        glPushMatrix();
        glTranslatef(k == 0 ? -1.15f : 1.15f, 0.0f, 0.0f);
        sphere(10, 6);
        glPopMatrix();
    }
    glShadeModel(GL_SMOOTH);
    glDisable(GL_LIGHTING);
    {
        GLfloat black[4] = {0, 0, 0, 1};
        glMaterialfv(GL_FRONT, GL_SPECULAR, black);
        glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);
    }
    save("gouraud_vs_phong");
}

/* The per-fragment operations together: a floor fading into linear fog, lit spheres on it reflected in a
 * stencilled mirror (the mirror's pixels are written to the stencil buffer, the flipped spheres drawn only there),
 * and a half-transparent pane blended over the scene with a read-only depth buffer. */
static void fog_mirror_glass(void)
{
    static const GLfloat light_pos[4] = {-0.5f, 1.0f, 0.8f, 0.0f}, fog_color[4] = {0.08f, 0.09f, 0.12f, 1.0f};
    static const GLfloat mats[3][4] = {{0.85f, 0.3f, 0.2f, 1.0f}, {0.3f, 0.75f, 0.35f, 1.0f}, {0.25f, 0.4f, 0.9f, 1.0f}};
    int i, pass;
    begin_frame();
    glClear(GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)W / H, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
    gluLookAt(0.0, 2.2, 7.0, 0.0, 0.3, 0.0, 0.0, 1.0, 0.0);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 5.0f);
    glFogf(GL_FOG_END, 20.0f);
    glFogfv(GL_FOG_COLOR, fog_color);
    /* The mirror (the floor's near square) into the stencil only. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glBegin(GL_QUADS);
    glVertex3f(-2.5f, 0.0f, 2.0f);
    glVertex3f(2.5f, 0.0f, 2.0f);
    glVertex3f(2.5f, 0.0f, -1.5f);
    glVertex3f(-2.5f, 0.0f, -1.5f);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    /* Pass 0: the reflection, only inside the mirror; pass 1: the spheres themselves. */
    for (pass = 0; pass < 2; pass++) {
        glStencilFunc(pass == 0 ? GL_EQUAL : GL_ALWAYS, 1, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        glPushMatrix();
        if (pass == 0)
            glScalef(1.0f, -1.0f, 1.0f);
        glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
        if (pass == 0)
            glFrontFace(GL_CW);
        for (i = 0; i < 3; i++) {
            glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, mats[i]);
            glPushMatrix();
            glTranslatef(-1.6f + 1.6f * (float)i, 0.7f, 0.6f - 1.4f * (float)i);
            glScalef(0.6f, 0.6f, 0.6f);
            sphere(24, 12);
            glPopMatrix();
        }
        glFrontFace(GL_CCW);
        glPopMatrix();
    }
    glDisable(GL_LIGHTING);
    glDisable(GL_STENCIL_TEST);
    /* The floor: the mirror blended half over its reflection, the rest a chequer running into the fog. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_QUADS);
    for (i = 0; i < 10 * 12; i++) {
        float x = -5.0f + (float)(i % 10), z = 2.0f - (float)(i / 10) * 1.75f;
        int mirror = x >= -2.5f && x + 1.0f <= 2.5f && z <= 2.0f && z - 1.75f >= -1.5f - 0.01f;
        float c = ((i % 10) + (i / 10)) % 2 ? 0.75f : 0.45f;
        glColor4f(c, c, c * 1.1f, mirror ? 0.45f : 1.0f);
        glVertex3f(x, 0.0f, z);
        glVertex3f(x + 1.0f, 0.0f, z);
        glVertex3f(x + 1.0f, 0.0f, z - 1.75f);
        glVertex3f(x, 0.0f, z - 1.75f);
    }
    glEnd();
    /* A pane of tinted glass in front, depth-tested but not written. */
    glDepthMask(GL_FALSE);
    glColor4f(0.4f, 0.8f, 1.0f, 0.3f);
    glBegin(GL_QUADS);
    glVertex3f(0.4f, 0.0f, 2.6f);
    glVertex3f(2.6f, 0.0f, 2.0f);
    glVertex3f(2.6f, 1.9f, 2.0f);
    glVertex3f(0.4f, 1.9f, 2.6f);
    glEnd();
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glDisable(GL_FOG);
    save("fog_mirror_glass");
}

/* A 5x7 raster font of the characters the labels use (rows top first, 5 bits each, drawn with glBitmap from the
 * bottom row: `font_list` + character is each one's display list, as the OpenGL Programming Guide's font.c). */
static GLuint font_list;

static void make_font(void)
{
    static const struct { char c; unsigned char rows[7]; } glyphs[] = {
        {'0', {14, 17, 19, 21, 25, 17, 14}}, {'1', {4, 12, 4, 4, 4, 4, 14}},  {'2', {14, 17, 1, 2, 4, 8, 31}},
        {'3', {30, 1, 1, 14, 1, 1, 30}},     {'4', {2, 6, 10, 18, 31, 2, 2}}, {'5', {31, 16, 30, 1, 1, 17, 14}},
        {'6', {6, 8, 16, 30, 17, 17, 14}},   {'7', {31, 1, 2, 4, 8, 8, 8}},   {'8', {14, 17, 17, 14, 17, 17, 14}},
        {'9', {14, 17, 17, 15, 1, 2, 12}},   {'P', {30, 17, 17, 30, 16, 16, 16}}, {'I', {14, 4, 4, 4, 4, 4, 14}},
        {'C', {14, 17, 16, 16, 16, 17, 14}}, {'K', {17, 18, 20, 24, 20, 18, 17}}, {'E', {31, 16, 16, 30, 16, 16, 31}},
        {'D', {28, 18, 17, 17, 17, 18, 28}}, {'U', {17, 17, 17, 17, 17, 17, 14}}, {'B', {30, 17, 17, 30, 17, 17, 30}},
        {'X', {17, 17, 10, 4, 10, 17, 17}},  {'Y', {17, 17, 10, 4, 4, 4, 4}},     {'Z', {31, 1, 2, 4, 8, 16, 31}},
        {'O', {14, 17, 17, 17, 17, 17, 14}}, {'M', {17, 27, 21, 21, 17, 17, 17}}, {'=', {0, 0, 31, 0, 31, 0, 0}},
        {' ', {0, 0, 0, 0, 0, 0, 0}},
    };
    unsigned i, r;
    font_list = glGenLists(128);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (i = 0; i < sizeof glyphs / sizeof glyphs[0]; i++) {
        GLubyte bits[7];
        for (r = 0; r < 7; r++)
            bits[r] = (GLubyte)(glyphs[i].rows[6 - r] << 3);
        glNewList(font_list + (GLuint)glyphs[i].c, GL_COMPILE);
        glBitmap(5, 7, 0.0f, 0.0f, 6.0f, 0.0f, bits);
        glEndList();
    }
}

static void text(const char *s)
{
    glListBase(font_list);
    glCallLists((GLsizei)strlen(s), GL_UNSIGNED_BYTE, (const GLubyte *)s);
}

/* Six lit cubes, each named for selection and labelled with glBitmap text at its projected top; a pick with
 * gluPickMatrix in GL_SELECT mode finds the nearest cube under a point, which is drawn highlighted; a zoomed
 * glDrawPixels inset of a checker image and a glCopyPixels magnifier of the window around the picked point. */
static void labels_and_picking(void)
{
    static const GLfloat pos[6][3] = {{-3.0f, 0.0f, 0.0f}, {-1.0f, 0.6f, -1.5f}, {1.2f, -0.4f, 0.5f},
                                      {3.0f, 0.3f, -1.0f}, {-0.6f, -1.8f, 1.5f}, {1.6f, 1.6f, -2.5f}};
    static GLubyte checker[16][16][3];
    GLuint hits[64];
    GLint viewport[4], n, i, picked = -1;
    GLuint best = 0xFFFFFFFFu;
    GLfloat light[4] = {0.4f, 0.8f, 1.0f, 0.0f};
    char label[32];
    int pass;
    for (i = 0; i < 256; i++) {
        GLubyte c = (GLubyte)(((i / 16) / 4 + (i % 16) / 4) % 2 ? 230 : 40);
        checker[i / 16][i % 16][0] = c;
        checker[i / 16][i % 16][1] = (GLubyte)(c / 2 + 60);
        checker[i / 16][i % 16][2] = (GLubyte)(255 - c / 2);
    }
    make_font();
    glGetIntegerv(GL_VIEWPORT, viewport);
    /* pass 0 picks at (200, 130) in GL_SELECT mode; pass 1 draws */
    for (pass = 0; pass < 2; pass++) {
        if (pass == 0) {
            glSelectBuffer(64, hits);
            glRenderMode(GL_SELECT);
            glInitNames();
            glPushName(0);
        } else {
            begin_frame();
        }
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        if (pass == 0)
            gluPickMatrix(200.0, 130.0, 4.0, 4.0, viewport);
        gluPerspective(45.0, (double)W / H, 1.0, 30.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        gluLookAt(0.0, 2.5, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_COLOR_MATERIAL);
        glLightfv(GL_LIGHT0, GL_POSITION, light);
        for (i = 0; i < 6; i++) {
            glLoadName((GLuint)i + 1);
            glPushMatrix();
            glTranslatef(pos[i][0], pos[i][1], pos[i][2]);
            glRotatef(25.0f * (float)i, 0.3f, 1.0f, 0.2f);
            glScalef(0.6f, 0.6f, 0.6f);
            cube();
            glPopMatrix();
        }
        glDisable(GL_COLOR_MATERIAL);
        glDisable(GL_LIGHTING);
        if (pass == 1 && picked >= 0) {
            /* the picked cube outlined */
            glPushMatrix();
            glTranslatef(pos[picked][0], pos[picked][1], pos[picked][2]);
            glRotatef(25.0f * (float)picked, 0.3f, 1.0f, 0.2f);
            glScalef(0.62f, 0.62f, 0.62f);
            glLineWidth(2.0f);
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
            glColor3f(1.0f, 0.85f, 0.2f);
            glBegin(GL_QUADS);
            glVertex3f(-1, -1, 1); glVertex3f(1, -1, 1); glVertex3f(1, 1, 1); glVertex3f(-1, 1, 1);
            glVertex3f(-1, -1, -1); glVertex3f(-1, 1, -1); glVertex3f(1, 1, -1); glVertex3f(1, -1, -1);
            glEnd();
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
            glLineWidth(1.0f);
            glPopMatrix();
        }
        if (pass == 0) {
            /* the nearest hit (smallest minimum depth) */
            GLuint *h = hits;
            n = glRenderMode(GL_RENDER);
            for (i = 0; i < n; i++) {
                if (h[0] >= 1 && h[1] < best) {
                    best = h[1];
                    picked = (GLint)h[3 + h[0] - 1] - 1;
                }
                h += 3 + h[0];
            }
            continue;
        }
        /* labels at the cubes' tops, in the scene's depth */
        glColor3f(1.0f, 1.0f, 1.0f);
        for (i = 0; i < 6; i++) {
            glRasterPos3f(pos[i][0] - 0.2f, pos[i][1] + 1.1f, pos[i][2]);
            snprintf(label, sizeof label, "CUBE %d", (int)i + 1);
            text(label);
        }
    }
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0f, 0.85f, 0.2f);
    glRasterPos2i(8, H - 14);
    snprintf(label, sizeof label, "PICKED %d", (int)picked + 1);
    text(label);
    /* an inset: the checker zoomed 3x, and a 2x magnifier of the window's centre */
    glPixelZoom(3.0f, 3.0f);
    glRasterPos2i(W - 56, 8);
    glDrawPixels(16, 16, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glPixelZoom(2.0f, 2.0f);
    glRasterPos2i(8, 8);
    glCopyPixels(185, 115, 30, 30, GL_COLOR);
    glPixelZoom(1.0f, 1.0f);
    glColor3f(0.7f, 0.7f, 0.7f);
    glRasterPos2i(8, 72);
    text("ZOOM 2X");
    glEnable(GL_DEPTH_TEST);
    save("labels_and_picking");
}

int main(int argc, char **argv)
{
    OSMesaContext ctx;
    if (argc < 2) { fprintf(stderr, "usage: scenes OUTPUT_DIR\n"); return 2; }
    dir = argv[1];
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) { fprintf(stderr, "no context\n"); return 2; }
    projections();
    vanishing_points();
    cad_views();
    primitives();
    lecture_spheres();
    light_types();
    gouraud_vs_phong();
    fog_mirror_glass();
    labels_and_picking();
    cubes540("cubes540_1_wireframe", 0);
    cubes540("cubes540_2_hidden_surfaces", 1);
    cubes540("cubes540_3_flat", 2);
    cubes540("cubes540_4_gouraud_specular", 3);
    OSMesaDestroyContext(ctx);
    return 0;
}
