//! Antialiased points and lines (GL_POINT_SMOOTH, GL_LINE_SMOOTH; GL 1.5 §3.3.2, §3.4.3) as Mesa 22.3's llvmpipe
//! draws them: llvmpipe hands them to gallium's draw module, whose aapoint and aaline stages turn each point or
//! line into a rectangle of two triangles carrying a coverage varying, drawn with a fragment shader that scales
//! the fragment's alpha by the coverage it computes from that varying (`setup::CoverageKind`). With blending off,
//! as in softgl, the coverage shows only in the alpha written.
//!
//! * A point of size s (the per-vertex derived size under distance attenuation, else glPointSize clamped to
//!   [GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX]) becomes the square of radius r = s/2 (r = 1 for a non-attenuated
//!   size up to 2) around it, corners (x ∓ r, y ∓ r), varying (∓1, ∓1, k, 1) with k = 1 − 2/r + 1/r², triangles
//!   (v0, v1, v2) and (v0, v2, v3) counter-clockwise from the top left in y-down window coordinates.
//! * A segment a → b of width w (clamped to [1, 255]) becomes the rectangle half a pixel longer at each end and of
//!   half width hw = 1 (w ≤ 1) or w/2 + 1/2 around it, with the direction (c, s) = (cos θ, sin θ), θ =
//!   atan2(Δy, Δx) (the C library's atan2f, cosf and sinf, as the draw module: a segment of no length points
//!   along +x), its corners a + (−c/2 − hw·s, −s/2 + hw·c), a + (−c/2 + hw·s, −s/2 − hw·c), and likewise at b
//!   with +c/2, +s/2; the varying (∓hw, hw, ∓hl, hl) with hl = |Δ|/2 + 1/2, or |Δ| for a segment shorter than a
//!   pixel; triangles (v2, v1, v0) and (v3, v1, v2). The corners keep their end's depth, 1/w and colours (the
//!   colour gradient spreads over the longer rectangle). A stippled smooth line is cut first, measured by its
//!   Euclidean length (the state tracker's `line_rectangular`).
//!
//! This is Mesa 22.3's draw module; later releases changed the line's direction and short segments (and the
//! point's coverage), so the images are those of 22.3 only. The direction's bits come from the platform's libm,
//! like Mesa's: another C library could move a corner by an ulp.
//!
//! The triangles are set up as filled triangles (`setup::coverage_triangle`), so their fill rule, planes and
//! perspective-correct colours are llvmpipe's.

use super::setup::{self, CoverageKind, FlatColors, Setups};
use super::viewport::WindowVertex;
use crate::plan::Plan;
use crate::plan::slots::{COLOR, SPEC};
use glam::Vec4;

/// The two triangles of a smooth point at `v` of radius `radius`, onto `out`.
pub fn point<const N: usize>(plan: &Plan, v: &WindowVertex<N>, radius: f32, out: &mut Setups) {
    let k = 1.0 / radius;
    let k = 1.0 - 2.0 * k + k * k;
    let corner = |dx: f32, dy: f32| {
        let mut c = *v;
        c.window.x += dx * radius;
        c.window.y += dy * radius;
        (c, Vec4::new(dx, dy, k, 1.0))
    };
    let q = [corner(-1.0, -1.0), corner(1.0, -1.0), corner(1.0, 1.0), corner(-1.0, 1.0)];
    let flat = plan.flat.then_some((v.attrs[COLOR], v.attrs[SPEC]));
    for [a, b, c] in [[0, 1, 2], [0, 2, 3]] {
        triangle(plan, [&q[a], &q[b], &q[c]], CoverageKind::Point, flat, out);
    }
}

/// The radius of a smooth point of `size` pixels: half the size, or 1 for a size up to 2 that is not per vertex
/// (`draw_pipe_aapoint.c` takes the per-vertex size as it is).
pub fn point_radius(size: f32, per_vertex: bool) -> f32 {
    if !per_vertex && size <= 2.0 { 1.0 } else { 0.5 * size }
}

/// The two triangles of a smooth segment a → b of `width` pixels, onto `out`; `flat` the provoking vertex's
/// colours under flat shading.
pub fn line<const N: usize>(
    plan: &Plan,
    a: &WindowVertex<N>,
    b: &WindowVertex<N>,
    flat: Option<FlatColors>,
    out: &mut Setups,
) {
    let width = plan.line_width.clamp(1.0, crate::state::MAX_POINT_LINE_SIZE);
    let hw = if width <= 1.0 { 1.0 } else { 0.5 * width + 0.5 };
    let dx = b.window.x - a.window.x;
    let dy = b.window.y - a.window.y;
    // The direction through the C library's atan2f, cosf and sinf, as the draw module computes it (glibc's, here
    // and in Mesa: Rust's f32 functions call the platform's libm); a segment of no length points along +x.
    let angle = dy.atan2(dx);
    let (c, s) = (angle.cos(), angle.sin());
    let hl = 0.5 * (dx * dx + dy * dy).sqrt();
    // Segments shorter than a pixel take a half length of their length, so that their alpha goes to 0 with it.
    let hl = if hl < 0.5 { 2.0 * hl } else { hl + 0.5 };
    let tl = 0.5f32;
    // Each corner written as the draw module writes it: pos += (±t_l·c − ±t_w·s, ±t_l·s + ±t_w·c).
    let corner = |v: &WindowVertex<N>, l: f32, w: f32, tex: Vec4| {
        let mut p = *v;
        p.window.x += l * c - w * s;
        p.window.y += l * s + w * c;
        (p, tex)
    };
    let q = [
        corner(a, -tl, hw, Vec4::new(-hw, hw, -hl, hl)),
        corner(a, -tl, -hw, Vec4::new(hw, hw, -hl, hl)),
        corner(b, tl, hw, Vec4::new(-hw, hw, hl, hl)),
        corner(b, tl, -hw, Vec4::new(hw, hw, hl, hl)),
    ];
    for [x, y, z] in [[2, 1, 0], [3, 1, 2]] {
        triangle(plan, [&q[x], &q[y], &q[z]], CoverageKind::Line, flat, out);
    }
}

/// One triangle of corners `q` (window vertex and coverage varying).
fn triangle<const N: usize>(
    plan: &Plan,
    q: [&(WindowVertex<N>, Vec4); 3],
    kind: CoverageKind,
    flat: Option<FlatColors>,
    out: &mut Setups,
) {
    let v = q.map(|c| &c.0);
    let tex = q.map(|c| c.1);
    setup::coverage_triangle(v, tex, kind, flat, &setup::Params::of(plan), out);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::Framebuffer;
    use crate::state::State;
    use glam::Vec3;

    fn at(x: f32, y: f32) -> WindowVertex<4> {
        let mut attrs = [Vec4::ZERO; 4];
        attrs[COLOR] = Vec4::new(1.0, 0.5, 0.25, 0.5);
        WindowVertex { window: Vec3::new(x, y, 0.5), oow: 1.0, attrs, z64: 0.5 }
    }

    /// The coverage of every fragment of a primitive's triangles: (pixel, alpha factor, kept).
    fn coverage(out: &Setups) -> Vec<((i32, i32), f32, bool)> {
        let mut px = Vec::new();
        for s in &out.prims {
            let Some(setup::Extra::Coverage(c)) = s.extra.as_deref() else { panic!("no coverage") };
            for j in s.bbox[1]..s.bbox[3] {
                for i in s.bbox[0]..s.bbox[2] {
                    let inside =
                        s.edges[..s.n_edges as usize].iter().all(|e| e.dx * i as i64 + e.dy * j as i64 + e.c > 0);
                    if inside {
                        let (f, kept) = c.at(i as f32, j as f32);
                        px.push(((i, j), f, kept));
                    }
                }
            }
        }
        px
    }

    /// A point of size 7 at a pixel corner: 7×7 candidate pixels, 32 kept (6×6 less the corners), the ring keeping its alpha
    /// and the middle four brightened by (1 − d)/(1 − k) (the alpha factors Mesa 22.3 gives: 0.5 → 250/255).
    #[test]
    fn smooth_point_coverage() {
        let plan = Plan::build(&State::new(16, 16), &Framebuffer::new(16, 16, 24), &Default::default());
        let mut out = Setups::default();
        point(&plan, &at(8.0, 8.0), point_radius(7.0, false), &mut out);
        let px = coverage(&out);
        assert_eq!(px.len(), 49);
        let kept: Vec<_> = px.iter().filter(|p| p.2).collect();
        assert_eq!(kept.len(), 32);
        let middle = kept.iter().find(|p| p.0 == (8, 8)).unwrap().1;
        assert_eq!((0.5 * middle * 255.0).round(), 250.0);
        assert_eq!(kept.iter().find(|p| p.0 == (5, 7)).unwrap().1, 1.0);
    }

    /// A horizontal width-1 line along a pixel row boundary: two rows at half coverage, zero at the first pixel
    /// (half a pixel before the start), the rest full along the line.
    #[test]
    fn smooth_line_coverage() {
        let plan = Plan::build(&State::new(16, 12), &Framebuffer::new(16, 12, 24), &Default::default());
        let mut out = Setups::default();
        line(&plan, &at(2.0, 6.0), &at(14.0, 6.0), None, &mut out);
        let px = coverage(&out);
        assert!(px.iter().all(|p| p.2 && (p.0.1 == 5 || p.0.1 == 6)));
        assert_eq!(px.iter().filter(|p| p.0.0 == 1).map(|p| p.1).collect::<Vec<_>>(), [0.0, 0.0]);
        assert!(px.iter().filter(|p| (2..14).contains(&p.0.0)).all(|p| p.1 == 0.5));
    }
}
