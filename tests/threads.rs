//! The image does not depend on the number of rasterizer threads (DESIGN.md): a lit, depth-tested scene of many
//! overlapping triangles rendered with pools of 1, 2 and 3 threads gives the same bytes.

use glam::{Vec3, Vec4};
use softgl::state::lighting::LightParam;
use softgl::{Capability, Context, ContextConfig, Primitive};

fn render() -> (Vec<[u8; 4]>, Vec<u32>) {
    let mut ctx = Context::with_size(ContextConfig::default(), 200, 150);
    ctx.set_enabled(Capability::DepthTest, true).unwrap();
    ctx.set_enabled(Capability::Lighting, true).unwrap();
    ctx.set_enabled(Capability::Light(0), true).unwrap();
    ctx.light(0, LightParam::Position(Vec4::new(0.3, 0.5, 1.0, 0.0))).unwrap();
    ctx.clear(softgl::ClearMask::COLOR | softgl::ClearMask::DEPTH).unwrap();
    ctx.begin(Primitive::Triangles).unwrap();
    for i in 0..3000 {
        let t = i as f32 * 0.37;
        ctx.normal(Vec3::new(t.sin(), t.cos(), 1.0));
        for k in 0..3 {
            let a = t + k as f32 * 2.1;
            ctx.vertex(Vec4::new(0.9 * (a * 1.3).sin(), 0.9 * (a * 0.7).cos(), (a * 0.5).sin(), 1.0));
        }
    }
    ctx.end().unwrap();
    let fb = ctx.framebuffer();
    (fb.color.clone(), fb.depth.clone())
}

#[test]
fn any_thread_count_gives_the_same_image() {
    let images: Vec<_> = [1, 2, 3]
        .iter()
        .map(|&n| rayon::ThreadPoolBuilder::new().num_threads(n).build().unwrap().install(render))
        .collect();
    assert!(images[0].0.iter().any(|p| *p != [0, 0, 0, 0]), "the scene drew something");
    assert_eq!(images[0], images[1]);
    assert_eq!(images[0], images[2]);
}

/// Many small glBegin/glEnd batches with state changing between them (matrices, colours, materials set between
/// and inside batches, the depth function, flat and smooth shading, two-sided lighting, a clear in the middle),
/// drawn once as softgl queues them and once with every batch rasterized before the next: the same bytes, and
/// the same for 1 and 3 threads.
#[test]
fn queued_small_batches_draw_as_one_by_one() {
    use softgl::state::lighting::{LightModelParam, MaterialParam};
    use softgl::{ClearMask, CompareFunc, Face, MatrixMode, ShadeModel};
    let render = |each: bool| {
        let mut ctx = Context::with_size(ContextConfig::default(), 160, 120);
        ctx.set_enabled(Capability::DepthTest, true).unwrap();
        ctx.set_enabled(Capability::Lighting, true).unwrap();
        ctx.set_enabled(Capability::Light(0), true).unwrap();
        ctx.light_model(LightModelParam::TwoSide(true)).unwrap();
        ctx.light(0, LightParam::Position(Vec4::new(0.3, 0.5, 1.0, 0.0))).unwrap();
        ctx.clear(ClearMask::COLOR | ClearMask::DEPTH).unwrap();
        ctx.matrix_mode(MatrixMode::Projection).unwrap();
        ctx.frustum(-1.0, 1.0, -0.75, 0.75, 1.0, 10.0).unwrap();
        ctx.matrix_mode(MatrixMode::ModelView).unwrap();
        for b in 0..300 {
            let t = b as f32 * 0.21;
            ctx.load_identity().unwrap();
            ctx.translate(Vec3::new(2.0 * t.sin(), 1.5 * t.cos(), -4.0 - (b % 5) as f32)).unwrap();
            ctx.rotate(b as f32 * 7.0, Vec3::new(1.0, 1.0, 0.3)).unwrap();
            ctx.depth_func(if b % 7 == 0 { CompareFunc::Always } else { CompareFunc::Less }).unwrap();
            ctx.shade_model(if b % 3 == 0 { ShadeModel::Flat } else { ShadeModel::Smooth }).unwrap();
            ctx.material(Face::Front, MaterialParam::AmbientAndDiffuse(Vec4::new(t.sin().abs(), 0.5, 0.3, 1.0)));
            if b == 150 {
                ctx.clear(ClearMask::DEPTH).unwrap();
            }
            let mode = [Primitive::Triangles, Primitive::TriangleStrip, Primitive::Quads, Primitive::Lines][b % 4];
            ctx.begin(mode).unwrap();
            for k in 0..24 {
                let a = t + k as f32 * 0.9;
                if k == 12 {
                    ctx.material(Face::Back, MaterialParam::AmbientAndDiffuse(Vec4::new(0.2, 0.9, 0.1, 1.0)));
                }
                ctx.normal(Vec3::new(a.sin(), a.cos(), 0.5));
                ctx.vertex(Vec4::new(a.cos() * 0.8, (a * 1.7).sin() * 0.8, (a * 0.3).sin() * 0.5, 1.0));
            }
            ctx.end().unwrap();
            if each {
                ctx.flush_raster();
            }
        }
        let fb = ctx.framebuffer();
        (fb.color.clone(), fb.depth.clone())
    };
    let queued = render(false);
    assert!(queued.0.iter().filter(|p| **p != [0, 0, 0, 0]).count() > 2000, "the batches cover the image");
    assert!(queued == render(true), "queued batches differ from batches drawn one by one");
    for threads in [1, 3] {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        assert!(pool.install(|| render(false)) == queued, "{threads} threads");
    }
}
