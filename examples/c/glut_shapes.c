/* GLUT's shapes as a GLUT program: the fourteen solids of GLUT 3.7 and freeglut, lit, in a 5 x 3 grid (the last
 * cell wireframe teapot), each named in bitmap text. A plain GLUT program; the gallery runs it on softgl's headless
 * GLUT (SOFTGL_GLUT_OUTPUT names the frame's file); tests/glut_compare.rs compares it with freeglut.
 * glut-test: frames=1
 */
#include <GL/freeglut.h>

#define W 900
#define H 560
#define CW (W / 5)
#define CH (H / 3)

static void shape(int i) {
    static double offset[3] = {0, 0, 0};
    switch (i) {
    case 0: glutSolidSphere(0.8, 24, 16); break;
    case 1: glutSolidCube(1.1); break;
    case 2: glutSolidCone(0.7, 1.2, 20, 6); break;
    case 3: glutSolidTorus(0.25, 0.6, 16, 28); break;
    case 4: glScaled(0.45, 0.45, 0.45); glutSolidDodecahedron(); break;
    case 5: glScaled(0.8, 0.8, 0.8); glutSolidOctahedron(); break;
    case 6: glScaled(0.8, 0.8, 0.8); glutSolidTetrahedron(); break;
    case 7: glScaled(0.8, 0.8, 0.8); glutSolidIcosahedron(); break;
    case 8: glScaled(0.7, 0.7, 0.7); glutSolidRhombicDodecahedron(); break;
    case 9: glutSolidSierpinskiSponge(3, offset, 0.8); break;
    case 10: glutSolidCylinder(0.5, 1.1, 20, 4); break;
    case 11: glutSolidTeapot(0.6); break;
    case 12: glutSolidTeacup(1.1); break;
    case 13: glutSolidTeaspoon(2.4); break;
    default: glutWireTeapot(0.6); break;
    }
}

static const char *names[15] = {"sphere", "cube", "cone", "torus", "dodecahedron", "octahedron", "tetrahedron",
                                "icosahedron", "rhombic dodecahedron", "Sierpinski sponge", "cylinder", "teapot",
                                "teacup", "teaspoon", "wire teapot"};

static void display(void) {
    glClearColor(0.95f, 0.95f, 0.92f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLfloat pos[] = {2, 3, 4, 0};
    GLfloat diffuse[] = {0.35f, 0.55f, 0.8f, 1}, spec[] = {0.6f, 0.6f, 0.6f, 1};
    for (int i = 0; i < 15; i++) {
        int col = i % 5, row = i / 5;
        glViewport(col * CW, (2 - row) * CH + 16, CW, CH - 16);
        glEnable(GL_DEPTH_TEST);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_NORMALIZE);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(35, (double)CW / (CH - 16), 1, 20);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);
        gluLookAt(0, 0, 4, 0, 0, 0, 0, 1, 0);
        glRotatef(25, 1, 0, 0);
        glRotatef(-30, 0, 1, 0);
        if (i == 2 || i == 10) glRotatef(-90, 1, 0, 0); /* cone and cylinder stand on their base */
        shape(i);
        glDisable(GL_LIGHTING);
        glDisable(GL_DEPTH_TEST);
        glViewport(col * CW, (2 - row) * CH, CW, 16);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluOrtho2D(0, CW, 0, 16);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glColor3f(0.1f, 0.1f, 0.1f);
        glRasterPos2i((CW - glutBitmapLength(GLUT_BITMAP_8_BY_13, (const unsigned char *)names[i])) / 2, 3);
        glutBitmapString(GLUT_BITMAP_8_BY_13, (const unsigned char *)names[i]);
    }
    glutSwapBuffers();
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(W, H);
    glutCreateWindow("glut_shapes");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
