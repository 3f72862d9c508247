//! The sweep over the arrangement, in the order of s then t (a sweep line turned infinitesimally):
//!
//! 1. `classify`: the winding number below each segment, from the segment below it when it enters the sweep;
//!    a segment is on the boundary of the region when the winding rule selects exactly one of its sides.
//! 2. `triangulate`: a second sweep over the boundary segments alone, whose gaps alternate outside / inside.
//!    Each inside gap carries the reflex chain of its not yet triangulated vertices (the stack of the
//!    classic monotone-polygon triangulation, de Berg et al. §3.3), so that the monotone pieces are
//!    triangulated as the sweep makes them: a vertex continuing a chain cuts the ears it makes convex; a vertex
//!    on the other chain fans over the stack; a split vertex (a region starting inside a gap) connects to the
//!    gap's last vertex, one side keeping the chain; a merge vertex (two gaps joining) keeps both chains until
//!    the next vertex in the gap connects to it. Every triangle is counter-clockwise in the sweep plane.
//! 3. `boundary_loops`: the boundary segments directed with the region on their left, linked into loops.

use super::WindingRule;
use super::arrange::{Node, Seg, cmp, orient};

/// The segments on the region's boundary: (segment, whether the region lies above it).
pub(super) fn classify(nodes: &[Node], segs: &[Seg], rule: WindingRule) -> Vec<(Seg, bool)> {
    let events = events(nodes, segs);
    let mut below = vec![0i32; segs.len()];
    let mut active: Vec<usize> = Vec::new();
    for ev in &events {
        let v = nodes[ev.node].st;
        let (pos, _) = remove_left(&mut active, segs, ev.node);
        let pos = pos.unwrap_or_else(|| position(&active, nodes, segs, v));
        let mut base = if pos > 0 { below[active[pos - 1]] + segs[active[pos - 1]].w } else { 0 };
        for (k, &r) in ev.right.iter().enumerate() {
            below[r] = base;
            base += segs[r].w;
            active.insert(pos + k, r);
        }
    }
    segs.iter()
        .enumerate()
        .filter_map(|(i, s)| {
            let (lo, hi) = (rule.inside(below[i]), rule.inside(below[i] + s.w));
            (lo != hi).then_some((*s, hi))
        })
        .collect()
}

/// An event of the sweep: a node and the segments leaving it to the right, bottom to top.
struct Event {
    node: usize,
    right: Vec<usize>,
}

/// The nodes that segments touch, in sweep order, each with its right segments sorted bottom to top.
fn events(nodes: &[Node], segs: &[Seg]) -> Vec<Event> {
    let mut right: Vec<Vec<usize>> = vec![Vec::new(); nodes.len()];
    let mut touched = vec![false; nodes.len()];
    for (i, s) in segs.iter().enumerate() {
        right[s.a].push(i);
        touched[s.a] = true;
        touched[s.b] = true;
    }
    let mut order: Vec<usize> = (0..nodes.len()).filter(|&n| touched[n]).collect();
    order.sort_by(|&x, &y| cmp(nodes[x].st, nodes[y].st));
    order
        .into_iter()
        .map(|n| {
            let mut r = std::mem::take(&mut right[n]);
            let v = nodes[n].st;
            // Bottom to top: y above x when y's far end lies left of v→x's far end.
            r.sort_by(|&x, &y| {
                let o = orient(v, nodes[segs[x].b].st, nodes[segs[y].b].st);
                0.0f64.partial_cmp(&o).unwrap_or(std::cmp::Ordering::Equal)
            });
            Event { node: n, right: r }
        })
        .collect()
}

/// Removes the active segments ending at `node`: returns the index of the first one removed (where the right
/// segments go) and how many there were.
fn remove_left(active: &mut Vec<usize>, segs: &[Seg], node: usize) -> (Option<usize>, usize) {
    let first = active.iter().position(|&s| segs[s].b == node);
    let before = active.len();
    active.retain(|&s| segs[s].b != node);
    (first, before - active.len())
}

/// How many active segments lie below the point `v`.
fn position(active: &[usize], nodes: &[Node], segs: &[Seg], v: [f64; 2]) -> usize {
    active.partition_point(|&s| orient(nodes[segs[s].a].st, nodes[segs[s].b].st, v) > 0.0)
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Side {
    Lower,
    Upper,
    Start,
}

type Stack = Vec<(usize, Side)>;

/// The untriangulated part of an inside gap: one reflex chain, or two that end at the merge vertex both share
/// (until the next vertex of the gap connects to it).
#[derive(Debug)]
enum Gap {
    Single(Stack),
    Pair(Stack, Stack),
}

/// The triangles' collector: node triples, counter-clockwise in the sweep plane, degenerate ones dropped.
struct Tris<'a> {
    nodes: &'a [Node],
    out: Vec<[usize; 3]>,
}

impl Tris<'_> {
    fn add(&mut self, a: usize, b: usize, c: usize) {
        let o = orient(self.nodes[a].st, self.nodes[b].st, self.nodes[c].st);
        if o > 0.0 {
            self.out.push([a, b, c]);
        } else if o < 0.0 {
            self.out.push([a, c, b]);
        }
    }

    /// `v` closes the stack's polygon: a fan over the whole stack.
    fn finish(&mut self, s: &Stack, v: usize) {
        for w in s.windows(2) {
            self.add(v, w[0].0, w[1].0);
        }
    }

    /// The monotone triangulation's step for `v` on `side` of the stack's polygon.
    fn step(&mut self, mut s: Stack, v: usize, side: Side) -> Stack {
        if s.len() < 2 {
            s.push((v, side));
            return s;
        }
        let top = s[s.len() - 1];
        if top.1 != side {
            self.finish(&s, v);
            return vec![top, (v, side)];
        }
        let mut last = top;
        s.pop();
        while let Some(&prev) = s.last() {
            let o = orient(self.nodes[prev.0].st, self.nodes[last.0].st, self.nodes[v].st);
            let convex = if side == Side::Upper { o < 0.0 } else { o > 0.0 };
            if !convex {
                break;
            }
            self.add(prev.0, last.0, v);
            last = prev;
            s.pop();
        }
        s.push(last);
        s.push((v, side));
        s
    }

    /// `v` continues the gap's lower or upper chain.
    fn side(&mut self, g: Gap, v: usize, side: Side) -> Stack {
        match g {
            Gap::Single(s) => self.step(s, v, side),
            Gap::Pair(lower, upper) => {
                if side == Side::Lower {
                    self.finish(&lower, v);
                    self.step(upper, v, Side::Lower)
                } else {
                    self.finish(&upper, v);
                    self.step(lower, v, Side::Upper)
                }
            }
        }
    }

    /// `v` ends the gap.
    fn end(&mut self, g: Gap, v: usize) {
        match g {
            Gap::Single(s) => self.finish(&s, v),
            Gap::Pair(lower, upper) => {
                self.finish(&lower, v);
                self.finish(&upper, v);
            }
        }
    }

    /// `v` starts an outside region inside the gap: the gaps below and above it.
    fn split(&mut self, g: Gap, v: usize) -> (Stack, Stack) {
        match g {
            Gap::Pair(lower, upper) => (self.step(lower, v, Side::Upper), self.step(upper, v, Side::Lower)),
            Gap::Single(s) => {
                let top = s[s.len() - 1];
                match top.1 {
                    Side::Lower => (vec![top, (v, Side::Upper)], self.step(s, v, Side::Lower)),
                    Side::Upper => (self.step(s, v, Side::Upper), vec![top, (v, Side::Lower)]),
                    Side::Start => (vec![top, (v, Side::Upper)], vec![top, (v, Side::Lower)]),
                }
            }
        }
    }
}

/// The triangles tiling the region bounded by `boundary` (from `classify`).
pub(super) fn triangulate(nodes: &[Node], boundary: &[(Seg, bool)]) -> Vec<[usize; 3]> {
    let segs: Vec<Seg> = boundary.iter().map(|b| b.0).collect();
    let inside_above: Vec<bool> = boundary.iter().map(|b| b.1).collect();
    let events = events(nodes, &segs);
    let mut tris = Tris { nodes, out: Vec::new() };
    // Active segments bottom to top, each with the state of the gap above it.
    let mut active: Vec<usize> = Vec::new();
    let mut gaps: Vec<Option<Gap>> = Vec::new();
    for ev in &events {
        let v = ev.node;
        let lo = active.iter().position(|&s| segs[s].b == v);
        let (below, above, pos) = match lo {
            Some(lo) => {
                let hi = active.iter().rposition(|&s| segs[s].b == v).unwrap_or(lo);
                // The gaps between the left segments end at v.
                for g in gaps[lo..hi].iter_mut() {
                    if let Some(g) = g.take() {
                        tris.end(g, v);
                    }
                }
                let below = if lo > 0 { gaps[lo - 1].take().map(|g| tris.side(g, v, Side::Upper)) } else { None };
                let above = gaps[hi].take().map(|g| tris.side(g, v, Side::Lower));
                active.drain(lo..=hi);
                gaps.drain(lo..=hi);
                (below, above, lo)
            }
            None => {
                let p = position(&active, nodes, &segs, nodes[v].st);
                let g = if p > 0 { gaps[p - 1].take() } else { None };
                match g {
                    Some(g) if !ev.right.is_empty() => {
                        let (b, a) = tris.split(g, v);
                        (Some(b), Some(a), p)
                    }
                    Some(g) => {
                        if p > 0 {
                            gaps[p - 1] = Some(g);
                        }
                        continue;
                    }
                    None => (None, None, p),
                }
            }
        };
        let below_inside = pos > 0 && inside_above[active[pos - 1]];
        if ev.right.is_empty() {
            // The gaps below and above v join.
            if pos > 0 {
                gaps[pos - 1] = match (below, above) {
                    _ if !below_inside => None,
                    (Some(b), Some(a)) => Some(Gap::Pair(b, a)),
                    (Some(s), None) | (None, Some(s)) => Some(Gap::Single(s)),
                    (None, None) => Some(Gap::Single(vec![(v, Side::Start)])),
                };
            }
            continue;
        }
        if pos > 0 {
            gaps[pos - 1] =
                if below_inside { Some(Gap::Single(below.unwrap_or_else(|| vec![(v, Side::Start)]))) } else { None };
        }
        let last = ev.right.len() - 1;
        let mut above = above;
        for (k, &r) in ev.right.iter().enumerate() {
            active.insert(pos + k, r);
            let g = if !inside_above[r] {
                None
            } else if k == last {
                Some(Gap::Single(above.take().unwrap_or_else(|| vec![(v, Side::Start)])))
            } else {
                Some(Gap::Single(vec![(v, Side::Start)]))
            };
            gaps.insert(pos + k, g);
        }
    }
    tris.out
}

/// The boundary as closed loops of nodes, each with the region on its left (counter-clockwise around the
/// region, clockwise around its holes). At a vertex where the region touches itself, a loop turns into the
/// outgoing segment nearest clockwise from the one it came in by, so that each loop bounds one face.
pub(super) fn boundary_loops(nodes: &[Node], boundary: &[(Seg, bool)]) -> Vec<Vec<usize>> {
    let directed: Vec<(usize, usize)> =
        boundary.iter().map(|&(s, above)| if above { (s.a, s.b) } else { (s.b, s.a) }).collect();
    let mut out_edges: Vec<Vec<usize>> = vec![Vec::new(); nodes.len()];
    for (i, &(from, _)) in directed.iter().enumerate() {
        out_edges[from].push(i);
    }
    let angle = |from: usize, to: usize| {
        let (p, q) = (nodes[from].st, nodes[to].st);
        (q[1] - p[1]).atan2(q[0] - p[0])
    };
    let mut used = vec![false; directed.len()];
    let mut loops = Vec::new();
    for start in 0..directed.len() {
        if used[start] {
            continue;
        }
        let mut lp = Vec::new();
        let mut e = start;
        loop {
            used[e] = true;
            let (from, to) = directed[e];
            lp.push(from);
            // The way back, and the unused outgoing segment turning least clockwise from it.
            let back = angle(to, from);
            let next = out_edges[to].iter().copied().filter(|&c| !used[c]).min_by(|&x, &y| {
                let cw = |c: usize| {
                    let d = back - angle(to, directed[c].1);
                    if d <= 0.0 { d + std::f64::consts::TAU } else { d }
                };
                cw(x).total_cmp(&cw(y))
            });
            match next {
                Some(n) => e = n,
                None => break,
            }
        }
        loops.push(lp);
    }
    loops
}
