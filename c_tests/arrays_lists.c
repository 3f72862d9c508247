/* arrays_lists: vertex arrays in display lists (GL 1.5 §5.4): glDrawArrays, glDrawElements and glArrayElement
 * are compiled with the array data read at compile time (changing the arrays afterwards does not change the
 * list), under GL_COMPILE and GL_COMPILE_AND_EXECUTE; client state commands (gl*Pointer, glEnableClientState,
 * glBindBuffer) execute at once and are not compiled; data from a buffer object compiled the same way; errors
 * of a compiled draw raised when the list runs; current values after the list.
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define W 64
#define H 64

int main(int argc, char **argv)
{
    float v[8][2] = {{-0.9f, -0.9f}, {-0.1f, -0.9f}, {-0.1f, -0.1f}, {-0.9f, -0.1f},
                     {0.1f, 0.1f}, {0.9f, 0.2f}, {0.8f, 0.9f}, {0.2f, 0.8f}};
    float c[8][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}, {1, 1, 1}, {0.5f, 0.5f, 0}};
    unsigned char idx[6] = {4, 5, 6, 4, 6, 7};
    GLuint buf;
    GLfloat cur[4];
    GLint e;

    sg_init(argc, argv);
    sg_make_context(W, H);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);

    glNewList(1, GL_COMPILE);
    glVertexPointer(2, GL_FLOAT, 0, v); /* executes now */
    glColorPointer(3, GL_FLOAT, 0, c);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glDrawArrays(GL_QUADS, 0, 4);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, idx);
    glBegin(GL_LINES);
    glArrayElement(0);
    glArrayElement(6);
    glEnd();
    glEndList();
    sg_geti("values", "vertex_array_enabled_by_compile", GL_VERTEX_ARRAY, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    sg_snapshot("compiled_nothing_drawn", W, H);

    /* Change the arrays: the list keeps what it read. */
    v[0][0] = 0.5f;
    c[4][0] = 0.0f;
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(0.2f, 0.2f, 0.9f);
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(1);
    sg_snapshot("called", W, H);
    glGetFloatv(GL_CURRENT_COLOR, cur);
    sg_floats("values", "current_color_after_list", cur, 4);

    /* GL_COMPILE_AND_EXECUTE draws at once too. */
    glClear(GL_COLOR_BUFFER_BIT);
    glEnableClientState(GL_COLOR_ARRAY);
    glNewList(2, GL_COMPILE_AND_EXECUTE);
    glDrawArrays(GL_TRIANGLE_FAN, 4, 4);
    glEndList();
    sg_snapshot("compile_and_execute", W, H);
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(2);
    sg_snapshot("compile_and_execute_called", W, H);

    /* From a buffer object. */
    glGenBuffers(1, &buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf);
    glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
    glVertexPointer(2, GL_FLOAT, 0, (const GLvoid *)0);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(0.9f, 0.5f, 0.1f);
    glNewList(3, GL_COMPILE);
    glBindBuffer(GL_ARRAY_BUFFER, 0); /* executes now */
    glDrawArrays(GL_TRIANGLES, 1, 3);  /* still reads the buffer: the pointer was given with it bound */
    glEndList();
    sg_geti("values", "binding_after_compile", GL_ARRAY_BUFFER_BINDING, 1);
    glBufferSubData(GL_ARRAY_BUFFER, 0, 8, c); /* no effect on the compiled list (buffer unbound: error) */
    sg_err("values", "subdata_unbound");
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(3);
    sg_snapshot("from_buffer", W, H);

    /* A compiled error is raised when the list runs. */
    glNewList(4, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, -1);
    glEndList();
    e = (GLint)glGetError();
    sg_ints("values", "error_at_compile", &e, 1);
    glCallList(4);
    sg_err("values", "error_at_call");
    return 0;
}
