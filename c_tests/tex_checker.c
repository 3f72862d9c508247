/* tex_checker: the OpenGL Programming Guide's checker.c — a 64×64 checkerboard (GL_REPEAT, GL_NEAREST, GL_DECAL)
 * on a square facing the viewer and on one turned away in perspective, then the same with GL_LINEAR filtering and
 * GL_MODULATE over smooth colours.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 128
#define H 96
#define CHECK 64

static GLubyte image[CHECK][CHECK][4];

static void squares(void)
{
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.6f, 0.3f);
    glTexCoord2f(0.0f, 0.0f); glVertex3f(-2.0f, -1.0f, 0.0f);
    glColor3f(0.3f, 1.0f, 0.6f);
    glTexCoord2f(0.0f, 1.0f); glVertex3f(-2.0f, 1.0f, 0.0f);
    glColor3f(0.6f, 0.3f, 1.0f);
    glTexCoord2f(1.0f, 1.0f); glVertex3f(0.0f, 1.0f, 0.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glTexCoord2f(1.0f, 0.0f); glVertex3f(0.0f, -1.0f, 0.0f);

    glTexCoord2f(0.0f, 0.0f); glVertex3f(1.0f, -1.0f, 0.0f);
    glTexCoord2f(0.0f, 3.0f); glVertex3f(1.0f, 1.0f, 0.0f);
    glTexCoord2f(3.0f, 3.0f); glVertex3f(2.41421f, 1.0f, -1.41421f);
    glTexCoord2f(3.0f, 0.0f); glVertex3f(2.41421f, -1.0f, -1.41421f);
    glEnd();
}

int main(int argc, char **argv)
{
    int i, j;
    GLuint tex;
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    for (i = 0; i < CHECK; i++)
        for (j = 0; j < CHECK; j++) {
            GLubyte v = (GLubyte)((((i & 0x8) == 0) ^ ((j & 0x8) == 0)) * 255);
            image[i][j][0] = v;
            image[i][j][1] = (GLubyte)(v / 2 + 40);
            image[i][j][2] = (GLubyte)(255 - v / 3);
            image[i][j][3] = 255;
        }
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, CHECK, CHECK, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);

    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (GLfloat)W / (GLfloat)H, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.6f);

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    squares();
    sg_snapshot("decal_nearest", W, H);

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    squares();
    sg_snapshot("modulate_linear", W, H);
    sg_err("errors", "end");
    glDeleteTextures(1, &tex);
    sg_destroy_context(&c);
    return 0;
}
