/* The stroke fonts: prints glutStrokeWidthf, glutStrokeHeight and glutStrokeLengthf, then every character's
 * line strips as GL feedback returns them (identity matrices, a 1000x1000 viewport, so a vertex (x, y) comes
 * back as (500 + x/2, 500 + y/2)... the program prints the object coordinates recovered), then draws a text
 * sample and captures it. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include "capture.h"
static GLfloat fb[200000];
static void dump(void *font, const char *name) {
    int c, n, i;
    printf("%s height %.4f length %.4f\n", name, glutStrokeHeight(font),
           glutStrokeLengthf(font, (const unsigned char *)"Hello\nWorld!!"));
    for (c = 0; c < 128; c++) {
        glFeedbackBuffer(200000, GL_2D, fb);
        glRenderMode(GL_FEEDBACK);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glutStrokeCharacter(font, c);
        n = glRenderMode(GL_RENDER);
        printf("%s %d w %.4f:", name, c, glutStrokeWidthf(font, c));
        for (i = 0; i < n;) {
            int tok = (int)fb[i++];
            if (tok == GL_LINE_TOKEN || tok == GL_LINE_RESET_TOKEN) {
                printf(" %s%.3f,%.3f-%.3f,%.3f", tok == GL_LINE_RESET_TOKEN ? "|" : "", (fb[i] - 500) * 2,
                       (fb[i + 1] - 500) * 2, (fb[i + 2] - 500) * 2, (fb[i + 3] - 500) * 2);
                i += 4;
            } else if (tok == GL_POINT_TOKEN) { i += 2; } else break;
        }
        printf("\n");
    }
}
static void display(void) {
    glViewport(0, 0, 1000, 1000);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1000, 1000, -1000, 1000, -1, 1);
    dump(GLUT_STROKE_ROMAN, "roman");
    dump(GLUT_STROKE_MONO_ROMAN, "mono");
    glViewport(0, 0, 400, 200);
    glLoadIdentity();
    glOrtho(0, 400, 0, 200, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(5, 150, 0);
    glScalef(0.2f, 0.2f, 1);
    glutStrokeString(GLUT_STROKE_ROMAN, (const unsigned char *)"Stroke Roman 0123\nglutStrokeString!");
    glLoadIdentity();
    glTranslatef(5, 40, 0);
    glScalef(0.15f, 0.15f, 1);
    glutStrokeString(GLUT_STROKE_MONO_ROMAN, (const unsigned char *)"Mono Roman: {[(@#$%&)]}");
    glFinish();
    smoke_capture(400, 200);
    glutSwapBuffers();
    fflush(stdout);
    if (getenv("SMOKE_EXIT")) exit(0);
}
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE);
    glutInitWindowSize(1000, 1000);
    glutCreateWindow("strokes");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
