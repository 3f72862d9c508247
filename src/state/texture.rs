//! Texturing state (GL 1.5 §3.8): texture objects and their images and parameters (§3.8.1–§3.8.12), and the
//! texture group of each unit (the enables, the bindings, the environment of §3.8.13 and the coordinate generation
//! of §2.11.4; GL 1.5 table 6.17–6.20, GL_TEXTURE_BIT).
//!
//! Texture objects live in a `TextureNames` shared by the contexts of one share group (OSMesaCreateContextExt's
//! sharelist), each object behind an `Arc` so that the plan of a batch keeps the images it samples however the
//! object changes after it (copy on write: a glTexImage makes a new level, it never writes into one a plan holds).
//!
//! Images are stored as Mesa 22 stores them for llvmpipe: the border is stripped at specification (Mesa's
//! `StripTextureBorder`, so a border texel is never sampled), and the texels are quantised to the format llvmpipe
//! keeps for the internal format (`TexFormat`), then held as the sampler reads them (`Texels`).

use crate::enums::*;
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

/// A texture target (GL 1.5 §3.8.1, §3.8.11: which kind of image set an object holds).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Target {
    /// GL_TEXTURE_1D
    Tex1D,
    /// GL_TEXTURE_2D
    Tex2D,
    /// GL_TEXTURE_3D (GL 1.2)
    Tex3D,
    /// GL_TEXTURE_CUBE_MAP (GL 1.3): six faces.
    Cube,
}

/// The targets in the order of `TexUnit::bound` and of their enable priority, lowest first (§3.8.15: the cube map
/// wins over 3D, 3D over 2D, 2D over 1D).
pub const TARGETS: [Target; 4] = [Target::Tex1D, Target::Tex2D, Target::Tex3D, Target::Cube];

impl Target {
    /// The index of the target in `TARGETS` and `TexUnit::bound`.
    pub fn index(self) -> usize {
        self as usize
    }

    /// The target's GLenum (GL_TEXTURE_1D, ...).
    pub fn gl(self) -> u32 {
        match self {
            Target::Tex1D => GL_TEXTURE_1D,
            Target::Tex2D => GL_TEXTURE_2D,
            Target::Tex3D => GL_TEXTURE_3D,
            Target::Cube => GL_TEXTURE_CUBE_MAP,
        }
    }

    /// The target named by glBindTexture, glTexParameter, glEnable ... (no faces, no proxies).
    pub fn from_gl(target: u32) -> Option<Target> {
        Some(match target {
            GL_TEXTURE_1D => Target::Tex1D,
            GL_TEXTURE_2D => Target::Tex2D,
            GL_TEXTURE_3D => Target::Tex3D,
            GL_TEXTURE_CUBE_MAP => Target::Cube,
            _ => return None,
        })
    }

    /// The number of faces: 6 for a cube map, 1 otherwise.
    pub fn faces(self) -> usize {
        if self == Target::Cube { 6 } else { 1 }
    }
}

/// The stored format of an image: the format llvmpipe keeps for the requested internal format (Mesa's
/// `st_choose_format`), which fixes how the texels are quantised and what glGetTexLevelParameter reports as the
/// component sizes (`teximage::choose_format` maps internal formats to these; `TexFormat::channels` gives the
/// bits). "X" formats keep no alpha (it reads as 1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TexFormat {
    /// RGBA, 8 bits each (4, GL_RGBA, GL_RGBA8).
    Rgba8,
    /// RGB, 8 bits each; alpha reads as 1 (3, GL_RGB, GL_RGB8).
    Rgb8,
    /// Alpha, 8 bits; colour reads as 0 (GL_ALPHA, GL_ALPHA4, GL_ALPHA8).
    A8,
    /// Luminance, 8 bits: (L, L, L, 1) (1, GL_LUMINANCE, GL_LUMINANCE4, GL_LUMINANCE8).
    L8,
    /// Luminance and alpha, 8 bits each: (L, L, L, A) (2, GL_LUMINANCE_ALPHA, GL_LUMINANCE6_ALPHA2, _8_ALPHA8).
    La8,
    /// Intensity, 8 bits: (I, I, I, I) (GL_INTENSITY, GL_INTENSITY4, GL_INTENSITY8).
    I8,
    /// Alpha, 16 bits (GL_ALPHA12, GL_ALPHA16).
    A16,
    /// Luminance, 16 bits (GL_LUMINANCE12, GL_LUMINANCE16).
    L16,
    /// Luminance and alpha, 16 bits each (GL_LUMINANCE12_ALPHA4, _12_ALPHA12, _16_ALPHA16).
    La16,
    /// Intensity, 16 bits (GL_INTENSITY12, GL_INTENSITY16).
    I16,
    /// Luminance and alpha, 4 bits each (GL_LUMINANCE4_ALPHA4).
    L4A4,
    /// RGB 3-3-2 (GL_R3_G3_B2).
    R3G3B2,
    /// RGB 4 bits each, no alpha (GL_RGB4).
    Rgb4,
    /// RGB 5 bits each, no alpha (GL_RGB5; GL_RGB with GL_UNSIGNED_SHORT_5_5_5_1 data).
    Rgb5,
    /// RGB 5-6-5 (GL_RGB with GL_UNSIGNED_SHORT_5_6_5 or _REV data).
    Rgb565,
    /// RGB 10 bits each, no alpha (GL_RGB10).
    Rgb10,
    /// RGB 16 bits each, no alpha (GL_RGB12, GL_RGB16).
    Rgb16,
    /// RGBA 4 bits each (GL_RGBA2, GL_RGBA4).
    Rgba4,
    /// RGB 5 bits each and 1 bit of alpha (GL_RGB5_A1).
    Rgb5A1,
    /// RGB 10 bits each and 2 bits of alpha (GL_RGB10_A2).
    Rgb10A2,
    /// RGBA 16 bits each (GL_RGBA12, GL_RGBA16).
    Rgba16,
    /// Depth, 16 bits (GL_DEPTH_COMPONENT16).
    Z16,
    /// Depth, 24 bits (GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT24).
    Z24,
    /// Depth, 32 bits (GL_DEPTH_COMPONENT32).
    Z32,
}

/// The texels of one image as the sampler reads them, x fastest, then y, then z (the cube face is an image of its
/// own): RGBA after the format's swizzle (L → (L, L, L, 1), A → (0, 0, 0, A), ...).
#[derive(Clone, Debug, PartialEq)]
pub enum Texels {
    /// Colour formats of at most 8 bits per channel, which llvmpipe's 8-bit path samples as bytes: a narrower
    /// channel widened by repeating its bits (5-bit k → k << 3 | k >> 2; 1-bit → 0 or 255), as gallivm widens it.
    Unorm8(Vec<[u8; 4]>),
    /// Everything else (more than 8 bits per channel, depth): each stored value k of n bits as k · (1 / (2^n − 1))
    /// in f32, as gallivm converts it (exact enough to give k back), after the same swizzle; depth as k / (2^n − 1)
    /// correctly rounded, (D, D, D, 1).
    Float(Vec<[f32; 4]>),
}

impl Texels {
    /// The number of texels.
    pub fn len(&self) -> usize {
        match self {
            Texels::Unorm8(t) => t.len(),
            Texels::Float(t) => t.len(),
        }
    }

    /// Whether there are no texels.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// One image of a texture object: a mipmap level of one face (GL 1.5 §3.8.1).
#[derive(Clone, Debug, PartialEq)]
pub struct TexImage {
    /// Width, height and depth without the border (1 for the dimensions a target lacks).
    pub width: u32,
    /// See `width`.
    pub height: u32,
    /// See `width`.
    pub depth: u32,
    /// GL_TEXTURE_BORDER as specified (0 or 1; the border texels themselves are dropped, as Mesa drops them).
    pub border: u32,
    /// GL_TEXTURE_INTERNAL_FORMAT as specified (1 … 4 or a GLenum).
    pub internal_format: u32,
    /// The stored format.
    pub format: TexFormat,
    /// width × height × depth texels.
    pub texels: Texels,
    /// The exact stored values of a 32-bit depth image (`TexFormat::Z32`), which the f32 texels round (for
    /// glGetTexImage); empty for every other format.
    pub depth32: Vec<u32>,
    /// The blocks of a compressed image as given (glCompressedTexImage; `format` then holds the decoded
    /// texels), None for an uncompressed one.
    pub compressed: Option<crate::texcompress::Compressed>,
}

/// A texture object's parameters (glTexParameter; GL 1.5 table 6.18), with the spec's initial values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexParams {
    /// GL_TEXTURE_MIN_FILTER (initially GL_NEAREST_MIPMAP_LINEAR).
    pub min_filter: u32,
    /// GL_TEXTURE_MAG_FILTER (initially GL_LINEAR).
    pub mag_filter: u32,
    /// GL_TEXTURE_WRAP_S, _T, _R (initially GL_REPEAT).
    pub wrap: [u32; 3],
    /// GL_TEXTURE_BORDER_COLOR (initially (0, 0, 0, 0)).
    pub border_color: [f32; 4],
    /// GL_TEXTURE_MIN_LOD (−1000), GL_TEXTURE_MAX_LOD (1000).
    pub min_lod: f32,
    /// See `min_lod`.
    pub max_lod: f32,
    /// GL_TEXTURE_BASE_LEVEL (0), GL_TEXTURE_MAX_LEVEL (1000).
    pub base_level: i32,
    /// See `base_level`.
    pub max_level: i32,
    /// GL_TEXTURE_LOD_BIAS of the object (GL 1.4; 0).
    pub lod_bias: f32,
    /// GL_TEXTURE_PRIORITY (1; clamped to [0, 1]).
    pub priority: f32,
    /// GL_TEXTURE_COMPARE_MODE (GL_NONE) and GL_TEXTURE_COMPARE_FUNC (GL_LEQUAL) (GL 1.4).
    pub compare_mode: u32,
    /// See `compare_mode`.
    pub compare_func: u32,
    /// GL_DEPTH_TEXTURE_MODE (GL_LUMINANCE).
    pub depth_mode: u32,
    /// GL_GENERATE_MIPMAP (GL 1.4; false).
    pub generate_mipmap: bool,
    /// GL_TEXTURE_MAX_ANISOTROPY_EXT is not kept: fixed-function llvmpipe ignores it for the images here.
    pub _reserved: (),
}

impl Default for TexParams {
    fn default() -> Self {
        TexParams {
            min_filter: GL_NEAREST_MIPMAP_LINEAR,
            mag_filter: GL_LINEAR,
            wrap: [GL_REPEAT; 3],
            border_color: [0.0; 4],
            min_lod: -1000.0,
            max_lod: 1000.0,
            base_level: 0,
            max_level: 1000,
            lod_bias: 0.0,
            priority: 1.0,
            compare_mode: GL_NONE,
            compare_func: GL_LEQUAL,
            depth_mode: GL_LUMINANCE,
            generate_mipmap: false,
            _reserved: (),
        }
    }
}

/// The number of mipmap levels an object can hold: GL_MAX_TEXTURE_SIZE is 2^(LEVELS − 1).
pub const MAX_TEXTURE_LEVELS: usize = 15;

/// A texture object (GL 1.5 §3.8.12): its target (fixed at the first glBindTexture), parameters and images.
#[derive(Clone, Debug, PartialEq)]
pub struct TexObject {
    /// The object's name (0 for a unit's default texture).
    pub name: u32,
    /// The target it was first bound to.
    pub target: Target,
    /// Its parameters.
    pub params: TexParams,
    /// `images[face][level]`, `target.faces()` faces of `MAX_TEXTURE_LEVELS` levels; `None` where no image was
    /// specified. An image of zero width, height or depth is kept (its level parameters are Mesa's) with no
    /// texels: it makes the texture incomplete.
    pub images: Vec<Vec<Option<Arc<TexImage>>>>,
}

impl TexObject {
    /// A new object with no images and the initial parameters.
    pub fn new(name: u32, target: Target) -> TexObject {
        TexObject {
            name,
            target,
            params: TexParams::default(),
            images: vec![vec![None; MAX_TEXTURE_LEVELS]; target.faces()],
        }
    }
}

/// The texture objects of a share group by name (glGenTextures, glBindTexture, glDeleteTextures): shared by the
/// contexts created with one another as sharelist.
#[derive(Debug)]
pub struct TextureNames {
    /// The objects that exist (bound once, or generated: `None` until glBindTexture gives a generated name its
    /// target).
    pub objects: HashMap<u32, Option<Arc<TexObject>>>,
    /// The default texture of each target (name 0, `TARGETS` order), shared as Mesa shares them.
    pub defaults: [Arc<TexObject>; 4],
    /// Incremented by every change to an object or a name, so that each context sharing them knows its texturing
    /// plan is stale.
    pub generation: u64,
    /// The largest name ever created (glGenTextures hands out the names after it, as Mesa's hash table does:
    /// deleted names are not reused).
    pub max_name: u32,
    /// The proxy objects (GL_PROXY_TEXTURE_1D … _CUBE_MAP, `TARGETS` order): images without texels, whose level
    /// parameters say whether a glTexImage would succeed (kept per share group rather than per context).
    pub proxies: [TexObject; 4],
}

impl Default for TextureNames {
    fn default() -> Self {
        TextureNames {
            objects: HashMap::new(),
            defaults: TARGETS.map(|t| Arc::new(TexObject::new(0, t))),
            generation: 0,
            max_name: 0,
            proxies: TARGETS.map(|t| TexObject::new(0, t)),
        }
    }
}

impl TextureNames {
    /// The object `name` bound to `target` names (the default one for 0), if it exists with that target.
    pub fn get(&self, target: Target, name: u32) -> Option<&Arc<TexObject>> {
        if name == 0 {
            return Some(&self.defaults[target.index()]);
        }
        self.objects.get(&name)?.as_ref().filter(|o| o.target == target)
    }

    /// The object `name` of `target` to change (copied first if a plan holds it), counting a new generation.
    pub fn get_mut(&mut self, target: Target, name: u32) -> Option<&mut TexObject> {
        self.generation += 1;
        let slot = if name == 0 {
            &mut self.defaults[target.index()]
        } else {
            self.objects.get_mut(&name)?.as_mut().filter(|o| o.target == target)?
        };
        Some(Arc::make_mut(slot))
    }
}

/// A share group's texture objects.
pub type SharedTextures = Arc<Mutex<TextureNames>>;

/// Texture units (GL_MAX_TEXTURE_UNITS: the fixed-function units llvmpipe exposes).
pub const MAX_TEXTURE_UNITS: usize = 8;

/// A unit's texture environment (glTexEnv, GL 1.5 §3.8.13, table 6.19), with the initial values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexEnv {
    /// GL_TEXTURE_ENV_MODE (GL_MODULATE; GL_COMBINE4_NV too).
    pub mode: u32,
    /// GL_TEXTURE_ENV_COLOR ((0, 0, 0, 0)).
    pub color: [f32; 4],
    /// GL_COMBINE_RGB and GL_COMBINE_ALPHA (GL_MODULATE).
    pub combine: [u32; 2],
    /// GL_SOURCE0_RGB … GL_SOURCE2_RGB and NV_texture_env_combine4's GL_SOURCE3_RGB_NV (GL_TEXTURE, GL_PREVIOUS,
    /// GL_CONSTANT, GL_CONSTANT: Mesa's initial values), then the alpha ones.
    pub source: [[u32; 4]; 2],
    /// GL_OPERAND0_RGB … GL_OPERAND3_RGB_NV (GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA), then the
    /// alpha ones (all GL_SRC_ALPHA).
    pub operand: [[u32; 4]; 2],
    /// GL_RGB_SCALE and GL_ALPHA_SCALE (1; 1, 2 or 4).
    pub scale: [f32; 2],
}

impl Default for TexEnv {
    fn default() -> Self {
        TexEnv {
            mode: GL_MODULATE,
            color: [0.0; 4],
            combine: [GL_MODULATE; 2],
            source: [[GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT, GL_CONSTANT]; 2],
            operand: [[GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA], [GL_SRC_ALPHA; 4]],
            scale: [1.0; 2],
        }
    }
}

/// One coordinate's generation (glTexGen, GL 1.5 §2.11.4, table 6.16).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexGen {
    /// GL_TEXTURE_GEN_MODE (GL_EYE_LINEAR).
    pub mode: u32,
    /// GL_OBJECT_PLANE (S: (1, 0, 0, 0), T: (0, 1, 0, 0), R and Q: 0).
    pub object_plane: [f32; 4],
    /// GL_EYE_PLANE as stored: the plane given times the inverse of the modelview at the call (initially as the
    /// object plane).
    pub eye_plane: [f32; 4],
    /// GL_TEXTURE_GEN_S … _Q.
    pub enabled: bool,
}

/// One texture unit's part of the texture group.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexUnit {
    /// GL_TEXTURE_1D, _2D, _3D, GL_TEXTURE_CUBE_MAP enables (`TARGETS` order).
    pub enabled: [bool; 4],
    /// GL_TEXTURE_BINDING_1D … of each target (0: the default texture).
    pub bound: [u32; 4],
    /// The environment.
    pub env: TexEnv,
    /// S, T, R, Q generation.
    pub texgen: [TexGen; 4],
    /// GL_TEXTURE_LOD_BIAS of the unit (glTexEnv with GL_TEXTURE_FILTER_CONTROL; GL 1.4).
    pub lod_bias: f32,
}

impl Default for TexUnit {
    fn default() -> Self {
        let plane = |i: usize| {
            let mut p = [0.0; 4];
            if i < 2 {
                p[i] = 1.0;
            }
            TexGen { mode: GL_EYE_LINEAR, object_plane: p, eye_plane: p, enabled: false }
        };
        TexUnit {
            enabled: [false; 4],
            bound: [0; 4],
            env: TexEnv::default(),
            texgen: [plane(0), plane(1), plane(2), plane(3)],
            lod_bias: 0.0,
        }
    }
}

impl TexUnit {
    /// The target this unit textures from: the enabled one of highest priority (§3.8.15), if any.
    pub fn target(&self) -> Option<Target> {
        TARGETS.iter().rev().copied().find(|t| self.enabled[t.index()])
    }
}

/// The units glActiveTexture can select: Mesa 22's llvmpipe accepts GL_TEXTURE0 … GL_TEXTURE191
/// (GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS), of which the first `MAX_TEXTURE_UNITS` are fixed-function units.
pub const MAX_COMBINED_TEXTURE_UNITS: usize = 192;

/// The texture group (GL_TEXTURE_BIT; GL 1.5 tables 6.17–6.20): the active unit and every unit's enables,
/// bindings, environment and coordinate generation.
///
/// The units past the fixed-function ones (GL_TEXTURE8 … GL_TEXTURE191, which only shaders sample) share one
/// record, `units[MAX_TEXTURE_UNITS]`, that no drawing reads: commands there are accepted as in Mesa and have no
/// effect on rendering (softgl has no shaders), and a binding made there shows on every such unit.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct TextureAttrib {
    /// GL_ACTIVE_TEXTURE − GL_TEXTURE0 (< `MAX_COMBINED_TEXTURE_UNITS`).
    pub active: usize,
    /// The fixed-function units, then the record shared by the others.
    pub units: [TexUnit; MAX_TEXTURE_UNITS + 1],
    /// Mesa's `NumCurrentTexUsed`: one past the highest unit glBindTexture ever changed a binding of (it never
    /// decreases). glPushAttrib(GL_TEXTURE_BIT) saves the units' LOD biases below it only, and the pop sets the
    /// others' to 0 (Mesa 22's attrib.c). Not state of the group: `Context::pop_attrib` keeps the current value.
    pub units_used: usize,
    /// Counts the texture commands that changed the group's state or a bound object's parameters (what Mesa's
    /// `PopAttribState` records): a pop with the count unchanged restores nothing (and so resets no bias). Not
    /// state of the group either.
    pub changes: u64,
}

impl TextureAttrib {
    /// The index in `units` of the active unit's record.
    pub fn active_index(&self) -> usize {
        self.active.min(MAX_TEXTURE_UNITS)
    }

    /// The active unit's record.
    pub fn unit(&self) -> &TexUnit {
        &self.units[self.active_index()]
    }

    /// The active unit's record, to change.
    pub fn unit_mut(&mut self) -> &mut TexUnit {
        let i = self.active_index();
        &mut self.units[i]
    }

    /// Counts a change of the group's state when `changed` (see `changes`).
    pub fn note_change(&mut self, changed: bool) {
        if changed {
            self.changes = self.changes.wrapping_add(1);
        }
    }

    /// Whether the active unit is a fixed-function unit (glTexGen, GL_CURRENT_TEXTURE_COORDS and the texture
    /// matrix stack queries are GL_INVALID_OPERATION on the others, as Mesa).
    pub fn fixed_function(&self) -> bool {
        self.active < MAX_TEXTURE_UNITS
    }
}
