//! The three matrix stacks (GL 1.5 §2.11.2): MODELVIEW (32 deep), PROJECTION (32) and TEXTURE (10), as in Mesa.
//!
//! Matrices are f32 and column-major, as GL stores them. Every product is a full 4x4 float multiply in the order
//! Mesa uses, so that an inf entry spreads NaN to the entries it touches exactly as Mesa's does.
//!
//! A context of `Precision::Double` keeps an f64 copy of every stack entry beside it (`MatrixStack::top64`),
//! changed by the same commands computed in f64 from the arguments as given (glTranslated's doubles are not
//! rounded to float first): the f64 vertex path reads those.

use crate::error::{GlError, gl_enum};
use glam::{DMat4, DVec3, Mat4};

gl_enum! {
    /// The target of matrix commands (glMatrixMode).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError, MatrixMode, enums::{GL_MATRIX_MODE, GL_PROJECTION}};
    /// assert_eq!(MatrixMode::try_from(GL_PROJECTION), Ok(MatrixMode::Projection));
    /// assert_eq!(MatrixMode::try_from(0x1803), Err(GlError::InvalidEnum)); // GL_COLOR (ARB_imaging)
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.matrix_mode(MatrixMode::Texture).unwrap();
    /// let mode = ctx.get(GL_MATRIX_MODE).unwrap().integers().next().unwrap();
    /// assert_eq!(mode as u32, u32::from(MatrixMode::Texture));
    /// ```
    MatrixMode {
        /// GL_MODELVIEW
        ModelView = crate::enums::GL_MODELVIEW,
        /// GL_PROJECTION
        Projection = crate::enums::GL_PROJECTION,
        /// GL_TEXTURE
        Texture = crate::enums::GL_TEXTURE,
    }
}

/// Maximum depth of the modelview stack (GL_MAX_MODELVIEW_STACK_DEPTH).
pub const MAX_MODELVIEW_DEPTH: usize = 32;
/// Maximum depth of the projection stack (GL_MAX_PROJECTION_STACK_DEPTH).
pub const MAX_PROJECTION_DEPTH: usize = 32;
/// Maximum depth of the texture stack (GL_MAX_TEXTURE_STACK_DEPTH).
pub const MAX_TEXTURE_DEPTH: usize = 10;

/// One matrix stack. Never empty: the top is the current matrix.
///
/// Each entry also carries Mesa's type flags, which decide how glOrtho and glRotate multiply (see `mul_affine`):
/// `general` is set by glLoadMatrix, glMultMatrix and glFrustum and recomputed (general unless the last row is
/// (0, 0, 0, 1)) when a draw analyses a matrix whose type is `dirty`. Every matrix command but glLoadIdentity
/// makes the type dirty; glLoadIdentity keeps the flags and clears `dirty`, as Mesa's does, so a general matrix
/// reset to the identity stays general until it changes and is drawn with.
///
/// ```
/// # use glam::{Mat4, Vec3};
/// # use softgl::{Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.push_matrix().unwrap();
/// ctx.translate(Vec3::X).unwrap();
/// let stack = &ctx.state().matrices.modelview;
/// assert_eq!(stack.depth(), 2);
/// assert_eq!(*stack.top(), Mat4::from_translation(Vec3::X)); // the entry below is still the identity
/// ```
#[derive(Clone, Debug)]
pub struct MatrixStack {
    entries: Vec<Mat4>,
    flags: Vec<TypeFlags>,
    /// The f64 copies of `entries` (same length), or empty when the context does not keep them.
    precise: Vec<DMat4>,
    max: usize,
}

/// A matrix as the matrix commands take it: the f32 matrix Mesa's stack gets and the f64 one a
/// `Precision::Double` stack gets. From a `Mat4` the f64 matrix is its exact widening; from a `DMat4` the f32
/// matrix is its rounding, as glLoadMatrixd / glMultMatrixd convert.
///
/// ```
/// use glam::{DMat4, DVec3};
/// use softgl::state::matrix::MatrixArg;
/// let m = MatrixArg::from(DMat4::from_translation(DVec3::new(1e8 + 1.0, 0.0, 0.0)));
/// assert_eq!(m.single.w_axis.x, 1e8); // the float nearest 1e8 + 1
/// assert_eq!(m.double.w_axis.x, 1e8 + 1.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MatrixArg {
    /// The f32 matrix (Mesa's).
    pub single: Mat4,
    /// The f64 matrix.
    pub double: DMat4,
}

impl From<Mat4> for MatrixArg {
    fn from(m: Mat4) -> Self {
        MatrixArg { single: m, double: m.as_dmat4() }
    }
}

impl From<DMat4> for MatrixArg {
    fn from(m: DMat4) -> Self {
        MatrixArg { single: m.as_mat4(), double: m }
    }
}

/// Mesa's matrix type flags that matter here.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct TypeFlags {
    general: bool,
    dirty: bool,
}

impl MatrixStack {
    fn new(max: usize, precise: bool) -> Self {
        let precise = if precise { vec![DMat4::IDENTITY] } else { Vec::new() };
        MatrixStack { entries: vec![Mat4::IDENTITY], flags: vec![TypeFlags::default()], precise, max }
    }

    /// The f64 copy of the current matrix, when the context keeps one (`Precision::Double`).
    ///
    /// ```
    /// # use glam::DVec3;
    /// # use softgl::{Context, ContextConfig, Precision};
    /// let mut ctx = Context::with_size(ContextConfig { precision: Precision::Double, ..Default::default() }, 4, 4);
    /// ctx.translate(DVec3::new(0.1, 0.0, 0.0)).unwrap();
    /// let mv = &ctx.state().matrices.modelview;
    /// assert_eq!(mv.top64().unwrap().w_axis.x, 0.1); // the double, unrounded
    /// assert_eq!(mv.top().w_axis.x, 0.1f32);
    /// assert!(Context::with_size(ContextConfig::default(), 4, 4).state().matrices.modelview.top64().is_none());
    /// ```
    pub fn top64(&self) -> Option<&DMat4> {
        self.precise.last()
    }

    /// Applies `f` to the f64 copy of the current matrix, when there is one.
    ///
    /// ```
    /// # use glam::DMat4;
    /// # use softgl::state::Matrices;
    /// let mut m = Matrices::new(true);
    /// m.modelview.edit64(|t| *t = DMat4::from_scale(glam::DVec3::splat(2.0)));
    /// assert_eq!(m.modelview.top64().unwrap().x_axis.x, 2.0);
    /// assert_eq!(m.modelview.top().x_axis.x, 1.0); // the f32 matrix is not touched
    /// ```
    pub fn edit64(&mut self, f: impl FnOnce(&mut DMat4)) {
        if let Some(m) = self.precise.last_mut() {
            f(m);
        }
    }

    /// The current (top) matrix.
    ///
    /// ```
    /// # use glam::{Mat4, Vec3};
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(*ctx.state().matrices.projection.top(), Mat4::IDENTITY);
    /// ctx.scale(Vec3::splat(2.0)).unwrap();
    /// assert_eq!(*ctx.state().matrices.modelview.top(), Mat4::from_scale(Vec3::splat(2.0)));
    /// ```
    pub fn top(&self) -> &Mat4 {
        self.entries.last().expect("a matrix stack is never empty")
    }

    /// The current matrix, for changing it.
    ///
    /// ```
    /// # use glam::{Mat4, Vec3};
    /// # use softgl::state::Matrices;
    /// let mut m = Matrices::default();
    /// m.modelview.push().unwrap();
    /// *m.modelview.top_mut() = Mat4::from_scale(Vec3::splat(3.0));
    /// m.modelview.pop().unwrap(); // only the top changed
    /// assert_eq!(*m.modelview.top(), Mat4::IDENTITY);
    /// ```
    pub fn top_mut(&mut self) -> &mut Mat4 {
        self.entries.last_mut().expect("a matrix stack is never empty")
    }

    fn flags_mut(&mut self) -> &mut TypeFlags {
        self.flags.last_mut().expect("a matrix stack is never empty")
    }

    /// Whether the current matrix carries Mesa's general type flag (see the type's doc).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0).unwrap();
    /// assert!(!ctx.state().matrices.modelview.is_general());
    /// ctx.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
    /// assert!(ctx.state().matrices.modelview.is_general());
    /// ```
    pub fn is_general(&self) -> bool {
        self.flags.last().expect("a matrix stack is never empty").general
    }

    /// Records a matrix command: `general` for glLoadMatrix, glMultMatrix and glFrustum; the type becomes dirty.
    ///
    /// ```
    /// # use softgl::state::Matrices;
    /// let mut s = Matrices::default().modelview;
    /// s.touched(false);
    /// assert!(!s.is_general());
    /// s.touched(true);
    /// s.touched(false); // the general flag stays until a draw analyses the matrix
    /// assert!(s.is_general());
    /// ```
    pub fn touched(&mut self, general: bool) {
        let f = self.flags_mut();
        f.general |= general;
        f.dirty = true;
    }

    /// Records glLoadIdentity: the type flags stay, and are no longer dirty.
    ///
    /// ```
    /// # use softgl::state::Matrices;
    /// let mut s = Matrices::default().modelview;
    /// s.touched(true);
    /// s.identity_loaded();
    /// s.analyse(); // no longer dirty: not re-analysed
    /// assert!(s.is_general()); // still general, as in Mesa
    /// ```
    pub fn identity_loaded(&mut self) {
        self.flags_mut().dirty = false;
    }

    /// Mesa's analysis of the current matrix at a draw: a dirty type is recomputed, general unless affine with
    /// an invertible upper 3×3 (Mesa's singular flag also forces the full product).
    ///
    /// ```
    /// # use softgl::state::{Matrices, matrix};
    /// let mut s = Matrices::default().modelview;
    /// s.touched(true);
    /// s.analyse(); // the identity is affine and invertible
    /// assert!(!s.is_general());
    /// matrix::scale(s.top_mut(), 1.0, 0.0, 1.0);
    /// s.touched(false);
    /// s.analyse(); // a singular upper 3x3
    /// assert!(s.is_general());
    /// ```
    pub fn analyse(&mut self) {
        let top = self.top();
        let affine = top.row(3) == glam::Vec4::new(0.0, 0.0, 0.0, 1.0);
        let singular = glam::Mat3::from_mat4(*top).determinant() == 0.0;
        let f = self.flags_mut();
        if f.dirty {
            *f = TypeFlags { general: !affine || singular, dirty: false };
        }
    }

    /// Number of matrices on the stack (GL_*_STACK_DEPTH), at least 1.
    ///
    /// ```
    /// # use softgl::state::Matrices;
    /// let mut m = Matrices::default();
    /// assert_eq!(m.projection.depth(), 1);
    /// m.projection.push().unwrap();
    /// assert_eq!(m.projection.depth(), 2);
    /// ```
    pub fn depth(&self) -> usize {
        self.entries.len()
    }

    /// The deepest this stack can be.
    ///
    /// ```
    /// # use softgl::state::Matrices;
    /// let m = Matrices::default();
    /// assert_eq!((m.modelview.max_depth(), m.projection.max_depth(), m.texture[0].max_depth()), (32, 32, 10));
    /// ```
    pub fn max_depth(&self) -> usize {
        self.max
    }

    /// glPushMatrix.
    ///
    /// ```
    /// # use softgl::{GlError, state::Matrices};
    /// let mut m = Matrices::default();
    /// for _ in 0..9 {
    ///     m.texture[0].push().unwrap();
    /// }
    /// assert_eq!(m.texture[0].push(), Err(GlError::StackOverflow));
    /// assert_eq!(m.texture[0].depth(), 10);
    /// ```
    ///
    /// # Errors
    /// GL_STACK_OVERFLOW when the stack is full; the stack is unchanged.
    pub fn push(&mut self) -> Result<(), GlError> {
        if self.entries.len() >= self.max {
            return Err(GlError::StackOverflow);
        }
        let top = *self.top();
        let flags = *self.flags.last().expect("a matrix stack is never empty");
        self.entries.push(top);
        self.flags.push(flags);
        if let Some(&m) = self.precise.last() {
            self.precise.push(m);
        }
        Ok(())
    }

    /// glPopMatrix.
    ///
    /// ```
    /// # use softgl::{GlError, state::Matrices};
    /// let mut m = Matrices::default();
    /// m.modelview.push().unwrap();
    /// m.modelview.pop().unwrap();
    /// assert_eq!(m.modelview.pop(), Err(GlError::StackUnderflow));
    /// assert_eq!(m.modelview.depth(), 1);
    /// ```
    ///
    /// # Errors
    /// GL_STACK_UNDERFLOW when only one matrix is left; the stack is unchanged.
    pub fn pop(&mut self) -> Result<(), GlError> {
        if self.entries.len() <= 1 {
            return Err(GlError::StackUnderflow);
        }
        self.entries.pop();
        self.flags.pop();
        self.precise.pop();
        Ok(())
    }
}

/// The matrix stacks. They belong to no glPushAttrib group (GL 1.5 table 6.7 lists them with attribute "—"); the
/// matrix mode that selects one is in the transform group (`TransformAttrib::matrix_mode`).
///
/// ```
/// # use glam::{Mat4, Vec3};
/// # use softgl::{Context, ContextConfig, MatrixMode};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.matrix_mode(MatrixMode::Projection).unwrap();
/// ctx.translate(Vec3::Y).unwrap();
/// assert_eq!(ctx.state().transform.matrix_mode, MatrixMode::Projection);
/// let m = &ctx.state().matrices;
/// assert_eq!((*m.modelview.top(), *m.projection.top()), (Mat4::IDENTITY, Mat4::from_translation(Vec3::Y)));
/// ```
#[derive(Clone, Debug)]
pub struct Matrices {
    /// The modelview stack.
    pub modelview: MatrixStack,
    /// The projection stack.
    pub projection: MatrixStack,
    /// The texture stack of each fixed-function texture unit (glMatrixMode(GL_TEXTURE) names the active unit's),
    /// then one that the units past them share (`TextureAttrib::units`), which no drawing reads.
    pub texture: [MatrixStack; crate::state::texture::MAX_TEXTURE_UNITS + 1],
}

impl Default for Matrices {
    fn default() -> Self {
        Matrices::new(false)
    }
}

impl Matrices {
    /// Identity matrices; with `precise`, each stack also keeps f64 copies (`MatrixStack::top64`).
    ///
    /// ```
    /// # use softgl::{MatrixMode, state::Matrices};
    /// let mut m = Matrices::new(true);
    /// m.stack_mut(MatrixMode::ModelView, 0).push().unwrap();
    /// assert_eq!(m.modelview.top64(), Some(&glam::DMat4::IDENTITY));
    /// assert!(Matrices::new(false).projection.top64().is_none());
    /// ```
    pub fn new(precise: bool) -> Self {
        Matrices {
            modelview: MatrixStack::new(MAX_MODELVIEW_DEPTH, precise),
            projection: MatrixStack::new(MAX_PROJECTION_DEPTH, precise),
            texture: std::array::from_fn(|_| MatrixStack::new(MAX_TEXTURE_DEPTH, precise)),
        }
    }

    /// The stack for `mode` (texture unit `unit`'s for GL_TEXTURE), to change (glMatrixMode's choice:
    /// `State::current_matrix`).
    ///
    /// ```
    /// # use softgl::{MatrixMode, state::Matrices};
    /// let mut m = Matrices::default();
    /// m.stack_mut(MatrixMode::Texture, 3).push().unwrap();
    /// assert_eq!((m.texture[3].depth(), m.texture[0].depth(), m.modelview.depth()), (2, 1, 1));
    /// ```
    pub fn stack_mut(&mut self, mode: MatrixMode, unit: usize) -> &mut MatrixStack {
        match mode {
            MatrixMode::ModelView => &mut self.modelview,
            MatrixMode::Projection => &mut self.projection,
            MatrixMode::Texture => &mut self.texture[unit.min(crate::state::texture::MAX_TEXTURE_UNITS)],
        }
    }

    /// The stack for `mode`.
    ///
    /// ```
    /// # use softgl::{MatrixMode, state::Matrices};
    /// let m = Matrices::default();
    /// assert_eq!(m.stack(MatrixMode::Texture, 7).max_depth(), 10);
    /// assert_eq!(m.stack(MatrixMode::ModelView, 0).max_depth(), 32);
    /// ```
    pub fn stack(&self, mode: MatrixMode, unit: usize) -> &MatrixStack {
        match mode {
            MatrixMode::ModelView => &self.modelview,
            MatrixMode::Projection => &self.projection,
            MatrixMode::Texture => &self.texture[unit.min(crate::state::texture::MAX_TEXTURE_UNITS)],
        }
    }
}

/// A column-major 4x4 product `a * b` in f32, each entry summed left to right as Mesa's matmul4 does.
///
/// ```
/// # use glam::{Mat4, Vec3, Vec4};
/// # use softgl::state::matrix;
/// let (t, s) = (Mat4::from_translation(Vec3::X), Mat4::from_scale(Vec3::splat(2.0)));
/// assert_eq!(matrix::mul(&t, &s) * Vec4::new(1.0, 0.0, 0.0, 1.0), Vec4::new(3.0, 0.0, 0.0, 1.0));
/// // Every entry is a full sum: 0 · inf in the last row gives NaN.
/// let inf = Mat4::from_scale(Vec3::new(f32::INFINITY, 1.0, 1.0));
/// assert!(matrix::mul(&Mat4::IDENTITY, &inf).row(3).x.is_nan());
/// ```
pub fn mul(a: &Mat4, b: &Mat4) -> Mat4 {
    let a = a.to_cols_array();
    let b = b.to_cols_array();
    let mut p = [0.0f32; 16];
    for i in 0..4 {
        for j in 0..4 {
            // Element (row i, column j) lives at [j * 4 + i].
            p[j * 4 + i] =
                a[i] * b[j * 4] + a[4 + i] * b[j * 4 + 1] + a[8 + i] * b[j * 4 + 2] + a[12 + i] * b[j * 4 + 3];
        }
    }
    Mat4::from_cols_array(&p)
}

/// `a * b` for an affine `a` and `b` (glOrtho, glRotate on a matrix without the general flag), as Mesa's
/// matmul34: only the top three rows are computed, each without the terms `b`'s last row would add (0·x, 1·a),
/// and the last row stays (0, 0, 0, 1) exactly, even when other entries are inf or NaN.
///
/// ```
/// # use glam::{Mat4, Vec3, Vec4};
/// # use softgl::state::matrix;
/// let inf = Mat4::from_scale(Vec3::new(f32::INFINITY, 1.0, 1.0));
/// let p = matrix::mul_affine(&Mat4::IDENTITY, &inf);
/// assert_eq!(p.row(3), Vec4::W); // where `mul` gives NaN
/// assert_eq!(p.x_axis.x, f32::INFINITY);
/// ```
pub fn mul_affine(a: &Mat4, b: &Mat4) -> Mat4 {
    let a = a.to_cols_array();
    let b = b.to_cols_array();
    let mut p = Mat4::IDENTITY.to_cols_array();
    for i in 0..3 {
        for j in 0..3 {
            p[j * 4 + i] = a[i] * b[j * 4] + a[4 + i] * b[j * 4 + 1] + a[8 + i] * b[j * 4 + 2];
        }
        p[12 + i] = a[i] * b[12] + a[4 + i] * b[13] + a[8 + i] * b[14] + a[12 + i];
    }
    Mat4::from_cols_array(&p)
}

/// glOrtho's GL_INVALID_VALUE test on (left, right, bottom, top, near, far): an empty box, in Mesa's
/// order of tests (f32 after the cast as Mesa, or f64 under `Precision::Double`).
///
/// ```
/// # use softgl::state::matrix::ortho_invalid;
/// assert!(ortho_invalid([1.0f32, 1.0, 0.0, 1.0, 0.0, 1.0]) && !ortho_invalid([0.0f64, 1.0, 0.0, 1.0, 0.0, 1.0]));
/// ```
pub fn ortho_invalid<T: PartialEq>([l, r, b, t, n, f]: [T; 6]) -> bool {
    l == r || b == t || n == f
}

/// glFrustum's GL_INVALID_VALUE test on (left, right, bottom, top, near, far): a near or far plane not in front
/// of the eye, or an empty box, as Mesa tests it.
///
/// ```
/// # use softgl::state::matrix::frustum_invalid;
/// assert!(frustum_invalid([-1.0f32, 1.0, -1.0, 1.0, 0.0, 1.0]) && !frustum_invalid([-1.0f64, 1.0, -1.0, 1.0, 1.0, 2.0]));
/// ```
pub fn frustum_invalid<T: PartialOrd + From<f32>>([l, r, b, t, n, f]: [T; 6]) -> bool {
    let zero = T::from(0.0);
    n <= zero || f <= zero || n == f || l == r || t == b
}

/// The matrix of glOrtho (GL 1.5 §2.11.2), built in f32 from arguments already cast to f32.
///
/// ```
/// # use glam::Vec4;
/// # use softgl::state::matrix;
/// let m = matrix::ortho(0.0, 2.0, 0.0, 4.0, -1.0, 1.0);
/// // The far corner of the box goes to (1, 1, 1).
/// assert_eq!(m * Vec4::new(2.0, 4.0, -1.0, 1.0), Vec4::new(1.0, 1.0, 1.0, 1.0));
/// ```
pub fn ortho(l: f32, r: f32, b: f32, t: f32, n: f32, f: f32) -> Mat4 {
    let mut m = [0.0f32; 16];
    m[0] = 2.0 / (r - l);
    m[12] = -(r + l) / (r - l);
    m[5] = 2.0 / (t - b);
    m[13] = -(t + b) / (t - b);
    m[10] = -2.0 / (f - n);
    m[14] = -(f + n) / (f - n);
    m[15] = 1.0;
    Mat4::from_cols_array(&m)
}

/// The matrix of glFrustum (GL 1.5 §2.11.2), built in f32 from arguments already cast to f32.
///
/// ```
/// # use glam::Vec4;
/// # use softgl::state::matrix;
/// let m = matrix::frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
/// let p = m * Vec4::new(-1.0, -1.0, -1.0, 1.0); // a corner of the near plane
/// assert_eq!((p.x, p.y, p.w), (-1.0, -1.0, 1.0));
/// assert!((p.z + 1.0).abs() < 1e-6);
/// ```
pub fn frustum(l: f32, r: f32, b: f32, t: f32, n: f32, f: f32) -> Mat4 {
    let mut m = [0.0f32; 16];
    m[0] = (2.0 * n) / (r - l);
    m[8] = (r + l) / (r - l);
    m[5] = (2.0 * n) / (t - b);
    m[9] = (t + b) / (t - b);
    m[10] = -(f + n) / (f - n);
    m[14] = -(2.0 * f * n) / (f - n);
    m[11] = -1.0;
    Mat4::from_cols_array(&m)
}

/// The matrix of glRotate (GL 1.5 §2.11.2): `angle` degrees about (x, y, z).
///
/// The angle is converted to radians in f64 and rounded to f32, and its sine and cosine taken in f32, as Mesa
/// does (so cos 90° is −4.37e−8, not 0). Rotations about a coordinate axis are built without normalising the axis, and an axis
/// shorter than 1e-4 gives the identity, both as in Mesa.
///
/// ```
/// # use glam::{Mat4, Vec4};
/// # use softgl::state::matrix;
/// // About -z (not normalized): x goes to -y.
/// let p = matrix::rotate(90.0, 0.0, 0.0, -2.0) * Vec4::new(1.0, 0.0, 0.0, 1.0);
/// assert!(p.x.abs() < 1e-7 && p.y == -1.0);
/// assert_eq!(matrix::rotate(30.0, 1e-5, 1e-5, 0.0), Mat4::IDENTITY); // axis too short
/// ```
pub fn rotate(angle: f32, x: f32, y: f32, z: f32) -> Mat4 {
    // Mesa: sinf(angle * M_PI / 180.0), the product and quotient in double, rounded to float for sinf.
    let rad = (angle as f64 * std::f64::consts::PI / 180.0) as f32;
    let (s, c) = (rad.sin(), rad.cos());
    let mut m = Mat4::IDENTITY.to_cols_array();
    // Element (row i, column j) at [j * 4 + i].
    let at = |i: usize, j: usize| j * 4 + i;
    if x == 0.0 && y == 0.0 && z != 0.0 {
        let s = if z < 0.0 { -s } else { s };
        m[at(0, 0)] = c;
        m[at(1, 1)] = c;
        m[at(0, 1)] = -s;
        m[at(1, 0)] = s;
    } else if x == 0.0 && z == 0.0 && y != 0.0 {
        let s = if y < 0.0 { -s } else { s };
        m[at(0, 0)] = c;
        m[at(2, 2)] = c;
        m[at(0, 2)] = s;
        m[at(2, 0)] = -s;
    } else if y == 0.0 && z == 0.0 && x != 0.0 {
        let s = if x < 0.0 { -s } else { s };
        m[at(1, 1)] = c;
        m[at(2, 2)] = c;
        m[at(1, 2)] = -s;
        m[at(2, 1)] = s;
    } else {
        let mag = (x * x + y * y + z * z).sqrt();
        if mag <= 1.0e-4 {
            return Mat4::IDENTITY;
        }
        let (x, y, z) = (x / mag, y / mag, z / mag);
        let one_c = 1.0 - c;
        let (xx, yy, zz) = (x * x, y * y, z * z);
        let (xy, yz, zx) = (x * y, y * z, z * x);
        let (xs, ys, zs) = (x * s, y * s, z * s);
        m[at(0, 0)] = (one_c * xx) + c;
        m[at(0, 1)] = (one_c * xy) - zs;
        m[at(0, 2)] = (one_c * zx) + ys;
        m[at(1, 0)] = (one_c * xy) + zs;
        m[at(1, 1)] = (one_c * yy) + c;
        m[at(1, 2)] = (one_c * yz) - xs;
        m[at(2, 0)] = (one_c * zx) - ys;
        m[at(2, 1)] = (one_c * yz) + xs;
        m[at(2, 2)] = (one_c * zz) + c;
    }
    Mat4::from_cols_array(&m)
}

/// The matrix of glRotate in f64 for the f64 stacks: `angle` degrees about (x, y, z), sine and cosine in f64. The
/// axis rules are `rotate`'s: an axis along a coordinate axis is taken by its sign alone, another axis shorter
/// than 1e-4 gives the identity.
///
/// ```
/// # use glam::{DVec3, DVec4};
/// # use softgl::state::matrix::rotate64;
/// let p = rotate64(90.0, DVec3::new(0.0, 0.0, 3.0)) * DVec4::X;
/// assert!(p.x.abs() < 1e-16 && p.y == 1.0); // cos 90° in f64 is 6e-17
/// assert_eq!(rotate64(30.0, DVec3::splat(1e-5)), glam::DMat4::IDENTITY);
/// ```
pub fn rotate64(angle: f64, axis: DVec3) -> DMat4 {
    let zeros = axis.to_array().iter().filter(|&&c| c == 0.0).count();
    let unit = if zeros == 2 {
        // The one non-zero component by its sign alone; NaN counts as positive, as `rotate`'s tests take it.
        DVec3::from_array(axis.to_array().map(|c| {
            if c == 0.0 {
                0.0
            } else if c < 0.0 {
                -1.0
            } else {
                1.0
            }
        }))
    } else {
        let mag = axis.length();
        if mag <= 1.0e-4 {
            return DMat4::IDENTITY;
        }
        axis / mag
    };
    DMat4::from_axis_angle(unit, angle.to_radians())
}

/// glTranslate applied to `m` in place: only the last column changes, as in Mesa (m · T without a full multiply).
///
/// ```
/// # use glam::{Mat4, Vec3};
/// # use softgl::state::matrix;
/// let mut m = Mat4::from_scale(Vec3::splat(2.0));
/// matrix::translate(&mut m, 1.0, 2.0, 3.0);
/// assert_eq!(m, Mat4::from_scale(Vec3::splat(2.0)) * Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0)));
/// ```
pub fn translate(m: &mut Mat4, x: f32, y: f32, z: f32) {
    let mut a = m.to_cols_array();
    for i in 0..4 {
        // (x·m0 + y·m4 + z·m8) + m12: the same sum as Mesa's, since the last addition commutes.
        a[12 + i] += a[i] * x + a[4 + i] * y + a[8 + i] * z;
    }
    *m = Mat4::from_cols_array(&a);
}

/// glScale applied to `m` in place: columns 0..2 scale, as in Mesa (m · S without a full multiply).
///
/// ```
/// # use glam::{Mat4, Vec3};
/// # use softgl::state::matrix;
/// let mut m = Mat4::from_translation(Vec3::X);
/// matrix::scale(&mut m, 2.0, 3.0, 4.0);
/// assert_eq!(m, Mat4::from_translation(Vec3::X) * Mat4::from_scale(Vec3::new(2.0, 3.0, 4.0)));
/// ```
pub fn scale(m: &mut Mat4, x: f32, y: f32, z: f32) {
    let mut a = m.to_cols_array();
    for i in 0..4 {
        a[i] *= x;
        a[4 + i] *= y;
        a[8 + i] *= z;
    }
    *m = Mat4::from_cols_array(&a);
}

/// The inverse of `m` in f32 as Mesa's matrix module computes it (None when singular): the identity for the
/// identity, the reciprocal diagonal for scales and translations (`invert_matrix_3d_no_rot`), Mesa's perspective
/// inverse for glFrustum's pattern, `invert_affine` for other affine matrices, and Gauss–Jordan elimination with
/// partial pivoting (`util_invert_mat4x4`, Mesa's general case) otherwise.
///
/// ```
/// # use glam::{Mat4, Vec3};
/// # use softgl::state::matrix;
/// let m = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0));
/// assert_eq!(matrix::invert(&m), Some(Mat4::from_translation(Vec3::new(-1.0, -2.0, -3.0))));
/// assert_eq!(matrix::invert(&Mat4::ZERO), None);
/// ```
// Index loops, as the elimination is written in Mesa (the operation order is what gives its bits).
#[allow(clippy::needless_range_loop)]
pub fn invert(m: &Mat4) -> Option<Mat4> {
    if *m == Mat4::IDENTITY {
        return Some(Mat4::IDENTITY);
    }
    let a = m.to_cols_array();
    let at = |r: usize, c: usize| a[c * 4 + r];
    let affine = at(3, 0) == 0.0 && at(3, 1) == 0.0 && at(3, 2) == 0.0 && at(3, 3) == 1.0;
    let no_rot = affine && [(0, 1), (0, 2), (1, 0), (1, 2), (2, 0), (2, 1)].iter().all(|&(r, c)| at(r, c) == 0.0);
    if no_rot {
        // Mesa's invert_matrix_3d_no_rot (glOrtho, glScale and glTranslate).
        if at(0, 0) == 0.0 || at(1, 1) == 0.0 || at(2, 2) == 0.0 {
            return None;
        }
        let mut out = Mat4::IDENTITY.to_cols_array();
        for k in 0..3 {
            out[k * 5] = 1.0 / at(k, k);
            out[12 + k] = -(at(k, 3) * out[k * 5]);
        }
        return Some(Mat4::from_cols_array(&out));
    }
    let perspective =
        [(0, 1), (0, 3), (1, 0), (1, 3), (2, 0), (2, 1), (3, 0), (3, 1), (3, 3)].iter().all(|&(r, c)| at(r, c) == 0.0)
            && at(3, 2) == -1.0;
    if perspective {
        // Mesa's invert_matrix_perspective (glFrustum, gluPerspective), its off-centre terms as Mesa writes them.
        if at(2, 3) == 0.0 {
            return None;
        }
        let mut out = Mat4::IDENTITY.to_cols_array();
        out[0] = 1.0 / at(0, 0);
        out[5] = 1.0 / at(1, 1);
        out[12] = at(0, 2);
        out[13] = at(1, 2);
        out[10] = 0.0;
        out[14] = -1.0;
        out[11] = 1.0 / at(2, 3);
        out[15] = at(2, 2) * out[11];
        return Some(Mat4::from_cols_array(&out));
    }
    if affine {
        return invert_affine(&a);
    }
    // Rows [m | I], eliminated column by column with the pivot bubbled up from the bottom row.
    let mut rows: [[f32; 8]; 4] = std::array::from_fn(|r| {
        let mut row = [0.0; 8];
        for c in 0..4 {
            row[c] = at(r, c);
        }
        row[4 + r] = 1.0;
        row
    });
    for p in 0..4 {
        for i in (p + 1..4).rev() {
            if rows[i][p].abs() > rows[i - 1][p].abs() {
                rows.swap(i, i - 1);
            }
        }
        if rows[p][p] == 0.0 {
            return None;
        }
        for i in p + 1..4 {
            let f = rows[i][p] / rows[p][p];
            for c in p + 1..8 {
                let s = rows[p][c];
                if c < 4 || s != 0.0 {
                    rows[i][c] -= f * s;
                }
            }
        }
    }
    // Back substitution: row 3 scaled, then each row above finished in turn.
    let s = 1.0 / rows[3][3];
    for c in 4..8 {
        rows[3][c] *= s;
    }
    for p in (1..4).rev() {
        for q in (0..p).rev() {
            let f = rows[q][p];
            if q == p - 1 {
                let s = 1.0 / rows[q][q];
                for c in 4..8 {
                    rows[q][c] = s * (rows[q][c] - rows[p][c] * f);
                }
            } else {
                for c in 4..8 {
                    rows[q][c] -= rows[p][c] * f;
                }
            }
        }
    }
    let mut out = [0.0f32; 16];
    for (r, row) in rows.iter().enumerate() {
        for c in 0..4 {
            out[c * 4 + r] = row[4 + c];
        }
    }
    Some(Mat4::from_cols_array(&out))
}

/// Mesa's `invert_matrix_3d` for an affine matrix (column-major `a`) with a rotation part: classified as Mesa's
/// `analyse_from_scratch` does (2D when z is untouched; scale and rotation by dot products within 1e-6), the
/// angle-preserving ones (rotation, uniform scale) inverted by transposition, the others by the 3×3 adjugate
/// over a determinant summed in positive and negative parts (`invert_matrix_3d_general`); the translation moved
/// back through the result.
fn invert_affine(a: &[f32; 16]) -> Option<Mat4> {
    let at = |r: usize, c: usize| a[c * 4 + r];
    let sq = |x: f32| (x * x) as f64;
    let eps = 1e-6f64 * 1e-6;
    use glam::Vec3;
    let col = |c: usize| Vec3::new(a[c * 4], a[c * 4 + 1], a[c * 4 + 2]);
    let dot3 = |x: Vec3, y: Vec3| x.x * y.x + x.y * y.y + x.z * y.z;
    let two_d = at(2, 0) == 0.0 && at(2, 1) == 0.0 && at(0, 2) == 0.0 && at(1, 2) == 0.0 && at(2, 2) == 1.0;
    let two_d = two_d && at(2, 3) == 0.0;
    // (uniform scale, angle preserving)
    let (uniform, angle) = if two_d {
        let mm = a[0] * a[0] + a[1] * a[1];
        let m4m4 = a[4] * a[4] + a[5] * a[5];
        let mm4 = a[0] * a[4] + a[1] * a[5];
        let general_scale = sq(mm - 1.0) > eps || sq(m4m4 - 1.0) > eps;
        (false, !general_scale && sq(mm4) <= eps)
    } else {
        let (c0, c1, c2) = (col(0), col(1), col(2));
        let (s1, s2, s3, d1) = (dot3(c0, c0), dot3(c1, c1), dot3(c2, c2), dot3(c0, c1));
        let same = sq(s1 - s2) < eps && sq(s1 - s3) < eps;
        let uniform = same && sq(s1 - 1.0) > eps;
        let cp = c0.cross(c1) - c2;
        let rotation = sq(d1) < eps && ((cp.x * cp.x + cp.y * cp.y + cp.z * cp.z) as f64) < eps;
        (uniform, same && rotation)
    };
    let mut out = Mat4::IDENTITY.to_cols_array();
    let mut set = |r: usize, c: usize, v: f32| out[c * 4 + r] = v;
    if angle {
        let scale = if uniform {
            let s = at(0, 0) * at(0, 0) + at(0, 1) * at(0, 1) + at(0, 2) * at(0, 2);
            if s == 0.0 {
                return None;
            }
            Some(1.0 / s)
        } else {
            None
        };
        for r in 0..3 {
            for c in 0..3 {
                set(r, c, scale.map_or(at(c, r), |s| s * at(c, r)));
            }
        }
    } else {
        let mut pos = 0.0f32;
        let mut neg = 0.0f32;
        for t in [
            at(0, 0) * at(1, 1) * at(2, 2),
            at(1, 0) * at(2, 1) * at(0, 2),
            at(2, 0) * at(0, 1) * at(1, 2),
            -at(2, 0) * at(1, 1) * at(0, 2),
            -at(1, 0) * at(0, 1) * at(2, 2),
            -at(0, 0) * at(2, 1) * at(1, 2),
        ] {
            if t >= 0.0 {
                pos += t;
            } else {
                neg += t;
            }
        }
        let det = pos + neg;
        if det.abs() < 1e-25 {
            return None;
        }
        let det = 1.0 / det;
        set(0, 0, (at(1, 1) * at(2, 2) - at(2, 1) * at(1, 2)) * det);
        set(0, 1, -(at(0, 1) * at(2, 2) - at(2, 1) * at(0, 2)) * det);
        set(0, 2, (at(0, 1) * at(1, 2) - at(1, 1) * at(0, 2)) * det);
        set(1, 0, -(at(1, 0) * at(2, 2) - at(2, 0) * at(1, 2)) * det);
        set(1, 1, (at(0, 0) * at(2, 2) - at(2, 0) * at(0, 2)) * det);
        set(1, 2, -(at(0, 0) * at(1, 2) - at(1, 0) * at(0, 2)) * det);
        set(2, 0, (at(1, 0) * at(2, 1) - at(2, 0) * at(1, 1)) * det);
        set(2, 1, -(at(0, 0) * at(2, 1) - at(2, 0) * at(0, 1)) * det);
        set(2, 2, (at(0, 0) * at(1, 1) - at(1, 0) * at(0, 1)) * det);
    }
    let translation = at(0, 3) != 0.0 || at(1, 3) != 0.0 || at(2, 3) != 0.0;
    if translation || !angle {
        let o = out;
        for r in 0..3 {
            out[12 + r] = -(at(0, 3) * o[r] + at(1, 3) * o[4 + r] + at(2, 3) * o[8 + r]);
        }
    }
    Some(Mat4::from_cols_array(&out))
}

/// `v` (a row vector, a plane) times `m`, in f32 as Mesa's `_mesa_transform_vector`: u_j = Σ_i v_i·m_ij, left
/// to right.
pub fn plane_times(v: [f32; 4], m: &Mat4) -> [f32; 4] {
    let a = m.to_cols_array();
    std::array::from_fn(|j| v[0] * a[j * 4] + v[1] * a[j * 4 + 1] + v[2] * a[j * 4 + 2] + v[3] * a[j * 4 + 3])
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec4;

    #[test]
    fn push_pop_limits() {
        let mut m = Matrices::default();
        let mv = MatrixMode::ModelView;
        for _ in 0..31 {
            m.stack_mut(mv, 0).push().unwrap();
        }
        assert_eq!(m.modelview.depth(), 32);
        assert_eq!(m.stack_mut(mv, 0).push(), Err(GlError::StackOverflow));
        for _ in 0..31 {
            m.stack_mut(mv, 0).pop().unwrap();
        }
        assert_eq!(m.stack_mut(mv, 0).pop(), Err(GlError::StackUnderflow));
        for _ in 0..9 {
            m.stack_mut(MatrixMode::Texture, 0).push().unwrap();
        }
        assert_eq!(m.stack_mut(MatrixMode::Texture, 0).push(), Err(GlError::StackOverflow));
    }

    #[test]
    fn ortho_maps_box_to_cube() {
        let o = ortho(-2.0, 6.0, -1.0, 3.0, 1.0, 11.0);
        let p = o * Vec4::new(6.0, 3.0, -11.0, 1.0);
        assert!((p - Vec4::new(1.0, 1.0, 1.0, 1.0)).abs().max_element() < 1e-6);
        let p = o * Vec4::new(-2.0, -1.0, -1.0, 1.0);
        assert!((p - Vec4::new(-1.0, -1.0, -1.0, 1.0)).abs().max_element() < 1e-6);
    }

    #[test]
    fn frustum_near_corner_maps_to_minus_one() {
        let f = frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
        let p = f * Vec4::new(-1.0, -1.0, -1.0, 1.0);
        let ndc = p / p.w;
        assert!((ndc - Vec4::new(-1.0, -1.0, -1.0, 1.0)).abs().max_element() < 1e-6);
        let p = f * Vec4::new(10.0, 10.0, -10.0, 1.0);
        assert!((p / p.w - Vec4::new(1.0, 1.0, 1.0, 1.0)).abs().max_element() < 1e-6);
    }

    #[test]
    fn rotate_z_90_is_exact_and_translate_scale_match_products() {
        let r = rotate(90.0, 0.0, 0.0, 1.0);
        let p = r * Vec4::new(1.0, 0.0, 0.0, 1.0);
        assert!((p.x).abs() < 1e-7 && p.y == 1.0);
        let mut m = Mat4::from_cols_array(&[
            1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0, 16.0,
        ]);
        let full = mul(&m, &Mat4::from_translation(glam::Vec3::new(1.0, 2.0, 3.0)));
        translate(&mut m, 1.0, 2.0, 3.0);
        assert_eq!(m, full);
        let full = mul(&m, &Mat4::from_scale(glam::Vec3::new(2.0, 3.0, 4.0)));
        scale(&mut m, 2.0, 3.0, 4.0);
        assert_eq!(m, full);
        // A general axis: 120 degrees about (1,1,1) permutes the axes.
        let r = rotate(120.0, 1.0, 1.0, 1.0);
        let p = r * Vec4::new(1.0, 0.0, 0.0, 1.0);
        assert!((p - Vec4::new(0.0, 1.0, 0.0, 1.0)).abs().max_element() < 1e-6);
    }
}
