//! Pixel rectangles' data (GL 1.5 §3.6): client images unpacked under the GL_UNPACK_* modes into the values the
//! pixel commands draw (glBitmap's bits, glDrawPixels' colours, depths and stencil indices), the pixel transfer
//! operations (§3.6.5: scale and bias, index shift and offset, the pixel maps) and the pixel zoom's column and
//! row maps (§3.6.5, "final conversion"; as Mesa's state tracker draws them: a quad of the zoomed size whose
//! pixel centres sample the image).

use crate::enums::*;
use crate::state::PixelStore;
use crate::teximage::ClientLayout;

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
