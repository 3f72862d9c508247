//! The fragment part of the plan (GL 1.5 §4.1): what the fragment stage does with a primitive's fragments, fixed
//! when the primitive is drawn (stencil test, depth test and write, colour mask, polygon offset and stipple of
//! filled triangles, the coverage of smooth points and lines, fog, the alpha test, blending and the logic op).

use crate::state::{BlendEquation, BlendFactor, ColorBufferAttrib, CompareFunc, FogMode, LogicOp, StencilOp};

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

    /// Whether any op can change a stored index (one is not GL_KEEP and the write mask has a bit): otherwise the
    /// stencil buffer is only read.
    #[inline(always)]
    pub fn writes(&self) -> bool {
        self.write_mask != 0 && self.ops.iter().any(|&o| o != StencilOp::Keep)
    }
}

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
    /// The 32-bit buffer stores llvmpipe's Z32_UNORM conversion of the f32 depth
    /// (`Framebuffer::llvmpipe_depth32`, headless GLUT's buffers): only the general kernel has it.
    pub unorm32: bool,
}

/// What the fragment stage does with a primitive's fragments: the per-fragment state in force when it was drawn.
#[derive(Clone, Debug, PartialEq)]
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
    /// The alpha test (GL_ALPHA_TEST); None when disabled or GL_ALWAYS.
    pub alpha: Option<AlphaPlan>,
    /// Blending or the logic op (which replaces it); None when the fragment's colour is written as it is (both
    /// disabled, or blending ONE, ZERO with GL_FUNC_ADD, or the logic op GL_COPY: the same bytes).
    pub color_op: Option<ColorOp>,
    /// Fog (GL_FOG): primitives carry the fog coordinate's plane (`Setup::vary`). None when disabled.
    pub fog: Option<FogPlan>,
    /// Texturing (GL 1.5 §3.8): the units' samplers and environments; primitives carry their coordinates' planes
    /// (`Setup::vary`). None when no unit textures.
    pub texture: Option<super::texturing::TextureRef>,
    /// The active occlusion query's counter (GL 1.5 §4.1.6.1), which the fragments that pass the depth and
    /// stencil tests add to (the general kernel counts them); None when no query is active.
    pub count: Option<crate::state::SampleCounter>,
}

/// The alpha test (GL 1.5 §4.1.4) as llvmpipe runs it with an 8-bit colour buffer: the fragment's alpha converted
/// to 8 bits as it is written, compared with the reference converted the same way.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AlphaPlan {
    /// The comparison (never GL_ALWAYS, which is no test).
    pub func: CompareFunc,
    /// rint(ref · 255), the clamped reference as a byte.
    pub reference: u8,
}

/// Blending (GL 1.5 §4.1.8) in llvmpipe's 8-bit arithmetic (`pipeline::blend`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BlendPlan {
    /// Source factors: colour, alpha.
    pub src: [BlendFactor; 2],
    /// Destination factors: colour, alpha.
    pub dst: [BlendFactor; 2],
    /// Equations: colour, alpha.
    pub eq: [BlendEquation; 2],
    /// The blend colour as bytes (rint(c · 255), as llvmpipe converts its constants), R in byte 0.
    pub color: [u8; 4],
}

impl BlendPlan {
    /// Whether this is glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) with GL_FUNC_ADD, the "over" blending
    /// that has a specialised kernel.
    pub fn is_src_alpha_over(&self) -> bool {
        self.src == [BlendFactor::SrcAlpha; 2]
            && self.dst == [BlendFactor::OneMinusSrcAlpha; 2]
            && self.eq == [BlendEquation::Add; 2]
    }
}

/// What is done with the fragment's colour and the stored one before the colour mask.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorOp {
    /// Blending (GL_BLEND without GL_COLOR_LOGIC_OP).
    Blend(BlendPlan),
    /// The logic op (GL_COLOR_LOGIC_OP), bitwise on the packed bytes.
    Logic(LogicOp),
}

/// The colour op part of the kernel key.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ColorOpKey {
    /// The colour is written as it is.
    Replace,
    /// Blending GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_FUNC_ADD (a specialised kernel).
    SrcAlphaOver,
    /// Any other blending or logic op (the general kernel).
    Other,
}

impl FragState {
    /// The key that selects the span function for this state.
    ///
    /// ```
    /// # use softgl::plan::{ColorOpKey, DepthPlan, FragState};
    /// # use softgl::CompareFunc;
    /// let f = FragState {
    ///     depth: DepthPlan { func: Some(CompareFunc::Less), write: true, max: 0xFF_FFFF, unorm32: false },
    ///     color_mask: None,
    ///     color_write: true,
    ///     offset: false,
    ///     stipple: None,
    ///     smooth: false,
    ///     stencil: None,
    ///     alpha: None,
    ///     color_op: None,
    ///     fog: None,
    ///     texture: None,
    ///     count: None,
    /// };
    /// let key = f.key();
    /// assert_eq!((key.depth, key.offset, key.stipple, key.smooth), (Some(CompareFunc::Less), false, false, false));
    /// assert_eq!((key.stencil, key.alpha, key.color_op, key.fog), (false, false, ColorOpKey::Replace, None));
    /// ```
    pub fn key(&self) -> FragKey {
        FragKey {
            depth: self.depth.func,
            offset: self.offset,
            stipple: self.stipple.is_some(),
            smooth: self.smooth,
            stencil: self.stencil.is_some(),
            alpha: self.alpha.is_some(),
            color_op: match &self.color_op {
                None => ColorOpKey::Replace,
                Some(ColorOp::Blend(b)) if b.is_src_alpha_over() => ColorOpKey::SrcAlphaOver,
                Some(_) => ColorOpKey::Other,
            },
            fog: self.fog.map(|f| f.mode),
            texture: self.texture.as_ref().map(|t| match &t.fast {
                Some(f) if f.mipmapped => TexKey::Mipmapped,
                Some(f) if f.filter == super::texture::Filter::Nearest => TexKey::Nearest,
                Some(_) => TexKey::Linear,
                None => TexKey::Other,
            }),
            count: self.count.is_some(),
            unorm32: self.depth.unorm32,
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
    /// The alpha test is on (kernels: the general one).
    pub alpha: bool,
    /// Blending or the logic op.
    pub color_op: ColorOpKey,
    /// The fog mode (None: no fog).
    pub fog: Option<FogMode>,
    /// How the units texture (None: no unit textures).
    pub texture: Option<TexKey>,
    /// An occlusion query counts the passing fragments (kernels: the general one).
    pub count: bool,
    /// The depth buffer takes llvmpipe's Z32_UNORM conversion (`DepthPlan::unorm32`; kernels: the general one,
    /// so that the specialised kernels carry no code for it).
    pub unorm32: bool,
}

/// The texturing part of the kernel key.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TexKey {
    /// One unit, the fast form (`texturing::FastTexture`) with GL_NEAREST: a specialised kernel.
    Nearest,
    /// The fast form with GL_LINEAR: a specialised kernel.
    Linear,
    /// The fast form with a mipmap filter: a specialised kernel (the LOD per quad).
    Mipmapped,
    /// Any other texturing (the general kernel).
    Other,
}

/// rint(clamp(v, 0, 1) · 255) in f32, ties to even, NaN → 0: how llvmpipe converts the alpha reference and the
/// blend colour (probed: 0.3 → 76, 0.5 → 128).
fn byte(v: f32) -> u8 {
    let v = if v > 0.0 { v.min(1.0) } else { 0.0 };
    (v * 255.0).round_ties_even() as u8
}

/// The alpha test of the colour-buffer state: None when disabled or GL_ALWAYS.
pub fn alpha_plan(cb: &ColorBufferAttrib) -> Option<AlphaPlan> {
    (cb.alpha_test && cb.alpha_func != CompareFunc::Always)
        .then(|| AlphaPlan { func: cb.alpha_func, reference: byte(cb.alpha_ref) })
}

/// Blending or the logic op of the colour-buffer state: the logic op when GL_COLOR_LOGIC_OP is on (it replaces
/// blending), blending when GL_BLEND is; None when either leaves the colour as it is (GL_COPY; ONE, ZERO with
/// GL_FUNC_ADD, whose 8-bit products are s·255 → s and d·0 → 0 exactly).
pub fn color_op(cb: &ColorBufferAttrib) -> Option<ColorOp> {
    use BlendFactor::{One, Zero};
    if cb.color_logic_op {
        return (cb.logic_op != LogicOp::Copy).then_some(ColorOp::Logic(cb.logic_op));
    }
    if !cb.blend {
        return None;
    }
    let f = cb.blend_func;
    let plan = BlendPlan {
        src: [f[0], f[2]],
        dst: [f[1], f[3]],
        eq: cb.blend_equation,
        color: cb.blend_color.to_array().map(byte),
    };
    let copies = plan.src == [One; 2] && plan.dst == [Zero; 2] && plan.eq == [BlendEquation::Add; 2];
    (!copies).then_some(ColorOp::Blend(plan))
}

#[cfg(test)]
mod tests {
    use super::StencilPlan;
    use crate::state::{CompareFunc, StencilOp};

    /// A plan that `writes` nothing leaves every stored index as it is under each of its ops, so that the
    /// fragment stage may skip writing the indices back; and one that writes changes some index.
    #[test]
    fn a_plan_that_writes_nothing_changes_no_index() {
        use StencilOp::*;
        let ops = [Keep, Zero, Replace, Incr, Decr, Invert, IncrWrap, DecrWrap];
        for (i, write_mask) in [0u8, 1, 0x80, 0xFF].into_iter().cycle().take(8 * 8 * 8 * 4).enumerate() {
            let st = StencilPlan {
                func: CompareFunc::Always,
                reference: 0x5A,
                value_mask: 0xFF,
                write_mask,
                ops: [ops[i / 4 % 8], ops[i / 32 % 8], ops[i / 256 % 8]],
            };
            let changes = (0..3).any(|k| (0..=255u8).any(|s| st.update(k, s) != s));
            assert_eq!(st.writes(), changes, "{st:?}");
        }
    }
}
