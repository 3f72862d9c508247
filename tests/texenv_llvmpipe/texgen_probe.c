/* texgen_probe.c: texture coordinate generation as Mesa 22's OSMesa (llvmpipe) computes it, for
 * tests/texenv_llvmpipe.rs.
 *
 * Built against the system's OSMesa only. Random set-ups (modelview at glTexGen time and at draw time, planes,
 * the mode and enable of S, T, R, Q, GL_NORMALIZE) and points with random positions, normals and texture
 * coordinates go through GL_FEEDBACK with GL_4D_COLOR_TEXTURE, which returns the texture coordinates the vertex
 * program generated (the texture matrix is the identity). Prints, floats as bits:
 *   G normalize mv_spec[16] mv_draw[16] then per coordinate: enabled mode object_plane[4] eye_plane_given[4]
 *     eye_plane_stored[4] (glGetTexGenfv), then Mesa's inverses of mv_spec and mv_draw (rows, read back as the
 *     eye planes (1,0,0,0) ... (0,0,0,1) of unit 1 are stored: p times the inverse)
 *   V object[4] normal[3] texcoord[4] generated[4] */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint64_t rng = 0x243f6a8885a308d3ull;
static uint32_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (uint32_t)(rng >> 16);
}
static uint32_t pick(uint32_t n) { return next() % n; }
/* A float in [-a, a] with 16 random bits. */
static float uni(float a) { return ((float)pick(65536) / 32767.5f - 1.0f) * a; }
static uint32_t bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, 4);
    return u;
}
static void pf(const float *v, int n)
{
    for (int i = 0; i < n; i++)
        printf(" %08x", bits(v[i]));
}

/* A random modelview: rotations, translations, scales (the common kinds Mesa's matrix code special-cases) or a
 * general matrix. */
/* Mesa's inverse of the current modelview, row by row: unit 1's eye planes e_i are stored as e_i times it. */
static void mesa_inverse(float rows[16])
{
    static const GLenum c4[4] = {GL_S, GL_T, GL_R, GL_Q};
    glActiveTexture(GL_TEXTURE1);
    for (int i = 0; i < 4; i++) {
        float e[4] = {0, 0, 0, 0};
        e[i] = 1;
        glTexGenfv(c4[i], GL_EYE_PLANE, e);
        glGetTexGenfv(c4[i], GL_EYE_PLANE, rows + 4 * i);
    }
    glActiveTexture(GL_TEXTURE0);
}

static void random_modelview(void)
{
    glLoadIdentity();
    switch (pick(5)) {
    case 0:
        break;
    case 1:
        glTranslatef(uni(5), uni(5), uni(5));
        break;
    case 2:
        glTranslatef(uni(3), uni(3), uni(3));
        glRotatef(uni(180), uni(1), uni(1), uni(1));
        break;
    case 3:
        glRotatef(uni(180), uni(1), uni(1), uni(1));
        glScalef(0.5f + pick(100) / 40.0f, 0.5f + pick(100) / 40.0f, 0.5f + pick(100) / 40.0f);
        glTranslatef(uni(2), uni(2), uni(2));
        break;
    default: {
        float m[16];
        for (int i = 0; i < 16; i++)
            m[i] = uni(2);
        m[3] = m[7] = m[11] = 0;
        m[15] = 1;
        if (pick(3) == 0) {
            m[3] = uni(0.02f);
            m[7] = uni(0.02f);
            m[11] = uni(0.02f);
        }
        glLoadMatrixf(m);
    }
    }
}

int main(void)
{
    static unsigned char pixels[64 * 64 * 4];
    static GLfloat fb[1 << 16];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 64, 64)) {
        fprintf(stderr, "no OSMesa context\n");
        return 2;
    }
    unsigned char texel[4] = {255, 255, 255, 255};
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1000, 1000, -1000, 1000, -1000, 1000);
    glMatrixMode(GL_MODELVIEW);

    static const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
    static const GLenum caps[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};
    static const GLenum st_modes[5] = {GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP, GL_REFLECTION_MAP,
                                       GL_NORMAL_MAP};
    static const GLenum r_modes[4] = {GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_REFLECTION_MAP, GL_NORMAL_MAP};
    for (int cfg = 0; cfg < 600; cfg++) {
        float mv_spec[16], mv_draw[16], inv_spec[16], inv_draw[16];
        int normalize = pick(2);
        GLenum mode[4];
        int enabled[4];
        float obj[4][4], eye[4][4], stored[4][4];
        random_modelview();
        glGetFloatv(GL_MODELVIEW_MATRIX, mv_spec);
        mesa_inverse(inv_spec);
        /* Sphere maps usually on S and T together, reflection maps on S, T and R together. */
        int style = pick(4);
        for (int c = 0; c < 4; c++) {
            if (style == 0)
                mode[c] = c < 2 ? GL_SPHERE_MAP : GL_OBJECT_LINEAR;
            else if (style == 1)
                mode[c] = c < 3 ? (pick(2) ? GL_REFLECTION_MAP : GL_NORMAL_MAP) : GL_EYE_LINEAR;
            else
                mode[c] = c < 2 ? st_modes[pick(5)] : c == 2 ? r_modes[pick(4)] : st_modes[pick(2)];
            enabled[c] = pick(5) != 0;
            for (int k = 0; k < 4; k++) {
                obj[c][k] = uni(2);
                eye[c][k] = uni(2);
            }
            glTexGeni(coords[c], GL_TEXTURE_GEN_MODE, mode[c]);
            glTexGenfv(coords[c], GL_OBJECT_PLANE, obj[c]);
            glTexGenfv(coords[c], GL_EYE_PLANE, eye[c]);
            glGetTexGenfv(coords[c], GL_EYE_PLANE, stored[c]);
            if (enabled[c])
                glEnable(caps[c]);
            else
                glDisable(caps[c]);
        }
        if (pick(2))
            random_modelview();
        glGetFloatv(GL_MODELVIEW_MATRIX, mv_draw);
        mesa_inverse(inv_draw);
        if (normalize)
            glEnable(GL_NORMALIZE);
        else
            glDisable(GL_NORMALIZE);
        if (glGetError() != GL_NO_ERROR) {
            fprintf(stderr, "set-up error\n");
            return 2;
        }
        printf("G %d", normalize);
        pf(mv_spec, 16);
        pf(mv_draw, 16);
        for (int c = 0; c < 4; c++) {
            printf(" %d %d", enabled[c], mode[c]);
            pf(obj[c], 4);
            pf(eye[c], 4);
            pf(stored[c], 4);
        }
        pf(inv_spec, 16);
        pf(inv_draw, 16);
        printf("\n");

        enum { N = 12 };
        float pos[N][4], nrm[N][3], tc[N][4];
        for (int i = 0; i < N; i++) {
            for (int k = 0; k < 3; k++) {
                pos[i][k] = uni(10);
                nrm[i][k] = uni(1);
            }
            pos[i][3] = pick(3) ? 1.0f : 0.5f + pick(100) / 64.0f;
            for (int k = 0; k < 4; k++)
                tc[i][k] = uni(1);
        }
        glFeedbackBuffer(sizeof fb / sizeof fb[0], GL_4D_COLOR_TEXTURE, fb);
        glRenderMode(GL_FEEDBACK);
        glBegin(GL_POINTS);
        for (int i = 0; i < N; i++) {
            glNormal3fv(nrm[i]);
            glTexCoord4fv(tc[i]);
            glVertex4fv(pos[i]);
        }
        glEnd();
        int n = glRenderMode(GL_RENDER);
        int at = 0;
        for (int i = 0; i < N; i++) {
            if (at + 13 > n || fb[at] != GL_POINT_TOKEN) {
                fprintf(stderr, "feedback: %d values, point %d missing\n", n, i);
                return 2;
            }
            printf("V");
            pf(pos[i], 4);
            pf(nrm[i], 3);
            pf(tc[i], 4);
            pf(fb + at + 9, 4);
            printf("\n");
            at += 13;
        }
    }
    OSMesaDestroyContext(ctx);
    return 0;
}
