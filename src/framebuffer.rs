//! The framebuffer (GL 1.5 §4): an RGBA8 colour buffer, a depth buffer of 16, 24 or 32 bits, an 8-bit stencil
//! buffer and an accumulation buffer of signed 16-bit RGBA (each of the last three only when the context was
//! created with it, as Mesa's OSMesa sizes them), every plane bottom row first, `width` pixels per row, so that
//! one index addresses a pixel in all of them.
//!
//! The stencil plane is a separate `Vec<u8>` beside the depth plane (Mesa packs Z24S8 into one word; softgl
//! packs only for OSMesaGetDepthBuffer, `ffi/osmesa.rs`). glAccum's arithmetic is Mesa's `main/accum.c` on its
//! RGBA_SNORM16 buffer (`Accum`, below).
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

/// The bits of the buffers besides colour that a framebuffer has: depth 0, 16, 24 or 32; stencil 0 or 8;
/// accumulation 0 or 16 per channel.
///
/// ```
/// # use softgl::framebuffer::{Framebuffer, Planes};
/// let fb = Framebuffer::try_with_planes(2, 2, Planes { depth_bits: 24, stencil_bits: 8, accum_bits: 16 }).unwrap();
/// assert_eq!((fb.stencil.len(), fb.accum.len()), (4, 4));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Planes {
    /// Depth bits.
    pub depth_bits: u32,
    /// Stencil bits.
    pub stencil_bits: u32,
    /// Accumulation bits per channel.
    pub accum_bits: u32,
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
    /// Stencil indices, row 0 at the bottom, indexed as `depth`; empty when there is no stencil buffer. The
    /// stencil test (GL 1.5 §4.1.5, before the depth test) reads and writes it in the fragment stage.
    pub stencil: Vec<u8>,
    /// The accumulation buffer, RGBA signed normalized 16-bit (v / 32767), row 0 at the bottom; empty when there
    /// is none.
    pub accum: Vec<[i16; 4]>,
    stencil_bits: u32,
    accum_bits: u32,
    /// A 32-bit depth buffer with llvmpipe's Z32_UNORM arithmetic (f32 depth, `fragment::depth_z32_llvmpipe`), as
    /// a GLX visual with 32 depth bits has; otherwise 32 bits are softgl's exact depth (f64).
    llvmpipe_depth32: bool,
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
        Self::try_with_planes(width, height, Planes { depth_bits, ..Planes::default() })
    }

    /// As `try_new`, with the stencil and accumulation buffers `planes` asks for (nonzero bits: present).
    ///
    /// ```
    /// # use softgl::framebuffer::{Framebuffer, Planes};
    /// let fb = Framebuffer::try_with_planes(3, 1, Planes { stencil_bits: 8, ..Planes::default() }).unwrap();
    /// assert_eq!((fb.depth_bits(), fb.stencil_bits(), fb.accum_bits()), (0, 8, 0));
    /// assert!(fb.depth.is_empty() && fb.stencil == vec![0; 3] && fb.accum.is_empty());
    /// ```
    pub fn try_with_planes(width: usize, height: usize, planes: Planes) -> Option<Self> {
        let n = width.checked_mul(height)?;
        let color = zeroed(n)?;
        Self::with_color(color, width, height, planes)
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
            match Framebuffer::try_with_planes(width, height, self.planes()) {
                Some(fb) => *self = Framebuffer { llvmpipe_depth32: self.llvmpipe_depth32, ..fb },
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
        Self::borrowed_with_planes(color, width, height, Planes { depth_bits, ..Planes::default() })
    }

    /// As `borrowed`, with the stencil and accumulation buffers `planes` asks for.
    ///
    /// ```
    /// # use softgl::framebuffer::{Framebuffer, Planes};
    /// let mut mine = vec![[0u8; 4]; 4];
    /// let fb = Framebuffer::borrowed_with_planes(&mut mine, 2, 2, Planes { accum_bits: 16, ..Planes::default() });
    /// assert_eq!(fb.unwrap().accum, vec![[0; 4]; 4]);
    /// ```
    pub fn borrowed_with_planes(color: &'a mut [[u8; 4]], width: usize, height: usize, planes: Planes) -> Option<Self> {
        let n = width.checked_mul(height)?;
        if color.len() < n {
            return None;
        }
        Framebuffer::with_color(&mut color[..n], width, height, planes)
    }
}

impl<C: ColorStorage> Framebuffer<C> {
    /// The framebuffer over `color` (width × height pixels) with the other planes allocated, zero.
    fn with_color(color: C, width: usize, height: usize, planes: Planes) -> Option<Self> {
        let n = width * height;
        fn plane<T: Clone + Default>(bits: u32, n: usize) -> Option<Vec<T>> {
            if bits > 0 { zeroed(n) } else { Some(Vec::new()) }
        }
        Some(Framebuffer {
            width,
            height,
            color,
            depth: plane(planes.depth_bits, n)?,
            depth_bits: planes.depth_bits,
            stencil: plane(planes.stencil_bits, n)?,
            accum: plane(planes.accum_bits, n)?,
            stencil_bits: if planes.stencil_bits > 0 { 8 } else { 0 },
            accum_bits: if planes.accum_bits > 0 { 16 } else { 0 },
            llvmpipe_depth32: false,
        })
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

    /// The colour, depth and stencil pixels, for the rasterizer to split into bands (depth and stencil empty
    /// when the buffer has none).
    ///
    /// ```
    /// # use softgl::framebuffer::Framebuffer;
    /// let mut fb = Framebuffer::new(2, 1, 24);
    /// let (color, depth, stencil) = fb.planes_mut();
    /// color[1] = [1, 2, 3, 4];
    /// depth[0] = 7;
    /// assert!(stencil.is_empty());
    /// assert_eq!((fb.color[1], fb.depth[0]), ([1, 2, 3, 4], 7));
    /// ```
    pub fn planes_mut(&mut self) -> (&mut [[u8; 4]], &mut [u32], &mut [u8]) {
        (self.color.as_mut(), &mut self.depth, &mut self.stencil)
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

    /// Bits of stencil: 0 (none) or 8.
    ///
    /// ```
    /// # use softgl::framebuffer::{Framebuffer, Planes};
    /// assert_eq!(Framebuffer::new(1, 1, 24).stencil_bits(), 0);
    /// let fb = Framebuffer::try_with_planes(1, 1, Planes { stencil_bits: 8, ..Planes::default() }).unwrap();
    /// assert_eq!(fb.stencil_bits(), 8);
    /// ```
    pub fn stencil_bits(&self) -> u32 {
        self.stencil_bits
    }

    /// Bits of each accumulation channel: 0 (none) or 16.
    ///
    /// ```
    /// # use softgl::framebuffer::{Framebuffer, Planes};
    /// assert_eq!(Framebuffer::new(1, 1, 24).accum_bits(), 0);
    /// let fb = Framebuffer::try_with_planes(0, 0, Planes { accum_bits: 16, ..Planes::default() }).unwrap();
    /// assert_eq!(fb.accum_bits(), 16); // also before it has a size
    /// ```
    pub fn accum_bits(&self) -> u32 {
        self.accum_bits
    }

    /// Whether a 32-bit depth buffer follows llvmpipe's Z32_UNORM arithmetic (`set_llvmpipe_depth32`).
    pub fn llvmpipe_depth32(&self) -> bool {
        self.llvmpipe_depth32 && self.depth_bits == 32
    }

    /// Makes a 32-bit depth buffer follow llvmpipe's Z32_UNORM arithmetic (the depth interpolated in f32 and
    /// converted as llvmpipe converts it, the clear value truncated as util_pack_z does) instead of softgl's exact
    /// f64 depth: what a GLX visual with 32 depth bits has, for headless GLUT (freeglut under Xvfb gets one).
    pub fn set_llvmpipe_depth32(&mut self, on: bool) {
        self.llvmpipe_depth32 = on;
    }

    /// The bits of the planes besides colour.
    pub fn planes(&self) -> Planes {
        Planes { depth_bits: self.depth_bits, stencil_bits: self.stencil_bits(), accum_bits: self.accum_bits() }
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

    /// Clears the stencil indices of `rect` (x0, y0, x1, y1; exclusive ends) to `value`, changing only the bits
    /// set in `mask` (glStencilMask); nothing without a stencil buffer.
    ///
    /// ```
    /// # use softgl::framebuffer::{Framebuffer, Planes};
    /// let mut fb = Framebuffer::try_with_planes(3, 1, Planes { stencil_bits: 8, ..Planes::default() }).unwrap();
    /// fb.clear_stencil([0, 0, 3, 1], 0xA5, 0xFF);
    /// fb.clear_stencil([1, 0, 2, 1], 0x33, 0x0F); // only the low four bits change
    /// assert_eq!(fb.stencil, vec![0xA5, 0xA3, 0xA5]);
    /// ```
    pub fn clear_stencil(&mut self, rect: [usize; 4], value: u8, mask: u8) {
        let [x0, y0, x1, y1] = rect;
        let w = self.width;
        if self.stencil.is_empty() || y0 >= y1 || x0 >= x1 {
            return;
        }
        for row in self.stencil[y0 * w..y1 * w].chunks_mut(w) {
            if mask == 0xFF {
                row[x0..x1].fill(value);
            } else {
                row[x0..x1].iter_mut().for_each(|s| *s = (*s & !mask) | (value & mask));
            }
        }
    }

    /// Clears the accumulation buffer's pixels of `rect` to `value`; nothing without an accumulation buffer.
    ///
    /// ```
    /// # use softgl::framebuffer::{Framebuffer, Planes};
    /// let mut fb = Framebuffer::try_with_planes(2, 1, Planes { accum_bits: 16, ..Planes::default() }).unwrap();
    /// fb.clear_accum([1, 0, 2, 1], [1, -2, 3, -4]);
    /// assert_eq!(fb.accum, vec![[0; 4], [1, -2, 3, -4]]);
    /// ```
    pub fn clear_accum(&mut self, rect: [usize; 4], value: [i16; 4]) {
        let [x0, y0, x1, y1] = rect;
        let w = self.width;
        if self.accum.is_empty() || y0 >= y1 || x0 >= x1 {
            return;
        }
        for row in self.accum[y0 * w..y1 * w].chunks_mut(w) {
            row[x0..x1].fill(value);
        }
    }

    /// glAccum's operation `op` with `value` on the pixels of `rect`, in Mesa's arithmetic (`main/accum.c` on an
    /// RGBA_SNORM16 buffer; `AccumOp` gives each formula). `color_mask` is glColorMask for GL_RETURN. Nothing
    /// without an accumulation buffer.
    ///
    /// ```
    /// # use softgl::framebuffer::{Accum, Framebuffer, Planes};
    /// let mut fb = Framebuffer::try_with_planes(1, 1, Planes { accum_bits: 16, ..Planes::default() }).unwrap();
    /// fb.color[0] = [255, 128, 0, 255];
    /// fb.accum_op([0, 0, 1, 1], Accum::Load, 0.5, [true; 4]);
    /// assert_eq!(fb.accum[0], [16383, 8223, 0, 16383]);
    /// fb.accum_op([0, 0, 1, 1], Accum::Return, 2.0, [true, true, false, true]);
    /// assert_eq!(fb.color[0], [255, 128, 0, 255]);
    /// ```
    pub fn accum_op(&mut self, rect: [usize; 4], op: Accum, value: f32, color_mask: [bool; 4]) {
        let [x0, y0, x1, y1] = rect;
        let w = self.width;
        if self.accum.is_empty() || y0 >= y1 || x0 >= x1 {
            return;
        }
        // Mesa skips the identities (which its arithmetic keeps anyway, but for NaN).
        match op {
            Accum::Add | Accum::Accum if value == 0.0 => return,
            Accum::Mult if value == 1.0 => return,
            _ => {}
        }
        let color = self.color.as_mut();
        for y in y0..y1 {
            let row = y * w;
            let acc = &mut self.accum[row + x0..row + x1];
            let col = &mut color[row + x0..row + x1];
            match op {
                Accum::Add => {
                    let incr = to_short(value * 32767.0);
                    acc.iter_mut().flatten().for_each(|a| *a = a.wrapping_add(incr));
                }
                Accum::Mult => acc.iter_mut().flatten().for_each(|a| *a = to_short(*a as f32 * value)),
                Accum::Accum | Accum::Load => {
                    let scale = value * 32767.0;
                    for (a, c) in acc.iter_mut().zip(col.iter()) {
                        for ch in 0..4 {
                            let v = to_short(unorm8_to_float(c[ch]) * scale);
                            a[ch] = if op == Accum::Load { v } else { a[ch].wrapping_add(v) };
                        }
                    }
                }
                Accum::Return => {
                    let scale = value / 32767.0;
                    for (a, c) in acc.iter().zip(col.iter_mut()) {
                        for ch in 0..4 {
                            if color_mask[ch] {
                                c[ch] = float_to_unorm8(a[ch] as f32 * scale);
                            }
                        }
                    }
                }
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

crate::error::gl_enum! {
    /// glAccum's operations (GL 1.5 §4.2.4), each as Mesa's `main/accum.c` computes it on signed 16-bit channels
    /// `a` (a value v in [-1, 1] stored as v·32767), with `short(x)` C's `(GLshort)` cast of a float on x86-64
    /// (truncation to a 32-bit integer, whose low 16 bits are kept; NaN and values beyond ±2^31 give 0), sums
    /// wrapping at 16 bits, and colours c read as c / 255 and written as rint(clamp(x, 0, 1) · 255).
    ///
    /// ```
    /// # use softgl::{GlError, framebuffer::Accum, enums::GL_RETURN};
    /// assert_eq!(Accum::try_from(GL_RETURN), Ok(Accum::Return));
    /// assert_eq!(Accum::try_from(0x0105), Err(GlError::InvalidEnum));
    /// ```
    Accum {
        /// GL_ACCUM: a += short(c · (value · 32767)).
        Accum = crate::enums::GL_ACCUM,
        /// GL_LOAD: a = short(c · (value · 32767)).
        Load = crate::enums::GL_LOAD,
        /// GL_RETURN: c = a · (value / 32767), for the channels glColorMask writes.
        Return = crate::enums::GL_RETURN,
        /// GL_MULT: a = short(a · value).
        Mult = crate::enums::GL_MULT,
        /// GL_ADD: a += short(value · 32767).
        Add = crate::enums::GL_ADD,
    }
}

/// C's `(GLshort) f` as gcc compiles it for x86-64: `cvttss2si` to 32 bits (0x80000000 for NaN and out of range)
/// and the low 16 bits.
///
/// ```
/// # use softgl::framebuffer::to_short;
/// assert_eq!((to_short(1.9), to_short(-1.9), to_short(98301.0)), (1, -1, 32765));
/// assert_eq!((to_short(f32::NAN), to_short(1e10)), (0, 0));
/// ```
pub fn to_short(f: f32) -> i16 {
    if f.abs() < 2147483648.0 { f as i32 as i16 } else { 0 }
}

/// A colour channel as util_format unpacks an RGBA8 unorm pixel: c · (1 / 255) in f32.
fn unorm8_to_float(c: u8) -> f32 {
    c as f32 * (1.0 / 255.0)
}

/// A float as util_format packs it into an RGBA8 unorm channel: rint(clamp(x, 0, 1) · 255) (NaN: 0).
fn float_to_unorm8(x: f32) -> u8 {
    let x = if x > 0.0 { x.min(1.0) } else { 0.0 };
    (x * 255.0).round_ties_even() as u8
}

/// Mesa's FLOAT_TO_SHORT, which glClear(GL_ACCUM_BUFFER_BIT) applies to the clear value (in [-1, 1]):
/// (trunc(65535 · v) − 1) / 2, the division truncating.
///
/// ```
/// # use softgl::framebuffer::float_to_short;
/// assert_eq!((float_to_short(1.0), float_to_short(0.0), float_to_short(-1.0)), (32767, 0, -32768));
/// assert_eq!(float_to_short(0.5), 16383);
/// ```
pub fn float_to_short(v: f32) -> i16 {
    let t = if v.abs() < 2147483648.0 { (65535.0f32 * v) as i32 } else { 0 };
    ((t - 1) / 2) as i16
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
    fn accum_ops_stay_in_the_rect_wrap_and_truncate() {
        let planes = Planes { accum_bits: 16, ..Planes::default() };
        let mut fb = Framebuffer::try_with_planes(3, 2, planes).unwrap();
        fb.color.fill([255, 51, 0, 128]);
        fb.accum_op([1, 0, 3, 1], Accum::Load, 1.0, [true; 4]);
        // 51 · (1/255) · 32767 = 6553.4; 128 · (1/255) · 32767 = 16447.6: truncated.
        assert_eq!(fb.accum[1], [32767, 6553, 0, 16447]);
        assert_eq!((fb.accum[0], fb.accum[3]), ([0; 4], [0; 4])); // outside the rectangle
        fb.accum_op([1, 0, 3, 1], Accum::Add, 0.5, [true; 4]); // 32767 + 16383 wraps
        assert_eq!(fb.accum[1][0], (32767i32 + 16383 - 65536) as i16);
        fb.accum_op([0, 0, 3, 2], Accum::Mult, f32::NAN, [true; 4]); // (short) NaN is 0 on x86-64
        assert!(fb.accum.iter().all(|a| *a == [0; 4]));
        fb.clear_accum([0, 0, 3, 2], [16383, -16384, 32767, 0]);
        fb.accum_op([0, 1, 1, 2], Accum::Return, 1.0, [true, true, false, true]);
        // 16383/32767·255 = 127.496; negative → 0; blue masked; alpha 0.
        assert_eq!(fb.color[3], [127, 0, 0, 0]);
        assert_eq!(fb.color[4], [255, 51, 0, 128]);
    }

    #[test]
    fn identities_are_skipped_as_mesa_skips_them() {
        let planes = Planes { accum_bits: 16, ..Planes::default() };
        let mut fb = Framebuffer::try_with_planes(1, 1, planes).unwrap();
        fb.accum[0] = [-7, 5, 0, 1];
        fb.accum_op([0, 0, 1, 1], Accum::Mult, 1.0, [true; 4]);
        fb.accum_op([0, 0, 1, 1], Accum::Add, 0.0, [true; 4]);
        fb.accum_op([0, 0, 1, 1], Accum::Accum, 0.0, [true; 4]);
        assert_eq!(fb.accum[0], [-7, 5, 0, 1]);
        // Without an accumulation buffer nothing happens (the context reports the error).
        let mut none = Framebuffer::new(1, 1, 0);
        none.accum_op([0, 0, 1, 1], Accum::Load, 1.0, [true; 4]);
        assert!(none.accum.is_empty());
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
