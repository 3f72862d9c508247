/*
 * menus.c: pop-up menus. The right button has a main menu with a colour submenu, a shape submenu, a wireframe
 * entry whose label glutChangeToMenuEntry flips, an entry the program removes, and Quit; the left button has a
 * small menu of its own. The callbacks print glutGetMenu and the value; the menu status callback prints when a
 * menu is in use.
 *
 * glut-test: frames=30 events=1:menu:right:1/2;2:menu:right:2/3;3:menu:right:3;4:menu:left:2;5:menu:right:2/5;6:menu:right:3;7:menu:right:4;8:menu:left:1;9:menu:right:4
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static int main_menu, colour_menu, shape_menu, left_menu, swatch;
static int shape = 0, wire = 0, colour = 0;
static float scale = 1.0f;

static void display(void)
{
    static const GLfloat colours[3][4] = {{0.9f, 0.2f, 0.2f, 1.0f}, {0.2f, 0.9f, 0.3f, 1.0f}, {0.3f, 0.4f, 1.0f, 1.0f}};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, colours[colour]);
    glColor4fv(colours[colour]);
    if (wire) glDisable(GL_LIGHTING); else glEnable(GL_LIGHTING);
    glPushMatrix();
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);
    glScalef(scale, scale, scale);
    switch (shape) {
    case 0: if (wire) glutWireCube(1.2); else glutSolidCube(1.2); break;
    case 1: if (wire) glutWireSphere(0.8, 14, 10); else glutSolidSphere(0.8, 14, 10); break;
    case 2: if (wire) glutWireCone(0.7, 1.4, 14, 4); else glutSolidCone(0.7, 1.4, 14, 4); break;
    case 3: if (wire) glutWireTorus(0.25, 0.6, 10, 18); else glutSolidTorus(0.25, 0.6, 10, 18); break;
    case 4: if (wire) glutWireTeapot(0.7); else glutSolidTeapot(0.7); break;
    }
    glPopMatrix();
    glutSwapBuffers();
}

/* A subwindow made after the menus, showing the colour: freeglut gives each menu a window id, so it is not 2. */
static void swatch_display(void)
{
    static const GLfloat colours[3][3] = {{0.9f, 0.2f, 0.2f}, {0.2f, 0.9f, 0.3f}, {0.3f, 0.4f, 1.0f}};
    glClearColor(colours[colour][0], colours[colour][1], colours[colour][2], 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

static void colour_chosen(int value)
{
    printf("colour menu %d value %d window %d\n", glutGetMenu() == colour_menu, value, glutGetWindow());
    colour = value;
    glutPostRedisplay();
    glutPostWindowRedisplay(swatch);
}

static void shape_chosen(int value)
{
    printf("shape menu %d value %d\n", glutGetMenu() == shape_menu, value);
    shape = value;
    glutPostRedisplay();
}

static void main_chosen(int value)
{
    printf("main menu %d value %d items %d\n", glutGetMenu() == main_menu, value, glutGet(GLUT_MENU_NUM_ITEMS));
    switch (value) {
    case 1:
        wire = !wire;
        glutChangeToMenuEntry(3, wire ? "Solid" : "Wireframe", 1);
        break;
    case 2:
        glutRemoveMenuItem(4);
        break;
    case 99:
        printf("quit\n");
        exit(0);
    }
    glutPostRedisplay();
}

static void left_chosen(int value)
{
    printf("left menu %d value %d\n", glutGetMenu() == left_menu, value);
    scale = value == 1 ? 0.6f : 1.3f;
    glutPostRedisplay();
}

static void status(int state, int x, int y)
{
    (void)x; (void)y;
    printf("menu status %s\n", state == GLUT_MENU_IN_USE ? "in use" : "not in use");
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.5 * w / h, 1.5 * w / h, -1.5, 1.5, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(130, 110);
    glutCreateWindow("menus");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glClearColor(0.3f, 0.3f, 0.3f, 0.0f);

    colour_menu = glutCreateMenu(colour_chosen);
    glutAddMenuEntry("Red", 0);
    glutAddMenuEntry("Green", 1);
    glutAddMenuEntry("Blue", 2);
    shape_menu = glutCreateMenu(shape_chosen);
    glutAddMenuEntry("Cube", 0);
    glutAddMenuEntry("Sphere", 1);
    glutAddMenuEntry("Cone", 2);
    glutAddMenuEntry("Torus", 3);
    glutAddMenuEntry("Teapot", 4);
    main_menu = glutCreateMenu(main_chosen);
    glutAddSubMenu("Colour", colour_menu);
    glutAddSubMenu("Shape", shape_menu);
    glutAddMenuEntry("Wireframe", 1);
    glutAddMenuEntry("Remove me", 2);
    glutAddMenuEntry("Quit", 99);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    left_menu = glutCreateMenu(left_chosen);
    glutAddMenuEntry("Small", 1);
    glutAddMenuEntry("Large", 2);
    glutAttachMenu(GLUT_LEFT_BUTTON);
    printf("menus %d %d %d %d current %d\n", colour_menu, shape_menu, main_menu, left_menu, glutGetMenu());

    glutMenuStatusFunc(status);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    int main_window = glutGetWindow();
    swatch = glutCreateSubWindow(main_window, 4, 4, 16, 16);
    glutDisplayFunc(swatch_display);
    printf("main window %d swatch %d\n", main_window, swatch);
    glutMainLoop();
    return 0;
}
