//! Rasterization (GL 1.5 §3.3-3.5): set-up primitives are binned into horizontal bands of 64 rows (a row of
//! llvmpipe's 64×64 tiles) and rasterized band by band, the bands in parallel on all cores (rayon; the pool
//! size follows RAYON_NUM_THREADS). Each band applies its primitives in submission order and each pixel's
//! coverage comes from exact integer edge functions, so the image is the same for any number of threads.
//!
//! Rasterization is deferred: primitives collect in `Bins` until something needs the pixels (glFinish,
//! glReadPixels, glClear, a read of the framebuffer) or the bins grow large.

use super::fragment::{self, Band, FragState};
use super::setup::{Edge, Setup, Setups};
use crate::framebuffer::{ColorStorage, Framebuffer};
use rayon::prelude::*;

/// Band height in rows (the tile size).
pub const TILE: i32 = 64;

/// Primitives waiting to be rasterized, with the fragment state each was drawn with.
///
/// The primitives are kept in segments: a list of set-up primitives handed over by `append` becomes a segment as
/// it is (its memory moves, its contents are not copied; the caller gets an emptied list back from `spare`), and
/// `setups` lends the open last segment to set up into directly. A primitive's index is its position in the
/// whole sequence; `starts[k]` is the index of segment k's first.
#[derive(Debug, Default)]
pub struct Bins {
    segments: Vec<Setups>,
    starts: Vec<u32>,
    /// Whether the last segment may still grow (lent by `setups`, not handed over by `append`).
    open: bool,
    /// Emptied segments, whose memory the next segments reuse.
    spare: Vec<Setups>,
    /// The fragment states, once per run of primitives drawn with the same one: (index of the run's first
    /// primitive, state, the span function its key selects, whether that is the general kernel), in primitive
    /// order (not one copy per primitive).
    runs: Vec<(u32, FragState, fragment::SpanFn, bool)>,
    /// Every run takes the general fragment kernel (`Context::use_general_fragment_kernel`, for tests).
    pub general: bool,
    /// Per band, the indices of the primitives touching it, in order.
    bands: Vec<Vec<u32>>,
}

/// Lists of at least this many set-up primitives become segments of their own in `Bins::append`; shorter ones
/// are copied.
const MOVE_AT_LEAST: usize = 32;

/// Past this many primitives the bins are rasterized, to bound their memory.
const MAX_BINNED: usize = 1 << 16;

impl Bins {
    /// Adds the primitives of `setups` (moved in as a segment, leaving `setups` an empty list), in order, all
    /// drawn with `f`.
    pub fn append(&mut self, setups: &mut Setups, f: &FragState) {
        if setups.is_empty() {
            return;
        }
        let start = self.len();
        // A short list is cheaper to copy onto the open segment than to keep as a segment of its own.
        if setups.len() < MOVE_AT_LEAST {
            self.setups().append(setups);
            self.commit(start, f);
            return;
        }
        let fresh = self.spare.pop().unwrap_or_default();
        self.starts.push(start as u32);
        self.segments.push(std::mem::replace(setups, fresh));
        self.open = false;
        self.commit(start, f);
    }

    /// An empty list to set up into and hand to `append`: a spare one (its memory kept), or a new one.
    pub fn spare_list(&mut self) -> Setups {
        self.spare.pop().unwrap_or_default()
    }

    /// Keeps the memory of an emptied list (`append` leaves one) for `spare_list`.
    pub fn recycle(&mut self, mut list: Setups) {
        if list.prims.capacity() > 0 {
            list.clear();
            self.spare.push(list);
        }
    }

    /// The list primitives can be set up into directly (no move afterwards); `commit` then bins them.
    pub fn setups(&mut self) -> &mut Setups {
        if !self.open {
            self.starts.push(self.len() as u32);
            self.segments.push(self.spare.pop().unwrap_or_default());
            self.open = true;
        }
        self.segments.last_mut().expect("an open segment")
    }

    /// Bins the primitives from index `start` on (all in the last segment), all drawn with `f`.
    pub fn commit(&mut self, start: usize, f: &FragState) {
        self.commit_with(start, f, self.general);
    }

    /// Bins the primitives from index `start` on as `commit` does, with the general fragment kernel (pixel
    /// rectangles, whose fragments only it draws).
    pub fn commit_general(&mut self, start: usize, f: &FragState) {
        self.commit_with(start, f, true);
    }

    fn commit_with(&mut self, start: usize, f: &FragState, general: bool) {
        if start == self.len() {
            return;
        }
        match self.runs.last() {
            Some((_, last, _, g)) if last == f && *g == general => {}
            _ => {
                let kernel = if general { fragment::general } else { fragment::kernel(f.key()) };
                self.runs.push((start as u32, f.clone(), kernel, general));
            }
        }
        let base = *self.starts.last().expect("a segment") as usize;
        let seg = self.segments.last().expect("a segment");
        for (k, s) in seg.prims.iter().enumerate().skip(start - base) {
            let b = s.bbox;
            let (b0, b1) = ((b[1] / TILE) as usize, ((b[3] - 1) / TILE) as usize);
            if self.bands.len() <= b1 {
                self.bands.resize_with(b1 + 1, Vec::new);
            }
            for band in &mut self.bands[b0..=b1] {
                band.push((base + k) as u32);
            }
        }
    }

    /// How many primitives wait.
    pub fn len(&self) -> usize {
        self.starts.last().map_or(0, |&s| s as usize + self.segments.last().map_or(0, Setups::len))
    }

    /// Whether nothing waits.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Whether the bins should be rasterized now.
    pub fn full(&self) -> bool {
        self.len() >= MAX_BINNED
    }

    /// Rasterizes everything binned into `fb` and empties the bins.
    pub fn flush<C: ColorStorage>(&mut self, fb: &mut Framebuffer<C>) {
        if self.is_empty() {
            self.reset();
            return;
        }
        let (w, h) = (fb.width(), fb.height());
        let band_len = TILE as usize * w;
        let (color, depth, stencil) = fb.planes_mut();
        // Memory is bottom-up, so band 0 (the top rows) is the last chunk.
        let colors: Vec<&mut [[u8; 4]]> = color.rchunks_mut(band_len).collect();
        let mut depths: Vec<&mut [u32]> = depth.rchunks_mut(band_len).collect();
        depths.resize_with(colors.len(), || &mut []);
        let mut stencils: Vec<&mut [u8]> = stencil.rchunks_mut(band_len).collect();
        stencils.resize_with(colors.len(), || &mut []);
        let (segments, starts, runs, bands) = (&self.segments, &self.starts, &self.runs, &self.bands);
        colors.into_par_iter().zip(depths).zip(stencils).enumerate().for_each(|(b, ((color, depth), stencil))| {
            let Some(list) = bands.get(b) else { return };
            let j0 = b as i32 * TILE;
            let mut band = Band { color, depth, stencil, width: w, j0, j1: (j0 + TILE).min(h as i32) };
            // The band's primitives come in order, so the run and the segment of each are found by walking the
            // runs and the segments forward.
            let (mut run, mut seg) = (0, 0);
            let mut next_seg = starts.get(1).copied().unwrap_or(u32::MAX);
            for &p in list {
                while run + 1 < runs.len() && runs[run + 1].0 <= p {
                    run += 1;
                }
                while p >= next_seg {
                    seg += 1;
                    next_seg = starts.get(seg + 1).copied().unwrap_or(u32::MAX);
                }
                let (_, f, kernel, _) = &runs[run];
                let list = &segments[seg];
                let s = &list.prims[(p - starts[seg]) as usize];
                kernel(f, &mut band, fragment::SetupRef { setup: s, vary: list.varyings(s) });
            }
        });
        self.reset();
    }

    /// Empties the bins, keeping the segments' memory for the next ones.
    fn reset(&mut self) {
        for mut seg in self.segments.drain(..) {
            seg.clear();
            self.spare.push(seg);
        }
        self.starts.clear();
        self.open = false;
        self.runs.clear();
        for b in &mut self.bands {
            b.clear();
        }
    }
}

/// The pixels [lo, hi) of row `j` inside all `edges`, within [x0, x1). A row of at most `NARROW` candidate
/// pixels tests each of them (a few multiply-adds, where solving takes a 64-bit division per edge, tens of cycles
/// each); wider rows are solved. The covered pixels of a row are one run (the interior is convex), so both give
/// the same span.
#[inline(always)]
fn row_span(edges: &[Edge], j: i32, x0: i32, x1: i32) -> (i32, i32) {
    const NARROW: i32 = 4;
    if x1 - x0 <= NARROW {
        let b: [i64; 4] = std::array::from_fn(|k| edges.get(k).map_or(1, |e| e.dy * j as i64 + e.c));
        let inside = |i: i32| edges.iter().zip(&b).all(|(e, &b)| e.dx * i as i64 + b > 0);
        let Some(lo) = (x0..x1).find(|&i| inside(i)) else { return (0, 0) };
        let hi = (lo + 1..x1).find(|&i| !inside(i)).unwrap_or(x1);
        return (lo, hi);
    }
    let (mut lo, mut hi) = (x0 as i64, x1 as i64);
    for e in edges {
        // E(i) = dx·i + b > 0.
        let b = e.dy * j as i64 + e.c;
        match e.dx.signum() {
            1 => lo = lo.max((-b).div_euclid(e.dx) + 1),
            -1 => hi = hi.min(-((-b).div_euclid(-e.dx))),
            _ if b <= 0 => return (0, 0),
            _ => {}
        }
    }
    if lo >= hi { (0, 0) } else { (lo as i32, hi as i32) }
}

/// The covered span of each row of a primitive in rows [j0, j1): `next` gives `(j, i0, i1)`, the pixels [i0, i1)
/// of row j inside the primitive, solved from its edges (`row_span`). An iterator with always-inlined methods rather
/// than a function taking a closure, so that the fragment kernel calling it is compiled as one piece inside its
/// AVX2 wrapper (a closure's body may be left outside it).
pub struct Cover<'a> {
    edges: &'a [Edge],
    x0: i32,
    x1: i32,
    j: i32,
    jb: i32,
}

impl<'a> Cover<'a> {
    /// The rows of `s` in [j0, j1).
    #[inline(always)]
    pub fn new(s: &'a Setup, j0: i32, j1: i32) -> Cover<'a> {
        let [x0, y0, x1, y1] = s.bbox;
        Cover { edges: &s.edges[..s.n_edges as usize], x0, x1, j: y0.max(j0), jb: y1.min(j1) }
    }
}

impl Iterator for Cover<'_> {
    type Item = (i32, i32, i32);

    /// The next row with covered pixels: (j, i0, i1).
    #[inline(always)]
    fn next(&mut self) -> Option<(i32, i32, i32)> {
        while self.j < self.jb {
            let j = self.j;
            self.j += 1;
            let (lo, hi) = row_span(self.edges, j, self.x0, self.x1);
            if lo < hi {
                return Some((j, lo, hi));
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(e: &Edge, i: i32, j: i32) -> i64 {
        e.dx * i as i64 + e.dy * j as i64 + e.c
    }

    /// The span solver agrees with testing every pixel.
    #[test]
    fn spans_match_per_pixel_tests() {
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 33) as i64 % 2001) - 1000
        };
        for _ in 0..2000 {
            let edges: Vec<Edge> = (0..3).map(|_| Edge { dx: next(), dy: next(), c: next() * 50 }).collect();
            // The whole range (solved) and narrow ones (tested pixel by pixel).
            let x = (next() % 20) as i32;
            for (x0, x1) in [(-20, 20), (x, x + 1), (x, x + 3), (x - 1, x + 3)] {
                for j in -5..5 {
                    let (lo, hi) = row_span(&edges, j, x0, x1);
                    assert!(lo >= hi || (x0 <= lo && hi <= x1), "span [{lo}, {hi}) outside [{x0}, {x1})");
                    for i in x0..x1 {
                        let inside = edges.iter().all(|e| eval(e, i, j) > 0);
                        assert_eq!(inside, i >= lo && i < hi, "edges {edges:?} row {j} pixel {i} in [{x0}, {x1})");
                    }
                }
            }
        }
    }
}
