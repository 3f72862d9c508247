//! The safe API: one method per GL command, each checking its arguments the way GL 1.5 and Mesa do and recording
//! GL's sticky error. The C entry points in `ffi/` decode pointers and enums and call these same methods.
//!
//! Error rules (GL 1.5 §2.5, Mesa's behaviour): a command that fails changes nothing; the first error sticks until
//! `get_error`; between `begin` and `end` only the vertex-attribute commands run, and every other command records
//! GL_INVALID_OPERATION without effect while the primitive continues.

pub mod lists;

use crate::config::depth_bits_for;
pub use crate::config::{ContextConfig, Precision};

use crate::enums::*;
use crate::error::GlError;
use crate::framebuffer::{ColorLayout, ColorStorage, Framebuffer};
use crate::pipeline::lighting::MaterialEvent;
use crate::pipeline::{self, Batch, Scratch, Vertex};
use crate::plan::Plan;
use crate::state::lighting::{
    ColorMaterialMode, LightModelParam, LightParam, MAX_LIGHTS, Material, MaterialParam, faces,
};
use crate::state::*;
use glam::{DMat4, DVec3, DVec4, Mat4, Vec3, Vec4};

mod attrib;

/// Independent primitives are drawn in batches of at most this many vertices (a multiple of 1, 2, 3 and 4), so
/// that a long glBegin(GL_TRIANGLES) does not hold every vertex until glEnd.
const BATCH: usize = 3 * 4 * 512;

/// Batches of fewer vertices than this are queued and drawn together (`Context::draw_queue`).
const QUEUE_BELOW: usize = 2048;

/// The queue is drawn when it holds this many vertices.
const QUEUE_MAX: usize = 16384;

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
    plan: Option<Plan>,
    pub(crate) fb: Framebuffer<C>,
    error: Option<GlError>,
    begin: Option<Primitive>,
    verts: Vec<Vertex>,
    /// The object positions of `verts` as given, in f64 (`Precision::Double` only; empty otherwise).
    verts64: Vec<DVec4>,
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
    /// Small batches waiting to be drawn together (`draw_queue`), and how many vertices they hold.
    queue: Vec<pipeline::Queued>,
    queued: usize,
    /// Emptied vertex and set-up lists, for the next batches.
    spare: Vec<(Vec<Vertex>, Vec<pipeline::setup::Setup>)>,
    /// Display lists.
    lists: lists::Lists,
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
        Context::with_framebuffer(config, Framebuffer::new(0, 0, depth_bits_for(&config)))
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
        self.plan = None;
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
        let fb = Framebuffer::borrowed(buffer, width, height, depth_bits_for(&config)).ok_or(GlError::OutOfMemory)?;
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
            fb,
            error: None,
            begin: None,
            verts: Vec::new(),
            verts64: Vec::new(),
            precision: config.precision,
            batch_materials: [Material::default(); 2],
            events: Vec::new(),
            sized: false,
            flush_on_drop: false,
            scratch: Scratch::default(),
            queue: Vec::new(),
            queued: 0,
            spare: Vec::new(),
            lists: lists::Lists::default(),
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

    /// Rasterizes the primitives waiting in the bins (softgl defers rasterization to draw many primitives in
    /// parallel).
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Context, ContextConfig, Primitive};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.begin(Primitive::Points).unwrap();
    /// ctx.vertex(Vec4::new(0.375, 0.375, 0.0, 1.0)); // the centre of pixel (5, 5)
    /// ctx.end().unwrap();
    /// ctx.flush_raster();
    /// ctx.flush_raster(); // nothing left to draw: a no-op
    /// assert_eq!(ctx.framebuffer().color[5 * 8 + 5], [255, 255, 255, 255]);
    /// ```
    pub fn flush_raster(&mut self) {
        self.draw_queue();
        self.scratch.bins.flush(&mut self.fb);
    }

    /// Draws the batches waiting in the queue into the bins (rasterizing the bins when they are full).
    fn draw_queue(&mut self) {
        if self.queue.is_empty() {
            return;
        }
        pipeline::draw_queued(&mut self.queue, &mut self.scratch.bins);
        // Keep the vertex and primitive lists for the next batches.
        for q in self.queue.drain(..) {
            let mut v = q.verts;
            v.clear();
            self.spare.push((v, q.out));
        }
        self.queued = 0;
        if self.scratch.bins.full() {
            self.scratch.bins.flush(&mut self.fb);
        }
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

    /// Runs a command that is illegal between glBegin and glEnd, marking the plan stale when it succeeds.
    fn command<T>(&mut self, f: impl FnOnce(&mut Self) -> Result<T, GlError>) -> Result<T, GlError> {
        let r = if self.begin.is_some() { Err(GlError::InvalidOperation) } else { f(self) };
        if r.is_ok() {
            self.plan = None;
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

    // ----- matrices (GL 1.5 §2.11.2) ----------------------------------------------------------------------------

    /// glMatrixMode.
    ///
    /// ```
    /// use softgl::{Context, ContextConfig, MatrixMode};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.matrix_mode(MatrixMode::Projection).unwrap();
    /// ctx.ortho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0).unwrap();
    /// assert_eq!(ctx.state().transform.matrix_mode, MatrixMode::Projection);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn matrix_mode(&mut self, mode: MatrixMode) -> Result<(), GlError> {
        self.command(|c| {
            c.state.transform.matrix_mode = mode;
            Ok(())
        })
    }

    /// Changes the current matrix with `f` and its f64 copy (if kept) with `f64`.
    fn edit_matrix(&mut self, f: impl FnOnce(&mut Mat4), f64: impl FnOnce(&mut DMat4)) -> Result<(), GlError> {
        self.command(|c| {
            let stack = c.state.current_matrix();
            f(stack.top_mut());
            stack.edit64(f64);
            stack.touched(false);
            Ok(())
        })
    }

    /// Multiplies the current matrix by the affine `b` (glOrtho, glRotate) the way Mesa does for its type, and
    /// its f64 copy by `b64`.
    fn mult_affine(&mut self, b: Mat4, b64: impl FnOnce() -> DMat4) {
        let stack = self.state.current_matrix();
        let product =
            if stack.is_general() { matrix::mul(stack.top(), &b) } else { matrix::mul_affine(stack.top(), &b) };
        *stack.top_mut() = product;
        stack.edit64(|m| *m *= b64());
        stack.touched(false);
    }

    /// glLoadIdentity.
    ///
    /// ```
    /// # use glam::{Mat4, Vec3};
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.translate(Vec3::new(1.0, 2.0, 3.0)).unwrap();
    /// ctx.load_identity().unwrap();
    /// assert_eq!(*ctx.state().matrices.modelview.top(), Mat4::IDENTITY);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn load_identity(&mut self) -> Result<(), GlError> {
        self.command(|c| {
            let stack = c.state.current_matrix();
            *stack.top_mut() = Mat4::IDENTITY;
            stack.edit64(|m| *m = DMat4::IDENTITY);
            stack.identity_loaded();
            Ok(())
        })
    }

    /// glLoadMatrix: replaces the current matrix with `m` (column-major).
    ///
    /// ```
    /// # use glam::{Mat4, Vec3};
    /// # use softgl::{Context, ContextConfig, enums::GL_MODELVIEW_MATRIX};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.load_matrix(Mat4::from_translation(Vec3::new(4.0, 5.0, 6.0))).unwrap();
    /// // Column-major: the translation is in elements 12, 13, 14.
    /// let m: Vec<f32> = ctx.get(GL_MODELVIEW_MATRIX).unwrap().floats().collect();
    /// assert_eq!(&m[12..], &[4.0, 5.0, 6.0, 1.0]);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn load_matrix(&mut self, m: impl Into<MatrixArg>) -> Result<(), GlError> {
        let m = m.into();
        self.command(|c| {
            let stack = c.state.current_matrix();
            stack.edit64(|t| *t = m.double);
            // Mesa skips loading the matrix that is already current (its type flags stay).
            if *stack.top() != m.single {
                *stack.top_mut() = m.single;
                stack.touched(true);
            }
            Ok(())
        })
    }

    /// glMultMatrix: current = current · m.
    ///
    /// ```
    /// # use glam::{Mat4, Vec3, Vec4};
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.load_matrix(Mat4::from_scale(Vec3::splat(2.0))).unwrap();
    /// ctx.mult_matrix(Mat4::from_translation(Vec3::X)).unwrap();
    /// // current · m: the translation happens first, then the scale.
    /// assert_eq!(*ctx.state().matrices.modelview.top() * Vec4::W, Vec4::new(2.0, 0.0, 0.0, 1.0));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn mult_matrix(&mut self, m: impl Into<MatrixArg>) -> Result<(), GlError> {
        let m = m.into();
        self.command(|c| {
            let stack = c.state.current_matrix();
            // Mesa skips a multiplication by the identity (its type flags stay); so does the f64 copy.
            if m.double != DMat4::IDENTITY {
                stack.edit64(|t| *t *= m.double);
            }
            if m.single != Mat4::IDENTITY {
                *stack.top_mut() = matrix::mul(stack.top(), &m.single);
                stack.touched(true);
            }
            Ok(())
        })
    }

    /// glPushMatrix.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// for _ in 0..31 {
    ///     ctx.push_matrix().unwrap();
    /// }
    /// // The modelview stack holds 32 matrices.
    /// assert_eq!(ctx.push_matrix(), Err(GlError::StackOverflow));
    /// assert_eq!(ctx.state().matrices.modelview.depth(), 32);
    /// ```
    ///
    /// # Errors
    /// GL_STACK_OVERFLOW when the current stack is full; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn push_matrix(&mut self) -> Result<(), GlError> {
        self.command(|c| c.state.current_matrix().push())
    }

    /// glPopMatrix.
    ///
    /// ```
    /// # use glam::{Mat4, Vec3};
    /// # use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.pop_matrix(), Err(GlError::StackUnderflow));
    /// ctx.push_matrix().unwrap();
    /// ctx.translate(Vec3::X).unwrap();
    /// ctx.pop_matrix().unwrap();
    /// assert_eq!(*ctx.state().matrices.modelview.top(), Mat4::IDENTITY);
    /// ```
    ///
    /// # Errors
    /// GL_STACK_UNDERFLOW when the current stack holds one matrix; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn pop_matrix(&mut self) -> Result<(), GlError> {
        self.command(|c| c.state.current_matrix().pop())
    }

    /// glTranslate.
    ///
    /// ```
    /// use glam::{Vec3, Vec4};
    /// use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.translate(Vec3::new(1.0, 2.0, 3.0)).unwrap();
    /// let m = *ctx.state().matrices.modelview.top();
    /// assert_eq!(m * Vec4::W, Vec4::new(1.0, 2.0, 3.0, 1.0));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn translate(&mut self, v: impl Into<DVec3>) -> Result<(), GlError> {
        let v = v.into();
        let s = v.as_vec3();
        // The f64 copy changes as the f32 matrix does: only the last column (no inf · 0 from a full product).
        self.edit_matrix(
            |m| matrix::translate(m, s.x, s.y, s.z),
            |m| m.w_axis += m.x_axis * v.x + m.y_axis * v.y + m.z_axis * v.z,
        )
    }

    /// glScale.
    ///
    /// ```
    /// # use glam::{Vec3, Vec4};
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.scale(Vec3::new(2.0, 3.0, 4.0)).unwrap();
    /// let m = *ctx.state().matrices.modelview.top();
    /// assert_eq!(m * Vec4::ONE, Vec4::new(2.0, 3.0, 4.0, 1.0));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn scale(&mut self, v: impl Into<DVec3>) -> Result<(), GlError> {
        let v = v.into();
        let s = v.as_vec3();
        // Column by column, as the f32 matrix.
        self.edit_matrix(
            |m| matrix::scale(m, s.x, s.y, s.z),
            |m| (m.x_axis, m.y_axis, m.z_axis) = (m.x_axis * v.x, m.y_axis * v.y, m.z_axis * v.z),
        )
    }

    /// glRotate: `angle` degrees about `axis`.
    ///
    /// ```
    /// use glam::{Vec3, Vec4};
    /// use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.rotate(90.0, Vec3::Z).unwrap();
    /// let p = *ctx.state().matrices.modelview.top() * Vec4::X;
    /// // cos 90° in f32 is -4.37e-8, as in Mesa.
    /// assert!(p.x.abs() < 1e-7 && p.y == 1.0);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn rotate(&mut self, angle: impl Into<f64>, axis: impl Into<DVec3>) -> Result<(), GlError> {
        let (angle64, axis64) = (angle.into(), axis.into());
        let (angle, axis) = (angle64 as f32, axis64.as_vec3());
        self.command(|c| {
            if angle != 0.0 {
                c.mult_affine(matrix::rotate(angle, axis.x, axis.y, axis.z), || matrix::rotate64(angle64, axis64));
            }
            Ok(())
        })
    }

    /// glOrtho. The arguments are cast to f32 before they are checked, as Mesa does.
    ///
    /// ```
    /// use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// // 1 and 1 + 1e-9 are the same float: an empty box.
    /// assert_eq!(ctx.ortho(1.0, 1.0 + 1e-9, 0.0, 1.0, 0.0, 1.0), Err(GlError::InvalidValue));
    /// assert_eq!(ctx.get_error(), Some(GlError::InvalidValue));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE when left == right, bottom == top or near == far (after the cast; under
    /// `Precision::Double`, as given); GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Result<(), GlError> {
        let exact = || DMat4::orthographic_rh_gl(l, r, b, t, n, f);
        // Under Precision::Double the planes are checked as given (a box 1e8 from the origin is not empty).
        let invalid64 = matrix::ortho_invalid([l, r, b, t, n, f]);
        let (l, r, b, t, n, f) = (l as f32, r as f32, b as f32, t as f32, n as f32, f as f32);
        self.command(|c| {
            let invalid = match c.precision {
                Precision::Single => matrix::ortho_invalid([l, r, b, t, n, f]),
                Precision::Double => invalid64,
            };
            if invalid {
                return Err(GlError::InvalidValue);
            }
            c.mult_affine(matrix::ortho(l, r, b, t, n, f), exact);
            Ok(())
        })
    }

    /// glFrustum. The arguments are cast to f32 before they are checked, as Mesa does.
    ///
    /// ```
    /// use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0), Err(GlError::InvalidValue));
    /// ctx.frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0).unwrap();
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE when near <= 0, far <= 0, left == right, bottom == top or near == far (after the cast;
    /// under `Precision::Double`, as given); GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Result<(), GlError> {
        let exact = DMat4::frustum_rh_gl(l, r, b, t, n, f);
        let invalid64 = matrix::frustum_invalid([l, r, b, t, n, f]);
        let (l, r, b, t, n, f) = (l as f32, r as f32, b as f32, t as f32, n as f32, f as f32);
        self.command(|c| {
            let invalid = match c.precision {
                Precision::Single => matrix::frustum_invalid([l, r, b, t, n, f]),
                Precision::Double => invalid64,
            };
            if invalid {
                return Err(GlError::InvalidValue);
            }
            let stack = c.state.current_matrix();
            *stack.top_mut() = matrix::mul(stack.top(), &matrix::frustum(l, r, b, t, n, f));
            stack.edit64(|m| *m *= exact);
            stack.touched(true);
            Ok(())
        })
    }

    // ----- viewport and depth range (GL 1.5 §2.11.1) -------------------------------------------------------------

    /// glViewport: position clamped to [-32768, 32767], size to GL_MAX_VIEWPORT_DIMS.
    ///
    /// ```
    /// use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.viewport(100_000, -100_000, 8, 8).unwrap();
    /// let v = ctx.state().viewport.viewport;
    /// assert_eq!((v.x, v.y), (32767, -32768)); // clamped as Mesa
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE for a negative width or height; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32) -> Result<(), GlError> {
        self.command(|c| {
            c.state.viewport.viewport = Viewport::new(x, y, width, height)?;
            Ok(())
        })
    }

    /// glDepthRange: both values clamped to [0, 1]; NaN is stored as 0, as in Mesa.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.depth_range(0.25, 2.0).unwrap();
    /// assert_eq!(ctx.state().viewport.depth_range, [0.25, 1.0]);
    /// ctx.depth_range(-1.0, f64::NAN).unwrap();
    /// assert_eq!(ctx.state().viewport.depth_range, [0.0, 0.0]);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn depth_range(&mut self, near: f64, far: f64) -> Result<(), GlError> {
        self.command(|c| {
            c.state.viewport.depth_range = [clamp01(near) as f32, clamp01(far) as f32];
            Ok(())
        })
    }

    /// glScissor.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Capability, ClearMask, Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 4, 4);
    /// assert_eq!(ctx.scissor(0, 0, -1, 2), Err(GlError::InvalidValue));
    /// ctx.scissor(0, 0, 2, 2).unwrap();
    /// ctx.set_enabled(Capability::ScissorTest, true).unwrap();
    /// ctx.clear_color(Vec4::ONE).unwrap();
    /// ctx.clear(ClearMask::COLOR).unwrap();
    /// let fb = ctx.framebuffer();
    /// assert_eq!((fb.color[1 * 4 + 1], fb.color[2 * 4 + 2]), ([255; 4], [0; 4]));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE for a negative width or height; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32) -> Result<(), GlError> {
        self.command(|c| {
            if width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            c.state.scissor.scissor_box = Scissor { x, y, width, height };
            Ok(())
        })
    }

    // ----- primitives (GL 1.5 §2.6) -----------------------------------------------------------------------------

    /// glBegin.
    ///
    /// ```
    /// use glam::Vec4;
    /// use softgl::{Context, ContextConfig, GlError, Primitive};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.begin(Primitive::Points).unwrap();
    /// assert_eq!(ctx.begin(Primitive::Lines), Err(GlError::InvalidOperation)); // nested
    /// ctx.color(Vec4::new(0.0, 1.0, 0.0, 1.0));
    /// ctx.vertex(Vec4::new(0.0, 0.0, 0.0, 1.0));
    /// ctx.end().unwrap();
    /// assert_eq!(ctx.framebuffer().color[4 * 8 + 4], [0, 255, 0, 255]);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION when a glBegin is already open (the open primitive continues).
    pub fn begin(&mut self, mode: Primitive) -> Result<(), GlError> {
        if self.begin.is_some() {
            return self.record(Err(GlError::InvalidOperation));
        }
        self.begin = Some(mode);
        self.start_batch();
        Ok(())
    }

    /// glEnd: draws the primitive. Vertices that do not complete a primitive are dropped without error.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Context, ContextConfig, GlError, Primitive};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.end(), Err(GlError::InvalidOperation)); // no glBegin
    /// ctx.begin(Primitive::Triangles).unwrap();
    /// ctx.vertex(Vec4::new(-1.0, -1.0, 0.0, 1.0));
    /// ctx.vertex(Vec4::new(1.0, -1.0, 0.0, 1.0)); // two vertices: no triangle
    /// ctx.end().unwrap();
    /// assert!(ctx.framebuffer().color.iter().all(|&p| p == [0; 4]));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION without an open glBegin.
    pub fn end(&mut self) -> Result<(), GlError> {
        let Some(mode) = self.begin.take() else {
            return self.record(Err(GlError::InvalidOperation));
        };
        self.draw(mode);
        self.start_batch();
        Ok(())
    }

    /// Empties the vertex batch; the next one starts with the current materials.
    fn start_batch(&mut self) {
        self.verts.clear();
        self.verts64.clear();
        self.events.clear();
        self.batch_materials = self.state.lighting.materials;
    }

    fn draw(&mut self, mode: Primitive) {
        if self.verts.is_empty() {
            return;
        }
        if self.plan.is_none() {
            // Mesa analyses the modelview when it validates state for a draw.
            self.state.matrices.modelview.analyse();
            self.plan = Some(Plan::build(&self.state, &self.fb));
        }
        // Small batches wait in a queue and are drawn together on all cores (`draw_queued`); a large one is drawn
        // at once, after the queue, with its own work spread across cores.
        if self.verts.len() < QUEUE_BELOW {
            let (verts, out) = self.spare.pop().unwrap_or_default();
            let q = pipeline::Queued {
                plan: self.plan.clone().expect("built above"),
                mode,
                verts: std::mem::replace(&mut self.verts, verts),
                verts64: std::mem::take(&mut self.verts64),
                materials: self.batch_materials,
                events: std::mem::take(&mut self.events),
                out,
            };
            self.queued += q.verts.len();
            self.queue.push(q);
            if self.queued >= QUEUE_MAX {
                self.draw_queue();
            }
            return;
        }
        self.draw_queue();
        let plan = self.plan.as_ref().expect("built above");
        let batch = Batch {
            mode,
            verts: &self.verts,
            verts64: &self.verts64,
            materials: &self.batch_materials,
            events: &self.events,
        };
        pipeline::draw(plan, batch, &mut self.scratch);
        if self.scratch.bins.full() {
            self.flush_raster();
        }
    }

    /// glVertex: a vertex with the current colour and normal. Outside glBegin/glEnd it does nothing (as Mesa).
    /// The position is rounded to f32 as in Mesa, and also kept as given under `Precision::Double`.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Context, ContextConfig, Primitive};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// let centre = Vec4::new(0.125, 0.125, 0.0, 1.0); // the centre of pixel (4, 4)
    /// ctx.vertex(centre); // outside glBegin/glEnd: ignored
    /// assert_eq!(ctx.framebuffer().color[4 * 8 + 4], [0; 4]);
    /// ctx.begin(Primitive::Points).unwrap();
    /// ctx.vertex(centre);
    /// ctx.end().unwrap();
    /// assert_eq!(ctx.framebuffer().color[4 * 8 + 4], [255; 4]);
    /// ```
    pub fn vertex(&mut self, object: impl Into<DVec4>) {
        let Some(mode) = self.begin else { return };
        let object = object.into();
        let cur = &self.state.current;
        self.verts.push(Vertex { object: object.as_vec4(), color: cur.color, normal: cur.normal, edge: cur.edge_flag });
        if self.precision == Precision::Double {
            self.verts64.push(object);
        }
        if self.verts.len() >= BATCH
            && matches!(mode, Primitive::Points | Primitive::Lines | Primitive::Triangles | Primitive::Quads)
        {
            self.draw(mode);
            self.start_batch();
        }
    }

    /// Appends vertex records made elsewhere (a display list's vertex block) to the open primitive, as that many
    /// `vertex` calls would: independent primitives are drawn every `BATCH` vertices. `pos64` holds their
    /// positions as given.
    pub(crate) fn append_vertices(&mut self, verts: &[Vertex], pos64: &[DVec4]) {
        let Some(mode) = self.begin else { return };
        let independent =
            matches!(mode, Primitive::Points | Primitive::Lines | Primitive::Triangles | Primitive::Quads);
        let (mut rest, mut rest64) = (verts, pos64);
        while !rest.is_empty() {
            let n = if independent { (BATCH - self.verts.len().min(BATCH)).max(1).min(rest.len()) } else { rest.len() };
            self.verts.extend_from_slice(&rest[..n]);
            if self.precision == Precision::Double {
                self.verts64.extend_from_slice(&rest64[..n]);
            }
            (rest, rest64) = (&rest[n..], &rest64[n..]);
            if independent && self.verts.len() >= BATCH {
                self.draw(mode);
                self.start_batch();
            }
        }
    }

    /// glColor: sets the current colour (stored unclamped). With GL_COLOR_MATERIAL enabled the tracked material
    /// attributes follow it.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Capability, Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.color(Vec4::new(2.0, -1.0, 0.5, 1.0));
    /// assert_eq!(ctx.state().current.color, Vec4::new(2.0, -1.0, 0.5, 1.0)); // not clamped
    /// ctx.set_enabled(Capability::ColorMaterial, true).unwrap();
    /// ctx.color(Vec4::new(0.0, 1.0, 0.0, 1.0));
    /// // The default colour material tracks ambient and diffuse of both faces.
    /// assert_eq!(ctx.state().lighting.materials[1].diffuse, Vec4::new(0.0, 1.0, 0.0, 1.0));
    /// ```
    pub fn color(&mut self, c: Vec4) {
        self.state.current.color = c;
        let l = &mut self.state.lighting;
        if l.color_material.enabled {
            l.color_material.track(c, &mut l.materials);
        }
    }

    /// glNormal: sets the current normal (stored as given, not normalized).
    ///
    /// ```
    /// # use glam::Vec3;
    /// # use softgl::{Context, ContextConfig, enums::GL_CURRENT_NORMAL};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.normal(Vec3::new(0.0, 3.0, 4.0));
    /// let n: Vec<f32> = ctx.get(GL_CURRENT_NORMAL).unwrap().floats().collect();
    /// assert_eq!(n, vec![0.0, 3.0, 4.0]); // not normalized
    /// ```
    pub fn normal(&mut self, n: Vec3) {
        self.state.current.normal = n;
    }

    /// glEdgeFlag: sets the current edge flag, which the following vertices of independent triangles, quads and
    /// polygons carry: an edge that starts at a vertex whose flag is false is not drawn in glPolygonMode GL_LINE,
    /// nor is the vertex in GL_POINT (GL 1.5 §2.6.2, §3.5.4). Strips and fans ignore it.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, enums::GL_EDGE_FLAG};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.edge_flag(false);
    /// assert_eq!(ctx.get(GL_EDGE_FLAG).unwrap().booleans().next(), Some(false));
    /// ```
    pub fn edge_flag(&mut self, flag: bool) {
        self.state.current.edge_flag = flag;
    }

    /// glRect: the rectangle with corners (x1, y1) and (x2, y2) at z = 0, drawn as Mesa draws it: glBegin(GL_QUADS)
    /// with (x1, y1), (x2, y1), (x2, y2), (x1, y2) (GL 1.5 §2.10), so the winding follows the corners' order.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.rect([-1.0, -1.0, 0.0, 0.0]).unwrap(); // the lower-left quarter
    /// let fb = ctx.framebuffer();
    /// assert_eq!((fb.color[0], fb.color[7 * 8 + 7]), ([255; 4], [0; 4]));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn rect(&mut self, [x1, y1, x2, y2]: [f64; 4]) -> Result<(), GlError> {
        self.begin(Primitive::Quads)?;
        for (x, y) in [(x1, y1), (x2, y1), (x2, y2), (x1, y2)] {
            self.vertex(DVec4::new(x, y, 0.0, 1.0));
        }
        self.end()
    }

    // ----- framebuffer operations (GL 1.5 §4.2) ------------------------------------------------------------------

    /// glClear: clears the colour buffer and/or the depth buffer inside the scissor box when it is enabled,
    /// honouring glColorMask and glDepthMask. Stencil and accumulation bits are accepted and do nothing, since
    /// softgl has neither buffer yet.
    ///
    /// ```
    /// use softgl::{ClearMask, Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 4, 4);
    /// ctx.clear_color(glam::Vec4::new(1.0, 0.5, 0.0, 1.0)).unwrap();
    /// ctx.clear(ClearMask::COLOR | ClearMask::DEPTH).unwrap();
    /// assert_eq!(ctx.framebuffer().color[0], [255, 128, 0, 255]);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn clear(&mut self, mask: ClearMask) -> Result<(), GlError> {
        self.query(|_| Ok(()))?;
        self.flush_raster();
        let s = &self.state;
        let (w, h) = (self.fb.width() as i32, self.fb.height() as i32);
        let mut rect = [0, 0, w, h];
        if s.scissor.test {
            let sc = s.scissor.scissor_box;
            rect =
                [sc.x.max(0), sc.y.max(0), sc.x.saturating_add(sc.width).min(w), sc.y.saturating_add(sc.height).min(h)];
        }
        if rect[0] >= rect[2] || rect[1] >= rect[3] {
            return Ok(());
        }
        let rect = rect.map(|v| v as usize);
        let color = mask
            .contains(ClearMask::COLOR)
            .then(|| (pipeline::fragment::to_unorm8(s.color_buffer.clear_value), s.color_buffer.writemask));
        let max = self.fb.depth_max();
        let depth = (mask.contains(ClearMask::DEPTH) && s.depth.writemask)
            .then(|| pipeline::fragment::depth_to_fixed(s.depth.clear_value as f32, max));
        self.fb.clear(rect, color, depth);
        Ok(())
    }

    /// glClearColor: each component clamped to [0, 1] (NaN becomes 0).
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.clear_color(Vec4::new(2.0, -1.0, f32::NAN, 0.5)).unwrap();
    /// assert_eq!(ctx.state().color_buffer.clear_value, Vec4::new(1.0, 0.0, 0.0, 0.5));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn clear_color(&mut self, c: Vec4) -> Result<(), GlError> {
        self.command(|ctx| {
            ctx.state.color_buffer.clear_value = Vec4::from_array(c.to_array().map(|v| clamp01(v as f64) as f32));
            Ok(())
        })
    }

    /// glClearDepth, clamped to [0, 1].
    ///
    /// ```
    /// # use softgl::{ClearMask, Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 4, 4);
    /// ctx.clear(ClearMask::DEPTH).unwrap(); // the initial clear depth is 1
    /// assert_eq!(ctx.framebuffer().depth[0], 0xFF_FFFF);
    /// ctx.clear_depth(-3.0).unwrap(); // clamped to 0
    /// ctx.clear(ClearMask::DEPTH).unwrap();
    /// assert_eq!(ctx.framebuffer().depth[0], 0);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn clear_depth(&mut self, d: f64) -> Result<(), GlError> {
        self.command(|c| {
            c.state.depth.clear_value = clamp01(d);
            Ok(())
        })
    }

    // ----- enables and raster state -------------------------------------------------------------------------------

    /// glEnable / glDisable.
    ///
    /// ```
    /// use softgl::{Capability, Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.set_enabled(Capability::Light(3), true).unwrap();
    /// assert!(ctx.is_enabled(Capability::Light(3)).unwrap());
    /// // A light past GL_MAX_LIGHTS is GL_INVALID_ENUM, as GL_LIGHT0 + 8 is from C.
    /// assert_eq!(ctx.set_enabled(Capability::Light(8), true), Err(softgl::GlError::InvalidEnum));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for `Capability::Light(i)` with i ≥ GL_MAX_LIGHTS; GL_INVALID_OPERATION between glBegin and
    /// glEnd.
    pub fn set_enabled(&mut self, cap: Capability, on: bool) -> Result<(), GlError> {
        // Enabling colour material copies the current colour into the tracked attributes at once.
        self.command(|c| c.state.set_enabled(cap, on))
    }

    /// glIsEnabled.
    ///
    /// ```
    /// # use softgl::{Capability, Context, ContextConfig, GlError, Primitive};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.is_enabled(Capability::Dither), Ok(true)); // on by default
    /// assert_eq!(ctx.is_enabled(Capability::DepthTest), Ok(false));
    /// ctx.begin(Primitive::Points).unwrap();
    /// assert_eq!(ctx.is_enabled(Capability::Dither), Err(GlError::InvalidOperation));
    /// ctx.end().unwrap();
    /// assert_eq!(ctx.is_enabled(Capability::Light(9)), Err(GlError::InvalidEnum));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a light past GL_MAX_LIGHTS; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn is_enabled(&mut self, cap: Capability) -> Result<bool, GlError> {
        self.query(|c| c.state.is_enabled(cap).ok_or(GlError::InvalidEnum))
    }

    /// glDepthFunc.
    ///
    /// ```
    /// use softgl::{Capability, CompareFunc, Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.set_enabled(Capability::DepthTest, true).unwrap();
    /// ctx.depth_func(CompareFunc::LessEqual).unwrap();
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn depth_func(&mut self, f: CompareFunc) -> Result<(), GlError> {
        self.command(|c| {
            c.state.depth.func = f;
            Ok(())
        })
    }

    /// glDepthMask.
    ///
    /// ```
    /// # use softgl::{ClearMask, Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 4, 4);
    /// ctx.depth_mask(false).unwrap();
    /// ctx.clear(ClearMask::DEPTH).unwrap(); // writes no depth
    /// assert_eq!(ctx.framebuffer().depth[0], 0);
    /// ctx.depth_mask(true).unwrap();
    /// ctx.clear(ClearMask::DEPTH).unwrap();
    /// assert_eq!(ctx.framebuffer().depth[0], 0xFF_FFFF);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn depth_mask(&mut self, write: bool) -> Result<(), GlError> {
        self.command(|c| {
            c.state.depth.writemask = write;
            Ok(())
        })
    }

    /// glColorMask.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{ClearMask, Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 4, 4);
    /// ctx.color_mask([true, false, true, true]).unwrap();
    /// ctx.clear_color(Vec4::ONE).unwrap();
    /// ctx.clear(ClearMask::COLOR).unwrap();
    /// assert_eq!(ctx.framebuffer().color[0], [255, 0, 255, 255]);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn color_mask(&mut self, mask: [bool; 4]) -> Result<(), GlError> {
        self.command(|c| {
            c.state.color_buffer.writemask = mask;
            Ok(())
        })
    }

    /// glCullFace.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Capability, Context, ContextConfig, Face, Primitive};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.set_enabled(Capability::CullFace, true).unwrap();
    /// ctx.cull_face(Face::Front).unwrap();
    /// ctx.begin(Primitive::Triangles).unwrap();
    /// for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (0.0, 1.0)] {
    ///     ctx.vertex(Vec4::new(x, y, 0.0, 1.0)); // counter-clockwise: front-facing
    /// }
    /// ctx.end().unwrap();
    /// assert_eq!(ctx.framebuffer().color[4 * 8 + 4], [0; 4]); // culled
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn cull_face(&mut self, face: Face) -> Result<(), GlError> {
        self.command(|c| {
            c.state.polygon.cull_face_mode = face;
            Ok(())
        })
    }

    /// glFrontFace.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Capability, Context, ContextConfig, FrontFace, Primitive};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.set_enabled(Capability::CullFace, true).unwrap(); // culls back faces
    /// ctx.front_face(FrontFace::Clockwise).unwrap();
    /// ctx.begin(Primitive::Triangles).unwrap();
    /// for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (0.0, 1.0)] {
    ///     ctx.vertex(Vec4::new(x, y, 0.0, 1.0)); // counter-clockwise: now a back face
    /// }
    /// ctx.end().unwrap();
    /// assert_eq!(ctx.framebuffer().color[4 * 8 + 4], [0; 4]); // culled
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn front_face(&mut self, dir: FrontFace) -> Result<(), GlError> {
        self.command(|c| {
            c.state.polygon.front_face = dir;
            Ok(())
        })
    }

    /// glShadeModel.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Context, ContextConfig, Primitive, ShadeModel};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.shade_model(ShadeModel::Flat).unwrap();
    /// ctx.begin(Primitive::Triangles).unwrap();
    /// let (r, g, b) = (Vec4::new(1.0, 0.0, 0.0, 1.0), Vec4::new(0.0, 1.0, 0.0, 1.0), Vec4::new(0.0, 0.0, 1.0, 1.0));
    /// for (x, y, c) in [(-1.0, -1.0, r), (1.0, -1.0, g), (0.0, 1.0, b)] {
    ///     ctx.color(c);
    ///     ctx.vertex(Vec4::new(x, y, 0.0, 1.0));
    /// }
    /// ctx.end().unwrap();
    /// assert_eq!(ctx.framebuffer().color[4 * 8 + 4], [0, 0, 255, 255]); // the last vertex's colour
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd (even when the mode is unchanged).
    pub fn shade_model(&mut self, m: ShadeModel) -> Result<(), GlError> {
        self.command(|c| {
            c.state.lighting.shade_model = m;
            Ok(())
        })
    }

    /// glPolygonMode.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, Face, PolygonMode};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.polygon_mode(Face::Back, PolygonMode::Line).unwrap();
    /// assert_eq!(ctx.state().polygon.polygon_mode, [PolygonMode::Fill, PolygonMode::Line]); // [front, back]
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn polygon_mode(&mut self, face: Face, mode: PolygonMode) -> Result<(), GlError> {
        self.command(|c| {
            if face != Face::Back {
                c.state.polygon.polygon_mode[0] = mode;
            }
            if face != Face::Front {
                c.state.polygon.polygon_mode[1] = mode;
            }
            Ok(())
        })
    }

    /// glPointSize.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Context, ContextConfig, GlError, Primitive};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.point_size(0.0), Err(GlError::InvalidValue));
    /// ctx.point_size(3.0).unwrap();
    /// ctx.begin(Primitive::Points).unwrap();
    /// ctx.vertex(Vec4::new(0.125, 0.125, 0.0, 1.0)); // the centre of pixel (4, 4)
    /// ctx.end().unwrap();
    /// let fb = ctx.framebuffer();
    /// assert_eq!((fb.color[3 * 8 + 3], fb.color[5 * 8 + 5], fb.color[6 * 8 + 6]), ([255; 4], [255; 4], [0; 4]));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE when size <= 0; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn point_size(&mut self, size: f32) -> Result<(), GlError> {
        self.command(|c| {
            if size <= 0.0 {
                return Err(GlError::InvalidValue);
            }
            c.state.point.size = size;
            Ok(())
        })
    }

    /// glLineWidth.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError, enums::GL_LINE_WIDTH};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.line_width(-1.0), Err(GlError::InvalidValue));
    /// ctx.line_width(2.5).unwrap();
    /// assert_eq!(ctx.get(GL_LINE_WIDTH).unwrap().floats().next(), Some(2.5));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE when width <= 0; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn line_width(&mut self, width: f32) -> Result<(), GlError> {
        self.command(|c| {
            if width <= 0.0 {
                return Err(GlError::InvalidValue);
            }
            c.state.line.width = width;
            Ok(())
        })
    }

    /// glHint.
    ///
    /// ```
    /// # use softgl::enums::{GL_NICEST, GL_PERSPECTIVE_CORRECTION_HINT};
    /// # use softgl::{Context, ContextConfig, HintMode, HintTarget};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.hint(HintTarget::PerspectiveCorrection, HintMode::Nicest).unwrap();
    /// let v = ctx.get(GL_PERSPECTIVE_CORRECTION_HINT).unwrap();
    /// assert_eq!(v.integers().next(), Some(GL_NICEST as i32));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn hint(&mut self, target: HintTarget, mode: HintMode) -> Result<(), GlError> {
        self.command(|c| {
            *c.state.hint.get_mut(target) = mode;
            Ok(())
        })
    }

    /// glPixelStore: sets the pack (GL_PACK_*) or unpack (GL_UNPACK_*) parameter `pname`.
    ///
    /// ```
    /// # use softgl::enums::{GL_PACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH};
    /// # use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.pixel_store(GL_PACK_ALIGNMENT, 3), Err(GlError::InvalidValue));
    /// ctx.pixel_store(GL_PACK_ALIGNMENT, 1).unwrap();
    /// ctx.pixel_store(GL_UNPACK_ROW_LENGTH, 16).unwrap();
    /// assert_eq!((ctx.state().pixel_store.pack.alignment, ctx.state().pixel_store.unpack.row_length), (1, 16));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for an unknown pname; GL_INVALID_VALUE for a negative value or an alignment other than
    /// 1, 2, 4, 8; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn pixel_store(&mut self, pname: u32, value: i32) -> Result<(), GlError> {
        self.command(|c| {
            let (store, which) = match pname {
                GL_PACK_ALIGNMENT | GL_PACK_ROW_LENGTH | GL_PACK_SKIP_PIXELS | GL_PACK_SKIP_ROWS
                | GL_PACK_SWAP_BYTES | GL_PACK_LSB_FIRST => (&mut c.state.pixel_store.pack, pname - 0x0D00),
                GL_UNPACK_ALIGNMENT
                | GL_UNPACK_ROW_LENGTH
                | GL_UNPACK_SKIP_PIXELS
                | GL_UNPACK_SKIP_ROWS
                | GL_UNPACK_SWAP_BYTES
                | GL_UNPACK_LSB_FIRST => (&mut c.state.pixel_store.unpack, pname - 0x0CF0),
                _ => return Err(GlError::InvalidEnum),
            };
            // `which` is the pname's offset within its group: 0 swap, 1 lsb, 2 row length, 3 skip rows,
            // 4 skip pixels, 5 alignment.
            match which {
                0 => store.swap_bytes = value != 0,
                1 => store.lsb_first = value != 0,
                5 if matches!(value, 1 | 2 | 4 | 8) => store.alignment = value,
                5 => return Err(GlError::InvalidValue),
                _ if value < 0 => return Err(GlError::InvalidValue),
                2 => store.row_length = value,
                3 => store.skip_rows = value,
                _ => store.skip_pixels = value,
            }
            Ok(())
        })
    }

    /// glFlush / glFinish: softgl renders synchronously, so there is nothing left to do in the core; the C layer
    /// copies the colour buffer to the caller's buffer.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError, Primitive};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.finish().unwrap();
    /// ctx.begin(Primitive::Points).unwrap();
    /// assert_eq!(ctx.finish(), Err(GlError::InvalidOperation));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn finish(&mut self) -> Result<(), GlError> {
        self.query(|_| Ok(()))
    }

    /// glReadPixels into `out`, laid out by the pack parameters (`pack_size` gives the bytes needed).
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::enums::{GL_RGBA, GL_UNSIGNED_BYTE};
    /// # use softgl::{ClearMask, Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 4, 4);
    /// ctx.clear_color(Vec4::new(1.0, 0.0, 0.0, 1.0)).unwrap();
    /// ctx.clear(ClearMask::COLOR).unwrap();
    /// let mut px = [0u8; 4];
    /// ctx.read_pixels(2, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &mut px).unwrap();
    /// assert_eq!(px, [255, 0, 0, 255]);
    /// assert_eq!(ctx.read_pixels(0, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, &mut px), Err(GlError::InvalidValue));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE for a negative size; GL_INVALID_ENUM for an unknown format or type; GL_INVALID_OPERATION
    /// for GL_DEPTH_COMPONENT without a depth buffer, or between glBegin and glEnd. GL_INVALID_VALUE also when
    /// `out` is shorter than `pack_size` says (a caller bug the C API cannot see).
    #[allow(clippy::too_many_arguments)]
    pub fn read_pixels(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        format: u32,
        ty: u32,
        out: &mut [u8],
    ) -> Result<(), GlError> {
        if self.begin.is_none() {
            self.flush_raster();
        }
        self.query(|c| {
            let layout = crate::readback::PackLayout::new(&c.state.pixel_store.pack, width, height, format, ty)?;
            if format == GL_DEPTH_COMPONENT && c.fb.depth_bits() == 0 {
                return Err(GlError::InvalidOperation);
            }
            if out.len() < layout.size() {
                return Err(GlError::InvalidValue);
            }
            crate::readback::read(&c.fb, &layout, x, y, out);
            Ok(())
        })
    }

    /// The bytes glReadPixels writes for these arguments under the current pack parameters.
    ///
    /// ```
    /// # use softgl::enums::{GL_PACK_ALIGNMENT, GL_RGB, GL_UNSIGNED_BYTE};
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// // Rows of 3 RGB pixels (9 bytes) start 4-byte aligned: 12 + 9 bytes.
    /// assert_eq!(ctx.pack_size(3, 2, GL_RGB, GL_UNSIGNED_BYTE), Ok(21));
    /// ctx.pixel_store(GL_PACK_ALIGNMENT, 1).unwrap();
    /// assert_eq!(ctx.pack_size(3, 2, GL_RGB, GL_UNSIGNED_BYTE), Ok(18));
    /// ```
    ///
    /// # Errors
    /// As `read_pixels` for the size, format and type.
    pub fn pack_size(&self, width: i32, height: i32, format: u32, ty: u32) -> Result<usize, GlError> {
        crate::readback::PackLayout::new(&self.state.pixel_store.pack, width, height, format, ty).map(|l| l.size())
    }

    // ----- lighting (GL 1.5 §2.14) -------------------------------------------------------------------------------

    /// glLight: sets a parameter of light `light` (0-based). Positions are transformed by the current modelview
    /// (w included), spot directions by its upper 3×3, and stored in eye coordinates.
    ///
    /// ```
    /// use glam::{Vec3, Vec4};
    /// use softgl::state::lighting::LightParam;
    /// use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.translate(Vec3::new(0.0, 0.0, -5.0)).unwrap();
    /// // The position is moved to eye coordinates by the modelview current now.
    /// ctx.light(0, LightParam::Position(Vec4::new(1.0, 2.0, 3.0, 1.0))).unwrap();
    /// assert_eq!(ctx.state().lighting.lights[0].position, Vec4::new(1.0, 2.0, -2.0, 1.0));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a light ≥ GL_MAX_LIGHTS; GL_INVALID_OPERATION between glBegin and glEnd. (Range errors
    /// come from `LightParam::decode`.)
    pub fn light(&mut self, light: usize, param: LightParam) -> Result<(), GlError> {
        self.command(|c| {
            if light >= MAX_LIGHTS {
                return Err(GlError::InvalidEnum);
            }
            let mv = *c.state.matrices.modelview.top();
            // Under Precision::Double the f64 modelview moves positions, rounded to f32 once.
            let mv64 = c.state.matrices.modelview.top64().copied();
            let to_eye = |p: Vec4| match mv64 {
                Some(m) => (m * p.as_dvec4()).as_vec4(),
                None => pipeline::transform::transform_point(&mv, p),
            };
            let l = &mut c.state.lighting.lights[light];
            match param {
                LightParam::Ambient(v) => l.ambient = v,
                LightParam::Diffuse(v) => l.diffuse = v,
                LightParam::Specular(v) => l.specular = v,
                LightParam::Position(p) => l.position = to_eye(p),
                LightParam::SpotDirection(d) => l.spot_direction = to_eye(d.extend(0.0)).truncate(),
                // Mesa keeps the old value when the new one compares equal, so −0 over +0 stays +0.
                LightParam::SpotExponent(e) if e.get() != l.spot_exponent => l.spot_exponent = e.get(),
                LightParam::SpotCutoff(c) if c.get() != l.spot_cutoff => l.spot_cutoff = c.get(),
                LightParam::SpotExponent(_) | LightParam::SpotCutoff(_) => {}
                LightParam::ConstantAttenuation(k) => l.attenuation[0] = k,
                LightParam::LinearAttenuation(k) => l.attenuation[1] = k,
                LightParam::QuadraticAttenuation(k) => l.attenuation[2] = k,
            }
            Ok(())
        })
    }

    /// glMaterial: sets a material attribute of `face`. Allowed between glBegin and glEnd, where it takes effect
    /// from the next vertex. An attribute that GL_COLOR_MATERIAL currently tracks is left alone, as Mesa does.
    ///
    /// ```
    /// use glam::Vec4;
    /// use softgl::state::lighting::{Exponent, MaterialParam};
    /// use softgl::{Context, ContextConfig, Face};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.material(Face::FrontAndBack, MaterialParam::Diffuse(Vec4::new(1.0, 0.0, 0.0, 1.0)));
    /// ctx.material(Face::Front, MaterialParam::Shininess(Exponent::new(32.0).unwrap()));
    /// assert_eq!(ctx.state().lighting.materials[1].diffuse, Vec4::new(1.0, 0.0, 0.0, 1.0));
    /// assert_eq!(ctx.state().lighting.materials[1].shininess, 0.0);
    /// ```
    pub fn material(&mut self, face: Face, param: MaterialParam) {
        let l = &mut self.state.lighting;
        let mut which = faces(face);
        for (f, w) in which.iter_mut().enumerate() {
            if *w && l.color_material.overrides(f, &param) {
                *w = false;
            }
            if *w {
                param.apply(&mut l.materials[f]);
            }
        }
        if self.begin.is_some() && which != [false; 2] {
            self.events.push(MaterialEvent { at: self.verts.len() as u32, faces: which, param });
        }
    }

    /// glLightModel.
    ///
    /// ```
    /// use softgl::state::lighting::LightModelParam;
    /// use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.light_model(LightModelParam::TwoSide(true)).unwrap();
    /// ctx.light_model(LightModelParam::SeparateSpecular(true)).unwrap();
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn light_model(&mut self, param: LightModelParam) -> Result<(), GlError> {
        self.command(|c| {
            let m = &mut c.state.lighting.model;
            match param {
                LightModelParam::Ambient(v) => m.ambient = v,
                LightModelParam::LocalViewer(b) => m.local_viewer = b,
                LightModelParam::TwoSide(b) => m.two_side = b,
                LightModelParam::SeparateSpecular(b) => m.separate_specular = b,
            }
            Ok(())
        })
    }

    /// glColorMaterial: which faces and attribute follow the current colour. While GL_COLOR_MATERIAL is enabled
    /// the newly tracked attributes take the current colour at once.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::state::lighting::ColorMaterialMode;
    /// # use softgl::{Capability, Context, ContextConfig, Face};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// let red = Vec4::new(1.0, 0.0, 0.0, 1.0);
    /// ctx.color(red);
    /// ctx.set_enabled(Capability::ColorMaterial, true).unwrap();
    /// ctx.color_material(Face::Front, ColorMaterialMode::Emission).unwrap();
    /// let m = &ctx.state().lighting.materials;
    /// assert_eq!((m[0].emission, m[1].emission), (red, Vec4::W)); // the front face only
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn color_material(&mut self, face: Face, mode: ColorMaterialMode) -> Result<(), GlError> {
        self.command(|c| {
            let l = &mut c.state.lighting;
            l.color_material.face = face;
            l.color_material.mode = mode;
            if l.color_material.enabled {
                l.color_material.track(c.state.current.color, &mut l.materials);
            }
            Ok(())
        })
    }

    /// glGetLight: the value of `pname` for light `light` (position and spot direction in eye coordinates).
    ///
    /// ```
    /// # use softgl::enums::{GL_DIFFUSE, GL_SPOT_CUTOFF};
    /// # use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// let d: Vec<f32> = ctx.get_light(0, GL_DIFFUSE).unwrap().floats().collect();
    /// assert_eq!(d, vec![1.0; 4]); // GL_LIGHT0 is white
    /// assert_eq!(ctx.get_light(1, GL_SPOT_CUTOFF).unwrap().integers().next(), Some(180));
    /// assert_eq!(ctx.get_light(8, GL_DIFFUSE), Err(GlError::InvalidEnum));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a bad light or pname; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn get_light(&mut self, light: usize, pname: u32) -> Result<crate::query::Value, GlError> {
        self.query(|c| crate::query::light(c, light, pname))
    }

    /// glGetMaterial: the value of `pname` for `face` (GL_FRONT or GL_BACK).
    ///
    /// ```
    /// # use softgl::enums::GL_DIFFUSE;
    /// # use softgl::{Context, ContextConfig, Face, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// let d: Vec<f32> = ctx.get_material(Face::Back, GL_DIFFUSE).unwrap().floats().collect();
    /// assert_eq!(d, vec![0.8, 0.8, 0.8, 1.0]);
    /// assert_eq!(ctx.get_material(Face::FrontAndBack, GL_DIFFUSE), Err(GlError::InvalidEnum));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for GL_FRONT_AND_BACK or a bad pname; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn get_material(&mut self, face: Face, pname: u32) -> Result<crate::query::Value, GlError> {
        self.query(|c| crate::query::material(c, face, pname))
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
        self.query(|c| crate::query::get(c, pname))
    }
}

/// Clamps to [0, 1], mapping NaN to 0 (Mesa's CLAMP on glDepthRange, glClearColor and glClearDepth).
pub(crate) fn clamp01(v: f64) -> f64 {
    if v > 0.0 { v.min(1.0) } else { 0.0 }
}
