//! GLU 1.3's viewing functions as safe f64 code, following Mesa's GLU 9.0.2 at degenerate input (see
//! `shared/reference/mesa-behaviour.md` §c and CONFORMANCE.md).
//!
//! gluPerspective, gluProject and gluUnProject compute in f64; gluLookAt computes its basis in f32 exactly as Mesa's
//! GLU does, so that the matrices it issues are the same bits.

pub mod tess;

use crate::command::Command;
use crate::context::Context;
use crate::error::GlError;
use crate::framebuffer::ColorStorage;
use crate::state::MatrixArg;
use glam::{DMat4, DVec3, Mat4, Vec3};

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

/// The inverse of a column-major 4x4 by cofactors; None when the determinant is exactly 0.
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
    let a = DMat4::from_cols_array(m);
    let det = a.determinant();
    if det == 0.0 {
        return None;
    }
    Some(a.inverse().to_cols_array())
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
    let pm = DMat4::from_cols_array(proj) * DMat4::from_cols_array(model);
    let inv = invert(&pm.to_cols_array())?;
    let vp = viewport.map(|v| v as f64);
    let v = [(win[0] - vp[0]) / vp[2] * 2.0 - 1.0, (win[1] - vp[1]) / vp[3] * 2.0 - 1.0, win[2] * 2.0 - 1.0, 1.0];
    let out = mul_vec(&inv, v);
    if out[3] == 0.0 {
        return None;
    }
    Some([out[0] / out[3], out[1] / out[3], out[2] / out[3]])
}

/// gluErrorString's text for a GL or GLU error code (Mesa GLU's wording); None for an unknown code.
///
/// ```
/// # use softgl::{GlError, glu};
/// assert_eq!(glu::error_string(GlError::InvalidEnum.code()), Some(c"invalid enumerant"));
/// assert_eq!(glu::error_string(glu::GLU_INVALID_VALUE), Some(c"invalid value"));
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
        GLU_INCOMPATIBLE_GL_VERSION => c"incompatible gl version",
        tess::GLU_TESS_MISSING_BEGIN_POLYGON => c"gluTessBeginPolygon() must precede a gluTessEndPolygon()",
        tess::GLU_TESS_MISSING_BEGIN_CONTOUR => c"gluTessBeginContour() must precede a gluTessEndContour()",
        tess::GLU_TESS_MISSING_END_POLYGON => c"gluTessEndPolygon() must follow a gluTessBeginPolygon()",
        tess::GLU_TESS_MISSING_END_CONTOUR => c"gluTessEndContour() must follow a gluTessBeginContour()",
        tess::GLU_TESS_COORD_TOO_LARGE => c"a coordinate is too large",
        tess::GLU_TESS_NEED_COMBINE_CALLBACK => c"need combine callback",
        _ => return None,
    })
}

/// GLU_INVALID_ENUM.
pub const GLU_INVALID_ENUM: u32 = 100900;
/// GLU_INVALID_VALUE.
pub const GLU_INVALID_VALUE: u32 = 100901;
/// GLU_OUT_OF_MEMORY.
pub const GLU_OUT_OF_MEMORY: u32 = 100902;
/// GLU_INCOMPATIBLE_GL_VERSION.
pub const GLU_INCOMPATIBLE_GL_VERSION: u32 = 100903;
/// GLU_INVALID_OPERATION.
pub const GLU_INVALID_OPERATION: u32 = 100904;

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
