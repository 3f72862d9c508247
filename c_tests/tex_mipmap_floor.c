/* tex_mipmap_floor: the OpenGL Programming Guide's mipmap.c — a floor running to the horizon with a mipmap chain
 * whose levels are solid, distinct colours (32×32 … 1×1), so that the image shows which level each fragment's LOD
 * selects, under GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR and
 * GL_LINEAR_MIPMAP_LINEAR; then a checkerboard chain built with gluBuild2DMipmaps under GL_LINEAR_MIPMAP_LINEAR.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 96
#define H 72

static GLubyte level_image[32 * 32 * 4];
static GLubyte checks[64 * 64 * 3];

static void floor_quad(void)
{
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f); glVertex3f(-2.0f, -1.0f, -1.0f);
    glTexCoord2f(0.0f, 8.0f); glVertex3f(-2.0f, -1.0f, -60.0f);
    glTexCoord2f(8.0f, 8.0f); glVertex3f(2.0f, -1.0f, -60.0f);
    glTexCoord2f(8.0f, 0.0f); glVertex3f(2.0f, -1.0f, -1.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLubyte colors[6][3] = {
        {255, 255, 0}, {255, 0, 255}, {255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 255}};
    static const GLenum filters[4] = {
        GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
    static const char *names[4] = {"nearest_mipmap_nearest", "linear_mipmap_nearest", "nearest_mipmap_linear",
                                   "linear_mipmap_linear"};
    int level, size, i, f;
    GLuint tex[2];
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    for (level = 0, size = 32; size >= 1; level++, size /= 2) {
        for (i = 0; i < size * size; i++) {
            level_image[4 * i + 0] = colors[level][0];
            level_image[4 * i + 1] = colors[level][1];
            level_image[4 * i + 2] = colors[level][2];
            level_image[4 * i + 3] = 255;
        }
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, level_image);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (GLfloat)W / (GLfloat)H, 1.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (f = 0; f < 4; f++) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filters[f]);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        floor_quad();
        sg_snapshot(names[f], W, H);
    }
    for (i = 0; i < 64 * 64; i++) {
        int x = i % 64, y = i / 64;
        GLubyte v = (GLubyte)((((x & 4) == 0) ^ ((y & 4) == 0)) ? 230 : 20);
        checks[3 * i + 0] = v;
        checks[3 * i + 1] = (GLubyte)(v / 2 + 60);
        checks[3 * i + 2] = (GLubyte)(255 - v);
    }
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 64, 64, GL_RGB, GL_UNSIGNED_BYTE, checks);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    floor_quad();
    sg_snapshot("glu_checks", W, H);
    sg_err("errors", "end");
    sg_destroy_context(&c);
    return 0;
}
