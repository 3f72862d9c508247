/* scenes.c: the figures softgl's main job renders, written against the standard OpenGL 1.1 / GLU / OSMesa API.
 * Built against softgl (and, when installed, against Mesa's OSMesa for comparison) by examples/gallery.rs.
 * Usage: scenes OUTPUT_DIR   -- writes one binary PAM (top row first) per figure. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define W 320
#define H 240

static unsigned char buf[W * H * 4];
static const char *dir;

static void save(const char *name)
{
    char path[1024];
    FILE *f;
    int y;
    glFinish();
    snprintf(path, sizeof path, "%s/%s.pam", dir, name);
    f = fopen(path, "wb");
    if (!f) { perror(path); exit(2); }
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", W, H);
    for (y = H - 1; y >= 0; y--) /* the buffer's row 0 is the bottom (OSMESA_Y_UP) */
        fwrite(buf + (size_t)y * W * 4, 1, W * 4, f);
    fclose(f);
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

int main(int argc, char **argv)
{
    OSMesaContext ctx;
    if (argc < 2) { fprintf(stderr, "usage: scenes OUTPUT_DIR\n"); return 2; }
    dir = argv[1];
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) { fprintf(stderr, "no context\n"); return 2; }
    projections();
    vanishing_points();
    cad_views();
    primitives();
    OSMesaDestroyContext(ctx);
    return 0;
}
