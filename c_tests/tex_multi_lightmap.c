/* tex_multi_lightmap: a multitextured light-mapped wall — unit 0 a brick texture (GL_RGB, GL_REPEAT, GL_LINEAR,
 * GL_MODULATE with the vertex colours), unit 1 a luminance light map (GL_LUMINANCE, GL_CLAMP_TO_EDGE, GL_LINEAR,
 * GL_MODULATE), each with its own glMultiTexCoord2f coordinates and, for unit 1, a texture matrix; drawn in
 * perspective, then again with the light map added (GL_ADD) instead, and with unit 1 enabled but incomplete (no
 * image: the unit passes the colour through).
 * softgl-test: max-diff=1 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define W 96
#define H 64

static GLubyte bricks[32 * 32 * 3];
static GLubyte light[16 * 16];

static void wall(void)
{
    static const float v[4][2] = {{-2.0f, -1.0f}, {2.0f, -1.0f}, {2.0f, 1.0f}, {-2.0f, 1.0f}};
    int i;
    glBegin(GL_QUADS);
    for (i = 0; i < 4; i++) {
        glColor3f(0.6f + 0.1f * (float)i, 0.9f, 1.0f - 0.15f * (float)i);
        glMultiTexCoord2f(GL_TEXTURE0, (v[i][0] + 2.0f) * 1.5f, (v[i][1] + 1.0f) * 1.5f);
        glMultiTexCoord2f(GL_TEXTURE1, (v[i][0] + 2.0f) / 4.0f, (v[i][1] + 1.0f) / 2.0f);
        glVertex3f(v[i][0], v[i][1], -0.5f * v[i][0]);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    int i;
    GLuint tex[3];
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    for (i = 0; i < 32 * 32; i++) {
        int x = i % 32, y = i / 32;
        int mortar = (y % 8 == 0) || ((x + ((y / 8) % 2) * 8) % 16 == 0);
        bricks[3 * i + 0] = (GLubyte)(mortar ? 200 : 160 + (x * 3) % 40);
        bricks[3 * i + 1] = (GLubyte)(mortar ? 200 : 60 + (y * 5) % 30);
        bricks[3 * i + 2] = (GLubyte)(mortar ? 190 : 40);
    }
    for (i = 0; i < 16 * 16; i++) {
        int x = i % 16 - 8, y = i / 16 - 8;
        int d = 255 - (x * x + y * y) * 4;
        light[i] = (GLubyte)(d < 30 ? 30 : d);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(3, tex);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, bricks);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 16, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, light);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.5f, 0.5f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    glScalef(1.3f, 1.1f, 1.0f);
    glTranslatef(-0.5f, -0.5f, 0.0f);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(55.0, (GLfloat)W / (GLfloat)H, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -2.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    wall();
    sg_snapshot("modulate", W, H);

    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glClear(GL_COLOR_BUFFER_BIT);
    wall();
    sg_snapshot("add", W, H);

    /* Unit 1 bound to an object without an image: incomplete, so the unit is as if disabled. */
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glClear(GL_COLOR_BUFFER_BIT);
    wall();
    sg_snapshot("incomplete", W, H);
    sg_err("errors", "end");
    sg_destroy_context(&c);
    return 0;
}
