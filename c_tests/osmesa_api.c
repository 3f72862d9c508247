/* osmesa_api: OSMesaGetProcAddress (known GL and OSMesa names are found, names that are neither are not; GL calls
 * through the returned pointers render an image), OSMesaMakeCurrent's failures (NULL buffer, zero width, negative
 * height, unsupported type GL_BYTE, the OSMESA_BGR format that can be created but never made current) which leave
 * the current context as it was, context creation failures (unknown format, unknown attribute),
 * OSMesaCreateContextAttribs with an empty list, and OSMesaDestroyContext of a non-current context.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "osmesa"
#define W 32
#define H 32

typedef void (*clear_color_fn)(GLclampf, GLclampf, GLclampf, GLclampf);
typedef void (*clear_fn)(GLbitfield);
typedef void (*begin_fn)(GLenum);
typedef void (*end_fn)(void);
typedef void (*color3f_fn)(GLfloat, GLfloat, GLfloat);
typedef void (*vertex2f_fn)(GLfloat, GLfloat);
typedef GLenum (*get_error_fn)(void);
typedef OSMesaContext (*get_current_fn)(void);

/* OSMesaGetProcAddress cast to a typed pointer (through void (*)(void), which matches any function type). */
#define PROC(type, name) ((type)(void (*)(void))OSMesaGetProcAddress(name))

static void proc(const char *name)
{
    sg_text(OUT, "OSMesaGetProcAddress(\"%s\") is %s\n", name, OSMesaGetProcAddress(name) ? "non-NULL" : "NULL");
}

int main(int argc, char **argv)
{
    static unsigned char buf[W * H * 4];
    static unsigned char other[W * H * 4];
    static const int empty_attribs[] = {0};
    static const int bad_attribs[] = {0x7777, 1, 0};
    OSMesaContext ctx, bgr, spare, none;
    clear_color_fn p_clear_color;
    clear_fn p_clear;
    begin_fn p_begin;
    end_fn p_end;
    color3f_fn p_color3f;
    vertex2f_fn p_vertex2f;
    get_error_fn p_get_error;
    get_current_fn p_get_current;

    sg_init(argc, argv);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx)
        sg_fail("OSMesaCreateContextExt");
    if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        sg_fail("OSMesaMakeCurrent");

    proc("glBegin");
    proc("glVertex3f");
    proc("glClearColor");
    proc("glReadPixels");
    proc("OSMesaCreateContext");
    proc("OSMesaMakeCurrent");
    proc("OSMesaGetProcAddress");
    proc("OSMesaGetDepthBuffer");
    proc("fooBar");
    proc("");

    p_clear_color = PROC(clear_color_fn, "glClearColor");
    p_clear = PROC(clear_fn, "glClear");
    p_begin = PROC(begin_fn, "glBegin");
    p_end = PROC(end_fn, "glEnd");
    p_color3f = PROC(color3f_fn, "glColor3f");
    p_vertex2f = PROC(vertex2f_fn, "glVertex2f");
    p_get_error = PROC(get_error_fn, "glGetError");
    p_get_current = PROC(get_current_fn, "OSMesaGetCurrentContext");
    if (!p_clear_color || !p_clear || !p_begin || !p_end || !p_color3f || !p_vertex2f || !p_get_error ||
        !p_get_current)
        sg_fail("OSMesaGetProcAddress returned NULL for a GL function");
    sg_text(OUT, "OSMesaGetCurrentContext through the pointer is ctx: %s\n", p_get_current() == ctx ? "yes" : "no");
    p_clear_color(0.2f, 0.1f, 0.4f, 1.0f);
    p_clear(GL_COLOR_BUFFER_BIT);
    p_begin(GL_TRIANGLES);
    p_color3f(1.0f, 0.5f, 0.0f);
    p_vertex2f(-0.83f, -0.71f);
    p_color3f(0.0f, 1.0f, 0.5f);
    p_vertex2f(0.77f, -0.29f);
    p_color3f(0.5f, 0.0f, 1.0f);
    p_vertex2f(-0.13f, 0.89f);
    p_end();
    sg_text(OUT, "glGetError through the pointer: 0x%04x\n", (unsigned)p_get_error());
    glFinish();
    sg_write_image_ex("through_proc_addresses", W, H, buf, 0, 0);

    /* failed OSMesaMakeCurrent calls return GL_FALSE and keep ctx current */
    sg_text(OUT, "OSMesaMakeCurrent(NULL buffer) = %d\n", (int)OSMesaMakeCurrent(ctx, NULL, GL_UNSIGNED_BYTE, W, H));
    sg_text(OUT, "OSMesaMakeCurrent(width 0) = %d\n", (int)OSMesaMakeCurrent(ctx, other, GL_UNSIGNED_BYTE, 0, H));
    sg_text(OUT, "OSMesaMakeCurrent(height -1) = %d\n", (int)OSMesaMakeCurrent(ctx, other, GL_UNSIGNED_BYTE, W, -1));
    sg_text(OUT, "OSMesaMakeCurrent(type GL_BYTE) = %d\n", (int)OSMesaMakeCurrent(ctx, other, GL_BYTE, W, H));
    bgr = OSMesaCreateContextExt(OSMESA_BGR, 16, 0, 0, NULL);
    sg_text(OUT, "OSMesaCreateContextExt(OSMESA_BGR) is %s\n", bgr ? "non-NULL" : "NULL");
    if (bgr) {
        sg_text(OUT, "OSMesaMakeCurrent(OSMESA_BGR context) = %d\n",
                (int)OSMesaMakeCurrent(bgr, other, GL_UNSIGNED_BYTE, W, H));
        OSMesaDestroyContext(bgr);
    }
    sg_text(OUT, "after the failures the current context is ctx: %s\n", OSMesaGetCurrentContext() == ctx ? "yes" : "no");

    none = OSMesaCreateContextExt(0x1234, 16, 0, 0, NULL);
    sg_text(OUT, "OSMesaCreateContextExt(format 0x1234) is %s\n", none ? "non-NULL" : "NULL");
    if (none)
        OSMesaDestroyContext(none);
    none = OSMesaCreateContextAttribs(bad_attribs, NULL);
    sg_text(OUT, "OSMesaCreateContextAttribs(unknown attribute) is %s\n", none ? "non-NULL" : "NULL");
    if (none)
        OSMesaDestroyContext(none);

    /* an empty attribute list gives an RGBA context; destroying it while another is current changes nothing */
    spare = OSMesaCreateContextAttribs(empty_attribs, NULL);
    sg_text(OUT, "OSMesaCreateContextAttribs(empty list) is %s\n", spare ? "non-NULL" : "NULL");
    if (spare) {
        OSMesaDestroyContext(spare);
        sg_text(OUT, "after destroying the spare context the current context is ctx: %s\n",
                OSMesaGetCurrentContext() == ctx ? "yes" : "no");
    }

    /* ctx still renders into buf after all that */
    glClearColor(0.0f, 0.3f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0);
    glVertex2f(-0.61f, 0.77f);
    glVertex2f(-0.37f, -0.83f);
    glVertex2f(0.91f, 0.13f);
    glEnd();
    glFinish();
    sg_write_image_ex("after_failures", W, H, buf, 0, 0);
    sg_err(OUT, "glGetError at the end");
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    return 0;
}
