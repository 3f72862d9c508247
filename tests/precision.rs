//! The f64 vertex path (`Precision::Double`), chosen per context through the Rust API, through softgl's
//! OSMesaCreateContextAttribs attribute, or for unmodified binaries through SOFTGL_PRECISION.
//!
//! The yardstick is translation invariance: a scene 1e7 units from the origin, seen by a camera moved there
//! with it, is the same picture as the scene at the origin. In f64 it is (to the last bit, up to the rounding of
//! cancelling 1e7-sized sums); in f32, as in Mesa, the vertices snap to the float grid (1 unit apart at 1e7) and
//! the picture falls apart.

use glam::{DVec3, DVec4, Vec3, Vec4};
use softgl::enums::*;
use softgl::ffi::gl::*;
use softgl::ffi::osmesa::*;
use softgl::state::lighting::{Exponent, LightParam, MaterialParam};
use softgl::{Capability, ClearMask, Context, ContextConfig, Face, MatrixMode, Precision, Primitive, glu};
use std::ptr::null_mut;

const W: usize = 160;
const H: usize = 120;

/// A lit scene of three cubes around `origin`, seen from origin + (1.5, 2, 6), lit by a light fixed in eye space.
fn scene(precision: Precision, origin: DVec3) -> Vec<[u8; 4]> {
    let mut ctx = Context::with_size(ContextConfig { precision, ..Default::default() }, W, H);
    ctx.clear_color(Vec4::new(0.1, 0.1, 0.2, 1.0)).unwrap();
    ctx.clear(ClearMask::COLOR | ClearMask::DEPTH).unwrap();
    ctx.set_enabled(Capability::DepthTest, true).unwrap();
    ctx.set_enabled(Capability::Lighting, true).unwrap();
    ctx.set_enabled(Capability::Light(0), true).unwrap();
    ctx.matrix_mode(MatrixMode::Projection).unwrap();
    glu::perspective(&mut ctx, 45.0, W as f64 / H as f64, 0.5, 50.0).unwrap();
    ctx.matrix_mode(MatrixMode::ModelView).unwrap();
    // The light is placed with the identity modelview: eye coordinates, exact in f32.
    ctx.light(0, LightParam::Position(Vec4::new(2.0, 3.0, 4.0, 1.0))).unwrap();
    ctx.material(Face::FrontAndBack, MaterialParam::Specular(Vec4::new(0.6, 0.6, 0.6, 1.0)));
    ctx.material(Face::FrontAndBack, MaterialParam::Shininess(Exponent::new(40.0).unwrap()));
    let eye = origin + DVec3::new(1.5, 2.0, 6.0);
    glu::look_at(&mut ctx, eye.to_array(), origin.to_array(), [0.0, 1.0, 0.0]).unwrap();
    let faces: [(Vec3, [DVec3; 4]); 6] = [
        (Vec3::Z, [DVec3::new(-1., -1., 1.), DVec3::new(1., -1., 1.), DVec3::new(1., 1., 1.), DVec3::new(-1., 1., 1.)]),
        (
            -Vec3::Z,
            [DVec3::new(-1., -1., -1.), DVec3::new(-1., 1., -1.), DVec3::new(1., 1., -1.), DVec3::new(1., -1., -1.)],
        ),
        (Vec3::X, [DVec3::new(1., -1., -1.), DVec3::new(1., 1., -1.), DVec3::new(1., 1., 1.), DVec3::new(1., -1., 1.)]),
        (
            -Vec3::X,
            [DVec3::new(-1., -1., -1.), DVec3::new(-1., -1., 1.), DVec3::new(-1., 1., 1.), DVec3::new(-1., 1., -1.)],
        ),
        (Vec3::Y, [DVec3::new(-1., 1., -1.), DVec3::new(-1., 1., 1.), DVec3::new(1., 1., 1.), DVec3::new(1., 1., -1.)]),
        (
            -Vec3::Y,
            [DVec3::new(-1., -1., -1.), DVec3::new(1., -1., -1.), DVec3::new(1., -1., 1.), DVec3::new(-1., -1., 1.)],
        ),
    ];
    let cubes = [
        (DVec3::new(-1.25, 0.0, 0.0), 0.5),
        (DVec3::new(0.75, 0.25, -0.5), 0.625),
        (DVec3::new(0.0, -0.5, 1.5), 0.375),
    ];
    ctx.begin(Primitive::Quads).unwrap();
    for (centre, half) in cubes {
        for (n, corners) in &faces {
            ctx.normal(*n);
            for c in corners {
                // The vertex as an application far from the origin gives it: one f64 sum.
                ctx.vertex((origin + centre + *c * half).extend(1.0));
            }
        }
    }
    ctx.end().unwrap();
    assert_eq!(ctx.get_error(), None);
    ctx.framebuffer().color.clone()
}

/// (pixels that differ at all, the largest channel difference)
fn compare(a: &[[u8; 4]], b: &[[u8; 4]]) -> (usize, i32) {
    let diff = |p: &[u8; 4], q: &[u8; 4]| (0..4).map(|k| (p[k] as i32 - q[k] as i32).abs()).max().unwrap();
    let differing = a.iter().zip(b).filter(|(p, q)| p != q).count();
    (differing, a.iter().zip(b).map(|(p, q)| diff(p, q)).max().unwrap())
}

#[test]
fn double_keeps_a_scene_1e7_from_the_origin_as_it_is_at_the_origin() {
    let at_origin = scene(Precision::Double, DVec3::ZERO);
    let background = at_origin.iter().filter(|p| **p == at_origin[0]).count();
    assert!(background < W * H * 9 / 10, "the cubes cover a tenth of the image or more ({background} background)");
    for offset in [1e5, 1e7, 1e9] {
        let far = scene(Precision::Double, DVec3::new(offset, -offset, offset * 0.5));
        let (differing, max) = compare(&at_origin, &far);
        eprintln!("f64 at {offset:e}: {differing} pixels differ, max {max}");
        // Cancelling 1e7-sized sums in f64 leaves ~1e-9 of error: at most a last-bit colour step here and there.
        assert!(max <= 1 && differing <= W * H / 1000, "offset {offset:e}: {differing} pixels differ, max {max}");
    }
    // In f32 (Mesa's arithmetic) the same scene at 1e7 is broken: its vertices moved to a grid 1 unit apart.
    let single_far = scene(Precision::Single, DVec3::new(1e7, -1e7, 5e6));
    let (differing, _) = compare(&scene(Precision::Single, DVec3::ZERO), &single_far);
    eprintln!("f32 at 1e7: {differing} pixels differ; background {background} of {}", W * H);
    assert!(differing > W * H / 20, "f32 at 1e7 differs in only {differing} pixels");
}

#[test]
fn double_at_the_origin_is_single_within_one_lsb() {
    let (single, double) = (scene(Precision::Single, DVec3::ZERO), scene(Precision::Double, DVec3::ZERO));
    let (differing, max) = compare(&single, &double);
    assert!(max <= 1 || differing <= 10, "{differing} pixels differ, max {max}");
}

/// The modelview translation x after glTranslated(1e8 + 1, 0, 0), read back with glGetDoublev, in a context made
/// current by `ctx`.
fn translated_x(ctx: OSMesaContext) -> f64 {
    assert!(!ctx.is_null());
    let mut buf = vec![0u8; 4 * 4 * 4];
    unsafe {
        assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4), 1);
        glTranslated(1e8 + 1.0, 0.0, 0.0);
        let mut m = [0.0f64; 16];
        glGetDoublev(GL_MODELVIEW_MATRIX, m.as_mut_ptr());
        OSMesaDestroyContext(ctx);
        m[12]
    }
}

#[test]
fn the_attribute_and_the_environment_variable_choose_the_precision() {
    let attribs = |p: i32| [OSMESA_FORMAT as i32, OSMESA_RGBA as i32, OSMESA_VERTEX_PRECISION_SOFTGL as i32, p, 0];
    unsafe {
        assert_eq!(translated_x(OSMesaCreateContextAttribs(attribs(64).as_ptr(), null_mut())), 1e8 + 1.0);
        assert_eq!(translated_x(OSMesaCreateContextAttribs(attribs(32).as_ptr(), null_mut())), 1e8);
        assert!(OSMesaCreateContextAttribs(attribs(48).as_ptr(), null_mut()).is_null());
    }
    assert_eq!(translated_x(OSMesaCreateContext(OSMESA_RGBA, null_mut())), 1e8, "f32 by default");
    // This is the only test of this file that creates a context without the attribute while the variable is set.
    unsafe { std::env::set_var("SOFTGL_PRECISION", "64") };
    let from_env = translated_x(OSMesaCreateContext(OSMESA_RGBA, null_mut()));
    let overridden = unsafe { translated_x(OSMesaCreateContextAttribs(attribs(32).as_ptr(), null_mut())) };
    unsafe { std::env::remove_var("SOFTGL_PRECISION") };
    assert_eq!(from_env, 1e8 + 1.0);
    assert_eq!(overridden, 1e8, "the attribute wins over the variable");
}

#[test]
fn double_vertices_through_the_c_abi_keep_their_digits() {
    // glVertex3d at 1e8 + 0.5 with the camera translated by -1e8: half a unit, which f32 cannot hold.
    let attribs = [OSMESA_FORMAT as i32, OSMESA_RGBA as i32, OSMESA_VERTEX_PRECISION_SOFTGL as i32, 64, 0];
    let mut buf = vec![0u8; 16 * 16 * 4];
    unsafe {
        let ctx = OSMesaCreateContextAttribs(attribs.as_ptr(), null_mut());
        assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 16, 16), 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glTranslated(-1e8, 0.0, 0.0);
        glBegin(GL_TRIANGLES);
        glVertex3d(1e8 - 0.5, -0.5, 0.0);
        glVertex3d(1e8 + 0.5, -0.5, 0.0);
        glVertex3d(1e8 + 0.5, 0.5, 0.0);
        glEnd();
        glFinish();
        OSMesaDestroyContext(ctx);
    }
    // The same triangle drawn at the origin through the Rust API, in f32.
    let mut ctx = Context::with_size(ContextConfig::default(), 16, 16);
    ctx.clear(ClearMask::COLOR).unwrap();
    ctx.begin(Primitive::Triangles).unwrap();
    for (x, y) in [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5)] {
        ctx.vertex(DVec4::new(x, y, 0.0, 1.0));
    }
    ctx.end().unwrap();
    let want: Vec<u8> = ctx.framebuffer().color.iter().flatten().copied().collect();
    assert!(want.iter().any(|&b| b != 0));
    assert_eq!(buf, want);
}

#[test]
fn double_checks_ortho_and_frustum_planes_as_given() {
    let double = || Context::with_size(ContextConfig { precision: Precision::Double, ..Default::default() }, 4, 4);
    // A box 1 unit wide at 1e8 is empty in f32 (Mesa's error) and fine in f64.
    let mut single = Context::with_size(ContextConfig::default(), 4, 4);
    assert_eq!(single.ortho(1e8, 1e8 + 1.0, 0.0, 1.0, -1.0, 1.0), Err(softgl::GlError::InvalidValue));
    let mut ctx = double();
    ctx.ortho(1e8, 1e8 + 1.0, 0.0, 1.0, -1.0, 1.0).unwrap();
    let m = ctx.state().matrices.modelview.top64().unwrap();
    assert_eq!((m.x_axis.x, m.w_axis.x), (2.0, -(2e8 + 1.0)));
    let mut ctx = double();
    ctx.frustum(-1e-50, 1e-50, -1e-50, 1e-50, 1e-50, 1.0).unwrap();
    assert_eq!(double().frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 1.0), Err(softgl::GlError::InvalidValue));
}

#[test]
fn the_f64_stacks_follow_the_f32_ones_on_degenerate_input() {
    let mut ctx = Context::with_size(ContextConfig { precision: Precision::Double, ..Default::default() }, 4, 4);
    // A NaN axis along x is an x rotation for Mesa's tests, in both stacks.
    ctx.rotate(90.0, DVec3::new(f64::NAN, 0.0, 0.0)).unwrap();
    let (m32, m64) = (*ctx.state().matrices.modelview.top(), *ctx.state().matrices.modelview.top64().unwrap());
    assert_eq!(m32.x_axis.x, 1.0);
    assert_eq!(m64.x_axis.x, 1.0);
    assert!(m64.y_axis.z == 1.0 && m64.z_axis.y == -1.0);
    // An inf translation (0 · inf makes NaNs in the last column, as in Mesa), then glMultMatrix by the identity
    // (skipped) and a glScale (columns scaled): the two stacks have the same inf and NaN entries.
    ctx.load_identity().unwrap();
    ctx.translate(DVec3::new(f64::INFINITY, 0.0, 0.0)).unwrap();
    ctx.mult_matrix(glam::DMat4::IDENTITY).unwrap();
    ctx.scale(DVec3::new(2.0, 3.0, 4.0)).unwrap();
    let m32 = ctx.state().matrices.modelview.top().to_cols_array();
    let m64 = ctx.state().matrices.modelview.top64().unwrap().to_cols_array();
    for k in 0..16 {
        let (a, b) = (m32[k] as f64, m64[k]);
        assert!(a == b || (a.is_nan() && b.is_nan()), "entry {k}: f32 {a}, f64 {b}");
    }
    assert_eq!(m64[0], 2.0);
}

/// A floor of 24 × 24 quads that reaches behind the eye, so that the triangles of its near rows are clipped by
/// the near plane (and, at the sides, by the view volume): in both precisions every pixel of the lower part of the
/// image is drawn exactly once. Each triangle has its own colour; the floor is drawn in one order and in the
/// reverse order: a pixel two triangles cover takes a different colour in the two, a pixel none covers keeps the
/// background.
#[test]
fn clipped_meshes_are_watertight_in_both_precisions() {
    const N: usize = 24;
    for precision in [Precision::Single, Precision::Double] {
        let draw = |reverse: bool| {
            let mut ctx = Context::with_size(ContextConfig { precision, ..Default::default() }, 96, 64);
            ctx.clear(ClearMask::COLOR).unwrap();
            ctx.matrix_mode(MatrixMode::Projection).unwrap();
            glu::perspective(&mut ctx, 70.0, 1.5, 1.0, 100.0).unwrap();
            ctx.matrix_mode(MatrixMode::ModelView).unwrap();
            ctx.shade_model(softgl::ShadeModel::Flat).unwrap();
            let corner = |i: usize, j: usize| {
                DVec4::new(-30.0 + 60.0 * i as f64 / N as f64, -1.0, 10.0 - 60.0 * j as f64 / N as f64, 1.0)
            };
            let mut tris: Vec<[DVec4; 3]> = Vec::new();
            for j in 0..N {
                for i in 0..N {
                    let (a, b, c, d) = (corner(i, j), corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1));
                    tris.push([a, b, c]);
                    tris.push([a, c, d]);
                }
            }
            let order: Vec<usize> = if reverse { (0..tris.len()).rev().collect() } else { (0..tris.len()).collect() };
            ctx.begin(Primitive::Triangles).unwrap();
            for k in order {
                let id = k as u32 + 1;
                let rgb = [(id & 0xFF) as f32, ((id >> 8) & 0xFF) as f32, 255.0].map(|c| c / 255.0);
                ctx.color(Vec4::new(rgb[0], rgb[1], rgb[2], 1.0));
                for v in tris[k] {
                    ctx.vertex(v);
                }
            }
            ctx.end().unwrap();
            ctx.framebuffer().color.clone()
        };
        let (forward, backward) = (draw(false), draw(true));
        // Rows 0..24 from the bottom: the floor, well below the horizon (at 6 units or nearer, where it is far wider
        // than the view).
        for j in 0..24 {
            for i in 0..96 {
                let (f, b) = (forward[j * 96 + i], backward[j * 96 + i]);
                assert_ne!(f, [0, 0, 0, 0], "{precision:?}: a hole at ({i}, {j})");
                assert_eq!(f, b, "{precision:?}: pixel ({i}, {j}) is covered twice");
            }
        }
    }
}

/// Points of attenuated size (glPointParameter's distance attenuation: size / d with d the eye z) at distances
/// 2 … 9 in front of a camera at `origin`, seen by it.
fn attenuated_points(precision: Precision, origin: DVec3) -> Vec<[u8; 4]> {
    let mut ctx = Context::with_size(ContextConfig { precision, ..Default::default() }, W, H);
    ctx.matrix_mode(MatrixMode::Projection).unwrap();
    glu::perspective(&mut ctx, 60.0, W as f64 / H as f64, 0.5, 50.0).unwrap();
    ctx.matrix_mode(MatrixMode::ModelView).unwrap();
    ctx.translate(-origin).unwrap();
    ctx.point_size(40.0).unwrap();
    ctx.point_parameter(GL_POINT_DISTANCE_ATTENUATION, [0.0, 0.0, 1.0]).unwrap();
    ctx.begin(Primitive::Points).unwrap();
    for k in 0..8 {
        let d = 2.0 + k as f64;
        // Spread across the view, each at eye z = −d (sizes 20 down to 4.4 pixels).
        let x = (k as f64 - 3.5) * 0.13 * d;
        ctx.vertex((origin + DVec3::new(x, 0.0, -d)).extend(1.0));
    }
    ctx.end().unwrap();
    assert_eq!(ctx.get_error(), None);
    ctx.framebuffer().color.clone()
}

#[test]
fn double_keeps_attenuated_point_sizes_far_from_the_origin() {
    let at_origin = attenuated_points(Precision::Double, DVec3::ZERO);
    assert_eq!(at_origin, attenuated_points(Precision::Single, DVec3::ZERO), "the same sizes as f32 at the origin");
    let far = attenuated_points(Precision::Double, DVec3::new(3e7, -1e7, 2e7));
    let (differing, max) = compare(&at_origin, &far);
    assert!(differing == 0, "{differing} pixels differ, max {max}");
}
