//! Evaluators (GL 1.5 §5.1) on `Context`: glMap1, glMap2, glMapGrid, glEvalCoord, glEvalPoint, glEvalMesh and
//! glGetMap. The maps and the grid are raw state (`state/eval.rs`, which evaluates them as Mesa's m_eval.c does);
//! an evaluated vertex goes through `vertex`, the same path as glVertex.
//!
//! As Mesa's vbo module (`vbo_exec_eval.c`, `vbo_exec_api.c`):
//! * glEvalCoord does nothing unless a vertex map of its dimension is enabled (GL_MAP*_VERTEX_4 over _VERTEX_3);
//!   the enabled colour, normal and texture-coordinate maps (the highest texture map) give that vertex its
//!   attributes, and the current values are left as they were (Mesa saves and restores its current vertex around
//!   the evaluation). Index maps are kept but not evaluated (RGBA mode).
//! * GL_AUTO_NORMAL (two-dimensional maps only): the vertex and the partial derivatives come from the de Casteljau
//!   scheme, the normal is the normalized cross product du × dv (for a VERTEX_4 map the derivatives of the
//!   projected surface, du·w − dw·p); it takes precedence over GL_MAP2_NORMAL.
//! * glEvalPoint computes u = i·((u2 − u1)/n) + u1 in f32; glEvalMesh steps u = u1 + i1·du and then adds du once
//!   per vertex (du from glMapGrid), draws GL_POINT as one glBegin(GL_POINTS), GL_LINE as a line strip per row
//!   (v fixed) and then per column, GL_FILL as one triangle strip per row of cells, each step evaluating (u, v)
//!   and (u, v + dv). The grid's du is 0 until the first glMapGrid (Mesa never initialises it).
//!
//! softgl's limit: a glEvalMesh whose work (vertices times the control points of the maps they evaluate) exceeds
//! `MAX_MESH_WORK` records GL_OUT_OF_MEMORY and draws nothing, so that a call's cost stays bounded.

use super::Context;
use crate::error::GlError;
use crate::framebuffer::ColorStorage;
use crate::plan::Dirty;
use crate::state::eval::{Coord, Map1, Map2, MapKind, MapValues, cross3, normalize3};
use crate::state::{PolygonMode, Primitive};
use glam::{Vec3, Vec4};

/// The most work one glEvalMesh may do: vertices × (`PER_VERTEX` + control points of the maps evaluated per
/// vertex).
pub const MAX_MESH_WORK: u64 = 1 << 24;

/// The work of a vertex besides its evaluation (transformation, assembly, set-up), in control points.
const PER_VERTEX: u64 = 32;

/// The texture-coordinate maps from the highest (GL 1.5 §5.1: the one of most components wins).
const TEX_MAPS: [MapKind; 4] = [MapKind::TexCoord4, MapKind::TexCoord3, MapKind::TexCoord2, MapKind::TexCoord1];

impl<C: ColorStorage> Context<C> {
    /// glMap1: defines the one-dimensional map of `kind` (made by `Map1::new`, which checks the arguments).
    ///
    /// ```
    /// use softgl::state::eval::{Map1, MapKind};
    /// use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// let m = Map1::new(MapKind::Vertex3, 0.0, 1.0, 3, 2, &[-1.0, 0.0, 0.0, 1.0, 0.0, 0.0]).unwrap();
    /// ctx.map1(MapKind::Vertex3, m).unwrap();
    /// assert_eq!(ctx.state().eval_maps.map1[MapKind::Vertex3 as usize].order, 2);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn map1(&mut self, kind: MapKind, map: Map1) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            c.state.eval_maps.map1[kind as usize] = map;
            Ok(())
        })
    }

    /// glMap2: defines the two-dimensional map of `kind` (made by `Map2::new`).
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn map2(&mut self, kind: MapKind, map: Map2) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            c.state.eval_maps.map2[kind as usize] = map;
            Ok(())
        })
    }

    /// glMapGrid1: `un` segments from u1 to u2 (du = (u2 − u1)/un in f32).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError, enums::GL_MAP1_GRID_DOMAIN};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.map_grid1(4, 1.0, 0.0).unwrap(); // a reversed domain is allowed
    /// assert_eq!(ctx.get(GL_MAP1_GRID_DOMAIN).unwrap().floats().collect::<Vec<_>>(), vec![1.0, 0.0]);
    /// assert_eq!(ctx.map_grid1(0, 0.0, 1.0), Err(GlError::InvalidValue));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE for un < 1; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn map_grid1(&mut self, un: i32, u1: f32, u2: f32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            if un < 1 {
                return Err(GlError::InvalidValue);
            }
            c.state.eval.grid1 = crate::state::eval::Grid1 { un, u1, u2, du: (u2 - u1) / un as f32 };
            Ok(())
        })
    }

    /// glMapGrid2: `un` × `vn` segments over [u1, u2] × [v1, v2].
    ///
    /// # Errors
    /// GL_INVALID_VALUE for un < 1, then for vn < 1; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn map_grid2(&mut self, un: i32, u1: f32, u2: f32, vn: i32, v1: f32, v2: f32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            if un < 1 || vn < 1 {
                return Err(GlError::InvalidValue);
            }
            let (du, dv) = ((u2 - u1) / un as f32, (v2 - v1) / vn as f32);
            c.state.eval.grid2 = crate::state::eval::Grid2 { un, vn, u1, u2, v1, v2, du, dv };
            Ok(())
        })
    }

    /// glEvalCoord1 or glEvalCoord2, by the coordinates given.
    pub fn eval_coord(&mut self, c: Coord) {
        match c {
            Coord::U(u) => self.eval_coord1(u),
            Coord::Uv(u, v) => self.eval_coord2(u, v),
        }
    }

    /// glEvalCoord1: a vertex from the enabled one-dimensional maps at `u` (nothing without an enabled vertex
    /// map, or outside glBegin/glEnd, as glVertex).
    ///
    /// ```
    /// use softgl::state::eval::{Map1, MapKind};
    /// use softgl::{Capability, Context, ContextConfig, Primitive};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// let m = Map1::new(MapKind::Vertex3, 0.0, 1.0, 3, 2, &[-1.0, 0.125, 0.0, 1.0, 0.125, 0.0]).unwrap();
    /// ctx.map1(MapKind::Vertex3, m).unwrap();
    /// ctx.set_enabled(Capability::Map1(MapKind::Vertex3 as u8), true).unwrap();
    /// ctx.begin(Primitive::Points).unwrap();
    /// ctx.eval_coord1(0.5625); // x = 0.125: the centre of pixel (4, 4)
    /// ctx.end().unwrap();
    /// assert_eq!(ctx.framebuffer().color[4 * 8 + 4], [255; 4]);
    /// ```
    pub fn eval_coord1(&mut self, u: f32) {
        if self.begin.is_none() {
            return;
        }
        let (e, maps) = (&self.state.eval, &self.state.eval_maps);
        let Some(vk) = vertex_kind(&e.map1) else { return };
        let at = |k: MapKind| maps.map1[k as usize].evaluate(u);
        let color = e.map1[MapKind::Color4 as usize].then(|| at(MapKind::Color4));
        let normal = e.map1[MapKind::Normal as usize].then(|| at(MapKind::Normal));
        let tex = TEX_MAPS.into_iter().find(|&k| e.map1[k as usize]).map(at);
        let p = at(vk);
        self.evaluated_vertex(p, color, normal, tex);
    }

    /// glEvalCoord2: a vertex from the enabled two-dimensional maps at (u, v), with GL_AUTO_NORMAL's normal
    /// (nothing without an enabled vertex map, or outside glBegin/glEnd).
    pub fn eval_coord2(&mut self, u: f32, v: f32) {
        if self.begin.is_none() {
            return;
        }
        let (e, maps) = (&self.state.eval, &self.state.eval_maps);
        let Some(vk) = vertex_kind(&e.map2) else { return };
        let at = |k: MapKind| maps.map2[k as usize].evaluate(u, v);
        let color = e.map2[MapKind::Color4 as usize].then(|| at(MapKind::Color4));
        let mut normal = e.map2[MapKind::Normal as usize].then(|| at(MapKind::Normal));
        let tex = TEX_MAPS.into_iter().find(|&k| e.map2[k as usize]).map(at);
        let vmap = &maps.map2[vk as usize];
        let p = if e.auto_normal {
            let [p, mut du, mut dv] = vmap.evaluate_with_derivatives(u, v);
            if vk == MapKind::Vertex4 {
                // The derivatives of the projected surface p/w, times w²: du·w − dw·p.
                for d in [&mut du, &mut dv] {
                    for c in 0..3 {
                        d[c] = d[c] * p[3] - d[3] * p[c];
                    }
                }
            }
            let n = normalize3(cross3(du, dv));
            normal = Some([n[0], n[1], n[2], 1.0]);
            p
        } else {
            vmap.evaluate(u, v)
        };
        self.evaluated_vertex(p, color, normal, tex);
    }

    /// A vertex at `p` with the evaluated attributes given (the current ones otherwise), through `vertex`; the
    /// current attributes are restored afterwards.
    fn evaluated_vertex(
        &mut self,
        p: [f32; 4],
        color: Option<[f32; 4]>,
        normal: Option<[f32; 4]>,
        tex: Option<[f32; 4]>,
    ) {
        let cur = &mut self.state.current;
        let saved = (cur.color, cur.normal, cur.tex_coords[0]);
        if let Some(c) = color {
            cur.color = Vec4::from_array(c);
        }
        if let Some(n) = normal {
            cur.normal = Vec3::new(n[0], n[1], n[2]);
        }
        if let Some(t) = tex {
            cur.tex_coords[0] = Vec4::from_array(t);
        }
        self.vertex(Vec4::from_array(p).as_dvec4());
        let cur = &mut self.state.current;
        (cur.color, cur.normal, cur.tex_coords[0]) = saved;
    }

    /// glEvalPoint1: glEvalCoord1 at u = i·((u2 − u1)/un) + u1 of the grid.
    pub fn eval_point1(&mut self, i: i32) {
        let g = self.state.eval.grid1;
        let du = (g.u2 - g.u1) / g.un as f32;
        self.eval_coord1(i as f32 * du + g.u1);
    }

    /// glEvalPoint2: glEvalCoord2 at the grid point (i, j).
    pub fn eval_point2(&mut self, i: i32, j: i32) {
        let g = self.state.eval.grid2;
        let du = (g.u2 - g.u1) / g.un as f32;
        let dv = (g.v2 - g.v1) / g.vn as f32;
        self.eval_coord2(i as f32 * du + g.u1, j as f32 * dv + g.v1);
    }

    /// glEvalMesh1: the grid points i1 … i2 as points (`PolygonMode::Point`) or a line strip (`Line`); nothing
    /// without an enabled vertex map.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for `PolygonMode::Fill`; GL_INVALID_OPERATION between glBegin and glEnd; GL_OUT_OF_MEMORY
    /// past `MAX_MESH_WORK`.
    pub fn eval_mesh1(&mut self, mode: PolygonMode, i1: i32, i2: i32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let prim = match mode {
                PolygonMode::Point => Primitive::Points,
                PolygonMode::Line => Primitive::LineStrip,
                PolygonMode::Fill => return Err(GlError::InvalidEnum),
            };
            let Some(vk) = vertex_kind(&c.state.eval.map1) else { return Ok(()) };
            let n = (i2 as i64 - i1 as i64 + 1).max(0) as u64;
            if n.saturating_mul(c.work1(vk)) > MAX_MESH_WORK {
                return Err(GlError::OutOfMemory);
            }
            let g = c.state.eval.grid1;
            let mut u = g.u1 + i1 as f32 * g.du;
            c.begin(prim)?;
            for _ in 0..n {
                c.eval_coord1(u);
                u += g.du;
            }
            c.end()
        })
    }

    /// glEvalMesh2: the grid points (i1 … i2) × (j1 … j2) as points, lines (rows, then columns) or filled (a
    /// triangle strip per row of cells); nothing without an enabled vertex map.
    ///
    /// ```
    /// use softgl::state::eval::{Map2, MapKind};
    /// use softgl::{Capability, Context, ContextConfig, PolygonMode};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// // A flat patch over the whole window.
    /// let p = [-1.0, -1.0, 0.0, -1.0, 1.0, 0.0, 1.0, -1.0, 0.0, 1.0, 1.0, 0.0];
    /// let m = Map2::new(MapKind::Vertex3, [0.0, 1.0, 0.0, 1.0], [6, 3], [2, 2], &p).unwrap();
    /// ctx.map2(MapKind::Vertex3, m).unwrap();
    /// ctx.set_enabled(Capability::Map2(MapKind::Vertex3 as u8), true).unwrap();
    /// ctx.map_grid2(4, 0.0, 1.0, 4, 0.0, 1.0).unwrap();
    /// ctx.eval_mesh2(PolygonMode::Fill, 0, 4, 0, 4).unwrap();
    /// assert!(ctx.framebuffer().color.iter().all(|&p| p == [255; 4]));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd; GL_OUT_OF_MEMORY past `MAX_MESH_WORK`.
    pub fn eval_mesh2(&mut self, mode: PolygonMode, i1: i32, i2: i32, j1: i32, j2: i32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let Some(vk) = vertex_kind(&c.state.eval.map2) else { return Ok(()) };
            let ni = (i2 as i64 - i1 as i64 + 1).max(0) as u64;
            let nj = (j2 as i64 - j1 as i64 + 1).max(0) as u64;
            let verts = match mode {
                PolygonMode::Point => ni.saturating_mul(nj),
                PolygonMode::Line => ni.saturating_mul(nj).saturating_mul(2),
                PolygonMode::Fill => ni.saturating_mul(nj.saturating_sub(1)).saturating_mul(2),
            };
            if verts.saturating_mul(c.work2(vk)) > MAX_MESH_WORK {
                return Err(GlError::OutOfMemory);
            }
            let g = c.state.eval.grid2;
            let (u1, v1) = (g.u1 + i1 as f32 * g.du, g.v1 + j1 as f32 * g.dv);
            match mode {
                PolygonMode::Point => {
                    c.begin(Primitive::Points)?;
                    let mut v = v1;
                    for _ in 0..nj {
                        let mut u = u1;
                        for _ in 0..ni {
                            c.eval_coord2(u, v);
                            u += g.du;
                        }
                        v += g.dv;
                    }
                    c.end()?;
                }
                PolygonMode::Line => {
                    let mut v = v1;
                    for _ in 0..nj {
                        c.begin(Primitive::LineStrip)?;
                        let mut u = u1;
                        for _ in 0..ni {
                            c.eval_coord2(u, v);
                            u += g.du;
                        }
                        c.end()?;
                        v += g.dv;
                    }
                    let mut u = u1;
                    for _ in 0..ni {
                        c.begin(Primitive::LineStrip)?;
                        let mut v = v1;
                        for _ in 0..nj {
                            c.eval_coord2(u, v);
                            v += g.dv;
                        }
                        c.end()?;
                        u += g.du;
                    }
                }
                PolygonMode::Fill => {
                    let mut v = v1;
                    for _ in 0..nj.saturating_sub(1) {
                        c.begin(Primitive::TriangleStrip)?;
                        let mut u = u1;
                        for _ in 0..ni {
                            c.eval_coord2(u, v);
                            c.eval_coord2(u, v + g.dv);
                            u += g.du;
                        }
                        c.end()?;
                        v += g.dv;
                    }
                }
            }
            Ok(())
        })
    }

    /// The work per vertex of a one-dimensional mesh with vertex map `vk`: `PER_VERTEX` and the control points it
    /// evaluates.
    fn work1(&self, vk: MapKind) -> u64 {
        let (e, m) = (&self.state.eval, &self.state.eval_maps);
        let points = |k: MapKind| if e.map1[k as usize] { m.map1[k as usize].points.len() as u64 } else { 0 };
        PER_VERTEX
            + points(vk)
            + points(MapKind::Color4)
            + points(MapKind::Normal)
            + TEX_MAPS.iter().map(|&k| points(k)).sum::<u64>()
    }

    /// As `work1` for a two-dimensional mesh (GL_AUTO_NORMAL's de Casteljau costs about min(orders) times more).
    fn work2(&self, vk: MapKind) -> u64 {
        let (e, m) = (&self.state.eval, &self.state.eval_maps);
        let points = |k: MapKind| if e.map2[k as usize] { m.map2[k as usize].points.len() as u64 } else { 0 };
        let vm = &m.map2[vk as usize];
        let auto = if e.auto_normal { points(vk) * vm.uorder.min(vm.vorder) as u64 } else { 0 };
        PER_VERTEX
            + points(vk)
            + auto
            + points(MapKind::Color4)
            + points(MapKind::Normal)
            + TEX_MAPS.iter().map(|&k| points(k)).sum::<u64>()
    }

    /// glGetMap: GL_COEFF, GL_ORDER or GL_DOMAIN of the map `target`.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError, enums::*};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.get_map(GL_MAP1_VERTEX_4, GL_COEFF).unwrap().values, vec![0.0, 0.0, 0.0, 1.0]);
    /// assert_eq!(ctx.get_map(GL_MAP2_INDEX, GL_ORDER).unwrap().values, vec![1.0, 1.0]);
    /// assert_eq!(ctx.get_map(GL_MAP2_INDEX, GL_MAP2_INDEX), Err(GlError::InvalidEnum));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a target that names no map, then for another query; GL_INVALID_OPERATION between
    /// glBegin and glEnd.
    pub fn get_map(&mut self, target: u32, query: u32) -> Result<MapValues, GlError> {
        self.query(|c| c.state.eval_maps.get(target, query))
    }
}

/// The vertex map that glEvalCoord uses among the enabled ones of a dimension: VERTEX_4 over VERTEX_3.
fn vertex_kind(enabled: &[bool; crate::state::eval::MAP_KINDS]) -> Option<MapKind> {
    [MapKind::Vertex4, MapKind::Vertex3].into_iter().find(|&k| enabled[k as usize])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ContextConfig;
    use crate::state::Capability;

    #[test]
    fn evaluated_attributes_do_not_change_the_current_ones() {
        let mut c = Context::with_size(ContextConfig::default(), 16, 16);
        let v = Map1::new(MapKind::Vertex3, 0.0, 1.0, 3, 2, &[-1.0, 0.03125, 0.0, 1.0, 0.03125, 0.0]).unwrap();
        let col = Map1::new(MapKind::Color4, 0.0, 1.0, 4, 2, &[1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0]).unwrap();
        c.map1(MapKind::Vertex3, v).unwrap();
        c.map1(MapKind::Color4, col).unwrap();
        c.set_enabled(Capability::Map1(MapKind::Vertex3 as u8), true).unwrap();
        c.set_enabled(Capability::Map1(MapKind::Color4 as u8), true).unwrap();
        c.color(Vec4::new(0.0, 1.0, 0.0, 1.0));
        c.normal(Vec3::new(0.0, 1.0, 0.0));
        c.map_grid1(1, 0.0, 1.0).unwrap();
        c.eval_mesh1(PolygonMode::Line, 0, 1).unwrap();
        assert_eq!((c.state.current.color, c.state.current.normal), (Vec4::new(0.0, 1.0, 0.0, 1.0), Vec3::Y));
        let fb = c.framebuffer();
        let row = &fb.color[8 * 16..9 * 16];
        assert!(row[0][0] > 200 && row[0][2] < 50 && row[15][2] > 200 && row[15][0] < 50, "{row:?}");
        assert!(row.iter().all(|p| p[1] == 0)); // no green: the current colour is not used
    }

    #[test]
    fn mesh_without_vertex_map_draws_nothing_and_errors_are_mesa_s() {
        let mut c = Context::with_size(ContextConfig::default(), 8, 8);
        c.eval_mesh2(PolygonMode::Fill, 0, 8, 0, 8).unwrap();
        assert!(c.framebuffer().color.iter().all(|&p| p == [0; 4]));
        assert_eq!(c.eval_mesh1(PolygonMode::Fill, 0, 1), Err(GlError::InvalidEnum));
        c.set_enabled(Capability::Map2(MapKind::Vertex3 as u8), true).unwrap();
        assert_eq!(c.eval_mesh2(PolygonMode::Point, i32::MIN, i32::MAX, 0, 0), Err(GlError::OutOfMemory));
        assert_eq!(c.map_grid2(1, 0.0, 1.0, 0, 0.0, 1.0), Err(GlError::InvalidValue));
    }
}
