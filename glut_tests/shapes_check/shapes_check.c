/* shapes_check.c: the reference half of tests/glut_shapes.rs. Draws every GLUT shape of freeglut, solid and wire,
 * in seven modes (unlit; lit smooth; lit flat; lit from a display list; lit and textured; unlit as
 * polygon-mode lines; unlit while compiled with GL_COMPILE_AND_EXECUTE; unlit with a colour array enabled), each from the same known state, and writes for each case the back buffer (glReadPixels before any
 * glutSwapBuffers, GL_RGBA bytes, bottom row first) to OUTDIR/NAME.rgba and one line of GL state after the draw
 * to OUTDIR/state.txt. tests/glut_shapes.rs makes the same calls through softgl and compares.
 *
 * Build: cc shapes_check.c -lglut -lGL -lm; run: xvfb-run -a -s "-screen 0 1024x768x24" ./a.out OUTDIR
 * The case list and the state set here must stay in step with tests/glut_shapes.rs. */
#include <GL/freeglut.h>
#ifdef USE_OSMESA
#include <GL/osmesa.h>
#endif
#include <stdio.h>
#include <stdlib.h>

#define W 128
#define H 128
#define MODES 8
#define COLORS 100000

static const char *outdir;
static FILE *state;

static double sponge_offset[3] = {0.1, -0.05, 0.0};

/* name, then solid and wire drawers with freeglut's arguments (the same as tests/glut_shapes.rs's table). */
#define SHAPE(name, scale, call_solid, call_wire) \
    static void solid_##name(void) { call_solid; } \
    static void wire_##name(void) { call_wire; }
SHAPE(sphere, 1.0, glutSolidSphere(1.2, 14, 9), glutWireSphere(1.2, 14, 9))
SHAPE(sphere_thin, 1.0, glutSolidSphere(1.3, 3, 2), glutWireSphere(1.3, 3, 2))
SHAPE(cube, 1.0, glutSolidCube(1.6), glutWireCube(1.6))
SHAPE(cone, 1.0, glutSolidCone(1.0, 2.0, 11, 4), glutWireCone(1.0, 2.0, 11, 4))
SHAPE(torus, 1.0, glutSolidTorus(0.4, 1.1, 9, 15), glutWireTorus(0.4, 1.1, 9, 15))
SHAPE(dodecahedron, 1.0, glutSolidDodecahedron(), glutWireDodecahedron())
SHAPE(octahedron, 1.5, glutSolidOctahedron(), glutWireOctahedron())
SHAPE(tetrahedron, 1.5, glutSolidTetrahedron(), glutWireTetrahedron())
SHAPE(icosahedron, 1.5, glutSolidIcosahedron(), glutWireIcosahedron())
SHAPE(rhombic, 1.5, glutSolidRhombicDodecahedron(), glutWireRhombicDodecahedron())
SHAPE(sponge, 1.0, glutSolidSierpinskiSponge(3, sponge_offset, 1.5), glutWireSierpinskiSponge(3, sponge_offset, 1.5))
SHAPE(cylinder, 1.0, glutSolidCylinder(0.8, 1.6, 10, 3), glutWireCylinder(0.8, 1.6, 10, 3))
SHAPE(teapot, 1.0, glutSolidTeapot(1.0), glutWireTeapot(1.0))
SHAPE(teapot_b, 1.0, glutSolidTeapot(1.3), glutWireTeapot(1.3))
SHAPE(teacup, 1.0, glutSolidTeacup(2.0), glutWireTeacup(2.0))
SHAPE(teaspoon, 1.0, glutSolidTeaspoon(2.5), glutWireTeaspoon(2.5))
SHAPE(degenerate, 1.0,
      (glutSolidSphere(1.0, 0, 5), glutSolidCone(1.0, 1.0, 5, 0), glutSolidTorus(0.2, 1.0, 1, 5),
       glutSolidSierpinskiSponge(-1, sponge_offset, 1.0), glutSolidCube(0.0), glutSolidSphere(1.0, 1, 3)),
      (glutWireSphere(1.0, 0, 5), glutWireCone(1.0, 1.0, 5, 0), glutWireTorus(0.2, 1.0, 1, 5),
       glutWireSierpinskiSponge(-1, sponge_offset, 1.0), glutWireCube(0.0), glutWireSphere(1.0, 1, 3)))

SHAPE(sphere_wrap, 1.0, glutSolidSphere(1.2, 300, 300), glutWireSphere(1.2, 300, 300))
SHAPE(odd, 1.0,
      (glutSolidCone(0.6, -1.5, 7, 2), glutSolidTorus(1.0, 0.5, 5, 7), glutSolidCube(-1.0),
       glutSolidCylinder(0.5, -1.0, 6, 1), glutSolidTeapot(0.0), glutSolidTeacup(-1.0)),
      (glutWireCone(0.6, -1.5, 7, 2), glutWireTorus(1.0, 0.5, 5, 7), glutWireCube(-1.0),
       glutWireCylinder(0.5, -1.0, 6, 1), glutWireTeapot(0.0), glutWireTeacup(-1.0)))

struct shape { const char *name; float scale; void (*solid)(void); void (*wire)(void); };
#define ROW(name, scale) { #name, scale, solid_##name, wire_##name }
static const struct shape shapes[] = {
    ROW(sphere, 1.0f), ROW(sphere_thin, 1.0f), ROW(cube, 1.0f), ROW(cone, 1.0f), ROW(torus, 1.0f),
    ROW(dodecahedron, 1.0f), ROW(octahedron, 1.5f), ROW(tetrahedron, 1.5f), ROW(icosahedron, 1.5f),
    ROW(rhombic, 1.5f), ROW(sponge, 1.0f), ROW(cylinder, 1.0f), ROW(teapot, 1.0f), ROW(teapot_b, 1.0f),
    ROW(teacup, 1.0f), ROW(teaspoon, 1.0f), ROW(degenerate, 1.0f), ROW(sphere_wrap, 1.0f), ROW(odd, 1.0f),
};

static void setup(int mode)
{
    static const GLfloat light_pos[4] = {2.0f, 3.0f, 4.0f, 1.0f};
    static const GLfloat diffuse[4] = {0.8f, 0.5f, 0.3f, 1.0f};
    static const GLfloat back[4] = {0.2f, 0.6f, 0.9f, 1.0f};
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static GLubyte checker[8 * 8 * 4];
    int i;

    glViewport(0, 0, W, H);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 3.0, 12.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glTranslatef(0.0f, 0.0f, -6.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
    glColor3f(0.85f, 0.55f, 0.35f);
    glShadeModel(mode == 2 ? GL_FLAT : GL_SMOOTH);
    if (mode >= 1 && mode <= 4) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_NORMALIZE);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
        glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    } else {
        glDisable(GL_LIGHTING);
    }
    if (mode == 4) {
        for (i = 0; i < 64; i++) {
            int on = ((i % 8) + (i / 8)) % 2;
            checker[4 * i + 0] = on ? 255 : 40;
            checker[4 * i + 1] = on ? 255 : 90;
            checker[4 * i + 2] = on ? 255 : 160;
            checker[4 * i + 3] = 255;
        }
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glEnable(GL_TEXTURE_2D);
    } else {
        glDisable(GL_TEXTURE_2D);
    }
    glPolygonMode(GL_FRONT_AND_BACK, mode == 5 ? GL_LINE : GL_FILL);
    /* Mode 7: a colour array the program left enabled colours the shape (freeglut leaves it alone). */
    if (mode == 7) {
        static GLfloat colors[COLORS * 4];
        for (i = 0; i < COLORS; i++) {
            colors[4 * i + 0] = (float)((i * 37) % 256) / 255.0f;
            colors[4 * i + 1] = (float)((i * 91) % 256) / 255.0f;
            colors[4 * i + 2] = (float)((i * 13) % 256) / 255.0f;
            colors[4 * i + 3] = 1.0f;
        }
        glColorPointer(4, GL_FLOAT, 0, colors);
        glEnableClientState(GL_COLOR_ARRAY);
    } else {
        glDisableClientState(GL_COLOR_ARRAY);
    }
    /* The current normal and texture coordinate, and a vertex array enabled before: freeglut leaves the first
     * two as they are (array draws) and the array disabled. */
    glNormal3f(0.1f, 0.2f, 0.3f);
    glTexCoord2f(0.3f, 0.6f);
    glEnableClientState(GL_VERTEX_ARRAY);
}

static void record(const char *name)
{
    GLfloat n[4], t[4];
    GLenum err = glGetError();
    char path[4096];
    static GLubyte pixels[W * H * 4];
    FILE *f;

    glGetFloatv(GL_CURRENT_NORMAL, n);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
    fprintf(state, "%s %d %d %d %.9g %.9g %.9g %.9g %.9g 0x%x\n", name, glIsEnabled(GL_VERTEX_ARRAY),
            glIsEnabled(GL_NORMAL_ARRAY), glIsEnabled(GL_TEXTURE_COORD_ARRAY), n[0], n[1], n[2], t[0], t[1], err);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    snprintf(path, sizeof path, "%s/%s.rgba", outdir, name);
    f = fopen(path, "wb");
    if (!f || fwrite(pixels, 1, sizeof pixels, f) != sizeof pixels) {
        fprintf(stderr, "cannot write %s\n", path);
        exit(1);
    }
    fclose(f);
}

static void display(void)
{
    size_t s;
    int mode, solid;
    char name[256];

    fprintf(state, "renderer %s\n", (const char *)glGetString(GL_RENDERER));
    for (s = 0; s < sizeof shapes / sizeof shapes[0]; s++)
        for (solid = 1; solid >= 0; solid--)
            for (mode = 0; mode < MODES; mode++) {
                void (*draw)(void) = solid ? shapes[s].solid : shapes[s].wire;
                setup(mode);
                glScalef(shapes[s].scale, shapes[s].scale, shapes[s].scale);
                if (mode == 3) {
                    glNewList(1, GL_COMPILE);
                    draw();
                    glEndList();
                    glNormal3f(-0.3f, 0.5f, 0.7f);
                    glCallList(1);
                } else if (mode == 6) {
                    glNewList(1, GL_COMPILE_AND_EXECUTE);
                    draw();
                    glEndList();
                } else {
                    draw();
                }
                snprintf(name, sizeof name, "%s_%s_%d", shapes[s].name, solid ? "solid" : "wire", mode);
                record(name);
            }
    fclose(state);
    exit(0);
}

int main(int argc, char **argv)
{
    char path[4096];
    if (argc < 2) {
        fprintf(stderr, "usage: %s OUTDIR\n", argv[0]);
        return 2;
    }
    outdir = argv[1];
    snprintf(path, sizeof path, "%s/state.txt", outdir);
    state = fopen(path, "w");
    if (!state) {
        fprintf(stderr, "cannot write %s\n", path);
        return 1;
    }
    glutInit(&argc, argv);
#ifdef USE_OSMESA
    {
        /* Diagnosis only: freeglut's shapes drawn into an OSMesa context (link -lOSMesa or -lsoftgl before
         * -lglut, so that freeglut's gl* calls reach that library), the image read back from it. */
        static GLubyte buffer[W * H * 4];
        OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
        if (!c || !OSMesaMakeCurrent(c, buffer, GL_UNSIGNED_BYTE, W, H)) {
            fprintf(stderr, "no OSMesa context\n");
            return 1;
        }
        display();
    }
#endif
    glutInitWindowSize(W, H);
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
    glutCreateWindow("shapes_check");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
