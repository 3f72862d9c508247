/* tex_bind: the OpenGL Programming Guide's texbind.c — two texture objects with their own images and parameters
 * (a checkerboard, GL_CLAMP and GL_NEAREST; stripes, GL_REPEAT and GL_LINEAR with a border colour), bound in turn,
 * drawn once directly and once from a display list that binds them; the second object redefined after the list
 * was compiled (the list binds the name, so it draws the new image).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 96
#define H 64
#define N 32

static GLubyte checks[N][N][4], stripes[N][N][4];

static void quad(float x0, float x1, float s)
{
    glBegin(GL_QUADS);
    glTexCoord2f(-0.25f * s, -0.25f * s); glVertex3f(x0, -1.0f, 0.0f);
    glTexCoord2f(-0.25f * s, 1.5f * s); glVertex3f(x0, 1.0f, 0.0f);
    glTexCoord2f(1.5f * s, 1.5f * s); glVertex3f(x1, 1.0f, -0.8f);
    glTexCoord2f(1.5f * s, -0.25f * s); glVertex3f(x1, -1.0f, -0.8f);
    glEnd();
}

int main(int argc, char **argv)
{
    int i, j;
    GLuint names[2], list;
    GLfloat border[4] = {0.2f, 0.9f, 0.4f, 1.0f};
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    for (i = 0; i < N; i++)
        for (j = 0; j < N; j++) {
            GLubyte v = (GLubyte)((((i & 4) == 0) ^ ((j & 4) == 0)) * 255);
            checks[i][j][0] = v; checks[i][j][1] = v; checks[i][j][2] = v; checks[i][j][3] = 255;
            stripes[i][j][0] = (GLubyte)(j * 8); stripes[i][j][1] = (GLubyte)(255 - i * 8);
            stripes[i][j][2] = (GLubyte)((i + j) * 4); stripes[i][j][3] = 255;
        }
    glEnable(GL_DEPTH_TEST);
    glGenTextures(2, names);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, N, N, 0, GL_RGBA, GL_UNSIGNED_BYTE, checks);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, N, N, 0, GL_RGBA, GL_UNSIGNED_BYTE, stripes);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (GLfloat)W / (GLfloat)H, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -2.6f);
    glEnable(GL_TEXTURE_2D);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor3f(1.0f, 0.8f, 0.6f);

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    quad(-2.0f, -0.1f, 1.0f);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    quad(0.1f, 2.0f, 2.0f);
    sg_snapshot("direct", W, H);

    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    quad(-2.0f, -0.1f, 1.0f);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    quad(0.1f, 2.0f, 2.0f);
    glEndList();
    /* Redefine object 0 after compiling: the list binds the name and draws the new image. */
    glBindTexture(GL_TEXTURE_2D, names[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, N, N, 0, GL_RGBA, GL_UNSIGNED_BYTE, stripes);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glCallList(list);
    sg_snapshot("list", W, H);
    sg_err("errors", "end");
    sg_destroy_context(&c);
    return 0;
}
