//! Enables (GL 1.5 §2.5, the capability table) and rasterization and per-fragment state (§3.3-§3.5, §4.1):
//! depth function and mask, colour mask, culling, shade model, polygon mode, point size, line width, hints.

use super::*;
use crate::command::dirty;

impl<C: ColorStorage> Context<C> {
    // ----- enables and raster state -------------------------------------------------------------------------------

    /// glEnable / glDisable.
    ///
    /// ```
    /// use softgl::{Capability, Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.set_enabled(Capability::Light(3), true).unwrap();
    /// assert!(ctx.is_enabled(Capability::Light(3)).unwrap());
    /// // A light past GL_MAX_LIGHTS is GL_INVALID_ENUM, as GL_LIGHT0 + 8 is from C.
    /// assert_eq!(ctx.set_enabled(Capability::Light(8), true), Err(softgl::GlError::InvalidEnum));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for `Capability::Light(i)` with i ≥ GL_MAX_LIGHTS; GL_INVALID_OPERATION between glBegin and
    /// glEnd.
    pub fn set_enabled(&mut self, cap: Capability, on: bool) -> Result<(), GlError> {
        // Enabling colour material copies the current colour into the tracked attributes at once.
        self.command(cap.dirty(), |c| {
            // Mesa moves a newly enabled user clip plane to clip space at once (_mesa_update_clip_plane),
            // analysing a dirty projection.
            if let Capability::ClipPlane(i) = cap
                && on
                && !c.state.transform.clip_plane_enabled.get(i as usize).copied().unwrap_or(true)
            {
                c.state.matrices.projection.analyse();
            }
            c.state.set_enabled(cap, on)
        })
    }

    /// glIsEnabled.
    ///
    /// ```
    /// # use softgl::{Capability, Context, ContextConfig, GlError, Primitive};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.is_enabled(Capability::Dither), Ok(true)); // on by default
    /// assert_eq!(ctx.is_enabled(Capability::DepthTest), Ok(false));
    /// ctx.begin(Primitive::Points).unwrap();
    /// assert_eq!(ctx.is_enabled(Capability::Dither), Err(GlError::InvalidOperation));
    /// ctx.end().unwrap();
    /// assert_eq!(ctx.is_enabled(Capability::Light(9)), Err(GlError::InvalidEnum));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a light past GL_MAX_LIGHTS; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn is_enabled(&mut self, cap: Capability) -> Result<bool, GlError> {
        self.query(|c| c.state.is_enabled(cap).ok_or(GlError::InvalidEnum))
    }

    /// glDepthFunc.
    ///
    /// ```
    /// use softgl::{Capability, CompareFunc, Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.set_enabled(Capability::DepthTest, true).unwrap();
    /// ctx.depth_func(CompareFunc::LessEqual).unwrap();
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn depth_func(&mut self, f: CompareFunc) -> Result<(), GlError> {
        self.command(dirty::DEPTH_FUNC, |c| {
            c.state.depth.func = f;
            Ok(())
        })
    }

    /// glDepthMask.
    ///
    /// ```
    /// # use softgl::{ClearMask, Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 4, 4);
    /// ctx.depth_mask(false).unwrap();
    /// ctx.clear(ClearMask::DEPTH).unwrap(); // writes no depth
    /// assert_eq!(ctx.framebuffer().depth[0], 0);
    /// ctx.depth_mask(true).unwrap();
    /// ctx.clear(ClearMask::DEPTH).unwrap();
    /// assert_eq!(ctx.framebuffer().depth[0], 0xFF_FFFF);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn depth_mask(&mut self, write: bool) -> Result<(), GlError> {
        self.command(dirty::DEPTH_MASK, |c| {
            c.state.depth.writemask = write;
            Ok(())
        })
    }

    /// glColorMask.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{ClearMask, Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 4, 4);
    /// ctx.color_mask([true, false, true, true]).unwrap();
    /// ctx.clear_color(Vec4::ONE).unwrap();
    /// ctx.clear(ClearMask::COLOR).unwrap();
    /// assert_eq!(ctx.framebuffer().color[0], [255, 0, 255, 255]);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn color_mask(&mut self, mask: [bool; 4]) -> Result<(), GlError> {
        self.command(dirty::COLOR_MASK, |c| {
            c.state.color_buffer.writemask = mask;
            Ok(())
        })
    }

    /// glAlphaFunc: the alpha test's comparison and reference, clamped to [0, 1] (NaN stays NaN, as Mesa's CLAMP
    /// keeps it; the fragment stage converts it to 8 bits as a colour, NaN → 0).
    ///
    /// ```
    /// # use softgl::{CompareFunc, Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 4, 4);
    /// ctx.alpha_func(CompareFunc::GreaterEqual, 1.5).unwrap();
    /// assert_eq!(ctx.state().color_buffer.alpha_ref, 1.0);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn alpha_func(&mut self, func: CompareFunc, reference: f32) -> Result<(), GlError> {
        self.command(dirty::ALPHA_FUNC, |c| {
            let cb = &mut c.state.color_buffer;
            cb.alpha_func = func;
            cb.alpha_ref = saturate_keep_nan(reference);
            Ok(())
        })
    }

    /// glBlendFuncSeparate (glBlendFunc passes its two factors twice): source and destination factors for
    /// colour, then for alpha.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, state::BlendFactor::*};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 4, 4);
    /// ctx.blend_func_separate([SrcAlpha, OneMinusSrcAlpha, One, Zero]).unwrap();
    /// assert_eq!(ctx.state().color_buffer.blend_func[1], OneMinusSrcAlpha);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn blend_func_separate(&mut self, factors: [BlendFactor; 4]) -> Result<(), GlError> {
        self.command(dirty::BLEND_FUNC, |c| {
            c.state.color_buffer.blend_func = factors;
            Ok(())
        })
    }

    /// glBlendEquationSeparate (glBlendEquation passes its equation twice): the colour and the alpha equations.
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn blend_equation_separate(&mut self, eq: [BlendEquation; 2]) -> Result<(), GlError> {
        self.command(dirty::BLEND_EQUATION, |c| {
            c.state.color_buffer.blend_equation = eq;
            Ok(())
        })
    }

    /// glBlendColor: the constant colour, clamped to [0, 1] (NaN kept) as Mesa keeps the copy it returns and uses for a
    /// fixed-point buffer.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 4, 4);
    /// ctx.blend_color(Vec4::new(-0.5, 2.0, 0.25, 0.7)).unwrap();
    /// assert_eq!(ctx.state().color_buffer.blend_color, Vec4::new(0.0, 1.0, 0.25, 0.7));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn blend_color(&mut self, color: Vec4) -> Result<(), GlError> {
        self.command(dirty::BLEND_COLOR, |c| {
            c.state.color_buffer.blend_color = Vec4::from_array(color.to_array().map(saturate_keep_nan));
            Ok(())
        })
    }

    /// glLogicOp: the op GL_COLOR_LOGIC_OP applies.
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn logic_op(&mut self, op: LogicOp) -> Result<(), GlError> {
        self.command(dirty::LOGIC_OP, |c| {
            c.state.color_buffer.logic_op = op;
            Ok(())
        })
    }

    /// glCullFace.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Capability, Context, ContextConfig, Face, Primitive};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.set_enabled(Capability::CullFace, true).unwrap();
    /// ctx.cull_face(Face::Front).unwrap();
    /// ctx.begin(Primitive::Triangles).unwrap();
    /// for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (0.0, 1.0)] {
    ///     ctx.vertex(Vec4::new(x, y, 0.0, 1.0)); // counter-clockwise: front-facing
    /// }
    /// ctx.end().unwrap();
    /// assert_eq!(ctx.framebuffer().color[4 * 8 + 4], [0; 4]); // culled
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn cull_face(&mut self, face: Face) -> Result<(), GlError> {
        self.command(dirty::CULL_FACE, |c| {
            c.state.polygon.cull_face_mode = face;
            Ok(())
        })
    }

    /// glFrontFace.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Capability, Context, ContextConfig, FrontFace, Primitive};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.set_enabled(Capability::CullFace, true).unwrap(); // culls back faces
    /// ctx.front_face(FrontFace::Clockwise).unwrap();
    /// ctx.begin(Primitive::Triangles).unwrap();
    /// for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (0.0, 1.0)] {
    ///     ctx.vertex(Vec4::new(x, y, 0.0, 1.0)); // counter-clockwise: now a back face
    /// }
    /// ctx.end().unwrap();
    /// assert_eq!(ctx.framebuffer().color[4 * 8 + 4], [0; 4]); // culled
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn front_face(&mut self, dir: FrontFace) -> Result<(), GlError> {
        self.command(dirty::FRONT_FACE, |c| {
            c.state.polygon.front_face = dir;
            Ok(())
        })
    }

    /// glShadeModel.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Context, ContextConfig, Primitive, ShadeModel};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.shade_model(ShadeModel::Flat).unwrap();
    /// ctx.begin(Primitive::Triangles).unwrap();
    /// let (r, g, b) = (Vec4::new(1.0, 0.0, 0.0, 1.0), Vec4::new(0.0, 1.0, 0.0, 1.0), Vec4::new(0.0, 0.0, 1.0, 1.0));
    /// for (x, y, c) in [(-1.0, -1.0, r), (1.0, -1.0, g), (0.0, 1.0, b)] {
    ///     ctx.color(c);
    ///     ctx.vertex(Vec4::new(x, y, 0.0, 1.0));
    /// }
    /// ctx.end().unwrap();
    /// assert_eq!(ctx.framebuffer().color[4 * 8 + 4], [0, 0, 255, 255]); // the last vertex's colour
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd (even when the mode is unchanged).
    pub fn shade_model(&mut self, m: ShadeModel) -> Result<(), GlError> {
        self.command(dirty::SHADE_MODEL, |c| {
            c.state.lighting.shade_model = m;
            Ok(())
        })
    }

    /// glPolygonMode.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, Face, PolygonMode};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.polygon_mode(Face::Back, PolygonMode::Line).unwrap();
    /// assert_eq!(ctx.state().polygon.polygon_mode, [PolygonMode::Fill, PolygonMode::Line]); // [front, back]
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn polygon_mode(&mut self, face: Face, mode: PolygonMode) -> Result<(), GlError> {
        self.command(dirty::POLYGON_MODE, |c| {
            if face != Face::Back {
                c.state.polygon.polygon_mode[0] = mode;
            }
            if face != Face::Front {
                c.state.polygon.polygon_mode[1] = mode;
            }
            Ok(())
        })
    }

    /// glPointSize.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Context, ContextConfig, GlError, Primitive};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.point_size(0.0), Err(GlError::InvalidValue));
    /// ctx.point_size(3.0).unwrap();
    /// ctx.begin(Primitive::Points).unwrap();
    /// ctx.vertex(Vec4::new(0.125, 0.125, 0.0, 1.0)); // the centre of pixel (4, 4)
    /// ctx.end().unwrap();
    /// let fb = ctx.framebuffer();
    /// assert_eq!((fb.color[3 * 8 + 3], fb.color[5 * 8 + 5], fb.color[6 * 8 + 6]), ([255; 4], [255; 4], [0; 4]));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE when size <= 0; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn point_size(&mut self, size: f32) -> Result<(), GlError> {
        self.command(dirty::POINT_SIZE, |c| {
            if size <= 0.0 {
                return Err(GlError::InvalidValue);
            }
            c.state.point.size = size;
            Ok(())
        })
    }

    /// glLineWidth.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError, enums::GL_LINE_WIDTH};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.line_width(-1.0), Err(GlError::InvalidValue));
    /// ctx.line_width(2.5).unwrap();
    /// assert_eq!(ctx.get(GL_LINE_WIDTH).unwrap().floats().next(), Some(2.5));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE when width <= 0; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn line_width(&mut self, width: f32) -> Result<(), GlError> {
        self.command(dirty::LINE_WIDTH, |c| {
            if width <= 0.0 {
                return Err(GlError::InvalidValue);
            }
            c.state.line.width = width;
            Ok(())
        })
    }

    /// glHint.
    ///
    /// ```
    /// # use softgl::enums::{GL_NICEST, GL_PERSPECTIVE_CORRECTION_HINT};
    /// # use softgl::{Context, ContextConfig, HintMode, HintTarget};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.hint(HintTarget::PerspectiveCorrection, HintMode::Nicest).unwrap();
    /// let v = ctx.get(GL_PERSPECTIVE_CORRECTION_HINT).unwrap();
    /// assert_eq!(v.integers().next(), Some(GL_NICEST as i32));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn hint(&mut self, target: HintTarget, mode: HintMode) -> Result<(), GlError> {
        self.command(dirty::HINT, |c| {
            *c.state.hint.get_mut(target) = mode;
            Ok(())
        })
    }

    /// glPolygonOffset: stores the factor and units (GL 1.5 §3.5.5); the plan scales the units by the depth
    /// buffer's resolution.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, enums::GL_POLYGON_OFFSET_UNITS};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.polygon_offset(1.5, -2.0).unwrap();
    /// assert_eq!(ctx.get(GL_POLYGON_OFFSET_UNITS).unwrap().floats().next(), Some(-2.0));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn polygon_offset(&mut self, factor: f32, units: f32) -> Result<(), GlError> {
        self.command(dirty::POLYGON_OFFSET, |c| {
            (c.state.polygon.offset_factor, c.state.polygon.offset_units) = (factor, units);
            Ok(())
        })
    }

    /// glLineStipple: the repeat factor clamped to [1, 256] and the pattern (GL 1.5 §3.4.2).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.line_stipple(1000, 0x0F0F).unwrap();
    /// assert_eq!((ctx.state().line.stipple_repeat, ctx.state().line.stipple_pattern), (256, 0x0F0F));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn line_stipple(&mut self, factor: i32, pattern: u16) -> Result<(), GlError> {
        self.command(dirty::LINE_STIPPLE, |c| {
            (c.state.line.stipple_repeat, c.state.line.stipple_pattern) = (factor.clamp(1, 256), pattern);
            Ok(())
        })
    }

    /// glPolygonStipple, with the bitmap already unpacked: rows bottom first, bit 31 of a row is column 0
    /// (GL 1.5 §3.5.6).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.polygon_stipple([0xAAAA_AAAA; 32]).unwrap();
    /// assert_eq!(ctx.state().polygon_stipple.pattern[31], 0xAAAA_AAAA);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn polygon_stipple(&mut self, pattern: [u32; 32]) -> Result<(), GlError> {
        self.command(dirty::POLYGON_STIPPLE, |c| {
            c.state.polygon_stipple.pattern = pattern;
            Ok(())
        })
    }

    /// glPointParameter (GL 1.4 §3.3): `pname` GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX, GL_POINT_FADE_THRESHOLD_SIZE
    /// (`v[0]`) or GL_POINT_DISTANCE_ATTENUATION (`v`).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError, enums::*};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.point_parameter(GL_POINT_DISTANCE_ATTENUATION, [1.0, 0.5, 0.25]).unwrap();
    /// assert_eq!(ctx.state().point.distance_attenuation, [1.0, 0.5, 0.25]);
    /// assert_eq!(ctx.point_parameter(GL_POINT_SIZE_MIN, [-1.0, 0.0, 0.0]), Err(GlError::InvalidValue));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for another pname; GL_INVALID_VALUE for a negative size or threshold (as Mesa:
    /// `v < 0`, so NaN passes); GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn point_parameter(&mut self, pname: u32, v: [f32; 3]) -> Result<(), GlError> {
        self.command(dirty::POINT_PARAMETER, |c| {
            let p = &mut c.state.point;
            match pname {
                GL_POINT_DISTANCE_ATTENUATION => p.distance_attenuation = v,
                GL_POINT_SIZE_MIN | GL_POINT_SIZE_MAX | GL_POINT_FADE_THRESHOLD_SIZE if v[0] < 0.0 => {
                    return Err(GlError::InvalidValue);
                }
                GL_POINT_SIZE_MIN => p.size_min = v[0],
                GL_POINT_SIZE_MAX => p.size_max = v[0],
                GL_POINT_FADE_THRESHOLD_SIZE => p.fade_threshold = v[0],
                _ => return Err(GlError::InvalidEnum),
            }
            Ok(())
        })
    }

    /// glFog: `pname` with its values `v` (four for GL_FOG_COLOR, else the first), as Mesa's `_mesa_Fogfv`: the
    /// mode and the coordinate source are the value truncated to an enum, the colour is clamped to [0, 1].
    ///
    /// ```
    /// # use softgl::enums::*;
    /// # use softgl::{Context, ContextConfig, GlError, state::FogMode};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.fog(GL_FOG_MODE, [GL_LINEAR as f32, 0.0, 0.0, 0.0]).unwrap();
    /// assert_eq!(ctx.state().fog.mode, FogMode::Linear);
    /// assert_eq!(ctx.fog(GL_FOG_DENSITY, [-1.0; 4]), Err(GlError::InvalidValue));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for an unknown pname, mode or source; GL_INVALID_VALUE for a negative density;
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn fog(&mut self, pname: u32, v: [f32; 4]) -> Result<(), GlError> {
        self.command(dirty::FOG, |c| {
            let f = &mut c.state.fog;
            let as_enum = v[0] as i32 as u32;
            match pname {
                GL_FOG_MODE => f.mode = crate::state::FogMode::try_from(as_enum)?,
                GL_FOG_DENSITY if v[0] < 0.0 => return Err(GlError::InvalidValue),
                GL_FOG_DENSITY => f.density = v[0],
                GL_FOG_START => f.start = v[0],
                GL_FOG_END => f.end = v[0],
                GL_FOG_INDEX => f.index = v[0],
                GL_FOG_COLOR => f.color = Vec4::from_array(v.map(pipeline::saturate)),
                GL_FOG_COORD_SRC => {
                    f.coord_src_is_coord = match as_enum {
                        GL_FOG_COORD => true,
                        GL_FRAGMENT_DEPTH => false,
                        _ => return Err(GlError::InvalidEnum),
                    }
                }
                _ => return Err(GlError::InvalidEnum),
            }
            Ok(())
        })
    }
}

/// Mesa's SATURATE: clamps to [0, 1] with `x < 0 ? 0 : x > 1 ? 1 : x`, so NaN passes through (as `f32::clamp`).
fn saturate_keep_nan(x: f32) -> f32 {
    x.clamp(0.0, 1.0)
}
