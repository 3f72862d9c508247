/* tex_object_share: texture objects shared by contexts created with a share context (OSMesaCreateContextExt's
 * sharelist): names, images and parameters made in one are seen in the other, bindings stay per context, a
 * context created without a share context sees none of them, and deleting in one context leaves the other's
 * binding. Text only.
 * softgl-test: max-diff=0 coverage=0 */
#define GL_GLEXT_PROTOTYPES
#include "tex_image_util.h"

#define OUT "tex_object_share"

int main(int argc, char **argv)
{
    static unsigned char buf[3][8 * 8 * 4];
    OSMesaContext a, b, solo;
    GLuint t[2];
    GLint v;
    unsigned char px[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16}, out[16];
    sg_init(argc, argv);
    a = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    b = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, a);
    solo = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!a || !b || !solo)
        sg_fail("OSMesaCreateContextExt");
    OSMesaMakeCurrent(a, buf[0], GL_UNSIGNED_BYTE, 8, 8);
    glGenTextures(2, t);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    sg_err(OUT, "made in a");

    OSMesaMakeCurrent(b, buf[1], GL_UNSIGNED_BYTE, 8, 8);
    sg_text(OUT, "b: is %u %d, is %u %d\n", t[0], glIsTexture(t[0]), t[1], glIsTexture(t[1]));
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    sg_text(OUT, "b: binding %d\n", v);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    memset(out, 0, sizeof out);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    tx_bytes(OUT, "b: texels", out, 16);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &v);
    sg_text(OUT, "b: wrap s %#x\n", v);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px + 12);
    glGenTextures(1, t);
    sg_text(OUT, "b: generated %u\n", t[0]);
    sg_err(OUT, "b");

    OSMesaMakeCurrent(a, buf[0], GL_UNSIGNED_BYTE, 8, 8);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, &v);
    sg_text(OUT, "a: wrap t %#x\n", v);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    tx_bytes(OUT, "a: texels", out, 16);

    OSMesaMakeCurrent(solo, buf[2], GL_UNSIGNED_BYTE, 8, 8);
    sg_text(OUT, "solo: is %u %d\n", t[1], glIsTexture(t[1]));
    glGenTextures(1, t);
    sg_text(OUT, "solo: generated %u\n", t[0]);
    sg_err(OUT, "solo");

    OSMesaMakeCurrent(a, buf[0], GL_UNSIGNED_BYTE, 8, 8);
    glDeleteTextures(1, t + 1);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    sg_text(OUT, "a after delete: binding %d, is %d\n", v, glIsTexture(t[1]));
    OSMesaMakeCurrent(b, buf[1], GL_UNSIGNED_BYTE, 8, 8);
    sg_text(OUT, "b after delete in a: is %d\n", glIsTexture(t[1]));
    sg_err(OUT, "end");
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(solo);
    OSMesaDestroyContext(b);
    OSMesaDestroyContext(a);
    return 0;
}
