/*
 * single_reshape.c: a single-buffered window (GLUT_SINGLE, glFlush, no glutSwapBuffers) in the style of the OpenGL
 * Programming Guide's first example, whose reshape callback keeps the square square with gluOrtho2D; two reshape
 * events redraw it at new sizes. Each frame is the front buffer after the display callback returns. The window status
 * callback prints the state it is given at the start.
 *
 * glut-test: frames=10 events=1:reshape:200,100;2:reshape:90,160
 */
#include <GL/glut.h>
#include <stdio.h>

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_POLYGON);
    glVertex3f(0.25f, 0.25f, 0.0f);
    glVertex3f(0.75f, 0.25f, 0.0f);
    glVertex3f(0.75f, 0.75f, 0.0f);
    glVertex3f(0.25f, 0.75f, 0.0f);
    glEnd();
    glColor3f(0.9f, 0.3f, 0.2f);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.0f, 0.0f);
    glVertex2f(0.2f, 0.0f);
    glVertex2f(0.0f, 0.2f);
    glEnd();
    glFlush();
}

static void reshape(int w, int h)
{
    printf("reshape %d %d\n", w, h);
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        gluOrtho2D(0.0, 1.0, 0.5 - 0.5 * h / w, 0.5 + 0.5 * h / w);
    else
        gluOrtho2D(0.5 - 0.5 * w / h, 0.5 + 0.5 * w / h, 0.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void window_status(int state)
{
    printf("window status %d\n", state);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(120, 120);
    glutInitWindowPosition(100, 100);
    glutCreateWindow("single_reshape");
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutWindowStatusFunc(window_status);
    glutMainLoop();
    return 0;
}
