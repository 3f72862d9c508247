/* A small GLUT scene for comparing pixels with freeglut + llvmpipe under Xvfb: two intersecting depth-tested
 * triangles (GLUT_DEPTH: the depth buffer's precision decides the intersection line), a line loop, bitmap and
 * stroke text, glDrawBuffer/glReadBuffer(GL_BACK) and their errors printed. Two frames (a timer redisplays). */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include "capture.h"
static int frame = 0;
static void reshape(int w, int h) {
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.75, 0.75, 1, 50);
    glMatrixMode(GL_MODELVIEW);
}
static void display(void) {
    GLint db = 0, rb = 0, bits = 0;
    glDrawBuffer(GL_BACK);
    glReadBuffer(GL_BACK);
    glGetIntegerv(GL_DRAW_BUFFER, &db);
    glGetIntegerv(GL_READ_BUFFER, &rb);
    glGetIntegerv(GL_DEPTH_BITS, &bits);
    printf("frame %d draw 0x%x read 0x%x depth %d error 0x%x\n", frame, db, rb, bits, glGetError());
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0, 0, -5);
    glRotatef(20.0f + 15.0f * frame, 0, 1, 0);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.2f, 0.2f); glVertex3f(-1.5f, -1, -1); glVertex3f(1.5f, -1, 1); glVertex3f(0, 1.2f, 0);
    glColor3f(0.2f, 1, 0.3f); glVertex3f(-1.5f, -1, 1); glVertex3f(1.5f, -1, -1); glVertex3f(0, 1.1f, 0.3f);
    glEnd();
    glColor3f(1, 1, 1);
    glBegin(GL_LINE_LOOP);
    glVertex3f(-1.8f, -1.2f, 0); glVertex3f(1.8f, -1.2f, 0); glVertex3f(1.8f, 1.4f, 0); glVertex3f(-1.8f, 1.4f, 0);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glColor3f(1, 1, 0);
    glWindowPos2i(6, 8);
    glutBitmapString(GLUT_BITMAP_HELVETICA_18, (const unsigned char *)"softgl GLUT: Helvetica 18");
    glWindowPos2i(6, 30);
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, (const unsigned char *)"and Helvetica 12, frame");
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glOrtho(0, 320, 0, 240, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(150, 210, 0);
    glScalef(0.15f, 0.15f, 1);
    glutStrokeString(GLUT_STROKE_MONO_ROMAN, (const unsigned char *)"MONO 42");
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glFinish();
    smoke_capture(glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
    glutSwapBuffers();
    if (++frame == 2 && getenv("SMOKE_EXIT")) exit(0);
}
static void timer(int v) { (void)v; glutPostRedisplay(); }
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("scene");
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutTimerFunc(40, timer, 0);
    glutMainLoop();
    return 0;
}
