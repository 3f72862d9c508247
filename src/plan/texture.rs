//! The derived state of one texture unit's sampling (GL 1.5 §3.8.8–§3.8.10): the images a complete texture
//! object samples, with its filters, wrap modes, border colour, LOD clamps and bias, and depth comparison, turned
//! into the form llvmpipe's sampler code (Mesa 22.3.6, gallivm `lp_bld_sample*.c`) works with, so that
//! `pipeline::sample` can reproduce it bit for bit.
//!
//! What Mesa's state tracker does between the GL object and llvmpipe's sampler (`st_convert_sampler`,
//! `st_finalize_texture`, `_mesa_test_texobj_completeness`), reproduced here:
//! * Completeness: the base level must exist; `GL_TEXTURE_MAX_LEVEL < GL_TEXTURE_BASE_LEVEL` is incomplete; with
//!   a mipmap minification filter every level from the base to `min(MAX_LEVEL, base + log2(max dimension))` must
//!   exist with the halved sizes, the base's internal format and border; cube maps need six square faces of one
//!   size and format at every level used. An incomplete object gives `None` (the unit acts as disabled).
//! * The sampled levels are base..=that last level (llvmpipe's view `first_level`/`last_level`); sizes come from
//!   the images (which equal `max(1, size0 >> level)` for a complete object).
//! * `lod_bias` = unit bias + object bias, clamped to [−16, 16] and rounded to 1/256 (`st_convert_sampler`);
//!   `min_lod` = max(MIN_LOD, 0); MIN_LOD > MAX_LOD swaps them. llvmpipe applies the minimum only when it is
//!   above 0 and the maximum only when it is below 14 (`lp_sampler_static_sampler_state`), and takes the level
//!   from `min_lod` when the two are equal.
//! * The border colour is first reduced to the base format (`st_translate_color`: L → (R, R, R, 1), A → (0, 0,
//!   0, A), I → (R, R, R, R), LA → (R, R, R, A), RGB → (R, G, B, 1)), then clamped to [0, 1] for the unorm formats
//!   (`lp_build_clamp_border_color`).
//! * Cube maps: llvmpipe forces CLAMP_TO_EDGE on s and t whatever the object says (no seamless filtering in a
//!   compatibility context).
//! * Depth textures (internal format DEPTH_COMPONENT*): GL_TEXTURE_COMPARE_MODE = COMPARE_R_TO_TEXTURE compares;
//!   GL_DEPTH_TEXTURE_MODE is the sampler view's swizzle of the result (or of the depth value without comparison).
//! * The 8-bit "AoS" path (`lp_bld_sample_aos.c`, fixed-point coordinates and weights) is used when the texels are
//!   unorm of at most 8 bits a channel (`util_format_fits_8unorm`: the 8-bit formats and the packed RGB565, RGBA4,
//!   RGB5_A1, RGB5, RGB4, R3_G3_B2, L4_A4, read as their widened bytes), there is no comparison and every wrap mode used is REPEAT or CLAMP_TO_EDGE; everything else takes
//!   the float "SoA" path (`lp_bld_sample_soa.c`).

use crate::enums::*;
use crate::state::texture::{Target, TexFormat, TexImage, TexObject, Texels};
use std::sync::Arc;

/// GL_MIRROR_CLAMP_EXT (EXT_texture_mirror_clamp, which llvmpipe exposes).
pub const GL_MIRROR_CLAMP_EXT: u32 = 0x8742;
/// GL_MIRROR_CLAMP_TO_EDGE_EXT.
pub const GL_MIRROR_CLAMP_TO_EDGE_EXT: u32 = 0x8743;
/// GL_MIRROR_CLAMP_TO_BORDER_EXT.
pub const GL_MIRROR_CLAMP_TO_BORDER_EXT: u32 = 0x8912;

/// An image filter (GL_NEAREST or GL_LINEAR part of a filter).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Filter {
    /// The texel nearest the coordinate.
    Nearest,
    /// The weighted average of the 2, 4 or 8 nearest texels.
    Linear,
}

/// The mipmap part of the minification filter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MipFilter {
    /// GL_NEAREST, GL_LINEAR: the base level only.
    None,
    /// *_MIPMAP_NEAREST: the level nearest the LOD.
    Nearest,
    /// *_MIPMAP_LINEAR: the two levels around the LOD, blended.
    Linear,
}

/// A wrap mode (GL 1.5 §3.8.7, EXT_texture_mirror_clamp), as gallium names them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wrap {
    /// GL_REPEAT.
    Repeat,
    /// GL_CLAMP: the coordinate clamped to [0, 1], linear filtering then blends with the border.
    Clamp,
    /// GL_CLAMP_TO_EDGE.
    ClampToEdge,
    /// GL_CLAMP_TO_BORDER.
    ClampToBorder,
    /// GL_MIRRORED_REPEAT.
    MirrorRepeat,
    /// GL_MIRROR_CLAMP_EXT.
    MirrorClamp,
    /// GL_MIRROR_CLAMP_TO_EDGE_EXT.
    MirrorClampToEdge,
    /// GL_MIRROR_CLAMP_TO_BORDER_EXT.
    MirrorClampToBorder,
}

impl Wrap {
    /// The mode a GL enum names (REPEAT for anything unknown, which glTexParameter would have refused).
    pub fn from_gl(e: u32) -> Wrap {
        match e {
            GL_CLAMP => Wrap::Clamp,
            GL_CLAMP_TO_EDGE => Wrap::ClampToEdge,
            GL_CLAMP_TO_BORDER => Wrap::ClampToBorder,
            GL_MIRRORED_REPEAT => Wrap::MirrorRepeat,
            GL_MIRROR_CLAMP_EXT => Wrap::MirrorClamp,
            GL_MIRROR_CLAMP_TO_EDGE_EXT => Wrap::MirrorClampToEdge,
            GL_MIRROR_CLAMP_TO_BORDER_EXT => Wrap::MirrorClampToBorder,
            _ => Wrap::Repeat,
        }
    }

    /// Whether the mode can reach the border colour with these filters (`lp_sampler_wrap_mode_uses_border_color`).
    pub fn uses_border(self, min: Filter, mag: Filter) -> bool {
        match self {
            Wrap::Repeat | Wrap::ClampToEdge | Wrap::MirrorRepeat | Wrap::MirrorClampToEdge => false,
            Wrap::Clamp | Wrap::MirrorClamp => !(min == Filter::Nearest && mag == Filter::Nearest),
            Wrap::ClampToBorder | Wrap::MirrorClampToBorder => true,
        }
    }

    /// REPEAT and CLAMP_TO_EDGE, the modes llvmpipe's 8-bit path implements (`lp_is_simple_wrap_mode`).
    pub fn is_simple(self) -> bool {
        matches!(self, Wrap::Repeat | Wrap::ClampToEdge)
    }
}

/// A depth comparison function (GL_TEXTURE_COMPARE_FUNC): `ref FUNC texel`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CompareFunc {
    /// GL_NEVER.
    Never,
    /// GL_LESS.
    Less,
    /// GL_EQUAL.
    Equal,
    /// GL_LEQUAL.
    Lequal,
    /// GL_GREATER.
    Greater,
    /// GL_NOTEQUAL (unordered: true when either is NaN, as llvmpipe compares).
    Notequal,
    /// GL_GEQUAL.
    Gequal,
    /// GL_ALWAYS.
    Always,
}

impl CompareFunc {
    fn from_gl(e: u32) -> CompareFunc {
        match e {
            GL_NEVER => CompareFunc::Never,
            GL_LESS => CompareFunc::Less,
            GL_EQUAL => CompareFunc::Equal,
            GL_GREATER => CompareFunc::Greater,
            GL_NOTEQUAL => CompareFunc::Notequal,
            GL_GEQUAL => CompareFunc::Gequal,
            GL_ALWAYS => CompareFunc::Always,
            _ => CompareFunc::Lequal,
        }
    }

    /// `p FUNC texel`, ordered except NOTEQUAL (`lp_build_sample_comparefunc`).
    #[inline]
    pub fn test(self, p: f32, texel: f32) -> bool {
        match self {
            CompareFunc::Never => false,
            CompareFunc::Less => p < texel,
            CompareFunc::Equal => p == texel,
            CompareFunc::Lequal => p <= texel,
            CompareFunc::Greater => p > texel,
            CompareFunc::Notequal => p != texel,
            CompareFunc::Gequal => p >= texel,
            CompareFunc::Always => true,
        }
    }
}

/// GL_DEPTH_TEXTURE_MODE: how a depth texture's value (or comparison result) d is returned.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DepthMode {
    /// (d, d, d, 1).
    Luminance,
    /// (d, d, d, d).
    Intensity,
    /// (0, 0, 0, d).
    Alpha,
    /// (d, 0, 0, 1).
    Red,
}

/// One mipmap level: its size and its images (one, or six for a cube map, in GL's face order +X, −X, +Y, −Y, +Z,
/// −Z, which is gallium's).
#[derive(Clone, Debug)]
pub struct Level {
    /// Width, height and depth (1 for the dimensions a target lacks).
    pub size: [i32; 3],
    /// The same as floats (llvmpipe converts the minified integer size).
    pub size_f: [f32; 3],
    /// The images, one per face.
    pub faces: Vec<Arc<TexImage>>,
    /// How the float path reads each RGBA slot of `Texels::Unorm8` texels: the byte shifted right by `.0` (back to
    /// the stored n-bit value of a widened packed channel) times `.1` = 1 / (2^n − 1) in f32, as gallivm's SoA
    /// fetch converts the stored value (`lp_build_unsigned_norm_to_float`); (0, 1/255) for 8-bit slots.
    pub unpack: [(u32, f32); 4],
}

/// A complete texture object's images and parameters as one unit samples them (GL 1.5 §3.8.8–§3.8.10).
#[derive(Clone, Debug)]
pub struct Sampler {
    /// 1, 2 or 3: the coordinates the target filters over (2 for a cube map's face coordinates).
    pub dims: usize,
    /// Whether the object is a cube map (face selection from s, t, r).
    pub cube: bool,
    /// The levels sampled: GL_TEXTURE_BASE_LEVEL first, then up to the last complete one (one level without a
    /// mipmap filter).
    pub levels: Vec<Level>,
    /// The minification filter's image part.
    pub min_filter: Filter,
    /// The magnification filter.
    pub mag_filter: Filter,
    /// The minification filter's mipmap part (NONE when the view has level 0 only and MAX_LOD > 0, as llvmpipe
    /// derives it; the result is the same).
    pub mip_filter: MipFilter,
    /// Wrap modes for s, t, r (CLAMP_TO_EDGE for a cube map's s and t).
    pub wrap: [Wrap; 3],
    /// Whether level 0 of the gallium resource has a power-of-two width, height, depth (`pot_width`, ...: the
    /// REPEAT arithmetic differs).
    pub pot: [bool; 3],
    /// The border colour, reduced to the base format and clamped.
    pub border: [f32; 4],
    /// Gallium's min_lod (≥ 0) and max_lod, after the swap.
    pub min_lod: f32,
    /// See `min_lod`.
    pub max_lod: f32,
    /// The summed, clamped and quantised LOD bias.
    pub lod_bias: f32,
    /// llvmpipe's `min_max_lod_equal`, `apply_min_lod`, `apply_max_lod`, `lod_bias_non_zero` static state.
    pub min_max_lod_equal: bool,
    /// See `min_max_lod_equal`.
    pub apply_min_lod: bool,
    /// See `min_max_lod_equal`.
    pub apply_max_lod: bool,
    /// See `min_max_lod_equal`.
    pub bias_non_zero: bool,
    /// Whether the texels are bytes (`Texels::Unorm8`: formats of at most 8 bits a channel).
    pub unorm8: bool,
    /// The 8-bit fixed-point path (see the module doc).
    pub aos: bool,
    /// Whether the object is a depth texture (its value is channel 0 of the texels).
    pub depth: bool,
    /// The comparison, for a depth texture with COMPARE_R_TO_TEXTURE.
    pub compare: Option<CompareFunc>,
    /// GL_DEPTH_TEXTURE_MODE, for a depth texture.
    pub depth_mode: DepthMode,
}

fn is_depth_format(internal_format: u32) -> bool {
    matches!(internal_format, GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT16 | GL_DEPTH_COMPONENT24 | GL_DEPTH_COMPONENT32)
}

fn image_size(img: &TexImage) -> [i32; 3] {
    let c = |v: u32| v.min(i32::MAX as u32) as i32;
    [c(img.width), c(img.height), c(img.depth)]
}

/// The base format's reduction of the border colour (`st_translate_color`).
fn translate_border(c: [f32; 4], format: TexFormat, depth: bool) -> [f32; 4] {
    if depth {
        return c;
    }
    match format {
        TexFormat::Rgba8 | TexFormat::Rgba4 | TexFormat::Rgb5A1 | TexFormat::Rgb10A2 | TexFormat::Rgba16 => c,
        TexFormat::Rgb8
        | TexFormat::R3G3B2
        | TexFormat::Rgb4
        | TexFormat::Rgb5
        | TexFormat::Rgb565
        | TexFormat::Rgb10
        | TexFormat::Rgb16 => [c[0], c[1], c[2], 1.0],
        TexFormat::A8 | TexFormat::A16 => [0.0, 0.0, 0.0, c[3]],
        TexFormat::L8 | TexFormat::L16 => [c[0], c[0], c[0], 1.0],
        TexFormat::La8 | TexFormat::La16 | TexFormat::L4A4 => [c[0], c[0], c[0], c[3]],
        TexFormat::I8 | TexFormat::I16 => [c[0]; 4],
        TexFormat::Z16 | TexFormat::Z24 | TexFormat::Z32 => c,
    }
}

/// min/max as SSE's minps/maxps: the second operand when either is NaN.
#[inline]
pub(crate) fn min_sse(a: f32, b: f32) -> f32 {
    if a < b { a } else { b }
}

/// See `min_sse`.
#[inline]
pub(crate) fn max_sse(a: f32, b: f32) -> f32 {
    if a > b { a } else { b }
}

impl Sampler {
    /// None when the object is not complete for its filters (§3.8.10: the unit then acts as if disabled).
    pub fn new(obj: &TexObject, unit_lod_bias: f32) -> Option<Sampler> {
        let p = &obj.params;
        let faces = obj.target.faces();
        if obj.images.len() < faces {
            return None;
        }
        let (min_filter, mip_filter) = match p.min_filter {
            GL_NEAREST => (Filter::Nearest, MipFilter::None),
            GL_LINEAR => (Filter::Linear, MipFilter::None),
            GL_NEAREST_MIPMAP_NEAREST => (Filter::Nearest, MipFilter::Nearest),
            GL_LINEAR_MIPMAP_NEAREST => (Filter::Linear, MipFilter::Nearest),
            GL_NEAREST_MIPMAP_LINEAR => (Filter::Nearest, MipFilter::Linear),
            _ => (Filter::Linear, MipFilter::Linear),
        };
        let mag_filter = if p.mag_filter == GL_NEAREST { Filter::Nearest } else { Filter::Linear };
        if p.base_level < 0 || p.base_level as usize >= crate::state::texture::MAX_TEXTURE_LEVELS {
            return None;
        }
        if p.max_level < p.base_level {
            return None;
        }
        let base = p.base_level as usize;
        let img = |face: usize, level: usize| -> Option<&Arc<TexImage>> { obj.images.get(face)?.get(level)?.as_ref() };
        let base_img = img(0, base)?;
        let bsize = image_size(base_img);
        if bsize.iter().any(|&v| v <= 0)
            || base_img.texels.len() < (bsize[0] as usize) * (bsize[1] as usize) * (bsize[2] as usize)
        {
            return None;
        }
        let dims = match obj.target {
            Target::Tex1D => 1,
            Target::Tex2D | Target::Cube => 2,
            Target::Tex3D => 3,
        };
        // The size along the dimensions the target has (Mesa's completeness looks at those only).
        let used = |s: [i32; 3]| -> [i32; 3] {
            match obj.target {
                Target::Tex1D => [s[0], 1, 1],
                Target::Tex2D | Target::Cube => [s[0], s[1], 1],
                Target::Tex3D => s,
            }
        };
        let bsize = used(bsize);
        let cube = obj.target == Target::Cube;
        if cube && bsize[0] != bsize[1] {
            return None;
        }
        let depth = is_depth_format(base_img.internal_format);
        let same_kind = |a: &TexImage| {
            a.internal_format == base_img.internal_format
                && a.border == base_img.border
                && std::mem::discriminant(&a.texels) == std::mem::discriminant(&base_img.texels)
        };
        // The last level: with mipmapping min(MAX_LEVEL, base + log2(max size)), else the base.
        let max_dim = bsize[0].max(bsize[1]).max(bsize[2]) as u32;
        let log2 = 31 - max_dim.leading_zeros() as i32;
        let last = if mip_filter == MipFilter::None {
            base
        } else {
            (p.max_level.min(base as i32 + log2) as usize).min(crate::state::texture::MAX_TEXTURE_LEVELS - 1)
        };
        let mut levels = Vec::with_capacity(last - base + 1);
        for level in base..=last {
            let shift = (level - base) as u32;
            let want = bsize.map(|v| (v >> shift).max(1));
            let mut level_faces = Vec::with_capacity(faces);
            for face in 0..faces {
                let i = img(face, level)?;
                let s = used(image_size(i));
                if s != want || !same_kind(i) {
                    return None;
                }
                if i.texels.len() < (s[0] as usize) * (s[1] as usize) * (s[2] as usize) {
                    return None;
                }
                level_faces.push(i.clone());
            }
            let unpack = base_img.format.slot_bits().map(|b| {
                let b = b.clamp(1, 8);
                (8 - b as u32, (1.0f64 / ((1u32 << b) - 1) as f64) as f32)
            });
            levels.push(Level { size: want, size_f: want.map(|v| v as f32), faces: level_faces, unpack });
        }

        let mut wrap = p.wrap.map(Wrap::from_gl);
        if cube {
            wrap[0] = Wrap::ClampToEdge;
            wrap[1] = Wrap::ClampToEdge;
        }
        // Level 0 of the resource is the base level's size shifted up by the base level.
        let pot = bsize.map(|v| (v as u32).is_power_of_two());

        let unorm8 = matches!(base_img.texels, Texels::Unorm8(_));
        let compare =
            (depth && p.compare_mode == GL_COMPARE_R_TO_TEXTURE).then(|| CompareFunc::from_gl(p.compare_func));
        let depth_mode = match p.depth_mode {
            GL_INTENSITY => DepthMode::Intensity,
            GL_ALPHA => DepthMode::Alpha,
            GL_RED => DepthMode::Red,
            _ => DepthMode::Luminance,
        };

        // st_convert_sampler's LOD state.
        let mut bias = p.lod_bias + unit_lod_bias;
        bias = if bias.is_nan() { bias } else { bias.clamp(-16.0, 16.0) };
        bias = (bias * 256.0).round() / 256.0;
        let mut min_lod = max_sse(p.min_lod, 0.0);
        let mut max_lod = p.max_lod;
        if max_lod < min_lod {
            std::mem::swap(&mut min_lod, &mut max_lod);
        }
        // lp_sampler_static_sampler_state: the derived flags, and the mipmap filter dropped for a one-level view.
        let level_zero_only = base == 0 && last == 0;
        let mip_filter = if level_zero_only && max_lod > 0.0 { MipFilter::None } else { mip_filter };
        let (mut equal, mut apply_min, mut apply_max) = (false, false, false);
        if mip_filter != MipFilter::None || min_filter != mag_filter {
            if min_lod == max_lod {
                equal = true;
            } else {
                apply_min = min_lod > 0.0;
                apply_max = max_lod < 14.0;
            }
        }
        let bias_non_zero = bias != 0.0;

        let mut border = translate_border(p.border_color, base_img.format, depth);
        // Unorm formats: clamp to [0, 1] (max then min, as lp_build_clamp_border_color; NaN → 0 then 0).
        for c in &mut border {
            *c = min_sse(max_sse(*c, 0.0), 1.0);
        }

        let aos = unorm8
            && compare.is_none()
            && !depth
            && wrap[0].is_simple()
            && (dims < 2 || wrap[1].is_simple())
            && (dims < 3 || wrap[2].is_simple());

        Some(Sampler {
            dims,
            cube,
            levels,
            min_filter,
            mag_filter,
            mip_filter,
            wrap,
            pot,
            border,
            min_lod,
            max_lod,
            lod_bias: bias,
            min_max_lod_equal: equal,
            apply_min_lod: apply_min,
            apply_max_lod: apply_max,
            bias_non_zero,
            unorm8,
            aos,
            depth,
            compare,
            depth_mode,
        })
    }

    /// Whether the LOD is needed at all: to choose levels, or between the two filters.
    pub fn needs_lod(&self) -> bool {
        self.min_filter != self.mag_filter || self.mip_filter != MipFilter::None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::texture::TexImage;

    fn image(w: u32, h: u32) -> Arc<TexImage> {
        Arc::new(TexImage {
            width: w,
            height: h,
            depth: 1,
            border: 0,
            internal_format: GL_RGBA,
            format: TexFormat::Rgba8,
            texels: Texels::Unorm8(vec![[0; 4]; (w * h) as usize]),
            depth32: Vec::new(),
            compressed: None,
        })
    }

    #[test]
    fn completeness_follows_the_filters() {
        let mut obj = TexObject::new(1, Target::Tex2D);
        assert!(Sampler::new(&obj, 0.0).is_none(), "no base image");
        obj.images[0][0] = Some(image(4, 2));
        // The initial minification filter mipmaps: levels 1 and 2 are missing.
        assert!(Sampler::new(&obj, 0.0).is_none());
        obj.params.min_filter = GL_LINEAR;
        let s = Sampler::new(&obj, 0.0).unwrap();
        assert_eq!(s.levels.len(), 1);
        assert!(s.aos);
        obj.params.min_filter = GL_LINEAR_MIPMAP_LINEAR;
        obj.images[0][1] = Some(image(2, 1));
        assert!(Sampler::new(&obj, 0.0).is_none());
        obj.images[0][2] = Some(image(1, 1));
        let s = Sampler::new(&obj, 0.0).unwrap();
        assert_eq!(s.levels.len(), 3);
        assert_eq!(s.levels[1].size, [2, 1, 1]);
        // A wrong size breaks the chain; MAX_LEVEL below it mends it.
        obj.images[0][2] = Some(image(2, 2));
        assert!(Sampler::new(&obj, 0.0).is_none());
        obj.params.max_level = 1;
        assert_eq!(Sampler::new(&obj, 0.0).unwrap().levels.len(), 2);
        obj.params.base_level = 2;
        assert!(Sampler::new(&obj, 0.0).is_none(), "MAX_LEVEL < BASE_LEVEL");
    }

    #[test]
    fn lod_state_as_the_state_tracker_derives_it() {
        let mut obj = TexObject::new(1, Target::Tex2D);
        obj.images[0][0] = Some(image(1, 1));
        obj.params.min_filter = GL_NEAREST;
        obj.params.mag_filter = GL_LINEAR;
        obj.params.lod_bias = 20.0;
        obj.params.min_lod = 3.0;
        obj.params.max_lod = 2.0;
        let s = Sampler::new(&obj, 0.3).unwrap();
        assert_eq!(s.lod_bias, 16.0);
        assert_eq!((s.min_lod, s.max_lod), (2.0, 3.0));
        assert!(s.apply_min_lod && s.apply_max_lod);
        let s = Sampler::new(&obj, -20.0 + 0.001).unwrap();
        assert_eq!(s.lod_bias, 0.0, "0.001 rounds to 0 in 1/256 steps");
        assert!(!s.bias_non_zero);
    }

    #[test]
    fn border_colour_reduced_to_the_base_format() {
        let c = [0.25, 0.5, 2.0, -1.0];
        assert_eq!(translate_border(c, TexFormat::L8, false), [0.25, 0.25, 0.25, 1.0]);
        assert_eq!(translate_border(c, TexFormat::A8, false), [0.0, 0.0, 0.0, -1.0]);
        assert_eq!(translate_border(c, TexFormat::I8, false), [0.25; 4]);
        let mut obj = TexObject::new(1, Target::Tex2D);
        obj.images[0][0] = Some(image(1, 1));
        obj.params.min_filter = GL_NEAREST;
        obj.params.border_color = c;
        assert_eq!(Sampler::new(&obj, 0.0).unwrap().border, [0.25, 0.5, 1.0, 0.0]);
    }

    #[test]
    fn cube_faces_must_match() {
        let mut obj = TexObject::new(1, Target::Cube);
        obj.params.min_filter = GL_NEAREST;
        for f in 0..5 {
            obj.images[f][0] = Some(image(2, 2));
        }
        assert!(Sampler::new(&obj, 0.0).is_none());
        obj.images[5][0] = Some(image(2, 1));
        assert!(Sampler::new(&obj, 0.0).is_none());
        obj.images[5][0] = Some(image(2, 2));
        let s = Sampler::new(&obj, 0.0).unwrap();
        assert!(s.cube && s.aos);
        assert_eq!(s.wrap[0], Wrap::ClampToEdge);
    }
}
