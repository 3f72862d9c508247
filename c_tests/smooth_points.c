/* smooth_points: GL_POINT_SMOOTH as Mesa 22.3's llvmpipe draws it (gallium's draw module turns each point into a
 * square of two triangles, radius half the size (1 up to size 2), whose fragment shader discards fragments outside
 * the unit circle and scales the others' alpha: with blending off the coverage shows in the alpha written). Sizes
 * from 0.5 to 40 at fractional positions, alpha 1, 0.5 and 0; smooth colours under perspective (llvmpipe's c/w
 * round trip); flat shading; depth (discarded fragments write no depth: a quad drawn behind shows through the
 * corners); the scissor and the framebuffer's edge; GL_POINT polygon mode; lighting with a separate specular
 * colour; glPointSize clamped by GL_POINT_SIZE_MIN/MAX; polygon offset with smooth points on (the draw module then
 * offsets filled triangles per vertex and splits quads v1-v3); GL_POINT_SMOOTH with glIsEnabled, glGet,
 * GL_POINT_BIT and GL_ENABLE_BIT push/pop, GL_POINT_SMOOTH_HINT (no effect).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 128
#define H 64

static const GLfloat sizes[9] = {0.5f, 1.0f, 2.0f, 2.5f, 3.0f, 4.7f, 7.0f, 12.0f, 17.5f};

static void ortho(void)
{
    sg_ortho_pixels(W, H);
}

/* One point of each size, along a row at height y, with alpha a. */
static void row(GLfloat y, GLfloat a)
{
    int i;
    GLfloat x = 3.3f;
    for (i = 0; i < 9; i++) {
        glPointSize(sizes[i]);
        glBegin(GL_POINTS);
        glColor4f(1.0f - (GLfloat)i / 9.0f, 0.3f + (GLfloat)i / 14.0f, 0.8f, a);
        glVertex2f(x, y + 0.13f * (GLfloat)i);
        glEnd();
        x += sizes[i] * 0.5f + 4.1f + (i == 8 ? 0.0f : sizes[i + 1] * 0.5f);
    }
}

static void state(const char *label)
{
    char l[128];
    snprintf(l, sizeof l, "%s enabled", label);
    sg_text("state", "%s: %d\n", l, (int)glIsEnabled(GL_POINT_SMOOTH));
    snprintf(l, sizeof l, "%s get", label);
    sg_geti("state", l, GL_POINT_SMOOTH, 1);
    snprintf(l, sizeof l, "%s hint", label);
    sg_geti("state", l, GL_POINT_SMOOTH_HINT, 1);
}

int main(int argc, char **argv)
{
    static const GLfloat lpos[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    static const GLfloat white[4] = {1, 1, 1, 1};
    static const GLfloat diffuse[4] = {0.6f, 0.3f, 0.2f, 0.55f};
    int i;
    sg_init(argc, argv);
    sg_make_context(W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    ortho();

    state("initial");
    glEnable(GL_POINT_SMOOTH);
    state("enabled");
    glClear(GL_COLOR_BUFFER_BIT);
    row(6.5f, 1.0f);
    row(27.25f, 0.5f);
    row(50.0f, 0.0f);
    glPointSize(40.0f);
    glBegin(GL_POINTS);
    glColor4f(0.5f, 1.0f, 0.5f, 0.35f);
    glVertex2f(108.3f, 40.6f);
    glEnd();
    sg_snapshot("sizes", W, H);

    /* The hint changes nothing. */
    glHint(GL_POINT_SMOOTH_HINT, GL_NICEST);
    state("nicest");
    glClear(GL_COLOR_BUFFER_BIT);
    row(20.6f, 0.8f);
    sg_snapshot("nicest", W, H);
    glHint(GL_POINT_SMOOTH_HINT, GL_DONT_CARE);

    /* Flat shading, the scissor box and points over the framebuffer's edges. */
    glShadeModel(GL_FLAT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 5, 70, 50);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_SCISSOR_TEST);
    row(30.4f, 0.9f);
    glDisable(GL_SCISSOR_TEST);
    glPointSize(11.0f);
    glBegin(GL_POINTS);
    glColor4f(1, 1, 0, 0.7f);
    glVertex2f(1.2f, 1.7f);
    glVertex2f(126.6f, 62.9f);
    glVertex2f(-2.0f, 40.0f);
    glEnd();
    sg_snapshot("flat_scissor_edges", W, H);
    glShadeModel(GL_SMOOTH);

    /* Clamped by GL_POINT_SIZE_MIN and MAX. */
    {
        typedef void (*pf_f)(GLenum, GLfloat);
        pf_f f = (pf_f)OSMesaGetProcAddress("glPointParameterf");
        if (!f)
            sg_fail("glPointParameterf");
        glClear(GL_COLOR_BUFFER_BIT);
        f(0x8126 /* GL_POINT_SIZE_MIN */, 5.0f);
        row(12.0f, 1.0f);
        f(0x8126, 0.0f);
        f(0x8127 /* GL_POINT_SIZE_MAX */, 6.0f);
        row(40.0f, 1.0f);
        f(0x8127, 255.0f);
        sg_snapshot("clamped", W, H);
    }

    /* Perspective, depth: points in front of a quad drawn afterwards behind them. */
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (double)W / H, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(35.0f, 1.0f, 0.2f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (i = 0; i < 8; i++) {
        glPointSize(3.0f + 3.3f * (GLfloat)i);
        glBegin(GL_POINTS);
        glColor4f((GLfloat)i / 7.0f, 0.4f, 1.0f - (GLfloat)i / 7.0f, 0.3f + 0.1f * (GLfloat)i);
        glVertex3f(-2.2f + 0.62f * (GLfloat)i, 0.3f * (GLfloat)(i % 3) - 0.3f, 1.5f - 0.45f * (GLfloat)i);
        glEnd();
    }
    glDisable(GL_POINT_SMOOTH);
    glBegin(GL_QUADS);
    glColor4f(0.2f, 0.9f, 0.3f, 1.0f);
    glVertex3f(-3.0f, -2.0f, -1.5f);
    glVertex3f(3.0f, -2.0f, -1.5f);
    glVertex3f(3.0f, 2.0f, -1.5f);
    glVertex3f(-3.0f, 2.0f, -1.5f);
    glEnd();
    glEnable(GL_POINT_SMOOTH);
    sg_snapshot("perspective_depth", W, H);

    /* GL_POINT polygon mode, lit with a separate specular colour (alpha from the diffuse material). */
    glLightfv(GL_LIGHT0, GL_POSITION, lpos);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(9.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 8; i++) {
        glNormal3f(0.1f * (GLfloat)i - 0.3f, 0.2f, 1.0f);
        glVertex3f(-2.0f + 0.55f * (GLfloat)i, (i & 1) ? 0.8f : -0.6f, 0.2f * (GLfloat)(i % 3));
    }
    glEnd();
    sg_snapshot("polygon_mode_lit", W, H);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_LIGHTING);

    /* Polygon offset: with smooth points on, the draw module offsets filled triangles per vertex. A quad drawn
     * with offset over an equal one without. */
    glDepthFunc(GL_LEQUAL);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (i = 0; i < 2; i++) {
        if (i == 1) {
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(-3.0f, -40.0f);
        }
        glBegin(GL_QUADS);
        glColor4f((GLfloat)i, 0.5f, 1.0f - (GLfloat)i, 1.0f);
        glVertex3f(-1.8f, -1.1f, -0.6f);
        glColor4f(0.9f, (GLfloat)i, 0.2f, 1.0f);
        glVertex3f(1.6f, -1.3f, 0.7f);
        glColor4f(0.1f, 0.2f, (GLfloat)i, 1.0f);
        glVertex3f(1.9f, 1.2f, -0.4f);
        glColor4f(0.5f, 0.5f, 0.5f, 1.0f);
        glVertex3f(-1.5f, 1.0f, 0.9f);
        glEnd();
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPointSize(6.0f);
    glBegin(GL_POINTS);
    glColor4f(1, 1, 1, 0.6f);
    glVertex3f(0.0f, 0.0f, 1.6f);
    glEnd();
    sg_snapshot("offset", W, H);
    glDisable(GL_DEPTH_TEST);

    /* GL_POINT_BIT and GL_ENABLE_BIT save the flag. */
    ortho();
    glPushAttrib(GL_POINT_BIT);
    glDisable(GL_POINT_SMOOTH);
    state("pushed point bit, disabled");
    glPopAttrib();
    state("popped point bit");
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_POINT_SMOOTH);
    glPopAttrib();
    state("popped enable bit");
    glPushAttrib(GL_HINT_BIT);
    glHint(GL_POINT_SMOOTH_HINT, GL_FASTEST);
    state("hint fastest");
    glPopAttrib();
    state("popped hint bit");
    glClear(GL_COLOR_BUFFER_BIT);
    row(30.0f, 1.0f);
    glDisable(GL_POINT_SMOOTH);
    row(10.0f, 1.0f);
    state("disabled");
    sg_snapshot("after_pop", W, H);
    return 0;
}
