/* bench.c: the benchmark scenes, rendered through the standard OpenGL 1.1 / GLU / OSMesa API (or TinyGL's).
 * Usage: bench SCENE FRAMES OUT.pam [nicest|fastest|phong]      bench --notes
 *   SCENE: cubes540 | spheres | spheres_stencil | spheres_blend | spotfloor | spotfloor_fog | fill | mesh200k |
 *          mesh200k_list | mesh200k_arrays | mesh200k_elements | mesh200k_vbo | tex_fill | tex_mesh |
 *          small1000 | small1000_list | batches10k        (the table's scenes, at 1024x768)
 *          sweep_triangles | sweep_lights                  (the sweeps' scenes; the resolution sweep draws fill)
 *   Environment: BENCH_SIZE=WxH (default 1024x768) sizes the window; BENCH_N is sweep_triangles' triangles per
 *   frame (default 200000) and sweep_lights' number of positional lights (0..8, default 2).
 * Prints one line per frame: "frame N ms", writes the last frame to OUT.pam (top row first), then prints
 * "peak_rss_kib K", the program's peak resident set (VmHWM; see peak_rss_kib()).
 * Exits 3 after printing "n/a REASON" for a scene the library cannot render (TinyGL's build: see tinygl_notes).
 * `--notes` prints the TinyGL notes, one "n/a|approx<TAB>SCENE<TAB>TEXT" line each.
 * Built against softgl, against Mesa's OSMesa, and with -DBENCH_TINYGL against TinyGL by examples/bench.rs. */
#define _XOPEN_SOURCE 600
#ifdef BENCH_TINYGL
#include <GL/gl.h>
#include <zbuffer.h>
#else
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#endif
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "pam.h"

/* The window's size: 1024x768 but in the resolution sweep (BENCH_SIZE). */
static int W = 1024, H = 768;

/* The RGBA bytes of the window, row 0 at the bottom (OSMESA_Y_UP). */
static unsigned char *buf;

/* How TinyGL differs on each scene (printed by `bench --notes`, and by bench.rs beside the table). "n/a": TinyGL
 * cannot render the scene and its row stays empty rather than timing another workload; "approx": it draws the
 * nearest equivalent and the error columns show the difference. */
static const struct tinygl_note {
    const char *kind, *scene, *text;
} tinygl_notes[] = {
    {"n/a", "spheres_stencil", "no stencil buffer (no glStencilFunc, glStencilOp, glColorMask)"},
    {"n/a", "spotfloor_fog", "no fog (TinyGL's glFog* are empty stubs, commented out of its gl.h)"},
    {"n/a", "mesh200k_vbo",
     "no element-array buffer objects (glBindBuffer takes GL_ARRAY_BUFFER only; its buffers feed "
     "glBindBufferAsArray, without offsets into an interleaved buffer)"},
    {"n/a", "tex_mesh", "no mipmaps (one texture level: GL_LINEAR_MIPMAP_LINEAR is not there) and no glDrawElements"},
    {"approx", "tex_fill",
     "point sampling (TinyGL ignores GL_LINEAR) of the same texels, uploaded as GL_RGB (its only format)"},
    {"approx", "mesh200k_elements",
     "glArrayElement over the indices between glBegin/glEnd, GL 1.1's definition of glDrawElements (TinyGL has "
     "none)"},
    {"approx", "spheres_blend",
     "no destination alpha: its alpha is 255 where Mesa stores the blended alpha, which the max and > 1 LSB "
     "columns count"},
};

#ifdef BENCH_TINYGL
/* TinyGL has no GLU and no glOrtho: the three the scenes use, from their reference pages' matrices. */
static void gluPerspective(double fovy, double aspect, double znear, double zfar)
{
    double f = 1.0 / tan(fovy * 3.14159265358979323846 / 360.0);
    GLfloat m[16] = {0};
    m[0] = (GLfloat)(f / aspect);
    m[5] = (GLfloat)f;
    m[10] = (GLfloat)((zfar + znear) / (znear - zfar));
    m[11] = -1.0f;
    m[14] = (GLfloat)(2.0 * zfar * znear / (znear - zfar));
    glMultMatrixf(m);
}

static void gluLookAt(double ex, double ey, double ez, double cx, double cy, double cz, double ux, double uy,
                      double uz)
{
    double f[3], s[3], u[3], n;
    GLfloat m[16] = {0};
    f[0] = cx - ex; f[1] = cy - ey; f[2] = cz - ez;
    n = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    f[0] /= n; f[1] /= n; f[2] /= n;
    n = sqrt(ux * ux + uy * uy + uz * uz);
    ux /= n; uy /= n; uz /= n;
    /* s = f x up, u = s/|s| x f */
    s[0] = f[1] * uz - f[2] * uy; s[1] = f[2] * ux - f[0] * uz; s[2] = f[0] * uy - f[1] * ux;
    n = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    s[0] /= n; s[1] /= n; s[2] /= n;
    u[0] = s[1] * f[2] - s[2] * f[1]; u[1] = s[2] * f[0] - s[0] * f[2]; u[2] = s[0] * f[1] - s[1] * f[0];
    /* Rows s, u, -f (column-major storage). */
    m[0] = (GLfloat)s[0]; m[4] = (GLfloat)s[1]; m[8] = (GLfloat)s[2];
    m[1] = (GLfloat)u[0]; m[5] = (GLfloat)u[1]; m[9] = (GLfloat)u[2];
    m[2] = (GLfloat)-f[0]; m[6] = (GLfloat)-f[1]; m[10] = (GLfloat)-f[2];
    m[15] = 1.0f;
    glMultMatrixf(m);
    glTranslatef((GLfloat)-ex, (GLfloat)-ey, (GLfloat)-ez);
}

static void ortho(double l, double r, double b, double t, double n, double f)
{
    GLfloat m[16] = {0};
    m[0] = (GLfloat)(2.0 / (r - l));
    m[5] = (GLfloat)(2.0 / (t - b));
    m[10] = (GLfloat)(-2.0 / (f - n));
    m[12] = (GLfloat)(-(r + l) / (r - l));
    m[13] = (GLfloat)(-(t + b) / (t - b));
    m[14] = (GLfloat)(-(f + n) / (f - n));
    m[15] = 1.0f;
    glMultMatrixf(m);
}

/* TinyGL reads an array's stride as the floats between elements, not the bytes from one element to the next. */
#define STRIDE(bytes, size) ((bytes) / 4 - (size))

/* TinyGL's own frame buffer (0x00RRGGBB, top row first), copied into buf by save(). */
static PIXEL *tinygl_pixels;
#else
#define STRIDE(bytes, size) (bytes)

static void ortho(double l, double r, double b, double t, double n, double f)
{
    glOrtho(l, r, b, t, n, f);
}
#endif

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec * 1e-6;
}

static void save(const char *path)
{
#ifdef BENCH_TINYGL
    int x, y;
    /* TinyGL's rows run top first; buf's bottom first, as OSMesa's, so that write_pam gives the same orientation. */
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++) {
            PIXEL p = tinygl_pixels[(size_t)y * (size_t)W + (size_t)x];
            unsigned char *o = buf + ((size_t)(H - 1 - y) * (size_t)W + (size_t)x) * 4;
            o[0] = (unsigned char)GET_RED(p);
            o[1] = (unsigned char)GET_GREEN(p);
            o[2] = (unsigned char)GET_BLUE(p);
            o[3] = 255; /* TinyGL stores no alpha */
        }
#endif
    if (write_pam(path, buf, W, H))
        exit(2);
}

static void light(GLenum l, float x, float y, float z, float w, float r, float g, float b)
{
    GLfloat p[4], c[4];
    p[0] = x; p[1] = y; p[2] = z; p[3] = w;
    c[0] = r; c[1] = g; c[2] = b; c[3] = 1.0f;
    glLightfv(l, GL_POSITION, p);
    glLightfv(l, GL_DIFFUSE, c);
    glLightfv(l, GL_SPECULAR, c);
    glEnable(l);
}

/* The diffuse alpha of material(): 1 but in spheres_blend. */
static float material_alpha = 1.0f;

static void material(float r, float g, float b, float spec, float shininess)
{
    GLfloat d[4], s[4];
    d[0] = r; d[1] = g; d[2] = b; d[3] = material_alpha;
    s[0] = s[1] = s[2] = spec; s[3] = 1.0f;
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, d);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
#ifdef BENCH_TINYGL
    /* TinyGL computes specular light only when asked to: where the material has some. */
    glSetEnableSpecular(spec > 0.0f ? GL_TRUE : GL_FALSE);
#endif
}

static void perspective_view(double ex, double ey, double ez)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)W / H, 1.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(ex, ey, ez, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

/* 540 lit, flat-shaded cubes (6 x 9 x 10). */
static void cubes540(void)
{
    static const GLfloat n[6][3] = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {0, 1, 0}, {1, 0, 0}, {-1, 0, 0}};
    static const GLfloat v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                    {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    int x, y, z, i, k;
    perspective_view(24.0, 19.0, 37.0);
    glEnable(GL_LIGHTING);
    light(GL_LIGHT0, 0.4f, 0.8f, 1.0f, 0.0f, 1.0f, 1.0f, 1.0f);
    glShadeModel(GL_FLAT);
    material(0.6f, 0.65f, 0.8f, 0.0f, 0.0f);
    for (x = 0; x < 6; x++)
        for (y = 0; y < 9; y++)
            for (z = 0; z < 10; z++) {
                glPushMatrix();
                glTranslatef(2.2f * ((float)x - 2.5f), 2.2f * ((float)y - 4.0f), 2.2f * ((float)z - 4.5f));
                glScalef(0.7f, 0.7f, 0.7f);
                glBegin(GL_QUADS);
                for (i = 0; i < 6; i++) {
                    glNormal3fv(n[i]);
                    for (k = 0; k < 4; k++)
                        glVertex3fv(v[f[i][k]]);
                }
                glEnd();
                glPopMatrix();
            }
}

static void sphere(float cx, float cy, float cz, float r, int slices, int stacks)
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
            glVertex3f(cx + r * x1, cy + r * y1, cz + r * z1);
            glNormal3f(x0, y0, z0);
            glVertex3f(cx + r * x0, cy + r * y0, cz + r * z0);
        }
        glEnd();
    }
}

/* Three rows of six Gouraud-shaded spheres with specular highlights. */
static void spheres(void)
{
    int row, k;
    perspective_view(0.0, 2.0, 16.0);
    glEnable(GL_LIGHTING);
    light(GL_LIGHT0, -1.0f, 1.0f, 1.5f, 0.0f, 1.0f, 1.0f, 1.0f);
    for (row = 0; row < 3; row++)
        for (k = 0; k < 6; k++) {
            material(0.2f + 0.15f * (float)k, 0.3f + 0.2f * (float)row, 0.6f, 0.6f, 5.0f + 24.0f * (float)k);
            sphere(2.4f * ((float)k - 2.5f), 2.4f * ((float)row - 1.0f), 0.0f, 1.0f, 48, 24);
        }
}

#ifndef BENCH_TINYGL /* see tinygl_notes */
/* The spheres seen through a stencil mask (GL_EQUAL, GL_KEEP): a 12 x 8 grid of discs written to the stencil
 * buffer with colour writes off, as a program masks a view (a window, a portal, a mirror). */
static void spheres_stencil(void)
{
    int i, j, k;
    glDisable(GL_LIGHTING);
    glClear(GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    ortho(0.0, 12.0, 0.0, 8.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    for (j = 0; j < 8; j++)
        for (i = 0; i < 12; i++) {
            glBegin(GL_TRIANGLE_FAN);
            glVertex2f((float)i + 0.5f, (float)j + 0.5f);
            for (k = 0; k <= 32; k++) {
                float a = 6.2831853f * (float)k / 32.0f;
                glVertex2f((float)i + 0.5f + 0.45f * cosf(a), (float)j + 0.5f + 0.45f * sinf(a));
            }
            glEnd();
        }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    spheres();
    glDisable(GL_STENCIL_TEST);
}
#endif


/* The spheres half transparent: diffuse alpha 0.5, blended GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA with a read-only
 * depth buffer, as the Programming Guide draws transparent objects. */
static void spheres_blend(void)
{
    material_alpha = 0.5f;
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    spheres();
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    material_alpha = 1.0f;
}

static void spotfloor(void);

#ifndef BENCH_TINYGL /* see tinygl_notes */
/* spotfloor in linear fog towards the background colour (depth cueing from the eye distance). */
static void spotfloor_fog(void)
{
    static const GLfloat color[4] = {0.08f, 0.09f, 0.12f, 1.0f};
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 6.0f);
    glFogf(GL_FOG_END, 22.0f);
    glFogfv(GL_FOG_COLOR, color);
    spotfloor();
    glDisable(GL_FOG);
}
#endif


/* A 200 x 200 floor lit by an attenuated spot light. */
static void spotfloor(void)
{
    static const GLfloat dir[3] = {0.1f, -1.0f, -0.2f};
    int i, j, n = 200;
    perspective_view(0.0, 6.0, 12.0);
    glEnable(GL_LIGHTING);
    light(GL_LIGHT0, 0.5f, 4.0f, 1.0f, 1.0f, 1.0f, 0.95f, 0.8f);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 35.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.02f);
    material(0.7f, 0.7f, 0.75f, 0.4f, 20.0f);
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (j = 0; j < n; j++) {
        float z0 = -10.0f + 20.0f * (float)j / (float)n, z1 = -10.0f + 20.0f * (float)(j + 1) / (float)n;
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= n; i++) {
            float x = -10.0f + 20.0f * (float)i / (float)n;
            glVertex3f(x, 0.0f, z1);
            glVertex3f(x, 0.0f, z0);
        }
        glEnd();
    }
}

/* A stack of 20 screen-filling smooth quads with the depth test on (fill-bound). */
static void fill(void)
{
    int i;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_QUADS);
    for (i = 0; i < 20; i++) {
        float z = 0.9f - 0.09f * (float)i, t = (float)i / 20.0f;
        glColor3f(t, 1.0f - t, 0.5f);
        glVertex3f(-0.97f, -0.96f, z);
        glColor3f(1.0f, 0.2f, t);
        glVertex3f(0.96f, -0.95f, z);
        glColor3f(0.1f, 1.0f, 1.0f);
        glVertex3f(0.95f, 0.97f, z);
        glColor3f(1.0f, 1.0f, 0.1f);
        glVertex3f(-0.96f, 0.94f, z);
    }
    glEnd();
}

/* The texture of the textured scenes: 256×256 RGBA, a checkerboard of 16-texel squares over a colour gradient,
 * uploaded once (its mipmaps with gluBuild2DMipmaps when `mipmapped`). */
static GLuint bench_texture(int mipmapped)
{
    static GLuint tex[2];
    static unsigned char img[256 * 256 * 4];
    if (!tex[mipmapped]) {
        int i;
        for (i = 0; i < 256 * 256; i++) {
            int x = i % 256, y = i / 256, on = ((x >> 4) ^ (y >> 4)) & 1;
            img[4 * i + 0] = (unsigned char)(on ? 255 - x / 2 : x / 2);
            img[4 * i + 1] = (unsigned char)(on ? y : 255 - y);
            img[4 * i + 2] = (unsigned char)(on ? 200 : 40);
            img[4 * i + 3] = 255;
        }
        glGenTextures(1, &tex[mipmapped]);
        glBindTexture(GL_TEXTURE_2D, tex[mipmapped]);
#ifdef BENCH_TINYGL
        {
            /* TinyGL takes GL_RGB only: the same texels without their alpha (255 throughout). */
            static unsigned char rgb[256 * 256 * 3];
            for (i = 0; i < 256 * 256; i++)
                memcpy(rgb + 3 * i, img + 4 * i, 3);
            glTexImage2D(GL_TEXTURE_2D, 0, 3, 256, 256, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        }
#else
        if (mipmapped) {
            gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 256, 256, GL_RGBA, GL_UNSIGNED_BYTE, img);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        } else {
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 256, 256, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        }
#endif
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    glBindTexture(GL_TEXTURE_2D, tex[mipmapped]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    return tex[mipmapped];
}

/* fill's 20 overlapping quads, textured (GL_LINEAR, GL_MODULATE), each with the texture repeated twice. */
static void tex_fill(void)
{
    int i;
    bench_texture(0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_QUADS);
    for (i = 0; i < 20; i++) {
        float z = 0.9f - 0.09f * (float)i, t = (float)i / 20.0f;
        glColor3f(t, 1.0f - t, 0.5f);
        glTexCoord2f(0.0f, 0.0f); glVertex3f(-0.97f, -0.96f, z);
        glColor3f(1.0f, 0.2f, t);
        glTexCoord2f(2.0f + t, 0.0f); glVertex3f(0.96f, -0.95f, z);
        glColor3f(0.1f, 1.0f, 1.0f);
        glTexCoord2f(2.0f + t, 2.0f); glVertex3f(0.95f, 0.97f, z);
        glColor3f(1.0f, 1.0f, 0.1f);
        glTexCoord2f(0.0f, 2.0f); glVertex3f(-0.96f, 0.94f, z);
    }
    glEnd();
}


/* The rippled surface of mesh200k: nx x ny cells of two triangles each over [-6, 6]^2, with normals. */
static void ripple(int nx, int ny)
{
    int i, j;
    glBegin(GL_TRIANGLES);
    for (j = 0; j < ny; j++)
        for (i = 0; i < nx; i++) {
            float x[4], z[4], y[4];
            int k;
            x[0] = x[3] = -6.0f + 12.0f * (float)i / (float)nx;
            x[1] = x[2] = -6.0f + 12.0f * (float)(i + 1) / (float)nx;
            z[0] = z[1] = -6.0f + 12.0f * (float)j / (float)ny;
            z[2] = z[3] = -6.0f + 12.0f * (float)(j + 1) / (float)ny;
            for (k = 0; k < 4; k++)
                y[k] = 0.3f * sinf(x[k] * 1.7f) * cosf(z[k] * 1.3f);
            {
                static const int tri[6] = {0, 1, 2, 0, 2, 3};
                for (k = 0; k < 6; k++) {
                    int v = tri[k];
                    float dx = 0.3f * 1.7f * cosf(x[v] * 1.7f) * cosf(z[v] * 1.3f);
                    float dz = -0.3f * 1.3f * sinf(x[v] * 1.7f) * sinf(z[v] * 1.3f);
                    glNormal3f(-dx, 1.0f, -dz);
                    glVertex3f(x[v], y[v], z[v]);
                }
            }
        }
    glEnd();
}

/* The lights and material of the mesh scenes. */
static void mesh_setup(void)
{
    perspective_view(0.0, 7.0, 9.0);
    glEnable(GL_LIGHTING);
    light(GL_LIGHT0, -1.0f, 1.0f, 1.0f, 0.0f, 0.9f, 0.8f, 0.7f);
    light(GL_LIGHT1, 3.0f, 2.0f, 2.0f, 1.0f, 0.3f, 0.4f, 0.9f);
    material(0.7f, 0.6f, 0.5f, 0.5f, 30.0f);
}

/* A 320 x 312 grid of 2 x 320 x 312 = 199,680 small triangles as a rippled surface, two lights (vertex-bound). */
static void mesh200k(void)
{
    mesh_setup();
    ripple(320, 312);
}

/* mesh200k from a display list, compiled at the first frame (which the benchmark does not time). */
static void mesh200k_list(void)
{
    static GLuint list;
    mesh_setup();
    if (!list) {
        list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        ripple(320, 312);
        glEndList();
    }
    glCallList(list);
}

/* mesh200k's surface as arrays: the 321 x 313 shared vertices (position, normal), computed as ripple() computes
 * them, and the 6 indices of each cell's two triangles in ripple()'s order. */
#define MNX 320
#define MNY 312
static float mesh_v[(MNX + 1) * (MNY + 1)][6];
static unsigned int mesh_i[MNX * MNY * 6];
static float mesh_flat[MNX * MNY * 6][6];

static void mesh_arrays_build(void)
{
    static int built;
    int i, j, k;
    if (built)
        return;
    built = 1;
    for (j = 0; j <= MNY; j++)
        for (i = 0; i <= MNX; i++) {
            float *v = mesh_v[j * (MNX + 1) + i];
            float x = -6.0f + 12.0f * (float)i / (float)MNX, z = -6.0f + 12.0f * (float)j / (float)MNY;
            float dx = 0.3f * 1.7f * cosf(x * 1.7f) * cosf(z * 1.3f);
            float dz = -0.3f * 1.3f * sinf(x * 1.7f) * sinf(z * 1.3f);
            v[0] = -dx;
            v[1] = 1.0f;
            v[2] = -dz;
            v[3] = x;
            v[4] = 0.3f * sinf(x * 1.7f) * cosf(z * 1.3f);
            v[5] = z;
        }
    k = 0;
    for (j = 0; j < MNY; j++)
        for (i = 0; i < MNX; i++) {
            unsigned int a = (unsigned int)(j * (MNX + 1) + i), c[4];
            static const int tri[6] = {0, 1, 2, 0, 2, 3};
            int m;
            c[0] = a;
            c[1] = a + 1;
            c[2] = a + 1 + (MNX + 1);
            c[3] = a + (MNX + 1);
            for (m = 0; m < 6; m++, k++) {
                mesh_i[k] = c[tri[m]];
                memcpy(mesh_flat[k], mesh_v[c[tri[m]]], sizeof mesh_flat[k]);
            }
        }
}

/* mesh200k with glDrawArrays: every triangle's three vertices in one array (as many vertices as immediate). */
static void mesh200k_arrays(void)
{
    mesh_setup();
    mesh_arrays_build();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, STRIDE(24, 3), mesh_flat[0]);
    glVertexPointer(3, GL_FLOAT, STRIDE(24, 3), mesh_flat[0] + 3);
    glDrawArrays(GL_TRIANGLES, 0, MNX * MNY * 6);
}

/* mesh200k with glDrawElements over the shared vertices (each referenced by up to six triangles). */
static void mesh200k_elements(void)
{
    mesh_setup();
    mesh_arrays_build();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, STRIDE(24, 3), mesh_v[0]);
    glVertexPointer(3, GL_FLOAT, STRIDE(24, 3), mesh_v[0] + 3);
#ifdef BENCH_TINYGL
    {
        /* TinyGL has no glDrawElements: GL 1.1's definition of it (see tinygl_notes). */
        int k;
        glBegin(GL_TRIANGLES);
        for (k = 0; k < MNX * MNY * 6; k++)
            glArrayElement((GLint)mesh_i[k]);
        glEnd();
    }
#else
    glDrawElements(GL_TRIANGLES, MNX * MNY * 6, GL_UNSIGNED_INT, mesh_i);
#endif
}

#ifndef BENCH_TINYGL /* see tinygl_notes */
/* mesh200k_elements with the vertices and indices in buffer objects, uploaded at the first frame. */
static void mesh200k_vbo(void)
{
    static GLuint b[2];
    mesh_setup();
    if (!b[0]) {
        mesh_arrays_build();
        glGenBuffers(2, b);
        glBindBuffer(GL_ARRAY_BUFFER, b[0]);
        glBufferData(GL_ARRAY_BUFFER, sizeof mesh_v, mesh_v, GL_STATIC_DRAW);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof mesh_i, mesh_i, GL_STATIC_DRAW);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glNormalPointer(GL_FLOAT, 24, (const GLvoid *)0);
        glVertexPointer(3, GL_FLOAT, 24, (const GLvoid *)12);
    }
    glDrawElements(GL_TRIANGLES, MNX * MNY * 6, GL_UNSIGNED_INT, (const GLvoid *)0);
}
#endif


#ifndef BENCH_TINYGL /* see tinygl_notes */
/* mesh200k_elements textured: the shared vertices with texture coordinates from their x and z (the 256×256
 * texture repeated 6 times across the mesh), mipmapped (GL_LINEAR_MIPMAP_LINEAR), GL_MODULATE over the lighting. */
static void tex_mesh(void)
{
    static float t[(MNX + 1) * (MNY + 1)][2];
    static int built;
    mesh_setup();
    mesh_arrays_build();
    if (!built) {
        int k;
        built = 1;
        for (k = 0; k < (MNX + 1) * (MNY + 1); k++) {
            t[k][0] = (mesh_v[k][3] + 6.0f) * 0.5f;
            t[k][1] = (mesh_v[k][5] + 6.0f) * 0.5f;
        }
    }
    bench_texture(1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glNormalPointer(GL_FLOAT, STRIDE(24, 3), mesh_v[0]);
    glVertexPointer(3, GL_FLOAT, STRIDE(24, 3), mesh_v[0] + 3);
    glTexCoordPointer(2, GL_FLOAT, 0, t[0]);
    glDrawElements(GL_TRIANGLES, MNX * MNY * 6, GL_UNSIGNED_INT, mesh_i);
}
#endif


/* 1000 small meshes (16 x 16 cells, 512 triangles each) in a 40 x 25 grid, each with its own modelview. */
static void small1000_draw(GLuint list)
{
    int i;
    mesh_setup();
    for (i = 0; i < 1000; i++) {
        glPushMatrix();
        glTranslatef(-6.0f + 12.0f * (float)(i % 40) / 39.0f, 0.0f, -6.0f + 12.0f * (float)(i / 40) / 24.0f);
        glScalef(0.02f, 0.3f, 0.03f);
        if (list)
            glCallList(list);
        else
            ripple(16, 16);
        glPopMatrix();
    }
}

/* small1000 with each small mesh drawn immediately (the same calls as the list holds). */
static void small1000(void)
{
    small1000_draw(0);
}

/* small1000 with the small mesh from a display list called 1000 times. */
static void small1000_list(void)
{
    static GLuint list;
    if (!list) {
        list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        ripple(16, 16);
        glEndList();
    }
    small1000_draw(list);
}

/* 10,000 glBegin/glEnd batches of 2-4 triangles, as GUIs and plotters draw: a 100 x 100 grid of small widgets
 * over the window in pixel coordinates (glOrtho), unlit, the depth test off. Each widget is one batch: a quad of
 * two triangles with per-vertex colours, then 0, 1 or 2 marker triangles in a colour set by glColor in the batch. */
static void batches10k(void)
{
    int i, j;
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    ortho(0.0, (double)W, 0.0, (double)H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (j = 0; j < 100; j++)
        for (i = 0; i < 100; i++) {
            float x0 = (float)W * (float)i / 100.0f + 1.0f, x1 = (float)W * (float)(i + 1) / 100.0f - 1.0f;
            float y0 = (float)H * (float)j / 100.0f + 1.0f, y1 = (float)H * (float)(j + 1) / 100.0f - 1.0f;
            float xm = 0.5f * (x0 + x1), ym = 0.5f * (y0 + y1);
            float t = (float)i / 99.0f, u = (float)j / 99.0f;
            int markers = (i + 2 * j) % 3;
            glBegin(GL_TRIANGLES);
            glColor3f(0.2f + 0.6f * t, 0.3f, 0.8f - 0.6f * u);
            glVertex2f(x0, y0);
            glColor3f(0.9f, 0.3f + 0.5f * u, 0.2f);
            glVertex2f(x1, y0);
            glColor3f(0.1f, 0.8f, 0.4f + 0.5f * t);
            glVertex2f(x1, y1);
            glColor3f(0.2f + 0.6f * t, 0.3f, 0.8f - 0.6f * u);
            glVertex2f(x0, y0);
            glColor3f(0.1f, 0.8f, 0.4f + 0.5f * t);
            glVertex2f(x1, y1);
            glColor3f(0.7f, 0.7f * u, 0.9f);
            glVertex2f(x0, y1);
            if (markers > 0) {
                glColor3f(1.0f, 1.0f, 0.3f * (float)markers);
                glVertex2f(xm, y0 + 1.5f);
                glVertex2f(x1 - 1.5f, ym);
                glVertex2f(xm, y1 - 1.5f);
            }
            if (markers > 1) {
                glVertex2f(xm, y0 + 1.5f);
                glVertex2f(xm, y1 - 1.5f);
                glVertex2f(x0 + 1.5f, ym);
            }
            glEnd();
        }
}

/* BENCH_N, else `fallback`. */
static long bench_n(long fallback)
{
    const char *e = getenv("BENCH_N");
    return e && *e ? atol(e) : fallback;
}

/* The triangles sweep: mesh200k's lit two-light surface with BENCH_N triangles (2 x nx x ny, the grid as near
 * square as BENCH_N / 2's divisors allow), drawn immediately as mesh200k is. */
static void sweep_triangles(void)
{
    long half = bench_n(200000) / 2, ny = 1, d;
    if (half < 1)
        half = 1;
    for (d = 1; d * d <= half; d++)
        if (half % d == 0)
            ny = d;
    mesh_setup();
    ripple((int)(half / ny), (int)ny);
}

/* The lights sweep: mesh200k's surface lit by BENCH_N (0..8) positional lights around it, specular on. */
static void sweep_lights(void)
{
    int k, n = (int)bench_n(2);
    perspective_view(0.0, 7.0, 9.0);
    glEnable(GL_LIGHTING);
    for (k = 0; k < n && k < 8; k++) {
        float a = 6.2831853f * (float)k / 8.0f;
        light(GL_LIGHT0 + k, 5.0f * cosf(a), 3.0f, 5.0f * sinf(a), 1.0f, 0.2f + 0.2f * cosf(a),
              0.2f + 0.2f * cosf(a + 2.1f), 0.2f + 0.2f * cosf(a + 4.2f));
    }
    material(0.7f, 0.6f, 0.5f, 0.5f, 30.0f);
    ripple(320, 312);
}

/* The peak resident set of this program, in KiB: /proc/self/status's VmHWM, the high-water mark of its own memory
 * map. getrusage's ru_maxrss (and so wait4's) is no use here: it also keeps the peak of the map the process had
 * before its execve, which for a child spawned by vfork or posix_spawn (as Rust's Command does) is the parent's.
 * ru_maxrss only where there is no /proc. */
static long peak_rss_kib(void)
{
    char line[256];
    long kib = -1;
    FILE *f = fopen("/proc/self/status", "r");
    if (f) {
        while (kib < 0 && fgets(line, sizeof line, f))
            if (sscanf(line, "VmHWM: %ld", &kib) != 1)
                kib = -1;
        fclose(f);
    }
    if (kib < 0) {
        struct rusage ru;
        getrusage(RUSAGE_SELF, &ru);
        kib = ru.ru_maxrss;
    }
    return kib;
}

static const struct scene_entry {
    const char *name;
    void (*draw)(void);
} scene_list[] = {
    {"cubes540", cubes540},
    {"spheres", spheres},
    {"spheres_blend", spheres_blend},
    {"spotfloor", spotfloor},
    {"fill", fill},
    {"mesh200k", mesh200k},
    {"mesh200k_list", mesh200k_list},
    {"mesh200k_arrays", mesh200k_arrays},
    {"mesh200k_elements", mesh200k_elements},
    {"tex_fill", tex_fill},
    {"small1000", small1000},
    {"small1000_list", small1000_list},
    {"batches10k", batches10k},
    {"sweep_triangles", sweep_triangles},
    {"sweep_lights", sweep_lights},
#ifndef BENCH_TINYGL
    {"spheres_stencil", spheres_stencil},
    {"spotfloor_fog", spotfloor_fog},
    {"mesh200k_vbo", mesh200k_vbo},
    {"tex_mesh", tex_mesh},
#endif
};

int main(int argc, char **argv)
{
    int frames, f;
    size_t k;
    const char *size = getenv("BENCH_SIZE");
    void (*scene)(void) = NULL;
#ifdef BENCH_TINYGL
    ZBuffer *zb;
#else
    OSMesaContext ctx;
#endif
    if (argc > 1 && !strcmp(argv[1], "--notes")) {
        for (k = 0; k < sizeof tinygl_notes / sizeof tinygl_notes[0]; k++)
            printf("%s\t%s\t%s\n", tinygl_notes[k].kind, tinygl_notes[k].scene, tinygl_notes[k].text);
        return 0;
    }
    if (argc < 4) {
        fprintf(stderr, "usage: bench SCENE FRAMES OUT.pam [nicest|fastest|phong]\n");
        return 2;
    }
#ifdef BENCH_TINYGL
    for (k = 0; k < sizeof tinygl_notes / sizeof tinygl_notes[0]; k++)
        if (!strcmp(tinygl_notes[k].kind, "n/a") && !strcmp(tinygl_notes[k].scene, argv[1])) {
            printf("n/a %s\n", tinygl_notes[k].text);
            return 3;
        }
#endif
    for (k = 0; k < sizeof scene_list / sizeof scene_list[0]; k++)
        if (!strcmp(argv[1], scene_list[k].name))
            scene = scene_list[k].draw;
    if (!scene) { fprintf(stderr, "unknown scene %s\n", argv[1]); return 2; }
    if (size && *size && (sscanf(size, "%dx%d", &W, &H) != 2 || W < 4 || H < 1 || W % 4)) {
        fprintf(stderr, "BENCH_SIZE=%s: want WxH, W a multiple of 4\n", size);
        return 2;
    }
    frames = atoi(argv[2]);
    buf = calloc((size_t)W * (size_t)H, 4);
#ifdef BENCH_TINYGL
    tinygl_pixels = calloc((size_t)W * (size_t)H, sizeof(PIXEL));
    zb = buf && tinygl_pixels ? ZB_open(W, H, ZB_MODE_RGBA, tinygl_pixels) : NULL;
    if (!zb) { fprintf(stderr, "no context\n"); return 2; }
    glInit(zb);
#else
    /* A stencil buffer only for the scenes that use one (both libraries then store depth and stencil). */
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, strstr(argv[1], "stencil") ? 8 : 0, 0, NULL);
    if (!buf || !ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "no context\n");
        return 2;
    }
#endif
    if (argc > 4 && !strcmp(argv[4], "fastest"))
        glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FASTEST);
    /* Per-pixel lighting (GL_WIN_phong_shading, 0x80EA) for the smooth scenes; cubes540 stays flat. */
    if (argc > 4 && !strcmp(argv[4], "phong"))
        glShadeModel(0x80EA);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    for (f = 0; f < frames; f++) {
        double t0 = now_ms();
        glClearColor(0.08f, 0.09f, 0.12f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        scene();
        glFinish();
        printf("frame %d %.3f ms\n", f, now_ms() - t0);
        fflush(stdout);
    }
    save(argv[3]);
    printf("peak_rss_kib %ld\n", peak_rss_kib());
#ifdef BENCH_TINYGL
    glClose();
    ZB_close(zb);
    free(tinygl_pixels);
#else
    OSMesaDestroyContext(ctx);
#endif
    free(buf);
    return 0;
}
