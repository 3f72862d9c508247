//! OSMesa buffer layouts checked against softgl's own RGBA rendering of the same scene. For OSMESA_RGB this is the
//! only check: Mesa 22.3's llvmpipe renders RGB buffers corrupt (vertical stripes, in the user buffer and through
//! glReadPixels), so the comparison suite cannot use it (CONFORMANCE.md). RGB_565 is also compared with Mesa by
//! c_tests/osmesa_rgb565.c.

use softgl::enums::*;
use softgl::ffi::gl::*;
use softgl::ffi::osmesa::*;
use std::ptr::null_mut;

const W: i32 = 37;
const H: i32 = 23;

/// Renders a smooth triangle over a coloured clear into a `format` buffer of `bpp` bytes per pixel.
fn render(format: u32, ty: u32, bpp: usize) -> Vec<u8> {
    let ctx = OSMesaCreateContextExt(format, 16, 0, 0, null_mut());
    assert!(!ctx.is_null());
    let mut buf = vec![0x33u8; W as usize * H as usize * bpp];
    assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), ty, W, H), 1);
    glClearColor(0.2, 0.4, 0.6, 0.8);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor4f(1.0, 0.0, 0.0, 1.0);
    glVertex2f(-0.9, -0.8);
    glColor4f(0.0, 1.0, 0.0, 0.5);
    glVertex2f(0.85, -0.6);
    glColor4f(0.0, 0.0, 1.0, 0.2);
    glVertex2f(0.1, 0.9);
    glEnd();
    glFinish();
    OSMesaDestroyContext(ctx);
    buf
}

#[test]
fn rgb_buffers_hold_the_rgba_image_without_alpha() {
    let rgba = render(OSMESA_RGBA, GL_UNSIGNED_BYTE, 4);
    let rgb = render(OSMESA_RGB, GL_UNSIGNED_BYTE, 3);
    let expect: Vec<u8> = rgba.chunks(4).flat_map(|p| [p[0], p[1], p[2]]).collect();
    assert_eq!(rgb, expect);
    // The scene is not trivial: several distinct colours.
    let mut colours: Vec<&[u8]> = rgb.chunks(3).collect();
    colours.sort();
    colours.dedup();
    assert!(colours.len() > 50, "{} colours", colours.len());
}

#[test]
fn rgb565_buffers_hold_the_rgba_image_truncated() {
    let rgba = render(OSMESA_RGBA, GL_UNSIGNED_BYTE, 4);
    let packed = render(OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, 2);
    for (p, q) in rgba.chunks(4).zip(packed.chunks(2)) {
        let v = u16::from_ne_bytes([q[0], q[1]]);
        let want = ((p[0] as u16 >> 3) << 11) | ((p[1] as u16 >> 2) << 5) | (p[2] as u16 >> 3);
        assert_eq!(v, want);
    }
}
