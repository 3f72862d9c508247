//! The planar arrangement of the contours in the sweep plane: coincident vertices merged, every edge split where
//! a vertex lies on it or where it crosses another edge, coincident edges merged with their windings summed.
//! The result is a set of segments that meet only at their end points, each carrying how much the winding
//! number grows when it is crossed from below (right of its left-to-right direction) to above.
//!
//! libtess's combine requests are made here, as libtess makes them: one per merge of two coincident vertices
//! (data = the two vertices, weights ½, ½; not required to answer), one per proper crossing of two edges (data =
//! the right and left end points of the upper edge, then of the lower edge, as the edges stand when the sweep
//! reaches the crossing, i.e. already split at the crossings and vertices to its left; weights from the L1
//! distances in the sweep plane; the vertex is required). Crossings are requested in sweep order (libtess finds
//! them in the order the edges become neighbours, which can differ).

/// A vertex of the output: an input vertex (its index) or the answer of the k-th combine request.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VRef {
    /// The i-th vertex given to gluTessVertex in the polygon.
    Input(usize),
    /// The vertex the k-th combine request made.
    Combined(usize),
}

/// A combine request (GLU_TESS_COMBINE): a new vertex at `coords` made from up to four vertices.
#[derive(Clone, Debug, PartialEq)]
pub struct CombineRequest {
    /// The new vertex's object coordinates.
    pub coords: [f64; 3],
    /// The vertices it is made from (None past the last).
    pub data: [Option<VRef>; 4],
    /// Their weights (summing to 1).
    pub weights: [f32; 4],
    /// Whether a vertex must be returned (a crossing); a merge takes `data[0]` when none is.
    pub needed: bool,
}

/// A node of the arrangement: its sweep-plane position, object coordinates and the vertex it outputs.
#[derive(Clone, Debug)]
pub(super) struct Node {
    pub st: [f64; 2],
    pub coords: [f64; 3],
    pub vref: VRef,
}

/// A segment between nodes `a` < `b` (in sweep order); crossing it upwards adds `w` to the winding number.
#[derive(Clone, Copy, Debug)]
pub(super) struct Seg {
    pub a: usize,
    pub b: usize,
    pub w: i32,
}

/// The arrangement and the combine requests made to build it.
pub(super) struct Arrangement {
    pub nodes: Vec<Node>,
    pub segs: Vec<Seg>,
    pub combines: Vec<CombineRequest>,
}

/// The sweep order: by s, then by t.
pub(super) fn less(p: [f64; 2], q: [f64; 2]) -> bool {
    p[0] < q[0] || (p[0] == q[0] && p[1] < q[1])
}

pub(super) fn cmp(p: [f64; 2], q: [f64; 2]) -> std::cmp::Ordering {
    p[0].total_cmp(&q[0]).then(p[1].total_cmp(&q[1]))
}

/// Twice the signed area of (p, q, r): positive when r lies left of p→q.
pub(super) fn orient(p: [f64; 2], q: [f64; 2], r: [f64; 2]) -> f64 {
    (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
}

fn l1(p: [f64; 2], q: [f64; 2]) -> f64 {
    (p[0] - q[0]).abs() + (p[1] - q[1]).abs()
}

/// Rounds of splitting: each splits the edges at the crossings and vertices found; rounding can make new,
/// tiny crossings, so it runs again until none is found (at most this many times).
const ROUNDS: usize = 8;

/// Builds the arrangement of `contours` (lists of input vertex indices) over the projected vertices `st` with
/// object coordinates `coords`.
pub(super) fn build(coords: &[[f64; 3]], st: &[[f64; 2]], contours: &[Vec<usize>]) -> Arrangement {
    let mut nodes: Vec<Node> =
        (0..coords.len()).map(|i| Node { st: st[i], coords: coords[i], vref: VRef::Input(i) }).collect();
    let mut combines = Vec::new();
    let merge = |nodes: &mut Vec<Node>, keep: usize, gone: usize, combines: &mut Vec<CombineRequest>| {
        combines.push(CombineRequest {
            coords: nodes[keep].coords,
            data: [Some(nodes[keep].vref), Some(nodes[gone].vref), None, None],
            weights: [0.5, 0.5, 0.0, 0.0],
            needed: false,
        });
        nodes[keep].vref = VRef::Combined(combines.len() - 1);
    };

    // Zero-length edges of a contour of three or more edges: the later vertex survives (libtess's
    // RemoveDegenerateEdges); contours left with fewer than three vertices are dropped.
    let mut loops: Vec<Vec<usize>> = Vec::new();
    for c in contours {
        let mut c: Vec<usize> = c.iter().copied().filter(|&i| st[i][0].is_finite() && st[i][1].is_finite()).collect();
        let mut k = 0;
        while c.len() >= 3 && k < c.len() {
            let next = (k + 1) % c.len();
            if nodes[c[k]].st == nodes[c[next]].st {
                merge(&mut nodes, c[next], c[k], &mut combines);
                c.remove(k);
            } else {
                k += 1;
            }
        }
        if c.len() >= 3 {
            loops.push(c);
        }
    }

    // Vertices at the same place in different contours (or apart in one): merged into the first given.
    let mut used: Vec<usize> = loops.iter().flatten().copied().collect();
    used.sort_unstable();
    used.dedup();
    let mut order = used.clone();
    order.sort_by(|&x, &y| cmp(nodes[x].st, nodes[y].st).then(x.cmp(&y)));
    let mut map: Vec<usize> = (0..nodes.len()).collect();
    let mut k = 0;
    while k < order.len() {
        let mut j = k + 1;
        while j < order.len() && nodes[order[j]].st == nodes[order[k]].st {
            merge(&mut nodes, order[k], order[j], &mut combines);
            map[order[j]] = order[k];
            j += 1;
        }
        k = j;
    }

    // The edges, directed left to right with their winding.
    let mut edges: Vec<Seg> = Vec::new();
    for c in &loops {
        for k in 0..c.len() {
            let (p, q) = (map[c[k]], map[c[(k + 1) % c.len()]]);
            if p == q {
                continue;
            }
            if less(nodes[p].st, nodes[q].st) {
                edges.push(Seg { a: p, b: q, w: 1 });
            } else {
                edges.push(Seg { a: q, b: p, w: -1 });
            }
        }
    }
    edges = merge_edges(edges);

    // The snapping distance for rounding noise (intersections, vertices on edges): far below a pixel.
    let mut extent = 0.0f64;
    if let Some(&first) = used.first() {
        let (mut lo, mut hi) = (nodes[first].st, nodes[first].st);
        for &i in &used {
            for d in 0..2 {
                lo[d] = lo[d].min(nodes[i].st[d]);
                hi[d] = hi[d].max(nodes[i].st[d]);
            }
        }
        extent = (hi[0] - lo[0]).max(hi[1] - lo[1]);
    }
    let snap = extent * 1e-13;

    let mut live: Vec<usize> = used.iter().map(|&i| map[i]).collect();
    live.sort_unstable();
    live.dedup();
    for _ in 0..ROUNDS {
        let found = split_round(&mut nodes, &mut live, &mut edges, &mut combines, snap);
        if !found {
            break;
        }
    }
    edges.retain(|e| e.w != 0);
    Arrangement { nodes, segs: edges, combines }
}

/// Merges edges with the same end points, summing their windings.
fn merge_edges(mut edges: Vec<Seg>) -> Vec<Seg> {
    edges.sort_by_key(|e| (e.a, e.b));
    let mut out: Vec<Seg> = Vec::with_capacity(edges.len());
    for e in edges {
        match out.last_mut() {
            Some(l) if l.a == e.a && l.b == e.b => l.w += e.w,
            _ => out.push(e),
        }
    }
    out
}

/// A crossing found in a round: the two edges (upper first) and the point.
struct Crossing {
    up: usize,
    lo: usize,
    p: [f64; 2],
}

/// One round: finds the vertices lying on edges and the proper crossings, makes a node per crossing (with its
/// combine request), splits the edges and merges coincident pieces. Returns whether anything was split.
fn split_round(
    nodes: &mut Vec<Node>,
    live: &mut Vec<usize>,
    edges: &mut Vec<Seg>,
    combines: &mut Vec<CombineRequest>,
    snap: f64,
) -> bool {
    // Split points per edge: (node, position along the edge) filled below.
    let mut splits: Vec<Vec<usize>> = vec![Vec::new(); edges.len()];
    let mut sorted = live.clone();
    sorted.sort_by(|&x, &y| cmp(nodes[x].st, nodes[y].st));

    // Vertices on edges (within the snapping distance of the segment's interior).
    for (ei, e) in edges.iter().enumerate() {
        let (a, b) = (nodes[e.a].st, nodes[e.b].st);
        let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
        let (tlo, thi) = (a[1].min(b[1]) - snap, a[1].max(b[1]) + snap);
        let start = sorted.partition_point(|&n| !less(a, nodes[n].st) || nodes[n].st == a);
        for &n in &sorted[start..] {
            let p = nodes[n].st;
            if !less(p, b) {
                break;
            }
            if p[1] < tlo || p[1] > thi || n == e.a || n == e.b {
                continue;
            }
            let d = orient(a, b, p);
            if d == 0.0 || d.abs() <= snap * len {
                splits[ei].push(n);
            }
        }
    }

    // Proper crossings, found over the edges sorted by their left end.
    let mut by_left: Vec<usize> = (0..edges.len()).collect();
    by_left.sort_by(|&x, &y| cmp(nodes[edges[x].a].st, nodes[edges[y].a].st));
    let mut crossings: Vec<Crossing> = Vec::new();
    for (k, &i) in by_left.iter().enumerate() {
        let (p1, p2) = (nodes[edges[i].a].st, nodes[edges[i].b].st);
        let (plo, phi) = (p1[1].min(p2[1]), p1[1].max(p2[1]));
        let plen = ((p2[0] - p1[0]).powi(2) + (p2[1] - p1[1]).powi(2)).sqrt();
        for &j in &by_left[k + 1..] {
            let (q1, q2) = (nodes[edges[j].a].st, nodes[edges[j].b].st);
            if q1[0] > p2[0] {
                break;
            }
            if q1[1].min(q2[1]) > phi || q1[1].max(q2[1]) < plo {
                continue;
            }
            let (ei, ej) = (edges[i], edges[j]);
            if ei.a == ej.a || ei.a == ej.b || ei.b == ej.a || ei.b == ej.b {
                continue;
            }
            let qlen = ((q2[0] - q1[0]).powi(2) + (q2[1] - q1[1]).powi(2)).sqrt();
            let (d1, d2) = (orient(p1, p2, q1), orient(p1, p2, q2));
            let (d3, d4) = (orient(q1, q2, p1), orient(q1, q2, p2));
            // Touching within the snapping distance is a vertex on an edge, split above.
            if d1.abs() <= snap * plen || d2.abs() <= snap * plen || d3.abs() <= snap * qlen || d4.abs() <= snap * qlen
            {
                continue;
            }
            if (d1 > 0.0) == (d2 > 0.0) || (d3 > 0.0) == (d4 > 0.0) {
                continue;
            }
            let t = (d3 / (d3 - d4)).clamp(0.0, 1.0);
            let mut p = [p1[0] + (p2[0] - p1[0]) * t, p1[1] + (p2[1] - p1[1]) * t];
            // Keep the point strictly inside both edges' sweep ranges.
            for (a, b) in [(p1, p2), (q1, q2)] {
                if !less(a, p) || !less(p, b) {
                    p = [(a[0] + b[0]) * 0.5, (a[1] + b[1]) * 0.5];
                }
            }
            // The upper edge is the one above the other left of the crossing.
            let (up, lo) = if d3 > 0.0 { (i, j) } else { (j, i) };
            crossings.push(Crossing { up, lo, p });
        }
    }
    if crossings.is_empty() && splits.iter().all(|s| s.is_empty()) {
        return false;
    }

    // Crossings in sweep order; points within the snapping distance of each other share one node.
    crossings.sort_by(|x, y| cmp(x.p, y.p));
    let mut cross_node: Vec<usize> = Vec::with_capacity(crossings.len());
    let mut fresh: Vec<bool> = Vec::with_capacity(crossings.len());
    for (k, c) in crossings.iter().enumerate() {
        let near = (0..k).rev().take(8).find(|&m| l1(crossings[m].p, c.p) <= snap);
        match near {
            Some(m) => {
                cross_node.push(cross_node[m]);
                fresh.push(false);
            }
            None => {
                nodes.push(Node { st: c.p, coords: [0.0; 3], vref: VRef::Input(usize::MAX) });
                live.push(nodes.len() - 1);
                cross_node.push(nodes.len() - 1);
                fresh.push(true);
            }
        }
        splits[c.up].push(cross_node[k]);
        splits[c.lo].push(cross_node[k]);
    }
    for s in splits.iter_mut() {
        s.sort_by(|&x, &y| cmp(nodes[x].st, nodes[y].st));
        s.dedup();
    }

    // The combine requests, in sweep order: each edge as the sweep has split it so far.
    for (k, c) in crossings.iter().enumerate() {
        if !fresh[k] {
            continue;
        }
        let n = cross_node[k];
        let mut data = [None; 4];
        let mut weights = [0.0f32; 4];
        let mut xyz = [0.0f64; 3];
        for (half, &ei) in [c.up, c.lo].iter().enumerate() {
            let e = edges[ei];
            let s = &splits[ei];
            let at = s.iter().position(|&m| m == n).unwrap_or(0);
            let dst = if at == 0 { e.a } else { s[at - 1] };
            let org = e.b;
            let (t1, t2) = (l1(nodes[org].st, c.p), l1(nodes[dst].st, c.p));
            let sum = t1 + t2;
            let (w0, w1) = if sum > 0.0 { (0.5 * t2 / sum, 0.5 * t1 / sum) } else { (0.25, 0.25) };
            let (w0, w1) = (w0 as f32, w1 as f32);
            data[2 * half] = Some(nodes[org].vref);
            data[2 * half + 1] = Some(nodes[dst].vref);
            weights[2 * half] = w0;
            weights[2 * half + 1] = w1;
            let (co, cd) = (nodes[org].coords, nodes[dst].coords);
            for (x, (o, d)) in xyz.iter_mut().zip(co.iter().zip(cd)) {
                *x += w0 as f64 * o + w1 as f64 * d;
            }
        }
        combines.push(CombineRequest { coords: xyz, data, weights, needed: true });
        nodes[n].coords = xyz;
        nodes[n].vref = VRef::Combined(combines.len() - 1);
    }

    // Split and merge.
    let mut out: Vec<Seg> = Vec::with_capacity(edges.len() + 2 * crossings.len());
    for (ei, e) in edges.iter().enumerate() {
        let mut prev = e.a;
        for &m in &splits[ei] {
            if less(nodes[prev].st, nodes[m].st) && less(nodes[m].st, nodes[e.b].st) {
                out.push(Seg { a: prev, b: m, w: e.w });
                prev = m;
            }
        }
        out.push(Seg { a: prev, b: e.b, w: e.w });
    }
    *edges = merge_edges(out);
    true
}
