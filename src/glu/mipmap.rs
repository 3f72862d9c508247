//! GLU 1.3's image functions (GLU 1.3 §3): gluScaleImage and the gluBuild{1,2,3}DMipmaps /
//! gluBuild{1,2,3}DMipmapLevels family, computing the bytes Mesa's GLU 9.0.2 (`src/libutil/mipmap.c`) computes, for
//! every format and type, and issuing its GL calls in its order through a [`TexCalls`].
//!
//! How GLU works, which this module follows operation by operation (f32 where GLU computes in float, f64 where C
//! promotes to double, C's truncating conversions):
//! * **gluScaleImage** and the **1D** and **GL_BITMAP** builders unpack the client image into 16-bit components
//!   (`fill_image`: a byte `b` becomes `b·257`, a signed byte `b·516`, a short `s·2`, an int `i >> 15`, an
//!   unsigned int `u >> 16`, a float `65535·f` — each stored into a GLushort with C's wrap-around, so negative
//!   values become large ones; packed types through their fields as `f·65535`), scale them with a box filter in
//!   f32 whose box wraps around the image's edges when enlarging (`(totals + 0.5) / area`, truncated), and the
//!   scaled image is packed again (`u >> 8` for bytes, `u >> 9` signed, `u·65537` for ints, `u / 65535` for floats,
//!   packed fields rounded `(GLubyte)(c·max + 0.5)`). The 1D builder hands GL the 16-bit image as
//!   GL_UNSIGNED_SHORT with GL_UNPACK_ALIGNMENT 2.
//! * The **2D** builders keep the client's type: an image that is already the target size goes to GL as it is
//!   (with the caller's row length and alignment); otherwise it is scaled in its own type by GLU's
//!   `scale_internal_*` box filter (weights in f32, the sum divided by the box's area and truncated; the y range
//!   clamped to the image, the x range not); each further level halves the previous one with
//!   `(a + b + c + d + 2) / 4` for integer types (shifts of the sum, truncation towards zero for signed ones),
//!   the f32 or f64 mean for int, unsigned int and float, the mean of the unpacked fields for packed types, and
//!   a mean of two where a side is 1 pixel. Rows are re-padded to the caller's GL_UNPACK_ALIGNMENT before each
//!   glTexImage2D after the first.
//! * The **3D** builders work as the 2D ones, with these differences: the proxy check always runs (no
//!   glGetString); a non-power-of-two image is scaled through GLU's 16-bit 3D box filter (`gluScaleImage3D`, which
//!   reads the pixel store from GL again: the unpack values GLU has just cleared and the caller's pack values); the
//!   halving of a box of eight (four or two on a slice or column) is computed in f64 (f32 for packed types); a
//!   depth of 1 halves as in 2D; rows are never re-padded; GL_UNPACK_SKIP_IMAGES and GL_UNPACK_IMAGE_HEIGHT are
//!   read, cleared and restored with the others, GL_BITMAP is GLU_INVALID_ENUM.
//! * Errors in GLU's order: a format or type GLU does not know, or GL_STENCIL_INDEX, is GLU_INVALID_ENUM; a
//!   packed type with a format it cannot hold is GLU_INVALID_OPERATION; a size below 1 is GLU_INVALID_VALUE
//!   (gluScaleImage: any zero size first returns 0 doing nothing, then a negative one is GLU_INVALID_VALUE); the
//!   *Levels variants' `userLevel <= baseLevel <= maxLevel <= userLevel + log2(size)` is GLU_INVALID_VALUE.
//! * Non-power-of-two sizes are rounded as GLU's `nearestPower` rounds (down, unless the two highest bits are
//!   set: 3 → 4, 5 → 4, 6 → 8, 12 → 16), then halved until the proxy texture of level 1 is accepted
//!   (glTexImage with GL_PROXY_TEXTURE_* and glGetTexLevelParameteriv(GL_TEXTURE_WIDTH)); below GL 1.1
//!   (glGetString(GL_VERSION)) they are clamped to GL_MAX_TEXTURE_SIZE instead.
//! * GLU saves the caller's pixel store (glGetIntegerv of the six GL_UNPACK_* and six GL_PACK_* values), sets the
//!   unpack state it needs and restores the five unpack values it changed before returning.
//!
//! Mesa's GLU bugs, reproduced because they are deterministic (softgl's bytes are Mesa's):
//! * Its byte-swap macros swap nothing on a little-endian machine, so GL_UNPACK_SWAP_BYTES is ignored by the 2D
//!   builders' scaling and halving of 16- and 32-bit types and by the unpacking of packed types, while GL swaps
//!   the level GLU hands over unchanged; a 1-pixel-wide float image with swap bytes set is averaged as the
//!   integers its bits spell.
//! * The 2D scaler's first and last columns drift one pixel to the right per row of the box (its column pointers
//!   are not reset), and a 1-pixel-wide int image is averaged as unsigned (a negative mean becomes INT_MIN).
//! * The *Levels variants halve a non-power-of-two side by dropping its last pixel, and after an odd width the
//!   halving's row pointer and row size lose a pixel per row.
//! * The 1D and bitmap builders scale a packed type's image as if it had one component per pixel.
//! * GL_BITMAP images go through GLU's bitmap builder from level 0 whatever levels gluBuild2DMipmapLevels asked,
//!   and gluBuild2DMipmaps checks the proxy size twice for them.
//! * The 3D halvers' image stride ignores row padding, and a width-only halving leaves the image stride as it was;
//!   the first 3D level goes to GL with the caller's alignment but row length and image height 0.
//!
//! Where Mesa's GLU is not deterministic softgl follows the spec's intent and says so: bytes GLU reads past its
//! own buffers (heap garbage in Mesa) are read as 0 here; a row GL reads past the end of the buffer GLU hands
//! over (the first scaled 2D level goes to GL with the caller's alignment but unpadded rows) is cut at the
//! buffer's end (the slice given to [`TexCalls`] is the whole buffer); bytes of GLU's scratch images it never
//! writes are 0. Not reproduced, because Mesa overruns its heap there: packed 3D slices (1 pixel wide or high)
//! are halved as GLU's code says, stepping two images per pixel, reading 0 past the buffer; a 3D image scaled
//! under a pack state with padding or skips is packed into the scratch image with out-of-bounds writes dropped.
//! Images (or scratch images) over 256 MiB, and client images whose extent under the pixel store passes
//! `i32::MAX` bytes (where Mesa's `int` offsets overflow), return GLU_OUT_OF_MEMORY before any allocation (for
//! the builders, right after GLU's glGetIntegerv calls); a size whose nearest power of two overflows an `int`
//! (Mesa loops forever) is clamped to 2^30. Negative pixel store values (which GL refuses) are read as 0 and a
//! GL_UNPACK_ALIGNMENT below 1 (Mesa divides by it) as 1, though GLU restores the values it read.
//!
//! ```
//! use softgl::enums::*;
//! use softgl::glu::mipmap::scale_image;
//! use softgl::state::PixelStore;
//! let ps = PixelStore { alignment: 1, ..PixelStore::default() };
//! let src = [0u8, 255, 255, 0]; // a 2×2 luminance checkerboard
//! let mut dst = [0u8; 1];
//! scale_image(GL_LUMINANCE, 2, 2, GL_UNSIGNED_BYTE, &src, 1, 1, GL_UNSIGNED_BYTE, &mut dst, &ps, &ps).unwrap();
//! assert_eq!(dst, [128]); // (0 + 65535 + 65535 + 0 + 2) / 4 = 32768, then >> 8
//! ```

use super::enums::{GLU_INVALID_ENUM, GLU_INVALID_OPERATION, GLU_INVALID_VALUE, GLU_OUT_OF_MEMORY};
use crate::enums::*;
use crate::state::PixelStore;

/// A GLU error of the image functions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GluError {
    /// GLU_INVALID_ENUM: an unknown format or type, or GL_STENCIL_INDEX for a mipmap.
    InvalidEnum,
    /// GLU_INVALID_VALUE: a size below 1 (below 0 for gluScaleImage) or illegal levels.
    InvalidValue,
    /// GLU_INVALID_OPERATION: a packed type with a format it cannot hold.
    InvalidOperation,
    /// GLU_OUT_OF_MEMORY: an image too large to allocate.
    OutOfMemory,
}

impl GluError {
    /// The GLU error code.
    pub fn code(self) -> u32 {
        match self {
            GluError::InvalidEnum => GLU_INVALID_ENUM,
            GluError::InvalidValue => GLU_INVALID_VALUE,
            GluError::InvalidOperation => GLU_INVALID_OPERATION,
            GluError::OutOfMemory => GLU_OUT_OF_MEMORY,
        }
    }
}

/// The GL calls Mesa's GLU makes for its image functions. `pixels` is the buffer GLU hands over (None for the
/// proxy queries' NULL); GL reads it under the unpack state GLU has set with [`TexCalls::pixel_store`].
pub trait TexCalls {
    /// glGetIntegerv(pname) (GLU reads one value each time).
    fn get_integer(&mut self, pname: u32) -> i32;
    /// glGetString(name), None for NULL.
    fn get_string(&mut self, name: u32) -> Option<Vec<u8>>;
    /// glPixelStorei(pname, param).
    fn pixel_store(&mut self, pname: u32, param: i32);
    /// glTexImage1D.
    #[allow(clippy::too_many_arguments)]
    fn tex_image_1d(
        &mut self,
        target: u32,
        level: i32,
        internal_format: i32,
        width: i32,
        border: i32,
        format: u32,
        ty: u32,
        pixels: Option<&[u8]>,
    );
    /// glTexImage2D.
    #[allow(clippy::too_many_arguments)]
    fn tex_image_2d(
        &mut self,
        target: u32,
        level: i32,
        internal_format: i32,
        width: i32,
        height: i32,
        border: i32,
        format: u32,
        ty: u32,
        pixels: Option<&[u8]>,
    );
    /// glTexImage3D.
    #[allow(clippy::too_many_arguments)]
    fn tex_image_3d(
        &mut self,
        target: u32,
        level: i32,
        internal_format: i32,
        width: i32,
        height: i32,
        depth: i32,
        border: i32,
        format: u32,
        ty: u32,
        pixels: Option<&[u8]>,
    );
    /// glGetTexLevelParameteriv(target, level, pname) (one value).
    fn get_tex_level_parameter(&mut self, target: u32, level: i32, pname: u32) -> i32;
}

/// The calls as a program's would reach the context: glTexImage reads `pixels` under the unpack state GLU has set
/// and is recorded in a display list being compiled (a proxy runs at once), as the C entry points do.
impl<C: crate::framebuffer::ColorStorage> TexCalls for crate::Context<C> {
    fn get_integer(&mut self, pname: u32) -> i32 {
        self.get(pname).ok().and_then(|v| v.integers().next()).unwrap_or(0)
    }
    fn get_string(&mut self, name: u32) -> Option<Vec<u8>> {
        (name == GL_VERSION).then(|| crate::VERSION_STRING.to_bytes().to_vec())
    }
    fn pixel_store(&mut self, pname: u32, param: i32) {
        let _ = crate::Context::pixel_store(self, pname, param);
    }
    fn tex_image_1d(
        &mut self,
        target: u32,
        level: i32,
        internal_format: i32,
        width: i32,
        border: i32,
        format: u32,
        ty: u32,
        pixels: Option<&[u8]>,
    ) {
        self.glu_tex_image(1, target, level, internal_format, [width, 1, 1], border, format, ty, pixels);
    }
    fn tex_image_2d(
        &mut self,
        target: u32,
        level: i32,
        internal_format: i32,
        width: i32,
        height: i32,
        border: i32,
        format: u32,
        ty: u32,
        pixels: Option<&[u8]>,
    ) {
        self.glu_tex_image(2, target, level, internal_format, [width, height, 1], border, format, ty, pixels);
    }
    fn tex_image_3d(
        &mut self,
        target: u32,
        level: i32,
        internal_format: i32,
        width: i32,
        height: i32,
        depth: i32,
        border: i32,
        format: u32,
        ty: u32,
        pixels: Option<&[u8]>,
    ) {
        self.glu_tex_image(3, target, level, internal_format, [width, height, depth], border, format, ty, pixels);
    }
    fn get_tex_level_parameter(&mut self, target: u32, level: i32, pname: u32) -> i32 {
        self.get_tex_level_parameter(target, level, pname).ok().and_then(|v| v.integers().next()).unwrap_or(0)
    }
}

impl<C: crate::framebuffer::ColorStorage> crate::Context<C> {
    /// glTexImage{1,2,3}D as GLU calls it: `pixels` read under the current unpack state (too short a buffer
    /// specifies no pixels).
    #[allow(clippy::too_many_arguments)]
    fn glu_tex_image(
        &mut self,
        dims: u32,
        target: u32,
        level: i32,
        internal_format: i32,
        size: [i32; 3],
        border: i32,
        format: u32,
        ty: u32,
        pixels: Option<&[u8]>,
    ) {
        let layout = crate::teximage::unpack_layout(&self.state().pixel_store.unpack, dims, size, format, ty);
        let data = match (layout, pixels) {
            (Some(l), Some(p)) if p.len() >= l.extent => Some(l.read_tight(p).into()),
            _ => None,
        };
        let args = crate::context::texture::TexImageArgs {
            dims: dims as u8,
            target,
            level,
            internal_format,
            size,
            border,
            format,
            ty,
            pixels: data,
        };
        self.submit_tex_image(args);
    }
}

// ---------------------------------------------------------------------------------------------------------------
// C's conversions as x86-64 compiles them (cvttss2si / cvttsd2si: NaN and out-of-range values give the "integer
// indefinite" 0x80000000…; narrower targets keep the low bits of the 32-bit result; unsigned int goes through a
// 64-bit conversion).

fn c_i32(x: f64) -> i32 {
    if x > -2147483649.0 && x < 2147483648.0 { x as i32 } else { i32::MIN }
}

fn c_u32(x: f64) -> u32 {
    let lim = -(i64::MIN as f64); // 2^63
    if (-lim..lim).contains(&x) { (x as i64) as u32 } else { 0 }
}

fn c_u16(x: f64) -> u16 {
    c_i32(x) as u16
}

// ---------------------------------------------------------------------------------------------------------------
// Formats and types.

/// A packed type's field: its mask and shift, the divisor of its unpacking, and the multiplier of its packing
/// (`double` when GLU writes it as a double literal, which makes the product f64).
#[derive(Clone, Copy)]
struct Field {
    mask: u32,
    shift: u32,
    div: f64,
    mult: f32,
    double: bool,
}

/// A packed type: its size in bytes and fields (3 or 4).
struct Packed {
    size: usize,
    fields: &'static [Field],
}

const fn fl(mask: u32, shift: u32, max: u32, double: bool) -> Field {
    Field { mask, shift, div: max as f64, mult: max as f32, double }
}

static P332: Packed =
    Packed { size: 1, fields: &[fl(0xe0, 5, 7, false), fl(0x1c, 2, 7, false), fl(0x03, 0, 3, false)] };
static P233R: Packed = Packed { size: 1, fields: &[fl(0x07, 0, 7, true), fl(0x38, 3, 7, true), fl(0xc0, 6, 3, true)] };
static P565: Packed =
    Packed { size: 2, fields: &[fl(0xf800, 11, 31, false), fl(0x07e0, 5, 63, false), fl(0x001f, 0, 31, false)] };
static P565R: Packed =
    Packed { size: 2, fields: &[fl(0x001f, 0, 31, true), fl(0x07e0, 5, 63, true), fl(0xf800, 11, 31, true)] };
static P4444: Packed = Packed {
    size: 2,
    fields: &[fl(0xf000, 12, 15, false), fl(0x0f00, 8, 15, false), fl(0x00f0, 4, 15, false), fl(0x000f, 0, 15, false)],
};
static P4444R: Packed = Packed {
    size: 2,
    fields: &[fl(0x000f, 0, 15, false), fl(0x00f0, 4, 15, false), fl(0x0f00, 8, 15, false), fl(0xf000, 12, 15, false)],
};
static P5551: Packed = Packed {
    size: 2,
    fields: &[fl(0xf800, 11, 31, false), fl(0x07c0, 6, 31, false), fl(0x003e, 1, 31, false), fl(0x0001, 0, 1, false)],
};
static P1555R: Packed = Packed {
    size: 2,
    fields: &[fl(0x001f, 0, 31, false), fl(0x03e0, 5, 31, false), fl(0x7c00, 10, 31, false), fl(0x8000, 15, 1, false)],
};
static P8888: Packed = Packed {
    size: 4,
    fields: &[
        fl(0xff00_0000, 24, 255, false),
        fl(0x00ff_0000, 16, 255, false),
        fl(0x0000_ff00, 8, 255, false),
        fl(0x0000_00ff, 0, 255, false),
    ],
};
static P8888R: Packed = Packed {
    size: 4,
    fields: &[
        fl(0x0000_00ff, 0, 255, false),
        fl(0x0000_ff00, 8, 255, false),
        fl(0x00ff_0000, 16, 255, false),
        fl(0xff00_0000, 24, 255, false),
    ],
};
static P1010102: Packed = Packed {
    size: 4,
    fields: &[
        fl(0xffc0_0000, 22, 1023, false),
        fl(0x003f_f000, 12, 1023, false),
        fl(0x0000_0ffc, 2, 1023, false),
        fl(0x0000_0003, 0, 3, false),
    ],
};
static P2101010R: Packed = Packed {
    size: 4,
    fields: &[
        fl(0x0000_03ff, 0, 1023, false),
        fl(0x000f_fc00, 10, 1023, false),
        fl(0x3ff0_0000, 20, 1023, false),
        fl(0xc000_0000, 30, 3, false),
    ],
};

impl Packed {
    /// GLU's `extract*`: the fields as f32 in 0..1 (`(float)field / max` with the division in f64). The value is
    /// read in the machine's order whatever the swap flag (GLU's swap macros are no-ops on little-endian).
    fn extract(&self, mem: &[u8], off: i64) -> [f32; 4] {
        let v = read_le(mem, off, self.size);
        let mut out = [0.0f32; 4];
        for (o, f) in out.iter_mut().zip(self.fields) {
            *o = ((((v & f.mask) >> f.shift) as f32) as f64 / f.div) as f32;
        }
        out
    }

    /// GLU's `shove*`: the packed value of fields in 0..1, each `(T)(c·max + 0.5)` shifted and masked.
    fn shove(&self, c: &[f32; 4]) -> u32 {
        let mut v = 0u32;
        for (x, f) in c.iter().zip(self.fields) {
            let scaled = if f.double { *x as f64 * f.mult as f64 } else { (*x * f.mult) as f64 };
            let t = scaled + 0.5;
            let n = match self.size {
                1 => c_i32(t) as u8 as u32,
                2 => c_i32(t) as u16 as u32,
                _ => c_u32(t),
            };
            v |= (n << f.shift) & f.mask;
        }
        v
    }

    fn comps(&self) -> usize {
        self.fields.len()
    }
}

fn packed(ty: u32) -> Option<&'static Packed> {
    Some(match ty {
        GL_UNSIGNED_BYTE_3_3_2 => &P332,
        GL_UNSIGNED_BYTE_2_3_3_REV => &P233R,
        GL_UNSIGNED_SHORT_5_6_5 => &P565,
        GL_UNSIGNED_SHORT_5_6_5_REV => &P565R,
        GL_UNSIGNED_SHORT_4_4_4_4 => &P4444,
        GL_UNSIGNED_SHORT_4_4_4_4_REV => &P4444R,
        GL_UNSIGNED_SHORT_5_5_5_1 => &P5551,
        GL_UNSIGNED_SHORT_1_5_5_5_REV => &P1555R,
        GL_UNSIGNED_INT_8_8_8_8 => &P8888,
        GL_UNSIGNED_INT_8_8_8_8_REV => &P8888R,
        GL_UNSIGNED_INT_10_10_10_2 => &P1010102,
        GL_UNSIGNED_INT_2_10_10_10_REV => &P2101010R,
        _ => return None,
    })
}

fn legal_format(format: u32) -> bool {
    matches!(
        format,
        GL_COLOR_INDEX
            | GL_STENCIL_INDEX
            | GL_DEPTH_COMPONENT
            | GL_RED
            | GL_GREEN
            | GL_BLUE
            | GL_ALPHA
            | GL_RGB
            | GL_RGBA
            | GL_LUMINANCE
            | GL_LUMINANCE_ALPHA
            | GL_BGR
            | GL_BGRA
    )
}

fn legal_type(ty: u32) -> bool {
    matches!(
        ty,
        GL_BITMAP | GL_BYTE | GL_UNSIGNED_BYTE | GL_SHORT | GL_UNSIGNED_SHORT | GL_INT | GL_UNSIGNED_INT | GL_FLOAT
    ) || packed(ty).is_some()
}

/// GLU's `isLegalFormatForPackedPixelType`.
fn legal_format_for_type(format: u32, ty: u32) -> bool {
    match packed(ty) {
        None => true,
        Some(p) if p.comps() == 3 => format == GL_RGB,
        Some(_) => format == GL_RGBA || format == GL_BGRA,
    }
}

/// GLU's `checkMipmapArgs`.
fn check_mipmap_args(format: u32, ty: u32) -> Result<(), GluError> {
    if !legal_format(format) || !legal_type(ty) || format == GL_STENCIL_INDEX {
        return Err(GluError::InvalidEnum);
    }
    if !legal_format_for_type(format, ty) {
        return Err(GluError::InvalidOperation);
    }
    Ok(())
}

/// GLU's `elements_per_group`: 1 for a packed type, else the format's components.
fn elements_per_group(format: u32, ty: u32) -> usize {
    if packed(ty).is_some() {
        return 1;
    }
    match format {
        GL_RGB | GL_BGR => 3,
        GL_LUMINANCE_ALPHA => 2,
        GL_RGBA | GL_BGRA => 4,
        _ => 1,
    }
}

/// GLU's `bytes_per_element` as the integer GLU stores it in (GL_BITMAP's 1/8 becomes 0).
fn element_size(ty: u32) -> usize {
    match ty {
        GL_BITMAP => 0,
        GL_UNSIGNED_BYTE | GL_BYTE => 1,
        GL_UNSIGNED_SHORT | GL_SHORT => 2,
        _ => packed(ty).map_or(4, |p| p.size),
    }
}

fn is_index(format: u32) -> bool {
    format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX
}

/// The largest image (in bytes) softgl allocates (256 MiB; Mesa's sizes are `int`s, and images this large take
/// seconds to filter).
const MAX_BYTES: u64 = 1 << 28;

/// Whether the client image's extent under `st` stays within `i32::MAX` bytes (beyond, Mesa's `int` offsets
/// overflow; softgl refuses with GLU_OUT_OF_MEMORY).
fn extent_ok(st: &Store3, w: i32, h: i32, d: i32, format: u32, ty: u32) -> bool {
    let n = if d > 1 || st.skip_images > 0 {
        image_bytes_3d(w, h, d, format, ty, &st.ps, st.image_height, st.skip_images)
    } else {
        image_bytes(w, h, format, ty, &st.ps)
    };
    n.is_some_and(|n| n as u64 <= i32::MAX as u64)
}

/// GL's pixel store values as GLU may use them: negative values (which GL refuses) read as 0.
fn sane(mut st: Store3) -> Store3 {
    for v in
        [&mut st.ps.row_length, &mut st.ps.skip_rows, &mut st.ps.skip_pixels, &mut st.image_height, &mut st.skip_images]
    {
        *v = (*v).max(0);
    }
    st.ps.alignment = st.ps.alignment.max(1);
    st
}

/// GLU's `image_size`: the bytes of a `width` × `height` image without padding; None beyond [`MAX_BYTES`].
fn image_size(width: i64, height: i64, format: u32, ty: u32) -> Option<usize> {
    let comps = elements_per_group(format, ty) as u64;
    let (w, h) = (width.max(0) as u64, height.max(0) as u64);
    let row = if ty == GL_BITMAP { w.div_ceil(8) } else { element_size(ty) as u64 * w };
    let n = row.checked_mul(h)?.checked_mul(comps)?;
    (n <= MAX_BYTES).then_some(n as usize)
}

fn alloc(n: Option<usize>) -> Result<Vec<u8>, GluError> {
    n.map(|n| vec![0u8; n]).ok_or(GluError::OutOfMemory)
}

/// The bytes GLU reads from the client image of `width` × `height` pixels under `unpack` (what a C entry point
/// must make readable); None when the size overflows or a size is not positive.
///
/// ```
/// use softgl::enums::*;
/// use softgl::glu::mipmap::image_bytes;
/// use softgl::state::PixelStore;
/// let ps = PixelStore::default(); // alignment 4
/// assert_eq!(image_bytes(3, 2, GL_RGB, GL_UNSIGNED_BYTE, &ps), Some(12 + 9)); // rows of 9 padded to 12
/// ```
pub fn image_bytes(width: i32, height: i32, format: u32, ty: u32, unpack: &PixelStore) -> Option<usize> {
    if width <= 0 || height <= 0 || !legal_format(format) || !legal_type(ty) {
        return None;
    }
    let comps = elements_per_group(format, ty) as u64;
    let gpl = if unpack.row_length > 0 { unpack.row_length as u64 } else { width as u64 };
    let align = unpack.alignment.max(1) as u64;
    let skip_rows = unpack.skip_rows.max(0) as u64;
    let skip_pixels = unpack.skip_pixels.max(0) as u64;
    let (w, h) = (width as u64, height as u64);
    let n = if ty == GL_BITMAP {
        let row = gpl.checked_mul(comps)?.div_ceil(8).div_ceil(align) * align;
        let first_bit = skip_pixels.checked_mul(comps)?;
        let last = (first_bit + w.checked_mul(comps)?).div_ceil(8);
        row.checked_mul(skip_rows + h - 1)?.checked_add(last)?
    } else {
        let gs = element_size(ty) as u64 * comps;
        let row = gpl.checked_mul(gs)?.div_ceil(align) * align;
        row.checked_mul(skip_rows + h - 1)?.checked_add((skip_pixels + w).checked_mul(gs)?)?
    };
    (n <= i32::MAX as u64).then_some(n as usize)
}

// ---------------------------------------------------------------------------------------------------------------
// Memory as GLU addresses it: byte offsets into a buffer, reads outside it give 0, writes outside it are dropped.

fn byte(mem: &[u8], off: i64) -> u8 {
    usize::try_from(off).ok().and_then(|o| mem.get(o)).copied().unwrap_or(0)
}

fn read_le(mem: &[u8], off: i64, size: usize) -> u32 {
    (0..size).fold(0u32, |v, i| v | (byte(mem, off + i as i64) as u32) << (8 * i))
}

fn write_le(mem: &mut [u8], off: i64, size: usize, v: u32) {
    for i in 0..size {
        if let Some(b) = usize::try_from(off + i as i64).ok().and_then(|o| mem.get_mut(o)) {
            *b = (v >> (8 * i)) as u8;
        }
    }
}

/// A type as the 2D builders compute in it.
#[derive(Clone, Copy)]
enum Kind {
    U8,
    I8,
    U16,
    I16,
    U32,
    I32,
    F32,
    Packed(&'static Packed),
}

impl Kind {
    fn of(ty: u32) -> Option<Kind> {
        Some(match ty {
            GL_UNSIGNED_BYTE => Kind::U8,
            GL_BYTE => Kind::I8,
            GL_UNSIGNED_SHORT => Kind::U16,
            GL_SHORT => Kind::I16,
            GL_UNSIGNED_INT => Kind::U32,
            GL_INT => Kind::I32,
            GL_FLOAT => Kind::F32,
            _ => Kind::Packed(packed(ty)?),
        })
    }

    /// The element at `off` as an integer (the bits for F32), read in the machine's order.
    fn bits(self, mem: &[u8], off: i64) -> u32 {
        match self {
            Kind::U8 | Kind::I8 => byte(mem, off) as u32,
            Kind::U16 | Kind::I16 => read_le(mem, off, 2),
            _ => read_le(mem, off, 4),
        }
    }

    /// The element as the scalers multiply it (C's conversion of the element to float).
    fn value(self, mem: &[u8], off: i64) -> f32 {
        let b = self.bits(mem, off);
        match self {
            Kind::U8 | Kind::U16 | Kind::U32 => b as f32,
            Kind::I8 => b as u8 as i8 as f32,
            Kind::I16 => b as u16 as i16 as f32,
            Kind::I32 => b as i32 as f32,
            Kind::F32 => f32::from_bits(b),
            Kind::Packed(_) => 0.0,
        }
    }

    fn size(self) -> usize {
        match self {
            Kind::U8 | Kind::I8 => 1,
            Kind::U16 | Kind::I16 => 2,
            Kind::Packed(p) => p.size,
            _ => 4,
        }
    }

    /// Stores a scaler's result `x` (`totals / area`, f32) as GLU's assignment converts it.
    fn store_scaled(self, mem: &mut [u8], off: i64, x: f32) {
        let v = match self {
            Kind::U8 | Kind::I8 => c_i32(x as f64) as u8 as u32,
            Kind::U16 | Kind::I16 => c_i32(x as f64) as u16 as u32,
            Kind::I32 => c_i32(x as f64) as u32,
            Kind::U32 => {
                if x >= u32::MAX as f32 {
                    u32::MAX
                } else {
                    c_u32(x as f64)
                }
            }
            Kind::F32 => x.to_bits(),
            Kind::Packed(_) => return,
        };
        write_le(mem, off, self.size(), v);
    }
}

// ---------------------------------------------------------------------------------------------------------------
// The 16-bit path: fill_image, scale_internal, empty_image.

/// A direction's pixel store with the 3D values GLU reads for gluBuild3DMipmaps.
#[derive(Clone, Copy, Debug, Default)]
struct Store3 {
    ps: PixelStore,
    image_height: i32,
    skip_images: i32,
}

/// GLU's `fill_image`: the client image as 16-bit components under the unpack state.
fn fill_image(ps: &PixelStore, width: usize, height: usize, format: u32, ty: u32, data: &[u8]) -> Vec<u16> {
    fill_image_3d(&Store3 { ps: *ps, image_height: 0, skip_images: 0 }, width, height, 1, format, ty, data)
}

/// GLU's `fill_image` and `fillImage3D` (`depth` images of `image_height` rows or `height`; GL_BITMAP in 2D).
fn fill_image_3d(
    st: &Store3,
    width: usize,
    height: usize,
    depth: usize,
    format: u32,
    ty: u32,
    data: &[u8],
) -> Vec<u16> {
    let ps = &st.ps;
    let index = is_index(format);
    let comps = elements_per_group(format, ty);
    let gpl = if ps.row_length > 0 { ps.row_length as i64 } else { width as i64 };
    let align = ps.alignment.max(1) as i64;
    let pad = |row: i64| if row % align != 0 { row + align - row % align } else { row };
    let per_line = width * comps;
    let mut out = Vec::with_capacity(width * height * depth * packed(ty).map_or(comps, Packed::comps));
    if ty == GL_BITMAP {
        let rowsize = pad((gpl * comps as i64 + 7) / 8);
        let mut start = ps.skip_rows as i64 * rowsize + ps.skip_pixels as i64 * comps as i64 / 8;
        for _ in 0..height {
            let mut iter = start;
            let mut bit = (ps.skip_pixels as i64 * comps as i64) % 8;
            for _ in 0..per_line {
                let mask = if ps.lsb_first { 1 << bit } else { 1 << (7 - bit) };
                let set = byte(data, iter) as i64 & mask != 0;
                out.push(if !set {
                    0
                } else if index {
                    1
                } else {
                    65535
                });
                bit += 1;
                if bit == 8 {
                    bit = 0;
                    iter += 1;
                }
            }
            start += rowsize;
        }
        return out;
    }
    let es = element_size(ty);
    let swap = ps.swap_bytes && es != 1;
    let gs = (es * comps) as i64;
    let rowsize = pad(gpl * gs);
    let rows_per_image = if st.image_height > 0 { st.image_height as i64 } else { height as i64 };
    let image = rows_per_image * rowsize;
    let mut image_start = ps.skip_rows as i64 * rowsize + ps.skip_pixels as i64 * gs + st.skip_images as i64 * image;
    let get = |off: i64, n: usize| {
        if swap { (0..n).fold(0u32, |v, i| v << 8 | byte(data, off + i as i64) as u32) } else { read_le(data, off, n) }
    };
    for _ in 0..depth {
        let mut start = image_start;
        for _ in 0..height {
            let mut iter = start;
            for _ in 0..per_line {
                if let Some(p) = packed(ty) {
                    for c in &p.extract(data, iter)[..p.comps()] {
                        out.push(c_u16((c * 65535.0) as f64));
                    }
                } else {
                    let v = match ty {
                        GL_UNSIGNED_BYTE => {
                            let b = byte(data, iter) as u16;
                            if index { b } else { b.wrapping_mul(257) }
                        }
                        GL_BYTE => {
                            let b = byte(data, iter) as i8 as i32;
                            if index { b as u16 } else { (b * 516) as u16 }
                        }
                        GL_UNSIGNED_SHORT => get(iter, 2) as u16,
                        GL_SHORT => {
                            let s = get(iter, 2) as u16 as i16 as i32;
                            if index { s as u16 } else { (s * 2) as u16 }
                        }
                        GL_UNSIGNED_INT => {
                            let u = get(iter, 4);
                            if index { u as u16 } else { (u >> 16) as u16 }
                        }
                        GL_INT => {
                            let i = get(iter, 4) as i32;
                            if index { i as u16 } else { (i >> 15) as u16 }
                        }
                        _ => {
                            let f = f32::from_bits(get(iter, 4));
                            if index { c_u16(f as f64) } else { c_u16((65535.0 * f) as f64) }
                        }
                    };
                    out.push(v);
                }
                iter += es as i64;
            }
            start += rowsize;
        }
        image_start += image;
    }
    out
}

/// GLU's `empty_image`: the 16-bit image packed into the client's buffer under the pack state.
fn empty_image(ps: &PixelStore, width: usize, height: usize, format: u32, ty: u32, img: &[u16], out: &mut [u8]) {
    let st = Store3 { ps: *ps, image_height: 0, skip_images: 0 };
    empty_image_3d(&st, width, height, 1, format, ty, img, out)
}

/// GLU's `empty_image` and `emptyImage3D`.
#[allow(clippy::too_many_arguments)]
fn empty_image_3d(
    st: &Store3,
    width: usize,
    height: usize,
    depth: usize,
    format: u32,
    ty: u32,
    img: &[u16],
    out: &mut [u8],
) {
    let ps = &st.ps;
    let index = is_index(format);
    let comps = elements_per_group(format, ty);
    let gpl = if ps.row_length > 0 { ps.row_length as i64 } else { width as i64 };
    let align = ps.alignment.max(1) as i64;
    let pad = |row: i64| if row % align != 0 { row + align - row % align } else { row };
    let per_line = width * comps;
    let mut src = img.iter().copied();
    let mut next = move || src.next().unwrap_or(0);
    if ty == GL_BITMAP {
        let rowsize = pad((gpl * comps as i64 + 7) / 8);
        let mut start = ps.skip_rows as i64 * rowsize + ps.skip_pixels as i64 * comps as i64 / 8;
        for _ in 0..height {
            let mut iter = start;
            let mut bit = (ps.skip_pixels as i64 * comps as i64) % 8;
            for _ in 0..per_line {
                let v = next();
                let set = if index { v & 1 != 0 } else { v > 32767 };
                let mask = if ps.lsb_first { 1u8 << bit } else { 1u8 << (7 - bit) };
                if let Some(b) = usize::try_from(iter).ok().and_then(|o| out.get_mut(o)) {
                    if set {
                        *b |= mask;
                    } else {
                        *b &= !mask;
                    }
                }
                bit += 1;
                if bit == 8 {
                    bit = 0;
                    iter += 1;
                }
            }
            start += rowsize;
        }
        return;
    }
    let es = element_size(ty);
    let swap = ps.swap_bytes && es != 1;
    let gs = (es * comps) as i64;
    let rowsize = pad(gpl * gs);
    let rows_per_image = if st.image_height > 0 { st.image_height as i64 } else { height as i64 };
    let image = rows_per_image * rowsize;
    let mut image_start = ps.skip_rows as i64 * rowsize + ps.skip_pixels as i64 * gs + st.skip_images as i64 * image;
    for _ in 0..depth {
        let mut start = image_start;
        for _ in 0..height {
            let mut iter = start;
            for _ in 0..per_line {
                let v = if let Some(p) = packed(ty) {
                    let mut c = [0.0f32; 4];
                    for x in &mut c[..p.comps()] {
                        *x = (next() as f64 / 65535.0) as f32;
                    }
                    p.shove(&c)
                } else {
                    let u = next();
                    match ty {
                        GL_UNSIGNED_BYTE => (if index { u } else { u >> 8 }) as u8 as u32,
                        GL_BYTE => (if index { u } else { u >> 9 }) as u8 as u32,
                        GL_UNSIGNED_SHORT => u as u32,
                        GL_SHORT => (if index { u } else { u >> 1 }) as u32,
                        GL_UNSIGNED_INT => {
                            if index {
                                u as u32
                            } else {
                                (u as u32).wrapping_mul(65537)
                            }
                        }
                        GL_INT => {
                            if index {
                                u as u32
                            } else {
                                (u as u32).wrapping_mul(65537) / 2
                            }
                        }
                        _ => (if index { u as f32 } else { u as f32 / 65535.0f32 }).to_bits(),
                    }
                };
                if swap {
                    let swapped = match es {
                        2 => (v as u16).swap_bytes() as u32,
                        4 => v.swap_bytes(),
                        _ => v,
                    };
                    write_le(out, iter, es, swapped);
                } else {
                    write_le(out, iter, es, v);
                }
                iter += es as i64;
            }
            start += rowsize;
        }
        image_start += image;
    }
}

/// GLU's `scale_internal` on 16-bit images of `comps` components (GLU's `halveImage` when exactly halving).
fn scale_internal(comps: usize, win: usize, hin: usize, src: &[u16], wout: usize, hout: usize, dst: &mut [u16]) {
    let get = |i: usize| src.get(i).copied().unwrap_or(0);
    let mut put = |i: usize, v: u16| {
        if let Some(d) = dst.get_mut(i) {
            *d = v;
        }
    };
    if win == wout * 2 && hin == hout * 2 {
        let delta = win * comps;
        let (mut s, mut t) = (0, 0);
        for _ in 0..hout {
            for _ in 0..wout {
                for _ in 0..comps {
                    let sum = get(t) as u32 + get(t + comps) as u32 + get(t + delta) as u32;
                    put(s, ((sum + get(t + delta + comps) as u32 + 2) / 4) as u16);
                    s += 1;
                    t += 1;
                }
                t += comps;
            }
            t += delta;
        }
        return;
    }
    let convy = hin as f32 / hout as f32;
    let convx = win as f32 / wout as f32;
    let (halfx, halfy) = (convx / 2.0, convy / 2.0);
    let (wi, hi) = (win as i64, hin as i64);
    for i in 0..hout {
        let y = (convy as f64 * (i as f64 + 0.5)) as f32;
        let (lowy, highy) =
            if hin > hout { (y - halfy, y + halfy) } else { ((y as f64 - 0.5) as f32, (y as f64 + 0.5) as f32) };
        for j in 0..wout {
            let x = (convx as f64 * (j as f64 + 0.5)) as f32;
            let (lowx, highx) =
                if win > wout { (x - halfx, x + halfx) } else { ((x as f64 - 0.5) as f32, (x as f64 + 0.5) as f32) };
            let mut totals = [0.0f32; 4];
            let mut area = 0.0f32;
            let mut y = lowy;
            let mut yint = (y as f64).floor() as i64;
            while y < highy {
                let yindex = (yint + hi) % hi;
                let ypercent = if highy < (yint + 1) as f32 { highy - y } else { (yint + 1) as f32 - y };
                let mut x = lowx;
                let mut xint = (x as f64).floor() as i64;
                while x < highx {
                    let xindex = (xint + wi) % wi;
                    let xpercent = if highx < (xint + 1) as f32 { highx - x } else { (xint + 1) as f32 - x };
                    let percent = xpercent * ypercent;
                    area += percent;
                    let temp = (xindex + yindex * wi) * comps as i64;
                    for (k, t) in totals.iter_mut().enumerate().take(comps) {
                        *t += get((temp + k as i64).max(0) as usize) as f32 * percent;
                    }
                    xint += 1;
                    x = xint as f32;
                }
                yint += 1;
                y = yint as f32;
            }
            let temp = (j + i * wout) * comps;
            for (k, t) in totals.iter().enumerate().take(comps) {
                put(temp + k, c_u16((*t as f64 + 0.5) / area as f64));
            }
        }
    }
}

/// gluScaleImage: scales a `w_in` × `h_in` image of `type_in` read from `data_in` under `unpack` to `w_out` ×
/// `h_out` of `type_out` written into `data_out` under `pack`, through GLU's 16-bit components (see the module
/// doc). A zero size returns Ok without touching `data_out`. Bytes outside `data_in` read as 0; writes outside
/// `data_out` are dropped (the C entry point gives slices of [`image_bytes`]' sizes).
///
/// # Errors
/// In GLU's order: GLU_INVALID_VALUE for a negative size, GLU_INVALID_ENUM for an unknown format or type,
/// GLU_INVALID_OPERATION for a packed type with a format it cannot hold (input, then output), GLU_OUT_OF_MEMORY
/// when an image needs more than `i32::MAX` bytes.
#[allow(clippy::too_many_arguments)]
pub fn scale_image(
    format: u32,
    w_in: i32,
    h_in: i32,
    type_in: u32,
    data_in: &[u8],
    w_out: i32,
    h_out: i32,
    type_out: u32,
    data_out: &mut [u8],
    unpack: &PixelStore,
    pack: &PixelStore,
) -> Result<(), GluError> {
    if w_in == 0 || h_in == 0 || w_out == 0 || h_out == 0 {
        return Ok(());
    }
    if w_in < 0 || h_in < 0 || w_out < 0 || h_out < 0 {
        return Err(GluError::InvalidValue);
    }
    if !legal_format(format) || !legal_type(type_in) || !legal_type(type_out) {
        return Err(GluError::InvalidEnum);
    }
    if !legal_format_for_type(format, type_in) || !legal_format_for_type(format, type_out) {
        return Err(GluError::InvalidOperation);
    }
    let (unpack, pack) =
        (sane(Store3 { ps: *unpack, ..Store3::default() }), sane(Store3 { ps: *pack, ..Store3::default() }));
    if !extent_ok(&unpack, w_in, h_in, 1, format, type_in) || !extent_ok(&pack, w_out, h_out, 1, format, type_out) {
        return Err(GluError::OutOfMemory);
    }
    let (unpack, pack) = (&unpack.ps, &pack.ps);
    let before = image_size(w_in as i64, h_in as i64, format, GL_UNSIGNED_SHORT).ok_or(GluError::OutOfMemory)?;
    let after = image_size(w_out as i64, h_out as i64, format, GL_UNSIGNED_SHORT).ok_or(GluError::OutOfMemory)?;
    let (wi, hi, wo, ho) = (w_in as usize, h_in as usize, w_out as usize, h_out as usize);
    let mut img = fill_image(unpack, wi, hi, format, type_in, data_in);
    img.resize(before / 2, 0);
    let comps = elements_per_group(format, 0);
    let mut out = vec![0u16; after / 2];
    scale_internal(comps, wi, hi, &img, wo, ho, &mut out);
    empty_image(pack, wo, ho, format, type_out, &out, data_out);
    Ok(())
}

// ---------------------------------------------------------------------------------------------------------------
// The GL state GLU reads and sets.

/// The pixel store GLU saves (`retrieveStoreModes`): the unpack values; the pack ones are read and unused.
struct Saved {
    unpack: PixelStore,
}

fn retrieve(gl: &mut impl TexCalls) -> Saved {
    let a = gl.get_integer(GL_UNPACK_ALIGNMENT);
    let rl = gl.get_integer(GL_UNPACK_ROW_LENGTH);
    let sr = gl.get_integer(GL_UNPACK_SKIP_ROWS);
    let sp = gl.get_integer(GL_UNPACK_SKIP_PIXELS);
    let lsb = gl.get_integer(GL_UNPACK_LSB_FIRST);
    let swap = gl.get_integer(GL_UNPACK_SWAP_BYTES);
    for p in [
        GL_PACK_ALIGNMENT,
        GL_PACK_ROW_LENGTH,
        GL_PACK_SKIP_ROWS,
        GL_PACK_SKIP_PIXELS,
        GL_PACK_LSB_FIRST,
        GL_PACK_SWAP_BYTES,
    ] {
        gl.get_integer(p);
    }
    let ps = PixelStore {
        alignment: a,
        row_length: rl,
        skip_pixels: sp,
        skip_rows: sr,
        swap_bytes: swap != 0,
        lsb_first: lsb != 0,
        ..PixelStore::default()
    };
    Saved { unpack: ps }
}

/// Puts back the five unpack values GLU changes.
fn restore(gl: &mut impl TexCalls, s: &Saved) {
    gl.pixel_store(GL_UNPACK_ALIGNMENT, s.unpack.alignment);
    gl.pixel_store(GL_UNPACK_SKIP_ROWS, s.unpack.skip_rows);
    gl.pixel_store(GL_UNPACK_SKIP_PIXELS, s.unpack.skip_pixels);
    gl.pixel_store(GL_UNPACK_ROW_LENGTH, s.unpack.row_length);
    gl.pixel_store(GL_UNPACK_SWAP_BYTES, s.unpack.swap_bytes as i32);
}

/// GLU's `computeLog`: log2 of a power of two, −1 otherwise.
fn compute_log(v: i64) -> i32 {
    if v <= 0 || v & (v - 1) != 0 { -1 } else { v.trailing_zeros() as i32 }
}

/// GLU's `nearestPower` (the top two bits decide: 11… rounds up, 10… down), clamped to 2^30 where Mesa's `int`
/// overflows.
fn nearest_power(v: i64) -> i64 {
    if v <= 0 {
        return -1;
    }
    let top = 63 - v.leading_zeros() as i64;
    let p = if top > 0 && (v >> (top - 1)) & 1 == 1 { 1i64 << (top + 1) } else { 1i64 << top };
    p.min(1 << 30)
}

/// GLU's `closestFit`: the power-of-two size the proxy texture accepts (or the clamp to GL_MAX_TEXTURE_SIZE
/// below GL 1.1).
#[allow(clippy::too_many_arguments)]
fn closest_fit(
    gl: &mut impl TexCalls,
    target: u32,
    width: i32,
    height: i32,
    internal_format: i32,
    format: u32,
    ty: u32,
) -> (i32, i32) {
    let version = gl.get_string(GL_VERSION).map_or(0.0, |s| strtod(&s));
    if version >= 1.1 {
        let mut w = nearest_power(width as i64) as i32;
        let mut h = nearest_power(height as i64) as i32;
        loop {
            let w1 = if w > 1 { w >> 1 } else { w };
            let h1 = if h > 1 { h >> 1 } else { h };
            let proxy = if target == GL_TEXTURE_2D || target == GL_PROXY_TEXTURE_2D {
                gl.tex_image_2d(GL_PROXY_TEXTURE_2D, 1, internal_format, w1, h1, 0, format, ty, None);
                GL_PROXY_TEXTURE_2D
            } else if (GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z).contains(&target) {
                gl.tex_image_2d(GL_PROXY_TEXTURE_CUBE_MAP, 1, internal_format, w1, h1, 0, format, ty, None);
                GL_PROXY_TEXTURE_CUBE_MAP
            } else {
                gl.tex_image_1d(GL_PROXY_TEXTURE_1D, 1, internal_format, w1, 0, format, ty, None);
                GL_PROXY_TEXTURE_1D
            };
            if gl.get_tex_level_parameter(proxy, 1, GL_TEXTURE_WIDTH) != 0 {
                return (w, h);
            }
            if w == 1 && h == 1 {
                break;
            }
            (w, h) = (w1, h1);
        }
    }
    let max = gl.get_integer(GL_MAX_TEXTURE_SIZE);
    let w = (nearest_power(width as i64) as i32).min(max);
    let h = (nearest_power(height as i64) as i32).min(max);
    (w, h)
}

/// C's `strtod` on a version string: the leading decimal number, 0 when there is none.
fn strtod(s: &[u8]) -> f64 {
    let s = std::str::from_utf8(s).unwrap_or("");
    let t = s.trim_start();
    let end = t
        .char_indices()
        .scan(false, |dot, (i, c)| {
            let ok = c.is_ascii_digit() || (c == '.' && !*dot) || (i == 0 && (c == '+' || c == '-'));
            *dot |= c == '.';
            ok.then_some(i + c.len_utf8())
        })
        .last()
        .unwrap_or(0);
    t[..end].parse().unwrap_or(0.0)
}

/// GLU's `isLegalLevels`.
fn legal_levels(user: i32, base: i32, max: i32, total: i32) -> bool {
    !(base < 0 || base < user || max < base || total < max)
}

// ---------------------------------------------------------------------------------------------------------------
// The 1D and bitmap builders (16-bit images).

fn u16_bytes(img: &[u16]) -> Vec<u8> {
    img.iter().flat_map(|v| v.to_le_bytes()).collect()
}

/// GLU's `gluBuild1DMipmapLevelsCore`.
#[allow(clippy::too_many_arguments)]
fn build_1d_core(
    gl: &mut impl TexCalls,
    target: u32,
    internal_format: i32,
    width: i32,
    width_pow2: i32,
    format: u32,
    ty: u32,
    user: i32,
    base: i32,
    max: i32,
    data: &[u8],
) -> Result<(), GluError> {
    let mut newwidth = width_pow2;
    let levels = compute_log(newwidth as i64) + user;
    let saved = retrieve(gl);
    let st = sane(Store3 { ps: saved.unpack, ..Store3::default() });
    if !extent_ok(&st, width, 1, 1, format, ty) {
        return Err(GluError::OutOfMemory);
    }
    let size = image_size(width as i64, 1, format, GL_UNSIGNED_SHORT).ok_or(GluError::OutOfMemory)?;
    let mut img = fill_image(&st.ps, width as usize, 1, format, ty, data);
    img.resize(size / 2, 0);
    let cmpts = elements_per_group(format, ty);
    set_unpack_for_16bit(gl);
    let mut other: Option<Vec<u16>> = None;
    let mut img_width = width;
    for level in user..=levels {
        if img_width != newwidth {
            let mut o = match other.take() {
                Some(o) => o,
                None => match image_size(newwidth as i64, 1, format, GL_UNSIGNED_SHORT) {
                    Some(n) => vec![0u16; n / 2],
                    None => {
                        restore(gl, &saved);
                        return Err(GluError::OutOfMemory);
                    }
                },
            };
            scale_internal(cmpts, img_width as usize, 1, &img, newwidth as usize, 1, &mut o);
            other = Some(std::mem::replace(&mut img, o));
            img_width = newwidth;
        }
        if base <= level && level <= max {
            gl.tex_image_1d(
                target,
                level,
                internal_format,
                img_width,
                0,
                format,
                GL_UNSIGNED_SHORT,
                Some(&u16_bytes(&img)),
            );
        }
        if newwidth > 1 {
            newwidth /= 2;
        }
    }
    restore(gl, &saved);
    Ok(())
}

/// The unpack state GLU sets before handing over its 16-bit images.
fn set_unpack_for_16bit(gl: &mut impl TexCalls) {
    gl.pixel_store(GL_UNPACK_ALIGNMENT, 2);
    gl.pixel_store(GL_UNPACK_SKIP_ROWS, 0);
    gl.pixel_store(GL_UNPACK_SKIP_PIXELS, 0);
    gl.pixel_store(GL_UNPACK_ROW_LENGTH, 0);
    gl.pixel_store(GL_UNPACK_SWAP_BYTES, 0);
}

/// gluBuild1DMipmapLevels: levels `user`..=`user + log2(width)` of a power-of-two `width`, loaded for `base..=max`.
///
/// # Errors
/// GLU_INVALID_ENUM / GLU_INVALID_OPERATION for the format and type, GLU_INVALID_VALUE for `width < 1` or
/// illegal levels, GLU_OUT_OF_MEMORY for an image over `i32::MAX` bytes.
#[allow(clippy::too_many_arguments)]
pub fn build_1d_mipmap_levels(
    gl: &mut impl TexCalls,
    target: u32,
    internal_format: i32,
    width: i32,
    format: u32,
    ty: u32,
    user: i32,
    base: i32,
    max: i32,
    data: &[u8],
) -> Result<(), GluError> {
    check_mipmap_args(format, ty)?;
    if width < 1 {
        return Err(GluError::InvalidValue);
    }
    let levels = compute_log(width as i64).saturating_add(user);
    if !legal_levels(user, base, max, levels) {
        return Err(GluError::InvalidValue);
    }
    build_1d_core(gl, target, internal_format, width, width, format, ty, user, base, max, data)
}

/// gluBuild1DMipmaps: the image scaled to the nearest power of two that fits, and all its levels.
///
/// # Errors
/// As [`build_1d_mipmap_levels`], without the levels' check.
pub fn build_1d_mipmaps(
    gl: &mut impl TexCalls,
    target: u32,
    internal_format: i32,
    width: i32,
    format: u32,
    ty: u32,
    data: &[u8],
) -> Result<(), GluError> {
    check_mipmap_args(format, ty)?;
    if width < 1 {
        return Err(GluError::InvalidValue);
    }
    let (w, _) = closest_fit(gl, target, width, 1, internal_format, format, ty);
    let levels = compute_log(w as i64);
    build_1d_core(gl, target, internal_format, width, w, format, ty, 0, 0, levels, data)
}

/// GLU's `bitmapBuild2DMipmaps` (GL_BITMAP images, which GLU builds through 16-bit components from level 0
/// whatever levels were asked).
#[allow(clippy::too_many_arguments)]
fn bitmap_build_2d(
    gl: &mut impl TexCalls,
    target: u32,
    internal_format: i32,
    width: i32,
    height: i32,
    format: u32,
    ty: u32,
    data: &[u8],
) -> Result<(), GluError> {
    let saved = retrieve(gl);
    let (mut newwidth, mut newheight) = closest_fit(gl, target, width, height, internal_format, format, ty);
    let levels = compute_log(newwidth as i64).max(compute_log(newheight as i64));
    let st = sane(Store3 { ps: saved.unpack, ..Store3::default() });
    if !extent_ok(&st, width, height, 1, format, ty) {
        return Err(GluError::OutOfMemory);
    }
    let size = image_size(width as i64, height as i64, format, GL_UNSIGNED_SHORT).ok_or(GluError::OutOfMemory)?;
    let mut img = fill_image(&st.ps, width as usize, height as usize, format, ty, data);
    img.resize(size / 2, 0);
    let cmpts = elements_per_group(format, ty);
    set_unpack_for_16bit(gl);
    let mut other: Option<Vec<u16>> = None;
    let (mut iw, mut ih) = (width, height);
    for level in 0..=levels {
        if iw != newwidth || ih != newheight {
            let mut o = match other.take() {
                Some(o) => o,
                None => match image_size(newwidth as i64, newheight as i64, format, GL_UNSIGNED_SHORT) {
                    Some(n) => vec![0u16; n / 2],
                    None => {
                        restore(gl, &saved);
                        return Err(GluError::OutOfMemory);
                    }
                },
            };
            scale_internal(cmpts, iw as usize, ih as usize, &img, newwidth as usize, newheight as usize, &mut o);
            other = Some(std::mem::replace(&mut img, o));
            (iw, ih) = (newwidth, newheight);
        }
        gl.tex_image_2d(target, level, internal_format, iw, ih, 0, format, GL_UNSIGNED_SHORT, Some(&u16_bytes(&img)));
        if newwidth > 1 {
            newwidth /= 2;
        }
        if newheight > 1 {
            newheight /= 2;
        }
    }
    restore(gl, &saved);
    Ok(())
}

// ---------------------------------------------------------------------------------------------------------------
// The 2D builders in the client's type.

/// GLU's `halveImage_*` and `halveImagePackedPixel`: halves `width` × `height` at `src[off..]` (rows `ysize`
/// bytes apart, pixels `gs`, elements `es`) into `dst`, averaging two where a side is 1.
#[allow(clippy::too_many_arguments)]
fn halve(
    kind: Kind,
    cmpts: usize,
    width: i64,
    height: i64,
    src: &[u8],
    off: i64,
    dst: &mut [u8],
    es: i64,
    ysize: i64,
    gs: i64,
    swap: bool,
) {
    let one_d = width == 1 || height == 1;
    let (outw, outh, step) = if !one_d {
        (width / 2, height / 2, None)
    } else if height == 1 {
        (width / 2, 1, Some(gs))
    } else {
        (1, height / 2, Some(ysize))
    };
    let mut t = off;
    let mut out = 0i64; // output element index
    let pad = ysize - width * gs;
    for _ in 0..outh {
        for _ in 0..outw {
            match kind {
                Kind::Packed(p) => {
                    let mut totals = [0.0f32; 4];
                    match step {
                        None => {
                            let e = [
                                p.extract(src, t),
                                p.extract(src, t + gs),
                                p.extract(src, t + ysize),
                                p.extract(src, t + ysize + gs),
                            ];
                            for (cc, tot) in totals.iter_mut().enumerate().take(p.comps()) {
                                let mut s = 0.0f32;
                                for e in &e {
                                    s += e[cc];
                                }
                                *tot = s / 4.0;
                            }
                        }
                        Some(d) => {
                            let e = [p.extract(src, t), p.extract(src, t + d)];
                            for (cc, tot) in totals.iter_mut().enumerate().take(p.comps()) {
                                *tot = (0.0f32 + e[0][cc] + e[1][cc]) / 2.0;
                            }
                        }
                    }
                    write_le(dst, out * p.size as i64, p.size, p.shove(&totals));
                    out += 1;
                }
                _ => {
                    for k in 0..cmpts as i64 {
                        let a = t + k * es;
                        let v = match step {
                            None => halve4(kind, src, a, a + gs, a + ysize, a + ysize + gs),
                            Some(d) => halve2(kind, src, a, a + d, swap),
                        };
                        write_le(dst, out * es, es as usize, v);
                        out += 1;
                    }
                }
            }
            // A pixel pair of a row, or two rows of a column (its pixel, the row's padding and the next row).
            t += if step == Some(ysize) && height != 1 { 2 * ysize } else { 2 * gs };
        }
        if step.is_none() {
            t += pad + ysize;
        }
    }
}

/// The mean of four elements as GLU's `halveImage_*` computes it, as bits of the element.
fn halve4(kind: Kind, m: &[u8], a: i64, b: i64, c: i64, d: i64) -> u32 {
    let bits = |o| kind.bits(m, o);
    match kind {
        Kind::U8 | Kind::U16 => (bits(a) + bits(b) + bits(c) + bits(d) + 2) / 4,
        Kind::I8 => {
            let v = |o| bits(o) as u8 as i8 as i32;
            ((v(a) + v(b) + v(c) + v(d) + 2) / 4) as u32
        }
        Kind::I16 => {
            let v = |o| bits(o) as u16 as i16 as i32;
            ((v(a) + v(b) + v(c) + v(d) + 2) / 4) as u32
        }
        Kind::U32 => {
            let s = bits(a) as f64 + bits(b) as f64 + bits(c) as f64 + bits(d) as f64;
            c_u32(s / 4.0 + 0.5)
        }
        Kind::I32 => {
            let v = |o| bits(o) as i32 as f32;
            let s = v(a) + v(b) + v(c) + v(d);
            c_i32((s / 4.0) as f64 + 0.5) as u32
        }
        Kind::F32 => {
            let v = |o| f32::from_bits(bits(o));
            ((v(a) + v(b) + v(c) + v(d)) / 4.0).to_bits()
        }
        Kind::Packed(_) => 0,
    }
}

/// The mean of two elements as GLU's `halve1Dimage_*` computes it, as bits of the element.
fn halve2(kind: Kind, m: &[u8], a: i64, b: i64, swap: bool) -> u32 {
    let bits = |o| kind.bits(m, o);
    match kind {
        Kind::U8 | Kind::U16 => (bits(a) + bits(b)) / 2,
        Kind::I8 => ((bits(a) as u8 as i8 as i32 + bits(b) as u8 as i8 as i32) / 2) as u32,
        Kind::I16 => ((bits(a) as u16 as i16 as i32 + bits(b) as u16 as i16 as i32) / 2) as u32,
        Kind::U32 => c_u32((bits(a) as f64 + bits(b) as f64) / 2.0),
        // Read as unsigned (GLU's `GLuint uint[2]`), summed in f32, halved in f64.
        Kind::I32 => c_i32((bits(a) as f32 + bits(b) as f32) as f64 / 2.0) as u32,
        Kind::F32 => {
            // With swap bytes GLU converts the element's bits, as an integer, to float.
            let v = |o| if swap { bits(o) as f32 } else { f32::from_bits(bits(o)) };
            (((v(a) + v(b)) as f64 / 2.0) as f32).to_bits()
        }
        Kind::Packed(_) => 0,
    }
}

/// GLU's `scale_internal_*` and `scaleInternalPackedPixel`: the box filter from `win` × `hin` at `src[off..]`
/// (rows `ysize` bytes apart) to `wout` × `hout` in `dst`.
#[allow(clippy::too_many_arguments)]
fn scale_typed(
    kind: Kind,
    cmpts: usize,
    win: i64,
    hin: i64,
    src: &[u8],
    off: i64,
    wout: i64,
    hout: i64,
    dst: &mut [u8],
    es: i64,
    ysize: i64,
    gs: i64,
    swap: bool,
) {
    if win == wout * 2 && hin == hout * 2 {
        halve(kind, cmpts, win, hin, src, off, dst, es, ysize, gs, swap);
        return;
    }
    let pk = match kind {
        Kind::Packed(p) => Some(p),
        _ => None,
    };
    let comps = pk.map_or(cmpts, Packed::comps);
    // Swapped shorts, ints and floats add the first and last columns' terms one at a time.
    let split = swap && matches!(kind, Kind::I16 | Kind::I32 | Kind::F32);
    // The element values of the pixel at `o` (packed: its fields).
    let px = |o: i64| -> [f32; 4] {
        match pk {
            Some(p) => p.extract(src, o),
            None => {
                let mut v = [0.0f32; 4];
                for (k, x) in v.iter_mut().enumerate().take(cmpts) {
                    *x = kind.value(src, o + k as i64 * es);
                }
                v
            }
        }
    };
    let convy = hin as f32 / hout as f32;
    let convx = win as f32 / wout as f32;
    let convy_int = (convy as f64).floor() as i64;
    let convy_float = convy - convy_int as f32;
    let convx_int = (convx as f64).floor() as i64;
    let convx_float = convx - convx_int as f32;
    let area = convx * convy;
    let (mut lowy_int, mut lowy_float, mut highy_int, mut highy_float) = (0i64, 0.0f32, convy_int, convy_float);
    for i in 0..hout {
        if pk.is_none() && highy_int >= hin {
            highy_int = hin - 1;
        }
        let (mut lowx_int, mut lowx_float, mut highx_int, mut highx_float) = (0i64, 0.0f32, convx_int, convx_float);
        for j in 0..wout {
            let mut totals = [0.0f32; 4];
            let mut add = |v: [f32; 4], w: f32| {
                for k in 0..comps {
                    totals[k] += v[k] * w;
                }
            };
            let xindex = off + lowx_int * gs;
            if highy_int > lowy_int && highx_int > lowx_int {
                let y_percent = 1.0 - lowy_float;
                let mut temp = xindex + lowy_int * ysize;
                add(px(temp), y_percent * (1.0 - lowx_float));
                let mut left = temp;
                for _ in lowx_int + 1..highx_int {
                    temp += gs;
                    add(px(temp), y_percent);
                }
                temp += gs;
                let mut right = temp;
                add(px(temp), y_percent * highx_float);
                let y_percent = highy_float;
                let mut temp = xindex + highy_int * ysize;
                add(px(temp), y_percent * (1.0 - lowx_float));
                for _ in lowx_int + 1..highx_int {
                    temp += gs;
                    add(px(temp), y_percent);
                }
                temp += gs;
                add(px(temp), y_percent * highx_float);
                for _ in lowy_int + 1..highy_int {
                    left += ysize;
                    right += ysize;
                    match pk {
                        Some(p) => {
                            let (l, r) = (p.extract(src, left), p.extract(src, right));
                            for k in 0..comps {
                                totals[k] += l[k] * (1.0 - lowx_float) + r[k] * highx_float;
                            }
                        }
                        None => {
                            // GLU's column pointers move on by an element per component and are not reset.
                            for t in totals.iter_mut().take(cmpts) {
                                let (l, r) = (kind.value(src, left), kind.value(src, right));
                                if split {
                                    *t += l * (1.0 - lowx_float);
                                    *t += r * highx_float;
                                } else {
                                    *t += l * (1.0 - lowx_float) + r * highx_float;
                                }
                                left += es;
                                right += es;
                            }
                        }
                    }
                }
            } else if highy_int > lowy_int {
                let x_percent = highx_float - lowx_float;
                let mut temp = xindex + lowy_int * ysize;
                add(px(temp), (1.0 - lowy_float) * x_percent);
                for _ in lowy_int + 1..highy_int {
                    temp += ysize;
                    add(px(temp), x_percent);
                }
                temp += ysize;
                add(px(temp), x_percent * highy_float);
            } else if highx_int > lowx_int {
                let y_percent = highy_float - lowy_float;
                let mut temp = xindex + lowy_int * ysize;
                add(px(temp), (1.0 - lowx_float) * y_percent);
                for _ in lowx_int + 1..highx_int {
                    temp += gs;
                    add(px(temp), y_percent);
                }
                temp += gs;
                add(px(temp), y_percent * highx_float);
            } else {
                let temp = xindex + lowy_int * ysize;
                add(px(temp), (highy_float - lowy_float) * (highx_float - lowx_float));
            }
            let mut temp0 = xindex + gs + (lowy_int + 1) * ysize;
            for _ in lowy_int + 1..highy_int {
                let mut temp = temp0;
                for _ in lowx_int + 1..highx_int {
                    let v = px(temp);
                    for k in 0..comps {
                        totals[k] += v[k];
                    }
                    temp += gs;
                }
                temp0 += ysize;
            }
            let outindex = j + i * wout;
            match pk {
                Some(p) => {
                    let mut s = [0.0f32; 4];
                    for k in 0..comps {
                        s[k] = totals[k] / area;
                    }
                    write_le(dst, outindex * p.size as i64, p.size, p.shove(&s));
                }
                None => {
                    for (k, t) in totals.iter().enumerate().take(cmpts) {
                        kind.store_scaled(dst, (outindex * cmpts as i64 + k as i64) * es, t / area);
                    }
                }
            }
            lowx_int = highx_int;
            lowx_float = highx_float;
            highx_int += convx_int;
            highx_float += convx_float;
            if highx_float > 1.0 {
                highx_float -= 1.0;
                highx_int += 1;
            }
        }
        lowy_int = highy_int;
        lowy_float = highy_float;
        highy_int += convy_int;
        highy_float += convy_float;
        if highy_float > 1.0 {
            highy_float -= 1.0;
            highy_int += 1;
        }
    }
}

/// GLU's `gluBuild2DMipmapLevelsCore`.
#[allow(clippy::too_many_arguments)]
fn build_2d_core(
    gl: &mut impl TexCalls,
    target: u32,
    internal_format: i32,
    width: i32,
    height: i32,
    width_pow2: i32,
    height_pow2: i32,
    format: u32,
    ty: u32,
    user: i32,
    base: i32,
    max: i32,
    data: &[u8],
) -> Result<(), GluError> {
    if ty == GL_BITMAP {
        return bitmap_build_2d(gl, target, internal_format, width, height, format, ty, data);
    }
    let kind = Kind::of(ty).ok_or(GluError::InvalidEnum)?;
    let (mut newwidth, mut newheight) = (width_pow2 as i64, height_pow2 as i64);
    let levels = compute_log(newwidth).max(compute_log(newheight)) + user;
    let saved = retrieve(gl);
    let st = sane(Store3 { ps: saved.unpack, ..Store3::default() });
    if !extent_ok(&st, width, height, 1, format, ty) {
        return Err(GluError::OutOfMemory);
    }
    let ps = st.ps;
    let cmpts = elements_per_group(format, ty);
    let gpl = if ps.row_length > 0 { ps.row_length as i64 } else { width as i64 };
    let es = element_size(ty) as i64;
    let gs = es * cmpts as i64;
    let mut swap = ps.swap_bytes && es != 1;
    let align = ps.alignment.max(1) as i64;
    let mut rowsize = gpl * gs;
    if rowsize % align != 0 {
        rowsize += align - rowsize % align;
    }
    let user_off = ps.skip_rows as i64 * rowsize + ps.skip_pixels as i64 * gs;
    gl.pixel_store(GL_UNPACK_SKIP_ROWS, 0);
    gl.pixel_store(GL_UNPACK_SKIP_PIXELS, 0);
    gl.pixel_store(GL_UNPACK_ROW_LENGTH, 0);
    let (w, h) = (width as i64, height as i64);
    let oom = |gl: &mut _| {
        restore(gl, &saved);
        Err(GluError::OutOfMemory)
    };
    let mut level = user;
    let (mut src, mut dst): (Vec<u8>, Option<Vec<u8>>);
    if w == newwidth && h == newheight {
        if base <= level && level <= max {
            gl.pixel_store(GL_UNPACK_ROW_LENGTH, saved.unpack.row_length);
            let from = usize::try_from(user_off).unwrap_or(usize::MAX).min(data.len());
            gl.tex_image_2d(target, level, internal_format, width, height, 0, format, ty, Some(&data[from..]));
        }
        gl.pixel_store(GL_UNPACK_ROW_LENGTH, 0);
        if levels == 0 {
            restore(gl, &saved);
            return Ok(());
        }
        let Ok(mut d) = alloc(image_size((newwidth / 2).max(1), (newheight / 2).max(1), format, ty)) else {
            return oom(gl);
        };
        halve(kind, cmpts, w, h, data, user_off, &mut d, es, rowsize, gs, swap);
        newwidth = (w / 2).max(1);
        newheight = (h / 2).max(1);
        swap = false;
        rowsize = newwidth * gs;
        src = d;
        let Ok(d) = alloc(image_size(newwidth, newheight, format, ty)) else {
            return oom(gl);
        };
        dst = Some(d);
        level = user + 1;
    } else {
        let Ok(mut d) = alloc(image_size(newwidth, newheight, format, ty)) else {
            return oom(gl);
        };
        scale_typed(kind, cmpts, w, h, data, user_off, newwidth, newheight, &mut d, es, rowsize, gs, swap);
        swap = false;
        rowsize = newwidth * gs;
        src = d;
        dst = None;
        if levels != 0 {
            let Ok(d) = alloc(image_size((newwidth / 2).max(1), (newheight / 2).max(1), format, ty)) else {
                return oom(gl);
            };
            dst = Some(d);
        }
    }
    gl.pixel_store(GL_UNPACK_SWAP_BYTES, 0);
    if base <= level && level <= max {
        gl.tex_image_2d(target, level, internal_format, newwidth as i32, newheight as i32, 0, format, ty, Some(&src));
    }
    level += 1;
    while level <= levels {
        let mut d = dst.take().unwrap_or_default();
        halve(kind, cmpts, newwidth, newheight, &src, 0, &mut d, es, rowsize, gs, swap);
        dst = Some(std::mem::replace(&mut src, d));
        if newwidth > 1 {
            newwidth /= 2;
            rowsize /= 2;
        }
        if newheight > 1 {
            newheight /= 2;
        }
        let pad = rowsize % align;
        if base <= level && level <= max {
            if pad == 0 {
                gl.tex_image_2d(
                    target,
                    level,
                    internal_format,
                    newwidth as i32,
                    newheight as i32,
                    0,
                    format,
                    ty,
                    Some(&src),
                );
            } else {
                let row_len = rowsize + align - pad;
                let Some(n) = usize::try_from(row_len * newheight).ok().filter(|&n| n as u64 <= MAX_BYTES) else {
                    return oom(gl);
                };
                let mut padded = vec![0u8; n];
                for r in 0..newheight.max(0) as usize {
                    let (s, d) = (r * rowsize as usize, r * row_len as usize);
                    let take = (rowsize as usize).min(src.len().saturating_sub(s));
                    padded[d..d + take].copy_from_slice(&src[s..s + take]);
                }
                gl.tex_image_2d(
                    target,
                    level,
                    internal_format,
                    newwidth as i32,
                    newheight as i32,
                    0,
                    format,
                    ty,
                    Some(&padded),
                );
            }
        }
        level += 1;
    }
    restore(gl, &saved);
    Ok(())
}

/// gluBuild2DMipmapLevels: levels `user`..=`user + log2(max(width, height))`, loaded for `base..=max`, halving
/// the image as it is (GLU does not scale it; a non-power-of-two side loses its last pixel at each halving).
///
/// # Errors
/// GLU_INVALID_ENUM / GLU_INVALID_OPERATION for the format and type, GLU_INVALID_VALUE for a size below 1 or
/// illegal levels, GLU_OUT_OF_MEMORY for an image over `i32::MAX` bytes.
#[allow(clippy::too_many_arguments)]
pub fn build_2d_mipmap_levels(
    gl: &mut impl TexCalls,
    target: u32,
    internal_format: i32,
    width: i32,
    height: i32,
    format: u32,
    ty: u32,
    user: i32,
    base: i32,
    max: i32,
    data: &[u8],
) -> Result<(), GluError> {
    check_mipmap_args(format, ty)?;
    if width < 1 || height < 1 {
        return Err(GluError::InvalidValue);
    }
    let levels = compute_log(width as i64).max(compute_log(height as i64)).saturating_add(user);
    if !legal_levels(user, base, max, levels) {
        return Err(GluError::InvalidValue);
    }
    if image_size(width as i64, height as i64, format, ty).is_none() {
        return Err(GluError::OutOfMemory);
    }
    build_2d_core(gl, target, internal_format, width, height, width, height, format, ty, user, base, max, data)
}

/// gluBuild2DMipmaps: the image scaled to the nearest power-of-two size that fits, and all its levels.
///
/// # Errors
/// As [`build_2d_mipmap_levels`], without the levels' check.
#[allow(clippy::too_many_arguments)]
pub fn build_2d_mipmaps(
    gl: &mut impl TexCalls,
    target: u32,
    internal_format: i32,
    width: i32,
    height: i32,
    format: u32,
    ty: u32,
    data: &[u8],
) -> Result<(), GluError> {
    check_mipmap_args(format, ty)?;
    if width < 1 || height < 1 {
        return Err(GluError::InvalidValue);
    }
    let (w, h) = closest_fit(gl, target, width, height, internal_format, format, ty);
    let levels = compute_log(w as i64).max(compute_log(h as i64));
    if image_size(w as i64, h as i64, format, ty).is_none() {
        return Err(GluError::OutOfMemory);
    }
    build_2d_core(gl, target, internal_format, width, height, w, h, format, ty, 0, 0, levels, data)
}

// ---------------------------------------------------------------------------------------------------------------
// The 3D builders.

/// GLU's `retrieveStoreModes3D`: the eight unpack and eight pack values.
fn retrieve_3d(gl: &mut impl TexCalls) -> (Store3, Store3) {
    let mut read = |names: [u32; 8]| {
        let v = names.map(|n| gl.get_integer(n));
        Store3 {
            ps: PixelStore {
                alignment: v[0],
                row_length: v[1],
                skip_rows: v[2],
                skip_pixels: v[3],
                lsb_first: v[4] != 0,
                swap_bytes: v[5] != 0,
                ..PixelStore::default()
            },
            skip_images: v[6],
            image_height: v[7],
        }
    };
    let unpack = read([
        GL_UNPACK_ALIGNMENT,
        GL_UNPACK_ROW_LENGTH,
        GL_UNPACK_SKIP_ROWS,
        GL_UNPACK_SKIP_PIXELS,
        GL_UNPACK_LSB_FIRST,
        GL_UNPACK_SWAP_BYTES,
        GL_UNPACK_SKIP_IMAGES,
        GL_UNPACK_IMAGE_HEIGHT,
    ]);
    let pack = read([
        GL_PACK_ALIGNMENT,
        GL_PACK_ROW_LENGTH,
        GL_PACK_SKIP_ROWS,
        GL_PACK_SKIP_PIXELS,
        GL_PACK_LSB_FIRST,
        GL_PACK_SWAP_BYTES,
        GL_PACK_SKIP_IMAGES,
        GL_PACK_IMAGE_HEIGHT,
    ]);
    (unpack, pack)
}

/// Puts back the seven unpack values the 3D builders change.
fn restore_3d(gl: &mut impl TexCalls, s: &Store3) {
    restore(gl, &Saved { unpack: s.ps });
    gl.pixel_store(GL_UNPACK_SKIP_IMAGES, s.skip_images);
    gl.pixel_store(GL_UNPACK_IMAGE_HEIGHT, s.image_height);
}

/// GLU's `imageSize3D`.
fn image_size_3d(w: i64, h: i64, d: i64, format: u32, ty: u32) -> Option<usize> {
    let n = image_size(w, h, format, ty)? as u64;
    let n = n.checked_mul(d.max(0) as u64)?;
    (n <= MAX_BYTES).then_some(n as usize)
}

/// GLU's `scaleInternal3D` on 16-bit images (no halving shortcut).
#[allow(clippy::too_many_arguments)]
fn scale_internal_3d(
    comps: usize,
    win: usize,
    hin: usize,
    din: usize,
    src: &[u16],
    wout: usize,
    hout: usize,
    dout: usize,
    dst: &mut [u16],
) {
    let get = |i: i64| usize::try_from(i).ok().and_then(|i| src.get(i)).copied().unwrap_or(0);
    let conv = |a: usize, b: usize| a as f32 / b as f32;
    let (convz, convy, convx) = (conv(din, dout), conv(hin, hout), conv(win, wout));
    let range = |c: f32, n: usize, nin: usize, nout: usize| {
        let v = (c as f64 * (n as f64 + 0.5)) as f32;
        if nin > nout { (v - c / 2.0, v + c / 2.0) } else { ((v as f64 - 0.5) as f32, (v as f64 + 0.5) as f32) }
    };
    let percent = |lo: f32, hi: f32, i: i64| if hi < (i + 1) as f32 { hi - lo } else { (i + 1) as f32 - lo };
    let (wi, hi, di) = (win as i64, hin as i64, din as i64);
    for d in 0..dout {
        let (lowz, highz) = range(convz, d, din, dout);
        for i in 0..hout {
            let (lowy, highy) = range(convy, i, hin, hout);
            for j in 0..wout {
                let (lowx, highx) = range(convx, j, win, wout);
                let mut totals = [0.0f32; 4];
                let mut volume = 0.0f32;
                let mut z = lowz;
                let mut zint = (z as f64).floor() as i64;
                while z < highz {
                    let zindex = (zint + di) % di;
                    let zpercent = percent(z, highz, zint);
                    let mut y = lowy;
                    let mut yint = (y as f64).floor() as i64;
                    while y < highy {
                        let yindex = (yint + hi) % hi;
                        let ypercent = percent(y, highy, yint);
                        let mut x = lowx;
                        let mut xint = (x as f64).floor() as i64;
                        while x < highx {
                            let xindex = (xint + wi) % wi;
                            let p = percent(x, highx, xint) * ypercent * zpercent;
                            volume += p;
                            let temp = (xindex + yindex * wi + zindex * wi * hi) * comps as i64;
                            for (k, t) in totals.iter_mut().enumerate().take(comps) {
                                *t += get(temp + k as i64) as f32 * p;
                            }
                            xint += 1;
                            x = xint as f32;
                        }
                        yint += 1;
                        y = yint as f32;
                    }
                    zint += 1;
                    z = zint as f32;
                }
                let temp = (j + i * wout + d * wout * hout) * comps;
                for (k, t) in totals.iter().enumerate().take(comps) {
                    if let Some(o) = dst.get_mut(temp + k) {
                        *o = c_u16((*t as f64 + 0.5) / volume as f64);
                    }
                }
            }
        }
    }
}

/// GLU's internal `gluScaleImage3D` (from one type to the same), with the pixel stores it reads from GL.
#[allow(clippy::too_many_arguments)]
fn scale_image_3d(
    unpack: &Store3,
    pack: &Store3,
    format: u32,
    (w, h, d): (usize, usize, usize),
    ty: u32,
    src: &[u8],
    (wo, ho, dout): (usize, usize, usize),
    dst: &mut [u8],
) {
    let (Some(before), Some(after)) = (
        image_size_3d(w as i64, h as i64, d as i64, format, GL_UNSIGNED_SHORT),
        image_size_3d(wo as i64, ho as i64, dout as i64, format, GL_UNSIGNED_SHORT),
    ) else {
        return;
    };
    let mut img = fill_image_3d(unpack, w, h, d, format, ty, src);
    img.resize(before / 2, 0);
    let mut out = vec![0u16; after / 2];
    scale_internal_3d(elements_per_group(format, 0), w, h, d, &img, wo, ho, dout, &mut out);
    empty_image_3d(pack, wo, ho, dout, format, ty, &out, dst);
}

/// GLU's `extract*` / `shove*` of the 3D halvers: an element as f64, and back with C's conversion.
fn extract_f64(kind: Kind, m: &[u8], off: i64, swap: bool) -> f64 {
    let b = kind.bits(m, off);
    match kind {
        Kind::U8 | Kind::U16 | Kind::U32 => b as f64,
        Kind::I8 => b as u8 as i8 as f64,
        Kind::I16 => b as u16 as i16 as f64,
        Kind::I32 => b as i32 as f64,
        // With swap bytes GLU converts the element's bits, as an integer, to float.
        Kind::F32 => (if swap { b as f32 } else { f32::from_bits(b) }) as f64,
        Kind::Packed(_) => 0.0,
    }
}

fn shove_f64(kind: Kind, m: &mut [u8], index: i64, v: f64) {
    let bits = match kind {
        Kind::U8 | Kind::I8 => c_i32(v) as u8 as u32,
        Kind::U16 | Kind::I16 => c_i32(v) as u16 as u32,
        Kind::U32 => c_u32(v),
        Kind::I32 => c_i32(v) as u32,
        Kind::F32 => (v as f32).to_bits(),
        Kind::Packed(_) => return,
    };
    write_le(m, index * kind.size() as i64, kind.size(), bits);
}

/// GLU's `halveImage3D` / `halveImageSlice` (depth > 1) and `halveImagePackedPixel3D` / `…Slice`; a depth of 1
/// goes to the 2D halvers.
#[allow(clippy::too_many_arguments)]
fn halve_3d(
    kind: Kind,
    cmpts: usize,
    (w, h, d): (i64, i64, i64),
    src: &[u8],
    off: i64,
    dst: &mut [u8],
    (es, gs, row, image): (i64, i64, i64, i64),
    swap: bool,
) {
    if d == 1 {
        halve(kind, cmpts, w, h, src, off, dst, es, row, gs, swap);
        return;
    }
    let mut t = off;
    let mut out = 0i64;
    if let Kind::Packed(p) = kind {
        let ps = gs;
        let mut put = |out: &mut i64, e: &[[f32; 4]]| {
            let mut totals = [0.0f32; 4];
            for (cc, tot) in totals.iter_mut().enumerate().take(p.comps()) {
                let mut s = 0.0f32;
                for e in e {
                    s += e[cc];
                }
                *tot = s / e.len() as f32;
            }
            write_le(dst, *out * p.size as i64, p.size, p.shove(&totals));
            *out += 1;
        };
        let x = |o: i64| p.extract(src, o);
        if w == 1 && h == 1 {
            for _ in 0..d / 2 {
                put(&mut out, &[x(t), x(t + image)]);
                t += 2 * image;
            }
        } else if h == 1 {
            for _ in 0..d / 2 {
                for _ in 0..w / 2 {
                    put(&mut out, &[x(t), x(t + ps), x(t + image), x(t + image + ps)]);
                    t += 2 * image;
                }
            }
        } else if w == 1 {
            for _ in 0..d / 2 {
                for _ in 0..h / 2 {
                    put(&mut out, &[x(t), x(t + row), x(t + image), x(t + image + row)]);
                    t += 2 * image;
                }
            }
        } else {
            let pad = row - w * ps;
            for _ in 0..d / 2 {
                for _ in 0..h / 2 {
                    for _ in 0..w / 2 {
                        let e = [
                            x(t),
                            x(t + ps),
                            x(t + row),
                            x(t + row + ps),
                            x(t + image),
                            x(t + ps + image),
                            x(t + row + image),
                            x(t + row + ps + image),
                        ];
                        put(&mut out, &e);
                        t += 2 * ps;
                    }
                    t += pad + row;
                }
                t += image;
            }
        }
        return;
    }
    let x = |o: i64| extract_f64(kind, src, o, swap);
    let mut put = |out: &mut i64, e: &[f64]| {
        let mut s = 0.0f64;
        for v in e {
            s += v;
        }
        shove_f64(kind, dst, *out, s / e.len() as f64);
        *out += 1;
    };
    let row_pad = row - w * gs;
    let image_pad = image - w * h * gs;
    let cmpts = cmpts as i64;
    if w == 1 && h == 1 {
        for _ in 0..d / 2 {
            for _ in 0..cmpts {
                put(&mut out, &[x(t), x(t + image)]);
                t += es;
            }
            t += row;
        }
    } else if h == 1 {
        for _ in 0..d / 2 {
            for _ in 0..w / 2 {
                for _ in 0..cmpts {
                    put(&mut out, &[x(t), x(t + gs), x(t + image), x(t + image + gs)]);
                    t += es;
                }
                t += gs;
            }
            t += row_pad + row;
        }
    } else if w == 1 {
        for _ in 0..d / 2 {
            for _ in 0..h / 2 {
                for _ in 0..cmpts {
                    put(&mut out, &[x(t), x(t + row), x(t + image), x(t + image + row)]);
                    t += es;
                }
                t += row_pad + row;
            }
            t += image_pad + image;
        }
    } else {
        for _ in 0..d / 2 {
            for _ in 0..h / 2 {
                for _ in 0..w / 2 {
                    for _ in 0..cmpts {
                        let e = [
                            x(t),
                            x(t + gs),
                            x(t + row),
                            x(t + row + gs),
                            x(t + image),
                            x(t + gs + image),
                            x(t + row + image),
                            x(t + row + gs + image),
                        ];
                        put(&mut out, &e);
                        t += es;
                    }
                    t += gs;
                }
                t += row_pad + row;
            }
            t += image_pad + image;
        }
    }
}

/// GLU's `closestFit3D` (always through the proxy texture).
fn closest_fit_3d(
    gl: &mut impl TexCalls,
    size: (i32, i32, i32),
    internal_format: i32,
    format: u32,
    ty: u32,
) -> (i32, i32, i32) {
    let np = |v: i32| nearest_power(v as i64) as i32;
    let (mut w, mut h, mut d) = (np(size.0), np(size.1), np(size.2));
    loop {
        let half = |v: i32| if v > 1 { v >> 1 } else { v };
        let (w1, h1, d1) = (half(w), half(h), half(d));
        gl.tex_image_3d(GL_PROXY_TEXTURE_3D, 1, internal_format, w1, h1, d1, 0, format, ty, None);
        if gl.get_tex_level_parameter(GL_PROXY_TEXTURE_3D, 1, GL_TEXTURE_WIDTH) != 0 {
            return (w, h, d);
        }
        if w == 1 && h == 1 && d == 1 {
            return (1, 1, 1);
        }
        (w, h, d) = (w1, h1, d1);
    }
}

/// GLU's `gluBuild3DMipmapLevelsCore`.
#[allow(clippy::too_many_arguments)]
fn build_3d_core(
    gl: &mut impl TexCalls,
    target: u32,
    internal_format: i32,
    (width, height, depth): (i32, i32, i32),
    pow2: (i32, i32, i32),
    format: u32,
    ty: u32,
    (user, base, max): (i32, i32, i32),
    data: &[u8],
) -> Result<(), GluError> {
    let kind = Kind::of(ty).ok_or(GluError::InvalidEnum)?;
    let (mut nw, mut nh, mut nd) = (pow2.0 as i64, pow2.1 as i64, pow2.2 as i64);
    let levels = compute_log(nw).max(compute_log(nh)).max(compute_log(nd)) + user;
    let (unpack, _) = retrieve_3d(gl);
    let st = sane(unpack);
    if !extent_ok(&st, width, height, depth, format, ty) {
        return Err(GluError::OutOfMemory);
    }
    let ps = st.ps;
    let cmpts = elements_per_group(format, ty);
    let gpl = if ps.row_length > 0 { ps.row_length as i64 } else { width as i64 };
    let es = element_size(ty) as i64;
    let gs = es * cmpts as i64;
    let mut swap = ps.swap_bytes && es != 1;
    let rows_per_image = if st.image_height > 0 { st.image_height as i64 } else { height as i64 };
    let align = ps.alignment.max(1) as i64;
    let mut row = gpl * gs;
    if row % align != 0 {
        row += align - row % align;
    }
    let mut image = rows_per_image * row;
    let user_off = ps.skip_rows as i64 * row + ps.skip_pixels as i64 * gs + st.skip_images as i64 * image;
    for p in [
        GL_UNPACK_SKIP_ROWS,
        GL_UNPACK_SKIP_PIXELS,
        GL_UNPACK_ROW_LENGTH,
        GL_UNPACK_SKIP_IMAGES,
        GL_UNPACK_IMAGE_HEIGHT,
    ] {
        gl.pixel_store(p, 0);
    }
    let (w, h, d) = (width as i64, height as i64, depth as i64);
    let oom = |gl: &mut _| {
        restore_3d(gl, &unpack);
        Err(GluError::OutOfMemory)
    };
    let next = |v: i64| (v / 2).max(1);
    let mut level = user;
    let (mut src, mut dst): (Vec<u8>, Option<Vec<u8>>);
    if w == nw && h == nh && d == nd {
        if base <= level && level <= max {
            let from = usize::try_from(user_off).unwrap_or(usize::MAX).min(data.len());
            gl.tex_image_3d(target, level, internal_format, width, height, depth, 0, format, ty, Some(&data[from..]));
        }
        if levels == 0 {
            restore_3d(gl, &unpack);
            return Ok(());
        }
        let Ok(mut dd) = alloc(image_size_3d(next(nw), next(nh), next(nd), format, ty)) else {
            return oom(gl);
        };
        halve_3d(kind, cmpts, (w, h, d), data, user_off, &mut dd, (es, gs, row, image), swap);
        (nw, nh, nd) = (next(w), next(h), next(d));
        swap = false;
        row = nw * gs;
        image = row * nh;
        src = dd;
        let Ok(dd) = alloc(image_size_3d(nw, nh, nd, format, ty)) else {
            return oom(gl);
        };
        dst = Some(dd);
        level = user + 1;
    } else {
        let Ok(mut dd) = alloc(image_size_3d(nw, nh, nd, format, ty)) else {
            return oom(gl);
        };
        // GLU's gluScaleImage3D reads the pixel store again: the unpack values it has just set, and the pack ones.
        let (un2, pack2) = retrieve_3d(gl);
        let (un2, pack2) = (sane(un2), sane(pack2));
        let nsize = (nw as i32, nh as i32, nd as i32);
        if !extent_ok(&un2, width, height, depth, format, ty)
            || !extent_ok(&pack2, nsize.0, nsize.1, nsize.2, format, ty)
        {
            return oom(gl);
        }
        let from = usize::try_from(user_off).unwrap_or(usize::MAX).min(data.len());
        let sizes = ((w as usize, h as usize, d as usize), (nw as usize, nh as usize, nd as usize));
        scale_image_3d(&un2, &pack2, format, sizes.0, ty, &data[from..], sizes.1, &mut dd);
        swap = false;
        row = nw * gs;
        image = row * nh;
        src = dd;
        dst = None;
        if levels != 0 {
            let Ok(dd) = alloc(image_size_3d(next(nw), next(nh), next(nd), format, ty)) else {
                return oom(gl);
            };
            dst = Some(dd);
        }
    }
    gl.pixel_store(GL_UNPACK_SWAP_BYTES, 0);
    let (iw, ih, id) = (nw as i32, nh as i32, nd as i32);
    if base <= level && level <= max {
        gl.tex_image_3d(target, level, internal_format, iw, ih, id, 0, format, ty, Some(&src));
    }
    level += 1;
    while level <= levels {
        let mut dd = dst.take().unwrap_or_default();
        halve_3d(kind, cmpts, (nw, nh, nd), &src, 0, &mut dd, (es, gs, row, image), swap);
        dst = Some(std::mem::replace(&mut src, dd));
        if nw > 1 {
            nw /= 2;
            row /= 2;
        }
        if nh > 1 {
            nh /= 2;
            image = row * nh;
        }
        if nd > 1 {
            nd /= 2;
        }
        if base <= level && level <= max {
            gl.tex_image_3d(target, level, internal_format, nw as i32, nh as i32, nd as i32, 0, format, ty, Some(&src));
        }
        level += 1;
    }
    restore_3d(gl, &unpack);
    Ok(())
}

/// gluBuild3DMipmapLevels: levels `user`..=`user + log2(max side)` of the image as it is, loaded for
/// `base..=max`.
///
/// # Errors
/// GLU_INVALID_ENUM / GLU_INVALID_OPERATION for the format and type, GLU_INVALID_VALUE for a size below 1,
/// GLU_INVALID_ENUM for GL_BITMAP, GLU_INVALID_VALUE for illegal levels, GLU_OUT_OF_MEMORY for an image over
/// `i32::MAX` bytes.
#[allow(clippy::too_many_arguments)]
pub fn build_3d_mipmap_levels(
    gl: &mut impl TexCalls,
    target: u32,
    internal_format: i32,
    width: i32,
    height: i32,
    depth: i32,
    format: u32,
    ty: u32,
    user: i32,
    base: i32,
    max: i32,
    data: &[u8],
) -> Result<(), GluError> {
    check_mipmap_args(format, ty)?;
    if width < 1 || height < 1 || depth < 1 {
        return Err(GluError::InvalidValue);
    }
    if ty == GL_BITMAP {
        return Err(GluError::InvalidEnum);
    }
    let levels =
        compute_log(width as i64).max(compute_log(height as i64)).max(compute_log(depth as i64)).saturating_add(user);
    if !legal_levels(user, base, max, levels) {
        return Err(GluError::InvalidValue);
    }
    if image_size_3d(width as i64, height as i64, depth as i64, format, ty).is_none() {
        return Err(GluError::OutOfMemory);
    }
    let size = (width, height, depth);
    build_3d_core(gl, target, internal_format, size, size, format, ty, (user, base, max), data)
}

/// gluBuild3DMipmaps: the image scaled to the nearest power-of-two size the proxy texture accepts, and all its
/// levels.
///
/// # Errors
/// As [`build_3d_mipmap_levels`], without the levels' check.
#[allow(clippy::too_many_arguments)]
pub fn build_3d_mipmaps(
    gl: &mut impl TexCalls,
    target: u32,
    internal_format: i32,
    width: i32,
    height: i32,
    depth: i32,
    format: u32,
    ty: u32,
    data: &[u8],
) -> Result<(), GluError> {
    check_mipmap_args(format, ty)?;
    if width < 1 || height < 1 || depth < 1 {
        return Err(GluError::InvalidValue);
    }
    if ty == GL_BITMAP {
        return Err(GluError::InvalidEnum);
    }
    let p = closest_fit_3d(gl, (width, height, depth), internal_format, format, ty);
    let levels = compute_log(p.0 as i64).max(compute_log(p.1 as i64)).max(compute_log(p.2 as i64));
    if image_size_3d(p.0 as i64, p.1 as i64, p.2 as i64, format, ty).is_none() {
        return Err(GluError::OutOfMemory);
    }
    build_3d_core(gl, target, internal_format, (width, height, depth), p, format, ty, (0, 0, levels), data)
}

/// The bytes gluBuild3DMipmaps* read from the client image of `width` × `height` × `depth` pixels under `unpack`
/// with GL_UNPACK_IMAGE_HEIGHT `image_height` and GL_UNPACK_SKIP_IMAGES `skip_images`; None when a size is not
/// positive or the size overflows.
///
/// ```
/// use softgl::enums::*;
/// use softgl::glu::mipmap::image_bytes_3d;
/// use softgl::state::PixelStore;
/// let ps = PixelStore::default();
/// assert_eq!(image_bytes_3d(2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, &ps, 0, 0), Some(32));
/// ```
#[allow(clippy::too_many_arguments)]
pub fn image_bytes_3d(
    width: i32,
    height: i32,
    depth: i32,
    format: u32,
    ty: u32,
    unpack: &PixelStore,
    image_height: i32,
    skip_images: i32,
) -> Option<usize> {
    if depth <= 0 || ty == GL_BITMAP {
        return None;
    }
    let rows = if image_height > 0 { image_height } else { height };
    let slice = image_bytes(width, height, format, ty, unpack)? as u64;
    let gpl = if unpack.row_length > 0 { unpack.row_length as u64 } else { width as u64 };
    let gs = (element_size(ty) * elements_per_group(format, ty)) as u64;
    let align = unpack.alignment.max(1) as u64;
    let row = gpl.checked_mul(gs)?.div_ceil(align) * align;
    let image = row.checked_mul(rows.max(0) as u64)?;
    let n = image.checked_mul(skip_images.max(0) as u64 + depth as u64 - 1)?.checked_add(slice)?;
    (n <= i32::MAX as u64).then_some(n as usize)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A GL answering every query with one value and counting the images it is handed.
    struct Odd(i32, usize);
    impl TexCalls for Odd {
        fn get_integer(&mut self, _: u32) -> i32 {
            self.0
        }
        fn get_string(&mut self, _: u32) -> Option<Vec<u8>> {
            Some(b"2.1".to_vec())
        }
        fn pixel_store(&mut self, _: u32, _: i32) {}
        fn tex_image_1d(&mut self, _: u32, _: i32, _: i32, _: i32, _: i32, _: u32, _: u32, p: Option<&[u8]>) {
            self.1 += p.is_some() as usize;
        }
        fn tex_image_2d(&mut self, _: u32, _: i32, _: i32, _: i32, _: i32, _: i32, _: u32, _: u32, p: Option<&[u8]>) {
            self.1 += p.is_some() as usize;
        }
        fn tex_image_3d(
            &mut self,
            _: u32,
            _: i32,
            _: i32,
            _: i32,
            _: i32,
            _: i32,
            _: i32,
            _: u32,
            _: u32,
            p: Option<&[u8]>,
        ) {
            self.1 += p.is_some() as usize;
        }
        fn get_tex_level_parameter(&mut self, _: u32, _: i32, _: u32) -> i32 {
            self.0
        }
    }

    #[test]
    fn no_input_panics() {
        let data = [0x5au8; 64];
        let m = i32::MAX;
        for answer in [0, -7, 1, 4, m] {
            for (w, h, d) in [(m, m, m), (m, 1, 1), (1, m, 2), (3, 5, 7), (1, 1, 1), (-1, 2, 2), (1 << 20, 1 << 20, 1)]
            {
                for (format, ty) in [(GL_RGBA, GL_FLOAT), (GL_RGB, GL_UNSIGNED_SHORT_5_6_5), (GL_LUMINANCE, GL_BITMAP)]
                {
                    let mut gl = Odd(answer, 0);
                    let _ = build_1d_mipmaps(&mut gl, GL_TEXTURE_1D, 4, w, format, ty, &data);
                    let _ = build_2d_mipmaps(&mut gl, GL_TEXTURE_2D, 4, w, h, format, ty, &data);
                    let _ = build_2d_mipmap_levels(&mut gl, GL_TEXTURE_2D, 4, w, h, format, ty, 0, 0, 2, &data);
                    let _ = build_3d_mipmaps(&mut gl, GL_TEXTURE_3D, 4, w, h, d, format, ty, &data);
                    let _ = build_3d_mipmap_levels(&mut gl, GL_TEXTURE_3D, 4, w, h, d, format, ty, 1, 1, 3, &data);
                    let ps = PixelStore {
                        alignment: answer,
                        row_length: answer,
                        skip_rows: answer,
                        ..PixelStore::default()
                    };
                    let mut out = [0u8; 16];
                    let _ = scale_image(format, w, h, ty, &data, h, w, ty, &mut out, &ps, &ps);
                    let _ = image_bytes(w, h, format, ty, &ps);
                    let _ = image_bytes_3d(w, h, d, format, ty, &ps, answer, answer);
                }
            }
        }
        // Too large images are refused before any allocation.
        let mut gl = Odd(4, 0);
        let r = build_2d_mipmap_levels(&mut gl, GL_TEXTURE_2D, 4, 1 << 20, 1 << 20, GL_RGBA, GL_FLOAT, 0, 0, 20, &data);
        assert_eq!(r, Err(GluError::OutOfMemory));
        assert_eq!(gl.1, 0);
    }

    #[test]
    fn nearest_power_rounds_as_glu() {
        let cases = [(1, 1), (2, 2), (3, 4), (5, 4), (6, 8), (7, 8), (11, 8), (12, 16), (100, 128), (95, 64)];
        for (v, p) in cases {
            assert_eq!(nearest_power(v), p, "{v}");
        }
        assert_eq!(nearest_power(i32::MAX as i64), 1 << 30);
        assert_eq!(compute_log(64), 6);
        assert_eq!(compute_log(6), -1);
    }

    #[test]
    fn strtod_reads_the_version() {
        assert_eq!(strtod(b"2.1 Mesa 22.3.6"), 2.1);
        assert_eq!(strtod(b"  1.0"), 1.0);
        assert_eq!(strtod(b"abc"), 0.0);
    }

    #[test]
    fn packed_fields_round_trip() {
        for ty in [GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_INT_2_10_10_10_REV, GL_UNSIGNED_BYTE_2_3_3_REV] {
            let p = packed(ty).unwrap();
            for v in [0u32, 0x1234, 0xffff, 0x5a] {
                let v = v & ((1u64 << (8 * p.size)) - 1) as u32;
                let bytes = v.to_le_bytes();
                assert_eq!(p.shove(&p.extract(&bytes, 0)), v);
            }
        }
    }
}
