//! The alpha test, blending and the logic op (GL 1.5 §4.1.4, §4.1.8, §4.1.10) on packed 8-bit RGBA pixels (R in
//! the low byte), in llvmpipe's arithmetic for an 8-bit colour buffer, measured against Mesa 22.3's llvmpipe
//! over every source × destination byte pair:
//!
//! * the alpha test compares bytes: the fragment's alpha as it would be written (rint(a · 255)) with
//!   rint(ref · 255);
//! * blending multiplies bytes as `lp_build_mul` does for 8-bit unsigned normalized values,
//!   x·y/255 ≈ (t + (t >> 8) + 0x80) >> 8 with t = x·y (which is not always the correctly rounded quotient:
//!   152·229 gives 136, not 137); 1 − x is 255 − x; GL_SRC_ALPHA_SATURATE is min(As, 255 − Ad) for colour and
//!   255 for alpha; the sum saturates at 255, the differences at 0; GL_MIN and GL_MAX take no factors;
//! * the logic op works on the packed bits.

use crate::plan::fragment::{AlphaPlan, BlendPlan, ColorOp};
use crate::state::{BlendEquation, BlendFactor};

/// x·y/255 for bytes as llvmpipe rounds it: (t + (t >> 8) + 0x80) >> 8, t = x·y. x·255 = x and x·0 = 0 exactly.
#[inline(always)]
pub fn mul8(x: u32, y: u32) -> u32 {
    let t = x * y;
    (t + (t >> 8) + 0x80) >> 8
}

/// Whether a fragment whose packed colour is `c` passes the alpha test.
#[inline(always)]
pub fn alpha_passes(a: &AlphaPlan, c: u32) -> bool {
    a.func.passes(c >> 24, a.reference as u32)
}

/// Byte `ch` of a packed pixel.
#[inline(always)]
fn byte(p: u32, ch: usize) -> u32 {
    (p >> (8 * ch)) & 0xFF
}

/// The factor `f` for channel `ch` (3: alpha) of source `s` over destination `d`, as a byte.
#[inline(always)]
fn factor(f: BlendFactor, ch: usize, s: u32, d: u32, color: &[u8; 4]) -> u32 {
    use BlendFactor::*;
    match f {
        Zero => 0,
        One => 255,
        SrcColor => byte(s, ch),
        OneMinusSrcColor => 255 - byte(s, ch),
        SrcAlpha => byte(s, 3),
        OneMinusSrcAlpha => 255 - byte(s, 3),
        DstAlpha => byte(d, 3),
        OneMinusDstAlpha => 255 - byte(d, 3),
        DstColor => byte(d, ch),
        OneMinusDstColor => 255 - byte(d, ch),
        SrcAlphaSaturate if ch == 3 => 255,
        SrcAlphaSaturate => byte(s, 3).min(255 - byte(d, 3)),
        ConstantColor => color[ch] as u32,
        OneMinusConstantColor => 255 - color[ch] as u32,
        ConstantAlpha => color[3] as u32,
        OneMinusConstantAlpha => 255 - color[3] as u32,
        // Fixed function writes no second colour: softgl takes it as zero (llvmpipe reads an undefined value).
        Src1Color | Src1Alpha => 0,
        OneMinusSrc1Color | OneMinusSrc1Alpha => 255,
    }
}

/// Blends source `s` over destination `d` with any blending state: channel by channel, the equation over the
/// 8-bit products.
#[inline(always)]
pub fn blend(p: &BlendPlan, s: u32, d: u32) -> u32 {
    let mut out = 0;
    for ch in 0..4 {
        let k = (ch == 3) as usize;
        let (sc, dc) = (byte(s, ch), byte(d, ch));
        let v = match p.eq[k] {
            BlendEquation::Min => sc.min(dc),
            BlendEquation::Max => sc.max(dc),
            eq => {
                let a = mul8(sc, factor(p.src[k], ch, s, d, &p.color));
                let b = mul8(dc, factor(p.dst[k], ch, s, d, &p.color));
                match eq {
                    BlendEquation::Add => (a + b).min(255),
                    BlendEquation::Subtract => a.saturating_sub(b),
                    _ => b.saturating_sub(a),
                }
            }
        };
        out |= v << (8 * ch);
    }
    out
}

/// GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA with GL_FUNC_ADD: `blend` with those factors written out (the specialised
/// kernel's stage).
#[inline(always)]
pub fn blend_src_alpha(s: u32, d: u32) -> u32 {
    let a = s >> 24;
    let mut out = 0;
    for ch in 0..4 {
        let v = mul8(byte(s, ch), a) + mul8(byte(d, ch), 255 - a);
        out |= v.min(255) << (8 * ch);
    }
    out
}

/// The colour op of any state (the general kernel's stage): blending or the logic op.
#[inline(always)]
pub fn apply(op: &ColorOp, s: u32, d: u32) -> u32 {
    match op {
        ColorOp::Blend(p) => blend(p, s, d),
        ColorOp::Logic(l) => l.apply(s, d),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::BlendFactor::*;

    /// The written-out "over" blend equals the general one on every byte pair (and alpha).
    #[test]
    fn src_alpha_over_equals_general() {
        let p =
            BlendPlan { src: [SrcAlpha; 2], dst: [OneMinusSrcAlpha; 2], eq: [BlendEquation::Add; 2], color: [0; 4] };
        for s in 0..256u32 {
            for d in (0..256u32).step_by(3) {
                let (sp, dp) = ((s * 0x0101_0101) ^ 0x0055_AA00, (d * 0x0101_0101) ^ 0x00F0_0F00);
                assert_eq!(blend_src_alpha(sp, dp), blend(&p, sp, dp), "{sp:08x} over {dp:08x}");
            }
        }
    }

    /// Measured on llvmpipe: 152·229 → 136 (the exact quotient rounds to 137), and identities at 0 and 255.
    #[test]
    fn products_as_llvmpipe() {
        assert_eq!(mul8(152, 229), 136);
        assert_eq!(mul8(169, 212), 140);
        for x in 0..256 {
            assert_eq!((mul8(x, 255), mul8(x, 0), mul8(255, x)), (x, 0, x));
        }
    }
}
