//! The tessellator against independent references: the area of the region a winding rule selects (from a slab
//! decomposition computed here), point sampling against a crossing-number winding test, edge flags against
//! the contours, and libtess's state machine and combine requests as Mesa's GLU 9.0.2 gives them.

use super::*;

type P2 = [f64; 2];

use crate::test_rng::Rng;

const RULES: [WindingRule; 5] =
    [WindingRule::Odd, WindingRule::NonZero, WindingRule::Positive, WindingRule::Negative, WindingRule::AbsGeqTwo];

/// What a tessellation gave: triangles (positions), line loops, edge flags per triangle edge, combine requests.
#[derive(Default)]
struct Out {
    tris: Vec<[P2; 3]>,
    flags: Vec<[bool; 3]>,
    loops: Vec<Vec<P2>>,
    combines: Vec<CombineRequest>,
    errors: Vec<u32>,
}

fn run(contours: &[Vec<P2>], rule: WindingRule, edge_flags: bool, boundary: bool) -> Out {
    let mut t: Tessellator<usize, ()> = Tessellator::new();
    t.set_winding_rule(rule);
    t.set_boundary_only(boundary);
    t.set_edge_flags(edge_flags);
    t.normal(0.0, 0.0, 1.0);
    let mut pos: Vec<P2> = Vec::new();
    let mut ev = t.begin_polygon(());
    for c in contours {
        ev.extend(t.begin_contour());
        for p in c {
            ev.extend(t.vertex([p[0], p[1], 0.0], pos.len()));
            pos.push(*p);
        }
        ev.extend(t.end_contour());
    }
    ev.extend(t.end_polygon());
    let mut out = Out::default();
    let mut mode = 0;
    let mut prim: Vec<(P2, bool)> = Vec::new();
    let mut flag = true;
    for e in ev {
        match e {
            Event::Error { code, .. } => out.errors.push(code),
            Event::Combine { request, .. } => out.combines.push(request),
            Event::Begin { mode: m, .. } => {
                mode = m;
                prim.clear();
            }
            Event::EdgeFlag { boundary, .. } => flag = boundary,
            Event::Vertex { vertex, .. } => {
                let p = match vertex {
                    Vertex::Input(i) => pos[i],
                    Vertex::Combined(k) => {
                        let c = out.combines[k].coords;
                        [c[0], c[1]]
                    }
                };
                prim.push((p, flag));
            }
            Event::End { .. } => match mode {
                GL_TRIANGLES => {
                    for t in prim.chunks(3) {
                        if t.len() == 3 {
                            out.tris.push([t[0].0, t[1].0, t[2].0]);
                            out.flags.push([t[0].1, t[1].1, t[2].1]);
                        }
                    }
                }
                GL_TRIANGLE_FAN => {
                    for k in 2..prim.len() {
                        out.tris.push([prim[0].0, prim[k - 1].0, prim[k].0]);
                    }
                }
                GL_LINE_LOOP => out.loops.push(prim.iter().map(|p| p.0).collect()),
                m => panic!("unexpected primitive {m}"),
            },
        }
    }
    out
}

fn cross(o: P2, a: P2, b: P2) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// The winding number of `p` (crossing number with signs).
fn winding(contours: &[Vec<P2>], p: P2) -> i32 {
    let mut w = 0;
    for c in contours {
        for k in 0..c.len() {
            let (a, b) = (c[k], c[(k + 1) % c.len()]);
            if a[1] <= p[1] {
                if b[1] > p[1] && cross(a, b, p) > 0.0 {
                    w += 1;
                }
            } else if b[1] <= p[1] && cross(a, b, p) < 0.0 {
                w -= 1;
            }
        }
    }
    w
}

/// The area where `rule` holds, by slabs between the x of every vertex and crossing.
fn rule_area(contours: &[Vec<P2>], rule: WindingRule) -> f64 {
    let mut edges: Vec<(P2, P2, i32)> = Vec::new();
    for c in contours {
        for k in 0..c.len() {
            let (a, b) = (c[k], c[(k + 1) % c.len()]);
            if a[0] < b[0] {
                edges.push((a, b, 1));
            } else if a[0] > b[0] {
                edges.push((b, a, -1));
            }
        }
    }
    let mut xs: Vec<f64> = edges.iter().flat_map(|e| [e.0[0], e.1[0]]).collect();
    for i in 0..edges.len() {
        for j in i + 1..edges.len() {
            let (p1, p2, _) = edges[i];
            let (q1, q2, _) = edges[j];
            let (d1, d2) = (cross(p1, p2, q1), cross(p1, p2, q2));
            let (d3, d4) = (cross(q1, q2, p1), cross(q1, q2, p2));
            if (d1 > 0.0) != (d2 > 0.0) && (d3 > 0.0) != (d4 > 0.0) && d1 != 0.0 && d2 != 0.0 {
                let t = d3 / (d3 - d4);
                xs.push(p1[0] + (p2[0] - p1[0]) * t);
            }
        }
    }
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let y_at = |e: &(P2, P2, i32), x: f64| e.0[1] + (e.1[1] - e.0[1]) * (x - e.0[0]) / (e.1[0] - e.0[0]);
    let mut area = 0.0;
    for w in xs.windows(2) {
        let (x0, x1) = (w[0], w[1]);
        let xm = 0.5 * (x0 + x1);
        let mut span: Vec<(f64, f64, f64, i32)> = edges
            .iter()
            .filter(|e| e.0[0] <= x0 && e.1[0] >= x1)
            .map(|e| (y_at(e, xm), y_at(e, x0), y_at(e, x1), e.2))
            .collect();
        span.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut wind = 0;
        for k in 0..span.len() {
            wind += span[k].3;
            if k + 1 < span.len() && rule.inside(wind) {
                let h0 = span[k + 1].1 - span[k].1;
                let h1 = span[k + 1].2 - span[k].2;
                area += 0.5 * (h0 + h1) * (x1 - x0);
            }
        }
    }
    area
}

fn seg_dist(p: P2, a: P2, b: P2) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l2 = dx * dx + dy * dy;
    let t = if l2 > 0.0 { (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2).clamp(0.0, 1.0) } else { 0.0 };
    ((p[0] - a[0] - t * dx).powi(2) + (p[1] - a[1] - t * dy).powi(2)).sqrt()
}

fn in_tri(t: &[P2; 3], p: P2) -> bool {
    let (d0, d1, d2) = (cross(t[0], t[1], p), cross(t[1], t[2], p), cross(t[2], t[0], p));
    (d0 > 0.0 && d1 > 0.0 && d2 > 0.0) || (d0 < 0.0 && d1 < 0.0 && d2 < 0.0)
}

fn random_contours(rng: &mut Rng, grid: bool) -> Vec<Vec<P2>> {
    let n = 1 + rng.below(3) as usize;
    (0..n)
        .map(|_| {
            let m = 3 + rng.below(10) as usize;
            (0..m)
                .map(|_| if grid { [rng.below(6) as f64, rng.below(6) as f64] } else { [rng.unit(), rng.unit()] })
                .collect()
        })
        .collect()
}

/// Checks one tessellation against the references; returns a description of the first failure.
fn check(contours: &[Vec<P2>], rule: WindingRule, edge_flags: bool, rng: &mut Rng) -> Result<(), String> {
    let out = run(contours, rule, edge_flags, false);
    let want = rule_area(contours, rule);
    let got: f64 = out.tris.iter().map(|t| cross(t[0], t[1], t[2]).abs() * 0.5).sum();
    let extent = contours.iter().flatten().fold(0.0f64, |m, p| m.max(p[0].abs()).max(p[1].abs())).max(1e-300);
    // Crossings come back at GLU's coordinates, from single-precision weights: ~1e-8 off the true point.
    if (want - got).abs() > 1e-6 * extent * extent {
        return Err(format!("area {got} want {want}"));
    }
    for t in &out.tris {
        // (A sliver can turn over when its crossings move to GLU's coordinates.)
        if cross(t[0], t[1], t[2]) < -1e-6 * extent * extent {
            return Err(format!("clockwise triangle {t:?}"));
        }
    }
    for _ in 0..200 {
        let p = [rng.unit() * extent * 1.2 - 0.1 * extent, rng.unit() * extent * 1.2 - 0.1 * extent];
        let near_edge =
            contours.iter().any(|c| (0..c.len()).any(|k| seg_dist(p, c[k], c[(k + 1) % c.len()]) < 1e-6 * extent))
                || out.tris.iter().any(|t| (0..3).any(|k| seg_dist(p, t[k], t[(k + 1) % 3]) < 1e-6 * extent));
        if near_edge {
            continue;
        }
        let covered = out.tris.iter().filter(|t| in_tri(t, p)).count();
        let want = rule.inside(winding(contours, p)) as usize;
        if covered != want {
            return Err(format!("point {p:?}: covered {covered} times, winding {}", winding(contours, p)));
        }
    }
    if edge_flags {
        // A flagged edge has the region on one side only; an unflagged one on both.
        for (t, f) in out.tris.iter().zip(&out.flags) {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                let mid = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
                let (nx, ny) = (-(b[1] - a[1]), b[0] - a[0]);
                let len = (nx * nx + ny * ny).sqrt();
                let eps = 1e-6 * extent / len;
                let left = [mid[0] + nx * eps, mid[1] + ny * eps];
                let right = [mid[0] - nx * eps, mid[1] - ny * eps];
                let (il, ir) = (rule.inside(winding(contours, left)), rule.inside(winding(contours, right)));
                let height = cross(t[0], t[1], t[2]).abs() / len;
                // An unflagged edge along the boundary is the long side of a sliver whose short sides are flagged.
                let on_contour = contours
                    .iter()
                    .any(|c| (0..c.len()).any(|j| seg_dist(mid, c[j], c[(j + 1) % c.len()]) < 1e-6 * extent));
                if height > 1e-5 * extent && il && ir == f[k] && (f[k] || !on_contour) {
                    return Err(format!("edge {a:?}-{b:?} flagged {} with the region on both sides {}", f[k], ir));
                }
            }
        }
    }
    Ok(())
}

#[test]
fn random_polygons_cover_the_winding_rule_region() {
    let mut rng = Rng(7);
    for case in 0..1500 {
        let grid = case % 2 == 1;
        let contours = random_contours(&mut rng, grid);
        for rule in RULES {
            for edge_flags in [false, true] {
                if let Err(e) = check(&contours, rule, edge_flags, &mut rng) {
                    panic!("case {case} {rule:?} edge flags {edge_flags}: {e}\ncontours {contours:?}");
                }
            }
        }
    }
}

#[test]
fn boundary_loops_enclose_the_region() {
    let mut rng = Rng(11);
    for case in 0..600 {
        let contours = random_contours(&mut rng, case % 2 == 1);
        for rule in RULES {
            let out = run(&contours, rule, true, true);
            // The loops, taken as contours under the nonzero rule, select the same area.
            let want = rule_area(&contours, rule);
            let got = rule_area(&out.loops, WindingRule::NonZero);
            assert!((want - got).abs() < 1e-6 * 36.0, "case {case} {rule:?}: {got} vs {want}\n{contours:?}");
            // Each loop winds counter-clockwise around the region: its area is as the positive rule sees it.
            let pos = rule_area(&out.loops, WindingRule::Positive);
            assert!((pos - want).abs() < 1e-6 * 36.0, "case {case} {rule:?}: loops not counter-clockwise");
        }
    }
}

#[test]
fn square_with_hole_in_either_orientation() {
    let outer = vec![[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]];
    let hole_ccw = vec![[3.0, 3.0], [7.0, 3.0], [7.0, 7.0], [3.0, 7.0]];
    let hole_cw: Vec<P2> = hole_ccw.iter().rev().copied().collect();
    let area =
        |c: &[Vec<P2>], r| run(c, r, false, false).tris.iter().map(|t| cross(t[0], t[1], t[2]) * 0.5).sum::<f64>();
    assert_eq!(area(&[outer.clone(), hole_cw.clone()], WindingRule::Odd), 84.0);
    assert_eq!(area(&[outer.clone(), hole_ccw.clone()], WindingRule::Odd), 84.0);
    assert_eq!(area(&[outer.clone(), hole_cw.clone()], WindingRule::NonZero), 84.0);
    assert_eq!(area(&[outer.clone(), hole_ccw.clone()], WindingRule::NonZero), 100.0);
    assert_eq!(area(&[outer.clone(), hole_ccw.clone()], WindingRule::AbsGeqTwo), 16.0);
    assert_eq!(area(&[outer.clone(), hole_cw], WindingRule::Negative), 0.0);
}

fn star() -> Vec<P2> {
    (0..5)
        .map(|i| {
            let a = std::f64::consts::FRAC_PI_2 + i as f64 * 4.0 * std::f64::consts::PI / 5.0;
            [a.cos(), a.sin()]
        })
        .collect()
}

/// Mesa GLU 9.0.2's combine requests for the pentagram (printed by a C program): data as (vertex number, or
/// 100 + the request answering it in GLU's order), weights 0.190983, 0.309017 for each edge.
#[test]
fn pentagram_combines_as_glu() {
    let mut t: Tessellator<usize, ()> = Tessellator::new();
    t.set_winding_rule(WindingRule::Positive);
    t.begin_polygon(());
    t.begin_contour();
    for (i, p) in star().iter().enumerate() {
        t.vertex([p[0], p[1], 0.0], i + 1);
    }
    t.end_contour();
    let ev = t.end_polygon();
    type Request = ([f64; 3], [Option<Vertex<usize>>; 4], [f32; 4]);
    let combines: Vec<Request> = ev
        .iter()
        .filter_map(|e| match e {
            Event::Combine { request, data, .. } => Some((request.coords, *data, request.weights)),
            _ => None,
        })
        .collect();
    assert_eq!(combines.len(), 5);
    // GLU's order: x = -0.363, 0, -0.2245, 0.2245, 0.363; ours is the sweep's (by x).
    let glu_order = [0usize, 2, 1, 3, 4];
    let id = |v: Option<Vertex<usize>>| match v {
        Some(Vertex::Input(i)) => i,
        // Our request k is GLU's request glu_order[k].
        Some(Vertex::Combined(k)) => 100 + glu_order[k],
        None => 0,
    };
    let glu: [([f64; 2], [usize; 4]); 5] = [
        ([-0.363271, -0.118034], [5, 4, 1, 2]),
        ([-0.224514, 0.309017], [3, 4, 1, 100]),
        ([0.0, -0.381966], [5, 100, 3, 2]),
        ([0.224514, 0.309017], [5, 1, 3, 102]),
        ([0.363271, -0.118034], [5, 103, 3, 101]),
    ];
    for (k, (c, d, w)) in combines.iter().enumerate() {
        assert!((c[0] - glu[k].0[0]).abs() < 1e-6 && (c[1] - glu[k].0[1]).abs() < 1e-6, "{k}: {c:?}");
        assert_eq!(d.map(id), glu[k].1, "request {k}");
        for (i, &x) in w.iter().enumerate() {
            let want = if i % 2 == 0 { 0.190983 } else { 0.309017 };
            assert!((x as f64 - want).abs() < 1e-6, "{k}: weights {w:?}");
        }
    }
    // POSITIVE covers the whole star (the centre winds twice).
    let out = run(&[star()], WindingRule::Positive, false, false);
    let area: f64 = out.tris.iter().map(|t| cross(t[0], t[1], t[2]) * 0.5).sum();
    assert!((area - rule_area(&[star()], WindingRule::NonZero)).abs() < 1e-6);
}

/// The error sequences of libtess's state machine (from a C program against Mesa GLU 9.0.2).
#[test]
fn state_errors_as_glu() {
    let errs = |ev: Vec<Event<usize, ()>>| -> Vec<u32> {
        ev.into_iter()
            .filter_map(|e| match e {
                Event::Error { code, .. } => Some(code - 100000),
                _ => None,
            })
            .collect()
    };
    let mut t: Tessellator<usize, ()> = Tessellator::new();
    assert_eq!(errs(t.property(GLU_TESS_WINDING_RULE, 5.0)), Vec::<u32>::new());
    assert_eq!(t.get_property(GLU_TESS_BOUNDARY_ONLY).0, 1.0);
    assert_eq!(t.get_property(GLU_TESS_WINDING_RULE).0, GLU_TESS_WINDING_ODD as f64);
    assert_eq!(errs(t.property(GLU_TESS_WINDING_RULE, 100130.5)), [901]);
    assert_eq!(errs(t.property(GLU_TESS_WINDING_RULE, f64::NAN)), [901]);
    assert_eq!(errs(t.property(GLU_TESS_WINDING_RULE, -1.0)), [901]);
    assert_eq!(errs(t.property(GLU_TESS_TOLERANCE, 2.0)), [901]);
    assert!(errs(t.property(GLU_TESS_TOLERANCE, f64::NAN)).is_empty());
    assert!(t.get_property(GLU_TESS_TOLERANCE).0.is_nan());
    assert_eq!(errs(t.property(5, 0.0)), [900]);
    let (v, e) = t.get_property(5);
    assert_eq!((v, errs(e)), (0.0, vec![900]));
    assert_eq!(errs(t.end_polygon()), [151]);
    assert_eq!(errs(t.end_contour()), [151, 152]);
    assert_eq!(errs(t.vertex([0.0; 3], 0)), [152]);
    assert_eq!(errs(t.begin_polygon(())), [154, 153]);
    assert!(errs(t.end_polygon()).is_empty());
    t.begin_polygon(());
    t.begin_contour();
    assert_eq!(errs(t.vertex([1e200, 0.0, 0.0], 0)), [155]);
    assert_eq!(errs(t.end_polygon()), [154]);
    t.begin_polygon(());
    t.begin_contour();
    assert_eq!(errs(t.begin_polygon(())), [154, 153]);
    assert_eq!(errs(t.delete()), [153]);
}

#[test]
fn quick_path_follows_the_sign_rules() {
    // One convex contour: a fan, reversed when clockwise about the given normal, omitted by the rules that
    // exclude its winding.
    let sq = vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    let cw: Vec<P2> = sq.iter().rev().copied().collect();
    assert_eq!(run(std::slice::from_ref(&sq), WindingRule::Positive, false, false).tris.len(), 2);
    assert_eq!(run(std::slice::from_ref(&sq), WindingRule::Negative, false, false).tris.len(), 0);
    assert_eq!(run(std::slice::from_ref(&cw), WindingRule::Negative, false, false).tris.len(), 2);
    assert_eq!(run(std::slice::from_ref(&cw), WindingRule::AbsGeqTwo, false, false).tris.len(), 0);
    for t in run(&[cw], WindingRule::Odd, false, false).tris {
        assert!(cross(t[0], t[1], t[2]) > 0.0);
    }
    // Degenerate input: nothing, and no crash.
    assert!(run(&[vec![[0.0, 0.0], [1.0, 1.0]]], WindingRule::Odd, true, false).tris.is_empty());
    assert!(run(&[vec![[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]], WindingRule::Odd, true, false).tris.is_empty());
    assert!(run(&[vec![[f64::NAN, 0.0], [1.0, 1.0], [2.0, 0.0]]], WindingRule::Odd, true, false).tris.is_empty());
}

/// A large simple polygon (a 20000-vertex wavy ring with a hole) and a comb of long teeth: the sweep stays fast
/// (no quadratic work for polygons without crossings beyond the active list) and the area is right.
#[test]
fn large_polygons() {
    let n = 20000;
    let ring = |r: f64, ccw: bool| -> Vec<P2> {
        let mut v: Vec<P2> = (0..n)
            .map(|i| {
                let a = i as f64 / n as f64 * std::f64::consts::TAU;
                let rr = r * (1.0 + 0.05 * (a * 37.0).sin());
                [rr * a.cos(), rr * a.sin()]
            })
            .collect();
        if !ccw {
            v.reverse();
        }
        v
    };
    let contours = vec![ring(100.0, true), ring(50.0, false)];
    let t0 = std::time::Instant::now();
    let out = run(&contours, WindingRule::Odd, false, false);
    let area: f64 = out.tris.iter().map(|t| cross(t[0], t[1], t[2]) * 0.5).sum();
    let shoelace = |c: &Vec<P2>| (0..c.len()).map(|k| cross([0.0, 0.0], c[k], c[(k + 1) % c.len()]) * 0.5).sum::<f64>();
    let want = shoelace(&contours[0]) + shoelace(&contours[1]);
    assert!((area - want).abs() < 1e-6 * want, "{area} vs {want}");
    let teeth = 3000;
    let mut comb: Vec<P2> = vec![[0.0, 0.0], [teeth as f64 * 2.0, 0.0]];
    for k in (0..teeth).rev() {
        let x = k as f64 * 2.0;
        comb.extend([[x + 1.5, 1000.0], [x + 0.5, 1000.0], [x + 0.5, 1.0], [x, 1.0]]);
    }
    let out = run(&[comb.clone()], WindingRule::NonZero, false, false);
    let area: f64 = out.tris.iter().map(|t| cross(t[0], t[1], t[2]) * 0.5).sum();
    assert!((area - shoelace(&comb)).abs() < 1e-6 * area);
    assert!(t0.elapsed().as_secs_f64() < 20.0, "took {:?}", t0.elapsed());
}
