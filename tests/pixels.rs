//! The pixel rectangles where Mesa 22.3 departs from GL 1.5 (CONFORMANCE.md, glBitmap and glDrawPixels rows):
//! softgl follows the spec, and these tests check it against values computed here from the spec's formulas
//! (GL 1.5 §3.6.5, §3.7): fog and texturing of bitmap and image fragments with the raster position's distance and
//! texture coordinates, the colour sum with the raster secondary colour, GL_MAP_COLOR's rounded addresses, the
//! index shift and offset, GL_MAP_STENCIL and the depth scale and bias applied to glDrawPixels, and
//! GL_UNPACK_SWAP_BYTES for 16-bit images.

use glam::{Vec3, Vec4};
use softgl::context::pixels::{BitmapArgs, DrawPixelsArgs};
use softgl::context::texture::TexImageArgs;
use softgl::enums::*;
use softgl::{Capability, Context, ContextConfig};

const W: usize = 16;
const H: usize = 8;

fn context() -> Context {
    Context::with_size(ContextConfig { depth_bits: 24, stencil_bits: 8, ..Default::default() }, W, H)
}

/// The colour at window pixel (x, y) after drawing.
fn pixel(ctx: &mut Context, x: usize, y: usize) -> [u8; 4] {
    ctx.flush_raster();
    ctx.framebuffer().color[y * W + x]
}

fn bitmap(ctx: &mut Context, w: i32, h: i32) {
    let bits = vec![true; (w * h) as usize];
    ctx.bitmap(&BitmapArgs { size: [w, h], origin: [0.0; 2], moves: [0.0; 2], bits: Some(bits.into()) }).unwrap();
}

fn draw(ctx: &mut Context, w: i32, h: i32, format: u32, ty: u32, bytes: Vec<u8>) {
    let args = DrawPixelsArgs { size: [w, h], format, ty, pixels: Some(bytes.into()) };
    ctx.draw_pixels(&args).unwrap();
}

/// A byte as the spec's conversion of a colour in [0, 1] (within 1 of rint(c · 255): the fragment stage's f32).
fn near(b: u8, c: f64) -> bool {
    (b as f64 - (c.clamp(0.0, 1.0) * 255.0).round()).abs() <= 1.0
}

#[test]
fn bitmaps_and_images_are_fogged_with_the_raster_distance() {
    let mut ctx = context();
    ctx.set_enabled(Capability::Fog, true).unwrap();
    ctx.fog(GL_FOG_MODE, [GL_LINEAR as f32, 0.0, 0.0, 0.0]).unwrap();
    ctx.fog(GL_FOG_START, [0.0; 4]).unwrap();
    ctx.fog(GL_FOG_END, [10.0, 0.0, 0.0, 0.0]).unwrap();
    ctx.fog(GL_FOG_COLOR, [0.0, 0.0, 1.0, 1.0]).unwrap();
    ctx.color(Vec4::new(1.0, 0.5, 0.25, 1.0));
    // The identity matrices: the raster position (0.25, 0, −0.5) is at eye distance √(0.0625 + 0.25).
    ctx.raster_pos(Vec4::new(0.25, 0.0, -0.5, 1.0)).unwrap();
    let d = (0.0625f64 + 0.25).sqrt();
    assert!((ctx.state().current.raster.distance as f64 - d).abs() < 1e-6);
    bitmap(&mut ctx, 2, 2);
    let f = (10.0 - d) / 10.0;
    let p = pixel(&mut ctx, 10, 4);
    assert!(near(p[0], f) && near(p[1], 0.5 * f) && near(p[2], 0.25 * f + (1.0 - f)), "bitmap {p:?}, f = {f}");
    // An image drawn at the same raster position.
    ctx.raster_pos(Vec4::new(-0.5, -0.5, -0.5, 1.0)).unwrap();
    let d = (0.25f64 + 0.25 + 0.25).sqrt();
    draw(&mut ctx, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, vec![255, 255, 255, 255]);
    let f = (10.0 - d) / 10.0;
    let p = pixel(&mut ctx, 4, 2);
    assert!(near(p[0], f) && near(p[1], f) && near(p[2], 1.0), "image {p:?}, f = {f}");
}

#[test]
fn bitmaps_are_textured_with_the_raster_texture_coordinates() {
    let mut ctx = context();
    // A 2 × 2 texture: red, green / blue, white (bottom row first), GL_NEAREST, GL_REPLACE.
    let texels = vec![255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255];
    ctx.bind_texture(GL_TEXTURE_2D, 1).unwrap();
    let args = TexImageArgs {
        dims: 2,
        target: GL_TEXTURE_2D,
        level: 0,
        internal_format: GL_RGBA as i32,
        size: [2, 2, 1],
        border: 0,
        format: GL_RGBA,
        ty: GL_UNSIGNED_BYTE,
        pixels: Some(texels.into()),
    };
    ctx.tex_image(&args).unwrap();
    for pname in [GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER] {
        let v = softgl::context::texture::TexParamValue::Int([GL_NEAREST as i32, 0, 0, 0]);
        ctx.tex_parameter(GL_TEXTURE_2D, pname, v, false).unwrap();
    }
    ctx.tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, [GL_REPLACE as f32, 0.0, 0.0, 0.0]).unwrap();
    ctx.set_enabled(Capability::Texture2D, true).unwrap();
    // Texture coordinates (0.75, 0.75): the white texel, over the whole bitmap (Mesa samples its own 0..1
    // coordinates across it instead).
    ctx.tex_coord(0, Vec4::new(0.75, 0.75, 0.0, 1.0));
    ctx.window_pos(Vec3::new(2.0, 2.0, 0.0)).unwrap();
    bitmap(&mut ctx, 4, 4);
    for (x, y) in [(2, 2), (5, 2), (2, 5), (5, 5)] {
        assert_eq!(pixel(&mut ctx, x, y), [255; 4], "pixel ({x}, {y})");
    }
    ctx.tex_coord(0, Vec4::new(0.75, 0.25, 0.0, 1.0));
    ctx.window_pos(Vec3::new(9.0, 2.0, 0.0)).unwrap();
    bitmap(&mut ctx, 3, 3);
    assert_eq!(pixel(&mut ctx, 10, 3), [0, 255, 0, 255]);
}

#[test]
fn bitmaps_take_the_raster_secondary_colour() {
    let mut ctx = context();
    ctx.set_enabled(Capability::ColorSum, true).unwrap();
    ctx.color(Vec4::new(0.25, 0.0, 0.5, 1.0));
    ctx.secondary_color(Vec4::new(0.5, 0.25, 0.0, 1.0));
    ctx.window_pos(Vec3::new(1.0, 1.0, 0.0)).unwrap();
    bitmap(&mut ctx, 2, 2);
    let p = pixel(&mut ctx, 1, 1);
    assert!(near(p[0], 0.75) && near(p[1], 0.25) && near(p[2], 0.5), "{p:?}");
}

#[test]
fn map_color_addresses_are_rounded() {
    let mut ctx = context();
    // R_TO_R of 16 entries: entry i holds i / 15 reversed; a red of 123/255 · 15 = 7.24 takes entry 7, 0.3 · 15 =
    // 4.5 takes entry 4 (round half to even), 0.7 · 15 = 10.5 entry 10 (Mesa truncates all three: 7, 4, 10;
    // 209/255 · 15 = 12.29 → 12; 230/255 · 15 = 13.53 → 14 where Mesa takes 13).
    let map: Vec<f32> = (0..16).map(|i| (15 - i) as f32 / 15.0).collect();
    ctx.pixel_map(GL_PIXEL_MAP_R_TO_R, &map).unwrap();
    ctx.pixel_transfer(GL_MAP_COLOR, 1.0).unwrap();
    ctx.window_pos(Vec3::new(0.0, 0.0, 0.0)).unwrap();
    draw(&mut ctx, 3, 1, GL_RGBA, GL_UNSIGNED_BYTE, vec![123, 0, 0, 255, 209, 0, 0, 255, 230, 0, 0, 255]);
    for (x, red) in [(0, 123.0f64), (1, 209.0), (2, 230.0)] {
        let entry = (red / 255.0 * 15.0).round_ties_even() as usize;
        let want = ((15 - entry) as f64 / 15.0 * 255.0).round() as u8;
        assert_eq!(pixel(&mut ctx, x, 0)[0], want, "red {red}");
    }
}

#[test]
fn index_shift_offset_and_maps_apply_to_drawn_indices() {
    let mut ctx = context();
    // Colour indices: I_TO_R of 16 entries i / 15; index 3 shifted left by 1 and offset by 2 is 8.
    let map: Vec<f32> = (0..16).map(|i| i as f32 / 15.0).collect();
    ctx.pixel_map(GL_PIXEL_MAP_I_TO_R, &map).unwrap();
    ctx.pixel_map(GL_PIXEL_MAP_I_TO_A, &[1.0]).unwrap();
    ctx.pixel_transfer(GL_INDEX_SHIFT, 1.0).unwrap();
    ctx.pixel_transfer(GL_INDEX_OFFSET, 2.0).unwrap();
    ctx.window_pos(Vec3::new(0.0, 0.0, 0.0)).unwrap();
    draw(&mut ctx, 2, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, vec![3, 9]);
    assert_eq!(pixel(&mut ctx, 0, 0), [(8.0f64 / 15.0 * 255.0).round() as u8, 0, 0, 255]);
    // 9 · 2 + 2 = 20, masked by the map's size: 20 & 15 = 4.
    assert_eq!(pixel(&mut ctx, 1, 0), [68, 0, 0, 255]);
    // Stencil indices: shift −1, offset 1, then S_TO_S of 8 entries 100 + i.
    ctx.pixel_transfer(GL_INDEX_SHIFT, -1.0).unwrap();
    ctx.pixel_transfer(GL_INDEX_OFFSET, 1.0).unwrap();
    let s_map: Vec<f32> = (0..8).map(|i| 100.0 + i as f32).collect();
    ctx.pixel_map(GL_PIXEL_MAP_S_TO_S, &s_map).unwrap();
    ctx.pixel_transfer(GL_MAP_STENCIL, 1.0).unwrap();
    ctx.window_pos(Vec3::new(4.0, 2.0, 0.0)).unwrap();
    draw(&mut ctx, 3, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, vec![6, 13, 200]);
    ctx.flush_raster();
    let st = &ctx.framebuffer().stencil;
    // 6 >> 1 + 1 = 4 → 104; 13 >> 1 + 1 = 7 → 107; 200 >> 1 + 1 = 101, & 7 = 5 → 105.
    assert_eq!(&st[2 * W + 4..2 * W + 7], &[104, 107, 105]);
}

#[test]
fn depth_scale_and_bias_apply_to_drawn_depths() {
    let mut ctx = context();
    ctx.pixel_transfer(GL_DEPTH_SCALE, 0.5).unwrap();
    ctx.pixel_transfer(GL_DEPTH_BIAS, 0.25).unwrap();
    ctx.set_enabled(Capability::DepthTest, true).unwrap();
    ctx.depth_func(softgl::CompareFunc::Always).unwrap();
    ctx.window_pos(Vec3::new(0.0, 0.0, 0.0)).unwrap();
    let depths: Vec<u8> = [0.0f32, 0.5, 1.0, 2.0].iter().flat_map(|d| d.to_ne_bytes()).collect();
    draw(&mut ctx, 4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
    ctx.flush_raster();
    let z = &ctx.framebuffer().depth;
    let max = 0xFF_FFFF as f64;
    for (k, want) in [0.25f64, 0.5, 0.75, 1.0].iter().enumerate() {
        assert!((z[k] as f64 / max - want).abs() < 1.0 / max, "depth {k}: {}", z[k]);
    }
}

#[test]
fn swapped_16_bit_images_are_drawn_swapped() {
    let mut ctx = context();
    ctx.window_pos(Vec3::new(0.0, 0.0, 0.0)).unwrap();
    // One RGBA pixel of 16-bit components in the opposite byte order: 0x8000 (0.50001), 0xFFFF, 0x0000, 0xFFFF,
    // read under GL_UNPACK_SWAP_BYTES as the C entry point reads client memory.
    let swapped: Vec<u8> =
        [0x8000u16, 0xFFFF, 0x0000, 0xFFFF].iter().flat_map(|c| c.swap_bytes().to_ne_bytes()).collect();
    let store = softgl::state::PixelStore { swap_bytes: true, ..Default::default() };
    let tight = softgl::pixels::read_client_image(&store, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT, |n| swapped.get(..n));
    let args = DrawPixelsArgs { size: [1, 1], format: GL_RGBA, ty: GL_UNSIGNED_SHORT, pixels: tight };
    ctx.draw_pixels(&args).unwrap();
    assert_eq!(pixel(&mut ctx, 0, 0), [128, 255, 0, 255]);
}
