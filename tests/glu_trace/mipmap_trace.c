/* mipmap_trace: the GL calls and bytes of Mesa's GLU image functions, for tests/glu_mipmap_trace.rs.
 *
 * Linked against the system's libGLU only: this program defines the GL functions GLU's mipmap.c calls
 * (glGetIntegerv, glGetString, glPixelStorei, glTexImage1D/2D/3D, glGetTexLevelParameteriv) over a simulated state
 * set per case, so that libGLU's calls land here and are printed, one line each:
 *     GI pname | GS name | PS pname value | GTLP target level pname
 *     TI1 target level ifmt w border format type BYTES | TI2 target level ifmt w h border format type BYTES
 *     TI3 target level ifmt w h d border format type BYTES
 * where BYTES is "null" or the image's rows as GL would read them under the unpack state GLU has set at that
 * moment (row length, skip rows / pixels, alignment; image height and skip images in 3D), each row's w pixels in
 * hex, rows separated by '|', images by '/'. The simulated proxy texture accepts a level-l image when every side
 * is at most (max texture size >> l).
 *
 * Each input line is a case:
 *     S format win hin typein wout hout typeout outlen UNPACK6 PACK6 HEX       (gluScaleImage)
 *     M kind target ifmt w h d format type user base max maxsize version UNPACK8 PACK8 HEX
 * with kind 1 / 2 / 3 gluBuild{1,2,3}DMipmaps, 11 / 12 / 13 gluBuild{1,2,3}DMipmapLevels, version 0 ("1.0") or
 * 1 ("2.1 Mesa"), UNPACK6 / PACK6 = alignment row_length skip_rows skip_pixels swap_bytes lsb_first (UNPACK8 /
 * PACK8 then skip_images image_height), HEX the client image. The output of a case starts with "CASE n", ends with "RET code" and, for S,
 * "OUT hex" (the output buffer, first filled with 0xA5). Blocks GLU allocates start as zeros (glibc's M_PERTURB), as
 * softgl's scratch images do. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glu.h>
#include <malloc.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static GLint state[0x10000];
static GLint proxy_w, proxy_h, proxy_d;
static int version;

static int comps(GLenum format)
{
    switch (format) {
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
    case GL_LUMINANCE_ALPHA: return 2;
    default: return 1;
    }
}

static int group_bytes(GLenum format, GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return comps(format);
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2 * comps(format);
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4 * comps(format);
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return 1;
    case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV:
    case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV: return 4;
    default: return 2;
    }
}

static void print_image(GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type, const void *pixels)
{
    const unsigned char *p = pixels;
    int gs, len, stride, align, r, i, z, rows;
    if (!pixels) {
        printf(" null\n");
        return;
    }
    gs = group_bytes(format, type);
    len = state[GL_UNPACK_ROW_LENGTH] > 0 ? state[GL_UNPACK_ROW_LENGTH] : w;
    align = state[GL_UNPACK_ALIGNMENT];
    stride = len * gs;
    if (stride % align)
        stride += align - stride % align;
    rows = d > 0 && state[GL_UNPACK_IMAGE_HEIGHT] > 0 ? state[GL_UNPACK_IMAGE_HEIGHT] : h;
    putchar(' ');
    for (z = 0; z < (d > 0 ? d : 1); z++) {
        int image = d > 0 ? (state[GL_UNPACK_SKIP_IMAGES] + z) * rows : 0;
        if (z)
            putchar('/');
        for (r = 0; r < h; r++) {
            const unsigned char *row = p + (size_t)(image + state[GL_UNPACK_SKIP_ROWS] + r) * stride
                                       + (size_t)state[GL_UNPACK_SKIP_PIXELS] * gs;
            if (r)
                putchar('|');
            for (i = 0; i < w * gs; i++)
                printf("%02x", row[i]);
        }
    }
    putchar('\n');
}

void glGetIntegerv(GLenum pname, GLint *v)
{
    printf("GI %u\n", pname);
    *v = pname < 0x10000 ? state[pname] : 0;
}

const GLubyte *glGetString(GLenum name)
{
    printf("GS %u\n", name);
    return (const GLubyte *)(version ? "2.1 Mesa" : "1.0");
}

void glPixelStorei(GLenum pname, GLint v)
{
    printf("PS %u %d\n", pname, v);
    if (pname < 0x10000)
        state[pname] = v;
}

void glTexImage1D(GLenum target, GLint level, GLint ifmt, GLsizei w, GLint border, GLenum format, GLenum type,
                  const void *pixels)
{
    printf("TI1 %u %d %d %d %d %u %u", target, level, ifmt, w, border, format, type);
    if (target == GL_PROXY_TEXTURE_1D) {
        proxy_w = w;
        proxy_h = proxy_d = 1;
    }
    print_image(w, 1, 0, format, type, pixels);
}

void glTexImage2D(GLenum target, GLint level, GLint ifmt, GLsizei w, GLsizei h, GLint border, GLenum format,
                  GLenum type, const void *pixels)
{
    printf("TI2 %u %d %d %d %d %d %u %u", target, level, ifmt, w, h, border, format, type);
    if (target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_CUBE_MAP) {
        proxy_w = w;
        proxy_h = h;
        proxy_d = 1;
    }
    print_image(w, h, 0, format, type, pixels);
}

void glTexImage3D(GLenum target, GLint level, GLint ifmt, GLsizei w, GLsizei h, GLsizei d, GLint border,
                  GLenum format, GLenum type, const void *pixels)
{
    printf("TI3 %u %d %d %d %d %d %d %u %u", target, level, ifmt, w, h, d, border, format, type);
    if (target == GL_PROXY_TEXTURE_3D) {
        proxy_w = w;
        proxy_h = h;
        proxy_d = d;
    }
    print_image(w, h, d, format, type, pixels);
}

void glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint *v)
{
    GLint lim = state[GL_MAX_TEXTURE_SIZE] >> level;
    printf("GTLP %u %d %u\n", target, level, pname);
    *v = (proxy_w >= 0 && proxy_h >= 0 && proxy_d >= 0 && proxy_w <= lim && proxy_h <= lim && proxy_d <= lim) ? proxy_w
                                                                                                        : 0;
}

static unsigned char *hex(const char *s, size_t *n)
{
    size_t len = strspn(s, "0123456789abcdef") / 2, i;
    /* Zeros after the image: GLU's scalers read a pixel past the image's end with weight 0 (NaN times 0 is NaN
     * for floats); softgl reads bytes outside the client image as 0. */
    unsigned char *b = calloc(len + 4096, 1);
    for (i = 0; i < len; i++) {
        unsigned v;
        sscanf(s + 2 * i, "%2x", &v);
        b[i] = (unsigned char)v;
    }
    *n = len;
    return b;
}

static const GLenum store[2][8] = {
    {GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SWAP_BYTES,
     GL_UNPACK_LSB_FIRST, GL_UNPACK_SKIP_IMAGES, GL_UNPACK_IMAGE_HEIGHT},
    {GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_PACK_SWAP_BYTES,
     GL_PACK_LSB_FIRST, GL_PACK_SKIP_IMAGES, GL_PACK_IMAGE_HEIGHT},
};

static char *read_store(char *p, int which, int n)
{
    int k;
    for (k = 0; k < n; k++)
        state[store[which][k]] = (GLint)strtol(p, &p, 10);
    return p;
}

int main(void)
{
    char *line = NULL;
    size_t cap = 0;
    int n = 0;
    /* glibc fills each malloc'd block with 0x00 (and freed ones with 0xff): the bytes of GLU's scratch images it
     * never writes read as 0, as softgl's. */
    mallopt(M_PERTURB, 0xff);
    while (getline(&line, &cap, stdin) > 0) {
        char *p = line + 1;
        size_t len;
        unsigned char *data;
        int k;
        memset(state, 0, sizeof state);
        state[GL_UNPACK_ALIGNMENT] = state[GL_PACK_ALIGNMENT] = 4;
        printf("CASE %d\n", n++);
        if (line[0] == 'S') {
            GLenum format, tin, tout;
            int win, hin, wout, hout, outlen, rc;
            unsigned char *out;
            format = (GLenum)strtol(p, &p, 10);
            win = (int)strtol(p, &p, 10);
            hin = (int)strtol(p, &p, 10);
            tin = (GLenum)strtol(p, &p, 10);
            wout = (int)strtol(p, &p, 10);
            hout = (int)strtol(p, &p, 10);
            tout = (GLenum)strtol(p, &p, 10);
            outlen = (int)strtol(p, &p, 10);
            p = read_store(p, 0, 6);
            p = read_store(p, 1, 6);
            data = hex(p + strspn(p, " "), &len);
            out = malloc((size_t)outlen + 1);
            memset(out, 0xa5, (size_t)outlen);
            rc = gluScaleImage(format, win, hin, tin, data, wout, hout, tout, out);
            printf("RET %d\nOUT ", rc);
            for (k = 0; k < outlen; k++)
                printf("%02x", out[k]);
            putchar('\n');
            free(out);
        } else {
            int kind, w, h, d, user, base, max, rc = -1;
            GLenum target, format, type;
            GLint ifmt;
            kind = (int)strtol(p, &p, 10);
            target = (GLenum)strtol(p, &p, 10);
            ifmt = (GLint)strtol(p, &p, 10);
            w = (int)strtol(p, &p, 10);
            h = (int)strtol(p, &p, 10);
            d = (int)strtol(p, &p, 10);
            format = (GLenum)strtol(p, &p, 10);
            type = (GLenum)strtol(p, &p, 10);
            user = (int)strtol(p, &p, 10);
            base = (int)strtol(p, &p, 10);
            max = (int)strtol(p, &p, 10);
            state[GL_MAX_TEXTURE_SIZE] = (GLint)strtol(p, &p, 10);
            version = (int)strtol(p, &p, 10);
            p = read_store(p, 0, 8);
            p = read_store(p, 1, 8);
            data = hex(p + strspn(p, " "), &len);
            if (kind == 1)
                rc = gluBuild1DMipmaps(target, ifmt, w, format, type, data);
            else if (kind == 2)
                rc = gluBuild2DMipmaps(target, ifmt, w, h, format, type, data);
            else if (kind == 11)
                rc = gluBuild1DMipmapLevels(target, ifmt, w, format, type, user, base, max, data);
            else if (kind == 12)
                rc = gluBuild2DMipmapLevels(target, ifmt, w, h, format, type, user, base, max, data);
            else if (kind == 3)
                rc = gluBuild3DMipmaps(target, ifmt, w, h, d, format, type, data);
            else if (kind == 13)
                rc = gluBuild3DMipmapLevels(target, ifmt, w, h, d, format, type, user, base, max, data);
            printf("RET %d\n", rc);
        }
        free(data);
        fflush(stdout);
    }
    free(line);
    return 0;
}
