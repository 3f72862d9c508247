/* line_loop_current.c: which attributes a primitive leaves current, drawn with glBegin/glEnd or glDrawArrays,
 * immediately, under GL_COMPILE_AND_EXECUTE and from a list (glCallList). Build it against Mesa's libOSMesa
 * (cc line_loop_current.c -lOSMesa) and against libsoftgl (-lsoftgl) and compare the outputs. Found by the
 * GLUT shapes check: Mesa 22.3 leaves a line loop's FIRST vertex's normal current under GL_COMPILE_AND_EXECUTE
 * (softgl: the last one's); compiled array draws leave the current values as they were when the list runs. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
static void show(const char *what) { GLfloat n[4]; glGetFloatv(GL_CURRENT_NORMAL, n); printf("%-28s %g %g %g\n", what, n[0], n[1], n[2]); }
static void loop(GLenum mode) {
    glBegin(mode);
    glNormal3f(1, 0, 0); glVertex2f(0, 0);
    glNormal3f(0, 1, 0); glVertex2f(1, 0);
    glNormal3f(0, 0, 1); glVertex2f(1, 1);
    glEnd();
}
static void arrays(GLenum mode) {
    static const GLfloat v[] = {0,0,0, 1,0,0, 1,1,0}, n[] = {1,0,0, 0,1,0, 0,0,1};
    glEnableClientState(GL_VERTEX_ARRAY); glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, v); glNormalPointer(GL_FLOAT, 0, n);
    glDrawArrays(mode, 0, 3);
    glDisableClientState(GL_VERTEX_ARRAY); glDisableClientState(GL_NORMAL_ARRAY);
}
int main(void) {
    static unsigned char buf[16*16*4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 16, 16);
    GLenum modes[3] = {GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES};
    const char *names[3] = {"loop", "strip", "triangles"};
    for (int m = 0; m < 3; m++) {
        char s[64];
        glNormal3f(9, 9, 9); loop(modes[m]); snprintf(s, 64, "%s begin/end", names[m]); show(s);
        glNormal3f(9, 9, 9); arrays(modes[m]); snprintf(s, 64, "%s arrays", names[m]); show(s);
        glNormal3f(9, 9, 9); glNewList(1, GL_COMPILE_AND_EXECUTE); loop(modes[m]); glEndList(); snprintf(s, 64, "%s c&e begin/end", names[m]); show(s);
        glNormal3f(9, 9, 9); glCallList(1); snprintf(s, 64, "%s call begin/end", names[m]); show(s);
        glNormal3f(9, 9, 9); glNewList(2, GL_COMPILE_AND_EXECUTE); arrays(modes[m]); glEndList(); snprintf(s, 64, "%s c&e arrays", names[m]); show(s);
        glNormal3f(9, 9, 9); glCallList(2); snprintf(s, 64, "%s call arrays", names[m]); show(s);
    }
    return 0;
}
