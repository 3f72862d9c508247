//! Evaluator state (GL 1.5 §5.1): the maps glMap1 and glMap2 define (in no attribute group: Mesa keeps them apart
//! from GL_EVAL_BIT, as the spec's table 6.22 does) and the eval group (the GL_MAP1_* / GL_MAP2_* enables,
//! GL_AUTO_NORMAL and the grids of glMapGrid), with the Bernstein-polynomial evaluation of a map.
//!
//! The evaluation computes Mesa's float values in Mesa's order (`src/mesa/math/m_eval.c`): Horner's scheme with
//! the binomial coefficients built incrementally (`b · (n − i) · (1/i)` in f32) for points, and, when GL_AUTO_NORMAL
//! needs the partial derivatives, the tensor-product de Casteljau scheme (bilinear steps while both directions have
//! more than two points left, then linear steps in the longer one), all in f32 without fused multiply-adds. The
//! parameter is mapped to [0, 1] as `(u − u1) · (1 / (u2 − u1))`, the reciprocal taken once at glMap.
//!
//! Deviation: an order-1 direction under GL_AUTO_NORMAL has a zero derivative here; Mesa's de Casteljau code
//! reads past the control points there (its result is undefined).

use crate::enums::*;
use crate::error::GlError;
use std::sync::Arc;

/// GL_MAX_EVAL_ORDER, as Mesa.
pub const MAX_EVAL_ORDER: i32 = 30;

/// How many kinds of map each dimension has (GL_MAP1_COLOR_4 … GL_MAP1_VERTEX_4).
pub const MAP_KINDS: usize = 9;

/// What a map evaluates, in the order of the GL enums (GL_MAP1_COLOR_4 + index, GL_MAP2_COLOR_4 + index).
///
/// ```
/// # use softgl::state::eval::{MapKind, map_target};
/// # use softgl::enums::*;
/// assert_eq!(map_target(GL_MAP2_VERTEX_4), Some((2, MapKind::Vertex4)));
/// assert_eq!(MapKind::Normal.components(), 3);
/// assert_eq!(map_target(GL_MAP1_GRID_DOMAIN), None);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MapKind {
    /// GL_MAP*_COLOR_4: RGBA.
    Color4 = 0,
    /// GL_MAP*_INDEX: a colour index (kept; not evaluated in RGBA mode, as Mesa).
    Index,
    /// GL_MAP*_NORMAL: x, y, z.
    Normal,
    /// GL_MAP*_TEXTURE_COORD_1: s.
    TexCoord1,
    /// GL_MAP*_TEXTURE_COORD_2: s, t.
    TexCoord2,
    /// GL_MAP*_TEXTURE_COORD_3: s, t, r.
    TexCoord3,
    /// GL_MAP*_TEXTURE_COORD_4: s, t, r, q.
    TexCoord4,
    /// GL_MAP*_VERTEX_3: x, y, z.
    Vertex3,
    /// GL_MAP*_VERTEX_4: x, y, z, w.
    Vertex4,
}

impl MapKind {
    /// Every kind, in enum order.
    pub const ALL: [MapKind; MAP_KINDS] = [
        MapKind::Color4,
        MapKind::Index,
        MapKind::Normal,
        MapKind::TexCoord1,
        MapKind::TexCoord2,
        MapKind::TexCoord3,
        MapKind::TexCoord4,
        MapKind::Vertex3,
        MapKind::Vertex4,
    ];

    /// The values per control point (GL 1.5 table 5.1).
    pub fn components(self) -> usize {
        match self {
            MapKind::Index | MapKind::TexCoord1 => 1,
            MapKind::TexCoord2 => 2,
            MapKind::Normal | MapKind::Vertex3 | MapKind::TexCoord3 => 3,
            MapKind::Color4 | MapKind::TexCoord4 | MapKind::Vertex4 => 4,
        }
    }

    /// The value of an order-1 map before any glMap (Mesa's initial maps).
    fn initial(self) -> [f32; 4] {
        match self {
            MapKind::Color4 => [1.0; 4],
            MapKind::Index => [1.0, 0.0, 0.0, 0.0],
            MapKind::Normal => [0.0, 0.0, 1.0, 0.0],
            _ => [0.0, 0.0, 0.0, 1.0],
        }
    }
}

/// The dimension (1 or 2) and kind of a map target; None for a GLenum that names no map.
pub fn map_target(target: u32) -> Option<(u8, MapKind)> {
    let (dim, first) = match target {
        GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4 => (1, GL_MAP1_COLOR_4),
        GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4 => (2, GL_MAP2_COLOR_4),
        _ => return None,
    };
    Some((dim, MapKind::ALL[(target - first) as usize]))
}

/// A one-dimensional map (glMap1): `order` control points of the kind's components, packed.
///
/// # Guarantees
/// `1 <= order <= GL_MAX_EVAL_ORDER` and `points.len() == order × components`.
#[derive(Clone, Debug, PartialEq)]
pub struct Map1 {
    /// GL_ORDER.
    pub order: u32,
    /// GL_DOMAIN: u1, u2 (as floats, as Mesa keeps them).
    pub u1: f32,
    /// See `u1`.
    pub u2: f32,
    /// 1 / (u2 − u1) in f32 (0 for the initial maps, whose order 1 makes it irrelevant: Mesa never sets it).
    pub du: f32,
    /// GL_COEFF: the control points, packed.
    pub points: Arc<[f32]>,
}

/// A two-dimensional map (glMap2): `uorder` × `vorder` control points, point (i, j) (i along u) at
/// `(i·vorder + j)·components` (the order GL_COEFF returns them in).
///
/// # Guarantees
/// Both orders in `1..=GL_MAX_EVAL_ORDER` and `points.len() == uorder × vorder × components`.
#[derive(Clone, Debug, PartialEq)]
pub struct Map2 {
    /// GL_ORDER: the order along u.
    pub uorder: u32,
    /// GL_ORDER: the order along v.
    pub vorder: u32,
    /// GL_DOMAIN: u1, u2, v1, v2.
    pub u1: f32,
    /// See `u1`.
    pub u2: f32,
    /// See `u1`.
    pub v1: f32,
    /// See `u1`.
    pub v2: f32,
    /// 1 / (u2 − u1) in f32 (0 for the initial maps).
    pub du: f32,
    /// 1 / (v2 − v1) in f32 (0 for the initial maps).
    pub dv: f32,
    /// GL_COEFF: the control points, packed along v within u.
    pub points: Arc<[f32]>,
}

/// Mesa's checks of glMap1 in its order: GL_INVALID_VALUE for u1 == u2, an order outside 1..=30 or no points,
/// GL_INVALID_ENUM for a target that names no map, GL_INVALID_VALUE for a stride below the target's components,
/// GL_INVALID_ENUM for a two-dimensional target. The kind on success.
///
/// ```
/// # use softgl::{GlError, enums::*, state::eval::{MapKind, check_map1}};
/// assert_eq!(check_map1(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, true), Ok(MapKind::Vertex3));
/// assert_eq!(check_map1(GL_MAP1_VERTEX_3, 1.0, 1.0, 3, 4, true), Err(GlError::InvalidValue));
/// assert_eq!(check_map1(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 4, true), Err(GlError::InvalidEnum));
/// assert_eq!(check_map1(GL_MAP1_COLOR_4, 0.0, 1.0, 3, 4, true), Err(GlError::InvalidValue)); // stride < 4
/// ```
///
/// # Errors
/// As listed.
pub fn check_map1(
    target: u32,
    u1: f32,
    u2: f32,
    stride: i32,
    order: i32,
    has_points: bool,
) -> Result<MapKind, GlError> {
    if u1 == u2 || !(1..=MAX_EVAL_ORDER).contains(&order) || !has_points {
        return Err(GlError::InvalidValue);
    }
    let (dim, kind) = map_target(target).ok_or(GlError::InvalidEnum)?;
    if stride < kind.components() as i32 {
        return Err(GlError::InvalidValue);
    }
    if dim != 1 {
        return Err(GlError::InvalidEnum);
    }
    Ok(kind)
}

/// Mesa's checks of glMap2 in its order: GL_INVALID_VALUE for u1 == u2, v1 == v2, either order outside 1..=30,
/// GL_INVALID_ENUM for a target that names no map, GL_INVALID_VALUE for either stride below the components,
/// GL_INVALID_ENUM for a one-dimensional target, and (softgl; Mesa stores no points and crashes later) GL_INVALID_VALUE
/// for no points.
///
/// ```
/// # use softgl::{GlError, enums::*, state::eval::{MapKind, check_map2}};
/// assert_eq!(check_map2(GL_MAP2_VERTEX_3, [0.0, 1.0, 0.0, 1.0], [3, 12], [4, 4], true), Ok(MapKind::Vertex3));
/// assert_eq!(check_map2(GL_MAP2_VERTEX_3, [0.0, 1.0, 0.0, 1.0], [3, 2], [4, 4], true), Err(GlError::InvalidValue));
/// assert_eq!(check_map2(GL_MAP2_VERTEX_3, [0.0, 1.0, 0.0, 1.0], [3, 12], [4, 31], true), Err(GlError::InvalidValue));
/// ```
///
/// # Errors
/// As listed.
pub fn check_map2(
    target: u32,
    [u1, u2, v1, v2]: [f32; 4],
    [ustride, vstride]: [i32; 2],
    [uorder, vorder]: [i32; 2],
    has_points: bool,
) -> Result<MapKind, GlError> {
    let orders = 1..=MAX_EVAL_ORDER;
    if u1 == u2 || v1 == v2 || !orders.contains(&uorder) || !orders.contains(&vorder) {
        return Err(GlError::InvalidValue);
    }
    let (dim, kind) = map_target(target).ok_or(GlError::InvalidEnum)?;
    let k = kind.components() as i32;
    if ustride < k || vstride < k {
        return Err(GlError::InvalidValue);
    }
    if dim != 2 {
        return Err(GlError::InvalidEnum);
    }
    if !has_points {
        return Err(GlError::InvalidValue);
    }
    Ok(kind)
}

impl Map1 {
    /// The map of glMap1 from its checked arguments (`check_map1`): control point i's component c is
    /// `point(i·stride + c)`, read once.
    pub fn from_fn(kind: MapKind, u1: f32, u2: f32, stride: usize, order: u32, point: impl Fn(usize) -> f32) -> Map1 {
        let k = kind.components();
        let points = (0..order as usize).flat_map(|i| (0..k).map(move |c| i * stride + c)).map(point).collect();
        Map1 { order, u1, u2, du: 1.0 / (u2 - u1), points }
    }

    /// glMap1 on a slice: the checks of `check_map1` (for the kind's own target), then GL_INVALID_VALUE when
    /// `points` is shorter than `(order − 1)·stride + components`.
    ///
    /// ```
    /// # use softgl::state::eval::{Map1, MapKind};
    /// let m = Map1::new(MapKind::Vertex3, 0.0, 2.0, 3, 2, &[0.0, 0.0, 0.0, 4.0, 2.0, 0.0]).unwrap();
    /// assert_eq!(m.evaluate(1.0), [2.0, 1.0, 0.0, 1.0]); // the midpoint; w = 1
    /// assert!(Map1::new(MapKind::Vertex3, 0.0, 2.0, 3, 3, &[0.0; 6]).is_err()); // too few points
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE or GL_INVALID_ENUM as `check_map1`; GL_INVALID_VALUE for too few points.
    pub fn new(kind: MapKind, u1: f32, u2: f32, stride: i32, order: i32, points: &[f32]) -> Result<Map1, GlError> {
        check_map1(GL_MAP1_COLOR_4 + kind as u32, u1, u2, stride, order, true)?;
        if points.len() < map_span(kind, [stride, 0], [order, 1]) {
            return Err(GlError::InvalidValue);
        }
        Ok(Map1::from_fn(kind, u1, u2, stride as usize, order as u32, |i| points[i]))
    }

    fn initial(kind: MapKind) -> Map1 {
        let points = kind.initial()[..kind.components()].to_vec().into();
        Map1 { order: 1, u1: 0.0, u2: 1.0, du: 0.0, points }
    }

    /// The map's value at domain coordinate `u` (components past the kind's are 0, 0, 0, 1), as Mesa's
    /// `_math_horner_bezier_curve` computes it at `(u − u1)·du`.
    pub fn evaluate(&self, u: f32) -> [f32; 4] {
        let k = self.points.len() / self.order as usize;
        let mut out = [0.0, 0.0, 0.0, 1.0];
        horner(&self.points, k, (u - self.u1) * self.du, k, self.order as usize, &mut out);
        out
    }
}

impl Map2 {
    /// The map of glMap2 from its checked arguments (`check_map2`): control point (i, j)'s component c is
    /// `point(i·ustride + j·vstride + c)`, read once.
    pub fn from_fn(
        kind: MapKind,
        [u1, u2, v1, v2]: [f32; 4],
        [ustride, vstride]: [usize; 2],
        [uorder, vorder]: [u32; 2],
        point: impl Fn(usize) -> f32,
    ) -> Map2 {
        let k = kind.components();
        let (uo, vo) = (uorder as usize, vorder as usize);
        let points = (0..uo)
            .flat_map(|i| (0..vo).flat_map(move |j| (0..k).map(move |c| i * ustride + j * vstride + c)))
            .map(point)
            .collect();
        Map2 { uorder, vorder, u1, u2, v1, v2, du: 1.0 / (u2 - u1), dv: 1.0 / (v2 - v1), points }
    }

    /// glMap2 on a slice: the checks of `check_map2`, then GL_INVALID_VALUE when `points` is shorter than the
    /// span the strides and orders imply.
    ///
    /// ```
    /// # use softgl::state::eval::{Map2, MapKind};
    /// // A bilinear patch over [0, 1]²: the corners (0,0,0), (1,0,0) along v, (0,1,0), (1,1,1).
    /// let p = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 1.0];
    /// let m = Map2::new(MapKind::Vertex3, [0.0, 1.0, 0.0, 1.0], [6, 3], [2, 2], &p).unwrap();
    /// assert_eq!(m.evaluate(0.5, 0.5), [0.5, 0.5, 0.25, 1.0]);
    /// ```
    ///
    /// # Errors
    /// As `check_map2`; GL_INVALID_VALUE for too few points.
    pub fn new(
        kind: MapKind,
        domain: [f32; 4],
        strides: [i32; 2],
        orders: [i32; 2],
        points: &[f32],
    ) -> Result<Map2, GlError> {
        check_map2(GL_MAP2_COLOR_4 + kind as u32, domain, strides, orders, true)?;
        if points.len() < map_span(kind, strides, orders) {
            return Err(GlError::InvalidValue);
        }
        let s = strides.map(|s| s as usize);
        Ok(Map2::from_fn(kind, domain, s, orders.map(|o| o as u32), |i| points[i]))
    }

    fn initial(kind: MapKind) -> Map2 {
        let points = kind.initial()[..kind.components()].to_vec().into();
        Map2 { uorder: 1, vorder: 1, u1: 0.0, u2: 1.0, v1: 0.0, v2: 1.0, du: 0.0, dv: 0.0, points }
    }

    fn components(&self) -> usize {
        self.points.len() / (self.uorder * self.vorder) as usize
    }

    /// The map's value at (u, v), as Mesa's `_math_horner_bezier_surf`: the curves along the direction of lower
    /// order first (along u when vorder > uorder, else along v), then the curve through their points.
    pub fn evaluate(&self, u: f32, v: f32) -> [f32; 4] {
        let k = self.components();
        let (uu, vv) = ((u - self.u1) * self.du, (v - self.v1) * self.dv);
        let (uo, vo) = (self.uorder as usize, self.vorder as usize);
        let mut out = [0.0, 0.0, 0.0, 1.0];
        let mut cp = [0.0f32; MAX_EVAL_ORDER as usize * 4];
        if vo > uo {
            for j in 0..vo {
                horner(&self.points[j * k..], vo * k, uu, k, uo, &mut cp[j * k..]);
            }
            horner(&cp, k, vv, k, vo, &mut out);
        } else {
            for i in 0..uo {
                horner(&self.points[i * vo * k..], k, vv, k, vo, &mut cp[i * k..]);
            }
            horner(&cp, k, uu, k, uo, &mut out);
        }
        out
    }

    /// The map's value at (u, v) and its partial derivative directions along u and along v (unscaled: only their
    /// directions matter for the normal), as Mesa's `_math_de_casteljau_surf` computes them for GL_AUTO_NORMAL.
    pub fn evaluate_with_derivatives(&self, u: f32, v: f32) -> [[f32; 4]; 3] {
        let k = self.components();
        let (uu, vv) = ((u - self.u1) * self.du, (v - self.v1) * self.dv);
        let (mut out, mut du, mut dv) = ([0.0, 0.0, 0.0, 1.0], [0.0; 4], [0.0; 4]);
        for c in 0..k {
            (out[c], du[c], dv[c]) =
                de_casteljau(&self.points, c, k, uu, vv, self.uorder as usize, self.vorder as usize);
        }
        [out, du, dv]
    }
}

/// The floats glMap must be able to read: `(uorder − 1)·ustride + (vorder − 1)·vstride + components` (a 1-D map
/// is `vorder` = 1).
pub fn map_span(kind: MapKind, [ustride, vstride]: [i32; 2], [uorder, vorder]: [i32; 2]) -> usize {
    ((uorder as i64 - 1) * ustride as i64 + (vorder as i64 - 1) * vstride as i64 + kind.components() as i64) as usize
}

/// Horner's scheme for a Bézier curve of `order` points `stride` floats apart, `dim` components, at t ∈ [0, 1],
/// into `out[..dim]`, as `_math_horner_bezier_curve`: with s = 1 − t and the binomial coefficient b built as
/// b·(n − i)·(1/i), out = s·p0 + (b·t)·p1, then out = s·out + (b·tⁱ)·pᵢ.
fn horner(cp: &[f32], stride: usize, t: f32, dim: usize, order: usize, out: &mut [f32]) {
    if order < 2 {
        out[..dim].copy_from_slice(&cp[..dim]);
        return;
    }
    let s = 1.0 - t;
    let mut b = (order - 1) as f32;
    for c in 0..dim {
        out[c] = s * cp[c] + b * t * cp[stride + c];
    }
    let mut power = t * t;
    for i in 2..order {
        b *= (order - i) as f32;
        b *= 1.0 / i as f32;
        let p = &cp[i * stride..];
        for c in 0..dim {
            out[c] = s * out[c] + b * power * p[c];
        }
        power *= t;
    }
}

/// One component of the tensor-product de Casteljau scheme (`_math_de_casteljau_surf`): the point and the
/// derivative directions along u and v. While both directions have more than two points left, bilinear steps
/// (along u, then v); then, with two rows (or columns) left, the last step along the shorter direction gives the
/// point row and the derivative row, which linear steps along the longer direction reduce to two values each.
fn de_casteljau(cn: &[f32], c: usize, k: usize, u: f32, v: f32, uorder: usize, vorder: usize) -> (f32, f32, f32) {
    let (us, vs) = (1.0 - u, 1.0 - v);
    const N: usize = MAX_EVAL_ORDER as usize;
    let mut a = [[0.0f32; N]; N];
    for i in 0..uorder {
        for j in 0..vorder {
            a[i][j] = cn[(i * vorder + j) * k + c];
        }
    }
    let (mut rows, mut cols) = (uorder, vorder);
    for _ in 0..uorder.min(vorder).saturating_sub(2) {
        for i in 0..rows - 1 {
            for j in 0..cols - 1 {
                a[i][j] = vs * (us * a[i][j] + u * a[i + 1][j]) + v * (us * a[i][j + 1] + u * a[i + 1][j + 1]);
            }
        }
        rows -= 1;
        cols -= 1;
    }
    if rows == cols {
        if rows == 1 {
            return (a[0][0], 0.0, 0.0);
        }
        let du = vs * (a[1][0] - a[0][0]) + v * (a[1][1] - a[0][1]);
        let dv = us * (a[0][1] - a[0][0]) + u * (a[1][1] - a[1][0]);
        let out = us * (vs * a[0][0] + v * a[0][1]) + u * (vs * a[1][0] + v * a[1][1]);
        return (out, du, dv);
    }
    // Two rows (or one) and more columns, or the transpose: the step across, then linear steps along.
    let along_v = rows < cols;
    let (n, (s, t), (ls, lt)) = if along_v { (cols, (us, u), (vs, v)) } else { (rows, (vs, v), (us, u)) };
    let at = |x: usize, y: usize| if along_v { a[x][y] } else { a[y][x] };
    let (mut p, mut d) = ([0.0f32; N], [0.0f32; N]);
    let across = if along_v { rows } else { cols };
    for m in 0..n {
        (p[m], d[m]) = if across == 1 { (at(0, m), 0.0) } else { (s * at(0, m) + t * at(1, m), at(1, m) - at(0, m)) };
    }
    for len in (3..=n).rev() {
        for m in 0..len - 1 {
            d[m] = ls * d[m] + lt * d[m + 1];
            p[m] = ls * p[m] + lt * p[m + 1];
        }
    }
    let (point, along, across_d) = (ls * p[0] + lt * p[1], p[1] - p[0], ls * d[0] + lt * d[1]);
    if along_v { (point, across_d, along) } else { (point, along, across_d) }
}

/// The domain coordinates of glEvalCoord1 (u) or glEvalCoord2 (u, v), in f32 (the double forms are rounded, as
/// Mesa rounds them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Coord {
    /// glEvalCoord1.
    U(f32),
    /// glEvalCoord2.
    Uv(f32, f32),
}

/// GL_MAP1_GRID_DOMAIN and GL_MAP1_GRID_SEGMENTS (glMapGrid1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid1 {
    /// GL_MAP1_GRID_SEGMENTS.
    pub un: i32,
    /// GL_MAP1_GRID_DOMAIN.
    pub u1: f32,
    /// See `u1`.
    pub u2: f32,
    /// (u2 − u1) / un in f32; 0 until the first glMapGrid1 (Mesa never initialises it).
    pub du: f32,
}

/// GL_MAP2_GRID_DOMAIN and GL_MAP2_GRID_SEGMENTS (glMapGrid2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid2 {
    /// GL_MAP2_GRID_SEGMENTS along u.
    pub un: i32,
    /// GL_MAP2_GRID_SEGMENTS along v.
    pub vn: i32,
    /// GL_MAP2_GRID_DOMAIN: u1, u2, v1, v2.
    pub u1: f32,
    /// See `u1`.
    pub u2: f32,
    /// See `u1`.
    pub v1: f32,
    /// See `u1`.
    pub v2: f32,
    /// (u2 − u1) / un in f32; 0 until the first glMapGrid2.
    pub du: f32,
    /// (v2 − v1) / vn in f32; 0 until the first glMapGrid2.
    pub dv: f32,
}

/// The eval group (GL_EVAL_BIT; GL 1.5 table 6.22, "eval" attribute): the map enables, GL_AUTO_NORMAL and the
/// grids. The maps themselves are in no group (`EvalMaps`).
///
/// ```
/// # use softgl::{Capability, Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// assert_eq!(ctx.state().eval.grid2.un, 1);
/// ctx.set_enabled(Capability::Map2(7), true).unwrap(); // GL_MAP2_VERTEX_3
/// assert!(ctx.state().eval.map2[7]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EvalAttrib {
    /// GL_MAP1_COLOR_4 + i enabled, by `MapKind` index.
    pub map1: [bool; MAP_KINDS],
    /// GL_MAP2_COLOR_4 + i enabled, by `MapKind` index.
    pub map2: [bool; MAP_KINDS],
    /// GL_AUTO_NORMAL.
    pub auto_normal: bool,
    /// glMapGrid1.
    pub grid1: Grid1,
    /// glMapGrid2.
    pub grid2: Grid2,
}

impl Default for EvalAttrib {
    fn default() -> Self {
        EvalAttrib {
            map1: [false; MAP_KINDS],
            map2: [false; MAP_KINDS],
            auto_normal: false,
            grid1: Grid1 { un: 1, u1: 0.0, u2: 1.0, du: 0.0 },
            grid2: Grid2 { un: 1, vn: 1, u1: 0.0, u2: 1.0, v1: 0.0, v2: 1.0, du: 0.0, dv: 0.0 },
        }
    }
}

/// The maps of glMap1 and glMap2, by `MapKind` index (no attribute group).
#[derive(Clone, Debug, PartialEq)]
pub struct EvalMaps {
    /// The GL_MAP1_* maps.
    pub map1: [Map1; MAP_KINDS],
    /// The GL_MAP2_* maps.
    pub map2: [Map2; MAP_KINDS],
}

impl Default for EvalMaps {
    /// Order-1 maps of the initial values: vertex (0, 0, 0, 1), normal (0, 0, 1), index 1, colour (1, 1, 1, 1),
    /// texture coordinates (0, 0, 0, 1), domain [0, 1] (GL 1.5 table 6.22).
    fn default() -> Self {
        EvalMaps { map1: MapKind::ALL.map(Map1::initial), map2: MapKind::ALL.map(Map2::initial) }
    }
}

/// What glGetMap returns: the values as floats (Mesa's stored floats), and whether they are integers (GL_ORDER).
#[derive(Clone, Debug, PartialEq)]
pub struct MapValues {
    /// The values.
    pub values: Vec<f32>,
    /// GL_ORDER: integers, converted exactly.
    pub integer: bool,
}

impl MapValues {
    /// As glGetMapiv: GL_ORDER exactly, other values as Mesa's `lroundf` (half away from zero) truncated to 32
    /// bits; NaN, infinities and values past 2⁶³ give 0 (x86-64 glibc's LONG_MIN, truncated).
    ///
    /// ```
    /// # use softgl::state::eval::MapValues;
    /// let v = MapValues { values: vec![2.5, -2.5, 0.49, f32::NAN, 4294967296.0], integer: false };
    /// assert_eq!(v.integers().collect::<Vec<_>>(), vec![3, -3, 0, 0, 0]);
    /// ```
    pub fn integers(&self) -> impl Iterator<Item = i32> + '_ {
        self.values.iter().map(move |&x| {
            if self.integer {
                x as i32
            } else if x.is_finite() && x.abs() < 9.223372e18 {
                x.round() as i64 as i32
            } else {
                0
            }
        })
    }
}

impl EvalMaps {
    /// glGetMap's GL_COEFF, GL_ORDER or GL_DOMAIN of `target`.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a target that names no map or another query.
    pub fn get(&self, target: u32, query: u32) -> Result<MapValues, GlError> {
        let (dim, kind) = map_target(target).ok_or(GlError::InvalidEnum)?;
        let (m1, m2) = (&self.map1[kind as usize], &self.map2[kind as usize]);
        let (values, integer) = match (query, dim) {
            (GL_COEFF, 1) => (m1.points.to_vec(), false),
            (GL_COEFF, _) => (m2.points.to_vec(), false),
            (GL_ORDER, 1) => (vec![m1.order as f32], true),
            (GL_ORDER, _) => (vec![m2.uorder as f32, m2.vorder as f32], true),
            (GL_DOMAIN, 1) => (vec![m1.u1, m1.u2], false),
            (GL_DOMAIN, _) => (vec![m2.u1, m2.u2, m2.v1, m2.v2], false),
            _ => return Err(GlError::InvalidEnum),
        };
        Ok(MapValues { values, integer })
    }
}

/// Mesa's NORMALIZE_3FV: n · (1/√(n·n)) in f32, a zero vector left as it is.
pub fn normalize3(n: [f32; 3]) -> [f32; 3] {
    let len = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if len == 0.0 {
        return n;
    }
    let inv = 1.0 / len.sqrt();
    [n[0] * inv, n[1] * inv, n[2] * inv]
}

/// Mesa's CROSS3 in f32.
pub fn cross3(a: [f32; 4], b: [f32; 4]) -> [f32; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Bernstein polynomial B(n, i)(t) in f64.
    fn bernstein(n: usize, i: usize, t: f64) -> f64 {
        let binom = (0..i).fold(1.0, |b, m| b * (n - m) as f64 / (m + 1) as f64);
        binom * t.powi(i as i32) * (1.0 - t).powi((n - i) as i32)
    }

    fn close(a: f32, b: f64, eps: f64) -> bool {
        (a as f64 - b).abs() <= eps * (1.0 + b.abs())
    }

    #[test]
    fn cubic_curve_matches_bernstein() {
        // bezcurve.c's control points.
        let p = [-4.0, -4.0, 0.0, -2.0, 4.0, 0.0, 2.0, -4.0, 0.0, 4.0, 4.0, 0.0];
        let m = Map1::new(MapKind::Vertex3, 0.0, 1.0, 3, 4, &p).unwrap();
        for s in 0..=30 {
            let t = s as f64 / 30.0;
            let got = m.evaluate(t as f32);
            for c in 0..3 {
                let want: f64 = (0..4).map(|i| bernstein(3, i, t) * p[i * 3 + c] as f64).sum();
                assert!(close(got[c], want, 1e-6), "t {t} c {c}: {} vs {want}", got[c]);
            }
            assert_eq!(got[3], 1.0);
        }
        // End points are interpolated exactly.
        assert_eq!(m.evaluate(0.0), [-4.0, -4.0, 0.0, 1.0]);
        assert_eq!(m.evaluate(1.0), [4.0, 4.0, 0.0, 1.0]);
    }

    #[test]
    fn hand_computed_values() {
        // A quadratic 1-D colour map at t = 1/2: (p0 + 2 p1 + p2) / 4.
        let p = [0.0, 0.0, 0.0, 1.0, 1.0, 0.5, 0.0, 1.0, 0.0, 1.0, 1.0, 1.0];
        let m = Map1::new(MapKind::Color4, 2.0, 4.0, 4, 3, &p).unwrap();
        assert_eq!(m.evaluate(3.0), [0.5, 0.5, 0.25, 1.0]);
        // A stride larger than the components skips values.
        let q = [1.0, 99.0, 3.0, 99.0];
        let m = Map1::new(MapKind::TexCoord1, 0.0, 1.0, 2, 2, &q).unwrap();
        assert_eq!(m.evaluate(0.25), [1.5, 0.0, 0.0, 1.0]);
        // Order 1: constant.
        let m = Map1::new(MapKind::Normal, 0.0, 1.0, 3, 1, &[0.0, 1.0, 0.0]).unwrap();
        assert_eq!(m.evaluate(17.0), [0.0, 1.0, 0.0, 1.0]);
        // A reversed domain runs the curve backwards.
        let m = Map1::new(MapKind::Vertex3, 1.0, 0.0, 3, 2, &[0.0, 0.0, 0.0, 8.0, 0.0, 0.0]).unwrap();
        assert_eq!(m.evaluate(0.25), [6.0, 0.0, 0.0, 1.0]);
    }

    fn patch(uorder: usize, vorder: usize, k: usize) -> Vec<f32> {
        (0..uorder * vorder * k).map(|n| ((n * 37 % 11) as f32 - 5.0) * 0.25 + (n % k) as f32).collect()
    }

    fn surface_f64(p: &[f32], uo: usize, vo: usize, k: usize, u: f64, v: f64) -> Vec<f64> {
        (0..k)
            .map(|c| {
                let mut s = 0.0;
                for i in 0..uo {
                    for j in 0..vo {
                        s += bernstein(uo - 1, i, u) * bernstein(vo - 1, j, v) * p[(i * vo + j) * k + c] as f64;
                    }
                }
                s
            })
            .collect()
    }

    #[test]
    fn surfaces_match_bernstein_for_every_order_shape() {
        for (uo, vo) in [(1, 1), (1, 4), (4, 1), (2, 2), (2, 5), (5, 2), (3, 3), (4, 4), (3, 6), (7, 4)] {
            let k = 4;
            let p = patch(uo, vo, k);
            let m = Map2::new(
                MapKind::Vertex4,
                [0.0, 1.0, 0.0, 1.0],
                [(vo * k) as i32, k as i32],
                [uo as i32, vo as i32],
                &p,
            )
            .unwrap();
            for (u, v) in [(0.0, 0.0), (0.3, 0.7), (0.5, 0.5), (1.0, 0.25), (0.9, 1.0)] {
                let want = surface_f64(&p, uo, vo, k, u, v);
                let h = m.evaluate(u as f32, v as f32);
                let [d, _, _] = m.evaluate_with_derivatives(u as f32, v as f32);
                for c in 0..k {
                    assert!(close(h[c], want[c], 1e-5), "horner {uo}x{vo} ({u},{v}) c{c}: {} vs {}", h[c], want[c]);
                    assert!(close(d[c], want[c], 1e-5), "casteljau {uo}x{vo} ({u},{v}) c{c}: {} vs {}", d[c], want[c]);
                }
            }
        }
    }

    #[test]
    fn derivative_directions_match_bernstein() {
        // The de Casteljau derivative along u is the derivative's direction scaled by 1 / (uorder − 1).
        for (uo, vo) in [(2, 2), (2, 4), (4, 2), (3, 3), (4, 4), (3, 5), (6, 3)] {
            let k = 3;
            let p = patch(uo, vo, k);
            let m = Map2::new(
                MapKind::Vertex3,
                [0.0, 1.0, 0.0, 1.0],
                [(vo * k) as i32, k as i32],
                [uo as i32, vo as i32],
                &p,
            )
            .unwrap();
            let (u, v) = (0.35, 0.6);
            let [_, du, dv] = m.evaluate_with_derivatives(u as f32, v as f32);
            let h = 1e-6;
            let f = |u, v| surface_f64(&p, uo, vo, k, u, v);
            for c in 0..k {
                let fu = (f(u + h, v)[c] - f(u - h, v)[c]) / (2.0 * h) / (uo - 1) as f64;
                let fv = (f(u, v + h)[c] - f(u, v - h)[c]) / (2.0 * h) / (vo - 1) as f64;
                assert!(close(du[c], fu, 1e-4), "{uo}x{vo} du c{c}: {} vs {fu}", du[c]);
                assert!(close(dv[c], fv, 1e-4), "{uo}x{vo} dv c{c}: {} vs {fv}", dv[c]);
            }
        }
    }

    #[test]
    fn bilinear_patch_by_hand() {
        // Corners z = 0, 0, 0, 1: z(u, v) = u·v; ∂/∂u = v, ∂/∂v = u.
        let p = [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0];
        let m = Map2::new(MapKind::Vertex3, [0.0, 1.0, 0.0, 1.0], [6, 3], [2, 2], &p).unwrap();
        let [pt, du, dv] = m.evaluate_with_derivatives(0.25, 0.5);
        assert_eq!(pt, [0.25, 0.5, 0.125, 1.0]);
        assert_eq!((&du[..3], &dv[..3]), (&[1.0, 0.0, 0.5][..], &[0.0, 1.0, 0.25][..]));
        assert_eq!(normalize3(cross3(du, dv)), normalize3([-0.5, -0.25, 1.0]));
    }

    #[test]
    fn get_map_values() {
        let mut maps = EvalMaps::default();
        assert_eq!(maps.get(GL_MAP2_COLOR_4, GL_COEFF).unwrap().values, vec![1.0; 4]);
        assert_eq!(maps.get(GL_MAP1_NORMAL, GL_DOMAIN).unwrap().values, vec![0.0, 1.0]);
        maps.map2[7] = Map2::new(MapKind::Vertex3, [2.0, 3.0, -1.0, 1.0], [3, 9], [3, 2], &[0.5; 18]).unwrap();
        let order = maps.get(GL_MAP2_VERTEX_3, GL_ORDER).unwrap();
        assert_eq!((order.values, order.integer), (vec![3.0, 2.0], true));
        assert_eq!(maps.get(GL_MAP2_VERTEX_3, GL_COEFF).unwrap().values.len(), 18);
        assert_eq!(maps.get(GL_MAP2_VERTEX_3, GL_DOMAIN).unwrap().values, vec![2.0, 3.0, -1.0, 1.0]);
        assert_eq!(maps.get(GL_MAP1_GRID_DOMAIN, GL_COEFF), Err(GlError::InvalidEnum));
        assert_eq!(maps.get(GL_MAP1_INDEX, GL_MAP1_INDEX), Err(GlError::InvalidEnum));
    }
}
