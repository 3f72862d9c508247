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
    /// assert_eq!(ctx.get(GL_ACTIVE_TEXTURE).unwrap().integers().next(), Some((GL_TEXTURE0 + 3) as i64));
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
