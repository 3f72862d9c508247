/* dlist_quads: which diagonal a smooth-shaded quad is split along when a display list draws it. Mesa 22 replays a
 * list's glBegin/glEnd runs from a vertex buffer through an index buffer, and gallium's draw pipeline splits
 * indexed quads (v0,v1,v3)+(v1,v2,v3), while llvmpipe splits a linear draw's (v0,v1,v2)+(v0,v2,v3): immediate
 * quads, quads in a list (from glBegin/glEnd and from glDrawArrays, one or two per list), a colour only on some
 * vertices, and GL_COMPILE_AND_EXECUTE (drawn at once, linearly).
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#define W 32
#define H 32
static float v[4][2] = {{-0.9f, -0.9f}, {0.9f, -0.9f}, {0.9f, 0.9f}, {-0.9f, 0.9f}};
static float c[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}};
static void imm(void) { int i; glBegin(GL_QUADS); for (i = 0; i < 4; i++) { glColor3fv(c[i]); glVertex2fv(v[i]); } glEnd(); }
int main(int argc, char **argv)
{
    sg_init(argc, argv);
    sg_make_context(W, H);
    glClear(GL_COLOR_BUFFER_BIT); imm(); sg_snapshot("a_immediate", W, H);
    glNewList(1, GL_COMPILE); imm(); glEndList();
    glClear(GL_COLOR_BUFFER_BIT); glCallList(1); sg_snapshot("b_list_immediate", W, H);
    glVertexPointer(2, GL_FLOAT, 0, v); glColorPointer(3, GL_FLOAT, 0, c);
    glEnableClientState(GL_VERTEX_ARRAY); glEnableClientState(GL_COLOR_ARRAY);
    glClear(GL_COLOR_BUFFER_BIT); glDrawArrays(GL_QUADS, 0, 4); sg_snapshot("c_drawarrays", W, H);
    glNewList(2, GL_COMPILE); glDrawArrays(GL_QUADS, 0, 4); glEndList();
    glClear(GL_COLOR_BUFFER_BIT); glCallList(2); sg_snapshot("d_list_drawarrays", W, H);
    glNewList(3, GL_COMPILE); imm(); imm(); glEndList();
    glClear(GL_COLOR_BUFFER_BIT); glCallList(3); sg_snapshot("e_list_two", W, H);
    glNewList(4, GL_COMPILE); glBegin(GL_QUADS); glColor3f(1,0,0); glVertex2fv(v[0]); glVertex2fv(v[1]); glColor3f(0,0,1); glVertex2fv(v[2]); glVertex2fv(v[3]); glEnd(); glEndList();
    glClear(GL_COLOR_BUFFER_BIT); glCallList(4); sg_snapshot("f_list_partial_colors", W, H);
    glClear(GL_COLOR_BUFFER_BIT); glNewList(5, GL_COMPILE_AND_EXECUTE); imm(); glEndList(); sg_snapshot("g_compile_execute", W, H);
    glClear(GL_COLOR_BUFFER_BIT); glNewList(6, GL_COMPILE_AND_EXECUTE); glDrawArrays(GL_QUADS, 0, 4); glEndList(); sg_snapshot("h_compile_execute_arrays", W, H);
    return 0;
}
