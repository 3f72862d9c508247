//! The feedback and selection sinks (GL 1.5 §5.2, §5.3): in GL_FEEDBACK and GL_SELECT render modes the clipped,
//! culled, polygon-moded window-space primitives come here instead of the rasterizer, as Mesa 22.3's state tracker
//! hands them to its own stages at the end of a private gallium draw module (st_cb_feedback.c).
//!
//! That draw module has no line stipple, wide line or point, or antialiasing stages (st_context.c disables
//! them "as that would foul-up feedback/selection mode"), so its pipeline is clip → cull (when culling, or when
//! an unfilled mode, an offset or two-sided lighting needs the determinant) → two-sided colours → offset →
//! flat shading (only with an unfilled mode) → unfilled → these sinks; `PrimitiveSink::DRAW_MODULE` makes the
//! pipeline's stages take that shape (`pipeline::module_triangle`). Consequences that a program sees:
//! * triangles face by the float determinant of their window coordinates; zero-area ones are written too unless
//!   GL_CULL_FACE is on;
//! * under GL_FLAT the vertices keep their own colours unless a polygon mode is unfilled (then the flat-shading
//!   stage gives every vertex of a line or polygon its provoking vertex's colours), except that the clipper
//!   gives a clipped line's new endpoints, and a clipped polygon's first vertex, the provoking colours;
//! * GL_LINE_RESET_TOKEN comes only from polygons drawn as lines (the unfilled stage resets the stipple counter
//!   at each polygon that starts a new stipple): line primitives are all GL_LINE_TOKEN;
//! * quads and quad strips are split as the draw module splits them.
//!
//! A feedback vertex (Mesa's feedback_vertex) is the window position with y up from the bottom row (the
//! framebuffer height minus llvmpipe's y-down y), z, w = 1 / (1 / w_c) as the draw module stores 1/w, the
//! clamped front (or, for back faces with two-sided lighting, back) colour, and unit 0's texture coordinates
//! (Mesa's fixed-function vertex program writes them in feedback mode; the current ones when none are carried).
//! Selection records each vertex's window z as a hit (Mesa's select_tri/line/point).

use super::setup::FlatColors;
use super::sink::{PrimitiveSink, Triangle};
use super::viewport::WindowVertex;
use crate::enums::*;
use crate::plan::Plan;
use crate::plan::slots::COLOR;
use crate::state::select::SelectState;
use glam::Vec4;

/// The feedback sink: tokens and vertices into the feedback buffer.
pub struct Feedback<'a> {
    state: &'a mut SelectState,
    /// The framebuffer's height, for y up.
    height: f32,
    /// The slot of texture unit 0's coordinates, when the vertices carry them.
    tex_slot: Option<usize>,
    /// Unit 0's current texture coordinates, for vertices that do not carry them.
    current_tex: Vec4,
}

impl<'a> Feedback<'a> {
    /// The sink writing into `state`'s feedback buffer for primitives drawn under `plan` into a framebuffer
    /// `height` rows high; `current_tex` is unit 0's current texture coordinates.
    pub fn new(plan: &Plan, state: &'a mut SelectState, height: usize, current_tex: Vec4) -> Feedback<'a> {
        let tex_slot = plan.texture.as_ref().and_then(|t| t.units.iter().position(|u| u.unit == 0).map(|k| t.base + k));
        Feedback { state, height: height as f32, tex_slot, current_tex }
    }

    fn vertex<const N: usize>(&mut self, v: &WindowVertex<N>, flat: Option<FlatColors>) {
        let win = Vec4::new(v.window.x, self.height - v.window.y, v.window.z, 1.0 / v.oow);
        let color = flat.map_or(v.attrs[COLOR], |f| f.0);
        let tex = match self.tex_slot {
            Some(s) if s < N => v.attrs[s],
            _ => self.current_tex,
        };
        self.state.feedback_vertex(win, color, tex);
    }
}

impl PrimitiveSink for Feedback<'_> {
    const DRAW_MODULE: bool = true;

    fn point<const N: usize>(&mut self, _: &Plan, v: &WindowVertex<N>) {
        self.state.feedback_token(GL_POINT_TOKEN as f32);
        self.vertex(v, None);
    }

    fn line<const N: usize>(&mut self, _: &Plan, a: &WindowVertex<N>, b: &WindowVertex<N>, flat: Option<FlatColors>) {
        let token = if std::mem::take(&mut self.state.line_reset) { GL_LINE_RESET_TOKEN } else { GL_LINE_TOKEN };
        self.state.feedback_token(token as f32);
        self.vertex(a, flat);
        self.vertex(b, flat);
    }

    fn triangle<const N: usize>(&mut self, plan: &Plan, t: &Triangle<N>) {
        self.polygon(plan, t.v, t.flat);
    }

    fn polygon<const N: usize>(&mut self, _: &Plan, v: [&WindowVertex<N>; 3], flat: Option<FlatColors>) {
        self.state.feedback_token(GL_POLYGON_TOKEN as f32);
        self.state.feedback_token(3.0);
        for w in v {
            self.vertex(w, flat);
        }
    }

    fn reset_stipple(&mut self) {
        self.state.line_reset = true;
    }
}

/// The selection sink: each vertex's window z updates the hit.
pub struct Select<'a> {
    state: &'a mut SelectState,
}

impl<'a> Select<'a> {
    /// The sink that records hits in `state`.
    pub fn new(state: &'a mut SelectState) -> Select<'a> {
        Select { state }
    }
}

impl PrimitiveSink for Select<'_> {
    const DRAW_MODULE: bool = true;

    fn point<const N: usize>(&mut self, _: &Plan, v: &WindowVertex<N>) {
        self.state.update_hit(v.window.z);
    }

    fn line<const N: usize>(&mut self, _: &Plan, a: &WindowVertex<N>, b: &WindowVertex<N>, _: Option<FlatColors>) {
        self.state.update_hit(a.window.z);
        self.state.update_hit(b.window.z);
    }

    fn triangle<const N: usize>(&mut self, plan: &Plan, t: &Triangle<N>) {
        self.polygon(plan, t.v, None);
    }

    fn polygon<const N: usize>(&mut self, _: &Plan, v: [&WindowVertex<N>; 3], _: Option<FlatColors>) {
        for w in v {
            self.state.update_hit(w.window.z);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::Framebuffer;
    use crate::pipeline::{Batch, Scratch, Vertex, draw_into};
    use crate::state::select::FeedbackType;
    use crate::state::{PolygonMode, Primitive, State};
    use glam::{Vec3, Vec4};

    fn vertex(x: f32, y: f32, z: f32, c: Vec4) -> Vertex {
        Vertex { object: Vec4::new(x, y, z, 1.0), color: c, normal: Vec3::Z, edge: true }
    }

    /// Feeds `verts` drawn as `mode` under `state` to the feedback sink (GL_3D_COLOR) and returns the values.
    fn feedback(state: &State, mode: Primitive, verts: &[Vertex]) -> Vec<f32> {
        let plan = Plan::build(state, &Framebuffer::new(8, 8, 16), &Default::default());
        let batch = Batch {
            mode,
            verts,
            verts64: &[],
            extras: &[],
            materials: &state.lighting.materials,
            events: &[],
            elements: &[],
            indexed: false,
        };
        let mut s = SelectState::default();
        s.feedback.size = 1000;
        s.feedback.ty = FeedbackType::ThreeDColor;
        draw_into(&plan, batch, &mut Scratch::default(), &mut Feedback::new(&plan, &mut s, 8, Vec4::W));
        s.feedback.values
    }

    /// Window coordinates come out y up, with z and the colours; a triangle is a polygon token of 3 vertices.
    #[test]
    fn a_triangle_is_a_polygon_token_in_gl_window_coordinates() {
        let red = Vec4::new(1.0, 0.0, 0.0, 1.0);
        let tri = [vertex(-0.5, -0.5, 0.0, red), vertex(0.5, -0.5, 0.5, red), vertex(0.0, 0.5, -0.5, red)];
        let state = State::new(8, 8);
        let v = feedback(&state, Primitive::Triangles, &tri);
        let head = [GL_POLYGON_TOKEN as f32, 3.0];
        assert_eq!(v[..2], head);
        // (−0.5, −0.5) is window (2, 2) with y up; z 0 is depth 0.5.
        assert_eq!(v[2..9], [2.0, 2.0, 0.5, 1.0, 0.0, 0.0, 1.0]);
        assert_eq!(v[9..12], [6.0, 2.0, 0.75]);
        assert_eq!(v[16..19], [4.0, 6.0, 0.25]);
        assert_eq!(v.len(), 2 + 3 * 7);
        // Zero-area triangles are written when nothing culls.
        let flat = [vertex(0.0, 0.0, 0.0, red), vertex(0.1, 0.1, 0.0, red), vertex(0.2, 0.2, 0.0, red)];
        assert_eq!(feedback(&state, Primitive::Triangles, &flat).len(), 23);
    }

    /// Polygons drawn as lines start with a GL_LINE_RESET_TOKEN; line primitives never do.
    #[test]
    fn line_reset_tokens_come_from_unfilled_polygons() {
        let c = Vec4::ONE;
        let quad = [
            vertex(-0.5, -0.5, 0.0, c),
            vertex(0.5, -0.5, 0.0, c),
            vertex(0.5, 0.5, 0.0, c),
            vertex(-0.5, 0.5, 0.0, c),
        ];
        let mut state = State::new(8, 8);
        state.line.stipple = true;
        let lines = feedback(&state, Primitive::Lines, &quad);
        let tokens: Vec<f32> = lines.chunks(15).map(|l| l[0]).collect();
        assert_eq!(tokens, vec![GL_LINE_TOKEN as f32; 2]);
        state.polygon.polygon_mode = [PolygonMode::Line; 2];
        let edges = feedback(&state, Primitive::Quads, &quad);
        // Two triangles of two boundary edges each: a reset at each triangle that starts the quad.
        let tokens: Vec<f32> = edges.chunks(15).map(|l| l[0]).collect();
        let (reset, line) = (GL_LINE_RESET_TOKEN as f32, GL_LINE_TOKEN as f32);
        assert_eq!(tokens, vec![reset, line, line, line]);
    }

    /// Quad strips come split as the draw module splits them: (v2, v0, v3) + (v0, v1, v3) per quad.
    #[test]
    fn quad_strips_take_the_draw_module_split() {
        let c = Vec4::ONE;
        let strip = [
            vertex(-0.5, -0.5, 0.0, c),
            vertex(-0.5, 0.5, 0.0, c),
            vertex(0.5, -0.5, 0.0, c),
            vertex(0.5, 0.5, 0.0, c),
        ];
        let mut state = State::new(8, 8);
        state.polygon.polygon_mode = [PolygonMode::Fill; 2];
        let v = feedback(&state, Primitive::QuadStrip, &strip);
        // x, y of each vertex of the two polygons (7 values a vertex, after the token and the count).
        let xy: Vec<(f32, f32)> = [2usize, 9, 16, 25, 32, 39].iter().map(|&i| (v[i], v[i + 1])).collect();
        assert_eq!(xy, vec![(6.0, 2.0), (2.0, 2.0), (6.0, 6.0), (2.0, 2.0), (2.0, 6.0), (6.0, 6.0)]);
    }

    /// Under GL_FLAT filled polygons keep their vertices' colours; with an unfilled mode every vertex takes the
    /// provoking one's (the draw module's flat-shading stage).
    #[test]
    fn flat_colours_need_an_unfilled_mode() {
        let (r, g, b) = (Vec4::new(1.0, 0.0, 0.0, 1.0), Vec4::new(0.0, 1.0, 0.0, 1.0), Vec4::new(0.0, 0.0, 1.0, 1.0));
        let tri = [vertex(-0.5, -0.5, 0.0, r), vertex(0.5, -0.5, 0.0, g), vertex(0.0, 0.5, 0.0, b)];
        let mut state = State::new(8, 8);
        state.lighting.shade_model = crate::state::ShadeModel::Flat;
        let v = feedback(&state, Primitive::Triangles, &tri);
        assert_eq!((v[5..9].to_vec(), v[12..16].to_vec()), (r.to_array().to_vec(), g.to_array().to_vec()));
        state.polygon.polygon_mode = [PolygonMode::Fill, PolygonMode::Line];
        let v = feedback(&state, Primitive::Triangles, &tri);
        assert_eq!((v[5..9].to_vec(), v[12..16].to_vec()), (b.to_array().to_vec(), b.to_array().to_vec()));
    }

    /// Selection records the least and greatest window z of what survives clipping.
    #[test]
    fn selection_takes_window_depths() {
        let c = Vec4::ONE;
        let state = State::new(8, 8);
        let plan = Plan::build(&state, &Framebuffer::new(8, 8, 16), &Default::default());
        let verts = [vertex(0.0, 0.0, 0.5, c), vertex(0.0, 0.0, -0.5, c), vertex(3.0, 0.0, 0.9, c)];
        let batch = Batch {
            mode: Primitive::Points,
            verts: &verts,
            verts64: &[],
            extras: &[],
            materials: &state.lighting.materials,
            events: &[],
            elements: &[],
            indexed: false,
        };
        let mut s = SelectState::default();
        draw_into(&plan, batch, &mut Scratch::default(), &mut Select::new(&mut s));
        assert!(s.hit);
        assert_eq!((s.hit_min, s.hit_max), (0.25, 0.75));
    }
}
