//! Texture images (GL 1.5 §3.8.1–§3.8.3, §6.1.4): the stored format Mesa 22 chooses for llvmpipe for each
//! internal format, the conversion of client pixels into it (glTexImage, glTexSubImage) and out of it
//! (glGetTexImage), the GL_UNPACK_* / GL_PACK_* addressing, and GL_GENERATE_MIPMAP's 2×2 box filter.
//!
//! Inputs: the client's bytes, format and type, and the pixel store; outputs: an image's raw stored values
//! (`Raw`, one unsigned integer per stored channel, in RGBA slots) and the `Texels` the sampler reads.
//!
//! Conversions follow Mesa's `_mesa_format_convert` channel by channel, with its choice of intermediate:
//! a direct conversion between two array formats; through 8-bit values when the destination is a packed format
//! of at most 8 bits per channel (or a client type of 8 bits) and the source is not RGBA/UNSIGNED_BYTE or
//! RGBA/FLOAT; through floats when the destination has more bits or is signed. Each conversion is Mesa's
//! (`_mesa_unorm_to_unorm`, `_mesa_float_to_unorm` with round-half-to-even, `_mesa_unorm_to_float` as a
//! multiplication by the reciprocal in f32, `_mesa_snorm_to_unorm`, ...), so that the stored values and what
//! glGetTexImage returns are Mesa's bytes.
//!
//! GL_HALF_FLOAT client data (ARB_half_float_pixel) reads and writes as the floats it holds, as Mesa's.
//!
//! Deviations: the internal formats outside GL 1.5's tables 3.16/3.17 that Mesa also accepts (GL_RED, GL_RG,
//! float, sRGB and compressed ones) are refused (GL_INVALID_VALUE).

use crate::enums::*;
use crate::error::GlError;
use crate::state::PixelStore;
use crate::state::texture::{TexFormat, Texels};

/// Raw stored values of an image, one per texel: the stored channels' unsigned integers in RGBA slots (R, G, B,
/// A; luminance, intensity and depth in slot 0), 0 where the format has no channel.
pub type Raw = Vec<[u32; 4]>;

/// The largest 2D / 1D / cube-map image (GL_MAX_TEXTURE_SIZE, GL_MAX_CUBE_MAP_TEXTURE_SIZE as llvmpipe reports).
pub const MAX_TEXTURE_SIZE: i32 = 16384;
/// The largest 3D image (GL_MAX_3D_TEXTURE_SIZE as llvmpipe reports).
pub const MAX_3D_TEXTURE_SIZE: i32 = 2048;
/// llvmpipe's largest texture (LP_MAX_TEXTURE_SIZE): the bytes of all levels of one resource.
pub const MAX_RESOURCE_BYTES: u64 = 1 << 30;

// ----- stored formats ----------------------------------------------------------------------------------------

/// Which RGBA slot each kind of channel lives in.
const R: usize = 0;
const G: usize = 1;
const B: usize = 2;
const A: usize = 3;

impl TexFormat {
    /// The stored channels: (RGBA slot, bits).
    pub fn channels(self) -> &'static [(usize, u8)] {
        use TexFormat::*;
        match self {
            Rgba8 => &[(R, 8), (G, 8), (B, 8), (A, 8)],
            Rgb8 => &[(R, 8), (G, 8), (B, 8)],
            A8 => &[(A, 8)],
            L8 | I8 => &[(R, 8)],
            La8 => &[(R, 8), (A, 8)],
            A16 => &[(A, 16)],
            L16 | I16 => &[(R, 16)],
            La16 => &[(R, 16), (A, 16)],
            L4A4 => &[(R, 4), (A, 4)],
            R3G3B2 => &[(R, 3), (G, 3), (B, 2)],
            Rgb4 => &[(R, 4), (G, 4), (B, 4)],
            Rgb5 => &[(R, 5), (G, 5), (B, 5)],
            Rgb565 => &[(R, 5), (G, 6), (B, 5)],
            Rgb10 => &[(R, 10), (G, 10), (B, 10)],
            Rgb16 => &[(R, 16), (G, 16), (B, 16)],
            Rgba4 => &[(R, 4), (G, 4), (B, 4), (A, 4)],
            Rgb5A1 => &[(R, 5), (G, 5), (B, 5), (A, 1)],
            Rgb10A2 => &[(R, 10), (G, 10), (B, 10), (A, 2)],
            Rgba16 => &[(R, 16), (G, 16), (B, 16), (A, 16)],
            Z16 => &[(R, 16)],
            Z24 => &[(R, 24)],
            Z32 => &[(R, 32)],
        }
    }

    /// Whether Mesa describes the format as packed bit fields rather than an array of 8- or 16-bit channels.
    fn packed(self) -> bool {
        use TexFormat::*;
        matches!(self, L4A4 | R3G3B2 | Rgb4 | Rgb5 | Rgb565 | Rgb10 | Rgba4 | Rgb5A1 | Rgb10A2)
    }

    /// The widest channel.
    fn max_bits(self) -> u8 {
        self.channels().iter().map(|c| c.1).max().unwrap_or(8)
    }

    /// The base internal format (GL 1.5 table 3.15) the stored format holds.
    pub fn base(self) -> u32 {
        use TexFormat::*;
        match self {
            Rgba8 | Rgba4 | Rgb5A1 | Rgb10A2 | Rgba16 => GL_RGBA,
            Rgb8 | R3G3B2 | Rgb4 | Rgb5 | Rgb565 | Rgb10 | Rgb16 => GL_RGB,
            A8 | A16 => GL_ALPHA,
            L8 | L16 => GL_LUMINANCE,
            La8 | La16 | L4A4 => GL_LUMINANCE_ALPHA,
            I8 | I16 => GL_INTENSITY,
            Z16 | Z24 | Z32 => GL_DEPTH_COMPONENT,
        }
    }

    /// Whether the format holds depth values.
    pub fn is_depth(self) -> bool {
        self.base() == GL_DEPTH_COMPONENT
    }

    /// Whether the sampler reads it as 8-bit unsigned normalized values (`Texels::Unorm8`): the colour formats
    /// whose channels all have at most 8 bits (gallium's `util_format_fits_8unorm`), the packed ones with their
    /// bits replicated into bytes as llvmpipe's 8-bit texel fetch widens them.
    pub fn is_unorm8(self) -> bool {
        !self.is_depth() && self.max_bits() <= 8
    }

    /// The bits of the stored channel in each RGBA slot after the base format's swizzle (`texels`), 8 for the
    /// constant slots (a missing alpha reads 255 / 1, the zeros 0).
    pub fn slot_bits(self) -> [u8; 4] {
        let chans = self.channels();
        let bits_of = |slot: usize| chans.iter().find(|c| c.0 == slot).map_or(8, |c| c.1);
        match self.base() {
            GL_RGBA => [bits_of(R), bits_of(G), bits_of(B), bits_of(A)],
            GL_RGB => [bits_of(R), bits_of(G), bits_of(B), 8],
            GL_ALPHA => [8, 8, 8, bits_of(A)],
            GL_LUMINANCE | GL_DEPTH_COMPONENT => [bits_of(R), bits_of(R), bits_of(R), 8],
            GL_LUMINANCE_ALPHA => [bits_of(R), bits_of(R), bits_of(R), bits_of(A)],
            _ => [bits_of(R); 4],
        }
    }

    /// GL_TEXTURE_RED_SIZE, _GREEN_, _BLUE_, _ALPHA_, _LUMINANCE_, _INTENSITY_, _DEPTH_SIZE.
    pub fn sizes(self) -> [u32; 7] {
        let mut s = [0u32; 7];
        let base = self.base();
        for &(slot, bits) in self.channels() {
            let i = match (base, slot) {
                (GL_LUMINANCE | GL_LUMINANCE_ALPHA, R) => 4,
                (GL_INTENSITY, _) => 5,
                (GL_DEPTH_COMPONENT, _) => 6,
                _ => slot,
            };
            s[i] = bits as u32;
        }
        s
    }

    /// The bytes llvmpipe keeps per texel (for the 1 GiB limit of a texture).
    pub fn bytes(self) -> u64 {
        use TexFormat::*;
        match self {
            A8 | L8 | I8 | R3G3B2 | L4A4 => 1,
            La8 | A16 | L16 | I16 | Rgb4 | Rgb5 | Rgb565 | Rgba4 | Rgb5A1 | Z16 => 2,
            Rgba8 | Rgb8 | La16 | Rgb10 | Rgb10A2 | Z24 | Z32 => 4,
            Rgb16 | Rgba16 => 8,
        }
    }
}

/// The stored format of an internal format given client data of `format` / `ty` (Mesa 22's
/// `st_ChooseTextureFormat` on llvmpipe, as its glGetTexLevelParameter sizes show: the unsized GL_ALPHA,
/// GL_LUMINANCE, GL_LUMINANCE_ALPHA and GL_RGBA take 16 bits from GL_UNSIGNED_SHORT data of the same format,
/// GL_RGB and GL_RGBA the packed format of a packed type, GL_DEPTH_COMPONENT 16 or 32 bits from unsigned short
/// or int data); None for an internal format GL 1.5 does not have (GL_INVALID_VALUE).
///
/// ```
/// # use softgl::enums::*;
/// # use softgl::{state::texture::TexFormat, teximage::choose_format_for};
/// assert_eq!(choose_format_for(GL_RGB as i32, GL_RGB, GL_UNSIGNED_SHORT_5_6_5), Some(TexFormat::Rgb565));
/// assert_eq!(choose_format_for(GL_RGBA as i32, GL_RGBA, GL_UNSIGNED_SHORT), Some(TexFormat::Rgba16));
/// assert_eq!(choose_format_for(4, GL_RGBA, GL_UNSIGNED_SHORT), Some(TexFormat::Rgba8));
/// ```
pub fn choose_format_for(internal: i32, format: u32, ty: u32) -> Option<TexFormat> {
    use TexFormat::*;
    let by_type = match (internal as u32, ty) {
        (GL_ALPHA, GL_UNSIGNED_SHORT) if format == GL_ALPHA => Some(A16),
        (GL_LUMINANCE, GL_UNSIGNED_SHORT) if format == GL_LUMINANCE => Some(L16),
        (GL_LUMINANCE_ALPHA, GL_UNSIGNED_SHORT) if format == GL_LUMINANCE_ALPHA => Some(La16),
        (GL_RGBA, GL_UNSIGNED_SHORT) if format == GL_RGBA => Some(Rgba16),
        (GL_RGB, GL_UNSIGNED_BYTE_3_3_2 | GL_UNSIGNED_BYTE_2_3_3_REV) => Some(R3G3B2),
        (GL_RGB, GL_UNSIGNED_SHORT_5_6_5 | GL_UNSIGNED_SHORT_5_6_5_REV) => Some(Rgb565),
        (GL_RGB, GL_UNSIGNED_SHORT_5_5_5_1) => Some(Rgb5),
        (GL_RGB, GL_UNSIGNED_INT_2_10_10_10_REV) => Some(Rgb10),
        (GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4 | GL_UNSIGNED_SHORT_4_4_4_4_REV) => Some(Rgba4),
        (GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1 | GL_UNSIGNED_SHORT_1_5_5_5_REV) => Some(Rgb5A1),
        (GL_RGBA, GL_UNSIGNED_INT_10_10_10_2 | GL_UNSIGNED_INT_2_10_10_10_REV) => Some(Rgb10A2),
        (GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT) => Some(Z16),
        (GL_DEPTH_COMPONENT, GL_UNSIGNED_INT) => Some(Z32),
        _ => None,
    };
    by_type.or_else(|| choose_format(internal))
}

/// The stored format of an internal format for 8-bit data (`choose_format_for` with GL_RGBA /
/// GL_UNSIGNED_BYTE): what a sized internal format always gets.
///
/// ```
/// # use softgl::enums::*;
/// # use softgl::{state::texture::TexFormat, teximage::choose_format};
/// assert_eq!(choose_format(3), Some(TexFormat::Rgb8));
/// assert_eq!(choose_format(GL_RGB5 as i32), Some(TexFormat::Rgb5));
/// assert_eq!(choose_format(GL_LUMINANCE6_ALPHA2 as i32), Some(TexFormat::La8));
/// assert_eq!(choose_format(5), None);
/// ```
pub fn choose_format(internal: i32) -> Option<TexFormat> {
    use TexFormat::*;
    Some(match internal as u32 {
        4 | GL_RGBA | GL_RGBA8 => Rgba8,
        3 | GL_RGB | GL_RGB8 => Rgb8,
        1 | GL_LUMINANCE | GL_LUMINANCE4 | GL_LUMINANCE8 => L8,
        2 | GL_LUMINANCE_ALPHA | GL_LUMINANCE6_ALPHA2 | GL_LUMINANCE8_ALPHA8 => La8,
        GL_ALPHA | GL_ALPHA4 | GL_ALPHA8 => A8,
        GL_INTENSITY | GL_INTENSITY4 | GL_INTENSITY8 => I8,
        GL_ALPHA12 | GL_ALPHA16 => A16,
        GL_LUMINANCE12 | GL_LUMINANCE16 => L16,
        GL_INTENSITY12 | GL_INTENSITY16 => I16,
        GL_LUMINANCE12_ALPHA4 | GL_LUMINANCE12_ALPHA12 | GL_LUMINANCE16_ALPHA16 => La16,
        GL_LUMINANCE4_ALPHA4 => L4A4,
        GL_R3_G3_B2 => R3G3B2,
        GL_RGB4 => Rgb4,
        GL_RGB5 => Rgb5,
        GL_RGB10 => Rgb10,
        GL_RGB12 | GL_RGB16 => Rgb16,
        GL_RGBA2 | GL_RGBA4 => Rgba4,
        GL_RGB5_A1 => Rgb5A1,
        GL_RGB10_A2 => Rgb10A2,
        GL_RGBA12 | GL_RGBA16 => Rgba16,
        GL_DEPTH_COMPONENT16 => Z16,
        GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT24 => Z24,
        GL_DEPTH_COMPONENT32 => Z32,
        _ => return None,
    })
}

// ----- Mesa's channel conversions ----------------------------------------------------------------------------

fn max_u(bits: u8) -> u64 {
    (1u64 << bits) - 1
}

/// `_mesa_unorm_to_unorm`: bit extension (multiplication and the top bits repeated) upwards, rounding division
/// downwards.
pub fn unorm_to_unorm(x: u32, src_bits: u8, dst_bits: u8) -> u32 {
    use std::cmp::Ordering::*;
    match src_bits.cmp(&dst_bits) {
        Less => {
            let k = (max_u(dst_bits) / max_u(src_bits)) as u32;
            let rem = dst_bits % src_bits;
            let extra = if rem != 0 { x >> (src_bits - rem) } else { 0 };
            x.wrapping_mul(k).wrapping_add(extra)
        }
        Greater => {
            let half = (1u64 << (src_bits - 1)) - 1;
            ((x as u64 * max_u(dst_bits) + half) / max_u(src_bits)) as u32
        }
        Equal => x,
    }
}

/// Rounds half to even as `_mesa_lroundevenf` / `_mesa_i64roundevenf`.
fn round_even(x: f32) -> i64 {
    x.round_ties_even() as i64
}

/// `_mesa_float_to_unorm`: clamped, scaled in f32 and rounded half to even (NaN gives 0).
pub fn float_to_unorm(x: f32, bits: u8) -> u32 {
    if x < 0.0 || x.is_nan() {
        0
    } else if x > 1.0 {
        max_u(bits) as u32
    } else {
        round_even(x * max_u(bits) as f32) as u32
    }
}

/// `_mesa_float_to_snorm`.
fn float_to_snorm(x: f32, bits: u8) -> i32 {
    let m = (max_u(bits - 1)) as i64;
    if x < -1.0 {
        -m as i32
    } else if x > 1.0 {
        m as i32
    } else if x.is_nan() {
        0
    } else {
        round_even(x * m as f32) as i32
    }
}

/// `_mesa_unorm_to_float`: x times the reciprocal of the maximum, in f32.
pub fn unorm_to_float(x: u32, bits: u8) -> f32 {
    x as f32 * (1.0f32 / max_u(bits) as f32)
}

/// An IEEE binary16 value as the f32 it is exactly.
pub fn half_to_f32(h: u16) -> f32 {
    let sign = ((h >> 15) as u32) << 31;
    let exp = ((h >> 10) & 0x1f) as u32;
    let man = (h & 0x3ff) as u32;
    let bits = match exp {
        0 if man == 0 => sign,
        // Subnormal: man · 2^−24, exact in f32.
        0 => {
            let v = man as f32 * (1.0 / 16777216.0);
            return if sign != 0 { -v } else { v };
        }
        0x1f => sign | 0x7f80_0000 | (man << 13),
        _ => sign | ((exp + 112) << 23) | (man << 13),
    };
    f32::from_bits(bits)
}

/// An f32 as IEEE binary16, rounded to nearest even (x86's `vcvtps2ph` with rounding mode 0, which Mesa's
/// `_mesa_float_to_half` uses): overflow to infinity, NaN kept quiet.
pub fn f32_to_half(f: f32) -> u16 {
    let x = f.to_bits();
    let sign = ((x >> 16) & 0x8000) as u16;
    let exp = ((x >> 23) & 0xff) as i32;
    let man = x & 0x007f_ffff;
    if exp == 0xff {
        return sign | 0x7c00 | if man != 0 { 0x200 | (man >> 13) as u16 } else { 0 };
    }
    let e = exp - 127 + 15;
    if e >= 0x1f {
        return sign | 0x7c00;
    }
    // The value's significand with the implicit bit, and how far to shift it down to units of the half's last place.
    let (m, shift) = if e <= 0 {
        if e < -10 {
            return sign;
        }
        (man | 0x0080_0000, (14 - e) as u32)
    } else {
        (man, 13)
    };
    let half_ulp = 1u32 << (shift - 1);
    let rest = m & ((1u32 << shift) - 1);
    let mut q = m >> shift;
    if rest > half_ulp || (rest == half_ulp && q & 1 == 1) {
        q += 1;
    }
    // A carry out of the mantissa moves into the exponent, as in the bit layout.
    let base = if e <= 0 { 0 } else { (e as u32) << 10 };
    sign | (base + q) as u16
}

/// A client channel value before conversion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Val {
    /// An unsigned normalized integer of so many bits.
    Unorm(u32, u8),
    /// A signed normalized integer of so many bits.
    Snorm(i32, u8),
    /// A float.
    Float(f32),
    /// The constant 0 of a missing channel.
    Zero,
    /// The constant 1 of a missing channel (alpha).
    One,
}

impl Val {
    /// As a float the way Mesa's glDrawPixels texture holds it: signed normalized values as the snorm texture
    /// formats it picks (8 and 16 bits: max(x / (2^(b−1) − 1), −1); 32-bit integers through 16-bit snorm),
    /// floats as they are (unsigned values go through `store` and `texels` instead).
    pub(crate) fn drawpix_float(self) -> f32 {
        match self {
            Val::Unorm(x, b) => unorm_to_float(x, b),
            Val::Snorm(x, 32) => ((x >> 16) as f32 * (1.0 / 32767.0)).max(-1.0),
            Val::Snorm(x, b) => (x as f32 * (1.0 / max_u(b - 1) as f32)).max(-1.0),
            Val::Float(f) => f,
            Val::Zero => 0.0,
            Val::One => 1.0,
        }
    }

    /// To an unsigned normalized integer of `bits` bits (`_mesa_swizzle_and_convert`'s conversions).
    fn unorm(self, bits: u8) -> u32 {
        match self {
            Val::Unorm(x, b) => unorm_to_unorm(x, b, bits),
            Val::Snorm(x, b) => {
                if x < 0 {
                    0
                } else {
                    unorm_to_unorm(x as u32, b - 1, bits)
                }
            }
            Val::Float(f) => float_to_unorm(f, bits),
            Val::Zero => 0,
            Val::One => max_u(bits) as u32,
        }
    }

    /// To a float (`_mesa_unorm_to_float`, `_mesa_snorm_to_float`).
    fn float(self) -> f32 {
        match self {
            Val::Unorm(x, b) => unorm_to_float(x, b),
            Val::Snorm(x, b) => {
                let m = max_u(b - 1) as i64;
                if (x as i64) <= -m { -1.0 } else { x as f32 * (1.0f32 / m as f32) }
            }
            Val::Float(f) => f,
            Val::Zero => 0.0,
            Val::One => 1.0,
        }
    }

    /// To a signed normalized integer of `bits` bits (`_mesa_unorm_to_snorm`, `_mesa_float_to_snorm`).
    fn snorm(self, bits: u8) -> i32 {
        match self {
            Val::Unorm(x, b) => unorm_to_unorm(x, b, bits - 1) as i32,
            Val::Snorm(x, b) => {
                let m = max_u(b - 1) as i64;
                if (x as i64) < -m {
                    -(max_u(bits - 1) as i32)
                } else if b < bits {
                    let neg = x < 0;
                    let v = unorm_to_unorm(x.unsigned_abs(), b - 1, bits - 1) as i32;
                    if neg { -v } else { v }
                } else {
                    x >> (b - bits)
                }
            }
            Val::Float(f) => float_to_snorm(f, bits),
            Val::Zero => 0,
            Val::One => max_u(bits - 1) as i32,
        }
    }
}

/// How a conversion passes from source to destination (`_mesa_format_convert`'s paths).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Path {
    Direct,
    ViaU8,
    ViaF32,
}

// ----- client formats and types ------------------------------------------------------------------------------

/// A packed client type (GL 1.5 table 3.8): its size and each component's (shift, bits) in format order.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Packed {
    bytes: usize,
    fields: [(u8, u8); 4],
    n: usize,
}

/// A client type.
#[derive(Clone, Copy, Debug, PartialEq)]
enum CType {
    U8,
    I8,
    U16,
    I16,
    U32,
    I32,
    F32,
    /// GL_HALF_FLOAT (ARB_half_float_pixel): IEEE binary16, read as the float it is, written rounded to nearest
    /// even (Mesa's `_mesa_half_to_float`, `_mesa_float_to_half`).
    F16,
    Bitmap,
    Packed(Packed),
}

fn packed(bytes: usize, fields: [(u8, u8); 4], n: usize) -> CType {
    CType::Packed(Packed { bytes, fields, n })
}

fn ctype(ty: u32) -> Option<CType> {
    Some(match ty {
        GL_UNSIGNED_BYTE => CType::U8,
        GL_BYTE => CType::I8,
        GL_UNSIGNED_SHORT => CType::U16,
        GL_SHORT => CType::I16,
        GL_UNSIGNED_INT => CType::U32,
        GL_INT => CType::I32,
        GL_FLOAT => CType::F32,
        GL_HALF_FLOAT => CType::F16,
        GL_BITMAP => CType::Bitmap,
        GL_UNSIGNED_BYTE_3_3_2 => packed(1, [(5, 3), (2, 3), (0, 2), (0, 0)], 3),
        GL_UNSIGNED_BYTE_2_3_3_REV => packed(1, [(0, 3), (3, 3), (6, 2), (0, 0)], 3),
        GL_UNSIGNED_SHORT_5_6_5 => packed(2, [(11, 5), (5, 6), (0, 5), (0, 0)], 3),
        GL_UNSIGNED_SHORT_5_6_5_REV => packed(2, [(0, 5), (5, 6), (11, 5), (0, 0)], 3),
        GL_UNSIGNED_SHORT_4_4_4_4 => packed(2, [(12, 4), (8, 4), (4, 4), (0, 4)], 4),
        GL_UNSIGNED_SHORT_4_4_4_4_REV => packed(2, [(0, 4), (4, 4), (8, 4), (12, 4)], 4),
        GL_UNSIGNED_SHORT_5_5_5_1 => packed(2, [(11, 5), (6, 5), (1, 5), (0, 1)], 4),
        GL_UNSIGNED_SHORT_1_5_5_5_REV => packed(2, [(0, 5), (5, 5), (10, 5), (15, 1)], 4),
        GL_UNSIGNED_INT_8_8_8_8 => packed(4, [(24, 8), (16, 8), (8, 8), (0, 8)], 4),
        GL_UNSIGNED_INT_8_8_8_8_REV => packed(4, [(0, 8), (8, 8), (16, 8), (24, 8)], 4),
        GL_UNSIGNED_INT_10_10_10_2 => packed(4, [(22, 10), (12, 10), (2, 10), (0, 2)], 4),
        GL_UNSIGNED_INT_2_10_10_10_REV => packed(4, [(0, 10), (10, 10), (20, 10), (30, 2)], 4),
        _ => return None,
    })
}

impl CType {
    /// Bytes of one element (a component, or a whole packed pixel); 0 for GL_BITMAP (bits).
    fn bytes(self) -> usize {
        match self {
            CType::U8 | CType::I8 => 1,
            CType::U16 | CType::I16 | CType::F16 => 2,
            CType::U32 | CType::I32 | CType::F32 => 4,
            CType::Bitmap => 0,
            CType::Packed(p) => p.bytes,
        }
    }

    /// `_mesa_format_convert`'s destination bits and signedness for a client destination of this type.
    fn dst_bits(self) -> (u8, bool) {
        match self {
            CType::U8 => (8, false),
            CType::U16 => (16, false),
            CType::U32 => (32, false),
            CType::I8 | CType::I16 | CType::I32 | CType::F32 | CType::F16 => (32, true),
            CType::Packed(p) => (p.fields[..p.n].iter().map(|f| f.1).max().unwrap_or(8), false),
            CType::Bitmap => (8, false),
        }
    }
}

/// The client format's components: RGBA slots (4: luminance, into R, G and B; 5: depth or a colour index).
fn slots(format: u32) -> Option<&'static [usize]> {
    Some(match format {
        GL_RED => &[0],
        GL_GREEN => &[1],
        GL_BLUE => &[2],
        GL_ALPHA => &[3],
        GL_LUMINANCE => &[4],
        GL_LUMINANCE_ALPHA => &[4, 3],
        GL_RGB => &[0, 1, 2],
        GL_BGR => &[2, 1, 0],
        GL_RGBA => &[0, 1, 2, 3],
        GL_BGRA => &[2, 1, 0, 3],
        GL_DEPTH_COMPONENT | GL_COLOR_INDEX | GL_STENCIL_INDEX => &[5],
        _ => return None,
    })
}

/// Mesa's `_mesa_error_check_format_and_type` for the formats and types of GL 1.5: GL_INVALID_OPERATION for a
/// packed type with a format of another size (checked first), GL_INVALID_ENUM for an unknown format or type
/// or GL_BITMAP with a format other than GL_COLOR_INDEX / GL_STENCIL_INDEX.
///
/// ```
/// # use softgl::enums::*;
/// # use softgl::{GlError, teximage::check_format_type};
/// assert_eq!(check_format_type(GL_RGBA, GL_UNSIGNED_SHORT_5_6_5), Err(GlError::InvalidOperation));
/// assert_eq!(check_format_type(GL_RGB, GL_UNSIGNED_SHORT_5_6_5), Ok(()));
/// assert_eq!(check_format_type(GL_RGB, GL_BITMAP), Err(GlError::InvalidEnum));
/// ```
pub fn check_format_type(format: u32, ty: u32) -> Result<(), GlError> {
    let t = ctype(ty);
    match t {
        Some(CType::Bitmap) if format != GL_COLOR_INDEX && format != GL_STENCIL_INDEX => {
            return Err(GlError::InvalidEnum);
        }
        Some(CType::Packed(p)) => {
            let ok = if p.n == 3 { format == GL_RGB } else { format == GL_RGBA || format == GL_BGRA };
            if !ok {
                return Err(GlError::InvalidOperation);
            }
            return Ok(());
        }
        _ => {}
    }
    slots(format).ok_or(GlError::InvalidEnum)?;
    match t {
        None => Err(GlError::InvalidEnum),
        Some(CType::Bitmap) => Ok(()),
        Some(_) => Ok(()),
    }
}

/// The components of a packed pixel type (3 or 4: GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_INT_8_8_8_8, ...), 0 for
/// the other types.
pub fn packed_components(ty: u32) -> usize {
    match ctype(ty) {
        Some(CType::Packed(p)) => p.n,
        _ => 0,
    }
}

/// The bytes of one client pixel of `format` / `ty` (0 for GL_BITMAP); None when the pair is invalid.
pub fn pixel_bytes(format: u32, ty: u32) -> Option<usize> {
    check_format_type(format, ty).ok()?;
    let t = ctype(ty)?;
    Some(match t {
        CType::Packed(p) => p.bytes,
        _ => t.bytes() * slots(format)?.len(),
    })
}

/// Where the pixels of a `w` × `h` × `d` client image lie in memory under a pixel store (GL 1.5 §3.6.4; the
/// image height and skipped images of GL 1.2 only for 3D images).
#[derive(Clone, Copy, Debug)]
pub struct ClientLayout {
    /// Width, height and depth.
    pub size: [usize; 3],
    /// Bytes per pixel (0: GL_BITMAP, bits).
    pub pixel: usize,
    /// Bytes from one row to the next, and from one image to the next.
    pub row_stride: usize,
    /// See `row_stride`.
    pub image_stride: usize,
    /// Byte offset of the first pixel (for GL_BITMAP, of the byte holding its bit).
    pub offset: usize,
    /// GL_BITMAP: the first pixel's bit within its byte (GL_*_SKIP_PIXELS mod 8); 0 otherwise.
    pub skip_bits: usize,
    /// Bytes from the start of the client memory to the end of the last pixel.
    pub extent: usize,
    /// Bytes of one element to swap (GL_*_SWAP_BYTES), or 1.
    pub swap: usize,
}

impl ClientLayout {
    /// The layout of a `dims`-dimensional image, None when the format / type pair is invalid or the extent does
    /// not fit an address space. Empty images have extent 0.
    ///
    /// ```
    /// # use softgl::enums::*;
    /// # use softgl::{state::PixelStore, teximage::ClientLayout};
    /// let store = PixelStore::default(); // rows 4-byte aligned
    /// let l = ClientLayout::new(&store, 2, [3, 2, 1], GL_RGB, GL_UNSIGNED_BYTE).unwrap();
    /// assert_eq!((l.row_stride, l.extent), (12, 21));
    /// ```
    pub fn new(store: &PixelStore, dims: u32, size: [i32; 3], format: u32, ty: u32) -> Option<ClientLayout> {
        if size.iter().any(|&s| s < 0) {
            return None;
        }
        let pixel = pixel_bytes(format, ty)?;
        let t = ctype(ty)?;
        let [w, h, d] = size.map(|s| s as usize);
        let row_pixels = if store.row_length > 0 { store.row_length as usize } else { w };
        let align = store.alignment.max(1) as usize;
        let row_bytes = if pixel == 0 { row_pixels.div_ceil(8) } else { row_pixels.checked_mul(pixel)? };
        let row_stride = row_bytes.div_ceil(align).checked_mul(align)?;
        let rows = if dims == 3 && store.image_height > 0 { store.image_height as usize } else { h };
        let image_stride = row_stride.checked_mul(rows)?;
        let skip_images = if dims == 3 { store.skip_images.max(0) as usize } else { 0 };
        let skip_pixels = store.skip_pixels.max(0) as usize;
        let skip_rows = store.skip_rows.max(0) as usize;
        let pixel_off = if pixel == 0 { skip_pixels / 8 } else { skip_pixels.checked_mul(pixel)? };
        let offset = skip_images
            .checked_mul(image_stride)?
            .checked_add(skip_rows.checked_mul(row_stride)?)?
            .checked_add(pixel_off)?;
        let extent = if w == 0 || h == 0 || d == 0 {
            0
        } else {
            let last_row = if pixel == 0 { (skip_pixels % 8 + w).div_ceil(8) } else { w.checked_mul(pixel)? };
            (d - 1)
                .checked_mul(image_stride)?
                .checked_add((h - 1).checked_mul(row_stride)?)?
                .checked_add(offset)?
                .checked_add(last_row)?
        };
        if extent > isize::MAX as usize {
            return None;
        }
        let swap = match t {
            _ if !store.swap_bytes => 1,
            CType::Packed(p) => p.bytes,
            t => t.bytes().max(1),
        };
        let skip_bits = if pixel == 0 { skip_pixels % 8 } else { 0 };
        Some(ClientLayout { size: [w, h, d], pixel, row_stride, image_stride, offset, skip_bits, extent, swap })
    }

    /// Copies the image's pixels out of `src` (at least `extent` bytes) into a tightly packed buffer in native
    /// byte order (rows and images contiguous, no skips), as Mesa's display lists keep a glTexImage's pixels.
    /// GL_BITMAP images give no bytes (their colour indices map to zero colours anyway).
    pub fn read_tight(&self, src: &[u8]) -> Vec<u8> {
        let [w, h, d] = self.size;
        if self.pixel == 0 || self.extent == 0 {
            return Vec::new();
        }
        let row = w * self.pixel;
        let mut out = Vec::with_capacity(row * h * d);
        for z in 0..d {
            for y in 0..h {
                let start = self.offset + z * self.image_stride + y * self.row_stride;
                out.extend_from_slice(&src[start..start + row]);
            }
        }
        if self.swap > 1 {
            for e in out.chunks_exact_mut(self.swap) {
                e.reverse();
            }
        }
        out
    }

    /// The same image tightly packed (what `read_tight` returns), for decoding.
    pub fn tight(format: u32, ty: u32, size: [usize; 3]) -> Option<ClientLayout> {
        let pixel = pixel_bytes(format, ty)?;
        let row = size[0] * pixel;
        Some(ClientLayout {
            size,
            pixel,
            row_stride: row,
            image_stride: row * size[1],
            offset: 0,
            skip_bits: 0,
            extent: row * size[1] * size[2],
            swap: 1,
        })
    }
}

/// The layout glTexImage and glTexSubImage read their pixels under, None when they read nothing: an invalid
/// format / type pair, colour indices or bitmaps (their colours are zero: the initial pixel maps), a negative
/// size, or one past the largest image and its border (`MAX_TEXTURE_SIZE` + 2; `MAX_3D_TEXTURE_SIZE` + 2 for 3D),
/// which every target refuses. Otherwise the caller must provide `extent` bytes.
pub fn unpack_layout(store: &PixelStore, dims: u32, size: [i32; 3], format: u32, ty: u32) -> Option<ClientLayout> {
    let max = if dims == 3 { MAX_3D_TEXTURE_SIZE } else { MAX_TEXTURE_SIZE } + 2;
    if size.iter().any(|&s| s > max) || format == GL_COLOR_INDEX || ty == GL_BITMAP {
        return None;
    }
    ClientLayout::new(store, dims, size, format, ty)
}

fn read_elem(b: &[u8], n: usize) -> u32 {
    match n {
        1 => b[0] as u32,
        2 => u16::from_ne_bytes([b[0], b[1]]) as u32,
        _ => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
    }
}

/// Decodes tightly packed client pixels (native order) one by one into RGBA values (missing channels 0, alpha
/// 1; luminance into R, G and B; depth / colour index in slot 0) and hands each to `f`.
pub(crate) fn decode(format: u32, ty: u32, tight: &[u8], n: usize, mut f: impl FnMut([Val; 4])) {
    let (Some(t), Some(sl)) = (ctype(ty), slots(format)) else {
        return;
    };
    let pixel = match t {
        CType::Packed(p) => p.bytes,
        _ => t.bytes() * sl.len(),
    };
    if format == GL_COLOR_INDEX || t == CType::Bitmap || pixel == 0 || tight.len() < n * pixel {
        // Colour indices map through the initial pixel maps (one entry, 0.0): every component is 0.
        (0..n).for_each(|_| f([Val::Zero; 4]));
        return;
    }
    for p in tight.chunks_exact(pixel).take(n) {
        let mut v = [Val::Zero, Val::Zero, Val::Zero, Val::One];
        let comps: [Val; 4] = match t {
            CType::Packed(pk) => {
                let word = read_elem(p, pk.bytes);
                let mut c = [Val::Zero; 4];
                for (i, &(shift, bits)) in pk.fields[..pk.n].iter().enumerate() {
                    c[i] = Val::Unorm((word >> shift) & max_u(bits) as u32, bits);
                }
                c
            }
            _ => {
                let mut c = [Val::Zero; 4];
                let e = t.bytes();
                for (i, cv) in c.iter_mut().enumerate().take(sl.len()) {
                    let x = read_elem(&p[i * e..], e);
                    *cv = match t {
                        CType::U8 => Val::Unorm(x, 8),
                        CType::I8 => Val::Snorm(x as u8 as i8 as i32, 8),
                        CType::U16 => Val::Unorm(x, 16),
                        CType::I16 => Val::Snorm(x as u16 as i16 as i32, 16),
                        CType::U32 => Val::Unorm(x, 32),
                        CType::I32 => Val::Snorm(x as i32, 32),
                        CType::F16 => Val::Float(half_to_f32(x as u16)),
                        _ => Val::Float(f32::from_bits(x)),
                    };
                }
                c
            }
        };
        for (i, &s) in sl.iter().enumerate() {
            match s {
                4 => v[..3].fill(comps[i]),
                5 => v[0] = comps[i],
                s => v[s] = comps[i],
            }
        }
        f(v);
    }
}

/// Converts tightly packed client pixels (`n` of them) into an image's raw stored values (Mesa's
/// `texstore_rgba` and its `_mesa_format_convert` path; depth as `_mesa_unpack_depth_span`).
///
/// # Errors
/// GL_OUT_OF_MEMORY when the values cannot be allocated.
pub fn store(fmt: TexFormat, format: u32, ty: u32, tight: &[u8], n: usize) -> Result<Raw, GlError> {
    let mut raw: Raw = Vec::new();
    raw.try_reserve_exact(n).map_err(|_| GlError::OutOfMemory)?;
    if fmt.is_depth() {
        let bits = fmt.max_bits();
        decode(format, ty, tight, n, |v| raw.push([depth_store(v[0], bits), 0, 0, 0]));
        raw.resize(n, [0; 4]);
        return Ok(raw);
    }
    let t = ctype(ty);
    let src_packed = matches!(t, Some(CType::Packed(_)));
    let rgba_direct = format == GL_RGBA && matches!(t, Some(CType::U8 | CType::F32));
    let path = if fmt.packed() {
        if rgba_direct {
            Path::Direct
        } else if fmt.max_bits() <= 8 {
            Path::ViaU8
        } else {
            Path::ViaF32
        }
    } else if src_packed {
        if fmt.max_bits() <= 8 { Path::ViaU8 } else { Path::ViaF32 }
    } else {
        Path::Direct
    };
    let chans = fmt.channels();
    decode(format, ty, tight, n, |v| {
        let mut r = [0u32; 4];
        for &(slot, bits) in chans {
            let x = v[slot];
            r[slot] = match path {
                Path::Direct => x.unorm(bits),
                Path::ViaU8 => unorm_to_unorm(x.unorm(8), 8, bits),
                Path::ViaF32 => float_to_unorm(x.float(), bits),
            };
        }
        raw.push(r);
    });
    raw.resize(n, [0; 4]);
    Ok(raw)
}

/// A depth value into a `bits`-bit depth texel (`_mesa_unpack_depth_span`): unsigned ints into 16 bits by a shift,
/// unsigned shorts into 32 bits by repetition, equal widths copied; otherwise normalized to f32 (signed values
/// by the old rule (2c + 1) / (2^n − 1), clamped), then scaled by the maximum (in f32 up to 24 bits, in double for
/// 32) and truncated.
fn depth_store(v: Val, bits: u8) -> u32 {
    match v {
        Val::Unorm(x, 32) if bits == 16 => return x >> 16,
        Val::Unorm(x, 16) if bits == 32 => return x | x << 16,
        Val::Unorm(x, b) if b == bits => return x,
        _ => {}
    }
    let f = match v {
        Val::Unorm(x, 32) => (x as f64 * (1.0 / 4294967295.0)) as f32,
        Val::Unorm(x, 8) => x as f32 / 255.0,
        Val::Unorm(x, b) => x as f32 * (1.0f32 / max_u(b) as f32),
        Val::Snorm(x, 32) => ((2.0f32 * x as f32 + 1.0) as f64 * (1.0 / 4294967294.0)) as f32,
        Val::Snorm(x, b) => (2.0f32 * x as f32 + 1.0) * (1.0f32 / max_u(b) as f32),
        v => v.float(),
    };
    let f = if f.is_nan() { 0.0 } else { f.clamp(0.0, 1.0) };
    if bits == 32 {
        let z = f as f64 * 4294967295.0;
        if z >= 4294967295.0 { u32::MAX } else { z as u32 }
    } else {
        (f * max_u(bits) as f32) as u32
    }
}

/// llvmpipe's 8-bit widening of an n-bit unorm value (`scale_bits_up` in gallivm's AoS texel fetch): the bits
/// shifted up and repeated below (a 1-bit value becomes 0 or 255).
fn widen8(k: u32, bits: u8) -> u8 {
    match bits {
        0 => 0,
        1 => {
            if k != 0 {
                255
            } else {
                0
            }
        }
        8.. => k as u8,
        _ => {
            let mut v = k << (8 - bits);
            let mut n = bits;
            while n < 8 {
                v |= v >> n;
                n *= 2;
            }
            v as u8
        }
    }
}

/// The texels the sampler reads for raw stored values: bytes for the formats of at most 8 bits a channel (the
/// narrower channels widened as llvmpipe's 8-bit fetch widens them, `widen8`), otherwise each value k of n bits
/// as k · (1 / (2^n − 1)) in f32 (gallivm's `lp_build_unsigned_norm_to_float`; depth values as k / (2^n − 1)
/// correctly rounded); after the base format's swizzle
/// (L → (L, L, L, 1), A → (0, 0, 0, A), I → (I, I, I, I), RGB → (R, G, B, 1), depth → (D, D, D, 1)).
pub fn texels(fmt: TexFormat, raw: &[[u32; 4]]) -> Texels {
    let base = fmt.base();
    let chans = fmt.channels();
    let bits_of = |slot: usize| chans.iter().find(|c| c.0 == slot).map_or(chans[0].1, |c| c.1);
    let bits: [u8; 4] = [0, 1, 2, 3].map(bits_of);
    let swz = |v: [u32; 4], one: u32| -> [u32; 4] {
        match base {
            GL_RGBA => v,
            GL_RGB => [v[0], v[1], v[2], one],
            GL_ALPHA => [0, 0, 0, v[3]],
            GL_LUMINANCE | GL_DEPTH_COMPONENT => [v[0], v[0], v[0], one],
            GL_LUMINANCE_ALPHA => [v[0], v[0], v[0], v[3]],
            _ => [v[0]; 4],
        }
    };
    if fmt.is_unorm8() {
        return Texels::Unorm8(
            raw.iter()
                .map(|&v| {
                    let b = [0, 1, 2, 3].map(|s| widen8(v[s], bits[s]) as u32);
                    swz(b, 255).map(|c| c as u8)
                })
                .collect(),
        );
    }
    let scale: [f32; 4] = bits.map(|b| (1.0f64 / max_u(b) as f64) as f32);
    let depth = fmt.is_depth();
    Texels::Float(
        raw.iter()
            .map(|&v| {
                // Depth values (up to 32 bits) as k / (2^n − 1) correctly rounded, which gives k back.
                let f = [0, 1, 2, 3]
                    .map(|s| if depth { (v[s] as f64 / max_u(bits[s]) as f64) as f32 } else { v[s] as f32 * scale[s] });
                match base {
                    GL_RGBA => f,
                    GL_RGB => [f[0], f[1], f[2], 1.0],
                    GL_ALPHA => [0.0, 0.0, 0.0, f[3]],
                    GL_LUMINANCE | GL_DEPTH_COMPONENT => [f[0], f[0], f[0], 1.0],
                    GL_LUMINANCE_ALPHA => [f[0], f[0], f[0], f[3]],
                    _ => [f[0]; 4],
                }
            })
            .collect(),
    )
}

/// The exact 32-bit depth values `TexImage::depth32` keeps for a `TexFormat::Z32` image (empty otherwise).
pub fn depth32(fmt: TexFormat, raw: &[[u32; 4]]) -> Vec<u32> {
    if fmt == TexFormat::Z32 { raw.iter().map(|v| v[0]).collect() } else { Vec::new() }
}

/// The raw stored values of an image (its exact depth values for 32-bit depth, else from its texels).
pub fn image_raw(img: &crate::state::texture::TexImage) -> Raw {
    if img.format == TexFormat::Z32 && img.depth32.len() == img.texels.len() {
        return img.depth32.iter().map(|&z| [z, 0, 0, 0]).collect();
    }
    raw(img.format, &img.texels)
}

/// The raw stored values back from the texels (`texels`' inverse: exact, the values were k / (2^n − 1)).
pub fn raw(fmt: TexFormat, t: &Texels) -> Raw {
    let base = fmt.base();
    let chans = fmt.channels();
    let bits_of = |slot: usize| chans.iter().find(|c| c.0 == slot).map_or(chans[0].1, |c| c.1);
    let unswz = |v: [u32; 4]| -> [u32; 4] {
        match base {
            GL_ALPHA => [0, 0, 0, v[3]],
            GL_RGB => [v[0], v[1], v[2], 0],
            GL_LUMINANCE | GL_DEPTH_COMPONENT | GL_INTENSITY => [v[0], 0, 0, 0],
            GL_LUMINANCE_ALPHA => [v[0], 0, 0, v[3]],
            _ => v,
        }
    };
    match t {
        Texels::Unorm8(v) => {
            // The widened bytes keep the stored value in their top bits.
            let shift = [0, 1, 2, 3].map(|s| 8 - bits_of(s).min(8));
            v.iter().map(|p| unswz([0, 1, 2, 3].map(|s| (p[s] >> shift[s]) as u32))).collect()
        }
        Texels::Float(v) => {
            let scale: [f64; 4] = [0, 1, 2, 3].map(|s| max_u(bits_of(s)) as f64);
            v.iter().map(|p| unswz([0, 1, 2, 3].map(|s| (p[s] as f64 * scale[s]).round() as u32))).collect()
        }
    }
}

// ----- glGetTexImage -------------------------------------------------------------------------------------------

/// Writes raw stored values as client pixels of `format` / `ty` (Mesa's `get_tex_rgba_uncompressed` and
/// `get_tex_depth`): luminance and intensity images read as (L, 0, 0, 1), luminance-alpha as (L, 0, 0, A); the
/// GL_LUMINANCE and GL_LUMINANCE_ALPHA formats take R (through floats, clamped, for unsigned types).
/// `out` holds the layout's extent; pixel (x, y, z) of the image is `raw[(z · h + y) · w + x]`.
pub fn pack(fmt: TexFormat, raw: &[[u32; 4]], format: u32, ty: u32, layout: &ClientLayout, out: &mut [u8]) {
    let (Some(t), Some(sl)) = (ctype(ty), slots(format)) else {
        return;
    };
    let [w, h, d] = layout.size;
    let base = fmt.base();
    let chans = fmt.channels();
    // The stored channels as values, rebased as glGetTexImage rebases them.
    let vals = |v: &[u32; 4]| -> [Val; 4] {
        let mut c = [Val::Zero, Val::Zero, Val::Zero, Val::One];
        for &(slot, bits) in chans {
            c[slot] = Val::Unorm(v[slot], bits);
        }
        if base == GL_INTENSITY {
            c[3] = Val::One;
        }
        c
    };
    let unsigned_dst = matches!(t, CType::U8 | CType::U16 | CType::U32 | CType::Packed(_));
    let clamp_path = unsigned_dst && (format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA);
    let (dst_bits, dst_signed) = t.dst_bits();
    let path = if fmt.is_depth() || clamp_path {
        Path::ViaF32
    } else if fmt == TexFormat::Rgba8 || (!fmt.packed() && !matches!(t, CType::Packed(_))) {
        // Array to array, or Mesa's RGBA8 (its RGBA8_UBYTE array format) packed straight from bytes.
        Path::Direct
    } else if fmt.packed() && (format == GL_RGBA && matches!(t, CType::U8 | CType::F32)) {
        Path::Direct
    } else if dst_signed || dst_bits > 8 {
        Path::ViaF32
    } else {
        Path::ViaU8
    };
    let through = |v: Val| -> Val {
        match path {
            Path::Direct => v,
            Path::ViaU8 => Val::Unorm(v.unorm(8), 8),
            Path::ViaF32 => Val::Float(v.float()),
        }
    };
    let e = t.bytes();
    for z in 0..d {
        for y in 0..h {
            let row = layout.offset + z * layout.image_stride + y * layout.row_stride;
            for x in 0..w {
                let src = &raw[(z * h + y) * w + x];
                let at = row + x * layout.pixel;
                let px = &mut out[at..at + layout.pixel];
                if fmt == TexFormat::Z32 && t == CType::U32 {
                    // Mesa copies the stored values (`get_tex_memcpy`).
                    px.copy_from_slice(&src[0].to_ne_bytes());
                } else if fmt.is_depth() {
                    let f = depth_float(src[0], fmt.max_bits());
                    write_depth(px, t, f);
                } else {
                    let c = vals(src);
                    let comps: Vec<Val> =
                        sl.iter().map(|&s| through(if s == 4 || s == 5 { c[0] } else { c[s] })).collect();
                    match t {
                        CType::Packed(pk) => {
                            let mut word = 0u32;
                            for (i, &(shift, bits)) in pk.fields[..pk.n].iter().enumerate() {
                                word |= comps[i].unorm(bits) << shift;
                            }
                            match pk.bytes {
                                1 => px[0] = word as u8,
                                2 => px.copy_from_slice(&(word as u16).to_ne_bytes()),
                                _ => px.copy_from_slice(&word.to_ne_bytes()),
                            }
                        }
                        _ => {
                            for (i, &v) in comps.iter().enumerate() {
                                write_comp(px, i, t, v, e);
                            }
                        }
                    }
                }
                if layout.swap > 1 {
                    for el in px.chunks_exact_mut(layout.swap) {
                        el.reverse();
                    }
                }
            }
        }
    }
}

/// Writes a depth value as Mesa's `_mesa_pack_depth_span` does: truncated except for unsigned shorts.
fn write_depth(px: &mut [u8], t: CType, f: f32) {
    match t {
        CType::U8 => px[0] = (f * 255.0) as i32 as u8,
        // The old GL rule for signed integers: ((2^n − 1)·f − 1) / 2.
        CType::I8 => px[0] = (((255.0 * f) as i32 - 1) / 2) as i8 as u8,
        CType::U16 => px[..2].copy_from_slice(&(round_even(f * 65535.0) as u16).to_ne_bytes()),
        CType::I16 => px[..2].copy_from_slice(&((((65535.0 * f) as i32 - 1) / 2) as i16).to_ne_bytes()),
        CType::U32 => px[..4].copy_from_slice(&((f as f64 * 4294967295.0) as u32).to_ne_bytes()),
        CType::I32 => px[..4].copy_from_slice(&((2147483647.0 * f as f64) as i32).to_ne_bytes()),
        CType::F16 => px[..2].copy_from_slice(&f32_to_half(f).to_ne_bytes()),
        _ => px[..4].copy_from_slice(&f.to_ne_bytes()),
    }
}

/// A stored depth value as a float (`_mesa_unpack_float_z_row`: in double, rounded to f32).
fn depth_float(z: u32, bits: u8) -> f32 {
    if bits == 16 {
        return z as f32 * (1.0f32 / 65535.0);
    }
    (z as f64 * (1.0 / max_u(bits) as f64)) as f32
}

/// Writes component `i` of a pixel of array type `t` (element size `e`).
fn write_comp(px: &mut [u8], i: usize, t: CType, v: Val, e: usize) {
    let bits: u32 = match t {
        CType::U8 => v.unorm(8),
        CType::U16 => v.unorm(16),
        CType::U32 => v.unorm(32),
        CType::I8 => v.snorm(8) as u32,
        CType::I16 => v.snorm(16) as u32,
        CType::I32 => v.snorm(32) as u32,
        CType::F16 => f32_to_half(v.float()) as u32,
        _ => v.float().to_bits(),
    };
    let o = &mut px[i * e..(i + 1) * e];
    match e {
        1 => o[0] = bits as u8,
        2 => o.copy_from_slice(&(bits as u16).to_ne_bytes()),
        _ => o.copy_from_slice(&bits.to_ne_bytes()),
    }
}

// ----- colours read from the framebuffer (glCopyTexImage) --------------------------------------------------------

/// Raw stored values from framebuffer RGBA bytes (glCopyTexImage: Mesa reads the colour buffer as
/// RGBA/UNSIGNED_BYTE and stores it as glTexImage would, or for depth formats the depth buffer as floats).
pub fn store_rgba8(fmt: TexFormat, px: &[[u8; 4]]) -> Raw {
    let tight: Vec<u8> = px.iter().flatten().copied().collect();
    store(fmt, GL_RGBA, GL_UNSIGNED_BYTE, &tight, px.len()).unwrap_or_default()
}

/// Raw stored depth values from depth buffer values of `src_bits` bits (llvmpipe's blit: copied at equal
/// widths, otherwise rescaled with rounding).
pub fn store_depth(fmt: TexFormat, z: &[u32], src_bits: u8) -> Raw {
    let bits = fmt.max_bits();
    let conv = |v: u32| -> u32 {
        if bits == src_bits { v } else { (v as f64 / max_u(src_bits) as f64 * max_u(bits) as f64).round() as u32 }
    };
    z.iter().map(|&v| [conv(v), 0, 0, 0]).collect()
}

// ----- GL_GENERATE_MIPMAP --------------------------------------------------------------------------------------

/// Where a destination texel of a level `n` texels long samples the level above it, `size` texels long, in
/// llvmpipe's linear blit (Mesa's `util_gen_mipmap`): the texel centre (x + 0.5) / n in f32, scaled to 8-bit
/// sub-texel steps and rounded, half a texel back; the two texels (clamped to the edge) and the weight of the
/// second in 1/256.
fn blit_coord(x: usize, n: usize, size: usize) -> (usize, usize, i64) {
    let u = (x as f32 + 0.5) / n as f32;
    let s = (u as f64 * size as f64 * 256.0).round() as i64 - 128;
    let i0 = s >> 8;
    let w = s & 0xFF;
    let clamp = |i: i64| i.clamp(0, size as i64 - 1) as usize;
    (clamp(i0), clamp(i0 + 1), w)
}

/// llvmpipe's 8-bit lerp: (a·256 + (b − a)·w + 128) >> 8.
fn lerp8(a: i64, b: i64, w: i64) -> i64 {
    (a * 256 + (b - a) * w + 128) >> 8
}

/// The next smaller mipmap level of a `w` × `h` × `d` image and its size (each dimension halved, at least 1), as
/// GL_GENERATE_MIPMAP makes it on llvmpipe: Mesa's `st_generate_mipmap` blits each level into the next with
/// linear filtering (`util_gen_mipmap`), so each texel is llvmpipe's bilinear (trilinear for 3D) sample at its
/// centre. Formats of at most 8 bits per channel are filtered as 8-bit values (the channels widened to 8 bits,
/// `lerp8`, narrowed back with rounding); wider formats in float; depth formats take the nearest texel.
pub fn downsample(fmt: TexFormat, raw: &[[u32; 4]], size: [usize; 3]) -> (Raw, [usize; 3]) {
    let [w, h, d] = size;
    let next = [(w / 2).max(1), (h / 2).max(1), (d / 2).max(1)];
    let [nw, nh, nd] = next;
    let mut out = Vec::with_capacity(nw * nh * nd);
    let at = |x: usize, y: usize, z: usize| raw[(z * h + y) * w + x];
    let chans = fmt.channels();
    let narrow = fmt.max_bits() <= 8;
    for z in 0..nd {
        let (z0, z1, wz) = if d > 1 { blit_coord(z, nd, d) } else { (0, 0, 0) };
        for y in 0..nh {
            let (y0, y1, wy) = blit_coord(y, nh, h);
            for x in 0..nw {
                let (x0, x1, wx) = blit_coord(x, nw, w);
                let mut texel = [0u32; 4];
                if fmt.is_depth() {
                    let near = |i0: usize, i1: usize, wt: i64| if wt >= 128 { i1 } else { i0 };
                    texel = at(near(x0, x1, wx), near(y0, y1, wy), near(z0, z1, wz));
                    out.push(texel);
                    continue;
                }
                for &(slot, bits) in chans {
                    let c = |xx: usize, yy: usize, zz: usize| at(xx, yy, zz)[slot];
                    texel[slot] = if narrow {
                        let e = |xx, yy, zz| unorm_to_unorm(c(xx, yy, zz), bits, 8) as i64;
                        let plane = |zz| {
                            let top = lerp8(e(x0, y0, zz), e(x1, y0, zz), wx);
                            let bottom = lerp8(e(x0, y1, zz), e(x1, y1, zz), wx);
                            lerp8(top, bottom, wy)
                        };
                        let v = if d > 1 { lerp8(plane(z0), plane(z1), wz) } else { plane(z0) };
                        unorm_to_unorm(v.clamp(0, 255) as u32, 8, bits)
                    } else {
                        let m = max_u(bits) as f32;
                        let e = |xx, yy, zz| c(xx, yy, zz) as f32 / m;
                        let lerp = |a: f32, b: f32, wt: i64| a + (b - a) * (wt as f32 / 256.0);
                        let plane = |zz| {
                            let top = lerp(e(x0, y0, zz), e(x1, y0, zz), wx);
                            let bottom = lerp(e(x0, y1, zz), e(x1, y1, zz), wx);
                            lerp(top, bottom, wy)
                        };
                        let v = if d > 1 { lerp(plane(z0), plane(z1), wz) } else { plane(z0) };
                        float_to_unorm(v, bits)
                    };
                }
                out.push(texel);
            }
        }
    }
    (out, next)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unorm_conversions_are_mesas() {
        // Bit replication upwards.
        assert_eq!(unorm_to_unorm(31, 5, 8), 255);
        assert_eq!(unorm_to_unorm(3, 5, 8), 24);
        assert_eq!(unorm_to_unorm(1, 3, 8), 36);
        assert_eq!(unorm_to_unorm(1, 1, 8), 255);
        assert_eq!(unorm_to_unorm(0x3FF, 10, 16), 0xFFFF);
        assert_eq!(unorm_to_unorm(200, 8, 16), 200 * 257);
        // Rounded division downwards: (x·31 + 127) / 255.
        assert_eq!(unorm_to_unorm(4, 8, 5), 0);
        assert_eq!(unorm_to_unorm(5, 8, 5), 1);
        assert_eq!(unorm_to_unorm(u32::MAX, 32, 8), 255);
        // Floats round half to even.
        assert_eq!(float_to_unorm(0.5, 8), 128); // 127.5 → 128
        assert_eq!(float_to_unorm(1.5 / 31.0, 5), 2);
        assert_eq!(float_to_unorm(-0.1, 8), 0);
        assert_eq!(float_to_unorm(f32::NAN, 8), 0);
        assert_eq!(float_to_unorm(7.0, 4), 15);
    }

    #[test]
    fn rgb5_from_bytes_and_floats() {
        let raw = store(TexFormat::Rgb5, GL_RGBA, GL_UNSIGNED_BYTE, &[255, 4, 5, 9], 1).unwrap();
        assert_eq!(raw[0], [31, 0, 1, 0]);
        // GL_RGB floats pass through bytes first (Mesa's 8-bit intermediate): 0.0161 → 4 → 0.
        let f: Vec<u8> = [0.0161f32, 1.0, 0.5].iter().flat_map(|v| v.to_ne_bytes()).collect();
        assert_eq!(store(TexFormat::Rgb5, GL_RGB, GL_FLOAT, &f, 1).unwrap()[0][..3], [0, 31, 16]);
    }

    #[test]
    fn luminance_takes_red_and_reads_back_with_zero_green() {
        let raw = store(TexFormat::L8, GL_RGBA, GL_UNSIGNED_BYTE, &[10, 20, 30, 40], 1).unwrap();
        assert_eq!(raw[0][0], 10);
        let layout = ClientLayout::tight(GL_RGBA, GL_UNSIGNED_BYTE, [1, 1, 1]).unwrap();
        let mut out = [0u8; 4];
        pack(TexFormat::L8, &raw, GL_RGBA, GL_UNSIGNED_BYTE, &layout, &mut out);
        assert_eq!(out, [10, 0, 0, 255]);
        assert_eq!(texels(TexFormat::L8, &raw), Texels::Unorm8(vec![[10, 10, 10, 255]]));
    }

    #[test]
    fn packed_client_types_unpack_by_fields() {
        // 5_6_5: R in the top five bits.
        let px = (0b10000u16 << 11 | 0b111111 << 5 | 0b00001).to_ne_bytes();
        let raw = store(TexFormat::Rgba8, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &px, 1).unwrap();
        assert_eq!(raw[0], [unorm_to_unorm(16, 5, 8), 255, 8, 255]);
    }

    #[test]
    fn packed_channels_widen_to_bytes_as_llvmpipe() {
        assert_eq!([widen8(1, 5), widen8(31, 5), widen8(16, 5)], [8, 255, 132]);
        assert_eq!([widen8(1, 3), widen8(5, 3), widen8(1, 2), widen8(1, 1), widen8(9, 4)], [36, 182, 85, 255, 153]);
        let raw = vec![[3, 40, 17, 0]];
        assert_eq!(texels(TexFormat::Rgb565, &raw), Texels::Unorm8(vec![[24, 162, 140, 255]]));
        assert_eq!(super::raw(TexFormat::Rgb565, &texels(TexFormat::Rgb565, &raw)), vec![[3, 40, 17, 0]]);
        let la = vec![[9, 0, 0, 1]];
        assert_eq!(texels(TexFormat::L4A4, &la), Texels::Unorm8(vec![[153, 153, 153, 17]]));
        assert_eq!(super::raw(TexFormat::L4A4, &texels(TexFormat::L4A4, &la)), la);
        assert_eq!(TexFormat::L4A4.slot_bits(), [4, 4, 4, 4]);
        assert_eq!(TexFormat::Rgb5A1.slot_bits(), [5, 5, 5, 1]);
        assert!(TexFormat::R3G3B2.is_unorm8() && !TexFormat::Rgb10A2.is_unorm8() && !TexFormat::Z16.is_unorm8());
    }

    #[test]
    fn half_floats_convert_exactly_and_round_to_even() {
        assert_eq!(
            [half_to_f32(0x3c00), half_to_f32(0xc000), half_to_f32(0x0001), half_to_f32(0x7bff)],
            [1.0, -2.0, 1.0 / 16777216.0, 65504.0]
        );
        assert_eq!(half_to_f32(0x8000).to_bits(), 0x8000_0000);
        assert!(half_to_f32(0x7e00).is_nan() && half_to_f32(0x7c00).is_infinite());
        // Every half converts to f32 and back unchanged (NaNs quieted).
        for h in 0..=u16::MAX {
            let back = f32_to_half(half_to_f32(h));
            let want = if h & 0x7c00 == 0x7c00 && h & 0x3ff != 0 { h | 0x200 } else { h };
            assert_eq!(back, want, "{h:#06x}");
        }
        // Ties to even: 1 + 2^−11 between 1 and 1 + 2^−10 goes down, 1 + 3·2^−11 up; overflow to infinity.
        assert_eq!(f32_to_half(1.0 + 1.0 / 2048.0), 0x3c00);
        assert_eq!(f32_to_half(1.0 + 3.0 / 2048.0), 0x3c02);
        assert_eq!(f32_to_half(65520.0), 0x7c00);
        assert_eq!(f32_to_half(65519.0), 0x7bff);
        assert_eq!(f32_to_half(1.0 / 33554432.0), 0, "2^−25 ties to 0");
        assert_eq!(f32_to_half(1.5 / 33554432.0), 1);
        // Client data: RGBA halves into RGBA8 as the floats they are (0.5 → 128, rounded half to even: 127.5).
        let px: Vec<u8> = [0x3800u16, 0x3c00, 0xbc00, 0x4000].iter().flat_map(|h| h.to_ne_bytes()).collect();
        assert_eq!(store(TexFormat::Rgba8, GL_RGBA, GL_HALF_FLOAT, &px, 1).unwrap(), vec![[128, 255, 0, 255]]);
    }

    #[test]
    fn texels_round_trip_to_raw() {
        for fmt in [TexFormat::Rgb5, TexFormat::Rgba16, TexFormat::La16, TexFormat::Rgb10A2, TexFormat::I8] {
            let raw: Raw = (0..50u32).map(|i| [i * 7 % 32, i % 32, i * 3 % 32, i % 2]).collect();
            let raw: Raw = raw
                .iter()
                .map(|v| {
                    let mut r = [0; 4];
                    for &(s, _) in fmt.channels() {
                        r[s] = v[s];
                    }
                    r
                })
                .collect();
            assert_eq!(super::raw(fmt, &texels(fmt, &raw)), raw, "{fmt:?}");
        }
    }

    #[test]
    fn layout_counts_alignment_skips_and_images() {
        let store = PixelStore { alignment: 8, skip_rows: 1, skip_pixels: 2, ..PixelStore::default() };
        let l = ClientLayout::new(&store, 2, [3, 2, 1], GL_RGB, GL_UNSIGNED_BYTE).unwrap();
        assert_eq!(l.row_stride, 16);
        assert_eq!(l.offset, 16 + 6);
        assert_eq!(l.extent, 16 + 6 + 16 + 9);
        let s3 = PixelStore { image_height: 4, skip_images: 1, ..PixelStore::default() };
        let l3 = ClientLayout::new(&s3, 3, [1, 2, 2], GL_ALPHA, GL_UNSIGNED_BYTE).unwrap();
        assert_eq!((l3.image_stride, l3.offset, l3.extent), (16, 16, 16 + 16 + 4 + 1));
    }

    #[test]
    fn mipmaps_are_llvmpipes_bilinear_blit() {
        // 2×2 → 1: lerp8 at weight 128 rounds each half up: ((1 + 0 + 1) >> 1 = 1, (2 + 1 + 1) >> 1 = 2) → 2.
        let raw: Raw = vec![[1, 0, 0, 0], [0, 0, 0, 0], [2, 0, 0, 0], [1, 0, 0, 0]];
        assert_eq!(downsample(TexFormat::L8, &raw, [2, 2, 1]), (vec![[2, 0, 0, 0]], [1, 1, 1]));
        // A box filter would give (1 + 0 + 2 + 1 + 2) / 4 = 1.
        // 3 → 1 samples the middle texel only (weight 0 after rounding: u·3·256 − 128 = 256).
        let row: Raw = vec![[10, 0, 0, 0], [21, 0, 0, 0], [4, 0, 0, 0]];
        assert_eq!(downsample(TexFormat::L8, &row, [3, 1, 1]), (vec![[21, 0, 0, 0]], [1, 1, 1]));
        assert_eq!(blit_coord(0, 1, 2), (0, 1, 128));
    }
}
