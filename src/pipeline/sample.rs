//! STUB (replaced by the sampler engineer's module at merge): nearest sampling of level 0 with GL_REPEAT.

use crate::plan::texture::Sampler;
use crate::state::texture::Texels;

/// Samples one 2×2 quad of fragments.
pub fn sample_quad(s: &Sampler, coords: &[[f32; 4]; 4], out: &mut [[f32; 4]; 4]) {
    let im = &s.image;
    for (c, o) in coords.iter().zip(out.iter_mut()) {
        let (u, v) = (c[0] / c[3], c[1] / c[3]);
        let x = ((u - u.floor()) * im.width as f32) as usize % im.width.max(1) as usize;
        let y = ((v - v.floor()) * im.height as f32) as usize % im.height.max(1) as usize;
        let i = y * im.width as usize + x;
        *o = match &im.texels {
            Texels::Unorm8(t) => t.get(i).map_or([0.0; 4], |p| p.map(|b| b as f32 / 255.0)),
            Texels::Float(t) => t.get(i).copied().unwrap_or([0.0; 4]),
        };
    }
}
