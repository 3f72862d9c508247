/* lit_cube.c: a lit, rotated cube in perspective through the C API. Usage: lit_cube OUT.pam
 * examples/lit_cube.rs makes the same calls through the safe Rust API; tests/rust_matches_c.rs checks that both
 * give the same bytes. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>

#include "pam.h"

#define W 256
#define H 256

static unsigned char buf[W * H * 4];

int main(int argc, char **argv)
{
    static const GLfloat n[6][3] = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {0, 1, 0}, {1, 0, 0}, {-1, 0, 0}};
    static const GLfloat v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                    {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    static const GLfloat light_pos[4] = {2.0f, 3.0f, 4.0f, 1.0f};
    static const GLfloat red[4] = {0.8f, 0.2f, 0.15f, 1.0f};
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    OSMesaContext ctx;
    int i, k;
    if (argc < 2) { fprintf(stderr, "usage: lit_cube OUT.pam\n"); return 2; }
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) return 2;
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(3.0, 2.5, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    glBegin(GL_QUADS);
    for (i = 0; i < 6; i++) {
        glNormal3fv(n[i]);
        for (k = 0; k < 4; k++)
            glVertex3fv(v[f[i][k]]);
    }
    glEnd();
    glFinish();
    if (write_pam(argv[1], buf, W, H))
        return 2;
    OSMesaDestroyContext(ctx);
    return 0;
}
