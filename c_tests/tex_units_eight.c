/* tex_units_eight: all eight texture units at once (GL_MODULATE, 4x4 RGB textures, GL_NEAREST, GL_REPEAT, each
 * unit its own glMultiTexCoord2f and, for some, a texture matrix) with everything else a vertex carries: two-sided
 * lighting with separate specular colour, linear fog and distance-attenuated points, so that every attribute slot
 * is live (softgl's widest vertex records). A fan cut by the near plane (the clipper interpolates every slot), its
 * back face (two-sided colours), the same fan in GL_POINT polygon mode, and attenuated GL_POINTS.
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define W 96
#define H 72

static void fan(void)
{
    static const float v[5][3] = {
        {0.1f, 0.2f, 1.7f}, {-1.2f, -0.9f, -0.6f}, {1.1f, -1.0f, -0.3f}, {1.0f, 1.0f, -0.8f}, {-1.0f, 0.9f, 0.4f}};
    int i, u;
    glBegin(GL_TRIANGLE_FAN);
    for (i = 0; i < 5; i++) {
        glNormal3f(0.2f * v[i][0], 0.1f * v[i][1], 1.0f);
        for (u = 0; u < 8; u++)
            glMultiTexCoord2f(GL_TEXTURE0 + u, 0.37f + v[i][0] * (0.6f + 0.13f * (float)u),
                              0.21f + v[i][1] * (1.3f - 0.11f * (float)u));
        glVertex3fv(v[i]);
    }
    glEnd();
}

static void points(void)
{
    int i, u;
    glBegin(GL_POINTS);
    for (i = 0; i < 12; i++) {
        float x = -1.1f + 0.2f * (float)i, z = -2.0f + 0.3f * (float)i;
        for (u = 0; u < 8; u++)
            glMultiTexCoord2f(GL_TEXTURE0 + u, 0.13f + 0.07f * (float)(i + u), 0.31f + 0.05f * (float)(i * u));
        glNormal3f(0.0f, 0.0f, 1.0f);
        glVertex3f(x, 0.3f * (float)(i % 3) - 0.3f, z);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat light_pos[4] = {0.5f, 1.0f, 2.0f, 0.0f};
    static const GLfloat spec[4] = {0.3f, 0.3f, 0.3f, 1.0f};
    static const GLfloat front[4] = {0.7f, 0.6f, 0.4f, 1.0f};
    static const GLfloat back[4] = {0.3f, 0.5f, 0.7f, 1.0f};
    static const GLfloat fog_color[4] = {0.2f, 0.3f, 0.4f, 1.0f};
    static const GLfloat atten[3] = {0.5f, 0.2f, 0.1f};
    GLubyte texels[8][4 * 4 * 3];
    GLuint tex[8];
    int u, i;
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(8, tex);
    for (u = 0; u < 8; u++) {
        for (i = 0; i < 16; i++) {
            /* Bright texels, so that eight modulations still leave a picture. */
            texels[u][3 * i + 0] = (GLubyte)(255 - ((i * 7 + u * 3) % 16) * 5);
            texels[u][3 * i + 1] = (GLubyte)(255 - ((i * 5 + u * 11) % 16) * 6);
            texels[u][3 * i + 2] = (GLubyte)(255 - ((i * 3 + u * 5) % 16) * 4);
        }
        glActiveTexture(GL_TEXTURE0 + u);
        glBindTexture(GL_TEXTURE_2D, tex[u]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, texels[u]);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glEnable(GL_TEXTURE_2D);
        if (u % 3 == 1) {
            glMatrixMode(GL_TEXTURE);
            glRotatef(15.0f * (float)u, 0.0f, 0.0f, 1.0f);
            glScalef(1.1f, 0.9f, 1.0f);
        }
    }

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 1.5f);
    glFogf(GL_FOG_END, 5.0f);
    glFogfv(GL_FOG_COLOR, fog_color);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, atten);
    glPointSize(6.0f);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (GLfloat)W / (GLfloat)H, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -2.3f);

    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    fan();
    sg_snapshot("front", W, H);

    glClear(GL_COLOR_BUFFER_BIT);
    glPushMatrix();
    glRotatef(180.0f, 0.0f, 1.0f, 0.0f);
    fan();
    glPopMatrix();
    sg_snapshot("back", W, H);

    glClear(GL_COLOR_BUFFER_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    fan();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    sg_snapshot("polygon_points", W, H);

    glClear(GL_COLOR_BUFFER_BIT);
    points();
    sg_snapshot("points", W, H);
    sg_err("errors", "end");
    sg_destroy_context(&c);
    return 0;
}
