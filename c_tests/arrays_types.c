/* arrays_types: glDrawArrays with every vertex, colour and normal component type and count the arrays take
 * (GL 1.5 §2.8, Table 2.4), packed (stride 0) and with odd strides, each of the ten primitive modes, colour
 * arrays of every integer type (mapped to [0, 1] or [-1, 1]), GL_BGRA colours, half floats, normals of every type
 * with lighting, glArrayElement between glBegin and glEnd, and the current values after drawing.
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#include <math.h>

#define W 64
#define H 64

static unsigned char mem[65536];

/* Writes component `k` of element `i` of type `ty` at `base` with the given stride. */
static void put(size_t base, int stride, int i, int k, GLenum ty, double v)
{
    int sz = ty == GL_BYTE || ty == GL_UNSIGNED_BYTE ? 1 : ty == GL_SHORT || ty == GL_UNSIGNED_SHORT || ty == 0x140B ? 2 : ty == GL_DOUBLE ? 8 : 4;
    unsigned char *p = mem + base + (size_t)i * (size_t)stride + (size_t)k * (size_t)sz;
    switch (ty) {
    case GL_BYTE: { signed char x = (signed char)v; memcpy(p, &x, 1); break; }
    case GL_UNSIGNED_BYTE: { unsigned char x = (unsigned char)v; memcpy(p, &x, 1); break; }
    case GL_SHORT: { short x = (short)v; memcpy(p, &x, 2); break; }
    case GL_UNSIGNED_SHORT: { unsigned short x = (unsigned short)v; memcpy(p, &x, 2); break; }
    case GL_INT: { int x = (int)v; memcpy(p, &x, 4); break; }
    case GL_UNSIGNED_INT: { unsigned int x = (unsigned int)v; memcpy(p, &x, 4); break; }
    case GL_FLOAT: { float x = (float)v; memcpy(p, &x, 4); break; }
    case GL_DOUBLE: memcpy(p, &v, 8); break;
    case 0x140B: { /* half float, for values that are exact in half precision */
        float f = (float)v; unsigned int b; unsigned short h; memcpy(&b, &f, 4);
        if (f == 0.0f) h = (unsigned short)((b >> 16) & 0x8000);
        else h = (unsigned short)(((b >> 16) & 0x8000) | ((((b >> 23) & 0xff) - 112) << 10) | ((b >> 13) & 0x3ff));
        memcpy(p, &h, 2); break; }
    }
}

static double unit_max(GLenum ty)
{
    switch (ty) {
    case GL_BYTE: return 127.0;
    case GL_UNSIGNED_BYTE: return 255.0;
    case GL_SHORT: return 32767.0;
    case GL_UNSIGNED_SHORT: return 65535.0;
    case GL_INT: return 2147483647.0;
    case GL_UNSIGNED_INT: return 4294967295.0;
    default: return 1.0;
    }
}

/* A fan of n vertices around (cx, cy) in vertex units of `scale` (integer types need big coordinates). */
static void fan_positions(size_t base, int stride, GLenum ty, int size, int n, double cx, double cy, double r, double scale)
{
    int i;
    for (i = 0; i < n; i++) {
        double a = 0.3 + 6.2831853 * i / n;
        put(base, stride, i, 0, ty, (cx + r * cos(a)) * scale);
        put(base, stride, i, 1, ty, (cy + r * sin(a)) * scale);
        if (size > 2) put(base, stride, i, 2, ty, 0.1 * scale * (i % 3));
        if (size > 3) put(base, stride, i, 3, ty, 1.0);
    }
}

static void vertex_types(void)
{
    static const GLenum types[] = {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE, 0x140B};
    int t, size, cell = 0;
    glClear(GL_COLOR_BUFFER_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glMatrixMode(GL_MODELVIEW);
    for (t = 0; t < 5; t++) {
        for (size = 2; size <= 4; size++) {
            GLenum ty = types[t];
            double scale = (ty == GL_SHORT || ty == GL_INT) ? 100.0 : 1.0;
            int es = (ty == GL_SHORT || ty == 0x140B) ? 2 : ty == GL_DOUBLE ? 8 : 4;
            int stride = (cell % 2) ? size * es + 3 : 0; /* odd strides on every other cell */
            int st = stride ? stride : size * es;
            double cx = -0.8 + 0.4 * (cell % 5), cy = -0.8 + 0.55 * (cell / 5);
            fan_positions(0, st, ty, size, 7, cx, cy, 0.17, scale);
            glLoadIdentity();
            if (scale != 1.0) glScalef(0.01f, 0.01f, 0.01f);
            glColor3f(0.3f + 0.05f * (float)cell, 1.0f - 0.05f * (float)cell, 0.5f);
            glVertexPointer(size, ty, stride, mem);
            glDrawArrays(GL_TRIANGLE_FAN, 0, 7);
            cell++;
        }
    }
    glLoadIdentity();
    sg_snapshot("vertex_types", W, H);
}

static void color_types(void)
{
    static const GLenum types[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE};
    int t, size, i, cell = 0;
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    for (t = 0; t < 8; t++) {
        for (size = 3; size <= 4; size++) {
            GLenum ty = types[t];
            int es = ty == GL_BYTE || ty == GL_UNSIGNED_BYTE ? 1 : ty == GL_SHORT || ty == GL_UNSIGNED_SHORT ? 2 : ty == GL_DOUBLE ? 8 : 4;
            int cstride = size * es + (size == 4 ? 5 : 0);
            double m = unit_max(ty);
            double cx = -0.85 + 0.24 * (cell % 8), cy = -0.6 + 0.9 * (cell / 8);
            fan_positions(0, 8, GL_FLOAT, 2, 6, cx, cy, 0.11, 1.0);
            for (i = 0; i < 6; i++) {
                put(4096, cstride, i, 0, ty, m * ((i * 37) % 11) / 10.0);
                put(4096, cstride, i, 1, ty, m * ((i * 53 + 3) % 7) / 6.0);
                put(4096, cstride, i, 2, ty, m * (i % 2));
                if (size == 4) put(4096, cstride, i, 3, ty, m * 0.5);
            }
            glVertexPointer(2, GL_FLOAT, 8, mem);
            glColorPointer(size, ty, cstride, mem + 4096);
            glDrawArrays(GL_TRIANGLE_FAN, 0, 6);
            cell++;
        }
    }
    /* GL_BGRA colours: blue and red swapped. */
    fan_positions(0, 8, GL_FLOAT, 2, 6, 0.0, 0.7, 0.2, 1.0);
    for (i = 0; i < 6; i++) {
        put(4096, 4, i, 0, GL_UNSIGNED_BYTE, 255.0 * (i % 2));
        put(4096, 4, i, 1, GL_UNSIGNED_BYTE, 40.0 * i);
        put(4096, 4, i, 2, GL_UNSIGNED_BYTE, 200.0);
        put(4096, 4, i, 3, GL_UNSIGNED_BYTE, 255.0);
    }
    glColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, 0, mem + 4096);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 6);
    glDisableClientState(GL_COLOR_ARRAY);
    sg_snapshot("color_types", W, H);
    {
        GLfloat c[4];
        glGetFloatv(GL_CURRENT_COLOR, c); /* drawing changes no current value */
        sg_floats("values", "current_color_after_draw", c, 4);
    }
}

static void normal_types(void)
{
    static const GLenum types[] = {GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
    static const GLfloat pos[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    int t, i;
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    for (t = 0; t < 5; t++) {
        GLenum ty = types[t];
        int es = ty == GL_BYTE ? 1 : ty == GL_SHORT ? 2 : ty == GL_DOUBLE ? 8 : 4;
        double m = unit_max(ty);
        fan_positions(0, 8, GL_FLOAT, 2, 8, -0.75 + 0.37 * t, 0.0, 0.17, 1.0);
        for (i = 0; i < 8; i++) {
            double a = 0.7 * i;
            put(8192, 3 * es, i, 0, ty, m * 0.6 * cos(a));
            put(8192, 3 * es, i, 1, ty, m * 0.6 * sin(a));
            put(8192, 3 * es, i, 2, ty, m * (i == 3 ? -1.0 : 0.8));
        }
        glVertexPointer(2, GL_FLOAT, 0, mem);
        glNormalPointer(ty, 0, mem + 8192);
        glDrawArrays(GL_TRIANGLE_FAN, 0, 8);
    }
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisable(GL_LIGHTING);
    sg_snapshot("normal_types", W, H);
}

static void modes(void)
{
    static const GLenum m[] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_STRIP,
                               GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
    int k, i;
    float v[24][2], c[24][3];
    glClear(GL_COLOR_BUFFER_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    for (k = 0; k < 10; k++) {
        float x0 = -0.95f + 0.38f * (float)(k % 5), y0 = -0.9f + 0.95f * (float)(k / 5);
        for (i = 0; i < 12; i++) {
            v[i][0] = x0 + 0.03f * (float)i + ((k == 5 || k == 8) ? 0.0f : 0.12f * (float)sin(i * 1.7));
            v[i][1] = y0 + ((k == 5 || k == 8) ? 0.3f * (float)(i % 2) : 0.4f * (float)(((i * 5) % 12)) / 12.0f + 0.05f * (float)(i % 3));
            if (k == 6 || k == 9) {
                v[i][0] = x0 + 0.15f + 0.14f * (float)cos(i * 0.5);
                v[i][1] = y0 + 0.2f + 0.14f * (float)sin(i * 0.5);
            }
            c[i][0] = (float)(i % 3) / 2.0f;
            c[i][1] = (float)(i % 4) / 3.0f;
            c[i][2] = 1.0f - (float)i / 11.0f;
        }
        glVertexPointer(2, GL_FLOAT, 0, v);
        glColorPointer(3, GL_FLOAT, 0, c);
        glDrawArrays(m[k], 0, k == 4 ? 11 : 12); /* triangles: an incomplete one at the end */
    }
    sg_snapshot("modes", W, H);
    glDisableClientState(GL_COLOR_ARRAY);
}

static void array_element(void)
{
    float v[6][2] = {{-0.9f, -0.9f}, {0.7f, -0.8f}, {-0.2f, 0.9f}, {0.9f, 0.1f}, {0.2f, 0.8f}, {-0.6f, 0.3f}};
    float c[6][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 0, 1}, {0, 1, 1, 1}, {1, 0, 1, 1}};
    GLfloat cur[4];
    glClear(GL_COLOR_BUFFER_BIT);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glColorPointer(4, GL_FLOAT, 0, c);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glBegin(GL_TRIANGLES);
    glArrayElement(0);
    glArrayElement(1);
    glArrayElement(2);
    glArrayElement(3);
    glColor3f(0.5f, 0.5f, 0.5f); /* the colour array wins at the next element */
    glArrayElement(4);
    glArrayElement(5);
    glEnd();
    sg_snapshot("array_element", W, H);
    glGetFloatv(GL_CURRENT_COLOR, cur);
    sg_floats("values", "current_color_after_array_element", cur, 4);
    /* Outside glBegin/glEnd it still sets the current values. */
    glArrayElement(1);
    glGetFloatv(GL_CURRENT_COLOR, cur);
    sg_floats("values", "current_color_outside", cur, 4);
    /* The vertex array disabled: nothing is drawn. */
    glDisableClientState(GL_VERTEX_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableClientState(GL_COLOR_ARRAY);
    sg_err("values", "no errors");
}

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    sg_make_context(W, H);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    vertex_types();
    color_types();
    normal_types();
    modes();
    array_element();
    return 0;
}
