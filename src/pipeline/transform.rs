//! Coordinate transformation (GL 1.5 §2.11): object → clip coordinates, and the colour each vertex carries on.
//!
//! Without lighting, clip = (P · MV) · object with the product taken once per batch in f32, as Mesa's
//! fixed-function vertex program does; under `Precision::Double`, P · MV of the f64 stacks applied in f64 to the
//! positions as given. The colour is the current colour clamped to [0, 1] (§2.14.6, colour clamping), with NaN
//! becoming 0 as Mesa's clamp does.

use super::clip::ClipVertex;
use super::saturate;
use super::vertex::{Vertex, VertexExtra};
use super::viewport::WindowVertex;
use crate::config::Precision;
use crate::plan::slots::{BACK_COLOR, COLOR, FOG, POINT_SIZE, SPEC};
use crate::plan::texturing::TexturePlan;
use crate::plan::{FogSource, Plan};
use glam::{DVec4, Mat4, Vec3, Vec4};

/// Clamps each component to [0, 1]; NaN becomes 0 (`max` drops NaN).
#[inline]
pub fn clamp_color(c: Vec4) -> Vec4 {
    Vec4::new(saturate(c.x), saturate(c.y), saturate(c.z), saturate(c.w))
}

/// `m · v` with each row summed left to right (x, y, z, w), as a DP4 in Mesa's vertex program.
#[inline]
pub fn transform_point(m: &Mat4, v: Vec4) -> Vec4 {
    let (c0, c1, c2, c3) = (m.x_axis, m.y_axis, m.z_axis, m.w_axis);
    Vec4::new(
        c0.x * v.x + c1.x * v.y + c2.x * v.z + c3.x * v.w,
        c0.y * v.x + c1.y * v.y + c2.y * v.z + c3.y * v.w,
        c0.z * v.x + c1.z * v.y + c2.z * v.z + c3.z * v.w,
        c0.w * v.x + c1.w * v.y + c2.w * v.z + c3.w * v.w,
    )
}

/// Transforms `verts` (starting at index `start` of the batch) into `out` (as long as `verts`): clip position, its
/// outcode and window position (computed here once per vertex rather than once per primitive using it), and
/// the clamped current colour as front and back colour (slots `COLOR` and `BACK_COLOR`, the others zero; lighting,
/// when enabled, overwrites the colours), and the derived point size under distance attenuation (its eye z in f64
/// under `Precision::Double`). With `Plan::precise`, also the clip position in f64, from `verts64` (the batch's
/// positions as given) under `Precision::Double`. Under GL_COLOR_SUM without lighting, the clamped secondary
/// colour from `extras` in slot `SPEC`; under GL_FOG, the fog coordinate in slot `FOG` (`fog_coordinate`).
#[inline(always)]
pub fn run_range<const N: usize>(
    plan: &Plan,
    verts: &[Vertex],
    verts64: &[DVec4],
    extras: &[VertexExtra],
    start: usize,
    out: &mut [ClipVertex<N>],
) {
    // Tested once per range rather than per vertex.
    let reads_extras = plan.color_sum || plan.fog.is_some() || plan.texture.is_some();
    for (k, (v, o)) in verts.iter().zip(out.iter_mut()).enumerate() {
        let color = clamp_color(v.color);
        // The position as given under `Precision::Double`.
        let mut object64 = None;
        let (clip, clip64) = match &plan.precise {
            None => (transform_point(&plan.mvp, v.object), DVec4::ZERO),
            Some(p) if p.precision == Precision::Double => {
                let o = verts64.get(start + k).copied().unwrap_or(v.object.as_dvec4());
                object64 = Some(o);
                let c = p.mvp * o;
                (c.as_vec4(), c)
            }
            Some(p) => (transform_point(&plan.mvp, v.object), p.mvp * v.object.as_dvec4()),
        };
        let mut attrs = [Vec4::ZERO; N];
        attrs[COLOR] = color;
        attrs[BACK_COLOR] = color;
        if let Some(a) = &plan.point_attenuation {
            let size = object64.map_or_else(|| a.size(v.object), |o| a.size64(o));
            attrs[POINT_SIZE] = Vec4::new(size, 0.0, 0.0, 0.0);
        }
        if reads_extras {
            let x = extras.get(start + k).copied().unwrap_or_default();
            if let Some(t) = &plan.texture {
                texture_coordinates(plan, t, v, &x, &mut attrs);
            }
            if plan.color_sum {
                attrs[SPEC] = clamp_color(x.secondary.truncate().extend(0.0));
            }
            if let Some(src) = &plan.fog {
                let object64 = object64.or_else(|| verts64.get(start + k).copied());
                attrs[FOG] = Vec4::new(fog_coordinate(src, v.object, object64, x.fog), 0.0, 0.0, 0.0);
            }
        }
        let (window, oow, z64) = super::viewport::place(plan, clip, clip64);
        let code = super::clip::outcode_all(clip, &plan.user_clip);
        *o = ClipVertex { clip, clip64, win: WindowVertex { window, oow, attrs, z64 }, code };
    }
}

/// The texturing units' coordinates of vertex `v` into their slots (GL 1.5 §2.11.4, §2.11.2): generated where
/// glTexGen says, else the vertex's, then times the unit's texture matrix.
#[inline(always)]
fn texture_coordinates<const N: usize>(
    plan: &Plan,
    t: &TexturePlan,
    v: &Vertex,
    x: &VertexExtra,
    attrs: &mut [Vec4; N],
) {
    // The eye position and normal, for the generation modes that read them.
    let (eye, normal) = match &plan.eye {
        Some(e) => (
            transform_point(&e.modelview, v.object),
            super::texgen::eye_normal(&e.inverse, v.normal, e.normalize, e.rescale),
        ),
        None => (Vec4::ZERO, Vec3::ZERO),
    };
    for (k, u) in t.units.iter().enumerate() {
        let mut c = x.tex[u.unit];
        if let Some(g) = &u.texgen {
            c = super::texgen::generate(g, v.object, eye, normal, c);
        }
        if let Some(m) = &u.matrix {
            c = transform_point(m, c);
        }
        attrs[t.base + k] = c;
    }
}

/// The fog coordinate Mesa's fixed-function vertex program outputs: |eye z| for GL_FRAGMENT_DEPTH (`EyeZ`, as for
/// attenuated points), or |`coord`|, the vertex's fog coordinate, for GL_FOG_COORD.
#[inline(always)]
pub fn fog_coordinate(src: &FogSource, object: Vec4, object64: Option<DVec4>, coord: f32) -> f32 {
    match src {
        // Mesa takes the absolute value per vertex for this source too (c_tests/fog_coord.c: a strip whose
        // coordinates change sign has no clear band where they cross 0).
        FogSource::Coord => coord.abs(),
        FogSource::Depth(e) => object64.map_or_else(|| e.at(object), |o| e.at64(o)).abs(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transform_matches_glam_and_clamp_drops_nan() {
        let m = Mat4::from_cols_array(&[
            1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0, 16.0,
        ]);
        let v = Vec4::new(1.0, -2.0, 0.5, 1.0);
        assert_eq!(transform_point(&m, v), m * v);
        let c = clamp_color(Vec4::new(f32::NAN, 2.0, -1.0, 0.25));
        assert_eq!(c, Vec4::new(0.0, 1.0, 0.0, 0.25));
    }
}
