//! Primitives and vertex attributes (GL 1.5 §2.6, §2.7) and the scheduler that sends them through the
//! pipeline: vertices gather in a batch, a batch of fewer than `QUEUE_BELOW` vertices waits in a queue drawn on all
//! cores (set up while the program goes on, `Context::launch_queue`), a large one is drawn at once, and
//! rasterization is deferred to the bins. glBegin/glEnd, display-list vertex blocks, and later vertex arrays and
//! evaluators all feed the same batch.

use super::*;
use crate::state::select::RenderMode;

/// Independent primitives are drawn in batches of at most this many vertices (a multiple of 1, 2, 3 and 4), so
/// that a long glBegin(GL_TRIANGLES) does not hold every vertex until glEnd.
pub(super) const BATCH: usize = 3 * 4 * 512;

/// Batches of fewer vertices than this are queued and drawn together (`Context::draw_queue`).
const QUEUE_BELOW: usize = 2048;

/// The queue is drawn when it holds this many vertices.
const QUEUE_MAX: usize = 16384;

/// A full queue being set up on the pool (`Context::launch_queue`): its batches come back with their set-up
/// primitives, or with the panic that stopped them.
pub(super) type InFlight = std::sync::mpsc::Receiver<std::thread::Result<Vec<pipeline::Queued>>>;

impl<C: ColorStorage> Context<C> {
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

    /// Makes every primitive drawn from now on take the general fragment kernel instead of the one its state's key
    /// selects (for tests that compare the two; the images are the same).
    #[doc(hidden)]
    pub fn use_general_fragment_kernel(&mut self, on: bool) {
        self.flush_raster();
        self.scratch.bins.general = on;
    }

    /// Draws the batches waiting in the queue into the bins, before a change of render mode (glRenderMode).
    pub(super) fn flush_queue(&mut self) {
        self.draw_queue();
    }

    /// Draws the batches waiting in the queue into the bins (rasterizing the bins when they are full): first those
    /// in flight (`launch_queue`), then those queued since, so that the bins take them in the order they were
    /// drawn.
    pub(super) fn draw_queue(&mut self) {
        self.join_queue();
        if self.queue.is_empty() {
            return;
        }
        pipeline::draw_queued(&mut self.queue, &mut self.scratch.bins);
        let queue = std::mem::take(&mut self.queue);
        self.recycle_queue(queue);
        self.queued = 0;
    }

    /// Takes the full queue off to be transformed, lit and set up on the pool while the program goes on
    /// calling (and filling the next queue); its primitives go to the bins at the next `draw_queue`, which waits
    /// for them. Only one queue is in flight at a time, so the program runs at most a queue ahead of the
    /// pipeline.
    fn launch_queue(&mut self) {
        self.join_queue();
        // On one of the pool's own threads (a Rust program drawing from a rayon task), waiting for the job could
        // block the thread that would run it: the queue is drawn at once instead.
        if rayon::current_thread_index().is_some() {
            return self.draw_queue();
        }
        let mut queue = std::mem::replace(&mut self.queue, std::mem::take(&mut self.queue_spare));
        self.queued = 0;
        let (send, recv) = std::sync::mpsc::sync_channel(1);
        rayon::spawn(move || {
            let done = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| pipeline::set_up_queued(&mut queue)));
            // Nobody waits when the context was dropped meanwhile; the queue goes with the job.
            let _ = send.send(done.map(|()| queue));
        });
        self.in_flight = Some(recv);
    }

    /// Waits for the queue in flight, if any, and bins its primitives (a panic in its set-up goes on here, on
    /// the context's thread, as it would have drawn at once).
    fn join_queue(&mut self) {
        let Some(recv) = self.in_flight.take() else {
            return;
        };
        // The job always sends (its panics are caught), so a closed channel cannot happen; were it to, the
        // queue's primitives would be lost, not the context.
        let Ok(done) = recv.recv() else {
            return;
        };
        let mut queue = done.unwrap_or_else(|panic| std::panic::resume_unwind(panic));
        pipeline::bin_queued(&mut queue, &mut self.scratch.bins);
        self.recycle_queue(queue);
    }

    /// Keeps the vertex and set-up lists of drawn batches for the next ones, and the emptied queue's own list;
    /// rasterizes the bins when they are full.
    fn recycle_queue(&mut self, mut queue: Vec<pipeline::Queued>) {
        for q in queue.drain(..) {
            let mut v = q.verts;
            v.clear();
            self.spare.push((v, q.out));
        }
        if self.queue.capacity() == 0 {
            self.queue = queue;
        } else {
            self.queue_spare = queue;
        }
        if self.scratch.bins.full() {
            self.scratch.bins.flush(&mut self.fb);
        }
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
        // Mesa validates its state (analysing the matrices) at glBegin, even for a primitive without vertices.
        self.analyse_matrices();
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
    pub(super) fn start_batch(&mut self) {
        self.elements.clear();
        self.start_vertices();
    }

    /// Empties the batch's vertices, extras and material events but not its element list (an array draw sets
    /// that first); the batch starts with the current materials.
    pub(super) fn start_vertices(&mut self) {
        self.verts.clear();
        self.verts64.clear();
        self.reset_extras();
        self.events.clear();
        self.batch_materials = self.state.lighting.materials;
    }

    /// Empties the batch's `extras` and decides whether the batch records them: when GL_FOG or GL_COLOR_SUM is
    /// on, or a fixed-function texture unit has a target enabled (the plan then reads them).
    pub(super) fn reset_extras(&mut self) {
        self.extras.clear();
        self.keep_extras = self.wants_extras();
    }

    /// Whether batches begun now record `extras` (`reset_extras`).
    pub(super) fn wants_extras(&self) -> bool {
        let s = &self.state;
        s.fog.enabled
            || s.fog.color_sum
            || s.select.mode == RenderMode::Feedback
            || s.texture.units[..crate::state::texture::MAX_TEXTURE_UNITS].iter().any(|u| u.target().is_some())
    }

    /// Brings the plan up to date with the state (as Mesa validates its state for a draw): the matrices analysed,
    /// the dirty parts re-derived.
    pub(super) fn update_plan(&mut self) {
        // Mesa analyses the dirty matrices when it validates state for a draw (before the plan reads their inverses).
        self.analyse_matrices();
        let names = self.textures.lock().unwrap_or_else(|e| e.into_inner());
        // A texture object changed (here or in a context sharing it) since the plan last looked.
        if names.generation != self.textures_seen {
            self.textures_seen = names.generation;
            self.dirty |= Dirty::TEXTURE;
        }
        if self.dirty != Dirty::NONE || self.plan.is_none() {
            match &mut self.plan {
                // Shared with queued batches: those keep the plan they were drawn with (copy on write).
                Some(p) => Arc::make_mut(p).update(self.dirty, &self.state, &self.fb, &names),
                None => self.plan = Some(Arc::new(Plan::build(&self.state, &self.fb, &names))),
            }
            self.dirty = Dirty::NONE;
        }
        drop(names);
    }

    pub(super) fn draw(&mut self, mode: Primitive) {
        if self.verts.is_empty() {
            return;
        }
        self.update_plan();
        if self.state.select.mode != RenderMode::Render {
            return self.draw_unrasterized(mode);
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
                extras: std::mem::take(&mut self.extras),
                materials: self.batch_materials,
                events: std::mem::take(&mut self.events),
                indexed: !self.elements.is_empty() || self.lists.replaying(),
                elements: std::mem::take(&mut self.elements),
                out,
            };
            self.queued += q.verts.len();
            self.queue.push(q);
            if self.queued >= QUEUE_MAX {
                self.launch_queue();
            }
            return;
        }
        self.draw_queue();
        let plan = self.plan.as_ref().expect("built above");
        let batch = Batch {
            mode,
            verts: &self.verts,
            verts64: &self.verts64,
            extras: &self.extras,
            materials: &self.batch_materials,
            events: &self.events,
            elements: &self.elements,
            indexed: !self.elements.is_empty() || self.lists.replaying(),
        };
        pipeline::draw(plan, batch, &mut self.scratch);
        if self.scratch.bins.full() {
            self.flush_raster();
        }
    }

    /// Draws the batch into the feedback or selection sink (GL_FEEDBACK, GL_SELECT render modes), at once and in
    /// order, so that the records follow the commands; nothing is rasterized.
    fn draw_unrasterized(&mut self, mode: Primitive) {
        let plan = self.plan.as_ref().expect("built before");
        let batch = Batch {
            mode,
            verts: &self.verts,
            verts64: &self.verts64,
            extras: &self.extras,
            materials: &self.batch_materials,
            events: &self.events,
            elements: &self.elements,
            indexed: !self.elements.is_empty() || self.lists.replaying(),
        };
        let select = &mut self.state.select;
        if select.mode == RenderMode::Select {
            pipeline::draw_into(plan, batch, &mut self.scratch, &mut pipeline::feedback::Select::new(select));
        } else {
            let tex = self.state.current.tex_coords[0];
            let mut sink = pipeline::feedback::Feedback::new(plan, select, self.fb.height(), tex);
            pipeline::draw_into(plan, batch, &mut self.scratch, &mut sink);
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
    #[inline(always)]
    pub fn vertex(&mut self, object: impl Into<DVec4>) {
        let Some(mode) = self.begin else { return };
        let object = object.into();
        let cur = &self.state.current;
        self.verts.push(Vertex { object: object.as_vec4(), color: cur.color, normal: cur.normal, edge: cur.edge_flag });
        if self.precision == Precision::Double {
            self.verts64.push(object);
        }
        if self.keep_extras {
            self.extras.push(pipeline::VertexExtra::current(cur));
        }
        if self.verts.len() >= BATCH && mode.independent() {
            self.draw(mode);
            self.start_batch();
        }
    }

    /// Appends a display list's vertex block to the open primitive, as its commands would: independent
    /// primitives are drawn every `BATCH` vertices (`VertexBlock::append` makes the records).
    pub(crate) fn append_block(&mut self, b: &super::lists::VertexBlock) {
        let Some(mode) = self.begin else { return };
        let independent = mode.independent();
        let len = b.len();
        let mut done = 0;
        while done < len {
            let left = len - done;
            let n = if independent { (BATCH - self.verts.len().min(BATCH)).max(1).min(left) } else { left };
            let verts64 = (self.precision == Precision::Double).then_some(&mut self.verts64);
            let extras = self.keep_extras.then_some(&mut self.extras);
            b.append(done..done + n, &self.state.current, &mut self.verts, verts64, extras);
            done += n;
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

    /// glTexCoord / glMultiTexCoord: sets the current texture coordinates of texture unit `unit` (< 8; a larger
    /// unit is taken modulo 8, as Mesa takes glMultiTexCoord's target).
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Context, ContextConfig, enums::GL_CURRENT_TEXTURE_COORDS};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.tex_coord(0, Vec4::new(0.5, 0.25, 0.0, 1.0));
    /// let t: Vec<f32> = ctx.get(GL_CURRENT_TEXTURE_COORDS).unwrap().floats().collect();
    /// assert_eq!(t, vec![0.5, 0.25, 0.0, 1.0]);
    /// ```
    pub fn tex_coord(&mut self, unit: usize, t: Vec4) {
        self.state.current.tex_coords[unit % crate::state::MAX_TEXTURE_COORDS] = t;
    }

    /// glSecondaryColor: sets the current secondary colour (its alpha stays 1, GL 1.4 §2.7).
    pub fn secondary_color(&mut self, c: Vec4) {
        self.state.current.secondary_color = c.truncate().extend(1.0);
    }

    /// glFogCoord: sets the current fog coordinate.
    pub fn fog_coord(&mut self, f: f32) {
        self.state.current.fog_coord = f;
    }

    /// glIndex: sets the current colour index (kept for glGet; no effect in RGBA mode).
    pub fn index(&mut self, i: f32) {
        self.state.current.index = i;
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
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::command::Command;
    use crate::state::lighting::{LightModelParam, LightParam};

    use crate::test_rng::Rng;

    /// A random state-changing command.
    fn command(r: &mut Rng) -> Command {
        let caps = [
            Capability::DepthTest,
            Capability::CullFace,
            Capability::Normalize,
            Capability::RescaleNormal,
            Capability::Dither,
            Capability::ScissorTest,
            Capability::Lighting,
            Capability::Light(0),
            Capability::Light(3),
            Capability::ColorMaterial,
            Capability::ClipPlane(0),
            Capability::ClipPlane(5),
            Capability::PointSmooth,
            Capability::LineSmooth,
            Capability::PolygonStipple,
            Capability::PolygonOffsetFill,
            Capability::StencilTest,
            Capability::AlphaTest,
            Capability::Blend,
            Capability::ColorLogicOp,
            Capability::Fog,
            Capability::ColorSum,
        ];
        let v = |r: &mut Rng| DVec3::new(r.f() as f64, r.f() as f64, r.f() as f64 + 1.5);
        match r.next() % 35 {
            0 => Command::Translate(v(r)),
            1 => Command::Rotate(r.f() as f64 * 180.0, v(r)),
            2 => Command::Scale(v(r)),
            3 => Command::LoadIdentity,
            4 => Command::MatrixMode(r.pick(&[MatrixMode::ModelView, MatrixMode::Projection, MatrixMode::Texture])),
            5 => Command::Frustum([-1.0, 1.0, -1.0, 1.0, 1.0, 5.0 + r.f() as f64]),
            6 => Command::Viewport([(r.next() % 9) as i32 - 4, 2, 20 + (r.next() % 20) as i32, 30]),
            7 => Command::DepthRange(r.f().abs() as f64, 1.0),
            8 => Command::Scissor([(r.next() % 10) as i32, 3, 25, 20]),
            9 | 10 => Command::Enable(r.pick(&caps), r.next().is_multiple_of(2)),
            11 => Command::DepthFunc(r.pick(&[CompareFunc::Less, CompareFunc::Always, CompareFunc::Greater])),
            12 => Command::DepthMask(r.next().is_multiple_of(2)),
            13 => Command::ColorMask([true, r.next().is_multiple_of(2), true, r.next().is_multiple_of(3)]),
            14 => Command::CullFace(r.pick(&[Face::Front, Face::Back, Face::FrontAndBack])),
            15 => Command::FrontFace(r.pick(&[FrontFace::Clockwise, FrontFace::CounterClockwise])),
            16 => Command::ShadeModel(r.pick(&[ShadeModel::Flat, ShadeModel::Smooth, ShadeModel::Phong])),
            17 => Command::PolygonMode(
                r.pick(&[Face::Front, Face::Back, Face::FrontAndBack]),
                r.pick(&[PolygonMode::Point, PolygonMode::Line, PolygonMode::Fill]),
            ),
            18 => Command::PointSize(1.0 + (r.next() % 4) as f32),
            19 => Command::Hint(HintTarget::PerspectiveCorrection, r.pick(&[HintMode::Fastest, HintMode::Nicest])),
            20 => {
                Command::Light(r.pick(&[0, 3]), LightParam::Position(Vec4::new(r.f(), r.f(), 1.0, r.pick(&[0.0, 1.0]))))
            }
            21 => Command::LightModel(LightModelParam::TwoSide(r.next().is_multiple_of(2))),
            22 => Command::PushAttrib(crate::enums::GL_ALL_ATTRIB_BITS),
            23 => Command::ClipPlane(r.pick(&[0, 5]), [r.f() as f64, r.f() as f64, r.f() as f64, r.f() as f64 + 0.5]),
            // Distance attenuation on (random coefficients) or back to the default; the size clamps.
            24 => {
                let random = [r.f().abs(), r.f().abs(), 0.5];
                Command::PointParameter(crate::enums::GL_POINT_DISTANCE_ATTENUATION, r.pick(&[[1.0, 0.0, 0.0], random]))
            }
            25 => {
                let pname = r.pick(&[crate::enums::GL_POINT_SIZE_MIN, crate::enums::GL_POINT_SIZE_MAX]);
                Command::PointParameter(pname, [1.0 + (r.next() % 6) as f32, 0.0, 0.0])
            }
            // glDrawBuffer(GL_NONE) masks every colour channel in the fragment plan.
            26 => Command::DrawBuffer(r.pick(&[BufferName::NONE, BufferName::FRONT])),
            // Blending ("over" or another), the alpha test, the logic op.
            27 => Command::AlphaFunc(r.pick(&[CompareFunc::Always, CompareFunc::Less, CompareFunc::Equal]), r.f()),
            28 => {
                use crate::state::BlendFactor::*;
                let f = r.pick(&[[SrcAlpha, OneMinusSrcAlpha], [One, Zero], [DstColor, SrcAlphaSaturate]]);
                Command::BlendFunc([f[0], f[1], f[0], f[1]])
            }
            29 => Command::BlendEquation([r.pick(&[BlendEquation::Add, BlendEquation::Max]); 2]),
            30 => Command::BlendColor(Vec4::new(r.f(), 0.5, r.f(), 1.0)),
            31 => Command::LogicOp(r.pick(&[LogicOp::Copy, LogicOp::Xor])),
            // Fog's mode, coordinate source and parameters (the plan's fog source follows the modelview).
            32 => {
                use crate::enums::*;
                let mode = r.pick(&[GL_LINEAR, GL_EXP, GL_EXP2, GL_FOG_COORD, GL_FRAGMENT_DEPTH]);
                let pname =
                    if mode == GL_FOG_COORD || mode == GL_FRAGMENT_DEPTH { GL_FOG_COORD_SRC } else { GL_FOG_MODE };
                Command::Fog(pname, [mode as f32, 0.0, 0.0, 0.0])
            }
            33 => {
                use crate::enums::*;
                let pname = r.pick(&[GL_FOG_START, GL_FOG_END, GL_FOG_DENSITY, GL_FOG_COLOR]);
                Command::Fog(pname, [r.f().abs(), r.f(), 0.5, 1.0])
            }
            _ => Command::PopAttrib,
        }
    }

    /// Small batches past the queue's limit, with state changes and a glClear between them, draw the image that
    /// rasterizing each batch at once draws: the queued batches (three full queues, set up on the pool while the
    /// next fill) reach the bins in order, before the clear.
    #[test]
    fn queued_batches_draw_in_order() {
        let draw = |at_once: bool| {
            let mut c = Context::with_size(ContextConfig::default(), 48, 40);
            let mut r = Rng(7);
            for k in 0..3 * QUEUE_MAX / 9 {
                if k == QUEUE_MAX / 3 {
                    c.clear(crate::state::ClearMask::COLOR).unwrap();
                }
                if k % 700 == 0 {
                    let on = k % 1400 == 0;
                    let _ = c.submit(Command::Enable(Capability::Blend, on));
                }
                c.begin(Primitive::Triangles).unwrap();
                for _ in 0..9 {
                    c.color(Vec4::new(r.f().abs(), r.f().abs(), r.f().abs(), 0.5));
                    c.vertex(DVec4::new(r.f() as f64, r.f() as f64, 0.0, 1.0));
                }
                c.end().unwrap();
                if at_once {
                    c.flush_raster();
                }
            }
            c.flush_raster();
            c.fb.color.clone()
        };
        let (queued, at_once) = (draw(false), draw(true));
        assert!(queued.iter().any(|p| *p != [0; 4]), "something is drawn");
        assert!(queued == at_once, "the queued batches' image differs from drawing each batch at once");
        // Drawn from a task of a one-thread pool, the full queues cannot wait for that thread: they draw at once.
        let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().expect("a pool");
        assert!(pool.install(|| draw(false)) == at_once, "drawing inside a pool's task differs");
    }

    /// After any sequence of commands, the plan the dirty bits keep up to date equals one built from scratch.
    #[test]
    fn updated_plans_equal_built_plans() {
        for (seed, precision) in [(1, Precision::Single), (2, Precision::Double), (3, Precision::Single)] {
            let mut r = Rng(seed);
            let config = ContextConfig { precision, depth_bits: if seed == 3 { 32 } else { 24 }, ..Default::default() };
            let mut c = Context::with_size(config, 40, 32);
            for step in 0..3000 {
                let _ = c.submit(command(&mut r));
                if r.next().is_multiple_of(3) {
                    c.begin(Primitive::Triangles).unwrap();
                    for _ in 0..3 {
                        c.vertex(DVec4::new(r.f() as f64, r.f() as f64, 0.0, 1.0));
                    }
                    c.end().unwrap();
                    let built = Plan::build(&c.state, &c.fb, &c.textures.lock().unwrap());
                    // Compared as printed, so that NaN fields (a light at w = 0's `at`) compare equal.
                    let kept = format!("{:?}", c.plan.as_deref().expect("drawn"));
                    assert_eq!(kept, format!("{built:?}"), "seed {seed}, step {step}");
                }
            }
        }
    }
}
