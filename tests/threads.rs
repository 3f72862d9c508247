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
