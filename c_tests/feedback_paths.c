/* feedback_paths: the other ways primitives reach feedback and selection. glRect (a quad), vertex arrays
 * (glDrawArrays, glDrawElements with GL_QUADS), a display list of quads and lines, an evaluator mesh (glEvalMesh2
 * in GL_FILL and GL_LINE), a user clip plane, smooth and wide points and lines and the polygon stipple (no stage
 * in Mesa's feedback draw module: plain tokens), polygon offset (fill, and line with an unfilled mode: the depths
 * move), texture coordinates from arrays, lists and the evaluator's current ones, GL_COLOR_MATERIAL with
 * separate specular (the primary colour only), and hit records of the same paths in
 * GL_SELECT, with unfilled polygons. Printed with %.9g. The list's two glBegin/glEnd blocks are kept apart by a
 * glPassThrough: Mesa 22.3 draws only the first of the blocks it compiles into one node in feedback and selection.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "feedback_paths"
#define W 24
#define H 20
#define N 4096

static GLfloat fb[N];
static GLuint sb[256];

static void dump(const char *label, GLint n)
{
    int i;
    sg_text(OUT, "%s: %d\n", label, n);
    for (i = 0; i < n && i < N; i += 12)
        sg_floats(OUT, " ", fb + i, (n - i) < 12 ? (n - i) : 12);
}

static const GLfloat verts[] = {-0.8f, -0.8f, 0.1f, -0.2f, -0.7f, 0.2f, -0.3f, -0.1f, 0.3f, -0.9f, -0.2f, 0.0f,
                                0.1f,  0.1f,  -0.4f, 0.7f, 0.2f, -0.5f, 0.6f, 0.8f, -0.6f, 0.2f, 0.7f, -0.3f};
static const GLubyte colors[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255,
                                 0, 255, 255, 255, 255, 0, 255, 255, 128, 128, 128, 255, 64, 32, 16, 255};
static const GLfloat texcoords[] = {0.0f, 0.0f, 1.0f, 0.0f, 1.0f, 1.0f, 0.0f, 1.0f,
                                    0.25f, 0.5f, 0.75f, 0.5f, 0.5f, 0.125f, 0.5f, 0.875f};
static const GLushort elements[] = {4, 5, 6, 7, 0, 1, 2, 3};
static const GLfloat ctrl[2][2][3] = {{{-0.5f, -0.5f, 0.0f}, {0.5f, -0.5f, 0.2f}}, {{-0.5f, 0.5f, -0.2f}, {0.5f, 0.5f, 0.4f}}};

static void paths(GLuint list)
{
    glColor3f(0.5f, 0.25f, 1.0f);
    glRectf(-0.6f, -0.4f, 0.3f, 0.5f);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glDrawElements(GL_QUADS, 8, GL_UNSIGNED_SHORT, elements);
    glCallList(list);
    glEvalMesh2(GL_FILL, 0, 1, 0, 1);
    glEvalMesh2(GL_LINE, 0, 1, 0, 1);
}

static void run_type(const char *label, GLuint list, GLenum type)
{
    glFeedbackBuffer(N, type, fb);
    glRenderMode(GL_FEEDBACK);
    paths(list);
    dump(label, glRenderMode(GL_RENDER));
}

static void run(const char *label, GLuint list)
{
    run_type(label, list, GL_3D_COLOR);
}

static void pick(const char *label, GLuint list)
{
    GLint hits, i, k = 0;
    glSelectBuffer(256, sb);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(1);
    glColor3f(0.5f, 0.25f, 1.0f);
    glRectf(-0.6f, -0.4f, 0.3f, 0.5f);
    glLoadName(2);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glLoadName(3);
    glDrawElements(GL_QUADS, 8, GL_UNSIGNED_SHORT, elements);
    glLoadName(4);
    glCallList(list);
    glLoadName(5);
    glEvalMesh2(GL_LINE, 0, 1, 0, 1);
    hits = glRenderMode(GL_RENDER);
    sg_text(OUT, "%s: %d:", label, hits);
    for (i = 0; i < hits; i++) {
        sg_text(OUT, " [%u %u %u %u]", sb[k], sb[k + 1], sb[k + 2], sb[k + 3]);
        k += 3 + sb[k];
    }
    sg_text(OUT, "\n");
}

int main(int argc, char **argv)
{
    static const GLdouble plane[4] = {1.0, 0.5, 0.0, 0.25};
    static const GLfloat spec[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLubyte stipple[128] = {0x55};
    GLuint list;
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.6, 0.6, -0.5, 0.5, 1.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.0f, 0.0f, -2.0f);
    glRotatef(20.0f, 1.0f, 0.5f, 0.0f);
    glVertexPointer(3, GL_FLOAT, 0, verts);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 2, 0.0f, 1.0f, 6, 2, &ctrl[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glMapGrid2f(1, 0.0f, 1.0f, 1, 0.0f, 1.0f);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.5f, 0.0f);
    glTexCoord2f(0.5f, 0.25f);
    glVertex3f(-0.4f, 0.2f, 0.5f);
    glTexCoord3f(0.75f, 0.125f, 2.0f);
    glVertex3f(0.4f, 0.3f, 0.5f);
    glColor3f(0.0f, 0.5f, 1.0f);
    glVertex3f(0.5f, 0.9f, 0.4f);
    glVertex3f(-0.3f, 0.8f, 0.4f);
    glEnd();
    glPassThrough(7.0f); /* recorded; and it keeps Mesa from merging the two blocks (see CONFORMANCE.md) */
    glBegin(GL_LINE_LOOP);
    glVertex3f(-0.9f, 0.9f, 0.0f);
    glVertex3f(-0.5f, 0.6f, 0.1f);
    glVertex3f(-0.7f, 0.2f, 0.2f);
    glEnd();
    glEndList();

    run("plain", list);
    glTexCoordPointer(2, GL_FLOAT, 0, texcoords);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    run_type("texture coordinates", list, GL_3D_COLOR_TEXTURE);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glEnable(GL_CLIP_PLANE0);
    glClipPlane(GL_CLIP_PLANE0, plane);
    run("clip plane", list);
    pick("pick clip plane", list);
    glDisable(GL_CLIP_PLANE0);
    glEnable(GL_POINT_SMOOTH);
    glEnable(GL_LINE_SMOOTH);
    glEnable(GL_POLYGON_STIPPLE);
    glPolygonStipple(stipple);
    glLineWidth(3.0f);
    glPointSize(4.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    run("smooth wide stippled, point mode", list);
    glDisable(GL_POINT_SMOOTH);
    glDisable(GL_LINE_SMOOTH);
    glDisable(GL_POLYGON_STIPPLE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);
    run("offset fill", list);
    pick("pick offset fill", list);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    run("offset line, line mode", list);
    pick("pick offset line, line mode", list);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 8.0f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    run("color material, separate specular", list);
    sg_err(OUT, "end");
    sg_destroy_context(&c);
    return 0;
}
