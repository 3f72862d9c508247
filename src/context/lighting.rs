//! Lighting commands (GL 1.5 §2.14): lights, materials, the light model, colour material and their queries,
//! as `Context` methods.

use super::*;
use crate::command::dirty;

impl<C: ColorStorage> Context<C> {
    // ----- lighting (GL 1.5 §2.14) -------------------------------------------------------------------------------

    /// glLight: sets a parameter of light `light` (0-based). Positions are transformed by the current modelview
    /// (w included), spot directions by its upper 3×3, and stored in eye coordinates.
    ///
    /// ```
    /// use glam::{Vec3, Vec4};
    /// use softgl::state::lighting::LightParam;
    /// use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.translate(Vec3::new(0.0, 0.0, -5.0)).unwrap();
    /// // The position is moved to eye coordinates by the modelview current now.
    /// ctx.light(0, LightParam::Position(Vec4::new(1.0, 2.0, 3.0, 1.0))).unwrap();
    /// assert_eq!(ctx.state().lighting.lights[0].position, Vec4::new(1.0, 2.0, -2.0, 1.0));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a light ≥ GL_MAX_LIGHTS; GL_INVALID_OPERATION between glBegin and glEnd. (Range errors
    /// come from `LightParam::decode`.)
    pub fn light(&mut self, light: usize, param: LightParam) -> Result<(), GlError> {
        self.command(dirty::LIGHT, |c| {
            if light >= MAX_LIGHTS {
                return Err(GlError::InvalidEnum);
            }
            // Mesa analyses a dirty modelview for a spot direction (which it moves by the matrix, not its inverse).
            if matches!(param, LightParam::SpotDirection(_)) {
                c.state.matrices.modelview.analyse();
            }
            let mv = *c.state.matrices.modelview.top();
            // Under Precision::Double the f64 modelview moves positions, rounded to f32 once.
            let mv64 = c.state.matrices.modelview.top64().copied();
            let to_eye = |p: Vec4| match mv64 {
                Some(m) => (m * p.as_dvec4()).as_vec4(),
                None => pipeline::transform::transform_point(&mv, p),
            };
            let l = &mut c.state.lighting.lights[light];
            match param {
                LightParam::Ambient(v) => l.ambient = v,
                LightParam::Diffuse(v) => l.diffuse = v,
                LightParam::Specular(v) => l.specular = v,
                LightParam::Position(p) => l.position = to_eye(p),
                LightParam::SpotDirection(d) => l.spot_direction = to_eye(d.extend(0.0)).truncate(),
                // Mesa keeps the old value when the new one compares equal, so −0 over +0 stays +0.
                LightParam::SpotExponent(e) if e.get() != l.spot_exponent => l.spot_exponent = e.get(),
                LightParam::SpotCutoff(c) if c.get() != l.spot_cutoff => l.spot_cutoff = c.get(),
                LightParam::SpotExponent(_) | LightParam::SpotCutoff(_) => {}
                LightParam::ConstantAttenuation(k) => l.attenuation[0] = k,
                LightParam::LinearAttenuation(k) => l.attenuation[1] = k,
                LightParam::QuadraticAttenuation(k) => l.attenuation[2] = k,
            }
            Ok(())
        })
    }

    /// glMaterial: sets a material attribute of `face`. Allowed between glBegin and glEnd, where it takes effect
    /// from the next vertex. An attribute that GL_COLOR_MATERIAL currently tracks is left alone, as Mesa does.
    ///
    /// ```
    /// use glam::Vec4;
    /// use softgl::state::lighting::{Exponent, MaterialParam};
    /// use softgl::{Context, ContextConfig, Face};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.material(Face::FrontAndBack, MaterialParam::Diffuse(Vec4::new(1.0, 0.0, 0.0, 1.0)));
    /// ctx.material(Face::Front, MaterialParam::Shininess(Exponent::new(32.0).unwrap()));
    /// assert_eq!(ctx.state().lighting.materials[1].diffuse, Vec4::new(1.0, 0.0, 0.0, 1.0));
    /// assert_eq!(ctx.state().lighting.materials[1].shininess, 0.0);
    /// ```
    pub fn material(&mut self, face: Face, param: MaterialParam) {
        let l = &mut self.state.lighting;
        let mut which = faces(face);
        for (f, w) in which.iter_mut().enumerate() {
            if *w && l.color_material.overrides(f, &param) {
                *w = false;
            }
            if *w {
                param.apply(&mut l.materials[f]);
            }
        }
        if self.begin.is_some() && which != [false; 2] {
            self.events.push(MaterialEvent { at: self.verts.len() as u32, faces: which, param });
        }
    }

    /// glLightModel.
    ///
    /// ```
    /// use softgl::state::lighting::LightModelParam;
    /// use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.light_model(LightModelParam::TwoSide(true)).unwrap();
    /// ctx.light_model(LightModelParam::SeparateSpecular(true)).unwrap();
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn light_model(&mut self, param: LightModelParam) -> Result<(), GlError> {
        self.command(dirty::LIGHT_MODEL, |c| {
            let m = &mut c.state.lighting.model;
            match param {
                LightModelParam::Ambient(v) => m.ambient = v,
                LightModelParam::LocalViewer(b) => m.local_viewer = b,
                LightModelParam::TwoSide(b) => m.two_side = b,
                LightModelParam::SeparateSpecular(b) => m.separate_specular = b,
            }
            Ok(())
        })
    }

    /// glColorMaterial: which faces and attribute follow the current colour. While GL_COLOR_MATERIAL is enabled
    /// the newly tracked attributes take the current colour at once.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::state::lighting::ColorMaterialMode;
    /// # use softgl::{Capability, Context, ContextConfig, Face};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// let red = Vec4::new(1.0, 0.0, 0.0, 1.0);
    /// ctx.color(red);
    /// ctx.set_enabled(Capability::ColorMaterial, true).unwrap();
    /// ctx.color_material(Face::Front, ColorMaterialMode::Emission).unwrap();
    /// let m = &ctx.state().lighting.materials;
    /// assert_eq!((m[0].emission, m[1].emission), (red, Vec4::W)); // the front face only
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn color_material(&mut self, face: Face, mode: ColorMaterialMode) -> Result<(), GlError> {
        self.command(dirty::COLOR_MATERIAL, |c| {
            let l = &mut c.state.lighting;
            l.color_material.face = face;
            l.color_material.mode = mode;
            if l.color_material.enabled {
                l.color_material.track(c.state.current.color, &mut l.materials);
            }
            Ok(())
        })
    }

    /// glGetLight: the value of `pname` for light `light` (position and spot direction in eye coordinates).
    ///
    /// ```
    /// # use softgl::enums::{GL_DIFFUSE, GL_SPOT_CUTOFF};
    /// # use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// let d: Vec<f32> = ctx.get_light(0, GL_DIFFUSE).unwrap().floats().collect();
    /// assert_eq!(d, vec![1.0; 4]); // GL_LIGHT0 is white
    /// assert_eq!(ctx.get_light(1, GL_SPOT_CUTOFF).unwrap().integers().next(), Some(180));
    /// assert_eq!(ctx.get_light(8, GL_DIFFUSE), Err(GlError::InvalidEnum));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a bad light or pname; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn get_light(&mut self, light: usize, pname: u32) -> Result<crate::query::Value, GlError> {
        self.query(|c| crate::query::light(&c.state, light, pname))
    }

    /// glGetMaterial: the value of `pname` for `face` (GL_FRONT or GL_BACK).
    ///
    /// ```
    /// # use softgl::enums::GL_DIFFUSE;
    /// # use softgl::{Context, ContextConfig, Face, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// let d: Vec<f32> = ctx.get_material(Face::Back, GL_DIFFUSE).unwrap().floats().collect();
    /// assert_eq!(d, vec![0.8, 0.8, 0.8, 1.0]);
    /// assert_eq!(ctx.get_material(Face::FrontAndBack, GL_DIFFUSE), Err(GlError::InvalidEnum));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for GL_FRONT_AND_BACK or a bad pname; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn get_material(&mut self, face: Face, pname: u32) -> Result<crate::query::Value, GlError> {
        self.query(|c| crate::query::material(&c.state, face, pname))
    }
}
