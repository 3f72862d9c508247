/* Prints every callback softgl's headless GLUT calls for a scripted run (SOFTGL_GLUT_EVENTS), with the clock,
 * the current window and the modifiers, for tests/glut_c.rs. Two windows (the second a subwindow), a menu with
 * a submenu on the right button, a timer chain and an idle callback that stops after three calls. */
#include <GL/freeglut.h>
#include <stdio.h>
static int win, sub, idles = 0;
#define T glutGet(GLUT_ELAPSED_TIME)
static void display(void) {
    printf("%d display %d\n", T, glutGetWindow());
    glClearColor(0, 0.5f, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}
static void sub_display(void) {
    printf("%d display %d\n", T, glutGetWindow());
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
}
static void reshape(int w, int h) { printf("%d reshape %d %dx%d\n", T, glutGetWindow(), w, h); glViewport(0, 0, w, h); }
static void keyboard(unsigned char k, int x, int y) { printf("%d key %d %c %d,%d mods %d\n", T, glutGetWindow(), k, x, y, glutGetModifiers()); }
static void keyup(unsigned char k, int x, int y) { printf("%d keyup %c %d,%d\n", T, k, x, y); }
static void special(int k, int x, int y) { printf("%d special %d %d,%d mods %d\n", T, k, x, y, glutGetModifiers()); }
static void mouse(int b, int s, int x, int y) { printf("%d mouse %d %d %d,%d mods %d\n", T, b, s, x, y, glutGetModifiers()); }
static void motion(int x, int y) { printf("%d motion %d,%d\n", T, x, y); }
static void passive(int x, int y) { printf("%d passive %d,%d\n", T, x, y); }
static void entry(int s) { printf("%d entry %d %d\n", T, glutGetWindow(), s); }
static void status(int s) { printf("%d status %d %d\n", T, glutGetWindow(), s); }
static void menu(int v) { printf("%d menu %d value %d\n", T, glutGetMenu(), v); }
static void menu_status(int s, int x, int y) { printf("%d menustatus %d %d,%d\n", T, s, x, y); }
static void timer(int v) {
    printf("%d timer %d win %d\n", T, v, glutGetWindow());
    if (v < 3) glutTimerFunc(30, timer, v + 1);
}
static void idle(void) {
    printf("%d idle\n", T);
    if (++idles == 3) glutIdleFunc(NULL);
    glutPostWindowRedisplay(win);
}
int main(int argc, char **argv) {
    int sm, m;
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(64, 48);
    win = glutCreateWindow("events");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutKeyboardUpFunc(keyup);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutPassiveMotionFunc(passive);
    glutEntryFunc(entry);
    glutWindowStatusFunc(status);
    glutMenuStatusFunc(menu_status);
    sm = glutCreateMenu(menu);
    glutAddMenuEntry("sub one", 11);
    glutAddMenuEntry("sub two", 12);
    m = glutCreateMenu(menu);
    glutAddMenuEntry("one", 1);
    glutAddSubMenu("more", sm);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    printf("menus %d %d\n", sm, m);
    glutInitDisplayMode(GLUT_RGBA | GLUT_SINGLE);
    sub = glutCreateSubWindow(win, 4, 4, 16, 8);
    glutDisplayFunc(sub_display);
    printf("windows %d %d\n", win, sub);
    glutSetWindow(win);
    glutTimerFunc(30, timer, 1);
    glutIdleFunc(idle);
    fflush(stdout);
    glutMainLoop();
    return 0;
}
