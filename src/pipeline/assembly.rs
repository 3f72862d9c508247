//! Primitive assembly (GL 1.5 §2.6.1): the vertices of a glBegin/glEnd become points, lines and triangles.
//!
//! Decomposition follows llvmpipe, the reference: quads, quad strips and polygons are split into triangles that
//! share the primitive's first vertex ((v0,v1,v2) + (v0,v2,v3) for a quad), except that quads go through
//! gallium's draw pipeline, which splits them along v1-v3 ((v0,v1,v3) + (v1,v2,v3)), when the batch needs
//! clipping or a polygon mode is not GL_FILL (`Split::Pipeline`), as observed with Mesa 22.3. Each primitive names its provoking
//! vertex for flat shading (§2.14.7): the last vertex of a line or triangle, the 4th vertex of a quad, the last of
//! each quad-strip quad (2i+3 in 0-based terms), and the first vertex of a polygon, whose triangles are (v_i, v_i+1, v0). A line loop's closing segment
//! takes v0. Edge flags mark which triangle edges lie on the boundary of the original polygon, so that
//! glPolygonMode(GL_LINE) draws no internal diagonals. Leftover vertices that complete no primitive are dropped.

use crate::pipeline::Vertex;
use crate::state::Primitive;

/// An assembled primitive: vertex indices into the batch, provoking vertex, and (for triangles) boundary-edge flags
/// (bit k set: the edge from vertex k to vertex k+1 mod 3 is a polygon boundary edge).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Prim {
    /// A point.
    Point(u32),
    /// A line segment and its provoking vertex.
    Line([u32; 2], u32),
    /// A triangle, its provoking vertex, its boundary-edge flags.
    Triangle([u32; 3], u32, u8),
}

/// How quads are split into triangles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Split {
    /// llvmpipe's own path: (v0,v1,v2) + (v0,v2,v3).
    Direct,
    /// gallium's draw pipeline (clipping or unfilled polygons): (v0,v1,v3) + (v1,v2,v3).
    Pipeline,
}

/// All three edges are boundary edges.
const ALL_EDGES: u8 = 0b111;

/// Appends the primitives of `n` vertices drawn as `mode` to `out`, quads split as `split` says.
pub fn assemble(mode: Primitive, n: usize, split: Split, out: &mut Vec<Prim>) {
    let n = n as u32;
    match mode {
        Primitive::Points => out.extend((0..n).map(Prim::Point)),
        Primitive::Lines => out.extend((0..n / 2).map(|i| Prim::Line([2 * i, 2 * i + 1], 2 * i + 1))),
        Primitive::LineStrip | Primitive::LineLoop => {
            if n < 2 {
                return;
            }
            out.extend((0..n - 1).map(|i| Prim::Line([i, i + 1], i + 1)));
            if mode == Primitive::LineLoop {
                out.push(Prim::Line([n - 1, 0], 0));
            }
        }
        Primitive::Triangles => {
            out.extend((0..n / 3).map(|i| Prim::Triangle([3 * i, 3 * i + 1, 3 * i + 2], 3 * i + 2, ALL_EDGES)))
        }
        Primitive::TriangleStrip => {
            // Odd triangles swap their first two vertices to keep the strip's winding (§2.6.1).
            out.extend((0..n.saturating_sub(2)).map(|i| {
                let v = if i % 2 == 0 { [i, i + 1, i + 2] } else { [i + 1, i, i + 2] };
                Prim::Triangle(v, i + 2, ALL_EDGES)
            }))
        }
        Primitive::TriangleFan => {
            out.extend((1..n.saturating_sub(1)).map(|i| Prim::Triangle([0, i, i + 1], i + 1, ALL_EDGES)))
        }
        Primitive::Quads => {
            for q in 0..n / 4 {
                let b = 4 * q;
                if split == Split::Direct {
                    // (v0,v1,v2): edges v0v1, v1v2 are boundary; (v0,v2,v3): edges v2v3, v3v0.
                    out.push(Prim::Triangle([b, b + 1, b + 2], b + 3, 0b011));
                    out.push(Prim::Triangle([b, b + 2, b + 3], b + 3, 0b110));
                } else {
                    // (v0,v1,v3): edges v0v1, v3v0 are boundary; (v1,v2,v3): edges v1v2, v2v3.
                    out.push(Prim::Triangle([b, b + 1, b + 3], b + 3, 0b101));
                    out.push(Prim::Triangle([b + 1, b + 2, b + 3], b + 3, 0b011));
                }
            }
        }
        Primitive::QuadStrip => {
            // Quad i is (v2i, v2i+1, v2i+3, v2i+2) in boundary order.
            for q in 0..(n / 2).saturating_sub(1) {
                let (a, b, c, d) = (2 * q, 2 * q + 1, 2 * q + 3, 2 * q + 2);
                out.push(Prim::Triangle([a, b, c], c, 0b011));
                out.push(Prim::Triangle([a, c, d], c, 0b110));
            }
        }
        Primitive::Polygon => {
            if n < 3 {
                return;
            }
            // Triangles (v_i, v_i+1, v0), as llvmpipe orders them, with v0 provoking.
            for i in 1..n - 1 {
                // Edge v_i→v_i+1 is always on the boundary; v_i+1→v0 only for the last triangle, v0→v_i only for
                // the first.
                let mut e = 0b001;
                if i == n - 2 {
                    e |= 0b010;
                }
                if i == 1 {
                    e |= 0b100;
                }
                out.push(Prim::Triangle([i, i + 1, 0], 0, e));
            }
        }
    }
}

/// Makes the primitives of an indexed draw refer to the vertices `elements` names: vertex `k` of the assembled
/// sequence becomes `elements[k]` (glDrawElements, GL 1.5 §2.8), provoking vertex included.
pub fn index(prims: &mut [Prim], elements: &[u32]) {
    let e = |i: u32| elements[i as usize];
    for p in prims {
        *p = match *p {
            Prim::Point(v) => Prim::Point(e(v)),
            Prim::Line(v, pv) => Prim::Line(v.map(e), e(pv)),
            Prim::Triangle(v, pv, edges) => Prim::Triangle(v.map(e), e(pv), edges),
        };
    }
}

/// Clears the boundary-edge bit of each triangle edge that starts at a vertex whose edge flag is false (GL 1.5
/// §2.6.2). Every triangle `assemble` makes from independent triangles, quads and polygons has its boundary edge k
/// starting at its vertex k, so the flag of vertex k governs bit k.
pub fn apply_edge_flags(prims: &mut [Prim], verts: &[Vertex]) {
    for p in prims {
        if let Prim::Triangle(v, _, e) = p {
            for (k, &i) in v.iter().enumerate() {
                if !verts[i as usize].edge {
                    *e &= !(1 << k);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(mode: Primitive, n: usize) -> Vec<Prim> {
        let mut v = Vec::new();
        assemble(mode, n, Split::Direct, &mut v);
        v
    }

    #[test]
    fn provoking_vertices_follow_the_spec() {
        assert_eq!(run(Primitive::Triangles, 7).len(), 2);
        assert_eq!(run(Primitive::Triangles, 6)[1], Prim::Triangle([3, 4, 5], 5, ALL_EDGES));
        assert_eq!(run(Primitive::TriangleStrip, 4)[1], Prim::Triangle([2, 1, 3], 3, ALL_EDGES));
        assert_eq!(run(Primitive::TriangleFan, 4)[1], Prim::Triangle([0, 2, 3], 3, ALL_EDGES));
        let q = run(Primitive::Quads, 9);
        assert_eq!(q.len(), 4);
        assert_eq!(q[2], Prim::Triangle([4, 5, 6], 7, 0b011));
        let mut p = Vec::new();
        assemble(Primitive::Quads, 4, Split::Pipeline, &mut p);
        assert_eq!(p, vec![Prim::Triangle([0, 1, 3], 3, 0b101), Prim::Triangle([1, 2, 3], 3, 0b011)]);
        let qs = run(Primitive::QuadStrip, 6);
        assert_eq!(qs[2], Prim::Triangle([2, 3, 5], 5, 0b011));
        assert_eq!(qs[3], Prim::Triangle([2, 5, 4], 5, 0b110));
        let p = run(Primitive::Polygon, 5);
        assert_eq!(
            p,
            vec![
                Prim::Triangle([1, 2, 0], 0, 0b101),
                Prim::Triangle([2, 3, 0], 0, 0b001),
                Prim::Triangle([3, 4, 0], 0, 0b011),
            ]
        );
        assert_eq!(run(Primitive::LineLoop, 3)[2], Prim::Line([2, 0], 0));
        assert_eq!(run(Primitive::Lines, 5).len(), 2);
        assert!(run(Primitive::Polygon, 2).is_empty());
        assert!(run(Primitive::QuadStrip, 3).is_empty());
    }
}
