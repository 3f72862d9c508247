/* program_clip_quadrics: a whole program in the style of the OpenGL Programming Guide's clip.c and quadric.c:
 * a wireframe sphere cut by two user clip planes (y < 0 and x < 0 removed, planes given under a rotated and
 * translated modelview), then a lit scene of quadrics (a smooth sphere, a flat-shaded cone, a disk and a partial
 * disk drawn from a display list) cut by a plane through the eye-space origin under perspective, and the same
 * scene with GL_CLIP_PLANE1 disabled through glPushAttrib(GL_ENABLE_BIT).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 96
#define H 96

static GLUquadric *q;

static void wire_sphere(void)
{
    GLdouble eqn[4] = {0.0, 1.0, 0.0, 0.0};
    GLdouble eqn2[4] = {1.0, 0.0, 0.0, 0.0};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glClipPlane(GL_CLIP_PLANE0, eqn);
    glEnable(GL_CLIP_PLANE0);
    glClipPlane(GL_CLIP_PLANE1, eqn2);
    glEnable(GL_CLIP_PLANE1);
    glRotatef(90.0f, 1.0f, 0.0f, 0.0f);
    gluQuadricDrawStyle(q, GLU_LINE);
    gluSphere(q, 1.6, 20, 16);
    glPopMatrix();
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_CLIP_PLANE1);
    sg_snapshot("wire_sphere", W, H);
}

static void scene(GLuint disks)
{
    glPushMatrix();
    glTranslatef(-1.0f, 0.8f, -6.0f);
    gluQuadricDrawStyle(q, GLU_FILL);
    gluQuadricNormals(q, GLU_SMOOTH);
    gluSphere(q, 0.9, 24, 18);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.1f, 0.6f, -6.5f);
    glRotatef(-80.0f, 1.0f, 0.0f, 0.0f);
    gluQuadricNormals(q, GLU_FLAT);
    gluCylinder(q, 0.8, 0.0, 1.6, 16, 4);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.0f, -1.0f, -5.5f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    glCallList(disks);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    static const GLfloat pos[4] = {2.0f, 3.0f, 4.0f, 0.0f};
    static const GLfloat amb[4] = {0.25f, 0.2f, 0.3f, 1.0f};
    static const GLfloat red[4] = {0.9f, 0.3f, 0.2f, 1.0f}, white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLdouble cut[4] = {1.0, -0.3, 0.0, 0.75};
    GLuint disks;

    sg_init(argc, argv);
    sg_make_context(W, H);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    q = gluNewQuadric();

    wire_sphere();

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE); /* the cut shows the insides */

    disks = glGenLists(1);
    glNewList(disks, GL_COMPILE);
    gluQuadricDrawStyle(q, GLU_FILL);
    gluQuadricNormals(q, GLU_SMOOTH);
    gluDisk(q, 0.3, 0.9, 20, 3);
    glTranslatef(0.0f, 0.0f, 0.4f);
    gluPartialDisk(q, 0.2, 0.7, 18, 2, 30.0, 250.0);
    glEndList();

    glClipPlane(GL_CLIP_PLANE1, cut); /* in eye coordinates: the identity modelview */
    glEnable(GL_CLIP_PLANE1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    scene(disks);
    sg_snapshot("lit_cut", W, H);

    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_CLIP_PLANE1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    scene(disks);
    sg_snapshot("lit_whole", W, H);
    glPopAttrib();
    sg_text("values", "clip_plane1_enabled_after_pop: %d\n", glIsEnabled(GL_CLIP_PLANE1));
    sg_err("values", "no errors");
    gluDeleteQuadric(q);
    return 0;
}
