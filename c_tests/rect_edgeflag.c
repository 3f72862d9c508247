/* rect_edgeflag: glRect{s,i,f,d} and glRect{s,i,f,d}v filled with their own colours, one under a modelview
 * rotation, and with culling on in all four corner orders (swapping one pair of corners flips the winding, so only
 * the CCW ones survive back-face culling); glRect between glBegin and glEnd (GL_INVALID_OPERATION). Edge flags:
 * glEdgeFlag/glEdgeFlagv (and glGetBooleanv(GL_EDGE_FLAG): default, after changes, the flag set inside
 * glBegin/glEnd persisting after it) on separate triangles, quads and a polygon in glPolygonMode(GL_FRONT_AND_BACK,
 * GL_LINE): an edge is drawn only when the flag of the vertex that starts it is true; a triangle strip and a fan
 * (every edge drawn, interior ones too); the same scene in GL_POINT mode (only the vertices
 * whose flag is true are drawn) and in GL_FILL (flags change nothing).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "rect_edgeflag"

static void edge_flag(const char *label)
{
    GLboolean b = 77;
    GLint i = -777;
    GLfloat f = -777.0f;
    glGetBooleanv(GL_EDGE_FLAG, &b);
    glGetIntegerv(GL_EDGE_FLAG, &i);
    glGetFloatv(GL_EDGE_FLAG, &f);
    sg_text(OUT, "%s: GL_EDGE_FLAG boolean %d integer %d float %.9g (error 0x%04x)\n", label, (int)b, (int)i,
            (double)f, (unsigned)glGetError());
}

static void ortho(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* One vertex with its edge flag. */
static void ev(GLboolean flag, GLfloat x, GLfloat y)
{
    glEdgeFlag(flag);
    glVertex2f(x, y);
}

/* The edge-flag scene: 3x3 cells of 32 pixels; coordinates are k + 0.6 or k + 0.4 so that lines and 3-pixel
 * points keep away from pixel centres. */
static void edge_scene(void)
{
    static const GLboolean t = GL_TRUE, f = GL_FALSE;
    glColor3f(1.0f, 1.0f, 1.0f);
    /* row 2 (top): separate triangles */
    glBegin(GL_TRIANGLES);
    ev(t, 4.6f, 68.4f); /* all edges */
    ev(t, 27.4f, 70.6f);
    ev(t, 13.6f, 91.4f);
    glColor3f(1.0f, 0.3f, 0.3f);
    ev(t, 36.6f, 68.4f); /* edge 1-2 hidden */
    ev(f, 59.4f, 70.6f);
    ev(t, 45.6f, 91.4f);
    glColor3f(0.3f, 1.0f, 0.3f);
    ev(f, 68.6f, 68.4f); /* only edge 2-0 */
    ev(f, 91.4f, 70.6f);
    ev(t, 77.6f, 91.4f);
    glEnd();
    /* row 1: quads and a polygon */
    glColor3f(0.4f, 0.6f, 1.0f);
    glBegin(GL_QUADS);
    ev(t, 4.6f, 36.4f); /* edges 0-1 and 2-3 */
    ev(f, 27.4f, 38.6f);
    ev(t, 25.6f, 59.4f);
    ev(f, 6.4f, 57.6f);
    glColor3f(1.0f, 1.0f, 0.3f);
    ev(f, 36.6f, 36.4f); /* all but 0-1 */
    ev(t, 59.4f, 38.6f);
    ev(t, 57.6f, 59.4f);
    ev(t, 38.4f, 57.6f);
    glEnd();
    glColor3f(1.0f, 0.4f, 1.0f);
    glBegin(GL_POLYGON);
    ev(t, 72.6f, 36.4f); /* edges 0-1, 1-2 and 3-4 */
    ev(t, 89.4f, 38.6f);
    ev(f, 91.4f, 52.6f);
    ev(t, 80.6f, 59.4f);
    ev(f, 67.4f, 50.6f);
    glEnd();
    /* row 0: a strip and a fan (with the flag true: Mesa 22.3.6 applies a false flag to strips and fans too,
     * which the spec does not), triangles with glEdgeFlagv and a flag set before glBegin */
    glColor3f(0.3f, 1.0f, 1.0f);
    glEdgeFlag(GL_TRUE);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex2f(4.6f, 4.4f);
    glVertex2f(6.4f, 27.6f);
    glVertex2f(16.6f, 5.4f);
    glVertex2f(17.4f, 26.6f);
    glVertex2f(27.6f, 6.1f);
    glEnd();
    glColor3f(1.0f, 0.6f, 0.2f);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(47.6f, 5.4f);
    glVertex2f(59.4f, 14.6f);
    glVertex2f(52.6f, 27.4f);
    glVertex2f(38.4f, 25.6f);
    glVertex2f(35.6f, 12.4f);
    glEnd();
    glColor3f(0.7f, 0.7f, 0.7f);
    glEdgeFlag(GL_FALSE);
    glBegin(GL_TRIANGLES); /* the flag is false: no edges, then glEdgeFlagv(true) for the last two */
    glVertex2f(68.6f, 4.4f);
    glVertex2f(91.4f, 5.9f);
    {
        static const GLboolean yes = GL_TRUE;
        glEdgeFlagv(&yes);
    }
    glVertex2f(70.4f, 27.6f);
    glVertex2f(76.6f, 20.4f);
    glVertex2f(90.4f, 27.4f);
    glVertex2f(88.6f, 13.4f);
    glEnd();
    glEdgeFlag(GL_TRUE);
}

int main(int argc, char **argv)
{
    sg_init(argc, argv);
    sg_make_context(96, 96);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glShadeModel(GL_FLAT);

    /* ---- glRect ---- */
    ortho(64, 64);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 0.0f, 0.0f);
    glRects(2, 2, 14, 12);
    glColor3f(0.0f, 1.0f, 0.0f);
    glRecti(18, 2, 30, 12);
    glColor3f(0.0f, 0.0f, 1.0f);
    glRectf(34.25f, 2.25f, 45.75f, 12.75f);
    glColor3f(1.0f, 1.0f, 0.0f);
    glRectd(50.25, 2.25, 61.75, 12.75);
    {
        static const GLshort s1[2] = {2, 18}, s2[2] = {14, 28};
        static const GLint i1[2] = {18, 18}, i2[2] = {30, 28};
        static const GLfloat f1[2] = {34.25f, 18.25f}, f2[2] = {45.75f, 28.75f};
        static const GLdouble d1[2] = {50.25, 18.25}, d2[2] = {61.75, 28.75};
        glColor3f(1.0f, 0.0f, 1.0f);
        glRectsv(s1, s2);
        glColor3f(0.0f, 1.0f, 1.0f);
        glRectiv(i1, i2);
        glColor3f(1.0f, 0.5f, 0.0f);
        glRectfv(f1, f2);
        glColor3f(0.5f, 0.5f, 1.0f);
        glRectdv(d1, d2);
    }
    sg_err(OUT, "the eight glRect forms");
    /* rotated */
    glPushMatrix();
    glTranslatef(16.0f, 46.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glColor3f(0.8f, 0.8f, 0.8f);
    glRectf(-9.3f, -5.1f, 9.3f, 5.1f);
    glPopMatrix();
    /* culling: the four corner orders, only CCW kept */
    glEnable(GL_CULL_FACE);
    glColor3f(0.3f, 1.0f, 0.3f);
    glRectf(34.25f, 34.25f, 45.75f, 45.75f); /* CCW */
    glRectf(61.75f, 34.25f, 50.25f, 45.75f); /* x swapped: CW */
    glRectf(34.25f, 61.75f, 45.75f, 50.25f); /* y swapped: CW */
    glRectf(61.75f, 61.75f, 50.25f, 50.25f); /* both swapped: CCW */
    glDisable(GL_CULL_FACE);
    sg_err(OUT, "rotated and culled rects");
    glBegin(GL_TRIANGLES);
    glRectf(0.0f, 0.0f, 64.0f, 64.0f);
    glEnd();
    sg_err(OUT, "glRectf inside glBegin/glEnd");
    sg_getf(OUT, "current colour after the rects (unchanged by glRect)", GL_CURRENT_COLOR, 4);
    sg_snapshot("rects", 64, 64);

    /* ---- edge flag state ---- */
    edge_flag("default");
    glEdgeFlag(GL_FALSE);
    edge_flag("after glEdgeFlag(GL_FALSE)");
    {
        GLboolean b = GL_TRUE;
        glEdgeFlagv(&b);
        edge_flag("after glEdgeFlagv({GL_TRUE})");
    }
    glEdgeFlag(GL_FALSE);
    glBegin(GL_POINTS);
    glEdgeFlag(GL_TRUE);
    glEnd();
    sg_err(OUT, "glEdgeFlag inside glBegin/glEnd");
    edge_flag("after glEdgeFlag(GL_TRUE) inside glBegin/glEnd");

    /* ---- edge flags in the three polygon modes ---- */
    ortho(96, 96);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glClear(GL_COLOR_BUFFER_BIT);
    edge_scene();
    sg_err(OUT, "edge flags in GL_LINE mode");
    edge_flag("after the scene");
    sg_snapshot("edgeflag_line", 96, 96);

    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(3.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    edge_scene();
    sg_err(OUT, "edge flags in GL_POINT mode");
    sg_snapshot("edgeflag_point", 96, 96);
    glPointSize(1.0f);

    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glClear(GL_COLOR_BUFFER_BIT);
    edge_scene();
    sg_err(OUT, "edge flags in GL_FILL mode");
    sg_snapshot("edgeflag_fill", 96, 96);

    /* glRect in GL_LINE mode: all four edges, whatever the current edge flag */
    ortho(32, 32);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glClear(GL_COLOR_BUFFER_BIT);
    glEdgeFlag(GL_FALSE);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRectf(3.6f, 4.4f, 27.4f, 26.6f);
    glEdgeFlag(GL_TRUE);
    glRectf(9.6f, 10.4f, 21.4f, 20.6f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    sg_err(OUT, "glRect in GL_LINE mode");
    sg_snapshot("rect_line", 32, 32);
    return 0;
}
