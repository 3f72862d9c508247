/* culling: glCullFace GL_FRONT / GL_BACK / GL_FRONT_AND_BACK with glFrontFace GL_CCW and GL_CW, and culling off.
 * Each image holds a counter-clockwise triangle (left, red), a clockwise one (right, green), a CCW quad (bottom
 * left, blue) and a CW polygon (bottom right, yellow). Facing comes from the window-space winding, so a mirroring
 * modelview (glScalef(-1,1,1)) flips it: the last image shows that. Points and lines are never culled. The cull
 * state is printed with glIsEnabled and glGetIntegerv.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 64
#define H 64

static void scene(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); /* CCW */
    glVertex2f(3.13f, 34.27f);
    glVertex2f(29.71f, 36.41f);
    glVertex2f(15.37f, 61.83f);
    glColor3f(0, 1, 0); /* CW */
    glVertex2f(34.29f, 35.17f);
    glVertex2f(47.63f, 60.91f);
    glVertex2f(61.19f, 33.53f);
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(0, 0, 1); /* CCW */
    glVertex2f(4.37f, 3.21f);
    glVertex2f(28.13f, 5.59f);
    glVertex2f(27.71f, 28.33f);
    glVertex2f(5.29f, 26.87f);
    glEnd();
    glBegin(GL_POLYGON);
    glColor3f(1, 1, 0); /* CW */
    glVertex2f(36.41f, 4.13f);
    glVertex2f(34.77f, 27.29f);
    glVertex2f(48.23f, 29.61f);
    glVertex2f(60.59f, 22.37f);
    glVertex2f(58.17f, 6.43f);
    glEnd();
    /* never culled */
    glBegin(GL_LINES);
    glColor3f(1, 1, 1);
    glVertex2f(2.37f, 31.41f);
    glVertex2f(61.63f, 31.77f);
    glEnd();
    glPointSize(2.0f);
    glBegin(GL_POINTS);
    glVertex2f(31.61f, 5.29f);
    glEnd();
}

static void state(const char *label)
{
    GLint mode = -1, front = -1;
    glGetIntegerv(GL_CULL_FACE_MODE, &mode);
    glGetIntegerv(GL_FRONT_FACE, &front);
    sg_text("state", "%s: enabled=%d mode=0x%04x front=0x%04x error=0x%04x\n", label, (int)glIsEnabled(GL_CULL_FACE),
            (unsigned)mode, (unsigned)front, (unsigned)glGetError());
}

int main(int argc, char **argv)
{
    static const GLenum faces[3] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
    static const char *face_names[3] = {"front", "back", "front_and_back"};
    static const GLenum windings[2] = {GL_CCW, GL_CW};
    static const char *winding_names[2] = {"ccw", "cw"};
    char name[64];
    int f, w;

    sg_init(argc, argv);
    sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);

    state("default");
    glClear(GL_COLOR_BUFFER_BIT);
    scene();
    sg_snapshot("no_culling", W, H);

    /* glCullFace without glEnable(GL_CULL_FACE) culls nothing. */
    glCullFace(GL_FRONT_AND_BACK);
    glClear(GL_COLOR_BUFFER_BIT);
    scene();
    sg_snapshot("mode_set_but_disabled", W, H);

    glEnable(GL_CULL_FACE);
    for (w = 0; w < 2; w++) {
        for (f = 0; f < 3; f++) {
            glFrontFace(windings[w]);
            glCullFace(faces[f]);
            snprintf(name, sizeof name, "cull_%s_%s", face_names[f], winding_names[w]);
            state(name);
            glClear(GL_COLOR_BUFFER_BIT);
            scene();
            sg_snapshot(name, W, H);
        }
    }

    /* Mirror: back faces culled, CCW front, but x is flipped by the modelview. */
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
    glClear(GL_COLOR_BUFFER_BIT);
    glPushMatrix();
    glTranslatef((GLfloat)W, 0.0f, 0.0f);
    glScalef(-1.0f, 1.0f, 1.0f);
    scene();
    glPopMatrix();
    sg_snapshot("cull_back_mirrored", W, H);

    glDisable(GL_CULL_FACE);
    state("disabled");
    return 0;
}
