//! GLU 1.3's NURBS interface (GLU 1.3 §7): NURBS curves and (trimmed) surfaces, tessellated in safe f64 code.
//!
//! A [`Nurbs`] object keeps the properties of gluNurbsProperty (Mesa GLU 9.0.2's defaults and checks) and the
//! description being made (gluBeginSurface … gluEndSurface, gluBeginCurve … gluEndCurve, trims), with the state
//! machine of GLU's `NurbsTessellator` (the missing-begin/end errors GLU_NURBS_ERROR6, 7, 12, 13, 15 … 19, 27,
//! and the implicit begin/end around a lone gluNurbsCurve / gluNurbsSurface). Every call answers with the
//! [`Event`]s the C side must replay: errors for the GLU_NURBS_ERROR callback, and, when a curve or surface
//! ends, its primitives (glBegin / glNormal / glColor / glTexCoord / glVertex / glEnd in GLU_NURBS_RENDERER
//! mode, the GLU_NURBS_BEGIN … END callbacks in GLU_NURBS_TESSELLATOR mode).
//!
//! How a surface is drawn (`render.rs`): the vertex map is cut at its knots into Bézier patches (blossoming,
//! `spline.rs`); each patch gets the step counts GLU's sampling method implies (GLU's `Patch::getstepsize` and
//! `Slicer::slice_new` formulas: GLU_PATH_LENGTH's `tolerance / (2 · max velocity)` of the control net projected
//! by the sampling matrix, GLU_PARAMETRIC_ERROR's curvature bound, GLU_DOMAIN_DISTANCE's steps per unit, and the
//! object-space forms with no projection) and is drawn as a uniform grid of triangle strips; the other maps
//! (normal, colour, texture) are evaluated by de Boor's algorithm at the same parameters; the normal, when
//! GL_AUTO_NORMAL is on and no normal map is given, is ∂p/∂u × ∂p/∂v of the projected point (as GL's evaluator
//! computes it). Trim loops (parameter-space polylines; NURBS trim curves are sampled) cut the grid: cells no
//! loop crosses are kept or dropped by their winding number (positive: inside), cells a loop crosses are
//! clipped to the loops and triangulated by the tessellator (`glu::tess`).
//!
//! Differences from Mesa's GLU (CONFORMANCE.md): the vertices are not GLU's (GLU rings each patch with a strip
//! joining its boundary samples to the interior grid, and triangulates trimmed regions with its own monotone
//! polygon code); the interior grid lines are GLU's. Trim-loop consistency errors (GLU_NURBS_ERROR28, 29, 31) are
//! not detected; a loop is closed by joining its ends.
//!
//! Bounds (fuzz-safe; GLU has none): at most [`MAX_KNOTS`] knots per knot vector, [`MAX_PATCHES`] Bézier patches
//! per surface, [`MAX_TRIM_POINTS`] trim points per surface, [`MAX_VERTICES`] vertices per curve or surface (the
//! step counts are scaled down to fit, and each is at most [`MAX_STEPS`]); a description beyond them reports
//! GLU_OUT_OF_MEMORY and draws nothing.

mod render;
pub mod spline;
#[cfg(test)]
mod tests;

use super::enums::*;
use crate::enums::*;
use spline::KnotVector;

/// softgl's bound on the knots of one knot vector.
pub const MAX_KNOTS: usize = 1024;
/// softgl's bound on the Bézier patches of one surface (spans in u × spans in v).
pub const MAX_PATCHES: usize = 16384;
/// softgl's bound on the points of a surface's trim loops (given and sampled).
pub const MAX_TRIM_POINTS: usize = 1 << 14;
/// softgl's bound on the vertices one curve or surface emits.
pub const MAX_VERTICES: usize = 1 << 20;
/// softgl's bound on the steps of one Bézier piece in one direction.
pub const MAX_STEPS: usize = 1024;
/// softgl's bound on the maps (gluNurbsSurface / gluNurbsCurve calls) of one surface or curve.
pub const MAX_MAPS: usize = 16;

/// What a map (gluNurbsCurve / gluNurbsSurface `type`) carries.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapKind {
    /// GL_MAP*_VERTEX_3, _4 (rational).
    Vertex,
    /// GL_MAP*_NORMAL.
    Normal,
    /// GL_MAP*_COLOR_4.
    Color,
    /// GL_MAP*_INDEX (accepted; RGBA contexts draw no index).
    Index,
    /// GL_MAP*_TEXTURE_COORD_1 … 4 (4 rational).
    TexCoord,
    /// GLU_MAP1_TRIM_2, _3 (rational): a trim curve.
    Trim,
}

/// A map type: its kind, whether it is two-dimensional (a surface map), its coordinates and whether the last of
/// them is the weight.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MapType {
    /// The kind.
    pub kind: MapKind,
    /// GL_MAP2_* (a surface's map).
    pub surface: bool,
    /// The coordinates per control point (including the weight).
    pub dim: usize,
    /// Rational: the last coordinate is the weight.
    pub rational: bool,
}

impl MapType {
    /// The map a GL_MAP1_*, GL_MAP2_* or GLU_MAP1_TRIM_* enum names (None: GLU_NURBS_ERROR35).
    pub fn from_enum(e: u32) -> Option<MapType> {
        let (kind, dim, rational, surface) = match e {
            GL_MAP1_VERTEX_3 | GL_MAP2_VERTEX_3 => (MapKind::Vertex, 3, false, e == GL_MAP2_VERTEX_3),
            GL_MAP1_VERTEX_4 | GL_MAP2_VERTEX_4 => (MapKind::Vertex, 4, true, e == GL_MAP2_VERTEX_4),
            GL_MAP1_NORMAL | GL_MAP2_NORMAL => (MapKind::Normal, 3, false, e == GL_MAP2_NORMAL),
            GL_MAP1_COLOR_4 | GL_MAP2_COLOR_4 => (MapKind::Color, 4, false, e == GL_MAP2_COLOR_4),
            GL_MAP1_INDEX | GL_MAP2_INDEX => (MapKind::Index, 1, false, e == GL_MAP2_INDEX),
            GL_MAP1_TEXTURE_COORD_1 | GL_MAP2_TEXTURE_COORD_1 => (MapKind::TexCoord, 1, false, e > GL_MAP1_VERTEX_4),
            GL_MAP1_TEXTURE_COORD_2 | GL_MAP2_TEXTURE_COORD_2 => (MapKind::TexCoord, 2, false, e > GL_MAP1_VERTEX_4),
            GL_MAP1_TEXTURE_COORD_3 | GL_MAP2_TEXTURE_COORD_3 => (MapKind::TexCoord, 3, false, e > GL_MAP1_VERTEX_4),
            GL_MAP1_TEXTURE_COORD_4 | GL_MAP2_TEXTURE_COORD_4 => (MapKind::TexCoord, 4, true, e > GL_MAP1_VERTEX_4),
            GLU_MAP1_TRIM_2 => (MapKind::Trim, 2, false, false),
            GLU_MAP1_TRIM_3 => (MapKind::Trim, 3, true, false),
            _ => return None,
        };
        Some(MapType { kind, surface, dim, rational })
    }
}

/// A NURBS curve map: knots, control points (homogeneous: a non-rational map gets weight 1 in slot 3 only when
/// it is a vertex or trim map; other maps keep their coordinates), its type.
#[derive(Clone, Debug)]
pub struct CurveMap {
    /// The map type.
    pub ty: MapType,
    /// The knot vector.
    pub knots: KnotVector,
    /// The control points, `dim` values used each.
    pub ctrl: Vec<[f64; 4]>,
}

/// A NURBS surface map (gluNurbsSurface): control point (i, j) (i along u = s) at `ctrl[i * nv + j]`.
#[derive(Clone, Debug)]
pub struct SurfaceMap {
    /// The map type.
    pub ty: MapType,
    /// The u (s) knot vector.
    pub u: KnotVector,
    /// The v (t) knot vector.
    pub v: KnotVector,
    /// The control points.
    pub ctrl: Vec<[f64; 4]>,
}

impl SurfaceMap {
    /// The number of control points along v.
    pub fn nv(&self) -> usize {
        self.v.count()
    }

    /// The map's value at (u, v) by de Boor's algorithm (v first, then u).
    pub fn eval(&self, u: f64, v: f64) -> [f64; 4] {
        let nv = self.nv();
        let dim = self.ty.dim;
        let col = |i: usize| self.v.eval(v, dim, &|j| self.ctrl[i * nv + j]);
        self.u.eval(u, dim, &col)
    }
}

/// A trim curve as given: a piecewise-linear one (points in homogeneous (u, v, w) or (u, v)) or a NURBS one.
#[derive(Clone, Debug)]
pub enum TrimCurve {
    /// gluPwlCurve: the points (u, v) (already divided by w).
    Pwl(Vec<[f64; 2]>),
    /// gluNurbsCurve with GLU_MAP1_TRIM_2 / _3.
    Nurbs(CurveMap),
}

/// The sampling methods of GLU_SAMPLING_METHOD.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SamplingMethod {
    /// GLU_PATH_LENGTH (the default): edge lengths in pixels at most the sampling tolerance.
    PathLength,
    /// GLU_PARAMETRIC_ERROR: distance from the surface in pixels at most the parametric tolerance.
    ParametricError,
    /// GLU_DOMAIN_DISTANCE: GLU_U_STEP / GLU_V_STEP samples per unit of parameter.
    DomainDistance,
    /// GLU_OBJECT_PATH_LENGTH: as GLU_PATH_LENGTH in object space.
    ObjectPathLength,
    /// GLU_OBJECT_PARAMETRIC_ERROR: as GLU_PARAMETRIC_ERROR in object space.
    ObjectParametricError,
}

impl SamplingMethod {
    fn from_enum(e: u32) -> Option<SamplingMethod> {
        Some(match e {
            GLU_PATH_LENGTH => SamplingMethod::PathLength,
            GLU_PARAMETRIC_ERROR => SamplingMethod::ParametricError,
            GLU_DOMAIN_DISTANCE => SamplingMethod::DomainDistance,
            GLU_OBJECT_PATH_LENGTH => SamplingMethod::ObjectPathLength,
            GLU_OBJECT_PARAMETRIC_ERROR => SamplingMethod::ObjectParametricError,
            _ => return None,
        })
    }

    fn to_enum(self) -> u32 {
        match self {
            SamplingMethod::PathLength => GLU_PATH_LENGTH,
            SamplingMethod::ParametricError => GLU_PARAMETRIC_ERROR,
            SamplingMethod::DomainDistance => GLU_DOMAIN_DISTANCE,
            SamplingMethod::ObjectPathLength => GLU_OBJECT_PATH_LENGTH,
            SamplingMethod::ObjectParametricError => GLU_OBJECT_PARAMETRIC_ERROR,
        }
    }

    /// Whether the control points are projected by the sampling matrix (the screen-space methods).
    fn projected(self) -> bool {
        matches!(self, SamplingMethod::PathLength | SamplingMethod::ParametricError)
    }
}

/// GLU_DISPLAY_MODE.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DisplayMode {
    /// GLU_FILL: filled strips.
    Fill,
    /// GLU_OUTLINE_POLYGON: the tessellation's edges.
    OutlinePolygon,
    /// GLU_OUTLINE_PATCH: the patches' boundaries and the trim curves.
    OutlinePatch,
}

/// gluNurbsProperty's values (Mesa GLU 9.0.2's defaults).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Properties {
    /// GLU_SAMPLING_METHOD.
    pub sampling_method: SamplingMethod,
    /// GLU_SAMPLING_TOLERANCE (pixels, or object units), 50.
    pub sampling_tolerance: f64,
    /// GLU_PARAMETRIC_TOLERANCE, 0.5.
    pub parametric_tolerance: f64,
    /// GLU_U_STEP, 100.
    pub u_step: f64,
    /// GLU_V_STEP, 100.
    pub v_step: f64,
    /// GLU_DISPLAY_MODE.
    pub display_mode: DisplayMode,
    /// GLU_CULLING: patches entirely outside the view volume are skipped.
    pub culling: bool,
    /// GLU_AUTO_LOAD_MATRIX: the sampling and culling matrices come from GL at each gluEnd*.
    pub auto_load_matrix: bool,
    /// GLU_NURBS_MODE: GLU_NURBS_TESSELLATOR hands the primitives to the callbacks.
    pub tessellator: bool,
}

impl Default for Properties {
    fn default() -> Self {
        Properties {
            sampling_method: SamplingMethod::PathLength,
            sampling_tolerance: 50.0,
            parametric_tolerance: 0.5,
            u_step: 100.0,
            v_step: 100.0,
            display_mode: DisplayMode::Fill,
            culling: false,
            auto_load_matrix: true,
            tessellator: false,
        }
    }
}

/// The view a surface is sampled and culled in: the modelview, projection and viewport (gluLoadSamplingMatrices,
/// or GL's when GLU_AUTO_LOAD_MATRIX is on), and whether GL_AUTO_NORMAL is on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// The modelview matrix (column-major).
    pub modelview: [f64; 16],
    /// The projection matrix (column-major).
    pub projection: [f64; 16],
    /// The viewport (x, y, width, height).
    pub viewport: [i32; 4],
    /// GL_AUTO_NORMAL: normals are computed when no normal map is given.
    pub auto_normal: bool,
}

impl Default for View {
    fn default() -> Self {
        let id = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
        View { modelview: id, projection: id, viewport: [0, 0, 1, 1], auto_normal: false }
    }
}

/// What the C side replays, in order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Event {
    /// The GLU_NURBS_ERROR callback with this code (GLU_NURBS_ERRORn, GLU_INVALID_ENUM, ...).
    Error(u32),
    /// glBegin / GLU_NURBS_BEGIN with this primitive.
    Begin(u32),
    /// glVertex4 (x, y, z, w): the callback gets (x/w, y/w, z/w).
    Vertex([f64; 4]),
    /// glNormal3 / GLU_NURBS_NORMAL.
    Normal([f32; 3]),
    /// glColor4 / GLU_NURBS_COLOR.
    Color([f32; 4]),
    /// glTexCoord / GLU_NURBS_TEXTURE_COORD: the coordinates (s, t, r, q) and how many were given.
    TexCoord([f32; 4], u8),
    /// glEnd / GLU_NURBS_END.
    End,
    /// Around a curve or surface with colour, normal or texture maps, or a surface drawn with GL_AUTO_NORMAL: the
    /// current values (and the material GL_COLOR_MATERIAL makes track the colour) are saved
    /// (glPushAttrib(GL_CURRENT_BIT | GL_LIGHTING_BIT)) and then restored, since evaluated values do not update
    /// the current ones (GL 2.1 §5.1; Mesa's GLU draws with GL's evaluators). Mesa 22.3's evaluators break this
    /// (see CONFORMANCE.md, "GLU's NURBS"); softgl follows the spec.
    SaveCurrent,
    /// See `SaveCurrent`.
    RestoreCurrent,
}

/// Where a surface description stands (GLU's inSurface: 0, 1, or 2 for the implicit one).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Level {
    Out,
    In,
    Implicit,
}

/// The curve being described (GLU's O_curve): a list of pwl or NURBS curves, not both.
#[derive(Clone, Debug, Default)]
struct CurveDesc {
    pwl: Vec<Vec<[f64; 2]>>,
    nurbs: Vec<CurveMap>,
}

/// A GLU NURBS object (gluNewNurbsRenderer).
#[derive(Clone, Debug, Default)]
pub struct Nurbs {
    /// The properties.
    pub props: Properties,
    /// The matrices of gluLoadSamplingMatrices (used when GLU_AUTO_LOAD_MATRIX is off).
    pub loaded: Option<View>,
    surface: Option<Level>,
    curve: Option<Level>,
    in_trim: bool,
    valid: bool,
    curve_desc: CurveDesc,
    surface_maps: Vec<SurfaceMap>,
    trims: Vec<Vec<TrimCurve>>,
    /// The curves of the trim loop being described.
    trim_curves: Vec<TrimCurve>,
}

/// softgl's bound on the control points of one surface map.
pub const MAX_CONTROL_POINTS: usize = 1 << 18;

/// The floats gluNurbsCurve reads at `ctlarray` (0 when it reads none: a check fails first).
pub fn curve_ctrl_len(ty: u32, knots: &[f64], stride: i64, order: i64) -> usize {
    match MapType::from_enum(ty) {
        Some(t) if stride >= 0 && knots.len() <= MAX_KNOTS && spline::validate(knots, order).is_ok() => {
            (knots.len() - order as usize - 1) * stride as usize + t.dim
        }
        _ => 0,
    }
}

/// The floats gluNurbsSurface reads at `ctlarray` (0 when it reads none).
pub fn surface_ctrl_len(ty: u32, uknots: &[f64], vknots: &[f64], strides: (i64, i64), orders: (i64, i64)) -> usize {
    let ok = |k: &[f64], o: i64| k.len() <= MAX_KNOTS && spline::validate(k, o).is_ok();
    match MapType::from_enum(ty) {
        Some(t) if strides.0 >= 0 && strides.1 >= 0 && ok(uknots, orders.0) && ok(vknots, orders.1) => {
            let (nu, nv) = (uknots.len() - orders.0 as usize, vknots.len() - orders.1 as usize);
            if nu * nv > MAX_CONTROL_POINTS {
                return 0;
            }
            (nu - 1) * strides.0 as usize + (nv - 1) * strides.1 as usize + t.dim
        }
        _ => 0,
    }
}

/// The floats gluPwlCurve reads at `data` (0 when it reads none).
pub fn pwl_len(ty: u32, count: i64, stride: i64) -> usize {
    match MapType::from_enum(ty) {
        Some(t) if t.kind == MapKind::Trim && count > 0 && stride >= 0 && count as usize <= MAX_TRIM_POINTS => {
            (count as usize - 1) * stride as usize + t.dim
        }
        _ => 0,
    }
}

/// A control point's `dim` floats at `at` (missing values read as 0).
fn point(data: &[f32], at: usize, dim: usize) -> [f64; 4] {
    let mut p = [0.0; 4];
    for (k, x) in p.iter_mut().enumerate().take(dim) {
        *x = data.get(at + k).map_or(0.0, |&v| v as f64);
    }
    p
}

/// GLU_NURBS_ERRORn.
fn nurbs_error(n: u32) -> Event {
    Event::Error(GLU_NURBS_ERROR1 + n - 1)
}

impl Nurbs {
    /// A new object with GLU's defaults.
    pub fn new() -> Nurbs {
        Nurbs::default()
    }

    fn in_surface(&self) -> bool {
        self.surface.is_some_and(|l| l != Level::Out)
    }

    fn in_curve(&self) -> bool {
        self.curve.is_some_and(|l| l != Level::Out)
    }

    /// gluNurbsProperty, checked as Mesa's GLU checks it.
    pub fn set_property(&mut self, property: u32, value: f32) -> Vec<Event> {
        let p = &mut self.props;
        let v = value as f64;
        match property {
            GLU_SAMPLING_METHOD => match SamplingMethod::from_enum(value as u32).filter(|_| value == value.trunc()) {
                Some(m) => {
                    p.sampling_method = m;
                    // Mesa's GLU turns GLU_AUTO_LOAD_MATRIX off with the object-space methods.
                    if !m.projected() && m != SamplingMethod::DomainDistance {
                        p.auto_load_matrix = false;
                    }
                }
                None => return vec![Event::Error(GLU_INVALID_VALUE)],
            },
            GLU_SAMPLING_TOLERANCE => p.sampling_tolerance = v,
            GLU_PARAMETRIC_TOLERANCE => p.parametric_tolerance = v,
            GLU_U_STEP => p.u_step = v,
            GLU_V_STEP => p.v_step = v,
            GLU_DISPLAY_MODE => {
                p.display_mode = if value == GLU_FILL as f32 {
                    DisplayMode::Fill
                } else if value == GLU_OUTLINE_POLYGON as f32 {
                    DisplayMode::OutlinePolygon
                } else if value == GLU_OUTLINE_PATCH as f32 {
                    DisplayMode::OutlinePatch
                } else {
                    return vec![Event::Error(GLU_INVALID_VALUE)];
                }
            }
            GLU_CULLING => p.culling = value != 0.0,
            GLU_AUTO_LOAD_MATRIX => p.auto_load_matrix = value != 0.0,
            GLU_NURBS_MODE => {
                if value == GLU_NURBS_TESSELLATOR as f32 {
                    p.tessellator = true;
                } else if value == GLU_NURBS_RENDERER as f32 {
                    p.tessellator = false;
                } else {
                    return vec![Event::Error(GLU_INVALID_ENUM)];
                }
            }
            _ => return vec![Event::Error(GLU_INVALID_ENUM)],
        }
        Vec::new()
    }

    /// gluGetNurbsProperty: the value, or GLU_INVALID_ENUM (and None) for an unknown property.
    pub fn get_property(&self, property: u32) -> Result<f32, Event> {
        let p = &self.props;
        Ok(match property {
            GLU_SAMPLING_METHOD => p.sampling_method.to_enum() as f32,
            GLU_SAMPLING_TOLERANCE => p.sampling_tolerance as f32,
            GLU_PARAMETRIC_TOLERANCE => p.parametric_tolerance as f32,
            GLU_U_STEP => p.u_step as f32,
            GLU_V_STEP => p.v_step as f32,
            GLU_DISPLAY_MODE => {
                (match p.display_mode {
                    DisplayMode::Fill => GLU_FILL,
                    DisplayMode::OutlinePolygon => GLU_OUTLINE_POLYGON,
                    DisplayMode::OutlinePatch => GLU_OUTLINE_PATCH,
                }) as f32
            }
            GLU_CULLING => p.culling as u32 as f32,
            GLU_AUTO_LOAD_MATRIX => p.auto_load_matrix as u32 as f32,
            GLU_NURBS_MODE => (if p.tessellator { GLU_NURBS_TESSELLATOR } else { GLU_NURBS_RENDERER }) as f32,
            _ => return Err(Event::Error(GLU_INVALID_ENUM)),
        })
    }

    /// gluBeginSurface.
    pub fn begin_surface(&mut self, view: &dyn Fn() -> View) -> Vec<Event> {
        let mut out = Vec::new();
        if self.in_surface() {
            out.push(nurbs_error(27));
            out.extend(self.end_surface(view));
        }
        self.surface = Some(Level::In);
        self.valid = true;
        self.surface_maps.clear();
        self.trims.clear();
        out
    }

    /// gluBeginCurve.
    pub fn begin_curve(&mut self, view: &dyn Fn() -> View) -> Vec<Event> {
        let mut out = Vec::new();
        if self.in_curve() {
            out.push(nurbs_error(6));
            out.extend(self.end_curve(view));
        }
        self.curve = Some(Level::In);
        self.curve_desc = CurveDesc::default();
        if !self.in_trim {
            self.valid = true;
        }
        out
    }

    /// gluBeginTrim.
    pub fn begin_trim(&mut self, view: &dyn Fn() -> View) -> Vec<Event> {
        let mut out = Vec::new();
        if !self.in_surface() {
            out.push(nurbs_error(15));
            out.extend(self.begin_surface(view));
            self.surface = Some(Level::Implicit);
        }
        if self.in_trim {
            out.push(nurbs_error(16));
            out.extend(self.end_trim());
        }
        self.in_trim = true;
        self.trim_curves.clear();
        out
    }

    /// gluEndTrim.
    pub fn end_trim(&mut self) -> Vec<Event> {
        if !self.in_trim {
            return vec![nurbs_error(17)];
        }
        self.in_trim = false;
        let mut out = Vec::new();
        if self.trim_curves.is_empty() {
            out.push(nurbs_error(18));
            self.valid = false;
        }
        self.trims.push(std::mem::take(&mut self.trim_curves));
        out
    }

    /// gluPwlCurve: `data` holds `count` points of 2 (GLU_MAP1_TRIM_2) or 3 (GLU_MAP1_TRIM_3) floats, `stride`
    /// floats apart (None: a NULL pointer, GLU_NURBS_ERROR36, where Mesa's GLU would crash).
    pub fn pwl_curve(
        &mut self,
        ty: u32,
        count: i64,
        data: Option<&[f32]>,
        stride: i64,
        view: &dyn Fn() -> View,
    ) -> Vec<Event> {
        let Some(t) = MapType::from_enum(ty) else {
            self.valid = false;
            return vec![nurbs_error(35)];
        };
        if t.kind != MapKind::Trim {
            self.valid = false;
            return vec![nurbs_error(22)];
        }
        if count < 0 {
            self.valid = false;
            return vec![nurbs_error(33)];
        }
        if stride < 0 {
            self.valid = false;
            return vec![nurbs_error(34)];
        }
        if count as usize > MAX_TRIM_POINTS {
            self.valid = false;
            return vec![Event::Error(GLU_OUT_OF_MEMORY)];
        }
        let data = match data {
            Some(d) => d,
            None if count == 0 => &[][..],
            None => {
                self.valid = false;
                return vec![nurbs_error(36)];
            }
        };
        let at = |i: usize| data.get(i).map_or(0.0, |&x| x as f64);
        let pts: Vec<[f64; 2]> = (0..count as usize)
            .map(|i| {
                let b = i * stride as usize;
                if t.rational { [at(b) / at(b + 2), at(b + 1) / at(b + 2)] } else { [at(b), at(b + 1)] }
            })
            .collect();
        if !self.in_trim {
            return vec![nurbs_error(19)];
        }
        let mut out = Vec::new();
        if !self.in_curve() {
            out.extend(self.begin_curve(view));
            self.curve = Some(Level::Implicit);
        }
        let implicit = self.curve == Some(Level::Implicit);
        if !self.curve_desc.nurbs.is_empty() {
            out.push(nurbs_error(21));
            self.valid = false;
            return out;
        }
        self.curve_desc.pwl.push(pts);
        if implicit {
            out.extend(self.end_curve(view));
        }
        out
    }

    /// gluNurbsCurve: validated as GLU validates it (type, NULL control points, negative stride, knots); `ctrl`
    /// holds the `knots.len() − order` control points, `stride` floats apart ([`curve_ctrl_len`] floats).
    pub fn nurbs_curve(
        &mut self,
        ty: u32,
        knots: &[f64],
        stride: i64,
        ctrl: Option<&[f32]>,
        order: i64,
        view: &dyn Fn() -> View,
    ) -> Vec<Event> {
        let Some(t) = MapType::from_enum(ty) else {
            self.valid = false;
            return vec![nurbs_error(35)];
        };
        let Some(ctrl) = ctrl else {
            self.valid = false;
            return vec![nurbs_error(36)];
        };
        if stride < 0 {
            self.valid = false;
            return vec![nurbs_error(34)];
        }
        if knots.len() > MAX_KNOTS {
            self.valid = false;
            return vec![Event::Error(GLU_OUT_OF_MEMORY)];
        }
        if let Err(e) = spline::validate(knots, order) {
            return vec![nurbs_error(e)];
        }
        let kv = KnotVector { knots: knots.to_vec(), order: order as usize };
        let ctrl = (0..kv.count()).map(|i| point(ctrl, i * stride as usize, t.dim)).collect();
        let map = CurveMap { ty: t, knots: kv, ctrl };
        let mut out = Vec::new();
        if !self.in_curve() {
            out.extend(self.begin_curve(view));
            self.curve = Some(Level::Implicit);
        }
        let implicit = self.curve == Some(Level::Implicit);
        if !self.curve_desc.pwl.is_empty() {
            out.push(nurbs_error(24));
            self.valid = false;
            return out;
        }
        if self.curve_desc.nurbs.len() < MAX_MAPS {
            self.curve_desc.nurbs.push(map);
        }
        if implicit {
            out.extend(self.end_curve(view));
        }
        out
    }

    /// gluEndCurve: draws the curve (outside a trim), or adds it to the trim loop.
    pub fn end_curve(&mut self, view: &dyn Fn() -> View) -> Vec<Event> {
        if !self.in_curve() {
            return vec![nurbs_error(7)];
        }
        self.curve = Some(Level::Out);
        let desc = std::mem::take(&mut self.curve_desc);
        if self.in_trim {
            for p in desc.pwl {
                self.trim_curves.push(TrimCurve::Pwl(p));
            }
            for n in desc.nurbs {
                self.trim_curves.push(TrimCurve::Nurbs(n));
            }
            return Vec::new();
        }
        if !self.valid {
            return Vec::new();
        }
        if desc.nurbs.is_empty() {
            return vec![nurbs_error(9)];
        }
        let v = self.view(view);
        render::curve(&self.props, &v, &desc.nurbs)
    }

    /// gluNurbsSurface: control point (i, j) (i along u = s) at `ctrl[i·s_stride + j·t_stride ..]`
    /// ([`surface_ctrl_len`] floats; None: NULL, GLU_NURBS_ERROR36, where Mesa's GLU would crash).
    #[allow(clippy::too_many_arguments)]
    pub fn nurbs_surface(
        &mut self,
        ty: u32,
        uknots: &[f64],
        vknots: &[f64],
        strides: (i64, i64),
        ctrl: Option<&[f32]>,
        uorder: i64,
        vorder: i64,
        view: &dyn Fn() -> View,
    ) -> Vec<Event> {
        let Some(t) = MapType::from_enum(ty) else {
            self.valid = false;
            return vec![nurbs_error(35)];
        };
        if strides.0 < 0 || strides.1 < 0 {
            self.valid = false;
            return vec![nurbs_error(34)];
        }
        if uknots.len() > MAX_KNOTS || vknots.len() > MAX_KNOTS {
            self.valid = false;
            return vec![Event::Error(GLU_OUT_OF_MEMORY)];
        }
        if let Err(e) = spline::validate(uknots, uorder) {
            return vec![nurbs_error(e)];
        }
        if let Err(e) = spline::validate(vknots, vorder) {
            return vec![nurbs_error(e)];
        }
        let Some(ctrl) = ctrl else {
            self.valid = false;
            return vec![nurbs_error(36)];
        };
        let u = KnotVector { knots: uknots.to_vec(), order: uorder as usize };
        let v = KnotVector { knots: vknots.to_vec(), order: vorder as usize };
        if u.count() * v.count() > MAX_CONTROL_POINTS {
            self.valid = false;
            return vec![Event::Error(GLU_OUT_OF_MEMORY)];
        }
        let (ss, ts) = (strides.0 as usize, strides.1 as usize);
        let ctrl = (0..u.count())
            .flat_map(|i| (0..v.count()).map(move |j| (i, j)))
            .map(|(i, j)| point(ctrl, i * ss + j * ts, t.dim))
            .collect();
        let map = SurfaceMap { ty: t, u, v, ctrl };
        let mut out = Vec::new();
        if !self.in_surface() {
            out.extend(self.begin_surface(view));
            self.surface = Some(Level::Implicit);
        }
        let implicit = self.surface == Some(Level::Implicit);
        if self.surface_maps.len() < MAX_MAPS {
            self.surface_maps.push(map);
        }
        if implicit {
            out.extend(self.end_surface(view));
        }
        out
    }

    /// gluEndSurface: draws the surface.
    pub fn end_surface(&mut self, view: &dyn Fn() -> View) -> Vec<Event> {
        let mut out = Vec::new();
        if self.in_trim {
            out.push(nurbs_error(12));
            out.extend(self.end_trim());
        }
        if !self.in_surface() {
            out.push(nurbs_error(13));
            return out;
        }
        self.surface = Some(Level::Out);
        let maps = std::mem::take(&mut self.surface_maps);
        let trims = std::mem::take(&mut self.trims);
        if !self.valid || maps.is_empty() {
            return out;
        }
        let v = self.view(view);
        out.extend(render::surface(&self.props, &v, &maps, &trims));
        out
    }

    /// The view to sample in: GL's (asked of `view`) under GLU_AUTO_LOAD_MATRIX, else the loaded matrices
    /// (GL_AUTO_NORMAL still read from GL).
    fn view(&self, view: &dyn Fn() -> View) -> View {
        let gl = view();
        if self.props.auto_load_matrix {
            gl
        } else {
            View { auto_normal: gl.auto_normal, ..self.loaded.unwrap_or_default() }
        }
    }
}
