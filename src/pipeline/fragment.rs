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

/// Converts a colour to bytes: rint(clamp(c, 0, 1) · 255), NaN → 0.
#[inline]
pub fn to_unorm8(c: Vec4) -> [u8; 4] {
    c.to_array().map(|v| (saturate(v) * 255.0).round_ties_even() as u8)
}

/// Converts a depth to a buffer value in [0, max]: clamp to [0, 1], scale, round half to even (NaN → 0).
/// In f32 for 16- and 24-bit buffers, as llvmpipe; in f64 for 32 bits, which f32 cannot hold.
#[inline]
pub fn depth_to_fixed(z: f32, max: u32) -> u32 {
    let z = saturate(z);
    if max <= 0xFF_FFFF {
        (z * max as f32).round_ties_even() as u32
    } else {
        (z as f64 * max as f64).round_ties_even() as u32
    }
}

/// Processes the fragment of pixel (i, j) (y down from the top row).
#[inline]
pub fn shade(plan: &Plan, fb: &mut Framebuffer, s: &Setup, i: i32, j: i32) {
    let idx = (fb.height() - 1 - j as usize) * fb.width() + i as usize;
    let (fi, fj) = (i as f32, j as f32);
    if let Some(func) = plan.depth.func {
        let z = depth_to_fixed(s.z.at(fi, fj), plan.depth.max);
        if !func.passes(z, fb.depth[idx]) {
            return;
        }
        if plan.depth.write {
            fb.depth[idx] = z;
        }
    }
    if !plan.color_write {
        return;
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
