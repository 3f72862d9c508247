//! Where primitives go after the viewport stage: the clipped, window-space points, lines and triangles, after
//! culling and the polygon mode (GL 1.5 §3.5.4), with their window vertices. Rasterization (`Rasterizer`, setup
//! into the bins' list) is one sink; feedback and selection (§5.2, §5.3, `feedback::Feedback` and
//! `feedback::Select`) are others, taking the same primitives instead of the rasterizer, through the stages of
//! the draw module Mesa's state tracker gives them (`PrimitiveSink::DRAW_MODULE`). The stages are generic over
//! the sink, so each is compiled for it (no dynamic dispatch on the rasterizer's path).

use super::lighting::Products;
use super::setup::{self, FlatColors, Params, Setups, Snapped};
use super::smooth;
use super::viewport::WindowVertex;
use crate::plan::Plan;
use crate::plan::slots::POINT_SIZE;

/// A filled triangle as it reaches the sink: window vertices with the slots of the face drawn in front
/// (`WindowVertex::back` applied for a back face of two-sided lighting).
pub struct Triangle<'a, const N: usize> {
    /// The vertices, in the order of the primitive.
    pub v: [&'a WindowVertex<N>; 3],
    /// Their snapped fixed-point positions (non-zero area), as culling computed them.
    pub snapped: &'a Snapped,
    /// The provoking vertex's colours under flat shading (`Plan::flat`) for the face drawn.
    pub flat: Option<FlatColors>,
    /// Whether it is a back face drawn with the back colours (two-sided lighting).
    pub back: bool,
    /// The material products of the face drawn, under per-pixel lighting (`Plan::phong`).
    pub phong: Option<&'a Products>,
}

/// The receiver of window-space primitives (see the module's documentation), whose vertices have room for `N`
/// slots (`plan::slots::Width`, chosen per batch).
pub trait PrimitiveSink {
    /// Whether the primitives come as Mesa's state tracker's private draw module hands them to its feedback and
    /// selection stages (`pipeline::feedback`): no line stipple, every quad split by the draw pipeline,
    /// triangles culled by their float determinant only when a cull stage is there, flat colours only with an
    /// unfilled polygon mode, and filled triangles as `polygon` (unsnapped). False: as llvmpipe rasterizes them.
    const DRAW_MODULE: bool = false;
    /// A point: a point primitive inside the view volume, or a vertex of a polygon drawn in GL_POINT mode (with
    /// its flat colours already in its slots).
    fn point<const N: usize>(&mut self, plan: &Plan, v: &WindowVertex<N>);
    /// A segment from `a` to `b`: a clipped line primitive (front colours, §2.14.1) or a boundary edge of a
    /// polygon drawn in GL_LINE mode; `flat` the provoking vertex's colours under flat shading.
    fn line<const N: usize>(&mut self, plan: &Plan, a: &WindowVertex<N>, b: &WindowVertex<N>, flat: Option<FlatColors>);
    /// A filled triangle (of a polygon drawn in GL_FILL mode, after clipping and culling).
    fn triangle<const N: usize>(&mut self, plan: &Plan, t: &Triangle<N>);
    /// A filled triangle as the draw module hands it on (`DRAW_MODULE` sinks only): its window vertices (the
    /// back colours in front for a back face of two-sided lighting) and, when the flat-shading stage runs, the
    /// provoking vertex's colours.
    fn polygon<const N: usize>(&mut self, _plan: &Plan, _v: [&WindowVertex<N>; 3], _flat: Option<FlatColors>) {}
    /// The draw module's reset_stipple_counter, which its unfilled stage calls before the edges of a polygon that
    /// starts a new stipple (`DRAW_MODULE` sinks only).
    fn reset_stipple(&mut self) {}
}

/// The rasterizer's sink: each primitive is set up (`setup`) onto the end of a list for the bins.
pub struct Rasterizer<'a> {
    out: &'a mut Setups,
    /// The plan's setup parameters, taken once.
    params: Params,
}

impl<'a> Rasterizer<'a> {
    /// The sink that sets up the primitives of batches drawn under `plan` onto `out`.
    pub fn new(plan: &Plan, out: &'a mut Setups) -> Rasterizer<'a> {
        Rasterizer { out, params: Params::of(plan) }
    }
}

impl PrimitiveSink for Rasterizer<'_> {
    #[inline]
    fn point<const N: usize>(&mut self, plan: &Plan, v: &WindowVertex<N>) {
        // The derived size of distance attenuation, per vertex, or glPointSize clamped.
        let per_vertex = plan.point_attenuation.is_some();
        let size = if per_vertex { v.attrs[POINT_SIZE].x } else { plan.point_size };
        if plan.point_smooth {
            return smooth::point(plan, v, smooth::point_radius(size, per_vertex), self.out);
        }
        let perspective = plan.perspective && !plan.flat;
        let Params { bounds, separate, vary, precise, .. } = self.params;
        if let Some((s, vary)) = setup::point(v, size, bounds, separate, vary, precise, perspective) {
            self.out.push(s, vary);
        }
    }

    #[inline]
    fn line<const N: usize>(
        &mut self,
        plan: &Plan,
        a: &WindowVertex<N>,
        b: &WindowVertex<N>,
        flat: Option<FlatColors>,
    ) {
        if plan.line_smooth {
            return smooth::line(plan, a, b, flat, self.out);
        }
        let Params { bounds, perspective, separate, vary, precise } = self.params;
        if let Some((s, vary)) = setup::line(a, b, plan.line_width, bounds, perspective, flat, separate, vary, precise)
        {
            self.out.push(s, vary);
        }
    }

    #[inline]
    fn triangle<const N: usize>(&mut self, plan: &Plan, t: &Triangle<N>) {
        let Some(s) = setup::triangle(t.snapped, t.v, t.flat, &self.params, self.out) else {
            return;
        };
        // llvmpipe's setup offsets filled triangles itself unless the draw module did (`OffsetPlan::per_vertex`).
        if plan.frag.offset
            && let Some(o) = &plan.offset
        {
            s.z_offset = setup::fragment_offset(t.snapped, t.v, o);
        }
        if let (Some(products), Some(lp)) = (t.phong, &plan.lighting) {
            setup::attach_phong(s, t.v, lp.clone(), *products, t.back);
        }
    }
}
