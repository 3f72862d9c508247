//! Unit tests: the Bézier pieces against an independent f64 de Boor (Cox–de Boor recursion), a rational
//! quadratic circle, the knot checks, the state machine's errors, sampling counts and trimming.

#![allow(clippy::needless_range_loop, clippy::useless_vec)]

use super::spline::{self, KnotVector};
use super::*;

/// The B-spline basis N_{i,k}(t) by the Cox–de Boor recursion (an implementation independent of `spline`'s),
/// its limit from the left at t (spans (t_i, t_{i+1}]) when `left`.
fn basis_side(knots: &[f64], i: usize, k: usize, t: f64, left: bool) -> f64 {
    if k == 1 {
        let inside = if left { knots[i] < t && t <= knots[i + 1] } else { knots[i] <= t && t < knots[i + 1] };
        return if inside { 1.0 } else { 0.0 };
    }
    let basis = |knots: &[f64], i, k, t| basis_side(knots, i, k, t, left);
    let mut v = 0.0;
    let d1 = knots[i + k - 1] - knots[i];
    if d1 > 0.0 {
        v += (t - knots[i]) / d1 * basis(knots, i, k - 1, t);
    }
    let d2 = knots[i + k] - knots[i + 1];
    if d2 > 0.0 {
        v += (knots[i + k] - t) / d2 * basis(knots, i + 1, k - 1, t);
    }
    v
}

fn reference_curve(knots: &[f64], order: usize, ctrl: &[[f64; 4]], t: f64, left: bool) -> [f64; 4] {
    let mut p = [0.0; 4];
    for (i, c) in ctrl.iter().enumerate() {
        let b = basis_side(knots, i, order, t, left);
        for k in 0..4 {
            p[k] += b * c[k];
        }
    }
    p
}

/// A deterministic generator (xorshift), so the tests need no crate.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn random_knots(rng: &mut Rng, order: usize, n: usize) -> Vec<f64> {
    let mut k: Vec<f64> = (0..order + n).map(|_| (rng.next() * 8.0).floor() / 2.0).collect();
    k.sort_by(f64::total_cmp);
    k
}

#[test]
fn bezier_pieces_match_de_boor() {
    let mut rng = Rng(0x9e3779b97f4a7c15);
    let mut checked = 0;
    for _ in 0..300 {
        let order = 1 + (rng.next() * 6.0) as usize;
        let n = order + (rng.next() * 6.0) as usize;
        let knots = random_knots(&mut rng, order, n);
        if spline::validate(&knots, order as i64).is_err() {
            continue;
        }
        let ctrl: Vec<[f64; 4]> = (0..n).map(|_| [rng.next(), rng.next(), rng.next(), 0.5 + rng.next()]).collect();
        let kv = KnotVector { knots: knots.clone(), order };
        for (i, a, b) in kv.spans() {
            let bez = spline::BezierCurve { pts: kv.bezier(i, 4, &|j| ctrl[j]) };
            for s in [0.0, 0.25, 0.5, 0.9, 1.0] {
                let t = a + (b - a) * s;
                let want = reference_curve(&knots, order, &ctrl, t, s == 1.0);
                let got = bez.eval(s);
                let by_de_boor = kv.eval(t, 4, &|j| ctrl[j]);
                for k in 0..4 {
                    assert!((got[k] - want[k]).abs() < 1e-12, "order {order} knots {knots:?} t {t}");
                    if s < 1.0 {
                        assert!((by_de_boor[k] - want[k]).abs() < 1e-12);
                    }
                }
                checked += 1;
            }
        }
    }
    assert!(checked > 500);
}

#[test]
fn surface_patches_match_tensor_de_boor() {
    let mut rng = Rng(12345);
    for _ in 0..40 {
        let (ou, ov) = (2 + (rng.next() * 3.0) as usize, 2 + (rng.next() * 3.0) as usize);
        let (nu, nv) = (ou + (rng.next() * 3.0) as usize, ov + (rng.next() * 3.0) as usize);
        let ku = random_knots(&mut rng, ou, nu);
        let kvv = random_knots(&mut rng, ov, nv);
        if spline::validate(&ku, ou as i64).is_err() || spline::validate(&kvv, ov as i64).is_err() {
            continue;
        }
        let ctrl: Vec<[f64; 4]> = (0..nu * nv).map(|_| [rng.next(), rng.next(), rng.next(), 1.0]).collect();
        let map = SurfaceMap {
            ty: MapType::from_enum(GL_MAP2_VERTEX_4).unwrap(),
            u: KnotVector { knots: ku.clone(), order: ou },
            v: KnotVector { knots: kvv.clone(), order: ov },
            ctrl: ctrl.clone(),
        };
        for (iu, u0, u1) in map.u.spans() {
            for (iv, v0, v1) in map.v.spans() {
                let patch = render::extract_for_test(&map, iu, iv);
                for (s, t) in [(0.0, 0.0), (0.3, 0.7), (1.0, 0.5)] {
                    let (u, v) = (u0 + (u1 - u0) * s, v0 + (v1 - v0) * t);
                    let mut want = [0.0; 4];
                    for i in 0..nu {
                        for j in 0..nv {
                            let b = basis_side(&ku, i, ou, u, s == 1.0) * basis_side(&kvv, j, ov, v, t == 1.0);
                            for k in 0..4 {
                                want[k] += b * ctrl[i * nv + j][k];
                            }
                        }
                    }
                    let (got, _, _) = patch.eval(s, t);
                    for k in 0..4 {
                        assert!((got[k] - want[k]).abs() < 1e-12);
                    }
                }
            }
        }
    }
}

#[test]
fn rational_quadratic_circle_is_exact() {
    // The unit circle as nine rational quadratic control points (weights 1, √½ at the corners).
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let pts = [
        [1.0, 0.0],
        [1.0, 1.0],
        [0.0, 1.0],
        [-1.0, 1.0],
        [-1.0, 0.0],
        [-1.0, -1.0],
        [0.0, -1.0],
        [1.0, -1.0],
        [1.0, 0.0],
    ];
    let ctrl: Vec<[f64; 4]> = pts
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let w = if i % 2 == 1 { h } else { 1.0 };
            [p[0] * w, p[1] * w, 0.0, w]
        })
        .collect();
    let knots = [0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0, 4.0, 4.0, 4.0];
    let mut n = Nurbs::new();
    n.props.tessellator = true;
    n.props.sampling_method = SamplingMethod::DomainDistance;
    n.props.u_step = 200.0;
    let view = View::default;
    let mut out = render_curve_f64(&mut n, GL_MAP1_VERTEX_4, &knots, 3, ctrl, &view);
    out.retain(|e| matches!(e, Event::Vertex(_)));
    assert!(out.len() > 700);
    for e in out {
        let Event::Vertex(p) = e else { unreachable!() };
        let (x, y) = (p[0] / p[3], p[1] / p[3]);
        assert!(((x * x + y * y).sqrt() - 1.0).abs() < 1e-12, "{x} {y}");
    }
}

#[test]
fn knot_vector_errors_are_glus() {
    let k = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0];
    assert_eq!(spline::validate(&k, 4), Ok(()));
    assert_eq!(spline::validate(&k, 0), Err(1));
    assert_eq!(spline::validate(&k, 25), Err(1));
    assert_eq!(spline::validate(&k[..7], 4), Err(2));
    assert_eq!(spline::validate(&[0.0; 8], 4), Err(3));
    assert_eq!(spline::validate(&[0.0, 0.0, 0.0, 0.0, 1.0, 0.5, 1.0, 1.0], 2), Err(4));
    assert_eq!(spline::validate(&[0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0], 3), Err(5));
    // Mesa's probe: {0,0,0,1,0,1,1,1} with order 4 has an empty valid range (t3 = t4 within 1e-5 after sorting
    // is not checked first: the range check comes before the monotonicity check).
    assert_eq!(spline::validate(&[0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 1.0], 4), Err(3));
}

#[test]
fn state_machine_errors() {
    let view = View::default;
    let mut n = Nurbs::new();
    let codes = |e: Vec<Event>| -> Vec<u32> {
        e.into_iter()
            .filter_map(|e| if let Event::Error(c) = e { Some(c - GLU_NURBS_ERROR1 + 1) } else { None })
            .collect()
    };
    assert_eq!(codes(n.end_surface(&view)), [13]);
    assert_eq!(codes(n.end_curve(&view)), [7]);
    assert_eq!(codes(n.end_trim()), [17]);
    assert_eq!(codes(n.begin_trim(&view)), [15]);
    assert_eq!(codes(n.end_trim()), [18]);
    assert_eq!(codes(n.end_surface(&view)), Vec::<u32>::new());
    assert_eq!(codes(n.begin_surface(&view)), Vec::<u32>::new());
    assert_eq!(codes(n.begin_surface(&view)), [27]);
    assert_eq!(codes(n.end_surface(&view)), Vec::<u32>::new());
    assert_eq!(codes(n.begin_curve(&view)), Vec::<u32>::new());
    assert_eq!(codes(n.begin_curve(&view)), [6, 9]);
    assert_eq!(codes(n.end_curve(&view)), [9]);
    assert_eq!(codes(n.pwl_curve(GLU_MAP1_TRIM_2, 2, Some(&[0.0; 4]), 2, &view)), [19]);
    assert_eq!(n.get_property(GLU_SAMPLING_TOLERANCE), Ok(50.0));
    assert_eq!(n.set_property(GLU_DISPLAY_MODE, 5.0), [Event::Error(GLU_INVALID_VALUE)]);
    assert_eq!(n.set_property(GLU_NURBS_MODE, 5.0), [Event::Error(GLU_INVALID_ENUM)]);
}

#[test]
fn path_length_steps_follow_glu() {
    // Mesa's probe (tessellator mode, loaded matrices, identity transforms, a 400-pixel viewport, tolerance
    // 50): the cubic below gives 15 vertices, 71 at tolerance 10.
    let knots = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0];
    let ctrl = vec![[-1.0, 0.0, 0.0, 0.0], [-0.3, 0.5, 0.0, 0.0], [0.3, -0.5, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0]];
    for (tol, want) in [(50.0, 15), (10.0, 71)] {
        let mut n = Nurbs::new();
        n.props.sampling_tolerance = tol;
        let v = View { viewport: [0, 0, 400, 400], ..View::default() };
        let view = move || v;
        let flat: Vec<f32> = ctrl.iter().flat_map(|p| [p[0] as f32, p[1] as f32, p[2] as f32]).collect();
        let out = n.nurbs_curve(GL_MAP1_VERTEX_3, &knots, 3, Some(&flat), 4, &view);
        assert_eq!(out.iter().filter(|e| matches!(e, Event::Vertex(_))).count(), want);
    }
}

fn flat_surface(n: &mut Nurbs, view: &dyn Fn() -> View, trims: &[Vec<[f64; 3]>]) -> Vec<Event> {
    let k = [0.0, 0.0, 1.0, 1.0];
    let ctrl = [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0];
    let mut out = n.begin_surface(view);
    out.extend(n.nurbs_surface(GL_MAP2_VERTEX_3, &k, &k, (6, 3), Some(&ctrl), 2, 2, view));
    for t in trims {
        out.extend(n.begin_trim(view));
        let flat: Vec<f32> = t.iter().flat_map(|p| [p[0] as f32, p[1] as f32]).collect();
        out.extend(n.pwl_curve(GLU_MAP1_TRIM_2, t.len() as i64, Some(&flat), 2, view));
        out.extend(n.end_trim());
    }
    out.extend(n.end_surface(view));
    out
}

/// The area covered by the triangles the events describe (strips and triangle lists, in the xy plane).
fn area(events: &[Event]) -> f64 {
    let mut a = 0.0;
    let mut mode = 0;
    let mut v: Vec<[f64; 2]> = Vec::new();
    let tri =
        |p: [f64; 2], q: [f64; 2], r: [f64; 2]| ((q[0] - p[0]) * (r[1] - p[1]) - (r[0] - p[0]) * (q[1] - p[1])) / 2.0;
    for e in events {
        match *e {
            Event::Begin(m) => {
                mode = m;
                v.clear();
            }
            Event::Vertex(p) => v.push([p[0] / p[3], p[1] / p[3]]),
            Event::End => {
                if mode == GL_TRIANGLES {
                    for c in v.chunks_exact(3) {
                        let t = tri(c[0], c[1], c[2]);
                        assert!(t >= -1e-15, "clockwise triangle");
                        a += t;
                    }
                } else if mode == GL_TRIANGLE_STRIP {
                    for k in 0..v.len() - 2 {
                        let t = if k % 2 == 0 { tri(v[k], v[k + 1], v[k + 2]) } else { tri(v[k + 1], v[k], v[k + 2]) };
                        assert!(t >= -1e-15, "clockwise strip triangle");
                        a += t;
                    }
                }
            }
            _ => {}
        }
    }
    a
}

#[test]
fn trimming_cuts_out_the_hole() {
    let v = View { viewport: [0, 0, 200, 200], ..View::default() };
    let view = move || v;
    let mut n = Nurbs::new();
    n.props.sampling_tolerance = 5.0;
    assert!((area(&flat_surface(&mut n, &view, &[])) - 1.0).abs() < 1e-12);
    let outer = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]];
    // A clockwise diamond hole of area 2 · 0.3² = 0.18.
    let hole = vec![[0.5, 0.2, 0.0], [0.2, 0.5, 0.0], [0.5, 0.8, 0.0], [0.8, 0.5, 0.0], [0.5, 0.2, 0.0]];
    let out = flat_surface(&mut n, &view, &[outer.clone(), hole.clone()]);
    assert!((area(&out) - 0.82).abs() < 1e-6, "{}", area(&out));
    // The hole alone (no outer loop): only winding 0 and -1, nothing inside.
    let out = flat_surface(&mut n, &view, &[hole]);
    assert!(area(&out).abs() < 1e-12);
}

#[test]
fn huge_descriptions_are_bounded() {
    let view = View::default;
    let mut n = Nurbs::new();
    n.props.sampling_method = SamplingMethod::DomainDistance;
    n.props.u_step = 1e30;
    n.props.v_step = 1e30;
    let k = [0.0, 0.0, 1.0, 1.0];
    let ctrl = [0.0; 12];
    // The bound is on the work (the vertices made), not on time: a timed assertion fails on a loaded machine.
    let out = n.nurbs_surface(GL_MAP2_VERTEX_3, &k, &k, (6, 3), Some(&ctrl), 2, 2, &view);
    assert!(out.iter().filter(|e| matches!(e, Event::Vertex(_))).count() <= 2 * MAX_VERTICES);
}

/// Draws a curve from f64 control points (the f32 interface would round the circle's √½ weights).
fn render_curve_f64(
    n: &mut Nurbs,
    ty: u32,
    knots: &[f64],
    order: usize,
    ctrl: Vec<[f64; 4]>,
    view: &dyn Fn() -> View,
) -> Vec<Event> {
    let map =
        CurveMap { ty: MapType::from_enum(ty).unwrap(), knots: KnotVector { knots: knots.to_vec(), order }, ctrl };
    render::curve(&n.props, &view(), &[map])
}

/// The trim loops GLU rejects while drawing (GLU_NURBS_ERROR28, 31): the error and nothing drawn.
#[test]
fn inconsistent_trim_loops_are_errors_28_and_31() {
    let view = View::default;
    let k = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0];
    let ctrl: Vec<f32> = (0..16).flat_map(|i| [(i / 4) as f32, (i % 4) as f32, 0.0]).collect();
    let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]];
    let arch = [0.2f32, 0.5, 0.2, 0.8, 0.8, 0.8, 0.8, 0.5];
    type Loop<'a> = Vec<(&'a [f32], bool)>;
    let run = |loops: &[Loop]| -> (Vec<u32>, usize) {
        let mut n = Nurbs::new();
        n.props.tessellator = true;
        let mut out = n.begin_surface(&view);
        out.extend(n.nurbs_surface(GL_MAP2_VERTEX_3, &k, &k, (12, 3), Some(&ctrl), 4, 4, &view));
        for l in loops {
            out.extend(n.begin_trim(&view));
            for &(pts, nurbs) in l {
                if nurbs {
                    out.extend(n.nurbs_curve(GLU_MAP1_TRIM_2, &k, 2, Some(pts), 4, &view));
                } else {
                    out.extend(n.pwl_curve(GLU_MAP1_TRIM_2, (pts.len() / 2) as i64, Some(pts), 2, &view));
                }
            }
            out.extend(n.end_trim());
        }
        out.extend(n.end_surface(&view));
        let codes =
            out.iter().filter_map(|e| if let Event::Error(c) = e { Some(c - GLU_NURBS_ERROR1 + 1) } else { None });
        (codes.collect(), out.iter().filter(|e| matches!(e, Event::Vertex(_))).count())
    };
    let flat = |p: &[[f32; 2]]| p.iter().flatten().copied().collect::<Vec<f32>>();
    let (sq, sq_cw) = (flat(&square), flat(&[[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]]));
    let closing = flat(&[[0.8, 0.5], [0.5, 0.2], [0.2, 0.5]]);
    let gap = flat(&[[0.75, 0.5], [0.5, 0.2], [0.2, 0.5]]);
    let crossing = flat(&[[0.5, 0.5], [0.5, 1.5], [1.5, 1.5], [1.5, 0.5], [0.5, 0.5]]);
    let bowtie = flat(&[[0.1, 0.1], [0.9, 0.9], [0.9, 0.1], [0.1, 0.9], [0.1, 0.1]]);
    let inner_ccw = flat(&[[0.2, 0.2], [0.8, 0.2], [0.8, 0.8], [0.2, 0.8], [0.2, 0.2]]);
    // Consistent: a square, a square with a NURBS-and-pwl hole, a counter-clockwise loop inside another.
    let (e, v) = run(&[vec![(&sq, false)]]);
    assert!(e.is_empty() && v > 0);
    let (e, v) = run(&[vec![(&sq, false)], vec![(&arch, true), (&closing, false)]]);
    assert!(e.is_empty() && v > 0, "{e:?}");
    let (e, v) = run(&[vec![(&sq, false)], vec![(&inner_ccw, false)]]);
    assert!(e.is_empty() && v > 0, "{e:?}");
    // 31: a NURBS trim curve and the next one do not meet (0.05 apart), or a lone open NURBS curve.
    assert_eq!(run(&[vec![(&sq, false)], vec![(&arch, true), (&gap, false)]]), (vec![31], 0));
    assert_eq!(run(&[vec![(&sq, false)], vec![(&arch, true)]]), (vec![31], 0));
    // 28: loops crossing each other, a loop crossing itself, a clockwise outermost loop.
    assert_eq!(run(&[vec![(&sq, false)], vec![(&crossing, false)]]), (vec![28], 0));
    assert_eq!(run(&[vec![(&bowtie, false)]]), (vec![28], 0));
    assert_eq!(run(&[vec![(&sq_cw, false)]]), (vec![28], 0));
}
