//! The fragment part of the plan (GL 1.5 §4.1): what the fragment stage does with a primitive's fragments, fixed
//! when the primitive is drawn (depth test and write, colour mask, polygon offset and stipple of filled triangles,
//! the coverage of smooth points and lines).

use crate::state::CompareFunc;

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
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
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
    /// };
    /// assert_eq!(f.key(), FragKey { depth: Some(CompareFunc::Less), offset: false, stipple: false, smooth: false });
    /// ```
    pub fn key(&self) -> FragKey {
        FragKey { depth: self.depth.func, offset: self.offset, stipple: self.stipple.is_some(), smooth: self.smooth }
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
}
