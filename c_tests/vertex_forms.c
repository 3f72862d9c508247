/* vertex_forms: every glVertex{2,3,4}{s,i,f,d}[v] form draws one triangle in its own cell (the 4-component forms
 * use w = 2 with doubled coordinates, so the result is the same place); every glColor{3,4}{b,s,i,f,d,ub,us,ui}[v]
 * form sets the colour of one flat quad and GL_CURRENT_COLOR is printed after it; every glNormal3{b,s,i,f,d}[v]
 * form is printed through GL_CURRENT_NORMAL.
 * softgl-test: max-diff=1 coverage=0 */
#include <limits.h>

#include "common.h"

#define OUT "attribs"

static int cell;

/* Moves the modelview to the next 20x20 cell of a 6-column grid (integer vertex coordinates then land at non-integer,
 * non-half-integer window positions). */
static void next_cell(void)
{
    glLoadIdentity();
    glTranslatef(20.0f * (GLfloat)(cell % 6) + 0.137f, 20.0f * (GLfloat)(cell / 6) + 0.291f, 0.0f);
    glScalef(1.013f, 0.987f, 1.0f);
    glColor3f(0.2f + 0.03f * (GLfloat)cell, 1.0f - 0.035f * (GLfloat)cell, 0.5f);
    cell++;
}

static void colour(const char *label)
{
    char l[64];
    snprintf(l, sizeof l, "%s: GL_CURRENT_COLOR", label);
    sg_getf(OUT, l, GL_CURRENT_COLOR, 4);
}

static void normal(const char *label)
{
    char l[64];
    snprintf(l, sizeof l, "%s: GL_CURRENT_NORMAL", label);
    sg_getf(OUT, l, GL_CURRENT_NORMAL, 3);
}

/* a flat 8x8 quad in cell k of an 8-column grid, in the current colour */
static void swatch(int k)
{
    GLfloat x = 8.0f * (GLfloat)(k % 8) + 0.23f, y = 8.0f * (GLfloat)(k / 8) + 0.31f;
    glBegin(GL_QUADS);
    glVertex2f(x, y);
    glVertex2f(x + 7.0f, y);
    glVertex2f(x + 7.0f, y + 7.0f);
    glVertex2f(x, y + 7.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLshort s2[3][2] = {{2, 2}, {17, 4}, {6, 17}};
    static const GLint i2[3][2] = {{2, 2}, {17, 4}, {6, 17}};
    static const GLfloat f2[3][2] = {{2, 2}, {17, 4}, {6, 17}};
    static const GLdouble d2[3][2] = {{2, 2}, {17, 4}, {6, 17}};
    static const GLshort s3[3][3] = {{2, 2, 0}, {17, 4, 0}, {6, 17, 0}};
    static const GLint i3[3][3] = {{2, 2, 0}, {17, 4, 0}, {6, 17, 0}};
    static const GLfloat f3[3][3] = {{2, 2, 0}, {17, 4, 0}, {6, 17, 0}};
    static const GLdouble d3[3][3] = {{2, 2, 0}, {17, 4, 0}, {6, 17, 0}};
    static const GLshort s4[3][4] = {{4, 4, 0, 2}, {34, 8, 0, 2}, {12, 34, 0, 2}};
    static const GLint i4[3][4] = {{4, 4, 0, 2}, {34, 8, 0, 2}, {12, 34, 0, 2}};
    static const GLfloat f4[3][4] = {{4, 4, 0, 2}, {34, 8, 0, 2}, {12, 34, 0, 2}};
    static const GLdouble d4[3][4] = {{4, 4, 0, 2}, {34, 8, 0, 2}, {12, 34, 0, 2}};
    int k;

    static const GLbyte cb[4] = {127, -128, 64, 0};
    static const GLshort cs[4] = {32767, -32768, 16384, 1000};
    static const GLint ci[4] = {INT_MAX, INT_MIN, 1 << 30, 12345};
    static const GLfloat cf[4] = {0.25f, 1.5f, -0.5f, 0.75f};
    static const GLdouble cd[4] = {0.1, 0.2, 0.3, 0.4};
    static const GLubyte cub[4] = {255, 0, 128, 51};
    static const GLushort cus[4] = {65535, 0, 32768, 13107};
    static const GLuint cui[4] = {UINT_MAX, 0, 1u << 31, 123456789u};

    static const GLbyte nb[3] = {127, -128, 0};
    static const GLshort ns[3] = {32767, -32768, 100};
    static const GLint ni[3] = {INT_MAX, INT_MIN, 0};
    static const GLfloat nf[3] = {0.6f, -0.8f, 2.5f};
    static const GLdouble nd[3] = {0.1, 0.2, -0.3};

    sg_init(argc, argv);
    sg_make_context(120, 80);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 120, 0, 80, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* ---- vertex forms ---- */
#define TRI(call3)                                                                                                    \
    do {                                                                                                              \
        next_cell();                                                                                                  \
        glBegin(GL_TRIANGLES);                                                                                        \
        for (k = 0; k < 3; k++) {                                                                                     \
            glColor3f(k == 0 ? 1.0f : 0.2f, k == 1 ? 1.0f : 0.2f, k == 2 ? 1.0f : 0.2f + 0.02f * (GLfloat)cell);       \
            call3;                                                                                                    \
        }                                                                                                             \
        glEnd();                                                                                                      \
    } while (0)
    TRI(glVertex2s(s2[k][0], s2[k][1]));
    TRI(glVertex2sv(s2[k]));
    TRI(glVertex2i(i2[k][0], i2[k][1]));
    TRI(glVertex2iv(i2[k]));
    TRI(glVertex2f(f2[k][0], f2[k][1]));
    TRI(glVertex2fv(f2[k]));
    TRI(glVertex2d(d2[k][0], d2[k][1]));
    TRI(glVertex2dv(d2[k]));
    TRI(glVertex3s(s3[k][0], s3[k][1], s3[k][2]));
    TRI(glVertex3sv(s3[k]));
    TRI(glVertex3i(i3[k][0], i3[k][1], i3[k][2]));
    TRI(glVertex3iv(i3[k]));
    TRI(glVertex3f(f3[k][0], f3[k][1], f3[k][2]));
    TRI(glVertex3fv(f3[k]));
    TRI(glVertex3d(d3[k][0], d3[k][1], d3[k][2]));
    TRI(glVertex3dv(d3[k]));
    TRI(glVertex4s(s4[k][0], s4[k][1], s4[k][2], s4[k][3]));
    TRI(glVertex4sv(s4[k]));
    TRI(glVertex4i(i4[k][0], i4[k][1], i4[k][2], i4[k][3]));
    TRI(glVertex4iv(i4[k]));
    TRI(glVertex4f(f4[k][0], f4[k][1], f4[k][2], f4[k][3]));
    TRI(glVertex4fv(f4[k]));
    TRI(glVertex4d(d4[k][0], d4[k][1], d4[k][2], d4[k][3]));
    TRI(glVertex4dv(d4[k]));
    sg_snapshot("vertex_forms", 120, 80);

    /* ---- colour forms ---- */
    glViewport(0, 0, 64, 32);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 64, 0, 32, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    k = 0;
    /* The 3-component forms come first, each after glColor3f(0.9, 0.9, 0.9), then the 4-component forms, each after
     * glColor4f(0.9, 0.9, 0.9, 0.9). A glColor3* call never follows a glColor4* call here: Mesa 22.3 sometimes
     * keeps the old alpha when it does (outside glBegin/glEnd, depending on the call history), which is a Mesa bug
     * that softgl need not copy (the spec says glColor3* sets alpha to 1). */
#define COL3(label, call)                                                                                             \
    do {                                                                                                              \
        glColor3f(0.9f, 0.9f, 0.9f);                                                                                  \
        call;                                                                                                         \
        colour(label);                                                                                                \
        swatch(k++);                                                                                                  \
    } while (0)
#define COL4(label, call)                                                                                             \
    do {                                                                                                              \
        glColor4f(0.9f, 0.9f, 0.9f, 0.9f);                                                                            \
        call;                                                                                                         \
        colour(label);                                                                                                \
        swatch(k++);                                                                                                  \
    } while (0)
    COL3("glColor3b", glColor3b(cb[0], cb[1], cb[2]));
    COL3("glColor3bv", glColor3bv(cb));
    COL3("glColor3s", glColor3s(cs[0], cs[1], cs[2]));
    COL3("glColor3sv", glColor3sv(cs));
    COL3("glColor3i", glColor3i(ci[0], ci[1], ci[2]));
    COL3("glColor3iv", glColor3iv(ci));
    COL3("glColor3f", glColor3f(cf[0], cf[1], cf[2]));
    COL3("glColor3fv", glColor3fv(cf));
    COL3("glColor3d", glColor3d(cd[0], cd[1], cd[2]));
    COL3("glColor3dv", glColor3dv(cd));
    COL3("glColor3ub", glColor3ub(cub[0], cub[1], cub[2]));
    COL3("glColor3ubv", glColor3ubv(cub));
    COL3("glColor3us", glColor3us(cus[0], cus[1], cus[2]));
    COL3("glColor3usv", glColor3usv(cus));
    COL3("glColor3ui", glColor3ui(cui[0], cui[1], cui[2]));
    COL3("glColor3uiv", glColor3uiv(cui));
    COL4("glColor4b", glColor4b(cb[0], cb[1], cb[2], cb[3]));
    COL4("glColor4bv", glColor4bv(cb));
    COL4("glColor4s", glColor4s(cs[0], cs[1], cs[2], cs[3]));
    COL4("glColor4sv", glColor4sv(cs));
    COL4("glColor4i", glColor4i(ci[0], ci[1], ci[2], ci[3]));
    COL4("glColor4iv", glColor4iv(ci));
    COL4("glColor4f", glColor4f(cf[0], cf[1], cf[2], cf[3]));
    COL4("glColor4fv", glColor4fv(cf));
    COL4("glColor4d", glColor4d(cd[0], cd[1], cd[2], cd[3]));
    COL4("glColor4dv", glColor4dv(cd));
    COL4("glColor4ub", glColor4ub(cub[0], cub[1], cub[2], cub[3]));
    COL4("glColor4ubv", glColor4ubv(cub));
    COL4("glColor4us", glColor4us(cus[0], cus[1], cus[2], cus[3]));
    COL4("glColor4usv", glColor4usv(cus));
    COL4("glColor4ui", glColor4ui(cui[0], cui[1], cui[2], cui[3]));
    COL4("glColor4uiv", glColor4uiv(cui));
    sg_geti(OUT, "glGetIntegerv(GL_CURRENT_COLOR)", GL_CURRENT_COLOR, 4);
    sg_snapshot("colour_forms", 64, 32);

    /* ---- normal forms ---- */
    normal("default");
    glNormal3b(nb[0], nb[1], nb[2]);
    normal("glNormal3b(127,-128,0)");
    glNormal3bv(nb);
    normal("glNormal3bv");
    glNormal3s(ns[0], ns[1], ns[2]);
    normal("glNormal3s(32767,-32768,100)");
    glNormal3sv(ns);
    normal("glNormal3sv");
    glNormal3i(ni[0], ni[1], ni[2]);
    normal("glNormal3i(INT_MAX,INT_MIN,0)");
    glNormal3iv(ni);
    normal("glNormal3iv");
    glNormal3f(nf[0], nf[1], nf[2]);
    normal("glNormal3f(0.6,-0.8,2.5)");
    glNormal3fv(nf);
    normal("glNormal3fv");
    glEnable(GL_NORMALIZE);
    glNormal3d(nd[0], nd[1], nd[2]);
    normal("glNormal3d with GL_NORMALIZE");
    glNormal3dv(nd);
    normal("glNormal3dv");
    glDisable(GL_NORMALIZE);
    /* inside glBegin/glEnd normals and colours are legal and the last one sticks */
    glBegin(GL_POINTS);
    glNormal3f(0.0f, 1.0f, 0.0f);
    glColor4f(0.125f, 0.25f, 0.375f, 0.5f);
    glEnd();
    normal("glNormal3f inside glBegin/glEnd");
    colour("glColor4f inside glBegin/glEnd");
    sg_err(OUT, "glGetError at the end");
    return 0;
}
