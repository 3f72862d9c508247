//! The fragment part of the plan (GL 1.5 §4.1): what the fragment stage does with a primitive's fragments, fixed
//! when the primitive is drawn (stencil test, depth test and write, colour mask, polygon offset and stipple of
//! filled triangles, the coverage of smooth points and lines).

use crate::state::{CompareFunc, StencilOp};

/// The stencil stage (GL 1.5 §4.1.5), present when the test is enabled and a stencil buffer exists: a fragment
/// passes when (reference & value_mask) func (stored & value_mask); the stored index then takes `ops[0]` (the
/// stencil test failed), `ops[1]` (it passed, the depth test failed) or `ops[2]` (both passed, or no depth
/// test), in the bits of `write_mask`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilPlan {
    /// The comparison.
    pub func: CompareFunc,
    /// The reference clamped to [0, 255].
    pub reference: u8,
    /// The low 8 bits of glStencilFunc's mask.
    pub value_mask: u8,
    /// The low 8 bits of glStencilMask.
    pub write_mask: u8,
    /// glStencilOp's fail, depth-fail and depth-pass ops.
    pub ops: [StencilOp; 3],
}

impl StencilPlan {
    /// Whether a fragment passes against the stored index.
    #[inline(always)]
    pub fn passes(&self, stored: u8) -> bool {
        let m = self.value_mask;
        self.func.passes((self.reference & m) as u32, (stored & m) as u32)
    }

    /// The stored index after op `k` (0: stencil fail, 1: depth fail, 2: pass), in the bits of the write mask.
    #[inline(always)]
    pub fn update(&self, k: usize, stored: u8) -> u8 {
        let new = self.ops[k].apply(stored, self.reference);
        (new & self.write_mask) | (stored & !self.write_mask)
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
    /// The stencil test; None when disabled or without a stencil buffer (fragments then pass it, GL 1.5 §4.1.5).
    pub stencil: Option<StencilPlan>,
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
    ///     stencil: None,
    /// };
    /// let key = f.key();
    /// assert_eq!(key, FragKey { depth: Some(CompareFunc::Less), offset: false, stipple: false, smooth: false, stencil: false });
    /// ```
    pub fn key(&self) -> FragKey {
        FragKey {
            depth: self.depth.func,
            offset: self.offset,
            stipple: self.stipple.is_some(),
            smooth: self.smooth,
            stencil: self.stencil.is_some(),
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
    /// The stencil test runs (its state read at run time).
    pub stencil: bool,
}
