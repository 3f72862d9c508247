/* multisample_state: GL_MULTISAMPLE and the sample enables (their defaults, glEnable/glIsEnabled/glGet),
 * glSampleCoverage's clamping and queries, GL_SAMPLE_BUFFERS / GL_SAMPLES (no multisample buffer), the
 * multisample group on the attribute stack, a display list, errors between glBegin and glEnd, and that none of it
 * changes what is drawn.
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define T "state"

static void show(const char *label)
{
    GLfloat v = -7;
    GLboolean inv = 7;
    GLint i[2] = {-7, -7};
    glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &v);
    glGetBooleanv(GL_SAMPLE_COVERAGE_INVERT, &inv);
    glGetIntegerv(GL_SAMPLE_BUFFERS, &i[0]);
    glGetIntegerv(GL_SAMPLES, &i[1]);
    sg_text(T, "%s: ms %d a2c %d a2one %d coverage %d value %.9g invert %d buffers %d samples %d err 0x%x\n", label,
            glIsEnabled(GL_MULTISAMPLE), glIsEnabled(GL_SAMPLE_ALPHA_TO_COVERAGE),
            glIsEnabled(GL_SAMPLE_ALPHA_TO_ONE), glIsEnabled(GL_SAMPLE_COVERAGE), v, inv, i[0], i[1], glGetError());
}

static void scene(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0.5f, 0, 0.3f);
    glVertex2f(-0.9f, -0.8f);
    glColor4f(0, 1, 0.5f, 0.8f);
    glVertex2f(0.85f, -0.6f);
    glColor4f(0.5f, 0, 1, 0.55f);
    glVertex2f(0.1f, 0.9f);
    glEnd();
    glDisable(GL_BLEND);
}

int main(int argc, char **argv)
{
    GLboolean b = 7;
    GLuint list;

    sg_init(argc, argv);
    sg_make_context(32, 32);
    show("defaults");
    glGetBooleanv(GL_MULTISAMPLE, &b);
    sg_text(T, "glGetBooleanv(GL_MULTISAMPLE) %d\n", b);
    scene();
    sg_snapshot("default", 32, 32);

    glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glEnable(GL_SAMPLE_ALPHA_TO_ONE);
    glEnable(GL_SAMPLE_COVERAGE);
    glSampleCoverage(0.25f, GL_TRUE);
    show("enabled, 0.25 inverted");
    scene();
    sg_snapshot("enabled", 32, 32);

    glSampleCoverage(2.0f, GL_FALSE);
    show("2.0");
    glSampleCoverage(-1.0f, GL_TRUE);
    show("-1.0");
    glSampleCoverage(0.75f, GL_FALSE);
    glPushAttrib(GL_MULTISAMPLE_BIT);
    glSampleCoverage(0.5f, GL_TRUE);
    glDisable(GL_MULTISAMPLE);
    glDisable(GL_SAMPLE_COVERAGE);
    show("pushed and changed");
    glPopAttrib();
    show("popped");
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_MULTISAMPLE);
    glDisable(GL_SAMPLE_ALPHA_TO_ONE);
    glSampleCoverage(0.125f, GL_FALSE);
    glPopAttrib();
    show("enable bit popped");

    glBegin(GL_POINTS);
    glSampleCoverage(0.5f, GL_TRUE);
    glEnd();
    sg_text(T, "between glBegin and glEnd: 0x%x\n", glGetError());
    show("unchanged");

    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glSampleCoverage(0.375f, GL_TRUE);
    glEndList();
    show("after compiling");
    glCallList(list);
    show("after the list");
    return 0;
}
