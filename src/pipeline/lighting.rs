//! Lighting (GL 1.5 §2.14.1): the colour of each vertex from its eye-space position and normal, the lights, the
//! light model and the current material.
//!
//! ```text
//! c_pri = e_cm + a_cm·a_cs + Σ_i att_i·spot_i·[a_cm·a_cli + (n⊙VP̂_i)·d_cm·d_cli + f_i·(n⊙ĥ_i)^s_rm·s_cm·s_cli]
//! ```
//! with the specular term moved to c_sec under GL_SEPARATE_SPECULAR_COLOR, both clamped to [0, 1], alpha = the
//! diffuse alpha. u⊙v = max(u·v, 0); NaN becomes 0 there, as in Mesa. Mesa's deviations that softgl copies: the
//! spot cone test is strict (lit only when −VP̂·ŝ > cos(cutoff)) and cos(cutoff) is clamped to ≥ 0; 0⁰ = 1 for a
//! shininess of exactly 0. Where Mesa is unstable or wrong softgl follows the spec: the vertex position is divided
//! by its w, and the light position by its w.
//!
//! `LightPlan::build` (plan/lighting.rs, called from `Plan::build`) does the per-state work once: enabled lights in eye space, unit
//! directions and half vectors of directional lights, cos(cutoff), which of two paths runs. Light × material
//! products are formed once per material change (`Products`), not per vertex. The `Infinite` path serves scenes
//! whose lights are all directional without spot, seen by an infinite viewer: it needs no eye position and reads
//! precomputed VP̂ and ĥ. The `General` path follows the equation line by line; `tests` check that the two agree
//! bit for bit.

use super::clip::ClipVertex;
use super::saturate;
use super::transform::transform_point;
use super::vertex::Vertex;
use crate::plan::lighting::normalize;
pub use crate::plan::lighting::{LightPlan, Path, PlanLight};
use crate::plan::slots::{BACK_COLOR, BACK_SPEC, COLOR, EYE, NORMAL, SPEC};
use crate::state::lighting::{MAX_LIGHTS, Material, MaterialParam};
use glam::{Vec3, Vec4};

/// A material change inside glBegin/glEnd: from vertex `at` on, `param` applies to the faces marked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialEvent {
    /// Index of the first vertex it applies to.
    pub at: u32,
    /// [front, back].
    pub faces: [bool; 2],
    /// The attribute.
    pub param: MaterialParam,
}

/// Light × material products for one face, formed once per material change.
#[derive(Clone, Copy, Debug)]
pub struct Products {
    /// e_cm + a_cm·a_cs.
    base: Vec3,
    /// Alpha of d_cm.
    alpha: f32,
    /// s_rm.
    shininess: f32,
    /// Per light: a_cm·a_cli, d_cm·d_cli, s_cm·s_cli.
    terms: [(Vec3, Vec3, Vec3); MAX_LIGHTS],
}

impl Products {
    /// The products of `m` with the plan's lights.
    pub fn new(plan: &LightPlan, m: &Material) -> Products {
        let (a, d, s) = (m.ambient.truncate(), m.diffuse.truncate(), m.specular.truncate());
        let mut terms = [(Vec3::ZERO, Vec3::ZERO, Vec3::ZERO); MAX_LIGHTS];
        for (t, l) in terms.iter_mut().zip(&plan.lights) {
            *t = (a * l.ambient, d * l.diffuse, s * l.specular);
        }
        Products {
            base: m.emission.truncate() + a * plan.scene_ambient,
            alpha: m.diffuse.w,
            shininess: m.shininess,
            terms,
        }
    }
}

/// The light × material products as `shade8` reads them, lane by lane: the same in every lane (`Products`, one
/// material for the eight vertices) or each lane its own (`Products8`, colour material tracking eight colours).
pub trait LaneProducts {
    /// e_cm + a_cm·a_cs in each lane.
    fn base(&self) -> V8;
    /// Light `i`'s a_cm·a_cli, d_cm·d_cli, s_cm·s_cli in each lane.
    fn term(&self, i: usize) -> (V8, V8, V8);
    /// s_rm, which the lanes share (colour material never tracks it).
    fn shininess(&self) -> f32;
}

impl LaneProducts for Products {
    #[inline(always)]
    fn base(&self) -> V8 {
        V8::splat(self.base)
    }
    #[inline(always)]
    fn term(&self, i: usize) -> (V8, V8, V8) {
        let (a, d, s) = self.terms[i];
        (V8::splat(a), V8::splat(d), V8::splat(s))
    }
    #[inline(always)]
    fn shininess(&self) -> f32 {
        self.shininess
    }
}

/// Eight lanes' `Products`, one array per component (the lanes' materials differ only in what colour material
/// tracks, so their shininess is one).
pub struct Products8 {
    base: V8,
    shininess: f32,
    terms: [(V8, V8, V8); MAX_LIGHTS],
}

impl Products8 {
    /// The products of the lanes `p`, for the plan's lights.
    #[inline(always)]
    fn of(plan: &LightPlan, p: &[Products; W]) -> Products8 {
        let mut terms = [(V8::default(), V8::default(), V8::default()); MAX_LIGHTS];
        for (i, t) in terms.iter_mut().enumerate().take(plan.lights.len()) {
            *t = (V8::from_fn(|k| p[k].terms[i].0), V8::from_fn(|k| p[k].terms[i].1), V8::from_fn(|k| p[k].terms[i].2));
        }
        Products8 { base: V8::from_fn(|k| p[k].base), shininess: p[0].shininess, terms }
    }
}

impl LaneProducts for Products8 {
    #[inline(always)]
    fn base(&self) -> V8 {
        self.base
    }
    #[inline(always)]
    fn term(&self, i: usize) -> (V8, V8, V8) {
        self.terms[i]
    }
    #[inline(always)]
    fn shininess(&self) -> f32 {
        self.shininess
    }
}

/// The lit colours of one face: primary (RGBA) and secondary (RGB, alpha 0), both clamped.
#[inline]
fn shade(plan: &LightPlan, p: &Products, n: Vec3, eye: Vec3) -> (Vec4, Vec4) {
    let mut pri = p.base;
    let mut sec = Vec3::ZERO;
    let viewer = if plan.local_viewer { normalize(-eye) } else { Vec3::Z };
    for (l, &(amb, dif, spe)) in plan.lights.iter().zip(&p.terms) {
        let (vp, mut factor) = if l.position.w == 0.0 {
            (l.direction, 1.0)
        } else {
            let to_light = l.at - eye;
            let d2 = to_light.dot(to_light);
            // A light exactly at the vertex has no direction: it lights with its ambient term only, at distance 0
            // (the spec's VP̂ is undefined there; Mesa's drivers disagree).
            let (vp, d) = if d2 == 0.0 {
                (Vec3::ZERO, 0.0)
            } else {
                let inv = 1.0 / d2.sqrt();
                (to_light * inv, d2 * inv)
            };
            let att = match l.attenuation {
                Some([k0, k1, k2]) => 1.0 / (k0 + k1 * d + k2 * d2),
                None => 1.0,
            };
            (vp, att)
        };
        if let Some((dir, cos_cutoff, exponent)) = l.spot {
            let s = (-vp).dot(dir);
            // Mesa's strict test; a NaN fails it.
            if s.partial_cmp(&cos_cutoff) != Some(std::cmp::Ordering::Greater) {
                continue;
            }
            factor *= pow(s, exponent);
        }
        let ndotl = n.dot(vp);
        let mut term = amb + dif * ndotl.max(0.0);
        if ndotl > 0.0 {
            let h = normalize(vp + viewer);
            let spec = if p.shininess == 0.0 { 1.0 } else { pow(n.dot(h).max(0.0), p.shininess) };
            if plan.separate_specular {
                sec += scaled(spe * spec, factor);
            } else {
                term += spe * spec;
            }
        }
        pri += scaled(term, factor);
    }
    finish(p, pri, sec)
}

/// The clamped primary (with the diffuse alpha) and secondary colours from the sums `pri` and `sec`.
#[inline(always)]
pub fn finish(p: &Products, pri: Vec3, sec: Vec3) -> (Vec4, Vec4) {
    finish_alpha(p.alpha, pri, sec)
}

/// `finish` with the diffuse alpha given.
#[inline(always)]
fn finish_alpha(alpha: f32, pri: Vec3, sec: Vec3) -> (Vec4, Vec4) {
    (
        Vec4::new(saturate(pri.x), saturate(pri.y), saturate(pri.z), saturate(alpha)),
        Vec4::new(saturate(sec.x), saturate(sec.y), saturate(sec.z), 0.0),
    )
}

/// x^e (shininess and spot exponents: e in [0, 128]). A whole e, as programs almost always give, is done by
/// repeated squaring in f64: at most 14 products, each rounded to 53 bits, so the f32 result is the correctly
/// rounded power (libm's powf is within 1 ulp of it: the two differ in about 1 call in 1000, by 1 ulp of f32,
/// far below 8-bit output) at a fraction of powf's cost. Other exponents take powf.
#[inline]
fn pow(x: f32, e: f32) -> f32 {
    pow_lanes([x], e)[0]
}

/// `pow` in every lane, for an exponent the lanes share: one step of the squaring is one instruction over the
/// lanes (N = 8 for `shade8`, 1 for `pow`).
#[inline(always)]
fn pow_lanes<const N: usize>(x: [f32; N], e: f32) -> [f32; N] {
    let n = e as u32;
    if n as f32 != e || n > 128 {
        return x.map(|v| v.powf(e));
    }
    let mut base: [f64; N] = x.map(|v| v as f64);
    let (mut acc, mut bits) = ([1.0f64; N], n);
    while bits > 0 {
        if bits & 1 == 1 {
            for (a, b) in acc.iter_mut().zip(&base) {
                *a *= *b;
            }
        }
        for b in &mut base {
            *b *= *b;
        }
        bits >>= 1;
    }
    acc.map(|v| v as f32)
}

/// `v · factor` where a zero component stays zero even when the factor is infinite (all-zero attenuation): the
/// limit of the light's contribution as the attenuation goes to 0, instead of 0·∞ = NaN.
#[inline]
fn scaled(v: Vec3, factor: f32) -> Vec3 {
    if factor.is_finite() { v * factor } else { Vec3::select(v.cmpeq(Vec3::ZERO), Vec3::ZERO, v * factor) }
}

/// The same as `shade` for the `Infinite` path: constant VP̂ and ĥ, no eye position.
#[inline]
fn shade_infinite(plan: &LightPlan, p: &Products, n: Vec3) -> (Vec4, Vec4) {
    let mut pri = p.base;
    let mut sec = Vec3::ZERO;
    for (l, &(amb, dif, spe)) in plan.lights.iter().zip(&p.terms) {
        let ndotl = n.dot(l.direction);
        let mut term = amb + dif * ndotl.max(0.0);
        if ndotl > 0.0 {
            let spec = if p.shininess == 0.0 { 1.0 } else { pow(n.dot(l.half).max(0.0), p.shininess) };
            if plan.separate_specular {
                sec += spe * spec;
            } else {
                term += spe * spec;
            }
        }
        pri += term;
    }
    finish(p, pri, sec)
}

/// Lanes of the eight-wide evaluation (`shade8`).
pub const W: usize = 8;

/// Eight lanes of f32.
pub type F8 = [f32; W];

#[inline(always)]
fn f8(f: impl FnMut(usize) -> f32) -> F8 {
    std::array::from_fn(f)
}

/// Eight 3-vectors, one array per component, so that each operation is a vector instruction over the lanes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct V8 {
    /// The x components.
    pub x: F8,
    /// The y components.
    pub y: F8,
    /// The z components.
    pub z: F8,
}

impl V8 {
    /// `v` in every lane.
    #[inline(always)]
    pub fn splat(v: Vec3) -> V8 {
        V8 { x: [v.x; W], y: [v.y; W], z: [v.z; W] }
    }

    /// The vectors `f(0)`, .., `f(7)`.
    #[inline(always)]
    pub fn from_fn(mut f: impl FnMut(usize) -> Vec3) -> V8 {
        let mut v = V8::default();
        for k in 0..W {
            let e = f(k);
            (v.x[k], v.y[k], v.z[k]) = (e.x, e.y, e.z);
        }
        v
    }

    /// Lane `k`.
    #[inline(always)]
    pub fn lane(&self, k: usize) -> Vec3 {
        Vec3::new(self.x[k], self.y[k], self.z[k])
    }

    /// `f` applied component by component to the lanes of `self` and `b`.
    #[inline(always)]
    fn zip(&self, b: &V8, f: impl Fn(f32, f32) -> f32) -> V8 {
        V8 { x: f8(|k| f(self.x[k], b.x[k])), y: f8(|k| f(self.y[k], b.y[k])), z: f8(|k| f(self.z[k], b.z[k])) }
    }

    /// −v in every lane.
    #[inline(always)]
    pub fn neg(&self) -> V8 {
        V8 { x: self.x.map(|c| -c), y: self.y.map(|c| -c), z: self.z.map(|c| -c) }
    }

    /// Each lane times the lane of `s`.
    #[inline(always)]
    fn scale(&self, s: &F8) -> V8 {
        V8 { x: f8(|k| self.x[k] * s[k]), y: f8(|k| self.y[k] * s[k]), z: f8(|k| self.z[k] * s[k]) }
    }

    /// The dot products, summed as glam's `Vec3::dot` sums them.
    #[inline(always)]
    fn dot(&self, b: &V8) -> F8 {
        f8(|k| (self.x[k] * b.x[k]) + (self.y[k] * b.y[k]) + (self.z[k] * b.z[k]))
    }

    /// `normalize` in every lane.
    #[inline(always)]
    fn normalize(&self) -> V8 {
        let d = self.dot(self);
        self.scale(&f8(|k| 1.0 / d[k].sqrt()))
    }

    /// Adds `v` to the lanes where `on` is set.
    #[inline(always)]
    fn add_where(&mut self, v: &V8, on: &[bool; W]) {
        for (k, &on) in on.iter().enumerate() {
            if on {
                (self.x[k], self.y[k], self.z[k]) = (self.x[k] + v.x[k], self.y[k] + v.y[k], self.z[k] + v.z[k]);
            }
        }
    }
}

/// `scaled` in every lane.
#[inline(always)]
fn scaled8(v: &V8, factor: &F8) -> V8 {
    let s = |c: f32, f: f32| if f.is_finite() || c != 0.0 { c * f } else { 0.0 };
    V8 { x: f8(|k| s(v.x[k], factor[k])), y: f8(|k| s(v.y[k], factor[k])), z: f8(|k| s(v.z[k], factor[k])) }
}

/// `shade` (or `shade_infinite`, which it equals for their scenes) for eight vertices or fragments at once: lane
/// k computes exactly what the scalar code computes for normal `n.lane(k)` at `eye.lane(k)`, operation for
/// operation, with the per-vertex branches as masks. Returns the unclamped primary and secondary sums (`finish`
/// clamps them). Always inlined, so that it takes the instructions of the kernel it runs in (`ffi::cpu`).
#[inline(always)]
pub fn shade8<P: LaneProducts>(plan: &LightPlan, p: &P, n: &V8, eye: &V8) -> (V8, V8) {
    let mut pri = p.base();
    let mut sec = V8::splat(Vec3::ZERO);
    let viewer = if plan.local_viewer { eye.neg().normalize() } else { V8::splat(Vec3::Z) };
    for (i, l) in plan.lights.iter().enumerate() {
        let (amb, dif, spe) = p.term(i);
        let directional = l.position.w == 0.0;
        let (vp, mut factor) = if directional {
            (V8::splat(l.direction), [1.0; W])
        } else {
            let to_light = V8::splat(l.at).zip(eye, |a, e| a - e);
            let d2 = to_light.dot(&to_light);
            // d2 = 0: no direction and distance 0, as in `shade` (to_light · 0 is a zero vector there).
            let inv = f8(|k| if d2[k] == 0.0 { 0.0 } else { 1.0 / d2[k].sqrt() });
            let d = f8(|k| d2[k] * inv[k]);
            let att = match l.attenuation {
                Some([k0, k1, k2]) => f8(|k| 1.0 / (k0 + k1 * d[k] + k2 * d2[k])),
                None => [1.0; W],
            };
            (to_light.scale(&inv), att)
        };
        let mut lit = [true; W];
        if let Some((dir, cos_cutoff, exponent)) = l.spot {
            let s = f8(|k| (-vp.x[k] * dir.x) + (-vp.y[k] * dir.y) + (-vp.z[k] * dir.z));
            lit = std::array::from_fn(|k| s[k] > cos_cutoff);
            let sp = pow_lanes(s, exponent);
            factor = f8(|k| factor[k] * sp[k]);
        }
        let ndotl = n.dot(&vp);
        let m = f8(|k| ndotl[k].max(0.0));
        let mut term = V8 {
            x: f8(|k| amb.x[k] + dif.x[k] * m[k]),
            y: f8(|k| amb.y[k] + dif.y[k] * m[k]),
            z: f8(|k| amb.z[k] + dif.z[k] * m[k]),
        };
        let specular: [bool; W] = std::array::from_fn(|k| lit[k] && ndotl[k] > 0.0);
        if specular.contains(&true) {
            // A directional light seen by an infinite viewer has the constant ĥ (`shade` computes the same bits).
            let h = if directional && !plan.local_viewer {
                V8::splat(l.half)
            } else {
                vp.zip(&viewer, |a, b| a + b).normalize()
            };
            let spec = if p.shininess() == 0.0 {
                [1.0; W]
            } else {
                let nh = n.dot(&h);
                pow_lanes(f8(|k| nh[k].max(0.0)), p.shininess())
            };
            let s = spe.scale(&spec);
            if plan.separate_specular {
                sec.add_where(&scaled8(&s, &factor), &specular);
            } else {
                term.add_where(&s, &specular);
            }
        }
        pri.add_where(&scaled8(&term, &factor), &lit);
    }
    (pri, sec)
}

/// The colour of a fragment lit per pixel (GL_PHONG_WIN): the equation at eye position `eye` with the unit
/// normal `n`, primary plus secondary colour (each clamped, as for vertices).
pub fn shade_fragment(plan: &LightPlan, p: &Products, n: Vec3, eye: Vec3) -> Vec4 {
    let (pri, sec) = match plan.path {
        Path::Infinite => shade_infinite(plan, p, n),
        Path::General => shade(plan, p, n, eye),
    };
    pri + sec
}

/// The lit front colours (primary, secondary) of one vertex: the raster position's (GL 1.5 §2.13), lit as a
/// vertex with normal `normal` (object space, as given) at eye position `eye`, the current colour `color`
/// tracked by GL_COLOR_MATERIAL into a copy of `materials` ([front, back]).
pub fn shade_vertex(plan: &LightPlan, materials: &[Material; 2], color: Vec4, normal: Vec3, eye: Vec3) -> (Vec4, Vec4) {
    let mut m = *materials;
    if let Some(cm) = &plan.color_material {
        cm.track(color, &mut m);
    }
    let p = Products::new(plan, &m[0]);
    let n = eye_normal(plan, normal);
    match plan.path {
        Path::Infinite => shade_infinite(plan, &p, n),
        Path::General => shade(plan, &p, n, eye),
    }
}

/// The materials at vertex `at` of a batch that started with `materials`, after the `events` before it.
pub fn materials_at(materials: &[Material; 2], events: &[MaterialEvent], at: u32) -> [Material; 2] {
    let mut m = *materials;
    for e in events.iter().take_while(|e| e.at <= at) {
        for (mat, &on) in m.iter_mut().zip(&e.faces) {
            if on {
                e.param.apply(mat);
            }
        }
    }
    m
}

/// The eye-space normal of `n`: transformed, rescaled, normalized as the state says.
#[inline]
fn eye_normal(plan: &LightPlan, n: Vec3) -> Vec3 {
    let mut e = plan.normal_matrix * n;
    if plan.rescale != 1.0 {
        e *= plan.rescale;
    }
    if plan.normalize { normalize(e) } else { e }
}

/// `eye_normal` of eight vertices' normals, lane by lane the same operations (glam's `Mat3 * Vec3`:
/// (x·n.x + y·n.y) + z·n.z per row; `normalize`: v · (1/√(v·v))), as vector instructions over the lanes.
#[inline(always)]
fn eye_normals8(plan: &LightPlan, group: &[Vertex]) -> V8 {
    let mut n = V8::default();
    for (j, v) in group.iter().take(W).enumerate() {
        (n.x[j], n.y[j], n.z[j]) = (v.normal.x, v.normal.y, v.normal.z);
    }
    let m = &plan.normal_matrix;
    let row = |a: Vec3| f8(|j| a.x * n.x[j] + a.y * n.y[j] + a.z * n.z[j]);
    let mut e = V8 {
        x: row(Vec3::new(m.x_axis.x, m.y_axis.x, m.z_axis.x)),
        y: row(Vec3::new(m.x_axis.y, m.y_axis.y, m.z_axis.y)),
        z: row(Vec3::new(m.x_axis.z, m.y_axis.z, m.z_axis.z)),
    };
    if plan.rescale != 1.0 {
        e = e.scale(&[plan.rescale; W]);
    }
    if plan.normalize { e.normalize() } else { e }
}

/// The eye positions (x, y, z) / w of eight vertices: `transform_point` by the modelview and the division, lane
/// by lane the same operations, as vector instructions over the lanes.
#[inline(always)]
fn eye_positions8(mv: &glam::Mat4, group: &[Vertex]) -> V8 {
    let mut o = [[0.0f32; W]; 4];
    for (j, v) in group.iter().take(W).enumerate() {
        (o[0][j], o[1][j], o[2][j], o[3][j]) = (v.object.x, v.object.y, v.object.z, v.object.w);
    }
    let (c0, c1, c2, c3) = (mv.x_axis, mv.y_axis, mv.z_axis, mv.w_axis);
    let row = |a: f32, b: f32, c: f32, d: f32| f8(|j| a * o[0][j] + b * o[1][j] + c * o[2][j] + d * o[3][j]);
    let w = row(c0.w, c1.w, c2.w, c3.w);
    let (x, y, z) = (row(c0.x, c1.x, c2.x, c3.x), row(c0.y, c1.y, c2.y, c3.y), row(c0.z, c1.z, c2.z, c3.z));
    V8 { x: f8(|j| x[j] / w[j]), y: f8(|j| y[j] / w[j]), z: f8(|j| z[j] / w[j]) }
}

/// Lights the batch: writes the front (and, two-sided, back) colours of `out[i]` for `verts[i]`, starting from
/// `materials` and applying `events` at their vertices.
pub fn run<const N: usize>(
    plan: &LightPlan,
    verts: &[Vertex],
    verts64: &[glam::DVec4],
    materials: &[Material; 2],
    events: &[MaterialEvent],
    phong: bool,
    out: &mut [ClipVertex<N>],
) {
    run_range(plan, verts, verts64, 0, materials, events, phong, out);
}

/// `run` for the vertices `verts` that start at index `start` of the batch (`verts64` is the whole batch's).
/// Each range replays the events before it, so that every vertex sees the same material as in one pass and
/// ranges lit in parallel give the same bits.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn run_range<const N: usize>(
    plan: &LightPlan,
    verts: &[Vertex],
    verts64: &[glam::DVec4],
    start: usize,
    materials: &[Material; 2],
    events: &[MaterialEvent],
    phong: bool,
    out: &mut [ClipVertex<N>],
) {
    let mut mats = *materials;
    let mut next_event = 0;
    let sides = if plan.two_side { 2 } else { 1 };
    let mut products = [Products::new(plan, &mats[0]), Products::new(plan, &mats[1])];
    // The colour the products were formed with, when colour material tracks it.
    let mut tracked: Option<Vec4> = None;
    // The eye position (x, y, z) / w of vertex k of the range, in f64 when the plan has the f64 modelview.
    let eye_at = |k: usize, v: &Vertex| match (plan.modelview64, verts64.get(start + k)) {
        (Some(m), Some(o)) => {
            let e = m * *o;
            (e.truncate() / e.w).as_vec3()
        }
        _ => {
            let e = transform_point(&plan.modelview, v.object);
            e.truncate() / e.w
        }
    };
    let mut k = 0;
    while k < verts.len() {
        let (v, i) = (&verts[k], start + k);
        let mut changed = false;
        while next_event < events.len() && events[next_event].at as usize <= i {
            let e = &events[next_event];
            for (m, &on) in mats.iter_mut().zip(&e.faces) {
                if on {
                    e.param.apply(m);
                }
            }
            next_event += 1;
            changed = true;
        }
        if let Some(cm) = &plan.color_material
            && tracked != Some(v.color)
        {
            cm.track(v.color, &mut mats);
            tracked = Some(v.color);
            changed = true;
        }
        if changed {
            for f in 0..sides {
                products[f] = Products::new(plan, &mats[f]);
            }
        }
        // Eight vertices at once (`shade8`, the same bits) when no glMaterial call falls among them; with one
        // material for the eight, or, under colour material tracking colours that differ, each lane's own.
        let wide = k + W <= verts.len() && events.get(next_event).is_none_or(|e| e.at as usize >= i + W);
        if wide {
            let group = &verts[k..k + W];
            let n8 = eye_normals8(plan, group);
            let eye8 = if plan.path == Path::General || phong {
                match plan.modelview64 {
                    Some(_) => V8::from_fn(|j| eye_at(k + j, &group[j])),
                    None => eye_positions8(&plan.modelview, group),
                }
            } else {
                V8::default()
            };
            // The sums of each face and each lane's diffuse alpha ([front, back]): from one material's products,
            // or, when colour material tracks colours that differ, each lane's own, formed as the scalar loop
            // would track them from the materials before the group (tracking overwrites the same attributes
            // whatever they held); the loop then goes on with the last lane's.
            let ((pri, sec), back, alpha) = match &plan.color_material {
                Some(cm) if group[1..].iter().any(|u| u.color != v.color) => {
                    let mut lanes = [[products[0]; W], [products[1]; W]];
                    for (j, u) in group.iter().enumerate() {
                        let mut m = mats;
                        cm.track(u.color, &mut m);
                        for f in 0..sides {
                            lanes[f][j] = Products::new(plan, &m[f]);
                        }
                    }
                    let last = group[W - 1].color;
                    cm.track(last, &mut mats);
                    tracked = Some(last);
                    products = [lanes[0][W - 1], lanes[1][W - 1]];
                    (
                        shade8(plan, &Products8::of(plan, &lanes[0]), &n8, &eye8),
                        (sides == 2).then(|| shade8(plan, &Products8::of(plan, &lanes[1]), &n8.neg(), &eye8)),
                        [lanes[0].map(|p| p.alpha), lanes[1].map(|p| p.alpha)],
                    )
                }
                _ => (
                    shade8(plan, &products[0], &n8, &eye8),
                    (sides == 2).then(|| shade8(plan, &products[1], &n8.neg(), &eye8)),
                    [[products[0].alpha; W], [products[1].alpha; W]],
                ),
            };
            for (j, o) in out[k..k + W].iter_mut().enumerate() {
                if phong {
                    o.win.attrs[EYE] = eye8.lane(j).extend(0.0);
                    o.win.attrs[NORMAL] = n8.lane(j).extend(0.0);
                }
                (o.win.attrs[COLOR], o.win.attrs[SPEC]) = finish_alpha(alpha[0][j], pri.lane(j), sec.lane(j));
                (o.win.attrs[BACK_COLOR], o.win.attrs[BACK_SPEC]) = match &back {
                    Some((bp, bs)) => finish_alpha(alpha[1][j], bp.lane(j), bs.lane(j)),
                    None => (o.win.attrs[COLOR], o.win.attrs[SPEC]),
                };
            }
            k += W;
            continue;
        }
        let o = &mut out[k];
        let n = eye_normal(plan, v.normal);
        if phong {
            o.win.attrs[EYE] = eye_at(k, v).extend(0.0);
            o.win.attrs[NORMAL] = n.extend(0.0);
        }
        match plan.path {
            Path::Infinite => {
                (o.win.attrs[COLOR], o.win.attrs[SPEC]) = shade_infinite(plan, &products[0], n);
                if sides == 2 {
                    (o.win.attrs[BACK_COLOR], o.win.attrs[BACK_SPEC]) = shade_infinite(plan, &products[1], -n);
                }
            }
            Path::General => {
                let eye = eye_at(k, v);
                (o.win.attrs[COLOR], o.win.attrs[SPEC]) = shade(plan, &products[0], n, eye);
                if sides == 2 {
                    (o.win.attrs[BACK_COLOR], o.win.attrs[BACK_SPEC]) = shade(plan, &products[1], -n, eye);
                }
            }
        }
        if sides == 1 {
            o.win.attrs[BACK_COLOR] = o.win.attrs[COLOR];
            o.win.attrs[BACK_SPEC] = o.win.attrs[SPEC];
        }
        k += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::State;
    use crate::state::lighting::Light;

    /// A small deterministic generator (xorshift) for random inputs.
    struct Rng(u64);
    impl Rng {
        fn f(&mut self) -> f32 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 40) as f32 / (1u64 << 24) as f32
        }
        fn v3(&mut self) -> Vec3 {
            Vec3::new(self.f() * 2.0 - 1.0, self.f() * 2.0 - 1.0, self.f() * 2.0 - 1.0)
        }
        fn c(&mut self) -> Vec4 {
            Vec4::new(self.f(), self.f(), self.f(), self.f())
        }
    }

    /// `shade8` gives, lane by lane, the bits of `shade` (and of `shade_infinite` where that path is chosen) on
    /// random scenes with every kind of light: directional and positional, attenuated, spot lights with whole
    /// and fractional exponents, local viewer, separate specular, shininess 0, a light at the vertex, and
    /// degenerate normals.
    #[test]
    fn shade8_matches_shade_lane_by_lane() {
        let mut rng = Rng(0xD1B5_4A32_D192_ED03);
        let bits = |v: Vec4| v.to_array().map(f32::to_bits);
        for round in 0..400 {
            let mut s = random_state(&mut rng, 1 + round % MAX_LIGHTS);
            s.lighting.model.local_viewer = round % 3 == 0;
            for (i, l) in s.lighting.lights.iter_mut().enumerate().filter(|(_, l)| l.enabled) {
                if (round + i) % 4 != 0 {
                    l.position = (rng.v3() * 4.0).extend(if round % 5 == 0 { 2.0 } else { 1.0 });
                    l.attenuation = if rng.f() > 0.5 { [rng.f(), rng.f(), rng.f()] } else { [1.0, 0.0, 0.0] };
                }
                if (round + i) % 3 == 0 {
                    l.spot_direction = rng.v3();
                    l.spot_cutoff = rng.f() * 90.0;
                    l.spot_exponent = if rng.f() > 0.5 { (rng.f() * 128.0).floor() } else { rng.f() * 128.0 };
                }
            }
            if round % 7 == 0 {
                s.lighting.materials[0].shininess = 0.0;
            }
            if round % 11 == 0 {
                s.lighting.materials[0].shininess = 12.5;
            }
            let plan = LightPlan::build(&s).unwrap();
            let p = Products::new(&plan, &s.lighting.materials[0]);
            let mut n: [Vec3; W] = std::array::from_fn(|_| rng.v3());
            let mut eye: [Vec3; W] = std::array::from_fn(|_| rng.v3() * 3.0);
            n[1] = Vec3::ZERO;
            n[2] = Vec3::new(f32::NAN, 0.0, 1.0);
            if let Some(l) = plan.lights.iter().find(|l| l.position.w != 0.0) {
                eye[3] = l.at;
            }
            let (pri, sec) = shade8(&plan, &p, &V8::from_fn(|k| n[k]), &V8::from_fn(|k| eye[k]));
            for k in 0..W {
                let want = match plan.path {
                    Path::Infinite => shade_infinite(&plan, &p, n[k]),
                    Path::General => shade(&plan, &p, n[k], eye[k]),
                };
                let got = finish(&p, pri.lane(k), sec.lane(k));
                assert_eq!((bits(got.0), bits(got.1)), (bits(want.0), bits(want.1)), "round {round} lane {k}");
                // Per-pixel lighting adds the two.
                assert_eq!(bits(got.0 + got.1), bits(shade_fragment(&plan, &p, n[k], eye[k])));
            }
        }
    }

    fn random_state(rng: &mut Rng, lights: usize) -> State {
        let mut s = State::new(16, 16);
        s.lighting.enabled = true;
        s.transform.normalize = rng.f() > 0.5;
        s.lighting.model.separate_specular = rng.f() > 0.5;
        s.lighting.model.two_side = rng.f() > 0.5;
        s.lighting.model.ambient = rng.c();
        for i in 0..lights {
            let mut l = Light::default_for(i);
            l.enabled = true;
            l.ambient = rng.c() * 0.3;
            l.diffuse = rng.c();
            l.specular = rng.c();
            l.position = rng.v3().extend(0.0);
            s.lighting.lights[i] = l;
        }
        for m in &mut s.lighting.materials {
            m.ambient = rng.c();
            m.diffuse = rng.c();
            m.specular = rng.c();
            m.emission = rng.c() * 0.2;
            m.shininess = (rng.f() * 128.0).floor();
        }
        s
    }

    #[test]
    fn whole_exponents_by_squaring_give_the_correctly_rounded_power() {
        // Against the power in f64 (libm's pow, correctly rounded to f64 in practice) rounded to f32, on a sweep
        // of bases and every whole exponent; and the special values.
        let mut differ = 0;
        for n in 0..=128u32 {
            for k in 0..=2000u32 {
                let x = k as f32 / 2000.0;
                let want = (x as f64).powi(n as i32) as f32;
                let exact = (x as f64).powf(n as f64) as f32;
                assert_eq!(pow(x, n as f32), want, "{x}^{n}");
                differ += (want != exact) as u32;
            }
        }
        assert!(differ < 10, "{differ} of 258k powers differ from f64 pow rounded to f32");
        assert_eq!(pow(0.0, 0.0), 1.0);
        assert_eq!(pow(0.0, 5.0), 0.0);
        assert!(pow(f32::NAN, 3.0).is_nan());
        assert_eq!(pow(0.5, 2.5), 0.5f32.powf(2.5));
        assert_eq!(pow(1e-30, 100.0), 0.0);
    }

    /// The `Infinite` path gives the same bits as the `General` path on random directional scenes.
    #[test]
    fn infinite_path_matches_general_path() {
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
        for round in 0..200 {
            let s = random_state(&mut rng, 1 + round % MAX_LIGHTS);
            let fast = LightPlan::build(&s).unwrap();
            assert_eq!(fast.path, Path::Infinite);
            let general = LightPlan { path: Path::General, ..fast.clone() };
            let verts: Vec<Vertex> = (0..16)
                .map(|_| Vertex { object: rng.v3().extend(1.0), color: rng.c(), normal: rng.v3(), edge: true })
                .collect();
            let blank = ClipVertex::<4>::default();
            let (mut a, mut b) = (vec![blank; verts.len()], vec![blank; verts.len()]);
            run(&fast, &verts, &[], &s.lighting.materials, &[], false, &mut a);
            run(&general, &verts, &[], &s.lighting.materials, &[], false, &mut b);
            assert_eq!(a, b, "round {round}");
        }
    }

    /// Colour material tracking a colour that changes from vertex to vertex: the eight-lane path (each lane its
    /// own products) gives every vertex the bits of lighting it alone, for each tracked attribute and face, with
    /// positional and spot lights, two-sided or not, runs of equal colours among changing ones.
    #[test]
    fn tracked_colours_in_eight_lanes_equal_one_vertex_at_a_time() {
        use crate::state::Face;
        use crate::state::lighting::{ColorMaterial, ColorMaterialMode};
        let mut rng = Rng(0x5851_F42D_4C95_7F2D);
        let modes = [
            ColorMaterialMode::AmbientAndDiffuse,
            ColorMaterialMode::Diffuse,
            ColorMaterialMode::Ambient,
            ColorMaterialMode::Specular,
            ColorMaterialMode::Emission,
        ];
        let faces = [Face::FrontAndBack, Face::Front, Face::Back];
        for round in 0..120 {
            let mut s = random_state(&mut rng, 1 + round % 3);
            s.lighting.lights[0].position = rng.v3().extend(1.0);
            if round % 2 == 0 {
                s.lighting.lights[0].spot_cutoff = 60.0;
            }
            s.lighting.color_material = ColorMaterial { face: faces[round % 3], mode: modes[round % 5], enabled: true };
            let plan = LightPlan::build(&s).unwrap();
            assert!(plan.color_material.is_some());
            let mut colour = rng.c();
            let verts: Vec<Vertex> = (0..27)
                .map(|k| {
                    if k % 5 != 4 {
                        colour = rng.c();
                    }
                    Vertex { object: rng.v3().extend(1.0), color: colour, normal: rng.v3(), edge: true }
                })
                .collect();
            let blank = ClipVertex::<4>::default();
            let mut all = vec![blank; verts.len()];
            run(&plan, &verts, &[], &s.lighting.materials, &[], false, &mut all);
            for (k, v) in verts.iter().enumerate() {
                let mut one = [blank];
                run_range(&plan, std::slice::from_ref(v), &[], k, &s.lighting.materials, &[], false, &mut one);
                assert_eq!(all[k], one[0], "round {round}, vertex {k}");
            }
        }
    }

    #[test]
    fn a_unit_normal_facing_a_white_light_gets_diffuse_plus_ambient() {
        let mut s = State::new(4, 4);
        s.lighting.enabled = true;
        s.lighting.lights[0].enabled = true;
        let plan = LightPlan::build(&s).unwrap();
        let v = [Vertex { object: Vec4::new(0.0, 0.0, -1.0, 1.0), color: Vec4::ONE, normal: Vec3::Z, edge: true }];
        let mut out = [ClipVertex::<4>::default()];
        run(&plan, &v, &[], &s.lighting.materials, &[], false, &mut out);
        // 0.2·0.2 (scene ambient) + 0.8 (diffuse); specular is black by default.
        let want = 0.2f32 * 0.2 + 0.8;
        assert!((out[0].win.attrs[COLOR] - Vec4::new(want, want, want, 1.0)).abs().max_element() < 1e-6);
        // A zero normal leaves only the ambient, with or without GL_NORMALIZE.
        for normalize in [false, true] {
            s.transform.normalize = normalize;
            let plan = LightPlan::build(&s).unwrap();
            let v = [Vertex { normal: Vec3::ZERO, ..v[0] }];
            run(&plan, &v, &[], &s.lighting.materials, &[], false, &mut out);
            assert!((out[0].win.attrs[COLOR].x - 0.04).abs() < 1e-6);
        }
    }

    #[test]
    fn spot_cone_is_strict_and_attenuation_scales_everything() {
        let mut s = State::new(4, 4);
        s.lighting.enabled = true;
        let l = &mut s.lighting.lights[0];
        l.enabled = true;
        l.position = Vec4::new(0.0, 0.0, 0.0, 1.0);
        l.spot_cutoff = 0.0;
        let plan = LightPlan::build(&s).unwrap();
        assert_eq!(plan.path, Path::General);
        let v = [Vertex { object: Vec4::new(0.0, 0.0, -2.0, 1.0), color: Vec4::ONE, normal: Vec3::Z, edge: true }];
        let mut out = [ClipVertex::<4>::default()];
        run(&plan, &v, &[], &s.lighting.materials, &[], false, &mut out);
        // Cutoff 0 never lights, even on the axis: ambient only.
        assert!((out[0].win.attrs[COLOR].x - 0.04).abs() < 1e-6);
        let l = &mut s.lighting.lights[0];
        l.spot_cutoff = 180.0;
        l.attenuation = [0.0, 0.0, 1.0];
        let plan = LightPlan::build(&s).unwrap();
        run(&plan, &v, &[], &s.lighting.materials, &[], false, &mut out);
        // Distance 2: everything from the light scaled by 1/4.
        assert!((out[0].win.attrs[COLOR].x - (0.04 + 0.8 / 4.0)).abs() < 1e-6);
    }
}
