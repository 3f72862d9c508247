/* raster_pos: the current raster position (GL 1.5 §2.13) from glRasterPos under ortho and perspective projections,
 * at and just past the edges of the view volume (x, y, near and far), against a user clip plane, with w != 1,
 * the depth range, the texture matrix and texture generation, the fog-coordinate distance, lighting (directional
 * and local lights, identity modelview), and glWindowPos; every GL_CURRENT_RASTER_* value printed, and the error
 * inside glBegin/glEnd. Lit colours are printed to 4 decimals (the bytes they become), positions exactly.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define N "raster_pos"

static void dump(const char *label)
{
    GLfloat v[4];
    GLint valid;
    char l[128];
    glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, v);
    snprintf(l, sizeof l, "%s valid=%d pos", label, valid);
    sg_floats(N, l, v, 4);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, v);
    sg_floats(N, "  distance", v, 1);
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, v);
    sg_floats(N, "  texcoord", v, 4);
    glGetFloatv(GL_CURRENT_RASTER_COLOR, v);
    sg_text(N, "  color: %.4f %.4f %.4f %.4f\n", v[0], v[1], v[2], v[3]);
    glGetFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR, v);
    sg_text(N, "  secondary: %.4f %.4f %.4f %.4f\n", v[0], v[1], v[2], v[3]);
}

int main(int argc, char **argv)
{
    static unsigned char buf[32 * 24 * 4];
    OSMesaContext ctx;
    int i;
    sg_init(argc, argv);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 32, 24))
        sg_fail("context");
    dump("initial");
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glRasterPos2i(0, 0);
    dump("origin identity");
    glRasterPos3f(1.0f, -1.0f, 1.0f);
    dump("corner x=1 y=-1 z=1");
    glRasterPos3f(1.0001f, 0.0f, 0.0f);
    dump("past right");
    glRasterPos3f(0.0f, 0.0f, -1.0001f);
    dump("past near");
    glRasterPos4f(0.5f, 0.25f, 0.5f, 2.0f);
    dump("w=2");
    glRasterPos4f(0.5f, 0.25f, 0.5f, -2.0f);
    dump("w=-2");
    glRasterPos4f(0.0f, 0.0f, 0.0f, 0.0f);
    dump("w=0");
    glViewport(3, 5, 20, 10);
    glDepthRange(0.25, 0.75);
    glRasterPos3d(0.3, -0.7, 0.4);
    dump("viewport depth range");
    glViewport(0, 0, 32, 24);
    glDepthRange(0.0, 1.0);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 32, 0, 24, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glRasterPos2f(10.5f, 7.25f);
    dump("ortho");
    glRasterPos2s(32, 24);
    dump("ortho corner");
    glRasterPos2i(33, 24);
    dump("ortho past corner");
    {
        GLdouble plane[4] = {1.0, 0.0, 0.0, -16.0};
        glClipPlane(GL_CLIP_PLANE0, plane);
        glEnable(GL_CLIP_PLANE0);
        glRasterPos2i(15, 3);
        dump("clip plane out");
        glRasterPos2i(17, 3);
        dump("clip plane in");
        glDisable(GL_CLIP_PLANE0);
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, 32.0 / 24.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.3f, -0.2f, -5.0f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    for (i = 0; i < 5; i++) {
        char l[32];
        snprintf(l, sizeof l, "persp %d", i);
        glRasterPos3f(-1.5f + 0.8f * i, 0.7f * i - 1.3f, 0.25f * i);
        dump(l);
    }
    /* texture coordinates: current, matrix, generation */
    glMultiTexCoord4f(GL_TEXTURE0, 0.5f, 0.25f, 2.0f, 1.0f);
    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.125f, 0.0f, 0.0f);
    glScalef(2.0f, 3.0f, 1.0f);
    glMatrixMode(GL_MODELVIEW);
    glRasterPos3f(0.1f, 0.2f, 0.3f);
    dump("texture matrix");
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glRasterPos3f(0.1f, 0.2f, 0.3f);
    dump("texgen");
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    /* fog coordinate as the distance */
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glFogCoordf(3.5f);
    glRasterPos3f(0.1f, 0.2f, 0.3f);
    dump("fog coordinate");
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
    /* secondary colour unlit (in [0, 1]: Mesa keeps unclamped colours unclamped here, softgl clamps them as the
     * spec says; the fragments drawn are the same) */
    glSecondaryColor3f(0.2f, 0.9f, 0.0f);
    glColor4f(1.0f, 0.25f, 0.5f, 0.75f);
    glRasterPos3f(0.1f, 0.2f, 0.3f);
    dump("unlit colours");
    /* lighting with an identity modelview */
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    {
        GLfloat dir[4] = {0.3f, 0.5f, 1.0f, 0.0f};
        GLfloat amb[4] = {0.1f, 0.2f, 0.3f, 1.0f};
        GLfloat spec[4] = {0.8f, 0.8f, 0.8f, 1.0f};
        GLfloat diff[4] = {0.6f, 0.4f, 0.2f, 0.5f};
        glLightfv(GL_LIGHT0, GL_POSITION, dir);
        glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
        glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, diff);
        glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);
    }
    glNormal3f(0.0f, 0.0f, 1.0f);
    glRasterPos3f(0.1f, 0.2f, -3.0f);
    dump("lit directional");
    {
        GLfloat pos[4] = {1.0f, 2.0f, 0.0f, 1.0f};
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.2f);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    }
    glNormal3f(0.0f, 0.6f, 0.8f);
    glRasterPos3f(0.1f, 0.2f, -3.0f);
    dump("lit local separate");
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.9f, 0.1f, 0.4f);
    glRasterPos3f(-0.5f, 0.2f, -4.0f);
    dump("lit colour material");
    glDisable(GL_LIGHTING);
    /* window position */
    glDepthRange(0.2, 0.6);
    glWindowPos2i(5, 7);
    dump("window 2i");
    glWindowPos3f(-4.5f, 100.25f, 0.5f);
    dump("window 3f");
    glWindowPos3d(1.0, 2.0, 7.0);
    dump("window z clamped");
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glWindowPos2s(3, 4);
    dump("window fog coordinate");
    glBegin(GL_POINTS);
    glRasterPos2i(1, 1);
    glEnd();
    sg_err(N, "glRasterPos in glBegin");
    glBegin(GL_POINTS);
    glWindowPos2i(1, 1);
    glEnd();
    sg_err(N, "glWindowPos in glBegin");
    dump("after errors");
    OSMesaDestroyContext(ctx);
    return 0;
}
