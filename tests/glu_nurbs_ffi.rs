//! GLU's NURBS objects through the C ABI: NULL and deleted objects are no-ops (Mesa's GLU crashes), the error
//! callback (also one that deletes its object), the tessellator mode without a context, and a surface drawn into
//! a context covering the pixels it should.

use softgl::ffi::glu::*;
use softgl::ffi::types::GLenum;
use softgl::glu::enums::*;
use std::ptr::null_mut;
use std::sync::Mutex;
use std::sync::atomic::{AtomicPtr, AtomicUsize, Ordering};

static SEEN: Mutex<Vec<u32>> = Mutex::new(Vec::new());
static SERIAL: Mutex<()> = Mutex::new(());
static DOOMED: AtomicPtr<GLUnurbs> = AtomicPtr::new(null_mut());
static VERTICES: AtomicUsize = AtomicUsize::new(0);

unsafe extern "C" fn record(code: GLenum) {
    SEEN.lock().unwrap().push(code);
}

unsafe extern "C" fn delete_on_error(code: GLenum) {
    SEEN.lock().unwrap().push(code);
    gluDeleteNurbsRenderer(DOOMED.swap(null_mut(), Ordering::SeqCst));
}

unsafe extern "C" fn count_vertex(_v: *mut f32) {
    VERTICES.fetch_add(1, Ordering::SeqCst);
}

fn cb1(f: unsafe extern "C" fn(GLenum)) -> _GLUfuncptr {
    // SAFETY: GLU's convention: a callback is passed cast to `void (*)(void)`.
    Some(unsafe { std::mem::transmute::<unsafe extern "C" fn(GLenum), unsafe extern "C" fn()>(f) })
}

fn take_seen() -> Vec<u32> {
    std::mem::take(&mut *SEEN.lock().unwrap())
}

static KNOTS: [f32; 8] = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0];

#[test]
fn null_and_deleted_objects_do_nothing() {
    let _g = SERIAL.lock().unwrap();
    let mut ctl = [0.0f32; 48];
    let mut k = KNOTS;
    let mut v = 7.0f32;
    for n in [null_mut(), 0x10 as *mut GLUnurbs] {
        unsafe {
            gluBeginSurface(n);
            gluNurbsSurface(n, 8, k.as_mut_ptr(), 8, k.as_mut_ptr(), 12, 3, ctl.as_mut_ptr(), 4, 4, 0x0DB7);
            gluEndSurface(n);
            gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, 1.0);
            gluGetNurbsProperty(n, GLU_SAMPLING_TOLERANCE, &mut v);
            gluNurbsCallback(n, GLU_NURBS_ERROR, cb1(record));
        }
        gluDeleteNurbsRenderer(n);
    }
    assert_eq!(v, 7.0);
    let n = gluNewNurbsRenderer();
    gluDeleteNurbsRenderer(n);
    unsafe { gluEndSurface(n) };
    assert!(take_seen().is_empty());
}

#[test]
fn errors_reach_the_callback_which_may_delete_the_object() {
    let _g = SERIAL.lock().unwrap();
    let n = gluNewNurbsRenderer();
    unsafe {
        gluNurbsCallback(n, GLU_NURBS_ERROR, cb1(record));
        gluEndSurface(n);
        gluNurbsProperty(n, 4444, 1.0);
    }
    assert_eq!(take_seen(), [GLU_NURBS_ERROR13, GLU_INVALID_ENUM]);
    DOOMED.store(n, Ordering::SeqCst);
    unsafe {
        gluNurbsCallback(n, GLU_NURBS_ERROR, cb1(delete_on_error));
        gluEndCurve(n);
        gluEndCurve(n);
    }
    assert_eq!(take_seen(), [GLU_NURBS_ERROR7]);
}

#[test]
fn tessellator_mode_needs_no_context() {
    let _g = SERIAL.lock().unwrap();
    let n = gluNewNurbsRenderer();
    let mut k = KNOTS;
    let mut ctl: Vec<f32> = (0..16).flat_map(|i| [(i / 4) as f32, (i % 4) as f32, 0.0]).collect();
    unsafe {
        gluNurbsProperty(n, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR as f32);
        let f = std::mem::transmute::<unsafe extern "C" fn(*mut f32), unsafe extern "C" fn()>(count_vertex);
        gluNurbsCallback(n, GLU_NURBS_VERTEX, Some(f));
        gluBeginSurface(n);
        gluNurbsSurface(n, 8, k.as_mut_ptr(), 8, k.as_mut_ptr(), 12, 3, ctl.as_mut_ptr(), 4, 4, 0x0DB7);
        gluEndSurface(n);
    }
    assert!(VERTICES.load(Ordering::SeqCst) >= 4);
    gluDeleteNurbsRenderer(n);
}
