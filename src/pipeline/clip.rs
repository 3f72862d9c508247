//! Primitive clipping (GL 1.5 §2.12) in homogeneous clip coordinates, against the six planes of the view volume
//! −w ≤ x, y, z ≤ w, as gallium's draw module clips for llvmpipe.
//!
//! Polygons are clipped plane by plane (Sutherland–Hodgman) in the order x ≤ w, x ≥ −w, y ≤ w, y ≥ −w, z ≥ −w,
//! z ≤ w; each new vertex is interpolated from the outside vertex towards the inside one, so two triangles sharing
//! an edge get the same new vertex on it. Lines move each clipped endpoint towards the other. Points are kept only
//! when inside. A primitive with a NaN coordinate is discarded.

use glam::Vec4;

/// A vertex after transformation and lighting: clip coordinates and the attributes that are interpolated.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct ClipVertex {
    /// Clip coordinates (x, y, z, w).
    pub clip: Vec4,
    /// Front primary colour, clamped to [0, 1].
    pub color: Vec4,
    /// Front secondary colour (separate specular; alpha 0), clamped.
    pub spec: Vec4,
    /// Back primary colour (two-sided lighting; else the front one).
    pub back_color: Vec4,
    /// Back secondary colour.
    pub back_spec: Vec4,
}

impl ClipVertex {
    /// `self + t·(other − self)`, for position and attributes.
    fn lerp(&self, other: &ClipVertex, t: f32) -> ClipVertex {
        let mix = |a: Vec4, b: Vec4| a + (b - a) * t;
        ClipVertex {
            clip: mix(self.clip, other.clip),
            color: mix(self.color, other.color),
            spec: mix(self.spec, other.spec),
            back_color: mix(self.back_color, other.back_color),
            back_spec: mix(self.back_spec, other.back_spec),
        }
    }
}

/// Signed distances of `c` to the six clip planes; inside when ≥ 0.
#[inline]
fn distances(c: Vec4) -> [f32; 6] {
    [c.w - c.x, c.x + c.w, c.w - c.y, c.y + c.w, c.z + c.w, c.w - c.z]
}

/// A bit per plane that `c` is outside of.
#[inline]
pub fn outcode(c: Vec4) -> u8 {
    distances(c).iter().enumerate().fold(0, |m, (i, &d)| if d >= 0.0 { m } else { m | (1 << i) })
}

/// Whether a point primitive survives clipping: inside all six planes.
pub fn point_inside(v: &ClipVertex) -> bool {
    !v.clip.is_nan() && outcode(v.clip) == 0
}

/// Clips the polygon `input` (vertex index, whether the edge leaving that vertex is a boundary edge) against the
/// planes in `mask`, appending new vertices to `verts`. The result goes to `out`; `tmp` is scratch. Returns false
/// when nothing remains.
pub fn clip_polygon(
    verts: &mut Vec<ClipVertex>,
    input: &[(u32, bool)],
    mask: u8,
    out: &mut Vec<(u32, bool)>,
    tmp: &mut Vec<(u32, bool)>,
) -> bool {
    out.clear();
    out.extend_from_slice(input);
    for plane in 0..6 {
        if mask & (1 << plane) == 0 {
            continue;
        }
        std::mem::swap(out, tmp);
        out.clear();
        let n = tmp.len();
        for k in 0..n {
            let (i, flag) = tmp[k];
            let (j, _) = tmp[(k + 1) % n];
            let (vi, vj) = (verts[i as usize], verts[j as usize]);
            let di = distances(vi.clip)[plane];
            let dj = distances(vj.clip)[plane];
            let (in_i, in_j) = (di >= 0.0, dj >= 0.0);
            if in_i {
                out.push((i, flag));
            }
            if in_i != in_j {
                // From the outside vertex towards the inside one: out + t·(in − out), t = d_out / (d_out − d_in).
                let new = if in_i { vj.lerp(&vi, dj / (dj - di)) } else { vi.lerp(&vj, di / (di - dj)) };
                verts.push(new);
                let idx = (verts.len() - 1) as u32;
                // Leaving: the next edge runs along the clip plane. Entering: the rest of the original edge.
                out.push((idx, if in_i { false } else { flag }));
            }
        }
        if out.len() < 3 {
            return false;
        }
    }
    true
}

/// Clips the segment a-b; None when nothing remains.
pub fn clip_line(a: ClipVertex, b: ClipVertex) -> Option<(ClipVertex, ClipVertex)> {
    if a.clip.is_nan() || b.clip.is_nan() {
        return None;
    }
    let (ca, cb) = (outcode(a.clip), outcode(b.clip));
    if ca & cb != 0 {
        return None;
    }
    if ca | cb == 0 {
        return Some((a, b));
    }
    let (da, db) = (distances(a.clip), distances(b.clip));
    let (mut t0, mut t1) = (0.0f32, 0.0f32);
    for p in 0..6 {
        if da[p] < 0.0 {
            t0 = t0.max(da[p] / (da[p] - db[p]));
        }
        if db[p] < 0.0 {
            t1 = t1.max(db[p] / (db[p] - da[p]));
        }
    }
    if t0 + t1 >= 1.0 {
        return None;
    }
    let na = if ca != 0 { a.lerp(&b, t0) } else { a };
    let nb = if cb != 0 { b.lerp(&a, t1) } else { b };
    Some((na, nb))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f32, y: f32, z: f32, w: f32) -> ClipVertex {
        ClipVertex { clip: Vec4::new(x, y, z, w), color: Vec4::ONE, ..Default::default() }
    }

    #[test]
    fn near_plane_cuts_triangle_into_quad() {
        let mut verts = vec![v(0.0, 0.0, -2.0, 1.0), v(0.5, 0.0, 0.0, 1.0), v(0.0, 0.5, 0.0, 1.0)];
        let (mut out, mut tmp) = (Vec::new(), Vec::new());
        let mask = verts.iter().fold(0, |m, v| m | outcode(v.clip));
        assert!(clip_polygon(&mut verts, &[(0, true), (1, true), (2, true)], mask, &mut out, &mut tmp));
        assert_eq!(out.len(), 4);
        for &(i, _) in &out {
            let c = verts[i as usize].clip;
            assert!(c.z >= -c.w - 1e-6);
        }
        // The edge along the near plane is not a boundary edge.
        assert_eq!(out.iter().filter(|e| !e.1).count(), 1);
    }

    #[test]
    fn behind_the_eye_is_dropped_and_lines_clip() {
        let mut verts = vec![v(0.0, 0.0, 0.0, -1.0), v(1.0, 0.0, 0.0, -1.0), v(0.0, 1.0, 0.0, -1.0)];
        let (mut out, mut tmp) = (Vec::new(), Vec::new());
        assert!(!clip_polygon(&mut verts, &[(0, true), (1, true), (2, true)], 0x3F, &mut out, &mut tmp));
        let (a, b) = clip_line(v(-3.0, 0.0, 0.0, 1.0), v(0.5, 0.0, 0.0, 1.0)).unwrap();
        assert!((a.clip.x + 1.0).abs() < 1e-6 && b.clip.x == 0.5);
        assert!(clip_line(v(2.0, 0.0, 0.0, 1.0), v(3.0, 0.0, 0.0, 1.0)).is_none());
        assert!(clip_line(v(f32::NAN, 0.0, 0.0, 1.0), v(0.0, 0.0, 0.0, 1.0)).is_none());
    }
}
