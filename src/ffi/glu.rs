//! The GLU 1.3 viewing functions (`<GL/glu.h>`), as thin wrappers over `crate::glu`.

// The constants exist for the generated header; Rust code uses only some of them.
#![allow(non_snake_case, clippy::missing_safety_doc, dead_code)]

use super::types::*;
use super::{gl, read_array};
use crate::glu;

pub const GLU_FALSE: u32 = 0;
pub const GLU_TRUE: u32 = 1;
pub const GLU_VERSION: u32 = 100800;
pub const GLU_EXTENSIONS: u32 = 100801;
pub const GLU_INVALID_ENUM: u32 = 100900;
pub const GLU_INVALID_VALUE: u32 = 100901;
pub const GLU_OUT_OF_MEMORY: u32 = 100902;
pub const GLU_INCOMPATIBLE_GL_VERSION: u32 = 100903;
pub const GLU_INVALID_OPERATION: u32 = 100904;

/// gluPerspective: multiplies the current matrix by a perspective projection; returns without effect when
/// far == near, sin(fovy/2) == 0 or aspect == 0 (as Mesa's GLU).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/gluPerspective.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn gluPerspective(fovy: GLdouble, aspect: GLdouble, zNear: GLdouble, zFar: GLdouble) {
    gl(|c| glu::perspective(c, fovy, aspect, zNear, zFar))
}

/// gluLookAt: multiplies the current matrix by a viewing transform (basis computed in float, as Mesa's GLU).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/gluLookAt.xml>.
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn gluLookAt(
    eyeX: GLdouble,
    eyeY: GLdouble,
    eyeZ: GLdouble,
    centerX: GLdouble,
    centerY: GLdouble,
    centerZ: GLdouble,
    upX: GLdouble,
    upY: GLdouble,
    upZ: GLdouble,
) {
    gl(|c| glu::look_at(c, [eyeX, eyeY, eyeZ], [centerX, centerY, centerZ], [upX, upY, upZ]))
}

/// gluOrtho2D: glOrtho(left, right, bottom, top, −1, 1).
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/gluOrtho2D.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn gluOrtho2D(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble) {
    gl(|c| glu::ortho_2d(c, left, right, bottom, top))
}

/// gluPickMatrix: `viewport` holds 4 integers; no effect when deltaX <= 0, deltaY <= 0 or `viewport` is null.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/gluPickMatrix.xml>.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluPickMatrix(x: GLdouble, y: GLdouble, delX: GLdouble, delY: GLdouble, viewport: *mut GLint) {
    // SAFETY: the caller provides 4 integers or null.
    let Ok(vp) = (unsafe { read_array::<i32, 4>(viewport) }) else {
        return;
    };
    gl(|c| glu::pick_matrix(c, x, y, delX, delY, vp))
}

/// Reads the matrices and viewport of gluProject / gluUnProject; None if any pointer is null.
///
/// # Safety
/// Each pointer must be null or hold 16 doubles (matrices) or 4 integers (viewport).
unsafe fn read_inputs(
    model: *const GLdouble,
    proj: *const GLdouble,
    view: *const GLint,
) -> Option<([f64; 16], [f64; 16], [i32; 4])> {
    // SAFETY: as the function's contract.
    unsafe { Some((read_array(model).ok()?, read_array(proj).ok()?, read_array(view).ok()?)) }
}

/// Writes three doubles through the output pointers, each checked for null.
///
/// # Safety
/// Each pointer must be null or writable.
unsafe fn write3(v: [f64; 3], a: *mut GLdouble, b: *mut GLdouble, c: *mut GLdouble) {
    for (p, x) in [a, b, c].into_iter().zip(v) {
        if !p.is_null() {
            // SAFETY: checked non-null; writable by contract.
            unsafe { *p = x };
        }
    }
}

/// gluProject: window coordinates of an object point. Returns GL_FALSE (outputs untouched) when the clip w is
/// 0 or a pointer argument is null. Needs no current context.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/gluProject.xml>.
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn gluProject(
    objX: GLdouble,
    objY: GLdouble,
    objZ: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    view: *const GLint,
    winX: *mut GLdouble,
    winY: *mut GLdouble,
    winZ: *mut GLdouble,
) -> GLint {
    // SAFETY: pointer contracts as documented.
    let Some((m, p, v)) = (unsafe { read_inputs(model, proj, view) }) else {
        return 0;
    };
    match glu::project([objX, objY, objZ], &m, &p, v) {
        // SAFETY: outputs null or writable.
        Some(w) => unsafe {
            write3(w, winX, winY, winZ);
            1
        },
        None => 0,
    }
}

/// gluUnProject: object coordinates of a window point. Returns GL_FALSE (outputs untouched) when P·M is
/// singular, the result's w is 0, or a pointer argument is null.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/gluUnProject.xml>.
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn gluUnProject(
    winX: GLdouble,
    winY: GLdouble,
    winZ: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    view: *const GLint,
    objX: *mut GLdouble,
    objY: *mut GLdouble,
    objZ: *mut GLdouble,
) -> GLint {
    // SAFETY: pointer contracts as documented.
    let Some((m, p, v)) = (unsafe { read_inputs(model, proj, view) }) else {
        return 0;
    };
    match glu::unproject([winX, winY, winZ], &m, &p, v) {
        // SAFETY: outputs null or writable.
        Some(o) => unsafe {
            write3(o, objX, objY, objZ);
            1
        },
        None => 0,
    }
}

/// gluErrorString: a static description of a GL or GLU error code, or NULL for an unknown code.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/gluErrorString.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn gluErrorString(error: GLenum) -> *const GLubyte {
    glu::error_string(error).map_or(std::ptr::null(), |s| s.as_ptr() as *const GLubyte)
}

/// gluGetString: GLU_VERSION ("1.3") or GLU_EXTENSIONS (""); NULL otherwise.
/// See <https://registry.khronos.org/OpenGL-Refpages/gl2.1/xhtml/gluGetString.xml>.
#[unsafe(no_mangle)]
pub extern "C" fn gluGetString(name: GLenum) -> *const GLubyte {
    match name {
        GLU_VERSION => c"1.3".as_ptr() as *const GLubyte,
        GLU_EXTENSIONS => c"".as_ptr() as *const GLubyte,
        _ => std::ptr::null(),
    }
}
