/*
 * keys.c: keyboard-driven state. `l` toggles lighting, `s` flat/smooth shading, `p` cycles the polygon mode (fill,
 * line, point), `c` back-face culling; the arrow keys turn the scene 15 degrees (45 with shift, read with
 * glutGetModifiers), Home resets it; key releases are counted (glutKeyboardUpFunc) and Escape exits from inside the
 * callback, which ends the run.
 *
 * glut-test: frames=30 events=1:key:s;2:key:p;3:special:LEFT;4:special:UP+shift;5:key:l;6:key:p;6:keyup:p;7:key:c;7:special:RIGHT+shift+ctrl;8:special:HOME;8:key:p;9:keyup:x;10:key:#27
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static int lighting = 1, smooth = 1, mode = 0, cull = 0, releases = 0;
static float yaw = 20.0f, pitch = 15.0f;

static void display(void)
{
    static const GLenum modes[] = {GL_FILL, GL_LINE, GL_POINT};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (lighting) glEnable(GL_LIGHTING); else glDisable(GL_LIGHTING);
    glShadeModel(smooth ? GL_SMOOTH : GL_FLAT);
    glPolygonMode(GL_FRONT_AND_BACK, modes[mode]);
    if (cull) glEnable(GL_CULL_FACE); else glDisable(GL_CULL_FACE);
    glPushMatrix();
    glRotatef(pitch, 1.0f, 0.0f, 0.0f);
    glRotatef(yaw, 0.0f, 1.0f, 0.0f);
    /* A cube of coloured faces, so that flat and smooth shading differ unlit too. */
    glBegin(GL_QUADS);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(-1.0f, -1.0f, 1.0f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(1.0f, -1.0f, 1.0f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(1.0f, 1.0f, 1.0f);
    glColor3f(1.0f, 1.0f, 0.0f); glVertex3f(-1.0f, 1.0f, 1.0f);
    glNormal3f(1.0f, 0.0f, 0.0f);
    glColor3f(0.0f, 1.0f, 1.0f); glVertex3f(1.0f, -1.0f, 1.0f);
    glColor3f(1.0f, 0.0f, 1.0f); glVertex3f(1.0f, -1.0f, -1.0f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(1.0f, 1.0f, -1.0f);
    glColor3f(0.5f, 0.5f, 0.5f); glVertex3f(1.0f, 1.0f, 1.0f);
    glNormal3f(0.0f, 1.0f, 0.0f);
    glColor3f(0.9f, 0.5f, 0.1f); glVertex3f(-1.0f, 1.0f, 1.0f);
    glColor3f(0.1f, 0.9f, 0.5f); glVertex3f(1.0f, 1.0f, 1.0f);
    glColor3f(0.5f, 0.1f, 0.9f); glVertex3f(1.0f, 1.0f, -1.0f);
    glColor3f(0.9f, 0.9f, 0.1f); glVertex3f(-1.0f, 1.0f, -1.0f);
    glEnd();
    glTranslatef(0.0f, 0.0f, -2.2f);
    glColor3f(0.8f, 0.8f, 0.3f);
    glutSolidSphere(0.8, 14, 10);
    glPopMatrix();
    glutSwapBuffers();
    printf("lighting=%d smooth=%d mode=%d cull=%d yaw=%.0f pitch=%.0f releases=%d\n", lighting, smooth, mode, cull,
           yaw, pitch, releases);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x; (void)y;
    switch (key) {
    case 'l': lighting = !lighting; break;
    case 's': smooth = !smooth; break;
    case 'p': mode = (mode + 1) % 3; break;
    case 'c': cull = !cull; break;
    case 27: printf("escape\n"); exit(0);
    default: return;
    }
    glutPostRedisplay();
}

static void keyboard_up(unsigned char key, int x, int y)
{
    (void)key; (void)x; (void)y;
    releases++;
}

static void special(int key, int x, int y)
{
    (void)x; (void)y;
    int mods = glutGetModifiers();
    float step = (mods & GLUT_ACTIVE_SHIFT) ? 45.0f : 15.0f;
    printf("special %d modifiers %d\n", key, mods);
    switch (key) {
    case GLUT_KEY_LEFT: yaw -= step; break;
    case GLUT_KEY_RIGHT: yaw += step; break;
    case GLUT_KEY_UP: pitch -= step; break;
    case GLUT_KEY_DOWN: pitch += step; break;
    case GLUT_KEY_HOME: yaw = 20.0f; pitch = 15.0f; break;
    default: return;
    }
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)w / h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -7.0f);
}

int main(int argc, char **argv)
{
    static const GLfloat position[] = {-1.0f, 1.0f, 2.0f, 0.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(160, 140);
    glutCreateWindow("keys");
    glClearColor(0.2f, 0.2f, 0.3f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glEnable(GL_COLOR_MATERIAL);
    glPointSize(3.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutKeyboardUpFunc(keyboard_up);
    glutSpecialFunc(special);
    glutMainLoop();
    return 0;
}
