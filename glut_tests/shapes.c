/*
 * shapes.c: all fourteen freeglut shapes, solid (top two rows) and wire (bottom two rows), in a 7 x 4 grid, lit with
 * one light and GL_COLOR_MATERIAL; `l` toggles the lighting (the second frame is unlit, coloured by glColor alone).
 *
 * glut-test: frames=2 events=1:key:l
 */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>

static int lit = 1;
static double sponge_offset[3] = {0.0, 0.0, 0.0};

static void shape(int i, int solid)
{
    switch (i) {
    case 0: if (solid) glutSolidCube(1.0); else glutWireCube(1.0); break;
    case 1: if (solid) glutSolidSphere(0.7, 16, 12); else glutWireSphere(0.7, 12, 8); break;
    case 2: if (solid) glutSolidCone(0.6, 1.2, 16, 4); else glutWireCone(0.6, 1.2, 12, 4); break;
    case 3: if (solid) glutSolidTorus(0.2, 0.5, 10, 20); else glutWireTorus(0.2, 0.5, 8, 16); break;
    case 4:
        glScalef(0.45f, 0.45f, 0.45f);
        if (solid) glutSolidDodecahedron(); else glutWireDodecahedron();
        break;
    case 5:
        glScalef(0.75f, 0.75f, 0.75f);
        if (solid) glutSolidOctahedron(); else glutWireOctahedron();
        break;
    case 6:
        glScalef(0.55f, 0.55f, 0.55f);
        if (solid) glutSolidTetrahedron(); else glutWireTetrahedron();
        break;
    case 7:
        glScalef(0.75f, 0.75f, 0.75f);
        if (solid) glutSolidIcosahedron(); else glutWireIcosahedron();
        break;
    case 8:
        glScalef(0.7f, 0.7f, 0.7f);
        if (solid) glutSolidRhombicDodecahedron(); else glutWireRhombicDodecahedron();
        break;
    case 9:
        if (solid) glutSolidSierpinskiSponge(2, sponge_offset, 0.8);
        else glutWireSierpinskiSponge(2, sponge_offset, 0.8);
        break;
    case 10: if (solid) glutSolidTeapot(0.5); else glutWireTeapot(0.5); break;
    case 11: if (solid) glutSolidTeacup(1.0); else glutWireTeacup(1.0); break;
    case 12: if (solid) glutSolidTeaspoon(1.4); else glutWireTeaspoon(1.4); break;
    case 13:
        glTranslatef(0.0f, 0.0f, -0.5f);
        if (solid) glutSolidCylinder(0.5, 1.0, 16, 3); else glutWireCylinder(0.5, 1.0, 12, 3);
        break;
    }
}

static void display(void)
{
    static const GLfloat colours[7][3] = {
        {0.9f, 0.3f, 0.2f}, {0.3f, 0.8f, 0.3f}, {0.3f, 0.4f, 0.9f}, {0.9f, 0.8f, 0.2f},
        {0.8f, 0.3f, 0.8f}, {0.2f, 0.8f, 0.8f}, {0.9f, 0.9f, 0.9f},
    };
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (lit) glEnable(GL_LIGHTING); else glDisable(GL_LIGHTING);
    for (int i = 0; i < 28; i++) {
        int col = i % 7, row = i / 7;
        int solid = row < 2;
        int which = (row % 2) * 7 + col;
        glPushMatrix();
        glTranslatef(-6.0f + 2.0f * col, 3.0f - 2.0f * row, 0.0f);
        glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
        glRotatef(-30.0f + 10.0f * col, 0.0f, 1.0f, 0.0f);
        glColor3fv(colours[(col + row) % 7]);
        shape(which, solid);
        glPopMatrix();
    }
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-7.0, 7.0, -4.0 * h / w * 7.0 / 4.0, 4.0 * h / w * 7.0 / 4.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    switch (key) {
    case 'l': lit = !lit; glutPostRedisplay(); break;
    case 27: exit(0);
    }
}

int main(int argc, char **argv)
{
    static const GLfloat position[] = {2.0f, 3.0f, 5.0f, 0.0f};
    static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(350, 200);
    glutCreateWindow("shapes");
    glClearColor(0.15f, 0.15f, 0.2f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
