/* arrays_packed: the packed types GL_INT_2_10_10_10_REV and GL_UNSIGNED_INT_2_10_10_10_REV
 * (ARB_vertex_type_2_10_10_10_rev, which Mesa 22 takes in its compatibility profile) in the vertex, normal, colour,
 * secondary colour, texture coordinate, fog and index pointers: the errors and their order (GL_INVALID_VALUE for a
 * size out of the array's range, then GL_INVALID_OPERATION for a size other than 4 or GL_BGRA, so always for
 * glNormalPointer; GL_INVALID_ENUM for the fog and index arrays), GL_BGRA colours, the state glGet reads back;
 * positions drawn unnormalized (signed and unsigned, w = 1, 2, 3) and colours normalized (unsigned c/1023,
 * signed max(c/511, -1); negative values then clamp to 0), with glDrawArrays and glDrawElements, packed and
 * strided. glArrayElement and display lists are left out: Mesa 22 reads packed arrays there as GL_BYTE
 * (unsigned) or GL_DOUBLE (signed) components (CONFORMANCE.md; tests/arrays.rs checks softgl's lists).
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#include <math.h>

#define W 64
#define H 64

/* A word of four components, x in the low 10 bits, w in the top 2. */
static GLuint pack(int x, int y, int z, int w)
{
    return ((GLuint)x & 1023u) | (((GLuint)y & 1023u) << 10) | (((GLuint)z & 1023u) << 20) | (((GLuint)w & 3u) << 30);
}

static GLuint words[4096];
static float verts[4096];

static void err(const char *what)
{
    sg_text("errors", "%s: 0x%x\n", what, glGetError());
}

static void errors(void)
{
    static const GLenum types[2] = {GL_INT_2_10_10_10_REV, GL_UNSIGNED_INT_2_10_10_10_REV};
    static const GLint sizes[6] = {1, 2, 3, 4, GL_BGRA, 5};
    char what[96];
    int t, s;
    GLint v;
    for (t = 0; t < 2; t++) {
        const char *tn = t ? "uint" : "int";
        for (s = 0; s < 6; s++) {
            glVertexPointer(sizes[s], types[t], 0, words);
            snprintf(what, sizeof what, "vertex %s size %d", tn, sizes[s]);
            err(what);
            glColorPointer(sizes[s], types[t], 0, words);
            snprintf(what, sizeof what, "color %s size %d", tn, sizes[s]);
            err(what);
            glSecondaryColorPointer(sizes[s], types[t], 0, words);
            snprintf(what, sizeof what, "secondary %s size %d", tn, sizes[s]);
            err(what);
            glTexCoordPointer(sizes[s], types[t], 0, words);
            snprintf(what, sizeof what, "texcoord %s size %d", tn, sizes[s]);
            err(what);
        }
        glNormalPointer(types[t], 0, words);
        snprintf(what, sizeof what, "normal %s", tn);
        err(what);
        glFogCoordPointer(types[t], 0, words);
        snprintf(what, sizeof what, "fog %s", tn);
        err(what);
        glIndexPointer(types[t], 0, words);
        snprintf(what, sizeof what, "index %s", tn);
        err(what);
        glVertexPointer(3, types[t], -4, words);
        snprintf(what, sizeof what, "vertex %s size 3 stride -4", tn);
        err(what);
        glColorPointer(7, types[t], -4, words);
        snprintf(what, sizeof what, "color %s size 7 stride -4", tn);
        err(what);
    }
    glColorPointer(GL_BGRA, GL_BYTE, 0, words);
    err("color bgra byte");

    /* What the accepted calls left, and that a failing call changes nothing. */
    glColorPointer(GL_BGRA, GL_INT_2_10_10_10_REV, 12, words);
    glColorPointer(3, GL_UNSIGNED_INT_2_10_10_10_REV, 0, words);
    err("color size 3 after bgra");
    glGetIntegerv(GL_COLOR_ARRAY_SIZE, &v);
    sg_ints("errors", "color size", &v, 1);
    glGetIntegerv(GL_COLOR_ARRAY_TYPE, &v);
    sg_ints("errors", "color type", &v, 1);
    glGetIntegerv(GL_COLOR_ARRAY_STRIDE, &v);
    sg_ints("errors", "color stride", &v, 1);
    glTexCoordPointer(4, GL_UNSIGNED_INT_2_10_10_10_REV, 8, words);
    glGetIntegerv(GL_TEXTURE_COORD_ARRAY_TYPE, &v);
    sg_ints("errors", "texcoord type", &v, 1);
    glSecondaryColorPointer(GL_BGRA, GL_UNSIGNED_INT_2_10_10_10_REV, 0, words);
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_SIZE, &v);
    sg_ints("errors", "secondary size", &v, 1);
    glVertexPointer(4, GL_INT_2_10_10_10_REV, 0, words);
    glGetIntegerv(GL_VERTEX_ARRAY_TYPE, &v);
    sg_ints("errors", "vertex type", &v, 1);
    glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &v);
    sg_ints("errors", "vertex size", &v, 1);
    err("state");
}

/* A fan of n packed vertices around (cx, cy) of radius r, at words[base ...], every `step` words. */
static void fan(int base, int step, int n, int cx, int cy, int r, int z, int w)
{
    int i;
    for (i = 0; i < n; i++) {
        double a = 0.4 + 6.2831853 * i / n;
        int x = cx + (int)(r * cos(a)), y = cy + (int)(r * sin(a));
        words[base + i * step] = pack(x * w, y * w, z, w);
    }
}

static void positions(void)
{
    static const GLubyte idx[7] = {6, 5, 4, 3, 2, 1, 0};
    int cell;
    glClear(GL_COLOR_BUFFER_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glMatrixMode(GL_PROJECTION);
    /* Signed: -512 .. 511 in x and y. */
    glLoadIdentity();
    glOrtho(-512, 512, -512, 512, -600, 600);
    glMatrixMode(GL_MODELVIEW);
    for (cell = 0; cell < 4; cell++) {
        int step = cell % 2 ? 3 : 1;
        fan(0, step, 7, -300 + 400 * (cell % 2), 300 - 250 * (cell / 2), 150 - 20 * cell, -400 + 200 * cell, 1);
        glVertexPointer(4, GL_INT_2_10_10_10_REV, 4 * step, words);
        glColor3f(0.2f + 0.2f * (float)cell, 1.0f - 0.2f * (float)cell, 0.5f);
        if (cell < 2)
            glDrawArrays(GL_TRIANGLE_FAN, 0, 7);
        else
            glDrawElements(GL_POLYGON, 7, GL_UNSIGNED_BYTE, idx);
    }
    /* Unsigned: 0 .. 1023, w = 3, 2, 1 (the words hold the positions times w). */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 512, 0, 1024, -1100, 1100);
    glMatrixMode(GL_MODELVIEW);
    for (cell = 0; cell < 3; cell++) {
        fan(64, 2, 6, 80 + 170 * cell, 250, 70, 300 * cell, 3 - cell);
        glVertexPointer(4, GL_UNSIGNED_INT_2_10_10_10_REV, 8, words + 64);
        glColor3f(1.0f, 0.3f + 0.3f * (float)cell, 0.2f);
        glDrawArrays(cell == 1 ? GL_LINE_LOOP : GL_TRIANGLE_FAN, 0, 6);
    }
    glDrawArrays(GL_POINTS, 0, 6);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glDisableClientState(GL_VERTEX_ARRAY);
    sg_snapshot("positions", W, H);
}

static void colors(void)
{
    static const GLushort idx[6] = {0, 1, 2, 0, 2, 3};
    int cell, i;
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    /* A texture coordinate array of packed words too: read, and no effect on the image. */
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    for (cell = 0; cell < 8; cell++) {
        int uns = cell % 2, bgra = (cell / 2) % 2, elements = cell / 4;
        int step = cell == 5 ? 2 : 1;
        float x0 = -1.0f + 0.5f * (float)(cell % 4), y0 = cell < 4 ? 0.05f : -0.95f;
        float q[4][2] = {{0, 0}, {0.45f, 0}, {0.45f, 0.9f}, {0, 0.9f}};
        for (i = 0; i < 4; i++) {
            verts[2 * i] = x0 + q[i][0];
            verts[2 * i + 1] = y0 + q[i][1];
            if (uns)
                words[i * step] = pack((i * 347 + cell * 91) % 1024, (i * 211 + 500) % 1024, (cell * 131 + i * 40) % 1024, i);
            else
                words[i * step] = pack((i * 347 + cell * 91) % 1024 - 512, (i * 211 + 100) % 1024 - 512,
                                       (cell * 131 + i * 40) % 512, i - 2);
        }
        glVertexPointer(2, GL_FLOAT, 0, verts);
        glColorPointer(bgra ? GL_BGRA : 4, uns ? GL_UNSIGNED_INT_2_10_10_10_REV : GL_INT_2_10_10_10_REV, 4 * step,
                       words);
        glTexCoordPointer(4, uns ? GL_UNSIGNED_INT_2_10_10_10_REV : GL_INT_2_10_10_10_REV, 4 * step, words);
        if (elements)
            glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, idx);
        else
            glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    }
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    sg_snapshot("colors", W, H);
}

/* Colours of every 10-bit value in both types as points of one pixel each: 2 × 1024 values on 32 rows. */
static void every_value(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    for (i = 0; i < 2048; i++) {
        int c = i % 1024;
        verts[2 * i] = (float)(i % 64) + 0.5f;
        verts[2 * i + 1] = (float)(i / 64) + 0.5f;
        words[i] = i < 1024 ? pack(c, (c * 7) % 1024, 1023 - c, c % 4) : pack(c - 512, 511 - c / 2, c / 2, c % 4);
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, verts);
    glColorPointer(4, GL_UNSIGNED_INT_2_10_10_10_REV, 0, words);
    glDrawArrays(GL_POINTS, 0, 1024);
    glColorPointer(4, GL_INT_2_10_10_10_REV, 0, words);
    glDrawArrays(GL_POINTS, 1024, 1024);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    sg_snapshot("every_value", W, H);
}

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    sg_make_context(W, H);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    errors();
    positions();
    colors();
    every_value();
    sg_err("errors", "no errors left");
    return 0;
}
