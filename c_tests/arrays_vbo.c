/* arrays_vbo: buffer objects (GL 1.5 §2.9): a mesh's positions, normals and colours in one GL_ARRAY_BUFFER
 * (interleaved, pointers as offsets), its indices in a GL_ELEMENT_ARRAY_BUFFER, drawn with glDrawElements and
 * glDrawArrays; glBufferSubData and glMapBuffer writes changing what is drawn; glGetBufferSubData, the buffer
 * parameters and bindings read back; glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT) restoring pointers and
 * bindings; deleting a bound buffer; every error with Mesa's order.
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#include <math.h>

#define W 64
#define H 64
#define N 7

typedef struct {
    float n[3];
    unsigned char c[4];
    float v[3];
} vert;

static vert mesh[N * N];
static unsigned short tri[6 * (N - 1) * (N - 1)];

#define OFF(f) ((const GLvoid *)(size_t)(f))

static void build(void)
{
    int i, j, k = 0;
    for (j = 0; j < N; j++)
        for (i = 0; i < N; i++) {
            vert *p = &mesh[j * N + i];
            float x = -0.85f + 1.7f * (float)i / (N - 1), y = -0.85f + 1.7f * (float)j / (N - 1);
            p->v[0] = x;
            p->v[1] = y;
            p->v[2] = 0.3f * x * y;
            p->n[0] = -0.3f * y;
            p->n[1] = -0.3f * x;
            p->n[2] = 1.0f;
            p->c[0] = (unsigned char)(255 * i / (N - 1));
            p->c[1] = (unsigned char)(255 * j / (N - 1));
            p->c[2] = 128;
            p->c[3] = 255;
        }
    for (j = 0; j < N - 1; j++)
        for (i = 0; i < N - 1; i++) {
            unsigned short a = (unsigned short)(j * N + i);
            tri[k++] = a;
            tri[k++] = (unsigned short)(a + 1);
            tri[k++] = (unsigned short)(a + N + 1);
            tri[k++] = a;
            tri[k++] = (unsigned short)(a + N + 1);
            tri[k++] = (unsigned short)(a + N);
        }
}

static void pointers(void)
{
    glVertexPointer(3, GL_FLOAT, sizeof(vert), OFF(16));
    glNormalPointer(GL_FLOAT, sizeof(vert), OFF(0));
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(vert), OFF(12));
}

int main(int argc, char **argv)
{
    static const GLfloat lp[4] = {0.2f, 0.5f, 1.0f, 0.0f};
    GLuint b[3];
    GLint v[4];
    void *p;
    unsigned char back[8];
    int ntri = 6 * (N - 1) * (N - 1);

    sg_init(argc, argv);
    sg_make_context(W, H);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    build();

    glGenBuffers(3, b);
    sg_ints("values", "names", (GLint *)b, 3);
    v[0] = glIsBuffer(b[0]);
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    v[1] = glIsBuffer(b[0]);
    sg_ints("values", "is_buffer_before_after_bind", v, 2);
    glBufferData(GL_ARRAY_BUFFER, sizeof mesh, mesh, GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof tri, tri, GL_STATIC_DRAW);
    sg_err("values", "upload");

    pointers();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, ntri, GL_UNSIGNED_SHORT, OFF(0));
    sg_snapshot("elements", W, H);

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, ntri / 2, GL_UNSIGNED_SHORT, OFF(ntri)); /* the second half, by offset */
    glDrawArrays(GL_POINTS, 0, N * N);
    sg_snapshot("lit_half_and_points", W, H);
    glDisable(GL_LIGHTING);

    /* glBufferSubData: move one vertex; glMapBuffer: recolour every vertex. */
    {
        float z[3] = {0.0f, 0.95f, 0.0f};
        glBufferSubData(GL_ARRAY_BUFFER, (GLintptr)(sizeof(vert) * (N * N / 2) + 16), 12, z);
    }
    p = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    if (p) {
        int i;
        for (i = 0; i < N * N; i++) {
            unsigned char *c = (unsigned char *)p + i * sizeof(vert) + 12;
            c[2] = (unsigned char)(255 - c[0]);
        }
    }
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, v);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, v + 1);
    sg_ints("values", "mapped_access", v, 2);
    {
        void *q = NULL;
        glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &q);
        sg_text("values", "map_pointer_same: %d\n", q == p && p != NULL);
    }
    glBufferSubData(GL_ARRAY_BUFFER, 0, 4, back);
    sg_err("values", "subdata_while_mapped");
    glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
    sg_err("values", "map_twice");
    v[0] = glUnmapBuffer(GL_ARRAY_BUFFER);
    v[1] = glUnmapBuffer(GL_ARRAY_BUFFER);
    sg_ints("values", "unmap_twice", v, 2);
    sg_err("values", "unmap_not_mapped");
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, ntri, GL_UNSIGNED_SHORT, OFF(0));
    sg_snapshot("edited", W, H);

    glGetBufferSubData(GL_ARRAY_BUFFER, 12, 8, back);
    sg_ints("values", "readback", (GLint[]){back[0], back[1], back[2], back[3], back[4]}, 5);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, v);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE, v + 1);
    glGetBufferParameteriv(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_SIZE, v + 2);
    sg_ints("values", "sizes_usage", v, 3);
    sg_geti("values", "array_binding", GL_ARRAY_BUFFER_BINDING, 1);
    sg_geti("values", "element_binding", GL_ELEMENT_ARRAY_BUFFER_BINDING, 1);
    sg_geti("values", "vertex_binding", GL_VERTEX_ARRAY_BUFFER_BINDING, 1);
    sg_geti("values", "color_binding", GL_COLOR_ARRAY_BUFFER_BINDING, 1);

    /* The client attribute stack keeps pointers, enables and bindings. */
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDisableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, mesh);
    glPopClientAttrib();
    sg_geti("values", "array_binding_popped", GL_ARRAY_BUFFER_BINDING, 1);
    sg_geti("values", "element_binding_popped", GL_ELEMENT_ARRAY_BUFFER_BINDING, 1);
    sg_geti("values", "vertex_size_popped", GL_VERTEX_ARRAY_SIZE, 1);
    v[0] = glIsEnabled(GL_COLOR_ARRAY);
    sg_ints("values", "color_array_popped", v, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, ntri, GL_UNSIGNED_SHORT, OFF(0));
    sg_snapshot("popped", W, H);

    /* Client memory indices with the element buffer unbound; then deleting the array buffer. */
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, 12, GL_UNSIGNED_SHORT, tri);
    sg_snapshot("client_indices", W, H);
    glDeleteBuffers(1, &b[0]);
    sg_geti("values", "array_binding_deleted", GL_ARRAY_BUFFER_BINDING, 1);
    sg_geti("values", "vertex_binding_deleted", GL_VERTEX_ARRAY_BUFFER_BINDING, 1);
    v[0] = glIsBuffer(b[0]);
    sg_ints("values", "is_buffer_deleted", v, 1);

    /* Errors, in Mesa's order. */
    glBufferData(GL_ARRAY_BUFFER, 16, NULL, GL_STATIC_DRAW);
    sg_err("values", "bufferdata_unbound");
    glBufferData(0x1234, -1, NULL, 0);
    sg_err("values", "bufferdata_bad_target_first");
    glBindBuffer(GL_ARRAY_BUFFER, b[2]);
    glBufferData(GL_ARRAY_BUFFER, -1, NULL, 0);
    sg_err("values", "bufferdata_size_before_usage");
    glBufferData(GL_ARRAY_BUFFER, 16, NULL, 0);
    sg_err("values", "bufferdata_bad_usage");
    glBufferData(GL_ARRAY_BUFFER, 16, NULL, GL_DYNAMIC_COPY);
    glBufferSubData(GL_ARRAY_BUFFER, 12, 8, back);
    sg_err("values", "subdata_past_end");
    glBufferSubData(GL_ARRAY_BUFFER, -1, 4, back);
    sg_err("values", "subdata_negative_offset");
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, -1, back);
    sg_err("values", "getsubdata_negative_size");
    glMapBuffer(GL_ARRAY_BUFFER, 0);
    sg_err("values", "map_bad_access");
    glGetBufferParameteriv(GL_ARRAY_BUFFER, 0, v);
    sg_err("values", "parameter_bad_pname");
    glBindBuffer(0x1234, 1);
    sg_err("values", "bind_bad_target");
    glGenBuffers(-1, b);
    sg_err("values", "gen_negative");
    glDeleteBuffers(-1, b);
    sg_err("values", "delete_negative");
    glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE);
    glBufferData(GL_ARRAY_BUFFER, 8, NULL, GL_STREAM_DRAW); /* unmaps */
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, v);
    sg_ints("values", "mapped_after_bufferdata", v, 1);
    glBegin(GL_POINTS);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glEnd();
    sg_err("values", "bind_inside_begin");
    glGenBuffers(1, b);
    sg_ints("values", "next_name", (GLint *)b, 1);
    return 0;
}
