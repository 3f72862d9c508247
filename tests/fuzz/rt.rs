//! The fuzz driver's runtime (hand-written): the PRNG, the hostile values of each C type, buffers of an exact
//! size with guard bytes behind them, the pool of contexts (live, destroyed, null) and of GLU objects, the
//! callback handed to GLU, the size helpers the table's annotations call, and the bookkeeping of every call (time,
//! panics, failures).

use libc::{c_char, c_int, c_void};
use softgl::enums::*;

use softgl::ffi::osmesa::*;
use softgl::ffi::types::*;
use std::collections::HashMap;
use std::ffi::CString;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// The longest a single call may take before the fuzzer reports it (a hang or work without bound): 1 s in a
/// release build; 8 s in a debug build, which runs the same bounded work (the largest quadric GLU draws under
/// eight lights, the largest glEvalMesh) 20 to 60 times slower.
pub const MAX_CALL: Duration = Duration::from_secs(if cfg!(debug_assertions) { 8 } else { 1 });
/// The largest buffer the driver hands out: a larger annotated size draws the arguments again (or passes NULL).
pub const MAX_BUFFER: i128 = 1 << 18;
/// Guard bytes after every buffer: any change to them is a write past the annotated size.
const GUARD: usize = 64;
const GUARD_BYTE: u8 = 0xA5;

/// Panics seen by the hook (softgl catches them at the C boundary, but each one is a bug).
pub static PANICS: AtomicUsize = AtomicUsize::new(0);
/// The first panic messages.
pub static PANIC_MESSAGES: Mutex<Vec<String>> = Mutex::new(Vec::new());

/// Installs the panic hook that counts panics (once per process).
pub fn install_panic_hook() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            PANICS.fetch_add(1, Ordering::SeqCst);
            let mut m = PANIC_MESSAGES.lock().unwrap_or_else(|p| p.into_inner());
            if m.len() < 20 {
                // Also on stderr: a panic of the driver itself ends the campaign before the report.
                eprintln!("fuzz: panic: {info}");
                m.push(format!("{info}"));
            }
        }));
    });
}

/// A buffer handed to an entry point: `len` elements of `T` (or NULL), followed by guard bytes.
pub struct Buf<T> {
    bytes: Vec<u64>,
    len: usize,
    null: bool,
    _t: std::marker::PhantomData<T>,
}

impl<T> Buf<T> {
    fn null() -> Buf<T> {
        Buf { bytes: Vec::new(), len: 0, null: true, _t: std::marker::PhantomData }
    }

    /// The pointer passed to the entry point.
    pub fn ptr(&mut self) -> *mut T {
        if self.null { std::ptr::null_mut() } else { self.bytes.as_mut_ptr() as *mut T }
    }

    /// NULL or the number of elements, for failure messages.
    pub fn describe(&self) -> String {
        if self.null { "NULL".to_string() } else { format!("[{} x {}]", self.len, std::any::type_name::<T>()) }
    }

    fn data_bytes(&self) -> usize {
        self.len * std::mem::size_of::<T>()
    }

    fn guard_ok(&self) -> bool {
        if self.null {
            return true;
        }
        let all: &[u8] = bytemuck_bytes(&self.bytes);
        all[self.data_bytes()..self.data_bytes() + GUARD].iter().all(|&b| b == GUARD_BYTE)
    }
}

fn bytemuck_bytes(v: &[u64]) -> &[u8] {
    // SAFETY (test code): u64 storage viewed as bytes.
    unsafe { std::slice::from_raw_parts(v.as_ptr() as *const u8, v.len() * 8) }
}

/// A held buffer (bound by OSMesaMakeCurrent): kept until the world is reset, its guard checked then.
trait Held {
    fn guard_ok(&self) -> bool;
    fn describe(&self) -> String;
}

impl<T> Held for Buf<T> {
    fn guard_ok(&self) -> bool {
        Buf::guard_ok(self)
    }
    fn describe(&self) -> String {
        Buf::describe(self)
    }
}

/// The C string argument of OSMesaGetProcAddress: an export's name, garbage, or NULL.
pub struct CStrArg(Option<CString>);

impl CStrArg {
    pub fn ptr(&mut self) -> *const c_char {
        self.0.as_ref().map_or(std::ptr::null(), |s| s.as_ptr())
    }
    pub fn describe(&self) -> String {
        format!("{:?}", self.0)
    }
}

/// A retained address (`[retained]`): NULL or a small offset.
pub struct RetainedArg(usize);

impl RetainedArg {
    pub fn ptr(&mut self) -> *const c_void {
        self.0 as *const c_void
    }
    pub fn describe(&self) -> String {
        format!("{:#x}", self.0)
    }
}

/// A zero-terminated attribute list (or NULL).
pub struct ListArg(Option<Vec<c_int>>);

impl ListArg {
    pub fn ptr(&mut self) -> *const c_int {
        self.0.as_ref().map_or(std::ptr::null(), |v| v.as_ptr())
    }
    pub fn describe(&self) -> String {
        format!("{:?}", self.0)
    }
}

/// A context handle the driver made: its pointer and whether it is still live.
struct Handle {
    ptr: OSMesaContext,
    live: bool,
}

/// The fuzzer: PRNG state, the contexts it made, the buffers bound to them, and what it found.
pub struct Fuzz {
    state: u64,
    handles: Vec<Handle>,
    /// Live objects made by the table's `[object: NEW/DELETE]` constructors: the constructor's name and the object.
    objects: Vec<(&'static str, *mut c_void)>,
    /// Buffers bound by OSMesaMakeCurrent: address, bytes, the buffer.
    held: Vec<(usize, usize, Box<dyn Held>)>,
    /// Calls made, per entry point too.
    pub calls: u64,
    /// Calls made with a current context.
    pub with_context: u64,
    pub per_name: HashMap<&'static str, u64>,
    /// Failures (slow calls, writes past a buffer, bad returned strings), with the call that failed.
    pub failures: Vec<String>,
    /// The slowest call: its time and its description.
    pub slowest: (Duration, String),
}

impl Fuzz {
    pub fn new(seed: u64) -> Fuzz {
        Fuzz {
            state: seed ^ 0x9E37_79B9_7F4A_7C15,
            handles: Vec::new(),
            objects: Vec::new(),
            held: Vec::new(),
            calls: 0,
            with_context: 0,
            per_name: HashMap::new(),
            failures: Vec::new(),
            slowest: (Duration::ZERO, String::new()),
        }
    }

    /// splitmix64.
    pub fn next(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform value in 0..n (n > 0).
    pub fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }

    /// True with probability 1/n.
    pub fn one_in(&mut self, n: u64) -> bool {
        self.below(n) == 0
    }

    pub fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len() as u64) as usize]
    }

    // ----- hostile values ----------------------------------------------------------------------------------

    /// A valid enum (every value of src/enums.rs), a small value (primitives, light indices), or garbage.
    pub fn gl_enum(&mut self) -> GLenum {
        match self.below(10) {
            0..=4 => self.pick(super::driver::ENUMS),
            5..=6 => self.below(16) as u32,
            7 => self.pick(&[0, u32::MAX, 0x7FFF_FFFF, 0x8000_0000, GL_LIGHT0 + 8]),
            8 => self.next() as u16 as u32,
            _ => self.next() as u32,
        }
    }

    /// A mask: a combination of the real bits, or garbage.
    pub fn gl_bitfield(&mut self) -> GLbitfield {
        if self.one_in(2) {
            let bits = [GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_STENCIL_BUFFER_BIT, GL_ACCUM_BUFFER_BIT];
            bits.iter().filter(|_| self.one_in(2)).fold(0, |a, b| a | b)
        } else {
            self.gl_uint()
        }
    }

    /// Any byte (GL_TRUE and GL_FALSE most often).
    pub fn gl_boolean(&mut self) -> GLboolean {
        match self.below(4) {
            0 => 0,
            1 => 1,
            _ => self.next() as u8,
        }
    }

    pub fn gl_byte(&mut self) -> GLbyte {
        let r = self.next() as i8;
        self.pick(&[i8::MIN, i8::MAX, -1, 0, 1, r])
    }

    pub fn gl_ubyte(&mut self) -> GLubyte {
        let r = self.next() as u8;
        self.pick(&[0, 1, 255, 128, r])
    }

    pub fn gl_short(&mut self) -> GLshort {
        let (a, r) = (self.below(65) as i16 - 32, self.next() as i16);
        self.pick(&[i16::MIN, i16::MAX, -1, 0, 1, a, r])
    }

    pub fn gl_ushort(&mut self) -> GLushort {
        let (a, r) = (self.below(64) as u16, self.next() as u16);
        self.pick(&[0, 1, u16::MAX, a, r])
    }

    /// INT_MIN, INT_MAX, -1, 0, small, huge, random.
    pub fn gl_int(&mut self) -> GLint {
        match self.below(12) {
            0 => i32::MIN,
            1 => i32::MAX,
            2 => -1,
            3 => 0,
            4..=7 => self.below(65) as i32,
            8 => -(self.below(65) as i32),
            9 => self.pick(&[1 << 16, 1 << 20, 1 << 24, 1 << 30, -(1 << 30), 16384, 16385, 32767, -32768]),
            10 => self.below(4096) as i32 - 2048,
            _ => self.next() as i32,
        }
    }

    pub fn gl_uint(&mut self) -> GLuint {
        match self.below(8) {
            0 => 0,
            1 => u32::MAX,
            2 => i32::MAX as u32,
            3..=5 => self.below(17) as u32,
            _ => self.next() as u32,
        }
    }

    /// NaN, ±inf, denormals, ±0, huge, small, random bits.
    pub fn gl_float(&mut self) -> GLfloat {
        match self.below(14) {
            0 => f32::NAN,
            1 => f32::INFINITY,
            2 => f32::NEG_INFINITY,
            3 => f32::from_bits(1),
            4 => -f32::MIN_POSITIVE / 2.0,
            5 => 0.0,
            6 => -0.0,
            7 => self.pick(&[f32::MAX, -f32::MAX, 1e30, -1e30, 1e10, 2147483648.0, -2147483904.0]),
            8 => f32::from_bits(self.next() as u32),
            9 => self.below(257) as f32,
            _ => (self.below(1 << 20) as f32 / (1 << 18) as f32) - 2.0,
        }
    }

    pub fn gl_double(&mut self) -> GLdouble {
        match self.below(14) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => f64::NEG_INFINITY,
            3 => f64::from_bits(1),
            4 => -f64::MIN_POSITIVE / 2.0,
            5 => 0.0,
            6 => -0.0,
            7 => self.pick(&[f64::MAX, -f64::MAX, 1e300, -1e300, 1e30, 1e10, 2147483648.0]),
            8 => f64::from_bits(self.next()),
            9 => self.below(257) as f64,
            _ => (self.below(1 << 20) as f64 / (1 << 18) as f64) - 2.0,
        }
    }

    /// A hostile GLsizeiptr / GLintptr: an int's hostile values, or the pointer-wide extremes.
    pub fn gl_intptr(&mut self) -> isize {
        match self.below(8) {
            0 => isize::MAX,
            1 => isize::MIN,
            _ => self.gl_int() as isize,
        }
    }

    pub fn byte(&mut self) -> u8 {
        self.next() as u8
    }

    pub fn null_ptr(&mut self) -> *mut c_void {
        std::ptr::null_mut()
    }

    /// A context handle: mostly a live one, sometimes a destroyed one's pointer, NULL or garbage.
    pub fn context(&mut self) -> OSMesaContext {
        let live: Vec<OSMesaContext> = self.handles.iter().filter(|h| h.live).map(|h| h.ptr).collect();
        let dead: Vec<OSMesaContext> = self.handles.iter().filter(|h| !h.live).map(|h| h.ptr).collect();
        match self.below(10) {
            0 => std::ptr::null_mut(),
            1 => (self.next() as usize & !7) as OSMesaContext,
            2 | 3 if !dead.is_empty() => self.pick(&dead),
            _ if !live.is_empty() => self.pick(&live),
            _ => std::ptr::null_mut(),
        }
    }

    /// An `[object: NEW/..]` argument: NULL, or one of the live objects NEW made (never a freed one: GLU's
    /// objects are plain pointers, which no implementation can check).
    pub fn object(&mut self, kind: &str) -> *mut c_void {
        let live: Vec<*mut c_void> = self.objects.iter().filter(|o| o.0 == kind).map(|o| o.1).collect();
        if live.is_empty() || self.one_in(10) { std::ptr::null_mut() } else { self.pick(&live) }
    }

    /// An object the constructor `kind` returned (NULL is not kept); past 32 live ones of a kind the oldest is
    /// freed.
    pub fn created_object(&mut self, kind: &'static str, p: *mut c_void) {
        if p.is_null() {
            return;
        }
        self.objects.push((kind, p));
        if self.objects.iter().filter(|o| o.0 == kind).count() > 32 {
            let i = self.objects.iter().position(|o| o.0 == kind).expect("one of the kind");
            let (k, old) = self.objects.remove(i);
            super::driver::delete_object(k, old);
        }
    }

    /// The object `p` was passed to its destructor: it is gone.
    pub fn deleted_object(&mut self, kind: &str, p: *mut c_void) {
        self.objects.retain(|o| !(o.0 == kind && o.1 == p));
    }

    /// A `[callback]` argument: NULL or a function that does nothing (called back with whatever arguments the
    /// callback type has: the C calling convention lets a function ignore them).
    pub fn callback(&mut self) -> Option<unsafe extern "C" fn()> {
        if self.one_in(4) { None } else { Some(harmless_callback) }
    }

    // ----- buffers -----------------------------------------------------------------------------------------

    /// A buffer of exactly `len` elements (negative: 0), sometimes NULL; None when `len` is too large and the
    /// caller should draw its arguments again (after 8 attempts: NULL).
    pub fn buffer<T: Copy>(&mut self, attempt: u32, len: i128, fill: fn(&mut Fuzz) -> T) -> Option<Buf<T>> {
        let len = len.max(0);
        if self.one_in(16) {
            return Some(Buf::null());
        }
        let size = std::mem::size_of::<T>() as i128;
        if len * size > MAX_BUFFER {
            return if attempt < 8 { None } else { Some(Buf::null()) };
        }
        let len = len as usize;
        let data = len * size as usize;
        let mut bytes = vec![0u64; (data + GUARD).div_ceil(8)];
        for w in bytes.iter_mut().take(data.div_ceil(8)) {
            *w = self.next();
        }
        let mut b = Buf { bytes, len, null: false, _t: std::marker::PhantomData };
        let p = b.bytes.as_mut_ptr() as *mut u8;
        // SAFETY (test code): within the allocation of data + GUARD bytes.
        unsafe {
            for i in 0..len.min(64) {
                (p as *mut T).add(i).write_unaligned(fill(self));
            }
            std::ptr::write_bytes(p.add(data), GUARD_BYTE, b.bytes.len() * 8 - data);
        }
        Some(b)
    }

    /// A retained address (a vertex array's pointer): NULL or a small offset, which is inside a buffer object
    /// when one is bound and an unreadable first-page address otherwise.
    pub fn retained(&mut self) -> RetainedArg {
        RetainedArg(if self.one_in(4) { 0 } else { self.offset() })
    }

    /// A small offset (0 .. 256).
    pub fn offset(&mut self) -> usize {
        self.below(256) as usize
    }

    /// OSMesaGetProcAddress's name: an export, a near miss, garbage, or NULL.
    pub fn c_string_arg(&mut self) -> CStrArg {
        let names = softgl::ffi::procs::EXPORTS;
        CStrArg(match self.below(6) {
            0 => None,
            1 => Some(CString::new("").unwrap()),
            2 => Some(CString::new(format!("{}X", self.pick(names))).unwrap()),
            3 => {
                let n = self.below(300) as usize;
                Some(CString::new((0..n).map(|_| (self.below(255) + 1) as u8).collect::<Vec<u8>>()).unwrap())
            }
            _ => Some(CString::new(self.pick(names)).unwrap()),
        })
    }

    /// OSMesaCreateContextAttribs's list: pairs of real or garbage attributes and values, zero-terminated.
    pub fn attrib_list(&mut self) -> ListArg {
        if self.one_in(10) {
            return ListArg(None);
        }
        let keys = [
            OSMESA_FORMAT,
            OSMESA_DEPTH_BITS,
            OSMESA_STENCIL_BITS,
            OSMESA_ACCUM_BITS,
            OSMESA_PROFILE,
            OSMESA_CONTEXT_MAJOR_VERSION,
            OSMESA_CONTEXT_MINOR_VERSION,
            OSMESA_VERTEX_PRECISION_SOFTGL,
        ];
        let mut v = Vec::new();
        for _ in 0..self.below(8) {
            let k = if self.one_in(5) { self.gl_int() } else { self.pick(&keys) as c_int };
            if k == 0 {
                break;
            }
            let val = match self.below(3) {
                0 => self.pick(&[OSMESA_RGBA, OSMESA_BGRA, OSMESA_RGB, OSMESA_RGB_565, OSMESA_COMPAT_PROFILE]) as c_int,
                1 => self.pick(&[0, 16, 24, 32, 64, 8]),
                _ => self.gl_int(),
            };
            v.push(k);
            v.push(val);
        }
        v.push(0);
        ListArg(Some(v))
    }

    // ----- calls -------------------------------------------------------------------------------------------

    /// Calls an entry point, timing it; a call over `MAX_CALL` is a failure.
    pub fn call<R>(&mut self, name: &'static str, args: &dyn Fn() -> String, f: impl FnOnce() -> R) -> R {
        if !softgl::ffi::current_ptr().is_null() {
            self.with_context += 1;
        }
        let t = Instant::now();
        let r = f();
        let dt = t.elapsed();
        self.calls += 1;
        *self.per_name.entry(name).or_default() += 1;
        if dt > self.slowest.0 {
            self.slowest = (dt, format!("{name}({})", args()));
        }
        if dt > MAX_CALL {
            self.fail(format!("{name}({}) took {dt:?}", args()));
        }
        r
    }

    pub fn fail(&mut self, what: String) {
        eprintln!("fuzz: FAILURE: {what}");
        self.failures.push(what);
    }

    /// Checks a buffer's guard bytes after the call.
    pub fn check<B: Guarded>(&mut self, name: &str, param: &str, b: &B, args: &dyn Fn() -> String) {
        if !b.guarded() {
            self.fail(format!("{name}({}) wrote past the annotated size of {param}", args()));
        }
    }

    /// Keeps a buffer bound by OSMesaMakeCurrent until the world is reset.
    pub fn hold<T: 'static>(&mut self, b: Buf<T>) {
        if !b.null {
            self.held.push((b.bytes.as_ptr() as usize, b.data_bytes(), Box::new(b)));
        }
    }

    /// A context the table's entry point returned.
    pub fn created(&mut self, p: OSMesaContext) {
        if p.is_null() {
            return;
        }
        // An address may come back after a context was destroyed.
        self.handles.retain(|h| h.ptr != p);
        self.handles.push(Handle { ptr: p, live: true });
    }

    /// OSMesaDestroyContext was called on `p`: single-threaded, a live context is gone now.
    pub fn destroyed(&mut self, p: OSMesaContext) {
        for h in self.handles.iter_mut().filter(|h| h.ptr == p) {
            h.live = false;
        }
    }

    /// A string softgl returned: NULL or NUL-terminated and short.
    pub fn returned_string(&mut self, s: *const GLubyte) {
        if !s.is_null() {
            // SAFETY: softgl promises a static NUL-terminated string.
            let len = unsafe { std::ffi::CStr::from_ptr(s as *const c_char) }.to_bytes().len();
            if len > 4096 {
                self.fail(format!("a returned string of {len} bytes"));
            }
        }
    }

    /// OSMesaPixelStore's precondition: OSMESA_ROW_LENGTH makes glFlush write rows of that many pixels, so the
    /// caller must have bound a buffer that holds them (OSMesaMakeCurrent's contract).
    pub fn row_length_fits(&mut self, pname: GLint, value: GLint) -> bool {
        if pname as u32 != OSMESA_ROW_LENGTH || value <= 0 {
            return true;
        }
        let cur = OSMesaGetCurrentContext();
        let (mut w, mut h, mut f, mut p) = (0, 0, 0, std::ptr::null_mut());
        // SAFETY: four writable values.
        if unsafe { OSMesaGetColorBuffer(cur, &mut w, &mut h, &mut f, &mut p) } == 0 {
            return true;
        }
        let _ = (w, f);
        let held = self.held_bytes(p as *const u8);
        value as i128 * h as i128 * 4 <= held as i128
    }

    /// The size of the held buffer at `p` (0 if the driver holds none there).
    fn held_bytes(&self, p: *const u8) -> usize {
        self.held.iter().find(|(q, _, _)| *q == p as usize).map_or(0, |(_, n, _)| *n)
    }

    // ----- the world ---------------------------------------------------------------------------------------

    /// Releases the current context, destroys every context the driver made, checks and drops the bound
    /// buffers.
    pub fn reset(&mut self) {
        OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
        for h in self.handles.drain(..) {
            if h.live {
                OSMesaDestroyContext(h.ptr);
            }
        }
        for (kind, p) in std::mem::take(&mut self.objects) {
            super::driver::delete_object(kind, p);
        }
        let bad: Vec<String> = self.held.iter().filter(|b| !b.2.guard_ok()).map(|b| b.2.describe()).collect();
        for b in bad {
            self.fail(format!("glFlush wrote past a bound buffer {b}"));
        }
        self.held.clear();
    }

    /// A live context, current, bound to a new buffer of `w` x `h` (the usual way to get a context).
    pub fn make_current(&mut self, w: i32, h: i32) {
        let live: Vec<OSMesaContext> = self.handles.iter().filter(|h| h.live).map(|h| h.ptr).collect();
        let ctx = if live.is_empty() || self.one_in(4) {
            let f = self.pick(&[OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB, OSMESA_RGB]);
            let d = self.pick(&[0, 16, 24, 32]);
            let c = OSMesaCreateContextExt(f, d, 8, 0, std::ptr::null_mut());
            self.created(c);
            c
        } else {
            self.pick(&live)
        };
        let size = osmesa_buffer_bytes(ctx, w, h);
        let mut b = self.buffer::<u8>(0, size, Fuzz::byte).unwrap_or_else(Buf::null);
        if b.null {
            b = self.buffer::<u8>(0, size, Fuzz::byte).unwrap_or_else(Buf::null);
        }
        let p = b.ptr();
        OSMesaMakeCurrent(ctx, p as *mut c_void, GL_UNSIGNED_BYTE, w, h);
        self.hold(b);
    }
}

/// The callback `Fuzz::callback` hands out: counts its calls and does nothing else.
unsafe extern "C" fn harmless_callback() {
    CALLBACKS.fetch_add(1, Ordering::Relaxed);
}

/// Calls of `harmless_callback` (GLU error callbacks, ...).
pub static CALLBACKS: AtomicUsize = AtomicUsize::new(0);

/// Anything the driver checks after a call (its guard bytes).
pub trait Guarded {
    fn guarded(&self) -> bool;
}

impl<T> Guarded for Buf<T> {
    fn guarded(&self) -> bool {
        self.guard_ok()
    }
}

impl Guarded for CStrArg {
    fn guarded(&self) -> bool {
        true
    }
}

impl Guarded for ListArg {
    fn guarded(&self) -> bool {
        true
    }
}

impl Guarded for RetainedArg {
    fn guarded(&self) -> bool {
        true
    }
}

// ----- the size helpers of the table's annotations ---------------------------------------------------------

/// glDrawElements: the bytes of one index of `ty` (0 for a type it rejects: nothing is read).
pub fn index_type_bytes(ty: GLenum) -> i128 {
    match ty {
        GL_UNSIGNED_BYTE => 1,
        GL_UNSIGNED_SHORT => 2,
        GL_UNSIGNED_INT => 4,
        _ => 0,
    }
}

/// glCallLists: the bytes of one offset of `ty` (0 for a type glCallLists rejects: nothing is read).
pub fn list_type_bytes(ty: GLenum) -> i128 {
    match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT | GL_2_BYTES => 2,
        GL_3_BYTES => 3,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT | GL_4_BYTES => 4,
        _ => 0,
    }
}

/// The current context's GL_PACK_* parameter (the default without a context).
fn pack_param(pname: u32, default: i32) -> i32 {
    let p = softgl::ffi::current_ptr();
    if p.is_null() {
        return default;
    }
    // SAFETY (test code): the current context, on this thread, outside any softgl call.
    let ctx = unsafe { &mut (*p).ctx };
    ctx.get(pname).ok().and_then(|v| v.integers().next()).unwrap_or(default)
}

/// glReadPixels: the bytes the caller's buffer must hold for a `width` x `height` image of `format` and `ty`
/// under the current GL_PACK_* state (GL 1.5 §4.3.2 and §3.6.4's packing); 0 when nothing may be written.
pub fn pack_bytes(width: GLsizei, height: GLsizei, format: GLenum, ty: GLenum) -> i128 {
    if width <= 0 || height <= 0 {
        return 0;
    }
    let n: i128 = match format {
        GL_RED | GL_GREEN | GL_BLUE | GL_ALPHA | GL_LUMINANCE | GL_DEPTH_COMPONENT | GL_STENCIL_INDEX
        | GL_COLOR_INDEX => 1,
        GL_LUMINANCE_ALPHA => 2,
        GL_RGB | GL_BGR => 3,
        GL_RGBA | GL_BGRA => 4,
        _ => return 0,
    };
    let s: i128 = match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => 1,
        GL_UNSIGNED_SHORT | GL_SHORT => 2,
        GL_UNSIGNED_INT | GL_INT | GL_FLOAT => 4,
        _ => return 0,
    };
    let a = pack_param(GL_PACK_ALIGNMENT, 4) as i128;
    let row_length = pack_param(GL_PACK_ROW_LENGTH, 0) as i128;
    let skip_pixels = pack_param(GL_PACK_SKIP_PIXELS, 0) as i128;
    let skip_rows = pack_param(GL_PACK_SKIP_ROWS, 0) as i128;
    let (w, h) = (width as i128, height as i128);
    let l = if row_length > 0 { row_length } else { w };
    let k = if s >= a { n * l } else { a / s * ((s * n * l + a - 1) / a) };
    ((skip_rows + h - 1) * k + (skip_pixels + w) * n) * s
}

/// OSMesaMakeCurrent: the bytes of a `width` x `height` buffer of the context's rows (OSMESA_ROW_LENGTH pixels
/// when that is wider), at 4 bytes a pixel (the widest format); 0 when the call will be refused.
pub fn osmesa_buffer_bytes(ctx: OSMesaContext, width: GLsizei, height: GLsizei) -> i128 {
    if width < 1 || height < 1 || ctx.is_null() {
        return 0;
    }
    let live = softgl::ffi::registry(|r| r.contains_key(&(ctx as usize)));
    let row_length = if live {
        // SAFETY (test code): a live context, single-threaded, outside any softgl call.
        unsafe { (*(ctx as *mut softgl::ffi::OsContext)).row_length }
    } else {
        0
    };
    (width as i128).max(row_length as i128) * height as i128 * 4
}

/// The bytes of a 32×32 bitmap (glPolygonStipple, glGetPolygonStipple) under the current GL_UNPACK_* (`unpack`)
/// or GL_PACK_* modes (GL 1.5 §3.6.4 for GL_BITMAP): the rows before the last whole, the last to its 32nd pixel.
fn stipple_bytes(unpack: bool) -> i128 {
    let base = if unpack { GL_UNPACK_ALIGNMENT } else { GL_PACK_ALIGNMENT };
    // GL_*_ALIGNMENT, then SWAP_BYTES, LSB_FIRST, ROW_LENGTH, SKIP_ROWS, SKIP_PIXELS at base − 5 .. base − 1.
    let a = pack_param(base, 4).max(1) as i128;
    let row_length = pack_param(base - 3, 0) as i128;
    let skip_rows = pack_param(base - 2, 0).max(0) as i128;
    let skip_pixels = pack_param(base - 1, 0).max(0) as i128;
    let pixels = if row_length > 0 { row_length } else { 32 };
    let per_row = a * ((pixels + 8 * a - 1) / (8 * a));
    (skip_rows + 31) * per_row + skip_pixels / 8 + ((skip_pixels % 8) + 32 + 7) / 8
}

/// glPolygonStipple: the bitmap's bytes under the current unpack modes.
pub fn stipple_unpack_bytes() -> i128 {
    stipple_bytes(true)
}

/// glGetPolygonStipple: the bitmap's bytes under the current pack modes.
pub fn stipple_pack_bytes() -> i128 {
    stipple_bytes(false)
}

/// glMap1: the values the points must hold, (order − 1)·stride + k; 0 when the call is refused before reading them.
pub fn map1_len(target: GLenum, stride: GLint, order: GLint) -> i128 {
    match softgl::state::eval::map_target(target) {
        Some((1, kind)) if (1..=30).contains(&order) && stride >= kind.components() as i32 => {
            (order as i128 - 1) * stride as i128 + kind.components() as i128
        }
        _ => 0,
    }
}

/// glMap2: the values the points must hold; 0 when the call is refused before reading them.
pub fn map2_len(target: GLenum, ustride: GLint, uorder: GLint, vstride: GLint, vorder: GLint) -> i128 {
    let k = match softgl::state::eval::map_target(target) {
        Some((2, kind)) => kind.components() as i32,
        _ => return 0,
    };
    if !(1..=30).contains(&uorder) || !(1..=30).contains(&vorder) || ustride < k || vstride < k {
        return 0;
    }
    (uorder as i128 - 1) * ustride as i128 + (vorder as i128 - 1) * vstride as i128 + k as i128
}

/// glGetMap: the values the current context's map `target` gives for `query` (0 when it gives none).
pub fn map_values(target: GLenum, query: GLenum) -> i128 {
    let p = softgl::ffi::current_ptr();
    if p.is_null() {
        return 0;
    }
    // SAFETY (test code): the current context, on this thread, outside any softgl call.
    let ctx = unsafe { &(*p).ctx };
    ctx.state().eval_maps.get(target, query).map_or(0, |m| m.values.len() as i128)
}

/// The dimension of a NURBS map type (0 for an unknown one).
fn nurbs_dim(ty: GLenum) -> i128 {
    softgl::glu::nurbs::MapType::from_enum(ty).map_or(0, |t| t.dim as i128)
}

/// gluNurbsCurve: an upper bound of the floats it reads at `control` (whatever the knots).
pub fn nurbs_curve_len(knots: GLint, stride: GLint, order: GLint, ty: GLenum) -> i128 {
    if !(1..=24).contains(&order) || knots < 2 * order || knots as usize > softgl::glu::nurbs::MAX_KNOTS || stride < 0 {
        return 0;
    }
    (knots - order - 1) as i128 * stride as i128 + nurbs_dim(ty)
}

/// gluNurbsSurface: an upper bound of the floats it reads at `control`.
#[allow(clippy::too_many_arguments)]
pub fn nurbs_surface_len(sk: GLint, tk: GLint, ss: GLint, ts: GLint, so: GLint, to: GLint, ty: GLenum) -> i128 {
    let ok = |k: GLint, o: GLint| (1..=24).contains(&o) && k >= 2 * o && k as usize <= softgl::glu::nurbs::MAX_KNOTS;
    if !ok(sk, so) || !ok(tk, to) || ss < 0 || ts < 0 {
        return 0;
    }
    let (nu, nv) = ((sk - so) as i128, (tk - to) as i128);
    if nu * nv > softgl::glu::nurbs::MAX_CONTROL_POINTS as i128 {
        return 0;
    }
    (nu - 1) * ss as i128 + (nv - 1) * ts as i128 + nurbs_dim(ty)
}

/// gluPwlCurve: the floats it reads at `data`.
pub fn nurbs_pwl_len(count: GLint, stride: GLint, ty: GLenum) -> i128 {
    softgl::glu::nurbs::pwl_len(ty, count as i64, stride as i64) as i128
}

/// The current context's GL_UNPACK_* parameter (the default without a context).
fn unpack_param(pname: u32, default: i32) -> i32 {
    pack_param(pname, default)
}

/// The bytes of one pixel of `format` / `ty` as glTexImage reads it (0 for what it never reads: invalid pairs,
/// colour indices, bitmaps).
fn tex_pixel_bytes(format: GLenum, ty: GLenum) -> i128 {
    let n: i128 = match format {
        GL_RED | GL_GREEN | GL_BLUE | GL_ALPHA | GL_LUMINANCE | GL_DEPTH_COMPONENT => 1,
        GL_LUMINANCE_ALPHA => 2,
        GL_RGB | GL_BGR => 3,
        GL_RGBA | GL_BGRA => 4,
        _ => return 0,
    };
    match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => n,
        GL_UNSIGNED_SHORT | GL_SHORT => 2 * n,
        GL_UNSIGNED_INT | GL_INT | GL_FLOAT => 4 * n,
        GL_UNSIGNED_BYTE_3_3_2 | GL_UNSIGNED_BYTE_2_3_3_REV if format == GL_RGB => 1,
        GL_UNSIGNED_SHORT_5_6_5 | GL_UNSIGNED_SHORT_5_6_5_REV if format == GL_RGB => 2,
        GL_UNSIGNED_SHORT_4_4_4_4
        | GL_UNSIGNED_SHORT_4_4_4_4_REV
        | GL_UNSIGNED_SHORT_5_5_5_1
        | GL_UNSIGNED_SHORT_1_5_5_5_REV
            if format == GL_RGBA || format == GL_BGRA =>
        {
            2
        }
        GL_UNSIGNED_INT_8_8_8_8
        | GL_UNSIGNED_INT_8_8_8_8_REV
        | GL_UNSIGNED_INT_10_10_10_2
        | GL_UNSIGNED_INT_2_10_10_10_REV
            if format == GL_RGBA || format == GL_BGRA =>
        {
            4
        }
        _ => 0,
    }
}

/// The bytes of a `w` x `h` x `d` image of `format` / `ty` under the pixel store whose GL_*_ALIGNMENT is `base`
/// (the other parameters at their fixed offsets from it; image height and skipped images for 3D only).
fn image_bytes(base: u32, images: [u32; 2], dims: i32, size: [i128; 3], format: GLenum, ty: GLenum) -> i128 {
    let [w, h, d] = size;
    let px = tex_pixel_bytes(format, ty);
    if px == 0 || w <= 0 || h <= 0 || d <= 0 {
        return 0;
    }
    let a = unpack_param(base, 4).max(1) as i128;
    let row_length = unpack_param(base - 3, 0) as i128;
    let skip_rows = unpack_param(base - 2, 0).max(0) as i128;
    let skip_pixels = unpack_param(base - 1, 0).max(0) as i128;
    let l = if row_length > 0 { row_length } else { w };
    let row = (l * px + a - 1) / a * a;
    let (image_height, skip_images) = if dims == 3 {
        (unpack_param(images[0], 0) as i128, unpack_param(images[1], 0).max(0) as i128)
    } else {
        (0, 0)
    };
    let rows = if image_height > 0 { image_height } else { h };
    (skip_images + d - 1) * rows * row + (skip_rows + h - 1) * row + (skip_pixels + w) * px
}

/// glTexImage / glTexSubImage: the bytes of the `dims`-dimensional image the call reads under the current
/// GL_UNPACK_* state (GL 1.5 §3.6.4, §3.8.1); 0 when it reads nothing (an invalid format / type pair, colour
/// indices or bitmaps, a size past the largest texture and its border).
pub fn tex_unpack_bytes(
    dims: i32,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    ty: GLenum,
) -> i128 {
    let max = if dims == 3 { 2048 + 2 } else { 16384 + 2 };
    if width > max || height > max || depth > max {
        return 0;
    }
    let images = [GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES];
    image_bytes(GL_UNPACK_ALIGNMENT, images, dims, [width as i128, height as i128, depth as i128], format, ty)
}

/// glGetTexImage: the bytes of image `level` of `target` of the current context packed as `format` / `ty` under
/// the GL_PACK_* state; 0 when there is no such image.
pub fn tex_pack_bytes(target: GLenum, level: GLint, format: GLenum, ty: GLenum) -> i128 {
    let p = softgl::ffi::current_ptr();
    if p.is_null() {
        return 0;
    }
    // SAFETY (test code): the current context, on this thread, outside any softgl call.
    let ctx = unsafe { &(*p).ctx };
    let Some([w, h, d]) = ctx.tex_level_size(target, level) else {
        return 0;
    };
    let dims = if target == GL_TEXTURE_3D { 3 } else { 2 };
    let images = [GL_PACK_IMAGE_HEIGHT, GL_PACK_SKIP_IMAGES];
    image_bytes(GL_PACK_ALIGNMENT, images, dims, [w as i128, h as i128, d as i128], format, ty)
}

/// gluScaleImage's and the mipmap builders' images: `width` × `height` of `format` / `ty` under the current
/// context's GL_UNPACK_* (or, for `pack`, GL_PACK_*) state (the initial state without a context), as GLU reads
/// them.
pub fn glu_image_bytes(width: GLsizei, height: GLsizei, format: GLenum, ty: GLenum, pack: bool) -> i128 {
    let p = softgl::ffi::current_ptr();
    let store = if p.is_null() {
        softgl::state::PixelStore::default()
    } else {
        // SAFETY (test code): the current context, on this thread, outside any softgl call.
        let s = unsafe { &(*p).ctx }.state().pixel_store;
        if pack { s.pack } else { s.unpack }
    };
    softgl::glu::mipmap::image_bytes(width, height, format, ty, &store).map_or(0, |n| n as i128)
}

/// The mipmap builders' 3D images, as `glu_image_bytes` (with GL_UNPACK_IMAGE_HEIGHT and GL_UNPACK_SKIP_IMAGES).
pub fn glu_image_bytes_3d(width: GLsizei, height: GLsizei, depth: GLsizei, format: GLenum, ty: GLenum) -> i128 {
    let p = softgl::ffi::current_ptr();
    let s = if p.is_null() {
        softgl::state::PixelStore::default()
    } else {
        // SAFETY (test code): the current context, on this thread, outside any softgl call.
        unsafe { &(*p).ctx }.state().pixel_store.unpack
    };
    let n = softgl::glu::mipmap::image_bytes_3d(width, height, depth, format, ty, &s, s.image_height, s.skip_images);
    n.map_or(0, |n| n as i128)
}

/// glBitmap: the bytes of a `width` × `height` bitmap under the current GL_UNPACK_* state (GL 1.5 §3.7); 0 when it
/// reads nothing (a negative size, or one past 16384).
pub fn bitmap_bytes(width: GLsizei, height: GLsizei) -> i128 {
    if width <= 0 || height <= 0 || width > 16384 || height > 16384 {
        return 0;
    }
    let a = unpack_param(GL_UNPACK_ALIGNMENT, 4).max(1) as i128;
    let row_length = unpack_param(GL_UNPACK_ROW_LENGTH, 0) as i128;
    let skip_rows = unpack_param(GL_UNPACK_SKIP_ROWS, 0).max(0) as i128;
    let skip_pixels = unpack_param(GL_UNPACK_SKIP_PIXELS, 0).max(0) as i128;
    let (w, h) = (width as i128, height as i128);
    let l = if row_length > 0 { row_length } else { w };
    let row = (l + 7) / 8;
    let row = (row + a - 1) / a * a;
    (skip_rows + h - 1) * row + skip_pixels / 8 + (skip_pixels % 8 + w + 7) / 8
}

/// glDrawPixels: the bytes of a `width` × `height` image of `format` / `ty` under the current GL_UNPACK_* state
/// (GL 1.5 §3.6.4); 0 when it reads nothing (an invalid pair, a negative size, or one past 16384).
pub fn draw_pixels_bytes(width: GLsizei, height: GLsizei, format: GLenum, ty: GLenum) -> i128 {
    if width <= 0 || height <= 0 || width > 16384 || height > 16384 {
        return 0;
    }
    let index = matches!(format, GL_COLOR_INDEX | GL_STENCIL_INDEX);
    if ty == GL_BITMAP {
        return if index { bitmap_bytes(width, height) } else { 0 };
    }
    let px = if index {
        match ty {
            GL_UNSIGNED_BYTE | GL_BYTE => 1,
            GL_UNSIGNED_SHORT | GL_SHORT | GL_HALF_FLOAT => 2,
            GL_UNSIGNED_INT | GL_INT | GL_FLOAT => 4,
            _ => 0,
        }
    } else if ty == GL_HALF_FLOAT {
        2 * tex_pixel_bytes(format, GL_UNSIGNED_BYTE)
    } else {
        tex_pixel_bytes(format, ty)
    };
    if px == 0 {
        return 0;
    }
    let a = unpack_param(GL_UNPACK_ALIGNMENT, 4).max(1) as i128;
    let row_length = unpack_param(GL_UNPACK_ROW_LENGTH, 0) as i128;
    let skip_rows = unpack_param(GL_UNPACK_SKIP_ROWS, 0).max(0) as i128;
    let skip_pixels = unpack_param(GL_UNPACK_SKIP_PIXELS, 0).max(0) as i128;
    let (w, h) = (width as i128, height as i128);
    let l = if row_length > 0 { row_length } else { w };
    let row = (l * px + a - 1) / a * a;
    (skip_rows + h - 1) * row + (skip_pixels + w) * px
}
