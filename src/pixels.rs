//! Pixel rectangles' data (GL 1.5 §3.6): client images unpacked under the GL_UNPACK_* modes into the values the
//! pixel commands draw (glBitmap's bits, glDrawPixels' colours, depths and stencil indices), the pixel transfer
//! operations (§3.6.5: scale and bias, index shift and offset, the pixel maps) and the pixel zoom's column and
//! row maps (§3.6.5, "final conversion"; as Mesa's state tracker draws them: a quad of the zoomed size whose
//! pixel centres sample the image).

use crate::enums::*;
use crate::error::GlError;
use crate::state::{PixelMaps, PixelModeAttrib, PixelStore};
use crate::teximage::{ClientLayout, packed_components};

/// The layout of a `width` × `height` bitmap (GL_COLOR_INDEX / GL_BITMAP) under `store`, None when a size is
/// negative or the extent does not fit.
pub fn bitmap_layout(store: &PixelStore, width: i32, height: i32) -> Option<ClientLayout> {
    ClientLayout::new(store, 2, [width, height, 1], GL_COLOR_INDEX, GL_BITMAP)
}

/// The bits of a bitmap laid out as `layout` in `src` (at least `layout.extent` bytes), bottom row first, one
/// `bool` per pixel: each row starts at its byte, GL_UNPACK_SKIP_PIXELS bits in, the bits of a byte taken from
/// the most significant on unless GL_UNPACK_LSB_FIRST (§3.7).
///
/// ```
/// # use softgl::{pixels, state::PixelStore};
/// let store = PixelStore { alignment: 1, ..PixelStore::default() };
/// let l = pixels::bitmap_layout(&store, 3, 2).unwrap();
/// assert_eq!(pixels::unpack_bitmap(&l, false, &[0b1010_0000, 0b0110_0000]), [true, false, true, false, true, true]);
/// ```
pub fn unpack_bitmap(layout: &ClientLayout, lsb_first: bool, src: &[u8]) -> Vec<bool> {
    let [w, h, _] = layout.size;
    let mut out = Vec::with_capacity(w * h);
    let first_bit = layout.skip_bits;
    for y in 0..h {
        let row = layout.offset + y * layout.row_stride;
        for x in 0..w {
            let k = first_bit + x;
            let byte = src[row + k / 8];
            let bit = if lsb_first { k % 8 } else { 7 - k % 8 };
            out.push(byte >> bit & 1 != 0);
        }
    }
    out
}

/// The colours of `n` tightly packed client pixels of a colour `format` / `ty` (not GL_COLOR_INDEX) as Mesa's
/// state tracker hands them to glDrawPixels' fragment shader: unsigned types stored in the texture format it
/// picks for them (`internal_format` in st_cb_drawpixels.c: RGBA8, the packed types' formats, RGBA16 for 16 and
/// 32 bits) and read back as the sampler reads them; signed and float types as their snorm / float textures
/// hold them; the format's missing channels 0 (alpha 1), luminance in R, G and B.
///
/// # Errors
/// GL_OUT_OF_MEMORY when the values cannot be allocated.
pub fn image_colors(format: u32, ty: u32, tight: &[u8], n: usize) -> Result<Vec<[f32; 4]>, GlError> {
    use crate::state::texture::Texels;
    use crate::teximage::{choose_format_for, store, texels, unorm_to_float};
    let unsigned = matches!(ty, GL_UNSIGNED_BYTE | GL_UNSIGNED_SHORT | GL_UNSIGNED_INT) || packed_components(ty) > 0;
    let mut out = Vec::new();
    out.try_reserve_exact(n).map_err(|_| GlError::OutOfMemory)?;
    if unsigned {
        let internal = match (packed_components(ty), ty) {
            (3, _) => GL_RGB,
            (4, GL_UNSIGNED_INT_8_8_8_8 | GL_UNSIGNED_INT_8_8_8_8_REV) => GL_RGBA8,
            (4, _) => GL_RGBA,
            (_, GL_UNSIGNED_SHORT | GL_UNSIGNED_INT) => GL_RGBA16,
            _ => GL_RGBA8,
        };
        let fmt = choose_format_for(internal as i32, format, ty).ok_or(GlError::InvalidEnum)?;
        let raw = store(fmt, format, ty, tight, n)?;
        match texels(fmt, &raw) {
            Texels::Unorm8(t) => out.extend(t.iter().map(|p| p.map(|c| unorm_to_float(c as u32, 8)))),
            Texels::Float(t) => out.extend(t),
        }
    } else {
        crate::teximage::decode(format, ty, tight, n, |v| out.push(v.map(|c| c.drawpix_float())));
    }
    out.resize(n, [0.0, 0.0, 0.0, 1.0]);
    Ok(out)
}

/// The integer values of `n` tightly packed client indices (GL_COLOR_INDEX, GL_STENCIL_INDEX) of type `ty`:
/// integers as they are, floats rounded to the nearest integer (Mesa's `IROUND`), GL_BITMAP's bits (held one
/// byte each, 0 or 1, in the tight form `read_client_image` makes).
pub fn image_indices(ty: u32, tight: &[u8], n: usize) -> Vec<i64> {
    let get = |k: usize, size: usize| -> Option<&[u8]> { tight.get(k * size..(k + 1) * size) };
    (0..n)
        .map(|k| match ty {
            GL_UNSIGNED_BYTE | GL_BITMAP => get(k, 1).map_or(0, |b| b[0] as i64),
            GL_BYTE => get(k, 1).map_or(0, |b| b[0] as i8 as i64),
            GL_UNSIGNED_SHORT => get(k, 2).map_or(0, |b| u16::from_ne_bytes([b[0], b[1]]) as i64),
            GL_SHORT => get(k, 2).map_or(0, |b| i16::from_ne_bytes([b[0], b[1]]) as i64),
            GL_UNSIGNED_INT => get(k, 4).map_or(0, |b| u32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as i64),
            GL_INT => get(k, 4).map_or(0, |b| i32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as i64),
            GL_FLOAT => get(k, 4).map_or(0, |b| {
                let f = f32::from_ne_bytes([b[0], b[1], b[2], b[3]]);
                f.round() as i64
            }),
            _ => 0,
        })
        .collect()
}

/// The depth values of `n` tightly packed client depths of type `ty` in [0, 1] before the transfer: unsigned
/// types as x / (2^b − 1), signed as max(x / (2^(b−1) − 1), −1) (GL 1.5 table 2.9's inverse for depth: Mesa's
/// `_mesa_unpack_depth_span`), floats as they are.
pub fn image_depths(ty: u32, tight: &[u8], n: usize) -> Vec<f32> {
    let mut out = Vec::with_capacity(n);
    crate::teximage::decode(GL_RED, ty, tight, n, |v| {
        out.push(match v[0] {
            crate::teximage::Val::Unorm(x, b) => (x as f64 / ((1u64 << b) - 1) as f64) as f32,
            other => other.drawpix_float(),
        })
    });
    out.resize(n, 0.0);
    out
}

/// The pixel transfer of colours (GL 1.5 §3.6.5, without the imaging subset): each component scaled and biased
/// (c · scale + bias, fused as the fragment shader's MAD), then, under GL_MAP_COLOR, clamped and looked up in its
/// map (R_TO_R .. A_TO_A: entry rint(c · (size − 1))), and finally clamped to [0, 1] when `clamp` (everything
/// but glReadPixels into GL_FLOAT, GL 1.5 §4.3.2's final conversion).
pub fn transfer_colors(mode: &PixelModeAttrib, maps: &PixelMaps, colors: &mut [[f32; 4]], clamp: bool) {
    let scaled = mode.scale != [1.0; 4] || mode.bias != [0.0; 4];
    for c in colors.iter_mut() {
        for (ch, out) in c.iter_mut().enumerate() {
            let mut v = *out;
            if scaled {
                v = v.mul_add(mode.scale[ch], mode.bias[ch]);
            }
            if mode.map_color {
                let map = &maps.maps[6 + ch];
                let i = (v.clamp(0.0, 1.0) * (map.len() - 1) as f32).round_ties_even() as usize;
                v = map[i.min(map.len() - 1)];
            }
            *out = if clamp { v.clamp(0.0, 1.0) } else { v };
        }
    }
}

/// Colour indices to colours (GL 1.5 §3.6.5): the index shifted and offset, then each component from its map
/// (I_TO_R .. I_TO_A, entry index & (size − 1)); scale and bias do not apply (as Mesa).
pub fn index_colors(mode: &PixelModeAttrib, maps: &PixelMaps, indices: &[i64]) -> Vec<[f32; 4]> {
    indices
        .iter()
        .map(|&i| {
            let i = shift_offset(mode, i);
            std::array::from_fn(|ch| {
                let map = &maps.maps[2 + ch];
                map[(i & (map.len() as i64 - 1)) as usize].clamp(0.0, 1.0)
            })
        })
        .collect()
}

/// The stencil transfer (GL 1.5 §3.6.5): shift and offset, then under GL_MAP_STENCIL the S_TO_S map (entry
/// index & (size − 1)); the result's low 8 bits.
pub fn transfer_stencil(mode: &PixelModeAttrib, maps: &PixelMaps, indices: &[i64]) -> Vec<u8> {
    indices.iter().map(|&i| transfer_stencil_index(mode, maps, i)).collect()
}

/// `transfer_stencil` of one index.
pub fn transfer_stencil_index(mode: &PixelModeAttrib, maps: &PixelMaps, i: i64) -> u8 {
    let mut i = shift_offset(mode, i);
    if mode.map_stencil {
        let map = &maps.maps[1];
        i = map[(i & (map.len() as i64 - 1)) as usize] as i64;
    }
    i as u8
}

/// The depth transfer: d · scale + bias, clamped to [0, 1].
pub fn transfer_depths(mode: &PixelModeAttrib, depths: &mut [f32]) {
    for d in depths.iter_mut() {
        *d = (*d * mode.depth_scale + mode.depth_bias).clamp(0.0, 1.0);
    }
}

/// An index shifted by GL_INDEX_SHIFT (left when positive, right when negative) and offset by GL_INDEX_OFFSET.
fn shift_offset(mode: &PixelModeAttrib, i: i64) -> i64 {
    let s = mode.index_shift.clamp(-63, 63);
    let i = if s >= 0 { i.wrapping_shl(s as u32) } else { i >> (-s) as u32 };
    i.wrapping_add(mode.index_offset as i64)
}

/// The source column (or row) of each window column (row) of a zoomed pixel rectangle: the rectangle of `n`
/// source pixels starts at window coordinate `start` and each covers `zoom` pixels (negative: leftwards or
/// downwards). Returns the first window pixel and the source index of each pixel from there, the pixels whose
/// centre c + ½ lies in [start + zoom·k, start + zoom·(k + 1)) for a source pixel k in [0, n) (GL 1.5 §3.6.5's
/// final conversion, computed in f64), limited to the window pixels [lo, hi).
///
/// ```
/// # use softgl::pixels::zoom_map;
/// assert_eq!(zoom_map(10.0, 2.0, 3, 0, 100), (10, vec![0, 0, 1, 1, 2, 2]));
/// assert_eq!(zoom_map(10.0, -1.0, 3, 0, 100), (7, vec![2, 1, 0]));
/// assert_eq!(zoom_map(10.0, 0.5, 4, 0, 100), (10, vec![1, 3]));
/// ```
pub fn zoom_map(start: f64, zoom: f64, n: usize, lo: i64, hi: i64) -> (i64, Vec<u32>) {
    let end = start + zoom * n as f64;
    let (a, b) = if zoom >= 0.0 { (start, end) } else { (end, start) };
    if !(a.is_finite() && b.is_finite()) || zoom == 0.0 || n == 0 {
        return (lo, Vec::new());
    }
    // Candidate pixels: those whose centres may lie inside [a, b].
    let first = ((a - 0.5).floor() as i64).max(lo);
    let last = ((b - 0.5).ceil() as i64 + 1).min(hi);
    let mut out = Vec::new();
    let mut start_px = None;
    for c in first..last.max(first) {
        let k = ((c as f64 + 0.5 - start) / zoom).floor();
        if k >= 0.0 && k < n as f64 {
            start_px.get_or_insert(c);
            out.push(k as u32);
        } else if start_px.is_some() {
            break;
        }
    }
    (start_px.unwrap_or(lo), out)
}

/// A client image for glDrawPixels read out of client memory tightly packed (`ClientLayout::read_tight`; a
/// GL_BITMAP image one byte per pixel, 0 or 1): `src(extent)` gives the `extent` bytes the unpack modes say
/// the image spans (None: a null pointer). None when nothing is read: an invalid format / type pair, a
/// negative size or one past 16384, or no memory.
pub fn read_client_image<'a>(
    store: &PixelStore,
    width: i32,
    height: i32,
    format: u32,
    ty: u32,
    src: impl FnOnce(usize) -> Option<&'a [u8]>,
) -> Option<std::sync::Arc<[u8]>> {
    if width > 16384 || height > 16384 || crate::teximage::check_format_type(format, ty).is_err() {
        return None;
    }
    if ty == GL_BITMAP {
        let l = bitmap_layout(store, width, height).filter(|l| l.extent > 0)?;
        let bits = unpack_bitmap(&l, store.lsb_first, src(l.extent)?);
        return Some(bits.into_iter().map(u8::from).collect());
    }
    let l = ClientLayout::new(store, 2, [width, height, 1], format, ty).filter(|l| l.extent > 0)?;
    Some(l.read_tight(src(l.extent)?).into())
}
