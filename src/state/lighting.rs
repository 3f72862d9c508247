//! Lighting state (GL 1.5 §2.14.1-2.14.3): lights, the light model, materials and colour material, as glGet
//! returns them. Light positions and spot directions are stored in eye coordinates, transformed by the modelview
//! current when glLight was called.

use crate::enums::*;
use crate::error::{GlError, gl_enum};
use crate::state::Face;
use glam::{Vec3, Vec4};

/// GL_MAX_LIGHTS.
pub const MAX_LIGHTS: usize = 8;

/// One light source (GL_LIGHTi).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// GL_AMBIENT.
    pub ambient: Vec4,
    /// GL_DIFFUSE.
    pub diffuse: Vec4,
    /// GL_SPECULAR.
    pub specular: Vec4,
    /// GL_POSITION in eye coordinates (w = 0: a directional light).
    pub position: Vec4,
    /// GL_SPOT_DIRECTION in eye coordinates, not normalized.
    pub spot_direction: Vec3,
    /// GL_SPOT_EXPONENT, in [0, 128] (or NaN, which Mesa's range check lets through).
    pub spot_exponent: f32,
    /// GL_SPOT_CUTOFF, in [0, 90] or 180.
    pub spot_cutoff: f32,
    /// GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION.
    pub attenuation: [f32; 3],
    /// glEnable(GL_LIGHTi).
    pub enabled: bool,
}

impl Light {
    /// The defaults of light `i`: GL_LIGHT0's diffuse and specular are white, the others' black (GL 1.5 §2.14.1).
    pub fn default_for(i: usize) -> Light {
        let c = if i == 0 { Vec4::ONE } else { Vec4::new(0.0, 0.0, 0.0, 1.0) };
        Light {
            ambient: Vec4::new(0.0, 0.0, 0.0, 1.0),
            diffuse: c,
            specular: c,
            position: Vec4::new(0.0, 0.0, 1.0, 0.0),
            spot_direction: Vec3::new(0.0, 0.0, -1.0),
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            attenuation: [1.0, 0.0, 0.0],
            enabled: false,
        }
    }
}

/// A material (GL 1.5 §2.14.2), one per face.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// GL_AMBIENT.
    pub ambient: Vec4,
    /// GL_DIFFUSE.
    pub diffuse: Vec4,
    /// GL_SPECULAR.
    pub specular: Vec4,
    /// GL_EMISSION.
    pub emission: Vec4,
    /// GL_SHININESS, in [0, 128] (or NaN).
    pub shininess: f32,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            diffuse: Vec4::new(0.8, 0.8, 0.8, 1.0),
            specular: Vec4::new(0.0, 0.0, 0.0, 1.0),
            emission: Vec4::new(0.0, 0.0, 0.0, 1.0),
            shininess: 0.0,
        }
    }
}

gl_enum! {
    /// Which material attribute follows the current colour (glColorMaterial).
    ColorMaterialMode {
        /// GL_EMISSION
        Emission = GL_EMISSION,
        /// GL_AMBIENT
        Ambient = GL_AMBIENT,
        /// GL_DIFFUSE
        Diffuse = GL_DIFFUSE,
        /// GL_SPECULAR
        Specular = GL_SPECULAR,
        /// GL_AMBIENT_AND_DIFFUSE
        AmbientAndDiffuse = GL_AMBIENT_AND_DIFFUSE,
    }
}

/// A specular or spot exponent (GL_SHININESS, GL_SPOT_EXPONENT).
///
/// # Guarantees
/// In [0, 128], or NaN: Mesa's check `x < 0 || x > 128` lets NaN through, and softgl keeps that for programs that
/// rely on it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Exponent(f32);

impl Exponent {
    /// A checked exponent.
    ///
    /// ```
    /// use softgl::state::lighting::Exponent;
    /// assert_eq!(Exponent::new(30.0).unwrap().get(), 30.0);
    /// assert!(Exponent::new(128.001).is_err());
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE outside [0, 128].
    // Written as Mesa writes it so that NaN passes; `!(0.0..=128.0).contains(&v)` would reject NaN.
    #[allow(clippy::manual_range_contains)]
    pub fn new(v: f32) -> Result<Exponent, GlError> {
        if v < 0.0 || v > 128.0 { Err(GlError::InvalidValue) } else { Ok(Exponent(v)) }
    }

    /// The value.
    pub fn get(self) -> f32 {
        self.0
    }
}

/// A spot cutoff angle in degrees (GL_SPOT_CUTOFF).
///
/// # Guarantees
/// In [0, 90] or exactly 180 (no cone), or NaN, which Mesa's check lets through.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpotCutoff(f32);

impl SpotCutoff {
    /// A checked cutoff.
    ///
    /// ```
    /// use softgl::state::lighting::SpotCutoff;
    /// assert!(SpotCutoff::new(45.0).is_ok() && SpotCutoff::new(180.0).is_ok());
    /// assert!(SpotCutoff::new(90.0001).is_err() && SpotCutoff::new(179.99).is_err());
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE outside [0, 90] ∪ {180}.
    // Written as Mesa writes it so that NaN passes (see `Exponent::new`).
    #[allow(clippy::manual_range_contains)]
    pub fn new(v: f32) -> Result<SpotCutoff, GlError> {
        if (v < 0.0 || v > 90.0) && v != 180.0 { Err(GlError::InvalidValue) } else { Ok(SpotCutoff(v)) }
    }

    /// The angle in degrees.
    pub fn get(self) -> f32 {
        self.0
    }
}

/// One material attribute as set by glMaterial.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MaterialParam {
    /// GL_AMBIENT.
    Ambient(Vec4),
    /// GL_DIFFUSE.
    Diffuse(Vec4),
    /// GL_SPECULAR.
    Specular(Vec4),
    /// GL_EMISSION.
    Emission(Vec4),
    /// GL_AMBIENT_AND_DIFFUSE.
    AmbientAndDiffuse(Vec4),
    /// GL_SHININESS.
    Shininess(Exponent),
}

impl MaterialParam {
    /// Decodes a pname and its values (`v` holds 4 values, or 1 for GL_SHININESS).
    ///
    /// # Errors
    /// GL_INVALID_ENUM for an unknown pname; GL_INVALID_VALUE for a shininess outside [0, 128] (NaN passes, as in
    /// Mesa's `x < 0 || x > 128`).
    pub fn decode(pname: u32, v: &[f32]) -> Result<MaterialParam, GlError> {
        let vec = || Vec4::new(v[0], v[1], v[2], v[3]);
        Ok(match pname {
            GL_AMBIENT => MaterialParam::Ambient(vec()),
            GL_DIFFUSE => MaterialParam::Diffuse(vec()),
            GL_SPECULAR => MaterialParam::Specular(vec()),
            GL_EMISSION => MaterialParam::Emission(vec()),
            GL_AMBIENT_AND_DIFFUSE => MaterialParam::AmbientAndDiffuse(vec()),
            GL_SHININESS => MaterialParam::Shininess(Exponent::new(v[0])?),
            _ => return Err(GlError::InvalidEnum),
        })
    }

    /// How many values the pname takes.
    pub fn count(pname: u32) -> Option<usize> {
        match pname {
            GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE => Some(4),
            GL_SHININESS => Some(1),
            _ => None,
        }
    }

    /// Whether setting this attribute is overridden by colour material in `mode`.
    fn tracked_by(&self, mode: ColorMaterialMode) -> bool {
        use ColorMaterialMode as M;
        matches!(
            (self, mode),
            (MaterialParam::Ambient(_), M::Ambient | M::AmbientAndDiffuse)
                | (MaterialParam::Diffuse(_), M::Diffuse | M::AmbientAndDiffuse)
                | (MaterialParam::AmbientAndDiffuse(_), M::AmbientAndDiffuse)
                | (MaterialParam::Specular(_), M::Specular)
                | (MaterialParam::Emission(_), M::Emission)
        )
    }

    /// Applies the attribute to `m`.
    pub fn apply(&self, m: &mut Material) {
        match *self {
            MaterialParam::Ambient(c) => m.ambient = c,
            MaterialParam::Diffuse(c) => m.diffuse = c,
            MaterialParam::Specular(c) => m.specular = c,
            MaterialParam::Emission(c) => m.emission = c,
            MaterialParam::AmbientAndDiffuse(c) => {
                m.ambient = c;
                m.diffuse = c;
            }
            MaterialParam::Shininess(s) => m.shininess = s.get(),
        }
    }
}

/// Material faces selected by a `Face`: [front, back].
pub fn faces(face: Face) -> [bool; 2] {
    [face != Face::Back, face != Face::Front]
}

/// glColorMaterial state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ColorMaterial {
    /// GL_COLOR_MATERIAL_FACE.
    pub face: Face,
    /// GL_COLOR_MATERIAL_PARAMETER.
    pub mode: ColorMaterialMode,
    /// glEnable(GL_COLOR_MATERIAL).
    pub enabled: bool,
}

impl ColorMaterial {
    /// Whether a glMaterial of `param` on face index `f` (0 front, 1 back) is overridden (Mesa then ignores it).
    pub fn overrides(&self, f: usize, param: &MaterialParam) -> bool {
        self.enabled && faces(self.face)[f] && param.tracked_by(self.mode)
    }

    /// Writes colour `c` into the tracked attributes of `materials`.
    pub fn track(&self, c: Vec4, materials: &mut [Material; 2]) {
        for (f, m) in materials.iter_mut().enumerate() {
            if faces(self.face)[f] {
                match self.mode {
                    ColorMaterialMode::Emission => m.emission = c,
                    ColorMaterialMode::Ambient => m.ambient = c,
                    ColorMaterialMode::Diffuse => m.diffuse = c,
                    ColorMaterialMode::Specular => m.specular = c,
                    ColorMaterialMode::AmbientAndDiffuse => {
                        m.ambient = c;
                        m.diffuse = c;
                    }
                }
            }
        }
    }
}

/// The light model (glLightModel).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightModel {
    /// GL_LIGHT_MODEL_AMBIENT.
    pub ambient: Vec4,
    /// GL_LIGHT_MODEL_LOCAL_VIEWER.
    pub local_viewer: bool,
    /// GL_LIGHT_MODEL_TWO_SIDE.
    pub two_side: bool,
    /// GL_LIGHT_MODEL_COLOR_CONTROL = GL_SEPARATE_SPECULAR_COLOR.
    pub separate_specular: bool,
}

/// All lighting state.
#[derive(Clone, Debug, PartialEq)]
pub struct Lighting {
    /// glEnable(GL_LIGHTING).
    pub enabled: bool,
    /// GL_LIGHT0 .. GL_LIGHT7.
    pub lights: [Light; MAX_LIGHTS],
    /// The light model.
    pub model: LightModel,
    /// [front, back] materials.
    pub materials: [Material; 2],
    /// Colour material.
    pub color_material: ColorMaterial,
}

impl Default for Lighting {
    fn default() -> Self {
        Lighting {
            enabled: false,
            lights: std::array::from_fn(Light::default_for),
            model: LightModel {
                ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
                local_viewer: false,
                two_side: false,
                separate_specular: false,
            },
            materials: [Material::default(); 2],
            color_material: ColorMaterial {
                face: Face::FrontAndBack,
                mode: ColorMaterialMode::AmbientAndDiffuse,
                enabled: false,
            },
        }
    }
}

/// One light parameter as set by glLight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightParam {
    /// GL_AMBIENT.
    Ambient(Vec4),
    /// GL_DIFFUSE.
    Diffuse(Vec4),
    /// GL_SPECULAR.
    Specular(Vec4),
    /// GL_POSITION, in object coordinates (the context moves it to eye coordinates).
    Position(Vec4),
    /// GL_SPOT_DIRECTION, in object coordinates.
    SpotDirection(Vec3),
    /// GL_SPOT_EXPONENT.
    SpotExponent(Exponent),
    /// GL_SPOT_CUTOFF.
    SpotCutoff(SpotCutoff),
    /// GL_CONSTANT_ATTENUATION.
    ConstantAttenuation(f32),
    /// GL_LINEAR_ATTENUATION.
    LinearAttenuation(f32),
    /// GL_QUADRATIC_ATTENUATION.
    QuadraticAttenuation(f32),
}

impl LightParam {
    /// How many values the pname takes (glLightfv).
    pub fn count(pname: u32) -> Option<usize> {
        match pname {
            GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_POSITION => Some(4),
            GL_SPOT_DIRECTION => Some(3),
            GL_SPOT_EXPONENT
            | GL_SPOT_CUTOFF
            | GL_CONSTANT_ATTENUATION
            | GL_LINEAR_ATTENUATION
            | GL_QUADRATIC_ATTENUATION => Some(1),
            _ => None,
        }
    }

    /// Decodes a pname and its values (`v` holds at least `count(pname)` values).
    ///
    /// # Errors
    /// GL_INVALID_ENUM for an unknown pname; GL_INVALID_VALUE for a spot exponent outside [0, 128], a cutoff
    /// outside [0, 90] ∪ {180}, or a negative attenuation. The checks are Mesa's, so NaN passes.
    pub fn decode(pname: u32, v: &[f32]) -> Result<LightParam, GlError> {
        let vec4 = || Vec4::new(v[0], v[1], v[2], v[3]);
        let nonneg = |x: f32| if x < 0.0 { Err(GlError::InvalidValue) } else { Ok(x) };
        Ok(match pname {
            GL_AMBIENT => LightParam::Ambient(vec4()),
            GL_DIFFUSE => LightParam::Diffuse(vec4()),
            GL_SPECULAR => LightParam::Specular(vec4()),
            GL_POSITION => LightParam::Position(vec4()),
            GL_SPOT_DIRECTION => LightParam::SpotDirection(Vec3::new(v[0], v[1], v[2])),
            GL_SPOT_EXPONENT => LightParam::SpotExponent(Exponent::new(v[0])?),
            GL_SPOT_CUTOFF => LightParam::SpotCutoff(SpotCutoff::new(v[0])?),
            GL_CONSTANT_ATTENUATION => LightParam::ConstantAttenuation(nonneg(v[0])?),
            GL_LINEAR_ATTENUATION => LightParam::LinearAttenuation(nonneg(v[0])?),
            GL_QUADRATIC_ATTENUATION => LightParam::QuadraticAttenuation(nonneg(v[0])?),
            _ => return Err(GlError::InvalidEnum),
        })
    }
}

/// One light-model parameter as set by glLightModel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightModelParam {
    /// GL_LIGHT_MODEL_AMBIENT.
    Ambient(Vec4),
    /// GL_LIGHT_MODEL_LOCAL_VIEWER (any non-zero value, NaN included, means true).
    LocalViewer(bool),
    /// GL_LIGHT_MODEL_TWO_SIDE.
    TwoSide(bool),
    /// GL_LIGHT_MODEL_COLOR_CONTROL: true for GL_SEPARATE_SPECULAR_COLOR.
    SeparateSpecular(bool),
}

impl LightModelParam {
    /// How many values the pname takes.
    pub fn count(pname: u32) -> Option<usize> {
        match pname {
            GL_LIGHT_MODEL_AMBIENT => Some(4),
            GL_LIGHT_MODEL_LOCAL_VIEWER | GL_LIGHT_MODEL_TWO_SIDE | GL_LIGHT_MODEL_COLOR_CONTROL => Some(1),
            _ => None,
        }
    }

    /// Decodes a pname and its values (floats; the colour-control value is the enum converted to float).
    ///
    /// # Errors
    /// GL_INVALID_ENUM for an unknown pname or colour-control value.
    pub fn decode(pname: u32, v: &[f32]) -> Result<LightModelParam, GlError> {
        Ok(match pname {
            GL_LIGHT_MODEL_AMBIENT => LightModelParam::Ambient(Vec4::new(v[0], v[1], v[2], v[3])),
            GL_LIGHT_MODEL_LOCAL_VIEWER => LightModelParam::LocalViewer(v[0] != 0.0),
            GL_LIGHT_MODEL_TWO_SIDE => LightModelParam::TwoSide(v[0] != 0.0),
            // The value is compared exactly, as Mesa does (33273.5 is not GL_SINGLE_COLOR).
            GL_LIGHT_MODEL_COLOR_CONTROL if v[0] == GL_SINGLE_COLOR as f32 => LightModelParam::SeparateSpecular(false),
            GL_LIGHT_MODEL_COLOR_CONTROL if v[0] == GL_SEPARATE_SPECULAR_COLOR as f32 => {
                LightModelParam::SeparateSpecular(true)
            }
            GL_LIGHT_MODEL_COLOR_CONTROL => return Err(GlError::InvalidEnum),
            _ => return Err(GlError::InvalidEnum),
        })
    }
}
