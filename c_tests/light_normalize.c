/* light_normalize: GL_NORMALIZE vs GL_RESCALE_NORMAL vs neither (and both), under uniform scales 2 and 0.5 and the
 * non-uniform scales (1,1,3) and (3,1,1). One image per scale with four spheres (top left: neither, top right:
 * RESCALE_NORMAL, bottom left: NORMALIZE, bottom right: both), unit normals in object space, a directional light
 * with specular. Then, with GL_FLAT and the default light and material, a small quad with one of three unit normals
 * is drawn under every scale and mode and its centre pixel printed (the reference's example: under (1,1,3) the
 * normal (1,0,1)/sqrt 2 gives 58 unnormalized, 154 with RESCALE and 75 with NORMALIZE).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"
#include <math.h>

#include "light_common.h"

#define OUT "normalize"

static void set_mode(int mode)
{
    if (mode & 1)
        glEnable(GL_RESCALE_NORMAL);
    else
        glDisable(GL_RESCALE_NORMAL);
    if (mode & 2)
        glEnable(GL_NORMALIZE);
    else
        glDisable(GL_NORMALIZE);
}

int main(int argc, char **argv)
{
    static const GLfloat scales[4][3] = {{2, 2, 2}, {0.5f, 0.5f, 0.5f}, {1, 1, 3}, {3, 1, 1}};
    static const char *scale_names[4] = {"scale2", "scale0_5", "scale_1_1_3", "scale_3_1_1"};
    static const char *mode_names[4] = {"neither", "rescale", "normalize", "both"};
    static const GLfloat centres[4][2] = {{-0.52f, 0.47f}, {0.49f, 0.51f}, {-0.48f, -0.53f}, {0.53f, -0.49f}};
    GLfloat normals[3][3];
    int s, m, k;

    normals[0][0] = (GLfloat)(1.0 / sqrt(2.0));
    normals[0][1] = 0.0f;
    normals[0][2] = (GLfloat)(1.0 / sqrt(2.0));
    normals[1][0] = 0.0f;
    normals[1][1] = 0.6f;
    normals[1][2] = 0.8f;
    normals[2][0] = 0.6f;
    normals[2][1] = -0.48f;
    normals[2][2] = 0.64f;

    sg_init(argc, argv);
    setup_ortho(128, 128, -1.03, 0.99, -0.98, 1.04);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    sg_text(OUT, "defaults: NORMALIZE %d RESCALE_NORMAL %d\n", (int)glIsEnabled(GL_NORMALIZE),
            (int)glIsEnabled(GL_RESCALE_NORMAL));

    /* images: spheres */
    light4(GL_LIGHT0, GL_POSITION, 0.4f, 0.5f, 1.0f, 0.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);
    for (s = 0; s < 4; s++) {
        /* object radius so that the scaled sphere fits a quadrant */
        double r = 0.4 / (scales[s][0] > scales[s][1] ? scales[s][0] : scales[s][1]);
        clear();
        for (m = 0; m < 4; m++) {
            set_mode(m);
            glPushMatrix();
            glTranslatef(centres[m][0], centres[m][1], 0.0f);
            glScalef(scales[s][0], scales[s][1], scales[s][2]);
            sphere(r, 40, 20);
            glPopMatrix();
        }
        sg_snapshot(scale_names[s], 128, 128);
    }

    /* sampled values: flat shading, default light (0,0,1,0) and material */
    glShadeModel(GL_FLAT);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);
    for (s = 0; s < 4; s++) {
        for (m = 0; m < 4; m++) {
            for (k = 0; k < 3; k++) {
                GLubyte p[4] = {0, 0, 0, 0};
                set_mode(m);
                clear();
                glPushMatrix();
                glScalef(scales[s][0], scales[s][1], scales[s][2]);
                glNormal3fv(normals[k]);
                glBegin(GL_QUADS);
                glVertex3f(-0.13f, -0.11f, 0.0f);
                glVertex3f(0.12f, -0.11f, 0.0f);
                glVertex3f(0.12f, 0.14f, 0.0f);
                glVertex3f(-0.13f, 0.14f, 0.0f);
                glEnd();
                glPopMatrix();
                glReadPixels(64, 64, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
                sg_text(OUT, "%s %s normal %d: %d %d %d %d\n", scale_names[s], mode_names[m], k, p[0], p[1], p[2],
                        p[3]);
            }
        }
    }
    /* the normal itself is stored unnormalized whatever the mode */
    set_mode(3);
    glNormal3f(0.0f, 3.0f, 4.0f);
    sg_getf(OUT, "GL_CURRENT_NORMAL after glNormal3f(0,3,4) with both enabled", GL_CURRENT_NORMAL, 3);
    return 0;
}
