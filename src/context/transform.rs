//! Coordinate transformations (GL 1.5 §2.11): the matrix stacks, the viewport and the depth range, and the
//! scissor box (§4.1.2), as `Context` methods.

use super::*;
use crate::command::dirty;
use crate::state::matrix::flags;

impl<C: ColorStorage> Context<C> {
    // ----- matrices (GL 1.5 §2.11.2) ----------------------------------------------------------------------------

    /// glMatrixMode.
    ///
    /// ```
    /// use softgl::{Context, ContextConfig, MatrixMode};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.matrix_mode(MatrixMode::Projection).unwrap();
    /// ctx.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0).unwrap();
    /// assert_eq!(ctx.state().transform.matrix_mode, MatrixMode::Projection);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn matrix_mode(&mut self, mode: MatrixMode) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            c.state.transform.matrix_mode = mode;
            Ok(())
        })
    }

    /// Changes the current matrix with `f`, recording Mesa's `flags` for it (`MatrixStack::multiplied`), and its
    /// f64 copy (if kept) with `f64`.
    fn edit_matrix(
        &mut self,
        dirty: Dirty,
        flags: u32,
        f: impl FnOnce(&mut Mat4),
        f64: impl FnOnce(&mut DMat4),
    ) -> Result<(), GlError> {
        self.command(dirty, |c| {
            let stack = c.state.current_matrix();
            f(stack.top_mut());
            stack.edit64(f64);
            stack.multiplied(flags);
            Ok(())
        })
    }

    /// Multiplies the current matrix by `b` (glOrtho, glRotate, glFrustum), described by Mesa's `flags`, as
    /// Mesa's `matrix_multf` does: the flags join first, then the product is the affine one (`mul_affine`) while
    /// the flags are all affine, the full one otherwise; its f64 copy by `b64`.
    fn mult_typed(&mut self, b: Mat4, flags: u32, b64: impl FnOnce() -> DMat4) {
        let stack = self.state.current_matrix();
        stack.multiplied(flags);
        let product =
            if stack.is_general() { matrix::mul(stack.top(), &b) } else { matrix::mul_affine(stack.top(), &b) };
        *stack.top_mut() = product;
        stack.edit64(|m| *m *= b64());
    }

    /// Mesa's analysis of the matrices when it validates state (`_mesa_update_state`: glBegin, the array draws,
    /// glReadPixels, a draw): the modelview, the texture matrices of the units with coordinates, and the
    /// projection when a user clip plane is on (its inverse moves the planes to clip space); each only when
    /// dirty. Not while a list is compiled (nothing executes).
    #[inline]
    pub(crate) fn analyse_matrices(&mut self) {
        // Every matrix command marks TRANSFORM, which stays until the draw that rebuilds the plan (after this
        // analysis): without it no matrix is dirty.
        if !self.dirty.any(Dirty::TRANSFORM) || self.lists.mode() == u32::from(super::lists::ListMode::Compile) {
            return;
        }
        let m = &mut self.state.matrices;
        m.modelview.analyse();
        m.texture[..crate::state::MAX_TEXTURE_COORDS].iter_mut().for_each(|t| t.analyse());
        if self.state.transform.clip_plane_enabled.contains(&true) {
            m.projection.analyse();
        }
    }

    /// glLoadIdentity.
    ///
    /// ```
    /// # use glam::{Mat4, Vec3};
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.translate(Vec3::new(1.0, 2.0, 3.0)).unwrap();
    /// ctx.load_identity().unwrap();
    /// assert_eq!(*ctx.state().matrices.modelview.top(), Mat4::IDENTITY);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn load_identity(&mut self) -> Result<(), GlError> {
        self.command(dirty::LOAD_IDENTITY, |c| {
            let stack = c.state.current_matrix();
            *stack.top_mut() = Mat4::IDENTITY;
            stack.edit64(|m| *m = DMat4::IDENTITY);
            stack.identity_loaded();
            Ok(())
        })
    }

    /// glLoadMatrix: replaces the current matrix with `m` (column-major).
    ///
    /// ```
    /// # use glam::{Mat4, Vec3};
    /// # use softgl::{Context, ContextConfig, enums::GL_MODELVIEW_MATRIX};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.load_matrix(Mat4::from_translation(Vec3::new(4.0, 5.0, 6.0))).unwrap();
    /// // Column-major: the translation is in elements 12, 13, 14.
    /// let m: Vec<f32> = ctx.get(GL_MODELVIEW_MATRIX).unwrap().floats().collect();
    /// assert_eq!(&m[12..], &[4.0, 5.0, 6.0, 1.0]);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn load_matrix(&mut self, m: impl Into<MatrixArg>) -> Result<(), GlError> {
        let m = m.into();
        self.command(dirty::LOAD_MATRIX, |c| {
            let stack = c.state.current_matrix();
            stack.edit64(|t| *t = m.double);
            // Mesa skips loading the matrix that is already current, compared bit for bit (its type flags stay).
            if !matrix::same_bits(stack.top(), &m.single) {
                *stack.top_mut() = m.single;
                stack.loaded();
            }
            Ok(())
        })
    }

    /// glMultMatrix: current = current · m.
    ///
    /// ```
    /// # use glam::{Mat4, Vec3, Vec4};
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.load_matrix(Mat4::from_scale(Vec3::splat(2.0))).unwrap();
    /// ctx.mult_matrix(Mat4::from_translation(Vec3::X)).unwrap();
    /// // current · m: the translation happens first, then the scale.
    /// assert_eq!(*ctx.state().matrices.modelview.top() * Vec4::W, Vec4::new(2.0, 0.0, 0.0, 1.0));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn mult_matrix(&mut self, m: impl Into<MatrixArg>) -> Result<(), GlError> {
        let m = m.into();
        self.command(dirty::MULT_MATRIX, |c| {
            let stack = c.state.current_matrix();
            // Mesa skips a multiplication by the identity (its type flags stay); so does the f64 copy.
            if m.double != DMat4::IDENTITY {
                stack.edit64(|t| *t *= m.double);
            }
            if !matrix::same_bits(&m.single, &Mat4::IDENTITY) {
                *stack.top_mut() = matrix::mul(stack.top(), &m.single);
                stack.multiplied(flags::GENERAL | flags::DIRTY_FLAGS);
            }
            Ok(())
        })
    }

    /// glPushMatrix.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// for _ in 0..31 {
    ///     ctx.push_matrix().unwrap();
    /// }
    /// // The modelview stack holds 32 matrices.
    /// assert_eq!(ctx.push_matrix(), Err(GlError::StackOverflow));
    /// assert_eq!(ctx.state().matrices.modelview.depth(), 32);
    /// ```
    ///
    /// # Errors
    /// GL_STACK_OVERFLOW when the current stack is full; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn push_matrix(&mut self) -> Result<(), GlError> {
        self.command(dirty::PUSH_MATRIX, |c| c.state.current_matrix().push())
    }

    /// glPopMatrix.
    ///
    /// ```
    /// # use glam::{Mat4, Vec3};
    /// # use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.pop_matrix(), Err(GlError::StackUnderflow));
    /// ctx.push_matrix().unwrap();
    /// ctx.translate(Vec3::X).unwrap();
    /// ctx.pop_matrix().unwrap();
    /// assert_eq!(*ctx.state().matrices.modelview.top(), Mat4::IDENTITY);
    /// ```
    ///
    /// # Errors
    /// GL_STACK_UNDERFLOW when the current stack holds one matrix; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn pop_matrix(&mut self) -> Result<(), GlError> {
        self.command(dirty::POP_MATRIX, |c| c.state.current_matrix().pop())
    }

    /// glTranslate.
    ///
    /// ```
    /// use glam::{Vec3, Vec4};
    /// use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.translate(Vec3::new(1.0, 2.0, 3.0)).unwrap();
    /// let m = *ctx.state().matrices.modelview.top();
    /// assert_eq!(m * Vec4::W, Vec4::new(1.0, 2.0, 3.0, 1.0));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn translate(&mut self, v: impl Into<DVec3>) -> Result<(), GlError> {
        let v = v.into();
        let s = v.as_vec3();
        // The f64 copy changes as the f32 matrix does: only the last column (no inf · 0 from a full product).
        self.edit_matrix(
            dirty::TRANSLATE,
            flags::TRANSLATION,
            |m| matrix::translate(m, s.x, s.y, s.z),
            |m| m.w_axis += m.x_axis * v.x + m.y_axis * v.y + m.z_axis * v.z,
        )
    }

    /// glScale.
    ///
    /// ```
    /// # use glam::{Vec3, Vec4};
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.scale(Vec3::new(2.0, 3.0, 4.0)).unwrap();
    /// let m = *ctx.state().matrices.modelview.top();
    /// assert_eq!(m * Vec4::ONE, Vec4::new(2.0, 3.0, 4.0, 1.0));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn scale(&mut self, v: impl Into<DVec3>) -> Result<(), GlError> {
        let v = v.into();
        let s = v.as_vec3();
        // Column by column, as the f32 matrix.
        // Mesa: a uniform scale when the factors agree within 1e-8.
        let uniform = (s.x - s.y).abs() < 1e-8 && (s.x - s.z).abs() < 1e-8;
        self.edit_matrix(
            dirty::SCALE,
            if uniform { flags::UNIFORM_SCALE } else { flags::GENERAL_SCALE },
            |m| matrix::scale(m, s.x, s.y, s.z),
            |m| (m.x_axis, m.y_axis, m.z_axis) = (m.x_axis * v.x, m.y_axis * v.y, m.z_axis * v.z),
        )
    }

    /// glClipPlane: user clip plane `plane` (0-based) is `equation` (converted to f32, as Mesa keeps it) times
    /// the inverse of the current modelview (Mesa's inverse, `MatrixStack::inverse`; the identity when singular): the
    /// plane in eye coordinates, which glGetClipPlane returns.
    ///
    /// ```
    /// use glam::Vec3;
    /// use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.translate(Vec3::new(0.0, 0.0, -2.0)).unwrap();
    /// ctx.clip_plane(0, [0.0, 0.0, 1.0, 0.0]).unwrap(); // z ≥ 0 in object space is z ≥ −2 in eye space
    /// assert_eq!(ctx.get_clip_plane(0), Ok([0.0, 0.0, 1.0, 2.0]));
    /// assert_eq!(ctx.clip_plane(8, [0.0; 4]), Err(GlError::InvalidEnum));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a plane past GL_MAX_CLIP_PLANES; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn clip_plane(&mut self, plane: usize, equation: [f64; 4]) -> Result<(), GlError> {
        self.command(dirty::CLIP_PLANE, |c| {
            if plane >= crate::state::MAX_CLIP_PLANES {
                return Err(GlError::InvalidEnum);
            }
            // Mesa analyses a dirty modelview here (its inverse is the identity when singular).
            let inv = c.state.matrices.modelview.inverse();
            c.state.transform.clip_planes[plane] = matrix::plane_times(equation.map(|x| x as f32), &inv);
            // An enabled plane is moved to clip space at once in Mesa, which analyses a dirty projection.
            if c.state.transform.clip_plane_enabled[plane] {
                c.state.matrices.projection.analyse();
            }
            Ok(())
        })
    }

    /// glGetClipPlane: user clip plane `plane` (0-based) in eye coordinates.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a plane past GL_MAX_CLIP_PLANES; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn get_clip_plane(&mut self, plane: usize) -> Result<[f64; 4], GlError> {
        self.query(|c| {
            let p = c.state.transform.clip_planes.get(plane).ok_or(GlError::InvalidEnum)?;
            Ok(p.map(f64::from))
        })
    }

    /// glRotate: `angle` degrees about `axis`.
    ///
    /// ```
    /// use glam::{Vec3, Vec4};
    /// use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.rotate(90.0, Vec3::Z).unwrap();
    /// let p = *ctx.state().matrices.modelview.top() * Vec4::X;
    /// // cos 90° in f32 is -4.37e-8, as in Mesa.
    /// assert!(p.x.abs() < 1e-7 && p.y == 1.0);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn rotate(&mut self, angle: impl Into<f64>, axis: impl Into<DVec3>) -> Result<(), GlError> {
        let (angle64, axis64) = (angle.into(), axis.into());
        let (angle, axis) = (angle64 as f32, axis64.as_vec3());
        self.command(dirty::ROTATE, |c| {
            // Mesa leaves the matrix (and its flags) alone for a zero angle or an axis too short to normalise.
            if angle != 0.0 && !matrix::rotation_is_identity(axis.x, axis.y, axis.z) {
                let m = matrix::rotate(angle, axis.x, axis.y, axis.z);
                c.mult_typed(m, flags::ROTATION, || matrix::rotate64(angle64, axis64));
            }
            Ok(())
        })
    }

    /// glOrtho. The arguments are cast to f32 before they are checked, as Mesa does.
    ///
    /// ```
    /// use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// // 1 and 1 + 1e-9 are the same float: an empty box.
    /// assert_eq!(ctx.ortho(1.0, 1.0 + 1e-9, 0.0, 1.0, 0.0, 1.0), Err(GlError::InvalidValue));
    /// assert_eq!(ctx.get_error(), Some(GlError::InvalidValue));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE when left == right, bottom == top or near == far (after the cast; under
    /// `Precision::Double`, as given); GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Result<(), GlError> {
        let exact = || DMat4::orthographic_rh_gl(l, r, b, t, n, f);
        // Under Precision::Double the planes are checked as given (a box 1e8 from the origin is not empty).
        let invalid64 = matrix::ortho_invalid([l, r, b, t, n, f]);
        let (l, r, b, t, n, f) = (l as f32, r as f32, b as f32, t as f32, n as f32, f as f32);
        self.command(dirty::ORTHO, |c| {
            let invalid = match c.precision {
                Precision::Single => matrix::ortho_invalid([l, r, b, t, n, f]),
                Precision::Double => invalid64,
            };
            if invalid {
                return Err(GlError::InvalidValue);
            }
            c.mult_typed(matrix::ortho(l, r, b, t, n, f), flags::GENERAL_SCALE | flags::TRANSLATION, exact);
            Ok(())
        })
    }

    /// glFrustum. The arguments are cast to f32 before they are checked, as Mesa does.
    ///
    /// ```
    /// use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0), Err(GlError::InvalidValue));
    /// ctx.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE when near <= 0, far <= 0, left == right, bottom == top or near == far (after the cast;
    /// under `Precision::Double`, as given); GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Result<(), GlError> {
        let exact = DMat4::frustum_rh_gl(l, r, b, t, n, f);
        let invalid64 = matrix::frustum_invalid([l, r, b, t, n, f]);
        let (l, r, b, t, n, f) = (l as f32, r as f32, b as f32, t as f32, n as f32, f as f32);
        self.command(dirty::FRUSTUM, |c| {
            let invalid = match c.precision {
                Precision::Single => matrix::frustum_invalid([l, r, b, t, n, f]),
                Precision::Double => invalid64,
            };
            if invalid {
                return Err(GlError::InvalidValue);
            }
            c.mult_typed(matrix::frustum(l, r, b, t, n, f), flags::PERSPECTIVE, || exact);
            Ok(())
        })
    }

    // ----- viewport and depth range (GL 1.5 §2.11.1) -------------------------------------------------------------

    /// glViewport: position clamped to [-32768, 32767], size to GL_MAX_VIEWPORT_DIMS.
    ///
    /// ```
    /// use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.viewport(100_000, -100_000, 8, 8).unwrap();
    /// let v = ctx.state().viewport.viewport;
    /// assert_eq!((v.x, v.y), (32767, -32768)); // clamped as Mesa
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE for a negative width or height; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32) -> Result<(), GlError> {
        self.command(dirty::VIEWPORT, |c| {
            c.state.viewport.viewport = Viewport::new(x, y, width, height)?;
            Ok(())
        })
    }

    /// glDepthRange: both values clamped to [0, 1]; NaN is stored as 0, as in Mesa.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.depth_range(0.25, 2.0).unwrap();
    /// assert_eq!(ctx.state().viewport.depth_range, [0.25, 1.0]);
    /// ctx.depth_range(-1.0, f64::NAN).unwrap();
    /// assert_eq!(ctx.state().viewport.depth_range, [0.0, 0.0]);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn depth_range(&mut self, near: f64, far: f64) -> Result<(), GlError> {
        self.command(dirty::DEPTH_RANGE, |c| {
            c.state.viewport.depth_range = [clamp01(near) as f32, clamp01(far) as f32];
            Ok(())
        })
    }

    /// glScissor.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Capability, ClearMask, Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 4, 4);
    /// assert_eq!(ctx.scissor(0, 0, -1, 2), Err(GlError::InvalidValue));
    /// ctx.scissor(0, 0, 2, 2).unwrap();
    /// ctx.set_enabled(Capability::ScissorTest, true).unwrap();
    /// ctx.clear_color(Vec4::ONE).unwrap();
    /// ctx.clear(ClearMask::COLOR).unwrap();
    /// let fb = ctx.framebuffer();
    /// assert_eq!((fb.color[1 * 4 + 1], fb.color[2 * 4 + 2]), ([255; 4], [0; 4]));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE for a negative width or height; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32) -> Result<(), GlError> {
        self.command(dirty::SCISSOR, |c| {
            if width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            c.state.scissor.scissor_box = Scissor { x, y, width, height };
            Ok(())
        })
    }
}
