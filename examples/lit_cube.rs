//! A lit, rotated cube in perspective through the safe Rust API, written to `lit_cube.png`. It makes the same
//! calls as `examples/c/lit_cube.c`; `tests/rust_matches_c.rs` checks that both give the same bytes.
//!
//! Run: `cargo run --release --example lit_cube`

use glam::{Vec3, Vec4};
use softgl::framebuffer::ColorStorage;
use softgl::image::Image;
use softgl::state::lighting::{Exponent, LightParam, MaterialParam};
use softgl::{Capability, ClearMask, Context, ContextConfig, Face, MatrixMode, Primitive, glu};

/// Renders the cube and returns the image (top row first).
pub fn render() -> Result<Image, softgl::GlError> {
    let mut ctx = Context::with_size(ContextConfig::default(), SIZE, SIZE);
    draw(&mut ctx)?;
    Ok(Image::from_framebuffer(ctx.framebuffer()))
}

/// The width and height of the image.
pub const SIZE: usize = 256;

/// Draws the cube into `ctx` (a `SIZE` x `SIZE` context, its own buffer or a borrowed one).
pub fn draw<C: ColorStorage>(ctx: &mut Context<C>) -> Result<(), softgl::GlError> {
    const N: [[f32; 3]; 6] = [[0., 0., -1.], [0., 0., 1.], [0., -1., 0.], [0., 1., 0.], [1., 0., 0.], [-1., 0., 0.]];
    const V: [[f32; 3]; 8] = [
        [-1., -1., -1.],
        [1., -1., -1.],
        [1., 1., -1.],
        [-1., 1., -1.],
        [-1., -1., 1.],
        [1., -1., 1.],
        [1., 1., 1.],
        [-1., 1., 1.],
    ];
    const F: [[usize; 4]; 6] = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [2, 3, 7, 6], [1, 2, 6, 5], [0, 4, 7, 3]];
    ctx.clear_color(Vec4::new(0.1, 0.1, 0.15, 1.0))?;
    ctx.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
    ctx.set_enabled(Capability::DepthTest, true)?;
    ctx.matrix_mode(MatrixMode::Projection)?;
    ctx.load_identity()?;
    glu::perspective(ctx, 40.0, 1.0, 1.0, 20.0)?;
    ctx.matrix_mode(MatrixMode::ModelView)?;
    ctx.load_identity()?;
    glu::look_at(ctx, [3.0, 2.5, 5.0], [0.0; 3], [0.0, 1.0, 0.0])?;
    ctx.set_enabled(Capability::Lighting, true)?;
    ctx.set_enabled(Capability::Light(0), true)?;
    ctx.light(0, LightParam::Position(Vec4::new(2.0, 3.0, 4.0, 1.0)))?;
    ctx.material(Face::Front, MaterialParam::AmbientAndDiffuse(Vec4::new(0.8, 0.2, 0.15, 1.0)));
    ctx.material(Face::Front, MaterialParam::Specular(Vec4::ONE));
    ctx.material(Face::Front, MaterialParam::Shininess(Exponent::new(40.0)?));
    ctx.rotate(20.0, Vec3::Y)?;
    ctx.begin(Primitive::Quads)?;
    for (face, n) in F.iter().zip(N) {
        ctx.normal(Vec3::from(n));
        for &k in face {
            ctx.vertex(Vec3::from(V[k]).extend(1.0));
        }
    }
    ctx.end()
}

#[allow(dead_code)]
fn main() {
    let img = render().expect("the calls are valid");
    img.write_png("lit_cube.png".as_ref()).expect("write lit_cube.png");
    println!("wrote lit_cube.png ({}x{})", img.width, img.height);
}
