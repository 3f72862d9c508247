//! The GL 1.x entry points (`<GL/gl.h>`). Each decodes its arguments and calls the safe API in `context.rs`; see
//! `ffi/mod.rs` for the rules they share. Links go to the Khronos reference pages.

#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::types::*;
use super::{cmd, dec, gl, read_array, with_current, write_values};
use crate::enums::*;
use crate::error::GlError;
use crate::state::lighting::{LightModelParam, LightParam, MAX_LIGHTS, MaterialParam};
use glam::{DMat4, DVec3, DVec4, Mat4, Vec3, Vec4};
use libc::c_void;

// Integer-to-float conversions of GL 1.5 Table 2.9, as Mesa computes them.
fn byte_to_float(b: i8) -> f32 {
    (2.0 * b as f32 + 1.0) * (1.0 / 255.0)
}
fn short_to_float(s: i16) -> f32 {
    (2.0 * s as f32 + 1.0) * (1.0 / 65535.0)
}
fn int_to_float(i: i32) -> f32 {
    ((2.0 * i as f64 + 1.0) * (1.0 / 4294967295.0)) as f32
}
fn ubyte_to_float(u: u8) -> f32 {
    u as f32 / 255.0
}
fn ushort_to_float(u: u16) -> f32 {
    u as f32 * (1.0 / 65535.0)
}
fn uint_to_float(u: u32) -> f32 {
    (u as f64 * (1.0 / 4294967295.0)) as f32
}

// ----- matrices -------------------------------------------------------------------------------------------------

/// glMatrixMode: GL_MODELVIEW, GL_PROJECTION or GL_TEXTURE.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glMatrixMode.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glMatrixMode(mode: GLenum) {
    cmd(|c| c.matrix_mode(dec(mode)?))
}

/// glLoadIdentity.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glLoadIdentity.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glLoadIdentity() {
    cmd(|c| c.load_identity())
}

/// glLoadMatrixf: `m` holds 16 floats, column-major (null: GL_INVALID_VALUE).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glLoadMatrix.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadMatrixf(m: *const GLfloat) {
    // SAFETY: the caller provides 16 floats or null.
    cmd(|c| c.load_matrix(Mat4::from_cols_array(&unsafe { read_array::<f32, 16>(m) }?)))
}

/// glLoadMatrixd: `m` holds 16 doubles, column-major, converted to float (and kept as doubles too under softgl's
/// f64 vertex path) (null: GL_INVALID_VALUE).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glLoadMatrix.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadMatrixd(m: *const GLdouble) {
    // SAFETY: the caller provides 16 doubles or null.
    cmd(|c| c.load_matrix(DMat4::from_cols_array(&unsafe { read_array::<f64, 16>(m) }?)))
}

/// glMultMatrixf: current = current · m, `m` 16 floats column-major (null: GL_INVALID_VALUE).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glMultMatrix.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultMatrixf(m: *const GLfloat) {
    // SAFETY: the caller provides 16 floats or null.
    cmd(|c| c.mult_matrix(Mat4::from_cols_array(&unsafe { read_array::<f32, 16>(m) }?)))
}

/// glMultMatrixd: as glMultMatrixf with doubles converted to float.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glMultMatrix.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultMatrixd(m: *const GLdouble) {
    // SAFETY: the caller provides 16 doubles or null.
    cmd(|c| c.mult_matrix(DMat4::from_cols_array(&unsafe { read_array::<f64, 16>(m) }?)))
}

/// glPushMatrix: GL_STACK_OVERFLOW when the stack is full (32 / 32 / 10 deep).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glPushMatrix.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glPushMatrix() {
    cmd(|c| c.push_matrix())
}

/// glPopMatrix: GL_STACK_UNDERFLOW when one matrix is left.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glPushMatrix.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glPopMatrix() {
    cmd(|c| c.pop_matrix())
}

/// glTranslatef.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glTranslate.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glTranslatef(x: GLfloat, y: GLfloat, z: GLfloat) {
    cmd(|c| c.translate(Vec3::new(x, y, z)))
}

/// glTranslated (converted to float).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glTranslate.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble) {
    cmd(|c| c.translate(DVec3::new(x, y, z)))
}

/// glRotatef: `angle` degrees about (x, y, z).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glRotate.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glRotatef(angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
    cmd(|c| c.rotate(angle, Vec3::new(x, y, z)))
}

/// glRotated (converted to float).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glRotate.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glRotated(angle: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) {
    cmd(|c| c.rotate(angle, DVec3::new(x, y, z)))
}

/// glScalef.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glScale.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glScalef(x: GLfloat, y: GLfloat, z: GLfloat) {
    cmd(|c| c.scale(Vec3::new(x, y, z)))
}

/// glScaled (converted to float).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glScale.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glScaled(x: GLdouble, y: GLdouble, z: GLdouble) {
    cmd(|c| c.scale(DVec3::new(x, y, z)))
}

/// glOrtho: GL_INVALID_VALUE when left == right, bottom == top or near == far after conversion to float.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glOrtho.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glOrtho(
    left: GLdouble,
    right: GLdouble,
    bottom: GLdouble,
    top: GLdouble,
    zNear: GLdouble,
    zFar: GLdouble,
) {
    cmd(|c| c.ortho(left, right, bottom, top, zNear, zFar))
}

/// glFrustum: GL_INVALID_VALUE when near <= 0, far <= 0, near == far, left == right or bottom == top (after
/// conversion to float).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glFrustum.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glFrustum(
    left: GLdouble,
    right: GLdouble,
    bottom: GLdouble,
    top: GLdouble,
    zNear: GLdouble,
    zFar: GLdouble,
) {
    cmd(|c| c.frustum(left, right, bottom, top, zNear, zFar))
}

/// glViewport: GL_INVALID_VALUE for a negative size; the position is clamped to [−32768, 32767] and the size to
/// 16384, as in Mesa.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glViewport.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glViewport(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    cmd(|c| c.viewport(x, y, width, height))
}

/// glDepthRange: both clamped to [0, 1] (NaN stored as 0).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glDepthRange.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glDepthRange(zNear: GLclampd, zFar: GLclampd) {
    cmd(|c| c.depth_range(zNear, zFar))
}

/// glScissor: GL_INVALID_VALUE for a negative size.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glScissor.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glScissor(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    cmd(|c| c.scissor(x, y, width, height))
}

// ----- primitives -----------------------------------------------------------------------------------------------

/// glBegin: GL_POINTS … GL_POLYGON; GL_INVALID_OPERATION inside another glBegin, GL_INVALID_ENUM otherwise.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glBegin.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glBegin(mode: GLenum) {
    cmd(|c| c.begin(dec(mode)?))
}

/// glEnd: draws the primitive; GL_INVALID_OPERATION without a glBegin.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glBegin.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glEnd() {
    gl(|c| c.end())
}

// ----- vertex attributes (generated once from a table; edit freely) -------------------------------------------

/// glVertex2s: a vertex at (x, y), with z = 0 and w = 1. Outside glBegin/glEnd it does nothing.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glVertex.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex2s(x: GLshort, y: GLshort) {
    gl(|c| {
        c.vertex(DVec4::new(x as f64, y as f64, 0.0, 1.0));
        Ok(())
    })
}

/// glVertex2sv: as glVertex2s, from `v`, which must hold 2 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 2 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2sv(v: *const GLshort) {
    gl(|c| {
        // SAFETY: the caller provides 2 values or null.
        let v = unsafe { read_array::<GLshort, 2>(v) }?;
        c.vertex(DVec4::new(v[0] as f64, v[1] as f64, 0.0, 1.0));
        Ok(())
    })
}

/// glVertex2i: a vertex at (x, y), with z = 0 and w = 1. Outside glBegin/glEnd it does nothing.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glVertex.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex2i(x: GLint, y: GLint) {
    gl(|c| {
        c.vertex(DVec4::new(x as f64, y as f64, 0.0, 1.0));
        Ok(())
    })
}

/// glVertex2iv: as glVertex2i, from `v`, which must hold 2 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 2 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2iv(v: *const GLint) {
    gl(|c| {
        // SAFETY: the caller provides 2 values or null.
        let v = unsafe { read_array::<GLint, 2>(v) }?;
        c.vertex(DVec4::new(v[0] as f64, v[1] as f64, 0.0, 1.0));
        Ok(())
    })
}

/// glVertex2f: a vertex at (x, y), with z = 0 and w = 1. Outside glBegin/glEnd it does nothing.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glVertex.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex2f(x: GLfloat, y: GLfloat) {
    gl(|c| {
        c.vertex(Vec4::new(x, y, 0.0, 1.0));
        Ok(())
    })
}

/// glVertex2fv: as glVertex2f, from `v`, which must hold 2 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 2 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2fv(v: *const GLfloat) {
    gl(|c| {
        // SAFETY: the caller provides 2 values or null.
        let v = unsafe { read_array::<GLfloat, 2>(v) }?;
        c.vertex(Vec4::new(v[0], v[1], 0.0, 1.0));
        Ok(())
    })
}

/// glVertex2d: a vertex at (x, y), with z = 0 and w = 1. Outside glBegin/glEnd it does nothing.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glVertex.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex2d(x: GLdouble, y: GLdouble) {
    gl(|c| {
        c.vertex(DVec4::new(x, y, 0.0, 1.0));
        Ok(())
    })
}

/// glVertex2dv: as glVertex2d, from `v`, which must hold 2 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 2 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2dv(v: *const GLdouble) {
    gl(|c| {
        // SAFETY: the caller provides 2 values or null.
        let v = unsafe { read_array::<GLdouble, 2>(v) }?;
        c.vertex(DVec4::new(v[0], v[1], 0.0, 1.0));
        Ok(())
    })
}

/// glVertex3s: a vertex at (x, y, z), with w = 1. Outside glBegin/glEnd it does nothing.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glVertex.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex3s(x: GLshort, y: GLshort, z: GLshort) {
    gl(|c| {
        c.vertex(DVec4::new(x as f64, y as f64, z as f64, 1.0));
        Ok(())
    })
}

/// glVertex3sv: as glVertex3s, from `v`, which must hold 3 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 3 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3sv(v: *const GLshort) {
    gl(|c| {
        // SAFETY: the caller provides 3 values or null.
        let v = unsafe { read_array::<GLshort, 3>(v) }?;
        c.vertex(DVec4::new(v[0] as f64, v[1] as f64, v[2] as f64, 1.0));
        Ok(())
    })
}

/// glVertex3i: a vertex at (x, y, z), with w = 1. Outside glBegin/glEnd it does nothing.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glVertex.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex3i(x: GLint, y: GLint, z: GLint) {
    gl(|c| {
        c.vertex(DVec4::new(x as f64, y as f64, z as f64, 1.0));
        Ok(())
    })
}

/// glVertex3iv: as glVertex3i, from `v`, which must hold 3 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 3 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3iv(v: *const GLint) {
    gl(|c| {
        // SAFETY: the caller provides 3 values or null.
        let v = unsafe { read_array::<GLint, 3>(v) }?;
        c.vertex(DVec4::new(v[0] as f64, v[1] as f64, v[2] as f64, 1.0));
        Ok(())
    })
}

/// glVertex3f: a vertex at (x, y, z), with w = 1. Outside glBegin/glEnd it does nothing.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glVertex.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    gl(|c| {
        c.vertex(Vec4::new(x, y, z, 1.0));
        Ok(())
    })
}

/// glVertex3fv: as glVertex3f, from `v`, which must hold 3 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 3 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3fv(v: *const GLfloat) {
    gl(|c| {
        // SAFETY: the caller provides 3 values or null.
        let v = unsafe { read_array::<GLfloat, 3>(v) }?;
        c.vertex(Vec4::new(v[0], v[1], v[2], 1.0));
        Ok(())
    })
}

/// glVertex3d: a vertex at (x, y, z), with w = 1. Outside glBegin/glEnd it does nothing.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glVertex.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    gl(|c| {
        c.vertex(DVec4::new(x, y, z, 1.0));
        Ok(())
    })
}

/// glVertex3dv: as glVertex3d, from `v`, which must hold 3 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 3 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3dv(v: *const GLdouble) {
    gl(|c| {
        // SAFETY: the caller provides 3 values or null.
        let v = unsafe { read_array::<GLdouble, 3>(v) }?;
        c.vertex(DVec4::new(v[0], v[1], v[2], 1.0));
        Ok(())
    })
}

/// glVertex4s: a vertex at (x, y, z, w). Outside glBegin/glEnd it does nothing.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glVertex.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    gl(|c| {
        c.vertex(DVec4::new(x as f64, y as f64, z as f64, w as f64));
        Ok(())
    })
}

/// glVertex4sv: as glVertex4s, from `v`, which must hold 4 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 4 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4sv(v: *const GLshort) {
    gl(|c| {
        // SAFETY: the caller provides 4 values or null.
        let v = unsafe { read_array::<GLshort, 4>(v) }?;
        c.vertex(DVec4::new(v[0] as f64, v[1] as f64, v[2] as f64, v[3] as f64));
        Ok(())
    })
}

/// glVertex4i: a vertex at (x, y, z, w). Outside glBegin/glEnd it does nothing.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glVertex.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex4i(x: GLint, y: GLint, z: GLint, w: GLint) {
    gl(|c| {
        c.vertex(DVec4::new(x as f64, y as f64, z as f64, w as f64));
        Ok(())
    })
}

/// glVertex4iv: as glVertex4i, from `v`, which must hold 4 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 4 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4iv(v: *const GLint) {
    gl(|c| {
        // SAFETY: the caller provides 4 values or null.
        let v = unsafe { read_array::<GLint, 4>(v) }?;
        c.vertex(DVec4::new(v[0] as f64, v[1] as f64, v[2] as f64, v[3] as f64));
        Ok(())
    })
}

/// glVertex4f: a vertex at (x, y, z, w). Outside glBegin/glEnd it does nothing.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glVertex.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    gl(|c| {
        c.vertex(Vec4::new(x, y, z, w));
        Ok(())
    })
}

/// glVertex4fv: as glVertex4f, from `v`, which must hold 4 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 4 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4fv(v: *const GLfloat) {
    gl(|c| {
        // SAFETY: the caller provides 4 values or null.
        let v = unsafe { read_array::<GLfloat, 4>(v) }?;
        c.vertex(Vec4::new(v[0], v[1], v[2], v[3]));
        Ok(())
    })
}

/// glVertex4d: a vertex at (x, y, z, w). Outside glBegin/glEnd it does nothing.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glVertex.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    gl(|c| {
        c.vertex(DVec4::new(x, y, z, w));
        Ok(())
    })
}

/// glVertex4dv: as glVertex4d, from `v`, which must hold 4 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 4 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4dv(v: *const GLdouble) {
    gl(|c| {
        // SAFETY: the caller provides 4 values or null.
        let v = unsafe { read_array::<GLdouble, 4>(v) }?;
        c.vertex(DVec4::new(v[0], v[1], v[2], v[3]));
        Ok(())
    })
}

/// glColor3b: sets the current colour (alpha 1); integer forms map to [−1, 1] or [0, 1] as GL 1.5 Table 2.9.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glColor.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3b(red: GLbyte, green: GLbyte, blue: GLbyte) {
    gl(|c| {
        c.color(Vec4::new(byte_to_float(red), byte_to_float(green), byte_to_float(blue), 1.0));
        Ok(())
    })
}

/// glColor3bv: as glColor3b, from `v`, which must hold 3 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 3 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3bv(v: *const GLbyte) {
    gl(|c| {
        // SAFETY: the caller provides 3 values or null.
        let v = unsafe { read_array::<GLbyte, 3>(v) }?;
        c.color(Vec4::new(byte_to_float(v[0]), byte_to_float(v[1]), byte_to_float(v[2]), 1.0));
        Ok(())
    })
}

/// glColor3s: sets the current colour (alpha 1); integer forms map to [−1, 1] or [0, 1] as GL 1.5 Table 2.9.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glColor.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3s(red: GLshort, green: GLshort, blue: GLshort) {
    gl(|c| {
        c.color(Vec4::new(short_to_float(red), short_to_float(green), short_to_float(blue), 1.0));
        Ok(())
    })
}

/// glColor3sv: as glColor3s, from `v`, which must hold 3 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 3 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3sv(v: *const GLshort) {
    gl(|c| {
        // SAFETY: the caller provides 3 values or null.
        let v = unsafe { read_array::<GLshort, 3>(v) }?;
        c.color(Vec4::new(short_to_float(v[0]), short_to_float(v[1]), short_to_float(v[2]), 1.0));
        Ok(())
    })
}

/// glColor3i: sets the current colour (alpha 1); integer forms map to [−1, 1] or [0, 1] as GL 1.5 Table 2.9.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glColor.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3i(red: GLint, green: GLint, blue: GLint) {
    gl(|c| {
        c.color(Vec4::new(int_to_float(red), int_to_float(green), int_to_float(blue), 1.0));
        Ok(())
    })
}

/// glColor3iv: as glColor3i, from `v`, which must hold 3 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 3 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3iv(v: *const GLint) {
    gl(|c| {
        // SAFETY: the caller provides 3 values or null.
        let v = unsafe { read_array::<GLint, 3>(v) }?;
        c.color(Vec4::new(int_to_float(v[0]), int_to_float(v[1]), int_to_float(v[2]), 1.0));
        Ok(())
    })
}

/// glColor3f: sets the current colour (alpha 1); integer forms map to [−1, 1] or [0, 1] as GL 1.5 Table 2.9.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glColor.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3f(red: GLfloat, green: GLfloat, blue: GLfloat) {
    gl(|c| {
        c.color(Vec4::new(red, green, blue, 1.0));
        Ok(())
    })
}

/// glColor3fv: as glColor3f, from `v`, which must hold 3 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 3 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3fv(v: *const GLfloat) {
    gl(|c| {
        // SAFETY: the caller provides 3 values or null.
        let v = unsafe { read_array::<GLfloat, 3>(v) }?;
        c.color(Vec4::new(v[0], v[1], v[2], 1.0));
        Ok(())
    })
}

/// glColor3d: sets the current colour (alpha 1); integer forms map to [−1, 1] or [0, 1] as GL 1.5 Table 2.9.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glColor.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3d(red: GLdouble, green: GLdouble, blue: GLdouble) {
    gl(|c| {
        c.color(Vec4::new(red as f32, green as f32, blue as f32, 1.0));
        Ok(())
    })
}

/// glColor3dv: as glColor3d, from `v`, which must hold 3 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 3 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3dv(v: *const GLdouble) {
    gl(|c| {
        // SAFETY: the caller provides 3 values or null.
        let v = unsafe { read_array::<GLdouble, 3>(v) }?;
        c.color(Vec4::new(v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
        Ok(())
    })
}

/// glColor3ub: sets the current colour (alpha 1); integer forms map to [−1, 1] or [0, 1] as GL 1.5 Table 2.9.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glColor.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3ub(red: GLubyte, green: GLubyte, blue: GLubyte) {
    gl(|c| {
        c.color(Vec4::new(ubyte_to_float(red), ubyte_to_float(green), ubyte_to_float(blue), 1.0));
        Ok(())
    })
}

/// glColor3ubv: as glColor3ub, from `v`, which must hold 3 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 3 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3ubv(v: *const GLubyte) {
    gl(|c| {
        // SAFETY: the caller provides 3 values or null.
        let v = unsafe { read_array::<GLubyte, 3>(v) }?;
        c.color(Vec4::new(ubyte_to_float(v[0]), ubyte_to_float(v[1]), ubyte_to_float(v[2]), 1.0));
        Ok(())
    })
}

/// glColor3us: sets the current colour (alpha 1); integer forms map to [−1, 1] or [0, 1] as GL 1.5 Table 2.9.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glColor.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3us(red: GLushort, green: GLushort, blue: GLushort) {
    gl(|c| {
        c.color(Vec4::new(ushort_to_float(red), ushort_to_float(green), ushort_to_float(blue), 1.0));
        Ok(())
    })
}

/// glColor3usv: as glColor3us, from `v`, which must hold 3 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 3 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3usv(v: *const GLushort) {
    gl(|c| {
        // SAFETY: the caller provides 3 values or null.
        let v = unsafe { read_array::<GLushort, 3>(v) }?;
        c.color(Vec4::new(ushort_to_float(v[0]), ushort_to_float(v[1]), ushort_to_float(v[2]), 1.0));
        Ok(())
    })
}

/// glColor3ui: sets the current colour (alpha 1); integer forms map to [−1, 1] or [0, 1] as GL 1.5 Table 2.9.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glColor.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3ui(red: GLuint, green: GLuint, blue: GLuint) {
    gl(|c| {
        c.color(Vec4::new(uint_to_float(red), uint_to_float(green), uint_to_float(blue), 1.0));
        Ok(())
    })
}

/// glColor3uiv: as glColor3ui, from `v`, which must hold 3 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 3 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3uiv(v: *const GLuint) {
    gl(|c| {
        // SAFETY: the caller provides 3 values or null.
        let v = unsafe { read_array::<GLuint, 3>(v) }?;
        c.color(Vec4::new(uint_to_float(v[0]), uint_to_float(v[1]), uint_to_float(v[2]), 1.0));
        Ok(())
    })
}

/// glColor4b: sets the current colour; integer forms map to [−1, 1] or [0, 1] as GL 1.5 Table 2.9.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glColor.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4b(red: GLbyte, green: GLbyte, blue: GLbyte, alpha: GLbyte) {
    gl(|c| {
        c.color(Vec4::new(byte_to_float(red), byte_to_float(green), byte_to_float(blue), byte_to_float(alpha)));
        Ok(())
    })
}

/// glColor4bv: as glColor4b, from `v`, which must hold 4 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 4 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4bv(v: *const GLbyte) {
    gl(|c| {
        // SAFETY: the caller provides 4 values or null.
        let v = unsafe { read_array::<GLbyte, 4>(v) }?;
        c.color(Vec4::new(byte_to_float(v[0]), byte_to_float(v[1]), byte_to_float(v[2]), byte_to_float(v[3])));
        Ok(())
    })
}

/// glColor4s: sets the current colour; integer forms map to [−1, 1] or [0, 1] as GL 1.5 Table 2.9.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glColor.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4s(red: GLshort, green: GLshort, blue: GLshort, alpha: GLshort) {
    gl(|c| {
        c.color(Vec4::new(short_to_float(red), short_to_float(green), short_to_float(blue), short_to_float(alpha)));
        Ok(())
    })
}

/// glColor4sv: as glColor4s, from `v`, which must hold 4 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 4 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4sv(v: *const GLshort) {
    gl(|c| {
        // SAFETY: the caller provides 4 values or null.
        let v = unsafe { read_array::<GLshort, 4>(v) }?;
        c.color(Vec4::new(short_to_float(v[0]), short_to_float(v[1]), short_to_float(v[2]), short_to_float(v[3])));
        Ok(())
    })
}

/// glColor4i: sets the current colour; integer forms map to [−1, 1] or [0, 1] as GL 1.5 Table 2.9.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glColor.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4i(red: GLint, green: GLint, blue: GLint, alpha: GLint) {
    gl(|c| {
        c.color(Vec4::new(int_to_float(red), int_to_float(green), int_to_float(blue), int_to_float(alpha)));
        Ok(())
    })
}

/// glColor4iv: as glColor4i, from `v`, which must hold 4 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 4 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4iv(v: *const GLint) {
    gl(|c| {
        // SAFETY: the caller provides 4 values or null.
        let v = unsafe { read_array::<GLint, 4>(v) }?;
        c.color(Vec4::new(int_to_float(v[0]), int_to_float(v[1]), int_to_float(v[2]), int_to_float(v[3])));
        Ok(())
    })
}

/// glColor4f: sets the current colour; integer forms map to [−1, 1] or [0, 1] as GL 1.5 Table 2.9.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glColor.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4f(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) {
    gl(|c| {
        c.color(Vec4::new(red, green, blue, alpha));
        Ok(())
    })
}

/// glColor4fv: as glColor4f, from `v`, which must hold 4 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 4 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4fv(v: *const GLfloat) {
    gl(|c| {
        // SAFETY: the caller provides 4 values or null.
        let v = unsafe { read_array::<GLfloat, 4>(v) }?;
        c.color(Vec4::new(v[0], v[1], v[2], v[3]));
        Ok(())
    })
}

/// glColor4d: sets the current colour; integer forms map to [−1, 1] or [0, 1] as GL 1.5 Table 2.9.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glColor.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4d(red: GLdouble, green: GLdouble, blue: GLdouble, alpha: GLdouble) {
    gl(|c| {
        c.color(Vec4::new(red as f32, green as f32, blue as f32, alpha as f32));
        Ok(())
    })
}

/// glColor4dv: as glColor4d, from `v`, which must hold 4 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 4 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4dv(v: *const GLdouble) {
    gl(|c| {
        // SAFETY: the caller provides 4 values or null.
        let v = unsafe { read_array::<GLdouble, 4>(v) }?;
        c.color(Vec4::new(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
        Ok(())
    })
}

/// glColor4ub: sets the current colour; integer forms map to [−1, 1] or [0, 1] as GL 1.5 Table 2.9.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glColor.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4ub(red: GLubyte, green: GLubyte, blue: GLubyte, alpha: GLubyte) {
    gl(|c| {
        c.color(Vec4::new(ubyte_to_float(red), ubyte_to_float(green), ubyte_to_float(blue), ubyte_to_float(alpha)));
        Ok(())
    })
}

/// glColor4ubv: as glColor4ub, from `v`, which must hold 4 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 4 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4ubv(v: *const GLubyte) {
    gl(|c| {
        // SAFETY: the caller provides 4 values or null.
        let v = unsafe { read_array::<GLubyte, 4>(v) }?;
        c.color(Vec4::new(ubyte_to_float(v[0]), ubyte_to_float(v[1]), ubyte_to_float(v[2]), ubyte_to_float(v[3])));
        Ok(())
    })
}

/// glColor4us: sets the current colour; integer forms map to [−1, 1] or [0, 1] as GL 1.5 Table 2.9.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glColor.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4us(red: GLushort, green: GLushort, blue: GLushort, alpha: GLushort) {
    gl(|c| {
        c.color(Vec4::new(ushort_to_float(red), ushort_to_float(green), ushort_to_float(blue), ushort_to_float(alpha)));
        Ok(())
    })
}

/// glColor4usv: as glColor4us, from `v`, which must hold 4 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 4 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4usv(v: *const GLushort) {
    gl(|c| {
        // SAFETY: the caller provides 4 values or null.
        let v = unsafe { read_array::<GLushort, 4>(v) }?;
        c.color(Vec4::new(ushort_to_float(v[0]), ushort_to_float(v[1]), ushort_to_float(v[2]), ushort_to_float(v[3])));
        Ok(())
    })
}

/// glColor4ui: sets the current colour; integer forms map to [−1, 1] or [0, 1] as GL 1.5 Table 2.9.
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glColor.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4ui(red: GLuint, green: GLuint, blue: GLuint, alpha: GLuint) {
    gl(|c| {
        c.color(Vec4::new(uint_to_float(red), uint_to_float(green), uint_to_float(blue), uint_to_float(alpha)));
        Ok(())
    })
}

/// glColor4uiv: as glColor4ui, from `v`, which must hold 4 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 4 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4uiv(v: *const GLuint) {
    gl(|c| {
        // SAFETY: the caller provides 4 values or null.
        let v = unsafe { read_array::<GLuint, 4>(v) }?;
        c.color(Vec4::new(uint_to_float(v[0]), uint_to_float(v[1]), uint_to_float(v[2]), uint_to_float(v[3])));
        Ok(())
    })
}

/// glNormal3b: sets the current normal (stored as given, not normalized); integer forms map (2c+1)/(2^b−1).
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glNormal.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glNormal3b(nx: GLbyte, ny: GLbyte, nz: GLbyte) {
    gl(|c| {
        c.normal(Vec3::new(byte_to_float(nx), byte_to_float(ny), byte_to_float(nz)));
        Ok(())
    })
}

/// glNormal3bv: as glNormal3b, from `v`, which must hold 3 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 3 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3bv(v: *const GLbyte) {
    gl(|c| {
        // SAFETY: the caller provides 3 values or null.
        let v = unsafe { read_array::<GLbyte, 3>(v) }?;
        c.normal(Vec3::new(byte_to_float(v[0]), byte_to_float(v[1]), byte_to_float(v[2])));
        Ok(())
    })
}

/// glNormal3s: sets the current normal (stored as given, not normalized); integer forms map (2c+1)/(2^b−1).
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glNormal.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glNormal3s(nx: GLshort, ny: GLshort, nz: GLshort) {
    gl(|c| {
        c.normal(Vec3::new(short_to_float(nx), short_to_float(ny), short_to_float(nz)));
        Ok(())
    })
}

/// glNormal3sv: as glNormal3s, from `v`, which must hold 3 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 3 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3sv(v: *const GLshort) {
    gl(|c| {
        // SAFETY: the caller provides 3 values or null.
        let v = unsafe { read_array::<GLshort, 3>(v) }?;
        c.normal(Vec3::new(short_to_float(v[0]), short_to_float(v[1]), short_to_float(v[2])));
        Ok(())
    })
}

/// glNormal3i: sets the current normal (stored as given, not normalized); integer forms map (2c+1)/(2^b−1).
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glNormal.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glNormal3i(nx: GLint, ny: GLint, nz: GLint) {
    gl(|c| {
        c.normal(Vec3::new(int_to_float(nx), int_to_float(ny), int_to_float(nz)));
        Ok(())
    })
}

/// glNormal3iv: as glNormal3i, from `v`, which must hold 3 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 3 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3iv(v: *const GLint) {
    gl(|c| {
        // SAFETY: the caller provides 3 values or null.
        let v = unsafe { read_array::<GLint, 3>(v) }?;
        c.normal(Vec3::new(int_to_float(v[0]), int_to_float(v[1]), int_to_float(v[2])));
        Ok(())
    })
}

/// glNormal3f: sets the current normal (stored as given, not normalized); integer forms map (2c+1)/(2^b−1).
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glNormal.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glNormal3f(nx: GLfloat, ny: GLfloat, nz: GLfloat) {
    gl(|c| {
        c.normal(Vec3::new(nx, ny, nz));
        Ok(())
    })
}

/// glNormal3fv: as glNormal3f, from `v`, which must hold 3 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 3 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3fv(v: *const GLfloat) {
    gl(|c| {
        // SAFETY: the caller provides 3 values or null.
        let v = unsafe { read_array::<GLfloat, 3>(v) }?;
        c.normal(Vec3::new(v[0], v[1], v[2]));
        Ok(())
    })
}

/// glNormal3d: sets the current normal (stored as given, not normalized); integer forms map (2c+1)/(2^b−1).
///
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glNormal.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glNormal3d(nx: GLdouble, ny: GLdouble, nz: GLdouble) {
    gl(|c| {
        c.normal(Vec3::new(nx as f32, ny as f32, nz as f32));
        Ok(())
    })
}

/// glNormal3dv: as glNormal3d, from `v`, which must hold 3 values (null: GL_INVALID_VALUE).
///
/// # Safety
/// `v` must be null or point to 3 readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3dv(v: *const GLdouble) {
    gl(|c| {
        // SAFETY: the caller provides 3 values or null.
        let v = unsafe { read_array::<GLdouble, 3>(v) }?;
        c.normal(Vec3::new(v[0] as f32, v[1] as f32, v[2] as f32));
        Ok(())
    })
}

// ----- framebuffer and raster state -----------------------------------------------------------------------------

/// glClear: GL_COLOR_BUFFER_BIT and GL_DEPTH_BUFFER_BIT clear; GL_STENCIL_BUFFER_BIT and GL_ACCUM_BUFFER_BIT are
/// accepted and do nothing (softgl has neither buffer yet); other bits give GL_INVALID_VALUE.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glClear.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glClear(mask: GLbitfield) {
    cmd(|c| c.clear(crate::state::ClearMask::try_from(mask)?))
}

/// glClearColor: clamped to [0, 1].
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glClearColor.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glClearColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    cmd(|c| c.clear_color(Vec4::new(red, green, blue, alpha)))
}

/// glClearDepth: clamped to [0, 1].
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glClearDepth.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glClearDepth(depth: GLclampd) {
    cmd(|c| c.clear_depth(depth))
}

/// glEnable: GL_DEPTH_TEST, GL_CULL_FACE, GL_NORMALIZE, GL_RESCALE_NORMAL, GL_DITHER, GL_SCISSOR_TEST; other
/// capabilities give GL_INVALID_ENUM (see CONFORMANCE.md).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glEnable.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glEnable(cap: GLenum) {
    cmd(|c| c.set_enabled(dec(cap)?, true))
}

/// glDisable: as glEnable.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glEnable.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glDisable(cap: GLenum) {
    cmd(|c| c.set_enabled(dec(cap)?, false))
}

/// glIsEnabled: GL_FALSE and GL_INVALID_ENUM for an unknown capability.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glIsEnabled.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glIsEnabled(cap: GLenum) -> GLboolean {
    cmd(|c| c.is_enabled(dec(cap)?).map(|b| b as GLboolean))
}

/// glDepthFunc: one of the eight comparisons.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glDepthFunc.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glDepthFunc(func: GLenum) {
    cmd(|c| c.depth_func(dec(func)?))
}

/// glDepthMask.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glDepthMask.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glDepthMask(flag: GLboolean) {
    cmd(|c| c.depth_mask(flag != 0))
}

/// glColorMask.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glColorMask.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glColorMask(red: GLboolean, green: GLboolean, blue: GLboolean, alpha: GLboolean) {
    cmd(|c| c.color_mask([red != 0, green != 0, blue != 0, alpha != 0]))
}

/// glCullFace: GL_FRONT, GL_BACK or GL_FRONT_AND_BACK.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glCullFace.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glCullFace(mode: GLenum) {
    cmd(|c| c.cull_face(dec(mode)?))
}

/// glFrontFace: GL_CW or GL_CCW.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glFrontFace.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glFrontFace(mode: GLenum) {
    cmd(|c| c.front_face(dec(mode)?))
}

/// glShadeModel: GL_FLAT, GL_SMOOTH or GL_PHONG_WIN (GL_WIN_phong_shading: per-pixel lighting).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glShadeModel.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glShadeModel(mode: GLenum) {
    cmd(|c| c.shade_model(dec(mode)?))
}

/// glPolygonMode: face GL_FRONT, GL_BACK or GL_FRONT_AND_BACK; mode GL_POINT, GL_LINE or GL_FILL.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glPolygonMode.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glPolygonMode(face: GLenum, mode: GLenum) {
    cmd(|c| c.polygon_mode(dec(face)?, dec(mode)?))
}

/// glPointSize: GL_INVALID_VALUE when size <= 0.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glPointSize.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glPointSize(size: GLfloat) {
    cmd(|c| c.point_size(size))
}

/// glLineWidth: GL_INVALID_VALUE when width <= 0.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glLineWidth.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glLineWidth(width: GLfloat) {
    cmd(|c| c.line_width(width))
}

/// glHint: target GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT,
/// GL_POLYGON_SMOOTH_HINT or GL_FOG_HINT; mode GL_FASTEST, GL_NICEST or GL_DONT_CARE.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glHint.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glHint(target: GLenum, mode: GLenum) {
    cmd(|c| c.hint(dec(target)?, dec(mode)?))
}

/// glPixelStorei: pack and unpack alignment, row length, skip pixels/rows, swap bytes, LSB first.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glPixelStore.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glPixelStorei(pname: GLenum, param: GLint) {
    cmd(|c| c.pixel_store(pname, param))
}

/// glPixelStoref: as glPixelStorei with the value rounded to the nearest integer.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glPixelStore.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glPixelStoref(pname: GLenum, param: GLfloat) {
    let v = if param.is_nan() { 0 } else { param.round() as i32 };
    cmd(|c| c.pixel_store(pname, v))
}

// ----- queries --------------------------------------------------------------------------------------------------

/// glGetError: the first error recorded since the last call, then GL_NO_ERROR. Between glBegin and glEnd it
/// returns 0 and records GL_INVALID_OPERATION (as Mesa). 0 with no current context.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glGetError.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glGetError() -> GLenum {
    with_current(|os| os.ctx.get_error().map_or(GL_NO_ERROR, GlError::code))
}

/// glGetBooleanv: `params` must have room for the value's count (16 for a matrix).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glGet.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBooleanv(pname: GLenum, params: *mut GLboolean) {
    cmd(|c| {
        let v = c.get(pname)?;
        // SAFETY: the caller provides room for the value or null.
        unsafe { write_values(params, v.booleans().map(|b| b as GLboolean)) }
    })
}

/// glGetIntegerv: floats round to nearest; colours and depth values map [−1, 1] to the integer range.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glGet.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetIntegerv(pname: GLenum, params: *mut GLint) {
    cmd(|c| {
        let v = c.get(pname)?;
        // SAFETY: the caller provides room for the value or null.
        unsafe { write_values(params, v.integers()) }
    })
}

/// glGetFloatv.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glGet.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetFloatv(pname: GLenum, params: *mut GLfloat) {
    cmd(|c| {
        let v = c.get(pname)?;
        // SAFETY: the caller provides room for the value or null.
        unsafe { write_values(params, v.floats()) }
    })
}

/// glGetDoublev.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glGet.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetDoublev(pname: GLenum, params: *mut GLdouble) {
    cmd(|c| {
        let v = c.get(pname)?;
        // SAFETY: the caller provides room for the value or null.
        unsafe { write_values(params, v.doubles()) }
    })
}

/// glGetString: GL_VENDOR, GL_RENDERER, GL_VERSION ("1.1 softgl X.Y.Z") or GL_EXTENSIONS; a static string owned
/// by softgl, or NULL (GL_INVALID_ENUM) for another name and with no current context.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glGetString.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glGetString(name: GLenum) -> *const GLubyte {
    let s: Option<&'static std::ffi::CStr> = cmd(|_| {
        Ok(Some(match name {
            GL_VENDOR => c"softgl",
            GL_RENDERER => c"softgl software rasterizer",
            GL_VERSION => crate::VERSION_STRING,
            GL_EXTENSIONS => c"GL_EXT_bgra GL_WIN_phong_shading",
            _ => return Err(GlError::InvalidEnum),
        }))
    });
    s.map_or(std::ptr::null(), |s| s.as_ptr() as *const GLubyte)
}

// ----- synchronisation and read-back ----------------------------------------------------------------------------

/// glFlush: copies the rendered image into the buffer bound by OSMesaMakeCurrent.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glFlush.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glFlush() {
    with_current(|os| {
        if os.ctx.finish().is_ok() {
            os.flush_to_user();
        }
    })
}

/// glFinish: as glFlush (softgl renders synchronously).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glFinish.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glFinish() {
    glFlush()
}

/// glReadPixels: formats GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE,
/// GL_LUMINANCE_ALPHA, GL_DEPTH_COMPONENT; types GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT,
/// GL_UNSIGNED_INT, GL_INT, GL_FLOAT; laid out by the GL_PACK_* parameters. `pixels` must hold the whole
/// packed image; a null `pixels` is a no-op after the arguments are checked. Pixels outside the framebuffer are
/// left untouched.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glReadPixels.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glReadPixels(
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    r#type: GLenum,
    pixels: *mut c_void,
) {
    cmd(|c| {
        let size = c.pack_size(width, height, format, r#type)?;
        if pixels.is_null() || size == 0 {
            // Validate the rest (e.g. depth without a depth buffer) without writing anything.
            return c.read_pixels(x, y, 0, 0, format, r#type, &mut []);
        }
        // SAFETY: the caller's buffer holds the packed image, whose extent `pack_size` computed.
        let out = unsafe { std::slice::from_raw_parts_mut(pixels as *mut u8, size) };
        c.read_pixels(x, y, width, height, format, r#type, out)
    })
}

// ----- lighting -------------------------------------------------------------------------------------------------

/// The 0-based light of a GL_LIGHTi enum (GL_INVALID_ENUM past GL_MAX_LIGHTS).
fn light_index(light: GLenum) -> Result<usize, GlError> {
    let i = light.wrapping_sub(GL_LIGHT0) as usize;
    if i < MAX_LIGHTS { Ok(i) } else { Err(GlError::InvalidEnum) }
}

/// Reads the `count(pname)` values of a light, material or light-model pname, converting with `conv`.
///
/// # Safety
/// `p` must be null or hold as many values as the pname takes.
unsafe fn read_params<T: Copy>(
    count: Option<usize>,
    p: *const T,
    conv: impl Fn(T, usize) -> f32,
) -> Result<[f32; 4], GlError> {
    let n = count.ok_or(GlError::InvalidEnum)?;
    if p.is_null() {
        return Err(GlError::InvalidValue);
    }
    let mut v = [0.0f32; 4];
    for (i, o) in v.iter_mut().enumerate().take(n) {
        // SAFETY: the caller provides `n` values.
        *o = conv(unsafe { p.add(i).read_unaligned() }, n);
    }
    Ok(v)
}

/// Integer light and material parameters: colours (4 values) map as GL 1.5 Table 2.9, the rest convert directly.
fn int_param(colour: bool) -> impl Fn(GLint, usize) -> f32 {
    move |v, _| if colour { int_to_float(v) } else { v as f32 }
}

/// glLightfv: `params` holds 4 values (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION), 3 (GL_SPOT_DIRECTION)
/// or 1. The position is transformed by the current modelview, the spot direction by its upper 3×3. Errors as
/// Mesa: the light is checked first (GL_INVALID_ENUM), then the pname, then the range (GL_INVALID_VALUE).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glLight.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightfv(light: GLenum, pname: GLenum, params: *const GLfloat) {
    cmd(|c| {
        let l = light_index(light)?;
        // SAFETY: the caller provides the pname's values.
        let v = unsafe { read_params(LightParam::count(pname), params, |x, _| x) }?;
        c.light(l, LightParam::decode(pname, &v)?)
    })
}

/// glLightiv: as glLightfv; colours map (2c+1)/(2³²−1), other values convert directly.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glLight.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightiv(light: GLenum, pname: GLenum, params: *const GLint) {
    cmd(|c| {
        let l = light_index(light)?;
        let colour = matches!(pname, GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR);
        // SAFETY: the caller provides the pname's values.
        let v = unsafe { read_params(LightParam::count(pname), params, int_param(colour)) }?;
        c.light(l, LightParam::decode(pname, &v)?)
    })
}

/// glLightf: as glLightfv with (param, 0, 0, 0). Like Mesa, a vector pname is accepted and stores that vector.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glLight.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glLightf(light: GLenum, pname: GLenum, param: GLfloat) {
    let v = [param, 0.0, 0.0, 0.0];
    // SAFETY: `v` holds 4 values, as many as any pname reads.
    unsafe { glLightfv(light, pname, v.as_ptr()) }
}

/// glLighti: as glLightiv with (param, 0, 0, 0).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glLight.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glLighti(light: GLenum, pname: GLenum, param: GLint) {
    let v = [param, 0, 0, 0];
    // SAFETY: `v` holds 4 values, as many as any pname reads.
    unsafe { glLightiv(light, pname, v.as_ptr()) }
}

/// glGetLightfv: `params` must have room for the pname's values (4, 3 or 1). Position and spot direction are
/// returned in eye coordinates.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glGetLight.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetLightfv(light: GLenum, pname: GLenum, params: *mut GLfloat) {
    cmd(|c| {
        let v = c.get_light(light_index(light)?, pname)?;
        // SAFETY: the caller provides room for the value or null.
        unsafe { write_values(params, v.floats()) }
    })
}

/// glGetLightiv: colours map [−1, 1] to the integer range; other values truncate, as Mesa's cast.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glGetLight.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetLightiv(light: GLenum, pname: GLenum, params: *mut GLint) {
    cmd(|c| {
        let v = c.get_light(light_index(light)?, pname)?;
        // SAFETY: the caller provides room for the value or null.
        unsafe { write_values(params, v.integers()) }
    })
}

/// glMaterialfv: face GL_FRONT, GL_BACK or GL_FRONT_AND_BACK; 4 values for colours, 1 for GL_SHININESS (in
/// [0, 128]). Allowed between glBegin and glEnd. Attributes tracked by GL_COLOR_MATERIAL are left alone.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glMaterial.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMaterialfv(face: GLenum, pname: GLenum, params: *const GLfloat) {
    gl(|c| {
        let face = dec(face)?;
        // SAFETY: the caller provides the pname's values.
        let v = unsafe { read_params(MaterialParam::count(pname), params, |x, _| x) }?;
        c.material(face, MaterialParam::decode(pname, &v)?);
        Ok(())
    })
}

/// glMaterialiv: as glMaterialfv; colours map (2c+1)/(2³²−1).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glMaterial.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint) {
    gl(|c| {
        let face = dec(face)?;
        let colour = pname != GL_SHININESS;
        // SAFETY: the caller provides the pname's values.
        let v = unsafe { read_params(MaterialParam::count(pname), params, int_param(colour)) }?;
        c.material(face, MaterialParam::decode(pname, &v)?);
        Ok(())
    })
}

/// glMaterialf: GL_SHININESS only (a vector pname gives GL_INVALID_ENUM; Mesa reads past the scalar there).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glMaterial.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) {
    gl(|c| {
        let face = dec(face)?;
        if pname != GL_SHININESS {
            return Err(GlError::InvalidEnum);
        }
        c.material(face, MaterialParam::decode(pname, &[param])?);
        Ok(())
    })
}

/// glMateriali: as glMaterialf.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glMaterial.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glMateriali(face: GLenum, pname: GLenum, param: GLint) {
    glMaterialf(face, pname, param as f32)
}

/// glGetMaterialfv: face GL_FRONT or GL_BACK (GL_FRONT_AND_BACK gives GL_INVALID_ENUM); `params` must have room
/// for 4 values (1 for GL_SHININESS).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glGetMaterial.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMaterialfv(face: GLenum, pname: GLenum, params: *mut GLfloat) {
    cmd(|c| {
        let v = c.get_material(dec(face)?, pname)?;
        // SAFETY: the caller provides room for the value or null.
        unsafe { write_values(params, v.floats()) }
    })
}

/// glGetMaterialiv: colours map [−1, 1] to the integer range; the shininess rounds half away from zero.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glGetMaterial.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMaterialiv(face: GLenum, pname: GLenum, params: *mut GLint) {
    cmd(|c| {
        let v = c.get_material(dec(face)?, pname)?;
        // SAFETY: the caller provides room for the value or null.
        unsafe { write_values(params, v.integers()) }
    })
}

/// glLightModelfv: GL_LIGHT_MODEL_AMBIENT (4 values), GL_LIGHT_MODEL_LOCAL_VIEWER and GL_LIGHT_MODEL_TWO_SIDE
/// (non-zero is true, NaN included), GL_LIGHT_MODEL_COLOR_CONTROL (GL_SINGLE_COLOR or
/// GL_SEPARATE_SPECULAR_COLOR, else GL_INVALID_ENUM).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glLightModel.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightModelfv(pname: GLenum, params: *const GLfloat) {
    cmd(|c| {
        // SAFETY: the caller provides the pname's values.
        let v = unsafe { read_params(LightModelParam::count(pname), params, |x, _| x) }?;
        c.light_model(LightModelParam::decode(pname, &v)?)
    })
}

/// glLightModeliv: as glLightModelfv; the ambient colour maps (2c+1)/(2³²−1).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glLightModel.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightModeliv(pname: GLenum, params: *const GLint) {
    cmd(|c| {
        let colour = pname == GL_LIGHT_MODEL_AMBIENT;
        // SAFETY: the caller provides the pname's values.
        let v = unsafe { read_params(LightModelParam::count(pname), params, int_param(colour)) }?;
        c.light_model(LightModelParam::decode(pname, &v)?)
    })
}

/// glLightModelf: as glLightModelfv with (param, 0, 0, 0) (GL_LIGHT_MODEL_AMBIENT is accepted, as in Mesa).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glLightModel.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glLightModelf(pname: GLenum, param: GLfloat) {
    let v = [param, 0.0, 0.0, 0.0];
    // SAFETY: `v` holds 4 values.
    unsafe { glLightModelfv(pname, v.as_ptr()) }
}

/// glLightModeli: as glLightModeliv with (param, 0, 0, 0).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glLightModel.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glLightModeli(pname: GLenum, param: GLint) {
    let v = [param, 0, 0, 0];
    // SAFETY: `v` holds 4 values.
    unsafe { glLightModeliv(pname, v.as_ptr()) }
}

/// glColorMaterial: face GL_FRONT, GL_BACK or GL_FRONT_AND_BACK; mode GL_EMISSION, GL_AMBIENT, GL_DIFFUSE,
/// GL_SPECULAR or GL_AMBIENT_AND_DIFFUSE.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/glColorMaterial.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn glColorMaterial(face: GLenum, mode: GLenum) {
    cmd(|c| c.color_material(dec(face)?, dec(mode)?))
}
