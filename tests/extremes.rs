//! Numerics at the extremes, where Mesa 22.3 is wrong or unstable (see `shared/reference/mesa-behaviour.md`,
//! "Which Mesa results are stable enough to assert"), so that comparing with OSMesa proves nothing: each test here
//! computes its expectation in f64 from the GL equations and asserts softgl's pixels against it. The cases Mesa
//! handles stably are the `c_tests/extreme_*.c` programs.
//!
//! Exact coverage of a clip-space triangle: a pixel with NDC centre (X, Y) is covered when some point of the
//! triangle, Σλₖ·Pₖ with λ ≥ 0 and Σλ = 1, has x = X·w, y = Y·w, w > 0 and −w ≤ z ≤ w (GL 1.5 §2.12, the
//! homogeneous view volume; this also gives the "external triangle" of mixed-sign w). Two linear equations in the
//! three λ leave one direction, λ ∝ u × v with uₖ = xₖ − X·wₖ, vₖ = yₖ − Y·wₖ, so coverage is: all λ of one sign,
//! then w and z of the point checked. The colour there is Σλₖ·cₖ (clip-space interpolation is perspective-correct).
//! Pixels whose centre is within 0.02 pixel of the boundary are not asserted (GL leaves ties to the implementation).

use glam::{Vec3, Vec4};
use softgl::state::lighting::{Exponent, LightModelParam, LightParam, MaterialParam, SpotCutoff};
use softgl::{Capability, ClearMask, CompareFunc, Context, ContextConfig, Face, MatrixMode, Precision, Primitive};

type P4 = [f64; 4];

// -------------------------------------------------------------------------------------------------------------
// Helpers

thread_local! {
    /// The precision `context` creates contexts with: Single, or Double in the `*_f64` tests.
    static PRECISION: std::cell::Cell<Precision> = const { std::cell::Cell::new(Precision::Single) };
}

fn context(w: usize, h: usize, depth_bits: u32) -> Context {
    let precision = PRECISION.with(|p| p.get());
    let mut ctx = Context::with_size(ContextConfig { depth_bits, precision, ..Default::default() }, w, h);
    ctx.clear_color(Vec4::new(0.0, 0.0, 0.0, 0.0)).unwrap();
    ctx.clear(ClearMask::COLOR | ClearMask::DEPTH).unwrap();
    ctx
}

fn v4(p: P4) -> Vec4 {
    Vec4::new(p[0] as f32, p[1] as f32, p[2] as f32, p[3] as f32)
}

/// Draws one smooth triangle with clip (= object, matrices are identity) coordinates `p` and colours `c`.
fn draw_triangle(ctx: &mut Context, p: &[P4; 3], c: &[P4; 3]) {
    ctx.begin(Primitive::Triangles).unwrap();
    for k in 0..3 {
        ctx.color(v4(c[k]));
        ctx.vertex(v4(p[k]));
    }
    ctx.end().unwrap();
}

fn pixel(ctx: &mut Context, i: usize, j: usize) -> [u8; 4] {
    let fb = ctx.framebuffer();
    fb.color[j * fb.width() + i]
}

/// rint(clamp(v)·255), ties to even, as the framebuffer conversion.
fn to_byte(v: f64) -> i32 {
    (v.clamp(0.0, 1.0) * 255.0).round_ties_even() as i32
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// The exact colour of the clip-space triangle `p` (colours `c`) at NDC (x, y), or None where it does not cover
/// that point (see the module comment).
fn exact_at(p: &[P4; 3], c: &[P4; 3], x: f64, y: f64) -> Option<[f64; 4]> {
    let u = [0, 1, 2].map(|k| p[k][0] - x * p[k][3]);
    let v = [0, 1, 2].map(|k| p[k][1] - y * p[k][3]);
    let l = cross(u, v);
    let s = l[0] + l[1] + l[2];
    if s == 0.0 || !s.is_finite() {
        return None;
    }
    let l = l.map(|t| t / s);
    if l.iter().any(|&t| t < 0.0) {
        return None;
    }
    let w: f64 = (0..3).map(|k| l[k] * p[k][3]).sum();
    let z: f64 = (0..3).map(|k| l[k] * p[k][2]).sum();
    // w must be positive (NaN fails too).
    if w.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) || z < -w || z > w {
        return None;
    }
    let mut col = [0.0; 4];
    for (i, cc) in col.iter_mut().enumerate() {
        *cc = (0..3).map(|k| l[k] * c[k][i]).sum();
    }
    Some(col)
}

/// What the exact computation says about one pixel.
enum Expect {
    Covered([f64; 4]),
    Empty,
    /// Within 0.02 pixel of an edge: not asserted.
    Boundary,
}

fn expect_pixel(p: &[P4; 3], c: &[P4; 3], i: usize, j: usize, w: usize, h: usize) -> Expect {
    let ndc = |px: f64, n: usize| px * 2.0 / n as f64 - 1.0;
    let (cx, cy) = (i as f64 + 0.5, j as f64 + 0.5);
    let centre = exact_at(p, c, ndc(cx, w), ndc(cy, h));
    let d = 0.02;
    let around = [(d, d), (-d, d), (d, -d), (-d, -d), (d, 0.0), (-d, 0.0), (0.0, d), (0.0, -d)];
    let agree =
        around.iter().all(|&(dx, dy)| exact_at(p, c, ndc(cx + dx, w), ndc(cy + dy, h)).is_some() == centre.is_some());
    match (agree, centre) {
        (false, _) => Expect::Boundary,
        (true, Some(col)) => Expect::Covered(col),
        (true, None) => Expect::Empty,
    }
}

/// Draws the clip-space triangle alone into a cleared `w` x `h` context and compares every pixel with the exact
/// computation: covered pixels must have the exact colour ±1 LSB, empty ones must be untouched. Returns the list of
/// mismatches, described.
fn check_triangle(name: &str, p: &[P4; 3], c: &[P4; 3], w: usize, h: usize) -> Vec<String> {
    // The expectation is computed from the f32 values GL receives.
    let p = &p.map(|v| v.map(|x| x as f32 as f64));
    let mut ctx = context(w, h, 24);
    draw_triangle(&mut ctx, p, c);
    assert_ne!(ctx.get_error(), Some(softgl::GlError::OutOfMemory), "{name}: a panic was caught");
    compare_exact(name, &mut ctx, p, c)
}

fn compare_exact(name: &str, ctx: &mut Context, p: &[P4; 3], c: &[P4; 3]) -> Vec<String> {
    let fb = ctx.framebuffer();
    let (w, h) = (fb.width(), fb.height());
    let mut bad = Vec::new();
    for j in 0..h {
        for i in 0..w {
            let got = fb.color[j * w + i];
            match expect_pixel(p, c, i, j, w, h) {
                Expect::Boundary => {}
                Expect::Empty => {
                    if got != [0, 0, 0, 0] {
                        bad.push(format!("{name}: pixel ({i},{j}) should be empty, got {got:?}"));
                    }
                }
                Expect::Covered(col) => {
                    let want = col.map(to_byte);
                    if got == [0, 0, 0, 0] && want != [0, 0, 0, 0] {
                        bad.push(format!("{name}: pixel ({i},{j}) not drawn, expected {want:?}"));
                    } else if (0..4).any(|k| (got[k] as i32 - want[k]).abs() > 1) {
                        bad.push(format!("{name}: pixel ({i},{j}) is {got:?}, expected {want:?} (±1)"));
                    }
                }
            }
        }
    }
    bad
}

/// Panics with the mismatches, counted per case (the text before the first ':') and the first few of each case.
fn report(bad: &[String]) {
    if bad.is_empty() {
        return;
    }
    let mut cases: Vec<(String, Vec<&str>)> = Vec::new();
    for b in bad {
        let case = b.split(':').next().unwrap_or("").to_string();
        match cases.iter_mut().find(|(c, _)| *c == case) {
            Some((_, v)) => v.push(b),
            None => cases.push((case, vec![b])),
        }
    }
    let mut text = String::new();
    for (case, v) in &cases {
        text += &format!("  {case}: {} mismatches, e.g.\n", v.len());
        for b in v.iter().take(3) {
            text += &format!("    {b}\n");
        }
    }
    panic!("{} mismatches with the exact f64 result in {} cases:\n{text}", bad.len(), cases.len());
}

const RGB: [P4; 3] = [[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0], [0.0, 0.0, 1.0, 1.0]];

// -------------------------------------------------------------------------------------------------------------
// gluPerspective with extreme near/far: depth resolution

/// Window depth of an eye-space point at distance d (z_eye = −d) through the f32 matrix entries m22, m32 that GL
/// actually stores, evaluated in f64: z_ndc = (m22·(−d) + m32) / d, z_w = (z_ndc + 1) / 2.
fn window_depth(m22: f32, m32: f32, d: f64) -> f64 {
    let zc = m22 as f64 * -d + m32 as f64;
    (zc / d + 1.0) / 2.0
}

/// Two quads 1% apart in depth: the far one (red, larger) and the near one (green, smaller), both facing the eye,
/// drawn in the given order with GL_LESS. Returns the centre pixel and a pixel covered only by the far quad.
fn two_quads(ctx: &mut Context, d: f64, far_first: bool) -> ([u8; 4], [u8; 4]) {
    ctx.clear(ClearMask::COLOR | ClearMask::DEPTH).unwrap();
    let quad = |ctx: &mut Context, dist: f64, half: f64, col: Vec4| {
        ctx.color(col);
        ctx.begin(Primitive::Quads).unwrap();
        let s = half * dist;
        for (x, y) in [(-s, -s), (s, -s), (s, s), (-s, s)] {
            ctx.vertex(Vec4::new(x as f32, y as f32, -dist as f32, 1.0));
        }
        ctx.end().unwrap();
    };
    let red = Vec4::new(1.0, 0.0, 0.0, 1.0);
    let green = Vec4::new(0.0, 1.0, 0.0, 1.0);
    if far_first {
        quad(ctx, d * 1.01, 0.55, red);
        quad(ctx, d, 0.3, green);
    } else {
        quad(ctx, d, 0.3, green);
        quad(ctx, d * 1.01, 0.55, red);
    }
    let w = ctx.framebuffer().width();
    (pixel(ctx, w / 2, w / 2), pixel(ctx, w / 16 + 1, w / 2))
}

/// gluPerspective(60, 1, near, far) for near 1e-6 and 1e-3 against far 1e6 and 1e12, quads at distances d and
/// 1.01·d for d from 10·near to far/100, depth cleared to 1, GL_LESS. The exact window depths (f64, from the f32
/// matrix GL stores) are quantized to the depth buffer in use, 24 bits and 32 bits (`ContextConfig`; GL 1.5
/// §2.11.1 wants z_w held with at least as many bits as the depth buffer). A quad whose quantized depth is at least
/// 3 steps below the cleared value must be drawn; where the two quads are at least 3 steps apart as well, the
/// nearer one must win in both drawing orders. Everywhere else every pixel must still be black, red or green.
#[test]
fn perspective_extreme_near_far_nearer_quad_wins_where_depth_resolves() {
    const W: usize = 32;
    let mut bad = Vec::new();
    let mut resolved = [0usize; 2];
    let (black, red, green) = ([0u8, 0, 0, 0], [255u8, 0, 0, 255], [0u8, 255, 0, 255]);
    for bits in [24u32, 32] {
        let steps = if bits == 32 { u32::MAX as f64 } else { ((1u64 << bits) - 1) as f64 };
        for near in [1e-6f64, 1e-3] {
            for far in [1e6f64, 1e12] {
                let mut ctx = context(W, W, bits);
                ctx.set_enabled(Capability::DepthTest, true).unwrap();
                ctx.depth_func(CompareFunc::Less).unwrap();
                ctx.matrix_mode(MatrixMode::Projection).unwrap();
                softgl::glu::perspective(&mut ctx, 60.0, 1.0, near, far).unwrap();
                ctx.matrix_mode(MatrixMode::ModelView).unwrap();
                let m = ctx.state().matrices.projection.top().to_cols_array();
                let (m22, m32) = (m[10], m[14]);
                let mut d = near * 10.0;
                while d * 1.01 < far / 100.0 {
                    // The distances as GL receives them (f32 vertex coordinates).
                    let (dn, df) = (d as f32 as f64, (d * 1.01) as f32 as f64);
                    let (zn, zf) = (window_depth(m22, m32, dn), window_depth(m22, m32, df));
                    let (qn, qf) = ((zn * steps).round(), (zf * steps).round());
                    let far_visible = qf <= steps - 3.0;
                    let near_visible = qn <= steps - 3.0;
                    let must = far_visible && qf - qn >= 3.0;
                    for far_first in [true, false] {
                        let (centre, side) = two_quads(&mut ctx, d, far_first);
                        let what = format!(
                            "{bits}-bit depth, near {near:e} far {far:e}: quads at {d:.3e} and 1.01x ({}), exact \
                             depths {zn:.12} / {zf:.12}, {} / {} steps below the clear value",
                            if far_first { "far drawn first" } else { "near drawn first" },
                            steps - qn,
                            steps - qf
                        );
                        if far_visible && side != red {
                            bad.push(format!("{what}: the far quad alone shows {side:?}, expected red"));
                        } else if !far_visible && side != red && side != black {
                            bad.push(format!("{what}: the far quad alone shows {side:?}, expected red or nothing"));
                        }
                        if must && centre != green {
                            bad.push(format!("{what}: the nearer (green) quad must win, got {centre:?}"));
                        } else if near_visible && centre != green && centre != red {
                            bad.push(format!("{what}: centre is {centre:?}, expected one of the quads"));
                        } else if centre != green && centre != red && centre != black {
                            bad.push(format!("{what}: centre is {centre:?}, neither quad's colour nor the clear one"));
                        }
                    }
                    if must {
                        resolved[(bits == 32) as usize] += 1;
                    }
                    d *= 10f64.sqrt();
                }
            }
        }
    }
    // The sweep must include resolvable distances for both buffers, or it tests nothing.
    assert!(resolved[0] > 4 && resolved[1] > resolved[0], "resolvable cases: {resolved:?}");
    report(&bad);
}

// -------------------------------------------------------------------------------------------------------------
// Vertices at 1e6 .. FLT_MAX, inf and NaN (Mesa's clipper loses pixels at >= 1e10 and draws nothing at 1e38)

/// A triangle around the whole viewport with vertices at ±s: every pixel is drawn, with the colour of the f64 plane
/// equation ±1 LSB.
#[test]
fn huge_triangle_around_the_viewport_draws_every_pixel_exactly() {
    let mut bad = Vec::new();
    for s in [1e3f64, 1e6, 1e10, 1e20, 1e30, 1e38, f32::MAX as f64] {
        let p = [[-s, -s, 0.0, 1.0], [s, -s * 0.999, 0.0, 1.0], [s * 0.001, s, 0.0, 1.0]];
        let c = [[0.9, 0.1, 0.2, 1.0], [0.2, 0.8, 0.1, 1.0], [0.1, 0.3, 0.7, 1.0]];
        let name = format!("around the viewport at {s:e}");
        let found = check_triangle(&name, &p, &c, 32, 32);
        bad.extend(found);
        // And every single pixel must be drawn (no boundary is near the viewport).
        let mut ctx = context(32, 32, 24);
        draw_triangle(&mut ctx, &p, &c);
        let missing = ctx.framebuffer().color.iter().filter(|px| **px == [0, 0, 0, 0]).count();
        if missing > 0 {
            bad.push(format!("{name}: {missing} of 1024 pixels not drawn"));
        }
    }
    report(&bad);
}

/// One vertex at 1e3 (a control Mesa also gets right) .. 1e38, two inside the view: a wedge whose sides are, in the view, almost exactly the lines
/// from the inner vertices towards the far one. Coverage and colour against the exact computation.
#[test]
fn one_far_vertex_wedge_matches_exact_coverage() {
    let mut bad = Vec::new();
    for s in [1e3f64, 1e6, 1e10, 1e20, 1e38] {
        // Straight up: the sides are x = -0.5 and x = 0.5 to within 1/s.
        let p = [[-0.5, -0.5, 0.0, 1.0], [0.5, -0.53, 0.0, 1.0], [0.01 * s, s, 0.0, 1.0]];
        bad.extend(check_triangle(&format!("vertical wedge to {s:e}"), &p, &RGB, 32, 32));
        // Diagonal; then the same with z growing twice as fast as x (z = 2s at the far vertex), so that the far
        // plane z = w cuts it about one unit from its base, inside the view.
        let p = [[-0.61, -0.17, 0.0, 1.0], [-0.23, -0.67, 0.0, 1.0], [s, 0.93 * s, 0.0, 1.0]];
        bad.extend(check_triangle(&format!("diagonal wedge to {s:e}"), &p, &RGB, 32, 32));
        let p = [[-0.61, -0.17, -0.5, 1.0], [-0.23, -0.67, -0.5, 1.0], [s, 0.93 * s, 2.0 * s, 1.0]];
        bad.extend(check_triangle(&format!("diagonal wedge to {s:e} cut by the far plane"), &p, &RGB, 32, 32));
        // A sliver one pixel tall in the view, same colour along its short edge.
        let p = [[-0.71, -0.43, 0.0, 1.0], [-0.71, -0.43 + 0.0626, 0.0, 1.0], [0.83 * s, 0.61 * s, 0.0, 1.0]];
        let c = [[1.0, 0.6, 0.0, 1.0], [1.0, 0.6, 0.0, 1.0], [0.0, 0.6, 1.0, 1.0]];
        bad.extend(check_triangle(&format!("sliver to {s:e}"), &p, &c, 32, 32));
    }
    report(&bad);
}

/// Lines and points to 1e20 and beyond: a horizontal line from inside the view to x = 1e20 draws its row from the
/// start to the right edge and nothing else (x = 2 and 1e6 are controls); points at 1e20, inf and NaN draw nothing.
#[test]
fn lines_and_points_at_1e20_inf_nan() {
    let mut bad = Vec::new();
    for far in [2.0f32, 1e6, 1e20, 1e38, f32::MAX] {
        let mut ctx = context(32, 32, 24);
        ctx.color(Vec4::ONE);
        ctx.begin(Primitive::Lines).unwrap();
        // Row 20 has centre y = 20.5 (NDC 0.28125); the line runs at NDC 0.29 (window 20.64), from x = 10.3.
        ctx.vertex(Vec4::new(10.3 / 16.0 - 1.0, 0.29, 0.0, 1.0));
        ctx.vertex(Vec4::new(far, 0.29, 0.0, 1.0));
        ctx.end().unwrap();
        ctx.begin(Primitive::Points).unwrap();
        for p in [
            Vec4::new(1e20, 0.0, 0.0, 1.0),
            Vec4::new(f32::INFINITY, 0.0, 0.0, 1.0),
            Vec4::new(f32::NAN, 0.0, 0.0, 1.0),
            Vec4::new(0.1, 0.1, 0.0, f32::NAN),
            Vec4::new(0.1, 0.1, f32::INFINITY, 1.0),
        ] {
            ctx.vertex(p);
        }
        ctx.end().unwrap();
        assert_eq!(ctx.get_error(), None);
        let drawn: Vec<(usize, usize)> = (0..32)
            .flat_map(|j| (0..32).map(move |i| (i, j)))
            .filter(|&(i, j)| pixel(&mut ctx, i, j) != [0, 0, 0, 0])
            .collect();
        // Row 20 from pixel 10 or 11 (the start's diamond) to 31, nothing else.
        let ok = drawn.iter().all(|&(i, j)| j == 20 && i >= 10) && (11..32).all(|i| drawn.contains(&(i, 20)));
        if !ok {
            bad.push(format!(
                "line from (10.3, 20.64) to x = {far:e}: expected row 20 from x = 11 to 31, drawn {drawn:?}"
            ));
        }
    }
    report(&bad);
}

/// Triangles with an inf or NaN coordinate have no defined image, but must not crash, must leave the GL error at
/// NO_ERROR, and every pixel they write must be a convex combination of the vertex colours (pure R, G, B: the
/// channels sum to 255 ±2, alpha 255), never NaN turned into black. Afterwards a plain triangle draws exactly.
#[test]
fn inf_and_nan_vertices_leave_no_garbage() {
    let inf = f64::INFINITY;
    let nan = f64::NAN;
    let cases: Vec<(&str, [P4; 3])> = vec![
        ("x = inf", [[-0.5, -0.5, 0.0, 1.0], [0.5, -0.5, 0.0, 1.0], [inf, 0.3, 0.0, 1.0]]),
        ("x = -inf, y = inf", [[-0.5, -0.5, 0.0, 1.0], [0.5, -0.5, 0.0, 1.0], [-inf, inf, 0.0, 1.0]]),
        ("z = inf", [[-0.5, -0.5, 0.0, 1.0], [0.5, -0.5, 0.0, 1.0], [0.0, 0.5, inf, 1.0]]),
        ("w = inf", [[-0.5, -0.5, 0.0, 1.0], [0.5, -0.5, 0.0, 1.0], [0.0, 0.5, 0.0, inf]]),
        ("w = -inf", [[-0.5, -0.5, 0.0, 1.0], [0.5, -0.5, 0.0, 1.0], [0.0, 0.5, 0.0, -inf]]),
        ("all inf", [[inf, inf, inf, inf], [-inf, inf, 0.0, 1.0], [inf, -inf, 0.0, 1.0]]),
        ("x = NaN", [[-0.5, -0.5, 0.0, 1.0], [0.5, -0.5, 0.0, 1.0], [nan, 0.3, 0.0, 1.0]]),
        ("w = NaN", [[-0.5, -0.5, 0.0, 1.0], [0.5, -0.5, 0.0, 1.0], [0.0, 0.5, 0.0, nan]]),
        ("z = NaN", [[-0.5, -0.5, 0.0, 1.0], [0.5, -0.5, 0.0, 1.0], [0.0, 0.5, nan, 1.0]]),
        (
            "FLT_MAX and -FLT_MAX",
            [
                [-0.5, -0.5, 0.0, 1.0],
                [f32::MAX as f64, -0.5, 0.0, 1.0],
                [-(f32::MAX as f64), f32::MAX as f64, 0.0, 1.0],
            ],
        ),
    ];
    for (name, p) in &cases {
        for depth in [false, true] {
            let mut ctx = context(32, 32, 24);
            ctx.set_enabled(Capability::DepthTest, depth).unwrap();
            draw_triangle(&mut ctx, p, &RGB);
            // The same triangle as a strip, a fan and a polygon: the other assembly paths.
            for mode in [Primitive::TriangleStrip, Primitive::TriangleFan, Primitive::Polygon] {
                ctx.begin(mode).unwrap();
                for k in 0..3 {
                    ctx.color(v4(RGB[k]));
                    ctx.vertex(v4(p[k]));
                }
                ctx.end().unwrap();
            }
            assert_eq!(ctx.get_error(), None, "{name}: GL error");
            for (n, px) in ctx.framebuffer().color.iter().enumerate() {
                if *px == [0, 0, 0, 0] {
                    continue;
                }
                let sum = px[0] as i32 + px[1] as i32 + px[2] as i32;
                assert!(
                    px[3] == 255 && (253..=257).contains(&sum),
                    "{name} (depth test {depth}): pixel {n} is {px:?}, not a mix of the vertex colours"
                );
            }
            if depth {
                // Depth values written must be in range (the buffer holds only valid values) and the buffer must
                // still work: a plain triangle at z = 0 over the whole view passes where nothing nearer was drawn.
                let max = ctx.framebuffer().depth_max();
                assert!(ctx.framebuffer().depth.iter().all(|&d| d <= max));
            }
            ctx.set_enabled(Capability::DepthTest, false).unwrap();
            ctx.clear(ClearMask::COLOR).unwrap();
            let plain = [[-0.7, -0.6, 0.0, 1.0], [0.8, -0.5, 0.0, 1.0], [0.1, 0.9, 0.0, 1.0]];
            draw_triangle(&mut ctx, &plain, &RGB);
            report(&compare_exact(&format!("plain triangle after {name}"), &mut ctx, &plain, &RGB));
        }
    }
}

// -------------------------------------------------------------------------------------------------------------
// w = 0 and w < 0

/// Homogeneous triangles drawn with identity matrices: a vertex at infinity (w = 0), one with w < 0 (the external
/// triangle), two with w < 0, all w < 0, w = 0 and w < 0 together, a vertex with x = y = w = 0. Coverage and
/// colour against the exact computation.
#[test]
fn zero_and_negative_w_match_exact_coverage() {
    let cases: Vec<(&str, [P4; 3])> = vec![
        ("one w = 0", [[-0.5, -0.5, 0.0, 1.0], [0.5, -0.6, 0.0, 1.0], [0.2, 0.3, 0.0, 0.0]]),
        ("one w = 0, pointing out of the view", [[-0.5, -0.5, 0.0, 1.0], [0.5, -0.6, 0.0, 1.0], [0.9, -0.3, 0.0, 0.0]]),
        ("two w = 0", [[-0.3, -0.2, 0.0, 1.0], [0.6, 0.1, 0.0, 0.0], [-0.2, 0.7, 0.0, 0.0]]),
        ("one w < 0", [[-0.53, -0.61, 0.0, 1.0], [0.71, -0.37, 0.0, 1.0], [0.13, 0.29, 0.0, -0.5]]),
        ("two w < 0", [[-0.23, 0.17, 0.11, 0.6], [0.37, 0.41, -0.2, -0.8], [0.29, -0.53, 0.05, -0.3]]),
        ("all w < 0", [[0.31, 0.43, 0.0, -1.0], [-0.67, 0.29, 0.0, -1.0], [0.11, -0.73, 0.0, -1.0]]),
        ("w = 0 and w < 0", [[-0.4, -0.5, 0.0, 1.0], [0.6, 0.2, 0.0, 0.0], [-0.3, 0.6, 0.0, -0.7]]),
        ("w tiny positive", [[-0.5, -0.5, 0.0, 1.0], [0.5, -0.6, 0.0, 1.0], [0.2, 0.3, 0.0, 1e-30]]),
        ("w tiny negative", [[-0.5, -0.5, 0.0, 1.0], [0.5, -0.6, 0.0, 1.0], [0.2, 0.3, 0.0, -1e-30]]),
        ("w = -0", [[-0.5, -0.5, 0.0, 1.0], [0.5, -0.6, 0.0, 1.0], [0.2, 0.3, 0.0, -0.0]]),
        ("w < 0 with z cut", [[-0.53, -0.61, -0.9, 1.0], [0.71, -0.37, 0.4, 1.0], [0.13, 0.29, 0.9, -0.5]]),
    ];
    let mut bad = Vec::new();
    let mut covered = Vec::new();
    for (name, p) in &cases {
        bad.extend(check_triangle(name, p, &RGB, 32, 32));
        covered.push(expected_coverage(p, 32));
    }
    // Every case but "all w < 0" covers something, or the comparison would be empty.
    for ((name, _), n) in cases.iter().zip(&covered) {
        assert_eq!(*name == "all w < 0", *n == 0, "{name}: {n} pixels covered by the exact computation");
    }
    report(&bad);
}

/// How many pixels of a `w` x `w` view the exact computation says the triangle covers (boundary pixels excluded).
fn expected_coverage(p: &[P4; 3], w: usize) -> usize {
    let p = &p.map(|v| v.map(|x| x as f32 as f64));
    (0..w * w).filter(|&n| matches!(expect_pixel(p, &RGB, n % w, n / w, w, w), Expect::Covered(_))).count()
}

/// Eye-space triangles through glFrustum(-1, 1, -1, 1, 1, 10) with vertices in front of the eye, on the eye plane
/// (clip w = 0) and behind it (w < 0), cut by the near plane: coverage and colour against the exact computation on
/// the clip coordinates P·v (f64 from the f32 matrix GL stores). The same cases are compared with Mesa in
/// c_tests/extreme_clip_w.c; this checks them against the equations.
#[test]
fn perspective_triangles_across_the_eye_plane_match_exact_coverage() {
    let cases: Vec<(&str, [[f64; 3]; 3])> = vec![
        ("one behind the eye", [[-1.7, -1.3, -3.1], [1.9, -0.7, -2.3], [0.3, 1.1, 2.7]]),
        ("two behind the eye", [[-0.3, -0.2, -2.9], [2.3, -1.1, 1.7], [-0.9, 2.1, 3.3]]),
        ("one on the eye plane", [[-1.3, -0.9, -2.7], [1.1, -1.2, -3.3], [0.7, 1.9, 0.0]]),
        ("two on the eye plane", [[-0.2, 0.1, -4.1], [1.9, -1.3, 0.0], [-1.1, 2.3, 0.0]]),
        ("one far behind", [[-0.6, -0.5, -1.5], [0.7, -0.4, -1.2], [0.1, 0.3, 1e5]]),
        ("crossing near and far", [[-0.9, -0.8, -0.5], [0.8, -0.7, -20.0], [0.1, 0.9, -3.0]]),
    ];
    let mut bad = Vec::new();
    for (name, v) in &cases {
        let mut ctx = context(64, 64, 24);
        ctx.matrix_mode(MatrixMode::Projection).unwrap();
        ctx.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
        ctx.matrix_mode(MatrixMode::ModelView).unwrap();
        let m = ctx.state().matrices.projection.top().to_cols_array().map(|x| x as f64);
        let clip = |e: [f64; 3]| -> P4 {
            let e = [e[0] as f32 as f64, e[1] as f32 as f64, e[2] as f32 as f64, 1.0];
            [0, 1, 2, 3].map(|i| (0..4).map(|k| m[k * 4 + i] * e[k]).sum())
        };
        let p = [clip(v[0]), clip(v[1]), clip(v[2])];
        ctx.begin(Primitive::Triangles).unwrap();
        for k in 0..3 {
            ctx.color(v4(RGB[k]));
            ctx.vertex(Vec4::new(v[k][0] as f32, v[k][1] as f32, v[k][2] as f32, 1.0));
        }
        ctx.end().unwrap();
        bad.extend(compare_exact(name, &mut ctx, &p, &RGB));
        let n = expected_coverage(&p, 64);
        assert!(n > 20, "{name}: the exact computation covers only {n} pixels");
    }
    report(&bad);
}

/// Triangles whose projection is degenerate (their plane passes through the eye, or two vertices are the same
/// projective point): the exact image is empty. Through identity matrices and through a perspective frustum
/// (a vertex at the eye, the plane through the eye, a vertex and its negation, w = 0 at x = y = 0).
#[test]
fn degenerate_projections_draw_nothing() {
    let identity_cases: Vec<(&str, [P4; 3])> = vec![
        ("v and -v", [[0.3, 0.2, 0.0, 1.0], [-0.3, -0.2, 0.0, -1.0], [0.5, -0.4, 0.0, 1.0]]),
        ("v and 2v", [[0.3, 0.2, 0.0, 1.0], [0.6, 0.4, 0.1, 2.0], [-0.5, 0.4, 0.0, 1.0]]),
        ("v and -2v", [[0.3, 0.2, 0.0, 1.0], [-0.6, -0.4, 0.1, -2.0], [-0.5, 0.4, 0.0, 1.0]]),
        ("x = y = w = 0", [[0.0, 0.0, 0.5, 0.0], [0.6, -0.4, 0.0, 1.0], [-0.5, 0.4, 0.0, 1.0]]),
        (
            "(x, y, w) of rank 2",
            [[0.3, 0.2, 0.0, 1.0], [0.5, -0.4, 0.0, 1.0], [0.8 - 0.7, -0.2 + 0.56, 0.0, 2.0 - 1.4]],
        ),
    ];
    for (name, p) in &identity_cases {
        let mut ctx = context(32, 32, 24);
        draw_triangle(&mut ctx, p, &RGB);
        let drawn = ctx.framebuffer().color.iter().filter(|px| **px != [0, 0, 0, 0]).count();
        assert_eq!(drawn, 0, "{name}: {drawn} pixels drawn; the exact projection has no area");
    }
    // Through glFrustum(-1, 1, -1, 1, 1, 10): eye-space triangles whose plane contains the eye.
    let eye_cases: Vec<(&str, [[f32; 3]; 3])> = vec![
        ("a vertex at the eye", [[0.0, 0.0, 0.0], [1.3, -0.7, -3.1], [-0.4, 1.9, -2.2]]),
        ("plane through the eye", [[0.5, 0.3, 0.2], [-0.5, -0.3, -0.2], [1.3, -0.7, -3.1]]),
        ("plane through the eye, one far vertex", [[500.0, 300.0, 200.0], [-0.5, -0.3, -0.2], [2.6, -1.4, -6.2]]),
        ("edge along the view axis", [[0.0, 0.0, -2.0], [0.0, 0.0, 2.0], [1.0, 1.0, -4.0]]),
    ];
    for (name, v) in &eye_cases {
        let mut ctx = context(32, 32, 24);
        ctx.matrix_mode(MatrixMode::Projection).unwrap();
        ctx.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
        ctx.matrix_mode(MatrixMode::ModelView).unwrap();
        ctx.begin(Primitive::Triangles).unwrap();
        for (k, p) in v.iter().enumerate() {
            ctx.color(v4(RGB[k]));
            ctx.vertex(Vec4::new(p[0], p[1], p[2], 1.0));
        }
        ctx.end().unwrap();
        let drawn = ctx.framebuffer().color.iter().filter(|px| **px != [0, 0, 0, 0]).count();
        assert_eq!(drawn, 0, "{name}: {drawn} pixels drawn; seen from the eye the triangle is edge-on");
    }
}

// -------------------------------------------------------------------------------------------------------------
// Degenerate and sub-pixel triangles, and a fan of 1000 thin triangles

/// Whether window point (x, y) is inside the convex polygon `poly` (counter-clockwise) by more than `margin`.
fn inside_polygon(poly: &[(f64, f64)], x: f64, y: f64, margin: f64) -> Option<bool> {
    let mut min = f64::INFINITY;
    for k in 0..poly.len() {
        let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
        let (ex, ey) = (b.0 - a.0, b.1 - a.1);
        let d = (ex * (y - a.1) - ey * (x - a.0)) / (ex * ex + ey * ey).sqrt();
        min = min.min(d);
    }
    if min.abs() <= margin { None } else { Some(min > 0.0) }
}

/// A fan of 1000 thin triangles around a centre (on a pixel centre, and off it), drawn one triangle at a time
/// into a cleared buffer: every pixel whose centre is inside the fan's outline is hit exactly once, every pixel
/// outside is never hit. Counter-clockwise and clockwise fans, and the same fan drawn at once gives the union.
#[test]
fn fan_of_1000_thin_triangles_hits_every_pixel_exactly_once() {
    const W: usize = 96;
    for (cx, cy, clockwise) in [(48.5, 48.5, false), (47.3, 49.1, false), (48.5, 48.5, true)] {
        let n = 1000;
        let r = 40.0;
        let rim: Vec<(f64, f64)> = (0..n)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / n as f64 * if clockwise { -1.0 } else { 1.0 } + 0.0123;
                (cx + r * a.cos(), cy + 0.9 * r * a.sin())
            })
            .collect();
        let ndc = |(x, y): (f64, f64)| {
            Vec4::new((x * 2.0 / W as f64 - 1.0) as f32, (y * 2.0 / W as f64 - 1.0) as f32, 0.0, 1.0)
        };
        let mut hits = vec![0u32; W * W];
        let mut ctx = context(W, W, 24);
        ctx.color(Vec4::ONE);
        for k in 0..n {
            ctx.clear(ClearMask::COLOR).unwrap();
            ctx.begin(Primitive::Triangles).unwrap();
            ctx.vertex(ndc((cx, cy)));
            ctx.vertex(ndc(rim[k]));
            ctx.vertex(ndc(rim[(k + 1) % n]));
            ctx.end().unwrap();
            for (h, px) in hits.iter_mut().zip(&ctx.framebuffer().color) {
                if *px != [0, 0, 0, 0] {
                    *h += 1;
                }
            }
        }
        let mut outline = rim.clone();
        if clockwise {
            outline.reverse();
        }
        let mut bad = Vec::new();
        for j in 0..W {
            for i in 0..W {
                let h = hits[j * W + i];
                if h > 1 {
                    bad.push(format!("pixel ({i},{j}) hit {h} times"));
                }
                match inside_polygon(&outline, i as f64 + 0.5, j as f64 + 0.5, 0.01) {
                    Some(true) if h != 1 => bad.push(format!("pixel ({i},{j}) inside the outline hit {h} times")),
                    Some(false) if h != 0 => bad.push(format!("pixel ({i},{j}) outside the outline hit {h} times")),
                    _ => {}
                }
            }
        }
        // The whole fan at once covers exactly the pixels hit.
        ctx.clear(ClearMask::COLOR).unwrap();
        ctx.begin(Primitive::TriangleFan).unwrap();
        ctx.vertex(ndc((cx, cy)));
        for k in 0..=n {
            ctx.vertex(ndc(rim[k % n]));
        }
        ctx.end().unwrap();
        for (p, (h, px)) in hits.iter().zip(&ctx.framebuffer().color).enumerate() {
            if (*h > 0) != (*px != [0, 0, 0, 0]) {
                bad.push(format!("pixel {p}: the fan drawn at once differs from the union of its triangles"));
            }
        }
        assert!(
            bad.is_empty(),
            "fan at ({cx}, {cy}), clockwise {clockwise}: {} problems:\n{}",
            bad.len(),
            bad[..bad.len().min(25)].join("\n")
        );
    }
}

/// Zero-area triangles (equal vertices, collinear vertices, collinear after the 1/256-pixel snap) draw nothing;
/// sub-pixel triangles draw exactly the pixels whose centres they contain (most none, some one).
#[test]
fn degenerate_and_subpixel_triangles_draw_exactly_their_pixel_centres() {
    const W: usize = 32;
    let to_ndc = |x: f64| x * 2.0 / W as f64 - 1.0;
    let mut seed = 0x2545F4914F6CDD1Du64;
    let mut rnd = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut ctx = context(W, W, 24);
    let mut bad = Vec::new();
    let mut drawn_total = 0;
    for t in 0..3000 {
        let (x, y) = (2.0 + rnd() * (W as f64 - 4.0), 2.0 + rnd() * (W as f64 - 4.0));
        let s = 0.02 + 1.2 * rnd();
        let a = rnd() * std::f64::consts::TAU;
        let win = [(x, y), (x + s * a.cos(), y + s * a.sin()), (x + s * (a + 2.0).cos(), y + s * (a + 2.0).sin())];
        let p = win.map(|(wx, wy)| [to_ndc(wx), to_ndc(wy), 0.0, 1.0]);
        ctx.clear(ClearMask::COLOR).unwrap();
        draw_triangle(&mut ctx, &p, &RGB);
        let found = compare_exact(&format!("sub-pixel triangle {t}"), &mut ctx, &p, &RGB);
        drawn_total += ctx.framebuffer().color.iter().filter(|px| **px != [0, 0, 0, 0]).count();
        bad.extend(found);
    }
    assert!(drawn_total > 100, "the sub-pixel sample drew only {drawn_total} pixels: it tests nothing");
    for t in 0..300 {
        let (x, y) = (2.0 + rnd() * (W as f64 - 4.0), 2.0 + rnd() * (W as f64 - 4.0));
        let (dx, dy) = (rnd() * 20.0 - 10.0, rnd() * 20.0 - 10.0);
        let f = rnd();
        let degenerate = [
            [(x, y), (x, y), (x, y)],
            [(x, y), (x + dx, y + dy), (x + dx, y + dy)],
            [(x, y), (x + dx, y + dy), (x + f * dx, y + f * dy)],
            // 1e-4 pixel off the line: collinear once snapped to 1/256 pixel.
            [(x, y), (x + 12.0, y), (x + 6.0, y + 1e-4)],
        ];
        for (k, win) in degenerate.iter().enumerate() {
            let p = win.map(|(wx, wy)| [to_ndc(wx), to_ndc(wy), 0.0, 1.0]);
            ctx.clear(ClearMask::COLOR).unwrap();
            draw_triangle(&mut ctx, &p, &RGB);
            // The vertices reach GL as f32 and are snapped to 1/256 pixel, so a pixel centre within 0.01 pixel
            // of the (f64) line may legitimately be covered by the resulting sliver; any other pixel may not.
            let (a, b) = (win[0], if k == 1 || k == 3 { win[1] } else { win[2] });
            let far_from_line = |x: f64, y: f64| {
                let (ex, ey) = (b.0 - a.0, b.1 - a.1);
                let len = (ex * ex + ey * ey).sqrt();
                let d = if len == 0.0 {
                    ((x - a.0).powi(2) + (y - a.1).powi(2)).sqrt()
                } else {
                    (ex * (y - a.1) - ey * (x - a.0)).abs() / len
                };
                d > 0.01
            };
            for j in 0..W {
                for i in 0..W {
                    if pixel(&mut ctx, i, j) != [0, 0, 0, 0] && far_from_line(i as f64 + 0.5, j as f64 + 0.5) {
                        bad.push(format!("degenerate triangle {t}/{k} {win:?}: pixel ({i},{j}) drawn"));
                    }
                }
            }
        }
    }
    report(&bad);
}

// -------------------------------------------------------------------------------------------------------------
// Lighting at division by zero (Mesa: llvmpipe 255, softpipe 0; the spec value is NaN or a limit)

fn lit_context(w: usize) -> Context {
    let mut ctx = context(w, w, 24);
    ctx.set_enabled(Capability::Lighting, true).unwrap();
    ctx.set_enabled(Capability::Light(0), true).unwrap();
    ctx.matrix_mode(MatrixMode::Projection).unwrap();
    ctx.ortho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0).unwrap();
    ctx.matrix_mode(MatrixMode::ModelView).unwrap();
    ctx
}

/// The lit triangle used below: eye-space vertices, one normal for all.
fn lit_triangle(ctx: &mut Context, v: &[[f32; 3]; 3], n: Vec3) {
    ctx.clear(ClearMask::COLOR).unwrap();
    ctx.begin(Primitive::Triangles).unwrap();
    ctx.normal(n);
    ctx.color(Vec4::ONE);
    for p in v {
        ctx.vertex(Vec4::new(p[0], p[1], p[2], 1.0));
    }
    ctx.end().unwrap();
}

/// Screen-space barycentrics of window point (x, y) for a triangle drawn through the ortho(-1,1,-1,1) above.
fn barycentric(v: &[[f32; 3]; 3], w: usize, x: f64, y: f64) -> [f64; 3] {
    let to_win = |p: [f32; 3]| ((p[0] as f64 + 1.0) * w as f64 / 2.0, (p[1] as f64 + 1.0) * w as f64 / 2.0);
    let (a, b, c) = (to_win(v[0]), to_win(v[1]), to_win(v[2]));
    let area = (b.0 - a.0) * (c.1 - a.1) - (c.0 - a.0) * (b.1 - a.1);
    let la = ((b.0 - x) * (c.1 - y) - (c.0 - x) * (b.1 - y)) / area;
    let lb = ((c.0 - x) * (a.1 - y) - (a.0 - x) * (c.1 - y)) / area;
    [la, lb, 1.0 - la - lb]
}

/// All-zero attenuation: att = 1/0. The colour is continuous in the attenuation constants as they go to 0+, and
/// its limit is 1 in every channel whose bracket [a·a_l + (n⊙l)·d·d_l + …] is positive, and e + a·a_cs in a
/// channel where the bracket is 0. With diffuse (0.8, 0.6, 0): red and green 255, blue 10 (0.2·0.2), alpha 255;
/// uniform over the triangle; the same bytes on a second run; and lighting works again once attenuation is 1.
/// (Observed: llvmpipe gives 255 in all three channels, softpipe 0 in all three.)
#[test]
fn zero_attenuation_gives_the_limit_colour_repeatably() {
    const W: usize = 24;
    let render = || {
        let mut ctx = lit_context(W);
        ctx.light(0, LightParam::Position(Vec4::new(0.2, 0.1, 1.5, 1.0))).unwrap();
        ctx.light(0, LightParam::ConstantAttenuation(0.0)).unwrap();
        ctx.material(Face::FrontAndBack, MaterialParam::Diffuse(Vec4::new(0.8, 0.6, 0.0, 1.0)));
        let v = [[-0.9, -0.9, 0.0], [0.9, -0.8, 0.0], [-0.1, 0.9, 0.0]];
        lit_triangle(&mut ctx, &v, Vec3::Z);
        assert_eq!(ctx.get_error(), None);
        let img = ctx.framebuffer().color.clone();
        // Back to finite attenuation: exact lighting again at the centre (n·l from the centre pixel's vertices is
        // not uniform, so check one vertex-like value: a quad all of whose vertices see the light straight above).
        ctx.light(0, LightParam::ConstantAttenuation(1.0)).unwrap();
        ctx.light(0, LightParam::Position(Vec4::new(0.0, 0.0, 1.0, 0.0))).unwrap();
        lit_triangle(&mut ctx, &v, Vec3::Z);
        let after = pixel(&mut ctx, W / 2, W / 2);
        (img, after)
    };
    let (a, after) = render();
    let (b, _) = render();
    assert_eq!(a, b, "two runs differ");
    assert_eq!(after, [214, 163, 10, 255], "lighting after restoring attenuation 1 (0.04 + 0.8 / 0.6 / 0)");
    let v = [[-0.9f32, -0.9, 0.0], [0.9, -0.8, 0.0], [-0.1, 0.9, 0.0]];
    let mut covered = 0;
    for j in 0..W {
        for i in 0..W {
            let l = barycentric(&v, W, i as f64 + 0.5, j as f64 + 0.5);
            if l.iter().any(|&t| t < 0.02) {
                continue;
            }
            covered += 1;
            let got = a[j * W + i];
            assert_eq!(got, [255, 255, 10, 255], "pixel ({i},{j}) under all-zero attenuation");
        }
    }
    assert!(covered > 100);
}

/// Checks a triangle whose vertex 0 has an undefined lit colour (a division by zero) and whose vertices 1 and 2
/// have the exact colours `c1`, `c2`: the image must be the interpolation of (c*, c1, c2) for one c* with every
/// channel in [lo, hi], i.e. every pixel a defined colour consistent with its neighbours, not NaN turned to black.
#[allow(clippy::too_many_arguments)]
fn assert_one_undefined_vertex(
    img: &[[u8; 4]],
    w: usize,
    v: &[[f32; 3]; 3],
    c1: [f64; 3],
    c2: [f64; 3],
    lo: [f64; 3],
    hi: [f64; 3],
    what: &str,
) {
    // Estimate c* from the pixels nearest vertex 0.
    let mut est = [Vec::new(), Vec::new(), Vec::new()];
    for j in 0..w {
        for i in 0..w {
            let l = barycentric(v, w, i as f64 + 0.5, j as f64 + 0.5);
            if l.iter().any(|&t| t < 0.02) || l[0] < 0.6 {
                continue;
            }
            let px = img[j * w + i];
            assert_eq!(px[3], 255, "{what}: pixel ({i},{j}) alpha {}", px[3]);
            for k in 0..3 {
                est[k].push((px[k] as f64 / 255.0 - l[1] * c1[k] - l[2] * c2[k]) / l[0]);
            }
        }
    }
    assert!(!est[0].is_empty(), "{what}: no pixel near the undefined vertex");
    let mut cstar = [0.0; 3];
    for k in 0..3 {
        let (mn, mx) = est[k].iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
        assert!(
            mx - mn < 4.0 / 255.0,
            "{what}: channel {k} of the undefined vertex varies from {mn} to {mx} over the pixels near it"
        );
        cstar[k] = (mn + mx) / 2.0;
        assert!(
            cstar[k] >= lo[k] - 2.0 / 255.0 && cstar[k] <= hi[k] + 2.0 / 255.0,
            "{what}: channel {k} of the undefined vertex is {} (byte {}), outside the possible [{}, {}]",
            cstar[k],
            cstar[k] * 255.0,
            lo[k] * 255.0,
            hi[k] * 255.0
        );
    }
    for j in 0..w {
        for i in 0..w {
            let l = barycentric(v, w, i as f64 + 0.5, j as f64 + 0.5);
            if l.iter().any(|&t| t < 0.02) {
                continue;
            }
            let px = img[j * w + i];
            for k in 0..3 {
                let want = (l[0] * cstar[k] + l[1] * c1[k] + l[2] * c2[k]) * 255.0;
                assert!(
                    (px[k] as f64 - want).abs() <= 3.0,
                    "{what}: pixel ({i},{j}) channel {k} is {}, interpolation of the vertices gives {want:.1}",
                    px[k]
                );
            }
        }
    }
}

/// f64 lit colour of one positional light without spot or specular: e + a·a_cs + att·(a·a_l + (n⊙l)·d·d_l).
fn lit_colour(v: [f64; 3], n: [f64; 3], light: [f64; 3], att_k: [f64; 3], diffuse: [f64; 3]) -> [f64; 3] {
    let vp = [light[0] - v[0], light[1] - v[1], light[2] - v[2]];
    let d = (vp[0] * vp[0] + vp[1] * vp[1] + vp[2] * vp[2]).sqrt();
    let ndotl = ((n[0] * vp[0] + n[1] * vp[1] + n[2] * vp[2]) / d).max(0.0);
    let att = 1.0 / (att_k[0] + att_k[1] * d + att_k[2] * d * d);
    [0, 1, 2].map(|k| (0.04 + att * ndotl * diffuse[k]).clamp(0.0, 1.0))
}

/// A positional light exactly at a vertex: VP = 0, so VP̂ (and n·VP̂) is undefined there; the other two vertices
/// are exact. The vertex's colour must lie between ambient only and full diffuse, the image must interpolate it
/// consistently, and two runs must give the same bytes. Also with attenuation (1, 1, 1) (d = 0: att = 1).
/// (Observed with attenuation (1, 1, 1): llvmpipe makes that vertex white, softpipe black; both are outside the
/// possible range [ambient, ambient + diffuse] = [10, 214].)
#[test]
fn light_exactly_at_a_vertex_gives_a_defined_repeatable_colour() {
    const W: usize = 32;
    // n·VP = 0.6·(0.2 − x): vertex 1 (x > 0.2) is dark, vertex 2 (x < 0.2) lit.
    let v = [[0.2f32, -0.1, -1.0], [0.9, 0.9, -1.0], [-0.8, 0.6, -1.0]];
    let n = [0.6f64, 0.0, 0.8];
    let diffuse = [0.8, 0.8, 0.8];
    for att in [[1.0f32, 0.0, 0.0], [1.0, 1.0, 1.0]] {
        let render = || {
            let mut ctx = lit_context(W);
            ctx.light(0, LightParam::Position(Vec4::new(0.2, -0.1, -1.0, 1.0))).unwrap();
            ctx.light(0, LightParam::LinearAttenuation(att[1])).unwrap();
            ctx.light(0, LightParam::QuadraticAttenuation(att[2])).unwrap();
            lit_triangle(&mut ctx, &v, Vec3::new(0.6, 0.0, 0.8));
            assert_eq!(ctx.get_error(), None);
            ctx.framebuffer().color.clone()
        };
        let (a, b) = (render(), render());
        assert_eq!(a, b, "two runs differ (attenuation {att:?})");
        let vf = |k: usize| v[k].map(|x| x as f64);
        let attk = att.map(|x| x as f64);
        let c1 = lit_colour(vf(1), n, vf(0), attk, diffuse);
        let c2 = lit_colour(vf(2), n, vf(0), attk, diffuse);
        assert_one_undefined_vertex(
            &a,
            W,
            &v,
            c1,
            c2,
            [0.04; 3],
            [0.84; 3],
            &format!("light at a vertex, attenuation {att:?}"),
        );
    }
}

/// A local viewer with a vertex exactly at the eye: VP̂_e = normalize(−V) is 0/0 there, so the specular term of
/// that vertex is undefined (Mesa drops it); the diffuse part is defined. The vertex's colour must lie between
/// no specular and full specular, consistently interpolated, and repeatable.
#[test]
fn local_viewer_vertex_at_the_eye_gives_a_defined_repeatable_colour() {
    const W: usize = 32;
    let v = [[0.0f32, 0.0, 0.0], [0.9, -0.8, -1.0], [-0.7, 0.9, -1.5]];
    let render = || {
        let mut ctx = lit_context(W);
        ctx.light_model(LightModelParam::LocalViewer(true)).unwrap();
        ctx.light(0, LightParam::Position(Vec4::new(0.0, 0.0, 1.0, 0.0))).unwrap();
        ctx.material(Face::FrontAndBack, MaterialParam::Specular(Vec4::new(0.5, 0.4, 0.3, 1.0)));
        ctx.material(Face::FrontAndBack, MaterialParam::Shininess(Exponent::new(10.0).unwrap()));
        lit_triangle(&mut ctx, &v, Vec3::Z);
        assert_eq!(ctx.get_error(), None);
        ctx.framebuffer().color.clone()
    };
    let (a, b) = (render(), render());
    assert_eq!(a, b, "two runs differ");
    // Vertices 1 and 2: directional light along +z, n = +z: diffuse 0.8, specular (n·ĥ)^10 with ĥ from the local
    // viewer direction.
    let spec = [0.5, 0.4, 0.3];
    let colour = |p: [f32; 3]| {
        let e = [-(p[0] as f64), -(p[1] as f64), -(p[2] as f64)];
        let le = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt();
        let h = [e[0] / le, e[1] / le, e[2] / le + 1.0];
        let lh = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt();
        let ndoth = h[2] / lh;
        [0, 1, 2].map(|k| (0.04 + 0.8 + spec[k] * ndoth.powf(10.0)).clamp(0.0, 1.0))
    };
    let lo = [0.84; 3];
    let hi = [0, 1, 2].map(|k| (0.84 + spec[k]).min(1.0));
    assert_one_undefined_vertex(&a, W, &v, colour(v[1]), colour(v[2]), lo, hi, "local viewer at the eye");
}

// -------------------------------------------------------------------------------------------------------------
// Determinism

/// A lit, depth-tested scene of many triangles: three interpenetrating tessellated spheres (4800 triangles), two
/// lights (one positional spot with attenuation, one directional), specular, two-sided lighting, perspective.
fn render_scene() -> (Vec<[u8; 4]>, Vec<u32>) {
    const W: usize = 96;
    let mut ctx = Context::with_size(ContextConfig::default(), W, W);
    ctx.clear_color(Vec4::new(0.1, 0.1, 0.15, 1.0)).unwrap();
    ctx.clear(ClearMask::COLOR | ClearMask::DEPTH).unwrap();
    ctx.set_enabled(Capability::DepthTest, true).unwrap();
    ctx.set_enabled(Capability::Lighting, true).unwrap();
    ctx.set_enabled(Capability::Light(0), true).unwrap();
    ctx.set_enabled(Capability::Light(1), true).unwrap();
    ctx.set_enabled(Capability::Normalize, true).unwrap();
    ctx.light_model(LightModelParam::TwoSide(true)).unwrap();
    ctx.light_model(LightModelParam::LocalViewer(true)).unwrap();
    ctx.matrix_mode(MatrixMode::Projection).unwrap();
    softgl::glu::perspective(&mut ctx, 45.0, 1.0, 0.5, 30.0).unwrap();
    ctx.matrix_mode(MatrixMode::ModelView).unwrap();
    softgl::glu::look_at(&mut ctx, [0.3, 1.2, 6.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]).unwrap();
    ctx.light(0, LightParam::Position(Vec4::new(2.0, 3.0, 2.0, 1.0))).unwrap();
    ctx.light(0, LightParam::SpotDirection(Vec3::new(-2.0, -3.0, -2.0))).unwrap();
    ctx.light(0, LightParam::SpotCutoff(SpotCutoff::new(40.0).unwrap())).unwrap();
    ctx.light(0, LightParam::SpotExponent(Exponent::new(3.0).unwrap())).unwrap();
    ctx.light(0, LightParam::LinearAttenuation(0.1)).unwrap();
    ctx.light(1, LightParam::Position(Vec4::new(-1.0, 0.5, 0.3, 0.0))).unwrap();
    ctx.light(1, LightParam::Diffuse(Vec4::new(0.3, 0.4, 0.8, 1.0))).unwrap();
    ctx.material(Face::FrontAndBack, MaterialParam::Specular(Vec4::new(0.7, 0.7, 0.6, 1.0)));
    ctx.material(Face::FrontAndBack, MaterialParam::Shininess(Exponent::new(24.0).unwrap()));
    ctx.material(Face::Back, MaterialParam::Diffuse(Vec4::new(0.9, 0.2, 0.2, 1.0)));
    let spheres = [
        ([-0.8f32, 0.0, 0.0], 1.1f32, [0.9f32, 0.6, 0.3]),
        ([0.7, 0.2, -0.4], 1.0, [0.3, 0.8, 0.5]),
        ([0.0, -0.5, 0.9], 0.7, [0.6, 0.5, 0.9]),
    ];
    let (stacks, slices) = (20, 40);
    for (c, r, col) in spheres {
        ctx.material(Face::Front, MaterialParam::AmbientAndDiffuse(Vec4::new(col[0], col[1], col[2], 1.0)));
        ctx.begin(Primitive::Triangles).unwrap();
        let pt = |i: usize, j: usize| {
            let th = std::f32::consts::PI * i as f32 / stacks as f32;
            let ph = std::f32::consts::TAU * j as f32 / slices as f32;
            Vec3::new(th.sin() * ph.cos(), th.cos(), th.sin() * ph.sin())
        };
        for i in 0..stacks {
            for j in 0..slices {
                for (a, b) in [((i, j), (i + 1, j)), ((i + 1, j + 1), (i, j + 1))] {
                    for (si, sj) in [a, b, (if a.0 == i { i + 1 } else { i }, j + 1)] {
                        let n = pt(si, sj);
                        ctx.normal(n);
                        ctx.vertex((Vec3::from_array(c) + n * r).extend(1.0));
                    }
                }
            }
        }
        ctx.end().unwrap();
    }
    assert_eq!(ctx.get_error(), None);
    (ctx.framebuffer().color.clone(), ctx.framebuffer().depth.clone())
}

/// The same scene twice in fresh contexts, then in two threads at once: byte-identical colour and depth buffers.
#[test]
fn determinism_fresh_contexts_and_two_threads_give_identical_bytes() {
    let first = render_scene();
    let second = render_scene();
    // Make sure the scene is not trivial: many distinct colours and most of the depth buffer written.
    let distinct: std::collections::BTreeSet<[u8; 4]> = first.0.iter().copied().collect();
    assert!(distinct.len() > 200, "only {} distinct colours", distinct.len());
    assert!(first.1.iter().filter(|&&d| d != first.1[0]).count() > first.1.len() / 8);
    assert!(first.0 == second.0 && first.1 == second.1, "two fresh contexts rendered different bytes");
    let (a, b) = std::thread::scope(|s| {
        let ta = s.spawn(render_scene);
        let tb = s.spawn(render_scene);
        (ta.join().unwrap(), tb.join().unwrap())
    });
    assert!(a.0 == first.0 && a.1 == first.1, "thread A rendered different bytes");
    assert!(b.0 == first.0 && b.1 == first.1, "thread B rendered different bytes");
}

// -------------------------------------------------------------------------------------------------------------
// The same exact expectations through the f64 vertex path (Precision::Double): every case above that draws
// through `context` runs again with f64 matrices, transformation, clipping and viewport.

macro_rules! in_double {
    ($($name:ident => $test:ident),* $(,)?) => {
        $(
            #[test]
            fn $name() {
                PRECISION.with(|p| p.set(Precision::Double));
                $test();
            }
        )*
    };
}

in_double! {
    perspective_extreme_near_far_f64 => perspective_extreme_near_far_nearer_quad_wins_where_depth_resolves,
    huge_triangle_around_the_viewport_f64 => huge_triangle_around_the_viewport_draws_every_pixel_exactly,
    one_far_vertex_wedge_f64 => one_far_vertex_wedge_matches_exact_coverage,
    lines_and_points_at_1e20_inf_nan_f64 => lines_and_points_at_1e20_inf_nan,
    inf_and_nan_vertices_f64 => inf_and_nan_vertices_leave_no_garbage,
    zero_and_negative_w_f64 => zero_and_negative_w_match_exact_coverage,
    triangles_across_the_eye_plane_f64 => perspective_triangles_across_the_eye_plane_match_exact_coverage,
    degenerate_projections_f64 => degenerate_projections_draw_nothing,
    fan_of_1000_thin_triangles_f64 => fan_of_1000_thin_triangles_hits_every_pixel_exactly_once,
    degenerate_and_subpixel_triangles_f64 => degenerate_and_subpixel_triangles_draw_exactly_their_pixel_centres,
    zero_attenuation_f64 => zero_attenuation_gives_the_limit_colour_repeatably,
    light_exactly_at_a_vertex_f64 => light_exactly_at_a_vertex_gives_a_defined_repeatable_colour,
    local_viewer_vertex_at_the_eye_f64 => local_viewer_vertex_at_the_eye_gives_a_defined_repeatable_colour,
}
