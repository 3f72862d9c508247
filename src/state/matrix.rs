//! The three matrix stacks (GL 1.5 §2.11.2): MODELVIEW (32 deep), PROJECTION (32) and TEXTURE (10), as in Mesa.
//!
//! Matrices are f32 and column-major, as GL stores them. Every product is a full 4x4 float multiply in the order
//! Mesa uses, so that an inf entry spreads NaN to the entries it touches exactly as Mesa's does.
//!
//! A context of `Precision::Double` keeps an f64 copy of every stack entry beside it (`MatrixStack::top64`),
//! changed by the same commands computed in f64 from the arguments as given (glTranslated's doubles are not
//! rounded to float first): the f64 vertex path reads those.
//!
//! Each entry carries Mesa's analysis of it (`Analysis`, m_matrix.c's `GLmatrix` flags, type and inverse), kept
//! as Mesa keeps it: the commands add flags, and the matrix is analysed where Mesa analyses it (a draw,
//! glPushMatrix, glTexGen's eye plane, glClipPlane), its type found from the flags or, after glLoadMatrix and
//! glMultMatrix, from the values, and its inverse computed by the type's method in Mesa's f32 operation order:
//! the eye planes, the user clip planes and the normal matrix take that inverse bit for bit. Mesa's affine
//! inversions write only the inverse's top three rows, so its last row can be a previous inversion's; that is
//! kept too (`c_tests/matrix_inverse.c` reads it back).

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
/// Each entry also carries Mesa's analysis of it (`Analysis`: its `GLmatrix` flags, type and inverse), kept as
/// Mesa keeps it: every matrix command adds the flags that describe what it multiplied by (glRotate
/// `ROTATION`, glTranslate `TRANSLATION`, glScale a scale, glOrtho a scale and a translation, glFrustum
/// `PERSPECTIVE`, glLoadMatrix and glMultMatrix `GENERAL` and "analyse from the values") and makes the type and
/// inverse dirty; glLoadIdentity keeps the flags and clears the dirt. The flags decide how glOrtho and glRotate
/// multiply (see `mul_affine`) and, when the matrix is analysed (at a draw, glPushMatrix, glTexGen's and
/// glClipPlane's planes), which inverse Mesa computes.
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
    flags: Vec<Analysis>,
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

/// Mesa's matrix flags (m_matrix.c's `MAT_FLAG_*` and `MAT_DIRTY_*` bits): what the commands that built a
/// matrix say about it, or what the analysis of its values found.
pub mod flags {
    /// A general 4×4 matrix (glLoadMatrix, glMultMatrix, or analysed as general or perspective).
    pub const GENERAL: u32 = 0x1;
    /// A rotation (glRotate).
    pub const ROTATION: u32 = 0x2;
    /// A translation (glTranslate, glOrtho).
    pub const TRANSLATION: u32 = 0x4;
    /// A uniform scale (glScale with equal factors).
    pub const UNIFORM_SCALE: u32 = 0x8;
    /// Another scale (glScale, glOrtho).
    pub const GENERAL_SCALE: u32 = 0x10;
    /// An affine matrix with shear.
    pub const GENERAL_3D: u32 = 0x20;
    /// A perspective projection (glFrustum).
    pub const PERSPECTIVE: u32 = 0x40;
    /// The last inversion failed.
    pub const SINGULAR: u32 = 0x80;
    /// The type is to be recomputed.
    pub const DIRTY_TYPE: u32 = 0x100;
    /// The flags are to be recomputed from the values.
    pub const DIRTY_FLAGS: u32 = 0x200;
    /// The inverse is to be recomputed.
    pub const DIRTY_INVERSE: u32 = 0x400;
    /// All three dirty bits.
    pub const DIRTY: u32 = DIRTY_TYPE | DIRTY_FLAGS | DIRTY_INVERSE;
    /// The flags that describe the matrix (not its dirt).
    pub const GEOMETRY: u32 = 0xff;
    /// The flags of an angle-preserving matrix.
    pub const ANGLE_PRESERVING: u32 = ROTATION | TRANSLATION | UNIFORM_SCALE;
    /// The flags of an affine (non-perspective) matrix.
    pub const THREE_D: u32 = ROTATION | TRANSLATION | UNIFORM_SCALE | GENERAL_SCALE | GENERAL_3D;
}

/// Whether the geometry flags of `f` are all within `mask` (Mesa's `TEST_MAT_FLAGS`).
fn within(f: u32, mask: u32) -> bool {
    f & flags::GEOMETRY & !mask == 0
}

/// Mesa's matrix type (`enum GLmatrixtype`), which picks the inversion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MatrixType {
    /// MATRIX_GENERAL: Gauss–Jordan elimination.
    General,
    /// MATRIX_IDENTITY.
    Identity,
    /// MATRIX_3D_NO_ROT: scales and translations, inverted by reciprocals.
    NoRot3D,
    /// MATRIX_PERSPECTIVE: inverted as a general matrix (Mesa's own perspective inverse is disabled).
    Perspective,
    /// MATRIX_2D: affine in x and y only, inverted as a 3D matrix.
    TwoD,
    /// MATRIX_2D_NO_ROT: scales and translations in x and y.
    NoRot2D,
    /// MATRIX_3D: affine.
    ThreeD,
}

/// Mesa's analysis of a matrix (the part of its `GLmatrix` beside the values): flags, type and inverse. The
/// inverse is kept between analyses as Mesa keeps `GLmatrix::inv`: the affine inversions write only its top
/// three rows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Analysis {
    /// `flags::*` bits.
    pub flags: u32,
    /// The type found by the last analysis.
    pub kind: MatrixType,
    /// The inverse found by the last analysis (the identity when the matrix was singular).
    pub inverse: Mat4,
}

impl Default for Analysis {
    /// A new matrix's (`_math_matrix_ctr`): the identity, not dirty.
    fn default() -> Self {
        Analysis { flags: 0, kind: MatrixType::Identity, inverse: Mat4::IDENTITY }
    }
}

impl Analysis {
    /// Whether a multiplication takes the affine product (`mul_affine`, Mesa's matmul34): no flag beyond the
    /// affine ones.
    pub fn affine(&self) -> bool {
        within(self.flags, flags::THREE_D)
    }

    /// Whether the matrix is to be analysed again.
    pub fn dirty(&self) -> bool {
        self.flags & flags::DIRTY != 0
    }

    /// Mesa's `_math_matrix_analyse` of `m`: a dirty type is recomputed from the values (when the flags are
    /// dirty too) or from the flags, then a dirty inverse by the type's method.
    ///
    /// ```
    /// # use glam::{Mat4, Vec3};
    /// # use softgl::state::matrix::{Analysis, MatrixType, flags};
    /// let m = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0)) * Mat4::from_scale(Vec3::splat(2.0));
    /// let mut a = Analysis { flags: flags::GENERAL | flags::DIRTY, ..Analysis::default() }; // glLoadMatrix
    /// a.analyse(&m);
    /// assert_eq!((a.kind, a.flags), (MatrixType::NoRot3D, flags::TRANSLATION | flags::UNIFORM_SCALE));
    /// assert_eq!(a.inverse * m, Mat4::IDENTITY);
    /// ```
    pub fn analyse(&mut self, m: &Mat4) {
        let a = m.to_cols_array();
        if self.flags & flags::DIRTY_TYPE != 0 {
            if self.flags & flags::DIRTY_FLAGS != 0 {
                self.analyse_values(&a);
            } else {
                self.analyse_flags(&a);
            }
        }
        if self.flags & flags::DIRTY_INVERSE != 0 {
            let mut out = self.inverse.to_cols_array();
            if invert_typed(&a, self.kind, self.flags, &mut out) {
                self.inverse = Mat4::from_cols_array(&out);
                self.flags &= !flags::SINGULAR;
            } else {
                self.inverse = Mat4::IDENTITY;
                self.flags |= flags::SINGULAR;
            }
            self.flags &= !flags::DIRTY_INVERSE;
        }
        self.flags &= !(flags::DIRTY_FLAGS | flags::DIRTY_TYPE);
    }

    /// Mesa's `analyse_from_scratch`: the flags and type from which entries are exactly 0 or 1, and, for
    /// affine matrices, from the columns' lengths and angles within 1e-6 (all in f32, as Mesa's float code).
    fn analyse_values(&mut self, m: &[f32; 16]) {
        use flags::*;
        let zero = |i: usize| 1u32 << i;
        let one = |i: usize| 1u32 << (i + 16);
        let mut mask = 0u32;
        for (i, &v) in m.iter().enumerate() {
            if v == 0.0 {
                mask |= zero(i);
            }
        }
        for i in [0, 5, 10, 15] {
            if m[i] == 1.0 {
                mask |= one(i);
            }
        }
        let zeros = |ix: &[usize]| ix.iter().fold(0, |b, &i| b | zero(i));
        let last_row = zeros(&[3, 7, 11]) | one(15);
        let no_trx = zeros(&[12, 13, 14]);
        let no_2d_scale = one(0) | one(5);
        let identity = one(0) | one(5) | one(10) | one(15) | zeros(&[1, 2, 3, 4, 6, 7, 8, 9, 11, 12, 13, 14]);
        let no_rot_2d = zeros(&[4, 8, 1, 9, 2, 6, 14]) | one(10) | last_row;
        let two_d = zeros(&[8, 9, 2, 6, 14]) | one(10) | last_row;
        let no_rot_3d = zeros(&[4, 8, 1, 9, 2, 6]) | last_row;
        let perspective = zeros(&[4, 12, 1, 13, 2, 6, 3, 7, 15]);
        let has = |bits: u32| mask & bits == bits;
        // SQ(x) and SQ(1e-6F), in f32.
        let sq = |x: f32| x * x;
        let eps = sq(1e-6);
        let dot2 = |a: usize, b: usize| m[a] * m[b] + m[a + 1] * m[b + 1];
        let dot3 = |a: usize, b: usize| m[a] * m[b] + m[a + 1] * m[b + 1] + m[a + 2] * m[b + 2];

        self.flags &= !GEOMETRY;
        if !has(no_trx) {
            self.flags |= TRANSLATION;
        }
        if mask == identity {
            self.kind = MatrixType::Identity;
        } else if has(no_rot_2d) {
            self.kind = MatrixType::NoRot2D;
            if !has(no_2d_scale) {
                self.flags |= GENERAL_SCALE;
            }
        } else if has(two_d) {
            self.kind = MatrixType::TwoD;
            let (mm, m4m4, mm4) = (dot2(0, 0), dot2(4, 4), dot2(0, 4));
            if sq(mm - 1.0) > eps || sq(m4m4 - 1.0) > eps {
                self.flags |= GENERAL_SCALE;
            }
            self.flags |= if sq(mm4) > eps { GENERAL_3D } else { ROTATION };
        } else if has(no_rot_3d) {
            self.kind = MatrixType::NoRot3D;
            if sq(m[0] - m[5]) < eps && sq(m[0] - m[10]) < eps {
                if sq(m[0] - 1.0) > eps {
                    self.flags |= UNIFORM_SCALE;
                }
            } else {
                self.flags |= GENERAL_SCALE;
            }
        } else if has(last_row) {
            self.kind = MatrixType::ThreeD;
            let (c1, c2, c3, d1) = (dot3(0, 0), dot3(4, 4), dot3(8, 8), dot3(0, 4));
            if sq(c1 - c2) < eps && sq(c1 - c3) < eps {
                if sq(c1 - 1.0) > eps {
                    self.flags |= UNIFORM_SCALE;
                }
            } else {
                self.flags |= GENERAL_SCALE;
            }
            if sq(d1) < eps {
                // Column 0 × column 1 − column 2: a rotation's third column is the cross product of the others.
                let cp = [
                    m[1] * m[6] - m[2] * m[5] - m[8],
                    m[2] * m[4] - m[0] * m[6] - m[9],
                    m[0] * m[5] - m[1] * m[4] - m[10],
                ];
                let len2 = cp[0] * cp[0] + cp[1] * cp[1] + cp[2] * cp[2];
                self.flags |= if len2 < eps { ROTATION } else { GENERAL_3D };
            } else {
                self.flags |= GENERAL_3D;
            }
        } else if has(perspective) && m[11] == -1.0 {
            self.kind = MatrixType::Perspective;
            self.flags |= GENERAL;
        } else {
            self.kind = MatrixType::General;
            self.flags |= GENERAL;
        }
    }

    /// Mesa's `analyse_from_flags`: the type from the accumulated flags and a few entries.
    fn analyse_flags(&mut self, m: &[f32; 16]) {
        use flags::*;
        let f = self.flags;
        self.kind = if within(f, 0) {
            MatrixType::Identity
        } else if within(f, TRANSLATION | UNIFORM_SCALE | GENERAL_SCALE) {
            if m[10] == 1.0 && m[14] == 0.0 { MatrixType::NoRot2D } else { MatrixType::NoRot3D }
        } else if within(f, THREE_D) {
            let flat = m[8] == 0.0 && m[9] == 0.0 && m[2] == 0.0 && m[6] == 0.0 && m[10] == 1.0 && m[14] == 0.0;
            if flat { MatrixType::TwoD } else { MatrixType::ThreeD }
        } else if [4, 12, 1, 13, 2, 6, 3, 7, 15].iter().all(|&i| m[i] == 0.0) && m[11] == -1.0 {
            MatrixType::Perspective
        } else {
            MatrixType::General
        };
    }
}

impl MatrixStack {
    fn new(max: usize, precise: bool) -> Self {
        let precise = if precise { vec![DMat4::IDENTITY] } else { Vec::new() };
        MatrixStack { entries: vec![Mat4::IDENTITY], flags: vec![Analysis::default()], precise, max }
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

    /// The current matrix, for changing it (the caller records how with `multiplied` or `loaded`).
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

    fn flags_mut(&mut self) -> &mut Analysis {
        self.flags.last_mut().expect("a matrix stack is never empty")
    }

    /// Mesa's analysis of the current matrix (as of the last `analyse`).
    pub fn analysis(&self) -> &Analysis {
        self.flags.last().expect("a matrix stack is never empty")
    }

    /// Whether a multiplication of the current matrix takes the full product (`mul`) rather than the affine one
    /// (`mul_affine`): some flag beyond the affine ones (general, perspective, singular).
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
        !self.analysis().affine()
    }

    /// Records a matrix command that multiplied the current matrix by a matrix described by `f` (`flags::*`,
    /// Mesa's `matrix_multf`, `_math_matrix_scale` and `_math_matrix_translate`): the flags join, the type and
    /// inverse become dirty. For glMultMatrix, `f` holds `GENERAL` and `DIRTY_FLAGS` (analysed from the values).
    ///
    /// ```
    /// # use softgl::state::{Matrices, matrix::flags};
    /// let mut s = Matrices::default().modelview;
    /// s.multiplied(flags::ROTATION);
    /// assert!(!s.is_general());
    /// s.multiplied(flags::GENERAL | flags::DIRTY_FLAGS);
    /// s.multiplied(flags::TRANSLATION); // the general flag stays until the matrix is analysed
    /// assert!(s.is_general());
    /// ```
    pub fn multiplied(&mut self, f: u32) {
        self.flags_mut().flags |= f | flags::DIRTY_TYPE | flags::DIRTY_INVERSE;
    }

    /// Records glLoadMatrix of a matrix other than the current one (Mesa's `_math_matrix_loadf`): general, all
    /// dirty.
    pub fn loaded(&mut self) {
        self.flags_mut().flags = flags::GENERAL | flags::DIRTY;
    }

    /// Records glLoadIdentity (Mesa's `_math_matrix_set_identity`): the identity type and inverse; the other
    /// flags stay, and are no longer dirty.
    ///
    /// ```
    /// # use softgl::state::{Matrices, matrix::flags};
    /// let mut s = Matrices::default().modelview;
    /// s.loaded();
    /// s.identity_loaded();
    /// s.analyse(); // no longer dirty: not re-analysed
    /// assert!(s.is_general()); // still general, as in Mesa
    /// ```
    pub fn identity_loaded(&mut self) {
        let a = self.flags_mut();
        a.inverse = Mat4::IDENTITY;
        a.kind = MatrixType::Identity;
        a.flags &= !flags::DIRTY;
    }

    /// Mesa's `_math_matrix_analyse` of the current matrix (at a draw, glPushMatrix, glTexGen and glClipPlane):
    /// nothing when it is not dirty.
    ///
    /// ```
    /// # use softgl::state::{Matrices, matrix};
    /// let mut s = Matrices::default().modelview;
    /// s.loaded();
    /// s.analyse(); // the identity
    /// assert!(!s.is_general());
    /// matrix::scale(s.top_mut(), 1.0, 0.0, 1.0);
    /// s.multiplied(matrix::flags::GENERAL_SCALE);
    /// s.analyse(); // singular: inverted as the identity, and multiplied in full from now on
    /// assert!(s.is_general());
    /// assert_eq!(s.analysis().inverse, glam::Mat4::IDENTITY);
    /// ```
    pub fn analyse(&mut self) {
        if self.analysis().dirty() {
            let top = *self.top();
            self.flags_mut().analyse(&top);
        }
    }

    /// The inverse the next analysis of the current matrix gives (the last one's when it is not dirty), without
    /// recording that analysis: for derived state built after the draw's analysis.
    pub fn current_inverse(&self) -> Mat4 {
        let mut a = *self.analysis();
        if a.dirty() {
            a.analyse(self.top());
        }
        a.inverse
    }

    /// The inverse of the current matrix as Mesa computes it, analysing the matrix first if it is dirty (Mesa's
    /// glTexGen(GL_EYE_PLANE) and glClipPlane).
    ///
    /// ```
    /// # use glam::{Mat4, Vec3};
    /// # use softgl::state::{Matrices, matrix};
    /// let mut s = Matrices::default().modelview;
    /// matrix::translate(s.top_mut(), 1.0, 2.0, 3.0);
    /// s.multiplied(matrix::flags::TRANSLATION);
    /// assert_eq!(s.inverse(), Mat4::from_translation(Vec3::new(-1.0, -2.0, -3.0)));
    /// ```
    pub fn inverse(&mut self) -> Mat4 {
        self.analyse();
        self.analysis().inverse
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
        // Mesa's _math_matrix_push_copy: the matrix is analysed first, so both copies are up to date.
        self.analyse();
        let top = *self.top();
        let flags = *self.analysis();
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

/// Whether glRotate about (x, y, z) leaves the matrix alone, as Mesa's `_math_matrix_rotate` does: an axis
/// that is not a coordinate axis and shorter than 1e-4.
///
/// ```
/// # use softgl::state::matrix::rotation_is_identity;
/// assert!(rotation_is_identity(1e-5, 1e-5, 0.0) && !rotation_is_identity(0.0, 1e-9, 0.0));
/// ```
pub fn rotation_is_identity(x: f32, y: f32, z: f32) -> bool {
    let axis =
        (x == 0.0 && y == 0.0 && z != 0.0) || (x == 0.0 && y != 0.0 && z == 0.0) || (x != 0.0 && y == 0.0 && z == 0.0);
    !axis && (x * x + y * y + z * z).sqrt() <= 1.0e-4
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

/// The inverse of `m` in f32 as Mesa computes it for a matrix given by glLoadMatrix (None when singular): `m`
/// analysed from its values (`Analysis::analyse`), then inverted by its type's method.
///
/// ```
/// # use glam::{Mat4, Vec3};
/// # use softgl::state::matrix;
/// let m = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0));
/// assert_eq!(matrix::invert(&m), Some(Mat4::from_translation(Vec3::new(-1.0, -2.0, -3.0))));
/// assert_eq!(matrix::invert(&Mat4::ZERO), None);
/// ```
pub fn invert(m: &Mat4) -> Option<Mat4> {
    let mut a = Analysis { flags: flags::GENERAL | flags::DIRTY, ..Analysis::default() };
    a.analyse(m);
    (a.flags & flags::SINGULAR == 0).then_some(a.inverse)
}

/// Mesa's `matrix_invert` by type (`inv_mat_tab`): writes the inverse of the column-major `m` into `out` (only
/// the entries Mesa's method writes: the affine ones leave the last row as it was) and returns true, or false
/// when `m` is singular (`out` then unspecified).
fn invert_typed(m: &[f32; 16], kind: MatrixType, f: u32, out: &mut [f32; 16]) -> bool {
    match kind {
        MatrixType::General | MatrixType::Perspective => match invert_general(m) {
            Some(inv) => {
                *out = inv;
                true
            }
            None => false,
        },
        MatrixType::Identity => {
            *out = Mat4::IDENTITY.to_cols_array();
            true
        }
        MatrixType::NoRot3D => invert_no_rot(m, 3, f, out),
        MatrixType::NoRot2D => invert_no_rot(m, 2, f, out),
        MatrixType::TwoD | MatrixType::ThreeD => invert_3d(m, f, out),
    }
}

/// Mesa's `invert_matrix_3d_no_rot` (`n` = 3) and `invert_matrix_2d_no_rot` (`n` = 2): reciprocals of the
/// diagonal, and the translation through them when the flags say there is one.
fn invert_no_rot(m: &[f32; 16], n: usize, f: u32, out: &mut [f32; 16]) -> bool {
    if (0..n).any(|k| m[k * 5] == 0.0) {
        return false;
    }
    *out = Mat4::IDENTITY.to_cols_array();
    for k in 0..n {
        out[k * 5] = 1.0 / m[k * 5];
    }
    if f & flags::TRANSLATION != 0 {
        for k in 0..n {
            out[12 + k] = -(m[12 + k] * out[k * 5]);
        }
    }
    true
}

/// Mesa's `invert_matrix_3d`: an angle-preserving matrix by its transposed upper 3×3 (scaled by 1 / |row 0|²
/// for a uniform scale), a pure translation by negation, any other by `invert_3d_general`; then the
/// translation moved back through the result. Writes the top three rows of `out` only.
fn invert_3d(m: &[f32; 16], f: u32, out: &mut [f32; 16]) -> bool {
    let at = |r: usize, c: usize| m[c * 4 + r];
    if !within(f, flags::ANGLE_PRESERVING) {
        return invert_3d_general(m, out);
    }
    if f & flags::UNIFORM_SCALE != 0 {
        let s = at(0, 0) * at(0, 0) + at(0, 1) * at(0, 1) + at(0, 2) * at(0, 2);
        if s == 0.0 {
            return false;
        }
        let s = 1.0 / s;
        for r in 0..3 {
            for c in 0..3 {
                out[c * 4 + r] = s * at(c, r);
            }
        }
    } else if f & flags::ROTATION != 0 {
        for r in 0..3 {
            for c in 0..3 {
                out[c * 4 + r] = at(c, r);
            }
        }
    } else {
        *out = Mat4::IDENTITY.to_cols_array();
        for r in 0..3 {
            out[12 + r] = -at(r, 3);
        }
        return true;
    }
    if f & flags::TRANSLATION != 0 {
        translation_back(m, out);
    } else {
        out[12..15].fill(0.0);
    }
    true
}

/// The translation column of an affine inverse: −(t · the inverse's rows), as Mesa writes it.
fn translation_back(m: &[f32; 16], out: &mut [f32; 16]) {
    for r in 0..3 {
        out[12 + r] = -(m[12] * out[r] + m[13] * out[4 + r] + m[14] * out[8 + r]);
    }
}

/// Mesa's `invert_matrix_3d_general`: the upper 3×3 by its adjugate over a determinant summed in positive and
/// negative parts (singular below 1e-25), then the translation. Writes the top three rows of `out` only.
fn invert_3d_general(m: &[f32; 16], out: &mut [f32; 16]) -> bool {
    let at = |r: usize, c: usize| m[c * 4 + r];
    let (mut pos, mut neg) = (0.0f32, 0.0f32);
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
        return false;
    }
    let det = 1.0 / det;
    let mut set = |r: usize, c: usize, v: f32| out[c * 4 + r] = v;
    set(0, 0, (at(1, 1) * at(2, 2) - at(2, 1) * at(1, 2)) * det);
    set(0, 1, -(at(0, 1) * at(2, 2) - at(2, 1) * at(0, 2)) * det);
    set(0, 2, (at(0, 1) * at(1, 2) - at(1, 1) * at(0, 2)) * det);
    set(1, 0, -(at(1, 0) * at(2, 2) - at(2, 0) * at(1, 2)) * det);
    set(1, 1, (at(0, 0) * at(2, 2) - at(2, 0) * at(0, 2)) * det);
    set(1, 2, -(at(0, 0) * at(1, 2) - at(1, 0) * at(0, 2)) * det);
    set(2, 0, (at(1, 0) * at(2, 1) - at(2, 0) * at(1, 1)) * det);
    set(2, 1, -(at(0, 0) * at(2, 1) - at(2, 0) * at(0, 1)) * det);
    set(2, 2, (at(0, 0) * at(1, 1) - at(1, 0) * at(0, 1)) * det);
    translation_back(m, out);
    true
}

/// Mesa's general inverse (`util_invert_mat4x4`): Gauss–Jordan elimination with partial pivoting on the rows
/// [m | I] of the column-major `m`, None when a pivot is 0.
// Index loops, as the elimination is written in Mesa (the operation order is what gives its bits).
#[allow(clippy::needless_range_loop)]
fn invert_general(a: &[f32; 16]) -> Option<[f32; 16]> {
    let at = |r: usize, c: usize| a[c * 4 + r];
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
                // The first two eliminations skip zero terms of the right half; the third does not.
                if c < 4 || s != 0.0 || p == 2 {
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
    Some(out)
}

/// Whether `a` and `b` have the same bits (Mesa's memcmp of matrices: −0 differs from 0, a NaN equals itself).
///
/// ```
/// # use glam::Mat4;
/// # use softgl::state::matrix::same_bits;
/// let mut m = Mat4::IDENTITY;
/// m.x_axis.y = -0.0;
/// assert!(m == Mat4::IDENTITY && !same_bits(&m, &Mat4::IDENTITY));
/// ```
pub fn same_bits(a: &Mat4, b: &Mat4) -> bool {
    a.to_cols_array().map(f32::to_bits) == b.to_cols_array().map(f32::to_bits)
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
    use glam::{Mat3, Vec4};

    /// A stack after `f` (a sequence of commands on it), analysed.
    fn analysed(f: impl FnOnce(&mut MatrixStack)) -> Analysis {
        let mut s = Matrices::default().modelview;
        f(&mut s);
        s.analyse();
        *s.analysis()
    }

    #[test]
    fn the_type_follows_the_commands_and_picks_the_inversion() {
        // glRotate: a rotation by its flags, inverted by transposition (exactly the transpose).
        let a = analysed(|s| {
            let r = rotate(37.0, 1.0, 2.0, 3.0);
            *s.top_mut() = mul_affine(s.top(), &r);
            s.multiplied(flags::ROTATION);
        });
        assert_eq!((a.kind, a.flags), (MatrixType::ThreeD, flags::ROTATION));
        let r = rotate(37.0, 1.0, 2.0, 3.0);
        assert_eq!(Mat3::from_mat4(a.inverse), Mat3::from_mat4(r).transpose());
        // The same values loaded: analysed from them (columns orthonormal within 1e-6: a rotation again).
        let b = analysed(|s| {
            *s.top_mut() = r;
            s.loaded();
        });
        assert_eq!((b.kind, b.flags & flags::GEOMETRY), (MatrixType::ThreeD, flags::ROTATION));
        // A non-uniform scale after it: the adjugate over the determinant (not the transpose).
        let c = analysed(|s| {
            *s.top_mut() = r;
            s.multiplied(flags::ROTATION);
            scale(s.top_mut(), 1.0, 2.0, 3.0);
            s.multiplied(flags::GENERAL_SCALE);
        });
        assert_eq!(c.kind, MatrixType::ThreeD);
        let m = r * Mat4::from_scale(glam::Vec3::new(1.0, 2.0, 3.0));
        assert!((c.inverse * m).abs_diff_eq(Mat4::IDENTITY, 1e-6));
        // glFrustum: perspective, inverted as a general matrix (Mesa's perspective inverse is disabled).
        let p = frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
        let d = analysed(|s| {
            *s.top_mut() = mul(s.top(), &p);
            s.multiplied(flags::PERSPECTIVE);
        });
        assert_eq!(d.kind, MatrixType::Perspective);
        assert_eq!(Some(d.inverse), invert_general(&p.to_cols_array()).map(|a| Mat4::from_cols_array(&a)));
        // Scales and translations in x and y only: reciprocals.
        let e = analysed(|s| {
            scale(s.top_mut(), 4.0, 0.5, 1.0);
            s.multiplied(flags::GENERAL_SCALE);
            translate(s.top_mut(), 1.0, 2.0, 0.0);
            s.multiplied(flags::TRANSLATION);
        });
        assert_eq!(e.kind, MatrixType::NoRot2D);
        assert_eq!(e.inverse * Vec4::new(4.0, 1.0, 0.0, 1.0), Vec4::new(0.0, 0.0, 0.0, 1.0));
    }

    #[test]
    fn glload_identity_keeps_the_flags_and_a_failed_inversion_sets_singular() {
        let mut s = Matrices::default().modelview;
        *s.top_mut() = frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
        s.loaded();
        s.identity_loaded();
        // Still "general": a glRotate now takes the full product, as in Mesa.
        assert!(s.is_general());
        scale(s.top_mut(), 0.0, 1.0, 1.0);
        s.multiplied(flags::GENERAL_SCALE);
        s.analyse();
        assert_ne!(s.analysis().flags & flags::SINGULAR, 0);
        assert_eq!(s.analysis().inverse, Mat4::IDENTITY);
    }

    #[test]
    fn affine_inversions_keep_the_last_row_of_the_previous_inverse() {
        // Mesa's invert_matrix_3d writes the top three rows of GLmatrix::inv only (observed through
        // glGetTexGenfv(GL_EYE_PLANE) of (0, 0, 0, 1): c_tests/matrix_inverse.c).
        let persp = Mat4::from_cols_array(&[1., 0., 0., 0., 0., 1., 0., 0., 0.5, 0.25, -1.2, -1., 0., 0., -2., 0.]);
        let mut s = Matrices::default().modelview;
        *s.top_mut() = persp;
        s.loaded();
        let row = s.inverse().row(3);
        assert_ne!(row, Vec4::W);
        *s.top_mut() =
            Mat4::from_translation(glam::Vec3::new(1.0, 2.0, 3.0)) * Mat4::from_scale(glam::Vec3::new(2.0, 1.0, 1.0));
        s.loaded();
        let r = rotate(30.0, 1.0, 1.0, 0.0);
        *s.top_mut() = mul_affine(s.top(), &r);
        s.multiplied(flags::ROTATION);
        assert_eq!(s.inverse().row(3), row);
    }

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
