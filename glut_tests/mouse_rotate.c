/*
 * mouse_rotate.c: mouse-driven rotation. Dragging with the left button turns a wire teapot inside a solid ring
 * (glutMouseFunc + glutMotionFunc), dragging with the middle button moves it nearer or farther, and the passive
 * motion callback moves a crosshair drawn in window coordinates; a reshape at the end redraws at a new size.
 *
 * glut-test: frames=20 events=1:passive:30,40;2:mouse:left:down:50,50;3:motion:70,55;4:motion:90,70;5:mouse:left:up:90,70;6:mouse:middle:down:60,60;7:motion:60,40;8:mouse:middle:up:60,40;9:passive:100,20;10:reshape:150,110
 */
#include <GL/glut.h>
#include <stdio.h>

static int width, height, last_x, last_y, button = -1, cross_x = -10, cross_y = -10;
static float yaw, pitch, distance = 6.0f;

static void display(void)
{
    static const GLfloat gold[] = {0.9f, 0.7f, 0.2f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)width / height, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -distance);
    glRotatef(pitch, 1.0f, 0.0f, 0.0f);
    glRotatef(yaw, 0.0f, 1.0f, 0.0f);
    glDisable(GL_LIGHTING);
    glColor3f(0.6f, 0.9f, 1.0f);
    glutWireTeapot(0.9);
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
    glRotatef(90.0f, 1.0f, 0.0f, 0.0f);
    glutSolidTorus(0.08, 1.6, 8, 32);
    /* The crosshair, in window coordinates (y down as GLUT reports it). */
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, width, height, 0.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0f, 0.3f, 0.3f);
    glBegin(GL_LINES);
    glVertex2f(cross_x - 5.0f + 0.5f, cross_y + 0.5f);
    glVertex2f(cross_x + 6.0f + 0.5f, cross_y + 0.5f);
    glVertex2f(cross_x + 0.5f, cross_y - 5.0f + 0.5f);
    glVertex2f(cross_x + 0.5f, cross_y + 6.0f + 0.5f);
    glEnd();
    glEnable(GL_DEPTH_TEST);
    glutSwapBuffers();
    printf("yaw %.0f pitch %.0f distance %.2f cross %d,%d size %dx%d\n", yaw, pitch, distance, cross_x, cross_y,
           width, height);
}

static void mouse(int b, int state, int x, int y)
{
    if (state == GLUT_DOWN) {
        button = b;
        last_x = x;
        last_y = y;
    } else {
        button = -1;
    }
    glutPostRedisplay();
}

static void motion(int x, int y)
{
    if (button == GLUT_LEFT_BUTTON) {
        yaw += (x - last_x) * 1.5f;
        pitch += (y - last_y) * 1.5f;
    } else if (button == GLUT_MIDDLE_BUTTON) {
        distance += (y - last_y) * 0.05f;
    }
    last_x = x;
    last_y = y;
    glutPostRedisplay();
}

static void passive(int x, int y)
{
    cross_x = x;
    cross_y = y;
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    width = w;
    height = h;
    glViewport(0, 0, w, h);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(140, 120);
    glutCreateWindow("mouse_rotate");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glClearColor(0.05f, 0.05f, 0.15f, 0.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutPassiveMotionFunc(passive);
    glutMainLoop();
    return 0;
}
