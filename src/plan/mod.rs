//! Derived state: what the pipeline reads, rebuilt from the raw state by `Plan::build` when a dirty bit says so.
//!
//! Stages read only this, never raw GL enums, so that each per-state choice is made once per batch.

use crate::config::Precision;
use crate::framebuffer::{ColorStorage, Framebuffer};
pub mod fragment;
pub mod lighting;
pub mod slots;
pub mod texenv;
pub mod texgen;
pub mod texture;
pub mod texturing;

pub use crate::state::Dirty;
use crate::state::texture::TextureNames;
use crate::state::{Face, FrontFace, HintMode, PolygonMode, ShadeModel, State, matrix};
use crate::state::{MAX_CLIP_PLANES, MAX_POINT_LINE_SIZE};
pub use fragment::{
    AlphaPlan, BlendPlan, ColorOp, ColorOpKey, DepthPlan, FogPlan, FragKey, FragState, StencilPlan, TexKey,
};
use glam::{DMat4, DVec3, DVec4, Mat4, Vec3, Vec4};
use lighting::LightPlan;
pub use slots::Slots;
use std::sync::Arc;

/// Which faces are discarded before rasterization.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cull {
    /// GL_CULL_FACE disabled.
    None,
    /// Front faces culled.
    Front,
    /// Back faces culled.
    Back,
    /// GL_FRONT_AND_BACK: all polygons culled (points and lines still drawn).
    All,
}

/// The part of the vertex path computed in f64.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Precise {
    /// `Double`: window x, y and z all come from the f64 clip coordinates (`Precision::Double`). `Single`: only
    /// depth does (a 32-bit depth buffer, whose bits f32 could not fill); x and y keep Mesa's f32 bits.
    pub precision: Precision,
    /// clip64 = mvp · object in f64: P · MV of the f64 stacks under `Precision::Double`, else of the f32
    /// matrices, widened.
    pub mvp: DMat4,
    /// window = (clip / w) · vp_scale + vp_translate in f64, in the coordinates of `Plan::vp_scale`.
    pub vp_scale: DVec3,
    /// See `vp_scale`.
    pub vp_translate: DVec3,
}

/// The enabled user clip planes (glClipPlane, GL 1.5 §2.12) moved to clip coordinates, as Mesa's state tracker
/// hands them to gallium's draw module for fixed-function vertex processing: the eye-space plane times the inverse
/// of the projection (`_ClipUserPlane`), so that a vertex is kept where plane · clip ≥ 0.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct UserClip {
    /// Bit i: GL_CLIP_PLANE0 + i is enabled (0: no user clipping, the view volume alone).
    pub mask: u8,
    /// The planes in clip coordinates, in f32 (Mesa's bits).
    pub planes: [Vec4; MAX_CLIP_PLANES],
    /// The planes in f64, for the f64 clipper: from the f64 projection under `Precision::Double`, else `planes`
    /// widened.
    pub planes64: [DVec4; MAX_CLIP_PLANES],
}

/// Polygon offset (glPolygonOffset, GL 1.5 §3.5.5) as llvmpipe applies it: the offset of a polygon is
/// `units + factor · max(|∂z/∂x|, |∂z/∂y|)` in f32, with the slopes from its window-space plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OffsetPlan {
    /// glPolygonOffset's factor.
    pub factor: f32,
    /// glPolygonOffset's units times twice the minimum resolvable difference of the depth buffer, as llvmpipe's
    /// key holds it: (f32)(units · (1 / (2^bits − 1)) · 2), computed in f64 (a framebuffer without depth counts as
    /// 24 bits).
    pub units: f32,
    /// GL_POLYGON_OFFSET_FILL, _LINE, _POINT: which polygon modes are offset.
    pub modes: [bool; 3],
    /// The draw module applies it (llvmpipe's pipeline is on: an unfilled mode or a stipple): to the three window
    /// vertices of each clipped triangle, saturated, before the polygon mode. Otherwise llvmpipe's setup computes
    /// it for filled triangles and the fragment stage adds it to each fragment's depth before the depth clamp.
    pub per_vertex: bool,
}

impl OffsetPlan {
    /// Whether polygons drawn in `mode` are offset.
    #[inline]
    pub fn applies(&self, mode: PolygonMode) -> bool {
        self.modes[match mode {
            PolygonMode::Fill => 0,
            PolygonMode::Line => 1,
            PolygonMode::Point => 2,
        }]
    }
}

/// Line stipple (glLineStipple, GL 1.5 §3.4.2) as gallium's draw module applies it: lines are cut into the
/// segments the pattern draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LineStipple {
    /// The pattern, bit 0 first.
    pub pattern: u16,
    /// The repeat factor, 1 to 256.
    pub factor: u32,
    /// Lines are measured by their Euclidean length rather than their longer axis (the draw module's
    /// `line_rectangular`, which Mesa's state tracker sets for smooth lines).
    pub rectangular: bool,
}

/// The eye-space z of a vertex, as Mesa's fixed-function vertex program computes it for attenuated points and for
/// fog from depth: row 2 of the modelview · the object position, summed x, y, z, w from left to right (a DP4) in
/// f32; under `Precision::Double` from the f64 row and the position as given, rounded to f32 once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EyeZ {
    /// Row 2 of the modelview.
    pub row: Vec4,
    /// Row 2 of the f64 modelview under `Precision::Double` (None otherwise).
    pub row64: Option<DVec4>,
}

impl EyeZ {
    /// The rows of the state's modelview.
    fn of(state: &State) -> EyeZ {
        let m = &state.matrices.modelview;
        EyeZ { row: m.top().row(2), row64: m.top64().map(|t| t.row(2)) }
    }

    /// The eye z of `object`, in f32.
    #[inline(always)]
    pub fn at(&self, object: Vec4) -> f32 {
        let r = self.row;
        r.x * object.x + r.y * object.y + r.z * object.z + r.w * object.w
    }

    /// The eye z of `object` (the position as given) in f64, from `row64` (or `row` widened), rounded once.
    #[inline(always)]
    pub fn at64(&self, object: DVec4) -> f32 {
        let r = self.row64.unwrap_or(self.row.as_dvec4());
        (r.x * object.x + r.y * object.y + r.z * object.z + r.w * object.w) as f32
    }
}

/// Distance attenuation of points (glPointParameter, GL 1.4 §3.3) as Mesa's fixed-function vertex program computes
/// it (ffvertex_prog.c's `build_atten_pointsize`, in f32, no fused operations): with d = |eye z| (not the full eye
/// distance), derived size = min(max(size · 1/√|a + d·(d·c + b)|, min), max). Only built when the coefficients
/// are not (1, 0, 0). Under `Precision::Double` the eye z comes from the f64 modelview and the position as given,
/// as lighting's eye positions do, and the rest runs in f32 as the lighting equation does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointAttenuation {
    /// The eye z of a vertex.
    pub eye_z: EyeZ,
    /// GL_POINT_DISTANCE_ATTENUATION: a, b, c.
    pub coefficients: [f32; 3],
    /// glPointSize, unclamped.
    pub size: f32,
    /// GL_POINT_SIZE_MIN, raised to the smallest size llvmpipe draws (1).
    pub min: f32,
    /// GL_POINT_SIZE_MAX, lowered to the largest size llvmpipe draws (255).
    pub max: f32,
}

impl PointAttenuation {
    /// The derived size of a point at `object` (object coordinates).
    ///
    /// ```
    /// # use softgl::plan::{EyeZ, PointAttenuation};
    /// # use glam::Vec4;
    /// let a = PointAttenuation {
    ///     eye_z: EyeZ { row: Vec4::Z, row64: None },
    ///     coefficients: [0.0, 0.0, 1.0],
    ///     size: 16.0,
    ///     min: 1.0,
    ///     max: 255.0,
    /// };
    /// // 1/√(d²) = 1/d at d = |−4|.
    /// assert_eq!(a.size(Vec4::new(0.0, 0.0, -4.0, 1.0)), 4.0);
    /// assert_eq!(a.size(Vec4::new(0.0, 0.0, -32.0, 1.0)), 1.0); // clamped to the minimum
    /// ```
    #[inline]
    pub fn size(&self, object: Vec4) -> f32 {
        self.size_at(self.eye_z.at(object))
    }

    /// The derived size of a point at `object` (the position as given, in f64) under `Precision::Double`: its
    /// eye z from the f64 row (`EyeZ::at64`).
    ///
    /// ```
    /// # use softgl::plan::{EyeZ, PointAttenuation};
    /// # use glam::{DVec4, Vec4};
    /// // A point 1e9 + 4 in front of a camera 1e9 away: f32 positions could not tell it from 1e9.
    /// let row = DVec4::new(0.0, 0.0, 1.0, 1e9);
    /// let a = PointAttenuation {
    ///     eye_z: EyeZ { row: row.as_vec4(), row64: Some(row) },
    ///     coefficients: [0.0, 0.0, 1.0],
    ///     size: 16.0,
    ///     min: 1.0,
    ///     max: 255.0,
    /// };
    /// assert_eq!(a.size64(DVec4::new(0.0, 0.0, -1e9 - 4.0, 1.0)), 4.0);
    /// ```
    #[inline]
    pub fn size64(&self, object: DVec4) -> f32 {
        self.size_at(self.eye_z.at64(object))
    }

    /// The derived size at eye z `z`.
    #[inline]
    fn size_at(&self, z: f32) -> f32 {
        let d = z.abs();
        let [a, b, c] = self.coefficients;
        let q = d * (d * c + b) + a;
        // RSQ of the absolute value, as 1/sqrt (gallivm's rsqrt); then MUL, MAX and MIN as x86's maxps/minps order
        // them (a NaN size takes the minimum).
        let s = 1.0 / q.abs().sqrt() * self.size;
        let s = if s > self.min { s } else { self.min };
        if s < self.max { s } else { self.max }
    }
}

/// Everything the pipeline needs, derived from `State` and the framebuffer size.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// clip = mvp · object, with mvp = P · MV computed in f32 (Mesa's _ModelProjectMatrix).
    pub mvp: Mat4,
    /// The user clip planes (none enabled: `mask` 0).
    pub user_clip: UserClip,
    /// The f64 vertex path: under `Precision::Double`, or for depth alone with a 32-bit depth buffer (f32 would
    /// give 24 bits at best). None otherwise.
    pub precise: Option<Precise>,
    /// Window x, y, z = ndc · `vp_scale` + `vp_translate` (GL 1.5 §2.11.1) in llvmpipe's y-down window
    /// coordinates: scale = (w/2, −h/2, (f−n)/2), translate = (x + w/2, FBH − (y + h/2), n + (f−n)/2), in f32.
    pub vp_scale: Vec3,
    /// See `vp_scale`.
    pub vp_translate: Vec3,
    /// The pixel rectangle fragments may be written to: the framebuffer ∩ the scissor box (when enabled), as
    /// [x0, y0, x1, y1) in y-down pixel rows. (Clipping keeps triangles inside the viewport; wide lines and points
    /// may reach past it, as in Mesa.)
    pub bounds: [i32; 4],
    /// Face culling, resolved against glFrontFace.
    pub cull: Cull,
    /// Whether a counter-clockwise window-space polygon is front-facing.
    pub ccw_is_front: bool,
    /// glPolygonMode for [front, back].
    pub polygon_mode: [PolygonMode; 2],
    /// Flat shading: every fragment takes the provoking vertex's colour.
    pub flat: bool,
    /// Perspective-correct colour interpolation (false only for GL_PERSPECTIVE_CORRECTION_HINT = GL_FASTEST).
    pub perspective: bool,
    /// The per-fragment state: depth test and write, colour mask.
    pub frag: FragState,
    /// glPointSize clamped to [GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX] (Mesa's state tracker clamps it whenever the
    /// size is not per vertex; setup rounds it as llvmpipe does).
    pub point_size: f32,
    /// Distance attenuation of point sizes, when not the default: the vertices carry their derived size in slot
    /// `POINT_SIZE`, which replaces `point_size`.
    pub point_attenuation: Option<PointAttenuation>,
    /// GL_POINT_SMOOTH: points are drawn as gallium's draw module's antialiased points.
    pub point_smooth: bool,
    /// glLineWidth (setup rounds it to whole pixels).
    pub line_width: f32,
    /// GL_LINE_SMOOTH: lines are drawn as gallium's draw module's antialiased lines.
    pub line_smooth: bool,
    /// Lighting, when GL_LIGHTING is enabled.
    pub lighting: Option<Arc<LightPlan>>,
    /// Per-pixel lighting (GL_PHONG_WIN with lighting on): triangles carry interpolated eye positions and normals
    /// and the fragment stage evaluates the lighting equation.
    pub phong: bool,
    /// Back faces take the back colours (two-sided lighting that can see back faces).
    pub two_side: bool,
    /// The secondary colour is interpolated and added per fragment (lit with GL_SEPARATE_SPECULAR_COLOR).
    pub separate_specular: bool,
    /// Gallium's draw pipeline handles the primitives (an unfilled polygon mode, or two-sided lighting), which
    /// splits quads along v1-v3.
    pub draw_pipeline: bool,
    /// Polygon offset, when an offset mode is enabled.
    pub offset: Option<OffsetPlan>,
    /// Line stipple, when enabled.
    pub line_stipple: Option<LineStipple>,
    /// The attribute slots the batch's vertices carry through clipping, the viewport and setup (`slots`): the
    /// colour, the secondary colour when separate, the back colours for two-sided lighting, the fog coordinate,
    /// eye position and normal for per-pixel lighting.
    pub slots: Slots,
    /// GL_COLOR_SUM without lighting: the vertex stage puts the clamped current secondary colour (the batch's
    /// `VertexExtra::secondary`) in slot `SPEC`.
    pub color_sum: bool,
    /// Primitives carry the secondary colour's planes and add it per fragment: `separate_specular` or
    /// `color_sum`.
    pub secondary: bool,
    /// GL_FOG: how the vertex stage forms each vertex's fog coordinate (slot `FOG`).
    pub fog: Option<FogSource>,
    /// Texturing's vertex part: the coordinates of the units that texture, their slots (after the others, from
    /// `tex_base`), generation and matrices. None when no unit textures.
    pub texture: Option<texturing::TexturePlan>,
    /// Texturing's fragment part: the units' samplers and environments; the same as `frag.texture`.
    pub sampling: Option<texturing::TextureRef>,
    /// Where the first texturing unit's coordinates are: past the other live slots and those lighting writes.
    pub tex_base: usize,
    /// The slot count without texture coordinates.
    pub plain_slots: usize,
    /// The modelview matrix and Mesa's inverse of it, when a unit generates coordinates from eye
    /// positions or normals (glTexGen's GL_EYE_LINEAR, GL_SPHERE_MAP, GL_REFLECTION_MAP, GL_NORMAL_MAP).
    pub eye: Option<EyeTransform>,
}

/// The modelview transform of positions and normals, for texture coordinate generation (GL 1.5 §2.11.4), as
/// Mesa's fixed-function vertex program has them (`texgen::eye_normal`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EyeTransform {
    /// The modelview matrix.
    pub modelview: Mat4,
    /// Its inverse as Mesa computes it (`MatrixStack::current_inverse`; the identity when singular).
    pub inverse: Mat4,
    /// GL_NORMALIZE: eye normals are normalized.
    pub normalize: bool,
    /// GL_RESCALE_NORMAL's factor (1 when off): 1 / |the third row of the inverse's upper 3×3|.
    pub rescale: f32,
}

/// Where a vertex's fog coordinate comes from (GL_FOG_COORD_SRC), as Mesa's fixed-function vertex program
/// (`build_fog`, fog distance mode GL_EYE_PLANE_ABSOLUTE_NV) forms it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FogSource {
    /// GL_FRAGMENT_DEPTH: |eye z| (`EyeZ`).
    Depth(EyeZ),
    /// GL_FOG_COORD: |the vertex's glFogCoord| (`VertexExtra::fog`).
    Coord,
}

/// The fog coordinate's source for the state's GL_FOG_COORD_SRC and modelview.
fn fog_source(state: &State) -> FogSource {
    if state.fog.coord_src_is_coord { FogSource::Coord } else { FogSource::Depth(EyeZ::of(state)) }
}

/// The enabled user clip planes in clip coordinates: eye plane × P⁻¹, with Mesa's f32 inverse of the projection
/// as its analysis at the draw gives it (`MatrixStack::current_inverse`, the identity when singular) and
/// `_mesa_transform_vector`.
fn user_clip(state: &State) -> UserClip {
    let t = &state.transform;
    let mut u = UserClip::default();
    if !t.clip_plane_enabled.contains(&true) {
        return u;
    }
    let m = &state.matrices;
    let inv = m.projection.current_inverse();
    let inv64 = m.projection.top64().map(|p| if p.determinant() != 0.0 { p.inverse() } else { DMat4::IDENTITY });
    for (i, eye) in t.clip_planes.iter().enumerate() {
        if t.clip_plane_enabled[i] {
            u.mask |= 1 << i;
            u.planes[i] = Vec4::from_array(matrix::plane_times(*eye, &inv));
            u.planes64[i] = match inv64 {
                // The row vector times the matrix: its transpose times the column.
                Some(inv) => inv.transpose() * Vec4::from_array(*eye).as_dvec4(),
                None => u.planes[i].as_dvec4(),
            };
        }
    }
    u
}

impl Plan {
    /// The precision of the clip coordinates the clipper uses: Double only under `Precision::Double`.
    pub fn precision(&self) -> Precision {
        self.precise.map_or(Precision::Single, |p| p.precision)
    }

    /// Derives the plan from `state` for drawing into `fb` with the texture objects of `names`.
    pub fn build<C: ColorStorage>(state: &State, fb: &Framebuffer<C>, names: &TextureNames) -> Plan {
        let mut p = Plan {
            mvp: Mat4::IDENTITY,
            user_clip: UserClip::default(),
            precise: None,
            vp_scale: Vec3::ZERO,
            vp_translate: Vec3::ZERO,
            bounds: [0; 4],
            cull: Cull::None,
            ccw_is_front: true,
            polygon_mode: [PolygonMode::Fill; 2],
            flat: false,
            perspective: true,
            frag: FragState {
                depth: DepthPlan { func: None, write: false, max: 0, unorm32: false },
                color_mask: None,
                color_write: true,
                offset: false,
                stipple: None,
                smooth: false,
                stencil: None,
                alpha: None,
                color_op: None,
                fog: None,
                texture: None,
                count: None,
            },
            point_size: 1.0,
            point_attenuation: None,
            point_smooth: false,
            line_width: 1.0,
            line_smooth: false,
            lighting: None,
            phong: false,
            two_side: false,
            separate_specular: false,
            draw_pipeline: false,
            offset: None,
            line_stipple: None,
            slots: Slots::new(false, false, false, false, false),
            color_sum: false,
            secondary: false,
            fog: None,
            texture: None,
            sampling: None,
            tex_base: 1,
            plain_slots: 1,
            eye: None,
        };
        p.update(Dirty::ALL, state, fb, names);
        p
    }

    /// The generic attributes primitives carry for the fragment stage (fog and texture coordinates).
    pub fn generics(&self) -> crate::pipeline::setup::Generics {
        crate::pipeline::setup::Generics {
            fog: self.fog.is_some(),
            tex_base: self.tex_base as u8,
            tex: self.texture.as_ref().map_or(0, |t| t.units.len() as u8),
        }
    }

    /// Re-derives the parts of the plan that `dirty` names from `state`, keeping the others: the same plan as
    /// `build` when `dirty` covers every change since the plan was derived.
    pub fn update<C: ColorStorage>(&mut self, dirty: Dirty, state: &State, fb: &Framebuffer<C>, names: &TextureNames) {
        let m = &state.matrices;
        let vp = state.viewport.viewport;
        let [n, f] = state.viewport.depth_range;
        if dirty.any(Dirty::TRANSFORM | Dirty::VIEWPORT) {
            self.mvp = matrix::mul(m.projection.top(), m.modelview.top());
            let half_w = vp.width as f32 * 0.5;
            let half_h = vp.height as f32 * 0.5;
            let half_d = (f - n) * 0.5;
            let fb_h = fb.height() as f32;
            self.vp_scale = Vec3::new(half_w, -half_h, half_d);
            self.vp_translate = Vec3::new(vp.x as f32 + half_w, fb_h - (vp.y as f32 + half_h), n + half_d);
            let precise = match (m.projection.top64(), m.modelview.top64()) {
                (Some(p), Some(mv)) => Some((Precision::Double, *p * *mv)),
                _ => (fb.depth_bits() == 32 && !fb.llvmpipe_depth32())
                    .then(|| (Precision::Single, m.projection.top().as_dmat4() * m.modelview.top().as_dmat4())),
            };
            self.precise = precise.map(|(precision, mvp)| {
                let (n, f) = (n as f64, f as f64);
                let (hw, hh, hd) = (vp.width as f64 * 0.5, vp.height as f64 * 0.5, (f - n) * 0.5);
                Precise {
                    precision,
                    mvp,
                    vp_scale: DVec3::new(hw, -hh, hd),
                    vp_translate: DVec3::new(vp.x as f64 + hw, fb.height() as f64 - (vp.y as f64 + hh), n + hd),
                }
            });
        }
        if dirty.any(Dirty::TRANSFORM) {
            self.user_clip = user_clip(state);
        }
        if dirty.any(Dirty::SCISSOR) {
            // The framebuffer, cut to the scissor box, in y-down rows.
            let (w, h) = (fb.width() as i32, fb.height() as i32);
            self.bounds = [0, 0, w, h];
            if state.scissor.test {
                let s = state.scissor.scissor_box;
                let top = h.saturating_sub(s.y.saturating_add(s.height));
                self.bounds =
                    [s.x.max(0), top.max(0), s.x.saturating_add(s.width).min(w), h.saturating_sub(s.y).min(h)];
            }
        }
        if dirty.any(Dirty::LIGHTING) {
            self.lighting = LightPlan::build(state).map(Arc::new);
        } else if dirty.any(Dirty::TRANSFORM)
            && let Some(l) = &mut self.lighting
        {
            // A matrix command moves only the lighting plan's matrices: the lights are in eye space already.
            Arc::make_mut(l).set_modelview(state);
        }
        if dirty.any(Dirty::RASTER | Dirty::LIGHTING) {
            self.cull = if !state.polygon.cull_face {
                Cull::None
            } else {
                match state.polygon.cull_face_mode {
                    Face::Front => Cull::Front,
                    Face::Back => Cull::Back,
                    Face::FrontAndBack => Cull::All,
                }
            };
            let lighting = &self.lighting;
            self.phong = lighting.is_some() && state.lighting.shade_model == ShadeModel::Phong;
            // Mesa turns two-sided lighting off when back faces are culled.
            self.two_side =
                lighting.as_ref().is_some_and(|l| l.two_side) && !matches!(self.cull, Cull::Back | Cull::All);
            self.separate_specular = lighting.as_ref().is_some_and(|l| l.separate_specular);
            let unfilled = state.polygon.polygon_mode != [PolygonMode::Fill; 2];
            let poly = &state.polygon;
            // llvmpipe hands unfilled polygons, the polygon stipple and smooth points and lines to gallium's draw
            // module (`need_pipeline` in lp_state_rasterizer.c), which then applies the polygon offset too. (Mesa
            // 22.3's llvmpipe keeps offsetting filled triangles itself under the line stipple:
            // c_tests/offset_fill.c.)
            let lp_pipeline = unfilled || poly.stipple || state.point.smooth || state.line.smooth;
            let offset_on = poly.offset_fill || poly.offset_line || poly.offset_point;
            self.offset = offset_on.then(|| {
                let bits = match fb.depth_bits() {
                    0 => 24,
                    b => b,
                };
                let mrd = 1.0 / ((1u64 << bits) - 1) as f64;
                OffsetPlan {
                    factor: poly.offset_factor,
                    units: (poly.offset_units as f64 * mrd * 2.0) as f32,
                    modes: [poly.offset_fill, poly.offset_line, poly.offset_point],
                    per_vertex: lp_pipeline,
                }
            });
            self.line_stipple = state.line.stipple.then_some(LineStipple {
                pattern: state.line.stipple_pattern,
                factor: state.line.stipple_repeat as u32,
                rectangular: state.line.smooth,
            });
            // Triangles go through the draw module's stages for the polygon stipple, an offset it applies, and
            // two-sided lighting.
            self.draw_pipeline = unfilled || self.two_side || poly.stipple || (lp_pipeline && offset_on);
            let pt = &state.point;
            self.point_attenuation = (pt.distance_attenuation != [1.0, 0.0, 0.0]).then(|| PointAttenuation {
                eye_z: EyeZ::of(state),
                coefficients: pt.distance_attenuation,
                size: pt.size,
                min: if pt.size_min >= 1.0 { pt.size_min } else { 1.0 },
                max: if pt.size_max <= MAX_POINT_LINE_SIZE { pt.size_max } else { MAX_POINT_LINE_SIZE },
            });
            let attenuated = self.point_attenuation.is_some();
            self.color_sum = state.fog.color_sum && lighting.is_none();
            self.secondary = self.separate_specular || self.color_sum;
            self.fog = state.fog.enabled.then(|| fog_source(state));
            let fog = self.fog.is_some();
            self.slots = Slots::new(self.secondary, self.two_side, fog, self.phong, attenuated);
            self.plain_slots = self.slots.live;
            // The lighting stage writes the front and back colours whether or not they are live: texture
            // coordinates go past them.
            self.tex_base =
                if lighting.is_some() { self.slots.live.max(slots::BACK_SPEC + 1) } else { self.slots.live };
            self.ccw_is_front = state.polygon.front_face == FrontFace::CounterClockwise;
            self.polygon_mode = state.polygon.polygon_mode;
            self.flat = state.lighting.shade_model == ShadeModel::Flat;
            self.perspective = state.hint.perspective_correction != HintMode::Fastest;
            // Mesa's CLAMP(size, min, max): the minimum wins when the two cross.
            self.point_size = if pt.size < pt.size_min {
                pt.size_min
            } else if pt.size > pt.size_max {
                pt.size_max
            } else {
                pt.size
            };
            self.point_smooth = pt.smooth;
            self.line_width = state.line.width;
            self.line_smooth = state.line.smooth;
        }
        if dirty.any(Dirty::TRANSFORM)
            && !dirty.any(Dirty::RASTER | Dirty::LIGHTING)
            && let Some(a) = &mut self.point_attenuation
        {
            // A matrix command moves only the eye-z row.
            a.eye_z = EyeZ::of(state);
        }
        if dirty.any(Dirty::TRANSFORM) && !dirty.any(Dirty::RASTER | Dirty::LIGHTING) && self.fog.is_some() {
            self.fog = Some(fog_source(state));
        }
        if dirty.any(Dirty::TEXTURE) {
            self.sampling = texturing::TextureSampling::build(state, names).map(|t| texturing::TextureRef(Arc::new(t)));
            self.frag.texture = self.sampling.clone();
        }
        if dirty.any(Dirty::TEXTURE | Dirty::TRANSFORM | Dirty::RASTER | Dirty::LIGHTING) {
            self.texture = self.sampling.as_ref().map(|t| texturing::TexturePlan::build(state, t, self.tex_base));
            // GL_FEEDBACK writes unit 0's coordinates, which Mesa's fixed-function vertex program then always
            // outputs: generated as glTexGen says, without the texture matrix unless the unit textures.
            if state.select.mode == crate::state::select::RenderMode::Feedback
                && !self.texture.as_ref().is_some_and(|t| t.units.iter().any(|u| u.unit == 0))
            {
                let base = self.tex_base;
                let t = self.texture.get_or_insert_with(|| texturing::TexturePlan { base, units: Vec::new() });
                let texgen = Some(texgen::TexGenPlan::new(&state.texture.units[0].texgen)).filter(|g| g.active());
                t.units.push(texturing::UnitCoords { unit: 0, texgen, matrix: None });
            }
            let units = self.texture.as_ref().map_or(0, |t| t.units.len());
            self.slots.live = if units > 0 { self.tex_base + units } else { self.plain_slots };
            // Only the modes that read eye positions or normals need them (not GL_OBJECT_LINEAR).
            let reads_eye = |g: &texgen::TexGenPlan| g.needs_eye() || g.needs_normal();
            let eye_needed =
                self.texture.as_ref().is_some_and(|t| t.units.iter().any(|u| u.texgen.as_ref().is_some_and(reads_eye)));
            self.eye = eye_needed.then(|| {
                let mv = *state.matrices.modelview.top();
                let inverse = state.matrices.modelview.current_inverse();
                let rescale = lighting::rescale_factor(state.transform.rescale_normal, &glam::Mat3::from_mat4(inverse));
                EyeTransform { modelview: mv, inverse, normalize: state.transform.normalize, rescale }
            });
        }
        if dirty.any(Dirty::FRAGMENT | Dirty::RASTER) {
            let depth_on = state.depth.test && fb.depth_bits() > 0;
            // The polygon stipple in y-down rows: row j takes GL row (FBH − 1 − j) mod 32, as Mesa's state tracker
            // inverts the pattern for gallium's upper-left origin.
            let stipple = state.polygon.stipple.then(|| {
                let h = fb.height() as i64;
                std::array::from_fn(|k| state.polygon_stipple.pattern[((h - 1 - k as i64) & 31) as usize])
            });
            // glDrawBuffer(GL_NONE): fragments still test and write depth, but no colour is written.
            let mask = if state.color_buffer.draw_buffer.is_none() { [false; 4] } else { state.color_buffer.writemask };
            self.frag = FragState {
                depth: DepthPlan {
                    func: if depth_on { Some(state.depth.func) } else { None },
                    write: depth_on && state.depth.writemask,
                    max: fb.depth_max(),
                    unorm32: fb.depth_bits() == 32 && fb.llvmpipe_depth32(),
                },
                color_mask: if mask == [true; 4] { None } else { Some(mask) },
                color_write: mask.iter().any(|&b| b),
                offset: self.offset.is_some_and(|o| o.modes[0] && !o.per_vertex),
                stipple,
                smooth: state.point.smooth || state.line.smooth,
                stencil: (state.stencil.test && fb.stencil_bits() > 0).then(|| {
                    let st = &state.stencil;
                    StencilPlan {
                        func: st.func,
                        reference: st.reference_for(8) as u8,
                        value_mask: st.value_mask as u8,
                        write_mask: st.writemask as u8,
                        ops: [st.fail, st.depth_fail, st.depth_pass],
                    }
                }),
                alpha: fragment::alpha_plan(&state.color_buffer),
                color_op: fragment::color_op(&state.color_buffer),
                fog: state.fog.enabled.then(|| {
                    let f = &state.fog;
                    FogPlan::new(f.mode, f.density, f.start, f.end, f.color.truncate().to_array())
                }),
                texture: self.sampling.clone(),
                count: state.occlusion.clone(),
            };
        }
    }
}
