/* clip_user_planes: user clip planes (GL 1.5 §2.12). One, two and six planes specified under rotated and
 * translated modelviews (the plane is stored in eye coordinates: changing the modelview afterwards does not move
 * it), smooth-shaded triangles, quads, polygons, lines and points cut by them (the colours at the cut show the
 * interpolation), a perspective projection (planes moved to clip space by the inverse projection), unfilled
 * polygons (the edge along a user plane is drawn), display lists, glGetClipPlane's values, the errors, and
 * glPushAttrib(GL_TRANSFORM_BIT / GL_ENABLE_BIT) restoring planes and enables.
 * softgl-test: max-diff=0 coverage=0 */
#include "common.h"

#include <math.h>

#define W 64
#define H 64

static void print_plane(const char *label, GLenum p)
{
    GLdouble e[4];
    glGetClipPlane(p, e);
    sg_doubles("values", label, e, 4);
}

static void ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void tri(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex3f(-0.87f, -0.79f, 0.1f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex3f(0.91f, -0.53f, -0.2f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex3f(-0.07f, 0.89f, 0.3f);
    glEnd();
}

static void quads(void)
{
    glBegin(GL_QUADS);
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex2f(-0.93f, -0.91f);
    glColor3f(0.0f, 1.0f, 1.0f);
    glVertex2f(0.11f, -0.87f);
    glColor3f(1.0f, 0.0f, 1.0f);
    glVertex2f(0.07f, 0.13f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(-0.89f, 0.09f);
    glColor3f(0.2f, 0.4f, 1.0f);
    glVertex2f(0.15f, 0.17f);
    glColor3f(1.0f, 0.5f, 0.0f);
    glVertex2f(0.95f, 0.21f);
    glColor3f(0.0f, 1.0f, 0.3f);
    glVertex2f(0.91f, 0.93f);
    glColor3f(0.6f, 0.0f, 0.9f);
    glVertex2f(0.19f, 0.97f);
    glEnd();
}

static void lines(void)
{
    int i;
    glBegin(GL_LINES);
    for (i = 0; i < 12; i++) {
        float t = (float)i / 12.0f;
        glColor3f(1.0f, t, 0.0f);
        glVertex2f(-0.95f, -0.9f + 1.7f * t);
        glColor3f(0.0f, 1.0f - t, 1.0f);
        glVertex2f(0.93f, -0.7f + 1.3f * t * t);
    }
    glEnd();
}

static void lines_points(void)
{
    int i;
    lines();
    glBegin(GL_POINTS);
    for (i = 0; i < 100; i++) {
        float x = -0.97f + 0.0193f * (float)(i % 10) * 10.0f + 0.0071f * (float)i;
        float y = -0.95f + 0.19f * (float)(i / 10);
        glColor3f((float)(i % 7) / 6.0f, 1.0f, (float)(i % 3) / 2.0f);
        glVertex2f(x, y);
    }
    glEnd();
}

static void scene(const char *name)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glPushMatrix();
    glLoadIdentity();
    tri();
    glPopMatrix();
    sg_snapshot(name, W, H);
}

int main(int argc, char **argv)
{
    GLint n;
    GLdouble e[4];
    GLboolean b[2];
    GLuint list;
    int i;

    sg_init(argc, argv);
    sg_make_context(W, H);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    ortho();

    glGetIntegerv(GL_MAX_CLIP_PLANES, &n);
    sg_ints("values", "max_clip_planes", &n, 1);
    print_plane("default", GL_CLIP_PLANE3);

    /* One plane, identity modelview: x + 0.3 y - 0.1 >= 0. */
    e[0] = 1.0; e[1] = 0.3; e[2] = 0.0; e[3] = -0.1;
    glClipPlane(GL_CLIP_PLANE0, e);
    glEnable(GL_CLIP_PLANE0);
    print_plane("p0_identity", GL_CLIP_PLANE0);
    scene("one_plane");

    /* Specified under a rotation and a translation, then the modelview changes: the plane stays in eye space. */
    glLoadIdentity();
    glTranslatef(0.13f, -0.21f, 0.0f);
    glRotatef(37.0f, 0.0f, 0.0f, 1.0f);
    e[0] = 0.0; e[1] = 1.0; e[2] = 0.0; e[3] = 0.05;
    glClipPlane(GL_CLIP_PLANE0, e);
    print_plane("p0_rot_trans", GL_CLIP_PLANE0);
    glLoadIdentity();
    scene("one_plane_rotated");

    /* A general rotation about a slanted axis, with translation in z. */
    glLoadIdentity();
    glRotatef(-61.0f, 0.3f, 0.5f, 0.8f);
    glTranslatef(0.2f, 0.1f, -0.4f);
    e[0] = -0.7; e[1] = 0.4; e[2] = 0.2; e[3] = 0.15;
    glClipPlane(GL_CLIP_PLANE1, e);
    print_plane("p1_slanted", GL_CLIP_PLANE1);
    glEnable(GL_CLIP_PLANE1);
    glLoadIdentity();
    scene("two_planes");

    /* Quads, lines and points with the two planes. */
    glClear(GL_COLOR_BUFFER_BIT);
    quads();
    sg_snapshot("two_planes_quads", W, H);
    glClear(GL_COLOR_BUFFER_BIT);
    lines_points();
    sg_snapshot("two_planes_lines_points", W, H);

    /* Unfilled: the edges along the user planes are drawn. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    scene("two_planes_line_mode");
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* Six planes cutting a hexagon-ish window, under a scaled modelview (the general inverse). */
    glLoadIdentity();
    glScalef(1.3f, 0.8f, 1.0f);
    glTranslatef(0.05f, -0.02f, 0.0f);
    for (i = 0; i < 6; i++) {
        double a = (double)i * 1.0471975511965976 + 0.2;
        e[0] = -cos(a); e[1] = -sin(a); e[2] = 0.0; e[3] = 0.55;
        glClipPlane(GL_CLIP_PLANE0 + i, e);
        glEnable(GL_CLIP_PLANE0 + i);
    }
    for (i = 0; i < 6; i++) {
        char label[32];
        snprintf(label, sizeof label, "hex%d", i);
        print_plane(label, GL_CLIP_PLANE0 + i);
    }
    glLoadIdentity();
    scene("six_planes");
    glClear(GL_COLOR_BUFFER_BIT);
    quads();
    sg_snapshot("six_planes_quads", W, H);
    glClear(GL_COLOR_BUFFER_BIT);
    lines_points();
    sg_snapshot("six_planes_lines_points", W, H);

    /* Perspective: the planes move to clip space through the inverse projection. */
    for (i = 0; i < 6; i++)
        glDisable(GL_CLIP_PLANE0 + i);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 1.0, 0.5, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    e[0] = 1.0; e[1] = -0.5; e[2] = 0.25; e[3] = 0.6;
    glClipPlane(GL_CLIP_PLANE2, e);
    glEnable(GL_CLIP_PLANE2);
    glClear(GL_COLOR_BUFFER_BIT);
    glTranslatef(0.0f, 0.0f, -2.5f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glBegin(GL_POLYGON);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex3f(-1.0f, -1.0f, 0.5f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex3f(1.0f, -1.0f, -0.5f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex3f(1.1f, 1.0f, 0.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex3f(-0.9f, 1.1f, 0.2f);
    glEnd();
    sg_snapshot("perspective_polygon", W, H);
    /* Points under perspective: llvmpipe sets their colour up as c/w and multiplies it back by w per fragment. */
    glClear(GL_COLOR_BUFFER_BIT);
    lines_points();
    sg_snapshot("perspective_lines_points", W, H);
    glDisable(GL_CLIP_PLANE2);
    ortho();

    /* glGetClipPlane after modelviews of each kind Mesa's matrix module inverts its own way: rotation with a
     * uniform scale, rotation with a non-uniform scale, a rotation about z with a scale (2D), a general matrix. */
    {
        static const GLfloat general[16] = { 0.9f, 0.1f, -0.2f, 0.05f, 0.3f, 1.1f, 0.2f, -0.1f,
                                             0.1f, -0.3f, 0.8f, 0.02f, 0.2f, 0.1f, -0.3f, 1.2f };
        e[0] = 0.3; e[1] = -0.8; e[2] = 0.5; e[3] = 0.25;
        for (i = 0; i < 4; i++) {
            char label[32];
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            if (i == 0) {
                glRotatef(33.0f, 0.2f, 0.9f, 0.4f);
                glScalef(1.7f, 1.7f, 1.7f);
                glTranslatef(0.1f, 0.2f, 0.3f);
            } else if (i == 1) {
                glTranslatef(0.3f, -0.1f, 0.2f);
                glRotatef(-48.0f, 0.7f, 0.1f, 0.5f);
                glScalef(1.4f, 0.6f, 2.2f);
            } else if (i == 2) {
                glRotatef(21.0f, 0.0f, 0.0f, 1.0f);
                glScalef(1.2f, 0.7f, 1.0f);
                glTranslatef(0.2f, 0.1f, 0.0f);
            } else {
                glLoadMatrixf(general);
            }
            glClipPlane((GL_CLIP_PLANE0 + 7), e);
            snprintf(label, sizeof label, "inverse_kind%d", i);
            print_plane(label, (GL_CLIP_PLANE0 + 7));
        }
        glEnable((GL_CLIP_PLANE0 + 7));
        glLoadIdentity();
        scene("general_modelview_plane");
        glDisable((GL_CLIP_PLANE0 + 7));
    }

    /* Errors. */
    glGetError();
    glClipPlane(GL_CLIP_PLANE0 + n, e);
    sg_err("values", "clip_plane_past_max");
    glGetClipPlane(GL_CLIP_PLANE0 + n, e);
    sg_err("values", "get_clip_plane_past_max");
    glClipPlane(0x1234, e);
    sg_err("values", "clip_plane_bad_enum");
    glBegin(GL_TRIANGLES);
    glClipPlane(GL_CLIP_PLANE0, e);
    glEnd();
    sg_err("values", "clip_plane_in_begin_end");
    glEnable(GL_CLIP_PLANE0 + n);
    sg_err("values", "enable_past_max");
    glIsEnabled(GL_CLIP_PLANE0 + 7);
    sg_err("values", "is_enabled_7");

    /* Push/pop: GL_TRANSFORM_BIT saves the planes and their enables, GL_ENABLE_BIT the enables. */
    e[0] = 1.0; e[1] = 0.0; e[2] = 0.0; e[3] = 0.0;
    glClipPlane(GL_CLIP_PLANE4, e);
    glEnable(GL_CLIP_PLANE4);
    glPushAttrib(GL_TRANSFORM_BIT);
    e[0] = -1.0; e[3] = 0.25;
    glClipPlane(GL_CLIP_PLANE4, e);
    glDisable(GL_CLIP_PLANE4);
    glEnable(GL_CLIP_PLANE5);
    print_plane("pushed_changed", GL_CLIP_PLANE4);
    glPopAttrib();
    print_plane("popped", GL_CLIP_PLANE4);
    b[0] = glIsEnabled(GL_CLIP_PLANE4);
    b[1] = glIsEnabled(GL_CLIP_PLANE5);
    sg_text("values", "after_transform_pop: %d %d\n", b[0], b[1]);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_CLIP_PLANE4);
    glClipPlane(GL_CLIP_PLANE4, e);
    glPopAttrib();
    print_plane("enable_pop_keeps_plane", GL_CLIP_PLANE4);
    b[0] = glIsEnabled(GL_CLIP_PLANE4);
    sg_text("values", "after_enable_pop: %d\n", b[0]);
    scene("after_pop");

    /* A big triangle crossing the view volume and a user plane together, and the same under two-sided lighting
     * (more attributes through the clipper). */
    glDisable(GL_CLIP_PLANE0 + 6);
    e[0] = -0.6; e[1] = 1.0; e[2] = 0.3; e[3] = 0.2;
    glClipPlane(GL_CLIP_PLANE3, e);
    glEnable(GL_CLIP_PLANE3);
    for (i = 0; i < 2; i++) {
        glClear(GL_COLOR_BUFFER_BIT);
        if (i == 1) {
            GLfloat back[4] = { 0.9f, 0.3f, 0.1f, 1.0f };
            glEnable(GL_LIGHTING);
            glEnable(GL_LIGHT0);
            glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
            glMaterialfv(GL_BACK, GL_DIFFUSE, back);
            glEnable(GL_COLOR_MATERIAL);
        }
        glBegin(GL_TRIANGLES);
        glColor3f(1.0f, 0.2f, 0.0f);
        glNormal3f(0.0f, 0.0f, 1.0f);
        glVertex3f(-2.7f, -1.9f, 0.4f);
        glColor3f(0.0f, 0.8f, 0.3f);
        glNormal3f(0.3f, 0.0f, 0.9f);
        glVertex3f(0.3f, 2.9f, -0.3f);
        glColor3f(0.1f, 0.2f, 1.0f);
        glNormal3f(0.0f, 0.4f, 0.8f);
        glVertex3f(2.3f, -1.3f, 0.1f);
        glEnd();
        sg_snapshot(i == 0 ? "view_volume_and_plane" : "view_volume_and_plane_two_side", W, H);
    }
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_CLIP_PLANE3);
    glGetBooleanv(GL_CLIP_PLANE3, b);
    sg_text("values", "get_boolean_clip_plane3: %d\n", b[0]);

    /* A plane past the last compiles into a list without error and raises GL_INVALID_ENUM when the list runs. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glClipPlane(GL_CLIP_PLANE0 + n, e);
    glEndList();
    sg_err("values", "list_compile_past_max");
    glCallList(list);
    sg_err("values", "list_run_past_max");

    /* A display list records glClipPlane (under the modelview current when the list runs). */
    glDisable(GL_CLIP_PLANE4);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    e[0] = 0.5; e[1] = 1.0; e[2] = 0.0; e[3] = 0.1;
    glClipPlane((GL_CLIP_PLANE0 + 6), e);
    glEnable((GL_CLIP_PLANE0 + 6));
    glEndList();
    print_plane("before_list", (GL_CLIP_PLANE0 + 6));
    glLoadIdentity();
    glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
    glCallList(list);
    print_plane("after_list", (GL_CLIP_PLANE0 + 6));
    scene("list_plane");
    return 0;
}
