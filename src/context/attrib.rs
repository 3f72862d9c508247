//! glPushAttrib, glPopAttrib, glPushClientAttrib, glPopClientAttrib (GL 1.5 §6.1.14) on `Context`: the Begin/End
//! check and the sticky error around `State`'s stacks (`state/attrib.rs`, which says what each bit saves).

use super::Context;
use crate::command::dirty;
use crate::error::GlError;
use crate::framebuffer::ColorStorage;
use crate::plan::Dirty;

impl<C: ColorStorage> Context<C> {
    /// glPushAttrib: saves the attribute groups `mask` names (any union of the GL_*_BIT values, or
    /// GL_ALL_ATTRIB_BITS). Bits of groups softgl does not keep yet are accepted and save nothing.
    ///
    /// ```
    /// # use softgl::enums::{GL_ATTRIB_STACK_DEPTH, GL_DEPTH_BUFFER_BIT};
    /// # use softgl::{CompareFunc, Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.push_attrib(GL_DEPTH_BUFFER_BIT).unwrap();
    /// ctx.depth_func(CompareFunc::Always).unwrap();
    /// assert_eq!(ctx.get(GL_ATTRIB_STACK_DEPTH).unwrap().integers().next(), Some(1));
    /// ctx.pop_attrib().unwrap();
    /// assert_eq!(ctx.state().depth.func, CompareFunc::Less);
    /// ```
    ///
    /// # Errors
    /// GL_STACK_OVERFLOW with GL_MAX_ATTRIB_STACK_DEPTH (16) entries on the stack; GL_INVALID_OPERATION between
    /// glBegin and glEnd. Nothing changes on error.
    pub fn push_attrib(&mut self, mask: u32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            c.state.push_attrib(mask)?;
            // GL_TEXTURE_BIT also saves the parameters of every unit's bound objects (Mesa's attrib.c).
            if mask & crate::enums::GL_TEXTURE_BIT != 0 {
                let saved = c.bound_texture_params();
                if let Some(top) = c.state.attrib_stack.last_mut() {
                    top.texture_objects = Some(saved);
                }
            }
            Ok(())
        })
    }

    /// The parameters of the objects bound to each fixed-function unit's targets: (name, target, parameters).
    fn bound_texture_params(&self) -> Vec<(u32, crate::state::texture::Target, crate::state::texture::TexParams)> {
        use crate::state::texture::{MAX_TEXTURE_UNITS, TARGETS};
        let names = self.textures.lock().unwrap_or_else(|e| e.into_inner());
        let mut out = Vec::new();
        for u in &self.state.texture.units[..MAX_TEXTURE_UNITS] {
            for t in TARGETS {
                let name = u.bound[t.index()];
                if let Some(o) = names.get(t, name)
                    && !out.iter().any(|&(n, tt, _)| n == name && tt == t)
                {
                    out.push((name, t, o.params));
                }
            }
        }
        out
    }

    /// glPopAttrib: restores the groups saved by the matching glPushAttrib, and only those.
    ///
    /// ```
    /// # use softgl::enums::GL_ENABLE_BIT;
    /// # use softgl::{Capability, Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.pop_attrib(), Err(GlError::StackUnderflow));
    /// ctx.push_attrib(GL_ENABLE_BIT).unwrap();
    /// ctx.set_enabled(Capability::Lighting, true).unwrap();
    /// ctx.pop_attrib().unwrap();
    /// assert_eq!(ctx.is_enabled(Capability::Lighting), Ok(false));
    /// ```
    ///
    /// # Errors
    /// GL_STACK_UNDERFLOW with an empty stack; GL_INVALID_OPERATION between glBegin and glEnd. Nothing changes on
    /// error.
    pub fn pop_attrib(&mut self) -> Result<(), GlError> {
        self.command(dirty::POP_ATTRIB, |c| {
            let mask = c.state.attrib_stack.last().map_or(0, |top| top.mask);
            let objects = c.state.attrib_stack.last_mut().and_then(|top| top.texture_objects.take());
            let before = c.state.texture;
            c.state.pop_attrib()?;
            if mask & crate::enums::GL_TEXTURE_BIT != 0 {
                c.texture_group_popped(&before, objects.unwrap_or_default());
            }
            Ok(())
        })
    }

    /// What glPopAttrib does to the texture group beyond restoring it, as Mesa 22's attrib.c: when no texture
    /// command changed anything since the push (Mesa's `PopAttribState`), nothing; otherwise the objects still
    /// there take their saved parameters back and the fixed-function units at or above the count of units used
    /// at the push (`TextureAttrib::units_used`, below which alone the push saved the LOD biases) get a bias of 0
    /// (the attribute node's never-written value). The units past the fixed-function ones keep their bias, and the
    /// counts are the current ones (GL_COORD_REPLACE is the point group's: `PointAttrib::coord_replace`).
    fn texture_group_popped(
        &mut self,
        before: &crate::state::texture::TextureAttrib,
        objects: Vec<(u32, crate::state::texture::Target, crate::state::texture::TexParams)>,
    ) {
        use crate::state::texture::MAX_TEXTURE_UNITS;
        let tex = &mut self.state.texture;
        let saved_units = tex.units_used;
        let changed = before.changes != tex.changes || {
            // Commands outside the texture files (glEnable, glActiveTexture) change the group without counting.
            let mut b = *before;
            (b.units_used, b.changes) = (tex.units_used, tex.changes);
            b != *tex
        };
        tex.units_used = before.units_used;
        tex.changes = before.changes.wrapping_add(changed as u64);
        if !changed {
            return;
        }
        for (i, u) in tex.units.iter_mut().enumerate() {
            if i >= MAX_TEXTURE_UNITS {
                u.lod_bias = before.units[i].lod_bias;
            } else if i >= saved_units {
                u.lod_bias = 0.0;
            }
        }
        // The objects still there take their saved parameters back.
        let mut names = self.textures.lock().unwrap_or_else(|e| e.into_inner());
        for (name, target, params) in objects {
            if let Some(o) = names.get_mut(target, name) {
                o.params = params;
            }
        }
    }

    /// glPushClientAttrib: saves the client groups `mask` names (GL_CLIENT_PIXEL_STORE_BIT,
    /// GL_CLIENT_VERTEX_ARRAY_BIT, which saves nothing until softgl has vertex arrays, or
    /// GL_CLIENT_ALL_ATTRIB_BITS).
    ///
    /// ```
    /// # use softgl::enums::{GL_CLIENT_PIXEL_STORE_BIT, GL_PACK_ALIGNMENT};
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.push_client_attrib(GL_CLIENT_PIXEL_STORE_BIT).unwrap();
    /// ctx.pixel_store(GL_PACK_ALIGNMENT, 1).unwrap();
    /// ctx.pop_client_attrib().unwrap();
    /// assert_eq!(ctx.get(GL_PACK_ALIGNMENT).unwrap().integers().next(), Some(4));
    /// ```
    ///
    /// # Errors
    /// GL_STACK_OVERFLOW with GL_MAX_CLIENT_ATTRIB_STACK_DEPTH (16) entries on the stack; GL_INVALID_OPERATION
    /// between glBegin and glEnd. Nothing changes on error.
    pub fn push_client_attrib(&mut self, mask: u32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| c.state.push_client_attrib(mask))
    }

    /// glPopClientAttrib: restores the client groups saved by the matching glPushClientAttrib.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError, Primitive};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.pop_client_attrib(), Err(GlError::StackUnderflow));
    /// ctx.begin(Primitive::Points).unwrap();
    /// assert_eq!(ctx.pop_client_attrib(), Err(GlError::InvalidOperation));
    /// ```
    ///
    /// # Errors
    /// GL_STACK_UNDERFLOW with an empty stack; GL_INVALID_OPERATION between glBegin and glEnd. Nothing changes on
    /// error.
    pub fn pop_client_attrib(&mut self) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| c.state.pop_client_attrib())
    }
}

#[cfg(test)]
mod tests {
    use crate::context::texture::TexParamValue;
    use crate::enums::*;
    use crate::{Context, ContextConfig};

    /// GL_TEXTURE_BIT brings back the bound object's parameters (Mesa's attrib.c), and other masks leave them.
    #[test]
    fn texture_bit_restores_the_bound_objects_parameters() {
        let mut c = Context::with_size(ContextConfig::default(), 4, 4);
        let filter = |c: &mut Context| {
            c.get_tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER).unwrap().integers().next().unwrap() as u32
        };
        let set = |c: &mut Context, f: u32| {
            c.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, TexParamValue::Int([f as i32, 0, 0, 0]), false)
                .unwrap()
        };
        c.push_attrib(GL_TEXTURE_BIT).unwrap();
        set(&mut c, GL_NEAREST);
        c.pop_attrib().unwrap();
        assert_eq!(filter(&mut c), GL_NEAREST_MIPMAP_LINEAR);
        c.push_attrib(GL_DEPTH_BUFFER_BIT).unwrap();
        set(&mut c, GL_LINEAR);
        c.pop_attrib().unwrap();
        assert_eq!(filter(&mut c), GL_LINEAR);
    }

    /// Mesa 22 saves the units' LOD biases only below the highest unit a binding changed on; a pop after a
    /// change sets the others' to 0, a pop after no change keeps them, and GL_COORD_REPLACE is not the group's.
    #[test]
    fn texture_bit_resets_the_biases_of_units_never_bound() {
        let mut c = Context::with_size(ContextConfig::default(), 4, 4);
        let bias = |c: &mut Context| {
            c.get_tex_env(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS).unwrap().floats().next().unwrap()
        };
        let env = |c: &mut Context, p: u32, v: u32| c.tex_env(GL_TEXTURE_ENV, p, [v as f32, 0.0, 0.0, 0.0]).unwrap();
        c.tex_env(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, [1.5, 0.0, 0.0, 0.0]).unwrap();
        c.push_attrib(GL_TEXTURE_BIT).unwrap();
        c.pop_attrib().unwrap();
        assert_eq!(bias(&mut c), 1.5, "nothing changed: nothing restored");
        c.push_attrib(GL_TEXTURE_BIT).unwrap();
        env(&mut c, GL_TEXTURE_ENV_MODE, GL_DECAL);
        env(&mut c, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        c.tex_env(crate::context::texenv::GL_POINT_SPRITE, crate::context::texenv::GL_COORD_REPLACE, [1.0; 4]).unwrap();
        c.pop_attrib().unwrap();
        assert_eq!(bias(&mut c), 0.0, "changed (and changed back): the unsaved bias is 0");
        assert!(c.state().point.coord_replace[0]);
        c.bind_texture(GL_TEXTURE_2D, 3).unwrap();
        c.tex_env(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, [1.5, 0.0, 0.0, 0.0]).unwrap();
        c.push_attrib(GL_TEXTURE_BIT).unwrap();
        c.tex_env(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, [-1.0, 0.0, 0.0, 0.0]).unwrap();
        c.pop_attrib().unwrap();
        assert_eq!(bias(&mut c), 1.5, "a unit with a binding has its bias saved");
    }
}
