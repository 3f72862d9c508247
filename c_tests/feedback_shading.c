/* feedback_shading: the colours and texture coordinates of feedback vertices (GL_4D_COLOR_TEXTURE and
 * GL_3D_COLOR_TEXTURE). Lit vertices (two lights, two-sided lighting: back faces give their back colours, in fill
 * and line modes; colours clamped), GL_FLAT (each vertex keeps its own colour in GL_FILL, while an unfilled polygon
 * mode on either face gives lines and polygons the provoking vertex's colour: the flat-shading stage), unit 0's
 * texture coordinates with a texture enabled, under a texture matrix and with GL_OBJECT_LINEAR generation of s,
 * clipped polygons (their new vertices interpolated), a colour above 1 (clamped), and the current coordinates
 * without texturing. Printed with %.9g.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "feedback_shading"
#define W 32
#define H 32
#define N 4096

static GLfloat fb[N];

static void dump(const char *label, GLint n)
{
    int i;
    sg_text(OUT, "%s: %d\n", label, n);
    for (i = 0; i < n && i < N; i += 12)
        sg_floats(OUT, " ", fb + i, (n - i) < 12 ? (n - i) : 12);
}

static void shapes(void)
{
    glBegin(GL_TRIANGLES);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glColor3f(1.0f, 0.0f, 0.0f);
    glTexCoord2f(0.0f, 0.0f);
    glVertex3f(-0.8f, -0.8f, 0.0f);
    glNormal3f(0.3f, 0.2f, 0.9f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glTexCoord2f(1.0f, 0.25f);
    glVertex3f(0.1f, -0.7f, 0.2f);
    glNormal3f(-0.2f, 0.4f, 0.8f);
    glColor4f(2.0f, 0.5f, 1.5f, 0.5f);
    glTexCoord4f(0.5f, 1.0f, 0.25f, 2.0f);
    glVertex3f(-0.4f, 0.2f, -0.3f);
    /* back-facing, partly outside the right plane */
    glNormal3f(0.0f, 0.0f, 1.0f);
    glColor3f(0.2f, 0.4f, 0.6f);
    glTexCoord2f(0.0f, 1.0f);
    glVertex3f(0.2f, 0.1f, 0.1f);
    glColor3f(0.6f, 0.4f, 0.2f);
    glTexCoord2f(1.0f, 1.0f);
    glVertex3f(0.5f, 0.9f, 0.0f);
    glColor3f(0.9f, 0.9f, 0.1f);
    glTexCoord2f(0.5f, 0.0f);
    glVertex3f(1.6f, 0.3f, -0.2f);
    glEnd();
    glBegin(GL_LINES);
    glColor3f(0.1f, 0.2f, 0.3f);
    glTexCoord2f(0.25f, 0.75f);
    glVertex3f(-0.9f, 0.9f, 0.0f);
    glColor3f(0.7f, 0.8f, 0.9f);
    glTexCoord2f(0.75f, 0.25f);
    glVertex3f(-0.1f, 0.5f, 0.5f);
    glEnd();
    glBegin(GL_POINTS);
    glColor3f(0.3f, 0.6f, 0.9f);
    glTexCoord3f(0.1f, 0.2f, 0.3f);
    glVertex3f(0.6f, -0.6f, 0.4f);
    glEnd();
}

static void run(const char *label, GLenum type)
{
    GLint n;
    glFeedbackBuffer(N, type, fb);
    glRenderMode(GL_FEEDBACK);
    shapes();
    n = glRenderMode(GL_RENDER);
    dump(label, n);
}

int main(int argc, char **argv)
{
    static const GLfloat amb[4] = {0.1f, 0.1f, 0.1f, 1.0f};
    static const GLfloat pos1[4] = {-1.0f, 2.0f, 3.0f, 0.0f};
    static const GLfloat dif1[4] = {0.4f, 0.5f, 0.9f, 1.0f};
    static const GLfloat back[4] = {0.9f, 0.1f, 0.3f, 1.0f};
    static const GLfloat plane[4] = {0.5f, 0.25f, 0.0f, 0.125f};
    static GLubyte texels[4 * 4 * 4];
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 6.0);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.0f, 0.0f, -2.0f);

    run("unlit, untextured", GL_4D_COLOR_TEXTURE);
    glShadeModel(GL_FLAT);
    run("flat", GL_3D_COLOR);
    glPolygonMode(GL_BACK, GL_LINE);
    run("flat, back faces as lines", GL_3D_COLOR);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glShadeModel(GL_SMOOTH);

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightfv(GL_LIGHT1, GL_POSITION, pos1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, dif1);
    glMaterialfv(GL_BACK, GL_DIFFUSE, back);
    run("lit", GL_3D_COLOR);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    run("lit two-sided", GL_3D_COLOR);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    run("lit two-sided lines", GL_3D_COLOR);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glShadeModel(GL_FLAT);
    glPolygonMode(GL_FRONT, GL_POINT);
    run("lit two-sided flat, front points", GL_3D_COLOR);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glShadeModel(GL_SMOOTH);
    glDisable(GL_LIGHTING);

    memset(texels, 200, sizeof texels);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    run("textured", GL_4D_COLOR_TEXTURE);
    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.5f, 0.25f, 0.0f);
    glScalef(2.0f, 0.5f, 1.0f);
    glMatrixMode(GL_MODELVIEW);
    run("texture matrix", GL_3D_COLOR_TEXTURE);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
    glEnable(GL_TEXTURE_GEN_S);
    run("texgen s", GL_3D_COLOR_TEXTURE);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_2D);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glTexCoord4f(0.125f, 0.25f, 0.375f, 0.5f);
    glFeedbackBuffer(N, GL_3D_COLOR_TEXTURE, fb);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    glVertex3f(0.0f, 0.0f, 0.0f);
    glEnd();
    dump("current coordinates", glRenderMode(GL_RENDER));
    sg_err(OUT, "end");
    sg_destroy_context(&c);
    return 0;
}
