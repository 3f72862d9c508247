/* select_errors: glRenderMode, glSelectBuffer and the name stack at their edges, as Mesa 22.3 answers. Entering
 * GL_SELECT without a buffer (GL_INVALID_OPERATION, the mode changes all the same); glSelectBuffer with size < 0,
 * in GL_SELECT mode, with NULL (accepted); the name commands outside GL_SELECT (ignored, no error); glLoadName on an
 * empty stack, glPopName on an empty stack (GL_STACK_UNDERFLOW), 65 pushes (GL_STACK_OVERFLOW at the 65th, depth
 * 64); the commands between glBegin and glEnd (GL_INVALID_OPERATION, glRenderMode returns 0); glRenderMode with a
 * bad mode while in GL_SELECT (GL_INVALID_ENUM, returns 0, the hit records are written and the mode stays); a
 * buffer too small (returns -1, the buffer holds what fitted, the rest untouched); hit records written by
 * glPushName/glPopName/glLoadName/glInitNames before they change the stack; names recorded in a display list;
 * the queries GL_RENDER_MODE, GL_NAME_STACK_DEPTH, GL_MAX_NAME_STACK_DEPTH, GL_SELECTION_BUFFER_SIZE and
 * glGetPointerv(GL_SELECTION_BUFFER_POINTER). No image.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "select_errors"

static GLuint buf[64];

static void point(GLfloat z)
{
    glBegin(GL_POINTS);
    glVertex3f(0.0f, 0.0f, z);
    glEnd();
}

static void dump(const char *label, GLint hits, int n)
{
    int i;
    sg_text(OUT, "%s: %d:", label, hits);
    for (i = 0; i < n; i++)
        sg_text(OUT, " %u", buf[i]);
    sg_text(OUT, "\n");
}

int main(int argc, char **argv)
{
    sg_context c;
    GLint r, i;
    GLuint list;
    void *p = NULL;
    sg_init(argc, argv);
    c = sg_make_context(16, 16);

    sg_geti(OUT, "initial mode", GL_RENDER_MODE, 1);
    sg_geti(OUT, "max depth", GL_MAX_NAME_STACK_DEPTH, 1);
    sg_geti(OUT, "selection size", GL_SELECTION_BUFFER_SIZE, 1);
    r = glRenderMode(GL_SELECT);
    sg_text(OUT, "select without buffer: %d\n", r);
    sg_err(OUT, "  error");
    sg_geti(OUT, "  mode", GL_RENDER_MODE, 1);
    glPushName(5);
    sg_geti(OUT, "  depth", GL_NAME_STACK_DEPTH, 1);
    point(0.0f);
    r = glRenderMode(GL_RENDER);
    sg_text(OUT, "leaving with a hit and no buffer: %d\n", r);
    sg_err(OUT, "  error");

    glSelectBuffer(-1, buf);
    sg_err(OUT, "size -1");
    glSelectBuffer(4, NULL);
    sg_err(OUT, "NULL buffer");
    sg_geti(OUT, "  size", GL_SELECTION_BUFFER_SIZE, 1);
    glSelectBuffer(64, buf);
    glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
    sg_text(OUT, "pointer is buffer: %d\n", p == (void *)buf);

    /* outside GL_SELECT the name commands do nothing */
    glPushName(1);
    glLoadName(2);
    glPopName();
    glPopName();
    sg_err(OUT, "names in GL_RENDER");
    sg_geti(OUT, "  depth", GL_NAME_STACK_DEPTH, 1);

    memset(buf, 0xCD, sizeof buf);
    glRenderMode(GL_SELECT);
    sg_err(OUT, "enter select");
    glSelectBuffer(8, buf);
    sg_err(OUT, "glSelectBuffer in select");
    glLoadName(3);
    sg_err(OUT, "load on empty");
    glPopName();
    sg_err(OUT, "pop on empty");
    for (i = 0; i < 65; i++)
        glPushName(100 + i);
    sg_err(OUT, "65 pushes");
    sg_geti(OUT, "  depth", GL_NAME_STACK_DEPTH, 1);
    glInitNames();
    sg_geti(OUT, "  after init", GL_NAME_STACK_DEPTH, 1);
    glBegin(GL_POINTS);
    glPushName(1);
    glLoadName(1);
    glPopName();
    glInitNames();
    glPassThrough(1.0f);
    r = glRenderMode(GL_RENDER);
    glSelectBuffer(8, buf);
    glEnd();
    sg_text(OUT, "glRenderMode in begin/end: %d\n", r);
    sg_err(OUT, "  error");
    sg_geti(OUT, "  mode", GL_RENDER_MODE, 1);

    /* hit records as the stack changes: push, load, pop, init each write the pending hit */
    glPushName(1);
    point(0.5f);
    glPushName(2);
    point(-0.5f);
    point(0.25f);
    glLoadName(3);
    glLoadName(4); /* no hit pending: no record */
    point(1.0f);
    glPopName();
    point(-1.0f);
    glInitNames();
    point(0.0f);
    glPushName(9);
    glPushName(10);
    r = glRenderMode(0x1234);
    sg_text(OUT, "bad mode in select: %d\n", r);
    sg_err(OUT, "  error");
    sg_geti(OUT, "  mode", GL_RENDER_MODE, 1);
    sg_geti(OUT, "  depth", GL_NAME_STACK_DEPTH, 1);
    dump("  buffer", 0, 24);
    r = glRenderMode(GL_RENDER);
    sg_text(OUT, "leaving: %d\n", r);

    /* overflow: 8 values hold two short records and part of a third */
    memset(buf, 0xCD, sizeof buf);
    glSelectBuffer(8, buf);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(7);
    point(0.0f);
    glLoadName(8);
    point(0.5f);
    glLoadName(9);
    point(0.75f);
    r = glRenderMode(GL_RENDER);
    dump("overflow", r, 12);
    glSelectBuffer(7, buf);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(7);
    point(0.0f);
    r = glRenderMode(GL_RENDER);
    dump("exactly full", r, 4);

    /* a display list records the name commands (and glRenderMode runs at once) */
    memset(buf, 0xCD, sizeof buf);
    glSelectBuffer(64, buf);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glInitNames();
    glPushName(21);
    point(0.0f);
    glLoadName(22);
    point(0.5f);
    glPopName();
    glEndList();
    sg_geti(OUT, "mode after list", GL_RENDER_MODE, 1);
    glRenderMode(GL_SELECT);
    glCallList(list);
    glCallList(list);
    r = glRenderMode(GL_RENDER);
    dump("list", r, 16);
    sg_err(OUT, "end");
    sg_destroy_context(&c);
    return 0;
}
