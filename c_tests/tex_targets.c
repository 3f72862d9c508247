/* tex_targets: the texture targets and sampler state beyond 2D colour textures, drawn: a 3D texture whose r runs
 * across the slices (GL_LINEAR and GL_NEAREST), a cube map of six distinct faces on a sphere through
 * GL_NORMAL_MAP and GL_REFLECTION_MAP generation, a depth texture compared with r (GL_TEXTURE_COMPARE_MODE
 * GL_COMPARE_R_TO_TEXTURE, GL_LEQUAL and GL_GREATER, GL_NEAREST and GL_LINEAR, GL_DEPTH_TEXTURE_MODE
 * GL_LUMINANCE / GL_INTENSITY / GL_ALPHA), the LOD clamps and levels (GL_TEXTURE_MIN_LOD, _MAX_LOD,
 * _BASE_LEVEL, _MAX_LEVEL) and biases (the object's GL_TEXTURE_LOD_BIAS and the unit's), and colour textures of
 * the formats llvmpipe stores in fewer than 8 bits or more (RGB565, RGBA4, RGB5_A1, R3_G3_B2, L4_A4, L16, I16)
 * magnified with GL_LINEAR.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define W 96
#define H 64

static void quad(float x0, float y0, float x1, float y1, const float t[4][4])
{
    glBegin(GL_QUADS);
    glTexCoord4fv(t[0]); glVertex2f(x0, y0);
    glTexCoord4fv(t[1]); glVertex2f(x1, y0);
    glTexCoord4fv(t[2]); glVertex2f(x1, y1);
    glTexCoord4fv(t[3]); glVertex2f(x0, y1);
    glEnd();
}

static void volume(void)
{
    static GLubyte v[4][8][8][4];
    static const float t[4][4] = {{0, 0, -0.2f, 1}, {1, 0, 0.4f, 1}, {1, 1, 1.2f, 1}, {0, 1, 0.6f, 1}};
    int x, y, z;
    for (z = 0; z < 4; z++)
        for (y = 0; y < 8; y++)
            for (x = 0; x < 8; x++) {
                v[z][y][x][0] = (GLubyte)(z * 80);
                v[z][y][x][1] = (GLubyte)(x * 32);
                v[z][y][x][2] = (GLubyte)(y * 32);
                v[z][y][x][3] = 255;
            }
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 8, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, v);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glEnable(GL_TEXTURE_3D);
    glClear(GL_COLOR_BUFFER_BIT);
    quad(0, 0, 48, 64, t);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_REPEAT);
    quad(48, 0, 96, 64, t);
    glDisable(GL_TEXTURE_3D);
    sg_snapshot("volume", W, H);
}

static void cube(void)
{
    static const GLubyte colors[6][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 0}, {0, 255, 255}, {255, 0, 255}};
    static GLubyte face[8][8][3];
    GLUquadric *q = gluNewQuadric();
    int f, i;
    for (f = 0; f < 6; f++) {
        for (i = 0; i < 64; i++) {
            int on = ((i % 8) ^ (i / 8)) & 1;
            face[i / 8][i % 8][0] = (GLubyte)(on ? colors[f][0] : colors[f][0] / 3);
            face[i / 8][i % 8][1] = (GLubyte)(on ? colors[f][1] : colors[f][1] / 3);
            face[i / 8][i % 8][2] = (GLubyte)(on ? colors[f][2] : colors[f][2] / 3);
        }
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, face);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glOrtho(-3.0, 3.0, -2.0, 2.0, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glClear(GL_COLOR_BUFFER_BIT);
    for (i = 0; i < 2; i++) {
        GLint mode = i ? GL_REFLECTION_MAP : GL_NORMAL_MAP;
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, mode);
        glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, mode);
        glPushMatrix();
        glTranslatef(i ? 1.5f : -1.5f, 0.0f, 0.0f);
        glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
        gluSphere(q, 1.4, 20, 14);
        glPopMatrix();
    }
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_TEXTURE_CUBE_MAP);
    gluDeleteQuadric(q);
    sg_snapshot("cube", W, H);
}

static void shadow(void)
{
    static GLfloat depth[16 * 16];
    static const float t[4][4] = {{0, 0, 0.1f, 1}, {1, 0, 0.9f, 1}, {1, 1, 0.5f, 1}, {0, 1, 0.3f, 1}};
    static const GLenum modes[3] = {GL_LUMINANCE, GL_INTENSITY, GL_ALPHA};
    int i, m;
    for (i = 0; i < 256; i++)
        depth[i] = (float)((i % 16) * 17 + (i / 16) * 5) / 350.0f;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 16, 16, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glClearColor(0.2f, 0.3f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (m = 0; m < 3; m++) {
        glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, (GLint)modes[m]);
        for (i = 0; i < 4; i++) {
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, (i & 1) ? GL_GREATER : GL_LEQUAL);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (i & 2) ? GL_LINEAR : GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (i & 2) ? GL_LINEAR : GL_NEAREST);
            quad((float)(i * 24), (float)(m * 21), (float)(i * 24 + 24), (float)(m * 21 + 21), t);
        }
    }
    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    sg_snapshot("shadow", W, H);
}

static void lod(void)
{
    static GLubyte level[32 * 32 * 4];
    static const float t[4][4] = {{0, 0, 0, 1}, {4, 0, 0, 1}, {4, 8, 0, 1}, {0, 8, 0, 1}};
    int l, s, i;
    for (l = 0, s = 32; s >= 1; l++, s /= 2) {
        for (i = 0; i < s * s; i++) {
            level[4 * i + 0] = (GLubyte)(l * 40);
            level[4 * i + 1] = (GLubyte)(255 - l * 40);
            level[4 * i + 2] = (GLubyte)(((i % s) ^ (i / s)) & 1 ? 255 : 0);
            level[4 * i + 3] = 255;
        }
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, level);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glClear(GL_COLOR_BUFFER_BIT);
    quad(0, 0, 16, 64, t);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 1.5f);
    quad(16, 0, 32, 64, t);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -1000.0f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 0.75f);
    quad(32, 0, 48, 64, t);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1000.0f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 3);
    quad(48, 0, 64, 64, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1000);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 1.25f);
    quad(64, 0, 80, 64, t);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.0f);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -0.6f);
    quad(80, 0, 96, 64, t);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0.0f);
    glDisable(GL_TEXTURE_2D);
    sg_snapshot("lod", W, H);
}

static void formats(void)
{
    static GLubyte rgba[4 * 4 * 4];
    static GLushort s565[16], s4444[16], s5551[16];
    static GLubyte b332[16], la[16 * 2];
    static GLushort l16[16];
    static const float t[4][4] = {{0, 0, 0, 1}, {1, 0, 0, 1}, {1, 1, 0, 1}, {0, 1, 0, 1}};
    int i;
    for (i = 0; i < 16; i++) {
        rgba[4 * i + 0] = (GLubyte)(i * 17); rgba[4 * i + 1] = (GLubyte)(255 - i * 13);
        rgba[4 * i + 2] = (GLubyte)((i * 77) & 255); rgba[4 * i + 3] = (GLubyte)(100 + i * 9);
        s565[i] = (GLushort)(i * 4099 + 7);
        s4444[i] = (GLushort)(i * 3917 + 1);
        s5551[i] = (GLushort)(i * 4201 + 3);
        b332[i] = (GLubyte)(i * 16 + 5);
        la[2 * i] = (GLubyte)(i * 16); la[2 * i + 1] = (GLubyte)(255 - i * 16);
        l16[i] = (GLushort)(i * 4000 + 123);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glClear(GL_COLOR_BUFFER_BIT);
#define CELL(k) quad((float)((k) % 4 * 24), (float)((k) / 4 * 32), (float)((k) % 4 * 24 + 24), (float)((k) / 4 * 32 + 32), t)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, s565); CELL(0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, s4444); CELL(1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB5_A1, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, s5551); CELL(2);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R3_G3_B2, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE_3_3_2, b332); CELL(3);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE4_ALPHA4, 4, 4, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, la); CELL(4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE16, 4, 4, 0, GL_LUMINANCE, GL_UNSIGNED_SHORT, l16); CELL(5);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_INTENSITY16, 4, 4, 0, GL_LUMINANCE, GL_UNSIGNED_SHORT, l16); CELL(6);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba); CELL(7);
    glDisable(GL_TEXTURE_2D);
    sg_snapshot("formats", W, H);
}

int main(int argc, char **argv)
{
    GLuint tex[5];
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glGenTextures(5, tex);
    glBindTexture(GL_TEXTURE_3D, tex[0]);
    volume();
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[1]);
    cube();
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    shadow();
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    lod();
    glBindTexture(GL_TEXTURE_2D, tex[4]);
    formats();
    sg_err("errors", "end");
    sg_destroy_context(&c);
    return 0;
}
