/* probe.c: renders texture-sampling cases with the system's OSMesa (llvmpipe) for tests/sample_llvmpipe.rs.
 *
 * Each line of stdin is one case (see parse below); for each, one W x H screen-aligned quad is drawn under an
 * orthographic projection with the texture environment GL_REPLACE and texture coordinates (s, t, r, q) that are
 * affine in window x, y (so both triangles of the quad have the same planes and llvmpipe's interpolation of the
 * dyadic values chosen by the test is exact). The texels come from a hash both sides compute. The rendered
 * RGBA bytes, bottom row first, go to stdout.
 */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned hash(unsigned seed, unsigned level, unsigned face, unsigned x, unsigned y, unsigned z)
{
    unsigned h = seed * 0x9E3779B1u + level * 0x85EBCA77u + face * 0xC2B2AE3Du + z * 0x27D4EB2Fu +
                 y * 0x165667B1u + x * 0xD3A2646Cu;
    h ^= h >> 15;
    h *= 0x2C1B3C6Du;
    h ^= h >> 12;
    h *= 0x297A2D39u;
    h ^= h >> 15;
    return h;
}

enum { W = 64, H = 64 };

int main(void)
{
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "no OSMesa context\n");
        return 2;
    }
    char line[4096];
    while (fgets(line, sizeof line, stdin)) {
        int target, fmt, w, h, d, nlevels, seed, minf, magf, ws, wt, wr, base, maxlevel, cmpmode, cmpfunc, dmode, dtest;
        float bc[4], minlod, maxlod, objbias, unitbias, p[12];
        int n = sscanf(line,
                       "%d %d %d %d %d %d %d %d %d %d %d %d %f %f %f %f %f %f %d %d %f %f %d %d %d %d "
                       "%f %f %f %f %f %f %f %f %f %f %f %f",
                       &target, &fmt, &w, &h, &d, &nlevels, &seed, &minf, &magf, &ws, &wt, &wr, &bc[0], &bc[1],
                       &bc[2], &bc[3], &minlod, &maxlod, &base, &maxlevel, &objbias, &unitbias, &cmpmode, &cmpfunc,
                       &dmode, &dtest, &p[0], &p[1], &p[2], &p[3], &p[4], &p[5], &p[6], &p[7], &p[8], &p[9], &p[10],
                       &p[11]);
        if (n != 38) {
            fprintf(stderr, "bad case line (%d fields): %s", n, line);
            return 2;
        }
        GLenum tgt = target == 1 ? GL_TEXTURE_1D : target == 2 ? GL_TEXTURE_2D : target == 3 ? GL_TEXTURE_3D
                                                                                              : GL_TEXTURE_CUBE_MAP;
        GLuint tex;
        glGenTextures(1, &tex);
        glBindTexture(tgt, tex);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        static const GLenum ifmt[] = {GL_RGBA8, GL_RGB8, GL_LUMINANCE8, GL_ALPHA8, GL_LUMINANCE8_ALPHA8,
                                      GL_INTENSITY8, GL_DEPTH_COMPONENT16, GL_RGBA8};
        static const GLenum dfmt[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_LUMINANCE_ALPHA, GL_LUMINANCE,
                                      GL_DEPTH_COMPONENT, GL_RGBA};
        static const int ncomp[] = {4, 3, 1, 1, 2, 1, 1, 4};
        int faces = target == 6 ? 6 : 1;
        for (int level = 0; level < nlevels; level++) {
            int lw = w >> level, lh = h >> level, ld = d >> level;
            if (lw < 1) lw = 1;
            if (lh < 1) lh = 1;
            if (ld < 1) ld = 1;
            for (int face = 0; face < faces; face++) {
                size_t count = (size_t)lw * lh * ld;
                unsigned char *data = malloc(count * 4);
                unsigned short *data16 = (unsigned short *)data;
                size_t k = 0;
                for (int z = 0; z < ld; z++)
                    for (int y = 0; y < lh; y++)
                        for (int x = 0; x < lw; x++) {
                            unsigned v = fmt == 7 ? hash(seed, level, 0, 0, 0, 0) : hash(seed, level, face, x, y, z);
                            if (fmt == 6) {
                                data16[k++] = (unsigned short)(v & 0xffff);
                            } else {
                                for (int c = 0; c < ncomp[fmt]; c++)
                                    data[k++] = (unsigned char)(v >> (8 * c));
                            }
                        }
                GLenum type = fmt == 6 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_BYTE;
                if (target == 1)
                    glTexImage1D(GL_TEXTURE_1D, level, ifmt[fmt], lw, 0, dfmt[fmt], type, data);
                else if (target == 2)
                    glTexImage2D(GL_TEXTURE_2D, level, ifmt[fmt], lw, lh, 0, dfmt[fmt], type, data);
                else if (target == 3)
                    glTexImage3D(GL_TEXTURE_3D, level, ifmt[fmt], lw, lh, ld, 0, dfmt[fmt], type, data);
                else
                    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, level, ifmt[fmt], lw, lh, 0, dfmt[fmt],
                                 type, data);
                free(data);
            }
        }
        glTexParameteri(tgt, GL_TEXTURE_MIN_FILTER, minf);
        glTexParameteri(tgt, GL_TEXTURE_MAG_FILTER, magf);
        glTexParameteri(tgt, GL_TEXTURE_WRAP_S, ws);
        glTexParameteri(tgt, GL_TEXTURE_WRAP_T, wt);
        glTexParameteri(tgt, GL_TEXTURE_WRAP_R, wr);
        glTexParameterfv(tgt, GL_TEXTURE_BORDER_COLOR, bc);
        glTexParameterf(tgt, GL_TEXTURE_MIN_LOD, minlod);
        glTexParameterf(tgt, GL_TEXTURE_MAX_LOD, maxlod);
        glTexParameteri(tgt, GL_TEXTURE_BASE_LEVEL, base);
        glTexParameteri(tgt, GL_TEXTURE_MAX_LEVEL, maxlevel);
        glTexParameterf(tgt, GL_TEXTURE_LOD_BIAS, objbias);
        glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, unitbias);
        glTexParameteri(tgt, GL_TEXTURE_COMPARE_MODE, cmpmode);
        glTexParameteri(tgt, GL_TEXTURE_COMPARE_FUNC, cmpfunc);
        glTexParameteri(tgt, GL_DEPTH_TEXTURE_MODE, dmode);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        glEnable(tgt);

        glViewport(0, 0, W, H);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0, W, 0, H, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (dtest) {
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_ALWAYS);
        } else {
            glDisable(GL_DEPTH_TEST);
        }
        static const float cx[4] = {0, W, W, 0}, cy[4] = {0, 0, H, H};
        glBegin(GL_QUADS);
        for (int i = 0; i < 4; i++) {
            float v[4];
            for (int c = 0; c < 4; c++)
                v[c] = p[3 * c] + p[3 * c + 1] * cx[i] + p[3 * c + 2] * cy[i];
            glTexCoord4fv(v);
            glVertex2f(cx[i], cy[i]);
        }
        glEnd();
        glFinish();
        fwrite(buf, 1, sizeof buf, stdout);
        fflush(stdout);
        glDisable(tgt);
        glDeleteTextures(1, &tex);
        if (glGetError() != GL_NO_ERROR) {
            fprintf(stderr, "GL error in case: %s", line);
            return 2;
        }
    }
    OSMesaDestroyContext(ctx);
    return 0;
}
