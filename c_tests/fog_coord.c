/* fog_coord: GL_FOG_COORD_SRC = GL_FOG_COORD, the fog coordinate given per vertex by glFogCoordf (immediate mode),
 * by glFogCoordPointer (glDrawArrays, glDrawElements, glArrayElement) and from a display list, in the three modes,
 * on smooth and flat triangles, quads and lines under a perspective projection. One strip has coordinates that
 * change sign across it: Mesa interpolates the coordinate as given and takes |c| per fragment.
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

#define W 80
#define H 64

typedef void (*fogcoordf_fn)(GLfloat);
typedef void (*fogcoordpointer_fn)(GLenum, GLsizei, const void *);

static fogcoordf_fn fog_coordf;
static fogcoordpointer_fn fog_coord_pointer;

static const GLfloat quad_v[8][3] = {
    {-1.6f, -1.1f, -2.0f}, {-0.2f, -1.2f, -2.5f}, {-0.3f, 0.1f, -6.0f}, {-1.7f, 0.2f, -5.0f},
    {0.1f, -1.0f, -2.2f},  {1.6f, -0.9f, -3.0f},  {1.5f, 1.1f, -4.0f},  {0.2f, 1.0f, -3.5f},
};
static const GLfloat quad_c[8][3] = {
    {1.0f, 0.2f, 0.1f}, {0.1f, 1.0f, 0.2f}, {0.2f, 0.3f, 1.0f}, {1.0f, 1.0f, 0.2f},
    {0.9f, 0.5f, 0.9f}, {0.3f, 0.9f, 0.9f}, {0.9f, 0.9f, 0.9f}, {0.5f, 0.2f, 0.7f},
};
static const GLfloat quad_f[8] = {0.1f, 3.0f, 7.5f, 1.2f, -2.0f, 2.5f, -0.5f, 5.5f};

static void immediate(void)
{
    int i;
    glBegin(GL_QUADS);
    for (i = 0; i < 8; i++) {
        glColor3fv(quad_c[i]);
        fog_coordf(quad_f[i]);
        glVertex3fv(quad_v[i]);
    }
    glEnd();
    glBegin(GL_LINES);
    for (i = 0; i < 6; i++) {
        glColor3f(1.0f, 1.0f, 1.0f);
        fog_coordf(-1.0f + (float)i);
        glVertex3f(-1.5f + 0.5f * (float)i, 1.3f, -3.0f);
        fog_coordf(6.0f - (float)i);
        glVertex3f(-1.2f + 0.55f * (float)i, 0.4f, -3.0f);
    }
    glEnd();
}

static void arrays(int how)
{
    static const GLubyte idx[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    int i;
    glVertexPointer(3, GL_FLOAT, 0, quad_v);
    glColorPointer(3, GL_FLOAT, 0, quad_c);
    fog_coord_pointer(GL_FLOAT, 0, quad_f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_FOG_COORD_ARRAY);
    if (how == 0) {
        glDrawArrays(GL_QUADS, 0, 8);
    } else if (how == 1) {
        glDrawElements(GL_QUADS, 8, GL_UNSIGNED_BYTE, idx);
    } else {
        glBegin(GL_QUADS);
        for (i = 0; i < 8; i++)
            glArrayElement(i);
        glEnd();
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_FOG_COORD_ARRAY);
}

int main(int argc, char **argv)
{
    static const GLfloat fog_color[4] = {0.2f, 0.25f, 0.3f, 1.0f};
    static const GLenum modes[3] = {GL_LINEAR, GL_EXP, GL_EXP2};
    static const char *names[3] = {"linear", "exp", "exp2"};
    char name[64];
    GLuint list;
    int m;
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    fog_coordf = (fogcoordf_fn)OSMesaGetProcAddress("glFogCoordf");
    fog_coord_pointer = (fogcoordpointer_fn)OSMesaGetProcAddress("glFogCoordPointer");
    if (!fog_coordf || !fog_coord_pointer)
        sg_fail("glFogCoord entry points");
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(55.0, (double)W / H, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.2f, 0.25f, 0.3f, 1.0f);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogf(GL_FOG_START, 0.5f);
    glFogf(GL_FOG_END, 6.5f);
    glFogf(GL_FOG_DENSITY, 0.33f);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    immediate();
    glEndList();
    for (m = 0; m < 3; m++) {
        glFogi(GL_FOG_MODE, (GLint)modes[m]);
        glShadeModel(GL_SMOOTH);
        glClear(GL_COLOR_BUFFER_BIT);
        immediate();
        snprintf(name, sizeof name, "%s_immediate", names[m]);
        sg_snapshot(name, W, H);
        glShadeModel(GL_FLAT);
        glClear(GL_COLOR_BUFFER_BIT);
        immediate();
        snprintf(name, sizeof name, "%s_flat", names[m]);
        sg_snapshot(name, W, H);
        glShadeModel(GL_SMOOTH);
        glClear(GL_COLOR_BUFFER_BIT);
        arrays(m);
        snprintf(name, sizeof name, "%s_arrays", names[m]);
        sg_snapshot(name, W, H);
        glClear(GL_COLOR_BUFFER_BIT);
        glCallList(list);
        snprintf(name, sizeof name, "%s_list", names[m]);
        sg_snapshot(name, W, H);
    }
    /* Back to the fragment depth: the same quads fogged by their |eye z|. */
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glClear(GL_COLOR_BUFFER_BIT);
    arrays(0);
    sg_snapshot("depth_arrays", W, H);
    sg_destroy_context(&c);
    return 0;
}
