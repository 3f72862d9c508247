//! The perspective division and viewport transformation (GL 1.5 §2.11.1): clip → window coordinates.
//!
//! Window coordinates here are llvmpipe's: y runs downwards from the top row of the framebuffer (OSMesa renders
//! window-system buffers upside down and flips when copying out), so y_win = FBH − y_GL. The transform is the one
//! llvmpipe's vertex shader applies, in f32 with one reciprocal of w and fused multiply-adds:
//! x = fma(x_c·(1/w), w/2, x_vp + w/2), y = fma(y_c·(1/w), −h/2, FBH − (y_vp + h/2)),
//! z = fma(z_c·(1/w), (f−n)/2, n + (f−n)/2). Vertices the clipper made use separate multiplies and adds, as
//! gallium's C clipper does. Under `Precision::Double` it runs in f64 on the f64 clip coordinates.

use super::clip::ClipVertex;
use crate::config::Precision;
use crate::plan::Plan;
use crate::plan::slots::FACED;
use glam::{DVec4, Vec3, Vec4};

/// A vertex in window coordinates, ready for setup, with room for `N` attribute slots (`plan::slots::Width`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindowVertex<const N: usize> {
    /// Window x, y (pixels; y downwards from the top of the framebuffer) and z (in the depth range).
    pub window: Vec3,
    /// 1 / w_c.
    pub oow: f32,
    /// The attribute slots of the clip vertex (`plan::slots`), the front colours in `COLOR` and `SPEC` (`back`
    /// swaps in the back ones).
    pub attrs: [Vec4; N],
    /// Window z in f64, for a 32-bit depth buffer (0 otherwise).
    pub z64: f64,
}

impl<const N: usize> Default for WindowVertex<N> {
    fn default() -> Self {
        WindowVertex { window: Vec3::ZERO, oow: 0.0, attrs: [Vec4::ZERO; N], z64: 0.0 }
    }
}

impl<const N: usize> WindowVertex<N> {
    /// The vertex with the slots of a back face in place of the front ones (`slots::FACED`).
    #[inline]
    pub fn back(&self) -> WindowVertex<N> {
        let mut w = *self;
        for s in 0..FACED {
            w.attrs[s] = self.attrs[s + FACED];
        }
        w
    }

    /// The vertex at t of the way to `b`, every component a + t·(b − a) in window space (gallium's
    /// `screen_interp`, for the pieces of a stippled line).
    #[inline]
    pub fn lerp(&self, b: &WindowVertex<N>, t: f32) -> WindowVertex<N> {
        let l = |x: f32, y: f32| x + t * (y - x);
        let window =
            Vec3::new(l(self.window.x, b.window.x), l(self.window.y, b.window.y), l(self.window.z, b.window.z));
        let attrs = std::array::from_fn(|s| {
            let (p, q) = (self.attrs[s], b.attrs[s]);
            Vec4::new(l(p.x, q.x), l(p.y, q.y), l(p.z, q.z), l(p.w, q.w))
        });
        let z64 = self.z64 + t as f64 * (b.z64 - self.z64);
        WindowVertex { window, oow: l(self.oow, b.oow), attrs, z64 }
    }

    /// The vertex with its depth moved by a polygon offset `dz` and saturated (the draw module's offset stage).
    #[inline]
    pub fn offset_depth(&self, dz: f32) -> WindowVertex<N> {
        let mut v = *self;
        v.window.z = super::saturate(self.window.z + dz);
        v.z64 = (self.z64 + dz as f64).clamp(0.0, 1.0);
        v
    }
}

/// The window position of clip coordinates `clip` (`clip64` in f64): (window x, y, z; 1/w; window z in f64).
/// Divides by w and applies the viewport as the vertex shader does (fused multiply-adds); the vertex stage
/// calls it once per vertex (`ClipVertex::win`).
#[inline(always)]
pub fn place(plan: &Plan, clip: Vec4, clip64: DVec4) -> (Vec3, f32, f64) {
    window_position(plan, clip, clip64, |c, s, t| c.mul_add(s, t))
}

/// `v` in window coordinates with separate multiplies and adds, as gallium's clipper maps the vertices it makes.
#[inline]
pub fn to_window_clipped<const N: usize>(plan: &Plan, v: &ClipVertex<N>) -> WindowVertex<N> {
    let (window, oow, z64) = window_position(plan, v.clip, v.clip64, |c, s, t| c * s + t);
    WindowVertex { window, oow, z64, ..v.win }
}

/// The window position of `clip`, with `map(ndc, scale, translate)` for each coordinate.
#[inline(always)]
fn window_position(plan: &Plan, clip: Vec4, clip64: DVec4, map: impl Fn(f32, f32, f32) -> f32) -> (Vec3, f32, f64) {
    let single = || {
        let oow = 1.0 / clip.w;
        let (s, t) = (plan.vp_scale, plan.vp_translate);
        (oow, Vec3::new(map(clip.x * oow, s.x, t.x), map(clip.y * oow, s.y, t.y), map(clip.z * oow, s.z, t.z)))
    };
    // With the f64 path: window coordinates in f64 from the f64 clip coordinates, all of them rounded once under
    // Precision::Double, only z (kept in f64) for a 32-bit depth buffer.
    match &plan.precise {
        None => {
            let (oow, window) = single();
            (window, oow, 0.0)
        }
        Some(p) => match p.precision {
            Precision::Double => {
                let w64 = (clip64.truncate() / clip64.w).mul_add(p.vp_scale, p.vp_translate);
                (w64.as_vec3(), (1.0 / clip64.w) as f32, w64.z)
            }
            Precision::Single => {
                let (oow, window) = single();
                (window, oow, clip64.z / clip64.w * p.vp_scale.z + p.vp_translate.z)
            }
        },
    }
}

/// Twice the signed area of a window-space triangle, positive when it is counter-clockwise in GL's window
/// coordinates (y up), i.e. clockwise in these y-down coordinates.
#[inline]
pub fn signed_area<const N: usize>(a: &WindowVertex<N>, b: &WindowVertex<N>, c: &WindowVertex<N>) -> f32 {
    let (a, b, c) = (a.window, b.window, c.window);
    (a.x - b.x) * (c.y - a.y) - (c.x - a.x) * (a.y - b.y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::Framebuffer;
    use crate::state::State;

    /// With a 32-bit depth buffer under Precision::Single, window z in f64 is z/w · (f − n)/2 + (n + f)/2 with a
    /// separate multiply and add (x and y keep Mesa's f32 bits).
    #[test]
    fn single_precision_f64_depth_is_unfused() {
        let mut state = State::new(8, 8);
        state.viewport.depth_range = [0.1, 0.7];
        let plan = Plan::build(&state, &Framebuffer::new(8, 8, 32), &Default::default());
        let p = plan.precise.unwrap();
        for (z, w) in [(0xbfd0c3e4u32, 0x40513f3cu32), (0xbfe26de4, 0x407d8e22), (0xbf6040c1, 0x3fe960c2)] {
            let clip = Vec4::new(0.0, 0.0, f32::from_bits(z), f32::from_bits(w));
            let clip64 = clip.as_dvec4();
            let want = clip64.z / clip64.w * p.vp_scale.z + p.vp_translate.z;
            assert_eq!(place(&plan, clip, clip64).2.to_bits(), want.to_bits());
        }
    }
}
