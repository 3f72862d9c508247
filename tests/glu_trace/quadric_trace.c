/* quadric_trace: the GL calls Mesa's GLU makes for quadrics, for tests/glu_quadric_trace.rs.
 *
 * Linked against the system's libGLU only: this program defines glBegin, glEnd, glVertex3f, glNormal3f and
 * glTexCoord2f itself, so that libGLU's calls of them land here (an executable's definitions come first in symbol
 * lookup) and are printed, one line each, with the floats as their bit patterns:
 *     B mode | E | V x y z | N x y z | T s t | ERR code
 * Each input line is a case: "SHAPE STYLE NORMALS ORIENTATION TEXTURE ARGS...", with SHAPE sphere (radius slices
 * stacks), cylinder (base top height slices stacks), disk (inner outer slices loops) or partial (inner outer
 * slices loops start sweep); its output starts with "CASE" and the line. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned bits(float f)
{
    unsigned u;
    memcpy(&u, &f, sizeof u);
    return u;
}

void glBegin(GLenum mode) { printf("B %u\n", mode); }
void glEnd(void) { printf("E\n"); }
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) { printf("V %08x %08x %08x\n", bits(x), bits(y), bits(z)); }
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) { printf("N %08x %08x %08x\n", bits(x), bits(y), bits(z)); }
void glTexCoord2f(GLfloat s, GLfloat t) { printf("T %08x %08x\n", bits(s), bits(t)); }

static void GLAPIENTRY error(GLenum code) { printf("ERR %u\n", code); }

int main(void)
{
    char line[1024];
    GLUquadric *q = gluNewQuadric();
    gluQuadricCallback(q, GLU_ERROR, (_GLUfuncptr)error);
    while (fgets(line, sizeof line, stdin)) {
        char shape[32];
        unsigned style, normals, orientation, texture;
        double a[6];
        int n = 0;
        char *p;
        int k;
        if (sscanf(line, "%31s %u %u %u %u%n", shape, &style, &normals, &orientation, &texture, &n) != 5)
            continue;
        printf("CASE %s", line);
        gluQuadricDrawStyle(q, style);
        gluQuadricNormals(q, normals);
        gluQuadricOrientation(q, orientation);
        gluQuadricTexture(q, (GLboolean)texture);
        p = line + n;
        for (k = 0; k < 6; k++)
            a[k] = strtod(p, &p);
        if (!strcmp(shape, "sphere"))
            gluSphere(q, a[0], (GLint)a[1], (GLint)a[2]);
        else if (!strcmp(shape, "cylinder"))
            gluCylinder(q, a[0], a[1], a[2], (GLint)a[3], (GLint)a[4]);
        else if (!strcmp(shape, "disk"))
            gluDisk(q, a[0], a[1], (GLint)a[2], (GLint)a[3]);
        else if (!strcmp(shape, "partial"))
            gluPartialDisk(q, a[0], a[1], (GLint)a[2], (GLint)a[3], a[4], a[5]);
        printf("DONE\n");
    }
    gluDeleteQuadric(q);
    return 0;
}
