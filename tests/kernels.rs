//! The fragment kernels: every specialised span function (selected by the fragment state's key: the depth
//! comparison, the polygon offset of filled triangles, the polygon stipple and fog, each on and off) gives the same
//! bytes, colour and depth, as the general kernel, on random states and primitives.

use glam::{DVec3, DVec4, Vec4};
use softgl::enums::*;
use softgl::state::lighting::LightParam;
use softgl::{
    Capability, ClearMask, CompareFunc, Context, ContextConfig, Face, PolygonMode, Precision, Primitive, ShadeModel,
};

mod support;

use support::Rng;

const FUNCS: [CompareFunc; 8] = [
    CompareFunc::Never,
    CompareFunc::Less,
    CompareFunc::Equal,
    CompareFunc::LessEqual,
    CompareFunc::Greater,
    CompareFunc::NotEqual,
    CompareFunc::GreaterEqual,
    CompareFunc::Always,
];

/// Draws a random scene of `n` random states and primitives into `c`, the same for the same seed.
fn scene(c: &mut Context, seed: u64, n: usize) {
    let mut r = Rng(seed);
    c.clear_depth(0.6).unwrap();
    c.clear(ClearMask::COLOR | ClearMask::DEPTH).unwrap();
    c.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 4.0).unwrap();
    c.translate(DVec3::new(0.0, 0.0, -2.0)).unwrap();
    for _ in 0..n {
        c.set_enabled(Capability::DepthTest, !r.next().is_multiple_of(4)).unwrap();
        c.depth_func(r.pick(&FUNCS)).unwrap();
        c.depth_mask(r.coin()).unwrap();
        c.color_mask([r.coin(), r.coin(), true, r.coin()]).unwrap();
        let lit = r.coin();
        c.set_enabled(Capability::Lighting, lit).unwrap();
        c.set_enabled(Capability::Light(0), true).unwrap();
        c.light(0, LightParam::Position(Vec4::new(r.f(), r.f(), 1.0, r.pick(&[0.0, 1.0])))).unwrap();
        c.shade_model(r.pick(&[ShadeModel::Smooth, ShadeModel::Flat, ShadeModel::Phong])).unwrap();
        c.polygon_mode(Face::FrontAndBack, r.pick(&[PolygonMode::Fill, PolygonMode::Fill, PolygonMode::Line])).unwrap();
        // The offset of filled triangles (a kernel stage when llvmpipe's setup applies it: no stipple, filled) and
        // the polygon stipple, each on half the time.
        c.set_enabled(Capability::PolygonOffsetFill, r.coin()).unwrap();
        c.polygon_offset(r.f() * 3.0, r.f() * 400.0).unwrap();
        c.set_enabled(Capability::PolygonStipple, r.coin()).unwrap();
        c.polygon_stipple(std::array::from_fn(|_| r.next() as u32)).unwrap();
        // Fog on half the time, mostly linear (the specialised kernel), from depth or the fog coordinate; the
        // colour sum of the secondary colour on half the time.
        c.set_enabled(Capability::Fog, r.coin()).unwrap();
        let fog_mode = r.pick(&[GL_LINEAR, GL_LINEAR, GL_EXP, GL_EXP2]);
        c.fog(GL_FOG_MODE, [fog_mode as f32, 0.0, 0.0, 0.0]).unwrap();
        c.fog(GL_FOG_START, [r.f() + 1.0; 4]).unwrap();
        c.fog(GL_FOG_END, [r.f() * 2.0 + 2.5; 4]).unwrap();
        c.fog(GL_FOG_DENSITY, [r.f().abs(); 4]).unwrap();
        c.fog(GL_FOG_COLOR, [r.f().abs(), r.f().abs(), r.f().abs(), 1.0]).unwrap();
        let src = if r.coin() { GL_FOG_COORD } else { GL_FRAGMENT_DEPTH };
        c.fog(GL_FOG_COORD_SRC, [src as f32, 0.0, 0.0, 0.0]).unwrap();
        c.set_enabled(Capability::ColorSum, r.coin()).unwrap();
        let mode = r.pick(&[Primitive::Triangles, Primitive::Triangles, Primitive::Lines, Primitive::Points]);
        c.begin(mode).unwrap();
        for _ in 0..6 {
            c.color(Vec4::new(r.f().abs(), r.f().abs(), r.f().abs(), r.f().abs()));
            c.normal(glam::Vec3::new(r.f(), r.f(), 1.0));
            c.secondary_color(Vec4::new(r.f().abs(), r.f().abs(), r.f().abs(), 1.0));
            c.fog_coord(r.f() * 4.0);
            c.vertex(DVec4::new(r.f() as f64 * 1.2, r.f() as f64 * 1.2, r.f() as f64 * 0.9, 1.0));
        }
        c.end().unwrap();
    }
}

#[test]
fn specialised_kernels_equal_the_general_kernel() {
    for (k, (precision, depth_bits)) in
        [(Precision::Single, 24), (Precision::Single, 16), (Precision::Single, 32), (Precision::Double, 24)]
            .into_iter()
            .enumerate()
    {
        for seed in 0..6 {
            let config = ContextConfig { precision, depth_bits, ..Default::default() };
            let (mut fast, mut general) = (Context::with_size(config, 67, 45), Context::with_size(config, 67, 45));
            general.use_general_fragment_kernel(true);
            scene(&mut fast, seed * 10 + k as u64, 120);
            scene(&mut general, seed * 10 + k as u64, 120);
            let (a, b) = (fast.framebuffer(), general.framebuffer());
            let (ca, cb, da, db) = (a.color.clone(), b.color.clone(), a.depth.clone(), b.depth.clone());
            assert!(ca.iter().filter(|p| p[..3] != [0, 0, 0]).count() > 300, "config {k} seed {seed}: little drawn");
            let colour = ca.iter().zip(&cb).filter(|(x, y)| x != y).count();
            let depth = da.iter().zip(&db).filter(|(x, y)| x != y).count();
            assert_eq!((colour, depth), (0, 0), "config {k} seed {seed}: pixels that differ (colour, depth)");
        }
    }
}
