/*
 * timers.c: timer order and leaving the loop. Timers registered with different delays (two with the same due time,
 * which run in registration order, one registered from inside a timer), an idle callback that counts the
 * iterations and removes itself, glutLeaveMainLoop from a timer with GLUT_ACTION_ON_WINDOW_CLOSE set to
 * GLUT_ACTION_CONTINUE_EXECUTION, so glutMainLoop returns and main goes on (it prints and returns 0). Each timer
 * moves a bar and posts a redisplay; every frame prints the clock.
 *
 * glut-test: frames=40 tick=25
 */
#include <GL/freeglut.h>
#include <stdio.h>

static int bars, idles;

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    for (int i = 0; i < bars; i++) {
        glColor3f(0.2f + 0.1f * i, 0.8f - 0.1f * i, 0.5f);
        glRectf(-0.9f + 0.22f * i, -0.8f, -0.75f + 0.22f * i, -0.8f + 0.2f * (i + 1));
    }
    glutSwapBuffers();
    printf("display at %d with %d bars\n", glutGet(GLUT_ELAPSED_TIME), bars);
}

static void later(int value)
{
    printf("later %d at %d\n", value, glutGet(GLUT_ELAPSED_TIME));
    bars++;
    glutPostRedisplay();
}

static void leave(int value)
{
    printf("leave %d at %d\n", value, glutGet(GLUT_ELAPSED_TIME));
    glutLeaveMainLoop();
}

static void first(int value)
{
    printf("first %d at %d\n", value, glutGet(GLUT_ELAPSED_TIME));
    bars++;
    glutPostRedisplay();
    /* Registered from a timer: due 50 ms from now. */
    glutTimerFunc(50, later, 100 + value);
}

static void idle(void)
{
    if (++idles == 3) {
        printf("idle removes itself at %d\n", glutGet(GLUT_ELAPSED_TIME));
        glutIdleFunc(NULL);
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_CONTINUE_EXECUTION);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(100, 80);
    glutCreateWindow("timers");
    glClearColor(0.1f, 0.1f, 0.1f, 0.0f);
    glutDisplayFunc(display);
    glutTimerFunc(100, later, 1);
    glutTimerFunc(25, first, 2);
    glutTimerFunc(100, later, 3);
    glutTimerFunc(0, first, 4);
    glutTimerFunc(260, leave, 5);
    glutTimerFunc(400, later, 6);
    glutIdleFunc(idle);
    printf("clock before the loop %d\n", glutGet(GLUT_ELAPSED_TIME));
    glutMainLoop();
    printf("glutMainLoop returned, %d bars, %d idles\n", bars, idles);
    return 0;
}
