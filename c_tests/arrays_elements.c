/* arrays_elements: glDrawElements with GL_UNSIGNED_BYTE, _SHORT and _INT indices over a shared-vertex grid
 * (smooth colours and lighting, so a vertex transformed once must give the same colour wherever it is
 * referenced), every mode through indices (strips, fans, loops, quads, polygons), sparse indices far apart,
 * glDrawRangeElements, glMultiDrawArrays, glMultiDrawElements, quads through indices with one vertex outside the
 * view volume, edge flags from an array in glPolygonMode(GL_LINE), and the errors of the draw calls.
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#include <math.h>

#define W 64
#define H 64
#define N 9 /* grid vertices per side */

static float pos[N * N][3], nrm[N * N][3], col[N * N][4];
static unsigned int idx32[6 * (N - 1) * (N - 1)];
static unsigned short idx16[6 * (N - 1) * (N - 1)];
static unsigned char idx8[6 * (N - 1) * (N - 1)];

static void grid(void)
{
    int i, j, k = 0;
    for (j = 0; j < N; j++)
        for (i = 0; i < N; i++) {
            float x = -0.9f + 1.8f * (float)i / (N - 1), y = -0.9f + 1.8f * (float)j / (N - 1);
            float z = 0.2f * (float)sin(3.0 * x) * (float)cos(2.0 * y);
            int v = j * N + i;
            pos[v][0] = x + 0.013f * (float)(j % 3);
            pos[v][1] = y + 0.011f * (float)(i % 2);
            pos[v][2] = z;
            nrm[v][0] = -0.6f * (float)cos(3.0 * x) * (float)cos(2.0 * y);
            nrm[v][1] = 0.4f * (float)sin(3.0 * x) * (float)sin(2.0 * y);
            nrm[v][2] = 1.0f;
            col[v][0] = (float)i / (N - 1);
            col[v][1] = (float)j / (N - 1);
            col[v][2] = 0.5f + 0.5f * (float)((i + j) % 2);
            col[v][3] = 1.0f;
        }
    for (j = 0; j < N - 1; j++)
        for (i = 0; i < N - 1; i++) {
            unsigned int a = (unsigned int)(j * N + i), b = a + 1, c = a + N, d = c + 1;
            unsigned int t[6] = {a, b, d, a, d, c};
            int m;
            for (m = 0; m < 6; m++, k++) {
                idx32[k] = t[m];
                idx16[k] = (unsigned short)t[m];
                idx8[k] = (unsigned char)t[m];
            }
        }
}

static void meshes(void)
{
    static const GLfloat lp[4] = {0.2f, 0.4f, 1.0f, 0.0f};
    int n = 6 * (N - 1) * (N - 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glColorPointer(4, GL_FLOAT, 0, col);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_INT, idx32);
    sg_snapshot("uint", W, H);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_SHORT, idx16);
    sg_snapshot("ushort", W, H);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_BYTE, idx8);
    sg_snapshot("ubyte", W, H);

    /* Lit, with colour material tracking the colour array. */
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_NORMALIZE);
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_INT, idx32);
    sg_snapshot("lit", W, H);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    glDisableClientState(GL_NORMAL_ARRAY);
    {
        GLfloat m[4];
        glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m); /* the colour array does not change the material state */
        sg_floats("values", "diffuse_after_draw", m, 4);
    }
}

static void modes(void)
{
    static const GLenum m[] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLE_STRIP,
                               GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
    unsigned short strip[12] = {0, 9, 1, 10, 2, 11, 3, 12, 4, 13, 5, 14};
    unsigned short fan[7] = {20, 10, 11, 12, 21, 30, 29};
    unsigned short quads[8] = {0, 1, 10, 9, 2, 3, 12, 11};
    int k;
    glClear(GL_COLOR_BUFFER_BIT);
    for (k = 0; k < 9; k++) {
        glPushMatrix();
        glTranslatef(-0.6f + 0.6f * (float)(k % 3), -0.6f + 0.6f * (float)(k / 3), 0.0f);
        glScalef(0.3f, 0.3f, 1.0f);
        if (m[k] == GL_TRIANGLE_FAN || m[k] == GL_POLYGON)
            glDrawElements(m[k], 7, GL_UNSIGNED_SHORT, fan);
        else if (m[k] == GL_QUADS)
            glDrawElements(m[k], 8, GL_UNSIGNED_SHORT, quads);
        else
            glDrawElements(m[k], 12, GL_UNSIGNED_SHORT, strip);
        glPopMatrix();
    }
    sg_snapshot("modes", W, H);
}

static void sparse_and_multi(void)
{
    static float big[70000][2];
    static unsigned int far[6] = {5, 69990, 33000, 5, 33000, 120};
    GLint first[3] = {0, 9, 18};
    GLsizei count[3] = {9, 9, 9};
    const GLvoid *ind[2];
    unsigned char a[6] = {0, 1, 10, 0, 10, 9}, b[3] = {40, 41, 50};
    GLsizei ic[2] = {6, 3};
    big[5][0] = -0.9f; big[5][1] = -0.9f;
    big[69990][0] = 0.8f; big[69990][1] = -0.7f;
    big[33000][0] = -0.1f; big[33000][1] = 0.9f;
    big[120][0] = -0.95f; big[120][1] = 0.5f;
    glClear(GL_COLOR_BUFFER_BIT);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(1.0f, 0.6f, 0.2f);
    glVertexPointer(2, GL_FLOAT, 0, big);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, far);
    glDrawRangeElements(GL_TRIANGLES, 5, 69990, 3, GL_UNSIGNED_INT, far);
    sg_snapshot("sparse", W, H);

    glClear(GL_COLOR_BUFFER_BIT);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glMultiDrawArrays(GL_LINE_STRIP, first, count, 3);
    ind[0] = a;
    ind[1] = b;
    glMultiDrawElements(GL_TRIANGLES, ic, GL_UNSIGNED_BYTE, ind, 2);
    sg_snapshot("multi", W, H);
}

static void quads_clipped(void)
{
    float v[6][2] = {{-0.8f, -0.8f}, {0.5f, -0.9f}, {1.4f, 0.6f}, {-0.7f, 0.7f}, {0.0f, 0.0f}, {0.9f, 0.9f}};
    float c[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {1, 1, 0}, {0, 1, 1}};
    unsigned char q[4] = {0, 1, 2, 3}, q2[4] = {0, 1, 4, 3};
    glClear(GL_COLOR_BUFFER_BIT);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glColorPointer(3, GL_FLOAT, 0, c);
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, q); /* one vertex outside: the clipping split */
    glTranslatef(0.0f, 0.0f, 0.0f);
    sg_snapshot("quad_outside", W, H);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, q2); /* vertex 5 is outside but not referenced */
    sg_snapshot("quad_inside", W, H);
}

static void edge_flags(void)
{
    float v[6][2] = {{-0.8f, -0.8f}, {0.7f, -0.7f}, {0.1f, 0.8f}, {-0.6f, 0.2f}, {0.8f, 0.3f}, {0.2f, -0.3f}};
    GLboolean e[6] = {GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE};
    glClear(GL_COLOR_BUFFER_BIT);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(1.0f, 1.0f, 1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glEdgeFlagPointer(0, e);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    sg_snapshot("edge_flags", W, H);
    {
        GLboolean f;
        glGetBooleanv(GL_EDGE_FLAG, &f);
        sg_text("values", "edge_flag_after_draw: %d\n", f);
    }
}

static void errors(void)
{
    unsigned char i3[3] = {0, 1, 2};
    GLint first[2] = {0, 0};
    GLsizei cnt[2] = {3, -1};
    glDrawArrays(GL_TRIANGLES, 0, -1);
    sg_err("values", "drawarrays_negative_count");
    glDrawArrays(0x10, 0, 3);
    sg_err("values", "drawarrays_bad_mode");
    glDrawArrays(0x10, 0, -1);
    sg_err("values", "drawarrays_bad_mode_negative_count");
    glDrawArrays(GL_TRIANGLES, -1, 3);
    sg_err("values", "drawarrays_negative_first");
    glDrawElements(GL_TRIANGLES, -1, GL_UNSIGNED_BYTE, i3);
    sg_err("values", "drawelements_negative_count");
    glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, i3);
    sg_err("values", "drawelements_bad_type");
    glDrawElements(0x10, 3, GL_FLOAT, i3);
    sg_err("values", "drawelements_bad_mode_and_type");
    glDrawRangeElements(GL_TRIANGLES, 3, 1, 3, GL_UNSIGNED_BYTE, i3);
    sg_err("values", "drawrange_end_before_start");
    glMultiDrawArrays(GL_TRIANGLES, first, cnt, 2);
    sg_err("values", "multidraw_negative_count");
    glMultiDrawArrays(GL_TRIANGLES, first, cnt, -1);
    sg_err("values", "multidraw_negative_primcount");
    glBegin(GL_TRIANGLES);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, i3);
    glEnd();
    sg_err("values", "draw_inside_begin");
}

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    sg_make_context(W, H);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    grid();
    meshes();
    modes();
    sparse_and_multi();
    quads_clipped();
    edge_flags();
    errors();
    return 0;
}
