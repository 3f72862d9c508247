//! GLUT's C side: the work of the entry points `src/api.table` declares (generated into glut_entry.rs), over the
//! safe state of `crate::glut`. Each window owns an OSMesa context (OSMESA_RGBA, the display mode's depth,
//! stencil and accumulation buffers) bound to a buffer of the window's size; glutSetWindow makes it current.
//! The main loop asks `Glut::next_action` what to call and calls the program's callbacks here (the only place
//! they are called), with the GLUT state not borrowed meanwhile, so callbacks may call GLUT again.
//!
//! Frames are written per the headless contract: at glutSwapBuffers of a double-buffered window and when a
//! single-buffered window's display callback returns, the window's pixels (top row first; alpha 255 unless the
//! mode has GLUT_ALPHA, as an X visual without alpha reads back) to the SOFTGL_GLUT_OUTPUT pattern.
//! Errors follow freeglut 3.4: where freeglut calls fgError (no glutInit, no current window for the calls that
//! need one, no display callback at glutMainLoop) the same message is printed and the process exits with 1;
//! where freeglut warns, the warning is printed and the call does nothing.

#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::osmesa::{OSMESA_RGBA, OSMesaContext};
use super::types::*;
use crate::glut::enums::*;
use crate::glut::fonts::Font;
use crate::glut::script::{Action, Script};
pub use crate::glut::shapes::Shape;
use crate::glut::{self, ContextBits, Glut, MenuItem};
use libc::{c_char, c_int, c_void};
use std::cell::RefCell;
use std::collections::HashMap;
use std::ffi::CStr;

pub use libc::{c_uchar, c_uint};

/// void (*)(void).
pub type GlutVoidFn = Option<unsafe extern "C" fn()>;
/// void (*)(int).
pub type GlutIntFn = Option<unsafe extern "C" fn(c_int)>;
/// void (*)(int, int).
pub type GlutInt2Fn = Option<unsafe extern "C" fn(c_int, c_int)>;
/// void (*)(int, int, int).
pub type GlutInt3Fn = Option<unsafe extern "C" fn(c_int, c_int, c_int)>;
/// void (*)(int, int, int, int).
pub type GlutInt4Fn = Option<unsafe extern "C" fn(c_int, c_int, c_int, c_int)>;
/// void (*)(unsigned char, int, int).
pub type GlutKeyFn = Option<unsafe extern "C" fn(c_uchar, c_int, c_int)>;
/// void (*)(unsigned int, int, int, int).
pub type GlutJoystickFn = Option<unsafe extern "C" fn(c_uint, c_int, c_int, c_int)>;
/// void (*)(const char *fmt, va_list ap).
pub type GlutErrorFn = Option<unsafe extern "C" fn(*const c_char, *mut c_void)>;
/// glutGetProcAddress's result.
pub type GLUTproc = Option<unsafe extern "C" fn()>;

/// What an entry point returns when a panic was caught: 0, NULL, nothing.
pub trait Fallback {
    /// The value.
    fn fallback() -> Self;
}

impl Fallback for () {
    fn fallback() -> Self {}
}
impl Fallback for c_int {
    fn fallback() -> Self {
        0
    }
}
impl Fallback for GLfloat {
    fn fallback() -> Self {
        0.0
    }
}
impl<T> Fallback for Option<T> {
    fn fallback() -> Self {
        None
    }
}
impl<T> Fallback for *mut T {
    fn fallback() -> Self {
        std::ptr::null_mut()
    }
}

/// Runs an entry point's body, catching a panic (no panic crosses the C boundary): the GLUT state is left as it
/// was at the panic and the entry point returns its fallback.
pub fn guard<R: Fallback>(f: impl FnOnce() -> R) -> R {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).unwrap_or_else(|_| R::fallback())
}

/// A window's context and the buffer it is bound to.
struct WinCtx {
    ctx: OSMesaContext,
    buf: Vec<u8>,
    w: i32,
    h: i32,
}

thread_local! {
    static GLUT: RefCell<Glut> = RefCell::new(Glut::default());
    static CONTEXTS: RefCell<HashMap<i32, WinCtx>> = RefCell::new(HashMap::new());
}

/// Runs `f` on the GLUT state (never while a callback runs: callbacks are called outside).
fn with<R>(f: impl FnOnce(&mut Glut) -> R) -> R {
    GLUT.with(|g| f(&mut g.borrow_mut()))
}

fn program() -> String {
    with(|g| g.program.clone())
}

/// freeglut's fgError: the message, then exit(1).
fn fg_error(msg: &str) -> ! {
    let p = program();
    if p.is_empty() {
        eprintln!("freeglut {msg}");
    } else {
        eprintln!("freeglut ({p}): {msg}");
    }
    std::process::exit(1)
}

/// freeglut's fgWarning.
fn fg_warning(msg: &str) {
    let p = program();
    if p.is_empty() {
        eprintln!("freeglut {msg}");
    } else {
        eprintln!("freeglut ({p}): {msg}");
    }
}

/// FREEGLUT_EXIT_IF_NOT_INITIALISED.
fn need_init(name: &str) {
    if !with(|g| g.initialised) {
        fg_error(&format!(" ERROR:  Function <{name}> called without first calling 'glutInit'."));
    }
}

/// FREEGLUT_EXIT_IF_NO_WINDOW (after the initialisation check): the current window's id.
fn need_window(name: &str) -> i32 {
    need_init(name);
    match with(|g| g.current) {
        Some(id) => id,
        None => fg_error(&format!(" ERROR:  Function <{name}> called with no current window defined.")),
    }
}

/// The current window's id, None (silently) without one; freeglut's callback setters return so.
fn current_for(name: &str) -> Option<i32> {
    need_init(name);
    with(|g| g.current)
}

unsafe fn cstr(p: *const c_char) -> String {
    if p.is_null() {
        return String::new();
    }
    // SAFETY: the caller passes a NUL-terminated string.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

unsafe fn bytes<'a>(p: *const c_uchar) -> &'a [u8] {
    if p.is_null() {
        return &[];
    }
    // SAFETY: as above.
    unsafe { CStr::from_ptr(p as *const c_char) }.to_bytes()
}

// ----- contexts -------------------------------------------------------------------------------------------

/// Creates window `id`'s context for `mode` and size, and makes it current.
fn create_context(id: i32, mode: u32, w: i32, h: i32) {
    let b = glut::buffers(mode);
    let ctx =
        super::osmesa::OSMesaCreateContextExt_impl(OSMESA_RGBA, b.depth, b.stencil, b.accum, std::ptr::null_mut());
    if ctx.is_null() {
        fg_error("ERROR:  Unable to create an OpenGL rendering context.");
    }
    if b.depth == 32 {
        // OSMesa offers at most 24 depth bits; llvmpipe's visual under Xvfb for GLUT_DEPTH without GLUT_STENCIL has
        // 32 (GLX sorts the deeper buffer first), which softgl's core also has.
        // SAFETY: `ctx` was just created, is registered and is current in no thread: nothing else refers to it.
        let os = unsafe { &mut *(ctx as *mut super::OsContext) };
        os.ctx = crate::Context::new(crate::ContextConfig {
            depth_bits: 32,
            stencil_bits: 0,
            accum_bits: b.accum as u32,
            precision: super::osmesa::precision_for(None),
        });
        // With llvmpipe's Z32_UNORM arithmetic, as that visual's depth buffer.
        os.ctx.set_llvmpipe_depth32(true);
    }
    let buf = vec![0u8; (w.max(1) as usize) * (h.max(1) as usize) * 4];
    CONTEXTS.with(|c| c.borrow_mut().insert(id, WinCtx { ctx, buf, w, h }));
    make_current(id);
}

/// Makes window `id`'s context current (bound to its buffer).
fn make_current(id: i32) {
    CONTEXTS.with(|c| {
        if let Some(wc) = c.borrow_mut().get_mut(&id) {
            // Already current and bound to this buffer (binding again would copy the image out for nothing).
            let bound = super::with_current(|os| {
                os.buffer.as_ref().is_some_and(|b| b.ptr == wc.buf.as_mut_ptr() && b.width == wc.w as usize)
            });
            if std::ptr::eq(super::current_ptr() as *const c_void, wc.ctx as *const c_void) && bound {
                return;
            }
            let _ = super::osmesa::OSMesaMakeCurrent_impl(
                wc.ctx,
                wc.buf.as_mut_ptr() as *mut c_void,
                crate::enums::GL_UNSIGNED_BYTE,
                wc.w,
                wc.h,
            );
        }
    });
}

/// Resizes window `id`'s buffer (the context keeps its state) and leaves the current window's context current.
fn resize_context(id: i32, w: i32, h: i32) {
    // The old buffer stays alive until the context is bound to the new one: binding first copies the image to the
    // buffer the context had.
    let old = CONTEXTS.with(|c| {
        c.borrow_mut().get_mut(&id).map(|wc| {
            wc.w = w.max(1);
            wc.h = h.max(1);
            std::mem::replace(&mut wc.buf, vec![0u8; wc.w as usize * wc.h as usize * 4])
        })
    });
    make_current(id);
    drop(old);
}

fn destroy_context(id: i32) {
    if let Some(wc) = CONTEXTS.with(|c| c.borrow_mut().remove(&id)) {
        super::osmesa::OSMesaDestroyContext_impl(wc.ctx);
    }
}

/// Makes window `id` current in GLUT and GL.
fn set_window(id: i32) {
    with(|g| g.current = Some(id));
    make_current(id);
}

/// The current context's buffer sizes.
fn context_bits() -> ContextBits {
    use crate::enums::*;
    let get = |p: u32| {
        let mut v = 0;
        // SAFETY: one GLint.
        unsafe { super::gl::glGetIntegerv(p, &mut v) };
        v
    };
    ContextBits {
        red: get(GL_RED_BITS),
        green: get(GL_GREEN_BITS),
        blue: get(GL_BLUE_BITS),
        alpha: get(GL_ALPHA_BITS),
        depth: get(GL_DEPTH_BITS),
        stencil: get(GL_STENCIL_BITS),
        accum: [get(GL_ACCUM_RED_BITS), get(GL_ACCUM_GREEN_BITS), get(GL_ACCUM_BLUE_BITS), get(GL_ACCUM_ALPHA_BITS)],
    }
}

/// Captures a frame of window `id` (its context current) if the script still wants one.
fn capture(id: i32) {
    let Some(path) = with(|g| g.next_frame_path(id)) else { return };
    let alpha = with(|g| g.windows.get(&id).is_some_and(|w| glut::buffers(w.mode).alpha));
    make_current(id);
    let img = super::with_current(|os| Some(crate::image::Image::from_framebuffer(os.ctx.framebuffer())));
    let Some(mut img) = img else { return };
    if !alpha {
        for px in img.rgba.chunks_exact_mut(4) {
            px[3] = 255;
        }
    }
    let p = std::path::Path::new(&path);
    let r = if path.ends_with(".pam") { img.write_pam(p) } else { img.write_png(p) };
    if let Err(e) = r {
        eprintln!("softgl glut: cannot write {path}: {e}");
    }
    // Back to the window the program has current.
    if let Some(cur) = with(|g| g.current) {
        make_current(cur);
    }
}

// ----- initialisation -------------------------------------------------------------------------------------

pub(crate) unsafe fn glutInit_impl(pargc: *mut c_int, argv: *mut *mut c_char) {
    if with(|g| g.initialised) {
        fg_error("illegal glutInit() reinitialization attempt");
    }
    let mut args: Vec<*mut c_char> = Vec::new();
    if !pargc.is_null() && !argv.is_null() {
        // SAFETY: glutInit's contract: *pargc entries of argv.
        let n = unsafe { *pargc }.max(0) as usize;
        for i in 0..n {
            // SAFETY: as above.
            args.push(unsafe { *argv.add(i) });
        }
    }
    // SAFETY: argv's strings are NUL-terminated.
    let strs: Vec<String> = args.iter().map(|&a| unsafe { cstr(a) }).collect();
    let script = Script::parse(
        std::env::var("SOFTGL_GLUT_FRAMES").ok().as_deref(),
        std::env::var("SOFTGL_GLUT_TICK_MS").ok().as_deref(),
        std::env::var("SOFTGL_GLUT_OUTPUT").ok().as_deref(),
        std::env::var("SOFTGL_GLUT_EVENTS").ok().as_deref(),
    );
    let script = match script {
        Ok(s) => s,
        Err(e) => {
            eprintln!("softgl glut: {e}");
            std::process::exit(1)
        }
    };
    let mut keep = vec![true; args.len()];
    let mut geometry = None;
    let mut i = 1;
    while i < strs.len() {
        match strs[i].as_str() {
            "-display" | "-geometry" => {
                if i + 1 >= strs.len() {
                    with(|g| g.program = strs.first().cloned().unwrap_or_default());
                    fg_error(&format!(
                        "{} parameter must be followed by {}",
                        strs[i],
                        if strs[i] == "-display" { "display name" } else { "geometry spec" }
                    ));
                }
                if strs[i] == "-geometry" {
                    geometry = Some(strs[i + 1].clone());
                }
                keep[i] = false;
                keep[i + 1] = false;
                i += 2;
            }
            "-direct" | "-indirect" | "-iconic" | "-gldebug" | "-sync" => {
                keep[i] = false;
                i += 1;
            }
            _ => i += 1,
        }
    }
    with(|g| g.program = strs.first().cloned().unwrap_or_default());
    if strs.iter().skip(1).any(|a| a == "-direct") && strs.iter().skip(1).any(|a| a == "-indirect") {
        fg_error("parameters ambiguity, -direct and -indirect cannot be both specified");
    }
    if !pargc.is_null() && !argv.is_null() {
        let kept: Vec<*mut c_char> = args.iter().zip(&keep).filter(|(_, k)| **k).map(|(a, _)| *a).collect();
        for (j, a) in kept.iter().enumerate() {
            // SAFETY: j < the original *pargc.
            unsafe { *argv.add(j) = *a };
        }
        if kept.len() < args.len() {
            // SAFETY: within the original argv (argv[argc] is NULL by C's convention).
            unsafe { *argv.add(kept.len()) = std::ptr::null_mut() };
        }
        // SAFETY: pargc is valid.
        unsafe { *pargc = kept.len() as c_int };
    }
    with(|g| {
        g.initialised = true;
        g.program = strs.first().cloned().unwrap_or_default();
        g.script = script;
        g.clock_ms = 0;
        if let Some(geo) = &geometry {
            let (w, h, x, y) = glut::parse_geometry(geo);
            if let (Some(w), Some(h)) = (w, h) {
                g.init_size = (w, h);
            }
            if let (Some(x), Some(y)) = (x, y) {
                g.init_pos = (x, y);
            }
        }
    });
}

pub(crate) fn glutInitWindowPosition_impl(x: c_int, y: c_int) {
    with(|g| g.init_pos = if x < 0 || y < 0 { (-1, -1) } else { (x, y) });
}

pub(crate) fn glutInitWindowSize_impl(width: c_int, height: c_int) {
    with(|g| g.init_size = if width > 0 && height > 0 { (width, height) } else { (300, 300) });
}

pub(crate) fn glutInitDisplayMode_impl(mode: c_uint) {
    with(|g| g.init_mode = mode);
}

pub(crate) unsafe fn glutInitDisplayString_impl(displayMode: *const c_char) {
    // SAFETY: a NUL-terminated string.
    let s = unsafe { cstr(displayMode) };
    with(|g| g.init_mode = glut::display_string_mode(&s));
}

pub(crate) fn glutInitContextVersion_impl(majorVersion: c_int, minorVersion: c_int) {
    with(|g| {
        g.options.insert(GLUT_INIT_MAJOR_VERSION, majorVersion);
        g.options.insert(GLUT_INIT_MINOR_VERSION, minorVersion);
    });
}

pub(crate) fn glutInitContextFlags_impl(flags: c_int) {
    with(|g| g.options.insert(GLUT_INIT_FLAGS, flags));
}

pub(crate) fn glutInitContextProfile_impl(profile: c_int) {
    with(|g| g.options.insert(GLUT_INIT_PROFILE, profile));
}

pub(crate) fn glutInitErrorFunc_impl(callback: GlutErrorFn) {
    let _ = callback;
}

pub(crate) fn glutInitWarningFunc_impl(callback: GlutErrorFn) {
    let _ = callback;
}

// ----- the main loop --------------------------------------------------------------------------------------

/// The window an action is for (None: none, or the window current when it was queued).
fn action_window(a: &Action) -> Option<i32> {
    match *a {
        Action::Reshape { window, .. }
        | Action::Key { window, .. }
        | Action::Mouse { window, .. }
        | Action::Int2 { window, .. }
        | Action::Menu { window, .. }
        | Action::Display { window, .. }
        | Action::Resize { window, .. } => Some(window),
        Action::Int { .. } | Action::Int3 { .. } | Action::Idle { .. } => None,
    }
}

/// Calls one action's callback (none when a callback before it destroyed the action's window).
fn run(a: Action) {
    if let Some(w) = action_window(&a)
        && !with(|g| g.windows.contains_key(&w))
    {
        return;
    }
    let mods = |m: Option<i32>| with(|g| g.modifiers = m);
    match a {
        Action::Resize { window, w, h } => {
            resize_context(window, w, h);
            if let Some(cur) = with(|g| g.current) {
                make_current(cur);
            }
        }
        Action::Reshape { window, f, w, h } => {
            set_window(window);
            match f {
                // SAFETY: the program registered this callback with this signature.
                Some(f) => unsafe { f(w, h) },
                None => super::gl::glViewport(0, 0, w, h),
            }
        }
        Action::Int { window, f, value } => {
            if let Some(w) = window.filter(|w| with(|g| g.windows.contains_key(w))) {
                set_window(w);
            }
            // SAFETY: as above.
            unsafe { f(value) }
        }
        Action::Key { window, f, key, x, y, mods: m } => {
            set_window(window);
            mods(Some(m));
            // SAFETY: as above.
            unsafe { f(key, x, y) };
            mods(None);
        }
        Action::Int3 { window, f, a, b, c, mods: m } => {
            if let Some(w) = window.filter(|w| with(|g| g.windows.contains_key(w))) {
                set_window(w);
            }
            if m.is_some() {
                mods(m);
            }
            // SAFETY: as above.
            unsafe { f(a, b, c) };
            if m.is_some() {
                mods(None);
            }
        }
        Action::Mouse { window, f, button, state, x, y, mods: m } => {
            set_window(window);
            mods(Some(m));
            // SAFETY: as above.
            unsafe { f(button, state, x, y) };
            mods(None);
        }
        Action::Int2 { window, f, a, b } => {
            set_window(window);
            // SAFETY: as above.
            unsafe { f(a, b) }
        }
        Action::Idle { f } => {
            // SAFETY: as above.
            unsafe { f() }
        }
        Action::Menu { window, menu, f, value } => {
            set_window(window);
            with(|g| g.current_menu = Some(menu));
            // SAFETY: as above.
            unsafe { f(value) }
        }
        Action::Display { window, f } => {
            set_window(window);
            // SAFETY: as above.
            unsafe { f() };
            let single = with(|g| g.windows.get(&window).is_some_and(|w| !glut::buffers(w.mode).double));
            if single {
                capture(window);
            }
        }
    }
}

/// Runs the loop until it ends (or, single-stepping, to the end of one iteration).
fn run_loop() {
    while let Some(a) = with(|g| g.next_action()) {
        run(a);
    }
}

fn check_windows_for_loop() {
    need_init("glutMainLoop");
    let (none, missing) =
        with(|g| (g.windows.is_empty(), g.windows.values().find(|w| w.callbacks.display.is_none()).map(|w| w.id)));
    if none {
        fg_error(" ERROR:  glutMainLoop called with no windows created.");
    }
    if let Some(id) = missing {
        fg_error(&format!("ERROR:  No display callback registered for window {id}\n"));
    }
}

pub(crate) fn glutMainLoop_impl() {
    check_windows_for_loop();
    with(|g| g.single_step = false);
    run_loop();
    let (leave, action) =
        with(|g| (g.lp.leave, g.options.get(&GLUT_ACTION_ON_WINDOW_CLOSE).copied().unwrap_or(GLUT_ACTION_EXIT)));
    if leave || action != GLUT_ACTION_EXIT {
        with(|g| g.lp.leave = false);
        return;
    }
    std::process::exit(0)
}

pub(crate) fn glutMainLoopEvent_impl() {
    need_init("glutMainLoopEvent");
    if with(|g| matches!(g.lp.phase, glut::script::Phase::Done)) {
        return;
    }
    with(|g| g.single_step = true);
    run_loop();
    with(|g| g.single_step = false);
    // A program that drives the loop itself ends as glutMainLoop would once the script's frames are captured.
    let (done, frames, action) = with(|g| {
        (
            matches!(g.lp.phase, glut::script::Phase::Done),
            g.frames_captured >= g.script.frames,
            g.options.get(&GLUT_ACTION_ON_WINDOW_CLOSE).copied().unwrap_or(GLUT_ACTION_EXIT),
        )
    });
    if done && frames && action == GLUT_ACTION_EXIT {
        std::process::exit(0)
    }
}

pub(crate) fn glutLeaveMainLoop_impl() {
    need_init("glutLeaveMainLoop");
    with(|g| g.lp.leave = true);
}

pub(crate) fn glutExit_impl() {
    let ids: Vec<i32> = with(|g| g.windows.keys().copied().collect());
    for id in ids.into_iter().rev() {
        destroy_context(id);
    }
    with(|g| *g = Glut::default());
}

// ----- windows --------------------------------------------------------------------------------------------

fn new_window(title: &str, parent: Option<i32>, geometry: Option<[i32; 4]>) -> i32 {
    let (id, mode, w, h) = with(|g| {
        let id = g.create_window(title, parent, geometry);
        let win = &g.windows[&id];
        (id, win.mode, win.w, win.h)
    });
    create_context(id, mode, w, h);
    id
}

pub(crate) unsafe fn glutCreateWindow_impl(title: *const c_char) -> c_int {
    need_init("glutCreateWindow");
    // SAFETY: a NUL-terminated string.
    let t = unsafe { cstr(title) };
    new_window(&t, None, None)
}

pub(crate) fn glutCreateSubWindow_impl(window: c_int, x: c_int, y: c_int, width: c_int, height: c_int) -> c_int {
    need_init("glutCreateSubWindow");
    let Some((pw, ph)) = with(|g| g.windows.get(&window).map(|w| (w.w, w.h))) else { return 0 };
    // freeglut: negative positions and sizes count from the parent's far edges.
    let x = if x < 0 { pw + x } else { x };
    let y = if y < 0 { ph + y } else { y };
    let w = if width < 0 { pw - x + width } else { width };
    let h = if height < 0 { ph - y + height } else { height };
    new_window("", Some(window), Some([x, y, w.max(1), h.max(1)]))
}

pub(crate) fn glutDestroyWindow_impl(window: c_int) {
    need_init("glutDestroyWindow");
    let Some(tree) = with(|g| g.windows.contains_key(&window).then(|| g.destroy_window_order(window))) else {
        return;
    };
    for id in &tree {
        if let Some(f) = with(|g| g.windows.get(id).and_then(|w| w.callbacks.close)) {
            set_window(*id);
            // SAFETY: the program registered this callback.
            unsafe { f() };
        }
    }
    let current = with(|g| g.current);
    with(|g| g.destroy_window(window));
    for id in &tree {
        destroy_context(*id);
    }
    match current.filter(|c| !tree.contains(c)) {
        Some(c) => set_window(c),
        None => {
            with(|g| g.current = None);
            let _ = super::osmesa::OSMesaMakeCurrent_impl(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
        }
    }
}

pub(crate) fn glutSetWindow_impl(window: c_int) {
    need_init("glutSetWindow");
    if !with(|g| g.windows.contains_key(&window)) {
        fg_warning(&format!("glutSetWindow(): window ID {window} not found!"));
        return;
    }
    set_window(window);
}

pub(crate) fn glutGetWindow_impl() -> c_int {
    with(|g| if g.initialised { g.current.unwrap_or(0) } else { 0 })
}

pub(crate) unsafe fn glutSetWindowTitle_impl(title: *const c_char) {
    need_window("glutSetWindowTitle");
    // SAFETY: a NUL-terminated string.
    let t = unsafe { cstr(title) };
    with(|g| {
        if let Some(w) = g.window_mut()
            && w.parent.is_none()
        {
            w.title = t;
        }
    });
}

pub(crate) unsafe fn glutSetIconTitle_impl(title: *const c_char) {
    need_window("glutSetIconTitle");
    // SAFETY: a NUL-terminated string.
    let _ = unsafe { cstr(title) };
}

pub(crate) fn glutReshapeWindow_impl(width: c_int, height: c_int) {
    need_window("glutReshapeWindow");
    if width <= 0 || height <= 0 {
        return;
    }
    with(|g| {
        if let Some(w) = g.window_mut() {
            w.pending_size = Some((width, height));
        }
    });
}

pub(crate) fn glutPositionWindow_impl(x: c_int, y: c_int) {
    need_window("glutPositionWindow");
    with(|g| {
        if let Some(w) = g.window_mut() {
            w.x = x;
            w.y = y;
            w.pending_position = true;
        }
    });
}

fn set_visible(name: &str, v: bool) {
    need_window(name);
    with(|g| {
        if let Some(w) = g.window_mut() {
            // Hiding is at once (no more displays); showing at the next iteration, with a redisplay.
            if v != w.visible || w.pending_visibility.is_some() {
                w.pending_visibility = Some(v);
            }
            if !v {
                w.visible = false;
            }
        }
    });
}

pub(crate) fn glutShowWindow_impl() {
    set_visible("glutShowWindow", true);
}

pub(crate) fn glutHideWindow_impl() {
    set_visible("glutHideWindow", false);
}

pub(crate) fn glutIconifyWindow_impl() {
    set_visible("glutIconifyWindow", false);
}

pub(crate) fn glutPushWindow_impl() {
    need_window("glutPushWindow");
}

pub(crate) fn glutPopWindow_impl() {
    need_window("glutPopWindow");
}

thread_local! {
    /// The size of each window before glutFullScreen.
    static BEFORE_FULL: RefCell<HashMap<i32, (i32, i32, i32, i32)>> = RefCell::new(HashMap::new());
}

pub(crate) fn glutFullScreen_impl() {
    let id = need_window("glutFullScreen");
    with(|g| {
        if let Some(w) = g.windows.get_mut(&id)
            && w.parent.is_none()
        {
            BEFORE_FULL.with(|b| {
                b.borrow_mut().entry(id).or_insert((w.x, w.y, w.w, w.h));
            });
            w.x = 0;
            w.y = 0;
            w.pending_size = Some(glut::SCREEN);
        }
    });
}

pub(crate) fn glutLeaveFullScreen_impl() {
    let id = need_window("glutLeaveFullScreen");
    if let Some((x, y, ww, hh)) = BEFORE_FULL.with(|b| b.borrow_mut().remove(&id)) {
        with(|g| {
            if let Some(w) = g.windows.get_mut(&id) {
                w.x = x;
                w.y = y;
                w.pending_size = Some((ww, hh));
            }
        });
    }
}

pub(crate) fn glutFullScreenToggle_impl() {
    let id = need_window("glutFullScreenToggle");
    if BEFORE_FULL.with(|b| b.borrow().contains_key(&id)) {
        glutLeaveFullScreen_impl();
    } else {
        glutFullScreen_impl();
    }
}

pub(crate) fn glutPostRedisplay_impl() {
    need_window("glutPostRedisplay");
    with(|g| {
        if let Some(w) = g.window_mut() {
            w.redisplay = true;
        }
    });
}

pub(crate) fn glutPostWindowRedisplay_impl(window: c_int) {
    need_init("glutPostWindowRedisplay");
    let ok = with(|g| g.windows.get_mut(&window).map(|w| w.redisplay = true).is_some());
    if !ok {
        fg_error(&format!("glutPostWindowRedisplay: window ID {window} not found!"));
    }
}

pub(crate) fn glutSwapBuffers_impl() {
    let id = need_window("glutSwapBuffers");
    super::gl::glFlush();
    if with(|g| g.windows.get(&id).is_some_and(|w| glut::buffers(w.mode).double)) {
        capture(id);
    }
}

pub(crate) fn glutGetWindowData_impl() -> *mut c_void {
    with(|g| g.window().map_or(0, |w| w.data)) as *mut c_void
}

pub(crate) fn glutSetWindowData_impl(data: *mut c_void) {
    with(|g| {
        if let Some(w) = g.window_mut() {
            w.data = data as usize;
        }
    });
}

pub(crate) fn glutWarpPointer_impl(x: c_int, y: c_int) {
    need_window("glutWarpPointer");
    with(|g| {
        if let Some(w) = g.window_mut() {
            w.pointer = (x, y);
        }
    });
}

pub(crate) fn glutSetCursor_impl(cursor: c_int) {
    need_window("glutSetCursor");
    with(|g| {
        if let Some(w) = g.window_mut() {
            w.cursor = cursor;
        }
    });
}

// ----- overlays and colour maps ---------------------------------------------------------------------------

pub(crate) fn glutEstablishOverlay_impl() {}
pub(crate) fn glutRemoveOverlay_impl() {}
pub(crate) fn glutUseLayer_impl(layer: GLenum) {
    let _ = layer;
}
pub(crate) fn glutPostOverlayRedisplay_impl() {}
pub(crate) fn glutPostWindowOverlayRedisplay_impl(window: c_int) {
    let _ = window;
}
pub(crate) fn glutShowOverlay_impl() {}
pub(crate) fn glutHideOverlay_impl() {}
pub(crate) fn glutSetColor_impl(color: c_int, red: GLfloat, green: GLfloat, blue: GLfloat) {
    let _ = (color, red, green, blue);
}
pub(crate) fn glutGetColor_impl(color: c_int, component: c_int) -> GLfloat {
    let _ = (color, component);
    -1.0
}
pub(crate) fn glutCopyColormap_impl(window: c_int) {
    let _ = window;
}

// ----- menus ----------------------------------------------------------------------------------------------

pub(crate) fn glutCreateMenu_impl(callback: GlutIntFn) -> c_int {
    need_init("glutCreateMenu");
    with(|g| g.create_menu(callback))
}

thread_local! {
    static MENU_DESTROY: RefCell<HashMap<i32, unsafe extern "C" fn()>> = RefCell::new(HashMap::new());
}

pub(crate) fn glutDestroyMenu_impl(menu: c_int) {
    need_init("glutDestroyMenu");
    if !with(|g| g.menus.contains_key(&menu)) {
        return;
    }
    if let Some(f) = MENU_DESTROY.with(|m| m.borrow_mut().remove(&menu)) {
        let prev = with(|g| g.current_menu.replace(menu));
        // SAFETY: the program registered this callback.
        unsafe { f() };
        with(|g| g.current_menu = prev);
    }
    with(|g| g.destroy_menu(menu));
}

pub(crate) fn glutGetMenu_impl() -> c_int {
    with(|g| g.current_menu.unwrap_or(0))
}

pub(crate) fn glutSetMenu_impl(menu: c_int) {
    need_init("glutSetMenu");
    with(|g| {
        if g.menus.contains_key(&menu) {
            g.current_menu = Some(menu);
        }
    });
}

pub(crate) unsafe fn glutAddMenuEntry_impl(label: *const c_char, value: c_int) {
    need_init("glutAddMenuEntry");
    // SAFETY: a NUL-terminated string.
    let label = unsafe { cstr(label) };
    with(|g| {
        if let Some(m) = g.menu_mut() {
            m.items.push(MenuItem::Entry { label, value });
        }
    });
}

pub(crate) unsafe fn glutAddSubMenu_impl(label: *const c_char, subMenu: c_int) {
    need_init("glutAddSubMenu");
    // SAFETY: a NUL-terminated string.
    let label = unsafe { cstr(label) };
    with(|g| {
        if g.menus.contains_key(&subMenu)
            && let Some(m) = g.menu_mut()
        {
            m.items.push(MenuItem::Sub { label, menu: subMenu });
        }
    });
}

fn change_item(item: c_int, new: MenuItem) {
    with(|g| {
        if let Some(m) = g.menu_mut()
            && item >= 1
            && let Some(slot) = m.items.get_mut(item as usize - 1)
        {
            *slot = new;
        }
    });
}

pub(crate) unsafe fn glutChangeToMenuEntry_impl(item: c_int, label: *const c_char, value: c_int) {
    need_init("glutChangeToMenuEntry");
    // SAFETY: a NUL-terminated string.
    let label = unsafe { cstr(label) };
    change_item(item, MenuItem::Entry { label, value });
}

pub(crate) unsafe fn glutChangeToSubMenu_impl(item: c_int, label: *const c_char, subMenu: c_int) {
    need_init("glutChangeToSubMenu");
    // SAFETY: a NUL-terminated string.
    let label = unsafe { cstr(label) };
    if with(|g| g.menus.contains_key(&subMenu)) {
        change_item(item, MenuItem::Sub { label, menu: subMenu });
    }
}

pub(crate) fn glutRemoveMenuItem_impl(item: c_int) {
    need_init("glutRemoveMenuItem");
    with(|g| {
        if let Some(m) = g.menu_mut()
            && item >= 1
            && (item as usize) <= m.items.len()
        {
            m.items.remove(item as usize - 1);
        }
    });
}

fn attach(button: c_int, menu: Option<i32>, name: &str) {
    need_init(name);
    with(|g| {
        let m = if menu.is_some() { g.current_menu } else { None };
        if menu.is_some() && m.is_none() {
            return;
        }
        if let Some(w) = g.window_mut()
            && (0..3).contains(&button)
        {
            w.menus[button as usize] = m;
        }
    });
}

pub(crate) fn glutAttachMenu_impl(button: c_int) {
    attach(button, Some(0), "glutAttachMenu");
}

pub(crate) fn glutDetachMenu_impl(button: c_int) {
    attach(button, None, "glutDetachMenu");
}

pub(crate) fn glutGetMenuData_impl() -> *mut c_void {
    with(|g| g.current_menu.and_then(|m| g.menus.get(&m)).map_or(0, |m| m.data)) as *mut c_void
}

pub(crate) fn glutSetMenuData_impl(data: *mut c_void) {
    with(|g| {
        if let Some(m) = g.menu_mut() {
            m.data = data as usize;
        }
    });
}

pub(crate) fn glutSetMenuFont_impl(menuID: c_int, font: *mut c_void) {
    let _ = (menuID, font);
}

// ----- callbacks ------------------------------------------------------------------------------------------

macro_rules! window_callback {
    ($name:literal, $field:ident, $cb:expr) => {{
        if let Some(id) = current_for($name) {
            with(|g| {
                if let Some(w) = g.windows.get_mut(&id) {
                    w.callbacks.$field = $cb;
                }
            });
        }
    }};
}

pub(crate) fn glutDisplayFunc_impl(callback: GlutVoidFn) {
    if callback.is_none() {
        need_init("glutDisplayFunc");
        fg_error("Fatal error in program.  NULL display callback not permitted in GLUT 3.0+ or freeglut 2.0.1+");
    }
    window_callback!("glutDisplayFunc", display, callback)
}

pub(crate) fn glutReshapeFunc_impl(callback: GlutInt2Fn) {
    window_callback!("glutReshapeFunc", reshape, callback)
}

pub(crate) fn glutKeyboardFunc_impl(callback: GlutKeyFn) {
    window_callback!("glutKeyboardFunc", keyboard, callback)
}

pub(crate) fn glutKeyboardUpFunc_impl(callback: GlutKeyFn) {
    window_callback!("glutKeyboardUpFunc", keyboard_up, callback)
}

pub(crate) fn glutSpecialFunc_impl(callback: GlutInt3Fn) {
    window_callback!("glutSpecialFunc", special, callback)
}

pub(crate) fn glutSpecialUpFunc_impl(callback: GlutInt3Fn) {
    window_callback!("glutSpecialUpFunc", special_up, callback)
}

pub(crate) fn glutMouseFunc_impl(callback: GlutInt4Fn) {
    window_callback!("glutMouseFunc", mouse, callback)
}

pub(crate) fn glutMotionFunc_impl(callback: GlutInt2Fn) {
    window_callback!("glutMotionFunc", motion, callback)
}

pub(crate) fn glutPassiveMotionFunc_impl(callback: GlutInt2Fn) {
    window_callback!("glutPassiveMotionFunc", passive, callback)
}

pub(crate) fn glutVisibilityFunc_impl(callback: GlutIntFn) {
    window_callback!("glutVisibilityFunc", visibility, callback)
}

pub(crate) fn glutWindowStatusFunc_impl(callback: GlutIntFn) {
    window_callback!("glutWindowStatusFunc", window_status, callback)
}

pub(crate) fn glutEntryFunc_impl(callback: GlutIntFn) {
    window_callback!("glutEntryFunc", entry, callback)
}

pub(crate) fn glutTimerFunc_impl(time: c_uint, callback: GlutIntFn, value: c_int) {
    need_init("glutTimerFunc");
    match callback {
        Some(f) => with(|g| g.add_timer(time, f, value)),
        None => fg_warning("Fatal error: NULL callback passed to glutTimerFunc"),
    }
}

pub(crate) fn glutIdleFunc_impl(callback: GlutVoidFn) {
    need_init("glutIdleFunc");
    with(|g| g.idle = callback);
}

pub(crate) fn glutMenuStatusFunc_impl(callback: GlutInt3Fn) {
    need_init("glutMenuStatusFunc");
    with(|g| g.menu_status = callback);
}

pub(crate) fn glutMenuStateFunc_impl(callback: GlutIntFn) {
    need_init("glutMenuStateFunc");
    with(|g| g.menu_state = callback);
}

pub(crate) fn glutOverlayDisplayFunc_impl(callback: GlutVoidFn) {
    window_callback!("glutOverlayDisplayFunc", overlay_display, callback)
}

pub(crate) fn glutCloseFunc_impl(callback: GlutVoidFn) {
    window_callback!("glutCloseFunc", close, callback)
}

pub(crate) fn glutWMCloseFunc_impl(callback: GlutVoidFn) {
    window_callback!("glutWMCloseFunc", close, callback)
}

pub(crate) fn glutMenuDestroyFunc_impl(callback: GlutVoidFn) {
    need_init("glutMenuDestroyFunc");
    if let Some(m) = with(|g| g.current_menu) {
        MENU_DESTROY.with(|d| match callback {
            Some(f) => d.borrow_mut().insert(m, f),
            None => d.borrow_mut().remove(&m),
        });
    }
}

pub(crate) fn glutMouseWheelFunc_impl(callback: GlutInt4Fn) {
    window_callback!("glutMouseWheelFunc", mouse_wheel, callback)
}

pub(crate) fn glutPositionFunc_impl(callback: GlutInt2Fn) {
    window_callback!("glutPositionFunc", position, callback)
}

pub(crate) fn glutSpaceballMotionFunc_impl(callback: GlutInt3Fn) {
    let _ = (current_for("glutSpaceballMotionFunc"), callback);
}
pub(crate) fn glutSpaceballRotateFunc_impl(callback: GlutInt3Fn) {
    let _ = (current_for("glutSpaceballRotateFunc"), callback);
}
pub(crate) fn glutSpaceballButtonFunc_impl(callback: GlutInt2Fn) {
    let _ = (current_for("glutSpaceballButtonFunc"), callback);
}
pub(crate) fn glutButtonBoxFunc_impl(callback: GlutInt2Fn) {
    let _ = (current_for("glutButtonBoxFunc"), callback);
}
pub(crate) fn glutDialsFunc_impl(callback: GlutInt2Fn) {
    let _ = (current_for("glutDialsFunc"), callback);
}
pub(crate) fn glutTabletMotionFunc_impl(callback: GlutInt2Fn) {
    let _ = (current_for("glutTabletMotionFunc"), callback);
}
pub(crate) fn glutTabletButtonFunc_impl(callback: GlutInt4Fn) {
    let _ = (current_for("glutTabletButtonFunc"), callback);
}
pub(crate) fn glutJoystickFunc_impl(callback: GlutJoystickFn, pollInterval: c_int) {
    let _ = (current_for("glutJoystickFunc"), callback, pollInterval);
}
pub(crate) fn glutForceJoystickFunc_impl() {}

// ----- state ----------------------------------------------------------------------------------------------

pub(crate) fn glutGet_impl(query: GLenum) -> c_int {
    let q = query as i32;
    if q == GLUT_INIT_STATE {
        return with(|g| g.initialised as c_int);
    }
    if q == GLUT_ELAPSED_TIME {
        return with(|g| g.get(q, None)).unwrap_or(0);
    }
    need_init("glutGet");
    let has_window = with(|g| g.current.is_some());
    let bits = has_window.then(context_bits);
    match with(|g| g.get(q, bits)) {
        Some(v) => v,
        None => {
            fg_warning(&format!("glutGet(): missing enum handle {q}"));
            -1
        }
    }
}

pub(crate) fn glutDeviceGet_impl(query: GLenum) -> c_int {
    need_init("glutDeviceGet");
    with(|g| g.device_get(query as i32))
}

pub(crate) fn glutGetModifiers_impl() -> c_int {
    match with(|g| g.modifiers) {
        Some(m) => m,
        None => {
            fg_warning("glutGetModifiers() called outside an input callback");
            0
        }
    }
}

pub(crate) fn glutLayerGet_impl(query: GLenum) -> c_int {
    need_init("glutLayerGet");
    with(|g| g.layer_get(query as i32))
}

pub(crate) unsafe fn glutExtensionSupported_impl(extension: *const c_char) -> c_int {
    need_init("glutExtensionSupported");
    // SAFETY: a NUL-terminated string.
    let name = unsafe { cstr(extension) };
    if name.is_empty() || name.contains(' ') || with(|g| g.current.is_none()) {
        return 0;
    }
    let ext = super::gl::glGetString(crate::enums::GL_EXTENSIONS);
    if ext.is_null() {
        return 0;
    }
    // SAFETY: glGetString returns a static NUL-terminated string.
    let list = unsafe { cstr(ext as *const c_char) };
    list.split(' ').any(|e| e == name) as c_int
}

pub(crate) unsafe fn glutGetProcAddress_impl(procName: *const c_char) -> GLUTproc {
    // SAFETY: a NUL-terminated string.
    let name = unsafe { cstr(procName) };
    if let Some(p) = super::glut_entry::lookup(&name) {
        // SAFETY: `p` is an `extern "C" fn`'s address; the caller casts it back to its type.
        return Some(unsafe { std::mem::transmute::<*const (), unsafe extern "C" fn()>(p) });
    }
    super::procs::lookup(&name)
}

pub(crate) fn glutReportErrors_impl() {
    loop {
        let e = super::gl::glGetError();
        if e == 0 {
            break;
        }
        let s = crate::glu::error_string(e).map_or("unknown error".into(), |s| s.to_string_lossy());
        fg_warning(&format!("GL error: {s}"));
    }
}

pub(crate) fn glutSetOption_impl(option_flag: GLenum, value: c_int) {
    need_init("glutSetOption");
    with(|g| g.options.insert(option_flag as i32, value));
}

pub(crate) unsafe fn glutGetModeValues_impl(mode: GLenum, size: *mut c_int) -> *mut c_int {
    let _ = mode;
    if !size.is_null() {
        // SAFETY: one int.
        unsafe { *size = 0 };
    }
    std::ptr::null_mut()
}

pub(crate) fn glutIgnoreKeyRepeat_impl(ignore: c_int) {
    need_init("glutIgnoreKeyRepeat");
    with(|g| g.ignore_key_repeat = ignore != 0);
}

pub(crate) fn glutSetKeyRepeat_impl(repeatMode: c_int) {
    need_init("glutSetKeyRepeat");
    with(|g| g.key_repeat = repeatMode);
}

// ----- game mode ------------------------------------------------------------------------------------------

pub(crate) unsafe fn glutGameModeString_impl(string: *const c_char) {
    // SAFETY: a NUL-terminated string.
    let s = unsafe { cstr(string) };
    let size = s.split([':', '@']).next().unwrap_or("");
    if let Some((w, h)) = size.split_once('x')
        && let (Ok(w), Ok(h)) = (w.parse::<i32>(), h.parse::<i32>())
        && w > 0
        && h > 0
    {
        with(|g| g.game_mode = (w, h));
    }
}

pub(crate) fn glutEnterGameMode_impl() -> c_int {
    need_init("glutEnterGameMode");
    if let Some(old) = with(|g| g.game_window) {
        glutDestroyWindow_impl(old);
    }
    let (w, h) = with(|g| g.game_mode);
    let id = new_window("FREEGLUT", None, Some([0, 0, w, h]));
    with(|g| g.game_window = Some(id));
    id
}

pub(crate) fn glutLeaveGameMode_impl() {
    need_init("glutLeaveGameMode");
    if let Some(id) = with(|g| g.game_window.take()) {
        glutDestroyWindow_impl(id);
    }
}

pub(crate) fn glutGameModeGet_impl(query: GLenum) -> c_int {
    need_init("glutGameModeGet");
    with(|g| match query as i32 {
        GLUT_GAME_MODE_ACTIVE => g.game_window.is_some() as c_int,
        GLUT_GAME_MODE_POSSIBLE => 1,
        GLUT_GAME_MODE_WIDTH => g.game_mode.0,
        GLUT_GAME_MODE_HEIGHT => g.game_mode.1,
        GLUT_GAME_MODE_PIXEL_DEPTH => 24,
        GLUT_GAME_MODE_REFRESH_RATE => 60,
        GLUT_GAME_MODE_DISPLAY_CHANGED => g.game_window.is_some() as c_int,
        _ => -1,
    })
}

pub(crate) fn glutVideoResizeGet_impl(query: GLenum) -> c_int {
    let _ = query;
    0
}
pub(crate) fn glutSetupVideoResizing_impl() {}
pub(crate) fn glutStopVideoResizing_impl() {}
pub(crate) fn glutVideoResize_impl(x: c_int, y: c_int, width: c_int, height: c_int) {
    let _ = (x, y, width, height);
}
pub(crate) fn glutVideoPan_impl(x: c_int, y: c_int, width: c_int, height: c_int) {
    let _ = (x, y, width, height);
}

// ----- fonts ----------------------------------------------------------------------------------------------

/// The exported font handles of freeglut's Unix header (`extern void *glutStrokeRoman; #define
/// GLUT_STROKE_ROMAN ((void *)&glutStrokeRoman)`): programs pass their addresses. Distinct values keep the
/// nine objects apart.
#[unsafe(no_mangle)]
pub static glutStrokeRoman: usize = 1;
#[unsafe(no_mangle)]
pub static glutStrokeMonoRoman: usize = 2;
#[unsafe(no_mangle)]
pub static glutBitmap9By15: usize = 3;
#[unsafe(no_mangle)]
pub static glutBitmap8By13: usize = 4;
#[unsafe(no_mangle)]
pub static glutBitmapTimesRoman10: usize = 5;
#[unsafe(no_mangle)]
pub static glutBitmapTimesRoman24: usize = 6;
#[unsafe(no_mangle)]
pub static glutBitmapHelvetica10: usize = 7;
#[unsafe(no_mangle)]
pub static glutBitmapHelvetica12: usize = 8;
#[unsafe(no_mangle)]
pub static glutBitmapHelvetica18: usize = 9;

const FONT_SYMBOLS: [&CStr; 9] = [
    c"glutStrokeRoman",
    c"glutStrokeMonoRoman",
    c"glutBitmap9By15",
    c"glutBitmap8By13",
    c"glutBitmapTimesRoman10",
    c"glutBitmapTimesRoman24",
    c"glutBitmapHelvetica10",
    c"glutBitmapHelvetica12",
    c"glutBitmapHelvetica18",
];

/// The font a handle names: the address of one of the font objects (softgl's own, or the copy a program's
/// copy relocation made, found with dlsym), or freeglut's Windows-header small integers 0..=8.
fn font_of(p: *mut c_void) -> Option<Font> {
    let a = p as usize;
    if a <= 8 {
        return Some(Font::ALL[a]);
    }
    let own = [
        &glutStrokeRoman as *const usize as usize,
        &glutStrokeMonoRoman as *const usize as usize,
        &glutBitmap9By15 as *const usize as usize,
        &glutBitmap8By13 as *const usize as usize,
        &glutBitmapTimesRoman10 as *const usize as usize,
        &glutBitmapTimesRoman24 as *const usize as usize,
        &glutBitmapHelvetica10 as *const usize as usize,
        &glutBitmapHelvetica12 as *const usize as usize,
        &glutBitmapHelvetica18 as *const usize as usize,
    ];
    if let Some(i) = own.iter().position(|&o| o == a) {
        return Some(Font::ALL[i]);
    }
    // The addresses the program sees (its copies, when its references are copy-relocated), looked up once.
    static SEEN: std::sync::OnceLock<[usize; 9]> = std::sync::OnceLock::new();
    let seen = SEEN.get_or_init(|| {
        FONT_SYMBOLS.map(|s| {
            // SAFETY: dlsym with RTLD_DEFAULT and a NUL-terminated name only looks the symbol up.
            unsafe { libc::dlsym(libc::RTLD_DEFAULT, s.as_ptr()) as usize }
        })
    });
    seen.iter().position(|&d| d == a).map(|i| Font::ALL[i])
}

fn bitmap_font(p: *mut c_void, name: &str) -> Option<&'static crate::glut::fonts::BitmapFont> {
    let f = font_of(p).and_then(Font::bitmap);
    if f.is_none() {
        fg_warning(&format!(
            "{name}: bitmap font 0x{:08x} not found. Make sure you're not passing a stroke font.\n",
            p as usize
        ));
    }
    f
}

fn stroke_font(p: *mut c_void, name: &str) -> Option<&'static crate::glut::fonts::StrokeFont> {
    let f = font_of(p).and_then(Font::stroke);
    if f.is_none() {
        fg_warning(&format!(
            "{name}: stroke font 0x{:08x} not found. Make sure you're not passing a bitmap font.\n",
            p as usize
        ));
    }
    f
}

/// freeglut's pixel-store set-up around glBitmap (GL_CLIENT_PIXEL_STORE_BIT pushed, defaults, alignment 1).
fn bitmap_store(f: impl FnOnce()) {
    use crate::enums::*;
    super::gl::glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    super::gl::glPixelStorei(GL_UNPACK_SWAP_BYTES, 0);
    super::gl::glPixelStorei(GL_UNPACK_LSB_FIRST, 0);
    super::gl::glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    super::gl::glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    super::gl::glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    super::gl::glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    f();
    super::gl::glPopClientAttrib();
}

fn draw_glyph(font: &crate::glut::fonts::BitmapFont, c: u8) {
    let (w, rows) = font.glyphs[c as usize];
    // SAFETY: `rows` holds (w + 7) / 8 bytes for each of the font's `height` rows.
    unsafe { super::gl::glBitmap(w as i32, font.height, font.xorig, font.yorig, w as f32, 0.0, rows.as_ptr()) };
}

pub(crate) fn glutBitmapCharacter_impl(font: *mut c_void, character: c_int) {
    need_init("glutBitmapCharacter");
    let Some(f) = bitmap_font(font, "glutBitmapCharacter") else { return };
    if !(1..256).contains(&character) {
        return;
    }
    bitmap_store(|| draw_glyph(f, character as u8));
}

pub(crate) unsafe fn glutBitmapString_impl(font: *mut c_void, string: *const c_uchar) {
    need_init("glutBitmapString");
    let Some(f) = bitmap_font(font, "glutBitmapString") else { return };
    // SAFETY: a NUL-terminated string.
    let s = unsafe { bytes(string) };
    if s.is_empty() {
        return;
    }
    bitmap_store(|| {
        let mut x = 0f32;
        for &c in s {
            if c == b'\n' {
                // SAFETY: a 0x0 bitmap reads no data.
                unsafe { super::gl::glBitmap(0, 0, 0.0, 0.0, -x, -(f.height as f32), std::ptr::null()) };
                x = 0.0;
            } else {
                draw_glyph(f, c);
                x += f.glyphs[c as usize].0 as f32;
            }
        }
    });
}

pub(crate) fn glutBitmapWidth_impl(font: *mut c_void, character: c_int) -> c_int {
    need_init("glutBitmapWidth");
    if !(1..256).contains(&character) {
        return 0;
    }
    bitmap_font(font, "glutBitmapWidth").map_or(0, |f| f.width(character))
}

pub(crate) unsafe fn glutBitmapLength_impl(font: *mut c_void, string: *const c_uchar) -> c_int {
    need_init("glutBitmapLength");
    let Some(f) = bitmap_font(font, "glutBitmapLength") else { return 0 };
    // SAFETY: a NUL-terminated string.
    f.length(unsafe { bytes(string) })
}

pub(crate) fn glutBitmapHeight_impl(font: *mut c_void) -> c_int {
    need_init("glutBitmapHeight");
    bitmap_font(font, "glutBitmapHeight").map_or(0, |f| f.height)
}

/// A stroke glyph: each strip a GL_LINE_STRIP (followed by its points as GL_POINTS when `dots`, freeglut's
/// GLUT_STROKE_FONT_DRAW_JOIN_DOTS for glutStrokeCharacter), then the advance.
fn draw_stroke(g: &crate::glut::fonts::StrokeGlyph, dots: bool) {
    for strip in g.strips {
        for mode in [crate::enums::GL_LINE_STRIP, crate::enums::GL_POINTS].into_iter().take(1 + dots as usize) {
            super::gl::glBegin(mode);
            for &(x, y) in *strip {
                super::gl::glVertex2f(x, y);
            }
            super::gl::glEnd();
        }
    }
    super::gl::glTranslatef(g.advance, 0.0, 0.0);
}

pub(crate) fn glutStrokeCharacter_impl(font: *mut c_void, character: c_int) {
    need_init("glutStrokeCharacter");
    let Some(f) = stroke_font(font, "glutStrokeCharacter") else { return };
    let dots = with(|g| g.options.get(&GLUT_STROKE_FONT_DRAW_JOIN_DOTS).is_some_and(|&v| v != 0));
    if let Some(g) = f.glyph(character) {
        draw_stroke(g, dots);
    }
}

pub(crate) unsafe fn glutStrokeString_impl(font: *mut c_void, string: *const c_uchar) {
    need_init("glutStrokeString");
    let Some(f) = stroke_font(font, "glutStrokeString") else { return };
    // SAFETY: a NUL-terminated string.
    let s = unsafe { bytes(string) };
    let mut length = 0f32;
    for &c in s {
        if (c as usize) >= f.glyphs.len() {
            continue;
        }
        if c == b'\n' {
            super::gl::glTranslatef(-length, -f.height, 0.0);
            length = 0.0;
        } else if let Some(g) = f.glyph(c as i32) {
            draw_stroke(g, false);
            length += g.advance;
        }
    }
}

pub(crate) fn glutStrokeWidthf_impl(font: *mut c_void, character: c_int) -> GLfloat {
    need_init("glutStrokeWidth");
    stroke_font(font, "glutStrokeWidth").map_or(0.0, |f| f.width(character))
}

pub(crate) fn glutStrokeWidth_impl(font: *mut c_void, character: c_int) -> c_int {
    (glutStrokeWidthf_impl(font, character) + 0.5) as c_int
}

pub(crate) unsafe fn glutStrokeLengthf_impl(font: *mut c_void, string: *const c_uchar) -> GLfloat {
    need_init("glutStrokeLength");
    let Some(f) = stroke_font(font, "glutStrokeLength") else { return 0.0 };
    // SAFETY: a NUL-terminated string.
    f.length(unsafe { bytes(string) })
}

pub(crate) unsafe fn glutStrokeLength_impl(font: *mut c_void, string: *const c_uchar) -> c_int {
    // SAFETY: as glutStrokeLengthf.
    (unsafe { glutStrokeLengthf_impl(font, string) } + 0.5) as c_int
}

pub(crate) fn glutStrokeHeight_impl(font: *mut c_void) -> GLfloat {
    need_init("glutStrokeHeight");
    stroke_font(font, "glutStrokeHeight").map_or(0.0, |f| f.height)
}

// ----- shapes ---------------------------------------------------------------------------------------------

/// A shape, drawn as freeglut draws it: through client arrays, with any other array the program left enabled
/// (a colour array, say) read from the program's memory as freeglut's draws read it.
pub(crate) fn shape_impl(shape: Shape, solid: bool) {
    super::with_current(|os| crate::glut::shapes::draw_with(&mut os.ctx, &shape, solid, &super::ProgramMemory));
}

pub(crate) unsafe fn sponge_impl(num_levels: c_int, offset: *const GLdouble, scale: GLdouble, solid: bool) {
    // SAFETY: offset holds 3 doubles (freeglut reads them unchecked; NULL is taken as the origin).
    let offset = unsafe { super::read_array::<f64, 3>(offset) }.unwrap_or([0.0; 3]);
    shape_impl(Shape::SierpinskiSponge { levels: num_levels, offset, scale }, solid);
}
