/*
 * subwin.c: a double-buffered main window with two subwindows (glutCreateSubWindow), each with its own display,
 * keyboard and mouse callbacks. Keys and clicks sent to a subwindow change only it; a key in the main window
 * redraws both subwindows with glutPostWindowRedisplay. The main window's visibility and entry callbacks print.
 * Every window is drawn at the start, then only what the events touch: the run ends when nothing is left to do.
 *
 * glut-test: frames=40 events=1:key:a@2;2:mouse:left:down:10,10@3;3:key:x;4:mouse:left:down:5,5;5:key:b@2;5:key:c@3
 */
#include <GL/glut.h>
#include <stdio.h>

static int main_window, left_window, right_window;
static int left_colour, right_clicks, main_key;

static void main_display(void)
{
    glClearColor(0.25f, 0.25f, 0.3f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 0.8f, 0.2f);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.9f, -0.9f);
    glVertex2f(0.9f, -0.9f);
    glVertex2f(0.0f, -0.1f + 0.1f * main_key);
    glEnd();
    glutSwapBuffers();
    printf("main display (window %d)\n", glutGetWindow());
}

static void left_display(void)
{
    static const GLfloat colours[3][3] = {{0.8f, 0.1f, 0.1f}, {0.1f, 0.7f, 0.2f}, {0.2f, 0.3f, 0.9f}};
    glClearColor(colours[left_colour][0], colours[left_colour][1], colours[left_colour][2], 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRectf(-0.5f, -0.5f, 0.5f * (main_key + 1) - 0.4f, 0.5f);
    glutSwapBuffers();
    printf("left display (window %d) colour %d\n", glutGetWindow(), left_colour);
}

static void right_display(void)
{
    glClearColor(0.9f, 0.9f, 0.9f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.1f, 0.1f, 0.1f);
    glBegin(GL_LINES);
    for (int i = 0; i <= right_clicks + main_key; i++) {
        glVertex2f(-0.8f + 0.3f * i, -0.8f);
        glVertex2f(-0.8f + 0.3f * i, 0.8f);
    }
    glEnd();
    glutSwapBuffers();
    printf("right display (window %d) clicks %d\n", glutGetWindow(), right_clicks);
}

static void left_key(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    printf("left key %c in window %d\n", key, glutGetWindow());
    left_colour = (left_colour + 1) % 3;
    glutPostRedisplay();
}

static void right_key(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    printf("right key %c in window %d\n", key, glutGetWindow());
}

static void right_mouse(int button, int state, int x, int y)
{
    printf("right mouse %d %d at %d,%d in window %d\n", button, state, x, y, glutGetWindow());
    right_clicks++;
    glutPostRedisplay();
}

static void main_keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    printf("main key %c in window %d\n", key, glutGetWindow());
    main_key++;
    glutPostWindowRedisplay(left_window);
    glutPostWindowRedisplay(right_window);
}

static void main_mouse(int button, int state, int x, int y)
{
    printf("main mouse %d %d at %d,%d in window %d\n", button, state, x, y, glutGetWindow());
    glutPostRedisplay();
}

static void visibility(int state)
{
    printf("main visibility %d\n", state == GLUT_VISIBLE);
}

static void entry(int state)
{
    printf("main entry %d\n", state == GLUT_ENTERED);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(200, 150);
    main_window = glutCreateWindow("subwin");
    glutDisplayFunc(main_display);
    glutKeyboardFunc(main_keyboard);
    glutMouseFunc(main_mouse);
    glutVisibilityFunc(visibility);
    glutEntryFunc(entry);

    left_window = glutCreateSubWindow(main_window, 10, 10, 80, 60);
    glutDisplayFunc(left_display);
    glutKeyboardFunc(left_key);

    right_window = glutCreateSubWindow(main_window, 110, 10, 80, 60);
    glutDisplayFunc(right_display);
    glutKeyboardFunc(right_key);
    glutMouseFunc(right_mouse);
    printf("windows %d %d %d, current %d\n", main_window, left_window, right_window, glutGetWindow());
    glutMainLoop();
    return 0;
}
