//! The fuzz campaign (issue 9, item 8): long random sequences over every entry point of the command table, with
//! hostile arguments drawn by the generated driver (tests/fuzz/driver.rs, from src/api.table) and buffers of
//! exactly the size the table annotates; with several small contexts made current, released and destroyed, calls
//! with no current context and with destroyed contexts' pointers, calls inside and outside glBegin/glEnd and
//! inside glNewList/glEndList. A failure is a call over a second, a panic (softgl catches it at the C boundary,
//! but it is a bug), a write past a buffer, or the process dying.
//!
//! The test command runs a short deterministic campaign (4 seeds, 10^5 calls in all). The long one:
//! `SOFTGL_FUZZ_CALLS=10000000 cargo test --release --test fuzz -- --nocapture` (SOFTGL_FUZZ_SEEDS=a,b,c picks
//! the seeds; the calls are shared among them).

// Generated from the command table (build/api.rs), not formatted by rustfmt.
#[rustfmt::skip]
#[path = "fuzz/driver.rs"]
mod driver;
#[path = "fuzz/rt.rs"]
mod rt;

use driver::ENTRY_POINTS;
use rt::{Fuzz, PANIC_MESSAGES, PANICS, install_panic_hook};
use softgl::enums::*;
use softgl::ffi::gl::*;
use std::sync::atomic::Ordering;
use std::time::Instant;

/// Calls between resets of the world (every context destroyed, every bound buffer checked and dropped).
const RESET_EVERY: u64 = 20_000;

/// A drawing primitive for glBegin.
fn primitive(fz: &mut Fuzz) -> u32 {
    if fz.one_in(8) { fz.gl_enum() } else { fz.below(10) as u32 }
}

/// One random entry point (from `begin_only` ones when asked).
fn random_call(fz: &mut Fuzz, begin_only: bool) {
    loop {
        let e = &ENTRY_POINTS[fz.below(ENTRY_POINTS.len() as u64) as usize];
        if !begin_only || e.begin {
            (e.call)(fz);
            return;
        }
    }
}

/// Fills a buffer object with random bytes, points random valid arrays into it (and client memory sometimes), and
/// draws from it with glDrawArrays, glDrawElements (indices from an element buffer) or glArrayElement.
fn buffer_arrays(fz: &mut Fuzz) {
    let bytes: Vec<u8> = (0..1 + fz.below(4096)).map(|_| fz.byte()).collect();
    let n = bytes.len() as isize;
    let (array, element) = (1 + fz.below(3) as u32, 4 + fz.below(2) as u32);
    fz.call("glBindBuffer", &|| format!("GL_ARRAY_BUFFER, {array}"), || glBindBuffer(GL_ARRAY_BUFFER, array));
    fz.call("glBufferData", &|| format!("GL_ARRAY_BUFFER, {n}"), || unsafe {
        glBufferData(GL_ARRAY_BUFFER, n, bytes.as_ptr().cast(), GL_STATIC_DRAW)
    });
    for cap in [GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY, GL_EDGE_FLAG_ARRAY, GL_TEXTURE_COORD_ARRAY] {
        if fz.one_in(2) || cap == GL_VERTEX_ARRAY {
            fz.call("glEnableClientState", &|| format!("{cap}"), || glEnableClientState(cap));
        }
    }
    let ptr = |fz: &mut Fuzz| fz.below(64) as usize as *const libc::c_void;
    let stride = |fz: &mut Fuzz| fz.pick(&[0, 0, 1, 3, 12, 16, 33, 64]);
    let (sz, ty, st, p) =
        (2 + fz.below(3) as i32, fz.pick(&[GL_FLOAT, GL_SHORT, GL_DOUBLE, GL_HALF_FLOAT]), stride(fz), ptr(fz));
    fz.call("glVertexPointer", &|| format!("{sz}, {ty}, {st}, {p:?}"), || unsafe { glVertexPointer(sz, ty, st, p) });
    let (ty, st, p) = (fz.pick(&[GL_UNSIGNED_BYTE, GL_FLOAT, GL_BYTE, GL_UNSIGNED_INT]), stride(fz), ptr(fz));
    fz.call("glColorPointer", &|| format!("4, {ty}, {st}, {p:?}"), || unsafe { glColorPointer(4, ty, st, p) });
    let (ty, st, p) = (fz.pick(&[GL_FLOAT, GL_BYTE, GL_SHORT]), stride(fz), ptr(fz));
    fz.call("glNormalPointer", &|| format!("{ty}, {st}, {p:?}"), || unsafe { glNormalPointer(ty, st, p) });
    let (st, p) = (stride(fz), ptr(fz));
    fz.call("glEdgeFlagPointer", &|| format!("{st}, {p:?}"), || unsafe { glEdgeFlagPointer(st, p) });
    let (st, p) = (stride(fz), ptr(fz));
    fz.call("glTexCoordPointer", &|| format!("2, GL_FLOAT, {st}, {p:?}"), || unsafe {
        glTexCoordPointer(2, GL_FLOAT, st, p)
    });
    let mode = primitive(fz);
    let count = fz.pick(&[0, 1, 3, 4, 7, 64, 300, 5000, i32::MAX]);
    match fz.below(3) {
        0 => {
            let first = fz.pick(&[0, 1, 5, -1, i32::MAX]);
            fz.call("glDrawArrays", &|| format!("{mode}, {first}, {count}"), || glDrawArrays(mode, first, count));
        }
        1 => {
            let idx: Vec<u8> = (0..1 + fz.below(512)).map(|_| fz.byte()).collect();
            let m = idx.len() as isize;
            let ty = fz.pick(&[GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT]);
            fz.call("glBindBuffer", &|| format!("GL_ELEMENT_ARRAY_BUFFER, {element}"), || {
                glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, element)
            });
            fz.call("glBufferData", &|| format!("GL_ELEMENT_ARRAY_BUFFER, {m}"), || unsafe {
                glBufferData(GL_ELEMENT_ARRAY_BUFFER, m, idx.as_ptr().cast(), GL_STREAM_DRAW)
            });
            let at = fz.below(8) as usize as *const libc::c_void;
            fz.call("glDrawElements", &|| format!("{mode}, {count}, {ty}, {at:?}"), || unsafe {
                glDrawElements(mode, count, ty, at)
            });
            fz.call("glBindBuffer", &|| "GL_ELEMENT_ARRAY_BUFFER, 0".to_string(), || {
                glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0)
            });
        }
        _ => {
            fz.call("glBegin", &|| format!("{mode}"), || glBegin(mode));
            for _ in 0..fz.below(16) {
                let i = fz.below(300) as i32;
                fz.call("glArrayElement", &|| format!("{i}"), || glArrayElement(i));
            }
            fz.call("glEnd", &String::new, || glEnd());
        }
    }
    if fz.one_in(4) {
        fz.call("glBindBuffer", &|| "GL_ARRAY_BUFFER, 0".to_string(), || glBindBuffer(GL_ARRAY_BUFFER, 0));
    }
}

/// Runs `calls` calls from `seed`; returns the fuzzer with its figures.
fn campaign(seed: u64, calls: u64) -> Fuzz {
    let mut fz = Fuzz::new(seed);
    let mut next_reset = RESET_EVERY;
    while fz.calls < calls {
        if fz.calls >= next_reset {
            fz.reset();
            next_reset = fz.calls + RESET_EVERY;
        }
        match fz.below(100) {
            // Make a context current (most calls need one), small sizes.
            0..=1 => {
                let (w, h) = (1 + fz.below(48) as i32, 1 + fz.below(48) as i32);
                fz.make_current(w, h);
            }
            // No current context for a while.
            2 => {
                softgl::ffi::osmesa::OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
            }
            // A glBegin/glEnd run: mostly commands legal there, some that are not.
            3..=7 => {
                // Half the time from sane matrices, so that primitives reach the rasterizer (hostile matrices
                // from earlier calls would often discard everything).
                if fz.one_in(2) {
                    for m in [GL_PROJECTION, GL_MODELVIEW] {
                        fz.call("glMatrixMode", &|| format!("mode={m}"), || glMatrixMode(m));
                        fz.call("glLoadIdentity", &String::new, || glLoadIdentity());
                    }
                }
                let mode = primitive(&mut fz);
                fz.call("glBegin", &|| format!("mode={mode}"), || glBegin(mode));
                for _ in 0..fz.below(24) {
                    let begin_only = !fz.one_in(6);
                    random_call(&mut fz, begin_only);
                }
                fz.call("glEnd", &String::new, || glEnd());
            }
            // A display list: compiled (or compiled and executed) from random calls, then called.
            8..=10 => {
                let name = if fz.one_in(8) { fz.gl_uint() } else { fz.below(16) as u32 };
                let other = fz.gl_enum();
                let mode = fz.pick(&[GL_COMPILE, GL_COMPILE_AND_EXECUTE, GL_COMPILE, other]);
                fz.call("glNewList", &|| format!("list={name}, mode={mode}"), || glNewList(name, mode));
                for _ in 0..fz.below(32) {
                    random_call(&mut fz, false);
                }
                fz.call("glEndList", &String::new, || glEndList());
                if fz.one_in(2) {
                    fz.call("glCallList", &|| format!("list={name}"), || glCallList(name));
                }
            }
            // Arrays in buffer objects of random bytes (NaN, huge and denormal floats among them), with valid
            // pointers, strides and offsets, drawn: so that the array paths read real data, which random enums
            // alone would rarely set up.
            11..=13 => buffer_arrays(&mut fz),
            _ => random_call(&mut fz, false),
        }
    }
    fz.reset();
    fz
}

#[test]
fn fuzz_campaign() {
    install_panic_hook();
    let total: u64 = std::env::var("SOFTGL_FUZZ_CALLS").ok().and_then(|v| v.parse().ok()).unwrap_or(100_000);
    let seeds: Vec<u64> = std::env::var("SOFTGL_FUZZ_SEEDS")
        .ok()
        .map(|v| v.split(',').filter_map(|s| s.trim().parse().ok()).collect())
        .unwrap_or_else(|| vec![1, 2, 3, 4]);
    let t = Instant::now();
    let mut failures = Vec::new();
    let mut calls = 0;
    let mut untouched: Vec<&str> = ENTRY_POINTS.iter().map(|e| e.name).collect();
    for &seed in &seeds {
        let st = Instant::now();
        let fz = campaign(seed, total / seeds.len() as u64);
        println!(
            "fuzz: seed {seed}: {} calls ({} with a current context) in {:.1?}, {} failures, slowest {:.1?}: {}",
            fz.calls,
            fz.with_context,
            st.elapsed(),
            fz.failures.len(),
            fz.slowest.0,
            fz.slowest.1
        );
        calls += fz.calls;
        untouched.retain(|n| !fz.per_name.contains_key(n));
        failures.extend(fz.failures.into_iter().map(|f| format!("seed {seed}: {f}")));
    }
    let panics = PANICS.load(Ordering::SeqCst);
    println!(
        "fuzz: {calls} calls over {} entry points, seeds {seeds:?}, {:.1?}: {} failures, {panics} panics",
        ENTRY_POINTS.len(),
        t.elapsed(),
        failures.len()
    );
    for m in PANIC_MESSAGES.lock().unwrap().iter() {
        println!("fuzz: panic: {m}");
    }
    assert!(untouched.is_empty(), "entry points never called: {untouched:?}");
    assert!(failures.is_empty() && panics == 0, "{} failures, {panics} panics: {:#?}", failures.len(), failures);
}
