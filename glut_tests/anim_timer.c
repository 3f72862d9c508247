/*
 * anim_timer.c: an animated scene driven by glutTimerFunc: every 40 ms the timer reads glutGet(GLUT_ELAPSED_TIME),
 * turns a lit torus and an orbiting cube by half a degree per millisecond elapsed, posts a redisplay and re-arms itself. Each frame
 * prints the time it was drawn at.
 *
 * glut-test: frames=5 tick=40
 */
#include <GL/glut.h>
#include <stdio.h>

static float angle;

static void display(void)
{
    static const GLfloat red[] = {0.9f, 0.2f, 0.1f, 1.0f}, blue[] = {0.2f, 0.4f, 0.9f, 1.0f};
    printf("frame at %d ms, angle %.1f\n", glutGet(GLUT_ELAPSED_TIME), angle);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(angle, 0.0f, 1.0f, 0.0f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glutSolidTorus(0.35, 1.0, 12, 24);
    glPopMatrix();
    glPushMatrix();
    glRotatef(-2.0f * angle, 0.0f, 0.0f, 1.0f);
    glTranslatef(1.8f, 0.0f, 0.0f);
    glRotatef(3.0f * angle, 1.0f, 1.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    glutSolidCube(0.6);
    glPopMatrix();
    glutSwapBuffers();
}

static void tick(int value)
{
    angle = glutGet(GLUT_ELAPSED_TIME) * 0.5f;
    glutPostRedisplay();
    glutTimerFunc(40, tick, value + 1);
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
    static const GLfloat position[] = {1.0f, 2.0f, 3.0f, 0.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(200, 150);
    glutCreateWindow("anim_timer");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glClearColor(0.1f, 0.1f, 0.1f, 0.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutTimerFunc(40, tick, 0);
    glutMainLoop();
    return 0;
}
