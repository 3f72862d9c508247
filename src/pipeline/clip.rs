//! Primitive clipping (GL 1.5 §2.12) in homogeneous clip coordinates, against the six planes of the view volume
//! −w ≤ x, y, z ≤ w, as gallium's draw module clips for llvmpipe.
//!
//! Polygons are clipped plane by plane (Sutherland–Hodgman) in the order x ≤ w, x ≥ −w, y ≤ w, y ≥ −w, z ≥ −w,
//! z ≤ w; each new vertex is interpolated from whichever end of the edge is nearer the plane (the outside vertex
//! when |d_out| < d_in, else the inside one), as Mesa 22.3's draw_pipe_clip.c does (the hit depths of selection
//! show the bits: c_tests/select_pick.c), so two triangles sharing an edge get the same new vertex on it. Lines move each clipped endpoint towards the other. Points are kept only
//! when inside. A primitive with a NaN coordinate is discarded.
//!
//! User clip planes (`plan::UserClip`, in clip coordinates: the eye plane times Mesa's inverse projection) join
//! as planes 6-13 after the view volume, as gallium orders them: outcode bits 6 + i, distance plane · clip as
//! `dot4` in f32 (in f64 on `clip64` under `Precision::Double`), the same interpolation from the outside vertex,
//! and the edge along a user plane kept as a boundary edge (gallium draws it in GL_LINE mode). With no user
//! plane enabled the view-volume paths run as before.
//!
//! Under `Precision::Double` polygons and lines are clipped in f64 on the f64 clip coordinates (`clip64`), with
//! the same plane order and, for polygons, the same direction (from the outside vertex); attributes are
//! interpolated in f32 by the f64 fractions.

use super::viewport::WindowVertex;
use crate::config::Precision;
use crate::plan::UserClip;
use crate::plan::slots::Slots;
use glam::{DVec4, Vec4};

/// A vertex after transformation and lighting: clip coordinates, and the vertex in window coordinates with the
/// attributes that are interpolated, as slots (`plan::slots`: the colours, the back colours, Phong's eye position
/// and normal), `N` of them (`plan::slots::Width`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClipVertex<const N: usize> {
    /// Clip coordinates (x, y, z, w).
    pub clip: Vec4,
    /// Clip coordinates in f64 when `Plan::precise` is set (see `Precise`); zero otherwise.
    pub clip64: DVec4,
    /// The attribute slots (`win.attrs`, at the indices of `plan::slots`: `COLOR`, `SPEC`, `BACK_COLOR`, ...;
    /// only the first `Slots::live` of the batch's layout are interpolated and read) and, for the vertices the
    /// vertex stage transforms, the window position (`viewport::place`, once per vertex however many primitives
    /// share it). The vertices the clipper makes carry a stale position until `viewport::to_window_clipped`.
    pub win: WindowVertex<N>,
    /// `outcode_all` of `clip` for the vertex stage's vertices (0 for the clipper's).
    pub code: u16,
}

// The window vertex and the two clip positions, and the outcode in a last 16 bytes: 160 bytes for 4 slots.
const _: () = assert!(std::mem::size_of::<ClipVertex<4>>() == 16 + 32 + std::mem::size_of::<WindowVertex<4>>() + 16);
const _: () = assert!(std::mem::size_of::<ClipVertex<4>>() == 160);

impl<const N: usize> Default for ClipVertex<N> {
    fn default() -> Self {
        ClipVertex { clip: Vec4::ZERO, clip64: DVec4::ZERO, win: WindowVertex::default(), code: 0 }
    }
}

impl<const N: usize> ClipVertex<N> {
    /// `self + t·(other − self)`, for the position and the live slots, with `t64` (t in f64) for `clip64`. The
    /// slots past `slots.live` keep `self`'s values (no stage reads them).
    #[inline]
    fn lerp(&self, other: &ClipVertex<N>, t: f32, t64: f64, slots: Slots) -> ClipVertex<N> {
        let mix = |a: Vec4, b: Vec4| a + (b - a) * t;
        let mut v = *self;
        v.clip = mix(self.clip, other.clip);
        for s in 0..slots.live.min(N) {
            v.win.attrs[s] = mix(self.win.attrs[s], other.win.attrs[s]);
        }
        v.clip64 = self.clip64 + (other.clip64 - self.clip64) * t64;
        v.code = 0;
        v
    }
}

/// Signed distances of `c` to the six clip planes; inside when ≥ 0.
#[inline]
fn distances(c: Vec4) -> [f32; 6] {
    [c.w - c.x, c.x + c.w, c.w - c.y, c.y + c.w, c.z + c.w, c.w - c.z]
}

/// A bit per plane that `c` is outside of.
#[inline]
pub fn outcode(c: Vec4) -> u8 {
    distances(c).iter().enumerate().fold(0, |m, (i, &d)| if d >= 0.0 { m } else { m | (1 << i) })
}

/// Whether a point primitive survives clipping: inside all six planes.
pub fn point_inside<const N: usize>(v: &ClipVertex<N>) -> bool {
    !v.clip.is_nan() && outcode(v.clip) == 0
}

/// Bits 6 + i: the planes of `user` that `c` is outside of (plane · c < 0, as the draw module's clip mask).
#[inline]
pub fn user_outcode(c: Vec4, user: &UserClip) -> u16 {
    let mut code = 0;
    for i in 0..user.planes.len() {
        if user.mask & (1 << i) != 0 && dot4(c, user.planes[i]) < 0.0 {
            code |= 1 << (6 + i);
        }
    }
    code
}

/// The view-volume outcode (bits 0-5) and the user planes' (bits 6-13); only the former when no user plane is
/// enabled.
#[inline(always)]
pub fn outcode_all(c: Vec4, user: &UserClip) -> u16 {
    let code = outcode(c) as u16;
    if user.mask == 0 { code } else { code | user_outcode(c, user) }
}

/// a · b in f32 from left to right, as gallium's `dot4` (no fused multiply-add).
#[inline]
fn dot4(a: Vec4, b: Vec4) -> f32 {
    a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w
}

/// The number of clip planes: the view volume's six, then the user planes.
const PLANES: usize = 6 + crate::state::MAX_CLIP_PLANES;

/// Signed distances to the view-volume planes and then the user planes (plane · c in clip coordinates; 1 for a
/// disabled user plane).
#[inline]
fn distances_all(c: Vec4, user: &UserClip) -> [f32; PLANES] {
    let d = distances(c);
    std::array::from_fn(|p| {
        if p < 6 {
            d[p]
        } else if user.mask & (1 << (p - 6)) != 0 {
            dot4(c, user.planes[p - 6])
        } else {
            1.0
        }
    })
}

/// `distances` in f64.
#[inline]
fn distances64(c: DVec4) -> [f64; 6] {
    [c.w - c.x, c.x + c.w, c.w - c.y, c.y + c.w, c.z + c.w, c.w - c.z]
}

/// `distances_all` in f64.
#[inline]
fn distances_all64(c: DVec4, user: &UserClip) -> [f64; PLANES] {
    let d = distances64(c);
    std::array::from_fn(|p| {
        if p < 6 {
            d[p]
        } else if user.mask & (1 << (p - 6)) != 0 {
            c.dot(user.planes64[p - 6])
        } else {
            1.0
        }
    })
}

/// Whether a point survives the user planes too.
#[inline]
pub fn point_inside_user<const N: usize>(v: &ClipVertex<N>, user: &UserClip) -> bool {
    point_inside(v) && (user.mask == 0 || user_outcode(v.clip, user) == 0)
}

/// Clips the polygon `input` (vertex index, whether the edge leaving that vertex is a boundary edge) against the
/// planes in `mask`, appending new vertices to `verts`. The result goes to `out`; `tmp` is scratch. Returns false
/// when nothing remains. Polygons with coordinates beyond `LONG` go to `clip_triangle_screen` or
/// `clip_polygon_scaled`, as do all polygons under `Precision::Double`.
#[allow(clippy::too_many_arguments)]
pub fn clip_polygon<const N: usize>(
    verts: &mut Vec<ClipVertex<N>>,
    input: &[(u32, bool)],
    mask: u16,
    user: &UserClip,
    precision: Precision,
    slots: Slots,
    out: &mut Vec<(u32, bool)>,
    tmp: &mut Vec<(u32, bool)>,
) -> bool {
    let long = input.iter().any(|&(i, _)| verts[i as usize].clip.abs().max_element() > LONG);
    // The screen-space clipper knows the view volume only.
    if long
        && mask < 1 << 6
        && let Some(r) = clip_triangle_screen(verts, input, precision, slots, out)
    {
        return r;
    }
    if long || precision == Precision::Double {
        return clip_polygon_scaled(verts, input, mask, user, precision, slots, out);
    }
    clip_polygon_f32(verts, input, mask, user, slots, out, tmp)
}

/// The clip coordinates the clipper works on: the f64 ones under `Precision::Double`, else the f32 ones.
#[inline]
fn position<const N: usize>(v: &ClipVertex<N>, precision: Precision) -> DVec4 {
    match precision {
        Precision::Double => v.clip64,
        Precision::Single => v.clip.as_dvec4(),
    }
}

/// The homogeneous 2D line through the projections of a and b: a × b on (x, y, w). Every product of two f32 is
/// exact in f64, so each component is the exact value rounded once.
#[inline]
fn line(a: DVec4, b: DVec4) -> glam::DVec3 {
    glam::DVec3::new(a.y * b.w - a.w * b.y, a.w * b.x - a.x * b.w, a.x * b.y - a.y * b.x)
}

/// Clips a triangle with huge coordinates whose vertices all have w > 0 in screen space instead of clip space:
/// the viewport square [−1, 1]² (normalized device coordinates) is cut by the triangle's three edges and its
/// near and far planes, each a half-plane given by homogeneous edge functions that stay exact where clip-space
/// interpolation between far vertices would cancel away every digit (Mesa's clipper loses such triangles from
/// 1e10 on). The corners of what remains become clip vertices through the triangle's homogeneous barycentric
/// weights β_i ∝ E_i(p): w = Σβ·w_i and attributes Σβ·a_i, so perspective-correct interpolation is kept.
/// None when the triangle is not of that kind (a w ≤ 0, NaN, or no area), for the other clippers.
fn clip_triangle_screen<const N: usize>(
    verts: &mut Vec<ClipVertex<N>>,
    input: &[(u32, bool)],
    precision: Precision,
    slots: Slots,
    out: &mut Vec<(u32, bool)>,
) -> Option<bool> {
    use glam::{DVec2, DVec3};
    if input.len() != 3 {
        return None;
    }
    let v: [ClipVertex<N>; 3] = std::array::from_fn(|k| verts[input[k].0 as usize]);
    let pos = v.map(|x| position(&x, precision));
    if pos.iter().any(|x| x.w <= 0.0 || !x.is_finite()) {
        return None;
    }
    // Edge functions E_i, zero on the edge opposite vertex i.
    let lines = [line(pos[1], pos[2]), line(pos[2], pos[0]), line(pos[0], pos[1])];
    let sign = lines[0].dot(pos[0].truncate().with_z(pos[0].w));
    if sign == 0.0 || !sign.is_finite() {
        return None;
    }
    let inside = |l: DVec3| if sign > 0.0 { l } else { -l };
    // Half-planes h·(p, 1) ≥ 0 and where each edge of the region comes from (Some(k): triangle edge k → k+1).
    let mut planes: Vec<(DVec3, Option<usize>)> =
        vec![(inside(lines[2]), Some(0)), (inside(lines[0]), Some(1)), (inside(lines[1]), Some(2))];
    // Near and far: Σ E_i·(w_i ± z_i) ≥ 0, as Σ E_i·V_i is the clip-space point over p.
    for sgn in [1.0, -1.0] {
        let h = (0..3).fold(DVec3::ZERO, |acc, i| acc + lines[i] * (pos[i].w + sgn * pos[i].z));
        planes.push((inside(h), None));
    }
    let e = |h: DVec3, p: DVec2| h.x * p.x + h.y * p.y + h.z;
    // The viewport square, counter-clockwise; each corner carries the source of the edge leaving it.
    let mut poly: Vec<(DVec2, Option<usize>)> =
        [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)].iter().map(|&(x, y)| (DVec2::new(x, y), None)).collect();
    for (h, src) in planes {
        let mut next = Vec::with_capacity(poly.len() + 1);
        for k in 0..poly.len() {
            let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
            let (da, db) = (e(h, a.0), e(h, b.0));
            if da >= 0.0 {
                next.push(a);
            }
            if (da >= 0.0) != (db >= 0.0) {
                let p = a.0 + (b.0 - a.0) * (da / (da - db));
                // Leaving: the next edge runs along this half-plane's line. Entering: the rest of a's edge.
                next.push((p, if da >= 0.0 { src } else { a.1 }));
            }
        }
        if next.len() < 3 {
            return Some(false);
        }
        poly = next;
    }
    out.clear();
    for (p, src) in poly {
        let c = DVec3::new(e(lines[0], p), e(lines[1], p), e(lines[2], p));
        let beta = c / (c.x + c.y + c.z);
        let mix4 = |s: usize| {
            let f = |x: &ClipVertex<N>| x.win.attrs[s].as_dvec4();
            (f(&v[0]) * beta.x + f(&v[1]) * beta.y + f(&v[2]) * beta.z).as_vec4()
        };
        let w = (0..3).map(|i| beta[i] * pos[i].w).sum::<f64>();
        let z = (0..3).map(|i| beta[i] * pos[i].z).sum::<f64>();
        let clip = glam::DVec4::new(p.x * w, p.y * w, z, w);
        let clip64 = match precision {
            Precision::Double => clip,
            Precision::Single => (0..3).map(|i| v[i].clip64 * beta[i]).sum(),
        };
        let mut win = v[0].win;
        for (s, a) in win.attrs.iter_mut().enumerate().take(slots.live) {
            *a = mix4(s);
        }
        verts.push(ClipVertex { clip: clip.as_vec4(), clip64, win, code: 0 });
        let flag = src.is_some_and(|k| input[k].1);
        out.push(((verts.len() - 1) as u32, flag));
    }
    Some(true)
}

/// One vertex of `clip_polygon_scaled`: scaled homogeneous coordinates p = λ·(the vertex), λ, and the vertex's
/// attributes.
#[derive(Clone, Copy)]
struct Scaled<const N: usize> {
    p: glam::DVec4,
    lambda: f64,
    v: ClipVertex<N>,
    flag: bool,
    index: Option<u32>,
}

/// Sutherland–Hodgman for polygons with huge coordinates (up to f32::MAX), where f32 or even f64 interpolation
/// between far vertices loses everything to cancellation (Mesa's clipper draws nothing at 1e38). Each vertex is
/// first scaled by a positive factor so that its largest coordinate is 1 (the same projective point), the planes
/// are applied in f64 to the scaled points, and each new vertex is taken back to the unscaled homogeneous form
/// that perspective-correct interpolation needs: P = (1−t)·A + t·B with t = t'·λ_B / ((1−t')·λ_A + t'·λ_B).
fn clip_polygon_scaled<const N: usize>(
    verts: &mut Vec<ClipVertex<N>>,
    input: &[(u32, bool)],
    mask: u16,
    user: &UserClip,
    precision: Precision,
    slots: Slots,
    out: &mut Vec<(u32, bool)>,
) -> bool {
    let dist = |p: glam::DVec4, plane: usize| match plane {
        0 => p.w - p.x,
        1 => p.x + p.w,
        2 => p.w - p.y,
        3 => p.y + p.w,
        4 => p.z + p.w,
        5 => p.w - p.z,
        // Scaling by λ > 0 keeps the sign of plane · p.
        _ => p.dot(user.planes64[plane - 6]),
    };
    let mut poly: Vec<Scaled<N>> = input
        .iter()
        .map(|&(i, flag)| {
            let v = verts[i as usize];
            let p = position(&v, precision);
            let lambda = 1.0 / p.abs().max_element().max(f64::MIN_POSITIVE);
            Scaled { p: p * lambda, lambda, v, flag, index: Some(i) }
        })
        .collect();
    for plane in 0..PLANES {
        if mask & (1 << plane) == 0 {
            continue;
        }
        let mut next = Vec::with_capacity(poly.len() + 2);
        for k in 0..poly.len() {
            let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
            let (da, db) = (dist(a.p, plane), dist(b.p, plane));
            if da >= 0.0 {
                next.push(a);
            }
            if (da >= 0.0) != (db >= 0.0) {
                // From the outside vertex towards the inside one, as gallium's clipper goes, so that two polygons
                // sharing the edge make the same vertex on it, to the bit.
                let (o, i, d_o, d_i) = if da < 0.0 { (a, b, da, db) } else { (b, a, db, da) };
                let t_s = d_o / (d_o - d_i);
                let p = o.p + (i.p - o.p) * t_s;
                let mu = (1.0 - t_s) * o.lambda + t_s * i.lambda;
                let t = t_s * i.lambda / mu;
                // Single (a 32-bit depth buffer's f64 depth): the f32 fraction, as the attributes take it.
                let t64 = if precision == Precision::Double { t } else { t as f32 as f64 };
                let mut v = o.v.lerp(&i.v, t as f32, t64, slots);
                v.clip = (p / mu).as_vec4();
                if precision == Precision::Double {
                    v.clip64 = p / mu;
                }
                // Leaving: the next edge runs along the clip plane (a boundary edge for a user plane, as gallium
                // draws it). Entering: the rest of the original edge.
                let flag = if da >= 0.0 { plane >= 6 } else { a.flag };
                // Rescale the new point to unit size again.
                let s = 1.0 / p.abs().max_element().max(f64::MIN_POSITIVE);
                next.push(Scaled { p: p * s, lambda: mu * s, v, flag, index: None });
            }
        }
        if next.len() < 3 {
            return false;
        }
        poly = next;
    }
    out.clear();
    for s in poly {
        let idx = match s.index {
            Some(i) => i,
            None => {
                verts.push(s.v);
                (verts.len() - 1) as u32
            }
        };
        out.push((idx, s.flag));
    }
    true
}

/// Sutherland–Hodgman in f32, as gallium's draw module clips (Mesa's bits).
fn clip_polygon_f32<const N: usize>(
    verts: &mut Vec<ClipVertex<N>>,
    input: &[(u32, bool)],
    mask: u16,
    user: &UserClip,
    slots: Slots,
    out: &mut Vec<(u32, bool)>,
    tmp: &mut Vec<(u32, bool)>,
) -> bool {
    out.clear();
    out.extend_from_slice(input);
    for plane in 0..PLANES {
        if mask & (1 << plane) == 0 {
            continue;
        }
        std::mem::swap(out, tmp);
        out.clear();
        let n = tmp.len();
        for k in 0..n {
            let (i, flag) = tmp[k];
            let (j, _) = tmp[(k + 1) % n];
            let (vi, vj) = (verts[i as usize], verts[j as usize]);
            let (di, dj) = if plane < 6 {
                (distances(vi.clip)[plane], distances(vj.clip)[plane])
            } else {
                let p = user.planes[plane - 6];
                (dot4(vi.clip, p), dot4(vj.clip, p))
            };
            let (in_i, in_j) = (di >= 0.0, dj >= 0.0);
            if in_i {
                out.push((i, flag));
            }
            if in_i != in_j {
                // From the end nearer the plane, as gallium's clipper: out + t·(in − out), t = d_out / (d_out − d_in)
                // when |d_out| < d_in, else in + t·(out − in), t = d_in / (d_in − d_out) (and from the other end
                // for long edges, see `far_lerp`).
                let (o, io, d_o, d_i) = if in_i { (&vj, &vi, dj, di) } else { (&vi, &vj, di, dj) };
                let new = if -d_o < d_i {
                    far_lerp(o, io, d_o / (d_o - d_i), d_i / (d_i - d_o), slots)
                } else {
                    far_lerp(io, o, d_i / (d_i - d_o), d_o / (d_o - d_i), slots)
                };
                verts.push(new);
                let idx = (verts.len() - 1) as u32;
                // Leaving: the next edge runs along the clip plane (a boundary edge for a user plane, as gallium
                // draws it). Entering: the rest of the original edge.
                out.push((idx, if in_i { plane >= 6 } else { flag }));
            }
        }
        if out.len() < 3 {
            return false;
        }
    }
    true
}

/// Segments longer than this (in clip units) are clipped from whichever end keeps the precision (`far_lerp`).
const LONG: f32 = 1.0e4;

/// The point a fraction `t` of the way from `a` to `b`, where `u` = 1 − t computed on its own: as gallium
/// interpolates (`a + t·(b − a)`), except on long segments with t > 1/2, where the error of t times the length
/// would swamp the result and it is computed from the other end instead (`b + u·(a − b)`). Below `LONG` this
/// gives Mesa's bits; beyond, Mesa's clipper loses the primitive (it draws nothing for a line to x = 1e10).
#[inline]
fn far_lerp<const N: usize>(a: &ClipVertex<N>, b: &ClipVertex<N>, t: f32, u: f32, slots: Slots) -> ClipVertex<N> {
    if t > 0.5 && (b.clip - a.clip).abs().max_element() > LONG {
        b.lerp(a, u, u as f64, slots)
    } else {
        a.lerp(b, t, t as f64, slots)
    }
}

/// Where a segment with signed plane distances `da` at a and `db` at b enters and leaves the view volume, each
/// crossing as a fraction from a (s) and, computed apart, from b (u = 1 − s): ((s, u) of the entry, (s, u) of the
/// exit). None when nothing remains: the segment leaves before it enters (Mesa: t0 + t1 ≥ 1), compared from the
/// end where the fractions are small and so precise. In f32 (Mesa's bits) or f64.
fn crossings<T, const N: usize>(da: [T; N], db: [T; N]) -> Option<((T, T), (T, T))>
where
    T: Copy + PartialOrd + From<f32> + std::ops::Sub<Output = T> + std::ops::Div<Output = T>,
{
    let (zero, one, half) = (T::from(0.0), T::from(1.0), T::from(0.5));
    let (mut enter, mut exit) = ((zero, one), (one, zero));
    for p in 0..N {
        let (s, u) = (da[p] / (da[p] - db[p]), db[p] / (db[p] - da[p]));
        if da[p] < zero && s > enter.0 {
            enter = (s, u);
        }
        if db[p] < zero && u > exit.1 {
            exit = (s, u);
        }
    }
    let empty = if enter.0 < half || exit.0 < half { enter.0 >= exit.0 } else { exit.1 >= enter.1 };
    (!empty).then_some((enter, exit))
}

/// Clips the segment a-b; None when nothing remains.
pub fn clip_line<const N: usize>(
    a: ClipVertex<N>,
    b: ClipVertex<N>,
    user: &UserClip,
    precision: Precision,
    slots: Slots,
) -> Option<(ClipVertex<N>, ClipVertex<N>)> {
    if precision == Precision::Double {
        return clip_line_f64(a, b, user, slots);
    }
    if a.clip.is_nan() || b.clip.is_nan() {
        return None;
    }
    if user.mask != 0 {
        return clip_line_user(a, b, user, slots);
    }
    let (ca, cb) = (outcode(a.clip), outcode(b.clip));
    if ca & cb != 0 {
        return None;
    }
    if ca | cb == 0 {
        return Some((a, b));
    }
    let (enter, exit) = crossings(distances(a.clip), distances(b.clip))?;
    let na = if ca != 0 { far_lerp(&a, &b, enter.0, enter.1, slots) } else { a };
    let nb = if cb != 0 { far_lerp(&b, &a, exit.1, exit.0, slots) } else { b };
    Some((na, nb))
}

/// `clip_line` against the view volume and the user planes together, in f32 (gallium's draw module: each plane
/// in the clip mask moves the entry or the exit parameter, plane · clip as `dot4`).
fn clip_line_user<const N: usize>(
    a: ClipVertex<N>,
    b: ClipVertex<N>,
    user: &UserClip,
    slots: Slots,
) -> Option<(ClipVertex<N>, ClipVertex<N>)> {
    let (ca, cb) = (outcode_all(a.clip, user), outcode_all(b.clip, user));
    if ca & cb != 0 {
        return None;
    }
    if ca | cb == 0 {
        return Some((a, b));
    }
    let (enter, exit) = crossings(distances_all(a.clip, user), distances_all(b.clip, user))?;
    let na = if ca != 0 { far_lerp(&a, &b, enter.0, enter.1, slots) } else { a };
    let nb = if cb != 0 { far_lerp(&b, &a, exit.1, exit.0, slots) } else { b };
    Some((na, nb))
}

/// `clip_line` in f64 on `clip64` (`Precision::Double`). Each crossing is kept as a fraction from a (s) and,
/// computed apart, from b (u = 1 − s), and each new end is interpolated from the nearer original end, so that a
/// segment to x = 1e38 keeps its digits near the view.
fn clip_line_f64<const N: usize>(
    a: ClipVertex<N>,
    b: ClipVertex<N>,
    user: &UserClip,
    slots: Slots,
) -> Option<(ClipVertex<N>, ClipVertex<N>)> {
    let dist = distances64;
    let (pa, pb) = (a.clip64, b.clip64);
    if pa.is_nan() || pb.is_nan() {
        return None;
    }
    let crossed = if user.mask == 0 {
        let (da, db) = (dist(pa), dist(pb));
        if (0..6).any(|p| da[p] < 0.0 && db[p] < 0.0) {
            return None;
        }
        crossings(da, db)
    } else {
        let (da, db) = (distances_all64(pa, user), distances_all64(pb, user));
        if (0..PLANES).any(|p| da[p] < 0.0 && db[p] < 0.0) {
            return None;
        }
        crossings(da, db)
    };
    let (enter, exit) = crossed?;
    // The point a fraction s from a (u from b), from whichever end it is nearer.
    let at = |(s, u): (f64, f64)| {
        let mut v = if s <= 0.5 { a.lerp(&b, s as f32, s, slots) } else { b.lerp(&a, u as f32, u, slots) };
        v.clip = v.clip64.as_vec4();
        v
    };
    let na = if enter.0 > 0.0 { at(enter) } else { a };
    let nb = if exit.1 > 0.0 { at(exit) } else { b };
    Some((na, nb))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::slots::SLOTS;

    const ALL: Slots = Slots { live: SLOTS };
    const U: UserClip = UserClip { mask: 0, planes: [Vec4::ZERO; 8], planes64: [DVec4::ZERO; 8] };

    fn v(x: f32, y: f32, z: f32, w: f32) -> ClipVertex<SLOTS> {
        let clip = Vec4::new(x, y, z, w);
        let mut attrs = [Vec4::ZERO; SLOTS];
        attrs[crate::plan::slots::COLOR] = Vec4::ONE;
        ClipVertex { clip, clip64: clip.as_dvec4(), win: WindowVertex { attrs, ..Default::default() }, code: 0 }
    }

    #[test]
    fn near_plane_cuts_triangle_into_quad() {
        for precision in [Precision::Single, Precision::Double] {
            near_plane_cut(precision);
        }
    }

    fn near_plane_cut(precision: Precision) {
        let mut verts = vec![v(0.0, 0.0, -2.0, 1.0), v(0.5, 0.0, 0.0, 1.0), v(0.0, 0.5, 0.0, 1.0)];
        let (mut out, mut tmp) = (Vec::new(), Vec::new());
        let mask = verts.iter().fold(0, |m, v| m | outcode(v.clip));
        assert!(clip_polygon(
            &mut verts,
            &[(0, true), (1, true), (2, true)],
            mask as u16,
            &U,
            precision,
            ALL,
            &mut out,
            &mut tmp
        ));
        assert_eq!(out.len(), 4);
        for &(i, _) in &out {
            let c = verts[i as usize].clip;
            assert!(c.z >= -c.w - 1e-6);
        }
        // The edge along the near plane is not a boundary edge.
        assert_eq!(out.iter().filter(|e| !e.1).count(), 1);
    }

    #[test]
    fn behind_the_eye_is_dropped_and_lines_clip() {
        for precision in [Precision::Single, Precision::Double] {
            behind_and_lines(precision);
        }
    }

    fn behind_and_lines(precision: Precision) {
        let mut verts = vec![v(0.0, 0.0, 0.0, -1.0), v(1.0, 0.0, 0.0, -1.0), v(0.0, 1.0, 0.0, -1.0)];
        let (mut out, mut tmp) = (Vec::new(), Vec::new());
        assert!(!clip_polygon(
            &mut verts,
            &[(0, true), (1, true), (2, true)],
            0x3F,
            &U,
            precision,
            ALL,
            &mut out,
            &mut tmp
        ));
        let (a, b) = clip_line(v(-3.0, 0.0, 0.0, 1.0), v(0.5, 0.0, 0.0, 1.0), &U, precision, ALL).unwrap();
        assert!((a.clip.x + 1.0).abs() < 1e-6 && b.clip.x == 0.5);
        assert!(clip_line(v(2.0, 0.0, 0.0, 1.0), v(3.0, 0.0, 0.0, 1.0), &U, precision, ALL).is_none());
        assert!(clip_line(v(f32::NAN, 0.0, 0.0, 1.0), v(0.0, 0.0, 0.0, 1.0), &U, precision, ALL).is_none());
    }

    /// A user plane (x ≥ 0.25 here, in clip coordinates) cuts polygons and lines and drops points, in f32 and
    /// in f64; the edge along it is a boundary edge.
    #[test]
    fn user_planes_clip_with_the_view_volume() {
        let mut user = U;
        user.mask = 1 << 2;
        user.planes[2] = Vec4::new(1.0, 0.0, 0.0, -0.25);
        user.planes64[2] = user.planes[2].as_dvec4();
        for precision in [Precision::Single, Precision::Double] {
            let mut verts = vec![v(-0.5, -0.5, 0.0, 1.0), v(0.5, -0.5, 0.0, 1.0), v(0.0, 0.5, 0.0, 1.0)];
            let (mut out, mut tmp) = (Vec::new(), Vec::new());
            let mask = verts.iter().fold(0, |m, v| m | outcode_all(v.clip, &user));
            assert_eq!(mask, 1 << 8);
            let input = [(0, true), (1, true), (2, true)];
            assert!(clip_polygon(&mut verts, &input, mask, &user, precision, ALL, &mut out, &mut tmp));
            assert_eq!(out.len(), 3);
            assert!(out.iter().all(|&(i, _)| verts[i as usize].clip.x >= 0.25 - 1e-6));
            assert!(out.iter().all(|e| e.1));
            let (a, b) = clip_line(v(-0.5, 0.0, 0.0, 1.0), v(0.5, 0.0, 0.0, 1.0), &user, precision, ALL).unwrap();
            assert!((a.clip.x - 0.25).abs() < 1e-6 && b.clip.x == 0.5);
            assert!(clip_line(v(-0.5, 0.0, 0.0, 1.0), v(0.2, 0.0, 0.0, 1.0), &user, precision, ALL).is_none());
        }
        assert!(!point_inside_user(&v(0.2, 0.0, 0.0, 1.0), &user));
        assert!(point_inside_user(&v(0.3, 0.0, 0.0, 1.0), &user));
    }
}
