//! The framebuffer (GL 1.5 §4): an RGBA8 colour buffer and a depth buffer of 16, 24 or 32 bits, bottom row first.
//!
//! The colour buffer is 8-bit RGBA whatever the caller's layout, since every layout softgl accepts has 8 bits per
//! channel. It is either owned (a `Vec`, as OSMesa's contexts have: copied into the caller's buffer on glFlush /
//! glFinish by `write_to`) or borrowed from a Rust caller (`&mut [[u8; 4]]`, rendered into directly, no copy).

/// The caller's pixel layout for a colour buffer (OSMesa formats with GL_UNSIGNED_BYTE).
///
/// ```
/// # use glam::Vec4;
/// # use softgl::framebuffer::ColorLayout;
/// # use softgl::{ClearMask, Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 1, 1);
/// ctx.clear_color(Vec4::new(1.0, 0.5, 0.0, 1.0)).unwrap();
/// ctx.clear(ClearMask::COLOR).unwrap();
/// let mut argb = [0u8; 4];
/// ctx.copy_to(&mut argb, ColorLayout::Argb, 1, true).unwrap();
/// assert_eq!(argb, [255, 255, 128, 0]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorLayout {
    /// R, G, B, A bytes.
    Rgba,
    /// B, G, R, A bytes.
    Bgra,
    /// A, R, G, B bytes.
    Argb,
    /// R, G, B bytes.
    Rgb,
    /// B, G, R bytes.
    Bgr,
    /// 16-bit 5-6-5 packed RGB, native byte order.
    Rgb565,
}

impl ColorLayout {
    /// Bytes per pixel.
    ///
    /// ```
    /// # use softgl::framebuffer::ColorLayout;
    /// assert_eq!(ColorLayout::Bgra.bytes_per_pixel(), 4);
    /// assert_eq!(ColorLayout::Bgr.bytes_per_pixel(), 3);
    /// assert_eq!(ColorLayout::Rgb565.bytes_per_pixel(), 2);
    /// ```
    pub fn bytes_per_pixel(self) -> usize {
        match self {
            ColorLayout::Rgba | ColorLayout::Bgra | ColorLayout::Argb => 4,
            ColorLayout::Rgb | ColorLayout::Bgr => 3,
            ColorLayout::Rgb565 => 2,
        }
    }

    /// Writes one RGBA pixel in this layout into `out` (which holds `bytes_per_pixel()` bytes).
    ///
    /// ```
    /// # use softgl::framebuffer::ColorLayout;
    /// let mut bgr = [0u8; 3];
    /// ColorLayout::Bgr.store([10, 20, 30, 40], &mut bgr);
    /// assert_eq!(bgr, [30, 20, 10]);
    /// let mut rgb565 = [0u8; 2];
    /// ColorLayout::Rgb565.store([255, 0, 0, 255], &mut rgb565);
    /// assert_eq!(u16::from_ne_bytes(rgb565), 0xF800); // red: the top 5 bits
    /// ```
    #[inline]
    pub fn store(self, rgba: [u8; 4], out: &mut [u8]) {
        let [r, g, b, a] = rgba;
        // Fixed-size stores: a slice copy of a run-time length would be a memcpy call per pixel.
        let mut put = |bytes: &[u8]| {
            for (o, &v) in out.iter_mut().zip(bytes) {
                *o = v;
            }
        };
        match self {
            ColorLayout::Rgba => put(&[r, g, b, a]),
            ColorLayout::Bgra => put(&[b, g, r, a]),
            ColorLayout::Argb => put(&[a, r, g, b]),
            ColorLayout::Rgb => put(&[r, g, b]),
            ColorLayout::Bgr => put(&[b, g, r]),
            ColorLayout::Rgb565 => {
                let v = ((r as u16 >> 3) << 11) | ((g as u16 >> 2) << 5) | (b as u16 >> 3);
                put(&v.to_ne_bytes());
            }
        }
    }
}

/// What a colour buffer can live in: a `Vec<[u8; 4]>` the framebuffer owns, or a caller's `&mut [[u8; 4]]`.
///
/// ```
/// use softgl::framebuffer::{ColorStorage, Framebuffer};
/// fn pixels<C: ColorStorage>(fb: &Framebuffer<C>) -> usize {
///     fb.color.as_ref().len()
/// }
/// let mut mine = vec![[0u8; 4]; 6];
/// assert_eq!(pixels(&Framebuffer::borrowed(&mut mine, 3, 2, 0).unwrap()), 6);
/// assert_eq!(pixels(&Framebuffer::new(3, 2, 0)), 6);
/// ```
pub trait ColorStorage: AsRef<[[u8; 4]]> + AsMut<[[u8; 4]]> {}

impl<T: AsRef<[[u8; 4]]> + AsMut<[[u8; 4]]>> ColorStorage for T {}

/// `n` zeroed values, or None when the memory cannot be had.
fn zeroed<T: Clone + Default>(n: usize) -> Option<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(n).ok()?;
    v.resize(n, T::default());
    Some(v)
}

/// Colour and depth storage for one context. `C` holds the colour pixels: owned by default, or borrowed.
///
/// ```
/// # use glam::Vec4;
/// # use softgl::{ClearMask, Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 3, 2);
/// ctx.clear_color(Vec4::new(0.0, 0.0, 1.0, 1.0)).unwrap();
/// ctx.clear(ClearMask::COLOR | ClearMask::DEPTH).unwrap();
/// let fb = ctx.framebuffer();
/// assert_eq!((fb.color.len(), fb.depth.len()), (6, 6));
/// assert!(fb.color.iter().all(|&p| p == [0, 0, 255, 255]));
/// assert!(fb.depth.iter().all(|&d| d == fb.depth_max()));
/// ```
#[derive(Clone, Debug)]
pub struct Framebuffer<C = Vec<[u8; 4]>> {
    width: usize,
    height: usize,
    /// RGBA8 pixels, row 0 at the bottom, `width` per row.
    pub color: C,
    /// Depth values in [0, depth_max()], row 0 at the bottom; empty when there is no depth buffer.
    pub depth: Vec<u32>,
    depth_bits: u32,
}

impl Framebuffer {
    /// A framebuffer of `width` x `height` with `depth_bits` (0, 16, 24 or 32) of depth, all zero.
    ///
    /// ```
    /// # use softgl::framebuffer::Framebuffer;
    /// let fb = Framebuffer::new(4, 2, 16);
    /// assert_eq!((fb.width(), fb.height(), fb.depth_bits()), (4, 2, 16));
    /// assert!(fb.color.iter().all(|&p| p == [0; 4]) && fb.depth == vec![0; 8]);
    /// assert!(Framebuffer::new(4, 2, 0).depth.is_empty()); // no depth buffer
    /// ```
    ///
    /// # Panics
    /// When the memory cannot be had; `try_new` reports that instead.
    pub fn new(width: usize, height: usize, depth_bits: u32) -> Self {
        Self::try_new(width, height, depth_bits).expect("framebuffer allocation")
    }

    /// As `new`, but None when the buffers cannot be allocated (GL_OUT_OF_MEMORY for the caller).
    ///
    /// ```
    /// # use softgl::framebuffer::Framebuffer;
    /// assert!(Framebuffer::try_new(2, 2, 24).is_some());
    /// assert!(Framebuffer::try_new(usize::MAX, 2, 24).is_none()); // the size overflows
    /// ```
    pub fn try_new(width: usize, height: usize, depth_bits: u32) -> Option<Self> {
        let n = width.checked_mul(height)?;
        let color = zeroed(n)?;
        let depth = if depth_bits > 0 { zeroed(n)? } else { Vec::new() };
        Some(Framebuffer { width, height, color, depth, depth_bits })
    }

    /// Resizes to `width` x `height`; contents become undefined (zero), as after a resize in Mesa. Returns false
    /// (leaving the buffer as it was) when the memory cannot be had.
    ///
    /// ```
    /// # use softgl::framebuffer::Framebuffer;
    /// let mut fb = Framebuffer::new(2, 2, 24);
    /// fb.color[0] = [9; 4];
    /// assert!(fb.resize(3, 1));
    /// assert_eq!((fb.width(), fb.color[0], fb.depth.len()), (3, [0; 4], 3));
    /// assert!(!fb.resize(usize::MAX, 2)); // cannot be had: unchanged
    /// assert_eq!(fb.width(), 3);
    /// ```
    pub fn resize(&mut self, width: usize, height: usize) -> bool {
        if width != self.width || height != self.height {
            match Framebuffer::try_new(width, height, self.depth_bits) {
                Some(fb) => *self = fb,
                None => return false,
            }
        }
        true
    }
}

impl<'a> Framebuffer<&'a mut [[u8; 4]]> {
    /// A framebuffer that renders into `color` (RGBA, row 0 at the bottom, `width` pixels per row; its contents
    /// are kept), with its own depth buffer of `depth_bits`. None when `color` holds fewer than width × height
    /// pixels or the depth buffer cannot be allocated.
    ///
    /// ```
    /// # use softgl::framebuffer::Framebuffer;
    /// let mut mine = vec![[5u8; 4]; 4 * 3];
    /// let fb = Framebuffer::borrowed(&mut mine, 4, 3, 16).unwrap();
    /// assert_eq!((fb.pixels()[0], fb.depth.len(), fb.depth_max()), ([5; 4], 12, 0xFFFF)); // kept; own depth
    /// assert!(Framebuffer::borrowed(&mut mine, 4, 4, 16).is_none()); // 12 pixels are not 16
    /// ```
    pub fn borrowed(color: &'a mut [[u8; 4]], width: usize, height: usize, depth_bits: u32) -> Option<Self> {
        let n = width.checked_mul(height)?;
        if color.len() < n {
            return None;
        }
        let color = &mut color[..n];
        let depth = if depth_bits > 0 { zeroed(n)? } else { Vec::new() };
        Some(Framebuffer { width, height, color, depth, depth_bits })
    }
}

impl<C: ColorStorage> Framebuffer<C> {
    /// Width in pixels.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 40, 30);
    /// assert_eq!(ctx.framebuffer().width(), 40);
    /// ```
    pub fn width(&self) -> usize {
        self.width
    }

    /// Height in pixels.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 40, 30);
    /// assert_eq!(ctx.framebuffer().height(), 30);
    /// ```
    pub fn height(&self) -> usize {
        self.height
    }

    /// The colour and depth pixels, for the rasterizer to split into bands.
    ///
    /// ```
    /// # use softgl::framebuffer::Framebuffer;
    /// let mut fb = Framebuffer::new(2, 1, 24);
    /// let (color, depth) = fb.planes_mut();
    /// color[1] = [1, 2, 3, 4];
    /// depth[0] = 7;
    /// assert_eq!((fb.color[1], fb.depth[0]), ([1, 2, 3, 4], 7));
    /// ```
    pub fn planes_mut(&mut self) -> (&mut [[u8; 4]], &mut [u32]) {
        (self.color.as_mut(), &mut self.depth)
    }

    /// The colour pixels, row 0 at the bottom.
    ///
    /// ```
    /// # use softgl::framebuffer::Framebuffer;
    /// let mut fb = Framebuffer::new(2, 1, 0);
    /// fb.color[1] = [1, 2, 3, 4];
    /// assert_eq!(fb.pixels(), &[[0; 4], [1, 2, 3, 4]]);
    /// ```
    pub fn pixels(&self) -> &[[u8; 4]] {
        self.color.as_ref()
    }

    /// Bits of depth: 0 (none), 16, 24 or 32.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig { depth_bits: 0, ..Default::default() }, 4, 4);
    /// assert_eq!(ctx.framebuffer().depth_bits(), 0);
    /// let mut ctx = Context::with_size(ContextConfig { depth_bits: 1, ..Default::default() }, 4, 4);
    /// assert_eq!(ctx.framebuffer().depth_bits(), 16); // rounded up as OSMesa does
    /// ```
    pub fn depth_bits(&self) -> u32 {
        self.depth_bits
    }

    /// The largest depth value, 2^bits - 1 (0 without a depth buffer).
    ///
    /// ```
    /// # use softgl::framebuffer::Framebuffer;
    /// assert_eq!(Framebuffer::new(1, 1, 16).depth_max(), 0xFFFF);
    /// assert_eq!(Framebuffer::new(1, 1, 32).depth_max(), u32::MAX);
    /// assert_eq!(Framebuffer::new(1, 1, 0).depth_max(), 0);
    /// ```
    pub fn depth_max(&self) -> u32 {
        match self.depth_bits {
            0 => 0,
            32 => u32::MAX,
            b => (1u32 << b) - 1,
        }
    }

    /// Clears the pixels of `rect` (x0, y0, x1, y1; exclusive ends): colour channels where `mask` is set, and
    /// the depth to `depth` when given.
    ///
    /// ```
    /// # use softgl::framebuffer::Framebuffer;
    /// let mut fb = Framebuffer::new(3, 2, 24);
    /// // Pixels x in 1..3 of row 0; red and alpha only; the depth stays.
    /// fb.clear([1, 0, 3, 1], Some(([9, 9, 9, 9], [true, false, false, true])), None);
    /// assert_eq!((fb.color[0], fb.color[1], fb.color[3 + 1]), ([0; 4], [9, 0, 0, 9], [0; 4]));
    /// fb.clear([0, 0, 3, 2], None, Some(5));
    /// assert!(fb.depth.iter().all(|&d| d == 5));
    /// ```
    pub fn clear(&mut self, rect: [usize; 4], color: Option<([u8; 4], [bool; 4])>, depth: Option<u32>) {
        use rayon::prelude::*;
        let [x0, y0, x1, y1] = rect;
        let w = self.width;
        if w == 0 || y0 >= y1 || x0 >= x1 {
            return;
        }
        // Large clears (a whole frame, say) run on all cores, a row at a time.
        let parallel = (x1 - x0) * (y1 - y0) >= 1 << 16;
        if let Some((c, mask)) = color {
            let fill = |row: &mut [[u8; 4]]| {
                let pixels = &mut row[x0..x1];
                if mask == [true; 4] {
                    pixels.fill(c);
                } else {
                    for px in pixels {
                        for ch in 0..4 {
                            if mask[ch] {
                                px[ch] = c[ch];
                            }
                        }
                    }
                }
            };
            let rows = &mut self.color.as_mut()[y0 * w..y1 * w];
            if parallel {
                rows.par_chunks_mut(w).for_each(fill);
            } else {
                rows.chunks_mut(w).for_each(fill);
            }
        }
        if let (Some(d), false) = (depth, self.depth.is_empty()) {
            let rows = &mut self.depth[y0 * w..y1 * w];
            if parallel {
                rows.par_chunks_mut(w).for_each(|row| row[x0..x1].fill(d));
            } else {
                rows.chunks_mut(w).for_each(|row| row[x0..x1].fill(d));
            }
        }
    }

    /// Copies the colour buffer into `dst` in `layout`, with rows `row_length` pixels apart; row 0 of `dst` is the
    /// bottom row when `y_up`, the top row otherwise.
    ///
    /// Does nothing if `dst` is too small for the copy.
    ///
    /// ```
    /// # use softgl::framebuffer::{ColorLayout, Framebuffer};
    /// let mut fb = Framebuffer::new(1, 2, 0);
    /// fb.color = vec![[1, 2, 3, 4], [5, 6, 7, 8]]; // bottom row, then top row
    /// let mut out = [0u8; 6];
    /// fb.write_to(&mut out, ColorLayout::Rgb, 1, false); // top row first
    /// assert_eq!(out, [5, 6, 7, 1, 2, 3]);
    /// let mut small = [0u8; 5];
    /// fb.write_to(&mut small, ColorLayout::Rgb, 1, true); // too small: nothing written
    /// assert_eq!(small, [0; 5]);
    /// ```
    pub fn write_to(&self, dst: &mut [u8], layout: ColorLayout, row_length: usize, y_up: bool) {
        let bpp = layout.bytes_per_pixel();
        let row_length = row_length.max(self.width);
        if self.height == 0 || self.width == 0 || dst.len() < ((self.height - 1) * row_length + self.width) * bpp {
            return;
        }
        use rayon::prelude::*;
        let (w, h) = (self.width, self.height);
        let color = self.color.as_ref();
        // One destination row (`row_length` pixels, the last one possibly cut to `w`) from source row y.
        let copy = |(d, out): (usize, &mut [u8])| {
            let y = if y_up { d } else { h - 1 - d };
            let src = &color[y * w..(y + 1) * w];
            if layout == ColorLayout::Rgba {
                // The buffer's own layout: a row is one copy.
                out[..w * 4].copy_from_slice(src.as_flattened());
            } else {
                for (px, o) in src.iter().zip(out.chunks_exact_mut(bpp)) {
                    layout.store(*px, o);
                }
            }
        };
        let rows = &mut dst[..((h - 1) * row_length + w) * bpp];
        // A whole frame is copied on all cores.
        if w * h >= 1 << 16 {
            rows.par_chunks_mut(row_length * bpp).enumerate().for_each(copy);
        } else {
            rows.chunks_mut(row_length * bpp).enumerate().for_each(copy);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clear_respects_mask_and_rect() {
        let mut fb = Framebuffer::new(4, 3, 24);
        fb.clear([0, 0, 4, 3], Some(([10, 20, 30, 40], [true; 4])), Some(7));
        fb.clear([1, 1, 3, 2], Some(([99, 99, 99, 99], [false, true, false, true])), None);
        assert_eq!(fb.color[0], [10, 20, 30, 40]);
        assert_eq!(fb.color[4 + 1], [10, 99, 30, 99]);
        assert_eq!(fb.color[4 + 3], [10, 20, 30, 40]);
        assert!(fb.depth.iter().all(|&d| d == 7));
        assert_eq!(fb.depth_max(), 0xFF_FFFF);
    }

    #[test]
    fn write_to_flips_and_converts() {
        let mut fb = Framebuffer::new(2, 2, 0);
        fb.color = vec![[1, 2, 3, 4], [5, 6, 7, 8], [9, 10, 11, 12], [13, 14, 15, 16]];
        let mut out = vec![0u8; 3 * 3 * 2];
        fb.write_to(&mut out, ColorLayout::Bgr, 3, false);
        // Top row (y = 1) first.
        assert_eq!(&out[0..6], &[11, 10, 9, 15, 14, 13]);
        assert_eq!(&out[9..15], &[3, 2, 1, 7, 6, 5]);
        let mut small = vec![0u8; 5];
        fb.write_to(&mut small, ColorLayout::Rgba, 2, true);
        assert_eq!(small, vec![0u8; 5]);
    }
}
