//! The fragment kernels: every specialised span function (selected by the fragment state's key: the depth
//! comparison, the polygon offset of filled triangles, the polygon stipple, the stencil test, "over" blending and
//! linear fog, each on and off) gives the same bytes, colour, depth and stencil, as the general kernel, on random
//! states and primitives, with the alpha test, other blending, the logic op and exponential fog (general-kernel
//! states) on and off between them; and with texturing: the textured kernels (one unit, a 2D 8-bit texture,
//! GL_NEAREST or GL_LINEAR for both filters, REPEAT or CLAMP_TO_EDGE, REPLACE or MODULATE) against the general
//! kernel's texturing, with other filters, wraps, formats and environments (general-kernel states) between them.

use glam::{DVec3, DVec4, Vec4};
use softgl::context::texture::{TexImageArgs, TexParamValue};
use softgl::enums::*;
use softgl::state::StencilOp;
use softgl::state::lighting::LightParam;
use softgl::state::{BlendEquation, BlendFactor, LogicOp};
use softgl::{
    Capability, ClearMask, CompareFunc, Context, ContextConfig, Face, PolygonMode, Precision, Primitive, ShadeModel,
};
use std::sync::Arc;

mod support;

use support::Rng;

const FACTORS: [BlendFactor; 15] = {
    use BlendFactor::*;
    [
        Zero,
        One,
        SrcColor,
        OneMinusSrcColor,
        DstColor,
        OneMinusDstColor,
        SrcAlpha,
        OneMinusSrcAlpha,
        DstAlpha,
        OneMinusDstAlpha,
        SrcAlphaSaturate,
        ConstantColor,
        OneMinusConstantColor,
        ConstantAlpha,
        OneMinusConstantAlpha,
    ]
};

const EQUATIONS: [BlendEquation; 5] = [
    BlendEquation::Add,
    BlendEquation::Subtract,
    BlendEquation::ReverseSubtract,
    BlendEquation::Min,
    BlendEquation::Max,
];

const LOGIC_OPS: [LogicOp; 4] = [LogicOp::Xor, LogicOp::Copy, LogicOp::OrReverse, LogicOp::Equiv];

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

const OPS: [StencilOp; 8] = [
    StencilOp::Keep,
    StencilOp::Zero,
    StencilOp::Replace,
    StencilOp::Incr,
    StencilOp::Decr,
    StencilOp::Invert,
    StencilOp::IncrWrap,
    StencilOp::DecrWrap,
];

/// Random 2D textures bound to names 1 … 4: sizes powers of two or not, 8-bit formats (the fast form) and
/// others, texels random, every level of the mipmap chain given to names 1 and 2.
fn textures(c: &mut Context, r: &mut Rng) {
    let names = c.gen_textures(4).unwrap();
    let formats = [GL_RGBA, GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGBA8, GL_RGB5];
    for (k, &name) in names.iter().enumerate() {
        c.bind_texture(GL_TEXTURE_2D, name).unwrap();
        let (w, h) = (r.pick(&[1, 2, 8, 16, 5, 13]), r.pick(&[1, 4, 16, 3, 7]));
        let pixels: Arc<[u8]> = (0..w * h * 4).map(|_| r.next() as u8).collect();
        let internal = if k == 0 { GL_RGBA } else { r.pick(&formats) };
        let args = TexImageArgs {
            dims: 2,
            target: GL_TEXTURE_2D,
            level: 0,
            internal_format: internal as i32,
            size: [w, h, 1],
            border: 0,
            format: GL_RGBA,
            ty: GL_UNSIGNED_BYTE,
            pixels: Some(pixels),
        };
        c.tex_image(&args).unwrap();
        let (mut lw, mut lh, mut level) = (w, h, 0);
        while k < 2 && (lw > 1 || lh > 1) {
            (lw, lh, level) = ((lw / 2).max(1), (lh / 2).max(1), level + 1);
            let pixels: Arc<[u8]> = (0..lw * lh * 4).map(|_| r.next() as u8).collect();
            c.tex_image(&TexImageArgs { level, size: [lw, lh, 1], pixels: Some(pixels), ..args.clone() }).unwrap();
        }
    }
}

/// Sets random texturing state: unit 0's 2D texture on two times in three, one of `textures`' objects with
/// filters, wraps and environment mostly of the fast form, a second unit now and then (the general kernel).
fn texturing(c: &mut Context, r: &mut Rng) {
    let int = |v: u32| TexParamValue::Int([v as i32, 0, 0, 0]);
    for unit in 0..2 {
        c.active_texture(GL_TEXTURE0 + unit).unwrap();
        let on = if unit == 0 { !r.next().is_multiple_of(3) } else { r.next().is_multiple_of(5) };
        c.set_enabled(Capability::Texture2D, on).unwrap();
        c.bind_texture(GL_TEXTURE_2D, 1 + (r.next() % 4) as u32).unwrap();
        let (min, mag) = match r.next() % 12 {
            0..3 => (GL_NEAREST, GL_NEAREST),
            3..6 => (GL_LINEAR, GL_LINEAR),
            6 => (GL_NEAREST, GL_LINEAR),
            7 => (GL_LINEAR, GL_NEAREST),
            8 => (GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR),
            9 => (GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST),
            10 => (GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR),
            _ => (GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST),
        };
        // LOD bias and clamps now and then (llvmpipe's LOD takes other steps with them).
        let lod = |r: &mut Rng, v: f32| TexParamValue::Float([if r.coin() { v } else { r.f() * 4.0 }, 0.0, 0.0, 0.0]);
        c.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, lod(r, -1000.0), false).unwrap();
        c.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, lod(r, 1000.0), false).unwrap();
        c.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, lod(r, 0.0), false).unwrap();
        c.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, int(min), false).unwrap();
        c.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, int(mag), false).unwrap();
        let wraps = [GL_REPEAT, GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE, GL_CLAMP, GL_MIRRORED_REPEAT];
        c.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, int(r.pick(&wraps)), false).unwrap();
        c.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, int(r.pick(&wraps)), false).unwrap();
        let mode = r.pick(&[GL_MODULATE, GL_MODULATE, GL_REPLACE, GL_REPLACE, GL_DECAL, GL_ADD]);
        c.tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, [mode as f32, 0.0, 0.0, 0.0]).unwrap();
    }
    c.active_texture(GL_TEXTURE0).unwrap();
}

/// Draws a random scene of `n` random states and primitives into `c`, the same for the same seed.
fn scene(c: &mut Context, seed: u64, n: usize) {
    let mut r = Rng(seed);
    textures(c, &mut r);
    c.clear_depth(0.6).unwrap();
    c.clear_stencil(0x5A).unwrap();
    c.clear(ClearMask::COLOR | ClearMask::DEPTH | ClearMask::STENCIL).unwrap();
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
        // The stencil test a third of the time, with any comparison, reference, masks and ops.
        c.set_enabled(Capability::StencilTest, r.next().is_multiple_of(3)).unwrap();
        c.stencil_func(r.pick(&FUNCS), (r.next() % 300) as i32 - 20, r.next() as u32).unwrap();
        c.stencil_op(std::array::from_fn(|_| r.pick(&OPS))).unwrap();
        c.stencil_mask(if r.coin() { 0xFF } else { r.next() as u32 }).unwrap();
        // Blending, "over" (a specialised kernel) half the time, any factors and equations otherwise; the alpha test
        // and the logic op now and then.
        c.set_enabled(Capability::Blend, r.coin()).unwrap();
        if r.coin() {
            use BlendFactor::{OneMinusSrcAlpha, SrcAlpha};
            c.blend_func_separate([SrcAlpha, OneMinusSrcAlpha, SrcAlpha, OneMinusSrcAlpha]).unwrap();
            c.blend_equation_separate([BlendEquation::Add; 2]).unwrap();
        } else {
            c.blend_func_separate(std::array::from_fn(|_| r.pick(&FACTORS))).unwrap();
            c.blend_equation_separate([r.pick(&EQUATIONS), r.pick(&EQUATIONS)]).unwrap();
        }
        c.blend_color(Vec4::new(r.f().abs(), r.f().abs(), r.f().abs(), r.f().abs())).unwrap();
        c.set_enabled(Capability::AlphaTest, r.next().is_multiple_of(4)).unwrap();
        c.alpha_func(r.pick(&FUNCS), r.f().abs()).unwrap();
        c.set_enabled(Capability::ColorLogicOp, r.next().is_multiple_of(5)).unwrap();
        c.logic_op(r.pick(&LOGIC_OPS)).unwrap();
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
        texturing(c, &mut r);
        let mode = r.pick(&[Primitive::Triangles, Primitive::Triangles, Primitive::Lines, Primitive::Points]);
        c.begin(mode).unwrap();
        for _ in 0..6 {
            c.color(Vec4::new(r.f().abs(), r.f().abs(), r.f().abs(), r.f().abs()));
            c.normal(glam::Vec3::new(r.f(), r.f(), 1.0));
            c.secondary_color(Vec4::new(r.f().abs(), r.f().abs(), r.f().abs(), 1.0));
            c.fog_coord(r.f() * 4.0);
            // Coordinates across a few repeats, q mostly 1.
            let q = if r.next().is_multiple_of(4) { 0.5 + r.f().abs() } else { 1.0 };
            c.tex_coord(0, Vec4::new(r.f() * 3.0, r.f() * 3.0, 0.0, q));
            c.tex_coord(1, Vec4::new(r.f(), r.f(), 0.0, 1.0));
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
            let config = ContextConfig { precision, depth_bits, stencil_bits: 8, ..Default::default() };
            let (mut fast, mut general) = (Context::with_size(config, 67, 45), Context::with_size(config, 67, 45));
            general.use_general_fragment_kernel(true);
            scene(&mut fast, seed * 10 + k as u64, 120);
            scene(&mut general, seed * 10 + k as u64, 120);
            let (a, b) = (fast.framebuffer(), general.framebuffer());
            let (ca, cb, da, db) = (a.color.clone(), b.color.clone(), a.depth.clone(), b.depth.clone());
            assert!(ca.iter().filter(|p| p[..3] != [0, 0, 0]).count() > 300, "config {k} seed {seed}: little drawn");
            let colour = ca.iter().zip(&cb).filter(|(x, y)| x != y).count();
            let depth = da.iter().zip(&db).filter(|(x, y)| x != y).count();
            let stencil = a.stencil.iter().zip(&b.stencil).filter(|(x, y)| x != y).count();
            assert!(a.stencil.iter().any(|&s| s != 0x5A), "config {k} seed {seed}: no stencil written");
            assert_eq!(
                (colour, depth, stencil),
                (0, 0, 0),
                "config {k} seed {seed}: pixels that differ (colour, depth, stencil)"
            );
        }
    }
}
