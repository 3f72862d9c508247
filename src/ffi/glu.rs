//! The GLU 1.3 entry points (`<GL/glu.h>`) as thin wrappers over `crate::glu`: the viewing functions, the strings,
//! the quadric objects (a `GLUquadric` is a Box handed to C; NULL is accepted everywhere as a no-op) and the
//! tessellator and the NURBS objects, whose callbacks are called here only, replaying the events `glu::tess` and
//! `glu::nurbs` return.
//!
//! GLU's constants are in `src/glu/enums.rs` (which build.rs also turns into glu.h's `#define`s); the types here
//! are glu.h's.

// The types exist for the generated header; Rust code uses only some of them.
#![allow(non_snake_case, non_camel_case_types, clippy::missing_safety_doc, dead_code)]

pub use super::glu_entry::*;
use super::types::*;
use super::{current_ptr, gl, read_array, with_current};
use crate::command::Command;
use crate::glu;
use crate::glu::enums::*;
use crate::glu::nurbs::{self, Nurbs};
use crate::glu::quadric::{Discard, GlCalls, Quadric, QuadricError};
use crate::glu::tess::{self, Event, Tessellator, Vertex};
use libc::c_void;
use std::collections::HashMap;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::{Arc, Mutex};

/// GLU's callback type (`void (*)(void)`): each callback is cast to it, and called back with its real signature.
pub type _GLUfuncptr = Option<unsafe extern "C" fn()>;

/// A quadric object (opaque to C): its state and its GLU_ERROR callback.
pub struct GLUquadric {
    quadric: Quadric,
    error: _GLUfuncptr,
}

/// A tessellation object (gluNewTess): opaque to C. The pointer names an entry of softgl's registry and is never
/// dereferenced, so a NULL, deleted or foreign pointer makes a call a no-op.
pub struct GLUtesselator {
    _private: [u8; 0],
}

/// A NURBS object (gluNewNurbsRenderer): opaque to C. The pointer names an entry of softgl's registry and is never
/// dereferenced, so a NULL, deleted or foreign pointer makes a call a no-op.
pub struct GLUnurbs {
    _private: [u8; 0],
}

/// GLU 1.1's name of `GLUquadric`.
pub type GLUquadricObj = GLUquadric;
/// GLU 1.1's name of `GLUtesselator`.
pub type GLUtesselatorObj = GLUtesselator;
/// GLU 1.1's polygon-triangulator name of `GLUtesselator`.
pub type GLUtriangulatorObj = GLUtesselator;
/// GLU 1.1's name of `GLUnurbs`.
pub type GLUnurbsObj = GLUnurbs;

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
    glu::get_string(name).map_or(std::ptr::null(), |s| s.as_ptr() as *const GLubyte)
}

/// The body of `gluCheckExtension`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// Each pointer must be null or a NUL-terminated string.
pub(crate) unsafe fn gluCheckExtension_impl(extName: *const GLubyte, extString: *const GLubyte) -> GLboolean {
    if extName.is_null() || extString.is_null() {
        return 0;
    }
    // SAFETY: non-null and NUL-terminated by contract.
    let (name, list) = unsafe {
        (
            std::ffi::CStr::from_ptr(extName as *const libc::c_char),
            std::ffi::CStr::from_ptr(extString as *const libc::c_char),
        )
    };
    glu::check_extension(name.to_bytes(), list.to_bytes()) as GLboolean
}

/// The body of `gluUnProject4`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `gluUnProject4`.
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn gluUnProject4_impl(
    winX: GLdouble,
    winY: GLdouble,
    winZ: GLdouble,
    clipW: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    view: *const GLint,
    nearVal: GLdouble,
    farVal: GLdouble,
    objX: *mut GLdouble,
    objY: *mut GLdouble,
    objZ: *mut GLdouble,
    objW: *mut GLdouble,
) -> GLint {
    // SAFETY: pointer contracts as documented.
    let Some((m, p, v)) = (unsafe { read_inputs(model, proj, view) }) else {
        return 0;
    };
    match glu::unproject4([winX, winY, winZ], clipW, &m, &p, v, nearVal, farVal) {
        // SAFETY: outputs null or writable.
        Some(o) => unsafe {
            write3([o[0], o[1], o[2]], objX, objY, objZ);
            if !objW.is_null() {
                *objW = o[3];
            }
            1
        },
        None => 0,
    }
}

// ----- quadrics ------------------------------------------------------------------------------------------------

/// Calls a quadric's error callback with `code` (GLU's callbacks take the error as a GLenum). Called last, with
/// no reference to the object left: the callback may delete it.
///
/// # Safety
/// `callback` must be null or a function taking one GLenum (gluQuadricCallback's contract).
unsafe fn report(callback: _GLUfuncptr, code: GLenum) {
    if let Some(f) = callback {
        // SAFETY: the caller registered a `void (*)(GLenum)` cast to `_GLUfuncptr`, as GLU requires.
        let f = unsafe { std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(GLenum)>(f) };
        // SAFETY: as above.
        unsafe { f(code) }
    }
}

/// Runs `f` on the quadric object `q` (nothing for NULL), then reports the error it returns, if any.
///
/// # Safety
/// `q` must be null or a live object from gluNewQuadric.
unsafe fn with_quadric(q: *mut GLUquadric, f: impl FnOnce(&mut Quadric) -> Result<(), QuadricError>) {
    if q.is_null() {
        return;
    }
    // SAFETY: live by contract; the reference ends before the callback runs.
    let (r, callback) = unsafe {
        let obj = &mut *q;
        (f(&mut obj.quadric), obj.error)
    };
    if let Err(e) = r {
        // SAFETY: the callback was registered through gluQuadricCallback.
        unsafe { report(callback, e.code()) }
    }
}

/// Draws a quadric of `q` into the current context (its GL calls dropped without one, as GL calls without a
/// context do nothing), then reports the error the drawing function returned.
///
/// # Safety
/// `q` must be null or a live object from gluNewQuadric.
unsafe fn draw(q: *mut GLUquadric, f: impl FnOnce(&Quadric, &mut dyn GlCalls) -> Result<(), QuadricError>) {
    if q.is_null() {
        return;
    }
    // SAFETY: live by contract; copied out, so no reference is held while the GL calls or the callback run.
    let (quadric, callback) = unsafe { ((*q).quadric, (*q).error) };
    let r = if current_ptr().is_null() {
        catch_unwind(AssertUnwindSafe(|| f(&quadric, &mut Discard))).unwrap_or(Ok(()))
    } else {
        with_current(|os| Some(f(&quadric, &mut os.ctx))).unwrap_or(Ok(()))
    };
    if let Err(e) = r {
        // SAFETY: the callback was registered through gluQuadricCallback.
        unsafe { report(callback, e.code()) }
    }
}

/// The body of `gluNewQuadric`, whose entry point `src/api.table` declares (with its documentation).
pub(crate) fn gluNewQuadric_impl() -> *mut GLUquadric {
    Box::into_raw(Box::new(GLUquadric { quadric: Quadric::default(), error: None }))
}

/// The body of `gluDeleteQuadric`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// `q` must be null or a live object from gluNewQuadric; it is freed.
pub(crate) unsafe fn gluDeleteQuadric_impl(q: *mut GLUquadric) {
    if !q.is_null() {
        // SAFETY: made by Box::into_raw in gluNewQuadric and not freed yet, by contract.
        drop(unsafe { Box::from_raw(q) });
    }
}

/// The body of `gluQuadricDrawStyle`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `gluQuadricDrawStyle`.
pub(crate) unsafe fn gluQuadricDrawStyle_impl(q: *mut GLUquadric, draw: GLenum) {
    // SAFETY: as the caller's contract.
    unsafe {
        with_quadric(q, |q| {
            q.draw_style = draw.try_into()?;
            Ok(())
        })
    }
}

/// The body of `gluQuadricNormals`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `gluQuadricNormals`.
pub(crate) unsafe fn gluQuadricNormals_impl(q: *mut GLUquadric, normal: GLenum) {
    // SAFETY: as the caller's contract.
    unsafe {
        with_quadric(q, |q| {
            q.normals = normal.try_into()?;
            Ok(())
        })
    }
}

/// The body of `gluQuadricOrientation`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `gluQuadricOrientation`.
pub(crate) unsafe fn gluQuadricOrientation_impl(q: *mut GLUquadric, orientation: GLenum) {
    // SAFETY: as the caller's contract.
    unsafe {
        with_quadric(q, |q| {
            q.orientation = orientation.try_into()?;
            Ok(())
        })
    }
}

/// The body of `gluQuadricTexture`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `gluQuadricTexture`.
pub(crate) unsafe fn gluQuadricTexture_impl(q: *mut GLUquadric, texture: GLboolean) {
    // SAFETY: as the caller's contract.
    unsafe {
        with_quadric(q, |q| {
            q.texture = texture != 0;
            Ok(())
        })
    }
}

/// The body of `gluQuadricCallback`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `gluQuadricCallback`.
pub(crate) unsafe fn gluQuadricCallback_impl(q: *mut GLUquadric, which: GLenum, callback: _GLUfuncptr) {
    if q.is_null() {
        return;
    }
    if which == GLU_ERROR {
        // SAFETY: live by contract.
        unsafe { (*q).error = callback };
    } else {
        // SAFETY: live by contract; the registered callback reports the bad enum.
        unsafe { report((*q).error, GLU_INVALID_ENUM) }
    }
}

/// The body of `gluSphere`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `gluSphere`.
pub(crate) unsafe fn gluSphere_impl(q: *mut GLUquadric, radius: GLdouble, slices: GLint, stacks: GLint) {
    // SAFETY: as the caller's contract.
    unsafe { draw(q, |q, gl| q.sphere(gl, radius, slices, stacks)) }
}

/// The body of `gluCylinder`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `gluCylinder`.
pub(crate) unsafe fn gluCylinder_impl(
    q: *mut GLUquadric,
    base: GLdouble,
    top: GLdouble,
    height: GLdouble,
    slices: GLint,
    stacks: GLint,
) {
    // SAFETY: as the caller's contract.
    unsafe { draw(q, |q, gl| q.cylinder(gl, base, top, height, slices, stacks)) }
}

/// The body of `gluDisk`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `gluDisk`.
pub(crate) unsafe fn gluDisk_impl(q: *mut GLUquadric, inner: GLdouble, outer: GLdouble, slices: GLint, loops: GLint) {
    // SAFETY: as the caller's contract.
    unsafe { draw(q, |q, gl| q.disk(gl, inner, outer, slices, loops)) }
}

/// The body of `gluPartialDisk`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `gluPartialDisk`.
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn gluPartialDisk_impl(
    q: *mut GLUquadric,
    inner: GLdouble,
    outer: GLdouble,
    slices: GLint,
    loops: GLint,
    start: GLdouble,
    sweep: GLdouble,
) {
    // SAFETY: as the caller's contract.
    unsafe { draw(q, |q, gl| q.partial_disk(gl, inner, outer, slices, loops, start, sweep)) }
}

// ----- The tessellator's objects and callbacks ------------------------------------------------------------------

/// A tessellator and the callbacks registered on it (None: GLU's no-op default).
struct TessObject {
    tess: Tessellator<usize, usize>,
    callbacks: TessCallbacks,
}

/// The callbacks, by gluTessCallback's `which` (the *_DATA form is called when registered, as libtess does).
#[derive(Clone, Copy, Default)]
struct TessCallbacks {
    begin: _GLUfuncptr,
    begin_data: _GLUfuncptr,
    vertex: _GLUfuncptr,
    vertex_data: _GLUfuncptr,
    end: _GLUfuncptr,
    end_data: _GLUfuncptr,
    error: _GLUfuncptr,
    error_data: _GLUfuncptr,
    edge_flag: _GLUfuncptr,
    edge_flag_data: _GLUfuncptr,
    combine: _GLUfuncptr,
    combine_data: _GLUfuncptr,
}

type TessRef = Arc<Mutex<TessObject>>;

/// The live tessellators by the address handed to C.
static TESSELLATORS: Mutex<Option<HashMap<usize, TessRef>>> = Mutex::new(None);

fn tess_lookup(tess: *mut GLUtesselator) -> Option<TessRef> {
    let reg = TESSELLATORS.lock().unwrap_or_else(|p| p.into_inner());
    reg.as_ref()?.get(&(tess as usize)).cloned()
}

/// Runs `f` on the tessellator `tess` names (nothing for any other pointer), then replays the events it returns
/// into the callbacks, with the tessellator unlocked (a callback may call the tessellator again).
///
/// # Safety
/// The callbacks registered on `tess` must be functions of the signatures their `which` implies.
unsafe fn with_tess(tess: *mut GLUtesselator, f: impl FnOnce(&mut TessObject) -> Vec<TessEvent>) {
    let Some(obj) = tess_lookup(tess) else {
        return;
    };
    let run = catch_unwind(AssertUnwindSafe(|| {
        let mut o = obj.lock().unwrap_or_else(|p| p.into_inner());
        let events = f(&mut o);
        (events, o.callbacks)
    }));
    if let Ok((events, callbacks)) = run {
        // SAFETY: the caller's contract on the callbacks.
        unsafe { replay(&events, &callbacks) }
    }
}

type TessEvent = Event<usize, usize>;

/// Calls the callbacks for `events` in order: a combine request's answer stands for `Vertex::Combined`; an
/// unanswered crossing reports GLU_TESS_NEED_COMBINE_CALLBACK (once) and suppresses the primitives (libtess).
///
/// # Safety
/// Each callback must be a function of the signature its slot implies.
unsafe fn replay(events: &[TessEvent], cb: &TessCallbacks) {
    use std::mem::transmute;
    type F = unsafe extern "C" fn();
    let ptr = |p: usize| p as *mut c_void;
    let mut combined: Vec<*mut c_void> = Vec::new();
    let mut fatal = false;
    let resolve = |v: Vertex<usize>, combined: &[*mut c_void]| match v {
        Vertex::Input(d) => ptr(d),
        Vertex::Combined(k) => combined.get(k).copied().unwrap_or(std::ptr::null_mut()),
    };
    // SAFETY (every transmute below): the callback was registered for this slot, whose signature the caller
    // guarantees; the pointers passed point to live locals.
    let error = |code: u32, pd: usize| unsafe {
        if let Some(f) = cb.error_data {
            transmute::<F, unsafe extern "C" fn(GLenum, *mut c_void)>(f)(code, ptr(pd));
        } else if let Some(f) = cb.error {
            transmute::<F, unsafe extern "C" fn(GLenum)>(f)(code);
        }
    };
    for e in events {
        match *e {
            Event::Error { code, polygon_data } => error(code, polygon_data),
            Event::Combine { ref request, data, polygon_data } => {
                let mut coords = request.coords;
                let mut d = data.map(|v| v.map_or(std::ptr::null_mut(), |v| resolve(v, &combined)));
                let mut w = request.weights;
                let mut out: *mut c_void = std::ptr::null_mut();
                // SAFETY: as above.
                unsafe {
                    if let Some(f) = cb.combine_data {
                        type C =
                            unsafe extern "C" fn(*mut f64, *mut *mut c_void, *mut f32, *mut *mut c_void, *mut c_void);
                        transmute::<F, C>(f)(
                            coords.as_mut_ptr(),
                            d.as_mut_ptr(),
                            w.as_mut_ptr(),
                            &mut out,
                            ptr(polygon_data),
                        );
                    } else if let Some(f) = cb.combine {
                        type C = unsafe extern "C" fn(*mut f64, *mut *mut c_void, *mut f32, *mut *mut c_void);
                        transmute::<F, C>(f)(coords.as_mut_ptr(), d.as_mut_ptr(), w.as_mut_ptr(), &mut out);
                    }
                }
                if out.is_null() {
                    if request.needed {
                        if !fatal {
                            error(GLU_TESS_NEED_COMBINE_CALLBACK, polygon_data);
                        }
                        fatal = true;
                    } else {
                        out = d[0];
                    }
                }
                combined.push(out);
            }
            _ if fatal => {}
            // SAFETY: as above.
            Event::Begin { mode, polygon_data } => unsafe {
                if let Some(f) = cb.begin_data {
                    transmute::<F, unsafe extern "C" fn(GLenum, *mut c_void)>(f)(mode, ptr(polygon_data));
                } else if let Some(f) = cb.begin {
                    transmute::<F, unsafe extern "C" fn(GLenum)>(f)(mode);
                }
            },
            Event::EdgeFlag { boundary, polygon_data } => unsafe {
                if let Some(f) = cb.edge_flag_data {
                    transmute::<F, unsafe extern "C" fn(GLboolean, *mut c_void)>(f)(
                        boundary as GLboolean,
                        ptr(polygon_data),
                    );
                } else if let Some(f) = cb.edge_flag {
                    transmute::<F, unsafe extern "C" fn(GLboolean)>(f)(boundary as GLboolean);
                }
            },
            Event::Vertex { vertex, polygon_data } => unsafe {
                let v = resolve(vertex, &combined);
                if let Some(f) = cb.vertex_data {
                    transmute::<F, unsafe extern "C" fn(*mut c_void, *mut c_void)>(f)(v, ptr(polygon_data));
                } else if let Some(f) = cb.vertex {
                    transmute::<F, unsafe extern "C" fn(*mut c_void)>(f)(v);
                }
            },
            Event::End { polygon_data } => unsafe {
                if let Some(f) = cb.end_data {
                    transmute::<F, unsafe extern "C" fn(*mut c_void)>(f)(ptr(polygon_data));
                } else if let Some(f) = cb.end {
                    f();
                }
            },
        }
    }
}

/// The body of `gluNewTess`, whose entry point `src/api.table` declares (with its documentation).
pub(crate) fn gluNewTess_impl() -> *mut GLUtesselator {
    let obj: TessRef =
        Arc::new(Mutex::new(TessObject { tess: Tessellator::new(), callbacks: TessCallbacks::default() }));
    let key = Arc::as_ptr(&obj) as usize;
    let mut reg = TESSELLATORS.lock().unwrap_or_else(|p| p.into_inner());
    reg.get_or_insert_with(HashMap::new).insert(key, obj);
    key as *mut GLUtesselator
}

/// The body of `gluDeleteTess`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `gluDeleteTess`: the error callback must be a function of its signature.
pub(crate) unsafe fn gluDeleteTess_impl(tess: *mut GLUtesselator) {
    // SAFETY: the caller's contract.
    unsafe { with_tess(tess, |o| o.tess.delete()) };
    let mut reg = TESSELLATORS.lock().unwrap_or_else(|p| p.into_inner());
    if let Some(r) = reg.as_mut() {
        r.remove(&(tess as usize));
    }
}

/// The body of `gluTessCallback`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `gluTessCallback`: `f` must be NULL or a function of the signature `which` implies.
pub(crate) unsafe fn gluTessCallback_impl(tess: *mut GLUtesselator, which: GLenum, f: _GLUfuncptr) {
    // SAFETY: the caller's contract.
    unsafe {
        with_tess(tess, |o| {
            let c = &mut o.callbacks;
            let slot = match which {
                GLU_TESS_BEGIN => &mut c.begin,
                GLU_TESS_BEGIN_DATA => &mut c.begin_data,
                GLU_TESS_VERTEX => &mut c.vertex,
                GLU_TESS_VERTEX_DATA => &mut c.vertex_data,
                GLU_TESS_END => &mut c.end,
                GLU_TESS_END_DATA => &mut c.end_data,
                GLU_TESS_ERROR => &mut c.error,
                GLU_TESS_ERROR_DATA => &mut c.error_data,
                GLU_TESS_EDGE_FLAG | GLU_TESS_EDGE_FLAG_DATA => {
                    // Separate triangles with edge flags while one is registered (libtess's flagBoundary).
                    o.tess.set_edge_flags(f.is_some());
                    if which == GLU_TESS_EDGE_FLAG { &mut c.edge_flag } else { &mut c.edge_flag_data }
                }
                GLU_TESS_COMBINE => &mut c.combine,
                GLU_TESS_COMBINE_DATA => &mut c.combine_data,
                tess::GLU_TESS_MESH => return Vec::new(),
                _ => return vec![o.tess.error_event(GLU_INVALID_ENUM)],
            };
            *slot = f;
            Vec::new()
        })
    }
}

/// The body of `gluTessProperty`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// The error callback registered on `tess` must be a function of its signature.
pub(crate) unsafe fn gluTessProperty_impl(tess: *mut GLUtesselator, which: GLenum, data: GLdouble) {
    // SAFETY: the caller's contract.
    unsafe { with_tess(tess, |o| o.tess.property(which, data)) }
}

/// The body of `gluGetTessProperty`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// `data` must be NULL or writable; the error callback must be a function of its signature.
pub(crate) unsafe fn gluGetTessProperty_impl(tess: *mut GLUtesselator, which: GLenum, data: *mut GLdouble) {
    // SAFETY: the caller's contract.
    unsafe {
        with_tess(tess, |o| {
            let (v, events) = o.tess.get_property(which);
            if !data.is_null() {
                *data = v;
            }
            events
        })
    }
}

/// The body of `gluTessNormal`, whose entry point `src/api.table` declares (with its documentation).
pub(crate) fn gluTessNormal_impl(tess: *mut GLUtesselator, x: GLdouble, y: GLdouble, z: GLdouble) {
    // SAFETY: no callback runs (no event is returned).
    unsafe {
        with_tess(tess, |o| {
            o.tess.normal(x, y, z);
            Vec::new()
        })
    }
}

/// The body of `gluTessBeginPolygon`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// The error callbacks registered on `tess` must be functions of their signatures.
pub(crate) unsafe fn gluTessBeginPolygon_impl(tess: *mut GLUtesselator, data: *mut c_void) {
    // SAFETY: the caller's contract.
    unsafe { with_tess(tess, |o| o.tess.begin_polygon(data as usize)) }
}

/// The body of `gluTessBeginContour`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// The error callbacks registered on `tess` must be functions of their signatures.
pub(crate) unsafe fn gluTessBeginContour_impl(tess: *mut GLUtesselator) {
    // SAFETY: the caller's contract.
    unsafe { with_tess(tess, |o| o.tess.begin_contour()) }
}

/// The body of `gluTessVertex`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// `location` must be NULL or hold 3 doubles; the error callbacks must be functions of their signatures.
pub(crate) unsafe fn gluTessVertex_impl(tess: *mut GLUtesselator, location: *mut GLdouble, data: *mut c_void) {
    // SAFETY: the caller provides 3 doubles or NULL (then nothing happens).
    let Ok(c) = (unsafe { read_array::<f64, 3>(location) }) else {
        return;
    };
    // SAFETY: the caller's contract.
    unsafe { with_tess(tess, |o| o.tess.vertex(c, data as usize)) }
}

/// The body of `gluTessEndContour`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// The error callbacks registered on `tess` must be functions of their signatures.
pub(crate) unsafe fn gluTessEndContour_impl(tess: *mut GLUtesselator) {
    // SAFETY: the caller's contract.
    unsafe { with_tess(tess, |o| o.tess.end_contour()) }
}

/// The body of `gluTessEndPolygon`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// Every callback registered on `tess` must be a function of its signature.
pub(crate) unsafe fn gluTessEndPolygon_impl(tess: *mut GLUtesselator) {
    // SAFETY: the caller's contract.
    unsafe { with_tess(tess, |o| o.tess.end_polygon()) }
}

/// The body of `gluBeginPolygon` (GLU 1.1): gluTessBeginPolygon(tess, NULL), gluTessBeginContour(tess).
///
/// # Safety
/// As gluTessBeginPolygon.
pub(crate) unsafe fn gluBeginPolygon_impl(tess: *mut GLUtesselator) {
    // SAFETY: the caller's contract.
    unsafe {
        with_tess(tess, |o| {
            let mut ev = o.tess.begin_polygon(0);
            ev.extend(o.tess.begin_contour());
            ev
        })
    }
}

/// The body of `gluNextContour` (GLU 1.1): gluTessEndContour, gluTessBeginContour; the type is ignored.
///
/// # Safety
/// As gluTessEndContour.
pub(crate) unsafe fn gluNextContour_impl(tess: *mut GLUtesselator, _type: GLenum) {
    // SAFETY: the caller's contract.
    unsafe {
        with_tess(tess, |o| {
            let mut ev = o.tess.end_contour();
            ev.extend(o.tess.begin_contour());
            ev
        })
    }
}

/// The body of `gluEndPolygon` (GLU 1.1): gluTessEndContour, gluTessEndPolygon.
///
/// # Safety
/// As gluTessEndPolygon.
pub(crate) unsafe fn gluEndPolygon_impl(tess: *mut GLUtesselator) {
    // SAFETY: the caller's contract.
    unsafe {
        with_tess(tess, |o| {
            let mut ev = o.tess.end_contour();
            ev.extend(o.tess.end_polygon());
            ev
        })
    }
}

// ----- NURBS objects and callbacks ------------------------------------------------------------------------------

/// A NURBS object: its state, the callbacks registered on it and gluNurbsCallbackData's pointer.
struct NurbsObject {
    nurbs: Nurbs,
    callbacks: NurbsCallbacks,
    user_data: usize,
}

/// The callbacks by gluNurbsCallback's `which` (a *_DATA form is called instead of the plain one when both are
/// registered, as Mesa's GLU does).
#[derive(Clone, Copy, Default)]
struct NurbsCallbacks {
    error: _GLUfuncptr,
    begin: _GLUfuncptr,
    begin_data: _GLUfuncptr,
    vertex: _GLUfuncptr,
    vertex_data: _GLUfuncptr,
    normal: _GLUfuncptr,
    normal_data: _GLUfuncptr,
    color: _GLUfuncptr,
    color_data: _GLUfuncptr,
    tex_coord: _GLUfuncptr,
    tex_coord_data: _GLUfuncptr,
    end: _GLUfuncptr,
    end_data: _GLUfuncptr,
}

type NurbsRef = Arc<Mutex<NurbsObject>>;

/// The live NURBS objects by the address handed to C.
static NURBS: Mutex<Option<HashMap<usize, NurbsRef>>> = Mutex::new(None);

fn nurbs_lookup(n: *mut GLUnurbs) -> Option<NurbsRef> {
    let reg = NURBS.lock().unwrap_or_else(|p| p.into_inner());
    reg.as_ref()?.get(&(n as usize)).cloned()
}

/// GL's view for NURBS sampling: the current context's modelview, projection, viewport and GL_AUTO_NORMAL as
/// glGet returns them (GLU's GLU_AUTO_LOAD_MATRIX), or identities without a context.
fn gl_view() -> nurbs::View {
    use crate::enums::{GL_AUTO_NORMAL, GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_VIEWPORT};
    if current_ptr().is_null() {
        return nurbs::View::default();
    }
    with_current(|os| {
        let mut v = nurbs::View::default();
        let mut get = |pname: u32, out: &mut [f64]| {
            if let Ok(val) = os.ctx.get(pname) {
                for (o, x) in out.iter_mut().zip(val.raw()) {
                    *o = *x;
                }
            }
        };
        get(GL_MODELVIEW_MATRIX, &mut v.modelview);
        get(GL_PROJECTION_MATRIX, &mut v.projection);
        let mut vp = [0.0; 4];
        get(GL_VIEWPORT, &mut vp);
        v.viewport = vp.map(|x| x as i32);
        let mut an = [0.0];
        get(GL_AUTO_NORMAL, &mut an);
        v.auto_normal = an[0] != 0.0;
        Some(v)
    })
    .unwrap_or_default()
}

/// Runs `f` on the NURBS object `n` names (nothing for any other pointer), then replays its events with the
/// object unlocked: errors to the GLU_NURBS_ERROR callback, primitives to the current context (GLU_NURBS_RENDERER)
/// or to the callbacks (GLU_NURBS_TESSELLATOR).
///
/// # Safety
/// The callbacks registered on `n` must be functions of the signatures their `which` implies.
unsafe fn with_nurbs(n: *mut GLUnurbs, f: impl FnOnce(&mut Nurbs) -> Vec<nurbs::Event>) {
    let Some(obj) = nurbs_lookup(n) else {
        return;
    };
    let run = catch_unwind(AssertUnwindSafe(|| {
        let mut o = obj.lock().unwrap_or_else(|p| p.into_inner());
        let events = f(&mut o.nurbs);
        (events, o.callbacks, o.user_data, o.nurbs.props.tessellator)
    }));
    drop(obj);
    if let Ok((events, cb, data, tessellator)) = run {
        // SAFETY: the caller's contract on the callbacks.
        unsafe { replay_nurbs(&events, &cb, data, tessellator) }
    }
}

/// The texture coordinates of an evaluated map of `n` coordinates (GL's defaults for the others).
fn tex4(t: [f32; 4], n: u8) -> [f32; 4] {
    match n {
        1 => [t[0], 0.0, 0.0, 1.0],
        2 => [t[0], t[1], 0.0, 1.0],
        3 => [t[0], t[1], t[2], 1.0],
        _ => t,
    }
}

/// Replays NURBS events (see `with_nurbs`).
///
/// # Safety
/// Each callback must be a function of the signature its slot implies.
unsafe fn replay_nurbs(events: &[nurbs::Event], cb: &NurbsCallbacks, data: usize, tessellator: bool) {
    use crate::state::Primitive;
    use glam::{DVec4, Vec3, Vec4};
    use nurbs::Event as E;
    use std::mem::transmute;
    type F = unsafe extern "C" fn();
    let ud = data as *mut c_void;
    let mut k = 0;
    while k < events.len() {
        if let E::Error(code) = events[k] {
            // SAFETY: a `void (*)(GLenum)` registered for GLU_NURBS_ERROR.
            unsafe { report(cb.error, code) };
            k += 1;
            continue;
        }
        let start = k;
        while k < events.len() && !matches!(events[k], E::Error(_)) {
            k += 1;
        }
        let run = &events[start..k];
        if !tessellator {
            if current_ptr().is_null() {
                continue;
            }
            with_current(|os| {
                for e in run {
                    let cmd = match *e {
                        E::Begin(m) => match Primitive::try_from(m) {
                            Ok(p) => Command::Begin(p),
                            Err(_) => continue,
                        },
                        E::End => Command::End,
                        E::Vertex(p) => Command::Vertex(DVec4::from_array(p)),
                        E::Normal(n) => Command::Normal(Vec3::from_array(n)),
                        E::Color(c) => Command::Color(Vec4::from_array(c)),
                        E::TexCoord(t, n) => Command::TexCoord(0, Vec4::from_array(tex4(t, n))),
                        E::SaveCurrent => {
                            Command::PushAttrib(crate::enums::GL_CURRENT_BIT | crate::enums::GL_LIGHTING_BIT)
                        }
                        E::RestoreCurrent => Command::PopAttrib,
                        E::Error(_) => continue,
                    };
                    let _ = os.ctx.submit(cmd);
                }
                Some(())
            });
            continue;
        }
        for e in run {
            // SAFETY (every transmute): the callback was registered for this slot, whose signature the caller
            // guarantees; the arrays passed are live locals.
            unsafe {
                match *e {
                    E::Begin(m) => {
                        if let Some(f) = cb.begin_data {
                            transmute::<F, unsafe extern "C" fn(GLenum, *mut c_void)>(f)(m, ud);
                        } else if let Some(f) = cb.begin {
                            transmute::<F, unsafe extern "C" fn(GLenum)>(f)(m);
                        }
                    }
                    E::End => {
                        if let Some(f) = cb.end_data {
                            transmute::<F, unsafe extern "C" fn(*mut c_void)>(f)(ud);
                        } else if let Some(f) = cb.end {
                            f();
                        }
                    }
                    E::Vertex(p) => {
                        let w = if p[3] != 0.0 { p[3] } else { 1.0 };
                        let mut v = [(p[0] / w) as f32, (p[1] / w) as f32, (p[2] / w) as f32, 0.0, 0.0];
                        call_array(cb.vertex, cb.vertex_data, &mut v, ud);
                    }
                    E::Normal(n) => {
                        let mut v = n;
                        call_array(cb.normal, cb.normal_data, &mut v, ud);
                    }
                    E::Color(c) => {
                        let mut v = c;
                        call_array(cb.color, cb.color_data, &mut v, ud);
                    }
                    E::TexCoord(t, n) => {
                        let mut v = tex4(t, n);
                        call_array(cb.tex_coord, cb.tex_coord_data, &mut v, ud);
                    }
                    E::Error(_) | E::SaveCurrent | E::RestoreCurrent => {}
                }
            }
        }
    }
}

/// Calls a `void (*)(GLfloat *[, void *])` callback pair with `v`.
///
/// # Safety
/// The callbacks must be of those signatures.
unsafe fn call_array(plain: _GLUfuncptr, with_data: _GLUfuncptr, v: &mut [f32], ud: *mut c_void) {
    use std::mem::transmute;
    type F = unsafe extern "C" fn();
    // SAFETY: the caller's contract; `v` is live for the call.
    unsafe {
        if let Some(f) = with_data {
            transmute::<F, unsafe extern "C" fn(*mut f32, *mut c_void)>(f)(v.as_mut_ptr(), ud);
        } else if let Some(f) = plain {
            transmute::<F, unsafe extern "C" fn(*mut f32)>(f)(v.as_mut_ptr());
        }
    }
}

/// Reads `n` floats at `p` as f64 (empty for NULL or n <= 0).
///
/// # Safety
/// `p` must be NULL or hold `n` floats.
unsafe fn read_floats(p: *const GLfloat, n: i64) -> Vec<f64> {
    if p.is_null() || n <= 0 {
        return Vec::new();
    }
    // SAFETY: the caller's contract.
    unsafe { std::slice::from_raw_parts(p, n as usize) }.iter().map(|&x| x as f64).collect()
}

/// Views `n` floats at `p` (None for NULL).
///
/// # Safety
/// `p` must be NULL or hold `n` floats, alive for the returned lifetime.
unsafe fn float_slice<'a>(p: *const GLfloat, n: usize) -> Option<&'a [f32]> {
    if p.is_null() {
        None
    } else {
        // SAFETY: the caller's contract.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// The body of `gluNewNurbsRenderer`, whose entry point `src/api.table` declares (with its documentation).
pub(crate) fn gluNewNurbsRenderer_impl() -> *mut GLUnurbs {
    let obj: NurbsRef =
        Arc::new(Mutex::new(NurbsObject { nurbs: Nurbs::new(), callbacks: NurbsCallbacks::default(), user_data: 0 }));
    let key = Arc::as_ptr(&obj) as usize;
    let mut reg = NURBS.lock().unwrap_or_else(|p| p.into_inner());
    reg.get_or_insert_with(HashMap::new).insert(key, obj);
    key as *mut GLUnurbs
}

/// The body of `gluDeleteNurbsRenderer`, whose entry point `src/api.table` declares (with its documentation).
pub(crate) fn gluDeleteNurbsRenderer_impl(n: *mut GLUnurbs) {
    let mut reg = NURBS.lock().unwrap_or_else(|p| p.into_inner());
    if let Some(r) = reg.as_mut() {
        r.remove(&(n as usize));
    }
}

/// The body of `gluNurbsCallback`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `gluNurbsCallback`: `f` must be NULL or a function of the signature `which` implies.
pub(crate) unsafe fn gluNurbsCallback_impl(n: *mut GLUnurbs, which: GLenum, f: _GLUfuncptr) {
    let Some(obj) = nurbs_lookup(n) else {
        return;
    };
    let error = {
        let mut o = obj.lock().unwrap_or_else(|p| p.into_inner());
        let c = &mut o.callbacks;
        let slot = match which {
            GLU_NURBS_ERROR => Some(&mut c.error),
            GLU_NURBS_BEGIN => Some(&mut c.begin),
            GLU_NURBS_BEGIN_DATA => Some(&mut c.begin_data),
            GLU_NURBS_VERTEX => Some(&mut c.vertex),
            GLU_NURBS_VERTEX_DATA => Some(&mut c.vertex_data),
            GLU_NURBS_NORMAL => Some(&mut c.normal),
            GLU_NURBS_NORMAL_DATA => Some(&mut c.normal_data),
            GLU_NURBS_COLOR => Some(&mut c.color),
            GLU_NURBS_COLOR_DATA => Some(&mut c.color_data),
            GLU_NURBS_TEXTURE_COORD => Some(&mut c.tex_coord),
            GLU_NURBS_TEXTURE_COORD_DATA => Some(&mut c.tex_coord_data),
            GLU_NURBS_END => Some(&mut c.end),
            GLU_NURBS_END_DATA => Some(&mut c.end_data),
            _ => None,
        };
        match slot {
            Some(slot) => {
                *slot = f;
                None
            }
            None => Some(o.callbacks.error),
        }
    };
    if let Some(cb) = error {
        // SAFETY: the error callback's signature is the caller's contract.
        unsafe { report(cb, GLU_INVALID_ENUM) };
    }
}

/// The body of `gluNurbsCallbackData` (and `gluNurbsCallbackDataEXT`), whose entry points `src/api.table`
/// declares (with their documentation).
pub(crate) fn gluNurbsCallbackData_impl(n: *mut GLUnurbs, data: *mut c_void) {
    if let Some(obj) = nurbs_lookup(n) {
        obj.lock().unwrap_or_else(|p| p.into_inner()).user_data = data as usize;
    }
}

/// The body of `gluNurbsProperty`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// The error callback registered on `n` must be a function of its signature.
pub(crate) unsafe fn gluNurbsProperty_impl(n: *mut GLUnurbs, property: GLenum, value: GLfloat) {
    // SAFETY: the caller's contract.
    unsafe { with_nurbs(n, |o| o.set_property(property, value)) }
}

/// The body of `gluGetNurbsProperty`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// `data` must be NULL or writable; the error callback must be a function of its signature.
pub(crate) unsafe fn gluGetNurbsProperty_impl(n: *mut GLUnurbs, property: GLenum, data: *mut GLfloat) {
    // SAFETY: the caller's contract.
    unsafe {
        with_nurbs(n, |o| match o.get_property(property) {
            Ok(v) => {
                if !data.is_null() {
                    *data = v;
                }
                Vec::new()
            }
            Err(e) => vec![e],
        })
    }
}

/// The body of `gluLoadSamplingMatrices`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// Each pointer must be NULL (the call then does nothing) or hold 16, 16 and 4 values.
pub(crate) unsafe fn gluLoadSamplingMatrices_impl(
    n: *mut GLUnurbs,
    model: *const GLfloat,
    proj: *const GLfloat,
    view: *const GLint,
) {
    // SAFETY: the caller's contract.
    let (Ok(m), Ok(p), Ok(v)) =
        (unsafe { (read_array::<f32, 16>(model), read_array::<f32, 16>(proj), read_array::<i32, 4>(view)) })
    else {
        return;
    };
    // SAFETY: no callback runs.
    unsafe {
        with_nurbs(n, |o| {
            o.loaded = Some(nurbs::View {
                modelview: m.map(|x| x as f64),
                projection: p.map(|x| x as f64),
                viewport: v,
                auto_normal: false,
            });
            Vec::new()
        })
    }
}

macro_rules! nurbs_call {
    ($(#[$doc:meta])* $name:ident, |$o:ident, $v:ident| $body:expr) => {
        $(#[$doc])*
        /// # Safety
        /// The callbacks registered on the object must be functions of their signatures.
        pub(crate) unsafe fn $name(n: *mut GLUnurbs) {
            // SAFETY: the caller's contract.
            unsafe { with_nurbs(n, |$o| { let $v: &dyn Fn() -> nurbs::View = &gl_view; $body }) }
        }
    };
}

nurbs_call!(
    /// The body of `gluBeginSurface`, whose entry point `src/api.table` declares (with its documentation).
    gluBeginSurface_impl, |o, v| o.begin_surface(v));
nurbs_call!(
    /// The body of `gluEndSurface`, whose entry point `src/api.table` declares (with its documentation).
    gluEndSurface_impl, |o, v| o.end_surface(v));
nurbs_call!(
    /// The body of `gluBeginCurve`, whose entry point `src/api.table` declares (with its documentation).
    gluBeginCurve_impl, |o, v| o.begin_curve(v));
nurbs_call!(
    /// The body of `gluEndCurve`, whose entry point `src/api.table` declares (with its documentation).
    gluEndCurve_impl, |o, v| o.end_curve(v));
nurbs_call!(
    /// The body of `gluBeginTrim`, whose entry point `src/api.table` declares (with its documentation).
    gluBeginTrim_impl, |o, v| o.begin_trim(v));
nurbs_call!(
    /// The body of `gluEndTrim`, whose entry point `src/api.table` declares (with its documentation).
    gluEndTrim_impl, |o, _v| o.end_trim());

/// The body of `gluNurbsCurve`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `gluNurbsCurve`: `knots` holds `knotCount` floats, `control` what the curve needs (NULL: GLU_NURBS_ERROR36).
pub(crate) unsafe fn gluNurbsCurve_impl(
    n: *mut GLUnurbs,
    knot_count: GLint,
    knots: *mut GLfloat,
    stride: GLint,
    control: *mut GLfloat,
    order: GLint,
    ty: GLenum,
) {
    // Knots are read only when the checks before them pass (as GLU reads them), and only up to softgl's bound.
    let early = nurbs::MapType::from_enum(ty).is_none() || control.is_null() || stride < 0;
    let k = if early || knot_count as i64 > nurbs::MAX_KNOTS as i64 {
        vec![0.0; if early { 0 } else { nurbs::MAX_KNOTS + 1 }]
    } else {
        // SAFETY: the caller provides knotCount floats.
        unsafe { read_floats(knots, knot_count as i64) }
    };
    let len = nurbs::curve_ctrl_len(ty, &k, stride as i64, order as i64);
    // SAFETY: the caller provides the control points the curve has.
    let ctrl = unsafe { float_slice(control, len) };
    // SAFETY: the caller's contract on the callbacks.
    unsafe { with_nurbs(n, |o| o.nurbs_curve(ty, &k, stride as i64, ctrl, order as i64, &gl_view)) }
}

/// The body of `gluNurbsSurface`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `gluNurbsSurface`.
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn gluNurbsSurface_impl(
    n: *mut GLUnurbs,
    s_count: GLint,
    s_knots: *mut GLfloat,
    t_count: GLint,
    t_knots: *mut GLfloat,
    s_stride: GLint,
    t_stride: GLint,
    control: *mut GLfloat,
    s_order: GLint,
    t_order: GLint,
    ty: GLenum,
) {
    let early = nurbs::MapType::from_enum(ty).is_none() || s_stride < 0 || t_stride < 0;
    let read = |p: *mut GLfloat, c: GLint| {
        if early {
            Vec::new()
        } else if c as i64 > nurbs::MAX_KNOTS as i64 {
            vec![0.0; nurbs::MAX_KNOTS + 1]
        } else {
            // SAFETY: the caller provides the counts of knots.
            unsafe { read_floats(p, c as i64) }
        }
    };
    let (sk, tk) = (read(s_knots, s_count), read(t_knots, t_count));
    let strides = (s_stride as i64, t_stride as i64);
    let len = nurbs::surface_ctrl_len(ty, &sk, &tk, strides, (s_order as i64, t_order as i64));
    // SAFETY: the caller provides the control points the surface has.
    let ctrl = unsafe { float_slice(control, len) };
    // SAFETY: the caller's contract on the callbacks.
    unsafe { with_nurbs(n, |o| o.nurbs_surface(ty, &sk, &tk, strides, ctrl, s_order as i64, t_order as i64, &gl_view)) }
}

/// The body of `gluPwlCurve`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `gluPwlCurve`: `data` holds `count` points `stride` floats apart.
pub(crate) unsafe fn gluPwlCurve_impl(n: *mut GLUnurbs, count: GLint, data: *mut GLfloat, stride: GLint, ty: GLenum) {
    let len = nurbs::pwl_len(ty, count as i64, stride as i64);
    // SAFETY: the caller provides the points.
    let pts = unsafe { float_slice(data, len) };
    // SAFETY: the caller's contract on the callbacks.
    unsafe { with_nurbs(n, |o| o.pwl_curve(ty, count as i64, pts, stride as i64, &gl_view)) }
}

// ----- GLU's images (GLU 1.3 §3): glu::mipmap ---------------------------------------------------------------------

/// The client pixel store of the current context (the initial one without a context): (unpack, pack).
fn pixel_stores() -> (crate::state::PixelStore, crate::state::PixelStore) {
    with_current(|os| {
        let p = &os.ctx.state().pixel_store;
        Some((p.unpack, p.pack))
    })
    .unwrap_or_default()
}

/// A GLU image function's result as its C return value: 0, or the GLU error code.
fn glu_code(r: Result<(), glu::mipmap::GluError>) -> GLint {
    r.map_or_else(|e| e.code() as GLint, |()| 0)
}

/// gluScaleImage's work: `dataIn` holds the input image the unpack modes describe and `dataOut` room for the
/// output the pack modes describe (each null: no bytes).
///
/// # Safety
/// The pointers are null or hold those bytes.
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn gluScaleImage_impl(
    format: GLenum,
    wIn: GLsizei,
    hIn: GLsizei,
    typeIn: GLenum,
    dataIn: *const c_void,
    wOut: GLsizei,
    hOut: GLsizei,
    typeOut: GLenum,
    dataOut: *mut c_void,
) -> GLint {
    let (unpack, pack) = pixel_stores();
    let n_in = glu::mipmap::image_bytes(wIn, hIn, format, typeIn, &unpack).unwrap_or(0);
    let n_out = glu::mipmap::image_bytes(wOut, hOut, format, typeOut, &pack).unwrap_or(0);
    // SAFETY: the caller provides the bytes the pixel store describes, or null.
    let input = unsafe { super::byte_slice(dataIn, n_in as isize) }.unwrap_or(&[]);
    // SAFETY: as above, for writing.
    let output = unsafe { super::byte_slice_mut(dataOut, n_out as isize) }.unwrap_or(&mut []);
    catch_unwind(AssertUnwindSafe(|| {
        glu_code(glu::mipmap::scale_image(format, wIn, hIn, typeIn, input, wOut, hOut, typeOut, output, &unpack, &pack))
    }))
    .unwrap_or(GLU_OUT_OF_MEMORY as GLint)
}

/// The client image of a gluBuild*Mipmap* call (`size` pixels under the current unpack modes) as bytes; empty for
/// a null `data` (read as zeros).
///
/// # Safety
/// `data` is null or holds that image.
unsafe fn glu_image<'a>(dims: u32, size: [i32; 3], format: GLenum, ty: GLenum, data: *const c_void) -> &'a [u8] {
    let (unpack, _) = pixel_stores();
    let n = if dims == 3 {
        let (h, skip) = (unpack.image_height, unpack.skip_images);
        glu::mipmap::image_bytes_3d(size[0], size[1], size[2], format, ty, &unpack, h, skip)
    } else {
        glu::mipmap::image_bytes(size[0], size[1], format, ty, &unpack)
    };
    // SAFETY: as the caller guarantees.
    unsafe { super::byte_slice(data, n.unwrap_or(0) as isize) }.unwrap_or(&[])
}

/// Runs a mipmap builder on the current context (0 without one, as its GL calls would do nothing).
fn with_glu_context(f: impl FnOnce(&mut crate::Context) -> Result<(), glu::mipmap::GluError>) -> GLint {
    with_current(|os| Some(glu_code(f(&mut os.ctx)))).unwrap_or(0)
}

/// gluBuild1DMipmaps' work.
///
/// # Safety
/// `data` is null or holds the image the unpack modes describe.
pub(crate) unsafe fn gluBuild1DMipmaps_impl(
    target: GLenum,
    internalFormat: GLint,
    width: GLsizei,
    format: GLenum,
    r#type: GLenum,
    data: *const c_void,
) -> GLint {
    // SAFETY: as the caller guarantees.
    let d = unsafe { glu_image(1, [width, 1, 1], format, r#type, data) };
    with_glu_context(|c| glu::mipmap::build_1d_mipmaps(c, target, internalFormat, width, format, r#type, d))
}

/// gluBuild2DMipmaps' work.
///
/// # Safety
/// As `gluBuild1DMipmaps_impl`.
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn gluBuild2DMipmaps_impl(
    target: GLenum,
    internalFormat: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    r#type: GLenum,
    data: *const c_void,
) -> GLint {
    // SAFETY: as the caller guarantees.
    let d = unsafe { glu_image(2, [width, height, 1], format, r#type, data) };
    with_glu_context(|c| glu::mipmap::build_2d_mipmaps(c, target, internalFormat, width, height, format, r#type, d))
}

/// gluBuild1DMipmapLevels' work.
///
/// # Safety
/// As `gluBuild1DMipmaps_impl`.
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn gluBuild1DMipmapLevels_impl(
    target: GLenum,
    internalFormat: GLint,
    width: GLsizei,
    format: GLenum,
    r#type: GLenum,
    level: GLint,
    base: GLint,
    max: GLint,
    data: *const c_void,
) -> GLint {
    // SAFETY: as the caller guarantees.
    let d = unsafe { glu_image(1, [width, 1, 1], format, r#type, data) };
    with_glu_context(|c| {
        glu::mipmap::build_1d_mipmap_levels(c, target, internalFormat, width, format, r#type, level, base, max, d)
    })
}

/// gluBuild2DMipmapLevels' work.
///
/// # Safety
/// As `gluBuild1DMipmaps_impl`.
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn gluBuild2DMipmapLevels_impl(
    target: GLenum,
    internalFormat: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    r#type: GLenum,
    level: GLint,
    base: GLint,
    max: GLint,
    data: *const c_void,
) -> GLint {
    // SAFETY: as the caller guarantees.
    let d = unsafe { glu_image(2, [width, height, 1], format, r#type, data) };
    with_glu_context(|c| {
        glu::mipmap::build_2d_mipmap_levels(
            c,
            target,
            internalFormat,
            width,
            height,
            format,
            r#type,
            level,
            base,
            max,
            d,
        )
    })
}

/// gluBuild3DMipmaps' work.
///
/// # Safety
/// `data` is null or holds the image the unpack modes describe (with GL_UNPACK_IMAGE_HEIGHT and
/// GL_UNPACK_SKIP_IMAGES).
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn gluBuild3DMipmaps_impl(
    target: GLenum,
    internalFormat: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    r#type: GLenum,
    data: *const c_void,
) -> GLint {
    // SAFETY: as the caller guarantees.
    let d = unsafe { glu_image(3, [width, height, depth], format, r#type, data) };
    with_glu_context(|c| {
        glu::mipmap::build_3d_mipmaps(c, target, internalFormat, width, height, depth, format, r#type, d)
    })
}

/// gluBuild3DMipmapLevels' work.
///
/// # Safety
/// As `gluBuild3DMipmaps_impl`.
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn gluBuild3DMipmapLevels_impl(
    target: GLenum,
    internalFormat: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    r#type: GLenum,
    level: GLint,
    base: GLint,
    max: GLint,
    data: *const c_void,
) -> GLint {
    // SAFETY: as the caller guarantees.
    let d = unsafe { glu_image(3, [width, height, depth], format, r#type, data) };
    with_glu_context(|c| {
        glu::mipmap::build_3d_mipmap_levels(
            c,
            target,
            internalFormat,
            width,
            height,
            depth,
            format,
            r#type,
            level,
            base,
            max,
            d,
        )
    })
}
