//! Clipping a window rectangle of pixels to the framebuffer, before any loop over its pixels.
//!
//! GL 1.5 §4.3.2 (ReadPixels): "If any of these pixels lies outside of the window allocated to the current GL
//! context, the values obtained for those pixels are undefined"; softgl, like Mesa (`_mesa_clip_readpixels`),
//! reads only the pixels inside and leaves the caller's memory for the others untouched. The same clipping serves
//! every command that takes a window rectangle: glReadPixels now, and glDrawPixels (§4.3.1, fragments outside the
//! window are discarded), glCopyPixels (§4.3.3), glBitmap (§3.7) and glCopyTexImage (§3.8.2) to come, so that a
//! command costs its overlap with the framebuffer, not the size it is asked for.
//!
//! Input: the rectangle as GL passes it (GLint origin, GLsizei size: any i32, INT_MIN and INT_MAX included; a
//! negative size is an empty rectangle here, the commands reject it with GL_INVALID_VALUE before) and the
//! framebuffer's size. Output: the overlap in framebuffer coordinates, and where it starts in the caller's image
//! (pixels and rows to skip, as GL_PACK_SKIP_PIXELS / GL_PACK_SKIP_ROWS would). The arithmetic is done in i64,
//! where `x + width` of two i32 cannot overflow (Mesa's C version can).

/// The part of a window rectangle inside the framebuffer.
///
/// # Guarantees
/// `width` and `height` are at least 1; `x + width <= fb_width` and `y + height <= fb_height`; `skip_pixels +
/// width` and `skip_rows + height` are at most the rectangle's width and height.
///
/// ```
/// # use softgl::pixel_rect::{Overlap, clip};
/// // A 10 x 10 rectangle at (-3, 5) on an 8 x 8 framebuffer: columns 0..7 and rows 5..8 are inside, the
/// // caller's image skips 3 pixels of each row.
/// let o = clip(-3, 5, 10, 10, 8, 8).unwrap();
/// assert_eq!(o, Overlap { x: 0, y: 5, width: 7, height: 3, skip_pixels: 3, skip_rows: 0 });
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Overlap {
    /// First framebuffer column inside the rectangle.
    pub x: usize,
    /// First framebuffer row inside the rectangle (row 0 is the bottom).
    pub y: usize,
    /// Columns inside.
    pub width: usize,
    /// Rows inside.
    pub height: usize,
    /// Columns of the caller's image left of the overlap (outside the framebuffer).
    pub skip_pixels: usize,
    /// Rows of the caller's image below the overlap (outside the framebuffer).
    pub skip_rows: usize,
}

/// The overlap of the `width` x `height` rectangle at window position (x, y) with a `fb_width` x `fb_height`
/// framebuffer, or None when they do not overlap (or the rectangle is empty).
///
/// ```
/// use softgl::pixel_rect::{Overlap, clip};
/// // Issue 9's reads on a 44 x 222 framebuffer: nothing of the first is inside.
/// assert_eq!(clip(-8602, 0, 4, i32::MAX, 44, 222), None);
/// let o = clip(7, 0, i32::MAX, 96, 44, 222).unwrap();
/// assert_eq!(o, Overlap { x: 7, y: 0, width: 37, height: 96, skip_pixels: 0, skip_rows: 0 });
/// // Left of and below the framebuffer: the overlap starts that far into the caller's image.
/// let o = clip(-(i32::MAX - 100), -(i32::MAX - 300), i32::MAX, i32::MAX, 44, 222).unwrap();
/// assert_eq!((o.x, o.y, o.width, o.height), (0, 0, 44, 222));
/// assert_eq!((o.skip_pixels, o.skip_rows), (i32::MAX as usize - 100, i32::MAX as usize - 300));
/// assert_eq!(clip(i32::MIN, i32::MIN, i32::MAX, i32::MAX, 44, 222), None); // ends at -1
/// assert_eq!(clip(0, 0, 0, 5, 44, 222), None);
/// assert_eq!(clip(0, 0, -5, 5, 44, 222), None);
/// ```
pub fn clip(x: i32, y: i32, width: i32, height: i32, fb_width: usize, fb_height: usize) -> Option<Overlap> {
    let (x0, x1) = clip_span(x, width, fb_width)?;
    let (y0, y1) = clip_span(y, height, fb_height)?;
    // Each difference is in 0..=2^32 and fits a usize on 64-bit targets; on 32-bit ones the skips are at most
    // 2^31 and the sizes at most the framebuffer's.
    Some(Overlap {
        x: x0 as usize,
        y: y0 as usize,
        width: (x1 - x0) as usize,
        height: (y1 - y0) as usize,
        skip_pixels: (x0 - x as i64) as usize,
        skip_rows: (y0 - y as i64) as usize,
    })
}

/// The interval `[start, start + len)` clipped to `[0, limit)`, as a non-empty `(lo, hi)`.
fn clip_span(start: i32, len: i32, limit: usize) -> Option<(i64, i64)> {
    let limit = i64::try_from(limit).unwrap_or(i64::MAX);
    let lo = i64::from(start).max(0);
    let hi = (i64::from(start) + i64::from(len)).min(limit);
    (lo < hi).then_some((lo, hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The overlap counted pixel by pixel, for small rectangles.
    fn brute(x: i32, y: i32, w: i32, h: i32, fw: usize, fh: usize) -> Option<Overlap> {
        let inside = |v: i64, n: usize| v >= 0 && v < n as i64;
        let cols: Vec<i64> = (0..w.max(0) as i64).map(|c| x as i64 + c).filter(|&c| inside(c, fw)).collect();
        let rows: Vec<i64> = (0..h.max(0) as i64).map(|r| y as i64 + r).filter(|&r| inside(r, fh)).collect();
        if cols.is_empty() || rows.is_empty() {
            return None;
        }
        Some(Overlap {
            x: cols[0] as usize,
            y: rows[0] as usize,
            width: cols.len(),
            height: rows.len(),
            skip_pixels: (cols[0] - x as i64) as usize,
            skip_rows: (rows[0] - y as i64) as usize,
        })
    }

    #[test]
    fn small_rectangles_match_a_pixel_by_pixel_count() {
        for x in -6..9 {
            for w in -1..12 {
                for (y, h) in [(-3, 5), (0, 1), (2, 9), (7, 2), (-1, 0)] {
                    assert_eq!(clip(x, y, w, h, 5, 7), brute(x, y, w, h, 5, 7), "{x} {y} {w} {h}");
                }
            }
        }
    }

    #[test]
    fn extreme_rectangles_neither_overflow_nor_overlap_wrongly() {
        let ext = [i32::MIN, i32::MIN + 1, -(1 << 30), -1, 0, 1, 43, 44, 1 << 30, i32::MAX - 1, i32::MAX];
        for &x in &ext {
            for &w in &ext {
                let got = clip(x, 0, w, 1, 44, 1);
                let (lo, hi) = ((x as i64).max(0), (x as i64 + w as i64).min(44));
                assert_eq!(got.is_some(), lo < hi, "{x} {w}");
                if let Some(o) = got {
                    assert_eq!((o.x as i64, o.width as i64, o.skip_pixels as i64), (lo, hi - lo, lo - x as i64));
                    assert!(o.skip_pixels + o.width <= w as usize);
                }
            }
        }
        assert_eq!(clip(0, 0, i32::MAX, i32::MAX, 0, 0), None);
        assert_eq!(clip(0, 0, i32::MAX, i32::MAX, usize::MAX, 1).map(|o| o.width), Some(i32::MAX as usize));
    }
}
