//! Lighting state (GL 1.5 §2.14.1-2.14.3): lights, the light model, materials and colour material, as glGet
//! returns them. Light positions and spot directions are stored in eye coordinates, transformed by the modelview
//! current when glLight was called.

use crate::enums::*;
use crate::error::{GlError, gl_enum};
use crate::state::{Face, ShadeModel};
use glam::{Vec3, Vec4};

/// GL_MAX_LIGHTS.
pub const MAX_LIGHTS: usize = 8;

/// One light source (GL_LIGHTi).
///
/// ```
/// # use glam::Vec4;
/// # use softgl::{Context, ContextConfig};
/// let ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// let lights = &ctx.state().lighting.lights;
/// assert_eq!((lights[0].diffuse, lights[1].diffuse), (Vec4::ONE, Vec4::W));
/// assert_eq!((lights[3].spot_cutoff, lights[3].attenuation), (180.0, [1.0, 0.0, 0.0]));
/// ```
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
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::state::lighting::Light;
    /// assert_eq!(Light::default_for(0).specular, Vec4::ONE);
    /// assert_eq!(Light::default_for(5).specular, Vec4::new(0.0, 0.0, 0.0, 1.0));
    /// assert_eq!(Light::default_for(5).position, Vec4::new(0.0, 0.0, 1.0, 0.0)); // directional, along +z
    /// ```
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
///
/// ```
/// # use glam::Vec4;
/// # use softgl::state::lighting::{Material, MaterialParam};
/// # use softgl::{Context, ContextConfig, Face};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// assert_eq!(Material::default().diffuse, Vec4::new(0.8, 0.8, 0.8, 1.0));
/// ctx.material(Face::Back, MaterialParam::Emission(Vec4::ONE));
/// let m = &ctx.state().lighting.materials;
/// assert_eq!((m[0], m[1].emission), (Material::default(), Vec4::ONE));
/// ```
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
    ///
    /// ```
    /// # use softgl::state::lighting::ColorMaterialMode;
    /// # use softgl::{GlError, enums::{GL_AMBIENT_AND_DIFFUSE, GL_SHININESS}};
    /// let m = ColorMaterialMode::try_from(GL_AMBIENT_AND_DIFFUSE).unwrap();
    /// assert_eq!(m, ColorMaterialMode::AmbientAndDiffuse);
    /// assert_eq!(u32::from(ColorMaterialMode::Emission), 0x1600);
    /// assert_eq!(ColorMaterialMode::try_from(GL_SHININESS), Err(GlError::InvalidEnum)); // no colour to track
    /// ```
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
/// ```
/// # use softgl::{GlError, state::lighting::Exponent};
/// assert!(Exponent::new(0.0).is_ok() && Exponent::new(128.0).is_ok());
/// assert_eq!(Exponent::new(-0.5), Err(GlError::InvalidValue));
/// assert!(Exponent::new(f32::NAN).unwrap().get().is_nan()); // passes, as in Mesa
/// ```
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
    ///
    /// ```
    /// # use softgl::state::lighting::Exponent;
    /// let e = Exponent::new(64.0).unwrap();
    /// assert_eq!(e.get(), 64.0);
    /// ```
    pub fn get(self) -> f32 {
        self.0
    }
}

/// A spot cutoff angle in degrees (GL_SPOT_CUTOFF).
///
/// ```
/// # use softgl::state::lighting::{LightParam, SpotCutoff};
/// # use softgl::{Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.light(2, LightParam::SpotCutoff(SpotCutoff::new(30.0).unwrap())).unwrap();
/// assert_eq!(ctx.state().lighting.lights[2].spot_cutoff, 30.0);
/// assert!(SpotCutoff::new(f32::NAN).is_ok()); // Mesa's check lets NaN through
/// ```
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
    ///
    /// ```
    /// # use softgl::state::lighting::SpotCutoff;
    /// assert_eq!(SpotCutoff::new(180.0).unwrap().get(), 180.0);
    /// ```
    pub fn get(self) -> f32 {
        self.0
    }
}

/// One material attribute as set by glMaterial.
///
/// ```
/// # use glam::Vec4;
/// # use softgl::state::lighting::MaterialParam;
/// # use softgl::{Context, ContextConfig, Face};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// let red = Vec4::new(1.0, 0.0, 0.0, 1.0);
/// ctx.material(Face::Front, MaterialParam::AmbientAndDiffuse(red));
/// let front = ctx.state().lighting.materials[0];
/// assert_eq!((front.ambient, front.diffuse), (red, red));
/// ```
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
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::enums::{GL_DIFFUSE, GL_POSITION, GL_SHININESS};
    /// # use softgl::{GlError, state::lighting::MaterialParam};
    /// let d = MaterialParam::decode(GL_DIFFUSE, &[1.0, 0.5, 0.0, 1.0]);
    /// assert_eq!(d, Ok(MaterialParam::Diffuse(Vec4::new(1.0, 0.5, 0.0, 1.0))));
    /// assert_eq!(MaterialParam::decode(GL_SHININESS, &[200.0]), Err(GlError::InvalidValue));
    /// assert_eq!(MaterialParam::decode(GL_POSITION, &[0.0; 4]), Err(GlError::InvalidEnum)); // a light pname
    /// ```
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
    ///
    /// ```
    /// # use softgl::enums::{GL_EMISSION, GL_POSITION, GL_SHININESS};
    /// # use softgl::state::lighting::MaterialParam;
    /// assert_eq!(MaterialParam::count(GL_EMISSION), Some(4));
    /// assert_eq!(MaterialParam::count(GL_SHININESS), Some(1));
    /// assert_eq!(MaterialParam::count(GL_POSITION), None); // a light pname
    /// ```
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
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::state::lighting::{Exponent, Material, MaterialParam};
    /// let mut m = Material::default();
    /// MaterialParam::Shininess(Exponent::new(10.0).unwrap()).apply(&mut m);
    /// MaterialParam::Specular(Vec4::ONE).apply(&mut m);
    /// assert_eq!((m.shininess, m.specular), (10.0, Vec4::ONE));
    /// assert_eq!(m.ambient, Material::default().ambient); // untouched
    /// ```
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
///
/// ```
/// # use softgl::{Face, state::lighting::faces};
/// assert_eq!(faces(Face::Front), [true, false]);
/// assert_eq!(faces(Face::Back), [false, true]);
/// assert_eq!(faces(Face::FrontAndBack), [true, true]);
/// ```
pub fn faces(face: Face) -> [bool; 2] {
    [face != Face::Back, face != Face::Front]
}

/// glColorMaterial state.
///
/// ```
/// # use softgl::state::lighting::ColorMaterialMode;
/// # use softgl::{Context, ContextConfig, Face};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// let cm = ctx.state().lighting.color_material;
/// assert_eq!((cm.face, cm.mode, cm.enabled), (Face::FrontAndBack, ColorMaterialMode::AmbientAndDiffuse, false));
/// ctx.color_material(Face::Back, ColorMaterialMode::Specular).unwrap();
/// assert_eq!(ctx.state().lighting.color_material.mode, ColorMaterialMode::Specular);
/// ```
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
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::state::lighting::{ColorMaterial, ColorMaterialMode, MaterialParam};
    /// # use softgl::Face;
    /// let cm = ColorMaterial { face: Face::Front, mode: ColorMaterialMode::Diffuse, enabled: true };
    /// assert!(cm.overrides(0, &MaterialParam::Diffuse(Vec4::ONE)));
    /// assert!(!cm.overrides(1, &MaterialParam::Diffuse(Vec4::ONE))); // the back face is not tracked
    /// assert!(!cm.overrides(0, &MaterialParam::Specular(Vec4::ONE)));
    /// ```
    pub fn overrides(&self, f: usize, param: &MaterialParam) -> bool {
        self.enabled && faces(self.face)[f] && param.tracked_by(self.mode)
    }

    /// Writes colour `c` into the tracked attributes of `materials`.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::state::lighting::{ColorMaterial, ColorMaterialMode, Material};
    /// # use softgl::Face;
    /// let cm = ColorMaterial { face: Face::Back, mode: ColorMaterialMode::Ambient, enabled: true };
    /// let mut m = [Material::default(); 2];
    /// cm.track(Vec4::ONE, &mut m);
    /// assert_eq!((m[0].ambient, m[1].ambient), (Material::default().ambient, Vec4::ONE));
    /// assert_eq!(m[1].diffuse, Material::default().diffuse);
    /// ```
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
///
/// ```
/// # use glam::Vec4;
/// # use softgl::state::lighting::LightModelParam;
/// # use softgl::{Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// assert_eq!(ctx.state().lighting.model.ambient, Vec4::new(0.2, 0.2, 0.2, 1.0));
/// ctx.light_model(LightModelParam::LocalViewer(true)).unwrap();
/// assert!(ctx.state().lighting.model.local_viewer && !ctx.state().lighting.model.two_side);
/// ```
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

/// The lighting group (GL_LIGHTING_BIT; GL 1.5 tables 6.11 and 6.12, "lighting" attribute): lights, light model,
/// materials, colour material, the GL_LIGHTING enable and glShadeModel, as Mesa's `gl_light_attrib`.
///
/// ```
/// # use softgl::state::lighting::{LightingAttrib, MAX_LIGHTS};
/// # use softgl::{Capability, Context, ContextConfig, ShadeModel};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// assert_eq!(ctx.state().lighting, LightingAttrib::default());
/// ctx.set_enabled(Capability::Lighting, true).unwrap();
/// ctx.shade_model(ShadeModel::Flat).unwrap();
/// assert!(ctx.state().lighting.enabled);
/// assert_eq!(ctx.state().lighting.shade_model, ShadeModel::Flat);
/// assert_eq!(ctx.state().lighting.lights.len(), MAX_LIGHTS);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct LightingAttrib {
    /// GL_LIGHTING (glEnable).
    pub enabled: bool,
    /// GL_LIGHT0 .. GL_LIGHT7.
    pub lights: [Light; MAX_LIGHTS],
    /// The light model.
    pub model: LightModel,
    /// [front, back] materials.
    pub materials: [Material; 2],
    /// Colour material.
    pub color_material: ColorMaterial,
    /// GL_SHADE_MODEL (glShadeModel).
    pub shade_model: ShadeModel,
}

impl Default for LightingAttrib {
    fn default() -> Self {
        LightingAttrib {
            enabled: false,
            shade_model: ShadeModel::Smooth,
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
///
/// ```
/// # use glam::{Vec3, Vec4};
/// # use softgl::state::lighting::LightParam;
/// # use softgl::{Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.translate(Vec3::new(5.0, 0.0, 0.0)).unwrap();
/// // A direction is moved by the upper 3x3 only: the translation leaves it alone.
/// ctx.light(0, LightParam::SpotDirection(Vec3::new(0.0, -1.0, 0.0))).unwrap();
/// ctx.light(0, LightParam::Position(Vec4::new(0.0, 0.0, 0.0, 1.0))).unwrap();
/// let l = &ctx.state().lighting.lights[0];
/// assert_eq!((l.spot_direction, l.position), (Vec3::new(0.0, -1.0, 0.0), Vec4::new(5.0, 0.0, 0.0, 1.0)));
/// ```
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
    ///
    /// ```
    /// # use softgl::enums::{GL_POSITION, GL_SHININESS, GL_SPOT_DIRECTION};
    /// # use softgl::state::lighting::LightParam;
    /// assert_eq!(LightParam::count(GL_POSITION), Some(4));
    /// assert_eq!(LightParam::count(GL_SPOT_DIRECTION), Some(3));
    /// assert_eq!(LightParam::count(GL_SHININESS), None); // a material pname
    /// ```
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
    /// ```
    /// # use softgl::enums::{GL_LINEAR_ATTENUATION, GL_SHININESS, GL_SPOT_CUTOFF};
    /// # use softgl::{GlError, state::lighting::LightParam};
    /// let k = LightParam::decode(GL_LINEAR_ATTENUATION, &[0.5]);
    /// assert_eq!(k, Ok(LightParam::LinearAttenuation(0.5)));
    /// assert_eq!(LightParam::decode(GL_LINEAR_ATTENUATION, &[-1.0]), Err(GlError::InvalidValue));
    /// assert!(LightParam::decode(GL_SPOT_CUTOFF, &[f32::NAN]).is_ok()); // NaN passes, as in Mesa
    /// assert_eq!(LightParam::decode(GL_SHININESS, &[1.0]), Err(GlError::InvalidEnum)); // a material pname
    /// ```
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
///
/// ```
/// # use glam::Vec4;
/// # use softgl::state::lighting::LightModelParam;
/// # use softgl::{Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.light_model(LightModelParam::Ambient(Vec4::new(0.0, 0.0, 2.0, 1.0))).unwrap();
/// ctx.light_model(LightModelParam::TwoSide(true)).unwrap();
/// let m = ctx.state().lighting.model;
/// assert_eq!((m.ambient, m.two_side), (Vec4::new(0.0, 0.0, 2.0, 1.0), true)); // not clamped
/// ```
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
    ///
    /// ```
    /// # use softgl::enums::{GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_TWO_SIDE, GL_POSITION};
    /// # use softgl::state::lighting::LightModelParam;
    /// assert_eq!(LightModelParam::count(GL_LIGHT_MODEL_AMBIENT), Some(4));
    /// assert_eq!(LightModelParam::count(GL_LIGHT_MODEL_TWO_SIDE), Some(1));
    /// assert_eq!(LightModelParam::count(GL_POSITION), None);
    /// ```
    pub fn count(pname: u32) -> Option<usize> {
        match pname {
            GL_LIGHT_MODEL_AMBIENT => Some(4),
            GL_LIGHT_MODEL_LOCAL_VIEWER | GL_LIGHT_MODEL_TWO_SIDE | GL_LIGHT_MODEL_COLOR_CONTROL => Some(1),
            _ => None,
        }
    }

    /// Decodes a pname and its values (floats; the colour-control value is the enum converted to float).
    ///
    /// ```
    /// # use softgl::enums::{GL_LIGHT_MODEL_COLOR_CONTROL, GL_LIGHT_MODEL_LOCAL_VIEWER, GL_SEPARATE_SPECULAR_COLOR};
    /// # use softgl::{GlError, state::lighting::LightModelParam};
    /// let c = LightModelParam::decode(GL_LIGHT_MODEL_COLOR_CONTROL, &[GL_SEPARATE_SPECULAR_COLOR as f32]);
    /// assert_eq!(c, Ok(LightModelParam::SeparateSpecular(true)));
    /// let bad = LightModelParam::decode(GL_LIGHT_MODEL_COLOR_CONTROL, &[33273.5]); // not GL_SINGLE_COLOR
    /// assert_eq!(bad, Err(GlError::InvalidEnum));
    /// let lv = LightModelParam::decode(GL_LIGHT_MODEL_LOCAL_VIEWER, &[f32::NAN]);
    /// assert_eq!(lv, Ok(LightModelParam::LocalViewer(true)));
    /// ```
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
