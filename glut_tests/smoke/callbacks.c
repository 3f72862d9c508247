/* Prints the callbacks GLUT calls and what glutGet answers, for comparing softgl's GLUT with freeglut under
 * Xvfb (no input events: those are scripted only for softgl). With SMOKE_EXIT set it exits after three
 * displays of the main window (freeglut's loop never ends by itself). */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
static int win, sub, displays = 0;
static void show_get(const char *when) {
    static const struct { GLenum e; const char *n; } q[] = {
        {GLUT_WINDOW_WIDTH, "w"}, {GLUT_WINDOW_HEIGHT, "h"}, {GLUT_WINDOW_DEPTH_SIZE, "depth"},
        {GLUT_WINDOW_STENCIL_SIZE, "stencil"}, {GLUT_WINDOW_ALPHA_SIZE, "alpha"}, {GLUT_WINDOW_RED_SIZE, "red"},
        {GLUT_WINDOW_DOUBLEBUFFER, "double"}, {GLUT_WINDOW_ACCUM_RED_SIZE, "accum"},
        {GLUT_WINDOW_RGBA, "rgba"}, {GLUT_WINDOW_PARENT, "parent"}, {GLUT_WINDOW_NUM_CHILDREN, "children"},
        {GLUT_SCREEN_WIDTH, "sw"}, {GLUT_SCREEN_HEIGHT, "sh"}, {GLUT_INIT_WINDOW_WIDTH, "iw"},
        {GLUT_INIT_WINDOW_HEIGHT, "ih"}, {GLUT_INIT_DISPLAY_MODE, "imode"}, {GLUT_VERSION, "version"},
        {GLUT_DISPLAY_MODE_POSSIBLE, "possible"}, {GLUT_MENU_NUM_ITEMS, "items"}, {GLUT_INIT_STATE, "init"}};
    unsigned i;
    GLint bits;
    printf("%s win %d:", when, glutGetWindow());
    for (i = 0; i < sizeof q / sizeof q[0]; i++) printf(" %s=%d", q[i].n, glutGet(q[i].e));
    glGetIntegerv(GL_DEPTH_BITS, &bits);
    printf(" GL_DEPTH_BITS=%d", bits);
    glGetIntegerv(GL_STENCIL_BITS, &bits);
    printf(" GL_STENCIL_BITS=%d\n", bits);
}
static void reshape(int w, int h) { printf("reshape win %d %d %d\n", glutGetWindow(), w, h); glViewport(0, 0, w, h); }
static void visibility(int s) { printf("visibility win %d %d\n", glutGetWindow(), s); }
static void display(void) {
    printf("display win %d\n", glutGetWindow());
    glClearColor(0.2f, 0.4f, 0.6f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
    if (++displays == 3 && getenv("SMOKE_EXIT")) { fflush(stdout); exit(0); }
}
static void sub_display(void) {
    printf("display win %d\n", glutGetWindow());
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}
static void timer(int v) {
    printf("timer %d win %d\n", v, glutGetWindow());
    glutSetWindow(win);
    glutPostRedisplay();
    if (v < 3) glutTimerFunc(100, timer, v + 1);
}
static void menu(int v) { printf("menu %d\n", v); }
int main(int argc, char **argv) {
    int m, i;
    glutInit(&argc, argv);
    printf("argc %d:", argc);
    for (i = 0; i < argc; i++) printf(" %s", argv[i]);
    printf("\n");
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(320, 240);
    win = glutCreateWindow("callbacks");
    show_get("created");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutVisibilityFunc(visibility);
    m = glutCreateMenu(menu);
    glutAddMenuEntry("one", 1);
    glutAddMenuEntry("two", 2);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    printf("menu %d items %d\n", m, glutGet(GLUT_MENU_NUM_ITEMS));
    sub = glutCreateSubWindow(win, 10, 10, 100, 50);
    glutDisplayFunc(sub_display);
    show_get("sub");
    glutSetWindow(win);
    show_get("main");
    glutTimerFunc(100, timer, 1);
    fflush(stdout);
    glutMainLoop();
    return 0;
}
