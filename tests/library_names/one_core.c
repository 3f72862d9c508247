/* Loads every name of softgl's library into one process, by linking (libOSMesa.so.8, libGL.so.1, libGLU.so.1)
 * and by dlopen (all five names, RTLD_LOCAL), and checks that they are one core: a context made current through
 * one name is current through every other, every name's entry point is the same function, and drawing through
 * one name and reading through another sees the same pixels. Prints one line per check; exits 1 on a failure. */
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>
#include <GL/osmesa.h>
#include <GL/glu.h>

static unsigned char pixels[8 * 8 * 4];
static int failures;

static void check(int ok, const char *what) {
    printf("%s %s\n", ok ? "ok" : "FAILED", what);
    if (!ok) failures++;
}

int main(void) {
    static const char *names[] = {"libOSMesa.so.8", "libGL.so.1", "libGLU.so.1", "libglut.so.3.12", "libsoftgl.so.0"};
    void *h[5];
    for (int i = 0; i < 5; i++) {
        h[i] = dlopen(names[i], RTLD_NOW | RTLD_LOCAL);
        if (!h[i]) {
            printf("FAILED dlopen %s: %s\n", names[i], dlerror());
            return 1;
        }
    }
    /* Linked entry points (libOSMesa.so.8, libGL.so.1, libGLU.so.1 are NEEDED). */
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    check(ctx != NULL && OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 8, 8), "linked OSMesaMakeCurrent");
    for (int i = 0; i < 5; i++) {
        char what[96];
        OSMesaContext (*current)(void) = (OSMesaContext(*)(void))dlsym(h[i], "OSMesaGetCurrentContext");
        snprintf(what, sizeof what, "%s: OSMesaGetCurrentContext is the linked context", names[i]);
        check(current != NULL && current() == ctx, what);
        void *clear = dlsym(h[i], "glClear");
        snprintf(what, sizeof what, "%s: glClear is the linked glClear", names[i]);
        check(clear == (void *)glClear, what);
    }
    void (*clear_color)(GLclampf, GLclampf, GLclampf, GLclampf) =
        (void (*)(GLclampf, GLclampf, GLclampf, GLclampf))dlsym(h[1], "glClearColor");
    void (*clear)(GLbitfield) = (void (*)(GLbitfield))dlsym(h[0], "glClear");
    const GLubyte *(*get_string)(GLenum) = (const GLubyte *(*)(GLenum))dlsym(h[4], "glGetString");
    const GLubyte *(*glu_string)(GLenum) = (const GLubyte *(*)(GLenum))dlsym(h[2], "gluGetString");
    clear_color(1.0f, 0.0f, 0.0f, 1.0f);
    clear(GL_COLOR_BUFFER_BIT);
    glFinish();
    check(pixels[0] == 255 && pixels[1] == 0 && pixels[2] == 0 && pixels[3] == 255,
          "glClearColor (libGL.so.1) and glClear (libOSMesa.so.8) filled the linked context's buffer");
    const char *version = (const char *)get_string(GL_VERSION);
    check(version != NULL && strstr(version, "softgl") != NULL, "glGetString (libsoftgl.so.0) names softgl");
    const char *glu = (const char *)glu_string(GLU_VERSION);
    check(glu != NULL && strcmp(glu, (const char *)gluGetString(GLU_VERSION)) == 0, "gluGetString (libGLU.so.1)");
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    for (int i = 4; i >= 0; i--) dlclose(h[i]);
    return failures != 0;
}
