//! Texture environment and coordinate generation commands (GL 1.5 §3.8.13, §2.11.4): glTexEnv, glTexGen and
//! their queries, on the active texture unit, as `Context` methods. The arithmetic they configure is in
//! `pipeline::texenv` and `pipeline::texgen`.
//!
//! As Mesa 22 (texenv.c, texgen.c): glTexEnv takes GL_TEXTURE_ENV (the environment, with ARB_texture_env_combine,
//! _dot3, _crossbar, EXT_texture_env_dot3 and ATI_texture_env_combine3's values), GL_TEXTURE_FILTER_CONTROL
//! (GL_TEXTURE_LOD_BIAS) and GL_POINT_SPRITE (GL_COORD_REPLACE); an enum parameter is the float value
//! truncated to an integer; the environment colour is stored clamped (what glGetTexEnv returns with a
//! fixed-point colour buffer). NV_texture_env_combine4, which Mesa exposes on llvmpipe, adds the mode
//! GL_COMBINE4_NV and the fourth source and operand (GL_SOURCE3_RGB_NV … GL_OPERAND3_ALPHA_NV), set and read
//! back whatever the mode, with the same values allowed as for the other three. On the units past the
//! fixed-function ones (GL_TEXTURE8 …) Mesa ignores GL_TEXTURE_ENV (its query writes nothing) and refuses
//! GL_COORD_REPLACE and glTexGen (GL_INVALID_OPERATION); their LOD bias is kept in the record they share.

use super::*;
use crate::command::dirty;
use crate::plan::texenv::{
    GL_COMBINE4_NV, GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT, GL_MODULATE_ADD_ATI, GL_MODULATE_SIGNED_ADD_ATI,
    GL_MODULATE_SUBTRACT_ATI, GL_REPLACE_EXT,
};
use crate::state::texture::{MAX_TEXTURE_UNITS, TexEnv};

/// GL_POINT_SPRITE (ARB_point_sprite, GL 2.0), a glTexEnv target.
pub const GL_POINT_SPRITE: u32 = 0x8861;
/// GL_COORD_REPLACE, glTexEnv's pname for GL_POINT_SPRITE.
pub const GL_COORD_REPLACE: u32 = 0x8862;

/// A value glGetTexEnv or glGetTexGen returns: up to four numbers, and how glGet*iv converts them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexValue {
    /// The numbers (`len` of them).
    pub values: [f64; 4],
    /// How many.
    pub len: usize,
    /// A colour (glGet*iv maps [−1, 1] onto the integers, Mesa's FLOAT_TO_INT), else truncated (a C cast).
    pub normalized: bool,
}

impl TexValue {
    fn one(v: f64) -> TexValue {
        TexValue { values: [v, 0.0, 0.0, 0.0], len: 1, normalized: false }
    }

    fn four(v: [f32; 4], normalized: bool) -> TexValue {
        TexValue { values: v.map(f64::from), len: 4, normalized }
    }

    /// As glGet*fv.
    pub fn floats(&self) -> impl Iterator<Item = f32> + '_ {
        self.values[..self.len].iter().map(|&v| v as f32)
    }

    /// As glGet*dv.
    pub fn doubles(&self) -> impl Iterator<Item = f64> + '_ {
        self.values[..self.len].iter().copied()
    }

    /// As glGet*iv: colours by FLOAT_TO_INT (trunc(v · (2³¹ − 1))), other values truncated as x86's cvttss2si
    /// (out of range and NaN: i32::MIN), as Mesa's C casts.
    pub fn integers(&self) -> impl Iterator<Item = i32> + '_ {
        let n = self.normalized;
        self.values[..self.len].iter().map(move |&v| {
            let v = if n { v * 2147483647.0 } else { v as f32 as f64 };
            if v.is_nan() || v >= 2147483648.0 || v <= -2147483649.0 { i32::MIN } else { v as i32 }
        })
    }
}

/// The combiner function a GL_COMBINE_RGB (`rgb`) or GL_COMBINE_ALPHA value may name (the dot3 ones only for RGB).
fn combine_ok(v: u32, rgb: bool) -> bool {
    match v {
        GL_REPLACE | GL_MODULATE | GL_ADD | GL_ADD_SIGNED | GL_INTERPOLATE | GL_SUBTRACT => true,
        GL_MODULATE_ADD_ATI | GL_MODULATE_SIGNED_ADD_ATI | GL_MODULATE_SUBTRACT_ATI => true,
        GL_DOT3_RGB | GL_DOT3_RGBA | GL_DOT3_RGB_EXT | GL_DOT3_RGBA_EXT => rgb,
        _ => false,
    }
}

/// Whether `v` is a combiner source: GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS, GL_TEXTUREn of an
/// existing unit, GL_ZERO, GL_ONE.
fn source_ok(v: u32) -> bool {
    matches!(v, GL_TEXTURE | GL_CONSTANT | GL_PRIMARY_COLOR | GL_PREVIOUS | GL_ZERO | GL_ONE)
        || (GL_TEXTURE0..GL_TEXTURE0 + MAX_TEXTURE_UNITS as u32).contains(&v)
}

/// The index (term, RGB 0 / alpha 1) of a GL_SOURCEn_* or GL_OPERANDn_* pname relative to `base_rgb` and
/// `base_alpha` (GL_SOURCE0_RGB, GL_SOURCE0_ALPHA or the operands'), n up to 3 (NV_texture_env_combine4's
/// GL_SOURCE3_RGB_NV … follow the others).
fn term(pname: u32, base_rgb: u32, base_alpha: u32) -> Option<(usize, usize)> {
    if (base_rgb..base_rgb + 4).contains(&pname) {
        Some(((pname - base_rgb) as usize, 0))
    } else if (base_alpha..base_alpha + 4).contains(&pname) {
        Some(((pname - base_alpha) as usize, 1))
    } else {
        None
    }
}

/// Sets `pname` of a fixed-function unit's environment (glTexEnv(GL_TEXTURE_ENV, ...)); `e` is `v[0]` as an enum.
fn set_env(env: &mut TexEnv, pname: u32, e: u32, v: [f32; 4]) -> Result<(), GlError> {
    match pname {
        GL_TEXTURE_ENV_MODE => {
            env.mode = match e {
                GL_MODULATE | GL_BLEND | GL_DECAL | GL_REPLACE | GL_ADD | GL_COMBINE | GL_COMBINE4_NV => e,
                GL_REPLACE_EXT => GL_REPLACE,
                _ => return Err(GlError::InvalidEnum),
            }
        }
        // Mesa's CLAMP: NaN is kept (the shader's saturate then makes it 0).
        GL_TEXTURE_ENV_COLOR => env.color = v.map(|x| x.clamp(0.0, 1.0)),
        GL_COMBINE_RGB | GL_COMBINE_ALPHA => {
            let rgb = pname == GL_COMBINE_RGB;
            if !combine_ok(e, rgb) {
                return Err(GlError::InvalidEnum);
            }
            env.combine[!rgb as usize] = e;
        }
        GL_RGB_SCALE | GL_ALPHA_SCALE => {
            if v[0] != 1.0 && v[0] != 2.0 && v[0] != 4.0 {
                return Err(GlError::InvalidValue);
            }
            env.scale[(pname == GL_ALPHA_SCALE) as usize] = v[0];
        }
        _ => {
            if let Some((k, a)) = term(pname, GL_SOURCE0_RGB, GL_SOURCE0_ALPHA) {
                if !source_ok(e) {
                    return Err(GlError::InvalidEnum);
                }
                env.source[a][k] = e;
            } else if let Some((k, a)) = term(pname, GL_OPERAND0_RGB, GL_OPERAND0_ALPHA) {
                let ok = match e {
                    GL_SRC_COLOR | GL_ONE_MINUS_SRC_COLOR => a == 0,
                    GL_SRC_ALPHA | GL_ONE_MINUS_SRC_ALPHA => true,
                    _ => false,
                };
                if !ok {
                    return Err(GlError::InvalidEnum);
                }
                env.operand[a][k] = e;
            } else {
                return Err(GlError::InvalidEnum);
            }
        }
    }
    Ok(())
}

impl<C: ColorStorage> Context<C> {
    // ----- texture environment (GL 1.5 §3.8.13) ------------------------------------------------------------------

    /// glTexEnv: sets `pname` of `target` for the active unit from `v` (one value, or four for
    /// GL_TEXTURE_ENV_COLOR; enums as floats, truncated).
    ///
    /// ```
    /// use softgl::enums::*;
    /// use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, [GL_COMBINE as f32, 0.0, 0.0, 0.0]).unwrap();
    /// ctx.tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, [2.0, 0.5, -1.0, 1.0]).unwrap();
    /// let c = ctx.get_tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR).unwrap();
    /// assert_eq!(c.floats().collect::<Vec<_>>(), vec![1.0, 0.5, 0.0, 1.0]); // clamped
    /// assert_eq!(ctx.tex_env(GL_TEXTURE_ENV, GL_RGB_SCALE, [3.0, 0.0, 0.0, 0.0]), Err(GlError::InvalidValue));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for an unknown target or pname or a value that is not one of the pname's enums (a dot3
    /// function for GL_COMBINE_ALPHA); GL_INVALID_VALUE for a scale other than 1, 2 or 4, or GL_COORD_REPLACE
    /// other than GL_TRUE or GL_FALSE; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn tex_env(&mut self, target: u32, pname: u32, v: [f32; 4]) -> Result<(), GlError> {
        self.command(dirty::TEX_ENV, |c| {
            let fixed = c.state.texture.fixed_function();
            let before = *c.state.texture.unit();
            let unit = c.state.texture.unit_mut();
            let e = v[0] as i32 as u32;
            match target {
                // Mesa ignores the environment of the units past the fixed-function ones.
                GL_TEXTURE_ENV if !fixed => return Ok(()),
                GL_TEXTURE_ENV => {}
                GL_TEXTURE_FILTER_CONTROL if pname == GL_TEXTURE_LOD_BIAS => {
                    unit.lod_bias = v[0];
                    c.state.texture.note_change(before != *c.state.texture.unit());
                    return Ok(());
                }
                GL_POINT_SPRITE if pname == GL_COORD_REPLACE && !fixed => return Err(GlError::InvalidOperation),
                // The point group's, not the unit's (state/mod.rs: `PointAttrib::coord_replace`).
                GL_POINT_SPRITE if pname == GL_COORD_REPLACE => {
                    c.state.point.coord_replace[c.state.texture.active] = match v[0] as i32 {
                        0 => false,
                        1 => true,
                        _ => return Err(GlError::InvalidValue),
                    };
                    return Ok(());
                }
                _ => return Err(GlError::InvalidEnum),
            }
            let r = set_env(&mut unit.env, pname, e, v);
            c.state.texture.note_change(before != *c.state.texture.unit());
            r
        })
    }

    /// glGetTexEnv: `pname` of `target` for the active unit (nothing, no value, for GL_TEXTURE_ENV on the units
    /// past the fixed-function ones, as Mesa leaves the caller's memory untouched there).
    ///
    /// # Errors
    /// GL_INVALID_ENUM for an unknown target or pname; GL_INVALID_OPERATION for GL_COORD_REPLACE on a unit past
    /// the fixed-function ones, or between glBegin and glEnd.
    pub fn get_tex_env(&mut self, target: u32, pname: u32) -> Result<TexValue, GlError> {
        self.query(|c| {
            let fixed = c.state.texture.fixed_function();
            let unit = c.state.texture.unit();
            let env = &unit.env;
            match target {
                GL_TEXTURE_ENV if !fixed => return Ok(TexValue { values: [0.0; 4], len: 0, normalized: false }),
                GL_TEXTURE_ENV => {}
                GL_TEXTURE_FILTER_CONTROL if pname == GL_TEXTURE_LOD_BIAS => {
                    return Ok(TexValue::one(unit.lod_bias as f64));
                }
                GL_POINT_SPRITE if pname == GL_COORD_REPLACE && !fixed => return Err(GlError::InvalidOperation),
                GL_POINT_SPRITE if pname == GL_COORD_REPLACE => {
                    return Ok(TexValue::one(c.state.point.coord_replace[c.state.texture.active] as u8 as f64));
                }
                _ => return Err(GlError::InvalidEnum),
            }
            let e = |v: u32| Ok(TexValue::one(v as f64));
            match pname {
                GL_TEXTURE_ENV_MODE => e(env.mode),
                GL_TEXTURE_ENV_COLOR => Ok(TexValue::four(env.color, true)),
                GL_COMBINE_RGB => e(env.combine[0]),
                GL_COMBINE_ALPHA => e(env.combine[1]),
                GL_RGB_SCALE => Ok(TexValue::one(env.scale[0] as f64)),
                GL_ALPHA_SCALE => Ok(TexValue::one(env.scale[1] as f64)),
                _ => {
                    if let Some((k, a)) = term(pname, GL_SOURCE0_RGB, GL_SOURCE0_ALPHA) {
                        e(env.source[a][k])
                    } else if let Some((k, a)) = term(pname, GL_OPERAND0_RGB, GL_OPERAND0_ALPHA) {
                        e(env.operand[a][k])
                    } else {
                        Err(GlError::InvalidEnum)
                    }
                }
            }
        })
    }

    // ----- texture coordinate generation (GL 1.5 §2.11.4) --------------------------------------------------------

    /// glTexGen: sets `pname` of coordinate `coord` (GL_S, GL_T, GL_R, GL_Q) for the active unit:
    /// GL_TEXTURE_GEN_MODE (`v[0]` truncated to an enum), GL_OBJECT_PLANE, or GL_EYE_PLANE (stored times the
    /// inverse of the current modelview, as Mesa: the plane given as a row vector times M⁻¹).
    ///
    /// ```
    /// use glam::Vec3;
    /// use softgl::enums::*;
    /// use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.translate(Vec3::new(0.0, 0.0, -2.0)).unwrap();
    /// ctx.tex_gen(GL_S, GL_EYE_PLANE, [0.0, 0.0, 1.0, 0.0]).unwrap();
    /// let p = ctx.get_tex_gen(GL_S, GL_EYE_PLANE).unwrap();
    /// assert_eq!(p.floats().collect::<Vec<_>>(), vec![0.0, 0.0, 1.0, 2.0]);
    /// let sphere = [GL_SPHERE_MAP as f32, 0.0, 0.0, 0.0];
    /// assert_eq!(ctx.tex_gen(GL_R, GL_TEXTURE_GEN_MODE, sphere), Err(GlError::InvalidEnum));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for an unknown coordinate, pname or mode, GL_SPHERE_MAP for R or Q, GL_REFLECTION_MAP or
    /// GL_NORMAL_MAP for Q; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn tex_gen(&mut self, coord: u32, pname: u32, v: [f32; 4]) -> Result<(), GlError> {
        self.command(dirty::TEX_GEN, |c| {
            let i = coord.wrapping_sub(GL_S) as usize;
            if i >= 4 {
                return Err(GlError::InvalidEnum);
            }
            if !c.state.texture.fixed_function() {
                return Err(GlError::InvalidOperation);
            }
            // Mesa analyses a dirty modelview for an eye plane (its inverse is the identity when singular).
            let inverse = (pname == GL_EYE_PLANE).then(|| c.state.matrices.modelview.inverse());
            let before = *c.state.texture.unit();
            let g = &mut c.state.texture.unit_mut().texgen[i];
            match pname {
                GL_TEXTURE_GEN_MODE => {
                    let mode = v[0] as i32 as u32;
                    let ok = match mode {
                        GL_OBJECT_LINEAR | GL_EYE_LINEAR => true,
                        GL_SPHERE_MAP => i < 2,
                        GL_REFLECTION_MAP | GL_NORMAL_MAP => i < 3,
                        _ => false,
                    };
                    if !ok {
                        return Err(GlError::InvalidEnum);
                    }
                    g.mode = mode;
                }
                GL_OBJECT_PLANE => g.object_plane = v,
                GL_EYE_PLANE => {
                    g.eye_plane = crate::state::matrix::plane_times(v, &inverse.unwrap_or(glam::Mat4::IDENTITY));
                }
                _ => return Err(GlError::InvalidEnum),
            }
            c.state.texture.note_change(before != *c.state.texture.unit());
            Ok(())
        })
    }

    /// glGetTexGen: `pname` of coordinate `coord` for the active unit (the eye plane as stored).
    ///
    /// # Errors
    /// GL_INVALID_ENUM for an unknown coordinate or pname; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn get_tex_gen(&mut self, coord: u32, pname: u32) -> Result<TexValue, GlError> {
        self.query(|c| {
            let i = coord.wrapping_sub(GL_S) as usize;
            if !c.state.texture.fixed_function() {
                return Err(GlError::InvalidOperation);
            }
            let g = c.state.texture.units[c.state.texture.active_index()].texgen.get(i).ok_or(GlError::InvalidEnum)?;
            match pname {
                GL_TEXTURE_GEN_MODE => Ok(TexValue::one(g.mode as f64)),
                GL_OBJECT_PLANE => Ok(TexValue::four(g.object_plane, false)),
                GL_EYE_PLANE => Ok(TexValue::four(g.eye_plane, false)),
                _ => Err(GlError::InvalidEnum),
            }
        })
    }
}
