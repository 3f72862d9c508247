//! The safe API: one method per GL command, each checking its arguments the way GL 1.5 and Mesa do and recording
//! GL's sticky error. The C entry points in `ffi/` decode pointers and enums and call these same methods.
//!
//! Error rules (GL 1.5 §2.5, Mesa's behaviour): a command that fails changes nothing; the first error sticks until
//! `get_error`; between `begin` and `end` only the vertex-attribute commands run, and every other command records
//! GL_INVALID_OPERATION without effect while the primitive continues.

pub mod arrays;
pub mod buffers;
mod draw;
mod eval;
mod framebuffer;
mod imaging;
mod lighting;
pub mod lists;
mod multisample;
pub mod pixels;
pub mod query_objects;
mod raster;
pub mod select;
mod texenv;
pub mod texture;
mod transform;
mod units;

use crate::config::planes_for;
pub use crate::config::{ContextConfig, Precision};

use crate::enums::*;
use crate::error::GlError;
use crate::framebuffer::{ColorLayout, ColorStorage, Framebuffer};
use crate::pipeline::lighting::MaterialEvent;
use crate::pipeline::{self, Batch, Scratch, Vertex};
use crate::plan::{Dirty, Plan};
use crate::state::lighting::{
    ColorMaterialMode, LightModelParam, LightParam, MAX_LIGHTS, Material, MaterialParam, faces,
};
use crate::state::*;
use glam::{DMat4, DVec3, DVec4, Mat4, Vec3, Vec4};
use std::sync::Arc;

mod attrib;

/// A GL rendering context: all GL state, the framebuffer, and the sticky error.
///
/// The colour buffer is the context's own (`Context`, that is `Context<Vec<[u8; 4]>>`, made by `new` or
/// `with_size`) or the caller's (`Context<&mut [[u8; 4]]>`, made by `with_buffer`, which softgl renders into
/// directly).
///
/// A `Context` is `Send` (it may move to another thread) but not shared between threads: every command takes
/// `&mut self`.
///
/// ```
/// # use softgl::{Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 4);
/// // A context can move to another thread.
/// let width = std::thread::spawn(move || ctx.framebuffer().width()).join().unwrap();
/// assert_eq!(width, 8);
/// ```
#[derive(Debug)]
pub struct Context<C: ColorStorage = Vec<[u8; 4]>> {
    pub(crate) state: State,
    /// The derived state, shared with the batches queued under it; `dirty` says which parts are stale.
    plan: Option<Arc<Plan>>,
    dirty: Dirty,
    pub(crate) fb: Framebuffer<C>,
    error: Option<GlError>,
    begin: Option<Primitive>,
    verts: Vec<Vertex>,
    /// The object positions of `verts` as given, in f64 (`Precision::Double` only; empty otherwise).
    verts64: Vec<DVec4>,
    /// The batch's secondary colours and fog coordinates, recorded only when `keep_extras` (`Batch::extras`).
    extras: Vec<pipeline::VertexExtra>,
    /// Whether the open batch records `extras`: GL_FOG or GL_COLOR_SUM was on at its glBegin (neither can change
    /// before its glEnd).
    keep_extras: bool,
    precision: Precision,
    /// The materials at the first vertex of `verts`.
    batch_materials: [Material; 2],
    /// glMaterial calls between the vertices of `verts`.
    events: Vec<MaterialEvent>,
    /// Whether `resize` has run once (the first sets the viewport).
    sized: bool,
    /// Whether dropping the context rasterizes what is still waiting (a borrowed colour buffer).
    flush_on_drop: bool,
    scratch: Scratch,
    /// The texture objects of the context's share group.
    pub(crate) textures: crate::state::texture::SharedTextures,
    /// `textures`' generation when the plan's texturing was last derived.
    textures_seen: u64,
    /// Small batches waiting to be drawn together (`draw_queue`), and how many vertices they hold.
    queue: Vec<pipeline::Queued>,
    queued: usize,
    /// The full queue taken off to be set up on the pool while the program goes on (`launch_queue`), and the
    /// emptied list of the one before it (kept so that the next queue does not grow anew).
    in_flight: Option<draw::InFlight>,
    queue_spare: Vec<pipeline::Queued>,
    /// Emptied vertex and set-up lists, for the next batches.
    spare: Vec<(Vec<Vertex>, pipeline::setup::Setups)>,
    /// Display lists.
    lists: lists::Lists,
    /// Buffer objects.
    buffers: buffers::Buffers,
    /// Query objects.
    queries: query_objects::Queries,
    /// The order in which the primitives of `verts` take them (glDrawElements' indices relative to the batch);
    /// empty: in order.
    elements: Vec<u32>,
    /// A context is used from one thread at a time: `Send`, not `Sync`.
    _not_sync: std::marker::PhantomData<std::cell::Cell<()>>,
}

/// A compile-time check that `Context` can move to another thread.
const _: () = {
    const fn send<T: Send>() {}
    send::<Context>();
    send::<Context<&mut [[u8; 4]]>>();
};

impl Context {
    /// A context with no framebuffer yet (0x0); `resize` gives it one, as OSMesaMakeCurrent does.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::new(ContextConfig::default());
    /// assert_eq!(ctx.framebuffer().width(), 0);
    /// ctx.resize(16, 8).unwrap();
    /// assert_eq!(ctx.state().viewport.viewport.width, 16);
    /// ```
    pub fn new(config: ContextConfig) -> Context {
        Context::with_framebuffer(
            config,
            Framebuffer::try_with_planes(0, 0, planes_for(&config)).expect("an empty framebuffer"),
        )
    }

    /// A context with a `width` x `height` framebuffer, viewport and scissor covering it.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 40, 30);
    /// assert_eq!(ctx.state().scissor.scissor_box.height, 30);
    /// assert_eq!(ctx.framebuffer().color.len(), 40 * 30);
    /// ```
    ///
    /// # Panics
    /// When the framebuffer cannot be allocated.
    pub fn with_size(config: ContextConfig, width: usize, height: usize) -> Context {
        let mut c = Context::new(config);
        c.resize(width, height).expect("framebuffer allocation");
        c
    }

    /// Makes a 32-bit depth buffer follow llvmpipe's Z32_UNORM arithmetic instead of softgl's exact f64 depth
    /// (`Framebuffer::set_llvmpipe_depth32`): headless GLUT's contexts for GLUT_DEPTH, as freeglut's GLX visual.
    pub fn set_llvmpipe_depth32(&mut self, on: bool) {
        self.flush_raster();
        self.fb.set_llvmpipe_depth32(on);
        self.dirty = Dirty::ALL;
    }

    /// Gives the framebuffer a new size. The first call also sets the viewport and scissor box to the whole
    /// buffer, as Mesa does at a context's first MakeCurrent.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.resize(32, 16).unwrap();
    /// assert_eq!((ctx.framebuffer().width(), ctx.framebuffer().height()), (32, 16));
    /// assert_eq!(ctx.state().viewport.viewport.width, 8); // only the first size sets the viewport
    /// assert_eq!(ctx.resize(usize::MAX, 2), Err(GlError::OutOfMemory));
    /// assert_eq!(ctx.framebuffer().width(), 32); // the old framebuffer stays
    /// ```
    ///
    /// # Errors
    /// GL_OUT_OF_MEMORY when the buffers cannot be allocated; the context keeps its old framebuffer.
    pub fn resize(&mut self, width: usize, height: usize) -> Result<(), GlError> {
        self.flush_raster();
        if !self.fb.resize(width, height) {
            return Err(GlError::OutOfMemory);
        }
        if !self.sized {
            self.sized = true;
            self.set_full_viewport();
        }
        self.dirty = Dirty::ALL;
        Ok(())
    }
}

impl<'a> Context<&'a mut [[u8; 4]]> {
    /// A context that renders straight into `buffer`: `width` x `height` RGBA pixels, row 0 at the bottom, as
    /// `Context::framebuffer` lays them out (its contents are kept until cleared or drawn over). The context has
    /// its own depth buffer; viewport and scissor cover the buffer. Every primitive drawn is in `buffer` when the
    /// context is dropped (and, for the context's own reads, as soon as `framebuffer` is called): there is no copy.
    ///
    /// ```
    /// use glam::Vec4;
    /// use softgl::{ClearMask, Context, ContextConfig};
    /// let mut pixels = vec![[0u8; 4]; 4 * 2];
    /// {
    ///     let mut ctx = Context::with_buffer(ContextConfig::default(), &mut pixels, 4, 2).unwrap();
    ///     ctx.clear_color(Vec4::new(0.0, 1.0, 0.0, 1.0)).unwrap();
    ///     ctx.clear(ClearMask::COLOR).unwrap();
    /// }
    /// assert!(pixels.iter().all(|p| *p == [0, 255, 0, 255]));
    /// assert!(Context::with_buffer(ContextConfig::default(), &mut pixels, 4, 3).is_err()); // too small
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE when `buffer` holds fewer than `width` × `height` pixels; GL_OUT_OF_MEMORY when the depth
    /// buffer cannot be allocated.
    pub fn with_buffer(
        config: ContextConfig,
        buffer: &'a mut [[u8; 4]],
        width: usize,
        height: usize,
    ) -> Result<Self, GlError> {
        if width.checked_mul(height).is_none_or(|n| buffer.len() < n) {
            return Err(GlError::InvalidValue);
        }
        let fb = Framebuffer::borrowed_with_planes(buffer, width, height, planes_for(&config))
            .ok_or(GlError::OutOfMemory)?;
        let mut c = Context::with_framebuffer(config, fb);
        c.sized = true;
        c.flush_on_drop = true;
        c.set_full_viewport();
        Ok(c)
    }
}

impl<C: ColorStorage> Drop for Context<C> {
    /// Rasterizes what is still waiting, so that a borrowed buffer holds the whole image once the context is gone.
    fn drop(&mut self) {
        if self.flush_on_drop {
            self.flush_raster();
        }
    }
}

impl<C: ColorStorage> Context<C> {
    /// The context around `fb`, with GL's initial state.
    fn with_framebuffer(config: ContextConfig, fb: Framebuffer<C>) -> Context<C> {
        let mut state = State::new(0, 0);
        state.matrices = crate::state::Matrices::new(config.precision == Precision::Double);
        Context {
            state,
            plan: None,
            dirty: Dirty::ALL,
            fb,
            error: None,
            begin: None,
            verts: Vec::new(),
            verts64: Vec::new(),
            extras: Vec::new(),
            keep_extras: false,
            precision: config.precision,
            batch_materials: [Material::default(); 2],
            events: Vec::new(),
            sized: false,
            flush_on_drop: false,
            scratch: Scratch::default(),
            textures: Default::default(),
            textures_seen: 0,
            queue: Vec::new(),
            queued: 0,
            in_flight: None,
            queue_spare: Vec::new(),
            spare: Vec::new(),
            lists: lists::Lists::default(),
            buffers: buffers::Buffers::default(),
            queries: query_objects::Queries::default(),
            elements: Vec::new(),
            _not_sync: std::marker::PhantomData,
        }
    }

    /// Sets the viewport and the scissor box to the whole framebuffer.
    fn set_full_viewport(&mut self) {
        let (w, h) = (self.fb.width() as i32, self.fb.height() as i32);
        self.state.viewport.viewport = Viewport { x: 0, y: 0, width: w, height: h };
        self.state.scissor.scissor_box = Scissor { x: 0, y: 0, width: w, height: h };
    }

    /// The framebuffer, with every primitive drawn so far rasterized into it.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Context, ContextConfig, Primitive};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.begin(Primitive::Points).unwrap();
    /// ctx.vertex(Vec4::new(-0.625, -0.625, 0.0, 1.0)); // the centre of pixel (1, 1)
    /// ctx.end().unwrap();
    /// assert_eq!(ctx.framebuffer().color[1 * 8 + 1], [255, 255, 255, 255]);
    /// ```
    pub fn framebuffer(&mut self) -> &Framebuffer<C> {
        self.flush_raster();
        &self.fb
    }

    /// Sets the colour channels `zero` (R, G, B) of every pixel to 0: OSMesaPostprocess's pp_nored, pp_nogreen
    /// and pp_noblue filters, which Mesa's OSMesa runs over the colour buffer each time it hands the image over.
    pub fn zero_channels(&mut self, zero: [bool; 3]) {
        self.flush_raster();
        if !zero.contains(&true) {
            return;
        }
        for p in self.fb.color.as_mut() {
            for ch in 0..3 {
                if zero[ch] {
                    p[ch] = 0;
                }
            }
        }
    }

    /// Copies the image into a caller's buffer in `layout`, rows `row_length` pixels apart (at least the width),
    /// row 0 at the bottom when `y_up` (as OSMesa writes its buffer on glFinish).
    ///
    /// ```
    /// use softgl::framebuffer::ColorLayout;
    /// use softgl::{ClearMask, Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 2, 2);
    /// ctx.clear_color(glam::Vec4::new(1.0, 0.0, 0.0, 1.0)).unwrap();
    /// ctx.clear(ClearMask::COLOR).unwrap();
    /// let mut rgb = [0u8; 2 * 2 * 3];
    /// ctx.copy_to(&mut rgb, ColorLayout::Rgb, 2, true).unwrap();
    /// assert_eq!(&rgb[..3], &[255, 0, 0]);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE when `dst` is too small for the image.
    pub fn copy_to(
        &mut self,
        dst: &mut [u8],
        layout: ColorLayout,
        row_length: usize,
        y_up: bool,
    ) -> Result<(), GlError> {
        let (w, h) = (self.fb.width(), self.fb.height());
        let pitch = row_length.max(w);
        if h > 0 && dst.len() < ((h - 1) * pitch + w) * layout.bytes_per_pixel() {
            return self.record(Err(GlError::InvalidValue));
        }
        self.framebuffer().write_to(dst, layout, pitch, y_up);
        Ok(())
    }

    /// The raw state (what glGet reports).
    ///
    /// ```
    /// # use softgl::{CompareFunc, Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.state().depth.func, CompareFunc::Less);
    /// ctx.depth_func(CompareFunc::Greater).unwrap();
    /// assert_eq!(ctx.state().depth.func, CompareFunc::Greater);
    /// ```
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Whether a glBegin is open.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, Primitive};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.begin(Primitive::Lines).unwrap();
    /// assert!(ctx.in_begin());
    /// ctx.end().unwrap();
    /// assert!(!ctx.in_begin());
    /// ```
    pub fn in_begin(&self) -> bool {
        self.begin.is_some()
    }

    // ----- error machinery -------------------------------------------------------------------------------------

    /// Records `r`'s error if no error is pending, and returns `r`.
    fn record<T>(&mut self, r: Result<T, GlError>) -> Result<T, GlError> {
        if let Err(e) = r {
            self.error.get_or_insert(e);
        }
        r
    }

    /// Records an error from outside the core (a caught panic at the C boundary, say).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.record_error(GlError::OutOfMemory);
    /// ctx.record_error(GlError::InvalidEnum); // the first error sticks
    /// assert_eq!(ctx.get_error(), Some(GlError::OutOfMemory));
    /// assert_eq!(ctx.get_error(), None);
    /// ```
    pub fn record_error(&mut self, e: GlError) {
        self.error.get_or_insert(e);
    }

    /// Runs a command that is illegal between glBegin and glEnd, marking the parts of the plan in `dirty` stale
    /// when it succeeds.
    fn command<T>(&mut self, dirty: Dirty, f: impl FnOnce(&mut Self) -> Result<T, GlError>) -> Result<T, GlError> {
        let r = if self.begin.is_some() { Err(GlError::InvalidOperation) } else { f(self) };
        if r.is_ok() {
            self.dirty |= dirty;
        }
        self.record(r)
    }

    /// Runs a query (illegal between glBegin and glEnd; changes no state).
    fn query<T>(&mut self, f: impl FnOnce(&Self) -> Result<T, GlError>) -> Result<T, GlError> {
        let r = if self.begin.is_some() { Err(GlError::InvalidOperation) } else { f(self) };
        self.record(r)
    }

    /// glGetError: returns and clears the pending error.
    ///
    /// Between glBegin and glEnd it returns `None` and records GL_INVALID_OPERATION, which the next call after
    /// glEnd reports (Mesa's behaviour).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError, Primitive};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.get_error(), None);
    /// ctx.begin(Primitive::Points).unwrap();
    /// assert_eq!(ctx.get_error(), None); // illegal here: records GL_INVALID_OPERATION
    /// ctx.end().unwrap();
    /// assert_eq!(ctx.get_error(), Some(GlError::InvalidOperation));
    /// ```
    pub fn get_error(&mut self) -> Option<GlError> {
        if self.begin.is_some() {
            self.record_error(GlError::InvalidOperation);
            return None;
        }
        self.error.take()
    }

    /// glGetError and glGet in Rust terms:
    ///
    /// ```
    /// use softgl::enums::GL_VIEWPORT;
    /// use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 40, 30);
    /// let v = ctx.get(GL_VIEWPORT).unwrap();
    /// assert_eq!(v.integers().collect::<Vec<_>>(), vec![0, 0, 40, 30]);
    /// assert_eq!(ctx.get(0xFFFF), Err(GlError::InvalidEnum));
    /// assert_eq!(ctx.get_error(), Some(GlError::InvalidEnum)); // sticky until read
    /// assert_eq!(ctx.get_error(), None);
    /// ```
    ///
    /// glGet*: the value of `pname`, with the kind that tells how glGetBooleanv / Integerv / Floatv / Doublev
    /// convert it.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for an unknown pname; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn get(&mut self, pname: u32) -> Result<crate::query::Value, GlError> {
        self.query(|c| {
            let src = crate::query::Source {
                state: &c.state,
                depth_bits: c.fb.depth_bits(),
                stencil_bits: c.fb.stencil_bits(),
                accum_bits: c.fb.accum_bits(),
                list_index: c.lists.index(),
                list_mode: c.lists.mode(),
            };
            crate::query::get(src, pname)
        })
    }
}

/// Clamps to [0, 1], mapping NaN to 0 (Mesa's CLAMP on glDepthRange, glClearColor and glClearDepth).
pub(crate) fn clamp01(v: f64) -> f64 {
    if v > 0.0 { v.min(1.0) } else { 0.0 }
}
