//! Per-fragment operations (GL 1.5 §4.1): depth test, depth write, colour mask, and the conversion of colours to
//! the 8-bit framebuffer.
//!
//! Colour conversion is Mesa's: rint(clamp(c, 0, 1)·255) in f32, ties to even, NaN to 0. Depth is window z clamped
//! to [0, 1], scaled to the buffer's range in f32 and rounded to nearest even, as llvmpipe stores it.

use super::saturate;
use super::setup::{self, Setup};
use crate::framebuffer::Framebuffer;
use crate::plan::Plan;
use glam::Vec4;

/// Rounds to the nearest integer, ties to even, for |v| < 2^51, by the float addition of 1.5·2^52 (so that it
/// costs two additions on every x86-64, where `round_ties_even` on f32 is a library call without SSE4.1).
#[inline(always)]
fn rne(v: f32) -> f64 {
    const MAGIC: f64 = 6755399441055744.0;
    (v as f64 + MAGIC) - MAGIC
}

/// Converts a colour to bytes: rint(clamp(c, 0, 1) · 255) with the product in f32, NaN → 0.
#[inline(always)]
pub fn to_unorm8(c: Vec4) -> [u8; 4] {
    c.to_array().map(|v| rne(saturate(v) * 255.0) as u8)
}

/// Converts a depth to a buffer value in [0, max]: clamp to [0, 1], scale, round half to even (NaN → 0).
/// In f32 for 16- and 24-bit buffers, as llvmpipe; in f64 for 32 bits, which f32 cannot hold.
#[inline(always)]
pub fn depth_to_fixed(z: f32, max: u32) -> u32 {
    let z = saturate(z);
    if max <= 0xFF_FFFF { rne(z * max as f32) as u32 } else { (z as f64 * max as f64).round_ties_even() as u32 }
}

/// Processes the fragments of pixels [i0, i1) of row `j` (y down from the top row).
#[inline]
pub fn span(plan: &Plan, fb: &mut Framebuffer, s: &Setup, j: i32, i0: i32, i1: i32) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the CPU supports FMA, checked just above; `span_fma` is `span_body` compiled with it, so that
        // `mul_add` becomes one instruction instead of a call to libm's fmaf. Results are identical (fused either
        // way); only the speed differs.
        #[allow(unsafe_code)]
        unsafe {
            span_fma(plan, fb, s, j, i0, i1)
        };
        return;
    }
    span_body(plan, fb, s, j, i0, i1)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma")]
fn span_fma(plan: &Plan, fb: &mut Framebuffer, s: &Setup, j: i32, i0: i32, i1: i32) {
    span_body(plan, fb, s, j, i0, i1)
}

#[inline(always)]
fn span_body(plan: &Plan, fb: &mut Framebuffer, s: &Setup, j: i32, i0: i32, i1: i32) {
    let width = fb.width();
    let row = (fb.height() - 1 - j as usize) * width;
    let fj = j as f32;
    let depth = plan.depth;
    for i in i0..i1 {
        let idx = row + i as usize;
        let fi = i as f32;
        if let Some(func) = depth.func {
            let z = depth_to_fixed(s.z.at(fi, fj), depth.max);
            if !func.passes(z, fb.depth[idx]) {
                continue;
            }
            if depth.write {
                fb.depth[idx] = z;
            }
        }
        if !plan.color_write {
            continue;
        }
        let c = to_unorm8(setup::color_at(s, fi, fj));
        let px = &mut fb.color[idx];
        match plan.color_mask {
            None => *px = c,
            Some(m) => {
                for k in 0..4 {
                    if m[k] {
                        px[k] = c[k];
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversion_rounds_half_to_even() {
        // 0.5 * 255 = 127.5 → 128 (even); NaN → 0; out of range clamps.
        assert_eq!(to_unorm8(Vec4::new(0.5, f32::NAN, 2.0, -1.0)), [128, 0, 255, 0]);
        assert_eq!(to_unorm8(Vec4::splat(1.5 / 255.0)), [2; 4]);
        assert_eq!(to_unorm8(Vec4::splat(2.5 / 255.0)), [2; 4]);
        assert_eq!(depth_to_fixed(1.0, 0xFF_FFFF), 0xFF_FFFF);
        assert_eq!(depth_to_fixed(f32::NAN, 0xFF_FFFF), 0);
        assert_eq!(depth_to_fixed(0.5, 0xFFFF_FFFF), 0x8000_0000);
    }
}
