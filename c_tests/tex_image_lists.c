/* tex_image_lists: texture commands in display lists. glTexImage2D/3D and glTexSubImage2D compiled with their
 * pixels read under the unpack state of compile time (row length, skips, alignment, swap bytes changed before
 * the list runs), a proxy glTexImage executed at once and not compiled, glBindTexture, glTexParameter and
 * glPrioritizeTextures recorded, glGenTextures / glDeleteTextures / glIsTexture / glGetTexImage executed at once,
 * glCopyTexImage2D reading the framebuffer when the list runs, GL_COMPILE_AND_EXECUTE, and an error compiled into
 * a list (raised when it runs). Text only.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "tex_image_util.h"

#define OUT "tex_image_lists"

static unsigned char px[4096];

static void image(const char *label, GLenum target)
{
    unsigned char out[512];
    GLint w = 0, h = 0, d = 0;
    memset(out, 0xcd, sizeof out);
    glGetTexLevelParameteriv(target, 0, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(target, 0, GL_TEXTURE_HEIGHT, &h);
    glGetTexLevelParameteriv(target, 0, 0x8071, &d);
    glGetTexImage(target, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    sg_text(OUT, "%s: %dx%dx%d\n", label, w, h, d);
    tx_bytes(OUT, "  texels", out, w * h * d * 4 > 256 ? 256 : w * h * d * 4);
    sg_err(OUT, "  error");
}

int main(int argc, char **argv)
{
    sg_context c;
    GLuint t[4], list;
    GLint v;
    GLfloat pr = 0.25f;
    int i;
    sg_init(argc, argv);
    c = sg_make_context(16, 16);
    for (i = 0; i < (int)sizeof px; i++)
        px[i] = (unsigned char)(i * 7 + 3);

    glGenTextures(2, t);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 5); /* executed at once, not compiled */
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 3, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glPrioritizeTextures(1, t, &pr);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGB5, 32, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGenTextures(1, t + 2);
    glEndList();
    sg_err(OUT, "compile");
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    sg_text(OUT, "binding after compile: %d (nothing ran)\n", v);
    sg_text(OUT, "generated during compile: %u, is texture %d\n", t[2], glIsTexture(t[0]));
    tx_level(OUT, "proxy ran during compile", GL_PROXY_TEXTURE_2D, 0);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGB5, 32, 16, 0, GL_RGBA, 0x1234, NULL);
    sg_err(OUT, "proxy cleared");
    /* Change the unpack state and the client memory: the list keeps what it read. */
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    memset(px, 0x11, 64);
    glCallList(list);
    sg_err(OUT, "call");
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    sg_text(OUT, "binding after call: %d\n", v);
    image("image from the list", GL_TEXTURE_2D);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v);
    sg_text(OUT, "min filter %#x\n", v);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &pr);
    sg_floats(OUT, "priority", &pr, 1);
    tx_level(OUT, "proxy after call (not in the list)", GL_PROXY_TEXTURE_2D, 0);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);

    /* The list's image is replaced on each call; a sub-image list; a 3D image; COMPILE_AND_EXECUTE. */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px + 100);
    glCallList(list);
    image("called again", GL_TEXTURE_2D);
    for (i = 0; i < (int)sizeof px; i++)
        px[i] = (unsigned char)(i * 5 + 1);
    glNewList(list + 0, GL_COMPILE_AND_EXECUTE);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 2, 2, GL_RGBA, GL_UNSIGNED_SHORT, px);
    glBindTexture(GL_TEXTURE_3D, t[1]);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 3);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_LUMINANCE_ALPHA, 2, 2, 2, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, px);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, 0x1234, px);
    glEndList();
    sg_err(OUT, "compile and execute (the bad type raised)");
    image("sub-image, executed", GL_TEXTURE_2D);
    image("3D, executed", GL_TEXTURE_3D);
    memset(px, 0, 64);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 3, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glCallList(list);
    sg_err(OUT, "call (the compiled error)");
    image("sub-image from the list", GL_TEXTURE_2D);
    image("3D from the list", GL_TEXTURE_3D);

    /* glCopyTexImage reads the framebuffer when the list runs. */
    glNewList(list, GL_COMPILE);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 2, 2, 3, 2, 0);
    glEndList();
    glClearColor(0.0f, 0.5f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(list);
    image("copy after a blue-green clear", GL_TEXTURE_2D);
    glClearColor(1.0f, 0.25f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(list);
    image("copy after an orange clear", GL_TEXTURE_2D);

    /* Deletion during compile runs at once. */
    glNewList(list, GL_COMPILE);
    glDeleteTextures(1, t);
    glEndList();
    sg_text(OUT, "deleted during compile: is texture %d\n", glIsTexture(t[0]));
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    sg_text(OUT, "binding: %d\n", v);
    glCallList(list);
    sg_err(OUT, "end");
    sg_destroy_context(&c);
    return 0;
}
