//! glReadPixels (GL 1.5 §4.3.2): reading the colour, depth or stencil buffer into client memory under the pack
//! parameters.
//!
//! The rectangle is clipped to the framebuffer first (`pixel_rect::clip`), so a read costs its overlap with the
//! framebuffer whatever size it asks for; pixels outside are left untouched in the destination, as Mesa leaves
//! them.

use crate::enums::*;
use crate::error::GlError;
use crate::framebuffer::{ColorStorage, Framebuffer};
use crate::pixel_rect;
use crate::state::PixelStore;

/// Where each pixel of a glReadPixels goes in client memory.
///
/// ```
/// # use softgl::enums::{GL_RGBA, GL_UNSIGNED_SHORT};
/// # use softgl::{readback::PackLayout, state::PixelStore};
/// let pack = PixelStore { row_length: 10, skip_rows: 1, ..PixelStore::default() };
/// let layout = PackLayout::new(&pack, 2, 2, GL_RGBA, GL_UNSIGNED_SHORT).unwrap();
/// // Rows are 10 pixels of 8 bytes apart; one row is skipped; the last row holds 2 pixels.
/// assert_eq!(layout.size(), 80 + 80 + 16);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct PackLayout {
    width: usize,
    height: usize,
    format: u32,
    ty: u32,
    components: usize,
    component_bytes: usize,
    /// Bytes from one row to the next.
    stride: usize,
    /// Byte offset of the first pixel (skip rows and pixels).
    offset: usize,
    /// Bytes from the start of the client buffer to the end of the last pixel (at most isize::MAX).
    size: usize,
    swap: bool,
}

fn components(format: u32) -> Option<usize> {
    Some(match format {
        GL_RED | GL_GREEN | GL_BLUE | GL_ALPHA | GL_LUMINANCE | GL_DEPTH_COMPONENT | GL_STENCIL_INDEX => 1,
        GL_LUMINANCE_ALPHA => 2,
        GL_RGB | GL_BGR => 3,
        GL_RGBA | GL_BGRA => 4,
        _ => return None,
    })
}

fn type_bytes(ty: u32) -> Option<usize> {
    Some(match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => 1,
        GL_UNSIGNED_SHORT | GL_SHORT => 2,
        GL_UNSIGNED_INT | GL_INT | GL_FLOAT => 4,
        _ => return None,
    })
}

impl PackLayout {
    /// The layout of a `width` x `height` read of `format` / `ty` under `pack`.
    ///
    /// ```
    /// # use softgl::enums::{GL_COLOR_INDEX, GL_RGB, GL_UNSIGNED_BYTE};
    /// # use softgl::{GlError, readback::PackLayout, state::PixelStore};
    /// let pack = PixelStore::default();
    /// assert!(PackLayout::new(&pack, 3, 2, GL_RGB, GL_UNSIGNED_BYTE).is_ok());
    /// assert_eq!(PackLayout::new(&pack, -1, 2, GL_RGB, GL_UNSIGNED_BYTE).unwrap_err(), GlError::InvalidValue);
    /// assert_eq!(PackLayout::new(&pack, 3, 2, GL_RGB, 0).unwrap_err(), GlError::InvalidEnum);
    /// let index = PackLayout::new(&pack, 3, 2, GL_COLOR_INDEX, GL_UNSIGNED_BYTE); // an RGBA context
    /// assert_eq!(index.unwrap_err(), GlError::InvalidOperation);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE for a negative size; GL_INVALID_ENUM for an unknown format or type (GL_COLOR_INDEX is
    /// not readable in an RGBA context: GL_INVALID_OPERATION; whether a depth or stencil buffer exists is the
    /// caller's check).
    /// GL_INVALID_VALUE also when the packed image ends past `isize::MAX` bytes (no caller's buffer can hold it,
    /// and no slice can describe it); an empty read (width or height 0) touches no byte and is never too big.
    ///
    /// ```
    /// # use softgl::enums::{GL_RGBA, GL_FLOAT};
    /// # use softgl::{GlError, readback::PackLayout, state::PixelStore};
    /// let pack = PixelStore::default();
    /// let max = i32::MAX;
    /// assert_eq!(PackLayout::new(&pack, max, max, GL_RGBA, GL_FLOAT).unwrap_err(), GlError::InvalidValue);
    /// assert_eq!(PackLayout::new(&pack, max, 96, GL_RGBA, GL_FLOAT).unwrap().size(), 96 * 16 * max as usize);
    /// assert_eq!(PackLayout::new(&pack, 0, max, GL_RGBA, GL_FLOAT).unwrap().size(), 0);
    /// ```
    pub fn new(pack: &PixelStore, width: i32, height: i32, format: u32, ty: u32) -> Result<Self, GlError> {
        if width < 0 || height < 0 {
            return Err(GlError::InvalidValue);
        }
        if format == GL_COLOR_INDEX {
            return Err(GlError::InvalidOperation);
        }
        let components = components(format).ok_or(GlError::InvalidEnum)?;
        let component_bytes = type_bytes(ty).ok_or(GlError::InvalidEnum)?;
        let (w, h) = (width as usize, height as usize);
        let row_pixels = if pack.row_length > 0 { pack.row_length as usize } else { w };
        let pixel_bytes = components * component_bytes;
        let align = pack.alignment as usize;
        // Sizes past what an address space holds cannot describe a real buffer: GL_INVALID_VALUE. Every product
        // and sum is checked, so that no target (32-bit ones included) wraps around.
        let too_big = GlError::InvalidValue;
        let row_bytes = row_pixels.checked_mul(pixel_bytes).ok_or(too_big)?;
        let stride = if component_bytes >= align { row_bytes } else { row_bytes.div_ceil(align) * align };
        let offset = (pack.skip_rows as usize)
            .checked_mul(stride)
            .and_then(|o| o.checked_add((pack.skip_pixels as usize).checked_mul(pixel_bytes)?))
            .ok_or(too_big)?;
        // The last byte the read touches must be addressable.
        let size = if w == 0 || h == 0 {
            0
        } else {
            (h - 1)
                .checked_mul(stride)
                .and_then(|e| e.checked_add(offset))
                .and_then(|e| e.checked_add(w.checked_mul(pixel_bytes)?))
                .filter(|&e| e <= isize::MAX as usize)
                .ok_or(too_big)?
        };
        Ok(PackLayout {
            width: w,
            height: h,
            format,
            ty,
            components,
            component_bytes,
            stride,
            offset,
            size,
            swap: pack.swap_bytes,
        })
    }

    /// The bytes the read touches, from the start of the client buffer to the last byte written.
    ///
    /// ```
    /// # use softgl::enums::{GL_RGB, GL_UNSIGNED_BYTE};
    /// # use softgl::{readback::PackLayout, state::PixelStore};
    /// let pack = PixelStore::default(); // rows start 4-byte aligned
    /// let layout = PackLayout::new(&pack, 3, 2, GL_RGB, GL_UNSIGNED_BYTE).unwrap();
    /// assert_eq!(layout.size(), 12 + 9); // the last row is not padded
    /// let empty = PackLayout::new(&pack, 0, 2, GL_RGB, GL_UNSIGNED_BYTE).unwrap();
    /// assert_eq!(empty.size(), 0);
    /// ```
    pub fn size(&self) -> usize {
        self.size
    }
}

/// Stores normalized values `v` (each in [0, 1]) as `ty` into `out` (GL 1.5 Table 4.7's conversions; the
/// signed types take the unsigned value shifted right by one, as Mesa converts unsigned to signed).
fn store(v: &[f32], ty: u32, swap: bool, out: &mut [u8]) {
    let n = type_bytes(ty).unwrap_or(1);
    for (i, &f) in v.iter().enumerate() {
        let unorm = |max: f64| (f as f64 * max).round() as u32;
        let bits: u32 = match ty {
            GL_UNSIGNED_BYTE => unorm(255.0),
            GL_BYTE => unorm(255.0) >> 1,
            GL_UNSIGNED_SHORT => unorm(65535.0),
            GL_SHORT => unorm(65535.0) >> 1,
            GL_UNSIGNED_INT => unorm(4294967295.0),
            GL_INT => unorm(4294967295.0) >> 1,
            _ => f.to_bits(),
        };
        let o = &mut out[i * n..(i + 1) * n];
        match n {
            1 => o[0] = bits as u8,
            2 => o.copy_from_slice(&(bits as u16).to_ne_bytes()),
            _ => o.copy_from_slice(&bits.to_ne_bytes()),
        }
        if swap {
            o.reverse();
        }
    }
}

/// Reads the rectangle at (x, y) of `layout`'s size from `fb` into `out` (`out.len() >= layout.size()`).
///
/// Only the rectangle's overlap with the framebuffer is visited (`pixel_rect::clip` first), so the cost is that
/// overlap, for any position and size; the bytes of pixels outside are not touched.
///
/// ```
/// # use softgl::enums::{GL_BGR, GL_UNSIGNED_BYTE};
/// # use softgl::{framebuffer::Framebuffer, readback, readback::PackLayout, state::PixelStore};
/// let mut fb = Framebuffer::new(2, 1, 0);
/// fb.color = vec![[1, 2, 3, 4], [5, 6, 7, 8]];
/// let layout = PackLayout::new(&PixelStore::default(), 2, 1, GL_BGR, GL_UNSIGNED_BYTE).unwrap();
/// let mut out = [0xAA; 6];
/// readback::read(&fb, &layout, 1, 0, &mut out); // x = 2 is outside the framebuffer
/// assert_eq!(out, [7, 6, 5, 0xAA, 0xAA, 0xAA]); // left untouched there
/// ```
pub fn read<C: ColorStorage>(fb: &Framebuffer<C>, layout: &PackLayout, x: i32, y: i32, out: &mut [u8]) {
    read_with(fb, layout, x, y, None, out)
}

/// The pixel transfer glReadPixels applies (GL 1.5 §4.3.2, §3.6.5): the pixel-mode state and the pixel maps.
#[derive(Clone, Copy, Debug)]
pub struct Transfer<'a> {
    /// Scales, biases, shifts, offsets and the map flags.
    pub mode: &'a crate::state::PixelModeAttrib,
    /// The pixel maps.
    pub maps: &'a crate::state::PixelMaps,
}

impl Transfer<'_> {
    /// Whether colours are changed (scale and bias other than the identity, or GL_MAP_COLOR).
    fn colors(&self) -> bool {
        self.mode.scale != [1.0; 4] || self.mode.bias != [0.0; 4] || self.mode.map_color
    }

    /// Whether depths are changed.
    fn depths(&self) -> bool {
        self.mode.depth_scale != 1.0 || self.mode.depth_bias != 0.0
    }

    /// Whether stencil indices are changed.
    fn stencil(&self) -> bool {
        self.mode.index_shift != 0 || self.mode.index_offset != 0 || self.mode.map_stencil
    }
}

/// `read` through the pixel transfer `transfer` (None: none): colours scaled, biased and mapped before the
/// format's conversion (luminance is R + G + B of the transferred colour), depths scaled and biased, stencil
/// indices shifted, offset and mapped, as Mesa's software glReadPixels path does.
pub fn read_with<C: ColorStorage>(
    fb: &Framebuffer<C>,
    layout: &PackLayout,
    x: i32,
    y: i32,
    transfer: Option<Transfer>,
    out: &mut [u8],
) {
    let colors = transfer.filter(|t| t.colors());
    let depths = transfer.filter(|t| t.depths());
    let stencil = transfer.filter(|t| t.stencil());
    // `PackLayout::new` took the size from non-negative i32s, so the casts back are exact.
    let Some(o) = pixel_rect::clip(x, y, layout.width as i32, layout.height as i32, fb.width(), fb.height()) else {
        return;
    };
    let pixel_bytes = layout.components * layout.component_bytes;
    let depth_scale = 1.0 / fb.depth_max().max(1) as f64;
    let mut vals = [0.0f32; 4];
    for row in 0..o.height {
        // Inside the packed image (the overlap is within the rectangle), so below `layout.size`: no overflow.
        let start = layout.offset + (o.skip_rows + row) * layout.stride + o.skip_pixels * pixel_bytes;
        let dst_row = &mut out[start..start + o.width * pixel_bytes];
        let first = (o.y + row) * fb.width() + o.x;
        for (i, dst) in (first..first + o.width).zip(dst_row.chunks_exact_mut(pixel_bytes)) {
            if layout.format == GL_STENCIL_INDEX {
                // Stencil indices are integers (GL 1.5 §4.3.2): stored as they are, as Mesa's
                // _mesa_pack_stencil_span does (GL_BYTE keeps the low seven bits; GL_FLOAT the value).
                let v = match stencil {
                    Some(t) => crate::pixels::transfer_stencil_index(t.mode, t.maps, fb.stencil[i] as i64) as u32,
                    None => fb.stencil[i] as u32,
                };
                let bits = match layout.ty {
                    GL_BYTE => v & 0x7F,
                    GL_FLOAT => (v as f32).to_bits(),
                    _ => v,
                };
                match layout.component_bytes {
                    1 => dst[0] = bits as u8,
                    2 => dst.copy_from_slice(&(bits as u16).to_ne_bytes()),
                    _ => dst.copy_from_slice(&bits.to_ne_bytes()),
                }
                if layout.swap {
                    dst.reverse();
                }
                continue;
            } else if layout.format == GL_DEPTH_COMPONENT && layout.ty == GL_UNSIGNED_INT && depths.is_none() {
                // Exact, as Mesa's _mesa_unpack_uint_z_row: the stored bits moved to the top, their top bits
                // repeated below them.
                let d = fb.depth[i];
                let bits = match fb.depth_bits() {
                    16 => d << 16 | d,
                    24 => d << 8 | d >> 16,
                    _ => d,
                };
                dst.copy_from_slice(&bits.to_ne_bytes());
                if layout.swap {
                    dst.reverse();
                }
                continue;
            } else if layout.format == GL_DEPTH_COMPONENT {
                vals[0] = (fb.depth[i] as f64 * depth_scale) as f32;
                if let Some(t) = depths {
                    crate::pixels::transfer_depths(t.mode, &mut vals[..1]);
                }
            } else {
                let mut c = [fb.pixels()[i].map(|c| c as f32 / 255.0)];
                if let Some(t) = colors {
                    crate::pixels::transfer_colors(t.mode, t.maps, &mut c, layout.ty != GL_FLOAT);
                }
                let [r, g, b, a] = c[0];
                let n = match layout.format {
                    GL_RED => {
                        vals[0] = r;
                        1
                    }
                    GL_GREEN => {
                        vals[0] = g;
                        1
                    }
                    GL_BLUE => {
                        vals[0] = b;
                        1
                    }
                    GL_ALPHA => {
                        vals[0] = a;
                        1
                    }
                    GL_LUMINANCE => {
                        vals[0] = (r + g + b).min(1.0);
                        1
                    }
                    GL_LUMINANCE_ALPHA => {
                        vals[..2].copy_from_slice(&[(r + g + b).min(1.0), a]);
                        2
                    }
                    GL_RGB => {
                        vals[..3].copy_from_slice(&[r, g, b]);
                        3
                    }
                    GL_BGR => {
                        vals[..3].copy_from_slice(&[b, g, r]);
                        3
                    }
                    GL_BGRA => {
                        vals = [b, g, r, a];
                        4
                    }
                    _ => {
                        vals = [r, g, b, a];
                        4
                    }
                };
                debug_assert_eq!(n, layout.components);
            }
            store(&vals[..layout.components], layout.ty, layout.swap, dst);
        }
    }
}
