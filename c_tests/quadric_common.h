/* quadric_common.h: helpers shared by the quadric programs c_tests/quadric_*.c: a lit scene, tiles of one image
 * (one viewport per quadric state, scissored clears) and printers of the current normal and texture coordinates.
 * Include after common.h. */
#ifndef SOFTGL_C_TESTS_QUADRIC_COMMON_H
#define SOFTGL_C_TESTS_QUADRIC_COMMON_H

static const GLenum qc_styles[4] = {GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT};
static const char *const qc_style_names[4] = {"fill", "line", "silhouette", "point"};
static const GLenum qc_normals[3] = {GLU_NONE, GLU_FLAT, GLU_SMOOTH};
static const char *const qc_normal_names[3] = {"none", "flat", "smooth"};
static const GLenum qc_orientations[2] = {GLU_OUTSIDE, GLU_INSIDE};
static const char *const qc_orientation_names[2] = {"outside", "inside"};

/* One directional white light from the upper right front, two-sided, a grey-blue material, lighting on. */
static SG_UNUSED void qc_lights(void)
{
    static const GLfloat pos[4] = {0.6f, 0.7f, 1.0f, 0.0f};
    static const GLfloat diffuse[4] = {0.9f, 0.85f, 0.8f, 1.0f};
    static const GLfloat ambient[4] = {0.15f, 0.15f, 0.2f, 1.0f};
    static const GLfloat front[4] = {0.5f, 0.7f, 1.0f, 1.0f};
    static const GLfloat back[4] = {1.0f, 0.6f, 0.3f, 1.0f};
    static const GLfloat spec[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_DIFFUSE, back);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
}

/* Tile (col, row) of a grid of `size`-pixel tiles (row 0 at the top of an image `rows` tiles high): viewport and
 * scissor on it, its colour and depth cleared, an orthographic view of -extent..extent tilted to show three
 * dimensions. */
static SG_UNUSED void qc_tile(int col, int row, int rows, int size, double extent)
{
    int x = col * size, y = (rows - 1 - row) * size;
    glViewport(x, y, size, size);
    glScissor(x, y, size, size);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(0.05f * (float)((col + row) % 2), 0.0f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-extent, extent, -extent, extent, -4.0, 4.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(-58.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(23.0f, 0.0f, 0.0f, 1.0f);
    /* A normal set before each quadric: GLU_FLAT spheres issue their first vertices before any normal. */
    glNormal3f(0.0f, 0.0f, 1.0f);
}

/* Prints the current texture coordinates and (unless `normal` is 0) the current normal after a quadric call. */
static SG_UNUSED void qc_print_current(const char *out, const char *label, int normal)
{
    char l[256];
    snprintf(l, sizeof l, "%s texcoord", label);
    sg_getf(out, l, GL_CURRENT_TEXTURE_COORDS, 4);
    if (normal) {
        snprintf(l, sizeof l, "%s normal", label);
        sg_getf(out, l, GL_CURRENT_NORMAL, 3);
    }
}

#endif /* SOFTGL_C_TESTS_QUADRIC_COMMON_H */
