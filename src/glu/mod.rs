//! GLU 1.3's viewing functions as safe f64 code, following Mesa's GLU 9.0.2 at degenerate input (see
//! `shared/reference/mesa-behaviour.md` §c and CONFORMANCE.md).
//!
//! gluPerspective, gluProject, gluUnProject and gluUnProject4 compute in f64 (the inverse by Mesa's GLU's cofactor
//! expansion, term by term); gluLookAt computes its basis in f32 exactly as Mesa's GLU does, so that the matrices
//! it issues are the same bits. The quadrics are in [`quadric`], every `GLU_*` constant in [`enums`].

pub mod tess;

use crate::command::Command;
use crate::context::Context;
use crate::error::GlError;
use crate::framebuffer::ColorStorage;
use crate::state::MatrixArg;
use glam::{DMat4, DVec3, Mat4, Vec3};

pub mod enums;
pub mod mipmap;
pub mod nurbs;
pub mod quadric;

pub use enums::{
    GLU_INCOMPATIBLE_GL_VERSION, GLU_INVALID_ENUM, GLU_INVALID_OPERATION, GLU_INVALID_VALUE, GLU_OUT_OF_MEMORY,
};

/// gluPerspective: multiplies the current matrix by a perspective projection.
///
/// ```
/// use softgl::{Context, ContextConfig, MatrixMode, glu};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.matrix_mode(MatrixMode::Projection).unwrap();
/// glu::perspective(&mut ctx, 60.0, 1.0, 1.0, 100.0).unwrap();
/// assert_eq!(ctx.state().matrices.projection.top().w_axis.z, (-2.0 * 100.0 / 99.0f64) as f32);
/// ```
///
/// Returns without any GL call when far == near, sin(fovy/2) == 0 or aspect == 0, as Mesa's GLU does.
///
/// # Errors
/// The error of the glMultMatrix it issues (GL_INVALID_OPERATION between glBegin and glEnd).
pub fn perspective<C: ColorStorage>(
    ctx: &mut Context<C>,
    fovy: f64,
    aspect: f64,
    near: f64,
    far: f64,
) -> Result<(), GlError> {
    let radians = fovy / 2.0 * std::f64::consts::PI / 180.0;
    let delta_z = far - near;
    let sine = radians.sin();
    if delta_z == 0.0 || sine == 0.0 || aspect == 0.0 {
        return Ok(());
    }
    let cot = radians.cos() / sine;
    let mut m = [0.0f64; 16];
    m[0] = cot / aspect;
    m[5] = cot;
    m[10] = -(far + near) / delta_z;
    m[11] = -1.0;
    m[14] = -2.0 * near * far / delta_z;
    ctx.submit(Command::MultMatrix(Box::new(DMat4::from_cols_array(&m).into())))
}

/// Normalizes in f32, leaving a zero vector as it is (Mesa GLU's normalize returns early when the length is 0).
fn normalize_f32(v: Vec3) -> Vec3 {
    let r = (v.x * v.x + v.y * v.y + v.z * v.z).sqrt();
    if r == 0.0 { v } else { Vec3::new(v.x / r, v.y / r, v.z / r) }
}

/// The f32 cross product in Mesa GLU's order of operations.
fn cross_f32(a: Vec3, b: Vec3) -> Vec3 {
    Vec3::new(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x)
}

/// gluLookAt: multiplies the current matrix by a viewing transform from `eye` towards `center` with `up`.
///
/// The basis is computed in f32: forward = normalize(center − eye), side = normalize(forward × up),
/// up′ = side × forward; eye == center or up ∥ forward give zero rows, as in Mesa.
///
/// ```
/// # use glam::Vec4;
/// # use softgl::{Context, ContextConfig, glu};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// glu::look_at(&mut ctx, [0.0, 0.0, 5.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]).unwrap();
/// let m = *ctx.state().matrices.modelview.top();
/// assert_eq!(m * Vec4::new(0.0, 0.0, 5.0, 1.0), Vec4::W); // the eye goes to the origin
/// assert_eq!(m * Vec4::W, Vec4::new(0.0, 0.0, -5.0, 1.0)); // the centre lies along -z
/// ```
///
/// # Errors
/// The error of the glMultMatrix / glTranslate it issues.
pub fn look_at<C: ColorStorage>(
    ctx: &mut Context<C>,
    eye: [f64; 3],
    center: [f64; 3],
    up: [f64; 3],
) -> Result<(), GlError> {
    let f = Vec3::new((center[0] - eye[0]) as f32, (center[1] - eye[1]) as f32, (center[2] - eye[2]) as f32);
    let up64 = up;
    let up = Vec3::new(up[0] as f32, up[1] as f32, up[2] as f32);
    let forward = normalize_f32(f);
    let side = normalize_f32(cross_f32(forward, up));
    let up2 = cross_f32(side, forward);
    // Rows side, up′, −forward; column-major storage puts row r, column c at [c * 4 + r].
    let mut m = Mat4::IDENTITY.to_cols_array();
    for c in 0..3 {
        m[c * 4] = side[c];
        m[c * 4 + 1] = up2[c];
        m[c * 4 + 2] = -forward[c];
    }
    // The f64 stacks (Precision::Double) get the same basis computed in f64.
    let (e, c, u) = (DVec3::from_array(eye), DVec3::from_array(center), DVec3::from_array(up64));
    let forward64 = (c - e).normalize_or_zero();
    let side64 = forward64.cross(u).normalize_or_zero();
    let up64 = side64.cross(forward64);
    let basis64 =
        DMat4::from_cols(side64.extend(0.0), up64.extend(0.0), (-forward64).extend(0.0), glam::DVec4::W).transpose();
    ctx.submit(Command::MultMatrix(Box::new(MatrixArg { single: Mat4::from_cols_array(&m), double: basis64 })))?;
    ctx.submit(Command::Translate(-e))
}

/// gluOrtho2D: glOrtho(left, right, bottom, top, −1, 1).
///
/// ```
/// # use glam::Vec4;
/// # use softgl::{Context, ContextConfig, GlError, glu};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// glu::ortho_2d(&mut ctx, 0.0, 8.0, 0.0, 4.0).unwrap();
/// let m = *ctx.state().matrices.modelview.top();
/// assert_eq!(m * Vec4::new(8.0, 4.0, 0.0, 1.0), Vec4::new(1.0, 1.0, 0.0, 1.0)); // the top right corner
/// assert_eq!(glu::ortho_2d(&mut ctx, 1.0, 1.0, 0.0, 1.0), Err(GlError::InvalidValue));
/// ```
///
/// # Errors
/// As glOrtho.
pub fn ortho_2d<C: ColorStorage>(
    ctx: &mut Context<C>,
    left: f64,
    right: f64,
    bottom: f64,
    top: f64,
) -> Result<(), GlError> {
    ctx.submit(Command::Ortho([left, right, bottom, top, -1.0, 1.0]))
}

/// gluPickMatrix: restricts drawing to a `dx` × `dy` region centred on (x, y) of `viewport`.
/// Does nothing when dx <= 0 or dy <= 0, as Mesa's GLU.
///
/// ```
/// # use glam::{Mat4, Vec4};
/// # use softgl::{Context, ContextConfig, glu};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// glu::pick_matrix(&mut ctx, 4.0, 4.0, 0.0, 2.0, [0, 0, 8, 8]).unwrap(); // dx = 0: nothing
/// assert_eq!(*ctx.state().matrices.modelview.top(), Mat4::IDENTITY);
/// // A 2x2 region centred on window (2, 6), NDC (-0.5, 0.5), is stretched over the view.
/// glu::pick_matrix(&mut ctx, 2.0, 6.0, 2.0, 2.0, [0, 0, 8, 8]).unwrap();
/// let m = *ctx.state().matrices.modelview.top();
/// assert_eq!(m * Vec4::new(-0.5, 0.5, 0.0, 1.0), Vec4::W);
/// assert_eq!(m.x_axis.x, 4.0);
/// ```
///
/// # Errors
/// The error of the glTranslate / glScale it issues.
pub fn pick_matrix<C: ColorStorage>(
    ctx: &mut Context<C>,
    x: f64,
    y: f64,
    dx: f64,
    dy: f64,
    viewport: [i32; 4],
) -> Result<(), GlError> {
    if dx <= 0.0 || dy <= 0.0 {
        return Ok(());
    }
    let vp = viewport.map(|v| v as f64);
    ctx.submit(Command::Translate(DVec3::new(
        (vp[2] - 2.0 * (x - vp[0])) / dx,
        (vp[3] - 2.0 * (y - vp[1])) / dy,
        0.0,
    )))?;
    ctx.submit(Command::Scale(DVec3::new(vp[2] / dx, vp[3] / dy, 1.0)))
}

/// `m · v` for a column-major f64 matrix.
fn mul_vec(m: &[f64; 16], v: [f64; 4]) -> [f64; 4] {
    let mut out = [0.0; 4];
    for (i, o) in out.iter_mut().enumerate() {
        *o = v[0] * m[i] + v[1] * m[4 + i] + v[2] * m[8 + i] + v[3] * m[12 + i];
    }
    out
}

/// gluProject: window coordinates of an object point. None (GLU_FALSE) when the clip w is exactly 0.
///
/// ```
/// let identity = glam::DMat4::IDENTITY.to_cols_array();
/// let w = softgl::glu::project([0.5, -0.5, 0.0], &identity, &identity, [0, 0, 100, 50]).unwrap();
/// assert_eq!(w, [75.0, 12.5, 0.5]);
/// ```
///
/// No sign check: points behind the eye come back mirrored, as in Mesa. glDepthRange is not applied.
pub fn project(obj: [f64; 3], model: &[f64; 16], proj: &[f64; 16], viewport: [i32; 4]) -> Option<[f64; 3]> {
    let eye = mul_vec(model, [obj[0], obj[1], obj[2], 1.0]);
    let clip = mul_vec(proj, eye);
    if clip[3] == 0.0 {
        return None;
    }
    let n = [clip[0] / clip[3], clip[1] / clip[3], clip[2] / clip[3]];
    let vp = viewport.map(|v| v as f64);
    Some([(n[0] * 0.5 + 0.5) * vp[2] + vp[0], (n[1] * 0.5 + 0.5) * vp[3] + vp[1], n[2] * 0.5 + 0.5])
}

/// The cofactor terms of Mesa's GLU's inverse (`__gluInvertMatrixd`), in its order: for each output entry, six
/// signed triple products of the column-major input `m`, summed left to right.
const COFACTORS: [[(f64, [usize; 3]); 6]; 16] = {
    const P: f64 = 1.0;
    const N: f64 = -1.0;
    [
        [(P, [5, 10, 15]), (N, [5, 11, 14]), (N, [9, 6, 15]), (P, [9, 7, 14]), (P, [13, 6, 11]), (N, [13, 7, 10])],
        [(N, [1, 10, 15]), (P, [1, 11, 14]), (P, [9, 2, 15]), (N, [9, 3, 14]), (N, [13, 2, 11]), (P, [13, 3, 10])],
        [(P, [1, 6, 15]), (N, [1, 7, 14]), (N, [5, 2, 15]), (P, [5, 3, 14]), (P, [13, 2, 7]), (N, [13, 3, 6])],
        [(N, [1, 6, 11]), (P, [1, 7, 10]), (P, [5, 2, 11]), (N, [5, 3, 10]), (N, [9, 2, 7]), (P, [9, 3, 6])],
        [(N, [4, 10, 15]), (P, [4, 11, 14]), (P, [8, 6, 15]), (N, [8, 7, 14]), (N, [12, 6, 11]), (P, [12, 7, 10])],
        [(P, [0, 10, 15]), (N, [0, 11, 14]), (N, [8, 2, 15]), (P, [8, 3, 14]), (P, [12, 2, 11]), (N, [12, 3, 10])],
        [(N, [0, 6, 15]), (P, [0, 7, 14]), (P, [4, 2, 15]), (N, [4, 3, 14]), (N, [12, 2, 7]), (P, [12, 3, 6])],
        [(P, [0, 6, 11]), (N, [0, 7, 10]), (N, [4, 2, 11]), (P, [4, 3, 10]), (P, [8, 2, 7]), (N, [8, 3, 6])],
        [(P, [4, 9, 15]), (N, [4, 11, 13]), (N, [8, 5, 15]), (P, [8, 7, 13]), (P, [12, 5, 11]), (N, [12, 7, 9])],
        [(N, [0, 9, 15]), (P, [0, 11, 13]), (P, [8, 1, 15]), (N, [8, 3, 13]), (N, [12, 1, 11]), (P, [12, 3, 9])],
        [(P, [0, 5, 15]), (N, [0, 7, 13]), (N, [4, 1, 15]), (P, [4, 3, 13]), (P, [12, 1, 7]), (N, [12, 3, 5])],
        [(N, [0, 5, 11]), (P, [0, 7, 9]), (P, [4, 1, 11]), (N, [4, 3, 9]), (N, [8, 1, 7]), (P, [8, 3, 5])],
        [(N, [4, 9, 14]), (P, [4, 10, 13]), (P, [8, 5, 14]), (N, [8, 6, 13]), (N, [12, 5, 10]), (P, [12, 6, 9])],
        [(P, [0, 9, 14]), (N, [0, 10, 13]), (N, [8, 1, 14]), (P, [8, 2, 13]), (P, [12, 1, 10]), (N, [12, 2, 9])],
        [(N, [0, 5, 14]), (P, [0, 6, 13]), (P, [4, 1, 14]), (N, [4, 2, 13]), (N, [12, 1, 6]), (P, [12, 2, 5])],
        [(P, [0, 5, 10]), (N, [0, 6, 9]), (N, [4, 1, 10]), (P, [4, 2, 9]), (P, [8, 1, 6]), (N, [8, 2, 5])],
    ]
};

/// The inverse of a column-major 4x4 by cofactors, as Mesa's GLU computes it (the adjugate's terms in its order,
/// the determinant along the first column, then each entry times 1/det); None when the determinant is exactly 0.
///
/// ```
/// # use glam::{DMat4, DVec3};
/// # use softgl::glu::invert;
/// let m = DMat4::from_scale(DVec3::new(2.0, 4.0, 8.0)).to_cols_array();
/// let inv = DMat4::from_cols_array(&invert(&m).unwrap());
/// assert_eq!(inv, DMat4::from_scale(DVec3::new(0.5, 0.25, 0.125)));
/// assert_eq!(invert(&[0.0; 16]), None); // singular
/// ```
pub fn invert(m: &[f64; 16]) -> Option<[f64; 16]> {
    let mut inv = [0.0f64; 16];
    for (out, terms) in inv.iter_mut().zip(&COFACTORS) {
        // The first term's sign applies to its first factor, as C's `-m[4]*m[10]*m[15]` (the same value).
        let mut acc = terms[0].0 * m[terms[0].1[0]] * m[terms[0].1[1]] * m[terms[0].1[2]];
        for &(sign, [a, b, c]) in &terms[1..] {
            let p = m[a] * m[b] * m[c];
            acc = if sign > 0.0 { acc + p } else { acc - p };
        }
        *out = acc;
    }
    let det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
    if det == 0.0 {
        return None;
    }
    let det = 1.0 / det;
    Some(inv.map(|v| v * det))
}

/// P·M for column-major `model` and `proj`, summed as Mesa's GLU's `__gluMultMatricesd(model, proj)`.
fn proj_times_model(model: &[f64; 16], proj: &[f64; 16]) -> [f64; 16] {
    let mut r = [0.0; 16];
    for i in 0..4 {
        for j in 0..4 {
            r[i * 4 + j] = model[i * 4] * proj[j]
                + model[i * 4 + 1] * proj[4 + j]
                + model[i * 4 + 2] * proj[8 + j]
                + model[i * 4 + 3] * proj[12 + j];
        }
    }
    r
}

/// gluUnProject: object coordinates of a window point. None (GLU_FALSE) when P·M is singular or the result's w
/// is exactly 0.
///
/// ```
/// # use softgl::glu;
/// let identity = glam::DMat4::IDENTITY.to_cols_array();
/// let obj = glu::unproject([75.0, 12.5, 0.5], &identity, &identity, [0, 0, 100, 50]).unwrap();
/// assert_eq!(obj, [0.5, -0.5, 0.0]); // the inverse of the `project` example
/// assert_eq!(glu::unproject([0.0; 3], &[0.0; 16], &identity, [0, 0, 100, 50]), None);
/// ```
pub fn unproject(win: [f64; 3], model: &[f64; 16], proj: &[f64; 16], viewport: [i32; 4]) -> Option<[f64; 3]> {
    let inv = invert(&proj_times_model(model, proj))?;
    let vp = viewport.map(|v| v as f64);
    let v = [(win[0] - vp[0]) / vp[2] * 2.0 - 1.0, (win[1] - vp[1]) / vp[3] * 2.0 - 1.0, win[2] * 2.0 - 1.0, 1.0];
    let out = mul_vec(&inv, v);
    if out[3] == 0.0 {
        return None;
    }
    Some([out[0] / out[3], out[1] / out[3], out[2] / out[3]])
}

/// gluUnProject4: the homogeneous object coordinates of a window point with clip w `clip_w`, its depth mapped
/// from `near`..`far` (glDepthRange's) to −1..1. None (GLU_FALSE) when P·M is singular or the result's w is
/// exactly 0; the result is not divided by w.
///
/// ```
/// # use softgl::glu;
/// let identity = glam::DMat4::IDENTITY.to_cols_array();
/// let o = glu::unproject4([75.0, 12.5, 0.75], 1.0, &identity, &identity, [0, 0, 100, 50], 0.5, 1.0).unwrap();
/// assert_eq!(o, [0.5, -0.5, 0.0, 1.0]); // depth 0.75 is the middle of 0.5..1
/// assert_eq!(glu::unproject4([0.0; 3], 0.0, &identity, &identity, [0, 0, 100, 50], 0.0, 1.0), None); // w = 0
/// ```
#[allow(clippy::too_many_arguments)]
pub fn unproject4(
    win: [f64; 3],
    clip_w: f64,
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: [i32; 4],
    near: f64,
    far: f64,
) -> Option<[f64; 4]> {
    let inv = invert(&proj_times_model(model, proj))?;
    let vp = viewport.map(|v| v as f64);
    let z = (win[2] - near) / (far - near);
    let v = [(win[0] - vp[0]) / vp[2] * 2.0 - 1.0, (win[1] - vp[1]) / vp[3] * 2.0 - 1.0, z * 2.0 - 1.0, clip_w];
    let out = mul_vec(&inv, v);
    if out[3] == 0.0 {
        return None;
    }
    Some(out)
}

/// gluErrorString's text for a GL or GLU error code, in Mesa GLU 9.0.2's words (the tessellator's and NURBS's
/// errors included); None for an unknown code.
///
/// ```
/// # use softgl::{GlError, glu};
/// # use softgl::glu::enums::*;
/// assert_eq!(glu::error_string(GlError::InvalidEnum.code()), Some(c"invalid enumerant"));
/// assert_eq!(glu::error_string(GLU_INVALID_VALUE), Some(c"invalid value"));
/// assert_eq!(glu::error_string(GLU_TESS_NEED_COMBINE_CALLBACK), Some(c"need combine callback"));
/// assert_eq!(glu::error_string(GLU_NURBS_ERROR1), Some(c"spline order un-supported"));
/// assert_eq!(glu::error_string(0), Some(c"no error"));
/// assert_eq!(glu::error_string(1), None);
/// ```
pub fn error_string(code: u32) -> Option<&'static std::ffi::CStr> {
    use crate::enums::*;
    Some(match code {
        GL_NO_ERROR => c"no error",
        GL_INVALID_ENUM | GLU_INVALID_ENUM => c"invalid enumerant",
        GL_INVALID_VALUE | GLU_INVALID_VALUE => c"invalid value",
        GL_INVALID_OPERATION | GLU_INVALID_OPERATION => c"invalid operation",
        GL_STACK_OVERFLOW => c"stack overflow",
        GL_STACK_UNDERFLOW => c"stack underflow",
        GL_OUT_OF_MEMORY | GLU_OUT_OF_MEMORY => c"out of memory",
        // GL_INVALID_FRAMEBUFFER_OPERATION and GL_TABLE_TOO_LARGE (the imaging subset), which Mesa's GLU knows.
        0x0506 => c"invalid framebuffer operation",
        0x8031 => c"table too large",
        GLU_INCOMPATIBLE_GL_VERSION => c"incompatible gl version",
        enums::GLU_TESS_ERROR1..=enums::GLU_TESS_ERROR6 => TESS_ERRORS[(code - enums::GLU_TESS_ERROR1) as usize],
        enums::GLU_NURBS_ERROR1..=enums::GLU_NURBS_ERROR37 => NURBS_ERRORS[(code - enums::GLU_NURBS_ERROR1) as usize],
        _ => return None,
    })
}

/// The tessellator's errors GLU_TESS_ERROR1..6 (GLU_TESS_MISSING_BEGIN_POLYGON ..
/// GLU_TESS_NEED_COMBINE_CALLBACK), Mesa GLU's strings.
const TESS_ERRORS: [&std::ffi::CStr; 6] = [
    c"gluTessBeginPolygon() must precede a gluTessEndPolygon()",
    c"gluTessBeginContour() must precede a gluTessEndContour()",
    c"gluTessEndPolygon() must follow a gluTessBeginPolygon()",
    c"gluTessEndContour() must follow a gluTessBeginContour()",
    c"a coordinate is too large",
    c"need combine callback",
];

/// The NURBS errors GLU_NURBS_ERROR1..37, Mesa GLU's strings (its spelling kept).
const NURBS_ERRORS: [&std::ffi::CStr; 37] = [
    c"spline order un-supported",
    c"too few knots",
    c"valid knot range is empty",
    c"decreasing knot sequence knot",
    c"knot multiplicity greater than order of spline",
    c"gluEndCurve() must follow gluBeginCurve()",
    c"gluBeginCurve() must precede gluEndCurve()",
    c"missing or extra geometric data",
    c"can't draw piecewise linear trimming curves",
    c"missing or extra domain data",
    c"missing or extra domain data",
    c"gluEndTrim() must precede gluEndSurface()",
    c"gluBeginSurface() must precede gluEndSurface()",
    c"curve of improper type passed as trim curve",
    c"gluBeginSurface() must precede gluBeginTrim()",
    c"gluEndTrim() must follow gluBeginTrim()",
    c"gluBeginTrim() must precede gluEndTrim()",
    c"invalid or missing trim curve",
    c"gluBeginTrim() must precede gluPwlCurve()",
    c"piecewise linear trimming curve referenced twice",
    c"piecewise linear trimming curve and nurbs curve mixed",
    c"improper usage of trim data type",
    c"nurbs curve referenced twice",
    c"nurbs curve and piecewise linear trimming curve mixed",
    c"nurbs surface referenced twice",
    c"invalid property",
    c"gluEndSurface() must follow gluBeginSurface()",
    c"intersecting or misoriented trim curves",
    c"intersecting trim curves",
    c"UNUSED",
    c"unconnected trim curves",
    c"unknown knot error",
    c"negative vertex count encountered",
    c"negative byte-stride encounteed",
    c"unknown type descriptor",
    c"null control point reference",
    c"duplicate point on piecewise linear trimming curve",
];

/// gluGetString: GLU_VERSION "1.3", GLU_EXTENSIONS Mesa GLU 9.0.2's list (with its trailing space); None (NULL)
/// for another name.
///
/// ```
/// # use softgl::glu::{self, enums::*};
/// assert_eq!(glu::get_string(GLU_VERSION), Some(c"1.3"));
/// assert_eq!(glu::get_string(0), None);
/// ```
pub fn get_string(name: u32) -> Option<&'static std::ffi::CStr> {
    match name {
        enums::GLU_VERSION => Some(c"1.3"),
        enums::GLU_EXTENSIONS => Some(c"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess "),
        _ => None,
    }
}

/// gluCheckExtension (GLU 1.3): whether `name` is one of the words of `list`, words being separated by spaces
/// only (as GLU's strtok on " "); an empty name matches nothing.
///
/// ```
/// # use softgl::glu::check_extension;
/// assert!(check_extension(b"GL_EXT_b", b"GL_EXT_a  GL_EXT_b "));
/// assert!(!check_extension(b"GL_EXT", b"GL_EXT_a")); // whole words only
/// assert!(!check_extension(b"b", b"a\tb")); // a tab does not separate
/// ```
pub fn check_extension(name: &[u8], list: &[u8]) -> bool {
    list.split(|&b| b == b' ').any(|w| !w.is_empty() && w == name)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::ContextConfig;
    use glam::DVec4;

    fn ident() -> [f64; 16] {
        DMat4::IDENTITY.to_cols_array()
    }

    #[test]
    fn project_unproject_round_trip() {
        let model = DMat4::from_translation(glam::DVec3::new(0.0, 0.0, -5.0)).to_cols_array();
        let f = 1.0 / (30f64.to_radians()).tan();
        let proj = DMat4::from_cols(
            DVec4::new(f, 0.0, 0.0, 0.0),
            DVec4::new(0.0, f, 0.0, 0.0),
            DVec4::new(0.0, 0.0, -11.0 / 9.0, -1.0),
            DVec4::new(0.0, 0.0, -20.0 / 9.0, 0.0),
        )
        .to_cols_array();
        let vp = [0, 0, 100, 50];
        let w = project([0.3, -0.2, 1.0], &model, &proj, vp).unwrap();
        let o = unproject(w, &model, &proj, vp).unwrap();
        assert!((o[0] - 0.3).abs() < 1e-12 && (o[1] + 0.2).abs() < 1e-12 && (o[2] - 1.0).abs() < 1e-12);
        // w == 0 and a singular matrix give GLU_FALSE.
        let mut zero_w = ident();
        zero_w[15] = 0.0;
        assert!(project([0.0, 0.0, 0.0], &ident(), &zero_w, vp).is_none());
        assert!(unproject([1.0, 1.0, 0.5], &[0.0; 16], &ident(), vp).is_none());
    }

    #[test]
    fn degenerate_perspective_is_a_no_op() {
        let mut c = Context::with_size(ContextConfig::default(), 4, 4);
        perspective(&mut c, 0.0, 1.0, 1.0, 10.0).unwrap();
        perspective(&mut c, 60.0, 0.0, 1.0, 10.0).unwrap();
        perspective(&mut c, 60.0, 1.0, 5.0, 5.0).unwrap();
        assert_eq!(*c.state().matrices.modelview.top(), Mat4::IDENTITY);
        look_at(&mut c, [0.0, 0.0, 5.0], [0.0, 0.0, 5.0], [0.0, 1.0, 0.0]).unwrap();
        let m = c.state().matrices.modelview.top().to_cols_array();
        assert_eq!(&m[..12], &[0.0; 12]);
    }
}
