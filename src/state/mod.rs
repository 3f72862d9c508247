//! Raw GL state: exactly what glGet returns. Entry points in `context.rs` validate arguments and write here;
//! `plan.rs` derives what the pipeline reads.

pub mod lighting;
pub mod matrix;

use crate::enums::*;
use crate::error::gl_enum;
use glam::{Vec3, Vec4};

pub use lighting::Lighting;
pub use matrix::{Matrices, MatrixArg, MatrixMode};

gl_enum! {
    /// The primitive of glBegin (GL 1.5 §2.6.1).
    ///
    /// ```
    /// # use softgl::{GlError, Primitive, enums::GL_TRIANGLE_FAN};
    /// assert_eq!(Primitive::try_from(GL_TRIANGLE_FAN), Ok(Primitive::TriangleFan));
    /// assert_eq!(u32::from(Primitive::Polygon), 0x9);
    /// // GL 1.x has no primitive past GL_POLYGON.
    /// assert_eq!(Primitive::try_from(0xA), Err(GlError::InvalidEnum));
    /// ```
    Primitive {
        /// GL_POINTS
        Points = GL_POINTS,
        /// GL_LINES
        Lines = GL_LINES,
        /// GL_LINE_LOOP
        LineLoop = GL_LINE_LOOP,
        /// GL_LINE_STRIP
        LineStrip = GL_LINE_STRIP,
        /// GL_TRIANGLES
        Triangles = GL_TRIANGLES,
        /// GL_TRIANGLE_STRIP
        TriangleStrip = GL_TRIANGLE_STRIP,
        /// GL_TRIANGLE_FAN
        TriangleFan = GL_TRIANGLE_FAN,
        /// GL_QUADS
        Quads = GL_QUADS,
        /// GL_QUAD_STRIP
        QuadStrip = GL_QUAD_STRIP,
        /// GL_POLYGON
        Polygon = GL_POLYGON,
    }
}

gl_enum! {
    /// A depth comparison (glDepthFunc).
    ///
    /// ```
    /// # use softgl::{CompareFunc, GlError, enums::GL_LEQUAL};
    /// assert_eq!(CompareFunc::try_from(GL_LEQUAL), Ok(CompareFunc::LessEqual));
    /// assert_eq!(u32::from(CompareFunc::Always), 0x0207);
    /// assert_eq!(CompareFunc::try_from(0x0208), Err(GlError::InvalidEnum));
    /// ```
    CompareFunc {
        /// GL_NEVER
        Never = GL_NEVER,
        /// GL_LESS
        Less = GL_LESS,
        /// GL_EQUAL
        Equal = GL_EQUAL,
        /// GL_LEQUAL
        LessEqual = GL_LEQUAL,
        /// GL_GREATER
        Greater = GL_GREATER,
        /// GL_NOTEQUAL
        NotEqual = GL_NOTEQUAL,
        /// GL_GEQUAL
        GreaterEqual = GL_GEQUAL,
        /// GL_ALWAYS
        Always = GL_ALWAYS,
    }
}

impl CompareFunc {
    /// Whether a fragment with depth `incoming` passes against the stored depth `stored`.
    ///
    /// ```
    /// # use softgl::CompareFunc;
    /// assert!(CompareFunc::Less.passes(3, 4) && !CompareFunc::Less.passes(4, 4));
    /// assert!(CompareFunc::GreaterEqual.passes(4, 4));
    /// assert!(!CompareFunc::Never.passes(0, u32::MAX));
    /// ```
    #[inline]
    pub fn passes(self, incoming: u32, stored: u32) -> bool {
        match self {
            CompareFunc::Never => false,
            CompareFunc::Less => incoming < stored,
            CompareFunc::Equal => incoming == stored,
            CompareFunc::LessEqual => incoming <= stored,
            CompareFunc::Greater => incoming > stored,
            CompareFunc::NotEqual => incoming != stored,
            CompareFunc::GreaterEqual => incoming >= stored,
            CompareFunc::Always => true,
        }
    }
}

gl_enum! {
    /// A polygon face selector (glCullFace, glPolygonMode, glMaterial).
    ///
    /// ```
    /// # use softgl::{Face, GlError, enums::{GL_BACK, GL_FRONT_AND_BACK}};
    /// assert_eq!(Face::try_from(GL_BACK), Ok(Face::Back));
    /// assert_eq!(u32::from(Face::FrontAndBack), GL_FRONT_AND_BACK);
    /// assert_eq!(Face::try_from(0), Err(GlError::InvalidEnum));
    /// ```
    Face {
        /// GL_FRONT
        Front = GL_FRONT,
        /// GL_BACK
        Back = GL_BACK,
        /// GL_FRONT_AND_BACK
        FrontAndBack = GL_FRONT_AND_BACK,
    }
}

gl_enum! {
    /// The winding that makes a polygon front-facing (glFrontFace).
    ///
    /// ```
    /// # use softgl::{FrontFace, GlError, enums::GL_CW};
    /// assert_eq!(FrontFace::try_from(GL_CW), Ok(FrontFace::Clockwise));
    /// assert_eq!(u32::from(FrontFace::CounterClockwise), 0x0901);
    /// assert_eq!(FrontFace::try_from(0x0902), Err(GlError::InvalidEnum));
    /// ```
    FrontFace {
        /// GL_CW
        Clockwise = GL_CW,
        /// GL_CCW
        CounterClockwise = GL_CCW,
    }
}

gl_enum! {
    /// glShadeModel.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, ShadeModel, enums::{GL_FLAT, GL_SHADE_MODEL}};
    /// assert_eq!(ShadeModel::try_from(GL_FLAT), Ok(ShadeModel::Flat));
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.shade_model(ShadeModel::Phong).unwrap();
    /// let v = ctx.get(GL_SHADE_MODEL).unwrap().integers().next().unwrap();
    /// assert_eq!(v as u32, u32::from(ShadeModel::Phong));
    /// ```
    ShadeModel {
        /// GL_FLAT: the provoking vertex's colour for the whole primitive.
        Flat = GL_FLAT,
        /// GL_SMOOTH: colours interpolated across the primitive.
        Smooth = GL_SMOOTH,
        /// GL_PHONG_WIN (GL_WIN_phong_shading): with lighting, the normal and eye position are interpolated and
        /// the lighting equation is evaluated per fragment; without lighting, as GL_SMOOTH.
        Phong = GL_PHONG_WIN,
    }
}

gl_enum! {
    /// How polygons are rasterized (glPolygonMode).
    ///
    /// ```
    /// # use softgl::{GlError, PolygonMode, enums::GL_LINE};
    /// assert_eq!(PolygonMode::try_from(GL_LINE), Ok(PolygonMode::Line));
    /// assert_eq!(u32::from(PolygonMode::Fill), 0x1B02);
    /// assert_eq!(PolygonMode::try_from(0x1B03), Err(GlError::InvalidEnum));
    /// ```
    PolygonMode {
        /// GL_POINT: the vertices as points.
        Point = GL_POINT,
        /// GL_LINE: the boundary edges as lines.
        Line = GL_LINE,
        /// GL_FILL: the interior.
        Fill = GL_FILL,
    }
}

gl_enum! {
    /// The target of glHint.
    ///
    /// ```
    /// # use softgl::{GlError, HintTarget, enums::GL_FOG_HINT};
    /// assert_eq!(HintTarget::try_from(GL_FOG_HINT), Ok(HintTarget::Fog));
    /// assert_eq!(u32::from(HintTarget::PerspectiveCorrection), 0x0C50);
    /// assert_eq!(HintTarget::try_from(0x0C49), Err(GlError::InvalidEnum));
    /// ```
    HintTarget {
        /// GL_PERSPECTIVE_CORRECTION_HINT
        PerspectiveCorrection = GL_PERSPECTIVE_CORRECTION_HINT,
        /// GL_POINT_SMOOTH_HINT
        PointSmooth = GL_POINT_SMOOTH_HINT,
        /// GL_LINE_SMOOTH_HINT
        LineSmooth = GL_LINE_SMOOTH_HINT,
        /// GL_POLYGON_SMOOTH_HINT
        PolygonSmooth = GL_POLYGON_SMOOTH_HINT,
        /// GL_FOG_HINT
        Fog = GL_FOG_HINT,
        /// GL_PHONG_HINT_WIN (stored; softgl always evaluates the full equation per fragment)
        Phong = GL_PHONG_HINT_WIN,
    }
}

gl_enum! {
    /// The value of a hint.
    ///
    /// ```
    /// # use softgl::{GlError, HintMode, enums::GL_DONT_CARE};
    /// assert_eq!(HintMode::try_from(GL_DONT_CARE), Ok(HintMode::DontCare));
    /// assert_eq!(u32::from(HintMode::Nicest), 0x1102);
    /// assert_eq!(HintMode::try_from(0x1103), Err(GlError::InvalidEnum));
    /// ```
    HintMode {
        /// GL_FASTEST
        Fastest = GL_FASTEST,
        /// GL_NICEST
        Nicest = GL_NICEST,
        /// GL_DONT_CARE
        DontCare = GL_DONT_CARE,
    }
}

/// A capability of glEnable / glDisable / glIsEnabled that softgl keeps.
///
/// ```
/// # use softgl::{Capability, GlError, enums::{GL_DEPTH_TEST, GL_LIGHT0}};
/// assert_eq!(Capability::try_from(GL_LIGHT0 + 2), Ok(Capability::Light(2)));
/// assert_eq!(u32::from(Capability::DepthTest), GL_DEPTH_TEST);
/// // GL_MAX_LIGHTS is 8: GL_LIGHT0 + 8 is not a capability.
/// assert_eq!(Capability::try_from(GL_LIGHT0 + 8), Err(GlError::InvalidEnum));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Capability {
    /// GL_DEPTH_TEST
    DepthTest,
    /// GL_CULL_FACE
    CullFace,
    /// GL_NORMALIZE
    Normalize,
    /// GL_RESCALE_NORMAL
    RescaleNormal,
    /// GL_DITHER (stored; softgl never dithers, as Mesa's llvmpipe)
    Dither,
    /// GL_SCISSOR_TEST
    ScissorTest,
    /// GL_LIGHTING
    Lighting,
    /// GL_LIGHT0 + i, i < GL_MAX_LIGHTS
    Light(u8),
    /// GL_COLOR_MATERIAL
    ColorMaterial,
}

impl TryFrom<u32> for Capability {
    type Error = crate::GlError;
    fn try_from(v: u32) -> Result<Self, Self::Error> {
        Ok(match v {
            GL_DEPTH_TEST => Capability::DepthTest,
            GL_CULL_FACE => Capability::CullFace,
            GL_NORMALIZE => Capability::Normalize,
            GL_RESCALE_NORMAL => Capability::RescaleNormal,
            GL_DITHER => Capability::Dither,
            GL_SCISSOR_TEST => Capability::ScissorTest,
            GL_LIGHTING => Capability::Lighting,
            GL_COLOR_MATERIAL => Capability::ColorMaterial,
            l if (GL_LIGHT0..GL_LIGHT0 + lighting::MAX_LIGHTS as u32).contains(&l) => {
                Capability::Light((l - GL_LIGHT0) as u8)
            }
            _ => return Err(crate::GlError::InvalidEnum),
        })
    }
}

impl From<Capability> for u32 {
    fn from(c: Capability) -> u32 {
        match c {
            Capability::DepthTest => GL_DEPTH_TEST,
            Capability::CullFace => GL_CULL_FACE,
            Capability::Normalize => GL_NORMALIZE,
            Capability::RescaleNormal => GL_RESCALE_NORMAL,
            Capability::Dither => GL_DITHER,
            Capability::ScissorTest => GL_SCISSOR_TEST,
            Capability::Lighting => GL_LIGHTING,
            Capability::Light(i) => GL_LIGHT0 + i as u32,
            Capability::ColorMaterial => GL_COLOR_MATERIAL,
        }
    }
}

/// The buffers glClear clears: any union of `COLOR`, `DEPTH`, `STENCIL` and `ACCUM`.
///
/// ```
/// # use softgl::{ClearMask, GlError, enums::{GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT}};
/// let both = ClearMask::try_from(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
/// assert_eq!(both, ClearMask::COLOR | ClearMask::DEPTH);
/// assert_eq!(ClearMask::try_from(0x1), Err(GlError::InvalidValue)); // not a buffer bit
/// ```
///
/// # Guarantees
/// Only the four buffer bits are ever set (`TryFrom<u32>` rejects others with GL_INVALID_VALUE).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct ClearMask(u32);

impl ClearMask {
    /// GL_COLOR_BUFFER_BIT.
    pub const COLOR: ClearMask = ClearMask(GL_COLOR_BUFFER_BIT);
    /// GL_DEPTH_BUFFER_BIT.
    pub const DEPTH: ClearMask = ClearMask(GL_DEPTH_BUFFER_BIT);
    /// GL_STENCIL_BUFFER_BIT (accepted; softgl has no stencil buffer yet).
    pub const STENCIL: ClearMask = ClearMask(GL_STENCIL_BUFFER_BIT);
    /// GL_ACCUM_BUFFER_BIT (accepted; softgl has no accumulation buffer yet).
    pub const ACCUM: ClearMask = ClearMask(GL_ACCUM_BUFFER_BIT);

    /// Whether every bit of `other` is set.
    ///
    /// ```
    /// # use softgl::ClearMask;
    /// let mask = ClearMask::COLOR | ClearMask::DEPTH;
    /// assert!(mask.contains(ClearMask::DEPTH));
    /// assert!(!ClearMask::COLOR.contains(mask));
    /// assert!(mask.contains(ClearMask::default())); // the empty mask
    /// ```
    pub fn contains(self, other: ClearMask) -> bool {
        self.0 & other.0 == other.0
    }
}

impl std::ops::BitOr for ClearMask {
    type Output = ClearMask;
    fn bitor(self, rhs: ClearMask) -> ClearMask {
        ClearMask(self.0 | rhs.0)
    }
}

impl TryFrom<u32> for ClearMask {
    type Error = crate::GlError;
    fn try_from(v: u32) -> Result<Self, Self::Error> {
        let all = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
        if v & !all != 0 { Err(crate::GlError::InvalidValue) } else { Ok(ClearMask(v)) }
    }
}

/// The viewport (glViewport), already clamped as Mesa clamps it.
///
/// ```
/// # use softgl::state::Viewport;
/// # use softgl::{Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 6);
/// assert_eq!(ctx.state().viewport, Viewport { x: 0, y: 0, width: 8, height: 6 });
/// ctx.viewport(2, 2, 20_000, 4).unwrap();
/// assert_eq!(ctx.state().viewport.width, 16384); // GL_MAX_VIEWPORT_DIMS
/// ```
///
/// # Guarantees
/// `-32768 <= x, y <= 32767` and `0 <= width, height <= 16384`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Viewport {
    /// Left edge in window pixels.
    pub x: i32,
    /// Bottom edge in window pixels.
    pub y: i32,
    /// Width in pixels.
    pub width: i32,
    /// Height in pixels.
    pub height: i32,
}

/// GL_MAX_VIEWPORT_DIMS (both dimensions).
pub const MAX_VIEWPORT_DIM: i32 = 16384;
/// The largest window size a context accepts (OSMesa's MAX_WIDTH / MAX_HEIGHT).
pub const MAX_FRAMEBUFFER_DIM: i32 = 16384;

impl Viewport {
    /// A viewport clamped by Mesa's rules: position to [-32768, 32767], size to [0, 16384].
    ///
    /// ```
    /// # use softgl::{GlError, state::Viewport};
    /// let v = Viewport::new(-40_000, 5, 20_000, 10).unwrap();
    /// assert_eq!(v, Viewport { x: -32768, y: 5, width: 16384, height: 10 });
    /// assert_eq!(Viewport::new(0, 0, 8, -1), Err(GlError::InvalidValue));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE when `width` or `height` is negative.
    pub fn new(x: i32, y: i32, width: i32, height: i32) -> Result<Self, crate::GlError> {
        if width < 0 || height < 0 {
            return Err(crate::GlError::InvalidValue);
        }
        Ok(Viewport {
            x: x.clamp(-32768, 32767),
            y: y.clamp(-32768, 32767),
            width: width.min(MAX_VIEWPORT_DIM),
            height: height.min(MAX_VIEWPORT_DIM),
        })
    }
}

/// Pixel storage modes of glPixelStore for one direction (pack or unpack).
///
/// ```
/// # use softgl::state::PixelStore;
/// # use softgl::{Context, ContextConfig, enums::GL_UNPACK_SKIP_ROWS};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// assert_eq!(ctx.state().pack, PixelStore::default());
/// assert_eq!(ctx.state().pack.alignment, 4);
/// ctx.pixel_store(GL_UNPACK_SKIP_ROWS, 3).unwrap();
/// assert_eq!(ctx.state().unpack.skip_rows, 3);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelStore {
    /// GL_*_ALIGNMENT: 1, 2, 4 or 8.
    pub alignment: i32,
    /// GL_*_ROW_LENGTH: 0 means the image width.
    pub row_length: i32,
    /// GL_*_SKIP_PIXELS.
    pub skip_pixels: i32,
    /// GL_*_SKIP_ROWS.
    pub skip_rows: i32,
    /// GL_*_SWAP_BYTES.
    pub swap_bytes: bool,
    /// GL_*_LSB_FIRST.
    pub lsb_first: bool,
}

impl Default for PixelStore {
    fn default() -> Self {
        PixelStore { alignment: 4, row_length: 0, skip_pixels: 0, skip_rows: 0, swap_bytes: false, lsb_first: false }
    }
}

/// The scissor box (glScissor).
///
/// ```
/// # use softgl::state::Scissor;
/// # use softgl::{Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// assert_eq!(ctx.state().scissor, Scissor { x: 0, y: 0, width: 8, height: 8 });
/// ctx.scissor(-2, 1, 3, 4).unwrap(); // stored as given; glClear clips it
/// assert_eq!(ctx.state().scissor, Scissor { x: -2, y: 1, width: 3, height: 4 });
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Scissor {
    /// Left edge.
    pub x: i32,
    /// Bottom edge.
    pub y: i32,
    /// Width.
    pub width: i32,
    /// Height.
    pub height: i32,
}

/// Enabled capabilities.
///
/// ```
/// # use softgl::state::Enables;
/// # use softgl::{Capability, Context, ContextConfig};
/// let e = Enables::default();
/// assert!(e.dither && !e.depth_test && !e.scissor_test);
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.set_enabled(Capability::CullFace, true).unwrap();
/// assert!(ctx.state().enables.cull_face);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Enables {
    /// GL_DEPTH_TEST
    pub depth_test: bool,
    /// GL_CULL_FACE
    pub cull_face: bool,
    /// GL_NORMALIZE
    pub normalize: bool,
    /// GL_RESCALE_NORMAL
    pub rescale_normal: bool,
    /// GL_DITHER (default on)
    pub dither: bool,
    /// GL_SCISSOR_TEST
    pub scissor_test: bool,
}

impl Default for Enables {
    fn default() -> Self {
        Enables {
            depth_test: false,
            cull_face: false,
            normalize: false,
            rescale_normal: false,
            dither: true,
            scissor_test: false,
        }
    }
}

/// Hints (glHint). softgl reads only the perspective-correction hint.
///
/// ```
/// # use softgl::state::Hints;
/// # use softgl::{Context, ContextConfig, HintMode, HintTarget};
/// assert_eq!(Hints::default().fog, HintMode::DontCare);
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.hint(HintTarget::Fog, HintMode::Fastest).unwrap();
/// assert_eq!(ctx.state().hints.fog, HintMode::Fastest);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Hints {
    /// GL_PERSPECTIVE_CORRECTION_HINT
    pub perspective_correction: HintMode,
    /// GL_POINT_SMOOTH_HINT
    pub point_smooth: HintMode,
    /// GL_LINE_SMOOTH_HINT
    pub line_smooth: HintMode,
    /// GL_POLYGON_SMOOTH_HINT
    pub polygon_smooth: HintMode,
    /// GL_FOG_HINT
    pub fog: HintMode,
    /// GL_PHONG_HINT_WIN
    pub phong: HintMode,
}

impl Default for Hints {
    fn default() -> Self {
        let d = HintMode::DontCare;
        Hints { perspective_correction: d, point_smooth: d, line_smooth: d, polygon_smooth: d, fog: d, phong: d }
    }
}

impl Hints {
    /// The hint for `target`.
    ///
    /// ```
    /// # use softgl::state::Hints;
    /// # use softgl::{HintMode, HintTarget};
    /// let mut h = Hints::default();
    /// *h.get_mut(HintTarget::LineSmooth) = HintMode::Nicest;
    /// assert_eq!(h.line_smooth, HintMode::Nicest);
    /// assert_eq!(h.point_smooth, HintMode::DontCare);
    /// ```
    pub fn get_mut(&mut self, target: HintTarget) -> &mut HintMode {
        match target {
            HintTarget::PerspectiveCorrection => &mut self.perspective_correction,
            HintTarget::PointSmooth => &mut self.point_smooth,
            HintTarget::LineSmooth => &mut self.line_smooth,
            HintTarget::PolygonSmooth => &mut self.polygon_smooth,
            HintTarget::Fog => &mut self.fog,
            HintTarget::Phong => &mut self.phong,
        }
    }
}

/// The current vertex attributes (GL 1.5 §2.7).
///
/// ```
/// # use glam::{Vec3, Vec4};
/// # use softgl::state::Current;
/// # use softgl::{Context, ContextConfig};
/// assert_eq!(Current::default(), Current { color: Vec4::ONE, normal: Vec3::Z });
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.normal(Vec3::new(0.0, 2.0, 0.0));
/// assert_eq!(ctx.state().current.normal, Vec3::new(0.0, 2.0, 0.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Current {
    /// GL_CURRENT_COLOR, unclamped as given.
    pub color: Vec4,
    /// GL_CURRENT_NORMAL, unnormalized as given.
    pub normal: Vec3,
}

impl Default for Current {
    fn default() -> Self {
        Current { color: Vec4::ONE, normal: Vec3::Z }
    }
}

/// All raw state of a context that glGet can return.
///
/// ```
/// # use softgl::state::State;
/// # use softgl::{Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.depth_mask(false).unwrap();
/// let s: &State = ctx.state();
/// assert!(!s.depth_mask && s.color_mask == [true; 4]);
/// assert_eq!((s.clear_depth, s.point_size), (1.0, 1.0));
/// ```
#[derive(Clone, Debug)]
pub struct State {
    /// Matrix stacks and mode.
    pub matrices: Matrices,
    /// glViewport.
    pub viewport: Viewport,
    /// glDepthRange, clamped to [0, 1] (NaN stored as 0) and kept in f32, as Mesa keeps it.
    pub depth_range: [f32; 2],
    /// glScissor.
    pub scissor: Scissor,
    /// glClearColor, clamped to [0, 1].
    pub clear_color: Vec4,
    /// glClearDepth, clamped to [0, 1].
    pub clear_depth: f64,
    /// glEnable flags.
    pub enables: Enables,
    /// glDepthFunc.
    pub depth_func: CompareFunc,
    /// glDepthMask.
    pub depth_mask: bool,
    /// glColorMask (r, g, b, a).
    pub color_mask: [bool; 4],
    /// glCullFace.
    pub cull_face: Face,
    /// glFrontFace.
    pub front_face: FrontFace,
    /// glShadeModel.
    pub shade_model: ShadeModel,
    /// glPolygonMode, [front, back].
    pub polygon_mode: [PolygonMode; 2],
    /// glPointSize.
    pub point_size: f32,
    /// glLineWidth.
    pub line_width: f32,
    /// glHint.
    pub hints: Hints,
    /// Current vertex attributes.
    pub current: Current,
    /// glPixelStore pack modes.
    pub pack: PixelStore,
    /// glPixelStore unpack modes.
    pub unpack: PixelStore,
    /// Lights, light model, materials, colour material.
    pub lighting: Lighting,
}

impl State {
    /// The initial state for a window of `width` x `height` (viewport and scissor cover it).
    ///
    /// ```
    /// # use softgl::state::State;
    /// # use softgl::{CompareFunc, MatrixMode};
    /// let s = State::new(40, 30);
    /// assert_eq!((s.viewport.width, s.scissor.height), (40, 30));
    /// assert_eq!((s.depth_func, s.matrices.mode), (CompareFunc::Less, MatrixMode::ModelView));
    /// assert_eq!(s.depth_range, [0.0, 1.0]);
    /// ```
    pub fn new(width: i32, height: i32) -> Self {
        State {
            matrices: Matrices::default(),
            viewport: Viewport { x: 0, y: 0, width, height },
            depth_range: [0.0, 1.0],
            scissor: Scissor { x: 0, y: 0, width, height },
            clear_color: Vec4::ZERO,
            clear_depth: 1.0,
            enables: Enables::default(),
            depth_func: CompareFunc::Less,
            depth_mask: true,
            color_mask: [true; 4],
            cull_face: Face::Back,
            front_face: FrontFace::CounterClockwise,
            shade_model: ShadeModel::Smooth,
            polygon_mode: [PolygonMode::Fill; 2],
            point_size: 1.0,
            line_width: 1.0,
            hints: Hints::default(),
            current: Current::default(),
            pack: PixelStore::default(),
            unpack: PixelStore::default(),
            lighting: Lighting::default(),
        }
    }

    /// The flag behind `cap`; None for a light past GL_MAX_LIGHTS (GL_INVALID_ENUM for the caller).
    ///
    /// ```
    /// # use softgl::{Capability, state::State};
    /// let mut s = State::new(8, 8);
    /// *s.enable_flag(Capability::Light(7)).unwrap() = true;
    /// assert!(s.lighting.lights[7].enabled);
    /// *s.enable_flag(Capability::Dither).unwrap() = false;
    /// assert!(!s.enables.dither);
    /// assert!(s.enable_flag(Capability::Light(8)).is_none());
    /// ```
    pub fn enable_flag(&mut self, cap: Capability) -> Option<&mut bool> {
        let e = &mut self.enables;
        Some(match cap {
            Capability::DepthTest => &mut e.depth_test,
            Capability::CullFace => &mut e.cull_face,
            Capability::Normalize => &mut e.normalize,
            Capability::RescaleNormal => &mut e.rescale_normal,
            Capability::Dither => &mut e.dither,
            Capability::ScissorTest => &mut e.scissor_test,
            Capability::Lighting => &mut self.lighting.enabled,
            Capability::Light(i) => &mut self.lighting.lights.get_mut(i as usize)?.enabled,
            Capability::ColorMaterial => &mut self.lighting.color_material.enabled,
        })
    }

    /// Whether `cap` is enabled; None for a light past GL_MAX_LIGHTS.
    ///
    /// ```
    /// # use softgl::{Capability, state::State};
    /// let mut s = State::new(8, 8);
    /// assert!(s.is_enabled(Capability::Dither) == Some(true) && s.is_enabled(Capability::Lighting) == Some(false));
    /// s.lighting.color_material.enabled = true;
    /// assert_eq!(s.is_enabled(Capability::ColorMaterial), Some(true));
    /// assert_eq!(s.is_enabled(Capability::Light(200)), None);
    /// ```
    pub fn is_enabled(&self, cap: Capability) -> Option<bool> {
        let e = &self.enables;
        Some(match cap {
            Capability::DepthTest => e.depth_test,
            Capability::CullFace => e.cull_face,
            Capability::Normalize => e.normalize,
            Capability::RescaleNormal => e.rescale_normal,
            Capability::Dither => e.dither,
            Capability::ScissorTest => e.scissor_test,
            Capability::Lighting => self.lighting.enabled,
            Capability::Light(i) => self.lighting.lights.get(i as usize)?.enabled,
            Capability::ColorMaterial => self.lighting.color_material.enabled,
        })
    }
}
