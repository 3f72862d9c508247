/* select_picksquare: a pick-the-square program in the style of the OpenGL Programming Guide. A 4 x 4 board of
 * squares drawn with glRecti; each "click" picks with gluPickMatrix (a 5 x 5 pixel region around the point, in
 * window coordinates with y down as a window system reports it), names each square by its row (glLoadName) and
 * column (glPushName/glPopName), and advances the colour of every square hit. Clicks inside squares, on an edge
 * between two squares and on a corner (several hits), and outside the board. The hit records and the final board
 * are printed; the board is drawn at the end.
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define OUT "select_picksquare"
#define W 80
#define H 80
#define SIDE 4
#define BUFSIZE 512

static int board[SIDE][SIDE];

static void squares(GLenum mode)
{
    GLuint i, j;
    for (i = 0; i < SIDE; i++) {
        if (mode == GL_SELECT)
            glLoadName(i);
        for (j = 0; j < SIDE; j++) {
            if (mode == GL_SELECT)
                glPushName(j);
            glColor3f((GLfloat)i / SIDE, (GLfloat)j / SIDE, (GLfloat)board[i][j] / 3.0f);
            glRecti((GLint)i, (GLint)j, (GLint)i + 1, (GLint)j + 1);
            if (mode == GL_SELECT)
                glPopName();
        }
    }
}

static void process(GLint hits, const GLuint *buf)
{
    GLint i;
    GLuint k = 0, j;
    sg_text(OUT, "  hits = %d\n", hits);
    for (i = 0; i < hits; i++) {
        GLuint names = buf[k];
        sg_text(OUT, "  names %u, z1 %u, z2 %u:", names, buf[k + 1], buf[k + 2]);
        for (j = 0; j < names; j++)
            sg_text(OUT, " %u", buf[k + 3 + j]);
        sg_text(OUT, "\n");
        if (names == 2)
            board[buf[k + 3]][buf[k + 4]] = (board[buf[k + 3]][buf[k + 4]] + 1) % 3;
        k += 3 + names;
    }
}

static void click(int x, int y)
{
    GLuint buf[BUFSIZE];
    GLint viewport[4], hits;
    glGetIntegerv(GL_VIEWPORT, viewport);
    glSelectBuffer(BUFSIZE, buf);
    (void)glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluPickMatrix((GLdouble)x, (GLdouble)(viewport[3] - y), 5.0, 5.0, viewport);
    gluOrtho2D(0.0, SIDE, 0.0, SIDE);
    squares(GL_SELECT);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glFlush();
    hits = glRenderMode(GL_RENDER);
    sg_text(OUT, "click %d %d\n", x, y);
    process(hits, buf);
}

int main(int argc, char **argv)
{
    static const int clicks[][2] = {{10, 10}, {30, 50}, {10, 10}, {40, 40}, {20, 70}, {61, 19}, {79, 0}, {0, 79},
                                    {-20, 30}, {50, 30}, {50, 30}, {70, 60}};
    unsigned i, j;
    sg_context c;
    sg_init(argc, argv);
    c = sg_make_context(W, H);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, SIDE, 0.0, SIDE);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (i = 0; i < sizeof clicks / sizeof clicks[0]; i++)
        click(clicks[i][0], clicks[i][1]);
    for (j = 0; j < SIDE; j++) {
        sg_text(OUT, "board row %u:", j);
        for (i = 0; i < SIDE; i++)
            sg_text(OUT, " %d", board[i][j]);
        sg_text(OUT, "\n");
    }
    glClear(GL_COLOR_BUFFER_BIT);
    squares(GL_RENDER);
    sg_snapshot(OUT, W, H);
    sg_err(OUT, "end");
    sg_destroy_context(&c);
    return 0;
}
