/* spot_floor.c: a finely tessellated floor lit by an attenuated spot light, through the C API.
 * Usage: spot_floor OUT.pam. examples/spot_floor.rs makes the same calls through the safe Rust API. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>

#include "pam.h"

#define W 320
#define H 240

static unsigned char buf[W * H * 4];

int main(int argc, char **argv)
{
    static const GLfloat pos[4] = {0.5f, 4.0f, 1.0f, 1.0f};
    static const GLfloat dir[3] = {0.1f, -1.0f, -0.2f};
    static const GLfloat warm[4] = {1.0f, 0.95f, 0.8f, 1.0f};
    static const GLfloat grey[4] = {0.7f, 0.7f, 0.75f, 1.0f};
    static const GLfloat spec[4] = {0.4f, 0.4f, 0.4f, 1.0f};
    OSMesaContext ctx;
    int i, j, n = 80;
    if (argc < 2) { fprintf(stderr, "usage: spot_floor OUT.pam\n"); return 2; }
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) return 2;
    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    gluPerspective(45.0, (double)W / H, 1.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    gluLookAt(0.0, 6.0, 12.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT0, GL_SPECULAR, warm);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 35.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.02f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, grey);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (j = 0; j < n; j++) {
        float z0 = -10.0f + 20.0f * (float)j / (float)n, z1 = -10.0f + 20.0f * (float)(j + 1) / (float)n;
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= n; i++) {
            float x = -10.0f + 20.0f * (float)i / (float)n;
            glVertex3f(x, 0.0f, z1);
            glVertex3f(x, 0.0f, z0);
        }
        glEnd();
    }
    glFinish();
    if (write_pam(argv[1], buf, W, H))
        return 2;
    OSMesaDestroyContext(ctx);
    return 0;
}
