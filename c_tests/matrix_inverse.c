/* matrix_inverse: Mesa's inverse of the modelview, read back exactly. For 1600 modelviews built by random
 * sequences of glRotatef (random and coordinate axes, zero angles, axes too short to normalise), glTranslatef,
 * glScalef (uniform and not, zero factors), glOrtho, glFrustum, glLoadMatrixf (general, affine,
 * rotation-like, perspective-like and 2D matrices, some singular) and glMultMatrixf, with glLoadIdentity,
 * glPushMatrix/glPopMatrix, drawing, an empty glBegin/glEnd, glDrawArrays of no vertex, glReadPixels and
 * glLightfv(GL_SPOT_DIRECTION) (which analyse the matrix in Mesa) between them, the program prints, as
 * exact hex floats, glGetTexGenfv(GL_EYE_PLANE) and glGetClipPlane after setting a plane: both are the plane
 * times Mesa's inverse, which Mesa computes by a method chosen from the matrix's type (m_matrix.c). Then lit,
 * smooth spheres (normals through the inverse's transpose) under modelviews of each type: accumulated and loaded
 * rotations, uniform and non-uniform scales, shear, a glOrtho on the modelview, 2D, and a general matrix with a
 * small perspective row, with GL_NORMALIZE and GL_RESCALE_NORMAL. First, the inverse's stale last row: Mesa's
 * affine inversions leave it as the previous (general) inversion wrote it; last, a quad clipped by a user plane
 * whose clip-space plane shows when the projection was analysed (glEnable(GL_CLIP_PLANE0) does it).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define CASES 1600
#define TILE 40
#define COLS 4
#define ROWS 3
#define OUT "planes"

static unsigned rng = 12345u;

static unsigned next(void)
{
    rng = rng * 1103515245u + 12345u;
    return (rng >> 8) & 0xffffffu;
}

/* A float in [lo, hi) on a grid of 2^-12, so that the values are exact in every form. */
static float uniform(float lo, float hi)
{
    return lo + (hi - lo) * (float)(next() & 4095) / 4096.0f;
}

static void random_matrix(GLfloat m[16], int kind)
{
    int i;
    for (i = 0; i < 16; i++)
        m[i] = uniform(-2.0f, 2.0f);
    switch (kind) {
    case 0: /* general */
        break;
    case 1: /* affine */
        m[3] = m[7] = m[11] = 0.0f;
        m[15] = 1.0f;
        break;
    case 2: /* a rotation-like orthonormal frame from a glRotate'd matrix, plus a translation */
        glPushMatrix();
        glLoadIdentity();
        glRotatef(uniform(-180.0f, 180.0f), uniform(-1.0f, 1.0f), uniform(-1.0f, 1.0f), uniform(-1.0f, 1.0f));
        glGetFloatv(GL_MODELVIEW_MATRIX, m);
        glPopMatrix();
        m[12] = uniform(-3.0f, 3.0f);
        break;
    case 3: /* perspective-like */
        m[1] = m[2] = m[3] = m[4] = m[6] = m[7] = m[12] = m[13] = m[15] = 0.0f;
        m[11] = -1.0f;
        break;
    case 4: /* 2D */
        m[2] = m[3] = m[6] = m[7] = m[8] = m[9] = m[11] = m[14] = 0.0f;
        m[10] = m[15] = 1.0f;
        break;
    case 5: /* scale and translation only */
        m[1] = m[2] = m[3] = m[4] = m[6] = m[7] = m[8] = m[9] = m[11] = 0.0f;
        m[15] = 1.0f;
        if (next() % 4 == 0)
            m[10] = 1.0f, m[14] = 0.0f;
        break;
    default: /* singular: a zero column */
        m[4 * (next() % 3)] = m[4 * (next() % 3) + 1] = m[4 * (next() % 3) + 2] = 0.0f;
        for (i = 0; i < 4; i++)
            m[4 * (int)(next() % 3) + i] = 0.0f;
        break;
    }
}

/* A point that writes nothing: it only makes Mesa validate its state (and so analyse the matrices). */
static void point(void)
{
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glBegin(GL_POINTS);
    glVertex3f(0.0f, 0.0f, 0.0f);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
}

/* One random matrix command on the modelview. */
static void command(void)
{
    GLfloat m[16];
    float a;
    switch (next() % 14) {
    case 0:
    case 1:
        glRotatef(uniform(-360.0f, 360.0f), uniform(-1.0f, 1.0f), uniform(-1.0f, 1.0f), uniform(-1.0f, 1.0f));
        break;
    case 2: {
        float axis[3] = {0.0f, 0.0f, 0.0f};
        axis[next() % 3] = (next() % 2) ? 1.0f : -2.0f;
        glRotatef(uniform(-360.0f, 360.0f), axis[0], axis[1], axis[2]);
        break;
    }
    case 3:
        /* A zero angle or an axis too short to normalise: Mesa leaves the matrix and its flags alone. */
        if (next() % 2)
            glRotatef(0.0f, 1.0f, 0.0f, 0.0f);
        else
            glRotatef(30.0f, 1e-5f, 2e-5f, 0.0f);
        break;
    case 4:
    case 5:
        glTranslatef(uniform(-4.0f, 4.0f), uniform(-4.0f, 4.0f), uniform(-4.0f, 4.0f));
        break;
    case 6:
        a = uniform(0.25f, 3.0f);
        if (next() % 2)
            glScalef(a, a, a);
        else
            glScalef(a, uniform(-3.0f, 3.0f), uniform(0.25f, 3.0f));
        break;
    case 7:
        glOrtho(uniform(-3.0f, -1.0f), uniform(1.0f, 3.0f), uniform(-3.0f, -1.0f), uniform(1.0f, 3.0f),
                uniform(-3.0f, -1.0f), uniform(1.0f, 5.0f));
        break;
    case 8:
        glFrustum(uniform(-2.0f, -0.5f), uniform(0.5f, 2.0f), uniform(-2.0f, -0.5f), uniform(0.5f, 2.0f),
                  uniform(0.5f, 1.5f), uniform(2.0f, 20.0f));
        break;
    case 9:
        random_matrix(m, (int)(next() % 7));
        glLoadMatrixf(m);
        break;
    case 10:
        random_matrix(m, (int)(next() % 6));
        glMultMatrixf(m);
        break;
    case 11:
        glLoadIdentity();
        break;
    case 12: {
        /* Commands that validate Mesa's state, which analyses the matrix. */
        static const GLfloat dir[4] = {0.0f, 0.0f, -1.0f, 0.0f};
        GLubyte px[4];
        switch (next() % 5) {
        case 0:
            point();
            break;
        case 1:
            glBegin(GL_TRIANGLES);
            glEnd();
            break;
        case 2:
            glDrawArrays(GL_POINTS, 0, 0);
            break;
        case 3:
            glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
            break;
        default:
            glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, dir);
            break;
        }
        break;
    }
    default:
        /* Pushing analyses it too. */
        glPushMatrix();
        command();
        glPopMatrix();
        break;
    }
}

/* Tile k's modelview (recipe k), the sphere fitting in [-1.5, 1.5]^2. */
static void recipe(int k)
{
    GLfloat m[16];
    int i;
    glLoadIdentity();
    switch (k) {
    case 0:
        glRotatef(37.0f, 1.0f, 2.0f, 3.0f);
        break;
    case 1: /* rotations accumulated: flags say rotation, the values drift */
    case 2: /* the same matrix loaded: analysed from its values */
        for (i = 0; i < 23; i++)
            glRotatef(13.0f * (float)i + 7.0f, (float)(i % 3), 1.0f, (float)(i % 5) - 2.0f);
        if (k == 2) {
            glGetFloatv(GL_MODELVIEW_MATRIX, m);
            glLoadIdentity();
            glLoadMatrixf(m);
        }
        break;
    case 3:
        glRotatef(-50.0f, 0.3f, 1.0f, 0.2f);
        glScalef(1.0f, 0.5f, 1.4f);
        break;
    case 4: {
        static const GLfloat shear[16] = {1, 0, 0, 0, 0.5f, 1, 0.25f, 0, 0, 0.3f, 1, 0, 0.1f, 0, 0, 1};
        glRotatef(20.0f, 1.0f, 1.0f, 0.0f);
        glMultMatrixf(shear);
        glScalef(0.8f, 0.8f, 0.8f);
        break;
    }
    case 5: /* a uniform scale (transposed and scaled inverse), rescaled normals */
    case 6: /* the same, normalized */
        glScalef(0.7f, 0.7f, 0.7f);
        glRotatef(75.0f, 1.0f, -1.0f, 0.5f);
        glScalef(1.5f, 1.5f, 1.5f);
        break;
    case 7:
        glOrtho(-1.2, 1.1, -0.9, 1.3, -2.0, 3.0);
        glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
        break;
    case 8: /* 2D */
        glTranslatef(0.1f, -0.2f, 0.0f);
        glRotatef(33.0f, 0.0f, 0.0f, 1.0f);
        glScalef(1.2f, 0.7f, 1.0f);
        break;
    case 9: /* a general matrix */
        for (i = 0; i < 16; i++)
            m[i] = (i % 5 == 0) ? 0.9f : 0.1f * (float)((i * 7) % 5 - 2);
        m[3] = 0.02f, m[7] = -0.03f, m[11] = 0.01f, m[15] = 1.0f;
        glLoadMatrixf(m);
        break;
    case 10: /* no rotation, pushed (analysed) in between */
        glScalef(1.3f, 0.6f, 0.9f);
        glPushMatrix();
        glTranslatef(0.1f, 0.2f, 0.3f);
        glPopMatrix();
        glTranslatef(-0.1f, 0.0f, 0.2f);
        break;
    default: /* a rotation loaded after a draw analysed the previous matrix */
        glRotatef(200.0f, 1.0f, 1.0f, 1.0f);
        glGetFloatv(GL_MODELVIEW_MATRIX, m);
        glScalef(2.0f, 1.0f, 1.0f);
        point();
        glLoadMatrixf(m);
        glRotatef(-30.0f, 1.0f, 0.0f, 0.0f);
        break;
    }
}

/* A quad clipped by a user plane under a projection loaded after a perspective one: Mesa moves an enabled
 * plane to clip space by the projection's inverse, analysing the projection when the plane is enabled (or set)
 * and at a draw; an affine inverse keeps the last row of the perspective one only if that one was computed,
 * which moves the clipping edge. Left: enabled before the projection changes; right: after. */
static void clip_scene(void)
{
    static const GLfloat persp[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0.05f, 0.025f, -1.2f, -1, 0, 0, -2, 0};
    static const GLfloat identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    static const GLdouble eq[4] = {1.0, 0.3, 0.0, 0.2};
    int side;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (side = 0; side < 2; side++) {
        glViewport(side * TILE * COLS / 2, 0, TILE * COLS / 2, TILE * ROWS);
        glDisable(GL_CLIP_PLANE0);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glLoadMatrixf(persp);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glClipPlane(GL_CLIP_PLANE0, eq);
        if (side == 0)
            glEnable(GL_CLIP_PLANE0);
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixf(identity); /* unlike glLoadIdentity, this leaves the inverse alone */
        glRotatef(10.0f, 0.0f, 0.0f, 1.0f);
        glScalef(0.9f, 0.9f, 0.9f);
        glMatrixMode(GL_MODELVIEW);
        if (side == 1)
            glEnable(GL_CLIP_PLANE0);
        glColor3f(0.9f, 0.6f, 0.2f);
        glBegin(GL_QUADS);
        glVertex2f(-1.0f, -1.0f);
        glVertex2f(1.0f, -1.0f);
        glVertex2f(1.0f, 1.0f);
        glVertex2f(-1.0f, 1.0f);
        glEnd();
    }
    glDisable(GL_CLIP_PLANE0);
}

/* The lit spheres, one per recipe, each in its own cleared tile. */
static void lit_scene(GLUquadric *q)
{
    int k;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.5, 1.5, -1.5, 1.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_SCISSOR_TEST);
    for (k = 0; k < COLS * ROWS; k++) {
        int x = (k % COLS) * TILE, y = (k / COLS) * TILE;
        glViewport(x, y, TILE, TILE);
        glScissor(x, y, TILE, TILE);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        recipe(k);
        if (k == 5)
            glEnable(GL_RESCALE_NORMAL);
        if (k == 6 || k == 3 || k == 9)
            glEnable(GL_NORMALIZE);
        glEnable(GL_LIGHTING);
        gluSphere(q, 1.0, 16, 12);
        glDisable(GL_LIGHTING);
        glDisable(GL_NORMALIZE);
        glDisable(GL_RESCALE_NORMAL);
    }
    glDisable(GL_SCISSOR_TEST);
}

int main(int argc, char **argv)
{
    static const GLfloat lpos[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    static const GLfloat spec[4] = {0.7f, 0.7f, 0.7f, 1.0f};
    GLUquadric *q = gluNewQuadric();
    int c, k;
    sg_context ctx;
    sg_init(argc, argv);
    ctx = sg_make_context(TILE * COLS, TILE * ROWS);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_POSITION, lpos);
    glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
    glEnable(GL_LIGHT0);
    glPointSize(1.0f);
    {
        /* Mesa's affine inversions write only the inverse's top three rows: after a perspective-like matrix's
         * inverse, an affine one keeps its last row, which the eye plane (0, 0, 0, 1) reads back. */
        static const GLfloat persp[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0.5f, 0.25f, -1.2f, -1, 0, 0, -2, 0};
        static const GLfloat affine[16] = {2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1};
        static const GLfloat w[4] = {0, 0, 0, 1};
        GLfloat e[4];
        glLoadMatrixf(persp);
        glTexGenfv(GL_S, GL_EYE_PLANE, w);
        glLoadMatrixf(affine);
        glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
        glTexGenfv(GL_S, GL_EYE_PLANE, w);
        glGetTexGenfv(GL_S, GL_EYE_PLANE, e);
        sg_text(OUT, "stale last row %a %a %a %a\n", (double)e[0], (double)e[1], (double)e[2], (double)e[3]);
        glLoadIdentity();
    }
    for (c = 0; c < CASES; c++) {
        GLfloat plane[4], eye[4];
        GLdouble clip[4], planed[4];
        int n = 1 + (int)(next() % 5);
        if (next() % 3 == 0)
            glLoadIdentity();
        for (k = 0; k < n; k++)
            command();
        for (k = 0; k < 4; k++) {
            plane[k] = uniform(-2.0f, 2.0f);
            planed[k] = (GLdouble)uniform(-2.0f, 2.0f);
        }
        glTexGenfv(GL_S, GL_EYE_PLANE, plane);
        glGetTexGenfv(GL_S, GL_EYE_PLANE, eye);
        glClipPlane(GL_CLIP_PLANE0, planed);
        glGetClipPlane(GL_CLIP_PLANE0, clip);
        sg_text(OUT, "%d eye %a %a %a %a clip %a %a %a %a\n", c, (double)eye[0], (double)eye[1], (double)eye[2],
                (double)eye[3], clip[0], clip[1], clip[2], clip[3]);
    }
    lit_scene(q);
    sg_snapshot("lit", TILE * COLS, TILE * ROWS);
    clip_scene();
    sg_snapshot("clip", TILE * COLS, TILE * ROWS);
    sg_err(OUT, "errors");
    gluDeleteQuadric(q);
    sg_destroy_context(&ctx);
    return 0;
}
