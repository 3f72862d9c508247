//! The texturing part of the plan (GL 1.5 §2.11.4, §3.8): for each fixed-function unit that textures (a target
//! enabled, §3.8.15, and its texture complete, §3.8.10), what the fragment stage samples and how it combines the
//! sample (`TextureSampling`: the samplers and environments, §3.8.13) and what the vertex stage does to its
//! coordinates (`TexturePlan`: generation, the texture matrix, the slots). Units that are off, or whose texture is
//! incomplete, are left out: the spec has them pass the colour through, and their coordinates are not carried.
//!
//! The two parts change for different commands: the sampling only when texture state or a texture object does
//! (`Dirty::TEXTURE`), the coordinates also on every matrix command and when the slots before them move. So a
//! matrix command neither rebuilds the samplers nor starts a new run of primitives in the bins. The sampling part
//! is shared by `Arc` with the fragment state of the primitives drawn with it (`FragState::texture`), so a
//! texture changed after a draw does not change the primitives already binned: they hold the images they sample.

use super::texenv::{Arg, EnvStage, Func, Operand, Source};
use super::texgen::TexGenPlan;
use super::texture::{Filter, Sampler, Wrap};
use crate::enums::*;
use crate::state::State;
use crate::state::texture::{MAX_TEXTURE_UNITS, TARGETS, TexImage, Texels, TextureNames};
use glam::Mat4;
use std::sync::Arc;

/// One texturing unit's sampling.
#[derive(Clone, Debug)]
pub struct UnitSampler {
    /// The unit's index (its coordinates are `CurrentAttrib::tex_coords[unit]` and its environment's
    /// GL_TEXTUREn sources name it).
    pub unit: usize,
    /// The texture it samples.
    pub sampler: Sampler,
}

/// The fragment part: the units that texture, in unit order, with their samplers and environments.
#[derive(Clone, Debug)]
pub struct TextureSampling {
    /// The units.
    pub units: Vec<UnitSampler>,
    /// The environment stages of `units`, in order (for `texenv::apply`; each unit's for its texture's base
    /// format).
    pub stages: Vec<EnvStage>,
    /// The form the specialised textured kernels sample, when the units have it (`FastTexture::new`).
    pub fast: Option<FastTexture>,
}

/// One texturing unit's coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitCoords {
    /// The unit's index.
    pub unit: usize,
    /// Its coordinate generation, when a coordinate is generated.
    pub texgen: Option<TexGenPlan>,
    /// Its texture matrix, when not the identity.
    pub matrix: Option<Mat4>,
}

/// The vertex part: what the vertex stage does to the texturing units' coordinates (those of
/// `TextureSampling::units`, in the same order), and where they go in a vertex's slots.
#[derive(Clone, Debug, PartialEq)]
pub struct TexturePlan {
    /// The slot of the first unit's coordinates; unit k of `units` is at `base + k`.
    pub base: usize,
    /// The units.
    pub units: Vec<UnitCoords>,
}

impl TexturePlan {
    /// The coordinates' plan for the units of `sampling` under `state`'s texture generation and matrices, from
    /// slot `base` on.
    pub fn build(state: &State, sampling: &TextureSampling, base: usize) -> TexturePlan {
        let units = sampling
            .units
            .iter()
            .map(|u| {
                let m = *state.matrices.texture[u.unit].top();
                UnitCoords {
                    unit: u.unit,
                    texgen: Some(TexGenPlan::new(&state.texture.units[u.unit].texgen)).filter(|g| g.active()),
                    matrix: (m != Mat4::IDENTITY).then_some(m),
                }
            })
            .collect();
        TexturePlan { base, units }
    }
}

/// What a single unit's REPLACE or MODULATE environment makes of one channel (RGB or alpha), for the
/// specialised kernels: the legacy modes on every base format come to one of these (`EnvStage::new`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ChannelOp {
    /// The texel's channel (REPLACE).
    Texture,
    /// The fragment's clamped primary colour (REPLACE of GL_PREVIOUS: an ALPHA texture's RGB, an RGB
    /// texture's alpha).
    Previous,
    /// texel · clamped primary (MODULATE, one rounding).
    Modulate,
}

/// The one texturing unit of a plan as the specialised textured kernels sample it (GL 1.5 §3.8.8): a 2D texture
/// of 8-bit texels on llvmpipe's 8-bit path (`Sampler::aos`: REPEAT or CLAMP_TO_EDGE, no comparison), with one
/// image filter for minification and magnification; without mipmapping no LOD is computed and each fragment
/// samples on its own (`pipeline::sample::fast_nearest`, `fast_linear`: the same operations as `sample_quad`
/// for such a sampler), with mipmapping each fragment takes its quad's LOD (`fast_mipmapped`); its environment
/// REPLACE or MODULATE on each channel. Kept only when every part holds; any other texturing takes the general
/// kernel.
#[derive(Clone, Debug)]
pub struct FastTexture {
    /// The image filter (both of them).
    pub filter: Filter,
    /// Whether the minification filter mipmaps (the sampler's LOD chooses the levels).
    pub mipmapped: bool,
    /// The environment's RGB channels.
    pub rgb: ChannelOp,
    /// The environment's alpha channel.
    pub alpha: ChannelOp,
    /// Width and height of the base level.
    pub size: [i32; 2],
    /// The same as floats.
    pub size_f: [f32; 2],
    /// Whether the resource's width and height are powers of two (REPEAT's arithmetic).
    pub pot: [bool; 2],
    /// s's and t's wrap modes (REPEAT or CLAMP_TO_EDGE).
    pub wrap: [Wrap; 2],
    /// The base level's image, whose texels are `Texels::Unorm8`.
    pub image: Arc<TexImage>,
    /// Every level's image (the sampler's levels, the base first: level l is the base's size shifted right by l,
    /// at least 1), each `Texels::Unorm8` and whole; the mipmapped kernel reads them.
    pub levels: Vec<Arc<TexImage>>,
}

impl FastTexture {
    /// The fast form of the units, when there is one unit and it qualifies (see the type), with its environment
    /// stage `env`.
    pub fn new(units: &[UnitSampler], env: &EnvStage) -> Option<FastTexture> {
        let [u] = units else { return None };
        let s = &u.sampler;
        if s.dims != 2 || s.cube || !s.aos || s.min_filter != s.mag_filter || s.compare.is_some() || s.depth {
            return None;
        }
        let level = s.levels.first()?;
        let image = level.faces.first()?.clone();
        let whole = match &image.texels {
            Texels::Unorm8(t) => t.len() >= (level.size[0] as usize) * (level.size[1] as usize),
            Texels::Float(_) => false,
        };
        if !whole || !s.wrap[0].is_simple() || !s.wrap[1].is_simple() {
            return None;
        }
        // The kernels compute indices and the 8-bit path's scale (size · 256) in 32-bit lanes.
        let [w, h] = [level.size[0], level.size[1]];
        if w >= 1 << 23 || h >= 1 << 23 || (w as u64) * (h as u64) >= 1 << 31 {
            return None;
        }
        let mut levels = Vec::with_capacity(s.levels.len());
        for l in &s.levels {
            let img = l.faces.first()?;
            let n = (l.size[0] as usize) * (l.size[1] as usize);
            let shift = levels.len();
            let shifted = |a: usize| (level.size[a] >> shift).max(1) == l.size[a];
            match &img.texels {
                Texels::Unorm8(t) if t.len() >= n && shifted(0) && shifted(1) => levels.push(img.clone()),
                _ => return None,
            }
        }
        if env.scale != [1.0, 1.0] {
            return None;
        }
        Some(FastTexture {
            filter: s.min_filter,
            mipmapped: s.needs_lod(),
            rgb: channel_op(env.rgb, u.unit, false)?,
            alpha: channel_op(env.alpha, u.unit, true)?,
            size: [level.size[0], level.size[1]],
            size_f: [level.size_f[0], level.size_f[1]],
            pot: [s.pot[0], s.pot[1]],
            wrap: [s.wrap[0], s.wrap[1]],
            image,
            levels,
        })
    }

    /// The base level's texels (empty if they are not 8-bit, which `new` rules out).
    #[inline(always)]
    pub fn texels(&self) -> &[[u8; 4]] {
        match &self.image.texels {
            Texels::Unorm8(t) => t,
            Texels::Float(_) => &[],
        }
    }
}

/// The channel op of one term of a single unit's environment (`alpha`: the alpha term, whose arguments take
/// their source's alpha with SRC_COLOR or SRC_ALPHA alike); None for anything but REPLACE of the texture or of
/// the previous (= primary) colour and MODULATE of the two.
fn channel_op((f, args): (Func, [Arg; 4]), unit: usize, alpha: bool) -> Option<ChannelOp> {
    let taken = |a: &Arg| a.operand == Operand::Color || (alpha && a.operand == Operand::Alpha);
    let texture = |a: &Arg| taken(a) && a.source == Source::Texture(unit);
    let previous = |a: &Arg| taken(a) && matches!(a.source, Source::Previous | Source::Primary);
    match f {
        Func::Replace if texture(&args[0]) => Some(ChannelOp::Texture),
        Func::Replace if previous(&args[0]) => Some(ChannelOp::Previous),
        Func::Modulate if (texture(&args[0]) && previous(&args[1])) || (previous(&args[0]) && texture(&args[1])) => {
            Some(ChannelOp::Modulate)
        }
        _ => None,
    }
}

/// A shared sampling part, compared by identity (two fragment states with the same plan are one run).
#[derive(Clone, Debug)]
pub struct TextureRef(pub Arc<TextureSampling>);

impl PartialEq for TextureRef {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

impl std::ops::Deref for TextureRef {
    type Target = TextureSampling;
    fn deref(&self) -> &TextureSampling {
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

impl TextureSampling {
    /// The sampling of `state`'s units from `names`' objects; None when no unit textures.
    pub fn build(state: &State, names: &TextureNames) -> Option<TextureSampling> {
        let mut units = Vec::new();
        let mut stages = Vec::new();
        for (unit, u) in state.texture.units[..MAX_TEXTURE_UNITS].iter().enumerate() {
            // The enabled target of highest priority whose texture is complete (§3.8.15; an incomplete one is
            // passed over for the next, as Mesa's texture state validation does).
            let complete = TARGETS.iter().rev().filter(|t| u.enabled[t.index()]).find_map(|&t| {
                let obj = names.get(t, u.bound[t.index()])?;
                Some((t, obj, Sampler::new(obj, u.lod_bias)?))
            });
            let Some((_, obj, sampler)) = complete else { continue };
            let internal = obj.images[0][obj.params.base_level.clamp(0, 14) as usize]
                .as_ref()
                .map_or(GL_RGBA, |im| im.internal_format);
            // A depth texture's base format is the one GL_DEPTH_TEXTURE_MODE gives its value (GL 1.4 §3.8.14).
            let format = match base_format(internal) {
                GL_DEPTH_COMPONENT => obj.params.depth_mode,
                b => b,
            };
            stages.push(EnvStage::new(unit, &u.env, format));
            units.push(UnitSampler { unit, sampler });
        }
        if units.is_empty() {
            return None;
        }
        let fast = FastTexture::new(&units, &stages[0]);
        Some(TextureSampling { units, stages, fast })
    }
}
