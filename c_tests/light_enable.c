/* light_enable: glEnable / glDisable / glIsEnabled of GL_LIGHTING, GL_LIGHT0..7, GL_COLOR_MATERIAL, GL_NORMALIZE and
 * GL_RESCALE_NORMAL, read back with glIsEnabled, glGetBooleanv, glGetIntegerv and glGetFloatv after each change;
 * GL_LIGHT0+8 gives INVALID_ENUM for glEnable, glDisable and glIsEnabled (which returns 0); glEnable and glIsEnabled
 * inside Begin/End give INVALID_OPERATION (glIsEnabled returns 0 there). One image with four quads drawn under
 * different enables: lighting off (the current colour), lighting on with LIGHT0, lighting on with no light enabled
 * (emission + scene ambient only), and a light re-enabled after being disabled (its parameters kept).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "enable"

static void state(const char *label, GLenum cap)
{
    GLboolean b = 7;
    GLint i = -777;
    GLfloat f = -777.0f;
    GLboolean e = glIsEnabled(cap);
    glGetBooleanv(cap, &b);
    glGetIntegerv(cap, &i);
    glGetFloatv(cap, &f);
    sg_text(OUT, "%s: IsEnabled %d Booleanv %d Integerv %d Floatv %.9g\n", label, (int)e, (int)b, (int)i, (double)f);
}

static void all_lights(const char *label)
{
    char line[16];
    int i;
    for (i = 0; i < 8; i++)
        line[i] = glIsEnabled((GLenum)(GL_LIGHT0 + i)) ? '1' : '0';
    line[8] = 0;
    sg_text(OUT, "%s: LIGHT0..7 %s\n", label, line);
}

static void quad(double x0, double y0, double x1, double y1)
{
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_QUADS);
    glVertex2f((GLfloat)x0, (GLfloat)y0);
    glVertex2f((GLfloat)x1, (GLfloat)y0);
    glVertex2f((GLfloat)x1, (GLfloat)y1);
    glVertex2f((GLfloat)x0, (GLfloat)y1);
    glEnd();
}

int main(int argc, char **argv)
{
    static const struct {
        GLenum cap;
        const char *name;
    } caps[5] = {{GL_LIGHTING, "GL_LIGHTING"},
                 {GL_COLOR_MATERIAL, "GL_COLOR_MATERIAL"},
                 {GL_NORMALIZE, "GL_NORMALIZE"},
                 {GL_RESCALE_NORMAL, "GL_RESCALE_NORMAL"},
                 {GL_LIGHT0, "GL_LIGHT0"}};
    char label[96];
    int i;
    GLboolean r;

    sg_init(argc, argv);
    sg_make_context(64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.23, 1.19, -1.21, 1.17, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    for (i = 0; i < 5; i++) {
        snprintf(label, sizeof label, "%s default", caps[i].name);
        state(label, caps[i].cap);
        glEnable(caps[i].cap);
        snprintf(label, sizeof label, "%s after glEnable", caps[i].name);
        state(label, caps[i].cap);
        glEnable(caps[i].cap);
        snprintf(label, sizeof label, "%s after a second glEnable", caps[i].name);
        state(label, caps[i].cap);
        glDisable(caps[i].cap);
        snprintf(label, sizeof label, "%s after glDisable", caps[i].name);
        state(label, caps[i].cap);
    }
    sg_err(OUT, "glGetError after the valid calls");
    /* enabling GL_COLOR_MATERIAL copied the current colour (1,1,1,1) into the ambient and diffuse */
    print_material(OUT, "front ambient after the COLOR_MATERIAL enable", GL_FRONT, GL_AMBIENT, 4);
    print_material(OUT, "back diffuse after the COLOR_MATERIAL enable", GL_BACK, GL_DIFFUSE, 4);
    for (i = 0; i < 8; i++) {
        glEnable((GLenum)(GL_LIGHT0 + i));
        snprintf(label, sizeof label, "after glEnable(GL_LIGHT%d)", i);
        all_lights(label);
    }
    for (i = 0; i < 8; i += 2) {
        glDisable((GLenum)(GL_LIGHT0 + i));
        snprintf(label, sizeof label, "after glDisable(GL_LIGHT%d)", i);
        all_lights(label);
    }
    for (i = 0; i < 8; i++) {
        snprintf(label, sizeof label, "GL_LIGHT%d", i);
        state(label, (GLenum)(GL_LIGHT0 + i));
    }
    sg_err(OUT, "glGetError after the light calls");

    glEnable(GL_LIGHT0 + 8);
    sg_err(OUT, "glEnable(GL_LIGHT0+8)");
    glDisable(GL_LIGHT0 + 8);
    sg_err(OUT, "glDisable(GL_LIGHT0+8)");
    r = glIsEnabled(GL_LIGHT0 + 8);
    sg_text(OUT, "glIsEnabled(GL_LIGHT0+8) returned %d\n", (int)r);
    sg_err(OUT, "glIsEnabled(GL_LIGHT0+8)");
    glEnable(GL_LIGHT0 - 1);
    sg_err(OUT, "glEnable(GL_LIGHT0-1)");
    all_lights("after the failures");

    glBegin(GL_POINTS);
    glEnable(GL_LIGHTING);
    glEnd();
    sg_err(OUT, "glEnable(GL_LIGHTING) inside glBegin/glEnd");
    state("GL_LIGHTING after the failed glEnable", GL_LIGHTING);
    glBegin(GL_POINTS);
    r = glIsEnabled(GL_LIGHT1);
    glEnd();
    sg_text(OUT, "glIsEnabled(GL_LIGHT1) inside glBegin/glEnd returned %d\n", (int)r);
    sg_err(OUT, "glIsEnabled inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glDisable(GL_LIGHT1);
    glEnd();
    sg_err(OUT, "glDisable(GL_LIGHT1) inside glBegin/glEnd");
    state("GL_LIGHT1 after the failed glDisable", GL_LIGHT1);

    /* the image */
    for (i = 0; i < 8; i++)
        glDisable((GLenum)(GL_LIGHT0 + i));
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    light4(GL_LIGHT3, GL_DIFFUSE, 0.2f, 0.9f, 0.3f, 1.0f);
    light4(GL_LIGHT3, GL_POSITION, 0.3f, 0.3f, 1.0f, 0.0f);
    mat4(GL_FRONT, GL_EMISSION, 0.13f, 0.0f, 0.0f, 1.0f);
    mat4(GL_FRONT, GL_AMBIENT, 0.7f, 0.6f, 0.9f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.6f, 0.6f, 0.6f, 1.0f);
    glColor3f(0.9f, 0.5f, 0.1f);
    /* top left: lighting off -> the colour (lights on do not matter) */
    glEnable(GL_LIGHT0);
    quad(-1.03, 0.07, -0.05, 0.99);
    /* top right: lighting on, LIGHT0 */
    glEnable(GL_LIGHTING);
    quad(0.07, 0.07, 0.99, 0.99);
    /* bottom left: lighting on, no light */
    glDisable(GL_LIGHT0);
    quad(-1.03, -0.97, -0.05, -0.05);
    /* bottom right: LIGHT3 disabled then enabled again: its parameters are kept */
    glEnable(GL_LIGHT3);
    glDisable(GL_LIGHT3);
    glEnable(GL_LIGHT3);
    quad(0.07, -0.97, 0.99, -0.05);
    sg_snapshot("enables_four_quads", 64, 64);
    print_pixel(OUT, "lighting off", 16, 48);
    print_pixel(OUT, "lighting on, LIGHT0", 48, 48);
    print_pixel(OUT, "lighting on, no light", 16, 16);
    print_pixel(OUT, "lighting on, LIGHT3 re-enabled", 48, 16);
    return 0;
}
