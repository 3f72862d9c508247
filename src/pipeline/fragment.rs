//! Per-fragment operations (GL 1.5 §4.1): colour sum and fog (§3.9, §3.10), alpha test, stencil test and ops,
//! depth test, depth write, blending or logic op, colour mask, and the conversion of colours to the 8-bit
//! framebuffer (the alpha test's, blending's and the logic op's arithmetic is in `blend.rs`).
//!
//! Fog is computed per fragment, as Mesa's fragment shader does: the fog coordinate is interpolated (`setup::Varyings`),
//! then the factor and the blend follow `FogPlan` in f32 with llvmpipe's fused multiply-adds; 2^x is the f64
//! exp2 rounded to f32 (llvmpipe's polynomial approximation may differ from it by an ulp).
//!
//! Colour conversion is Mesa's: rint(clamp(c, 0, 1)·255) in f32, ties to even, NaN to 0. Depth is window z clamped
//! to [0, 1], scaled to the buffer's range in f32 and rounded to nearest even, as llvmpipe stores it.

use super::saturate;
use super::setup::{Extra, PixelData, Setup, Varyings};
use crate::enums::{GL_ALWAYS, GL_EQUAL, GL_GEQUAL, GL_GREATER, GL_LEQUAL, GL_LESS, GL_NOTEQUAL};
pub use crate::plan::fragment::{ColorOpKey, FragKey, FragState, TexKey};
use crate::plan::texturing::{ChannelOp, FastTexture, TextureRef, TextureSampling};
use crate::state::texture::MAX_TEXTURE_UNITS;
use crate::state::{CompareFunc, FogMode};
use glam::Vec4;

/// A horizontal band of the framebuffer, rows [j0, j1) in y-down terms, that one thread owns while it
/// rasterizes: its colour and depth pixels (memory keeps GL's bottom-up row order, so row j1 − 1 comes first).
pub struct Band<'a> {
    /// RGBA pixels of the band.
    pub color: &'a mut [[u8; 4]],
    /// Depth values of the band (empty without a depth buffer).
    pub depth: &'a mut [u32],
    /// Stencil indices of the band, indexed as `depth` (empty without a stencil buffer).
    pub stencil: &'a mut [u8],
    /// Framebuffer width.
    pub width: usize,
    /// First row (y down).
    pub j0: i32,
    /// One past the last row.
    pub j1: i32,
}

impl Band<'_> {
    /// Index of pixel (0, j) in the band's slices.
    #[inline(always)]
    fn row(&self, j: i32) -> usize {
        (self.j1 - 1 - j) as usize * self.width
    }
}

/// rint(clamp(v, 0, 1) · 255) with the product in f32, NaN → 0: after adding 2^23 the rounded value sits in the
/// low mantissa bits, which needs no float-to-integer conversion (so it vectorizes).
#[inline(always)]
fn unorm8(v: f32) -> u8 {
    ((saturate(v) * 255.0 + 8388608.0).to_bits() & 0xFF) as u8
}

/// Converts a colour to bytes: rint(clamp(c, 0, 1) · 255) with the product in f32, NaN → 0.
#[inline(always)]
pub fn to_unorm8(c: Vec4) -> [u8; 4] {
    c.to_array().map(unorm8)
}

/// Converts a depth to a buffer value in [0, max]: clamp to [0, 1], scale, round half to even (NaN → 0).
/// In f32 for 16- and 24-bit buffers, as llvmpipe; in f64 for 32 bits, which f32 cannot hold.
#[inline(always)]
pub fn depth_to_fixed(z: f32, max: u32) -> u32 {
    if max <= 0xFF_FFFF { depth_f32(z, max as f32) } else { rint_u32(saturate(z) as f64 * max as f64) }
}

/// A depth as llvmpipe stores it in a Z32_UNORM buffer (gallivm's `lp_build_clamped_float_to_unsigned_norm` for
/// 32 bits, wider than f32 holds): v = trunc(clamp(z, 0, 1) · 2^31) as a signed integer (2^31, from z = 1,
/// overflows to 0x80000000 as cvttps2dq gives), then 2v − (v >> 31), so that 0 and 1 map to 0 and 2^32 − 1.
#[inline(always)]
pub fn depth_z32_llvmpipe(z: f32) -> u32 {
    let p = saturate(z) * 2147483648.0;
    let v = if p >= 2147483648.0 { 0x8000_0000 } else { p as u32 };
    (v << 1).wrapping_sub(v >> 31)
}

/// `depth_z32_llvmpipe` of each lane; cold and not inlined: only headless GLUT's 32-bit buffers take it, and
/// inlined into every kernel it cost the 24-bit fill scene 8% more instructions.
#[cold]
#[inline(never)]
fn depth_z32_lanes(z: [f32; LANES]) -> [u32; LANES] {
    z.map(depth_z32_llvmpipe)
}

/// rint(v) for v in [0, 2^32): v + 2^52 holds v rounded to an integer (ties to even) in its low 32 bits.
#[inline(always)]
fn rint_u32(v: f64) -> u32 {
    ((v + 4503599627370496.0).to_bits() & 0xFFFF_FFFF) as u32
}

/// rint(clamp(z, 0, 1) · max) for max < 2^24, the product p in f32 and no float-to-integer conversion (Rust's
/// saturating `as` would be a scalar compare and move per lane), nor any f64 (whose 4-lane vectors, mixed with
/// the 8-lane ones, the compiler splits the lanes for): below 2^23, p + 2^23 rounds p to an integer (ties to
/// even; 2^23 is even) and lies in [2^23, 2^24], where consecutive f32 are one apart, so its bit pattern less
/// 2^23's is the integer; from 2^23 on, p is an integer already and its bit pattern less 2^23's is p − 2^23.
#[inline(always)]
fn depth_f32(z: f32, max: f32) -> u32 {
    const TWO23: f32 = 8388608.0;
    let p = saturate(z) * max;
    let big = p >= TWO23;
    let r = (if big { p } else { p + TWO23 }).to_bits().wrapping_sub(TWO23.to_bits());
    if big { r + 0x80_0000 } else { r }
}

/// Pixels shaded together: one AVX register of f32 lanes.
const LANES: usize = 8;

/// A kernel: processes the fragments of a primitive drawn with the fragment state given, in the rows of the band
/// (`rasterize::Cover` walks its rows inside the kernel, so that the per-primitive work is paid once per band,
/// not once per row).
pub type SpanFn = fn(&FragState, &mut Band, SetupRef);

/// A set-up primitive as the kernels take it (named apart from `assembly::Prim`, the vertex indices of a
/// primitive before set-up): its record (which it dereferences to) and its generic planes (`Setups::varyings`).
#[derive(Clone, Copy)]
pub struct SetupRef<'a> {
    /// The set-up record.
    pub setup: &'a Setup,
    /// Its fog and texture coordinates' planes, when it has any.
    pub vary: Option<&'a Varyings>,
}

impl std::ops::Deref for SetupRef<'_> {
    type Target = Setup;
    fn deref(&self) -> &Setup {
        self.setup
    }
}

/// The kernel for `key` (looked up once per run of primitives with one fragment state): a kernel with
/// the key's state compiled in as constants, so that the per-pixel loop has no branch on it, or the general
/// kernel for keys without one (those with smooth points or lines, and the fragment offset with the polygon stipple,
/// which no plan has). Both run compiled for
/// the best instructions the CPU has (`simd::with_best_cpu`, whose detection std caches; same results either way).
pub fn kernel(key: FragKey) -> SpanFn {
    // Smooth points and lines are rare and costly anyway: their runs take the general kernel, as do the alpha test
    // and the colour ops other than "over" blending; so do primitives drawn while an occlusion query counts, and
    // into a Z32_UNORM depth buffer.
    if key.smooth || key.alpha || key.count || key.unorm32 {
        return general;
    }
    match key.texture {
        None => {}
        Some(TexKey::Other) => return general,
        Some(TexKey::Nearest) => return textured::<TEX_NEAREST>(key),
        Some(TexKey::Linear) => return textured::<TEX_LINEAR>(key),
        Some(TexKey::Mipmapped) => return textured::<TEX_MIPMAP>(key),
    }
    match key.color_op {
        ColorOpKey::Replace => by_stages::<COLOR_REPLACE>(key),
        ColorOpKey::SrcAlphaOver => by_stages::<COLOR_SRC_ALPHA>(key),
        ColorOpKey::Other => general,
    }
}

/// A kernel's colour op (`DepthTest::color_op`): the colour is written as it is.
const COLOR_REPLACE: u8 = 0;
/// Blending GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_FUNC_ADD, compiled in.
const COLOR_SRC_ALPHA: u8 = 1;
/// The state's colour op, read at run time.
const COLOR_RUNTIME: u8 = 2;

/// `Fixed`'s fog parameter: no fog.
const NO_FOG: u8 = 0;
/// `Fixed`'s fog parameter: GL_LINEAR fog.
const LINEAR_FOG: u8 = 1;

/// `Fixed`'s texturing parameter: none.
const NO_TEX: u8 = 0;
/// Texturing as the state says (the general kernel).
const TEX_RUNTIME: u8 = 1;
/// The plan's `FastTexture` with GL_NEAREST.
const TEX_NEAREST: u8 = 2;
/// The plan's `FastTexture` with GL_LINEAR.
const TEX_LINEAR: u8 = 3;
/// The plan's `FastTexture` with a mipmap filter.
const TEX_MIPMAP: u8 = 4;

/// The textured kernel for `key` (the fast texture form with filter `X`): with neither offset, stipple nor
/// stencil, the colour written as it is or blended "over", no fog or linear fog, and no depth test or GL_LESS,
/// GL_LEQUAL or GL_EQUAL (a multi-pass light map's second pass); any other textured state takes the general kernel.
fn textured<const X: u8>(key: FragKey) -> SpanFn {
    if key.offset || key.stipple || key.stencil {
        return general;
    }
    match (key.color_op, key.fog) {
        (ColorOpKey::Replace, None) => textured_depth::<COLOR_REPLACE, NO_FOG, X>(key.depth),
        (ColorOpKey::Replace, Some(FogMode::Linear)) => textured_depth::<COLOR_REPLACE, LINEAR_FOG, X>(key.depth),
        (ColorOpKey::SrcAlphaOver, None) => textured_depth::<COLOR_SRC_ALPHA, NO_FOG, X>(key.depth),
        (ColorOpKey::SrcAlphaOver, Some(FogMode::Linear)) => {
            textured_depth::<COLOR_SRC_ALPHA, LINEAR_FOG, X>(key.depth)
        }
        _ => general,
    }
}

/// `textured`'s depth comparisons.
fn textured_depth<const C: u8, const F: u8, const X: u8>(depth: Option<CompareFunc>) -> SpanFn {
    match depth {
        None => fast::<0, false, false, C, false, F, X>,
        Some(CompareFunc::Less) => fast::<GL_LESS, false, false, C, false, F, X>,
        Some(CompareFunc::LessEqual) => fast::<GL_LEQUAL, false, false, C, false, F, X>,
        Some(CompareFunc::Equal) => fast::<GL_EQUAL, false, false, C, false, F, X>,
        _ => general,
    }
}

/// The kernel for the offset, stipple, stencil and fog stages of `key`, with the colour op `C`.
fn by_stages<const C: u8>(key: FragKey) -> SpanFn {
    match (key.offset, key.stipple, key.stencil, key.fog) {
        (false, false, false, None) => by_depth::<false, false, C, false, NO_FOG>(key.depth),
        (true, false, false, None) => by_depth::<true, false, C, false, NO_FOG>(key.depth),
        (false, true, false, None) => by_depth::<false, true, C, false, NO_FOG>(key.depth),
        // The stencil test with neither offset nor stipple (a stencilled mirror, an outline, a masked scene).
        (false, false, true, None) => by_depth::<false, false, C, true, NO_FOG>(key.depth),
        // Linear fog (depth cueing, the common fog) without offset, stipple or stencil.
        (false, false, false, Some(FogMode::Linear)) => by_depth::<false, false, C, false, LINEAR_FOG>(key.depth),
        // The polygon stipple hands the offset to the draw module's per-vertex stage (`OffsetPlan::per_vertex`),
        // so no plan has both: no kernel is compiled for them; nor for the stencil or fog with either, or
        // exponential fog: those take the general kernel.
        _ => general,
    }
}

/// The kernel for a depth comparison, with the polygon offset (`O`), stipple (`S`), stencil (`T`) and fog (`F`:
/// `NO_FOG`, `LINEAR_FOG`) stages compiled in or out and the colour op `C`.
fn by_depth<const O: bool, const S: bool, const C: u8, const T: bool, const F: u8>(
    depth: Option<CompareFunc>,
) -> SpanFn {
    use CompareFunc::*;
    match depth {
        None => fast::<0, O, S, C, T, F, NO_TEX>,
        // GL_NEVER draws nothing, but stencil ops still run for the fragments it rejects.
        Some(Never) if !T => |_, _, _| {},
        Some(Never) => general,
        Some(Less) => fast::<GL_LESS, O, S, C, T, F, NO_TEX>,
        Some(Equal) => fast::<GL_EQUAL, O, S, C, T, F, NO_TEX>,
        Some(LessEqual) => fast::<GL_LEQUAL, O, S, C, T, F, NO_TEX>,
        Some(Greater) => fast::<GL_GREATER, O, S, C, T, F, NO_TEX>,
        Some(NotEqual) => fast::<GL_NOTEQUAL, O, S, C, T, F, NO_TEX>,
        Some(GreaterEqual) => fast::<GL_GEQUAL, O, S, C, T, F, NO_TEX>,
        Some(Always) => fast::<GL_ALWAYS, O, S, C, T, F, NO_TEX>,
    }
}

/// The specialised kernel for the depth comparison `DEPTH` (its GLenum; 0: no test), with the polygon offset
/// (`O`), polygon stipple (`S`), stencil (`T`) and fog (`F`) stages or without them, the colour op `C` and the
/// texturing `X` (`NO_TEX`, `TEX_NEAREST`, `TEX_LINEAR`).
fn fast<const DEPTH: u32, const O: bool, const S: bool, const C: u8, const T: bool, const F: u8, const X: u8>(
    f: &FragState,
    fb: &mut Band,
    s: SetupRef,
) {
    crate::simd::with_best_cpu(Span { depth: Fixed::<DEPTH, O, S, C, T, F, X>, f, fb, s })
}

/// The general kernel: the same stages over the same 8-lane arrays as the specialised kernels, reading every
/// choice from the state at run time. It serves any fragment state; `tests/kernels.rs` checks that each
/// specialised kernel gives the same bytes.
pub fn general(f: &FragState, fb: &mut Band, s: SetupRef) {
    let stages = Runtime(
        f.depth.func,
        f.offset,
        f.stipple.is_some(),
        f.smooth,
        f.alpha.is_some(),
        f.color_op.is_some(),
        f.stencil.is_some(),
        f.fog.map(|g| g.mode),
        f.texture.is_some(),
        f.count.is_some(),
    );
    crate::simd::with_best_cpu(Span { depth: stages, f, fb, s })
}

/// A kernel's depth comparison and optional stages: constants (`Fixed`) or the state's, read at run time
/// (`Runtime`).
trait DepthTest: Copy {
    /// Whether fragment depths take the primitive's polygon offset.
    fn offset(self) -> bool;
    /// Whether filled triangles are stippled.
    fn stipple(self) -> bool;
    /// Whether primitives may carry the coverage of a smooth point or line.
    fn coverage(self) -> bool;
    /// Whether primitives may be pixel rectangles (`setup::Extra::Pixels`: the general kernel only).
    fn pixels(self) -> bool;
    /// The fog mode, when fog is on.
    fn fog(self) -> Option<FogMode>;
    /// Whether the depth test runs.
    fn enabled(self) -> bool;
    /// Whether the alpha test runs (its comparison is the state's).
    fn alpha_test(self) -> bool;
    /// The colour op: `COLOR_REPLACE`, `COLOR_SRC_ALPHA` or `COLOR_RUNTIME` (the state's blending or logic op).
    fn color_op(self) -> u8;
    /// Whether the stencil test may run (its state read at run time).
    fn stencil(self) -> bool;
    /// The texturing: `NO_TEX`, `TEX_RUNTIME` (the state's units, the general stage) or the fast texture form
    /// with a filter compiled in (`TEX_NEAREST`, `TEX_LINEAR`).
    fn texture(self) -> u8;
    /// Whether an incoming depth passes against the stored one.
    fn passes(self, z: u32, stored: u32) -> bool;
    /// Whether the fragments that pass the tests are counted (an occlusion query: the state's counter).
    fn count(self) -> bool {
        false
    }
    /// Whether the depth buffer may take llvmpipe's Z32_UNORM conversion (`DepthPlan::unorm32`, read at run
    /// time): the general kernel only.
    fn unorm32(self) -> bool {
        false
    }
}

/// The comparison with GLenum `D` compiled in (0: no test), whether the offset (`O`), stipple (`S`) and stencil
/// (`T`) stages run, the colour op `C`, the fog `F` and the texturing `X` (no alpha test).
#[derive(Clone, Copy)]
struct Fixed<const D: u32, const O: bool, const S: bool, const C: u8, const T: bool, const F: u8, const X: u8>;

impl<const D: u32, const O: bool, const S: bool, const C: u8, const T: bool, const F: u8, const X: u8> DepthTest
    for Fixed<D, O, S, C, T, F, X>
{
    #[inline(always)]
    fn offset(self) -> bool {
        O
    }
    #[inline(always)]
    fn stipple(self) -> bool {
        S
    }
    #[inline(always)]
    fn coverage(self) -> bool {
        false
    }
    #[inline(always)]
    fn pixels(self) -> bool {
        false
    }
    #[inline(always)]
    fn fog(self) -> Option<FogMode> {
        if F == LINEAR_FOG { Some(FogMode::Linear) } else { None }
    }
    #[inline(always)]
    fn enabled(self) -> bool {
        D != 0
    }
    #[inline(always)]
    fn alpha_test(self) -> bool {
        false
    }
    #[inline(always)]
    fn color_op(self) -> u8 {
        C
    }
    #[inline(always)]
    fn stencil(self) -> bool {
        T
    }
    #[inline(always)]
    fn texture(self) -> u8 {
        X
    }
    #[inline(always)]
    fn passes(self, z: u32, stored: u32) -> bool {
        match D {
            GL_LESS => z < stored,
            GL_EQUAL => z == stored,
            GL_LEQUAL => z <= stored,
            GL_GREATER => z > stored,
            GL_NOTEQUAL => z != stored,
            GL_GEQUAL => z >= stored,
            _ => true,
        }
    }
}

/// The state's comparison (None: no test), offset, stipple, coverage, alpha test, colour op, stencil test and
/// fog, texturing and counting, read at run time.
#[derive(Clone, Copy)]
struct Runtime(Option<CompareFunc>, bool, bool, bool, bool, bool, bool, Option<FogMode>, bool, bool);

impl DepthTest for Runtime {
    #[inline(always)]
    fn offset(self) -> bool {
        self.1
    }
    #[inline(always)]
    fn stipple(self) -> bool {
        self.2
    }
    #[inline(always)]
    fn coverage(self) -> bool {
        self.3
    }
    #[inline(always)]
    fn pixels(self) -> bool {
        true
    }
    #[inline(always)]
    fn fog(self) -> Option<FogMode> {
        self.7
    }
    #[inline(always)]
    fn enabled(self) -> bool {
        self.0.is_some()
    }
    #[inline(always)]
    fn alpha_test(self) -> bool {
        self.4
    }
    #[inline(always)]
    fn color_op(self) -> u8 {
        if self.5 { COLOR_RUNTIME } else { COLOR_REPLACE }
    }
    #[inline(always)]
    fn stencil(self) -> bool {
        self.6
    }
    #[inline(always)]
    fn texture(self) -> u8 {
        if self.8 { TEX_RUNTIME } else { NO_TEX }
    }
    #[inline(always)]
    fn passes(self, z: u32, stored: u32) -> bool {
        self.0.is_none_or(|f| f.passes(z, stored))
    }
    #[inline(always)]
    fn count(self) -> bool {
        self.9
    }
    #[inline(always)]
    fn unorm32(self) -> bool {
        true
    }
}

/// The arguments of `primitive_body`, as a `Kernel` for `with_best_cpu`.
struct Span<'a, 'b, D: DepthTest> {
    depth: D,
    f: &'a FragState,
    fb: &'a mut Band<'b>,
    s: SetupRef<'a>,
}

impl<D: DepthTest> crate::simd::Kernel for Span<'_, '_, D> {
    type Output = ();
    #[inline(always)]
    fn run(self) {
        primitive_body(self.depth, self.f, self.fb, &self.s)
    }
}

/// The fragments of a primitive in the band, span by span (`rasterize::Cover`), `LANES` pixels at a time: every
/// lane computes exactly the scalar formulas (the planes' fused multiply-adds, the divide by 1/w, the
/// conversions), so the result does not depend on how the compiler vectorizes it. Full groups go through `group`
/// with a constant count, so that its loads, tests, blends and stores are whole vectors; the last, partial group
/// takes the same code with its count.
#[inline(always)]
fn primitive_body<D: DepthTest>(d: D, plan: &FragState, fb: &mut Band, s: &SetupRef) {
    // The bits of a pixel that glColorMask lets through.
    let write = match plan.color_mask {
        None => u32::MAX,
        Some(m) => (0..4).fold(0u32, |acc, ch| if m[ch] { acc | 0xFF << (8 * ch) } else { acc }),
    };
    for (j, i0, i1) in super::rasterize::Cover::new(s, fb.j0, fb.j1) {
        let row = fb.row(j);
        // The stipple row of a filled triangle (bit 31: columns ≡ 0 mod 32); all ones otherwise.
        let stipple = match (d.stipple() && s.filled, &plan.stipple) {
            (true, Some(rows)) => rows[(j & 31) as usize],
            _ => u32::MAX,
        };
        let mut i = i0;
        while i + LANES as i32 <= i1 {
            group(d, plan, fb, s, row + i as usize, i, j as f32, LANES, write, stipple);
            i += LANES as i32;
        }
        if i < i1 {
            let (base, n) = (row + i as usize, (i1 - i) as usize);
            // At the band's very end (the last pixels of its bottom row) no whole vector fits: with the depth test,
            // the pixels are copied to a band of one vector and back, so that `group` always reads and writes whole
            // depth vectors (and is inlined here once, whichever band it works on).
            let fits = !d.enabled() || base + LANES <= fb.color.len();
            let has = (!fb.depth.is_empty(), !fb.stencil.is_empty());
            let mut color = [[0u8; 4]; LANES];
            let mut depth = [0u32; LANES];
            let mut stencil = [0u8; LANES];
            let (mut end, at) = if fits {
                (Band { color: &mut *fb.color, depth: &mut *fb.depth, stencil: &mut *fb.stencil, ..*fb }, base)
            } else {
                color[..n].copy_from_slice(&fb.color[base..base + n]);
                if has.0 {
                    depth[..n].copy_from_slice(&fb.depth[base..base + n]);
                }
                if has.1 {
                    stencil[..n].copy_from_slice(&fb.stencil[base..base + n]);
                }
                let band = Band {
                    color: &mut color,
                    depth: if has.0 { &mut depth } else { &mut [] },
                    stencil: if has.1 { &mut stencil } else { &mut [] },
                    ..*fb
                };
                (band, 0)
            };
            group(d, plan, &mut end, s, at, i, j as f32, n, write, stipple);
            if !fits {
                fb.color[base..base + n].copy_from_slice(&color[..n]);
                if has.0 {
                    fb.depth[base..base + n].copy_from_slice(&depth[..n]);
                }
                if has.1 {
                    fb.stencil[base..base + n].copy_from_slice(&stencil[..n]);
                }
            }
        }
    }
}

/// The `n` ≤ `LANES` fragments at columns i, i + 1, .. of row `fj`, whose pixels start at `base` in the band;
/// with the depth test the band holds `LANES` pixels from `base` (`primitive_body` sees to it).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn group<D: DepthTest>(
    d: D,
    plan: &FragState,
    fb: &mut Band,
    s: &SetupRef,
    base: usize,
    i: i32,
    fj: f32,
    n: usize,
    write: u32,
    stipple: u32,
) {
    let fi: [f32; LANES] = std::array::from_fn(|k| (i + k as i32) as f32);
    let mut live: [bool; LANES] = std::array::from_fn(|k| k < n);
    if d.stipple() {
        // Column i takes bit 31 − (i mod 32) of the row.
        let bits = stipple.rotate_left((i & 31) as u32);
        for (k, l) in live.iter_mut().enumerate() {
            *l &= bits << k & 0x8000_0000 != 0;
        }
        if !live.contains(&true) {
            return;
        }
    }
    // A pixel rectangle's fragments (glBitmap, glDrawPixels, glCopyPixels): each lane's source pixel masks it
    // (a bitmap) or gives its colour or its depth.
    let (mut image, mut image_z) = (None, None);
    if d.pixels()
        && let Some(Extra::Pixels(p)) = s.extra.as_deref()
    {
        let j = fj as i32;
        match &p.data {
            PixelData::Mask(m) => {
                for (k, l) in live.iter_mut().enumerate().take(n) {
                    *l &= m[p.index(i + k as i32, j)];
                }
                if !live.contains(&true) {
                    return;
                }
            }
            PixelData::Color(c) => {
                let mut v = [[0.0f32; LANES]; 4];
                for k in 0..n {
                    let px = c[p.index(i + k as i32, j)];
                    for ch in 0..4 {
                        v[ch][k] = px[ch];
                    }
                }
                image = Some(v);
            }
            PixelData::Depth(z) => {
                let mut v = [0.0f32; LANES];
                for (k, o) in v.iter_mut().enumerate().take(n) {
                    *o = z[p.index(i + k as i32, j)];
                }
                image_z = Some(v);
            }
        }
    }
    // A smooth point's or line's fragment: the alpha factor, and the point shader's discard (before the depth test,
    // so that discarded fragments write no depth).
    let coverage = match (d.coverage(), s.extra.as_deref()) {
        (true, Some(Extra::Coverage(c))) => Some(c),
        _ => None,
    };
    let mut factor = [1.0f32; LANES];
    if let Some(c) = coverage {
        for k in 0..LANES {
            let (f, kept) = c.at(fi[k], fj);
            factor[k] = f;
            live[k] &= kept;
        }
        if !live.contains(&true) {
            return;
        }
    }
    // ----- alpha test (GL 1.5 §4.1.4): on the colour as it will be written, before the stencil and depth tests.
    let mut shaded = None;
    if d.alpha_test() {
        let c = shade(d, plan, s, &fi, fj, &live, coverage.map(|_| &factor), image.as_ref());
        if !alpha_test(plan, &c, &mut live) {
            return;
        }
        shaded = Some(c);
    }
    // ----- the stencil test (GL 1.5 §4.1.5), before the depth test (§4.1.6): a failing fragment takes the fail op
    // and goes no further; the others take the depth-fail or the pass op below. `tested`: the lanes whose index is
    // written back.
    let stencil = if d.stencil() { plan.stencil.as_ref() } else { None };
    let (mut index, tested) = ([0u8; LANES], live);
    if let Some(st) = stencil {
        index[..n].copy_from_slice(&fb.stencil[base..base + n]);
        for k in 0..LANES {
            if live[k] && !st.passes(index[k]) {
                index[k] = st.update(0, index[k]);
                live[k] = false;
            }
        }
    }
    if d.enabled() {
        let depth = plan.depth;
        // The polygon offset is added to the interpolated depth, before the clamp to [0, 1] (llvmpipe).
        let off = if d.offset() { s.z_offset } else { 0.0 };
        let z_at = |k: usize| match &image_z {
            Some(v) => v[k],
            None if d.offset() => s.z.at(fi[k], fj) + off,
            None => s.z.at(fi[k], fj),
        };
        let z: [u32; LANES] = if let Some(p) = &s.z64 {
            let max = depth.max as f64;
            std::array::from_fn(|k| {
                let v = image_z.map_or_else(|| p.at(fi[k] as f64, fj as f64), |v| v[k] as f64);
                let v = if d.offset() { v + off as f64 } else { v };
                rint_u32(if v > 0.0 { v.min(1.0) } else { 0.0 } * max)
            })
        } else if d.unorm32() && depth.unorm32 {
            // A 32-bit buffer without the f64 plane: llvmpipe's Z32_UNORM (Framebuffer::llvmpipe_depth32), in the
            // general kernel only (`FragKey::unorm32`) and out of line there.
            depth_z32_lanes(std::array::from_fn(&z_at))
        } else {
            let max = depth.max as f32;
            std::array::from_fn(|k| depth_f32(z_at(k), max))
        };
        // A whole vector is read and written back (the lanes past the span unchanged): the band has room past it
        // (`primitive_body`).
        let mut stored: [u32; LANES] = fb.depth[base..base + LANES].try_into().unwrap();
        if let Some(st) = stencil {
            let pass: [bool; LANES] = std::array::from_fn(|k| d.passes(z[k], stored[k]));
            stencil_ops(st, &live, &pass, &tested, &mut index, &mut fb.stencil[base..base + n]);
            for k in 0..LANES {
                live[k] &= pass[k];
            }
        } else {
            for k in 0..LANES {
                live[k] &= d.passes(z[k], stored[k]);
            }
        }
        if !live.contains(&true) {
            return;
        }
        if depth.write {
            for k in 0..LANES {
                stored[k] = if live[k] { z[k] } else { stored[k] };
            }
            fb.depth[base..base + LANES].copy_from_slice(&stored);
        }
    } else if let Some(st) = stencil {
        // No depth test: the stencil test's survivors take the pass op.
        stencil_ops(st, &live, &[true; LANES], &tested, &mut index, &mut fb.stencil[base..base + n]);
        if !live.contains(&true) {
            return;
        }
    }
    // ----- the occlusion query's count (GL 1.5 §4.1.6.1): the fragments that passed the alpha, stencil and depth
    // tests.
    if let (true, Some(q)) = (d.count(), &plan.count) {
        q.add(live.iter().filter(|&&l| l).count() as u64);
    }
    if plan.color_write {
        let mut c = match shaded {
            Some(c) => c,
            None => shade(d, plan, s, &fi, fj, &live, coverage.map(|_| &factor), image.as_ref()),
        };
        // As for depth: whole vectors read and written where the band has room (a constant count, so that they
        // are vector loads and stores; always with the depth test, `primitive_body`), the `n` pixels one by one at
        // the band's very end without it.
        let whole = d.enabled() || base + LANES <= fb.color.len();
        let mut px = [0u32; LANES];
        if whole {
            let out: &[[u8; 4]; LANES] = fb.color[base..base + LANES].try_into().unwrap();
            px = out.map(u32::from_le_bytes);
        } else {
            for (p, o) in px.iter_mut().zip(&fb.color[base..base + n]) {
                *p = u32::from_le_bytes(*o);
            }
        }
        // ----- blending or the logic op (GL 1.5 §4.1.8, §4.1.10), then the colour mask.
        color_op(d, plan, &mut c, &px);
        for k in 0..LANES {
            px[k] = if live[k] { (c[k] & write) | (px[k] & !write) } else { px[k] };
        }
        if whole {
            let out: &mut [[u8; 4]; LANES] = (&mut fb.color[base..base + LANES]).try_into().unwrap();
            *out = px.map(u32::to_le_bytes);
        } else {
            for (o, p) in fb.color[base..base + n].iter_mut().zip(px) {
                *o = p.to_le_bytes();
            }
        }
    }
}

/// The packed RGBA (R in the low byte) of the `LANES` fragments (those not `live` are computed only where it
/// costs nothing): lit per pixel (GL_PHONG_WIN) or interpolated, textured, the alpha times `coverage` for a
/// smooth point or line, fogged when fog is on.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn shade<D: DepthTest>(
    d: D,
    plan: &FragState,
    s: &SetupRef,
    fi: &[f32; LANES],
    fj: f32,
    live: &[bool; LANES],
    coverage: Option<&[f32; LANES]>,
    image: Option<&[[f32; LANES]; 4]>,
) -> [u32; LANES] {
    // Fog (GL 1.5 §3.10): the factor of each fragment, which the colour functions apply after the colour sum.
    let fog = fog_factors(d, plan, s, fi, fj);
    let texturing = match (d.texture(), &plan.texture) {
        (NO_TEX, _) | (_, None) => None,
        (x, Some(t)) => Some((x, t)),
    };
    match s.extra.as_deref() {
        Some(Extra::Phong(ph)) => phong_colors(texturing, s, ph, fi, fj, live, fog.as_ref()),
        _ => colors(texturing, s, fi, fj, live, coverage, fog.as_ref(), image),
    }
}

/// The alpha test on the packed colours `c`: clears `live` where it fails; false when no lane is left.
#[inline(always)]
fn alpha_test(plan: &FragState, c: &[u32; LANES], live: &mut [bool; LANES]) -> bool {
    if let Some(a) = &plan.alpha {
        for k in 0..LANES {
            live[k] &= super::blend::alpha_passes(a, c[k]);
        }
    }
    live.contains(&true)
}

/// Blending or the logic op of the fragments' colours `c` with the stored pixels `px` (lanes that are not live
/// are not written, whatever they hold): compiled in for "over" blending, the state's otherwise.
#[inline(always)]
fn color_op<D: DepthTest>(d: D, plan: &FragState, c: &mut [u32; LANES], px: &[u32; LANES]) {
    match d.color_op() {
        COLOR_REPLACE => {}
        COLOR_SRC_ALPHA => {
            for k in 0..LANES {
                c[k] = super::blend::blend_src_alpha(c[k], px[k]);
            }
        }
        _ => {
            if let Some(op) = &plan.color_op {
                for k in 0..LANES {
                    c[k] = super::blend::apply(op, c[k], px[k]);
                }
            }
        }
    }
}

/// The stencil ops after the depth test: the lanes that passed the stencil test (`live`) take the depth-pass or
/// the depth-fail op by `pass`, and every lane that reached the stencil test (`tested`) writes its index back to
/// `out` (the `n` indices from the group's first pixel); nothing is written when no op can change an index
/// (GL_KEEP, or a zero write mask: a stencil mask only read, the common case).
#[inline(always)]
fn stencil_ops(
    st: &crate::plan::StencilPlan,
    live: &[bool; LANES],
    pass: &[bool; LANES],
    tested: &[bool; LANES],
    index: &mut [u8; LANES],
    out: &mut [u8],
) {
    if !st.writes() {
        return;
    }
    for k in 0..LANES {
        if live[k] {
            index[k] = st.update(if pass[k] { 2 } else { 1 }, index[k]);
        }
    }
    for (k, o) in out.iter_mut().enumerate() {
        if tested[k] {
            *o = index[k];
        }
    }
}

/// The packed RGBA (R in the low byte) of `LANES` pixels lit per pixel (GL_PHONG_WIN): eye position and normal
/// interpolated (perspective-correctly unless the hint says GL_FASTEST), the normal normalized, and the lighting
/// equation evaluated on all lanes at once (`lighting::shade8`, the bits of the one-pixel equation); the lit
/// primary colour textured as `colors` textures the interpolated one, then the secondary colour added and the
/// `fog` blend as `colors` does them. Always inlined, so that it is compiled inside the AVX2 + FMA kernel
/// (outside it, each `mul_add` is a library call).
#[inline(always)]
fn phong_colors(
    texturing: Option<(u8, &TextureRef)>,
    s: &SetupRef,
    ph: &super::setup::PhongSetup,
    fi: &[f32; LANES],
    fj: f32,
    live: &[bool; LANES],
    fog: Option<&([f32; LANES], [f32; 3])>,
) -> [u32; LANES] {
    use super::lighting::V8;
    let w: [f32; LANES] = std::array::from_fn(|k| s.oow.as_ref().map_or(1.0, |p| 1.0 / p.at(fi[k], fj)));
    let get = |p: &[super::setup::Plane; 3], k: usize| {
        glam::Vec3::new(p[0].at(fi[k], fj), p[1].at(fi[k], fj), p[2].at(fi[k], fj)) * w[k]
    };
    let n = V8::from_fn(|k| {
        let n = get(&ph.normal, k).normalize_or_zero();
        if ph.flip { -n } else { n }
    });
    let eye = V8::from_fn(|k| get(&ph.eye, k));
    let (pri, sec) = super::lighting::shade8(&ph.light, &ph.products, &n, &eye);
    let mut c = [[0.0f32; LANES]; 4];
    let mut secondary = [Vec4::ZERO; LANES];
    for k in 0..LANES {
        let (p, sc) = super::lighting::finish(&ph.products, pri.lane(k), sec.lane(k));
        for ch in 0..4 {
            c[ch][k] = p[ch];
        }
        secondary[k] = sc;
    }
    if let (Some((x, t)), Some(vary)) = (texturing, s.vary) {
        apply_texture(x, t, vary, fi, fj, live, &mut c);
    }
    std::array::from_fn(|k| {
        let mut c = Vec4::new(c[0][k], c[1][k], c[2][k], c[3][k]) + secondary[k];
        if let Some((f, color)) = fog {
            for ch in 0..3 {
                c[ch] = fog_mix(f[k], c[ch], color[ch]);
            }
        }
        u32::from_le_bytes(to_unorm8(c))
    })
}

/// Texturing of the `LANES` fragments' colours `c` (by channel, then lane): by the kernel's fast texture form
/// (`x`: `TEX_NEAREST`, `TEX_LINEAR`) when it has one, else by the units' general stage (the `live` lanes).
#[inline(always)]
fn apply_texture(
    x: u8,
    t: &TextureRef,
    vary: &Varyings,
    fi: &[f32; LANES],
    fj: f32,
    live: &[bool; LANES],
    c: &mut [[f32; LANES]; 4],
) {
    match (x, &t.fast) {
        (TEX_NEAREST, Some(f)) => texture_fast::<TEX_NEAREST>(f, t, vary, fi, fj, live, c),
        (TEX_LINEAR, Some(f)) => texture_fast::<TEX_LINEAR>(f, t, vary, fi, fj, live, c),
        (TEX_MIPMAP, Some(f)) => texture_fast::<TEX_MIPMAP>(f, t, vary, fi, fj, live, c),
        _ => texture(t, vary, fi, fj, live, c),
    }
}

/// The fog factors of `LANES` fragments and the fog colour, when the kernel has fog and the primitive its
/// coordinate: f of `FogPlan` from c = the interpolated fog coordinate (≥ 0: the vertex stage wrote |c|).
#[inline(always)]
fn fog_factors<D: DepthTest>(
    d: D,
    plan: &FragState,
    s: &SetupRef,
    fi: &[f32; LANES],
    fj: f32,
) -> Option<([f32; LANES], [f32; 3])> {
    let mode = d.fog()?;
    let (p, fs) = (plan.fog.as_ref()?, s.vary?);
    let mut c = [0.0f32; LANES];
    for k in 0..LANES {
        c[k] = fs.fog_at(fi[k], fj);
    }
    let f = match mode {
        FogMode::Linear => c.map(|c| saturate(c.mul_add(p.scale, p.bias))),
        FogMode::Exp => c.map(|c| saturate(exp2(-(c * p.scale)))),
        FogMode::Exp2 => c.map(|c| {
            let t = c * p.scale;
            saturate(exp2(-(t * t)))
        }),
    };
    Some((f, p.color))
}

/// 2^x in f32: the f64 power rounded.
#[inline(always)]
fn exp2(x: f32) -> f32 {
    (x as f64).exp2() as f32
}

/// Fog's blend (GL 1.5 §3.10) of a colour channel `c` with the fog colour's `fog` by the factor `f`, as Mesa's
/// fragment shader computes it: fma(f, c, (1 − f) · fog).
#[inline(always)]
fn fog_mix(f: f32, c: f32, fog: f32) -> f32 {
    f.mul_add(c, (1.0 - f) * fog)
}

/// `fog_mix` of channel `ch` < 3 of `LANES` colours `v`.
#[inline(always)]
fn fog_blend(v: &mut [f32; LANES], fog: &([f32; LANES], [f32; 3]), ch: usize) {
    let (f, color) = fog;
    for k in 0..LANES {
        v[k] = fog_mix(f[k], v[k], color[ch]);
    }
}

/// The packed RGBA (R in the low byte) of `LANES` pixels of row `fj` at columns `fi`: `setup::color_at` and
/// `unorm8`, lane by lane (plain loops over arrays, which the compiler turns into vector instructions), textured
/// when a unit textures (`texturing`: the kernel's texturing constant and the plan; the `live` lanes only), the
/// secondary colour added, the R, G, B blended with the `fog` colour by its factors, the alpha times `coverage`
/// for a smooth point or line.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn colors(
    texturing: Option<(u8, &TextureRef)>,
    s: &SetupRef,
    fi: &[f32; LANES],
    fj: f32,
    live: &[bool; LANES],
    coverage: Option<&[f32; LANES]>,
    fog: Option<&([f32; LANES], [f32; 3])>,
    image: Option<&[[f32; LANES]; 4]>,
) -> [u32; LANES] {
    let mut w = [1.0f32; LANES];
    if let Some(p) = &s.oow {
        for k in 0..LANES {
            w[k] = 1.0 / p.at(fi[k], fj);
        }
    }
    let mut out = [0u32; LANES];
    if let (Some((x, t)), Some(vary)) = (texturing, s.vary) {
        // Texturing needs all four channels of the primary colour at once.
        // (Loops and matches rather than `array::from_fn` or `Option::map_or_else`, whose closures are not always
        // inlined into the kernel: outside it, each plane's fused multiply-add is a library call.)
        let mut c = [[0.0f32; LANES]; 4];
        for (ch, v) in c.iter_mut().enumerate() {
            *v = match image {
                Some(m) => m[ch],
                None => primary(s, ch, fi, fj, &w),
            };
        }
        apply_texture(x, t, vary, fi, fj, live, &mut c);
        let [r, g, b, a] = &mut c;
        out_channel::<0>(s, r, fi, fj, &w, coverage, fog, &mut out);
        out_channel::<1>(s, g, fi, fj, &w, coverage, fog, &mut out);
        out_channel::<2>(s, b, fi, fj, &w, coverage, fog, &mut out);
        out_channel::<3>(s, a, fi, fj, &w, coverage, fog, &mut out);
    } else {
        // One channel at a time, start to finish (written out, so that each channel's stages are chosen when the
        // kernel is compiled).
        macro_rules! channel {
            ($ch:literal) => {{
                let mut v = match image {
                    Some(m) => m[$ch],
                    None => primary(s, $ch, fi, fj, &w),
                };
                out_channel::<$ch>(s, &mut v, fi, fj, &w, coverage, fog, &mut out);
            }};
        }
        channel!(0);
        channel!(1);
        channel!(2);
        channel!(3);
    }
    out
}

/// Channel `ch` of the interpolated primary colour (times `w` when perspective-correct).
#[inline(always)]
fn primary(s: &Setup, ch: usize, fi: &[f32; LANES], fj: f32, w: &[f32; LANES]) -> [f32; LANES] {
    let p = s.color[ch];
    let mut v = [0.0f32; LANES];
    for k in 0..LANES {
        v[k] = p.at(fi[k], fj);
    }
    if s.oow.is_some() {
        for k in 0..LANES {
            v[k] *= w[k];
        }
    }
    v
}

/// The rest of channel `CH` after texturing: the secondary colour added, the alpha times `coverage`, the fog
/// blend, and the conversion into byte `CH` of `out`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn out_channel<const CH: usize>(
    s: &Setup,
    v: &mut [f32; LANES],
    fi: &[f32; LANES],
    fj: f32,
    w: &[f32; LANES],
    coverage: Option<&[f32; LANES]>,
    fog: Option<&([f32; LANES], [f32; 3])>,
    out: &mut [u32; LANES],
) {
    let ch = CH;
    let persp = s.oow.is_some();
    if let (Some(sp), true) = (&s.spec, ch < 3) {
        let sp = sp[ch];
        for k in 0..LANES {
            let sv = sp.at(fi[k], fj);
            v[k] += if persp { sv * w[k] } else { sv };
        }
    }
    if let (Some(f), 3) = (coverage, ch) {
        for k in 0..LANES {
            v[k] *= f[k];
        }
    }
    if let (Some(f), true) = (fog, ch < 3) {
        fog_blend(v, f, ch);
    }
    for k in 0..LANES {
        out[k] |= (unorm8(v[k]) as u32) << (8 * ch);
    }
}

/// Texturing (GL 1.5 §3.8) of the `live` ones of the `LANES` fragments' colours `c` (by channel, then lane):
/// each texturing unit samples its texture for the 2×2 quad of pixels the fragment belongs to (llvmpipe's LOD is
/// per quad: the quad's four coordinates are interpolated whether or not its pixels are covered), and the
/// environments combine the samples with the colour in unit order (`texenv::apply`).
#[inline(never)]
fn texture(
    t: &TextureSampling,
    vary: &Varyings,
    fi: &[f32; LANES],
    fj: f32,
    live: &[bool; LANES],
    c: &mut [[f32; LANES]; 4],
) {
    let y0 = (fj as i32 & !1) as f32;
    // The samples of the quad the previous lane belonged to, per unit.
    let mut quad_x = f32::NAN;
    let mut quad = [[[0.0f32; 4]; 4]; MAX_TEXTURE_UNITS];
    let mut tex = [[0.0f32; 4]; MAX_TEXTURE_UNITS];
    for k in 0..LANES {
        if !live[k] {
            continue;
        }
        let x0 = (fi[k] as i32 & !1) as f32;
        if x0 != quad_x {
            quad_x = x0;
            let px = [(x0, y0), (x0 + 1.0, y0), (x0, y0 + 1.0), (x0 + 1.0, y0 + 1.0)];
            let w = px.map(|(i, j)| vary.w_at(i, j));
            // Only this row's two pixels are sampled (the LOD still comes from the whole quad).
            let row = if fj == y0 { 0b0011 } else { 0b1100 };
            for (u, plan) in t.units.iter().enumerate() {
                let coords = std::array::from_fn(|q| vary.tex_at(u, px[q].0, px[q].1, w[q]));
                super::sample::sample_quad_masked(&plan.sampler, &coords, row, &mut quad[u]);
            }
        }
        let q = (fi[k] - x0) as usize + 2 * (fj - y0) as usize;
        for (u, plan) in t.units.iter().enumerate() {
            tex[plan.unit] = quad[u][q];
        }
        // The fragment program receives the primary colour clamped.
        let primary = [c[0][k], c[1][k], c[2][k], c[3][k]].map(saturate);
        let out = super::texenv::apply(&t.stages, primary, &tex);
        for ch in 0..4 {
            c[ch][k] = out[ch];
        }
    }
}

/// The s and t of the `LANES` fragments at columns `xs` of row `y` as the texture stage computes them:
/// interpolated (times `w`, 1 / (1/w), when perspective-correct), then times 1/q (TXP).
#[inline(always)]
fn projected_at(
    vary: &Varyings,
    p: &[super::setup::Plane; 4],
    xs: &[f32; LANES],
    y: f32,
    w: &[f32; LANES],
) -> [[f32; LANES]; 2] {
    let mut st = [[0.0f32; LANES]; 2];
    for k in 0..LANES {
        let (sv, tv, qv) = (p[0].at(xs[k], y), p[1].at(xs[k], y), p[3].at(xs[k], y));
        let (sv, tv, qv) = if vary.oow.is_some() { (sv * w[k], tv * w[k], qv * w[k]) } else { (sv, tv, qv) };
        let inv = 1.0 / qv;
        st[0][k] = sv * inv;
        st[1][k] = tv * inv;
    }
    st
}

/// `projected_at` with the fragments' own 1 / (1/w).
#[inline(always)]
fn corner(vary: &Varyings, p: &[super::setup::Plane; 4], xs: &[f32; LANES], y: f32) -> [[f32; LANES]; 2] {
    let mut w = [1.0f32; LANES];
    if let Some(oow) = &vary.oow {
        for k in 0..LANES {
            w[k] = 1.0 / oow.at(xs[k], y);
        }
    }
    projected_at(vary, p, xs, y, &w)
}

/// Texturing of the `LANES` fragments' colours `c` by the fast texture form `f` of the sampling `t` (`X`: its
/// filter): each fragment's (s, t, q) interpolated and s, t times 1/q as `texture` computes them, the texel
/// filtered on its own (no LOD: `sample::fast_nearest`, `fast_linear`) or with its quad's LOD from the quad's
/// corners (`fast_mipmapped`), converted as the 8-bit path converts it, and the environment's channel ops
/// applied to the clamped primary colour, with the bits of `texenv::apply` for such a stage (the texels fetched
/// for the `live` lanes only). Always inlined, so that the coordinates and the environment are vector code in
/// the kernel.
#[inline(always)]
fn texture_fast<const X: u8>(
    f: &FastTexture,
    t: &TextureSampling,
    vary: &Varyings,
    fi: &[f32; LANES],
    fj: f32,
    live: &[bool; LANES],
    c: &mut [[f32; LANES]; 4],
) {
    let Some(p) = vary.unit(0) else { return };
    let [s, tc] = corner(vary, p, fi, fj);
    let texel = match X {
        TEX_NEAREST => super::sample::fast_nearest(f, f.texels(), &s, &tc),
        TEX_LINEAR => super::sample::fast_linear(f, f.texels(), &s, &tc),
        _ => {
            // The projected coordinates of each lane's quad's top-left, top-right and bottom-left pixels, for
            // its LOD.
            let y0 = (fj as i32 & !1) as f32;
            let mut x0 = [0.0f32; LANES];
            let mut x1 = [0.0f32; LANES];
            for k in 0..LANES {
                x0[k] = (fi[k] as i32 & !1) as f32;
                x1[k] = x0[k] + 1.0;
            }
            let quad = [corner(vary, p, &x0, y0), corner(vary, p, &x1, y0), corner(vary, p, &x0, y0 + 1.0)];
            let Some(u) = t.units.first() else { return };
            super::sample::fast_mipmapped(f, &u.sampler, live, &s, &tc, &quad)
        }
    };
    for (ch, v) in c.iter_mut().enumerate() {
        let op = if ch < 3 { f.rgb } else { f.alpha };
        let mut tex = [0.0f32; LANES];
        for k in 0..LANES {
            tex[k] = (texel[k] >> (8 * ch) & 0xFF) as f32 * super::sample::INV_255;
        }
        // (Plain loops: iterator adaptors' closures are not always inlined into the kernel.)
        match op {
            ChannelOp::Texture => *v = tex,
            ChannelOp::Previous => {
                for x in v.iter_mut() {
                    *x = saturate(*x);
                }
            }
            ChannelOp::Modulate => {
                for k in 0..LANES {
                    v[k] = tex[k] * saturate(v[k]);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversion_rounds_half_to_even() {
        // 0.5 * 255 = 127.5 → 128 (even); NaN → 0; out of range clamps.
        assert_eq!(to_unorm8(Vec4::new(0.5, f32::NAN, 2.0, -1.0)), [128, 0, 255, 0]);
        assert_eq!(to_unorm8(Vec4::splat(1.5 / 255.0)), [2; 4]);
        assert_eq!(to_unorm8(Vec4::splat(2.5 / 255.0)), [2; 4]);
        assert_eq!(depth_to_fixed(1.0, 0xFF_FFFF), 0xFF_FFFF);
        assert_eq!(depth_to_fixed(f32::NAN, 0xFF_FFFF), 0);
        assert_eq!(depth_to_fixed(0.5, 0xFFFF_FFFF), 0x8000_0000);
    }

    /// llvmpipe's Z32_UNORM conversion: the ends exact, 2·trunc(z·2^31) between, monotonic.
    #[test]
    fn z32_as_llvmpipe() {
        assert_eq!(depth_z32_llvmpipe(0.0), 0);
        assert_eq!(depth_z32_llvmpipe(1.0), u32::MAX);
        assert_eq!(depth_z32_llvmpipe(2.0), u32::MAX);
        assert_eq!(depth_z32_llvmpipe(f32::NAN), 0);
        assert_eq!(depth_z32_llvmpipe(0.5), 0x8000_0000);
        assert_eq!(depth_z32_llvmpipe(0.1), 2 * (0.1f32 * 2147483648.0) as u32);
        let (mut v, mut last) = (0.999f32, 0);
        while v < 1.0 {
            let d = depth_z32_llvmpipe(v);
            assert!(d > last && d.is_multiple_of(2), "{v}: {d}");
            last = d;
            v = f32::from_bits(v.to_bits() + 1);
        }
    }

    /// The bit tricks equal rint(clamp(v)·max) computed the plain way, on a dense sweep of [−0.1, 1.1].
    #[test]
    fn bit_tricks_equal_plain_rounding() {
        for k in 0..=2_000_000u32 {
            let v = -0.1 + 1.2 * (k as f32 / 2_000_000.0);
            let plain = |max: f32| (v.clamp(0.0, 1.0) * max).round_ties_even() as u32;
            assert_eq!(unorm8(v) as u32, plain(255.0), "unorm8({v})");
            assert_eq!(depth_f32(v, 16777215.0), plain(16777215.0), "depth24({v})");
            assert_eq!(depth_f32(v, 65535.0), plain(65535.0), "depth16({v})");
        }
        // 32 bits, in f64: the same as rounding and converting.
        for k in 0..=100_000u32 {
            let v = k as f64 / 100_000.0 * u32::MAX as f64;
            for x in [v, (v.floor() + 0.5).min(u32::MAX as f64)] {
                assert_eq!(rint_u32(x), x.round_ties_even() as u32, "rint_u32({x})");
            }
        }
        // Every f32 near the top of the 24-bit range, where f32 spacing is at most one unit, and around a half,
        // where the product crosses 2^23 (0.5 · (2^24 − 1) = 2^23 − 0.5 rounds to 2^23).
        for (lo, hi) in [(0.9999f32, 1.0f32), (0.49999, 0.50001)] {
            let mut v = lo;
            while v <= hi {
                assert_eq!(depth_f32(v, 16777215.0), (v * 16777215.0).round_ties_even() as u32, "depth24({v})");
                v = f32::from_bits(v.to_bits() + 1);
            }
        }
        assert_eq!(depth_f32(0.5, 16777215.0), 1 << 23);
    }
}
