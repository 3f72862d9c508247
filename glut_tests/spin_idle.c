/*
 * spin_idle.c: the OpenGL Programming Guide's double-buffered spinning square: the left mouse button starts the
 * spin (glutIdleFunc), the right one stops it (glutIdleFunc(NULL)). With the events below the square spins for
 * three frames, stops, waits, spins once more and stops: the loop then ends because nothing more can happen.
 *
 * glut-test: frames=50 events=1:mouse:left:down:10,10;4:mouse:right:down:10,10;6:mouse:left:down:10,10;7:mouse:right:down:10,10
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static GLfloat spin = 0.0f;

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glPushMatrix();
    glRotatef(spin, 0.0f, 0.0f, 1.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRectf(-25.0f, -25.0f, 25.0f, 25.0f);
    glPopMatrix();
    glutSwapBuffers();
    printf("spin %.0f at %d\n", spin, glutGet(GLUT_ELAPSED_TIME));
}

static void spin_display(void)
{
    spin = spin + 12.0f;
    if (spin > 360.0f) spin = spin - 360.0f;
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-50.0, 50.0, -50.0, 50.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void mouse(int button, int state, int x, int y)
{
    (void)x; (void)y;
    switch (button) {
    case GLUT_LEFT_BUTTON:
        if (state == GLUT_DOWN) glutIdleFunc(spin_display);
        break;
    case GLUT_MIDDLE_BUTTON:
    case GLUT_RIGHT_BUTTON:
        if (state == GLUT_DOWN) glutIdleFunc(NULL);
        break;
    default:
        break;
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(120, 120);
    glutInitWindowPosition(100, 100);
    glutCreateWindow(argv[0]);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glShadeModel(GL_FLAT);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMouseFunc(mouse);
    glutMainLoop();
    return 0;
}
