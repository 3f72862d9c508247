//! A finely tessellated floor lit by an attenuated spot light, through the safe Rust API, written to
//! `spot_floor.png`. The same calls as `examples/c/spot_floor.c` (checked byte for byte by
//! `tests/rust_matches_c.rs`).
//!
//! Run: `cargo run --release --example spot_floor`

use glam::{Vec3, Vec4};
use softgl::image::Image;
use softgl::state::lighting::{Exponent, LightParam, MaterialParam, SpotCutoff};
use softgl::{Capability, ClearMask, Context, ContextConfig, Face, MatrixMode, Primitive, glu};

/// Renders the floor and returns the image (top row first).
pub fn render() -> Result<Image, softgl::GlError> {
    let (w, h) = (320, 240);
    let mut ctx = Context::with_size(ContextConfig::default(), w, h);
    ctx.clear_color(Vec4::new(0.05, 0.05, 0.08, 1.0))?;
    ctx.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
    ctx.set_enabled(Capability::DepthTest, true)?;
    ctx.matrix_mode(MatrixMode::Projection)?;
    glu::perspective(&mut ctx, 45.0, w as f64 / h as f64, 1.0, 100.0)?;
    ctx.matrix_mode(MatrixMode::ModelView)?;
    glu::look_at(&mut ctx, [0.0, 6.0, 12.0], [0.0; 3], [0.0, 1.0, 0.0])?;
    ctx.set_enabled(Capability::Lighting, true)?;
    ctx.set_enabled(Capability::Light(0), true)?;
    let warm = Vec4::new(1.0, 0.95, 0.8, 1.0);
    ctx.light(0, LightParam::Position(Vec4::new(0.5, 4.0, 1.0, 1.0)))?;
    ctx.light(0, LightParam::Diffuse(warm))?;
    ctx.light(0, LightParam::Specular(warm))?;
    ctx.light(0, LightParam::SpotDirection(Vec3::new(0.1, -1.0, -0.2)))?;
    ctx.light(0, LightParam::SpotCutoff(SpotCutoff::new(35.0)?))?;
    ctx.light(0, LightParam::SpotExponent(Exponent::new(8.0)?))?;
    ctx.light(0, LightParam::LinearAttenuation(0.1))?;
    ctx.light(0, LightParam::QuadraticAttenuation(0.02))?;
    ctx.material(Face::Front, MaterialParam::AmbientAndDiffuse(Vec4::new(0.7, 0.7, 0.75, 1.0)));
    ctx.material(Face::Front, MaterialParam::Specular(Vec4::new(0.4, 0.4, 0.4, 1.0)));
    ctx.material(Face::Front, MaterialParam::Shininess(Exponent::new(20.0)?));
    ctx.normal(Vec3::Y);
    let n = 80;
    for j in 0..n {
        let z0 = -10.0 + 20.0 * j as f32 / n as f32;
        let z1 = -10.0 + 20.0 * (j + 1) as f32 / n as f32;
        ctx.begin(Primitive::QuadStrip)?;
        for i in 0..=n {
            let x = -10.0 + 20.0 * i as f32 / n as f32;
            ctx.vertex(Vec4::new(x, 0.0, z1, 1.0));
            ctx.vertex(Vec4::new(x, 0.0, z0, 1.0));
        }
        ctx.end()?;
    }
    Ok(Image::from_framebuffer(ctx.framebuffer()))
}

#[allow(dead_code)]
fn main() {
    let img = render().expect("the calls are valid");
    img.write_png("spot_floor.png".as_ref()).expect("write spot_floor.png");
    println!("wrote spot_floor.png ({}x{})", img.width, img.height);
}
