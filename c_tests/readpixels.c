/* readpixels: glReadPixels in GL_RGBA, GL_RGB, GL_BGRA and GL_DEPTH_COMPONENT, as GL_UNSIGNED_BYTE and GL_FLOAT,
 * with GL_PACK_ALIGNMENT 1/2/4/8 and GL_PACK_ROW_LENGTH, on an odd-sized (61x47) buffer so that RGB rows need
 * padding. Every read is converted back to an RGBA image; the text records whether the padding bytes and the bytes
 * past each row were left untouched, and a few float values (%.6g).
 * softgl-test: max-diff=1 coverage=0 */
#include "common.h"

#define W 61
#define H 47
#define SENTINEL 0xA5

static unsigned char img[W * H * 4];
static unsigned char buf[200000];
static GLfloat fbuf[50000];

static void scene(void)
{
    glClearColor(0.2f, 0.3f, 0.4f, 0.5f);
    glClearDepth(0.75);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.0f, 0.0f, 1.0f);
    glVertex3f(2.13f, 3.37f, 0.9f);
    glColor4f(0.0f, 1.0f, 0.0f, 0.8f);
    glVertex3f(58.71f, 7.29f, -0.3f);
    glColor4f(0.0f, 0.0f, 1.0f, 0.2f);
    glVertex3f(23.43f, 44.61f, 0.1f);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glVertex3f(40.29f, 20.17f, 0.5f);
    glVertex3f(59.37f, 45.83f, 0.5f);
    glVertex3f(31.63f, 42.91f, 0.5f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glFinish();
}

/* Reads w x h at (x,y) as RGB/UNSIGNED_BYTE with the given alignment; checks the padding; writes an image. */
static void read_rgb(int align, const char *name)
{
    int rowbytes = ((W * 3 + align - 1) / align) * align;
    int x, y, touched = 0;
    memset(buf, SENTINEL, sizeof buf);
    glPixelStorei(GL_PACK_ALIGNMENT, align);
    glReadPixels(0, 0, W, H, GL_RGB, GL_UNSIGNED_BYTE, buf);
    for (y = 0; y < H; y++) {
        for (x = W * 3; x < rowbytes; x++)
            if (buf[y * rowbytes + x] != SENTINEL)
                touched++;
        for (x = 0; x < W; x++) {
            img[(y * W + x) * 4 + 0] = buf[y * rowbytes + x * 3 + 0];
            img[(y * W + x) * 4 + 1] = buf[y * rowbytes + x * 3 + 1];
            img[(y * W + x) * 4 + 2] = buf[y * rowbytes + x * 3 + 2];
            img[(y * W + x) * 4 + 3] = 255;
        }
    }
    for (x = rowbytes * H; x < rowbytes * H + 64; x++)
        if (buf[x] != SENTINEL)
            touched++;
    sg_text("readpixels", "RGB/UNSIGNED_BYTE alignment %d: row %d bytes, padding bytes written %d, error 0x%04x\n",
            align, rowbytes, touched, (unsigned)glGetError());
    if (name)
        sg_write_image_ex(name, W, H, img, 0, 0);
}

static unsigned char to_byte(GLfloat f)
{
    if (f <= 0.0f)
        return 0;
    if (f >= 1.0f)
        return 255;
    return (unsigned char)(f * 255.0f + 0.5f);
}

int main(int argc, char **argv)
{
    GLint v = -1;
    int x, y, i, touched;

    sg_init(argc, argv);
    sg_make_context(W, H);
    sg_ortho_pixels(W, H);
    scene();

    glGetIntegerv(GL_PACK_ALIGNMENT, &v);
    sg_text("readpixels", "default GL_PACK_ALIGNMENT %d\n", v);
    glGetIntegerv(GL_PACK_ROW_LENGTH, &v);
    sg_text("readpixels", "default GL_PACK_ROW_LENGTH %d\n", v);

    /* RGBA / UNSIGNED_BYTE, default alignment */
    memset(img, 0, sizeof img);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, img);
    sg_err("readpixels", "RGBA/UNSIGNED_BYTE");
    sg_write_image_ex("rgba_ubyte", W, H, img, 0, 0);

    read_rgb(1, "rgb_ubyte_align1");
    read_rgb(2, NULL);
    read_rgb(4, NULL);
    read_rgb(8, "rgb_ubyte_align8");

    /* BGRA / UNSIGNED_BYTE */
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    memset(buf, 0, sizeof buf);
    glReadPixels(0, 0, W, H, GL_BGRA, GL_UNSIGNED_BYTE, buf);
    sg_err("readpixels", "BGRA/UNSIGNED_BYTE");
    for (i = 0; i < W * H; i++) {
        img[i * 4 + 0] = buf[i * 4 + 2];
        img[i * 4 + 1] = buf[i * 4 + 1];
        img[i * 4 + 2] = buf[i * 4 + 0];
        img[i * 4 + 3] = buf[i * 4 + 3];
    }
    sg_write_image_ex("bgra_ubyte", W, H, img, 0, 0);

    /* RGBA / FLOAT */
    for (i = 0; i < W * H * 4; i++)
        fbuf[i] = -9.0f;
    glReadPixels(0, 0, W, H, GL_RGBA, GL_FLOAT, fbuf);
    sg_err("readpixels", "RGBA/FLOAT");
    for (i = 0; i < W * H * 4; i++)
        img[i] = to_byte(fbuf[i]);
    sg_write_image_ex("rgba_float", W, H, img, 0, 0);
    sg_text("readpixels", "RGBA/FLOAT clear pixel (0,46): %.6g %.6g %.6g %.6g\n", (double)fbuf[(46 * W) * 4 + 0],
            (double)fbuf[(46 * W) * 4 + 1], (double)fbuf[(46 * W) * 4 + 2], (double)fbuf[(46 * W) * 4 + 3]);
    i = (30 * W + 45) * 4;
    sg_text("readpixels", "RGBA/FLOAT white pixel (45,30): %.6g %.6g %.6g %.6g\n", (double)fbuf[i],
            (double)fbuf[i + 1], (double)fbuf[i + 2], (double)fbuf[i + 3]);

    /* RGB / FLOAT with a row length of 70 pixels: a 30x20 sub-rectangle at (5,7). */
    glPixelStorei(GL_PACK_ROW_LENGTH, 70);
    for (i = 0; i < 70 * 21 * 3; i++)
        fbuf[i] = -9.0f;
    glReadPixels(5, 7, 30, 20, GL_RGB, GL_FLOAT, fbuf);
    sg_err("readpixels", "RGB/FLOAT row length 70");
    touched = 0;
    for (y = 0; y < 21; y++)
        for (x = (y < 20 ? 30 : 0) * 3; x < 70 * 3; x++)
            if (fbuf[y * 70 * 3 + x] != -9.0f)
                touched++;
    sg_text("readpixels", "RGB/FLOAT row length 70: values written outside the 30x20 rectangle %d\n", touched);
    memset(img, 0, sizeof img);
    for (y = 0; y < 20; y++)
        for (x = 0; x < 30; x++) {
            img[(y * 30 + x) * 4 + 0] = to_byte(fbuf[(y * 70 + x) * 3 + 0]);
            img[(y * 30 + x) * 4 + 1] = to_byte(fbuf[(y * 70 + x) * 3 + 1]);
            img[(y * 30 + x) * 4 + 2] = to_byte(fbuf[(y * 70 + x) * 3 + 2]);
            img[(y * 30 + x) * 4 + 3] = 255;
        }
    sg_write_image_ex("rgb_float_rowlength", 30, 20, img, 0, 0);

    /* RGBA / UNSIGNED_BYTE, row length 64, alignment 8, sub-rectangle 17x13 at (40,30) (partly the white
     * triangle). */
    glPixelStorei(GL_PACK_ROW_LENGTH, 64);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    memset(buf, SENTINEL, sizeof buf);
    glReadPixels(40, 30, 17, 13, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    sg_err("readpixels", "RGBA/UNSIGNED_BYTE row length 64 sub-rectangle");
    touched = 0;
    for (y = 0; y < 14; y++)
        for (x = (y < 13 ? 17 : 0) * 4; x < 64 * 4; x++)
            if (buf[y * 64 * 4 + x] != SENTINEL)
                touched++;
    sg_text("readpixels", "RGBA/UNSIGNED_BYTE row length 64: bytes written outside the 17x13 rectangle %d\n",
            touched);
    sg_write_image_ex("rgba_ubyte_rowlength", 17, 13, buf, 64 * 4, 0);

    /* RGB / UNSIGNED_BYTE, row length 50, alignment 4 (row = 150 -> 152 bytes). */
    glPixelStorei(GL_PACK_ROW_LENGTH, 50);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    memset(buf, SENTINEL, sizeof buf);
    glReadPixels(3, 2, 41, 40, GL_RGB, GL_UNSIGNED_BYTE, buf);
    sg_err("readpixels", "RGB/UNSIGNED_BYTE row length 50 alignment 4");
    touched = 0;
    for (y = 0; y < 41; y++)
        for (x = (y < 40 ? 41 : 0) * 3; x < 152; x++)
            if (buf[y * 152 + x] != SENTINEL)
                touched++;
    sg_text("readpixels", "RGB/UNSIGNED_BYTE row length 50: bytes written outside the 41x40 rectangle %d\n",
            touched);
    for (y = 0; y < 40; y++)
        for (x = 0; x < 41; x++) {
            img[(y * 41 + x) * 4 + 0] = buf[y * 152 + x * 3 + 0];
            img[(y * 41 + x) * 4 + 1] = buf[y * 152 + x * 3 + 1];
            img[(y * 41 + x) * 4 + 2] = buf[y * 152 + x * 3 + 2];
            img[(y * 41 + x) * 4 + 3] = 255;
        }
    sg_write_image_ex("rgb_ubyte_rowlength", 41, 40, img, 0, 0);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);

    /* DEPTH_COMPONENT / FLOAT and / UNSIGNED_BYTE */
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (i = 0; i < W * H; i++)
        fbuf[i] = -9.0f;
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, fbuf);
    sg_err("readpixels", "DEPTH_COMPONENT/FLOAT");
    for (i = 0; i < W * H; i++) {
        img[i * 4 + 0] = img[i * 4 + 1] = img[i * 4 + 2] = to_byte(fbuf[i]);
        img[i * 4 + 3] = 255;
    }
    sg_write_image_ex("depth_float", W, H, img, 0, 0);
    sg_text("readpixels", "DEPTH_COMPONENT/FLOAT clear (0,46) %.6g, white triangle (45,30) %.6g\n",
            (double)fbuf[46 * W], (double)fbuf[30 * W + 45]);

    memset(buf, SENTINEL, sizeof buf);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, buf);
    sg_err("readpixels", "DEPTH_COMPONENT/UNSIGNED_BYTE");
    touched = 0;
    for (i = W * H; i < W * H + 64; i++)
        if (buf[i] != SENTINEL)
            touched++;
    sg_text("readpixels", "DEPTH_COMPONENT/UNSIGNED_BYTE: bytes written past the end %d\n", touched);
    for (i = 0; i < W * H; i++) {
        img[i * 4 + 0] = img[i * 4 + 1] = img[i * 4 + 2] = buf[i];
        img[i * 4 + 3] = 255;
    }
    sg_write_image_ex("depth_ubyte", W, H, img, 0, 0);
    return 0;
}
