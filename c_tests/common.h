/* common.h: helpers shared by the softgl comparison programs in c_tests/.
 *
 * Every program is compiled twice, once against softgl (libsoftgl.so and the headers in include/) and once against
 * the system's Mesa OSMesa + GLU, and run with an output directory as argv[1]. tests/c_compare.rs then compares what
 * the two runs wrote there:
 *   - images: DIR/NAME.pam, binary PAM (P7), RGB_ALPHA, 8 bits per channel, top row first;
 *   - text:   DIR/NAME.txt, compared line by line, exactly.
 *
 * A program declares its tolerance on one comment line (defaults max-diff=1 coverage=0):
 *     softgl-test: max-diff=N coverage=M
 *
 * Only standard C99, GL 1.1-1.3, GLU and OSMesa names are used here, so that this header compiles against both
 * Mesa's and softgl's GL headers.
 */
#ifndef SOFTGL_C_TESTS_COMMON_H
#define SOFTGL_C_TESTS_COMMON_H

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#if defined(__GNUC__)
#define SG_UNUSED __attribute__((unused))
#else
#define SG_UNUSED
#endif

/* The output directory (argv[1]); set by sg_init. */
static const char *sg_dir = ".";

/* Exits with status 2 and a message on stderr: a setup failure (the only reason a program exits non-zero). */
static SG_UNUSED void sg_fail(const char *what)
{
    fprintf(stderr, "setup failure: %s\n", what);
    exit(2);
}

/* Reads argv[1] (the output directory). Call first in main. */
static SG_UNUSED void sg_init(int argc, char **argv)
{
    if (argc < 2)
        sg_fail("usage: PROGRAM OUTPUT_DIR");
    sg_dir = argv[1];
}

static SG_UNUSED void sg_path(char *out, size_t n, const char *name, const char *ext)
{
    snprintf(out, n, "%s/%s.%s", sg_dir, name, ext);
}

/* Writes DIR/NAME.pam from `rgba`, `w`x`h` pixels of 4 bytes, rows `stride` bytes apart (0 = 4*w).
 * If `top_first` is 0 the buffer is GL-style (row 0 at the bottom) and the rows are flipped on output. */
static SG_UNUSED void sg_write_image_ex(const char *name, int w, int h, const unsigned char *rgba, int stride,
                                        int top_first)
{
    char path[1024];
    FILE *f;
    int y;
    if (stride == 0)
        stride = 4 * w;
    sg_path(path, sizeof path, name, "pam");
    f = fopen(path, "wb");
    if (!f)
        sg_fail("cannot open image file");
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", w, h);
    for (y = 0; y < h; y++) {
        int row = top_first ? y : h - 1 - y;
        fwrite(rgba + (size_t)row * (size_t)stride, 1, (size_t)w * 4, f);
    }
    fclose(f);
}

/* Writes DIR/NAME.pam from a GL-style (bottom row first), tightly packed RGBA buffer. */
static SG_UNUSED void sg_write_image(const char *dir, const char *name, int w, int h, const unsigned char *rgba)
{
    sg_dir = dir;
    sg_write_image_ex(name, w, h, rgba, 0, 0);
}

/* glFinish, then reads the w x h colour buffer at (0,0) with glReadPixels(GL_RGBA, GL_UNSIGNED_BYTE) and writes it
 * as DIR/NAME.pam. Restores GL_PACK_ALIGNMENT 4 / GL_PACK_ROW_LENGTH 0 assumptions: it sets alignment 1 and row
 * length 0 for the read and puts back the previous values. */
static SG_UNUSED void sg_snapshot(const char *name, int w, int h)
{
    GLint align = 4, rowlen = 0;
    unsigned char *px = (unsigned char *)malloc((size_t)w * (size_t)h * 4);
    if (!px)
        sg_fail("out of memory");
    memset(px, 0, (size_t)w * (size_t)h * 4);
    glFinish();
    glGetIntegerv(GL_PACK_ALIGNMENT, &align);
    glGetIntegerv(GL_PACK_ROW_LENGTH, &rowlen);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glPixelStorei(GL_PACK_ALIGNMENT, align);
    glPixelStorei(GL_PACK_ROW_LENGTH, rowlen);
    sg_write_image_ex(name, w, h, px, 0, 0);
    free(px);
}

/* Reads the w x h stencil and depth buffers at (0,0) and writes them as DIR/NAME.pam: red the stencil index times
 * `stencil_scale`, green and blue the top 16 bits of the depth (GL_UNSIGNED_INT), alpha 255. */
static SG_UNUSED void sg_snapshot_depth_stencil(const char *name, int w, int h, int stencil_scale)
{
    size_t n = (size_t)w * (size_t)h, i;
    unsigned char *st = (unsigned char *)malloc(n), *img = (unsigned char *)malloc(4 * n);
    GLuint *z = (GLuint *)malloc(4 * n);
    GLint align = 4;
    if (!st || !img || !z)
        sg_fail("out of memory");
    glGetIntegerv(GL_PACK_ALIGNMENT, &align);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
    glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z);
    glPixelStorei(GL_PACK_ALIGNMENT, align);
    for (i = 0; i < n; i++) {
        img[4 * i] = (unsigned char)(st[i] * stencil_scale);
        img[4 * i + 1] = (unsigned char)(z[i] >> 24);
        img[4 * i + 2] = (unsigned char)(z[i] >> 16);
        img[4 * i + 3] = 255;
    }
    sg_write_image_ex(name, w, h, img, 0, 0);
    free(st);
    free(img);
    free(z);
}

/* Window coordinates as object coordinates: an orthographic projection of [0, w] x [0, h] (depth [-1, 1]) and an
 * identity modelview, the matrix mode left at GL_MODELVIEW. */
static SG_UNUSED void sg_ortho_pixels(int w, int h)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)w, 0.0, (double)h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* The quad (x0, y0) (x1, y0) (x1, y1) (x0, y1) at depth z, counter-clockwise for x0 < x1, y0 < y1. */
static SG_UNUSED void sg_quad(GLfloat x0, GLfloat y0, GLfloat x1, GLfloat y1, GLfloat z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

/* Appends printf-formatted text to DIR/NAME.txt. Print floats with %.9g. */
static SG_UNUSED void sg_text(const char *name, const char *fmt, ...)
{
    char path[1024];
    FILE *f;
    va_list ap;
    sg_path(path, sizeof path, name, "txt");
    f = fopen(path, "a");
    if (!f)
        sg_fail("cannot open text file");
    va_start(ap, fmt);
    vfprintf(f, fmt, ap);
    va_end(ap);
    fclose(f);
}

/* Appends "LABEL: 0xERROR" (the result of one glGetError call) to DIR/NAME.txt. */
static SG_UNUSED void sg_err(const char *name, const char *label)
{
    GLenum e = glGetError();
    sg_text(name, "%s: 0x%04x\n", label, (unsigned)e);
}

/* Formats one value with %.9g, except that -0 prints as 0 and every NaN as "nan": the sign of a zero or of a NaN
 * is an accident of the order of operations (Mesa's glScale multiplies in place, giving -0 where a full matrix
 * product gives +0), not GL state that a program can rely on. Use printf directly where the sign matters. */
static SG_UNUSED int sg_fmt(char *out, size_t n, double v)
{
    if (v != v)
        return snprintf(out, n, " nan");
    if (v == 0.0)
        v = 0.0;
    return snprintf(out, n, " %.9g", v);
}

/* Prints `n` floats on one line: "LABEL: a b c ..." (see sg_fmt). */
static SG_UNUSED void sg_floats(const char *name, const char *label, const GLfloat *v, int n)
{
    char line[4096];
    size_t len;
    int i;
    len = (size_t)snprintf(line, sizeof line, "%s:", label);
    for (i = 0; i < n && len < sizeof line - 40; i++)
        len += (size_t)sg_fmt(line + len, sizeof line - len, (double)v[i]);
    sg_text(name, "%s\n", line);
}

/* Same for doubles (%.9g as well, so that float-stored values print identically). */
static SG_UNUSED void sg_doubles(const char *name, const char *label, const GLdouble *v, int n)
{
    char line[4096];
    size_t len;
    int i;
    len = (size_t)snprintf(line, sizeof line, "%s:", label);
    for (i = 0; i < n && len < sizeof line - 40; i++)
        len += (size_t)sg_fmt(line + len, sizeof line - len, v[i]);
    sg_text(name, "%s\n", line);
}

/* Same for integers. */
static SG_UNUSED void sg_ints(const char *name, const char *label, const GLint *v, int n)
{
    char line[4096];
    size_t len;
    int i;
    len = (size_t)snprintf(line, sizeof line, "%s:", label);
    for (i = 0; i < n && len < sizeof line - 40; i++)
        len += (size_t)snprintf(line + len, sizeof line - len, " %d", (int)v[i]);
    sg_text(name, "%s\n", line);
}

/* Prints glGetFloatv(pname) (n values) as "LABEL: ...". Unwritten slots print as -777. */
static SG_UNUSED void sg_getf(const char *name, const char *label, GLenum pname, int n)
{
    GLfloat v[16];
    int i;
    for (i = 0; i < 16; i++)
        v[i] = -777.0f;
    glGetFloatv(pname, v);
    sg_floats(name, label, v, n);
}

/* Prints glGetIntegerv(pname) (n values) as "LABEL: ...". Unwritten slots print as -777. */
static SG_UNUSED void sg_geti(const char *name, const char *label, GLenum pname, int n)
{
    GLint v[16];
    int i;
    for (i = 0; i < 16; i++)
        v[i] = -777;
    glGetIntegerv(pname, v);
    sg_ints(name, label, v, n);
}

/* A context with its own RGBA/UNSIGNED_BYTE buffer, made current. */
typedef struct {
    OSMesaContext ctx;
    unsigned char *buf;
    int w, h;
} sg_context;

/* Creates an OSMESA_RGBA context with a 24-bit depth buffer (no stencil, no accum) and a w x h buffer, makes it
 * current, and sets the viewport to the whole buffer. Exits with a setup failure if anything fails. */
static SG_UNUSED sg_context sg_make_context(int w, int h)
{
    sg_context c;
    c.w = w;
    c.h = h;
    c.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!c.ctx)
        sg_fail("OSMesaCreateContextExt");
    c.buf = (unsigned char *)calloc((size_t)w * (size_t)h, 4);
    if (!c.buf)
        sg_fail("out of memory");
    if (!OSMesaMakeCurrent(c.ctx, c.buf, GL_UNSIGNED_BYTE, w, h))
        sg_fail("OSMesaMakeCurrent");
    glViewport(0, 0, w, h);
    return c;
}

static SG_UNUSED void sg_destroy_context(sg_context *c)
{
    OSMesaDestroyContext(c->ctx);
    free(c->buf);
    c->buf = NULL;
    c->ctx = NULL;
}

#endif /* SOFTGL_C_TESTS_COMMON_H */
