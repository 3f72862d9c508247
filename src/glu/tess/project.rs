//! The plane of the polygon (GLU 1.3 §5.1, "gluTessNormal"): the normal given by gluTessNormal, or, when it is
//! (0, 0, 0), one computed from the vertices as SGI's libtess computes it (the largest triangle spanned by the two
//! vertices farthest apart along an axis and a third); then the vertices are projected onto the plane of the two
//! coordinate axes the normal is least aligned with, the second axis negated when the normal points down the
//! third, so that a contour counter-clockwise about the normal winds +1. With a computed normal the projection
//! is mirrored, if need be, so that the contours' signed areas sum to a non-negative value (libtess's
//! CheckOrientation): a lone clockwise contour then winds +1 as well.

/// The index of the component of largest magnitude (the first on ties, as libtess's LongAxis).
fn long_axis(v: [f64; 3]) -> usize {
    let mut i = 0;
    if v[1].abs() > v[0].abs() {
        i = 1;
    }
    if v[2].abs() > v[i].abs() {
        i = 2;
    }
    i
}

/// A normal of the polygon through `coords`: the cross product of (min − max) along the axis of greatest extent
/// with (v − max) for the vertex v maximising its length; (0, 0, 1) when all vertices coincide, the unit vector
/// along the longest axis of the line when they are collinear.
pub(super) fn compute_normal(coords: &[[f64; 3]]) -> [f64; 3] {
    const MAX: f64 = super::MAX_COORD;
    let mut min_val = [2.0 * MAX; 3];
    let mut max_val = [-2.0 * MAX; 3];
    let mut min_vert = [0usize; 3];
    let mut max_vert = [0usize; 3];
    for (k, c) in coords.iter().enumerate() {
        for i in 0..3 {
            if c[i] < min_val[i] {
                min_val[i] = c[i];
                min_vert[i] = k;
            }
            if c[i] > max_val[i] {
                max_val[i] = c[i];
                max_vert[i] = k;
            }
        }
    }
    let mut i = 0;
    if max_val[1] - min_val[1] > max_val[0] - min_val[0] {
        i = 1;
    }
    if max_val[2] - min_val[2] > max_val[i] - min_val[i] {
        i = 2;
    }
    if coords.is_empty() || min_val[i] >= max_val[i] {
        return [0.0, 0.0, 1.0];
    }
    let (v1, v2) = (coords[min_vert[i]], coords[max_vert[i]]);
    let d1 = [v1[0] - v2[0], v1[1] - v2[1], v1[2] - v2[2]];
    let mut norm = [0.0; 3];
    let mut max_len2 = 0.0;
    for c in coords {
        let d2 = [c[0] - v2[0], c[1] - v2[1], c[2] - v2[2]];
        let n = [d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]];
        let len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
        if len2 > max_len2 {
            max_len2 = len2;
            norm = n;
        }
    }
    if max_len2 <= 0.0 {
        norm = [0.0; 3];
        norm[long_axis(d1)] = 1.0;
    }
    norm
}

/// The (s, t) sweep-plane coordinates of every vertex, for the contours given as lists of indices into
/// `coords`, and the normal (given, or computed when `normal` is zero).
pub(super) fn project(coords: &[[f64; 3]], contours: &[Vec<usize>], normal: [f64; 3]) -> Vec<[f64; 2]> {
    let computed = normal == [0.0; 3];
    let norm = if computed { compute_normal(coords) } else { normal };
    let i = long_axis(norm);
    let (si, ti) = ((i + 1) % 3, (i + 2) % 3);
    let t_sign = if norm[i] > 0.0 { 1.0 } else { -1.0 };
    let mut st: Vec<[f64; 2]> = coords.iter().map(|c| [c[si], t_sign * c[ti]]).collect();
    if computed {
        let mut area = 0.0;
        for c in contours {
            for k in 0..c.len() {
                let (a, b) = (st[c[k]], st[c[(k + 1) % c.len()]]);
                area += (a[0] - b[0]) * (a[1] + b[1]);
            }
        }
        if area < 0.0 {
            for p in &mut st {
                p[1] = -p[1];
            }
        }
    }
    st
}

/// libtess's quick path for one contour (its "cache", up to 100 vertices, no edge flags): the orientation of the
/// fan from the first vertex about the normal (given, or the sum of the fan triangles' normals, each turned to
/// agree with the sum so far): Some(1) when every non-degenerate fan triangle is counter-clockwise, Some(-1)
/// when every one is clockwise, Some(0) when all are degenerate, None when they disagree or together turn a full
/// circle around the first vertex (the general path then tessellates the contour).
pub(super) fn fan_sign(coords: &[[f64; 3]], normal: [f64; 3]) -> Option<i32> {
    let cross_from = |v0: [f64; 3], p: [f64; 3], c: [f64; 3]| {
        let (xp, yp, zp) = (p[0] - v0[0], p[1] - v0[1], p[2] - v0[2]);
        let (xc, yc, zc) = (c[0] - v0[0], c[1] - v0[1], c[2] - v0[2]);
        [yp * zc - zp * yc, zp * xc - xp * zc, xp * yc - yp * xc]
    };
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let v0 = coords[0];
    let mut norm = normal;
    if norm == [0.0; 3] {
        for k in 2..coords.len() {
            let n = cross_from(v0, coords[k - 1], coords[k]);
            let s = if dot(n, norm) >= 0.0 { 1.0 } else { -1.0 };
            for j in 0..3 {
                norm[j] += s * n[j];
            }
        }
    }
    let mut sign = 0;
    let mut angle = 0.0;
    for k in 2..coords.len() {
        let n = cross_from(v0, coords[k - 1], coords[k]);
        let d = dot(n, norm);
        let (p, c) = (coords[k - 1], coords[k]);
        let along = (p[0] - v0[0]) * (c[0] - v0[0]) + (p[1] - v0[1]) * (c[1] - v0[1]) + (p[2] - v0[2]) * (c[2] - v0[2]);
        if d != 0.0 {
            angle += dot(n, n).sqrt().atan2(along);
        } else if along.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            // Through the first vertex, or turning back on a line through it: the fan's wedges could overlap.
            return None;
        }
        if d > 0.0 {
            if sign < 0 {
                return None;
            }
            sign = 1;
        } else if d < 0.0 {
            if sign > 0 {
                return None;
            }
            sign = -1;
        }
    }
    // Unlike libtess, a fan whose wedges overlap (turning a full circle around its first vertex, or restarting
    // after a degenerate triangle through it) is left to the general path, which applies the winding rule to the
    // overlap.
    if angle > std::f64::consts::TAU - 1e-9 {
        return None;
    }
    Some(sign)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_and_projection_signs() {
        let ccw = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]];
        let contour = vec![vec![0, 1, 2, 3]];
        // Given +z: s = x, t = y. Given -z: t = -y.
        assert_eq!(project(&ccw, &contour, [0.0, 0.0, 1.0])[2], [1.0, 1.0]);
        assert_eq!(project(&ccw, &contour, [0.0, 0.0, -1.0])[2], [1.0, -1.0]);
        // Computed: the contour comes out counter-clockwise whichever way it was given.
        let cw: Vec<[f64; 3]> = ccw.iter().rev().copied().collect();
        for c in [&ccw[..], &cw[..]] {
            let st = project(c, &contour, [0.0; 3]);
            let area: f64 = (0..4).map(|k| (st[k][0] - st[(k + 1) % 4][0]) * (st[k][1] + st[(k + 1) % 4][1])).sum();
            assert!(area > 0.0);
        }
        assert_eq!(compute_normal(&[[1.0, 2.0, 3.0]; 3]), [0.0, 0.0, 1.0]);
        assert_eq!(compute_normal(&[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [3.0, 0.0, 0.0]]), [1.0, 0.0, 0.0]);
        assert_eq!(fan_sign(&ccw, [0.0, 0.0, 1.0]), Some(1));
        assert_eq!(fan_sign(&ccw, [0.0, 0.0, -1.0]), Some(-1));
        assert_eq!(fan_sign(&cw, [0.0; 3]), Some(1));
        let bowtie = [[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        assert_eq!(fan_sign(&bowtie, [0.0; 3]), None);
    }
}
