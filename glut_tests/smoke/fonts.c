/* Every character 1..255 of the seven bitmap fonts, each font in a band of 16x16 cells, raster positions set
 * with glRasterPos2i in window coordinates; prints glutBitmapHeight, glutBitmapWidth of every character and
 * glutBitmapLength of a string. */
#include <GL/freeglut.h>
#include <stdio.h>
#include "capture.h"
#define W 600
#define H 600
static void *fonts[7];
static const char *names[7] = {"8x13", "9x15", "tr10", "tr24", "h10", "h12", "h18"};
static int frame = 0;
static void display(void) {
    int c, f = frame % 7;
    int cw = f == 3 || f == 6 ? 34 : 20, ch = f == 3 || f == 6 ? 34 : 20;
    glClearColor(0, 0, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1, 1, 0.5f);
    for (c = 1; c < 256; c++) {
        glRasterPos2i(4 + (c % 16) * cw, H - ch - (c / 16) * ch);
        glutBitmapCharacter(fonts[f], c);
    }
    glRasterPos2i(10, 30);
    glutBitmapString(fonts[f], (const unsigned char *)"Hello, glutBitmapString!\nline 2");
    glFinish();
    smoke_capture(W, H);
    glutSwapBuffers();
    frame++;
    if (getenv("SMOKE_EXIT") && frame == 7) exit(0);
    glutPostRedisplay();
}
int main(int argc, char **argv) {
    int f, c;
    fonts[0] = GLUT_BITMAP_8_BY_13; fonts[1] = GLUT_BITMAP_9_BY_15; fonts[2] = GLUT_BITMAP_TIMES_ROMAN_10;
    fonts[3] = GLUT_BITMAP_TIMES_ROMAN_24; fonts[4] = GLUT_BITMAP_HELVETICA_10; fonts[5] = GLUT_BITMAP_HELVETICA_12;
    fonts[6] = GLUT_BITMAP_HELVETICA_18;
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE);
    glutInitWindowSize(W, H);
    glutCreateWindow("fonts");
    for (f = 0; f < 7; f++) {
        printf("%s height %d widths", names[f], glutBitmapHeight(fonts[f]));
        for (c = 0; c < 256; c++) printf(" %d", glutBitmapWidth(fonts[f], c));
        printf(" length %d\n", glutBitmapLength(fonts[f], (const unsigned char *)"Hello\nWorld!!"));
    }
    fflush(stdout);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
