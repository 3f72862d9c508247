//! Bad input through the C ABI: no crash, no hang, no memory corruption, the GL error Mesa gives (or a
//! documented no-op), and nothing at all without a current context.

use softgl::enums::*;
use softgl::ffi::gl::*;
use softgl::ffi::glu::*;
use softgl::ffi::osmesa::*;
use std::ptr::{null, null_mut};

const W: i32 = 32;
const H: i32 = 32;

mod support;

use support::Current;

fn err() -> u32 {
    glGetError()
}

#[test]
fn without_a_context_every_call_is_a_no_op() {
    assert!(OSMesaGetCurrentContext().is_null());
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex3f(0.0, 0.0, 0.0);
    glEnd();
    glMatrixMode(0xFFFF);
    glFlush();
    assert_eq!(err(), GL_NO_ERROR);
    assert!(glGetString(GL_VERSION).is_null());
    assert_eq!(glIsEnabled(GL_DEPTH_TEST), 0);
    let mut v = [7i32; 4];
    unsafe { glGetIntegerv(GL_VIEWPORT, v.as_mut_ptr()) };
    assert_eq!(v, [7; 4]);
    let mut px = [9u8; 16];
    unsafe { glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px.as_mut_ptr().cast()) };
    assert_eq!(px, [9; 16]);
    OSMesaPixelStore(OSMESA_Y_UP as i32, 0);
    let mut out = 5;
    unsafe { OSMesaGetIntegerv(OSMESA_WIDTH as i32, &mut out) };
    assert_eq!(out, 5);
}

#[test]
fn null_pointers_give_invalid_value_or_nothing() {
    let _c = Current::new(W, H);
    unsafe {
        glVertex3fv(null());
        assert_eq!(err(), GL_INVALID_VALUE);
        glColor4ubv(null());
        assert_eq!(err(), GL_INVALID_VALUE);
        glLoadMatrixf(null());
        assert_eq!(err(), GL_INVALID_VALUE);
        glGetFloatv(GL_MODELVIEW_MATRIX, null_mut());
        assert_eq!(err(), GL_INVALID_VALUE);
        glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, null_mut());
        assert_eq!(err(), GL_NO_ERROR);
        let mut x = 0.0;
        assert_eq!(gluProject(0.0, 0.0, 0.0, null(), null(), null(), &mut x, &mut x, &mut x), 0);
        assert_eq!(gluUnProject(0.0, 0.0, 0.0, null(), null(), null(), null_mut(), null_mut(), null_mut()), 0);
        gluPickMatrix(1.0, 1.0, 1.0, 1.0, null_mut());
        OSMesaGetIntegerv(OSMESA_WIDTH as i32, null_mut());
        assert_eq!(OSMesaGetDepthBuffer(null_mut(), null_mut(), null_mut(), null_mut(), null_mut()), 0);
        assert_eq!(OSMesaGetColorBuffer(null_mut(), null_mut(), null_mut(), null_mut(), null_mut()), 0);
        assert!(OSMesaCreateContextAttribs(null(), null_mut()).is_null());
        assert!(OSMesaGetProcAddress(null()).is_none());
    }
    assert_eq!(err(), GL_NO_ERROR);
}

#[test]
fn bad_contexts_and_buffers_are_refused() {
    assert!(OSMesaCreateContext(0x1234, null_mut()).is_null());
    assert!(OSMesaCreateContextExt(OSMESA_RGBA, -1, 0, 0, null_mut()).is_null());
    assert!(OSMesaCreateContextExt(OSMESA_RGBA, 0, -1, 0, null_mut()).is_null());
    assert!(OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, i32::MIN, null_mut()).is_null());
    // Mesa's OSMesa refuses only negative sizes: a huge request gets its largest buffers (24, 8, 16).
    let big = OSMesaCreateContextExt(OSMESA_RGBA, 99, i32::MAX, 1000, null_mut());
    assert!(!big.is_null());
    OSMesaDestroyContext(big);
    let core = [OSMESA_PROFILE as i32, OSMESA_CORE_PROFILE as i32, 0];
    assert!(unsafe { OSMesaCreateContextAttribs(core.as_ptr(), null_mut()) }.is_null());
    let unknown = [0x9999, 1, 0];
    assert!(unsafe { OSMesaCreateContextAttribs(unknown.as_ptr(), null_mut()) }.is_null());

    let ctx = OSMesaCreateContext(OSMESA_RGBA, null_mut());
    let mut buf = vec![0u8; 64];
    let p = buf.as_mut_ptr().cast();
    for (w, h) in [(0, 4), (4, 0), (-1, 4), (1 << 20, 1), (16385, 1)] {
        assert_eq!(OSMesaMakeCurrent(ctx, p, GL_UNSIGNED_BYTE, w, h), 0, "{w}x{h}");
    }
    assert_eq!(OSMesaMakeCurrent(ctx, p, GL_FLOAT, 4, 4), 0);
    assert_eq!(OSMesaMakeCurrent(ctx, null_mut(), GL_UNSIGNED_BYTE, 4, 4), 0);
    assert!(OSMesaGetCurrentContext().is_null());
    // A pointer that names no context.
    let mut junk = [0u64; 8];
    let fake = junk.as_mut_ptr() as OSMesaContext;
    assert_eq!(OSMesaMakeCurrent(fake, p, GL_UNSIGNED_BYTE, 4, 4), 0);
    OSMesaDestroyContext(fake);
    assert_eq!(junk, [0; 8]);
    // OSMESA_BGR is accepted at creation and refused at MakeCurrent, as in Mesa.
    let bgr = OSMesaCreateContext(OSMESA_BGR, null_mut());
    assert!(!bgr.is_null());
    assert_eq!(OSMesaMakeCurrent(bgr, p, GL_UNSIGNED_BYTE, 4, 4), 0);
    OSMesaDestroyContext(bgr);
    OSMesaDestroyContext(ctx);
    OSMesaDestroyContext(ctx); // twice: a no-op
    assert_eq!(OSMesaMakeCurrent(ctx, p, GL_UNSIGNED_BYTE, 4, 4), 0);
}

#[test]
fn a_context_is_current_in_one_thread_at_a_time() {
    let c = Current::new(W, H);
    let addr = c.ctx as usize;
    let other = std::thread::spawn(move || {
        let mut buf = vec![0u8; 16 * 16 * 4];
        OSMesaMakeCurrent(addr as OSMesaContext, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 16, 16)
    })
    .join()
    .unwrap();
    assert_eq!(other, 0);
    // Destroying it from another thread while it is current here is refused too.
    std::thread::spawn(move || OSMesaDestroyContext(addr as OSMesaContext)).join().unwrap();
    assert_eq!(OSMesaGetCurrentContext(), c.ctx);
    glClear(GL_COLOR_BUFFER_BIT);
    assert_eq!(err(), GL_NO_ERROR);
}

#[test]
fn extreme_geometry_draws_without_crashing() {
    let c = Current::new(W, H);
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    let big = [0.0, 1.0, -1.0, 1e20, -1e20, 1e38, f32::MAX, f32::INFINITY, f32::NEG_INFINITY, f32::NAN, 1e-40];
    let ws = [1.0, 0.0, -1.0, 1e-30, 1e30, f32::NAN];
    for mode in [GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_FAN, GL_QUADS, GL_POLYGON] {
        for (k, &w) in ws.iter().enumerate() {
            glBegin(mode);
            for (i, &a) in big.iter().enumerate() {
                let b = big[(i * 7 + k) % big.len()];
                glColor4f(a, b, 0.5, 1.0);
                glVertex4f(a, b, big[(i + k) % big.len()] * 0.5, w);
                glVertex4f(0.5, -0.5, 0.0, 1.0);
            }
            glEnd();
        }
    }
    for size in [f32::MAX, 1e30, 0.001, f32::NAN] {
        glPointSize(size);
        glLineWidth(size);
        glBegin(GL_POINTS);
        glVertex2f(0.0, 0.0);
        glEnd();
        glBegin(GL_LINES);
        glVertex2f(-0.5, 0.0);
        glVertex2f(0.5, 0.1);
        glEnd();
    }
    glViewport(-40000, -40000, 100000, 100000);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1.0, -1.0);
    glVertex2f(1.0, -1.0);
    glVertex2f(0.0, 1.0);
    glEnd();
    glFinish();
    // A caught panic would show as GL_OUT_OF_MEMORY.
    assert_ne!(err(), GL_OUT_OF_MEMORY);
    // Every pixel written is one of the colours drawn or the clear colour: alpha is 0 or 255.
    assert!(c.buf.chunks(4).all(|p| p[3] == 0 || p[3] == 255));
}

#[test]
fn absurd_read_sizes_are_refused() {
    let _c = Current::new(W, H);
    let mut px = [3u8; 16];
    unsafe {
        glPixelStorei(GL_PACK_ROW_LENGTH, i32::MAX);
        glReadPixels(0, 0, 2, i32::MAX, GL_RGBA, GL_FLOAT, px.as_mut_ptr().cast());
    }
    assert_eq!(err(), GL_INVALID_VALUE);
    assert_eq!(px, [3; 16]);
    unsafe {
        glPixelStorei(GL_PACK_ROW_LENGTH, 0);
        glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.as_mut_ptr().cast());
    }
    assert_eq!(err(), GL_INVALID_VALUE);
    unsafe { glReadPixels(0, 0, 1, 1, 0x1234, GL_UNSIGNED_BYTE, px.as_mut_ptr().cast()) };
    assert_ne!(err(), GL_NO_ERROR);
    // Reading far outside the window writes nothing.
    unsafe { glReadPixels(1000, 1000, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px.as_mut_ptr().cast()) };
    assert_eq!(err(), GL_NO_ERROR);
    assert_eq!(px, [3; 16]);
}

#[test]
fn get_proc_address_finds_real_functions() {
    let f = unsafe { OSMesaGetProcAddress(c"glClear".as_ptr()) };
    assert!(f.is_some());
    assert!(unsafe { OSMesaGetProcAddress(c"glNoSuchThing".as_ptr()) }.is_none());
    assert!(unsafe { OSMesaGetProcAddress(c"OSMesaMakeCurrent".as_ptr()) }.is_some());
}

/// Found by the fuzz campaign: glGenLists(range) inserted every name of the range one by one (glGenLists(INT_MAX)
/// ran for minutes and took gigabytes). Reserving and deleting names now costs the runs they touch.
#[test]
fn huge_list_ranges_are_reserved_and_deleted_at_once() {
    let _c = Current::new(W, H);
    let t = std::time::Instant::now();
    let first = glGenLists(i32::MAX);
    assert_eq!(first, 1);
    assert_eq!(err(), GL_NO_ERROR);
    assert_eq!(glIsList(1), 1);
    assert_eq!(glIsList(i32::MAX as u32), 1);
    assert_eq!(glIsList(i32::MAX as u32 + 1), 0);
    // The next run starts after it; one more of INT_MAX does not fit below u32::MAX.
    assert_eq!(glGenLists(i32::MAX), i32::MAX as u32 + 1);
    assert_eq!(glGenLists(i32::MAX), 0);
    // Delete a hole in the middle, then a range covering everything.
    glDeleteLists(100, 10);
    assert_eq!((glIsList(99), glIsList(100), glIsList(109), glIsList(110)), (1, 0, 0, 1));
    assert_eq!(glGenLists(10), 100);
    glNewList(5, GL_COMPILE);
    glEndList();
    glDeleteLists(0, i32::MAX);
    glDeleteLists(i32::MAX as u32, i32::MAX);
    assert_eq!(err(), GL_NO_ERROR);
    // The second run was INT_MAX + 1 … u32::MAX − 1: its last name is past the second deletion.
    assert_eq!((glIsList(5), glIsList(1 << 30), glIsList(u32::MAX - 2), glIsList(u32::MAX)), (0, 0, 0, 0));
    assert_eq!(glIsList(u32::MAX - 1), 1);
    glDeleteLists(u32::MAX - 1, 1);
    assert_eq!(glIsList(u32::MAX - 1), 0);
    assert_eq!(glGenLists(3), 1);
    assert!(t.elapsed() < std::time::Duration::from_secs(1), "{:?}", t.elapsed());
}
