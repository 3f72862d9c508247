/* glew_names: a program written against a GLEW-style loader, which fills its function pointers from
 * OSMesaGetProcAddress by the ARB/EXT names of GL 1.2-1.5 functions and calls through them: every alias softgl
 * exports is found (the ones still waiting for their core function are checked by tests/exports.rs), and calls
 * through the pointers (multitexture, blending, fog coordinates, secondary colours, point parameters, window
 * positions, buffer objects, texture objects, 3D textures, draw range elements) set the state glGet reads back
 * and draw an image.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

#define W 32
#define H 32
#define OUT "glew_names"
#define PROC(type, name) ((type)(void (*)(void))OSMesaGetProcAddress(name))

static const char *const names[] = {
    "glGetPointervEXT", "glArrayElementEXT", "glDrawArraysEXT", "glBindTextureEXT", "glPrioritizeTexturesEXT",
    "glDrawRangeElementsEXT", "glTexImage3DEXT", "glTexSubImage3DEXT", "glCopyTexSubImage3DEXT",
    "glBlendEquationEXT", "glBlendColorEXT", "glActiveTextureARB", "glClientActiveTextureARB",
    "glMultiTexCoord1dARB", "glMultiTexCoord1dvARB", "glMultiTexCoord1fARB", "glMultiTexCoord1fvARB",
    "glMultiTexCoord1iARB", "glMultiTexCoord1ivARB", "glMultiTexCoord1sARB", "glMultiTexCoord1svARB",
    "glMultiTexCoord2dARB", "glMultiTexCoord2dvARB", "glMultiTexCoord2fARB", "glMultiTexCoord2fvARB",
    "glMultiTexCoord2iARB", "glMultiTexCoord2ivARB", "glMultiTexCoord2sARB", "glMultiTexCoord2svARB",
    "glMultiTexCoord3dARB", "glMultiTexCoord3dvARB", "glMultiTexCoord3fARB", "glMultiTexCoord3fvARB",
    "glMultiTexCoord3iARB", "glMultiTexCoord3ivARB", "glMultiTexCoord3sARB", "glMultiTexCoord3svARB",
    "glMultiTexCoord4dARB", "glMultiTexCoord4dvARB", "glMultiTexCoord4fARB", "glMultiTexCoord4fvARB",
    "glMultiTexCoord4iARB", "glMultiTexCoord4ivARB", "glMultiTexCoord4sARB", "glMultiTexCoord4svARB",
    "glBlendFuncSeparateEXT", "glMultiDrawArraysEXT", "glMultiDrawElementsEXT", "glPointParameterfARB",
    "glPointParameterfEXT", "glPointParameterfvARB", "glPointParameterfvEXT", "glFogCoordfEXT", "glFogCoordfvEXT",
    "glFogCoorddEXT", "glFogCoorddvEXT", "glFogCoordPointerEXT", "glSecondaryColor3bEXT", "glSecondaryColor3bvEXT",
    "glSecondaryColor3dEXT", "glSecondaryColor3dvEXT", "glSecondaryColor3fEXT", "glSecondaryColor3fvEXT",
    "glSecondaryColor3iEXT", "glSecondaryColor3ivEXT", "glSecondaryColor3sEXT", "glSecondaryColor3svEXT",
    "glSecondaryColor3ubEXT", "glSecondaryColor3ubvEXT", "glSecondaryColor3uiEXT", "glSecondaryColor3uivEXT",
    "glSecondaryColor3usEXT", "glSecondaryColor3usvEXT", "glSecondaryColorPointerEXT", "glWindowPos2dARB",
    "glWindowPos2dvARB", "glWindowPos2fARB", "glWindowPos2fvARB", "glWindowPos2iARB", "glWindowPos2ivARB",
    "glWindowPos2sARB", "glWindowPos2svARB", "glWindowPos3dARB", "glWindowPos3dvARB", "glWindowPos3fARB",
    "glWindowPos3fvARB", "glWindowPos3iARB", "glWindowPos3ivARB", "glWindowPos3sARB", "glWindowPos3svARB",
    "glBindBufferARB", "glDeleteBuffersARB", "glGenBuffersARB", "glIsBufferARB", "glBufferDataARB",
    "glBufferSubDataARB", "glGetBufferSubDataARB", "glMapBufferARB", "glUnmapBufferARB",
    "glGetBufferParameterivARB", "glGetBufferPointervARB",
};

int main(int argc, char **argv)
{
    static const float v[4][2] = {{-0.9f, -0.9f}, {0.9f, -0.8f}, {0.8f, 0.9f}, {-0.8f, 0.8f}};
    static const unsigned short idx[6] = {0, 1, 2, 0, 2, 3};
    static const unsigned char texel[4] = {200, 100, 50, 255};
    unsigned i, found = 0;
    GLint iv[4];
    GLfloat fv[4];
    GLuint tex, buf;

    sg_init(argc, argv);
    sg_make_context(W, H);
    for (i = 0; i < sizeof names / sizeof names[0]; i++) {
        if (OSMesaGetProcAddress(names[i]))
            found++;
        else
            sg_text(OUT, "%s not found\n", names[i]);
    }
    sg_text(OUT, "%u of %u names found\n", found, (unsigned)(sizeof names / sizeof names[0]));

    PFNGLACTIVETEXTUREARBPROC activeTexture = PROC(PFNGLACTIVETEXTUREARBPROC, "glActiveTextureARB");
    PFNGLCLIENTACTIVETEXTUREARBPROC clientActiveTexture = PROC(PFNGLCLIENTACTIVETEXTUREARBPROC, "glClientActiveTextureARB");
    PFNGLMULTITEXCOORD4FARBPROC multiTexCoord4f = PROC(PFNGLMULTITEXCOORD4FARBPROC, "glMultiTexCoord4fARB");
    PFNGLBLENDCOLOREXTPROC blendColor = PROC(PFNGLBLENDCOLOREXTPROC, "glBlendColorEXT");
    PFNGLBLENDEQUATIONEXTPROC blendEquation = PROC(PFNGLBLENDEQUATIONEXTPROC, "glBlendEquationEXT");
    PFNGLBLENDFUNCSEPARATEEXTPROC blendFuncSeparate = PROC(PFNGLBLENDFUNCSEPARATEEXTPROC, "glBlendFuncSeparateEXT");
    PFNGLFOGCOORDFEXTPROC fogCoordf = PROC(PFNGLFOGCOORDFEXTPROC, "glFogCoordfEXT");
    PFNGLSECONDARYCOLOR3FEXTPROC secondaryColor3f = PROC(PFNGLSECONDARYCOLOR3FEXTPROC, "glSecondaryColor3fEXT");
    PFNGLPOINTPARAMETERFARBPROC pointParameterf = PROC(PFNGLPOINTPARAMETERFARBPROC, "glPointParameterfARB");
    PFNGLPOINTPARAMETERFVEXTPROC pointParameterfv = PROC(PFNGLPOINTPARAMETERFVEXTPROC, "glPointParameterfvEXT");
    PFNGLGENBUFFERSARBPROC genBuffers = PROC(PFNGLGENBUFFERSARBPROC, "glGenBuffersARB");
    PFNGLBINDBUFFERARBPROC bindBuffer = PROC(PFNGLBINDBUFFERARBPROC, "glBindBufferARB");
    PFNGLBUFFERDATAARBPROC bufferData = PROC(PFNGLBUFFERDATAARBPROC, "glBufferDataARB");
    PFNGLGETBUFFERPARAMETERIVARBPROC getBufferParameteriv =
        PROC(PFNGLGETBUFFERPARAMETERIVARBPROC, "glGetBufferParameterivARB");
    PFNGLISBUFFERARBPROC isBuffer = PROC(PFNGLISBUFFERARBPROC, "glIsBufferARB");
    PFNGLDRAWRANGEELEMENTSEXTPROC drawRangeElements = PROC(PFNGLDRAWRANGEELEMENTSEXTPROC, "glDrawRangeElementsEXT");
    void (*bindTexture)(GLenum, GLuint) = PROC(void (*)(GLenum, GLuint), "glBindTextureEXT");
    PFNGLTEXIMAGE3DEXTPROC texImage3D = PROC(PFNGLTEXIMAGE3DEXTPROC, "glTexImage3DEXT");
    PFNGLTEXSUBIMAGE3DEXTPROC texSubImage3D = PROC(PFNGLTEXSUBIMAGE3DEXTPROC, "glTexSubImage3DEXT");
    PFNGLWINDOWPOS3FARBPROC windowPos3f = PROC(PFNGLWINDOWPOS3FARBPROC, "glWindowPos3fARB");

    activeTexture(GL_TEXTURE1_ARB);
    glGetIntegerv(GL_ACTIVE_TEXTURE_ARB, iv);
    sg_text(OUT, "active texture 0x%x\n", (unsigned)iv[0]);
    multiTexCoord4f(GL_TEXTURE1_ARB, 0.25f, 0.5f, 0.75f, 1.0f);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, fv);
    sg_text(OUT, "unit 1 coords %g %g %g %g\n", fv[0], fv[1], fv[2], fv[3]);
    clientActiveTexture(GL_TEXTURE1_ARB);
    glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE_ARB, iv);
    sg_text(OUT, "client active texture 0x%x\n", (unsigned)iv[0]);
    clientActiveTexture(GL_TEXTURE0_ARB);
    activeTexture(GL_TEXTURE0_ARB);

    blendColor(0.5f, 0.25f, 1.0f, 0.5f);
    glGetFloatv(GL_BLEND_COLOR_EXT, fv);
    sg_text(OUT, "blend colour %g %g %g %g\n", fv[0], fv[1], fv[2], fv[3]);
    blendEquation(GL_FUNC_REVERSE_SUBTRACT_EXT);
    glGetIntegerv(GL_BLEND_EQUATION_EXT, iv);
    sg_text(OUT, "blend equation 0x%x\n", (unsigned)iv[0]);
    blendFuncSeparate(GL_SRC_ALPHA, GL_ONE, GL_ONE, GL_ZERO);
    glGetIntegerv(GL_BLEND_SRC_RGB_EXT, iv);
    glGetIntegerv(GL_BLEND_DST_ALPHA_EXT, iv + 1);
    sg_text(OUT, "blend func 0x%x 0x%x\n", (unsigned)iv[0], (unsigned)iv[1]);
    blendEquation(GL_FUNC_ADD_EXT);

    fogCoordf(3.5f);
    glGetFloatv(GL_CURRENT_FOG_COORDINATE_EXT, fv);
    sg_text(OUT, "fog coordinate %g\n", fv[0]);
    secondaryColor3f(0.25f, 0.5f, 1.0f);
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR_EXT, fv);
    sg_text(OUT, "secondary colour %g %g %g %g\n", fv[0], fv[1], fv[2], fv[3]);
    pointParameterf(GL_POINT_SIZE_MIN_ARB, 2.0f);
    fv[0] = 1.0f, fv[1] = 0.5f, fv[2] = 0.25f;
    pointParameterfv(GL_DISTANCE_ATTENUATION_EXT, fv);
    glGetFloatv(GL_POINT_SIZE_MIN_ARB, fv);
    glGetFloatv(GL_DISTANCE_ATTENUATION_EXT, fv + 1);
    sg_text(OUT, "point parameters %g %g %g %g\n", fv[0], fv[1], fv[2], fv[3]);
    pointParameterf(GL_POINT_SIZE_MIN_ARB, 0.0f);
    fv[0] = 1.0f, fv[1] = 0.0f, fv[2] = 0.0f;
    pointParameterfv(GL_DISTANCE_ATTENUATION_EXT, fv);

    windowPos3f(5.0f, 7.0f, 0.5f);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, fv);
    sg_text(OUT, "window position %g %g %g %g\n", fv[0], fv[1], fv[2], fv[3]);

    genBuffers(1, &buf);
    bindBuffer(GL_ARRAY_BUFFER_ARB, buf);
    bufferData(GL_ARRAY_BUFFER_ARB, sizeof v, v, GL_STATIC_DRAW_ARB);
    getBufferParameteriv(GL_ARRAY_BUFFER_ARB, GL_BUFFER_SIZE_ARB, iv);
    sg_text(OUT, "buffer %d bytes, is buffer %d\n", iv[0], isBuffer(buf));

    glGenTextures(1, &tex);
    bindTexture(GL_TEXTURE_3D_EXT, tex);
    glGetIntegerv(GL_TEXTURE_BINDING_3D, iv);
    sg_text(OUT, "3D binding %d\n", iv[0] == (GLint)tex);
    texImage3D(GL_TEXTURE_3D_EXT, 0, GL_RGBA, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    texSubImage3D(GL_TEXTURE_3D_EXT, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    glTexParameteri(GL_TEXTURE_3D_EXT, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D_EXT, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_3D_EXT);
    glTexCoord3f(0.5f, 0.5f, 0.5f);

    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, (const void *)0);
    drawRangeElements(GL_TRIANGLES, 0, 3, 6, GL_UNSIGNED_SHORT, idx);
    glDisableClientState(GL_VERTEX_ARRAY);
    sg_err(OUT, "after drawing");
    sg_snapshot("glew_names", W, H);
    return 0;
}
