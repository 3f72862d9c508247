/* texenv_probe.c: the texture environment as Mesa 22's OSMesa (llvmpipe) computes it, for tests/texenv_llvmpipe.rs.
 *
 * Built against the system's OSMesa only. Draws one-pixel points (each its own primary colour, each sampling its
 * own texel of a 256x256 NEAREST texture on every unit) under many environments: every legacy mode on every base
 * format, then random multitexture set-ups of COMBINE (every function, source, operand and scale, crossbar
 * sources, disabled units in the chain). After glReadPixels it prints, per configuration, a line
 *   C units
 *   U enabled format mode combine_rgb combine_a src_rgb[3] src_a[3] op_rgb[3] op_a[3] rgb_scale a_scale env[4]
 *     (env colour as float bits; one U line per unit; error = glGetError after the set-up)
 * and per point
 *   P x y primary[4] (float bits) texel bytes of each unit [units][4] result bytes [4]
 * The Rust side replays the same inputs through softgl::pipeline::texenv and compares the bytes. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 256
#define H 256
#define UNITS 3
#define PER_CONFIG 48
#define NFMT 6

static const GLenum formats[NFMT] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA};
static const int channels[NFMT] = {1, 1, 2, 1, 3, 4};

static uint64_t rng = 0x9e3779b97f4a7c15ull;
static uint32_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (uint32_t)(rng >> 16);
}
static uint32_t pick(uint32_t n) { return next() % n; }

static unsigned char texel[UNITS][H][W][4];
static GLuint tex[UNITS][NFMT];

static uint32_t bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, 4);
    return u;
}

/* A random colour component: mostly 16-bit fractions, sometimes exactly 0, 1, 0.5 or k/255. */
static float component(void)
{
    switch (pick(8)) {
    case 0:
        return 0.0f;
    case 1:
        return 1.0f;
    case 2:
        return (float)pick(256) / 255.0f;
    default:
        return (float)pick(65536) / 65535.0f;
    }
}

struct unit_cfg {
    int enabled, fmt;
    GLint mode, crgb, ca, srgb[3], sa[3], orgb[3], oa[3], rgb_scale, a_scale;
    float env[4];
};

struct config {
    int units;
    struct unit_cfg u[UNITS];
    int first, count;
    GLenum error;
};

#define MAXCFG 2000
static struct config cfgs[MAXCFG];
static int ncfg;
static float prim[W * H][4];

static void set_unit(int i, const struct unit_cfg *c)
{
    glActiveTexture(GL_TEXTURE0 + i);
    if (!c->enabled) {
        glDisable(GL_TEXTURE_2D);
        return;
    }
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex[i][c->fmt]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, c->mode);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c->env);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, c->crgb);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, c->ca);
    for (int k = 0; k < 3; k++) {
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB + k, c->srgb[k]);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA + k, c->sa[k]);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + k, c->orgb[k]);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + k, c->oa[k]);
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_RGB_SCALE, c->rgb_scale);
    glTexEnvi(GL_TEXTURE_ENV, GL_ALPHA_SCALE, c->a_scale);
}

static void default_unit(struct unit_cfg *c)
{
    c->enabled = 1;
    c->fmt = 5;
    c->mode = GL_MODULATE;
    c->crgb = c->ca = GL_MODULATE;
    c->srgb[0] = c->sa[0] = GL_TEXTURE;
    c->srgb[1] = c->sa[1] = GL_PREVIOUS;
    c->srgb[2] = c->sa[2] = GL_CONSTANT;
    c->orgb[0] = c->orgb[1] = GL_SRC_COLOR;
    c->orgb[2] = GL_SRC_ALPHA;
    c->oa[0] = c->oa[1] = c->oa[2] = GL_SRC_ALPHA;
    c->rgb_scale = c->a_scale = 1;
    for (int k = 0; k < 4; k++)
        c->env[k] = component();
}

static GLint random_source(void)
{
    static const GLint s[] = {GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS, GL_TEXTURE0, GL_TEXTURE1,
                              GL_TEXTURE2, GL_TEXTURE, GL_PREVIOUS};
    return s[pick(sizeof s / sizeof s[0])];
}

static void random_combine(struct unit_cfg *c)
{
    static const GLint rgb_modes[] = {GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE,
                                      GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA};
    static const GLint a_modes[] = {GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT};
    static const GLint ops[] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA};
    static const GLint scales[] = {1, 1, 2, 4};
    c->mode = GL_COMBINE;
    c->crgb = rgb_modes[pick(8)];
    c->ca = a_modes[pick(6)];
    for (int k = 0; k < 3; k++) {
        c->srgb[k] = random_source();
        c->sa[k] = random_source();
        c->orgb[k] = ops[pick(4)];
        c->oa[k] = ops[2 + pick(2)];
    }
    c->rgb_scale = scales[pick(4)];
    c->a_scale = scales[pick(4)];
    if (pick(4) == 0)
        for (int k = 0; k < 4; k++)
            c->env[k] = (float)pick(2001) / 1000.0f - 0.5f; /* out of [0, 1] too: stored clamped */
}

static void add_config(struct config *c)
{
    if (ncfg == MAXCFG)
        return;
    cfgs[ncfg++] = *c;
}

int main(void)
{
    static unsigned char pixels[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "no OSMesa context\n");
        return 2;
    }
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);

    for (int u = 0; u < UNITS; u++) {
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                for (int k = 0; k < 4; k++)
                    texel[u][y][x][k] = (unsigned char)next();
        glActiveTexture(GL_TEXTURE0 + u);
        glGenTextures(NFMT, tex[u]);
        for (int f = 0; f < NFMT; f++) {
            static unsigned char data[W * H * 4];
            for (int i = 0; i < W * H; i++) {
                const unsigned char *t = &texel[u][0][0][0] + 4 * i;
                unsigned char *d = data + channels[f] * i;
                switch (formats[f]) {
                case GL_ALPHA:
                    d[0] = t[3];
                    break;
                case GL_LUMINANCE_ALPHA:
                    d[0] = t[0];
                    d[1] = t[3];
                    break;
                default:
                    memcpy(d, t, channels[f]);
                }
            }
            glBindTexture(GL_TEXTURE_2D, tex[u][f]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glTexImage2D(GL_TEXTURE_2D, 0, formats[f], W, H, 0, formats[f] == GL_INTENSITY ? GL_LUMINANCE : formats[f],
                         GL_UNSIGNED_BYTE, data);
            if (glGetError() != GL_NO_ERROR) {
                fprintf(stderr, "glTexImage2D failed\n");
                return 2;
            }
        }
    }

    /* Every legacy mode on every base format, one unit; then the same on unit 1 after a MODULATE unit 0. */
    static const GLint legacy[] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD};
    for (int two = 0; two < 2; two++)
        for (int m = 0; m < 5; m++)
            for (int f = 0; f < NFMT; f++)
                for (int rep = 0; rep < 3; rep++) {
                    struct config c;
                    memset(&c, 0, sizeof c);
                    c.units = two ? 2 : 1;
                    default_unit(&c.u[0]);
                    default_unit(&c.u[1]);
                    struct unit_cfg *t = &c.u[two];
                    t->fmt = f;
                    t->mode = legacy[m];
                    if (two)
                        c.u[0].fmt = pick(NFMT);
                    add_config(&c);
                }
    /* Random COMBINE (and some legacy) set-ups on one to three units. */
    while (ncfg < (W * H) / PER_CONFIG) {
        struct config c;
        memset(&c, 0, sizeof c);
        c.units = 1 + pick(UNITS);
        for (int u = 0; u < c.units; u++) {
            default_unit(&c.u[u]);
            c.u[u].fmt = pick(NFMT);
            c.u[u].enabled = pick(8) != 0;
            if (pick(6) == 0)
                c.u[u].mode = legacy[pick(5)];
            else
                random_combine(&c.u[u]);
        }
        add_config(&c);
    }

    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    int n = 0;
    for (int i = 0; i < ncfg; i++) {
        struct config *c = &cfgs[i];
        while (glGetError() != GL_NO_ERROR)
            ;
        for (int u = 0; u < UNITS; u++) {
            struct unit_cfg off;
            memset(&off, 0, sizeof off);
            set_unit(u, u < c->units ? &c->u[u] : &off);
        }
        c->error = glGetError();
        c->first = n;
        c->count = PER_CONFIG;
        glBegin(GL_POINTS);
        for (int k = 0; k < PER_CONFIG && n < W * H; k++, n++) {
            int x = n % W, y = n / W;
            for (int j = 0; j < 4; j++)
                prim[n][j] = component();
            glColor4fv(prim[n]);
            for (int u = 0; u < UNITS; u++)
                glMultiTexCoord2f(GL_TEXTURE0 + u, (x + 0.5f) / W, (y + 0.5f) / H);
            glVertex2f(x + 0.5f, y + 0.5f);
        }
        glEnd();
        if (n >= W * H) {
            c->count = n - c->first;
            ncfg = i + 1;
            break;
        }
    }
    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);

    for (int i = 0; i < ncfg; i++) {
        struct config *c = &cfgs[i];
        printf("C %d %u\n", c->units, c->error);
        for (int u = 0; u < c->units; u++) {
            const struct unit_cfg *t = &c->u[u];
            printf("U %d %u %d %d %d", t->enabled, formats[t->fmt], t->mode, t->crgb, t->ca);
            for (int k = 0; k < 3; k++)
                printf(" %d", t->srgb[k]);
            for (int k = 0; k < 3; k++)
                printf(" %d", t->sa[k]);
            for (int k = 0; k < 3; k++)
                printf(" %d", t->orgb[k]);
            for (int k = 0; k < 3; k++)
                printf(" %d", t->oa[k]);
            printf(" %d %d", t->rgb_scale, t->a_scale);
            for (int k = 0; k < 4; k++)
                printf(" %08x", bits(t->env[k]));
            printf("\n");
        }
        for (int p = c->first; p < c->first + c->count; p++) {
            int x = p % W, y = p / W;
            printf("P %d %d", x, y);
            for (int j = 0; j < 4; j++)
                printf(" %08x", bits(prim[p][j]));
            for (int u = 0; u < UNITS; u++)
                printf(" %d %d %d %d", texel[u][y][x][0], texel[u][y][x][1], texel[u][y][x][2], texel[u][y][x][3]);
            const unsigned char *o = pixels + 4 * (y * W + x);
            printf(" %d %d %d %d\n", o[0], o[1], o[2], o[3]);
        }
    }
    OSMesaDestroyContext(ctx);
    return 0;
}
