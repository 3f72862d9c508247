/* matrices: the matrix stacks, printed with glGetFloatv/glGetDoublev (%.9g, column-major as GL returns them) after
 * glOrtho, glFrustum, glRotate{f,d} (axis-aligned, general and unnormalized axes), glTranslate{f,d},
 * glScale{f,d}, glLoadMatrix{f,d}, glMultMatrix{f,d}, glLoadIdentity, and push/pop on the modelview, projection
 * and texture stacks, with the stack depths, the GL_MAX_*_STACK_DEPTH limits and the overflow/underflow errors
 * (a failed push or pop leaves the stack unchanged).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "matrices"

static void mv(const char *label)
{
    sg_getf(OUT, label, GL_MODELVIEW_MATRIX, 16);
}

static void depths(const char *label)
{
    GLint m = -1, p = -1, t = -1;
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &m);
    glGetIntegerv(GL_PROJECTION_STACK_DEPTH, &p);
    glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &t);
    sg_text(OUT, "%s: stack depths modelview %d projection %d texture %d\n", label, m, p, t);
}

int main(int argc, char **argv)
{
    static const GLfloat mf[16] = {1.5f, 0.25f, -0.75f, 0.0f, 0.5f, 2.0f, 0.125f, 0.0f,
                                   -0.3f, 0.7f, 1.1f, 0.2f, 3.0f, -4.0f, 5.5f, 1.0f};
    static const GLdouble md[16] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8,
                                    0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6000000000000001};
    static const GLdouble md2[16] = {2.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0,
                                     0.0, 0.0, -1.0, 0.0, 0.1, 0.2, 0.3, 1.0};
    GLdouble d[16];
    GLint mode = -1;
    int i;

    sg_init(argc, argv);
    sg_make_context(16, 16);

    glGetIntegerv(GL_MATRIX_MODE, &mode);
    sg_text(OUT, "default GL_MATRIX_MODE 0x%04x\n", (unsigned)mode);
    mv("default modelview");
    sg_getf(OUT, "default projection", GL_PROJECTION_MATRIX, 16);
    sg_getf(OUT, "default texture", GL_TEXTURE_MATRIX, 16);
    depths("default");
    sg_geti(OUT, "GL_MAX_MODELVIEW_STACK_DEPTH", GL_MAX_MODELVIEW_STACK_DEPTH, 1);
    sg_geti(OUT, "GL_MAX_PROJECTION_STACK_DEPTH", GL_MAX_PROJECTION_STACK_DEPTH, 1);
    sg_geti(OUT, "GL_MAX_TEXTURE_STACK_DEPTH", GL_MAX_TEXTURE_STACK_DEPTH, 1);

    /* projection matrices, built on identity and on a non-identity matrix */
    glMatrixMode(GL_PROJECTION);
    glGetIntegerv(GL_MATRIX_MODE, &mode);
    sg_text(OUT, "GL_MATRIX_MODE after glMatrixMode(GL_PROJECTION) 0x%04x\n", (unsigned)mode);
    glOrtho(-2.5, 3.5, -1.25, 2.75, 0.5, 20.0);
    sg_getf(OUT, "glOrtho(-2.5,3.5,-1.25,2.75,0.5,20)", GL_PROJECTION_MATRIX, 16);
    glLoadIdentity();
    glFrustum(-1.1, 0.9, -0.7, 1.3, 1.5, 30.0);
    sg_getf(OUT, "glFrustum(-1.1,0.9,-0.7,1.3,1.5,30)", GL_PROJECTION_MATRIX, 16);
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    sg_getf(OUT, "glFrustum then glOrtho(-1,1,-1,1,-1,1)", GL_PROJECTION_MATRIX, 16);
    glLoadIdentity();
    glOrtho(0.0, 640.0, 480.0, 0.0, -1.0, 1.0);
    sg_getf(OUT, "glOrtho(0,640,480,0,-1,1) (y down)", GL_PROJECTION_MATRIX, 16);
    glLoadIdentity();
    glFrustum(-0.1, 0.1, -0.075, 0.075, 0.1, 1000.0);
    sg_getf(OUT, "glFrustum(-0.1,0.1,-0.075,0.075,0.1,1000)", GL_PROJECTION_MATRIX, 16);
    glGetDoublev(GL_PROJECTION_MATRIX, d);
    sg_doubles(OUT, "same as doubles", d, 16);

    /* modelview transforms */
    glMatrixMode(GL_MODELVIEW);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    mv("glRotatef(30, 0,0,1)");
    glLoadIdentity();
    glRotatef(90.0f, 1.0f, 0.0f, 0.0f);
    mv("glRotatef(90, 1,0,0)");
    glLoadIdentity();
    glRotatef(-45.0f, 0.0f, 1.0f, 0.0f);
    mv("glRotatef(-45, 0,1,0)");
    glLoadIdentity();
    glRotatef(37.5f, 1.0f, 2.0f, 3.0f);
    mv("glRotatef(37.5, 1,2,3)");
    glLoadIdentity();
    glRotated(120.0, 1.0, 1.0, 1.0);
    mv("glRotated(120, 1,1,1)");
    glLoadIdentity();
    glRotatef(0.0f, 0.3f, 0.4f, 0.5f);
    mv("glRotatef(0, 0.3,0.4,0.5)");
    glLoadIdentity();
    glRotated(180.0, 0.0, 0.0, 2.0);
    mv("glRotated(180, 0,0,2)");
    glLoadIdentity();
    glRotatef(400.0f, 0.0f, 1.0f, 0.0f);
    mv("glRotatef(400, 0,1,0)");

    glLoadIdentity();
    glTranslatef(1.5f, -2.25f, 3.125f);
    mv("glTranslatef(1.5,-2.25,3.125)");
    glTranslated(0.1, 0.2, 0.3);
    mv("then glTranslated(0.1,0.2,0.3)");
    glScalef(2.0f, -0.5f, 4.0f);
    mv("then glScalef(2,-0.5,4)");
    glScaled(0.3, 0.3, 0.3);
    mv("then glScaled(0.3,0.3,0.3)");
    glRotatef(33.0f, 0.2f, -0.7f, 0.4f);
    mv("then glRotatef(33, 0.2,-0.7,0.4)");
    glScalef(0.0f, 1.0f, 1.0f);
    mv("then glScalef(0,1,1)");

    glLoadMatrixf(mf);
    mv("glLoadMatrixf");
    glMultMatrixf(mf);
    mv("then glMultMatrixf (same matrix)");
    glLoadMatrixd(md);
    mv("glLoadMatrixd");
    glGetDoublev(GL_MODELVIEW_MATRIX, d);
    sg_doubles(OUT, "glLoadMatrixd read back as doubles", d, 16);
    glMultMatrixd(md2);
    mv("then glMultMatrixd");
    glLoadIdentity();
    glTranslatef(1.0f, 2.0f, 3.0f);
    glMultMatrixf(mf);
    mv("glTranslatef(1,2,3) then glMultMatrixf");

    /* push and pop */
    glLoadIdentity();
    glTranslatef(5.0f, 6.0f, 7.0f);
    glPushMatrix();
    depths("after one push");
    mv("after push (copy of the top)");
    glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
    mv("rotated inside push");
    glPopMatrix();
    depths("after pop");
    mv("after pop (translation restored)");

    /* modelview overflow: 31 pushes fill the 32-deep stack, the 32nd overflows and changes nothing */
    for (i = 0; i < 31; i++) {
        glPushMatrix();
        glTranslatef(1.0f, 0.0f, 0.0f);
    }
    sg_err(OUT, "31 modelview pushes");
    depths("after 31 pushes");
    glPushMatrix();
    sg_err(OUT, "32nd modelview push");
    depths("after the failed push");
    mv("top after the failed push");
    for (i = 0; i < 31; i++)
        glPopMatrix();
    sg_err(OUT, "31 modelview pops");
    mv("after popping back to the bottom");
    glPopMatrix();
    sg_err(OUT, "pop at depth 1");
    depths("after the failed pop");
    mv("bottom after the failed pop");

    /* projection stack */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    for (i = 0; i < 40; i++)
        glPushMatrix();
    sg_err(OUT, "40 projection pushes");
    depths("after 40 projection pushes");
    for (i = 0; i < 40; i++)
        glPopMatrix();
    sg_err(OUT, "40 projection pops");
    depths("after 40 projection pops");

    /* texture stack */
    glMatrixMode(GL_TEXTURE);
    glScalef(2.0f, 3.0f, 4.0f);
    for (i = 0; i < 12; i++)
        glPushMatrix();
    sg_err(OUT, "12 texture pushes");
    depths("after 12 texture pushes");
    glLoadIdentity();
    for (i = 0; i < 12; i++)
        glPopMatrix();
    sg_err(OUT, "12 texture pops");
    depths("after 12 texture pops");
    sg_getf(OUT, "texture matrix after the pops", GL_TEXTURE_MATRIX, 16);
    glGetIntegerv(GL_MATRIX_MODE, &mode);
    sg_text(OUT, "GL_MATRIX_MODE 0x%04x\n", (unsigned)mode);
    return 0;
}
