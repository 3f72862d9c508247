/* fog_state: glFog's state and errors as text, against Mesa: the defaults, each pname through glFogf, glFogi,
 * glFogfv and glFogiv (the colour clamped, glFogiv's colour mapping, glFogf/glFogi of GL_FOG_COLOR), the mode as a
 * truncated float, negative density (GL_INVALID_VALUE), bad pnames, modes and sources (GL_INVALID_ENUM), glFog
 * between glBegin and glEnd, GL_FOG and GL_COLOR_SUM through glEnable/glIsEnabled/glGet, GL_FOG_BIT and
 * GL_ENABLE_BIT (GL_COLOR_SUM is restored by GL_ENABLE_BIT only), GL_FOG_HINT, and glFog compiled into a display
 * list (its error raised when the list runs). One image: GL_FOG_HINT changes nothing in the picture.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

#define T "fog_state"

static void all(const char *label)
{
    sg_text(T, "-- %s\n", label);
    sg_geti(T, "GL_FOG", GL_FOG, 1);
    sg_geti(T, "GL_COLOR_SUM", GL_COLOR_SUM, 1);
    sg_geti(T, "GL_FOG_MODE", GL_FOG_MODE, 1);
    sg_getf(T, "GL_FOG_DENSITY", GL_FOG_DENSITY, 1);
    sg_getf(T, "GL_FOG_START", GL_FOG_START, 1);
    sg_getf(T, "GL_FOG_END", GL_FOG_END, 1);
    sg_getf(T, "GL_FOG_COLOR", GL_FOG_COLOR, 4);
    sg_geti(T, "GL_FOG_COLOR (int)", GL_FOG_COLOR, 4);
    sg_getf(T, "GL_FOG_INDEX", GL_FOG_INDEX, 1);
    sg_geti(T, "GL_FOG_INDEX (int)", GL_FOG_INDEX, 1);
    sg_geti(T, "GL_FOG_COORD_SRC", GL_FOG_COORD_SRC, 1);
    sg_geti(T, "GL_FOG_HINT", GL_FOG_HINT, 1);
    sg_text(T, "glIsEnabled: %d %d\n", (int)glIsEnabled(GL_FOG), (int)glIsEnabled(GL_COLOR_SUM));
    sg_err(T, "queries");
}

static void draw(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.4f, 0.1f);
    glVertex3f(-1.5f, -1.0f, -1.2f);
    glColor3f(0.1f, 1.0f, 0.3f);
    glVertex3f(1.5f, -1.0f, -4.0f);
    glColor3f(0.2f, 0.3f, 1.0f);
    glVertex3f(0.0f, 1.2f, -9.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    GLfloat c4[4] = {2.0f, -1.0f, 0.25f, 0.5f};
    GLint i4[4] = {0x7fffffff, 0, 0x40000000, -0x7fffffff};
    GLint one;
    GLuint list;
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(48, 48);
    all("defaults");

    glFogf(GL_FOG_DENSITY, -1.0f);
    sg_err(T, "density -1");
    glFogf(GL_FOG_DENSITY, 0.0f);
    sg_err(T, "density 0");
    glFogf(GL_FOG_DENSITY, 2.5f);
    sg_err(T, "density 2.5");
    one = 3;
    glFogiv(GL_FOG_DENSITY, &one);
    sg_err(T, "densityiv 3");
    glFogi(GL_FOG_MODE, GL_LINEAR);
    sg_err(T, "mode linear");
    glFogi(GL_FOG_MODE, GL_NEAREST);
    sg_err(T, "mode nearest");
    glFogf(GL_FOG_MODE, 2049.75f);
    sg_err(T, "modef 2049.75 (exp2)");
    glFogf(GL_FOG_START, -3.0f);
    glFogf(GL_FOG_END, -3.0f);
    sg_err(T, "start = end");
    glFogf(GL_FOG_INDEX, 3.7f);
    sg_err(T, "index 3.7");
    glFogf(GL_FOG_COLOR, 0.5f);
    sg_err(T, "colorf");
    all("after glFogf");

    glFogi(GL_FOG_COLOR, 1);
    sg_err(T, "colori");
    sg_getf(T, "GL_FOG_COLOR", GL_FOG_COLOR, 4);
    glFogfv(GL_FOG_COLOR, c4);
    sg_err(T, "colorfv");
    sg_getf(T, "GL_FOG_COLOR", GL_FOG_COLOR, 4);
    glFogiv(GL_FOG_COLOR, i4);
    sg_err(T, "coloriv");
    sg_getf(T, "GL_FOG_COLOR", GL_FOG_COLOR, 4);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    sg_err(T, "src fog coord");
    sg_geti(T, "GL_FOG_COORD_SRC", GL_FOG_COORD_SRC, 1);
    glFogi(GL_FOG_COORD_SRC, GL_LINEAR);
    sg_err(T, "src linear");
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    sg_err(T, "src fragment depth");
    glFogf(GL_FOG_HINT, 1.0f);
    sg_err(T, "pname GL_FOG_HINT");
    glFogf(GL_FOG, 1.0f);
    sg_err(T, "pname GL_FOG");
    glFogi(0x1234, 1);
    sg_err(T, "pname 0x1234");
    glHint(GL_FOG_HINT, GL_NICEST);
    sg_err(T, "hint nicest");
    glBegin(GL_POINTS);
    glFogf(GL_FOG_DENSITY, 1.0f);
    glEnd();
    sg_err(T, "glFog in glBegin");

    glEnable(GL_FOG);
    glEnable(GL_COLOR_SUM);
    all("enabled");
    glPushAttrib(GL_FOG_BIT);
    glDisable(GL_FOG);
    glDisable(GL_COLOR_SUM);
    glFogf(GL_FOG_DENSITY, 7.0f);
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_START, 9.0f);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glPopAttrib();
    all("after GL_FOG_BIT");
    glEnable(GL_COLOR_SUM);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_FOG);
    glDisable(GL_COLOR_SUM);
    glPopAttrib();
    all("after GL_ENABLE_BIT");
    glPushAttrib(GL_HINT_BIT);
    glHint(GL_FOG_HINT, GL_FASTEST);
    glPopAttrib();
    sg_geti(T, "GL_FOG_HINT after GL_HINT_BIT", GL_FOG_HINT, 1);

    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glFogf(GL_FOG_DENSITY, 0.125f);
    glFogf(GL_FOG_DENSITY, -2.0f);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glEndList();
    sg_err(T, "list compiled");
    sg_getf(T, "GL_FOG_DENSITY before the list", GL_FOG_DENSITY, 1);
    glCallList(list);
    sg_err(T, "list run");
    all("after the list");

    /* GL_FOG_HINT changes nothing in the picture: the same image under every hint. */
    glDisable(GL_COLOR_SUM);
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    glFogf(GL_FOG_START, 1.0f);
    glFogf(GL_FOG_END, 8.0f);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 12.0);
    glMatrixMode(GL_MODELVIEW);
    glHint(GL_FOG_HINT, GL_FASTEST);
    draw();
    sg_snapshot("hint_fastest", 48, 48);
    glHint(GL_FOG_HINT, GL_NICEST);
    draw();
    sg_snapshot("hint_nicest", 48, 48);
    sg_destroy_context(&c);
    return 0;
}
