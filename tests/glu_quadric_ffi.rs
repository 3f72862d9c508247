//! GLU's quadric objects through the C ABI: NULL everywhere, the error callback (also without a context, and one
//! that frees the quadric it reports on), and quadrics compiled into display lists drawing what they draw at once.

use softgl::enums::*;
use softgl::ffi::gl::*;
use softgl::ffi::glu::*;
use softgl::ffi::types::GLenum;
use softgl::glu::enums::*;
use std::ptr::null_mut;
use std::sync::Mutex;
use std::sync::atomic::{AtomicPtr, Ordering};

mod support;

use support::Current;

/// The codes the callback saw (the tests that use it hold `SERIAL`).
static SEEN: Mutex<Vec<u32>> = Mutex::new(Vec::new());
static SERIAL: Mutex<()> = Mutex::new(());
/// The quadric `delete_on_error` frees.
static DOOMED: AtomicPtr<GLUquadric> = AtomicPtr::new(null_mut());

unsafe extern "C" fn record(code: GLenum) {
    SEEN.lock().unwrap().push(code);
}

unsafe extern "C" fn delete_on_error(code: GLenum) {
    SEEN.lock().unwrap().push(code);
    unsafe { gluDeleteQuadric(DOOMED.swap(null_mut(), Ordering::SeqCst)) };
}

fn callback(f: unsafe extern "C" fn(GLenum)) -> _GLUfuncptr {
    // SAFETY: GLU's convention: a callback is passed cast to `void (*)(void)`.
    Some(unsafe { std::mem::transmute::<unsafe extern "C" fn(GLenum), unsafe extern "C" fn()>(f) })
}

fn take_seen() -> Vec<u32> {
    std::mem::take(&mut *SEEN.lock().unwrap())
}

#[test]
fn null_quadrics_do_nothing() {
    let _c = Current::new(8, 8);
    unsafe {
        let q = null_mut();
        gluQuadricDrawStyle(q, GLU_LINE);
        gluQuadricDrawStyle(q, 0);
        gluQuadricNormals(q, GLU_FLAT);
        gluQuadricOrientation(q, GLU_INSIDE);
        gluQuadricTexture(q, 1);
        gluQuadricCallback(q, GLU_ERROR, None);
        gluQuadricCallback(q, 0, None);
        gluSphere(q, 1.0, 8, 8);
        gluCylinder(q, 1.0, 1.0, 1.0, 8, 8);
        gluDisk(q, 0.0, 1.0, 8, 8);
        gluPartialDisk(q, 0.0, 1.0, 8, 8, 0.0, 90.0);
        gluDeleteQuadric(q);
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn errors_reach_the_callback_with_or_without_a_context() {
    let _s = SERIAL.lock().unwrap();
    take_seen();
    unsafe {
        let q = gluNewQuadric();
        gluQuadricCallback(q, GLU_ERROR, callback(record));
        // No current context: the checks still run.
        gluSphere(q, -1.0, 8, 8);
        gluQuadricNormals(q, GLU_FILL);
        gluSphere(q, 1.0, 8, 8); // valid: its GL calls do nothing
        assert_eq!(take_seen(), [GLU_INVALID_VALUE, GLU_INVALID_ENUM]);
        let _c = Current::new(8, 8);
        gluCylinder(q, 0.5, 0.5, 0.0, 8, 1);
        gluPartialDisk(q, 1.0, 0.5, 8, 1, 0.0, 90.0);
        gluQuadricCallback(q, GLU_TESS_VERTEX, None);
        gluQuadricCallback(q, GLU_ERROR, None);
        gluDisk(q, 0.0, 0.0, 8, 1); // no callback any more
        assert_eq!(take_seen(), [GLU_INVALID_VALUE, GLU_INVALID_VALUE, GLU_INVALID_ENUM]);
        assert_eq!(glGetError(), GL_NO_ERROR);
        // A callback may free the quadric it is called for: nothing touches it afterwards.
        gluQuadricCallback(q, GLU_ERROR, callback(delete_on_error));
        DOOMED.store(q, Ordering::SeqCst);
        gluSphere(q, 1.0, 0, 0);
        assert!(DOOMED.load(Ordering::SeqCst).is_null());
        assert_eq!(take_seen(), [GLU_INVALID_VALUE]);
    }
}

fn pixels() -> Vec<u8> {
    let mut px = vec![0u8; 32 * 32 * 4];
    unsafe { glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, px.as_mut_ptr().cast()) };
    px
}

#[test]
fn quadrics_in_display_lists_draw_as_at_once() {
    let _c = Current::new(32, 32);
    unsafe {
        let q = gluNewQuadric();
        gluQuadricTexture(q, 1);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_DEPTH_TEST);
        let draw = |q: *mut GLUquadric| {
            gluQuadricDrawStyle(q, GLU_FILL);
            gluSphere(q, 0.6, 12, 8);
            gluQuadricDrawStyle(q, GLU_LINE);
            gluPartialDisk(q, 0.2, 0.9, 10, 3, 30.0, -200.0);
        };
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw(q);
        let at_once = pixels();
        assert!(at_once.chunks(4).filter(|p| p[..3] != [0, 0, 0]).count() > 100, "the quadrics are drawn");
        let (mut t_once, mut t_list) = ([0.0f32; 4], [0.0f32; 4]);
        glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t_once.as_mut_ptr());
        glTexCoord2f(0.0, 0.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glNewList(1, GL_COMPILE);
        draw(q);
        glEndList();
        assert!(pixels().iter().all(|&b| b == 0), "nothing is drawn while compiling");
        glCallList(1);
        assert_eq!(pixels(), at_once);
        glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t_list.as_mut_ptr());
        assert_eq!(t_once, t_list);
        assert_ne!(t_list, [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(glGetError(), GL_NO_ERROR);
        gluDeleteQuadric(q);
    }
}
