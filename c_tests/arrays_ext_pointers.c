/* arrays_ext_pointers: EXT_vertex_array's counted pointer functions, which Mesa's libOSMesa exports
 * (glVertexPointerEXT, glNormalPointerEXT, glColorPointerEXT, glIndexPointerEXT, glTexCoordPointerEXT,
 * glEdgeFlagPointerEXT): the same arrays as the core functions, the count ignored (no error even when negative),
 * the core functions' errors in their order, executed at once inside display lists, and the GL_*_ARRAY_COUNT_EXT
 * queries (0, as Mesa 22 answers them). Drawn: a quad of colours, a lit fan with normals, and edge flags under
 * glPolygonMode(GL_LINE).
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define W 48
#define H 48

static void err(const char *what)
{
    sg_text("values", "%s: 0x%x\n", what, glGetError());
}

int main(int argc, char **argv)
{
    static const float v[6][3] = {{-0.8f, -0.8f, 0}, {0.8f, -0.7f, 0}, {0.7f, 0.8f, 0}, {-0.7f, 0.7f, 0},
                                  {0.0f, 0.95f, 0}, {-0.95f, 0.0f, 0}};
    static const unsigned char c[6][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255},
                                          {255, 255, 0, 255}, {0, 255, 255, 255}, {255, 0, 255, 255}};
    static const short n[6][3] = {{0, 0, 32767}, {20000, 0, 25000}, {0, 20000, 25000},
                                  {-20000, -9000, 25000}, {9000, -20000, 25000}, {0, 0, -32767}};
    static const GLboolean e[6] = {GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE};
    static const float t[6][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5f, 1}, {0, 0.5f}};
    static const float idx[6] = {1, 2, 3, 4, 5, 6};
    static const GLenum counts[6] = {GL_VERTEX_ARRAY_COUNT_EXT, GL_NORMAL_ARRAY_COUNT_EXT, GL_COLOR_ARRAY_COUNT_EXT,
                                     GL_INDEX_ARRAY_COUNT_EXT, GL_TEXTURE_COORD_ARRAY_COUNT_EXT,
                                     GL_EDGE_FLAG_ARRAY_COUNT_EXT};
    static const GLfloat light[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    GLvoid *p;
    GLint i;
    GLfloat f[4];

    sg_init(argc, argv);
    sg_make_context(W, H);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);

    /* Errors: the count is never checked; the core function's are raised in its order. */
    glVertexPointerEXT(3, GL_FLOAT, 0, -1, v);
    err("vertex count -1");
    glVertexPointerEXT(3, GL_FLOAT, -1, -1, v);
    err("vertex stride -1 count -1");
    glVertexPointerEXT(1, GL_FLOAT, 0, -1, v);
    err("vertex size 1");
    glVertexPointerEXT(3, GL_BYTE, 0, 4, v);
    err("vertex byte");
    glNormalPointerEXT(GL_UNSIGNED_BYTE, 0, 4, n);
    err("normal unsigned byte");
    glNormalPointerEXT(GL_FLOAT, -2, 0, n);
    err("normal stride -2");
    glColorPointerEXT(GL_BGRA, GL_FLOAT, 0, 4, c);
    err("color bgra float");
    glColorPointerEXT(2, GL_FLOAT, 0, -5, c);
    err("color size 2");
    glIndexPointerEXT(GL_UNSIGNED_SHORT, 0, 4, idx);
    err("index unsigned short");
    glTexCoordPointerEXT(5, GL_FLOAT, 0, 4, t);
    err("texcoord size 5");
    glEdgeFlagPointerEXT(-1, 6, e);
    err("edge stride -1");
    glEdgeFlagPointerEXT(0, -1, e);
    err("edge count -1");
    glBegin(GL_POINTS);
    glVertexPointerEXT(3, GL_FLOAT, 0, 6, v);
    glEnd();
    err("vertex between begin and end");
    glColorPointerEXT(GL_BGRA, GL_UNSIGNED_BYTE, 8, 6, c);
    sg_geti("values", "color size bgra", GL_COLOR_ARRAY_SIZE, 1);
    sg_geti("values", "color stride", GL_COLOR_ARRAY_STRIDE, 1);
    for (i = 0; i < 6; i++) {
        GLint k = -7;
        glGetIntegerv(counts[i], &k);
        sg_text("values", "count 0x%x: %d\n", counts[i], k);
    }
    err("counts");

    /* Inside a display list the pointer functions execute at once and are not compiled. */
    glNewList(1, GL_COMPILE);
    glVertexPointerEXT(2, GL_FLOAT, 12, 3, v);
    glEndList();
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    sg_text("values", "list: pointer set %d\n", p == (GLvoid *)v);
    sg_geti("values", "list: vertex size", GL_VERTEX_ARRAY_SIZE, 1);
    glCallList(1);
    err("list");

    /* Texture coordinates on the client active unit, and an index array read by glArrayElement. */
    glClientActiveTexture(GL_TEXTURE1);
    glTexCoordPointerEXT(2, GL_FLOAT, 0, 6, t);
    glGetPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &p);
    sg_text("values", "texcoord unit 1 pointer set %d\n", p == (GLvoid *)t);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    glIndexPointerEXT(GL_FLOAT, 0, 6, idx);
    glEnableClientState(GL_INDEX_ARRAY);
    glArrayElement(3);
    sg_getf("values", "current index", GL_CURRENT_INDEX, 1);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, f);
    sg_floats("values", "texcoord unit 0", f, 4);
    glDisableClientState(GL_INDEX_ARRAY);
    glClientActiveTexture(GL_TEXTURE1);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);

    /* A quad of colours. */
    glVertexPointerEXT(3, GL_FLOAT, 0, 4, v);
    glColorPointerEXT(4, GL_UNSIGNED_BYTE, 0, 4, c);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_QUADS, 0, 4);
    sg_snapshot("colors", W, H);

    /* A lit fan with short normals, the colour array as the material (BGRA order). */
    glColorPointerEXT(GL_BGRA, GL_UNSIGNED_BYTE, 0, 6, c);
    glNormalPointerEXT(GL_SHORT, 0, 6, n);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_COLOR_MATERIAL);
    glClear(GL_COLOR_BUFFER_BIT);
    glVertexPointerEXT(3, GL_FLOAT, 0, 6, v);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 6);
    sg_snapshot("lit", W, H);
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_MATERIAL);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);

    /* Edge flags: only the flagged edges of the polygon are drawn as lines. */
    glEdgeFlagPointerEXT(0, 6, e);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 0.8f, 0.2f);
    glDrawArrays(GL_POLYGON, 0, 6);
    sg_snapshot("edges", W, H);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisableClientState(GL_EDGE_FLAG_ARRAY);

    sg_err("values", "no errors left");
    return 0;
}
