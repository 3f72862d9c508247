/* tex_gen_contour: the OpenGL Programming Guide's texgen.c — contour lines from a 1D stripe texture whose s
 * coordinate is generated, GL_OBJECT_LINEAR (stripes fixed to the object) and GL_EYE_LINEAR (fixed to the eye,
 * the plane given under a rotated modelview), on a lit sphere turned in front of the viewer; then GL_SPHERE_MAP on
 * S and T with a 2D texture (an environment-mapped sphere).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 80
#define H 80
#define STRIPE 32

static GLubyte stripe[4 * STRIPE];
static GLubyte env[16 * 16 * 4];

static void sphere(void)
{
    GLUquadric *q = gluNewQuadric();
    glPushMatrix();
    glRotatef(35.0f, 1.0f, 0.4f, 0.0f);
    gluSphere(q, 1.0, 24, 16);
    glPopMatrix();
    gluDeleteQuadric(q);
}

int main(int argc, char **argv)
{
    static const GLfloat plane[4] = {1.5f, 1.0f, 0.5f, 0.0f};
    static const GLfloat light[4] = {1.0f, 1.0f, 2.0f, 0.0f};
    int i;
    GLuint tex[2];
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    for (i = 0; i < STRIPE; i++) {
        stripe[4 * i + 0] = (GLubyte)((i <= 4) ? 255 : 0);
        stripe[4 * i + 1] = (GLubyte)((i > 4) ? 255 : 0);
        stripe[4 * i + 2] = 0;
        stripe[4 * i + 3] = 255;
    }
    for (i = 0; i < 16 * 16; i++) {
        int x = i % 16, y = i / 16;
        env[4 * i + 0] = (GLubyte)(x * 16);
        env[4 * i + 1] = (GLubyte)(y * 16);
        env[4 * i + 2] = (GLubyte)(((x ^ y) & 2) ? 255 : 64);
        env[4 * i + 3] = 255;
    }
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_1D, tex[0]);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, STRIPE, 0, GL_RGBA, GL_UNSIGNED_BYTE, stripe);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, env);

    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.4, 1.4, -1.4, 1.4, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    glEnable(GL_TEXTURE_1D);
    glEnable(GL_TEXTURE_GEN_S);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    sphere();
    sg_snapshot("object_linear", W, H);

    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glPushMatrix();
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glTexGenfv(GL_S, GL_EYE_PLANE, plane);
    glPopMatrix();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    sphere();
    sg_snapshot("eye_linear", W, H);
    glDisable(GL_TEXTURE_1D);

    glEnable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_GEN_T);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    sphere();
    sg_snapshot("sphere_map", W, H);
    sg_err("errors", "end");
    sg_destroy_context(&c);
    return 0;
}
