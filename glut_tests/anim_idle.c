/*
 * anim_idle.c: animation from the idle callback, timed by glutGet(GLUT_ELAPSED_TIME): a smooth-shaded triangle
 * fan turns at 90 degrees a second and a lit sphere bobs up and down, whatever the frame rate; the idle callback
 * posts a redisplay only when the angle has changed by at least 5 degrees.
 *
 * glut-test: frames=6 tick=30
 */
#include <GL/glut.h>
#include <math.h>
#include <stdio.h>

static float angle, shown_angle = -1000.0f;

static void display(void)
{
    static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f}, green[] = {0.3f, 0.9f, 0.4f, 1.0f};
    float t = glutGet(GLUT_ELAPSED_TIME) / 1000.0f;
    shown_angle = angle;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_LIGHTING);
    glPushMatrix();
    glRotatef(angle, 0.0f, 0.0f, 1.0f);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(0.0f, 0.0f);
    for (int i = 0; i <= 6; i++) {
        float a = i * 3.14159265f / 3.0f;
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0.5f);
        glVertex2f(1.2f * cosf(a), 1.2f * sinf(a));
    }
    glEnd();
    glPopMatrix();
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glPushMatrix();
    glTranslatef(0.0f, 0.8f * sinf(t * 6.0f), 0.5f);
    glutSolidSphere(0.35, 16, 12);
    glPopMatrix();
    glutSwapBuffers();
    printf("t=%.3f angle=%.1f\n", t, angle);
}

static void idle(void)
{
    angle = glutGet(GLUT_ELAPSED_TIME) * 0.09f;
    if (fabsf(angle - shown_angle) >= 5.0f) glutPostRedisplay();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.5 * w / h, 1.5 * w / h, -1.5, 1.5, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    static const GLfloat position[] = {0.5f, 1.0f, 1.0f, 0.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(120, 100);
    glutCreateWindow("anim_idle");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glClearColor(0.0f, 0.0f, 0.2f, 0.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
