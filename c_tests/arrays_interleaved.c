/* arrays_interleaved: glInterleavedArrays with each of the 14 formats of GL 1.5 Table 2.5, packed (stride 0)
 * and with a larger stride, drawn with glDrawArrays (colours, normals with lighting); the arrays it enables and
 * disables and their sizes, types, strides and pointers read back; its errors.
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#include <math.h>

#define W 64
#define H 64

static const GLenum formats[14] = {GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F, GL_N3F_V3F,
                                   GL_C4F_N3F_V3F, GL_T2F_V3F, GL_T4F_V4F, GL_T2F_C4UB_V3F, GL_T2F_C3F_V3F,
                                   GL_T2F_N3F_V3F, GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F};
/* Per format: texture floats, colour (0 none, 3/4 floats, 1 = 4 ubytes), normal, vertex floats. */
static const int lay[14][4] = {{0, 0, 0, 2}, {0, 0, 0, 3}, {0, 1, 0, 2}, {0, 1, 0, 3}, {0, 3, 0, 3},
                               {0, 0, 1, 3}, {0, 4, 1, 3}, {2, 0, 0, 3}, {4, 0, 0, 4}, {2, 1, 0, 3},
                               {2, 3, 0, 3}, {2, 0, 1, 3}, {2, 4, 1, 3}, {4, 4, 1, 4}};

static unsigned char mem[8192];

/* Fills 6 elements of format f at `stride` bytes (0: packed) as a fan centred at (cx, cy); returns the stride. */
static int fill(int f, int stride, float cx, float cy)
{
    int size = 4 * lay[f][0] + (lay[f][1] == 1 ? 4 : 4 * lay[f][1]) + 12 * lay[f][2] + 4 * lay[f][3];
    int st = stride ? stride : size, i, k;
    for (i = 0; i < 6; i++) {
        unsigned char *p = mem + i * st;
        float a = 0.4f + 1.0472f * (float)i, t[4] = {0.1f * (float)i, 0.2f, 0.3f, 1.0f};
        float c[4] = {(float)(i % 2), (float)(i % 3) / 2.0f, 1.0f - (float)i / 5.0f, 1.0f};
        float n[3] = {0.5f * cosf(a), 0.5f * sinf(a), 0.8f};
        float v[4] = {cx + 0.12f * cosf(a), cy + 0.12f * sinf(a), 0.05f * (float)i, 1.0f};
        memcpy(p, t, 4 * (size_t)lay[f][0]);
        p += 4 * lay[f][0];
        if (lay[f][1] == 1) {
            for (k = 0; k < 4; k++)
                p[k] = (unsigned char)(c[k] * 255.0f);
            p += 4;
        } else {
            memcpy(p, c, 4 * (size_t)lay[f][1]);
            p += 4 * lay[f][1];
        }
        if (lay[f][2]) {
            memcpy(p, n, 12);
            p += 12;
        }
        memcpy(p, v, 4 * (size_t)lay[f][3]);
    }
    return st;
}

static void draw_all(int extra, const char *name)
{
    static const GLfloat lp[4] = {0.3f, 0.3f, 1.0f, 0.0f};
    int f;
    glClear(GL_COLOR_BUFFER_BIT);
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    glEnable(GL_LIGHT0);
    for (f = 0; f < 14; f++) {
        float cx = -0.8f + 0.32f * (float)(f % 6), cy = -0.7f + 0.6f * (float)(f / 6);
        int size = fill(f, extra ? 0 : 0, cx, cy), st;
        st = extra ? size + extra : 0;
        fill(f, st, cx, cy);
        glColor3f(0.9f, 0.9f, 0.3f);
        if (lay[f][2])
            glEnable(GL_LIGHTING);
        glInterleavedArrays(formats[f], st, mem);
        glDrawArrays(GL_TRIANGLE_FAN, 0, 6);
        glDisable(GL_LIGHTING);
    }
    sg_snapshot(name, W, H);
}

static void state(void)
{
    GLint v[3];
    void *p;
    char line[64];
    int f;
    for (f = 0; f < 14; f++) {
        glInterleavedArrays(formats[f], 0, mem);
        v[0] = glIsEnabled(GL_TEXTURE_COORD_ARRAY);
        v[1] = glIsEnabled(GL_COLOR_ARRAY);
        v[2] = glIsEnabled(GL_NORMAL_ARRAY);
        snprintf(line, sizeof line, "format%d_enabled", f);
        sg_ints("values", line, v, 3);
        glGetIntegerv(GL_VERTEX_ARRAY_SIZE, v);
        glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, v + 1);
        glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
        v[2] = (GLint)((unsigned char *)p - mem);
        snprintf(line, sizeof line, "format%d_vertex", f);
        sg_ints("values", line, v, 3);
        glGetIntegerv(GL_COLOR_ARRAY_SIZE, v);
        glGetIntegerv(GL_COLOR_ARRAY_TYPE, v + 1);
        glGetPointerv(GL_COLOR_ARRAY_POINTER, &p);
        v[2] = (GLint)((unsigned char *)p - mem);
        snprintf(line, sizeof line, "format%d_color", f);
        sg_ints("values", line, v, 3);
    }
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glEnableClientState(GL_INDEX_ARRAY);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glInterleavedArrays(GL_V3F, 0, mem);
    v[0] = glIsEnabled(GL_EDGE_FLAG_ARRAY);
    v[1] = glIsEnabled(GL_INDEX_ARRAY);
    v[2] = glIsEnabled(GL_SECONDARY_COLOR_ARRAY);
    sg_ints("values", "edge_index_secondary_after", v, 3);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glInterleavedArrays(0x1234, 0, mem);
    sg_err("values", "bad_format");
    glInterleavedArrays(0x1234, -1, mem);
    sg_err("values", "bad_format_negative_stride");
    glInterleavedArrays(GL_V2F, -1, mem);
    sg_err("values", "negative_stride");
    glBegin(GL_POINTS);
    glInterleavedArrays(GL_V2F, 0, mem);
    glEnd();
    sg_err("values", "inside_begin");
}

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    sg_make_context(W, H);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    draw_all(0, "packed");
    draw_all(12, "strided");
    state();
    return 0;
}
