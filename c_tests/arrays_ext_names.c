/* arrays_ext_names: the extension names of the array, buffer and attribute functions that Mesa's libOSMesa
 * exports beside the core ones (ARB_vertex_buffer_object, ARB_multitexture, EXT_draw_range_elements,
 * EXT_multi_draw_arrays, EXT_secondary_color, EXT_fog_coord, EXT_vertex_array's glDrawArraysEXT), called by name
 * as a prebuilt program calls them: a buffer-object mesh drawn with glDrawRangeElementsEXT, and the current values
 * they set read back.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

#define W 32
#define H 32

int main(int argc, char **argv)
{
    static const float v[4][2] = {{-0.8f, -0.8f}, {0.8f, -0.7f}, {0.7f, 0.8f}, {-0.7f, 0.7f}};
    static const unsigned char c[4][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 0, 255}};
    static const unsigned short idx[6] = {0, 1, 2, 0, 2, 3};
    GLuint b[2];
    GLint size;
    GLfloat f[4];
    GLint first[1] = {0};
    GLsizei count[1] = {3};

    sg_init(argc, argv);
    sg_make_context(W, H);
    glGenBuffersARB(2, b);
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, b[0]);
    glBufferDataARB(GL_ARRAY_BUFFER_ARB, sizeof v + sizeof c, NULL, GL_STATIC_DRAW_ARB);
    glBufferSubDataARB(GL_ARRAY_BUFFER_ARB, 0, sizeof v, v);
    glBufferSubDataARB(GL_ARRAY_BUFFER_ARB, sizeof v, sizeof c, c);
    glBindBufferARB(GL_ELEMENT_ARRAY_BUFFER_ARB, b[1]);
    glBufferDataARB(GL_ELEMENT_ARRAY_BUFFER_ARB, sizeof idx, idx, GL_STATIC_DRAW_ARB);
    glGetBufferParameterivARB(GL_ARRAY_BUFFER_ARB, GL_BUFFER_SIZE_ARB, &size);
    sg_ints("values", "size", &size, 1);
    sg_text("values", "is_buffer: %d\n", glIsBufferARB(b[0]));
    glVertexPointer(2, GL_FLOAT, 0, (const GLvoid *)0);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, (const GLvoid *)sizeof v);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawRangeElementsEXT(GL_TRIANGLES, 0, 3, 6, GL_UNSIGNED_SHORT, (const GLvoid *)0);
    sg_snapshot("range_elements", W, H);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArraysEXT(GL_TRIANGLE_FAN, 0, 4);
    glMultiDrawArraysEXT(GL_LINE_LOOP, first, count, 1);
    sg_snapshot("draw_arrays_ext", W, H);
    glDisableClientState(GL_COLOR_ARRAY);
    glBegin(GL_POINTS);
    glArrayElementEXT(2);
    glEnd();
    glClientActiveTextureARB(GL_TEXTURE1_ARB);
    sg_geti("values", "client_active", GL_CLIENT_ACTIVE_TEXTURE_ARB, 1);
    glMultiTexCoord2fARB(GL_TEXTURE0_ARB, 0.25f, 0.5f);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, f);
    sg_floats("values", "texcoord0", f, 4);
    glSecondaryColor3ubEXT(255, 128, 0);
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR_EXT, f);
    sg_floats("values", "secondary", f, 4);
    glFogCoordfEXT(2.5f);
    glGetFloatv(GL_CURRENT_FOG_COORDINATE_EXT, f);
    sg_floats("values", "fog", f, 1);
    glDeleteBuffersARB(2, b);
    sg_err("values", "no errors");
    return 0;
}
