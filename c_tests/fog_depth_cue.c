/* fog_depth_cue: a whole program in the style of the OpenGL Programming Guide's depth-cueing example: a wireframe
 * of lines (a grid floor, a row of wire cubes and a helix receding into the distance) drawn in linear fog whose
 * colour is the background, so that far lines fade into the black; the same scene turned, and with the fog's
 * start and end moved, as a program responding to keys would redraw it; then with GL_EXP fog, flat, and with
 * antialiased lines.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#define W 128
#define H 96

static void wire_cube(float s)
{
    static const int e[12][2] = {{0, 1}, {1, 3}, {3, 2}, {2, 0}, {4, 5}, {5, 7}, {7, 6}, {6, 4},
                                 {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    int i;
    glBegin(GL_LINES);
    for (i = 0; i < 12; i++) {
        int a = e[i][0], b = e[i][1];
        glVertex3f((a & 1) ? s : -s, (a & 2) ? s : -s, (a & 4) ? s : -s);
        glVertex3f((b & 1) ? s : -s, (b & 2) ? s : -s, (b & 4) ? s : -s);
    }
    glEnd();
}

static void display(float angle)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(angle, 0.0f, 1.0f, 0.0f);
    /* The floor grid. */
    glColor3f(0.3f, 0.9f, 0.4f);
    glBegin(GL_LINES);
    for (i = -10; i <= 10; i++) {
        glVertex3f((float)i, -1.5f, -10.0f);
        glVertex3f((float)i, -1.5f, 10.0f);
        glVertex3f(-10.0f, -1.5f, (float)i);
        glVertex3f(10.0f, -1.5f, (float)i);
    }
    glEnd();
    /* A row of cubes going away. */
    for (i = 0; i < 6; i++) {
        glPushMatrix();
        glTranslatef(-2.0f + 0.8f * (float)i, 0.0f, 2.0f - 3.0f * (float)i);
        glRotatef(17.0f * (float)i, 1.0f, 1.0f, 0.0f);
        glColor3f(1.0f, 0.8f - 0.1f * (float)i, 0.3f + 0.1f * (float)i);
        wire_cube(0.6f);
        glPopMatrix();
    }
    /* A helix, a line strip with its colour changing along it. */
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 240; i++) {
        float t = (float)i * 0.1f;
        glColor3f(0.5f + 0.5f * (float)sin(t), 0.6f, 1.0f);
        glVertex3f(2.5f + 0.8f * (float)cos(t), 1.0f + 0.8f * (float)sin(t), 3.0f - 0.6f * t);
    }
    glEnd();
    glPopMatrix();
}

int main(int argc, char **argv)
{
    static const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);

    /* init(): the Guide's depth cueing: linear fog in the background colour. */
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogfv(GL_FOG_COLOR, black);
    glHint(GL_FOG_HINT, GL_NICEST);
    glFogf(GL_FOG_START, 3.0f);
    glFogf(GL_FOG_END, 17.0f);

    /* reshape() */
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLdouble)W / (GLdouble)H, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 2.0, 8.0, 0.0, 0.0, -2.0, 0.0, 1.0, 0.0);

    display(0.0f);
    sg_snapshot("cue", W, H);
    display(35.0f);
    sg_snapshot("cue_turned", W, H);
    /* keyboard(): the fog nearer. */
    glFogf(GL_FOG_START, 1.0f);
    glFogf(GL_FOG_END, 9.0f);
    display(35.0f);
    sg_snapshot("cue_near", W, H);
    glShadeModel(GL_FLAT);
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.12f);
    display(-20.0f);
    sg_snapshot("cue_exp_flat", W, H);
    /* Antialiased lines (gallium's draw-module lines: the fog coordinate rides on their triangles). */
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LINE_SMOOTH);
    glLineWidth(1.5f);
    display(10.0f);
    sg_snapshot("cue_exp_smooth_lines", W, H);
    sg_destroy_context(&c);
    return 0;
}
