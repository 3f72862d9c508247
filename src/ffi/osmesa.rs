//! The OSMesa API (Mesa's `<GL/osmesa.h>`, same names, signatures and values): off-screen contexts that render
//! into a buffer the caller owns.
//!
//! softgl renders into its own buffers and copies the image into the caller's buffer on glFlush and glFinish, as
//! Mesa 22's OSMesa does (and when the context is unbound from that buffer).

// The constants exist for the generated header; Rust code uses only some of them.
#![allow(non_snake_case, non_camel_case_types, dead_code)]

pub use super::osmesa_entry::*;
use super::types::*;
use super::{OsContext, UserBuffer, current_ptr, registry, set_current_ptr, with_current};
use crate::context::{Context, ContextConfig, Precision};
use crate::enums::*;
use crate::framebuffer::ColorLayout;
use crate::state::MAX_FRAMEBUFFER_DIM;
use libc::{c_char, c_int, c_void};
use std::ffi::CStr;

pub const OSMESA_MAJOR_VERSION: u32 = 11;
pub const OSMESA_MINOR_VERSION: u32 = 2;
pub const OSMESA_PATCH_VERSION: u32 = 0;
pub const OSMESA_COLOR_INDEX: u32 = GL_COLOR_INDEX;
pub const OSMESA_RGBA: u32 = GL_RGBA;
pub const OSMESA_BGRA: u32 = 0x1;
pub const OSMESA_ARGB: u32 = 0x2;
pub const OSMESA_RGB: u32 = GL_RGB;
pub const OSMESA_BGR: u32 = 0x4;
pub const OSMESA_RGB_565: u32 = 0x5;
pub const OSMESA_ROW_LENGTH: u32 = 0x10;
pub const OSMESA_Y_UP: u32 = 0x11;
pub const OSMESA_WIDTH: u32 = 0x20;
pub const OSMESA_HEIGHT: u32 = 0x21;
pub const OSMESA_FORMAT: u32 = 0x22;
pub const OSMESA_TYPE: u32 = 0x23;
pub const OSMESA_MAX_WIDTH: u32 = 0x24;
pub const OSMESA_MAX_HEIGHT: u32 = 0x25;
pub const OSMESA_DEPTH_BITS: u32 = 0x30;
pub const OSMESA_STENCIL_BITS: u32 = 0x31;
pub const OSMESA_ACCUM_BITS: u32 = 0x32;
pub const OSMESA_PROFILE: u32 = 0x33;
pub const OSMESA_CORE_PROFILE: u32 = 0x34;
pub const OSMESA_COMPAT_PROFILE: u32 = 0x35;
pub const OSMESA_CONTEXT_MAJOR_VERSION: u32 = 0x36;
pub const OSMESA_CONTEXT_MINOR_VERSION: u32 = 0x37;
/// softgl's attribute for OSMesaCreateContextAttribs: the precision of the vertex path, 32 (f32 as Mesa, the
/// default) or 64 (f64, see `Precision::Double`). Mesa's OSMesa rejects it (returns NULL), so a program can ask
/// for it and fall back.
pub const OSMESA_VERTEX_PRECISION_SOFTGL: u32 = 0x7F01;

/// The opaque context type of `<GL/osmesa.h>` (never constructed: handles point at an `OsContext`).
pub struct osmesa_context {
    _private: [u8; 0],
}

/// A handle to an OSMesa context.
pub type OSMesaContext = *mut osmesa_context;

/// A function pointer returned by OSMesaGetProcAddress.
pub type OSMESAproc = Option<unsafe extern "C" fn()>;

fn layout_of(format: u32) -> Option<ColorLayout> {
    Some(match format {
        OSMESA_RGBA => ColorLayout::Rgba,
        OSMESA_BGRA => ColorLayout::Bgra,
        OSMESA_ARGB => ColorLayout::Argb,
        OSMESA_RGB => ColorLayout::Rgb,
        OSMESA_BGR => ColorLayout::Bgr,
        OSMESA_RGB_565 => ColorLayout::Rgb565,
        _ => return None,
    })
}

/// Creates a context; NULL for an unknown format or out-of-range bit counts.
/// The precision of the vertex path for a new context: `requested` (the attribute) if given, else the environment
/// variable SOFTGL_PRECISION (`64`/`f64`/`double` or `32`/`f32`/`single`), else f32.
pub(crate) fn precision_for(requested: Option<Precision>) -> Precision {
    requested.unwrap_or_else(|| match std::env::var("SOFTGL_PRECISION").as_deref() {
        Ok("64" | "f64" | "double") => Precision::Double,
        _ => Precision::Single,
    })
}

/// The texture objects of a share context (OSMesaCreateContextExt's `sharelist`): None for null or a pointer
/// that is no live context.
fn shared_textures(sharelist: OSMesaContext) -> Option<crate::state::texture::SharedTextures> {
    if sharelist.is_null() || !registry(|r| r.contains_key(&(sharelist as usize))) {
        return None;
    }
    // SAFETY: a registered context lives until OSMesaDestroyContext removes it from the registry; its `textures`
    // Arc is set when it is created and never reassigned, so this read races with nothing another thread does.
    Some(unsafe { (*(sharelist as *mut OsContext)).ctx.textures.clone() })
}

fn create(
    format: u32,
    depth: i32,
    stencil: i32,
    accum: i32,
    precision: Option<Precision>,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    let share = shared_textures(sharelist);
    let r = std::panic::catch_unwind(move || {
        layout_of(format)?;
        // Mesa's OSMesa refuses only negative sizes.
        if depth < 0 || stencil < 0 || accum < 0 {
            return None;
        }
        // Depth as Mesa's OSMesa chooses it: at least 24 bits → 24, 16 to 23 → 16, fewer → none; with a stencil
        // buffer any depth buffer is Z24_S8, so 24 bits. Any stencil request gives 8 bits, any accumulation
        // request 16 bits per channel.
        let mut depth_bits = match depth {
            24.. => 24,
            16..=23 if stencil > 0 => 24,
            16..=23 => 16,
            _ => 0,
        };
        // SOFTGL_DEPTH_BITS=16|24|32 changes the depth buffer of every context that has one, for programs that
        // cannot ask for 32 bits (OSMesa gives 24 to any request above 24).
        if depth_bits > 0
            && let Some(bits) = std::env::var("SOFTGL_DEPTH_BITS").ok().and_then(|v| v.parse::<u32>().ok())
            && matches!(bits, 16 | 24 | 32)
        {
            depth_bits = bits;
        }
        let mut ctx = Context::new(ContextConfig {
            depth_bits,
            stencil_bits: if stencil > 0 { 8 } else { 0 },
            accum_bits: if accum > 0 { 16 } else { 0 },
            precision: precision_for(precision),
        });
        if let Some(t) = share {
            // Contexts created with a share context share its texture objects.
            ctx.textures = t;
        }
        let os = Box::new(OsContext {
            ctx,
            format,
            layout: None,
            buffer: None,
            row_length: 0,
            y_up: true,
            depth_snapshot: Vec::new(),
            pp_enabled: [0; 6],
            pp_active: None,
            color_clamp: true,
        });
        let p = Box::into_raw(os);
        registry(|r| r.insert(p as usize, None));
        Some(p as OSMesaContext)
    });
    r.ok().flatten().unwrap_or(std::ptr::null_mut())
}

/// The body of `OSMesaCreateContext`, whose entry point `src/api.table` declares (with its documentation).
pub(crate) fn OSMesaCreateContext_impl(format: GLenum, sharelist: OSMesaContext) -> OSMesaContext {
    create(format, 24, 8, 0, None, sharelist)
}

/// The body of `OSMesaCreateContextExt`, whose entry point `src/api.table` declares (with its documentation).
pub(crate) fn OSMesaCreateContextExt_impl(
    format: GLenum,
    depthBits: GLint,
    stencilBits: GLint,
    accumBits: GLint,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    create(format, depthBits, stencilBits, accumBits, None, sharelist)
}

/// The body of `OSMesaCreateContextAttribs`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `OSMesaCreateContextAttribs`.
pub(crate) unsafe fn OSMesaCreateContextAttribs_impl(
    attribList: *const c_int,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    if attribList.is_null() {
        return std::ptr::null_mut();
    }
    // Mesa's defaults: no depth, stencil or accumulation buffer unless asked for.
    let (mut format, mut depth, mut stencil, mut accum, mut precision) = (OSMESA_RGBA, 0, 0, 0, None);
    let mut i = 0;
    loop {
        // SAFETY: the list is zero-terminated pairs by contract; we stop at the terminator.
        let key = unsafe { *attribList.add(i) } as u32;
        if key == 0 {
            break;
        }
        // SAFETY: as above, a value follows every key.
        let val = unsafe { *attribList.add(i + 1) };
        match key {
            OSMESA_FORMAT => format = val as u32,
            OSMESA_DEPTH_BITS => depth = val,
            OSMESA_STENCIL_BITS => stencil = val,
            OSMESA_ACCUM_BITS => accum = val,
            OSMESA_PROFILE if val as u32 == OSMESA_COMPAT_PROFILE => {}
            OSMESA_CONTEXT_MAJOR_VERSION | OSMESA_CONTEXT_MINOR_VERSION => {}
            OSMESA_VERTEX_PRECISION_SOFTGL if val == 32 => precision = Some(Precision::Single),
            OSMESA_VERTEX_PRECISION_SOFTGL if val == 64 => precision = Some(Precision::Double),
            _ => return std::ptr::null_mut(),
        }
        i += 2;
        if i > 1024 {
            return std::ptr::null_mut();
        }
    }
    create(format, depth, stencil, accum, precision, sharelist)
}

/// The body of `OSMesaDestroyContext`, whose entry point `src/api.table` declares (with its documentation).
pub(crate) fn OSMesaDestroyContext_impl(ctx: OSMesaContext) {
    let p = ctx as *mut OsContext;
    let me = std::thread::current().id();
    let ok = registry(|r| match r.get(&(p as usize)) {
        Some(None) => r.remove(&(p as usize)).is_some(),
        Some(Some(t)) if *t == me => r.remove(&(p as usize)).is_some(),
        _ => false,
    });
    if !ok {
        return;
    }
    if current_ptr() == p {
        set_current_ptr(std::ptr::null_mut());
    }
    // SAFETY: the pointer came from Box::into_raw in `create` and was just removed from the registry, so this is
    // the only place that frees it and no thread has it current.
    drop(unsafe { Box::from_raw(p) });
}

/// The body of `OSMesaMakeCurrent`, whose entry point `src/api.table` declares (with its documentation).
pub(crate) fn OSMesaMakeCurrent_impl(
    ctx: OSMesaContext,
    buffer: *mut c_void,
    r#type: GLenum,
    width: GLsizei,
    height: GLsizei,
) -> GLboolean {
    let p = ctx as *mut OsContext;
    let me = std::thread::current().id();
    if p.is_null() && buffer.is_null() {
        release_current(me);
        return GL_TRUE as GLboolean;
    }
    if p.is_null()
        || buffer.is_null()
        || width < 1
        || height < 1
        || width > MAX_FRAMEBUFFER_DIM
        || height > MAX_FRAMEBUFFER_DIM
    {
        return GL_FALSE as GLboolean;
    }
    // Claim the context for this thread.
    let claimed = registry(|r| match r.get_mut(&(p as usize)) {
        Some(owner) if owner.is_none() || *owner == Some(me) => {
            *owner = Some(me);
            true
        }
        _ => false,
    });
    if !claimed {
        return GL_FALSE as GLboolean;
    }
    // SAFETY: registered and now owned by this thread.
    let os = unsafe { &mut *p };
    let layout = layout_of(os.format);
    let type_ok = match os.format {
        OSMESA_RGB_565 => r#type == GL_UNSIGNED_SHORT_5_6_5,
        OSMESA_BGR => false,
        _ => r#type == GL_UNSIGNED_BYTE,
    };
    if !type_ok || layout.is_none() {
        if current_ptr() != p {
            registry(|r| r.insert(p as usize, None));
        }
        return GL_FALSE as GLboolean;
    }
    let old = current_ptr();
    if old != p {
        release_current(me);
    } else {
        os.flush_to_user();
    }
    let resized =
        std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| os.ctx.resize(width as usize, height as usize)));
    if resized.is_ok_and(|r| r.is_ok()) {
        os.layout = layout;
        os.buffer = Some(UserBuffer { ptr: buffer as *mut u8, width: width as usize, height: height as usize });
    } else {
        os.buffer = None;
        if current_ptr() == p {
            set_current_ptr(std::ptr::null_mut());
        }
        registry(|r| r.insert(p as usize, None));
        return GL_FALSE as GLboolean;
    }
    // Mesa builds the post-processing chain at the first OSMesaMakeCurrent after a filter is enabled, once.
    if os.pp_active.is_none() && os.pp_enabled.iter().any(|&e| e != 0) {
        os.pp_active = Some(os.pp_enabled.map(|e| e != 0));
    }
    set_current_ptr(p);
    GL_TRUE as GLboolean
}

/// OSMesaPostprocess's filters, in Mesa's order (postprocess/filters.h): the three channel filters, which softgl
/// runs, then the cel shading and the two MLAA filters, which it accepts and does not run (CONFORMANCE.md).
pub const PP_FILTERS: [&str; 6] =
    ["pp_noblue", "pp_nogreen", "pp_nored", "pp_celshade", "pp_jimenezmlaa", "pp_jimenezmlaa_color"];

/// OSMesaPostprocess: records `enable_value` for the filter named `filter` (an unknown name, a null name or a
/// null or dead context: nothing). It takes effect at the context's first OSMesaMakeCurrent, as in Mesa.
///
/// # Safety
/// `filter` must be null or a NUL-terminated string.
pub(crate) unsafe fn OSMesaPostprocess_impl(osmesa: OSMesaContext, filter: *const c_char, enable_value: u32) {
    if osmesa.is_null() || filter.is_null() || !registry(|r| r.contains_key(&(osmesa as usize))) {
        return;
    }
    // SAFETY: as the caller guarantees.
    let name = unsafe { std::ffi::CStr::from_ptr(filter) };
    let Some(i) = PP_FILTERS.iter().position(|f| f.as_bytes() == name.to_bytes()) else { return };
    // SAFETY: a registered context lives until OSMesaDestroyContext; its owner thread (or none) uses it, and the
    // program calls this before making it current, as Mesa requires.
    unsafe { (*(osmesa as *mut OsContext)).pp_enabled[i] = enable_value };
}

/// OSMesaColorClamp: whether fragment colours are clamped (Mesa: GL_CLAMP_FRAGMENT_COLOR TRUE or
/// FIXED_ONLY); the 8-bit colour buffer clamps them either way, so only the setting is kept.
pub(crate) fn OSMesaColorClamp_impl(enable: GLboolean) {
    with_current(|os| os.color_clamp = enable != 0);
}

/// Flushes and releases this thread's current context, if any.
fn release_current(me: std::thread::ThreadId) {
    let old = current_ptr();
    if old.is_null() {
        return;
    }
    with_current(|os| os.flush_to_user());
    registry(|r| {
        if let Some(owner) = r.get_mut(&(old as usize))
            && *owner == Some(me)
        {
            *owner = None;
        }
    });
    set_current_ptr(std::ptr::null_mut());
}

/// The body of `OSMesaGetCurrentContext`, whose entry point `src/api.table` declares (with its documentation).
pub(crate) fn OSMesaGetCurrentContext_impl() -> OSMesaContext {
    current_ptr() as OSMesaContext
}

/// The body of `OSMesaPixelStore`, whose entry point `src/api.table` declares (with its documentation).
pub(crate) fn OSMesaPixelStore_impl(pname: GLint, value: GLint) {
    with_current(|os| match pname as u32 {
        OSMESA_ROW_LENGTH if value >= 0 => os.row_length = value as usize,
        OSMESA_Y_UP => os.y_up = value != 0,
        _ => {}
    })
}

/// The body of `OSMesaGetIntegerv`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `OSMesaGetIntegerv`.
pub(crate) unsafe fn OSMesaGetIntegerv_impl(pname: GLint, value: *mut GLint) {
    if value.is_null() {
        return;
    }
    let v: Option<i32> = with_current(|os| {
        let (w, h) = os.buffer.as_ref().map_or((0, 0), |b| (b.width as i32, b.height as i32));
        Some(match pname as u32 {
            OSMESA_WIDTH => w,
            OSMESA_HEIGHT => h,
            OSMESA_FORMAT => os.format as i32,
            OSMESA_TYPE if os.format == OSMESA_RGB_565 => GL_UNSIGNED_SHORT_5_6_5 as i32,
            OSMESA_TYPE => GL_UNSIGNED_BYTE as i32,
            OSMESA_ROW_LENGTH => os.row_length as i32,
            OSMESA_Y_UP => os.y_up as i32,
            OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => MAX_FRAMEBUFFER_DIM,
            _ => return None,
        })
    });
    if let Some(v) = v {
        // SAFETY: checked non-null; the caller provides a GLint.
        unsafe { *value = v };
    }
}

/// Writes four results through the caller's pointers, each checked for null.
///
/// # Safety
/// Each pointer must be null or writable.
unsafe fn write_four(
    a: *mut GLint,
    b: *mut GLint,
    c: *mut GLint,
    d: *mut *mut c_void,
    v: (i32, i32, i32, *mut c_void),
) {
    // SAFETY: each pointer is checked for null; the caller provides writable storage.
    unsafe {
        for (p, x) in [(a, v.0), (b, v.1), (c, v.2)] {
            if !p.is_null() {
                *p = x;
            }
        }
        if !d.is_null() {
            *d = v.3;
        }
    }
}

/// The body of `OSMesaGetDepthBuffer`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `OSMesaGetDepthBuffer`.
pub(crate) unsafe fn OSMesaGetDepthBuffer_impl(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    bytesPerValue: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    let (mut w, mut h, mut bpv, mut ptr) = (0, 0, 0, std::ptr::null_mut());
    let p = c as *mut OsContext;
    let me = std::thread::current().id();
    let usable = registry(|r| matches!(r.get(&(p as usize)), Some(None)) || r.get(&(p as usize)) == Some(&Some(me)));
    if usable {
        // SAFETY: registered and not current in another thread.
        let os = unsafe { &mut *p };
        let fb = os.ctx.framebuffer();
        if fb.depth_bits() > 0 && fb.width() > 0 {
            let bytes = if fb.depth_bits() == 16 { 2 } else { 4 };
            let snap: Vec<u8> = if bytes == 2 {
                fb.depth.iter().flat_map(|&d| (d as u16).to_ne_bytes()).collect()
            } else if fb.depth_bits() == 24 && !fb.stencil.is_empty() {
                // Mesa's Z24_S8 word: the stencil index in the top byte.
                fb.depth.iter().zip(&fb.stencil).flat_map(|(&d, &s)| ((s as u32) << 24 | d).to_ne_bytes()).collect()
            } else {
                fb.depth.iter().flat_map(|&d| d.to_ne_bytes()).collect()
            };
            os.depth_snapshot = snap;
            w = fb.width() as i32;
            h = fb.height() as i32;
            bpv = bytes;
            ptr = os.depth_snapshot.as_mut_ptr() as *mut c_void;
        }
    }
    // SAFETY: the four pointers are null or writable, by this function's contract.
    unsafe { write_four(width, height, bytesPerValue, buffer, (w, h, bpv, ptr)) };
    if ptr.is_null() { GL_FALSE as GLboolean } else { GL_TRUE as GLboolean }
}

/// The body of `OSMesaGetColorBuffer`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `OSMesaGetColorBuffer`.
pub(crate) unsafe fn OSMesaGetColorBuffer_impl(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    format: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    let (mut w, mut h, mut f, mut ptr) = (0, 0, 0, std::ptr::null_mut());
    let p = c as *mut OsContext;
    let me = std::thread::current().id();
    let usable = registry(|r| matches!(r.get(&(p as usize)), Some(None)) || r.get(&(p as usize)) == Some(&Some(me)));
    if usable {
        // SAFETY: registered and not current in another thread.
        let os = unsafe { &*p };
        if let Some(b) = &os.buffer {
            w = b.width as i32;
            h = b.height as i32;
            f = os.format as i32;
            ptr = b.ptr as *mut c_void;
        }
    }
    // SAFETY: the four pointers are null or writable, by this function's contract.
    unsafe { write_four(width, height, format, buffer, (w, h, f, ptr)) };
    if ptr.is_null() { GL_FALSE as GLboolean } else { GL_TRUE as GLboolean }
}

/// The body of `OSMesaGetProcAddress`, whose entry point `src/api.table` declares (with its documentation).
///
/// # Safety
/// As `OSMesaGetProcAddress`.
pub(crate) unsafe fn OSMesaGetProcAddress_impl(funcName: *const c_char) -> OSMESAproc {
    if funcName.is_null() {
        return None;
    }
    // SAFETY: NUL-terminated by contract.
    let name = unsafe { CStr::from_ptr(funcName) };
    let name = name.to_str().ok()?;
    super::procs::lookup(name)
}
