//! glReadPixels of huge rectangles (INT_MAX sizes, INT_MIN and huge negative origins) on a small context: the
//! call costs its overlap with the framebuffer, not the size it is asked for, and writes the overlap and nothing
//! else.
//!
//! The caller's buffer is an address-space reservation as large as the packed image (mmap PROT_NONE,
//! MAP_NORESERVE): only the pages the overlap is written to are made readable and writable, so a write anywhere
//! else crashes the test. Each call must return within a second: a correctness bound for an O(overlap) algorithm
//! (the old row-by-row walk took seconds to half an hour on these calls), not a benchmark.

use softgl::enums::*;
use softgl::ffi::gl::*;
use std::collections::HashMap;
use std::ptr::null_mut;
use std::time::{Duration, Instant};

/// The context of issue 9's report: 44 x 222.
const W: i32 = 44;
const H: i32 = 222;
const SENTINEL: u8 = 0xA5;

mod support;

/// A current 44 x 222 RGBA context with a different colour in every pixel.
fn painted() -> support::Current {
    let c = support::Current::new(W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W as f64, 0.0, H as f64, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_POINTS);
    for y in 0..H {
        for x in 0..W {
            glColor4ub((x * 5) as u8, y as u8, ((x + y) * 3) as u8, (255 - x * 3 - y) as u8);
            glVertex2f(x as f32 + 0.5, y as f32 + 0.5);
        }
    }
    glEnd();
    glFinish();
    assert_eq!(glGetError(), GL_NO_ERROR);
    c
}

/// Bytes per pixel of the formats and types used here.
fn pixel_bytes(format: u32, ty: u32) -> usize {
    let n = match format {
        GL_RGBA => 4,
        GL_RGB => 3,
        _ => 1,
    };
    n * if ty == GL_FLOAT { 4 } else { 1 }
}

/// The framebuffer read in `format` / `ty` as a tightly packed image (GL_PACK_ALIGNMENT 1).
fn reference(format: u32, ty: u32) -> Vec<u8> {
    let mut out = vec![0u8; W as usize * H as usize * pixel_bytes(format, ty)];
    unsafe {
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, W, H, format, ty, out.as_mut_ptr().cast());
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
    out
}

/// An address-space reservation of `len` bytes, inaccessible until `open` makes pages of it writable.
struct Reservation {
    base: *mut u8,
    len: usize,
    page: usize,
    /// Byte ranges made accessible (page-aligned).
    open: Vec<(usize, usize)>,
}

impl Reservation {
    fn new(len: usize) -> Reservation {
        let page = unsafe { libc::sysconf(libc::_SC_PAGESIZE) } as usize;
        let len = len.max(1).div_ceil(page) * page;
        let flags = libc::MAP_PRIVATE | libc::MAP_ANONYMOUS | libc::MAP_NORESERVE;
        let base = unsafe { libc::mmap(null_mut(), len, libc::PROT_NONE, flags, -1, 0) };
        assert_ne!(base, libc::MAP_FAILED, "cannot reserve {len} bytes of address space");
        Reservation { base: base.cast(), len, page, open: Vec::new() }
    }

    /// Makes the pages holding bytes `start..end` readable and writable, and fills them with SENTINEL.
    fn open(&mut self, start: usize, end: usize) {
        let (a, b) = (start / self.page * self.page, end.div_ceil(self.page) * self.page);
        assert!(b <= self.len);
        let rw = libc::PROT_READ | libc::PROT_WRITE;
        assert_eq!(unsafe { libc::mprotect(self.base.add(a).cast(), b - a, rw) }, 0);
        unsafe { std::ptr::write_bytes(self.base.add(a), SENTINEL, b - a) };
        self.open.push((a, b));
    }

    fn byte(&self, i: usize) -> u8 {
        unsafe { *self.base.add(i) }
    }
}

impl Drop for Reservation {
    fn drop(&mut self) {
        unsafe { libc::munmap(self.base.cast(), self.len) };
    }
}

/// Reads the `w` x `h` rectangle at (x, y) into a reservation as large as the packed image (default pack
/// parameters: rows 4-byte aligned), with only the pages of the overlap with the framebuffer accessible; checks
/// that the call takes under a second, raises no error, writes the framebuffer's pixels over the overlap and leaves
/// every other accessible byte untouched. Returns the number of pixels written.
fn read_huge(x: i32, y: i32, w: i32, h: i32, format: u32, ty: u32) -> usize {
    let pb = pixel_bytes(format, ty);
    let reference = reference(format, ty);
    let (wu, hu) = (w as usize, h as usize);
    let stride = (wu * pb).div_ceil(4) * 4;
    let size = if wu == 0 || hu == 0 { 0 } else { (hu - 1) * stride + wu * pb };
    let mut buf = Reservation::new(size);

    // The overlap, computed here in i64 independently of the library.
    let cols = (x as i64).max(0)..(x as i64 + w as i64).min(W as i64);
    let rows = (y as i64).max(0)..(y as i64 + h as i64).min(H as i64);
    let mut expected = HashMap::new();
    for fy in rows.clone() {
        if cols.is_empty() {
            break;
        }
        let row_start = (fy - y as i64) as usize * stride;
        let start = row_start + (cols.start - x as i64) as usize * pb;
        let end = row_start + (cols.end - x as i64) as usize * pb;
        buf.open(start, end);
        for fx in cols.clone() {
            let dst = row_start + (fx - x as i64) as usize * pb;
            let src = (fy as usize * W as usize + fx as usize) * pb;
            for k in 0..pb {
                expected.insert(dst + k, reference[src + k]);
            }
        }
    }

    let t = Instant::now();
    unsafe { glReadPixels(x, y, w, h, format, ty, buf.base.cast()) };
    let took = t.elapsed();
    assert_eq!(glGetError(), GL_NO_ERROR, "glReadPixels({x}, {y}, {w}, {h})");
    assert!(took < Duration::from_secs(1), "glReadPixels({x}, {y}, {w}, {h}) took {took:?}");

    for &(a, b) in &buf.open {
        for i in a..b {
            let want = expected.get(&i).copied().unwrap_or(SENTINEL);
            assert_eq!(buf.byte(i), want, "glReadPixels({x}, {y}, {w}, {h}): byte {i}");
        }
    }
    expected.len() / pb
}

#[test]
fn int_max_rows_far_left_write_nothing_quickly() {
    let _c = painted();
    // Issue 9's first call: 6-10 s before clipping; no column overlaps.
    assert_eq!(read_huge(-8602, 0, 4, i32::MAX, GL_ALPHA, GL_BYTE), 0);
}

#[test]
fn int_max_columns_write_the_overlap_quickly() {
    let _c = painted();
    // Issue 9's second call: about half an hour before clipping.
    assert_eq!(read_huge(7, 0, i32::MAX, 96, GL_ALPHA, GL_BYTE), (W as usize - 7) * 96);
    assert_eq!(read_huge(-3, 5, i32::MAX, 96, GL_ALPHA, GL_BYTE), W as usize * 96);
    // Four floats a pixel: rows 32 GiB apart.
    assert_eq!(read_huge(-1, -2, i32::MAX, 8, GL_RGBA, GL_FLOAT), W as usize * 6);
}

#[test]
fn huge_negative_origins_skip_into_the_image() {
    let _c = painted();
    // 2^31 - 101 rows below the framebuffer are skipped; rows 0..100 overlap.
    assert_eq!(read_huge(-2, -(i32::MAX - 100), 4, i32::MAX, GL_ALPHA, GL_UNSIGNED_BYTE), 2 * 100);
    // 2^31 - 101 columns left of it are skipped; the whole width overlaps.
    assert_eq!(read_huge(-(i32::MAX - 100), 1, i32::MAX, 2, GL_RGB, GL_UNSIGNED_BYTE), W as usize * 2);
    // Both at once, with the rectangle ending inside the framebuffer.
    assert_eq!(read_huge(-(i32::MAX - 20), -1000, i32::MAX, 1010, GL_ALPHA, GL_BYTE), 20 * 10);
    assert_eq!(read_huge(-(1 << 30), -(1 << 12), (1 << 30) + 3, (1 << 12) + 2, GL_ALPHA, GL_BYTE), 6);
}

#[test]
fn int_min_and_int_max_origins_write_nothing() {
    let _c = painted();
    assert_eq!(read_huge(i32::MIN, 0, i32::MAX, 3, GL_ALPHA, GL_BYTE), 0);
    assert_eq!(read_huge(0, i32::MIN, 4, i32::MAX, GL_ALPHA, GL_BYTE), 0);
    assert_eq!(read_huge(i32::MIN, i32::MIN, 1, 1, GL_RGBA, GL_FLOAT), 0);
    assert_eq!(read_huge(i32::MAX, 0, i32::MAX, 2, GL_ALPHA, GL_BYTE), 0);
    assert_eq!(read_huge(0, i32::MAX, 4, i32::MAX, GL_ALPHA, GL_BYTE), 0);
    assert_eq!(read_huge(W, H, i32::MAX, 3, GL_ALPHA, GL_BYTE), 0);
}

#[test]
fn zero_sizes_write_nothing() {
    let _c = painted();
    assert_eq!(read_huge(0, 0, 0, i32::MAX, GL_RGBA, GL_FLOAT), 0);
    assert_eq!(read_huge(0, 0, i32::MAX, 0, GL_RGBA, GL_FLOAT), 0);
    assert_eq!(read_huge(i32::MIN, i32::MAX, 0, 0, GL_ALPHA, GL_BYTE), 0);
}

#[test]
fn a_request_past_the_address_space_is_refused_and_writes_nothing() {
    let _c = painted();
    // 2^31 rows of 2^31 RGBA floats: past isize::MAX bytes, so no caller can hold it; GL_INVALID_VALUE (Mesa
    // would write the overlap through its pointer arithmetic).
    let mut px = [3u8; 16];
    unsafe { glReadPixels(0, 0, i32::MAX, i32::MAX, GL_RGBA, GL_FLOAT, px.as_mut_ptr().cast()) };
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    assert_eq!(px, [3; 16]);
}
