/* fragment_ops_combined: the per-fragment operations together, in GL's order (GL 1.5 §3.10, §4.1): lit, fogged
 * (linear, then EXP2 from the fog coordinate) smooth triangles with the colour sum, through the alpha test, the
 * stencil test (a mask written earlier, GL_EQUAL, ops counting the fragments) and the depth test, blended "over"
 * and with GL_ONE / GL_ONE, then a logic op pass, under a colour mask; the colour image and the stencil buffer
 * against OSMesa.
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <math.h>

#define W 64
#define H 48

static unsigned char buf[W * H * 4];

static void fan(float cx, float cy, float r, float z, float a)
{
    int i;
    glBegin(GL_TRIANGLE_FAN);
    glColor4f(0.9f, 0.8f, 0.3f, a);
    glSecondaryColor3f(0.1f, 0.2f, 0.4f);
    glFogCoordf(3.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(cx, cy, z);
    for (i = 0; i <= 16; i++) {
        float t = 6.2831853f * (float)i / 16.0f;
        glColor4f(0.5f + 0.5f * cosf(t), 0.5f + 0.5f * sinf(t), 0.6f, a * (0.5f + 0.5f * cosf(2.0f * t)));
        glFogCoordf(1.0f + 4.0f * (float)i / 16.0f);
        glNormal3f(0.3f * cosf(t), 0.3f * sinf(t), 1.0f);
        glVertex3f(cx + r * cosf(t), cy + r * sinf(t), z + 0.2f * sinf(t));
    }
    glEnd();
}

int main(int argc, char **argv)
{
    OSMesaContext ctx;
    unsigned char s[W * H], rgba[W * H * 4];
    static const GLfloat fog_color[4] = {0.3f, 0.35f, 0.5f, 1.0f};
    static const GLfloat light_pos[4] = {0.2f, 0.4f, 1.0f, 0.0f};
    int i;
    sg_init(argc, argv);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        sg_fail("context");
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    /* A stencil mask: a band across the middle (colour writes off). */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glBegin(GL_QUADS);
    glVertex3f(-3.0f, -0.9f, -2.5f);
    glVertex3f(3.0f, -0.9f, -2.5f);
    glVertex3f(3.0f, 0.7f, -2.5f);
    glVertex3f(-3.0f, 0.7f, -2.5f);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);

    /* Lit, fogged, colour-summed, alpha-tested, stencilled, depth-tested, blended "over". */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glEnable(GL_COLOR_MATERIAL);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    {
        static const GLfloat spec[4] = {0.6f, 0.6f, 0.6f, 1.0f};
        glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    }
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 5.0f);
    glFogfv(GL_FOG_COLOR, fog_color);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.2f);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_INCR, GL_INCR);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (i = 0; i < 3; i++)
        fan(-1.2f + 1.2f * (float)i, -0.1f + 0.2f * (float)i, 0.9f, -2.6f - 0.6f * (float)i, 0.75f);
    sg_snapshot("over", W, H);

    /* Unlit, EXP2 fog from the fog coordinate, the colour sum of the secondary colour, additive blending. */
    glDisable(GL_LIGHTING);
    glEnable(GL_COLOR_SUM);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.35f);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glBlendFunc(GL_ONE, GL_ONE);
    glStencilFunc(GL_LEQUAL, 2, 0xFF);
    fan(0.3f, -0.2f, 1.1f, -2.9f, 0.6f);
    sg_snapshot("additive", W, H);

    /* A logic op pass (it replaces blending) under a colour mask, the stencil test still on. */
    glDisable(GL_FOG);
    glDisable(GL_ALPHA_TEST);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_NOTEQUAL, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
    fan(-0.4f, 0.1f, 1.0f, -2.2f, 1.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    sg_snapshot("logic", W, H);

    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    for (i = 0; i < W * H; i++) {
        rgba[4 * i] = rgba[4 * i + 1] = rgba[4 * i + 2] = s[i];
        rgba[4 * i + 3] = 255;
    }
    sg_write_image_ex("stencil", W, H, rgba, 0, 0);
    if (glGetError() != GL_NO_ERROR)
        sg_fail("GL error");
    OSMesaDestroyContext(ctx);
    return 0;
}
