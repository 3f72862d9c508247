//! The GLU 1.3 viewing functions (`<GL/glu.h>`), as thin wrappers over `crate::glu`.

// The constants exist for the generated header; Rust code uses only some of them.
#![allow(non_snake_case, clippy::missing_safety_doc, dead_code)]

pub use super::glu_entry::*;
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

// ----- The tessellator (GLU 1.3 §5) ----------------------------------------------------------------------------

pub const GLU_TESS_BEGIN: u32 = 100100;
pub const GLU_BEGIN: u32 = 100100;
pub const GLU_TESS_VERTEX: u32 = 100101;
pub const GLU_VERTEX: u32 = 100101;
pub const GLU_TESS_END: u32 = 100102;
pub const GLU_END: u32 = 100102;
pub const GLU_TESS_ERROR: u32 = 100103;
pub const GLU_ERROR: u32 = 100103;
pub const GLU_TESS_EDGE_FLAG: u32 = 100104;
pub const GLU_EDGE_FLAG: u32 = 100104;
pub const GLU_TESS_COMBINE: u32 = 100105;
pub const GLU_TESS_BEGIN_DATA: u32 = 100106;
pub const GLU_TESS_VERTEX_DATA: u32 = 100107;
pub const GLU_TESS_END_DATA: u32 = 100108;
pub const GLU_TESS_ERROR_DATA: u32 = 100109;
pub const GLU_TESS_EDGE_FLAG_DATA: u32 = 100110;
pub const GLU_TESS_COMBINE_DATA: u32 = 100111;
pub const GLU_CW: u32 = 100120;
pub const GLU_CCW: u32 = 100121;
pub const GLU_INTERIOR: u32 = 100122;
pub const GLU_EXTERIOR: u32 = 100123;
pub const GLU_UNKNOWN: u32 = 100124;
pub const GLU_TESS_WINDING_RULE: u32 = 100140;
pub const GLU_TESS_BOUNDARY_ONLY: u32 = 100141;
pub const GLU_TESS_TOLERANCE: u32 = 100142;
pub const GLU_TESS_ERROR1: u32 = 100151;
pub const GLU_TESS_ERROR2: u32 = 100152;
pub const GLU_TESS_ERROR3: u32 = 100153;
pub const GLU_TESS_ERROR4: u32 = 100154;
pub const GLU_TESS_ERROR5: u32 = 100155;
pub const GLU_TESS_ERROR6: u32 = 100156;
pub const GLU_TESS_ERROR7: u32 = 100157;
pub const GLU_TESS_ERROR8: u32 = 100158;
pub const GLU_TESS_MISSING_BEGIN_POLYGON: u32 = 100151;
pub const GLU_TESS_MISSING_BEGIN_CONTOUR: u32 = 100152;
pub const GLU_TESS_MISSING_END_POLYGON: u32 = 100153;
pub const GLU_TESS_MISSING_END_CONTOUR: u32 = 100154;
pub const GLU_TESS_COORD_TOO_LARGE: u32 = 100155;
pub const GLU_TESS_NEED_COMBINE_CALLBACK: u32 = 100156;
pub const GLU_TESS_WINDING_ODD: u32 = 100130;
pub const GLU_TESS_WINDING_NONZERO: u32 = 100131;
pub const GLU_TESS_WINDING_POSITIVE: u32 = 100132;
pub const GLU_TESS_WINDING_NEGATIVE: u32 = 100133;
pub const GLU_TESS_WINDING_ABS_GEQ_TWO: u32 = 100134;
pub const GLU_TESS_MAX_COORD: f64 = 1.0e150;

/// The body of `gluPerspective`, whose entry point `src/api.table` declares (with its documentation).
pub(crate) fn gluPerspective_impl(fovy: GLdouble, aspect: GLdouble, zNear: GLdouble, zFar: GLdouble) {
    gl(|c| glu::perspective(c, fovy, aspect, zNear, zFar))
}

/// The body of `gluLookAt`, whose entry point `src/api.table` declares (with its documentation).
#[allow(clippy::too_many_arguments)]
pub(crate) fn gluLookAt_impl(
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

/// The body of `gluOrtho2D`, whose entry point `src/api.table` declares (with its documentation).
pub(crate) fn gluOrtho2D_impl(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble) {
    gl(|c| glu::ortho_2d(c, left, right, bottom, top))
}

/// The body of `gluPickMatrix`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `gluPickMatrix`.
pub(crate) unsafe fn gluPickMatrix_impl(
    x: GLdouble,
    y: GLdouble,
    delX: GLdouble,
    delY: GLdouble,
    viewport: *mut GLint,
) {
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

/// The body of `gluProject`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `gluProject`.
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn gluProject_impl(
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

/// The body of `gluUnProject`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `gluUnProject`.
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn gluUnProject_impl(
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

/// The body of `gluErrorString`, whose entry point `src/api.table` declares (with its documentation).
pub(crate) fn gluErrorString_impl(error: GLenum) -> *const GLubyte {
    glu::error_string(error).map_or(std::ptr::null(), |s| s.as_ptr() as *const GLubyte)
}

/// The body of `gluGetString`, whose entry point `src/api.table` declares (with its documentation).
pub(crate) fn gluGetString_impl(name: GLenum) -> *const GLubyte {
    match name {
        GLU_VERSION => c"1.3".as_ptr() as *const GLubyte,
        GLU_EXTENSIONS => c"".as_ptr() as *const GLubyte,
        _ => std::ptr::null(),
    }
}
