//! The fixed-function pipeline, one file per stage in the order GL 1.5 chapters 2-4 give them:
//!
//! ```text
//! vertex ─▶ transform ─▶ assembly ─▶ clip ─▶ viewport ─▶ sink (setup) ─▶ rasterize ─▶ fragment
//! ```
//!
//! `draw` runs one batch (the vertices of one glBegin/glEnd, or a slice of a long one) through every stage, with
//! lighting (GL 1.5 §2.14) between transform and assembly when it is enabled. Vertices carry their attributes as
//! the slots `Plan::slots` lays out (`plan::slots`), in records as wide as the layout needs (`Width`: the
//! stages are generic over the slot count N, chosen once per batch); the window-space primitives go to a
//! `sink::PrimitiveSink`: the rasterizer's setup, or in GL_FEEDBACK and GL_SELECT modes the sinks of `feedback`.

pub mod assembly;
pub mod blend;
pub mod clip;
pub mod feedback;
pub mod fragment;
pub mod lighting;
pub mod rasterize;
pub mod sample;
pub mod setup;
pub mod sink;
pub mod smooth;
pub mod texenv;
pub mod texgen;
pub mod transform;
pub mod vertex;
pub mod viewport;

use crate::plan::slots::{BACK_COLOR, BACK_SPEC, COLOR, SPEC, Width};
use crate::plan::{Cull, Plan};
use crate::state::lighting::Material;
use crate::state::{PolygonMode, Primitive};
use assembly::Prim;
use clip::ClipVertex;
use setup::{FlatColors, Setups};
use sink::{PrimitiveSink, Rasterizer};
use viewport::WindowVertex;

pub use vertex::{Vertex, VertexExtra};

/// Bits of sub-pixel precision of window coordinates (GL_SUBPIXEL_BITS), as llvmpipe.
pub const SUBPIXEL_BITS: u32 = 8;

/// Clamps to [0, 1] with NaN becoming 0, as Mesa's saturate does (`f32::clamp` would keep NaN). Written with
/// comparisons rather than `max`/`min` (IEEE maxNum, which x86 has no vector instruction for) so that it
/// vectorizes.
#[inline(always)]
pub fn saturate(v: f32) -> f32 {
    let v = if v > 0.0 { v } else { 0.0 };
    if v < 1.0 { v } else { 1.0 }
}

/// Reusable buffers, so that a batch allocates nothing once they have grown, and the primitives waiting for
/// rasterization.
#[derive(Debug, Default)]
pub struct Scratch {
    /// Set-up primitives not yet rasterized.
    pub bins: rasterize::Bins,
    records: Records,
}

/// A batch's buffers: its primitives, and its vertex records in the width its plan takes (`Width`).
#[derive(Debug, Default)]
struct Records {
    prims: Vec<Prim>,
    four: Buffers<4>,
    eight: Buffers<8>,
    sixteen: Buffers<16>,
}

impl Records {
    /// Transforms, lights, assembles, clips and sets up `batch` into `sink`, its primitives one after another on
    /// this thread, with vertex records of the width `plan` takes.
    fn draw_into<S: PrimitiveSink>(&mut self, plan: &Plan, batch: &Batch, sink: &mut S) {
        let prims = &mut self.prims;
        match plan.slots.width() {
            Width::Four => self.four.draw_into(plan, batch, prims, sink),
            Width::Eight => self.eight.draw_into(plan, batch, prims, sink),
            Width::Sixteen => self.sixteen.draw_into(plan, batch, prims, sink),
        }
    }
}

/// A batch's vertex records of `N` slots, and the clipper's work on them.
#[derive(Debug, Default)]
struct Buffers<const N: usize> {
    clip: Vec<ClipVertex<N>>,
    work: Work<N>,
}

impl<const N: usize> Buffers<N> {
    fn draw_into<S: PrimitiveSink>(&mut self, plan: &Plan, batch: &Batch, prims: &mut Vec<Prim>, sink: &mut S) {
        if prepare(plan, batch, &mut self.clip, prims, S::DRAW_MODULE) {
            set_up(plan, batch, &self.clip[..batch.verts.len()], prims, &mut self.work, sink);
        }
    }
}

/// What setting up a run of primitives needs besides the batch: the clipper's vertices and polygons.
#[derive(Debug, Default)]
struct Work<const N: usize> {
    /// The vertices of the triangle being clipped (0, 1, 2), then those the clipper makes.
    verts: Vec<ClipVertex<N>>,
    clipped: Vec<(u32, bool)>,
    tmp: Vec<(u32, bool)>,
    /// The line stipple counter (gallium's draw module: pixels along the lines since the last reset).
    stipple: u32,
    /// Whether the primitive being set up carries the draw module's DRAW_PIPE_RESET_STIPPLE flag (for
    /// `PrimitiveSink::DRAW_MODULE` sinks).
    reset: bool,
}

/// Batches with more primitives than this are set up in parallel, this many at a time.
const SETUP_CHUNK: usize = 512;

/// One batch of vertices and what lighting needs to know about it.
#[derive(Clone, Copy, Debug)]
pub struct Batch<'a> {
    /// The primitive.
    pub mode: Primitive,
    /// The vertices.
    pub verts: &'a [Vertex],
    /// Their object positions in f64 (`Precision::Double`; empty otherwise).
    pub verts64: &'a [glam::DVec4],
    /// Their secondary colours and fog coordinates, in batches begun under GL_FOG or GL_COLOR_SUM (empty
    /// otherwise).
    pub extras: &'a [VertexExtra],
    /// The [front, back] materials at the batch's first vertex.
    pub materials: &'a [Material; 2],
    /// glMaterial calls made between its vertices.
    pub events: &'a [lighting::MaterialEvent],
    /// The order in which the primitives take the vertices (glDrawElements' indices into `verts`); empty: in
    /// order.
    pub elements: &'a [u32],
    /// Whether Mesa draws this batch through an index buffer: glDrawElements, or a display list being replayed
    /// (Mesa 22's vbo_save draws lists indexed). Gallium then splits quads as its draw pipeline does, whatever
    /// the clipping.
    pub indexed: bool,
}

/// A batch kept for later (`draw_queued`): its vertices and everything drawing them needs, owned.
#[derive(Debug)]
pub struct Queued {
    /// The plan in force at its glEnd, shared with the context (and with the other batches drawn under it).
    pub plan: std::sync::Arc<Plan>,
    /// The primitive.
    pub mode: Primitive,
    /// The vertices.
    pub verts: Vec<Vertex>,
    /// Their positions in f64 (`Precision::Double`; empty otherwise).
    pub verts64: Vec<glam::DVec4>,
    /// Their secondary colours and fog coordinates (`Batch::extras`).
    pub extras: Vec<VertexExtra>,
    /// The [front, back] materials at the first vertex.
    pub materials: [Material; 2],
    /// glMaterial calls between its vertices.
    pub events: Vec<lighting::MaterialEvent>,
    /// The order in which the primitives take the vertices (empty: in order).
    pub elements: Vec<u32>,
    /// Whether Mesa draws it through an index buffer (`Batch::indexed`).
    pub indexed: bool,
    /// Its set-up primitives, between `draw_queued`'s setup and binning (a list kept from batch to batch, so
    /// that its memory is not given back and asked for again).
    pub out: Setups,
}

/// Draws queued batches (each too small to be worth splitting across cores): `set_up_queued`, then
/// `bin_queued`.
pub fn draw_queued(queue: &mut [Queued], bins: &mut rasterize::Bins) {
    set_up_queued(queue);
    bin_queued(queue, bins);
}

/// Transforms, lights, assembles and sets up queued batches into their `out` lists, in parallel, one batch per
/// core at a time.
pub fn set_up_queued(queue: &mut [Queued]) {
    use rayon::prelude::*;
    queue.par_iter_mut().for_each_init(Records::default, |records, q| {
        let batch = Batch {
            mode: q.mode,
            verts: &q.verts,
            verts64: &q.verts64,
            extras: &q.extras,
            materials: &q.materials,
            events: &q.events,
            elements: &q.elements,
            indexed: q.indexed,
        };
        q.out.clear();
        records.draw_into(&q.plan, &batch, &mut Rasterizer::new(&q.plan, &mut q.out));
    });
}

/// Hands the set-up primitives of queued batches to `bins` in queue order, so that the bins are the same as
/// drawing the batches one by one.
pub fn bin_queued(queue: &mut [Queued], bins: &mut rasterize::Bins) {
    for q in queue {
        bins.append(&mut q.out, &q.plan.frag);
    }
}

/// Transforms and lights the batch into `clip[..batch.verts.len()]` and assembles its primitives into `prims`; false when nothing
/// can be drawn (an empty scissor box). `module`: for a `PrimitiveSink::DRAW_MODULE` sink, which takes every
/// primitive through the draw pipeline's decomposition (and is not scissored).
fn prepare<const N: usize>(
    plan: &Plan,
    batch: &Batch,
    clip: &mut Vec<ClipVertex<N>>,
    prims: &mut Vec<Prim>,
    module: bool,
) -> bool {
    if !module && (plan.bounds[0] >= plan.bounds[2] || plan.bounds[1] >= plan.bounds[3]) {
        return false;
    }
    vertices(plan, batch, clip);
    let clip = &clip[..batch.verts.len()];
    prims.clear();
    let quads = batch.mode == Primitive::Quads;
    let outside = |v: &ClipVertex<N>| v.code != 0;
    // Indexed draws always take the pipeline's split; linear ones when a vertex is outside the view volume.
    let split = if quads && (module || plan.draw_pipeline || batch.indexed || clip.iter().any(outside)) {
        assembly::Split::Pipeline
    } else {
        assembly::Split::Direct
    };
    let n = if batch.elements.is_empty() { batch.verts.len() } else { batch.elements.len() };
    if module && batch.mode == Primitive::QuadStrip {
        module_quad_strip(n, prims);
    } else {
        assembly::assemble(batch.mode, n, split, prims);
    }
    if !batch.elements.is_empty() {
        assembly::index(prims, batch.elements);
    }
    // Edge flags only change unfilled polygons: independent triangles, quads and polygons (§2.6.2).
    if plan.polygon_mode != [PolygonMode::Fill; 2]
        && matches!(batch.mode, Primitive::Triangles | Primitive::Quads | Primitive::Polygon)
        && batch.verts.iter().any(|v| !v.edge)
    {
        assembly::apply_edge_flags(prims, batch.verts);
    }
    true
}

/// Draws a batch: its primitives go to `s.bins`, to be rasterized by `Bins::flush`.
pub fn draw(plan: &Plan, batch: Batch, s: &mut Scratch) {
    let r = &mut s.records;
    match plan.slots.width() {
        Width::Four => draw_with(plan, &batch, &mut r.four, &mut r.prims, &mut s.bins),
        Width::Eight => draw_with(plan, &batch, &mut r.eight, &mut r.prims, &mut s.bins),
        Width::Sixteen => draw_with(plan, &batch, &mut r.sixteen, &mut r.prims, &mut s.bins),
    }
}

/// `draw` with vertex records of `N` slots.
fn draw_with<const N: usize>(
    plan: &Plan,
    batch: &Batch,
    b: &mut Buffers<N>,
    prims: &mut Vec<Prim>,
    bins: &mut rasterize::Bins,
) {
    if !prepare(plan, batch, &mut b.clip, prims, false) {
        return;
    }
    // Primitives are set up in order into lists that go to the bins in order, so that the image does not depend
    // on how many run at once.
    let clip = &b.clip[..batch.verts.len()];
    // The line stipple counter runs on from primitive to primitive, so stippled batches are set up in one run.
    if prims.len() > 2 * SETUP_CHUNK && plan.line_stipple.is_none() {
        use rayon::prelude::*;
        // The lists are the bins' spare ones (their memory kept from frame to frame), and go back to them.
        let mut lists: Vec<Setups> = (0..prims.len().div_ceil(SETUP_CHUNK)).map(|_| bins.spare_list()).collect();
        prims.par_chunks(SETUP_CHUNK).zip(lists.par_iter_mut()).for_each(|(prims, out)| {
            let mut work = Work::default();
            // Room for every primitive clipped into two, so that the list does not grow while set up into.
            out.prims.reserve(prims.len() * 2);
            set_up(plan, batch, clip, prims, &mut work, &mut Rasterizer::new(plan, out));
        });
        for mut list in lists {
            bins.append(&mut list, &plan.frag);
            bins.recycle(list);
        }
    } else {
        // Set up straight into the bins' list.
        let start = bins.len();
        set_up(plan, batch, clip, prims, &mut b.work, &mut Rasterizer::new(plan, bins.setups()));
        bins.commit(start, &plan.frag);
    }
}

/// Draws a batch into any sink, its primitives one after another on this thread, in order (the way feedback and
/// selection take them, `feedback`); `draw` is this with the rasterizer's sink, set up in parallel for large
/// batches.
pub fn draw_into<S: PrimitiveSink>(plan: &Plan, batch: Batch, s: &mut Scratch, sink: &mut S) {
    s.records.draw_into(plan, &batch, sink);
}

/// Clips and culls `prims` (indices into the batch's vertices `clip`) and hands them to `sink` in window
/// coordinates.
fn set_up<const N: usize, S: PrimitiveSink>(
    plan: &Plan,
    batch: &Batch,
    clip: &[ClipVertex<N>],
    prims: &[Prim],
    work: &mut Work<N>,
    sink: &mut S,
) {
    work.stipple = 0;
    let stipple = plan.line_stipple.is_some();
    for (k, &p) in prims.iter().enumerate() {
        if stipple && resets_stipple(batch.mode, k) {
            work.stipple = 0;
        }
        if S::DRAW_MODULE {
            work.reset = resets_stipple(batch.mode, k);
        }
        match p {
            Prim::Point(v) => point(plan, sink, &clip[v as usize], &mut work.stipple),
            Prim::Line(v, provoking) => line(plan, sink, clip, v, provoking, &mut work.stipple),
            Prim::Triangle(v, provoking, edges) => triangle(plan, sink, clip, work, v, provoking, edges, batch),
        }
    }
}

/// Whether the `k`th primitive of a batch of `mode` resets the line stipple counter, as gallium's decomposition
/// flags it (DRAW_PIPE_RESET_STIPPLE): every independent line, point and triangle, the first segment of a strip
/// or loop (its closing segment goes on), the first triangle of each quad and of a polygon.
fn resets_stipple(mode: Primitive, k: usize) -> bool {
    match mode {
        Primitive::LineStrip | Primitive::LineLoop | Primitive::Polygon => k == 0,
        Primitive::Quads | Primitive::QuadStrip => k.is_multiple_of(2),
        _ => true,
    }
}

/// The triangles of a quad strip of `n` vertices as the draw pipeline decomposes it (Mesa 22.3's feedback shows
/// it): quad i is (v2i+2, v2i, v2i+3) + (v2i, v2i+1, v2i+3), v2i+3 provoking, the diagonal v2i-v2i+3 no edge.
fn module_quad_strip(n: usize, out: &mut Vec<Prim>) {
    let n = n as u32;
    for q in 0..(n / 2).saturating_sub(1) {
        let (a, b, c, d) = (2 * q, 2 * q + 1, 2 * q + 2, 2 * q + 3);
        out.push(Prim::Triangle([c, a, d], d, 0b101));
        out.push(Prim::Triangle([a, b, d], d, 0b011));
    }
}

/// Sends the segment a → b to `sink`, cut into the pieces the line stipple draws when it is enabled (gallium's
/// draw_pipe_stipple.c): the length is max(|Δx|, |Δy|) in window coordinates (√(Δx² + Δy²) for smooth lines),
/// ceil(length) pixels are tested
/// against bit (counter / factor) mod 16 of the pattern, counter + i for pixel i, and each run of drawn pixels
/// [i0, i1) becomes the segment from t = i0 / length to i1 / length (the last to t = 1), its vertices
/// interpolated linearly in window space; the counter then advances by ceil(length).
fn stippled_line<const N: usize, S: PrimitiveSink>(
    plan: &Plan,
    sink: &mut S,
    a: &WindowVertex<N>,
    b: &WindowVertex<N>,
    flat: Option<FlatColors>,
    counter: &mut u32,
) {
    let Some(st) = plan.line_stipple else {
        return sink.line(plan, a, b, flat);
    };
    let (x0, y0, x1, y1) = (a.window.x, a.window.y, b.window.x, b.window.y);
    let length = if st.rectangular {
        let (dx, dy) = (x1 - x0, y1 - y0);
        (dx * dx + dy * dy).sqrt()
    } else {
        let dx = if x0 > x1 { x0 - x1 } else { x1 - x0 };
        let dy = if y0 > y1 { y0 - y1 } else { y1 - y0 };
        if dx > dy { dx } else { dy }
    };
    // Clipping keeps lines within the guard band; the bound only keeps a hostile length from looping for long.
    let n = if length.is_finite() { length.ceil().min((1u32 << 24) as f32) as u32 } else { 0 };
    let emit = |sink: &mut S, t0: f32, t1: f32| {
        let v0 = if t0 > 0.0 { a.lerp(b, t0) } else { *a };
        let v1 = if t1 < 1.0 { a.lerp(b, t1) } else { *b };
        sink.line(plan, &v0, &v1, flat);
    };
    let (mut start, mut on) = (0.0f32, false);
    for i in 0..n {
        let bit = (counter.wrapping_add(i) / st.factor) & 0xF;
        let drawn = st.pattern >> bit & 1 != 0;
        if drawn != on {
            if on {
                emit(sink, start / length, i as f32 / length);
            } else {
                start = i as f32;
            }
            on = drawn;
        }
    }
    if on && start < length {
        emit(sink, start / length, 1.0);
    }
    *counter = counter.wrapping_add(n);
}

/// Transforms (and lights) the batch's vertices into `out`, in chunks that run in parallel for large batches:
/// one pass over each chunk's records, and one fork-join per batch.
fn vertices<const N: usize>(plan: &Plan, batch: &Batch, out: &mut Vec<ClipVertex<N>>) {
    use rayon::prelude::*;
    const CHUNK: usize = 2048;
    let verts = batch.verts;
    // Every record is written below, so the list only grows, with default records once (its records past the
    // batch's are stale: `prepare`'s callers read `clip[..verts.len()]`).
    if out.len() < verts.len() {
        out.resize(verts.len(), ClipVertex::default());
    }
    let out = &mut out[..verts.len()];
    let chunk = |(c, o): (usize, &mut [ClipVertex<N>])| {
        crate::simd::with_best_cpu(VertexChunk { plan, batch, start: c * CHUNK, out: o });
    };
    if verts.len() > CHUNK {
        out.par_chunks_mut(CHUNK).enumerate().for_each(chunk);
    } else {
        out.chunks_mut(CHUNK).enumerate().for_each(chunk);
    }
}

/// The vertices of one chunk of a batch, as a `Kernel` (compiled for AVX2 where the CPU has it; the vertex
/// stage has no fused multiply-add, so the bits are the same either way).
struct VertexChunk<'a, 'b, const N: usize> {
    plan: &'a Plan,
    batch: &'a Batch<'b>,
    start: usize,
    out: &'a mut [ClipVertex<N>],
}

impl<const N: usize> crate::simd::Kernel for VertexChunk<'_, '_, N> {
    type Output = ();
    #[inline(always)]
    fn run(self) {
        let (plan, batch, start) = (self.plan, self.batch, self.start);
        let v = &batch.verts[start..start + self.out.len()];
        transform::run_range(plan, v, batch.verts64, batch.extras, start, self.out);
        if let Some(lp) = &plan.lighting {
            lighting::run_range(lp, v, batch.verts64, start, batch.materials, batch.events, plan.phong, self.out);
        }
    }
}

fn point<const N: usize, S: PrimitiveSink>(plan: &Plan, sink: &mut S, v: &ClipVertex<N>, stipple: &mut u32) {
    // A point passing the draw module's stipple stage resets its counter.
    *stipple = 0;
    if clip::point_inside_user(v, &plan.user_clip) {
        sink.point(plan, &v.win);
    }
}

/// The flat-shading colours of the provoking vertex `p` for a front or back face.
fn flat_colors<const N: usize>(plan: &Plan, p: &ClipVertex<N>, back: bool) -> Option<FlatColors> {
    let a = &p.win.attrs;
    plan.flat.then_some(if back { (a[BACK_COLOR], a[BACK_SPEC]) } else { (a[COLOR], a[SPEC]) })
}

fn line<const N: usize, S: PrimitiveSink>(
    plan: &Plan,
    sink: &mut S,
    clip: &[ClipVertex<N>],
    v: [u32; 2],
    provoking: u32,
    stipple: &mut u32,
) {
    let (a, b) = (clip[v[0] as usize], clip[v[1] as usize]);
    let (ca, cb) = (a.code, b.code);
    let Some((na, nb)) = clip::clip_line(a, b, &plan.user_clip, plan.precision(), plan.slots) else {
        return;
    };
    // An endpoint the clipper moved is mapped as gallium's clipper maps it; the others keep the vertex stage's.
    let to_win = |v: &ClipVertex<N>, clipped: bool| if clipped { viewport::to_window_clipped(plan, v) } else { v.win };
    let (mut wa, mut wb) = (to_win(&na, ca != 0), to_win(&nb, cb != 0));
    // Lines always take the front colours (GL 1.5 §2.14.1).
    let flat = flat_colors(plan, &clip[provoking as usize], false);
    if S::DRAW_MODULE {
        // No stipple stage; the clipper gives the endpoints it moves the provoking colours, and the flat-shading
        // stage, there only with an unfilled polygon mode, gives them to both.
        if let Some((c, sc)) = flat {
            for (w, moved) in [(&mut wa, ca != 0), (&mut wb, cb != 0)] {
                if moved {
                    (w.attrs[COLOR], w.attrs[SPEC]) = (c, sc);
                }
            }
        }
        let flat = flat.filter(|_| plan.polygon_mode != [PolygonMode::Fill; 2]);
        return sink.line(plan, &wa, &wb, flat);
    }
    stippled_line(plan, sink, &wa, &wb, flat, stipple);
}

/// Clips, culls and sets up one triangle of the batch.
#[allow(clippy::too_many_arguments)]
fn triangle<const N: usize, S: PrimitiveSink>(
    plan: &Plan,
    sink: &mut S,
    clip: &[ClipVertex<N>],
    work: &mut Work<N>,
    v: [u32; 3],
    provoking: u32,
    edges: u8,
    batch: &Batch,
) {
    if plan.cull == Cull::All {
        return;
    }
    // Per-pixel lighting uses the materials in effect at the provoking vertex (with its colour under colour
    // material).
    let phong = match (&plan.lighting, plan.phong) {
        (Some(lp), true) => {
            let mut m = lighting::materials_at(batch.materials, batch.events, provoking);
            if let Some(cm) = &lp.color_material {
                cm.track(batch.verts[provoking as usize].color, &mut m);
            }
            Some([lighting::Products::new(lp, &m[0]), lighting::Products::new(lp, &m[1])])
        }
        _ => None,
    };
    let phong = phong.as_ref();
    let provoking = &clip[provoking as usize];
    let tri = [&clip[v[0] as usize], &clip[v[1] as usize], &clip[v[2] as usize]];
    let user = &plan.user_clip;
    let codes = [tri[0].code, tri[1].code, tri[2].code];
    if codes[0] | codes[1] | codes[2] == 0 {
        let w = [&tri[0].win, &tri[1].win, &tri[2].win];
        clipped_triangle(plan, sink, w, edges, provoking, phong, &mut work.stipple, work.reset);
        return;
    }
    if codes[0] & codes[1] & codes[2] != 0 || tri.iter().any(|t| t.clip.is_nan()) {
        return;
    }
    // The clipper works on a copy of the three vertices (0, 1, 2) and appends the ones it makes.
    work.verts.clear();
    work.verts.extend(tri.iter().map(|t| **t));
    let input = [(0, edges & 1 != 0), (1, edges & 2 != 0), (2, edges & 4 != 0)];
    let mask = codes[0] | codes[1] | codes[2];
    let (precision, slots) = (plan.precision(), plan.slots);
    if !clip::clip_polygon(&mut work.verts, &input, mask, user, precision, slots, &mut work.clipped, &mut work.tmp) {
        return;
    }
    // Emit the clipped polygon as a fan around its first vertex: (p[k−1], p[k], p[0]).
    let n = work.clipped.len();
    for k in 2..n {
        let idx = [work.clipped[k - 1], work.clipped[k], work.clipped[0]];
        let mut w = idx.map(|(i, _)| {
            let cv = &work.verts[i as usize];
            if i < 3 { cv.win } else { viewport::to_window_clipped(plan, cv) }
        });
        // Gallium's clipper gives the polygon's first vertex the provoking vertex's colours under flat shading.
        if S::DRAW_MODULE && plan.flat {
            for s in 0..crate::plan::slots::FACED * 2 {
                if s < N {
                    w[2].attrs[s] = provoking.win.attrs[s];
                }
            }
        }
        // Edge flags of (a, b, c): a→b is a piece of the polygon's boundary; b→c only for the last triangle,
        // c→a only for the first.
        let mut e = if idx[0].1 { 1 } else { 0 };
        if k == n - 1 && idx[1].1 {
            e |= 2;
        }
        if k == 2 && idx[2].1 {
            e |= 4;
        }
        // The clipper's first triangle resets the stipple counter (DRAW_PIPE_RESET_STIPPLE).
        if k == 2 {
            work.stipple = 0;
        }
        clipped_triangle(plan, sink, [&w[0], &w[1], &w[2]], e, provoking, phong, &mut work.stipple, k == 2);
    }
}

/// `clipped_triangle` when the draw module's pipeline has no stage for triangles (`Plan::draw_pipeline` false:
/// both faces filled, no two-sided colours, polygon stipple or per-vertex offset), as llvmpipe's own setup takes
/// them: snapped, culled by the snapped area and handed to `sink` with the front colours. Decided once per plan, so
/// that the common scene pays for none of the draw module's stages.
#[inline]
fn llvmpipe_triangle<const N: usize, S: PrimitiveSink>(
    plan: &Plan,
    sink: &mut S,
    w: [&WindowVertex<N>; 3],
    provoking: &ClipVertex<N>,
    phong: Option<&[lighting::Products; 2]>,
) {
    let Some(snapped) = setup::snap_triangle(w) else { return };
    if snapped.area == 0 {
        return;
    }
    let front = (snapped.area > 0) == plan.ccw_is_front;
    if (plan.cull == Cull::Front && front) || (plan.cull == Cull::Back && !front) {
        return;
    }
    let flat = flat_colors(plan, provoking, false);
    let phong = phong.map(|p| &p[0]);
    sink.triangle(plan, &sink::Triangle { v: w, snapped: &snapped, flat, back: false, phong });
}

/// `clipped_triangle` for a `PrimitiveSink::DRAW_MODULE` sink: the stages of the draw module Mesa's state tracker
/// builds for feedback and selection (`pipeline::feedback`). The facing comes from the float determinant
/// (e = v0 − v2, f = v1 − v2, det = ex·fy − ey·fx in the y-down window coordinates: negative is counter-clockwise
/// in GL's); with GL_CULL_FACE the cull stage drops the culled face and zero determinants (Mesa 22.3 writes
/// zero-area triangles when not culling, as clockwise ones); then the back colours of a two-sided back face, the
/// offset, the flat-shading stage (only with an unfilled mode) and the polygon mode.
fn module_triangle<const N: usize, S: PrimitiveSink>(
    plan: &Plan,
    sink: &mut S,
    w: [&WindowVertex<N>; 3],
    edges: u8,
    provoking: &ClipVertex<N>,
    reset: bool,
) {
    let unfilled = plan.polygon_mode != [PolygonMode::Fill; 2];
    let (v0, v1, v2) = (w[0].window, w[1].window, w[2].window);
    let (ex, ey, fx, fy) = (v0.x - v2.x, v0.y - v2.y, v1.x - v2.x, v1.y - v2.y);
    let det = ex * fy - ey * fx;
    let front = (det < 0.0) == plan.ccw_is_front;
    // Zero-area triangles go on (taken as clockwise) unless a face is culled, as Mesa 22.3 shows.
    if plan.cull != Cull::None
        && (det == 0.0 || (plan.cull == Cull::Front && front) || (plan.cull == Cull::Back && !front))
    {
        return;
    }
    let back = !front && plan.two_side;
    let faced: Option<[WindowVertex<N>; 3]> = back.then(|| [w[0].back(), w[1].back(), w[2].back()]);
    let w = match &faced {
        Some(f) => [&f[0], &f[1], &f[2]],
        None => w,
    };
    let mode = plan.polygon_mode[if front { 0 } else { 1 }];
    // The state tracker's draw module is never told the depth buffer's resolution (its mrd stays 0): only the
    // slope term of the offset moves the depths.
    let offset: Option<[WindowVertex<N>; 3]> = match &plan.offset {
        Some(o) if o.applies(mode) => {
            let dz = setup::vertex_offset(w, &crate::plan::OffsetPlan { units: 0.0, ..*o });
            Some([w[0].offset_depth(dz), w[1].offset_depth(dz), w[2].offset_depth(dz)])
        }
        _ => None,
    };
    let w = match &offset {
        Some(f) => [&f[0], &f[1], &f[2]],
        None => w,
    };
    let flat = if unfilled { flat_colors(plan, provoking, back) } else { None };
    match mode {
        PolygonMode::Fill => sink.polygon(plan, w, flat),
        PolygonMode::Line => {
            if reset {
                sink.reset_stipple();
            }
            for (k, a, b) in [(2usize, 2usize, 0usize), (0, 0, 1), (1, 1, 2)] {
                if edges & (1 << k) != 0 {
                    sink.line(plan, w[a], w[b], flat);
                }
            }
        }
        PolygonMode::Point => {
            for (k, &v) in w.iter().enumerate() {
                if edges & (1 << k) != 0 {
                    let mut p = *v;
                    if let Some((c, sc)) = flat {
                        (p.attrs[COLOR], p.attrs[SPEC]) = (c, sc);
                    }
                    sink.point(plan, &p);
                }
            }
        }
    }
}

/// Culls a triangle that lies inside the view volume and hands it to `sink` in the polygon mode of its face, with
/// the colours of that face; `provoking` gives the flat-shading colours; `reset`: the triangle carries the draw
/// module's DRAW_PIPE_RESET_STIPPLE flag.
#[allow(clippy::too_many_arguments)]
fn clipped_triangle<const N: usize, S: PrimitiveSink>(
    plan: &Plan,
    sink: &mut S,
    w: [&WindowVertex<N>; 3],
    edges: u8,
    provoking: &ClipVertex<N>,
    phong: Option<&[lighting::Products; 2]>,
    stipple: &mut u32,
    reset: bool,
) {
    if S::DRAW_MODULE {
        return module_triangle(plan, sink, w, edges, provoking, reset);
    }
    if !plan.draw_pipeline {
        return llvmpipe_triangle(plan, sink, w, provoking, phong);
    }
    let unfilled = plan.polygon_mode != [PolygonMode::Fill; 2];
    let snapped = if unfilled { None } else { Some(setup::snap_triangle(w)) };
    // Facing from the window-space area (GL 1.5 eq. 2.6): the snapped one when filling, as llvmpipe's setup
    // does, the float one for unfilled polygons, as gallium's draw pipeline does. Positive: counter-clockwise.
    let ccw = match &snapped {
        Some(Some(s)) if s.area != 0 => s.area > 0,
        Some(_) => return,
        // Gallium's unfilled stage draws zero-area triangles too (as points or lines), taking them as clockwise
        // (its det >= 0).
        None => {
            let area = viewport::signed_area(w[0], w[1], w[2]);
            if area.is_nan() {
                return;
            }
            area > 0.0
        }
    };
    let front = ccw == plan.ccw_is_front;
    if (plan.cull == Cull::Front && front) || (plan.cull == Cull::Back && !front) {
        return;
    }
    let back = !front && plan.two_side;
    let flat = flat_colors(plan, provoking, back);
    // Copies with the back colours only for a back face that takes them.
    let faced: Option<[WindowVertex<N>; 3]> = back.then(|| [w[0].back(), w[1].back(), w[2].back()]);
    let w = match &faced {
        Some(f) => [&f[0], &f[1], &f[2]],
        None => w,
    };
    let mode = plan.polygon_mode[if front { 0 } else { 1 }];
    // The draw module's offset stage: the three vertices' depths move by the triangle's offset, saturated.
    let offset: Option<[WindowVertex<N>; 3]> = match &plan.offset {
        Some(o) if o.per_vertex && o.applies(mode) => {
            let dz = setup::vertex_offset(w, o);
            Some([w[0].offset_depth(dz), w[1].offset_depth(dz), w[2].offset_depth(dz)])
        }
        _ => None,
    };
    let w = match &offset {
        Some(f) => [&f[0], &f[1], &f[2]],
        None => w,
    };
    match mode {
        PolygonMode::Fill => {
            // A triangle passing the stipple stage resets its counter.
            *stipple = 0;
            let snapped = match snapped {
                Some(Some(s)) => s,
                _ => match setup::snap_triangle(w) {
                    Some(s) if s.area != 0 => s,
                    _ => return,
                },
            };
            let face = if back { 1 } else { 0 };
            let phong = phong.map(|p| &p[face]);
            sink.triangle(plan, &sink::Triangle { v: w, snapped: &snapped, flat, back, phong });
        }
        PolygonMode::Line => {
            // Edges in llvmpipe's order: v2→v0, v0→v1, v1→v2.
            for (k, a, b) in [(2usize, 2usize, 0usize), (0, 0, 1), (1, 1, 2)] {
                if edges & (1 << k) != 0 {
                    stippled_line(plan, sink, w[a], w[b], flat, stipple);
                }
            }
        }
        PolygonMode::Point => {
            for (k, &v) in w.iter().enumerate() {
                if edges & (1 << k) != 0 {
                    let mut p = *v;
                    if let Some((c, sc)) = flat {
                        (p.attrs[COLOR], p.attrs[SPEC]) = (c, sc);
                    }
                    *stipple = 0;
                    sink.point(plan, &p);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::Framebuffer;
    use crate::state::State;
    use glam::{Vec3, Vec4};
    use sink::Triangle;

    /// What reached the sink: kind, window x, y of each vertex, front colour of the first.
    type Recorded = (&'static str, Vec<(f32, f32)>, Vec4);

    /// A sink that records what reaches it.
    #[derive(Default)]
    struct Record(Vec<Recorded>);

    impl PrimitiveSink for Record {
        fn point<const N: usize>(&mut self, _: &Plan, v: &WindowVertex<N>) {
            self.0.push(("point", vec![(v.window.x, v.window.y)], v.attrs[COLOR]));
        }
        fn line<const N: usize>(&mut self, _: &Plan, a: &WindowVertex<N>, b: &WindowVertex<N>, _: Option<FlatColors>) {
            self.0.push(("line", vec![(a.window.x, a.window.y), (b.window.x, b.window.y)], a.attrs[COLOR]));
        }
        fn triangle<const N: usize>(&mut self, _: &Plan, t: &Triangle<N>) {
            self.0.push(("triangle", t.v.iter().map(|v| (v.window.x, v.window.y)).collect(), t.v[0].attrs[COLOR]));
        }
    }

    fn record(state: &State, verts: &[Vertex]) -> Record {
        let plan = Plan::build(state, &Framebuffer::new(8, 8, 16), &Default::default());
        let batch = Batch {
            mode: Primitive::Triangles,
            verts,
            verts64: &[],
            extras: &[],
            materials: &state.lighting.materials,
            events: &[],
            elements: &[],
            indexed: false,
        };
        let mut rec = Record::default();
        draw_into(&plan, batch, &mut Scratch::default(), &mut rec);
        // The rasterizer's sink through `draw` gets as many primitives (each covers pixels here).
        let mut s = Scratch::default();
        draw(&plan, batch, &mut s);
        assert_eq!(s.bins.len(), rec.0.len());
        rec
    }

    /// Window-space primitives reach the sink after clipping, culling and the polygon mode, with their slots.
    #[test]
    fn the_sink_gets_clipped_culled_primitives_in_the_polygon_mode() {
        let v = |x: f32, y: f32, z: f32| Vertex {
            object: Vec4::new(x, y, z, 1.0),
            color: Vec4::new(0.25, 0.5, 0.75, 1.0),
            normal: Vec3::Z,
            edge: true,
        };
        let tri = [v(-0.5, -0.5, 0.0), v(0.5, -0.5, 0.0), v(0.0, 0.5, 0.0)];
        let mut state = State::new(8, 8);
        let r = record(&state, &tri);
        assert_eq!(r.0.len(), 1);
        assert_eq!(r.0[0].0, "triangle");
        // Window coordinates are y down: (−0.5, −0.5) is at pixel (2, 6).
        assert_eq!(r.0[0].1, vec![(2.0, 6.0), (6.0, 6.0), (4.0, 2.0)]);
        assert_eq!(r.0[0].2, Vec4::new(0.25, 0.5, 0.75, 1.0));
        // Through the near plane: the clipper's polygon as a fan of triangles.
        let cut = [v(-0.5, -0.5, -2.0), v(0.5, -0.5, 0.0), v(0.0, 0.5, 0.0)];
        assert_eq!(record(&state, &cut).0.len(), 2);
        // Unfilled: the edges as lines, or the vertices as points.
        state.polygon.polygon_mode = [PolygonMode::Line; 2];
        let r = record(&state, &tri);
        assert!(r.0.len() == 3 && r.0.iter().all(|p| p.0 == "line"));
        state.polygon.polygon_mode = [PolygonMode::Point; 2];
        assert_eq!(record(&state, &tri).0.len(), 3);
        // Culled: nothing.
        state.polygon.polygon_mode = [PolygonMode::Fill; 2];
        state.polygon.cull_face = true;
        state.polygon.cull_face_mode = crate::state::Face::Front;
        assert!(record(&state, &tri).0.is_empty());
    }

    /// What reached a sink, with every live slot of every vertex: kind, (window position, live slots) per vertex.
    type Full = Vec<(&'static str, Vec<(glam::Vec3, Vec<Vec4>)>)>;

    /// A sink that records primitives with their live slots, whatever the record width.
    struct RecordSlots {
        live: usize,
        got: Full,
    }

    impl RecordSlots {
        fn push<const N: usize>(&mut self, kind: &'static str, v: &[&WindowVertex<N>]) {
            let vs = v.iter().map(|w| (w.window, w.attrs[..self.live].to_vec())).collect();
            self.got.push((kind, vs));
        }
    }

    impl PrimitiveSink for RecordSlots {
        fn point<const N: usize>(&mut self, _: &Plan, v: &WindowVertex<N>) {
            self.push("point", &[v]);
        }
        fn line<const N: usize>(&mut self, _: &Plan, a: &WindowVertex<N>, b: &WindowVertex<N>, _: Option<FlatColors>) {
            self.push("line", &[a, b]);
        }
        fn triangle<const N: usize>(&mut self, _: &Plan, t: &Triangle<N>) {
            self.push("triangle", &t.v);
        }
    }

    /// The primitives of `batch` drawn with records of `N` slots.
    fn with_width<const N: usize>(plan: &Plan, batch: &Batch) -> Full {
        let mut sink = RecordSlots { live: plan.slots.live, got: Vec::new() };
        Buffers::<N>::default().draw_into(plan, batch, &mut Vec::new(), &mut sink);
        sink.got
    }

    /// Every record width that holds a batch's slots gives the same primitives with the same slots (the width is
    /// only room), through clipping, two-sided lighting, fog, Phong, attenuated points and the polygon modes; the
    /// plan picks the narrowest.
    #[test]
    fn record_widths_carry_the_same_slots() {
        let v = |x: f32, y: f32, z: f32, k: f32| Vertex {
            object: Vec4::new(x, y, z, 1.0),
            color: Vec4::new(0.25 + k, 0.5, 0.75 - k, 1.0),
            normal: Vec3::new(k, 0.3, 1.0),
            edge: true,
        };
        // A strip through the near plane (the clipper makes vertices) and a triangle inside.
        let verts = [
            v(-0.9, -0.5, 0.0, 0.0),
            v(0.5, -0.7, -3.0, 0.1),
            v(0.0, 0.8, 0.2, 0.2),
            v(-0.3, -0.2, 0.1, 0.3),
            v(0.4, -0.1, 0.3, 0.2),
            v(0.1, 0.4, 0.0, 0.1),
        ];
        let extras: Vec<VertexExtra> = (0..verts.len())
            .map(|k| VertexExtra {
                fog: 0.1 * k as f32,
                secondary: Vec4::new(0.1, 0.2, 0.3, 1.0),
                ..Default::default()
            })
            .collect();
        type Setter = fn(&mut State);
        let states: [(Setter, Width); 6] = [
            (|_| {}, Width::Four),
            (|s| s.lighting.enabled = true, Width::Four),
            (|s| (s.lighting.enabled, s.lighting.model.two_side) = (true, true), Width::Four),
            (|s| (s.lighting.enabled, s.lighting.model.two_side, s.fog.enabled) = (true, true, true), Width::Eight),
            (
                |s| {
                    (s.lighting.enabled, s.lighting.shade_model) = (true, crate::state::ShadeModel::Phong);
                    s.point.distance_attenuation = [1.0, 0.5, 0.25];
                    s.polygon.polygon_mode = [PolygonMode::Point; 2];
                },
                Width::Eight,
            ),
            (
                |s| {
                    (s.fog.enabled, s.fog.color_sum) = (true, true);
                    s.polygon.polygon_mode = [PolygonMode::Line, PolygonMode::Fill];
                },
                Width::Eight,
            ),
        ];
        let fb = Framebuffer::new(16, 16, 16);
        for (k, (set, width)) in states.into_iter().enumerate() {
            let mut state = State::new(16, 16);
            state.lighting.lights[0].enabled = true;
            set(&mut state);
            let plan = Plan::build(&state, &fb, &Default::default());
            assert_eq!(plan.slots.width(), width, "state {k}");
            for mode in [Primitive::Triangles, Primitive::TriangleStrip, Primitive::Points, Primitive::LineLoop] {
                let batch = Batch {
                    mode,
                    verts: &verts,
                    verts64: &[],
                    extras: &extras,
                    materials: &state.lighting.materials,
                    events: &[],
                    elements: &[],
                    indexed: false,
                };
                let wide = with_width::<16>(&plan, &batch);
                assert!(!wide.is_empty(), "state {k}, {mode:?}");
                assert_eq!(with_width::<8>(&plan, &batch), wide, "state {k}, {mode:?}");
                if width == Width::Four {
                    assert_eq!(with_width::<4>(&plan, &batch), wide, "state {k}, {mode:?}");
                }
            }
        }
    }

    /// The layouts the plan gives: the colour alone unlit, more slots with lighting's extras.
    #[test]
    fn the_plan_lays_out_the_slots_the_state_needs() {
        let fb = Framebuffer::new(4, 4, 16);
        let mut state = State::new(4, 4);
        assert_eq!(Plan::build(&state, &fb, &Default::default()).slots.live, 1);
        state.lighting.enabled = true;
        assert_eq!(Plan::build(&state, &fb, &Default::default()).slots.live, 1);
        state.lighting.model.two_side = true;
        assert_eq!(Plan::build(&state, &fb, &Default::default()).slots.live, 4);
        state.lighting.shade_model = crate::state::ShadeModel::Phong;
        assert_eq!(Plan::build(&state, &fb, &Default::default()).slots.live, crate::plan::slots::NORMAL + 1);
        state.point.distance_attenuation = [1.0, 0.5, 0.0];
        assert_eq!(Plan::build(&state, &fb, &Default::default()).slots.live, crate::plan::slots::POINT_SIZE + 1);
    }
}
