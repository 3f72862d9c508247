//! Coordinate transformation (GL 1.5 §2.11): object → clip coordinates, and the colour each vertex carries on.
//!
//! Without lighting, clip = (P · MV) · object with the product taken once per batch in f32, as Mesa's
//! fixed-function vertex program does; under `Precision::Double`, P · MV of the f64 stacks applied in f64 to the
//! positions as given. The colour is the current colour clamped to [0, 1] (§2.14.6, colour clamping), with NaN
//! becoming 0 as Mesa's clamp does.

use super::clip::ClipVertex;
use super::saturate;
use super::vertex::{Vertex, VertexExtra};
use super::viewport::WindowVertex;
use crate::config::Precision;
use crate::plan::slots::{BACK_COLOR, COLOR, FOG, POINT_SIZE, SPEC};
use crate::plan::texturing::TexturePlan;
use crate::plan::{FogSource, Plan};
use glam::{DVec4, Mat4, Vec3, Vec4};

/// Clamps each component to [0, 1]; NaN becomes 0 (`max` drops NaN).
#[inline]
pub fn clamp_color(c: Vec4) -> Vec4 {
    Vec4::new(saturate(c.x), saturate(c.y), saturate(c.z), saturate(c.w))
}

/// `m · v` with each row summed left to right (x, y, z, w), as a DP4 in Mesa's vertex program.
#[inline]
pub fn transform_point(m: &Mat4, v: Vec4) -> Vec4 {
    let (c0, c1, c2, c3) = (m.x_axis, m.y_axis, m.z_axis, m.w_axis);
    Vec4::new(
        c0.x * v.x + c1.x * v.y + c2.x * v.z + c3.x * v.w,
        c0.y * v.x + c1.y * v.y + c2.y * v.z + c3.y * v.w,
        c0.z * v.x + c1.z * v.y + c2.z * v.z + c3.z * v.w,
        c0.w * v.x + c1.w * v.y + c2.w * v.z + c3.w * v.w,
    )
}

/// Transforms `verts` (starting at index `start` of the batch) into `out` (as long as `verts`): clip position, its
/// outcode and window position (computed here once per vertex rather than once per primitive using it), and
/// the clamped current colour as front and back colour (slots `COLOR` and `BACK_COLOR`, the others zero; lighting,
/// when enabled, overwrites the colours), and the derived point size under distance attenuation (its eye z in f64
/// under `Precision::Double`). With `Plan::precise`, also the clip position in f64, from `verts64` (the batch's
/// positions as given) under `Precision::Double`. Under GL_COLOR_SUM without lighting, the clamped secondary
/// colour from `extras` in slot `SPEC`; under GL_FOG, the fog coordinate in slot `FOG` (`fog_coordinate`).
#[inline(always)]
pub fn run_range<const N: usize>(
    plan: &Plan,
    verts: &[Vertex],
    verts64: &[DVec4],
    extras: &[VertexExtra],
    start: usize,
    out: &mut [ClipVertex<N>],
) {
    // Tested once per range rather than per vertex.
    let reads_extras = plan.color_sum || plan.fog.is_some() || plan.texture.is_some();
    // The common case, eight vertices at a time: f32 positions, nothing read besides position and colour.
    let mut done = 0;
    if plan.precise.is_none() && plan.point_attenuation.is_none() && !reads_extras && plan.user_clip.mask == 0 {
        for (v, o) in verts.chunks_exact(W).zip(out.chunks_exact_mut(W)) {
            run8(plan, v, o);
        }
        done = verts.len() / W * W;
    }
    for (k, (v, o)) in verts.iter().zip(out.iter_mut()).enumerate().skip(done) {
        let color = clamp_color(v.color);
        // The position as given under `Precision::Double`.
        let mut object64 = None;
        let (clip, clip64) = match &plan.precise {
            None => (transform_point(&plan.mvp, v.object), DVec4::ZERO),
            Some(p) if p.precision == Precision::Double => {
                let o = verts64.get(start + k).copied().unwrap_or(v.object.as_dvec4());
                object64 = Some(o);
                let c = p.mvp * o;
                (c.as_vec4(), c)
            }
            Some(p) => (transform_point(&plan.mvp, v.object), p.mvp * v.object.as_dvec4()),
        };
        let mut attrs = [Vec4::ZERO; N];
        attrs[COLOR] = color;
        attrs[BACK_COLOR] = color;
        if let Some(a) = &plan.point_attenuation {
            let size = object64.map_or_else(|| a.size(v.object), |o| a.size64(o));
            attrs[POINT_SIZE] = Vec4::new(size, 0.0, 0.0, 0.0);
        }
        if reads_extras {
            let x = extras.get(start + k).copied().unwrap_or_default();
            if let Some(t) = &plan.texture {
                texture_coordinates(plan, t, v, &x, &mut attrs);
            }
            if plan.color_sum {
                attrs[SPEC] = clamp_color(x.secondary.truncate().extend(0.0));
            }
            if let Some(src) = &plan.fog {
                let object64 = object64.or_else(|| verts64.get(start + k).copied());
                attrs[FOG] = Vec4::new(fog_coordinate(src, v.object, object64, x.fog), 0.0, 0.0, 0.0);
            }
        }
        let (window, oow, z64) = super::viewport::place(plan, clip, clip64);
        let code = super::clip::outcode_all(clip, &plan.user_clip);
        *o = ClipVertex { clip, clip64, win: WindowVertex { window, oow, attrs, z64 }, code };
    }
}

/// The lanes of `run8`.
const W: usize = 8;

/// `run_range`'s records for eight vertices without f64 positions, point attenuation, extras or user clip
/// planes: each lane the same operations as the scalar path (`transform_point`'s row sums left to right, the
/// viewport's fused multiply-adds, `outcode`'s comparisons, `clamp_color`), written over the lanes so that they
/// compile to vector instructions.
#[inline(always)]
fn run8<const N: usize>(plan: &Plan, verts: &[Vertex], out: &mut [ClipVertex<N>]) {
    let mut o = [[0.0f32; W]; 4];
    for (k, v) in verts.iter().take(W).enumerate() {
        (o[0][k], o[1][k], o[2][k], o[3][k]) = (v.object.x, v.object.y, v.object.z, v.object.w);
    }
    let m = &plan.mvp;
    let (c0, c1, c2, c3) = (m.x_axis, m.y_axis, m.z_axis, m.w_axis);
    let row = |a: f32, b: f32, c: f32, d: f32| {
        let mut r = [0.0f32; W];
        for k in 0..W {
            r[k] = a * o[0][k] + b * o[1][k] + c * o[2][k] + d * o[3][k];
        }
        r
    };
    let (x, y, z, w) = (
        row(c0.x, c1.x, c2.x, c3.x),
        row(c0.y, c1.y, c2.y, c3.y),
        row(c0.z, c1.z, c2.z, c3.z),
        row(c0.w, c1.w, c2.w, c3.w),
    );
    let (sc, tr) = (plan.vp_scale, plan.vp_translate);
    let (mut oow, mut win, mut code) = ([0.0f32; W], [[0.0f32; W]; 3], [0u16; W]);
    for k in 0..W {
        oow[k] = 1.0 / w[k];
        win[0][k] = (x[k] * oow[k]).mul_add(sc.x, tr.x);
        win[1][k] = (y[k] * oow[k]).mul_add(sc.y, tr.y);
        win[2][k] = (z[k] * oow[k]).mul_add(sc.z, tr.z);
        // `clip::outcode`: a bit per plane the position is outside of (NaN: outside).
        let d = [w[k] - x[k], x[k] + w[k], w[k] - y[k], y[k] + w[k], z[k] + w[k], w[k] - z[k]];
        let mut c = 0u16;
        for (i, d) in d.iter().enumerate() {
            c |= if *d >= 0.0 { 0 } else { 1 << i };
        }
        code[k] = c;
    }
    for (k, (v, r)) in verts.iter().zip(out.iter_mut()).enumerate() {
        let color = clamp_color(v.color);
        let mut attrs = [Vec4::ZERO; N];
        attrs[COLOR] = color;
        attrs[BACK_COLOR] = color;
        *r = ClipVertex {
            clip: Vec4::new(x[k], y[k], z[k], w[k]),
            clip64: DVec4::ZERO,
            win: WindowVertex { window: Vec3::new(win[0][k], win[1][k], win[2][k]), oow: oow[k], attrs, z64: 0.0 },
            code: code[k],
        };
    }
}

/// The texturing units' coordinates of vertex `v` into their slots (GL 1.5 §2.11.4, §2.11.2): generated where
/// glTexGen says, else the vertex's, then times the unit's texture matrix.
#[inline(always)]
fn texture_coordinates<const N: usize>(
    plan: &Plan,
    t: &TexturePlan,
    v: &Vertex,
    x: &VertexExtra,
    attrs: &mut [Vec4; N],
) {
    // The eye position and normal, for the generation modes that read them.
    let (eye, normal) = match &plan.eye {
        Some(e) => (
            transform_point(&e.modelview, v.object),
            super::texgen::eye_normal(&e.inverse, v.normal, e.normalize, e.rescale),
        ),
        None => (Vec4::ZERO, Vec3::ZERO),
    };
    for (k, u) in t.units.iter().enumerate() {
        let mut c = x.tex[u.unit];
        if let Some(g) = &u.texgen {
            c = super::texgen::generate(g, v.object, eye, normal, c);
        }
        if let Some(m) = &u.matrix {
            c = transform_point(m, c);
        }
        attrs[t.base + k] = c;
    }
}

/// The fog coordinate Mesa's fixed-function vertex program outputs: |eye z| for GL_FRAGMENT_DEPTH (`EyeZ`, as for
/// attenuated points), or |`coord`|, the vertex's fog coordinate, for GL_FOG_COORD.
#[inline(always)]
pub fn fog_coordinate(src: &FogSource, object: Vec4, object64: Option<DVec4>, coord: f32) -> f32 {
    match src {
        // Mesa takes the absolute value per vertex for this source too (c_tests/fog_coord.c: a strip whose
        // coordinates change sign has no clear band where they cross 0).
        FogSource::Coord => coord.abs(),
        FogSource::Depth(e) => object64.map_or_else(|| e.at(object), |o| e.at64(o)).abs(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transform_matches_glam_and_clamp_drops_nan() {
        let m = Mat4::from_cols_array(&[
            1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0, 16.0,
        ]);
        let v = Vec4::new(1.0, -2.0, 0.5, 1.0);
        assert_eq!(transform_point(&m, v), m * v);
        let c = clamp_color(Vec4::new(f32::NAN, 2.0, -1.0, 0.25));
        assert_eq!(c, Vec4::new(0.0, 1.0, 0.0, 0.25));
    }

    /// The eight-vertex path gives each vertex the bits of the one-vertex path (a range of one vertex takes it),
    /// for random matrices and positions, some outside the view volume, behind the eye, at w = 0 or NaN.
    #[test]
    fn eight_lanes_equal_one_vertex_at_a_time() {
        use crate::framebuffer::Framebuffer;
        use crate::state::State;
        use crate::state::texture::TextureNames;
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut f = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed % 20001) as f32 / 5000.0 - 2.0
        };
        let (state, fb) = (State::new(64, 48), Framebuffer::new(64, 48, 24));
        for round in 0..50 {
            let mut plan = Plan::build(&state, &fb, &TextureNames::default());
            plan.mvp = Mat4::from_cols_array(&std::array::from_fn(|_| f()));
            (plan.vp_scale, plan.vp_translate) = (Vec3::new(32.0, -24.0, 0.5), Vec3::new(32.0, 24.0, 0.5));
            let verts: Vec<Vertex> = (0..21)
                .map(|k| Vertex {
                    object: match (round + k) % 11 {
                        0 => Vec4::new(f(), f(), f(), 0.0),
                        1 => Vec4::new(f32::NAN, f(), f(), 1.0),
                        _ => Vec4::new(f(), f(), f(), 1.0),
                    },
                    color: Vec4::new(f(), f(), f(), f()),
                    normal: Vec3::Z,
                    edge: true,
                })
                .collect();
            let mut wide = vec![ClipVertex::<4>::default(); verts.len()];
            run_range(&plan, &verts, &[], &[], 0, &mut wide);
            for (k, v) in verts.iter().enumerate() {
                let mut one = [ClipVertex::<4>::default()];
                run_range(&plan, std::slice::from_ref(v), &[], &[], k, &mut one);
                let bits = |c: &ClipVertex<4>| {
                    let w = &c.win;
                    let f = [c.clip.to_array(), [w.window.x, w.window.y, w.window.z, w.oow], w.attrs[COLOR].to_array()];
                    (f.map(|a| a.map(f32::to_bits)), w.attrs[BACK_COLOR].to_array().map(f32::to_bits), c.code)
                };
                assert_eq!(bits(&wide[k]), bits(&one[0]), "round {round}, vertex {k}");
            }
        }
    }
}
