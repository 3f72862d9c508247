//! The tessellation of NURBS curves and surfaces into [`Event`]s: sampling rates (GLU's `Curve::getstepsize`,
//! `Patch::getstepsize`, `Subdivider::samplingSplit` and `Slicer::slice_new` rules), grids of triangle strips,
//! trimming by the trim loops' winding numbers, the outline display modes, culling, and the vertex budget.

// Index loops over control nets and coordinates read as the formulas do.
#![allow(clippy::needless_range_loop)]

use super::spline::{BezierCurve, BezierPatch, KnotVector};
use super::*;
use crate::glu::tess::{Event as TessEvent, Tessellator, Vertex as TessVertex, WindingRule};
use glam::{DMat4, DVec4};

/// GLU's default renderhints.maxsubdivisions: how many times a piece is halved when its step is below the
/// minimum (range / GLU_U_STEP).
const MAX_SUBDIVISIONS: u32 = 6;

/// softgl's bound on the evaluation work of one curve or surface (about the multiply-adds): the vertex budget
/// shrinks for high orders and many attribute maps.
const WORK: usize = 1 << 28;

/// The sampling matrix: the viewport-scaled projection × modelview for the screen-space methods, the identity in
/// object space, None for GLU_DOMAIN_DISTANCE.
fn sampling_matrix(props: &Properties, view: &View) -> Option<DMat4> {
    match props.sampling_method {
        SamplingMethod::DomainDistance => None,
        m if m.projected() => {
            let p = DMat4::from_cols_array(&view.projection) * DMat4::from_cols_array(&view.modelview);
            let s = DMat4::from_diagonal(DVec4::new(
                0.5 * view.viewport[2] as f64,
                0.5 * view.viewport[3] as f64,
                1.0,
                1.0,
            ));
            Some(s * p)
        }
        _ => Some(DMat4::IDENTITY),
    }
}

/// A vertex or trim map's control point as (x, y, z, w).
fn homogeneous(c: [f64; 4], ty: MapType) -> [f64; 4] {
    match (ty.kind, ty.dim) {
        (MapKind::Trim, 2) => [c[0], c[1], 0.0, 1.0],
        (MapKind::Trim, _) => [c[0], c[1], 0.0, c[2]],
        (_, 3) => [c[0], c[1], c[2], 1.0],
        _ => c,
    }
}

/// GLU's `Mapdesc::project`: the points through `m`, divided by w; None when a w is 0 or the w's differ in sign
/// ("control points cross infinity").
fn project(pts: &[[f64; 4]], m: &DMat4) -> Option<Vec<[f64; 3]>> {
    let mut out = Vec::with_capacity(pts.len());
    let mut sign = 0.0;
    for p in pts {
        let q = *m * DVec4::from_array(*p);
        if q.w == 0.0 || !q.w.is_finite() || (sign != 0.0 && q.w.signum() != sign) {
            return None;
        }
        sign = q.w.signum();
        out.push([q.x / q.w, q.y / q.w, q.z / q.w]);
    }
    Some(out)
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn len2(a: [f64; 3]) -> f64 {
    a[0] * a[0] + a[1] * a[1] + a[2] * a[2]
}

/// The step count 1 + ⌊range / step⌋ (GLU's), bounded by [`MAX_STEPS`].
fn steps(range: f64, step: f64) -> usize {
    let n = range / step;
    if n.is_finite() && n >= 0.0 { (1.0 + n.floor()).min(MAX_STEPS as f64) as usize } else { MAX_STEPS }
}

// ----- curves ---------------------------------------------------------------------------------------------------

/// The pieces of a Bézier segment and their step counts, halving while the step is below the minimum (GLU's
/// `Subdivider::samplingSplit` for curves).
fn curve_pieces(
    props: &Properties,
    m: Option<&DMat4>,
    bez: &BezierCurve,
    (a, b): (f64, f64),
    depth: u32,
    out: &mut Vec<(f64, f64, usize)>,
) {
    let range = b - a;
    let k = bez.pts.len();
    let fixed = |max: f64| if max >= 1.0 { range / max } else { range };
    let (step, min_step) = match (props.sampling_method, m.and_then(|m| project(&bez.pts, m))) {
        (SamplingMethod::DomainDistance, _) => {
            let s = fixed(props.u_step * range);
            (s, s)
        }
        (SamplingMethod::PathLength, Some(p)) => {
            let max = p.windows(2).map(|w| len2(sub(w[1], w[0]))).fold(0.0, f64::max);
            let d = (k - 1) as f64 / range * max.sqrt();
            let min = if props.u_step > 0.0 { range / props.u_step } else { 0.0 };
            (if d > 0.0 { props.sampling_tolerance / d } else { range }, min)
        }
        (SamplingMethod::ParametricError, Some(p)) => {
            let max = p.windows(3).map(|w| len2(sub(sub(w[2], w[1]), sub(w[1], w[0])))).fold(0.0, f64::max);
            let d = ((k - 1) * k.saturating_sub(2)) as f64 / (range * range) * max.sqrt();
            let min = if props.u_step > 0.0 { range / props.u_step } else { 0.0 };
            (if d > 0.0 { (8.0 * props.sampling_tolerance / d).sqrt() } else { range }, min)
        }
        // Projection failed, or an object-space method (which GLU's curves sample at GLU_U_STEP).
        _ => {
            let s = fixed(props.u_step);
            (s, s)
        }
    };
    if step < min_step && depth > 0 {
        let (l, r) = bez.split(0.5);
        let mid = 0.5 * (a + b);
        curve_pieces(props, m, &l, (a, mid), depth - 1, out);
        curve_pieces(props, m, &r, (mid, b), depth - 1, out);
    } else {
        out.push((a, b, steps(range, step).max(1)));
    }
}

/// The events of the other maps (colour, texture, normal) at parameter `u` of a curve, in output order.
fn curve_attributes(maps: &[CurveMap], u: f64, out: &mut Vec<Event>) {
    for m in maps {
        let v = m.knots.eval(u, m.ty.dim, &|i| m.ctrl[i]);
        push_attribute(m.ty, v, out);
    }
}

fn push_attribute(ty: MapType, v: [f64; 4], out: &mut Vec<Event>) {
    match ty.kind {
        MapKind::Color => out.push(Event::Color(v.map(|x| x as f32))),
        MapKind::TexCoord => out.push(Event::TexCoord(v.map(|x| x as f32), ty.dim as u8)),
        MapKind::Normal => out.push(Event::Normal([v[0] as f32, v[1] as f32, v[2] as f32])),
        _ => {}
    }
}

/// Orders the attribute maps as the events are output (colour, texture, then normal).
fn attribute_order(kind: MapKind) -> u8 {
    match kind {
        MapKind::Color => 0,
        MapKind::TexCoord => 1,
        _ => 2,
    }
}

/// Whether a clip-space bounding test rejects all of `pts` (GLU_CULLING: all outside one clip plane).
fn culled(view: &View, pts: &[[f64; 4]]) -> bool {
    let m = DMat4::from_cols_array(&view.projection) * DMat4::from_cols_array(&view.modelview);
    let clip: Vec<DVec4> = pts.iter().map(|p| m * DVec4::from_array(*p)).collect();
    (0..3).any(|axis| clip.iter().all(|c| c[axis] > c.w.abs()) || clip.iter().all(|c| c[axis] < -c.w.abs()))
}

/// gluEndCurve: the line strips of a NURBS curve.
pub(super) fn curve(props: &Properties, view: &View, maps: &[CurveMap]) -> Vec<Event> {
    let Some(vm) = maps.iter().find(|m| m.ty.kind == MapKind::Vertex) else {
        return Vec::new();
    };
    let mut attrs: Vec<CurveMap> = maps.iter().filter(|m| m.ty.kind != MapKind::Vertex).cloned().collect();
    attrs.sort_by_key(|m| attribute_order(m.ty.kind));
    let m = sampling_matrix(props, view);
    // Each span's Bézier segment and its pieces (a, b, steps).
    let mut segments = Vec::new();
    for (i, a, b) in vm.knots.spans() {
        let bez = BezierCurve { pts: vm.knots.bezier(i, 4, &|j| homogeneous(vm.ctrl[j], vm.ty)) };
        if props.culling && culled(view, &bez.pts) {
            continue;
        }
        let mut pieces = Vec::new();
        curve_pieces(props, m.as_ref(), &bez, (a, b), MAX_SUBDIVISIONS, &mut pieces);
        segments.push((bez, (a, b), pieces));
    }
    let total: f64 = segments.iter().flat_map(|s| &s.2).map(|p| (p.2 + 1) as f64).sum();
    let cost = vm.knots.order + attrs.iter().map(|m| m.knots.order * m.knots.order).sum::<usize>();
    let budget = MAX_VERTICES.min(WORK / cost.max(1)) as f64;
    let scale = if total > budget { budget / total } else { 1.0 };
    let mut out = Vec::new();
    let save = attrs.iter().any(|m| m.ty.kind != MapKind::Index);
    if save {
        out.push(Event::SaveCurrent);
    }
    for (bez, (sa, sb), pieces) in segments {
        for (a, b, n) in pieces {
            let n = ((n as f64 * scale) as usize).max(1);
            out.push(Event::Begin(GL_LINE_STRIP));
            for k in 0..=n {
                let u = if k == n { b } else { a + (b - a) * k as f64 / n as f64 };
                curve_attributes(&attrs, u, &mut out);
                out.push(Event::Vertex(bez.eval((u - sa) / (sb - sa))));
            }
            out.push(Event::End);
        }
    }
    if save {
        out.push(Event::RestoreCurrent);
    }
    out
}

// ----- surfaces -------------------------------------------------------------------------------------------------

/// The step sizes (interior, boundary) in u and v of a Bézier patch over ranges (ru, rv), and the minimum steps
/// (GLU's `Patch::getstepsize`).
struct PatchSteps {
    step: [f64; 2],
    side: [f64; 2],
    min: [f64; 2],
}

/// The maximum magnitude of the (pu, pv) partial of a projected net, with GLU's scale factor (its
/// `calcPartialVelocity`): net point (i, j) at `p[i * nv + j]`.
fn velocity(p: &[[f64; 3]], nu: usize, nv: usize, pu: usize, pv: usize, ru: f64, rv: f64) -> f64 {
    if pu >= nu || pv >= nv {
        return 0.0;
    }
    let mut t: Vec<[f64; 3]> = p.to_vec();
    let mut max: f64 = 0.0;
    for _ in 0..pu {
        for i in 0..nu - 1 {
            for j in 0..nv {
                t[i * nv + j] = sub(t[(i + 1) * nv + j], t[i * nv + j]);
            }
        }
    }
    for _ in 0..pv {
        for i in 0..nu {
            for j in 0..nv - 1 {
                t[i * nv + j] = sub(t[i * nv + j + 1], t[i * nv + j]);
            }
        }
    }
    for i in 0..nu - pu {
        for j in 0..nv - pv {
            max = max.max(len2(t[i * nv + j]));
        }
    }
    let mut fac = 1.0;
    for s in (nu - pu..nu).rev() {
        fac *= s as f64 / ru;
    }
    for s in (nv - pv..nv).rev() {
        fac *= s as f64 / rv;
    }
    fac * max.sqrt()
}

fn patch_steps(props: &Properties, m: Option<&DMat4>, patch: &BezierPatch, ru: f64, rv: f64) -> PatchSteps {
    let range = [ru, rv];
    let rate = [props.u_step, props.v_step];
    let fixed = |d: usize, max: f64| if max >= 1.0 { range[d] / max } else { range[d] };
    let single = PatchSteps { step: range, side: range, min: [0.0; 2] };
    let constant = |r: [f64; 2]| {
        let s = [fixed(0, r[0]), fixed(1, r[1])];
        PatchSteps { step: s, side: s, min: s }
    };
    if props.sampling_method == SamplingMethod::DomainDistance {
        return constant([rate[0] * ru, rate[1] * rv]);
    }
    let Some(p) = m.and_then(|m| project(&patch.pts, m)) else {
        return constant(rate);
    };
    let (nu, nv) = (patch.ou, patch.ov);
    let min = [0, 1].map(|d| if rate[d] > 0.0 { range[d] / rate[d] } else { 0.0 });
    let mut s = PatchSteps { min, ..single };
    match props.sampling_method {
        SamplingMethod::PathLength | SamplingMethod::ObjectPathLength => {
            let t1 = props.sampling_tolerance;
            let ms = velocity(&p, nu, nv, 1, 0, ru, rv);
            let mt = velocity(&p, nu, nv, 0, 1, ru, rv);
            let side = |mv: f64, d: usize| if mv * range[d] > t1 { t1 / mv } else { range[d] };
            if ms != 0.0 && mt != 0.0 {
                s.step = [(t1 / (2.0 * ms)).min(ru), (t1 / (2.0 * mt)).min(rv)];
                s.side = [side(ms, 0), side(mt, 1)];
            } else if ms != 0.0 {
                s.step[0] = if t1 < ms * ru { t1 / ms } else { ru };
                s.side[0] = side(ms, 0);
            } else if mt != 0.0 {
                s.step[1] = if t1 < mt * rv { t1 / mt } else { rv };
                s.side[1] = side(mt, 1);
            }
        }
        _ => {
            let t2 = props.parametric_tolerance;
            let ss = velocity(&p, nu, nv, 2, 0, ru, rv).abs();
            let st = velocity(&p, nu, nv, 1, 1, ru, rv).abs();
            let tt = velocity(&p, nu, nv, 0, 2, ru, rv).abs();
            let side = |sv: f64, d: usize| {
                if sv > 2.0 * t2 / (range[d] * range[d]) { (2.0 * t2 / sv).sqrt() } else { range[d] }
            };
            if ss != 0.0 && tt != 0.0 {
                let (ttq, ssq) = (ss.sqrt(), tt.sqrt());
                let ds = (4.0 * t2 * ttq / (ss * ttq + st * ssq)).sqrt();
                let dt = (4.0 * t2 * ssq / (tt * ssq + st * ttq)).sqrt();
                s.step = [ds.min(ru), dt.min(rv)];
                s.side = [side(ss, 0), side(tt, 1)];
            } else if ss != 0.0 {
                let x = rv * st;
                s.step[0] = (((x * x + 8.0 * t2 * ss).sqrt() - x) / ss).min(ru);
                s.side[0] = side(ss, 0);
            } else if tt != 0.0 {
                let x = ru * st;
                s.step[1] = (((x * x + 8.0 * t2 * tt).sqrt() - x) / tt).min(rv);
                s.side[1] = side(tt, 1);
            } else if 4.0 * t2 <= st * ru * rv {
                let area = 4.0 * t2 / st;
                s.step = [(area * ru / rv).sqrt().min(ru), (area * rv / ru).sqrt().min(rv)];
            }
        }
    }
    s
}

impl BezierPatch {
    /// The two halves at the middle of u (`dir` 0) or v (1).
    fn split(&self, dir: usize) -> (BezierPatch, BezierPatch) {
        let (ou, ov) = (self.ou, self.ov);
        let mut lo = self.clone();
        let mut hi = self.clone();
        if dir == 0 {
            for j in 0..ov {
                let c = BezierCurve { pts: (0..ou).map(|i| self.pts[i * ov + j]).collect() };
                let (l, h) = c.split(0.5);
                for i in 0..ou {
                    lo.pts[i * ov + j] = l.pts[i];
                    hi.pts[i * ov + j] = h.pts[i];
                }
            }
        } else {
            for i in 0..ou {
                let c = BezierCurve { pts: self.pts[i * ov..(i + 1) * ov].to_vec() };
                let (l, h) = c.split(0.5);
                lo.pts[i * ov..(i + 1) * ov].copy_from_slice(&l.pts);
                hi.pts[i * ov..(i + 1) * ov].copy_from_slice(&h.pts);
            }
        }
        (lo, hi)
    }
}

/// A piece of the surface drawn as one grid: its Bézier patch over [u0, u1] × [v0, v1], `su` × `sv` cells.
struct Piece {
    patch: BezierPatch,
    u: (f64, f64),
    v: (f64, f64),
    su: usize,
    sv: usize,
}

/// GLU's `Subdivider::samplingSplit` then `Slicer::slice_new`'s grid sizes: halves a patch while a step is below
/// its minimum, then takes the grid lines the slicer would (interior lines 1 + ⌊range/du⌋ in u, ⌊range/dv⌋ in v,
/// evenly spaced), or the boundary sampling when a direction needs no interior line.
#[allow(clippy::too_many_arguments)]
fn pieces_of(
    props: &Properties,
    m: Option<&DMat4>,
    patch: BezierPatch,
    u: (f64, f64),
    v: (f64, f64),
    depth: u32,
    param: usize,
    out: &mut Vec<Piece>,
) {
    let (ru, rv) = (u.1 - u.0, v.1 - v.0);
    let s = patch_steps(props, m, &patch, ru, rv);
    let need = [s.step[0] < s.min[0], s.step[1] < s.min[1]];
    if (need[0] || need[1]) && depth > 0 {
        let dir = if !need[0] {
            1
        } else if !need[1] {
            0
        } else {
            1 - param
        };
        let (lo, hi) = patch.split(dir);
        if dir == 0 {
            let mid = 0.5 * (u.0 + u.1);
            pieces_of(props, m, lo, (u.0, mid), v, depth - 1, dir, out);
            pieces_of(props, m, hi, (mid, u.1), v, depth - 1, dir, out);
        } else {
            let mid = 0.5 * (v.0 + v.1);
            pieces_of(props, m, lo, u, (v.0, mid), depth - 1, dir, out);
            pieces_of(props, m, hi, u, (mid, v.1), depth - 1, dir, out);
        }
        return;
    }
    let ulines = if s.step[0] > ru { 2 } else { 3 + ((ru / s.step[0]).min(MAX_STEPS as f64) as usize) };
    let vlines = if s.step[1] >= rv { 2 } else { 2 + ((rv / s.step[1]).min(MAX_STEPS as f64) as usize) };
    let (su, sv) = if ulines <= 2 || vlines <= 2 {
        let su = if ulines <= 2 { 1 } else { steps(ru, s.side[0]) };
        let sv = if vlines <= 2 { 1 } else { steps(rv, s.side[1]) };
        (su, sv)
    } else {
        (ulines - 1, vlines - 1)
    };
    out.push(Piece { patch, u, v, su: su.clamp(1, MAX_STEPS), sv: sv.clamp(1, MAX_STEPS) });
}

/// The vertex map's Bézier patch on spans (iu, iv).
fn extract(vm: &SurfaceMap, iu: usize, iv: usize) -> BezierPatch {
    let (pu, ov) = (vm.u.order - 1, vm.v.order);
    let nv = vm.nv();
    // v first, for the u control rows the span uses.
    let rows: Vec<Vec<[f64; 4]>> =
        (iu - pu..=iu).map(|a| vm.v.bezier(iv, 4, &|j| homogeneous(vm.ctrl[a * nv + j], vm.ty))).collect();
    let mut pts = vec![[0.0; 4]; vm.u.order * ov];
    for b in 0..ov {
        let col = vm.u.bezier(iu, 4, &|a| rows[a + pu - iu][b]);
        for (i, c) in col.into_iter().enumerate() {
            pts[i * ov + b] = c;
        }
    }
    BezierPatch { ou: vm.u.order, ov, pts }
}

#[cfg(test)]
pub(super) fn extract_for_test(vm: &SurfaceMap, iu: usize, iv: usize) -> BezierPatch {
    extract(vm, iu, iv)
}

/// Evaluates the surface at global (u, v) on a piece: the events of one vertex.
struct Evaluator<'a> {
    attrs: Vec<&'a SurfaceMap>,
    auto_normal: bool,
}

impl Evaluator<'_> {
    fn vertex(&self, piece: &Piece, u: f64, v: f64, out: &mut Vec<Event>) {
        for m in &self.attrs {
            push_attribute(m.ty, m.eval(u, v), out);
        }
        let s = (u - piece.u.0) / (piece.u.1 - piece.u.0);
        let t = (v - piece.v.0) / (piece.v.1 - piece.v.0);
        let (p, pu, pv) = piece.patch.eval(s, t);
        if self.auto_normal {
            let mut n = normal(p, pu, pv);
            if n.is_none() {
                // A degenerate point (a collapsed edge): the normal a little way towards the piece's centre.
                let (p2, pu2, pv2) = piece.patch.eval(s + (0.5 - s) * 1e-3, t + (0.5 - t) * 1e-3);
                n = normal(p2, pu2, pv2);
            }
            out.push(Event::Normal(n.unwrap_or([0.0, 0.0, 1.0])));
        }
        out.push(Event::Vertex(p));
    }
}

/// ∂(p/w)/∂u × ∂(p/w)/∂v, normalized (None when zero).
fn normal(p: [f64; 4], pu: [f64; 4], pv: [f64; 4]) -> Option<[f32; 3]> {
    let d = |dp: [f64; 4]| [0, 1, 2].map(|k| dp[k] * p[3] - p[k] * dp[3]);
    let (a, b) = (d(pu), d(pv));
    let n = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    let l = len2(n).sqrt();
    (l > 0.0 && l.is_finite()).then(|| n.map(|x| (x / l) as f32))
}

/// Sutherland–Hodgman: the part of a closed polygon on one side of the line `axis` = `value` (`above`: ≥).
fn clip(poly: &[[f64; 2]], axis: usize, value: f64, above: bool) -> Vec<[f64; 2]> {
    let inside = |p: &[f64; 2]| if above { p[axis] >= value } else { p[axis] <= value };
    let mut out = Vec::with_capacity(poly.len() + 4);
    for (k, cur) in poly.iter().enumerate() {
        let prev = &poly[(k + poly.len() - 1) % poly.len()];
        let (ci, pi) = (inside(cur), inside(prev));
        if ci != pi {
            let t = (value - prev[axis]) / (cur[axis] - prev[axis]);
            let mut x = [prev[0] + t * (cur[0] - prev[0]), prev[1] + t * (cur[1] - prev[1])];
            x[axis] = value;
            out.push(x);
        }
        if ci {
            out.push(*cur);
        }
    }
    out
}

fn clip_rect(polys: &[Vec<[f64; 2]>], u: (f64, f64), v: (f64, f64)) -> Vec<Vec<[f64; 2]>> {
    polys
        .iter()
        .map(|p| {
            let p = clip(p, 0, u.0, true);
            let p = clip(&p, 0, u.1, false);
            let p = clip(&p, 1, v.0, true);
            clip(&p, 1, v.1, false)
        })
        .filter(|p| p.len() >= 3)
        .collect()
}

/// The triangles of the region of positive winding number of `polys` (the tessellator, rule POSITIVE).
fn triangulate(tess: &mut Tessellator<usize, ()>, polys: &[Vec<[f64; 2]>]) -> Vec<[[f64; 2]; 3]> {
    let mut coords: Vec<[f64; 2]> = Vec::new();
    let mut events = tess.begin_polygon(());
    for p in polys {
        events.extend(tess.begin_contour());
        for q in p {
            events.extend(tess.vertex([q[0], q[1], 0.0], coords.len()));
            coords.push(*q);
        }
        events.extend(tess.end_contour());
    }
    events.extend(tess.end_polygon());
    let mut combined: Vec<[f64; 2]> = Vec::new();
    let mut tris = Vec::new();
    let mut prim: (u32, Vec<[f64; 2]>) = (0, Vec::new());
    let flush = |prim: &mut (u32, Vec<[f64; 2]>), tris: &mut Vec<[[f64; 2]; 3]>| {
        let v = &prim.1;
        match prim.0 {
            GL_TRIANGLES => tris.extend(v.chunks_exact(3).map(|c| [c[0], c[1], c[2]])),
            GL_TRIANGLE_FAN => tris.extend((1..v.len().saturating_sub(1)).map(|k| [v[0], v[k], v[k + 1]])),
            GL_TRIANGLE_STRIP => tris.extend(
                (0..v.len().saturating_sub(2))
                    .map(|k| if k % 2 == 0 { [v[k], v[k + 1], v[k + 2]] } else { [v[k + 1], v[k], v[k + 2]] }),
            ),
            _ => {}
        }
        prim.1.clear();
    };
    for e in events {
        match e {
            TessEvent::Combine { request, .. } => combined.push([request.coords[0], request.coords[1]]),
            TessEvent::Begin { mode, .. } => prim.0 = mode,
            TessEvent::Vertex { vertex, .. } => prim.1.push(match vertex {
                TessVertex::Input(i) => coords[i],
                TessVertex::Combined(k) => combined[k],
            }),
            TessEvent::End { .. } => flush(&mut prim, &mut tris),
            _ => {}
        }
    }
    for t in &mut tris {
        let area = (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (t[1][1] - t[0][1]);
        if area < 0.0 {
            t.swap(1, 2);
        }
    }
    tris
}

/// A trim loop's polyline: the points of its curves in order (NURBS trim curves sampled `density` steps per
/// unit of parameter-space length of their control polygon and order), closed by joining its ends.
fn trim_loop(curves: &[TrimCurve], density: f64, budget: &mut usize) -> Option<Vec<[f64; 2]>> {
    let mut pts: Vec<[f64; 2]> = Vec::new();
    for c in curves {
        match c {
            TrimCurve::Pwl(p) => pts.extend(p.iter().copied()),
            TrimCurve::Nurbs(m) => {
                for (i, a, b) in m.knots.spans() {
                    let bez = BezierCurve { pts: m.knots.bezier(i, 4, &|j| homogeneous(m.ctrl[j], m.ty)) };
                    let flat: Vec<[f64; 3]> = bez.pts.iter().map(|p| [p[0] / p[3], p[1] / p[3], 0.0]).collect();
                    let len: f64 = flat.windows(2).map(|w| len2(sub(w[1], w[0])).sqrt()).sum();
                    let n = ((len * density).ceil() as usize).clamp(1, MAX_STEPS);
                    let _ = (a, b);
                    for k in 0..=n {
                        let p = bez.eval(k as f64 / n as f64);
                        pts.push([p[0] / p[3], p[1] / p[3]]);
                    }
                }
            }
        }
        if pts.len() > *budget {
            return None;
        }
    }
    pts.dedup();
    while pts.len() > 1 && pts.first() == pts.last() {
        pts.pop();
    }
    *budget -= pts.len();
    (pts.len() >= 3 && pts.iter().all(|p| p[0].is_finite() && p[1].is_finite())).then_some(pts)
}

/// How far apart (in u or in v) the end of a trim curve and the start of the next may be: GLU's `ZERO` of its
/// `Arc::isDisconnected`.
const TRIM_JOIN: f64 = 1e-5;

/// The first and last points (u, v) of a trim curve.
fn trim_ends(c: &TrimCurve) -> Option<([f64; 2], [f64; 2])> {
    match c {
        TrimCurve::Pwl(p) => Some((*p.first()?, *p.last()?)),
        TrimCurve::Nurbs(m) => {
            let spans = m.knots.spans();
            let point = |i: usize, t: f64| {
                let bez = BezierCurve { pts: m.knots.bezier(i, 4, &|j| homogeneous(m.ctrl[j], m.ty)) };
                let p = bez.eval(t);
                [p[0] / p[3], p[1] / p[3]]
            };
            Some((point(spans.first()?.0, 0.0), point(spans.last()?.0, 1.0)))
        }
    }
}

/// GLU's checks of the trim loops, made as gluEndSurface draws (Mesa GLU raises them from its subdivider and
/// abandons the surface): GLU_NURBS_ERROR31 ("unconnected trim curves") when a NURBS trim curve does not meet the
/// curve before or after it in its loop within `TRIM_JOIN` (GLU checks only the joins next to a NURBS curve, where
/// it samples the curve; joins of two gluPwlCurves are not checked); GLU_NURBS_ERROR28 ("intersecting or
/// misoriented trim curves") when two edges of the sampled loops cross (within a loop or between loops), or when
/// a loop that no other loop contains runs clockwise.
fn inconsistent_trims(trims: &[Vec<TrimCurve>], loops: &[Vec<[f64; 2]>]) -> Option<u32> {
    for t in trims {
        let ends: Vec<Option<([f64; 2], [f64; 2])>> = t.iter().map(trim_ends).collect();
        for (i, c) in t.iter().enumerate() {
            let j = (i + 1) % t.len();
            if !matches!(c, TrimCurve::Nurbs(_)) && !matches!(t[j], TrimCurve::Nurbs(_)) {
                continue;
            }
            if let (Some((_, end)), Some((start, _))) = (ends[i], ends[j])
                && ((end[0] - start[0]).abs() > TRIM_JOIN || (end[1] - start[1]).abs() > TRIM_JOIN)
            {
                return Some(31);
            }
        }
    }
    if edges_cross(loops) {
        return Some(28);
    }
    for (i, l) in loops.iter().enumerate() {
        let inside_another = loops.iter().enumerate().any(|(j, m)| j != i && inside(l[0], m));
        if !inside_another && signed_area(l) < 0.0 {
            return Some(28);
        }
    }
    None
}

/// Twice the signed area of a closed polygon (positive counter-clockwise).
fn signed_area(l: &[[f64; 2]]) -> f64 {
    (0..l.len())
        .map(|i| {
            let (a, b) = (l[i], l[(i + 1) % l.len()]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum()
}

/// Whether `p` lies inside the closed polygon `l` (even-odd rule; a point on an edge may go either way).
fn inside(p: [f64; 2], l: &[[f64; 2]]) -> bool {
    let mut odd = false;
    for i in 0..l.len() {
        let (a, b) = (l[i], l[(i + 1) % l.len()]);
        if (a[1] > p[1]) != (b[1] > p[1]) && p[0] < a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]) {
            odd = !odd;
        }
    }
    odd
}

/// Whether two edges of the closed polygons properly cross (each edge's end points strictly on either side of
/// the other's line: touching, shared end points and collinear overlaps do not count). Edges are swept by their
/// least u, so that only edges whose u ranges overlap are compared.
fn edges_cross(loops: &[Vec<[f64; 2]>]) -> bool {
    let mut edges: Vec<([f64; 2], [f64; 2])> =
        loops.iter().flat_map(|l| (0..l.len()).map(move |i| (l[i], l[(i + 1) % l.len()]))).collect();
    edges.sort_by(|a, b| a.0[0].min(a.1[0]).total_cmp(&b.0[0].min(b.1[0])));
    let orient = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    for (i, &(a, b)) in edges.iter().enumerate() {
        let umax = a[0].max(b[0]);
        for &(c, d) in &edges[i + 1..] {
            if c[0].min(d[0]) > umax {
                break;
            }
            if orient(a, b, c) * orient(a, b, d) < 0.0 && orient(c, d, a) * orient(c, d, b) < 0.0 {
                return true;
            }
        }
    }
    false
}

/// gluEndSurface: the events of a NURBS surface.
pub(super) fn surface(props: &Properties, view: &View, maps: &[SurfaceMap], trims: &[Vec<TrimCurve>]) -> Vec<Event> {
    let Some(vm) = maps.iter().find(|m| m.ty.kind == MapKind::Vertex) else {
        return Vec::new();
    };
    if trims.iter().flatten().any(|c| matches!(c, TrimCurve::Nurbs(m) if m.ty.kind != MapKind::Trim)) {
        return vec![super::nurbs_error(14)];
    }
    let (uspans, vspans) = (vm.u.spans(), vm.v.spans());
    if uspans.len() * vspans.len() > MAX_PATCHES {
        return vec![Event::Error(GLU_OUT_OF_MEMORY)];
    }
    let m = sampling_matrix(props, view);
    let optimize = trims.is_empty()
        && props.sampling_method == SamplingMethod::DomainDistance
        && props.display_mode != DisplayMode::OutlinePatch;
    let mut pieces = Vec::new();
    for &(iu, u0, u1) in &uspans {
        for &(iv, v0, v1) in &vspans {
            let patch = extract(vm, iu, iv);
            if props.culling && culled(view, &patch.pts) {
                continue;
            }
            if optimize {
                let su = ((props.u_step * (u1 - u0)) as usize).clamp(1, MAX_STEPS);
                let sv = ((props.v_step * (v1 - v0)) as usize).clamp(1, MAX_STEPS);
                pieces.push(Piece { patch, u: (u0, u1), v: (v0, v1), su, sv });
            } else {
                pieces_of(props, m.as_ref(), patch, (u0, u1), (v0, v1), MAX_SUBDIVISIONS, 0, &mut pieces);
            }
            if pieces.len() > MAX_PATCHES * 4 {
                return vec![Event::Error(GLU_OUT_OF_MEMORY)];
            }
        }
    }
    // The vertex budget: every grid scaled down alike.
    let total: f64 = pieces.iter().map(|p| ((p.su + 1) * (p.sv + 1)) as f64).sum();
    let cost =
        vm.u.order * vm.v.order + maps.iter().map(|m| m.u.order * m.v.order * (m.u.order + m.v.order)).sum::<usize>();
    let budget = MAX_VERTICES.min(WORK / cost.max(1)) as f64;
    if total > budget {
        let f = (budget / total).sqrt();
        for p in &mut pieces {
            p.su = ((p.su as f64 * f) as usize).max(1);
            p.sv = ((p.sv as f64 * f) as usize).max(1);
        }
    }
    // Trim loops, sampled as finely as the finest grid.
    let density =
        pieces.iter().map(|p| (p.su as f64 / (p.u.1 - p.u.0)).max(p.sv as f64 / (p.v.1 - p.v.0))).fold(1.0, f64::max);
    let mut budget = MAX_TRIM_POINTS;
    let mut loops = Vec::new();
    for t in trims {
        match trim_loop(t, density.min(MAX_STEPS as f64), &mut budget) {
            Some(l) => loops.push(l),
            None if budget == 0 || t.iter().any(|c| matches!(c, TrimCurve::Pwl(p) if p.len() > MAX_TRIM_POINTS)) => {
                return vec![Event::Error(GLU_OUT_OF_MEMORY)];
            }
            None => {}
        }
    }
    if let Some(code) = inconsistent_trims(trims, &loops) {
        return vec![super::nurbs_error(code)];
    }
    let mut attrs: Vec<&SurfaceMap> = maps.iter().filter(|m| m.ty.kind != MapKind::Vertex).collect();
    attrs.sort_by_key(|m| attribute_order(m.ty.kind));
    let has_normal = attrs.iter().any(|m| m.ty.kind == MapKind::Normal);
    let ev = Evaluator { attrs, auto_normal: view.auto_normal && !has_normal };
    let mut out = Vec::new();
    // GL_AUTO_NORMAL's normals are evaluated values too: they do not update the current normal (GL 2.1 §5.1).
    let save = ev.auto_normal || ev.attrs.iter().any(|m| m.ty.kind != MapKind::Index);
    if save {
        out.push(Event::SaveCurrent);
    }
    if props.display_mode == DisplayMode::OutlinePatch {
        outline_patches(&ev, vm, &pieces, &loops, trims.is_empty(), &mut out);
        if save {
            out.push(Event::RestoreCurrent);
        }
        return out;
    }
    let mut tess: Tessellator<usize, ()> = Tessellator::new();
    tess.set_winding_rule(WindingRule::Positive);
    tess.normal(0.0, 0.0, 1.0);
    // GLU_OUTLINE_POLYGON: line primitives, the grid's lines where GLU draws its interior with glEvalMesh2(GL_LINE)
    // (no diagonals; Mesa's outline mesh has the same samples as its filled one) and the outlines of the
    // triangles of the cells a trim loop crosses, where GLU draws triangles in polygon mode GL_LINE.
    let lines = props.display_mode == DisplayMode::OutlinePolygon;
    for piece in &pieces {
        draw_piece(&ev, piece, (!trims.is_empty()).then_some(&loops[..]), lines, &mut tess, &mut out);
    }
    if save {
        out.push(Event::RestoreCurrent);
    }
    out
}

/// Draws one piece: its grid's cells inside the trim region as strips (or grid lines), the cells a trim loop
/// crosses as the triangles of their part inside.
fn draw_piece(
    ev: &Evaluator,
    piece: &Piece,
    loops: Option<&[Vec<[f64; 2]>]>,
    lines: bool,
    tess: &mut Tessellator<usize, ()>,
    out: &mut Vec<Event>,
) {
    let (su, sv) = (piece.su, piece.sv);
    let gu = |i: usize| if i == su { piece.u.1 } else { piece.u.0 + (piece.u.1 - piece.u.0) * i as f64 / su as f64 };
    let gv = |j: usize| if j == sv { piece.v.1 } else { piece.v.0 + (piece.v.1 - piece.v.0) * j as f64 / sv as f64 };
    let polys = loops.map(|l| clip_rect(l, piece.u, piece.v));
    if polys.as_ref().is_some_and(|p| p.is_empty()) {
        return;
    }
    for j in 0..sv {
        let (v0, v1) = (gv(j), gv(j + 1));
        // Which cells are inside (true), outside (false) or crossed (None).
        let mut cells: Vec<Option<bool>> = vec![Some(true); su];
        let mut row_polys = Vec::new();
        if let Some(polys) = &polys {
            row_polys = clip_rect(polys, piece.u, (v0, v1));
            let vc = 0.5 * (v0 + v1);
            let mut crossings: Vec<(f64, i32)> = Vec::new();
            for p in &row_polys {
                for k in 0..p.len() {
                    let (a, b) = (p[k], p[(k + 1) % p.len()]);
                    // Edges along the row's borders or along a grid line cross no cell's interior.
                    let on_border = a[1] == b[1] && (a[1] == v0 || a[1] == v1);
                    let on_grid = a[0] == b[0] && is_grid(a[0], su, &gu);
                    if !on_border && !on_grid {
                        let (lo, hi) = (a[0].min(b[0]), a[0].max(b[0]));
                        let first = cell_of(lo, piece.u, su);
                        let last = cell_of(hi, piece.u, su);
                        for c in cells.iter_mut().take(last + 1).skip(first) {
                            *c = None;
                        }
                    }
                    if (a[1] < vc) != (b[1] < vc) {
                        let x = a[0] + (vc - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
                        // A ray to −u: a downward edge on the left of a CCW loop's inside counts +1.
                        crossings.push((x, if b[1] < a[1] { 1 } else { -1 }));
                    }
                }
            }
            crossings.sort_by(|a, b| a.0.total_cmp(&b.0));
            // Winding number at each cell's centre: the crossings to its left (a ray to −u).
            let mut w = 0;
            let mut k = 0;
            for (i, c) in cells.iter_mut().enumerate() {
                let uc = 0.5 * (gu(i) + gu(i + 1));
                while k < crossings.len() && crossings[k].0 < uc {
                    w += crossings[k].1;
                    k += 1;
                }
                if c.is_some() {
                    *c = Some(w > 0);
                }
            }
        }
        // Runs of inside cells: triangle strips (or grid lines).
        let mut i = 0;
        while i < su {
            if cells[i] != Some(true) {
                i += 1;
                continue;
            }
            let start = i;
            while i < su && cells[i] == Some(true) {
                i += 1;
            }
            if lines {
                for v in [v0, v1] {
                    out.push(Event::Begin(GL_LINE_STRIP));
                    for c in start..=i {
                        ev.vertex(piece, gu(c), v, out);
                    }
                    out.push(Event::End);
                }
                out.push(Event::Begin(GL_LINES));
                for c in start..=i {
                    ev.vertex(piece, gu(c), v0, out);
                    ev.vertex(piece, gu(c), v1, out);
                }
                out.push(Event::End);
            } else {
                out.push(Event::Begin(GL_TRIANGLE_STRIP));
                for c in start..=i {
                    ev.vertex(piece, gu(c), v1, out);
                    ev.vertex(piece, gu(c), v0, out);
                }
                out.push(Event::End);
            }
        }
        // Crossed cells: the tessellator's triangles of their part inside.
        if cells.contains(&None) {
            let mut tris = Vec::new();
            for (i, c) in cells.iter().enumerate() {
                if c.is_none() {
                    let part = clip_rect(&row_polys, (gu(i), gu(i + 1)), (v0, v1));
                    if !part.is_empty() {
                        tris.extend(triangulate(tess, &part));
                    }
                }
            }
            if lines {
                for t in &tris {
                    out.push(Event::Begin(GL_LINE_LOOP));
                    for q in t {
                        ev.vertex(piece, q[0], q[1], out);
                    }
                    out.push(Event::End);
                }
            } else if !tris.is_empty() {
                out.push(Event::Begin(GL_TRIANGLES));
                for t in &tris {
                    for q in t {
                        ev.vertex(piece, q[0], q[1], out);
                    }
                }
                out.push(Event::End);
            }
        }
    }
}

/// Whether `u` is one of the grid's u lines.
fn is_grid(u: f64, su: usize, gu: &dyn Fn(usize) -> f64) -> bool {
    (0..=su).any(|i| gu(i) == u)
}

/// The cell of a grid of `n` cells over `range` holding `x` (clamped).
fn cell_of(x: f64, range: (f64, f64), n: usize) -> usize {
    let t = (x - range.0) / (range.1 - range.0) * n as f64;
    if t.is_finite() && t > 0.0 { (t as usize).min(n - 1) } else { 0 }
}

/// GLU_OUTLINE_PATCH: each piece's boundary (untrimmed), or the trim loops and the knot lines inside the trim
/// region, as line strips on the surface.
fn outline_patches(
    ev: &Evaluator,
    vm: &SurfaceMap,
    pieces: &[Piece],
    loops: &[Vec<[f64; 2]>],
    untrimmed: bool,
    out: &mut Vec<Event>,
) {
    let piece_at = |u: f64, v: f64| {
        pieces.iter().find(|p| u >= p.u.0 && u <= p.u.1 && v >= p.v.0 && v <= p.v.1).or_else(|| pieces.first())
    };
    let strip = |pts: &[[f64; 2]], out: &mut Vec<Event>| {
        out.push(Event::Begin(GL_LINE_STRIP));
        for q in pts {
            if let Some(p) = piece_at(q[0], q[1]) {
                ev.vertex(p, q[0].clamp(p.u.0, p.u.1), q[1].clamp(p.v.0, p.v.1), out);
            }
        }
        out.push(Event::End);
    };
    if untrimmed {
        for p in pieces {
            let us: Vec<f64> = (0..=p.su).map(|i| p.u.0 + (p.u.1 - p.u.0) * i as f64 / p.su as f64).collect();
            let vs: Vec<f64> = (0..=p.sv).map(|j| p.v.0 + (p.v.1 - p.v.0) * j as f64 / p.sv as f64).collect();
            let mut ring: Vec<[f64; 2]> = us.iter().map(|&u| [u, p.v.0]).collect();
            ring.extend(vs.iter().skip(1).map(|&v| [p.u.1, v]));
            ring.extend(us.iter().rev().skip(1).map(|&u| [u, p.v.1]));
            ring.extend(vs.iter().rev().skip(1).map(|&v| [p.u.0, v]));
            out.push(Event::Begin(GL_LINE_STRIP));
            for q in &ring {
                ev.vertex(p, q[0], q[1], out);
            }
            out.push(Event::End);
        }
        return;
    }
    for l in loops {
        let mut closed = l.clone();
        closed.push(l[0]);
        strip(&closed, out);
    }
    // The knot lines inside the region.
    let (ur, vr) = (vm.u.range(), vm.v.range());
    let inner = |k: &KnotVector, r: (f64, f64)| -> Vec<f64> {
        let mut v: Vec<f64> = k.knots.iter().copied().filter(|&x| x > r.0 && x < r.1).collect();
        v.dedup();
        v
    };
    for (axis, lines, other) in [(0, inner(&vm.u, ur), vr), (1, inner(&vm.v, vr), ur)] {
        for c in lines {
            let mut xs: Vec<(f64, i32)> = Vec::new();
            for l in loops {
                for k in 0..l.len() {
                    let (a, b) = (l[k], l[(k + 1) % l.len()]);
                    if (a[axis] < c) != (b[axis] < c) {
                        let t = (c - a[axis]) / (b[axis] - a[axis]);
                        xs.push((
                            a[1 - axis] + t * (b[1 - axis] - a[1 - axis]),
                            if b[axis] > a[axis] { 1 } else { -1 },
                        ));
                    }
                }
            }
            xs.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut w = 0;
            for k in 0..xs.len() {
                w += xs[k].1;
                if w != 0 && k + 1 < xs.len() {
                    let (s0, s1) = (xs[k].0, xs[k + 1].0);
                    let n = 16;
                    let pts: Vec<[f64; 2]> = (0..=n)
                        .map(|i| {
                            let s = (s0 + (s1 - s0) * i as f64 / n as f64).clamp(other.0, other.1);
                            if axis == 0 { [c, s] } else { [s, c] }
                        })
                        .collect();
                    strip(&pts, out);
                }
            }
        }
    }
}
