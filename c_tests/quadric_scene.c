/* quadric_scene: a whole program in the style of the OpenGL Programming Guide's quadric example: four quadrics
 * built into display lists with their own draw styles and normal modes (a smooth filled sphere, a flat filled
 * cone-like cylinder, a disk drawn as lines, a partial disk's silhouette), placed in the four quadrants of an
 * orthographic view with rotations, the filled ones lit by a positional light with specular highlights and the
 * line ones unlit in colours, plus a textured-coordinate sphere at the centre under a perspective projection.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 128
#define H 128

static GLuint start;

static void GLAPIENTRY quadric_error(GLenum code)
{
    sg_text("values", "quadric error: %s\n", (const char *)gluErrorString(code));
}

static void init(void)
{
    static const GLfloat ambient[4] = {0.1f, 0.1f, 0.1f, 1.0f};
    static const GLfloat diffuse[4] = {0.8f, 0.7f, 0.5f, 1.0f};
    static const GLfloat specular[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat position[4] = {1.0f, 1.0f, 1.5f, 1.0f};
    static const GLfloat model_ambient[4] = {0.4f, 0.4f, 0.4f, 1.0f};
    GLUquadric *q;

    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);

    start = glGenLists(5);
    q = gluNewQuadric();
    gluQuadricCallback(q, GLU_ERROR, (_GLUfuncptr)quadric_error);

    gluQuadricDrawStyle(q, GLU_FILL);
    gluQuadricNormals(q, GLU_SMOOTH);
    glNewList(start, GL_COMPILE);
    gluSphere(q, 0.75, 15, 10);
    glEndList();

    gluQuadricDrawStyle(q, GLU_FILL);
    gluQuadricNormals(q, GLU_FLAT);
    glNewList(start + 1, GL_COMPILE);
    gluCylinder(q, 0.5, 0.3, 1.0, 15, 5);
    glEndList();

    gluQuadricDrawStyle(q, GLU_LINE);
    gluQuadricNormals(q, GLU_NONE);
    glNewList(start + 2, GL_COMPILE);
    gluDisk(q, 0.25, 1.0, 20, 4);
    glEndList();

    gluQuadricDrawStyle(q, GLU_SILHOUETTE);
    gluQuadricNormals(q, GLU_NONE);
    glNewList(start + 3, GL_COMPILE);
    gluPartialDisk(q, 0.0, 1.0, 20, 4, 0.0, 225.0);
    glEndList();

    gluQuadricDrawStyle(q, GLU_FILL);
    gluQuadricNormals(q, GLU_SMOOTH);
    gluQuadricTexture(q, GL_TRUE);
    glNewList(start + 4, GL_COMPILE);
    gluSphere(q, 0.4, 24, 16);
    glEndList();

    /* Freed after compiling: the lists keep the calls. */
    gluDeleteQuadric(q);
}

static void display(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.5, 2.5, -2.5, 2.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glPushMatrix();
    glEnable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    glTranslatef(-1.25f, -1.25f, 0.0f);
    glCallList(start);
    glPopMatrix();

    glPushMatrix();
    glShadeModel(GL_FLAT);
    glTranslatef(-1.25f, 1.25f, 0.0f);
    glRotatef(300.0f, 1.0f, 0.0f, 0.0f);
    glCallList(start + 1);
    glPopMatrix();

    glPushMatrix();
    glDisable(GL_LIGHTING);
    glColor3f(0.0f, 1.0f, 1.0f);
    glTranslatef(1.25f, -1.25f, 0.0f);
    glCallList(start + 2);
    glPopMatrix();

    glPushMatrix();
    glColor3f(1.0f, 1.0f, 0.0f);
    glTranslatef(1.25f, 1.25f, 0.0f);
    glCallList(start + 3);
    glPopMatrix();

    /* The centre: perspective, lit, rotated. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(30.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 8.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glEnable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    glRotatef(35.0f, 1.0f, 1.0f, 0.0f);
    glCallList(start + 4);
    glFlush();
}

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    sg_make_context(W, H);
    init();
    display();
    sg_snapshot("scene", W, H);
    sg_getf("values", "texcoord after the scene", GL_CURRENT_TEXTURE_COORDS, 4);
    sg_getf("values", "normal after the scene", GL_CURRENT_NORMAL, 3);
    sg_err("values", "errors");
    return 0;
}
