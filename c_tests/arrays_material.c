/* arrays_material: glMaterial (and the current normal) set just before a vertex-array draw applies to that draw:
 * glDrawArrays, dense and sparse glDrawElements, glDrawRangeElements and interleaved arrays, each after a
 * different front and back material, with two-sided lighting; also between immediate-mode primitives and array
 * draws, so that a batch never carries a material from before the call. (A material change before an array draw
 * was once lost: the array batch kept the materials of the previous immediate batch.)
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define W 96
#define H 64

static const GLfloat tri[3][3] = {{-0.12f, -0.12f, 0}, {0.12f, -0.12f, 0}, {0, 0.14f, 0}};
static GLfloat far_tri[3000][3];

static void material(float r, float g, float b)
{
    GLfloat d[4] = {r, g, b, 1}, back[4] = {b, r, g, 1}, s[4] = {0.5f, 0.5f, 0.5f, 1};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, d);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
}

static void at(int i, int flip)
{
    glLoadIdentity();
    glTranslatef(-0.8f + 0.32f * (float)(i % 6), 0.45f - 0.9f * (float)(i / 6), 0);
    if (flip)
        glRotatef(180, 0, 1, 0);
}

int main(int argc, char **argv)
{
    static const GLubyte dense[3] = {0, 1, 2};
    static const GLushort sparse[3] = {0, 1500, 2999};
    static GLfloat inter[3][6];
    sg_context c;
    GLfloat lp[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    int i, k = 0, flip;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    for (i = 0; i < 3000; i++) {
        far_tri[i][0] = tri[i == 0 ? 0 : (i == 1500 ? 1 : 2)][0];
        far_tri[i][1] = tri[i == 0 ? 0 : (i == 1500 ? 1 : 2)][1];
        far_tri[i][2] = 0;
    }
    for (i = 0; i < 3; i++) {
        inter[i][0] = 0;
        inter[i][1] = 0;
        inter[i][2] = 1;
        inter[i][3] = tri[i][0];
        inter[i][4] = tri[i][1];
        inter[i][5] = tri[i][2];
    }
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    glEnableClientState(GL_VERTEX_ARRAY);
    for (flip = 0; flip < 2; flip++) {
        /* Immediate-mode triangle first, so that an array batch follows an immediate one. */
        material(0.9f, 0.9f, 0.9f);
        at(k++, flip);
        glBegin(GL_TRIANGLES);
        glNormal3f(0, 0, 1);
        glVertex3fv(tri[0]);
        glVertex3fv(tri[1]);
        glVertex3fv(tri[2]);
        glEnd();
        material(1.0f, 0.05f, 0.05f);
        glNormal3f(0.3f, 0.2f, 1);
        at(k++, flip);
        glVertexPointer(3, GL_FLOAT, 0, tri);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        material(0.05f, 1.0f, 0.05f);
        glNormal3f(-0.3f, 0.2f, 1);
        at(k++, flip);
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, dense);
        material(0.05f, 0.05f, 1.0f);
        at(k++, flip);
        glVertexPointer(3, GL_FLOAT, 0, far_tri);
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, sparse);
        material(1.0f, 1.0f, 0.05f);
        at(k++, flip);
        glDrawRangeElements(GL_TRIANGLES, 0, 2999, 3, GL_UNSIGNED_SHORT, sparse);
        material(1.0f, 0.05f, 1.0f);
        at(k++, flip);
        glInterleavedArrays(GL_N3F_V3F, 0, inter);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glDisableClientState(GL_NORMAL_ARRAY);
        glEnableClientState(GL_VERTEX_ARRAY);
    }
    sg_snapshot("materials", W, H);
    sg_destroy_context(&c);
    return 0;
}
