/*
 * text.c: GLUT's fonts. Every bitmap font draws a line with glutBitmapString and one with glutBitmapCharacter;
 * both stroke fonts draw a word with glutStrokeCharacter, scaled and turned. The widths, lengths and heights GLUT
 * reports are printed. The window has an alpha plane (GLUT_ALPHA), cleared to half alpha.
 *
 * glut-test: frames=1
 * glut-test-mask: 0,150,140,50 the GLUT_STROKE_ROMAN word: softgl's Roman strokes are the public-domain Hershey data with spacing fitted to GLUT's, not freeglut's own table
 * glut-test-line-differs: roman: GLUT_STROKE_ROMAN's advances come from that fitted spacing (within 6.4 units on average)
 */
#include <GL/freeglut.h>
#include <stdio.h>
#include <string.h>

static void *bitmap_fonts[] = {
    GLUT_BITMAP_9_BY_15, GLUT_BITMAP_8_BY_13, GLUT_BITMAP_TIMES_ROMAN_10, GLUT_BITMAP_TIMES_ROMAN_24,
    GLUT_BITMAP_HELVETICA_10, GLUT_BITMAP_HELVETICA_12, GLUT_BITMAP_HELVETICA_18,
};
static const char *bitmap_names[] = {"9x15", "8x13", "Times 10", "Times 24", "Helvetica 10", "Helvetica 12",
                                     "Helvetica 18"};

static void display(void)
{
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, w, 0.0, h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    int y = h - 2;
    for (int i = 0; i < 7; i++) {
        y -= glutBitmapHeight(bitmap_fonts[i]);
        char line[64];
        snprintf(line, sizeof line, "%s: Ag&@%d", bitmap_names[i], i);
        glColor3f(1.0f, 1.0f - 0.1f * i, 0.4f + 0.08f * i);
        glRasterPos2i(4, y);
        glutBitmapString(bitmap_fonts[i], (const unsigned char *)line);
        glColor3f(0.5f, 0.9f, 1.0f);
        glRasterPos2i(236, y);
        for (const char *c = "xyz!?"; *c; c++) glutBitmapCharacter(bitmap_fonts[i], *c);
        printf("%s: width(W)=%d length=%d height=%d\n", bitmap_names[i], glutBitmapWidth(bitmap_fonts[i], 'W'),
               glutBitmapLength(bitmap_fonts[i], (const unsigned char *)line), glutBitmapHeight(bitmap_fonts[i]));
    }

    glLineWidth(1.0f);
    glColor3f(0.9f, 0.5f, 0.2f);
    glPushMatrix();
    glTranslatef(6.0f, 12.0f, 0.0f);
    glScalef(0.2f, 0.2f, 0.2f);
    for (const char *c = "Roman"; *c; c++) glutStrokeCharacter(GLUT_STROKE_ROMAN, *c);
    glPopMatrix();
    glColor3f(0.3f, 0.9f, 0.4f);
    glPushMatrix();
    glTranslatef(150.0f, 4.0f, 0.0f);
    glRotatef(12.0f, 0.0f, 0.0f, 1.0f);
    glScalef(0.18f, 0.25f, 1.0f);
    for (const char *c = "Mono 42"; *c; c++) glutStrokeCharacter(GLUT_STROKE_MONO_ROMAN, *c);
    glPopMatrix();
    printf("roman: width(M)=%d length=%d height=%.2f\n", glutStrokeWidth(GLUT_STROKE_ROMAN, 'M'),
           glutStrokeLength(GLUT_STROKE_ROMAN, (const unsigned char *)"Roman"), glutStrokeHeight(GLUT_STROKE_ROMAN));
    printf("mono: width(M)=%d length=%d height=%.2f\n", glutStrokeWidth(GLUT_STROKE_MONO_ROMAN, 'M'),
           glutStrokeLength(GLUT_STROKE_MONO_ROMAN, (const unsigned char *)"Mono 42"),
           glutStrokeHeight(GLUT_STROKE_MONO_ROMAN));
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_ALPHA);
    glutInitWindowSize(300, 200);
    glutCreateWindow("text");
    glClearColor(0.1f, 0.1f, 0.25f, 0.5f);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
