//! Texture units on `Context` (GL 1.5 §2.7, §3.8.17): glActiveTexture. The units' raw state is
//! `state::texture::TextureAttrib`; their enables are capabilities (`state/mod.rs`).

use super::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::framebuffer::ColorStorage;
use crate::state::Dirty;
use crate::state::texture::MAX_COMBINED_TEXTURE_UNITS;

impl<C: ColorStorage> Context<C> {
    /// glActiveTexture: selects unit `texture` − GL_TEXTURE0 for the texture-unit commands and queries.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError, enums::*};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.active_texture(GL_TEXTURE0 + 3).unwrap();
    /// assert_eq!(ctx.get(GL_ACTIVE_TEXTURE).unwrap().integers().next(), Some((GL_TEXTURE0 + 3) as i32));
    /// assert_eq!(ctx.active_texture(GL_TEXTURE0 + 192), Err(GlError::InvalidEnum));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM past GL_TEXTURE191; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn active_texture(&mut self, texture: u32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let unit = texture.wrapping_sub(GL_TEXTURE0) as usize;
            if unit >= MAX_COMBINED_TEXTURE_UNITS {
                return Err(GlError::InvalidEnum);
            }
            c.state.texture.active = unit;
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::state::texture::{Target, TexFormat, TexImage, Texels};
    use crate::{Capability, ClearMask, Context, ContextConfig, Primitive};
    use glam::{DVec4, Vec4};
    use std::sync::Arc;

    /// A 2×2 texture on the default 2D object, drawn over the whole viewport: each quadrant takes its texel.
    #[test]
    fn a_textured_quad_takes_its_texels() {
        let mut c = Context::with_size(ContextConfig::default(), 8, 8);
        {
            let mut names = c.textures.lock().unwrap();
            let o = names.get_mut(Target::Tex2D, 0).unwrap();
            o.params.min_filter = crate::enums::GL_NEAREST;
            o.params.mag_filter = crate::enums::GL_NEAREST;
            let texels = vec![[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [255, 255, 255, 255]];
            o.images[0][0] = Some(Arc::new(TexImage {
                width: 2,
                height: 2,
                depth: 1,
                border: 0,
                internal_format: crate::enums::GL_RGBA,
                format: TexFormat::Rgba8,
                texels: Texels::Unorm8(texels),
                depth32: Vec::new(),
                compressed: None,
            }));
        }
        c.clear(ClearMask::COLOR).unwrap();
        c.set_enabled(Capability::Texture2D, true).unwrap();
        c.begin(Primitive::Quads).unwrap();
        for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            c.tex_coord(0, Vec4::new((x as f32 + 1.0) / 2.0, (y as f32 + 1.0) / 2.0, 0.0, 1.0));
            c.vertex(DVec4::new(x, y, 0.0, 1.0));
        }
        c.end().unwrap();
        let fb = c.framebuffer();
        // Row 0 is the bottom row: t = 0 there.
        assert_eq!(fb.color[0], [255, 0, 0, 255]);
        assert_eq!(fb.color[7], [0, 255, 0, 255]);
        assert_eq!(fb.color[7 * 8], [0, 0, 255, 255]);
        assert_eq!(fb.color[63], [255, 255, 255, 255]);
    }
}
