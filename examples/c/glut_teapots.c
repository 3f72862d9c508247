/* The shininess table as a GLUT program: eight teapots of one plastic material whose specular exponent grows from
 * 1 to 128, each labelled with its exponent in bitmap text, under a title in the mono stroke font. A plain GLUT program
 * (glutInit ... glutMainLoop); the gallery runs it on softgl's headless GLUT, which writes the frame to a file
 * (SOFTGL_GLUT_OUTPUT), and it runs as well in a window on freeglut (tests/glut_compare.rs compares the two).
 * glut-test: frames=1
 */
#include <GL/glut.h>
#include <stdio.h>

#define W 800
#define H 440

static const float shininess[8] = {1, 5, 10, 20, 40, 64, 96, 128};

static void text(float x, float y, void *font, const char *s) {
    glRasterPos2f(x, y);
    for (; *s; s++) glutBitmapCharacter(font, *s);
}

static void display(void) {
    glClearColor(0.12f, 0.12f, 0.16f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    GLfloat pos[] = {-3, 4, 6, 0}, white[] = {1, 1, 1, 1}, dim[] = {0.15f, 0.15f, 0.15f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, dim);
    GLfloat diffuse[] = {0.7f, 0.15f, 0.1f, 1}, ambient[] = {0.3f, 0.05f, 0.05f, 1}, spec[] = {0.8f, 0.8f, 0.8f, 1};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    for (int i = 0; i < 8; i++) {
        int col = i % 4, row = i / 4;
        glViewport(col * (W / 4), (1 - row) * 180 + 20, W / 4, 180);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(30, (double)(W / 4) / 180, 1, 20);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        gluLookAt(0, 1.2, 5, 0, 0, 0, 0, 1, 0);
        glMaterialf(GL_FRONT, GL_SHININESS, shininess[i]);
        glutSolidTeapot(0.9);
        /* The label, in window coordinates of this cell. */
        glDisable(GL_LIGHTING);
        glDisable(GL_DEPTH_TEST);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluOrtho2D(0, W / 4, 0, 180);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        char label[32];
        snprintf(label, sizeof label, "shininess %g", shininess[i]);
        glColor3f(0.9f, 0.9f, 0.75f);
        text(60, 12, GLUT_BITMAP_HELVETICA_12, label);
        glEnable(GL_LIGHTING);
        glEnable(GL_DEPTH_TEST);
    }
    /* The title: a stroke font, scaled from its 119-unit height. */
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, W, 0, H);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1, 1, 1);
    glTranslatef(20, H - 36, 0);
    glScalef(0.16f, 0.16f, 1);
    for (const char *s = "Shininess, the specular exponent"; *s; s++) glutStrokeCharacter(GLUT_STROKE_MONO_ROMAN, *s);
    glLoadIdentity();
    glColor3f(0.7f, 0.7f, 0.7f);
    text(20, 4, GLUT_BITMAP_HELVETICA_12, "glutSolidTeapot, one light, Blinn-Phong: the highlight narrows as n grows");
    glFlush();
}

int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE | GLUT_DEPTH);
    glutInitWindowSize(W, H);
    glutCreateWindow("glut_teapots");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
