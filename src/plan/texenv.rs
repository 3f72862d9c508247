//! The texture environment (GL 1.5 §3.8.13, tables 3.22–3.24; ARB_texture_env_combine, _dot3, _crossbar,
//! ATI_texture_env_combine3, NV_texture_env_combine4): how each enabled texture unit combines its texel with the colour of the previous
//! unit (the primary colour for the first), as Mesa 22's fixed-function fragment shader computes it on llvmpipe.
//!
//! Mesa first turns the legacy modes into COMBINE state per base format of the texture (texstate.c,
//! `calculate_derived_texenv`): REPLACE and MODULATE keep their name (an ALPHA texture keeps the previous RGB);
//! DECAL is INTERPOLATE(texture, previous, texture alpha) on RGBA, REPLACE on RGB and the previous colour
//! otherwise, always with the previous alpha; BLEND is INTERPOLATE(constant, previous, texture colour) with
//! alpha MODULATE (INTERPOLATE with the texture alpha for INTENSITY, the previous RGB for ALPHA); ADD is ADD
//! (alpha MODULATE, ADD for INTENSITY); a term whose first source would be GL_PREVIOUS is REPLACE(previous)
//! (LUMINANCE and RGB keep the previous alpha, ALPHA the previous RGB). Depth textures take the base format of
//! their GL_DEPTH_TEXTURE_MODE.
//!
//! How the fragment stage then computes each stage is `pipeline::texenv` (`EnvStage::apply`).
use crate::enums::*;
use crate::state::texture::TexEnv;

/// GL_DOT3_RGB_EXT (EXT_texture_env_dot3: as GL_DOT3_RGB, ignoring GL_RGB_SCALE).
pub const GL_DOT3_RGB_EXT: u32 = 0x8740;
/// GL_DOT3_RGBA_EXT (EXT_texture_env_dot3: as GL_DOT3_RGBA, ignoring both scales).
pub const GL_DOT3_RGBA_EXT: u32 = 0x8741;
/// GL_MODULATE_ADD_ATI (ATI_texture_env_combine3): a0·a2 + a1.
pub const GL_MODULATE_ADD_ATI: u32 = 0x8744;
/// GL_MODULATE_SIGNED_ADD_ATI: a0·a2 + a1 − 0.5.
pub const GL_MODULATE_SIGNED_ADD_ATI: u32 = 0x8745;
/// GL_MODULATE_SUBTRACT_ATI: a0·a2 − a1.
pub const GL_MODULATE_SUBTRACT_ATI: u32 = 0x8746;
/// GL_COMBINE4_NV (NV_texture_env_combine4), a GL_TEXTURE_ENV_MODE: COMBINE with ADD and ADD_SIGNED of two
/// products.
pub const GL_COMBINE4_NV: u32 = 0x8503;
/// GL_SOURCE3_RGB_NV.
pub const GL_SOURCE3_RGB_NV: u32 = 0x8583;
/// GL_SOURCE3_ALPHA_NV.
pub const GL_SOURCE3_ALPHA_NV: u32 = 0x858B;
/// GL_OPERAND3_RGB_NV.
pub const GL_OPERAND3_RGB_NV: u32 = 0x8593;
/// GL_OPERAND3_ALPHA_NV.
pub const GL_OPERAND3_ALPHA_NV: u32 = 0x859B;

/// A combiner function (GL_COMBINE_RGB / GL_COMBINE_ALPHA).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Func {
    /// a0
    Replace,
    /// a0·a1
    Modulate,
    /// a0 + a1
    Add,
    /// a0 + a1 − 0.5
    AddSigned,
    /// a0·a2 + a1·(1 − a2)
    Interpolate,
    /// a0 − a1
    Subtract,
    /// 4·((a0.r − ½)(a1.r − ½) + …) in the RGB channels.
    Dot3Rgb,
    /// The same in all four channels.
    Dot3Rgba,
    /// a0·a2 + a1
    ModulateAdd,
    /// a0·a2 + a1 − 0.5
    ModulateSignedAdd,
    /// a0·a2 − a1
    ModulateSubtract,
    /// a0·a1 + a2·a3 (GL_ADD under GL_COMBINE4_NV).
    AddProducts,
    /// a0·a1 + a2·a3 − 0.5 (GL_ADD_SIGNED under GL_COMBINE4_NV).
    AddProductsSigned,
}

impl Func {
    /// The function a GL_COMBINE_RGB / _ALPHA value names (the EXT dot3 values as the ARB ones).
    pub fn from_gl(v: u32) -> Option<Func> {
        Some(match v {
            GL_REPLACE => Func::Replace,
            GL_MODULATE => Func::Modulate,
            GL_ADD => Func::Add,
            GL_ADD_SIGNED => Func::AddSigned,
            GL_INTERPOLATE => Func::Interpolate,
            GL_SUBTRACT => Func::Subtract,
            GL_DOT3_RGB | GL_DOT3_RGB_EXT => Func::Dot3Rgb,
            GL_DOT3_RGBA | GL_DOT3_RGBA_EXT => Func::Dot3Rgba,
            GL_MODULATE_ADD_ATI => Func::ModulateAdd,
            GL_MODULATE_SIGNED_ADD_ATI => Func::ModulateSignedAdd,
            GL_MODULATE_SUBTRACT_ATI => Func::ModulateSubtract,
            _ => return None,
        })
    }

    /// The number of arguments the function reads.
    pub fn args(self) -> usize {
        match self {
            Func::Replace => 1,
            Func::AddProducts | Func::AddProductsSigned => 4,
            Func::Interpolate | Func::ModulateAdd | Func::ModulateSignedAdd | Func::ModulateSubtract => 3,
            _ => 2,
        }
    }

    /// Whether the result can leave [0, 1] and Mesa clamps it (`need_saturate`).
    pub(crate) fn saturates(self) -> bool {
        !matches!(self, Func::Replace | Func::Modulate | Func::Interpolate)
    }
}

/// Where an argument comes from (GL_SOURCEn_RGB / _ALPHA).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// The texel of unit n (GL_TEXTURE: the stage's own unit; GL_TEXTUREn: the crossbar).
    Texture(usize),
    /// GL_CONSTANT: the unit's environment colour.
    Constant,
    /// GL_PRIMARY_COLOR: the fragment's colour.
    Primary,
    /// GL_PREVIOUS: the previous enabled unit's result (the primary colour for the first).
    Previous,
    /// GL_ZERO (ATI_texture_env_combine3).
    Zero,
    /// GL_ONE (ATI_texture_env_combine3).
    One,
}

impl Source {
    /// The source a GL_SOURCEn value names for unit `unit`.
    pub fn from_gl(v: u32, unit: usize) -> Option<Source> {
        Some(match v {
            GL_TEXTURE => Source::Texture(unit),
            GL_CONSTANT => Source::Constant,
            GL_PRIMARY_COLOR => Source::Primary,
            GL_PREVIOUS => Source::Previous,
            GL_ZERO => Source::Zero,
            GL_ONE => Source::One,
            t if (GL_TEXTURE0..GL_TEXTURE0 + 8).contains(&t) => Source::Texture((t - GL_TEXTURE0) as usize),
            _ => return None,
        })
    }
}

/// What is taken of the source (GL_OPERANDn_RGB / _ALPHA).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Operand {
    /// GL_SRC_COLOR: the channel itself.
    Color,
    /// GL_ONE_MINUS_SRC_COLOR: 1 − the channel.
    OneMinusColor,
    /// GL_SRC_ALPHA: the source's alpha.
    Alpha,
    /// GL_ONE_MINUS_SRC_ALPHA: 1 − the source's alpha.
    OneMinusAlpha,
}

impl Operand {
    /// The operand a GL_OPERANDn value names.
    pub fn from_gl(v: u32) -> Option<Operand> {
        Some(match v {
            GL_SRC_COLOR => Operand::Color,
            GL_ONE_MINUS_SRC_COLOR => Operand::OneMinusColor,
            GL_SRC_ALPHA => Operand::Alpha,
            GL_ONE_MINUS_SRC_ALPHA => Operand::OneMinusAlpha,
            _ => return None,
        })
    }
}

/// One argument: a source and what is taken of it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Arg {
    /// The source.
    pub source: Source,
    /// The operand.
    pub operand: Operand,
}

/// One enabled unit's environment as the fragment stage applies it, derived once per plan from `TexEnv` and the
/// bound texture's base format (the legacy modes turned into their COMBINE equivalents, as Mesa does).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvStage {
    /// The texture unit (whose texel GL_TEXTURE reads).
    pub unit: usize,
    /// The RGB function and its four arguments (those past the function's count unused).
    pub rgb: (Func, [Arg; 4]),
    /// The alpha function and its arguments.
    pub alpha: (Func, [Arg; 4]),
    /// The RGB and alpha scales (1, 2 or 4; 1 for the channels of an EXT dot3 function).
    pub scale: [f32; 2],
    /// GL_TEXTURE_ENV_COLOR, clamped.
    pub constant: [f32; 4],
}

/// The texture's base format as the environment sees it: depth textures (GL_DEPTH_COMPONENT) as GL_LUMINANCE,
/// the default GL_DEPTH_TEXTURE_MODE (a caller with another mode passes it instead), GL_RED and GL_RG as GL_RGB.
fn env_format(base_format: u32) -> u32 {
    match base_format {
        GL_ALPHA | GL_LUMINANCE | GL_LUMINANCE_ALPHA | GL_INTENSITY | GL_RGBA => base_format,
        GL_DEPTH_COMPONENT => GL_LUMINANCE,
        _ => GL_RGB,
    }
}

impl EnvStage {
    /// The stage of unit `unit` with environment `env`, texturing from an image of base format `base_format`
    /// (GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA; for a depth texture its
    /// GL_DEPTH_TEXTURE_MODE, or GL_DEPTH_COMPONENT for the default GL_LUMINANCE).
    ///
    /// ```
    /// use softgl::enums::*;
    /// use softgl::pipeline::texenv::{EnvStage, Func, apply};
    /// use softgl::state::texture::TexEnv;
    /// let env = TexEnv { mode: GL_DECAL, ..TexEnv::default() };
    /// let s = EnvStage::new(0, &env, GL_RGBA);
    /// assert_eq!(s.rgb.0, Func::Interpolate);
    /// // DECAL on RGBA: the texture over the fragment by the texture's alpha, the fragment's alpha.
    /// let c = apply(&[s], [0.0, 0.0, 1.0, 0.25], &[[1.0, 0.0, 0.0, 0.5]]);
    /// assert_eq!(c, [0.5, 0.0, 0.5, 0.25]);
    /// ```
    pub fn new(unit: usize, env: &TexEnv, base_format: u32) -> EnvStage {
        let arg = |source: u32, operand: u32| Arg {
            source: Source::from_gl(source, unit).unwrap_or(Source::Texture(unit)),
            operand: Operand::from_gl(operand).unwrap_or(Operand::Color),
        };
        let constant = env.color.map(crate::pipeline::saturate);
        if env.mode == GL_COMBINE || env.mode == GL_COMBINE4_NV {
            let four = env.mode == GL_COMBINE4_NV;
            let term = |i: usize| {
                let f = match (Func::from_gl(env.combine[i]).unwrap_or(Func::Modulate), four) {
                    (Func::Add, true) => Func::AddProducts,
                    (Func::AddSigned, true) => Func::AddProductsSigned,
                    (f, _) => f,
                };
                (f, [0, 1, 2, 3].map(|k| arg(env.source[i][k], env.operand[i][k])))
            };
            let mut scale = env.scale;
            match env.combine[0] {
                GL_DOT3_RGB_EXT => scale[0] = 1.0,
                GL_DOT3_RGBA_EXT => scale = [1.0, 1.0],
                _ => {}
            }
            return EnvStage { unit, rgb: term(0), alpha: term(1), scale, constant };
        }
        // Mesa's calculate_derived_texenv, from the default combine state.
        let format = env_format(base_format);
        let mut src_rgb = [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT, GL_CONSTANT];
        let mut src_a = src_rgb;
        let mut op_rgb = [GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA];
        let op_a = [GL_SRC_ALPHA; 4];
        match format {
            GL_ALPHA => src_rgb[0] = GL_PREVIOUS,
            GL_LUMINANCE | GL_RGB => src_a[0] = GL_PREVIOUS,
            _ => {}
        }
        let mode = if env.mode == GL_REPLACE_EXT { GL_REPLACE } else { env.mode };
        let (mode_rgb, mode_a) = match mode {
            GL_REPLACE | GL_MODULATE => (if format == GL_ALPHA { GL_REPLACE } else { mode }, mode),
            GL_DECAL => {
                src_a[0] = GL_PREVIOUS;
                let mut m = GL_INTERPOLATE;
                match format {
                    GL_RGB => m = GL_REPLACE,
                    GL_RGBA => src_rgb[2] = GL_TEXTURE,
                    _ => src_rgb[0] = GL_PREVIOUS,
                }
                (m, GL_REPLACE)
            }
            GL_BLEND => {
                let (mut m_rgb, mut m_a) = (GL_INTERPOLATE, GL_MODULATE);
                if format == GL_ALPHA {
                    m_rgb = GL_REPLACE;
                } else {
                    if format == GL_INTENSITY {
                        m_a = GL_INTERPOLATE;
                        src_a[0] = GL_CONSTANT;
                    }
                    src_rgb[2] = GL_TEXTURE;
                    src_a[2] = GL_TEXTURE;
                    src_rgb[0] = GL_CONSTANT;
                    op_rgb[2] = GL_SRC_COLOR;
                }
                (m_rgb, m_a)
            }
            // GL_ADD (and, defensively, anything else).
            _ => (
                if format == GL_ALPHA { GL_REPLACE } else { GL_ADD },
                if format == GL_INTENSITY { GL_ADD } else { GL_MODULATE },
            ),
        };
        let mode_rgb = if src_rgb[0] != GL_PREVIOUS { mode_rgb } else { GL_REPLACE };
        let mode_a = if src_a[0] != GL_PREVIOUS { mode_a } else { GL_REPLACE };
        let f = |m: u32| Func::from_gl(m).unwrap_or(Func::Replace);
        EnvStage {
            unit,
            rgb: (f(mode_rgb), [0, 1, 2, 3].map(|k| arg(src_rgb[k], op_rgb[k]))),
            alpha: (f(mode_a), [0, 1, 2, 3].map(|k| arg(src_a[k], op_a[k]))),
            scale: [1.0; 2],
            constant,
        }
    }

    /// The units whose texels the stage reads (bit u for unit u): its own for GL_TEXTURE, the crossbar's.
    /// A stage reading a unit that is not enabled reads (0, 0, 0, 0) here; in Mesa only the red channel of
    /// such a texel is defined (0: `dummy_tex` is assigned a scalar), the others are undefined values that LLVM
    /// may replace by anything (the spec leaves the result undefined).
    pub fn texture_units(&self) -> u32 {
        let mut mask = 0;
        let alpha_used = self.rgb.0 != Func::Dot3Rgba;
        for (f, args, used) in [(self.rgb.0, &self.rgb.1, true), (self.alpha.0, &self.alpha.1, alpha_used)] {
            for a in args.iter().take(if used { f.args() } else { 0 }) {
                if let Source::Texture(u) = a.source {
                    mask |= 1 << u;
                }
            }
        }
        mask
    }

    /// Which channels of the stage's result are a bare product in Mesa's shader (MODULATE without a scale, or
    /// REPLACE of such a channel of the previous result), given which of the previous result's are
    /// (`previous_products`; none for the primary colour). NIR's reassociation of ADD_SIGNED's constant
    /// depends on it (`EnvStage::apply`).
    pub fn products(&self, previous_products: [bool; 4]) -> [bool; 4] {
        let scaled = self.scale != [1.0, 1.0];
        let dot3_rgba = self.rgb.0 == Func::Dot3Rgba;
        std::array::from_fn(|c| {
            let (f, args) = if c < 3 || dot3_rgba { &self.rgb } else { &self.alpha };
            match f {
                Func::Modulate => !scaled,
                Func::Replace => {
                    !scaled
                        && args[0].source == Source::Previous
                        && match args[0].operand {
                            Operand::Color => previous_products[c],
                            Operand::Alpha => previous_products[3],
                            _ => false,
                        }
                }
                _ => false,
            }
        })
    }
}

/// GL_REPLACE_EXT (EXT_texture: Mesa takes it as GL_REPLACE).
pub const GL_REPLACE_EXT: u32 = 0x8062;
