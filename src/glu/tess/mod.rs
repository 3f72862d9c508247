//! GLU 1.3's polygon tessellator (GLU 1.3 §5, gluNewTess … gluTessEndPolygon), in safe f64 code.
//!
//! A [`Tessellator`] takes polygons as contours of vertices, each vertex carrying the caller's data `D`, and
//! answers every call with the [`Event`]s the C callbacks would receive, in order: errors, combine requests,
//! then the primitives. The FFI (`ffi/glu.rs`) replays them into the callbacks a C program registered.
//!
//! The state machine follows SGI libtess (Mesa GLU 9.0.2's `tess.c`): a call in the wrong state reports the
//! missing call (GLU_TESS_MISSING_BEGIN_POLYGON, _BEGIN_CONTOUR, _END_CONTOUR, _END_POLYGON) and makes it, except
//! that a missing gluTessEndPolygon discards the polygon; coordinates beyond ±10^150 are clamped and reported
//! (GLU_TESS_COORD_TOO_LARGE); gluTessProperty's GLU_TESS_WINDING_RULE with an integer that names no rule sets
//! GLU_TESS_BOUNDARY_ONLY instead (libtess's switch falls through), a non-integer is GLU_INVALID_VALUE.
//!
//! The tessellation (module `arrange`, then `sweep`): the vertices are projected onto the polygon's plane
//! (`project`, libtess's normal and sign conventions), the contours' planar arrangement is computed (vertices
//! merged, edges split at crossings with a combine request each, as libtess asks), each segment's winding
//! numbers found by a sweep, and the region the winding rule selects is triangulated by a second sweep that
//! builds and triangulates monotone pieces as it goes. Like libtess, one contour of at most 100 vertices whose
//! fan from its first vertex is consistently oriented is output as that fan when no edge flags are asked for.
//!
//! Output differs from libtess's in the triangles chosen (the same region is covered: GLU's triangle fans and
//! strips become one GL_TRIANGLES list), in the order of the combine requests for crossings (sweep order), and in
//! vertices lying within 10^-13 of the polygon's extent from an edge or crossing point, which are snapped onto it.

mod arrange;
mod project;
mod sweep;

pub use arrange::CombineRequest;
use arrange::VRef;

/// GLU_TESS_MAX_COORD: coordinates are clamped to ±this.
pub const MAX_COORD: f64 = 1.0e150;

/// libtess's private GLU_TESS_MESH callback: accepted (no error) and never called.
pub const GLU_TESS_MESH: u32 = 100112;

// The tessellator's callbacks, properties, winding rules and errors: glu.h's constants (`glu::enums`).
pub use super::enums::{
    GLU_TESS_BEGIN, GLU_TESS_BEGIN_DATA, GLU_TESS_BOUNDARY_ONLY, GLU_TESS_COMBINE, GLU_TESS_COMBINE_DATA,
    GLU_TESS_COORD_TOO_LARGE, GLU_TESS_EDGE_FLAG, GLU_TESS_EDGE_FLAG_DATA, GLU_TESS_END, GLU_TESS_END_DATA,
    GLU_TESS_ERROR, GLU_TESS_ERROR_DATA, GLU_TESS_MISSING_BEGIN_CONTOUR, GLU_TESS_MISSING_BEGIN_POLYGON,
    GLU_TESS_MISSING_END_CONTOUR, GLU_TESS_MISSING_END_POLYGON, GLU_TESS_NEED_COMBINE_CALLBACK, GLU_TESS_TOLERANCE,
    GLU_TESS_VERTEX, GLU_TESS_VERTEX_DATA, GLU_TESS_WINDING_ABS_GEQ_TWO, GLU_TESS_WINDING_NEGATIVE,
    GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_POSITIVE, GLU_TESS_WINDING_RULE,
};

use super::{GLU_INVALID_ENUM, GLU_INVALID_VALUE};
use crate::enums::{GL_LINE_LOOP, GL_TRIANGLE_FAN, GL_TRIANGLES};

/// The most vertices libtess's quick path (its vertex cache) holds.
const CACHE: usize = 100;

/// GLU_TESS_WINDING_RULE: which winding numbers are inside the polygon.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WindingRule {
    /// GLU_TESS_WINDING_ODD: odd winding numbers (the default).
    Odd,
    /// GLU_TESS_WINDING_NONZERO.
    NonZero,
    /// GLU_TESS_WINDING_POSITIVE.
    Positive,
    /// GLU_TESS_WINDING_NEGATIVE.
    Negative,
    /// GLU_TESS_WINDING_ABS_GEQ_TWO: |w| >= 2.
    AbsGeqTwo,
}

impl WindingRule {
    /// Whether a region of winding number `w` is inside.
    pub fn inside(self, w: i32) -> bool {
        match self {
            WindingRule::Odd => w & 1 != 0,
            WindingRule::NonZero => w != 0,
            WindingRule::Positive => w > 0,
            WindingRule::Negative => w < 0,
            WindingRule::AbsGeqTwo => w >= 2 || w <= -2,
        }
    }

    /// The rule a GLU_TESS_WINDING_* value names.
    pub fn from_enum(e: u32) -> Option<WindingRule> {
        Some(match e {
            GLU_TESS_WINDING_ODD => WindingRule::Odd,
            GLU_TESS_WINDING_NONZERO => WindingRule::NonZero,
            GLU_TESS_WINDING_POSITIVE => WindingRule::Positive,
            GLU_TESS_WINDING_NEGATIVE => WindingRule::Negative,
            GLU_TESS_WINDING_ABS_GEQ_TWO => WindingRule::AbsGeqTwo,
            _ => return None,
        })
    }

    /// Its GLU_TESS_WINDING_* value.
    pub fn to_enum(self) -> u32 {
        match self {
            WindingRule::Odd => GLU_TESS_WINDING_ODD,
            WindingRule::NonZero => GLU_TESS_WINDING_NONZERO,
            WindingRule::Positive => GLU_TESS_WINDING_POSITIVE,
            WindingRule::Negative => GLU_TESS_WINDING_NEGATIVE,
            WindingRule::AbsGeqTwo => GLU_TESS_WINDING_ABS_GEQ_TWO,
        }
    }
}

/// A vertex of the output: one the caller gave (its data), or the one the k-th combine request of the same
/// gluTessEndPolygon returned.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Vertex<D> {
    /// A vertex given to gluTessVertex: its data.
    Input(D),
    /// The vertex the k-th combine request answered.
    Combined(usize),
}

/// What a callback receives, in order; `polygon_data` is gluTessBeginPolygon's pointer (for the *_DATA forms).
///
/// Replaying: `Combine` asks for a vertex (the k-th `Combine` of the output is `Vertex::Combined(k)`); when none is
/// returned, a merge (`needed: false`) takes its first vertex, a crossing (`needed: true`) is GLU_TESS_NEED_
/// COMBINE_CALLBACK, reported once per polygon, and the polygon's primitives are then not output (as libtess).
#[derive(Clone, Debug, PartialEq)]
#[allow(missing_docs)]
pub enum Event<D, P> {
    /// GLU_TESS_ERROR: a GLU error code.
    Error { code: u32, polygon_data: P },
    /// GLU_TESS_COMBINE: the request, with its vertices' data.
    Combine { request: CombineRequest, data: [Option<Vertex<D>>; 4], polygon_data: P },
    /// GLU_TESS_BEGIN: GL_TRIANGLES, GL_TRIANGLE_FAN or GL_LINE_LOOP.
    Begin { mode: u32, polygon_data: P },
    /// GLU_TESS_EDGE_FLAG: whether the edges from the next vertex on lie on the region's boundary.
    EdgeFlag { boundary: bool, polygon_data: P },
    /// GLU_TESS_VERTEX.
    Vertex { vertex: Vertex<D>, polygon_data: P },
    /// GLU_TESS_END.
    End { polygon_data: P },
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum State {
    Dormant,
    InPolygon,
    InContour,
}

/// A GLU tessellation object (gluNewTess): its properties, state and the polygon being described.
///
/// ```
/// use softgl::glu::tess::{Event, Tessellator, Vertex};
/// let mut t: Tessellator<u32, ()> = Tessellator::new();
/// t.begin_polygon(());
/// t.begin_contour();
/// for (i, p) in [[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [2.0, 2.0, 0.0], [0.0, 2.0, 0.0]].iter().enumerate() {
///     t.vertex(*p, i as u32);
/// }
/// t.end_contour();
/// let out = t.end_polygon();
/// let vertices = out.iter().filter(|e| matches!(e, Event::Vertex { .. })).count();
/// assert_eq!(vertices, 4); // a convex contour comes out as its fan
/// assert!(out.contains(&Event::Vertex { vertex: Vertex::Input(2), polygon_data: () }));
/// ```
#[derive(Clone, Debug)]
pub struct Tessellator<D, P> {
    state: State,
    normal: [f64; 3],
    tolerance: f64,
    rule: WindingRule,
    boundary_only: bool,
    edge_flags: bool,
    polygon_data: P,
    coords: Vec<[f64; 3]>,
    data: Vec<D>,
    contours: Vec<Vec<usize>>,
    /// libtess's vertex cache still holds the whole polygon (one contour, at most 100 vertices).
    cached: bool,
    /// A contour began after vertices were given: its first vertex ends the cache.
    empty_cache: bool,
}

impl<D: Copy, P: Copy + Default> Default for Tessellator<D, P> {
    fn default() -> Self {
        Self::new()
    }
}

impl<D: Copy, P: Copy + Default> Tessellator<D, P> {
    /// gluNewTess: winding rule ODD, no boundary only, tolerance 0, normal (0, 0, 0).
    pub fn new() -> Self {
        Tessellator {
            state: State::Dormant,
            normal: [0.0; 3],
            tolerance: 0.0,
            rule: WindingRule::Odd,
            boundary_only: false,
            edge_flags: false,
            polygon_data: P::default(),
            coords: Vec::new(),
            data: Vec::new(),
            contours: Vec::new(),
            cached: true,
            empty_cache: false,
        }
    }

    fn error(&self, out: &mut Vec<Event<D, P>>, code: u32) {
        out.push(Event::Error { code, polygon_data: self.polygon_data });
    }

    /// libtess's GotoState: makes the missing calls one level at a time, reporting each.
    fn require(&mut self, target: State, out: &mut Vec<Event<D, P>>) {
        while self.state != target {
            if self.state < target {
                match self.state {
                    State::Dormant => {
                        self.error(out, GLU_TESS_MISSING_BEGIN_POLYGON);
                        self.begin_polygon_into(P::default(), out);
                    }
                    _ => {
                        self.error(out, GLU_TESS_MISSING_BEGIN_CONTOUR);
                        self.begin_contour_into(out);
                    }
                }
            } else {
                match self.state {
                    State::InContour => {
                        self.error(out, GLU_TESS_MISSING_END_CONTOUR);
                        self.state = State::InPolygon;
                    }
                    _ => {
                        self.error(out, GLU_TESS_MISSING_END_POLYGON);
                        self.make_dormant();
                    }
                }
            }
        }
    }

    fn make_dormant(&mut self) {
        self.state = State::Dormant;
        self.coords.clear();
        self.data.clear();
        self.contours.clear();
    }

    /// gluTessProperty, with libtess's checks: GLU_TESS_TOLERANCE outside [0, 1] and a non-integer winding rule
    /// are GLU_INVALID_VALUE, an integer winding rule that names no rule sets GLU_TESS_BOUNDARY_ONLY to
    /// `value != 0`, any other `which` is GLU_INVALID_ENUM.
    pub fn property(&mut self, which: u32, value: f64) -> Vec<Event<D, P>> {
        let mut out = Vec::new();
        match which {
            GLU_TESS_TOLERANCE => {
                // Written as libtess writes it: NaN passes.
                #[allow(clippy::manual_range_contains)]
                if value < 0.0 || value > 1.0 {
                    self.error(&mut out, GLU_INVALID_VALUE);
                } else {
                    self.tolerance = value;
                }
            }
            GLU_TESS_WINDING_RULE => {
                // libtess converts to GLenum and compares back: only integers in GLenum's range survive.
                if value.trunc() == value && (0.0..4294967296.0).contains(&value) {
                    match WindingRule::from_enum(value as u32) {
                        Some(r) => self.rule = r,
                        None => self.boundary_only = value != 0.0,
                    }
                } else {
                    self.error(&mut out, GLU_INVALID_VALUE);
                }
            }
            GLU_TESS_BOUNDARY_ONLY => self.boundary_only = value != 0.0,
            _ => self.error(&mut out, GLU_INVALID_ENUM),
        }
        out
    }

    /// gluGetTessProperty: the value (0 and GLU_INVALID_ENUM for an unknown `which`).
    pub fn get_property(&self, which: u32) -> (f64, Vec<Event<D, P>>) {
        let mut out = Vec::new();
        let v = match which {
            GLU_TESS_TOLERANCE => self.tolerance,
            GLU_TESS_WINDING_RULE => self.rule.to_enum() as f64,
            GLU_TESS_BOUNDARY_ONLY => self.boundary_only as u8 as f64,
            _ => {
                self.error(&mut out, GLU_INVALID_ENUM);
                0.0
            }
        };
        (v, out)
    }

    /// The winding rule.
    pub fn winding_rule(&self) -> WindingRule {
        self.rule
    }

    /// Sets the winding rule.
    pub fn set_winding_rule(&mut self, rule: WindingRule) {
        self.rule = rule;
    }

    /// Sets GLU_TESS_BOUNDARY_ONLY: output the region's boundary as line loops instead of triangles.
    pub fn set_boundary_only(&mut self, on: bool) {
        self.boundary_only = on;
    }

    /// gluTessNormal: (0, 0, 0) computes the normal from the vertices.
    pub fn normal(&mut self, x: f64, y: f64, z: f64) {
        self.normal = [x, y, z];
    }

    /// Whether an edge-flag callback is registered: output is then separate triangles with edge flags marking
    /// the edges on the region's boundary.
    pub fn set_edge_flags(&mut self, on: bool) {
        self.edge_flags = on;
    }

    /// An error for the error callback (gluTessCallback's GLU_INVALID_ENUM), with the current polygon data.
    pub fn error_event(&self, code: u32) -> Event<D, P> {
        Event::Error { code, polygon_data: self.polygon_data }
    }

    /// gluDeleteTess's check: the errors of the calls missing to end the polygon being described.
    pub fn delete(&mut self) -> Vec<Event<D, P>> {
        let mut out = Vec::new();
        self.require(State::Dormant, &mut out);
        out
    }

    fn begin_polygon_into(&mut self, polygon_data: P, out: &mut Vec<Event<D, P>>) {
        self.require(State::Dormant, out);
        self.state = State::InPolygon;
        self.coords.clear();
        self.data.clear();
        self.contours.clear();
        self.cached = true;
        self.empty_cache = false;
        self.polygon_data = polygon_data;
    }

    /// gluTessBeginPolygon.
    pub fn begin_polygon(&mut self, polygon_data: P) -> Vec<Event<D, P>> {
        let mut out = Vec::new();
        self.begin_polygon_into(polygon_data, &mut out);
        out
    }

    fn begin_contour_into(&mut self, out: &mut Vec<Event<D, P>>) {
        self.require(State::InPolygon, out);
        self.state = State::InContour;
        if !self.coords.is_empty() {
            self.empty_cache = true;
        }
        self.contours.push(Vec::new());
    }

    /// gluTessBeginContour.
    pub fn begin_contour(&mut self) -> Vec<Event<D, P>> {
        let mut out = Vec::new();
        self.begin_contour_into(&mut out);
        out
    }

    /// gluTessVertex: coordinates beyond ±10^150 are clamped (GLU_TESS_COORD_TOO_LARGE).
    pub fn vertex(&mut self, coords: [f64; 3], data: D) -> Vec<Event<D, P>> {
        let mut out = Vec::new();
        self.require(State::InContour, &mut out);
        if self.empty_cache {
            self.cached = false;
            self.empty_cache = false;
        }
        let mut too_large = false;
        let mut c = coords;
        for x in &mut c {
            if *x < -MAX_COORD {
                *x = -MAX_COORD;
                too_large = true;
            }
            if *x > MAX_COORD {
                *x = MAX_COORD;
                too_large = true;
            }
        }
        if too_large {
            self.error(&mut out, GLU_TESS_COORD_TOO_LARGE);
        }
        if self.coords.len() >= CACHE {
            self.cached = false;
        }
        self.coords.push(c);
        self.data.push(data);
        if let Some(last) = self.contours.last_mut() {
            last.push(self.coords.len() - 1);
        }
        out
    }

    /// gluTessEndContour.
    pub fn end_contour(&mut self) -> Vec<Event<D, P>> {
        let mut out = Vec::new();
        self.require(State::InContour, &mut out);
        self.state = State::InPolygon;
        out
    }

    /// gluTessEndPolygon: the tessellation of the polygon described.
    pub fn end_polygon(&mut self) -> Vec<Event<D, P>> {
        let mut out = Vec::new();
        self.require(State::InPolygon, &mut out);
        self.state = State::Dormant;
        if !(self.cached && !self.edge_flags && self.quick(&mut out)) {
            self.tessellate(&mut out);
        }
        self.polygon_data = P::default();
        self.coords.clear();
        self.data.clear();
        self.contours.clear();
        out
    }

    /// libtess's renderCache: one contour output as the fan from its first vertex when that fan is consistently
    /// oriented. Returns false when the general path must run.
    fn quick(&self, out: &mut Vec<Event<D, P>>) -> bool {
        let n = self.coords.len();
        if n < 3 {
            return true;
        }
        let Some(sign) = project::fan_sign(&self.coords, self.normal) else {
            return false;
        };
        let draw = match self.rule {
            _ if sign == 0 => false,
            WindingRule::Odd | WindingRule::NonZero => true,
            WindingRule::Positive => sign > 0,
            WindingRule::Negative => sign < 0,
            WindingRule::AbsGeqTwo => false,
        };
        if !draw {
            return true;
        }
        let pd = self.polygon_data;
        let mode = if self.boundary_only {
            GL_LINE_LOOP
        } else if n > 3 {
            GL_TRIANGLE_FAN
        } else {
            GL_TRIANGLES
        };
        out.push(Event::Begin { mode, polygon_data: pd });
        let order: Vec<usize> =
            if sign > 0 { (0..n).collect() } else { std::iter::once(0).chain((1..n).rev()).collect() };
        for i in order {
            out.push(Event::Vertex { vertex: Vertex::Input(self.data[i]), polygon_data: pd });
        }
        out.push(Event::End { polygon_data: pd });
        true
    }

    fn vref(&self, v: VRef) -> Vertex<D> {
        match v {
            VRef::Input(i) => Vertex::Input(self.data[i]),
            VRef::Combined(k) => Vertex::Combined(k),
        }
    }

    /// The general path: arrangement, winding numbers, triangles or boundary loops.
    fn tessellate(&self, out: &mut Vec<Event<D, P>>) {
        let pd = self.polygon_data;
        let st = project::project(&self.coords, &self.contours, self.normal);
        let arr = arrange::build(&self.coords, &st, &self.contours);
        for c in &arr.combines {
            let data = c.data.map(|d| d.map(|v| self.vref(v)));
            out.push(Event::Combine { request: c.clone(), data, polygon_data: pd });
        }
        let boundary = sweep::classify(&arr.nodes, &arr.segs, self.rule);
        let vertex = |n: usize| Event::Vertex { vertex: self.vref(arr.nodes[n].vref), polygon_data: pd };
        if self.boundary_only {
            for lp in sweep::boundary_loops(&arr.nodes, &boundary) {
                out.push(Event::Begin { mode: GL_LINE_LOOP, polygon_data: pd });
                out.extend(lp.iter().map(|&n| vertex(n)));
                out.push(Event::End { polygon_data: pd });
            }
            return;
        }
        let tris = sweep::triangulate(&arr.nodes, &boundary);
        if tris.is_empty() {
            return;
        }
        out.push(Event::Begin { mode: GL_TRIANGLES, polygon_data: pd });
        let edges: std::collections::HashSet<(usize, usize)> =
            boundary.iter().map(|(s, _)| (s.a.min(s.b), s.a.max(s.b))).collect();
        let mut flag: Option<bool> = None;
        for t in &tris {
            for k in 0..3 {
                if self.edge_flags {
                    let (a, b) = (t[k], t[(k + 1) % 3]);
                    let on = edges.contains(&(a.min(b), a.max(b)));
                    if flag != Some(on) {
                        flag = Some(on);
                        out.push(Event::EdgeFlag { boundary: on, polygon_data: pd });
                    }
                }
                out.push(vertex(t[k]));
            }
        }
        out.push(Event::End { polygon_data: pd });
    }
}

#[cfg(test)]
mod tests;
