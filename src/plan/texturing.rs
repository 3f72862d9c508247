//! The texturing part of the plan (GL 1.5 §2.11.4, §3.8): for each fixed-function unit that textures (a target
//! enabled, §3.8.15, and its texture complete, §3.8.10), what the vertex stage does to its coordinates
//! (generation, the texture matrix) and what the fragment stage samples and how it combines the sample (the
//! environment, §3.8.13). Units that are off, or whose texture is incomplete, are left out: the spec has them
//! pass the colour through, and their coordinates are not carried.
//!
//! The plan is shared by `Arc` between the vertex stage (`Plan::texture`) and the fragment state of the
//! primitives drawn with it (`FragState::texture`), so a texture changed after a draw does not change the
//! primitives already binned: they hold the images they sample.

use super::texture::Sampler;
use crate::enums::*;
use crate::pipeline::texenv::EnvStage;
use crate::pipeline::texgen::TexGenPlan;
use crate::state::State;
use crate::state::texture::{MAX_TEXTURE_UNITS, TARGETS, TextureNames};
use glam::Mat4;
use std::sync::Arc;

/// One texturing unit's plan.
#[derive(Clone, Debug)]
pub struct UnitPlan {
    /// The unit's index (its coordinates are `CurrentAttrib::tex_coords[unit]` and its environment's
    /// GL_TEXTUREn sources name it).
    pub unit: usize,
    /// The texture it samples.
    pub sampler: Sampler,
    /// Its environment, for the texture's base format.
    pub env: EnvStage,
    /// Its coordinate generation, when a coordinate is generated.
    pub texgen: Option<TexGenPlan>,
    /// Its texture matrix, when not the identity.
    pub matrix: Option<Mat4>,
    /// Whether the sampler reads the r coordinate (3D and cube maps, depth comparisons); s, t and q always.
    pub uses_r: bool,
}

/// The units that texture, in unit order, and where their coordinates are in a vertex's slots.
#[derive(Clone, Debug)]
pub struct TexturePlan {
    /// The slot of the first unit's coordinates; unit k of `units` is at `base + k`.
    pub base: usize,
    /// The units.
    pub units: Vec<UnitPlan>,
    /// The environment stages of `units`, in order (for `texenv::apply`).
    pub stages: Vec<EnvStage>,
}

/// A shared texturing plan, compared by identity (two fragment states with the same plan are one run).
#[derive(Clone, Debug)]
pub struct TextureRef(pub Arc<TexturePlan>);

impl PartialEq for TextureRef {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

impl std::ops::Deref for TextureRef {
    type Target = TexturePlan;
    fn deref(&self) -> &TexturePlan {
        &self.0
    }
}

/// The base internal format (GL 1.5 table 3.15) of a specified internal format: GL_ALPHA, GL_LUMINANCE,
/// GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA or GL_DEPTH_COMPONENT (GL_RGBA for anything unknown).
pub fn base_format(internal: u32) -> u32 {
    match internal {
        GL_ALPHA | GL_ALPHA4 | GL_ALPHA8 | GL_ALPHA12 | GL_ALPHA16 => GL_ALPHA,
        1 | GL_LUMINANCE | GL_LUMINANCE4 | GL_LUMINANCE8 | GL_LUMINANCE12 | GL_LUMINANCE16 => GL_LUMINANCE,
        2
        | GL_LUMINANCE_ALPHA
        | GL_LUMINANCE4_ALPHA4
        | GL_LUMINANCE6_ALPHA2
        | GL_LUMINANCE8_ALPHA8
        | GL_LUMINANCE12_ALPHA4
        | GL_LUMINANCE12_ALPHA12
        | GL_LUMINANCE16_ALPHA16 => GL_LUMINANCE_ALPHA,
        GL_INTENSITY | GL_INTENSITY4 | GL_INTENSITY8 | GL_INTENSITY12 | GL_INTENSITY16 => GL_INTENSITY,
        3 | GL_RGB | GL_R3_G3_B2 | GL_RGB4 | GL_RGB5 | GL_RGB8 | GL_RGB10 | GL_RGB12 | GL_RGB16 => GL_RGB,
        GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT16 | GL_DEPTH_COMPONENT24 | GL_DEPTH_COMPONENT32 => GL_DEPTH_COMPONENT,
        _ => GL_RGBA,
    }
}

impl TexturePlan {
    /// The plan for `state`'s units sampling `names`' objects, with unit coordinates from slot `base` on; None
    /// when no unit textures.
    pub fn build(state: &State, names: &TextureNames, base: usize) -> Option<TexturePlan> {
        let mut units = Vec::new();
        for (unit, u) in state.texture.units[..MAX_TEXTURE_UNITS].iter().enumerate() {
            // The enabled target of highest priority whose texture is complete (§3.8.15; an incomplete one is
            // passed over for the next, as Mesa's texture state validation does).
            let complete = TARGETS.iter().rev().filter(|t| u.enabled[t.index()]).find_map(|&t| {
                let obj = names.get(t, u.bound[t.index()])?;
                Some((t, obj, Sampler::new(obj, u.lod_bias)?))
            });
            let Some((target, obj, sampler)) = complete else { continue };
            let internal = obj.images[0][obj.params.base_level.clamp(0, 14) as usize]
                .as_ref()
                .map_or(GL_RGBA, |im| im.internal_format);
            let m = *state.matrices.texture[unit].top();
            units.push(UnitPlan {
                unit,
                sampler,
                // A depth texture's base format is the one GL_DEPTH_TEXTURE_MODE gives its value (GL 1.4 §3.8.14).
                env: EnvStage::new(
                    unit,
                    &u.env,
                    match base_format(internal) {
                        GL_DEPTH_COMPONENT => obj.params.depth_mode,
                        b => b,
                    },
                ),
                texgen: Some(TexGenPlan::new(&u.texgen)).filter(|g| g.active()),
                matrix: (m != Mat4::IDENTITY).then_some(m),
                uses_r: target.index() >= 2 || obj.params.compare_mode != GL_NONE,
            });
        }
        if units.is_empty() {
            return None;
        }
        let stages = units.iter().map(|u| u.env).collect();
        Some(TexturePlan { base, units, stages })
    }
}
