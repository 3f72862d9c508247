//! The C boundary: OSMesa contexts, the per-thread current context, and the helpers every `extern "C"` entry
//! point uses to reach the core safely.
//!
//! Rules every entry point follows (DESIGN.md): with no current context the call does nothing and returns a
//! default; commands that are illegal between glBegin and glEnd check that before decoding anything; enums are
//! decoded with `TryFrom<u32>` (failure: GL_INVALID_ENUM); null pointers give GL_INVALID_VALUE; a panic never
//! crosses the boundary (it is caught and recorded as GL_OUT_OF_MEMORY).
//!
//! Contexts are boxed and registered in a global table, so that a pointer the caller passes in is used only if it
//! names a live context, and a context is current in at most one thread at a time.

#![allow(unsafe_code)]
// The C names and constants are documented by the GL, GLU and OSMesa headers and the links on each function.
#![allow(missing_docs)]

pub mod convert;
// Generated from the command table (build/api.rs), not formatted by rustfmt.
#[rustfmt::skip]
pub mod gl;
pub mod glu;
// Generated from the command table (build/api.rs), not formatted by rustfmt.
#[rustfmt::skip]
mod glu_entry;
pub mod glut;
// Generated from the command table (build/api.rs), not formatted by rustfmt.
#[rustfmt::skip]
pub mod glut_entry;
pub mod osmesa;
// Generated from the command table (build/api.rs), not formatted by rustfmt.
#[rustfmt::skip]
mod osmesa_entry;
// Generated from the command table (build/api.rs), not formatted by rustfmt.
#[rustfmt::skip]
pub mod procs;
pub mod types;

use crate::command::Command;
use crate::context::Context;
use crate::error::GlError;
use crate::framebuffer::ColorLayout;
use libc::c_void;
use std::cell::Cell;
use std::collections::HashMap;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Mutex;
use std::thread::ThreadId;

/// The caller's colour buffer bound by OSMesaMakeCurrent.
#[derive(Debug)]
pub struct UserBuffer {
    pub ptr: *mut u8,
    pub width: usize,
    pub height: usize,
}

/// An OSMesa context: the core context plus what the C API binds to it.
#[derive(Debug)]
pub struct OsContext {
    pub ctx: Context,
    /// The OSMesa format given at creation (OSMESA_RGBA, ...).
    pub format: u32,
    pub layout: Option<ColorLayout>,
    pub buffer: Option<UserBuffer>,
    /// OSMESA_ROW_LENGTH in pixels (0: the buffer width).
    pub row_length: usize,
    /// OSMESA_Y_UP.
    pub y_up: bool,
    /// The copy OSMesaGetDepthBuffer hands out; valid until the next call.
    pub depth_snapshot: Vec<u8>,
    /// OSMesaPostprocess's enable values, by filter (`osmesa::PP_FILTERS`).
    pub pp_enabled: [u32; 6],
    /// The filters in effect: those enabled before the context was first made current (Mesa builds its
    /// post-processing chain then, once); None before that.
    pub pp_active: Option<[bool; 6]>,
    /// OSMesaColorClamp's setting (colours are clamped on an 8-bit buffer either way).
    pub color_clamp: bool,
}

impl OsContext {
    /// Row pitch of the bound buffer in pixels.
    pub fn pitch(&self) -> usize {
        match &self.buffer {
            Some(b) if self.row_length > b.width => self.row_length,
            Some(b) => b.width,
            None => 0,
        }
    }

    /// Copies the rendered image into the caller's buffer (glFlush, glFinish, unbinding).
    pub fn flush_to_user(&mut self) {
        let (Some(b), Some(layout)) = (&self.buffer, self.layout) else {
            return;
        };
        let pitch = self.pitch();
        let len = pitch * b.height * layout.bytes_per_pixel();
        // SAFETY: OSMesaMakeCurrent's contract: the caller's buffer holds at least pitch x height pixels of the
        // format and stays valid while it is bound. The pitch only grows past the width by OSMESA_ROW_LENGTH,
        // which the caller sets knowing its buffer.
        let dst = unsafe { std::slice::from_raw_parts_mut(b.ptr, len) };
        if let Some(pp) = self.pp_active {
            self.ctx.zero_channels([pp[2], pp[1], pp[0]]);
        }
        self.ctx.framebuffer().write_to(dst, layout, pitch, self.y_up);
    }
}

/// Live contexts (by address) and the thread each is current in.
static REGISTRY: Mutex<Option<HashMap<usize, Option<ThreadId>>>> = Mutex::new(None);

/// Runs `f` on the registry table.
pub fn registry<R>(f: impl FnOnce(&mut HashMap<usize, Option<ThreadId>>) -> R) -> R {
    let mut guard = REGISTRY.lock().unwrap_or_else(|p| p.into_inner());
    f(guard.get_or_insert_with(HashMap::new))
}

/// Releases this thread's current context in the registry when the thread exits. It is a thread-local of its
/// own, touched only when a context is made current, so that reading the current pointer (`CURRENT`, with no
/// destructor) costs no check of a destructor's state on every GL call.
struct ReleaseOnExit;

impl Drop for ReleaseOnExit {
    fn drop(&mut self) {
        let p = CURRENT.with(|c| c.replace(std::ptr::null_mut()));
        if !p.is_null() {
            registry(|r| {
                if let Some(owner) = r.get_mut(&(p as usize)) {
                    *owner = None;
                }
            });
        }
    }
}

thread_local! {
    static CURRENT: Cell<*mut OsContext> = const { Cell::new(std::ptr::null_mut()) };
    static RELEASE: ReleaseOnExit = const { ReleaseOnExit };
}

/// This thread's current context pointer (null if none).
#[inline(always)]
pub fn current_ptr() -> *mut OsContext {
    CURRENT.with(Cell::get)
}

/// Sets this thread's current context pointer. A context is made current only while the thread's release on exit
/// can still be registered (not from another thread-local's destructor after it ran).
pub fn set_current_ptr(p: *mut OsContext) {
    if p.is_null() || RELEASE.try_with(|_| ()).is_ok() {
        CURRENT.with(|c| c.set(p));
    }
}

/// Runs `f` on the current OSMesa context, catching panics; returns `R::default()` without a context.
#[inline(always)]
pub fn with_current<R: Default>(f: impl FnOnce(&mut OsContext) -> R) -> R {
    let p = current_ptr();
    if p.is_null() {
        return R::default();
    }
    // SAFETY: the pointer is registered (current pointers are removed before a context is freed) and current
    // only on this thread, so no other reference to it exists while this call runs.
    let os = unsafe { &mut *p };
    match catch_unwind(AssertUnwindSafe(|| f(os))) {
        Ok(r) => r,
        Err(_) => {
            // SAFETY: as above; the closure's borrow ended with the unwind.
            let os = unsafe { &mut *p };
            os.ctx.record_error(GlError::OutOfMemory);
            R::default()
        }
    }
}

/// Runs a GL command on the current context, recording the error it returns.
pub fn gl<R: Default>(f: impl FnOnce(&mut Context) -> Result<R, GlError>) -> R {
    with_current(|os| match f(&mut os.ctx) {
        Ok(r) => r,
        Err(e) => {
            os.ctx.record_error(e);
            R::default()
        }
    })
}

/// Runs a GL command that is illegal between glBegin and glEnd: that is checked before its arguments.
pub fn cmd<R: Default>(f: impl FnOnce(&mut Context) -> Result<R, GlError>) -> R {
    gl(|c| if c.in_begin() { Err(GlError::InvalidOperation) } else { f(c) })
}

/// Submits a recorded command to the current context (nothing happens without one): while a display list is
/// compiled, `record` builds the command from the entry point's arguments and `Context::submit_decoded` puts it
/// in the list; otherwise `run` decodes the same arguments and executes the command directly (both closures are
/// generated from the command's table row, so that the immediate path builds no `Command` value). `BEGIN_OK` says
/// whether the command is legal between glBegin and glEnd; the decoding's error, or the execution's, is recorded.
#[inline(always)]
pub fn submit<const BEGIN_OK: bool>(
    record: impl FnOnce() -> Result<Command, GlError>,
    run: impl FnOnce(&mut Context) -> Result<(), GlError>,
) {
    with_current(|os| {
        let ctx = &mut os.ctx;
        if ctx.compiling_list() {
            return ctx.submit_decoded(record(), BEGIN_OK);
        }
        if !BEGIN_OK && ctx.in_begin() {
            return ctx.record_error(GlError::InvalidOperation);
        }
        if let Err(e) = run(ctx) {
            ctx.record_error(e);
        }
    })
}

/// Decodes a GLenum into a typed enum (GL_INVALID_ENUM on failure).
pub fn dec<T: TryFrom<u32, Error = GlError>>(v: u32) -> Result<T, GlError> {
    T::try_from(v)
}

/// Reads `N` values from a caller pointer; GL_INVALID_VALUE when it is null.
///
/// # Safety
/// `p` must be null or point to `N` readable values.
pub unsafe fn read_array<T: Copy + Default, const N: usize>(p: *const T) -> Result<[T; N], GlError> {
    if p.is_null() {
        return Err(GlError::InvalidValue);
    }
    let mut out = [T::default(); N];
    for (i, o) in out.iter_mut().enumerate() {
        // SAFETY: the caller guarantees N readable values.
        *o = unsafe { p.add(i).read_unaligned() };
    }
    Ok(out)
}

/// Reads `n` values from a caller pointer (unaligned reads); GL_INVALID_VALUE when it is null and n > 0 or n < 0.
///
/// # Safety
/// `p` must be null or point to `n` readable values.
pub unsafe fn read_vec<T: Copy>(p: *const T, n: i32) -> Result<Vec<T>, GlError> {
    if n < 0 || (p.is_null() && n > 0) {
        return Err(GlError::InvalidValue);
    }
    let mut out = Vec::new();
    out.try_reserve_exact(n as usize).map_err(|_| GlError::OutOfMemory)?;
    // SAFETY: the caller guarantees n readable values.
    out.extend((0..n as usize).map(|i| unsafe { p.add(i).read_unaligned() }));
    Ok(out)
}

/// The `n` bytes at `p`, None when `p` is null or n < 0.
///
/// # Safety
/// `p` must be null or point to `n` readable bytes that stay unchanged while the slice lives.
pub unsafe fn byte_slice<'a>(p: *const c_void, n: isize) -> Option<&'a [u8]> {
    // SAFETY: as the caller guarantees.
    (!p.is_null() && n >= 0).then(|| unsafe { std::slice::from_raw_parts(p as *const u8, n as usize) })
}

/// The `n` bytes at `p` to write, None when `p` is null or n < 0.
///
/// # Safety
/// `p` must be null or point to `n` writable bytes that nothing else uses while the slice lives.
pub unsafe fn byte_slice_mut<'a>(p: *mut c_void, n: isize) -> Option<&'a mut [u8]> {
    // SAFETY: as the caller guarantees.
    (!p.is_null() && n >= 0).then(|| unsafe { std::slice::from_raw_parts_mut(p as *mut u8, n as usize) })
}

/// The program's memory, where vertex array pointers and glDrawElements' index pointers point when no buffer
/// object holds the data. GL leaves the contents to the program (GL 1.5 §2.8: it must keep the arrays valid
/// while it draws); softgl refuses only what can never be readable: arrays whose pointer is in the null page (the
/// first 4096 bytes, where NULL and the offsets of a program that forgot to bind its buffer point) and ranges that
/// wrap around.
pub struct ProgramMemory;

impl crate::context::arrays::ClientMemory for ProgramMemory {
    fn bytes(&self, base: usize, at: usize, len: usize) -> Option<&[u8]> {
        let addr = base.checked_add(at)?;
        let end = addr.checked_add(len)?;
        if base < 4096 || end > isize::MAX as usize {
            return None;
        }
        // SAFETY: the program promises that its arrays hold the elements it draws (GL 1.5 §2.8); the range
        // does not wrap and its array does not start in the null page.
        Some(unsafe { std::slice::from_raw_parts(addr as *const u8, len) })
    }
}

/// Writes `values` to a caller pointer; GL_INVALID_VALUE when it is null.
///
/// # Safety
/// `p` must be null or point to room for every value of the iterator.
pub unsafe fn write_values<T>(p: *mut T, values: impl Iterator<Item = T>) -> Result<(), GlError> {
    if p.is_null() {
        return Err(GlError::InvalidValue);
    }
    for (i, v) in values.enumerate() {
        // SAFETY: the caller guarantees room for all values.
        unsafe { p.add(i).write_unaligned(v) };
    }
    Ok(())
}

/// glPixelMap's `n` values at `p`, each converted by `f`: GL_INVALID_VALUE for a size outside [1,
/// GL_MAX_PIXEL_MAP_TABLE] (read nothing then) or a null pointer.
///
/// # Safety
/// `p` must be null or point to `n` readable values.
pub unsafe fn pixel_map_values<T: Copy>(n: i32, p: *const T, f: impl Fn(T) -> f32) -> Result<Vec<f32>, GlError> {
    if n < 1 || n as usize > crate::state::MAX_PIXEL_MAP_TABLE {
        return Err(GlError::InvalidValue);
    }
    // SAFETY: as the caller guarantees.
    Ok(unsafe { read_vec(p, n) }?.into_iter().map(f).collect())
}

/// Whether a pixel map holds indices (GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_S_TO_S) rather than colours.
pub fn index_map(map: u32) -> bool {
    matches!(map, crate::enums::GL_PIXEL_MAP_I_TO_I | crate::enums::GL_PIXEL_MAP_S_TO_S)
}
