//! The fragment part of the plan (GL 1.5 §4.1): what the fragment stage does with a primitive's fragments, fixed
//! when the primitive is drawn (depth test and write, colour mask, polygon offset and stipple of filled triangles,
//! the coverage of smooth points and lines, fog).

use crate::state::{CompareFunc, FogMode};

/// The fog stage (GL 1.5 §3.10) as Mesa's fragment shader computes it from its optimized fog parameters
/// (`STATE_FOG_PARAMS_OPTIMIZED`): with c the interpolated fog coordinate (|c| per vertex), linear f = sat(fma(c, scale, bias))
/// (scale = −1/(end − start), or 1 when end = start; bias = end · −scale), exp f = sat(2^−(c · scale)) (scale =
/// density · log₂e), exp2 f = sat(2^−(c · scale)²) (scale = density / √ln 2); then each of R, G, B becomes
/// fma(f, colour, (1 − f) · fog colour). Alpha is left alone.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogPlan {
    /// GL_FOG_MODE.
    pub mode: FogMode,
    /// The factor's scale (see the type).
    pub scale: f32,
    /// The linear factor's bias.
    pub bias: f32,
    /// GL_FOG_COLOR's R, G, B, clamped.
    pub color: [f32; 3],
}

impl FogPlan {
    /// The plan for glFog's state: `mode`, `density`, `start`, `end` and the clamped `color`.
    ///
    /// ```
    /// # use softgl::plan::FogPlan;
    /// # use softgl::state::FogMode;
    /// let f = FogPlan::new(FogMode::Linear, 1.0, 2.0, 6.0, [0.5; 3]);
    /// assert_eq!((f.scale, f.bias), (-0.25, 1.5)); // f = (6 − c) / 4
    /// ```
    pub fn new(mode: FogMode, density: f32, start: f32, end: f32, color: [f32; 3]) -> FogPlan {
        let linear = if end == start { 1.0 } else { -1.0 / (end - start) };
        let scale = match mode {
            FogMode::Linear => linear,
            FogMode::Exp => (density as f64 * std::f64::consts::LOG2_E) as f32,
            FogMode::Exp2 => (density as f64 * 1.201_122_408_786_449_8) as f32,
        };
        FogPlan { mode, scale, bias: end * -linear, color }
    }
}

/// The depth stage: what the fragment stage does with depth.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DepthPlan {
    /// The comparison when the depth test is enabled and a depth buffer exists; None skips the test (and the
    /// depth write, GL 1.5 §4.1.5).
    pub func: Option<CompareFunc>,
    /// Whether passing fragments write depth (glDepthMask and the test enabled).
    pub write: bool,
    /// 2^bits - 1 of the depth buffer.
    pub max: u32,
}

/// What the fragment stage does with a primitive's fragments: the per-fragment state in force when it was drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FragState {
    /// Depth test and write.
    pub depth: DepthPlan,
    /// glColorMask; None when all four channels are written.
    pub color_mask: Option<[bool; 4]>,
    /// Whether any colour channel is written.
    pub color_write: bool,
    /// Filled triangles carry a polygon offset (`Setup::z_offset`) that is added to each fragment's depth, as
    /// llvmpipe's fragment shader adds it.
    pub offset: bool,
    /// The polygon stipple of filled triangles (GL_POLYGON_STIPPLE), by y-down row mod 32 (bit 31: column 0 mod
    /// 32); None when disabled.
    pub stipple: Option<[u32; 32]>,
    /// Points or lines are smooth: primitives may carry a coverage stage (`setup::Extra::Coverage`).
    pub smooth: bool,
    /// Fog (GL_FOG): primitives carry the fog coordinate's plane (`Setup::fog`). None when disabled.
    pub fog: Option<FogPlan>,
}

impl FragState {
    /// The key that selects the span function for this state.
    ///
    /// ```
    /// # use softgl::plan::{DepthPlan, FragKey, FragState};
    /// # use softgl::CompareFunc;
    /// let f = FragState {
    ///     depth: DepthPlan { func: Some(CompareFunc::Less), write: true, max: 0xFF_FFFF },
    ///     color_mask: None,
    ///     color_write: true,
    ///     offset: false,
    ///     stipple: None,
    ///     smooth: false,
    ///     fog: None,
    /// };
    /// let key = FragKey { depth: Some(CompareFunc::Less), offset: false, stipple: false, smooth: false, fog: None };
    /// assert_eq!(f.key(), key);
    /// ```
    pub fn key(&self) -> FragKey {
        FragKey {
            depth: self.depth.func,
            offset: self.offset,
            stipple: self.stipple.is_some(),
            smooth: self.smooth,
            fog: self.fog.map(|f| f.mode),
        }
    }
}

/// What selects the span function (as llvmpipe's fragment-shader variant key selects a compiled shader): the parts
/// of the fragment state that a specialised kernel compiles in as constants. The rasterizer looks the kernel up
/// once per run of primitives drawn with one state (`pipeline::fragment::kernel`), not per span; a key with no
/// specialised kernel takes the general one, which reads the same state at run time.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FragKey {
    /// The depth comparison (None: no depth test).
    pub depth: Option<CompareFunc>,
    /// Fragments' depths take the primitive's polygon offset.
    pub offset: bool,
    /// Filled triangles are stippled.
    pub stipple: bool,
    /// Smooth points or lines: fragments may take a coverage (kernels: the general one).
    pub smooth: bool,
    /// The fog mode (None: no fog).
    pub fog: Option<FogMode>,
}
