//! Texture sampling (GL 1.5 §3.8.8–§3.8.9) as llvmpipe samples (Mesa 22.3.6: gallivm `lp_bld_sample.c`,
//! `lp_bld_sample_soa.c`, `lp_bld_sample_aos.c`, with the GALLIVM_PERF defaults: no brilinear, no rho
//! approximation, one LOD per 2×2 quad), for one quad of fragments at a time.
//!
//! Input: each pixel's interpolated (s, t, r, q), pixels in llvmpipe's quad order (top left, top right, bottom
//! left, bottom right, y down). Output: each pixel's filtered RGBA in [0, 1] (after the format's swizzle; for a
//! depth texture, the comparison or the value through GL_DEPTH_TEXTURE_MODE).
//!
//! What llvmpipe does, step by step, and this module with it:
//! 1. Projection, as Mesa's fixed-function fragment program lowers TXP (also for cube maps): every coordinate
//!    times `1 / q` (a real division then a multiply, not s / q). The shadow comparator is the component after
//!    the target's coordinates (t for 1D, r for 2D) times the same reciprocal, then clamped to [0, 1].
//! 2. Cube maps (`lp_build_cube_lookup`): per pixel, the major axis (z if |r| ≥ max(|s|, |t|), else x if
//!    |s| > |t|, else y), the face, and face coordinates sc · |0.5 / ma| + 0.5. When a LOD is needed the scale is
//!    |0.5 · (1 / ma)| and the derivatives of the face coordinates come from the quad's differences (each pixel's
//!    own row and column) by the quotient rule. With a mipmap filter the LOD is per pixel (measured: the two rows
//!    of a quad get different levels), otherwise the top-left pixel's. s and t wrap CLAMP_TO_EDGE whatever was
//!    set.
//! 3. The LOD, once per quad, only when the filters differ or a mipmap filter is set (`lp_build_lod_selector`):
//!    ρ² = max((ds/dx·w)² + (dt/dx·h)² [+ (dr/dx·d)²], the same in y) from the top-right − top-left and bottom-left −
//!    top-left differences (1D: ρ = max(|ds/dx|, |ds/dy|)·w, squared afterwards); λ = ½·fastlog2(ρ²), where
//!    fastlog2 is exponent + mantissa − 1 (exact at powers of two, linear between); then + bias, min(λ, max_lod)
//!    when max_lod < 14, max(λ, min_lod) when min_lod > 0, both only when min_lod ≠ max_lod (otherwise λ =
//!    min_lod). Without bias or clamps and without linear mipmapping the level comes from the exponent directly:
//!    round(log2 ρ) with the boundary at 2^(k+½). Minified when λ > 0 (c = 0 always, never 0.5).
//! 4. Levels: NEAREST mipmapping rounds λ to nearest-even, clamped to the levels; LINEAR takes floor(λ) and
//!    floor + 1 with weight λ − floor(λ), the weight zeroed when either end clamps. Magnified quads use the base
//!    level with the magnification filter.
//! 5. Filtering, float path: u = s·size (− 0.5 for LINEAR), floor via float floor and int conversion, wrap per
//!    mode as `lp_build_sample_wrap_{nearest,linear}`, texels outside for the border modes replaced by the
//!    border colour, lerps as fused multiply-adds v0 + w·(v1 − v0) in the order x, then y, then z, then the
//!    mipmap levels. Depth comparison compares each texel, then blends the 0/1 results with the weights.
//! 6. Filtering, 8-bit path (8-bit formats, REPEAT/CLAMP_TO_EDGE, no comparison): LINEAR coordinates in 24.8
//!    fixed point, round(s·size·256) − 128 (nearest-even), weights the low 8 bits, lerps
//!    v0 + ((w·(v1 − v0) + 128) >> 8) (SSSE3 `pmulhrsw`), the mipmap weight trunc(frac·256) with the same lerp;
//!    the result converted as v · (1/255 as f32).
//!
//! Float → int conversions behave as x86's: NaN and out-of-range values give i32::MIN, which the wrap and clamp
//! arithmetic then handles as llvmpipe's does; an index llvmpipe would read out of bounds with (NaN coordinates
//! under REPEAT on non-power-of-two sizes) is clamped here instead, so nothing is ever read outside the image.
//!
//! Where softgl differs: llvmpipe runs two quads (a 4×2 block) through one 8-wide vector. When the minification
//! and magnification filters differ and the two quads of the float path fall on opposite sides of λ = 0, its
//! nearest-filtered quad is filtered by the linear code with 0/1 weights, which picks the lower texel where the
//! scaled coordinate is exactly k + ½ and the border for GL_CLAMP at exactly 0; here each quad uses its own
//! filter. That needs the other quad, which `sample_quad` does not see.
//!
//! Measured against OSMesa by `tests/sample_llvmpipe.rs` (69 cases: every filter and wrap mode, npot sizes,
//! minified chains, projective LOD, bias, LOD and level clamps, 1D, 3D, cube maps, the 8-bit formats' border
//! colours, depth comparison and modes): every pixel equal.
//!
//! Cost (`cost_per_quad` in that test, on a loaded 2-core machine): roughly 0.5 µs a quad for NEAREST, 1 µs
//! for bilinear and 2 µs for trilinear on the 8-bit path, twice that on the float path; no allocation. The
//! fused multiply-add is a library call without the `fma` target feature, and each texel fetch matches the
//! storage; a fragment kernel specialised per sampler key is the place to make this fast.

use crate::plan::texture::{DepthMode, Filter, Level, MipFilter, Sampler, Wrap, max_sse, min_sse};
use crate::plan::texturing::FastTexture;
use crate::state::texture::Texels;

/// 1/255 as llvmpipe's unorm8 → float conversion multiplies by it.
pub(crate) const INV_255: f32 = (1.0f64 / 255.0) as f32;
/// The largest float below 1 (`lp_build_fract_safe`).
const ONE_MINUS: f32 = 1.0 - 1.0 / (1u32 << 24) as f32;

/// x86's cvttps2dq: truncation, with NaN and out-of-range values giving i32::MIN.
#[inline(always)]
fn cvtt(x: f32) -> i32 {
    if (-2147483648.0..2147483648.0).contains(&x) { x as i32 } else { i32::MIN }
}

/// `f32::floor` without the library call the baseline x86-64 target makes of it (no SSE4.1 `roundps`): the
/// same value for every input, signed zeros and NaN included.
#[inline(always)]
fn floor(x: f32) -> f32 {
    if x.abs() < 8388608.0 {
        let t = (x as i32) as f32;
        let f = if t > x { t - 1.0 } else { t };
        f.copysign(x)
    } else {
        x
    }
}

/// Rounding to nearest-even (the sign of a zero result may differ from `round_ties_even`; every use here
/// converts or subtracts it, where that cannot show).
#[inline(always)]
fn round_even(x: f32) -> f32 {
    if x.abs() < 4194304.0 { (x + 12582912.0) - 12582912.0 } else { x.round_ties_even() }
}

/// x86's cvtps2dq under the default rounding: nearest-even, NaN and out-of-range i32::MIN.
#[inline(always)]
fn cvt_round(x: f32) -> i32 {
    cvtt(round_even(x))
}

#[inline(always)]
fn ifloor(x: f32) -> i32 {
    cvtt(floor(x))
}

#[inline]
fn ifloor_fract(x: f32) -> (i32, f32) {
    let f = floor(x);
    (cvtt(f), x - f)
}

#[inline(always)]
fn fract(x: f32) -> f32 {
    x - floor(x)
}

#[inline(always)]
fn fract_safe(x: f32) -> f32 {
    min_sse(fract(x), ONE_MINUS)
}

/// The float lerp: `lp_build_lerp` is a fused multiply-add on this machine's llvmpipe.
#[inline]
fn lerp(w: f32, a: f32, b: f32) -> f32 {
    w.mul_add(b - a, a)
}

#[inline]
fn lerp4(w: f32, a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
    [lerp(w, a[0], b[0]), lerp(w, a[1], b[1]), lerp(w, a[2], b[2]), lerp(w, a[3], b[3])]
}

/// The 8-bit lerp with weight w ∈ [0, 255] (pmulhrsw on (w, (b − a) << 7), masked, added modulo 256).
#[inline]
fn lerp8(w: i32, a: u8, b: u8) -> u8 {
    let d = b as i32 - a as i32;
    let r = (w * d + 128) >> 8;
    (a as i32).wrapping_add(r) as u8
}

#[inline]
fn lerp8x4(w: i32, a: [u8; 4], b: [u8; 4]) -> [u8; 4] {
    [lerp8(w, a[0], b[0]), lerp8(w, a[1], b[1]), lerp8(w, a[2], b[2]), lerp8(w, a[3], b[3])]
}

/// `lp_build_coord_mirror` with posOnly: |2·(x/2 − round(x/2))|, NaN → 0.
#[inline]
fn mirror(c: f32) -> f32 {
    let h = c * 0.5;
    let f = h - round_even(h);
    max_sse((f + f).abs(), 0.0)
}

/// `lp_build_extract_exponent(x, bias)`.
#[inline]
fn exponent(x: f32, bias: i32) -> i32 {
    ((x.to_bits() >> 23) & 0xff) as i32 - 127 + bias
}

/// `lp_build_fast_log2`: (exponent − 1) + mantissa in [1, 2).
#[inline]
fn fast_log2(x: f32) -> f32 {
    let m = f32::from_bits((x.to_bits() & 0x007f_ffff) | 0x3f80_0000);
    exponent(x, -1) as f32 + m
}

/// One axis of the float path's NEAREST wrap: the texel index, maybe outside [0, len) for the border modes.
#[inline]
fn wrap_nearest(c: f32, len: i32, len_f: f32, pot: bool, mode: Wrap) -> i32 {
    let last = len - 1;
    match mode {
        Wrap::Repeat => {
            if pot {
                ifloor(c * len_f) & last
            } else {
                cvtt(fract_safe(c) * len_f)
            }
        }
        Wrap::Clamp | Wrap::ClampToEdge => cvtt(c * len_f).min(last).max(0),
        Wrap::ClampToBorder => ifloor(c * len_f),
        Wrap::MirrorRepeat => cvtt(mirror(c) * len_f).min(last),
        Wrap::MirrorClamp | Wrap::MirrorClampToEdge => {
            let i = cvtt((c * len_f).abs());
            (i as u32).min(last as u32) as i32
        }
        Wrap::MirrorClampToBorder => cvtt((c * len_f).abs()),
    }
}

/// One axis of the float path's LINEAR wrap: the two texel indices and the weight of the second.
#[inline]
fn wrap_linear(c: f32, len: i32, len_f: f32, pot: bool, mode: Wrap) -> (i32, i32, f32) {
    let last = len - 1;
    match mode {
        Wrap::Repeat => {
            if pot {
                let (i0, w) = ifloor_fract(c * len_f - 0.5);
                (i0 & last, i0.wrapping_add(1) & last, w)
            } else {
                let u = fract(c) * len_f - 0.5;
                let (mut i0, w) = ifloor_fract(u);
                if u < 0.0 {
                    i0 = last;
                }
                let i1 = if i0 != last { i0.wrapping_add(1) } else { 0 };
                (i0, i1, w)
            }
        }
        Wrap::Clamp => {
            let u = max_sse(min_sse(c * len_f, len_f), 0.0) - 0.5;
            let (i0, w) = ifloor_fract(u);
            (i0, i0.wrapping_add(1), w)
        }
        Wrap::ClampToEdge => {
            let u = max_sse(min_sse(c * len_f, len_f) - 0.5, 0.0);
            let (i0, w) = ifloor_fract(u);
            (i0, i0.wrapping_add(1).min(last), w)
        }
        Wrap::ClampToBorder => {
            let (i0, w) = ifloor_fract(c * len_f - 0.5);
            (i0, i0.wrapping_add(1), w)
        }
        Wrap::MirrorRepeat => {
            let (i0, w) = ifloor_fract(mirror(c) * len_f - 0.5);
            (i0.max(0), i0.wrapping_add(1).min(last), w)
        }
        Wrap::MirrorClamp => {
            let u = min_sse((c * len_f).abs(), len_f) - 0.5;
            let (i0, w) = ifloor_fract(u);
            (i0, i0.wrapping_add(1), w)
        }
        Wrap::MirrorClampToEdge => {
            let u = max_sse(min_sse((c * len_f).abs(), len_f) - 0.5, 0.0);
            let (i0, w) = ifloor_fract(u);
            (i0, i0.wrapping_add(1).min(last), w)
        }
        Wrap::MirrorClampToBorder => {
            let (i0, w) = ifloor_fract((c * len_f).abs() - 0.5);
            (i0, i0.wrapping_add(1), w)
        }
    }
}

/// One axis of the 8-bit path's NEAREST wrap.
#[inline(always)]
fn wrap_nearest_aos(c: f32, len: i32, len_f: f32, pot: bool, mode: Wrap) -> i32 {
    let last = len - 1;
    let i = ifloor(c * len_f);
    match mode {
        Wrap::Repeat if pot => i & last,
        Wrap::Repeat => cvtt(fract_safe(c) * len_f),
        _ => i.max(0).min(last),
    }
}

/// One axis of the 8-bit path's LINEAR wrap: indices and the 8-bit weight.
#[inline(always)]
fn wrap_linear_aos(c: f32, len: i32, len_f: f32, pot: bool, mode: Wrap) -> (i32, i32, i32) {
    let last = len - 1;
    // s · (size << 8), rounded, minus a half texel.
    let v = cvt_round(c * ((len as u32) << 8) as f32).wrapping_add(-128);
    let (ipart, w) = (v >> 8, v & 255);
    match mode {
        Wrap::Repeat if pot => {
            let i0 = ipart & last;
            (i0, if i0 != last { i0 + 1 } else { 0 }, w)
        }
        Wrap::Repeat => {
            let v = cvt_round(fract(c) * len_f * 256.0).wrapping_add(-128);
            let (mut i0, w) = (v >> 8, v & 255);
            if i0 < 0 {
                i0 = last;
            }
            i0 = i0.min(last);
            (i0, if i0 != last { i0 + 1 } else { 0 }, w)
        }
        _ => {
            let inside = ipart >= 0 && ipart < last;
            let i0 = if ipart >= 0 { ipart } else { 0 };
            let i0 = if ipart < last { i0 } else { last };
            (i0, i0 + inside as i32, w)
        }
    }
}

/// The texel at (x, y, z) of one image, clamped into it (the caller replaced outside texels by the border).
#[inline]
fn index(level: &Level, x: i32, y: i32, z: i32) -> usize {
    let [w, h, d] = level.size;
    let x = x.clamp(0, w - 1) as usize;
    let y = y.clamp(0, h - 1) as usize;
    let z = z.clamp(0, d - 1) as usize;
    (z * h as usize + y) * w as usize + x
}

#[inline]
fn texel_f(level: &Level, face: usize, x: i32, y: i32, z: i32) -> [f32; 4] {
    let i = index(level, x, y, z);
    match &level.faces[face.min(level.faces.len() - 1)].texels {
        Texels::Unorm8(t) => {
            let u = &level.unpack;
            t.get(i).map_or([0.0; 4], |v| [0, 1, 2, 3].map(|c| (v[c] as u32 >> u[c].0) as f32 * u[c].1))
        }
        Texels::Float(t) => t.get(i).copied().unwrap_or([0.0; 4]),
    }
}

#[inline]
fn texel_u8(level: &Level, face: usize, x: i32, y: i32, z: i32) -> [u8; 4] {
    let i = index(level, x, y, z);
    match &level.faces[face.min(level.faces.len() - 1)].texels {
        Texels::Unorm8(t) => t.get(i).copied().unwrap_or([0; 4]),
        Texels::Float(t) => {
            t.get(i).map_or([0; 4], |v| v.map(|c| (crate::pipeline::saturate(c) * 255.0).round_ties_even() as u8))
        }
    }
}

/// Where one pixel samples: face coordinates, cube face, comparison reference.
#[derive(Clone, Copy, Default)]
struct Pixel {
    c: [f32; 3],
    face: usize,
    reference: f32,
}

impl Sampler {
    fn outside(&self, x: i32, y: i32, z: i32, level: &Level) -> bool {
        let (min, mag) = (self.min_filter, self.mag_filter);
        let out = |i: i32, n: i32| i < 0 || i >= n;
        (self.wrap[0].uses_border(min, mag) && out(x, level.size[0]))
            || (self.dims >= 2 && self.wrap[1].uses_border(min, mag) && out(y, level.size[1]))
            || (self.dims >= 3 && self.wrap[2].uses_border(min, mag) && out(z, level.size[2]))
    }

    /// A texel of the float path, the border colour outside, compared for a depth comparison (channel 0: 1 or 0).
    #[inline]
    fn fetch(&self, level: &Level, p: &Pixel, x: i32, y: i32, z: i32) -> [f32; 4] {
        let t = if self.outside(x, y, z, level) { self.border } else { texel_f(level, p.face, x, y, z) };
        match self.compare {
            Some(f) => [f.test(p.reference, t[0]) as u32 as f32, 0.0, 0.0, 0.0],
            None => t,
        }
    }

    /// The float path's image filter on one level.
    fn filter_soa(&self, filter: Filter, level: &Level, p: &Pixel) -> [f32; 4] {
        let (pot, wrap, dims) = (&self.pot, &self.wrap, self.dims);
        let axis = |a: usize| (level.size[a], level.size_f[a], pot[a], wrap[a]);
        if filter == Filter::Nearest {
            let mut i = [0; 3];
            for (a, v) in i.iter_mut().enumerate().take(dims) {
                let (n, nf, po, w) = axis(a);
                *v = wrap_nearest(p.c[a], n, nf, po, w);
            }
            return self.fetch(level, p, i[0], i[1], i[2]);
        }
        let mut i0 = [0; 3];
        let mut i1 = [0; 3];
        let mut w = [0.0; 3];
        for a in 0..dims {
            let (n, nf, po, m) = axis(a);
            (i0[a], i1[a], w[a]) = wrap_linear(p.c[a], n, nf, po, m);
        }
        let slice = |z: i32| -> [f32; 4] {
            if dims == 1 {
                let t0 = self.fetch(level, p, i0[0], 0, 0);
                let t1 = self.fetch(level, p, i1[0], 0, 0);
                return if self.compare.is_some() {
                    [masklerp(w[0], t0[0], t1[0]), 0.0, 0.0, 0.0]
                } else {
                    lerp4(w[0], t0, t1)
                };
            }
            let t00 = self.fetch(level, p, i0[0], i0[1], z);
            let t01 = self.fetch(level, p, i1[0], i0[1], z);
            let t10 = self.fetch(level, p, i0[0], i1[1], z);
            let t11 = self.fetch(level, p, i1[0], i1[1], z);
            if self.compare.is_some() {
                let v0 = masklerp(w[0], t00[0], t01[0]);
                let v1 = masklerp(w[0], t10[0], t11[0]);
                [lerp(w[1], v0, v1), 0.0, 0.0, 0.0]
            } else {
                lerp4(w[1], lerp4(w[0], t00, t01), lerp4(w[0], t10, t11))
            }
        };
        if dims == 3 { lerp4(w[2], slice(i0[2]), slice(i1[2])) } else { slice(0) }
    }

    /// The 8-bit path's image filter on one level.
    fn filter_aos(&self, filter: Filter, level: &Level, p: &Pixel) -> [u8; 4] {
        let (pot, wrap, dims) = (&self.pot, &self.wrap, self.dims);
        if filter == Filter::Nearest {
            let mut i = [0; 3];
            for (a, v) in i.iter_mut().enumerate().take(dims) {
                *v = wrap_nearest_aos(p.c[a], level.size[a], level.size_f[a], pot[a], wrap[a]);
            }
            return texel_u8(level, p.face, i[0], i[1], i[2]);
        }
        let mut i0 = [0; 3];
        let mut i1 = [0; 3];
        let mut w = [0; 3];
        for a in 0..dims {
            (i0[a], i1[a], w[a]) = wrap_linear_aos(p.c[a], level.size[a], level.size_f[a], pot[a], wrap[a]);
        }
        let slice = |z: i32| -> [u8; 4] {
            if dims == 1 {
                return lerp8x4(w[0], texel_u8(level, p.face, i0[0], 0, 0), texel_u8(level, p.face, i1[0], 0, 0));
            }
            let t00 = texel_u8(level, p.face, i0[0], i0[1], z);
            let t01 = texel_u8(level, p.face, i1[0], i0[1], z);
            let t10 = texel_u8(level, p.face, i0[0], i1[1], z);
            let t11 = texel_u8(level, p.face, i1[0], i1[1], z);
            lerp8x4(w[1], lerp8x4(w[0], t00, t01), lerp8x4(w[0], t10, t11))
        };
        if dims == 3 { lerp8x4(w[2], slice(i0[2]), slice(i1[2])) } else { slice(0) }
    }

    /// The quad's LOD (`lp_build_lod_selector`): (minified, integer part, fraction for linear mipmapping).
    #[inline(always)]
    fn lod(&self, rho: f32, squared: bool) -> (bool, i32, f32) {
        let lod = if self.min_max_lod_equal {
            self.min_lod
        } else {
            if !self.bias_non_zero && !self.apply_max_lod && !self.apply_min_lod && self.mip_filter != MipFilter::Linear
            {
                let ipart = if squared { exponent(rho, 1) >> 1 } else { exponent(rho * std::f32::consts::SQRT_2, 0) };
                return (rho > 1.0, ipart, 0.0);
            }
            let rho = if squared { rho } else { rho * rho };
            let mut lod = fast_log2(rho) * 0.5;
            if self.bias_non_zero {
                lod += self.lod_bias;
            }
            if self.apply_max_lod {
                lod = min_sse(lod, self.max_lod);
            }
            if self.apply_min_lod {
                lod = max_sse(lod, self.min_lod);
            }
            lod
        };
        match self.mip_filter {
            MipFilter::Linear => {
                let (i, f) = ifloor_fract(lod);
                (lod > 0.0, i, f)
            }
            MipFilter::Nearest => (lod > 0.0, cvt_round(lod), 0.0),
            MipFilter::None => (lod > 0.0, 0, 0.0),
        }
    }

    /// The levels (relative to the base) and the weight of the second (`lp_build_{nearest,linear}_mip_level`).
    #[inline(always)]
    fn levels_for(&self, ipart: i32, fpart: f32) -> (usize, usize, f32) {
        let last = self.levels.len() as i32 - 1;
        match self.mip_filter {
            MipFilter::None => (0, 0, 0.0),
            MipFilter::Nearest => {
                let l = ipart.min(last).max(0) as usize;
                (l, l, 0.0)
            }
            MipFilter::Linear => {
                let (mut l0, mut l1, mut f) = (ipart, ipart.wrapping_add(1), fpart);
                if l0 < 0 {
                    (l0, l1, f) = (0, 0, 0.0);
                }
                if l0 >= last {
                    (l0, l1, f) = (last, last, 0.0);
                }
                (l0 as usize, l1 as usize, f)
            }
        }
    }

    /// Face selection and face coordinates for a cube map; with `derivs`, each pixel's ρ² (llvmpipe takes a LOD
    /// per pixel for cube maps: derivatives along its row and column of the quad, through its own face).
    fn cube(&self, pc: &[[f32; 3]; 4], px: &mut [Pixel; 4], derivs: bool) -> [f32; 4] {
        let mut rho = [0.0; 4];
        for (i, p) in px.iter_mut().enumerate() {
            let [s, t, r] = pc[i];
            let (as_, at, ar) = (s.abs(), t.abs(), r.abs());
            let axis = if ar >= max_sse(as_, at) {
                2
            } else if as_ > at {
                0
            } else {
                1
            };
            let ma = pc[i][axis];
            let neg = ma.is_sign_negative();
            // The minor coordinates with their mirroring, for a coordinate vector (also for derivatives).
            let minor = |v: [f32; 3]| -> (f32, f32) {
                match axis {
                    0 => (if neg { v[2] } else { -v[2] }, -v[1]),
                    1 => (v[0], if neg { -v[2] } else { v[2] }),
                    _ => (if neg { -v[0] } else { v[0] }, -v[1]),
                }
            };
            let (sc, tc) = minor(pc[i]);
            let scale = if derivs {
                let ima = 1.0 / ma;
                let imahalf = 0.5 * ima;
                // lp_build_ddx: right − left in the pixel's row; lp_build_ddy: bottom − top in its column.
                let (l, rt) = if i < 2 { (0, 1) } else { (2, 3) };
                let (tp, b) = if i % 2 == 0 { (0, 2) } else { (1, 3) };
                let d = |a: usize, b: usize| [pc[b][0] - pc[a][0], pc[b][1] - pc[a][1], pc[b][2] - pc[a][2]];
                let (ddx, ddy) = (d(l, rt), d(tp, b));
                let (sdx, tdx) = minor(ddx);
                let (sdy, tdy) = minor(ddy);
                let madx = ddx[axis] * ima;
                let mady = ddy[axis] * ima;
                let dsdx = (sdx - madx * sc) * imahalf;
                let dtdx = (tdx - madx * tc) * imahalf;
                let dsdy = (sdy - mady * sc) * imahalf;
                let dtdy = (tdy - mady * tc) * imahalf;
                let (w, h) = (self.levels[0].size_f[0], self.levels[0].size_f[1]);
                let sq = |v: f32| v * v;
                let rx = sq(w * dsdx) + sq(h * dtdx);
                let ry = sq(w * dsdy) + sq(h * dtdy);
                rho[i] = max_sse(rx, ry);
                imahalf.abs()
            } else {
                let a = ma.abs();
                if a > 0.0 { 0.5 / a } else { 0.0 }
            };
            p.c = [sc * scale + 0.5, tc * scale + 0.5, 0.0];
            p.face = 2 * axis + neg as usize;
        }
        rho
    }

    /// ρ (1D) or ρ² (2D, 3D) of a quad from its projected coordinates (`lp_build_rho`, no approximation).
    fn rho(&self, pc: &[[f32; 3]; 4]) -> f32 {
        let size = &self.levels[0].size_f;
        if self.dims == 1 {
            let dx = (pc[1][0] - pc[0][0]).abs();
            let dy = (pc[2][0] - pc[0][0]).abs();
            return max_sse(dx, dy) * size[0];
        }
        let sq = |v: f32| v * v;
        let mut rx = sq((pc[1][0] - pc[0][0]) * size[0]) + sq((pc[1][1] - pc[0][1]) * size[1]);
        let mut ry = sq((pc[2][0] - pc[0][0]) * size[0]) + sq((pc[2][1] - pc[0][1]) * size[1]);
        if self.dims == 3 {
            rx += sq((pc[1][2] - pc[0][2]) * size[2]);
            ry += sq((pc[2][2] - pc[0][2]) * size[2]);
        }
        max_sse(rx, ry)
    }

    /// The final swizzle of a depth texture's value or comparison result.
    #[inline]
    fn depth_swizzle(&self, d: f32) -> [f32; 4] {
        match self.depth_mode {
            DepthMode::Luminance => [d, d, d, 1.0],
            DepthMode::Intensity => [d; 4],
            DepthMode::Alpha => [0.0, 0.0, 0.0, d],
            DepthMode::Red => [d, 0.0, 0.0, 1.0],
        }
    }
}

/// Samples one 2×2 quad of fragments: pixels (x0, y0), (x0+1, y0), (x0, y0+1), (x0+1, y0+1) with x0, y0 even, in
/// window coordinates with y down from the top row (llvmpipe's orientation). `coords` are each pixel's
/// interpolated (s, t, r, q), not divided by q. Computes the LOD once per quad as llvmpipe does and writes each
/// fragment's filtered RGBA (after the format swizzle; for depth textures the comparison result through the
/// depth texture mode) in [0, 1].
pub fn sample_quad(s: &Sampler, coords: &[[f32; 4]; 4], out: &mut [[f32; 4]; 4]) {
    sample_quad_masked(s, coords, 0b1111, out);
}

/// `sample_quad` for the pixels whose bit is set in `mask` (bit i: pixel i of the quad); the LOD is the quad's
/// whatever the mask, and the other pixels of `out` are left as they are.
pub fn sample_quad_masked(s: &Sampler, coords: &[[f32; 4]; 4], mask: u8, out: &mut [[f32; 4]; 4]) {
    // TXP: coordinates times 1/q; the comparator is the component after the target's coordinates.
    let cmp = if s.dims == 1 { 1 } else { 2 };
    let mut pc = [[0.0f32; 3]; 4];
    let mut px = [Pixel::default(); 4];
    for i in 0..4 {
        let inv = 1.0 / coords[i][3];
        pc[i] = [coords[i][0] * inv, coords[i][1] * inv, coords[i][2] * inv];
        px[i].c = pc[i];
        px[i].reference = max_sse(min_sse(coords[i][cmp] * inv, 1.0), 0.0);
    }
    let needs_lod = s.needs_lod();
    let mut lods = [(false, 0, 0.0); 4];
    if s.cube {
        let derivs = needs_lod && !s.min_max_lod_equal;
        let rho = s.cube(&pc, &mut px, derivs);
        if needs_lod {
            // Cube maps: one LOD per pixel (with a mipmap filter llvmpipe samples per-element levels).
            for (l, r) in lods.iter_mut().zip(rho) {
                *l = s.lod(r, true);
            }
            if s.mip_filter == MipFilter::None {
                lods = [lods[0]; 4];
            }
        }
    } else if needs_lod {
        lods = [s.lod(s.rho(&pc), s.dims > 1); 4];
    }
    for (i, ((o, p), &(minified, ipart, fpart))) in out.iter_mut().zip(&px).zip(&lods).enumerate() {
        if mask & (1 << i) != 0 {
            *o = s.sample_pixel(p, minified, ipart, fpart);
        }
    }
}

impl Sampler {
    /// What a pixel with the LOD (`minified`, `ipart`, `fpart`) samples: the filter, the two levels and whether
    /// and by how much the second is blended in.
    #[inline(always)]
    fn choose(&self, minified: bool, ipart: i32, fpart: f32) -> (Filter, &Level, &Level, bool, f32) {
        let s = self;
        let (filter, mip) = if s.min_filter == s.mag_filter || minified {
            (s.min_filter, s.mip_filter)
        } else {
            (s.mag_filter, MipFilter::None)
        };
        let (l0, l1, f) = s.levels_for(ipart, fpart);
        let (l0, l1, f) = if mip == MipFilter::None { (l0, l0, 0.0) } else { (l0, l1, f) };
        let level0 = &s.levels[l0.min(s.levels.len() - 1)];
        let level1 = &s.levels[l1.min(s.levels.len() - 1)];
        (filter, level0, level1, mip == MipFilter::Linear && f > 0.0, f)
    }

    /// One pixel of the 8-bit path, given its (quad's) LOD, as bytes.
    #[inline(always)]
    fn sample_aos(&self, p: &Pixel, minified: bool, ipart: i32, fpart: f32) -> [u8; 4] {
        let (filter, level0, level1, blend, f) = self.choose(minified, ipart, fpart);
        let w8 = cvtt(f * 256.0);
        let c = self.filter_aos(filter, level0, p);
        if blend && w8 > 0 { lerp8x4(w8, c, self.filter_aos(filter, level1, p)) } else { c }
    }

    /// One pixel, given its (quad's) LOD.
    #[inline]
    fn sample_pixel(&self, p: &Pixel, minified: bool, ipart: i32, fpart: f32) -> [f32; 4] {
        if self.aos {
            return self.sample_aos(p, minified, ipart, fpart).map(|v| v as f32 * INV_255);
        }
        let (filter, level0, level1, blend, f) = self.choose(minified, ipart, fpart);
        let mut c = self.filter_soa(filter, level0, p);
        if blend {
            c = lerp4(f, c, self.filter_soa(filter, level1, p));
        }
        if self.depth { self.depth_swizzle(c[0]) } else { c }
    }
}

/// Fragments the fast kernels sample at once (one AVX register of f32 lanes).
pub const FAST_LANES: usize = 8;

/// One value per lane of the fast kernels.
type Lanes<T> = [T; FAST_LANES];

/// `lerp8x4` on packed RGBA: per channel ((256 − w)·a + w·b + 128) >> 8, which is `lerp8`'s
/// a + ((w·(b − a) + 128) >> 8) (both are ⌊(256·a + w·(b − a) + 128) / 256⌋, in [0, 255]), two channels in
/// the 16-bit halves of each of two words (no half can carry: at most 255·256 + 128). With w = 0 it is a.
#[inline(always)]
fn lerp8_packed(w: u32, a: u32, b: u32) -> u32 {
    let iw = 256 - w;
    let rb = (((a & 0x00FF_00FF) * iw + (b & 0x00FF_00FF) * w + 0x0080_0080) >> 8) & 0x00FF_00FF;
    let ag = (((a >> 8) & 0x00FF_00FF) * iw + ((b >> 8) & 0x00FF_00FF) * w + 0x0080_0080) & 0xFF00_FF00;
    rb | ag
}

/// `cvtt` of `f32::floor` (`ifloor`; the library floor is one instruction where the fast kernels run, and
/// equals `floor`).
#[inline(always)]
fn ifloor_fast(x: f32) -> i32 {
    cvtt(x.floor())
}

/// `cvt_round` with the library's rounding (one instruction where the fast kernels run; the same integer).
#[inline(always)]
fn cvt_round_fast(x: f32) -> i32 {
    cvtt(x.round_ties_even())
}

/// One axis of one level per lane: its size, as a float, and the 8-bit LINEAR scale `(size << 8) as f32`.
#[derive(Clone, Copy)]
struct FastAxis {
    len: Lanes<i32>,
    len_f: Lanes<f32>,
    scale: Lanes<f32>,
}

impl FastAxis {
    /// Every lane's level the base level's `base` shifted right by the lane's level (at least 1), as the sampler's
    /// levels are (`FastTexture::levels`). The sizes are below 2^23 (`FastTexture::new`), so `len << 8` is exact
    /// in i32 and as a float equals `wrap_linear_aos`'s `((len as u32) << 8) as f32`.
    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // (Indexed loops: the form LLVM vectorizes here.)
    fn shifted(base: i32, level: &Lanes<u32>) -> FastAxis {
        let mut a = FastAxis { len: [0; FAST_LANES], len_f: [0.0; FAST_LANES], scale: [0.0; FAST_LANES] };
        for k in 0..FAST_LANES {
            let l = base.wrapping_shr(level[k]).max(1);
            a.len[k] = l;
            a.len_f[k] = l as f32;
            a.scale[k] = (l << 8) as f32;
        }
        a
    }
}

/// 1.5 · 2^23: added to |x| < 2^22, the float adder rounds x to an integer (to nearest-even), which is then
/// the low bits of the sum.
const MAGIC: f32 = 12582912.0;

/// `cvt_round` of |x| < 2^22 by the float adder (`MAGIC`): vector code, where LLVM makes a saturating
/// conversion (`as i32`) lane by lane.
#[inline(always)]
fn round_small(x: f32) -> i32 {
    ((x + MAGIC).to_bits() as i32).wrapping_sub(0x4B40_0000)
}

/// `ifloor` of |x| < 2^22, as `round_small`.
#[inline(always)]
fn floor_small(x: f32) -> i32 {
    let r = (x + MAGIC) - MAGIC;
    let i = round_small(x);
    if r > x { i - 1 } else { i }
}

/// Whether every lane is below 2^22 in magnitude (not NaN): `round_small` and `floor_small` hold.
#[inline(always)]
fn all_small(x: &Lanes<f32>) -> bool {
    let mut ok = true;
    for v in x {
        ok &= v.abs() < 4194304.0;
    }
    ok
}

/// `wrap_nearest_aos` of every lane's `c` on axis `a`, with the wrap mode and the power-of-two flag as
/// constants in each arm (so that each arm's loop is vector code), then clamped into the level as `index`
/// clamps.
#[inline(always)]
#[allow(clippy::needless_range_loop)] // (Indexed loops: the form LLVM vectorizes here.)
fn lanes_nearest(c: &Lanes<f32>, a: &FastAxis, pot: bool, wrap: Wrap) -> Lanes<i32> {
    let npot_repeat = wrap == Wrap::Repeat && !pot;
    // The scaled coordinate, then its floor (REPEAT on a non-power-of-two size: its truncation, the same for
    // the fraction's product, which is not negative).
    let mut x = [0.0f32; FAST_LANES];
    if npot_repeat {
        for k in 0..FAST_LANES {
            x[k] = min_sse(c[k] - c[k].floor(), ONE_MINUS) * a.len_f[k];
        }
    } else {
        for k in 0..FAST_LANES {
            x[k] = c[k] * a.len_f[k];
        }
    }
    let mut i = [0i32; FAST_LANES];
    if all_small(&x) {
        for k in 0..FAST_LANES {
            i[k] = floor_small(x[k]);
        }
    } else if npot_repeat {
        for k in 0..FAST_LANES {
            i[k] = cvtt(x[k]);
        }
    } else {
        for k in 0..FAST_LANES {
            i[k] = ifloor_fast(x[k]);
        }
    }
    if wrap == Wrap::Repeat && pot {
        for k in 0..FAST_LANES {
            i[k] &= a.len[k] - 1;
        }
    }
    for k in 0..FAST_LANES {
        i[k] = i[k].max(0).min(a.len[k] - 1);
    }
    i
}

/// `wrap_linear_aos` of every lane's `c` on axis `a`: the two indices (inside the level) and the weight, as
/// `lanes_nearest`.
#[inline(always)]
fn lanes_linear(c: &Lanes<f32>, a: &FastAxis, pot: bool, wrap: Wrap) -> [Lanes<i32>; 3] {
    let npot_repeat = wrap == Wrap::Repeat && !pot;
    // The coordinate in 24.8 fixed point, rounded, minus half a texel.
    let mut x = [0.0f32; FAST_LANES];
    if npot_repeat {
        for k in 0..FAST_LANES {
            x[k] = (c[k] - c[k].floor()) * a.len_f[k] * 256.0;
        }
    } else {
        for k in 0..FAST_LANES {
            x[k] = c[k] * a.scale[k];
        }
    }
    let mut v = [0i32; FAST_LANES];
    if all_small(&x) {
        for k in 0..FAST_LANES {
            v[k] = round_small(x[k]).wrapping_add(-128);
        }
    } else {
        for k in 0..FAST_LANES {
            v[k] = cvt_round_fast(x[k]).wrapping_add(-128);
        }
    }
    let (mut i0, mut i1, mut w) = ([0i32; FAST_LANES], [0i32; FAST_LANES], [0i32; FAST_LANES]);
    match (wrap, pot) {
        (Wrap::Repeat, true) => {
            for k in 0..FAST_LANES {
                let last = a.len[k] - 1;
                let i = (v[k] >> 8) & last;
                (i0[k], i1[k], w[k]) = (i, if i != last { i + 1 } else { 0 }, v[k] & 255);
            }
        }
        (Wrap::Repeat, false) => {
            for k in 0..FAST_LANES {
                let last = a.len[k] - 1;
                let i = v[k] >> 8;
                let i = if i < 0 { last } else { i };
                let i = i.min(last);
                (i0[k], i1[k], w[k]) = (i, if i != last { i + 1 } else { 0 }, v[k] & 255);
            }
        }
        _ => {
            for k in 0..FAST_LANES {
                let last = a.len[k] - 1;
                let ipart = v[k] >> 8;
                let inside = ipart >= 0 && ipart < last;
                let i = if ipart >= 0 { ipart } else { 0 };
                let i = if ipart < last { i } else { last };
                (i0[k], i1[k], w[k]) = (i, i + inside as i32, v[k] & 255);
            }
        }
    }
    [i0, i1, w]
}

/// The texel indices y · width + x of every lane (inside the level for the wraps' indices, also in the lanes
/// not covered: their texels are fetched or not as the caller decides).
#[inline(always)]
fn lanes_index(x: &Lanes<i32>, y: &Lanes<i32>, width: &Lanes<i32>) -> Lanes<u32> {
    let mut i = [0u32; FAST_LANES];
    for k in 0..FAST_LANES {
        i[k] = (y[k] as u32).wrapping_mul(width[k] as u32).wrapping_add(x[k] as u32);
    }
    i
}

/// The texel at `i` of `texels`, packed (R in the low byte); 0 outside (as `texel_u8`: never, for the indices
/// the wraps give on a whole image).
#[inline(always)]
fn texel_at(texels: &[[u8; 4]], i: u32) -> u32 {
    match texels.get(i as usize) {
        Some(v) => u32::from_le_bytes(*v),
        None => 0,
    }
}

/// The texels at `i` per lane of one image (a plain loop of loads: the indices are vector code before it),
/// each index clamped to the last texel (a no-op for the wraps' indices on a whole image, and a load without
/// a branch); 0 for an empty image.
#[inline(always)]
fn gather(texels: &[[u8; 4]], i: &Lanes<u32>) -> Lanes<u32> {
    let mut out = [0u32; FAST_LANES];
    let Some(last) = texels.len().checked_sub(1) else { return out };
    for k in 0..FAST_LANES {
        out[k] = u32::from_le_bytes(texels[(i[k] as usize).min(last)]);
    }
    out
}

/// The 8-bit texels of level `l` of `f` (`FastTexture::levels`: they are 8-bit; empty past the last level).
#[inline(always)]
fn level_texels(f: &FastTexture, l: u32) -> &[[u8; 4]] {
    if let Some(img) = f.levels.get(l as usize)
        && let Texels::Unorm8(t) = &img.texels
    {
        return t;
    }
    &[]
}

/// The bilinear filter of the packed texels t00 (x0, y0), t01 (x1, y0), t10 (x0, y1), t11 (x1, y1) by the
/// weights wx, wy, lane by lane (`lerp8x4` in x, then in y).
#[inline(always)]
fn lanes_bilinear(t: &[Lanes<u32>; 4], wx: &Lanes<i32>, wy: &Lanes<i32>) -> Lanes<u32> {
    let mut out = [0u32; FAST_LANES];
    for k in 0..FAST_LANES {
        let (wx, wy) = (wx[k] as u32, wy[k] as u32);
        let row0 = lerp8_packed(wx, t[0][k], t[1][k]);
        let row1 = lerp8_packed(wx, t[2][k], t[3][k]);
        out[k] = lerp8_packed(wy, row0, row1);
    }
    out
}

/// A `FastTexture`'s GL_NEAREST samples at (s, t) per lane (already times 1/q), from its `texels`: what
/// `sample_quad` gives for a pixel of such a sampler (the 8-bit path on level 0, no LOD), packed, before the
/// conversion to floats. Every lane is sampled (a lane not covered has coordinates too, and the wraps give
/// indices inside the image whatever they are): lane by lane over arrays, so that the coordinates and indices
/// are vector code and only the loads are per lane.
#[inline(always)]
pub fn fast_nearest(
    f: &FastTexture,
    texels: &[[u8; 4]],
    s: &[f32; FAST_LANES],
    t: &[f32; FAST_LANES],
) -> [u32; FAST_LANES] {
    let base = [0u32; FAST_LANES];
    let (ax, ay) = (FastAxis::shifted(f.size[0], &base), FastAxis::shifted(f.size[1], &base));
    let x = lanes_nearest(s, &ax, f.pot[0], f.wrap[0]);
    let y = lanes_nearest(t, &ay, f.pot[1], f.wrap[1]);
    gather(texels, &lanes_index(&x, &y, &ax.len))
}

/// A `FastTexture`'s GL_LINEAR samples, as `fast_nearest`: the 8-bit path's bilinear filter.
#[inline(always)]
pub fn fast_linear(
    f: &FastTexture,
    texels: &[[u8; 4]],
    s: &[f32; FAST_LANES],
    t: &[f32; FAST_LANES],
) -> [u32; FAST_LANES] {
    let base = [0u32; FAST_LANES];
    let (ax, ay) = (FastAxis::shifted(f.size[0], &base), FastAxis::shifted(f.size[1], &base));
    let [x0, x1, wx] = lanes_linear(s, &ax, f.pot[0], f.wrap[0]);
    let [y0, y1, wy] = lanes_linear(t, &ay, f.pot[1], f.wrap[1]);
    let w = &ax.len;
    let t = [
        gather(texels, &lanes_index(&x0, &y0, w)),
        gather(texels, &lanes_index(&x1, &y0, w)),
        gather(texels, &lanes_index(&x0, &y1, w)),
        gather(texels, &lanes_index(&x1, &y1, w)),
    ];
    lanes_bilinear(&t, &wx, &wy)
}

/// The image filter of a `FastTexture` on each lane's `level` (`Sampler::filter_aos` for such a sampler): the
/// indices and weights as vector code, then the `live` lanes' texels fetched from their own level's image.
#[inline(always)]
fn fast_level(
    f: &FastTexture,
    filter: Filter,
    live: &Lanes<bool>,
    level: &Lanes<u32>,
    s: &Lanes<f32>,
    t: &Lanes<f32>,
) -> Lanes<u32> {
    let (ax, ay) = (FastAxis::shifted(f.size[0], level), FastAxis::shifted(f.size[1], level));
    let mut out = [0u32; FAST_LANES];
    if filter == Filter::Nearest {
        let x = lanes_nearest(s, &ax, f.pot[0], f.wrap[0]);
        let y = lanes_nearest(t, &ay, f.pot[1], f.wrap[1]);
        let i = lanes_index(&x, &y, &ax.len);
        for k in 0..FAST_LANES {
            if live[k] {
                let texels = level_texels(f, level[k]);
                out[k] = texel_at(texels, i[k]);
            }
        }
        return out;
    }
    let [x0, x1, wx] = lanes_linear(s, &ax, f.pot[0], f.wrap[0]);
    let [y0, y1, wy] = lanes_linear(t, &ay, f.pot[1], f.wrap[1]);
    let w = &ax.len;
    let i = [lanes_index(&x0, &y0, w), lanes_index(&x1, &y0, w), lanes_index(&x0, &y1, w), lanes_index(&x1, &y1, w)];
    let mut t = [[0u32; FAST_LANES]; 4];
    for k in 0..FAST_LANES {
        if live[k] {
            let texels = level_texels(f, level[k]);
            for c in 0..4 {
                t[c][k] = texel_at(texels, i[c][k]);
            }
        }
    }
    lanes_bilinear(&t, &wx, &wy)
}

/// A `FastTexture` with a mipmap filter (its sampler `sm`: 2D, the 8-bit path, one image filter for both)
/// sampled with a LOD, for the fast kernels' mipmapped form: each lane's (s, t) (times 1/q) and the projected
/// (s, t) of its quad's top-left, top-right and bottom-left pixels (`quad`), from which the LOD comes as
/// `sample_quad` computes it (`Sampler::rho`, `lod`, `levels_for`, `sample_aos`: the same operations, lane by
/// lane as vector code, the flags of the sampler's LOD state being the same for every lane); the filtered texels
/// packed (R in the low byte) of the `live` lanes (unspecified in the others).
#[inline(always)]
pub fn fast_mipmapped(
    f: &FastTexture,
    sm: &Sampler,
    live: &[bool; FAST_LANES],
    s: &[f32; FAST_LANES],
    t: &[f32; FAST_LANES],
    quad: &[[[f32; FAST_LANES]; 2]; 3],
) -> [u32; FAST_LANES] {
    let size = sm.levels[0].size_f;
    let sq = |v: f32| v * v;
    let mut rho = [0.0f32; FAST_LANES];
    for k in 0..FAST_LANES {
        let d = |c: usize, a: usize| (quad[c][a][k] - quad[0][a][k]) * size[a];
        rho[k] = max_sse(sq(d(1, 0)) + sq(d(1, 1)), sq(d(2, 0)) + sq(d(2, 1)));
    }
    // `Sampler::lod` with ρ²: the integer part and the fraction of each lane's LOD.
    let (mut ipart, mut fpart) = ([0i32; FAST_LANES], [0.0f32; FAST_LANES]);
    let shortcut = !sm.bias_non_zero && !sm.apply_max_lod && !sm.apply_min_lod && sm.mip_filter != MipFilter::Linear;
    if !sm.min_max_lod_equal && shortcut {
        for k in 0..FAST_LANES {
            ipart[k] = exponent(rho[k], 1) >> 1;
        }
    } else {
        let mut lod = [sm.min_lod; FAST_LANES];
        if !sm.min_max_lod_equal {
            for k in 0..FAST_LANES {
                let r = rho[k];
                let m = f32::from_bits((r.to_bits() & 0x007f_ffff) | 0x3f80_0000);
                let mut l = (exponent(r, -1) as f32 + m) * 0.5;
                if sm.bias_non_zero {
                    l += sm.lod_bias;
                }
                if sm.apply_max_lod {
                    l = min_sse(l, sm.max_lod);
                }
                if sm.apply_min_lod {
                    l = max_sse(l, sm.min_lod);
                }
                lod[k] = l;
            }
        }
        match sm.mip_filter {
            MipFilter::Linear => {
                let small = all_small(&lod);
                for k in 0..FAST_LANES {
                    let fl = lod[k].floor();
                    fpart[k] = lod[k] - fl;
                    ipart[k] = if small { floor_small(lod[k]) } else { cvtt(fl) };
                }
            }
            MipFilter::Nearest => {
                if all_small(&lod) {
                    for k in 0..FAST_LANES {
                        ipart[k] = round_small(lod[k]);
                    }
                } else {
                    for k in 0..FAST_LANES {
                        ipart[k] = cvt_round_fast(lod[k]);
                    }
                }
            }
            MipFilter::None => {}
        }
    }
    // `levels_for` and `sample_aos`'s blend: the two levels and the 8-bit weight of the second (0 when the
    // second is not blended in, which `lerp8_packed` then leaves out exactly).
    let last = sm.levels.len() as i32 - 1;
    let (mut l0, mut l1, mut w8) = ([0u32; FAST_LANES], [0u32; FAST_LANES], [0u32; FAST_LANES]);
    match sm.mip_filter {
        MipFilter::None => {}
        MipFilter::Nearest => {
            for k in 0..FAST_LANES {
                l0[k] = ipart[k].min(last).max(0) as u32;
            }
        }
        MipFilter::Linear => {
            for k in 0..FAST_LANES {
                let (mut a, mut b, mut w) = (ipart[k], ipart[k].wrapping_add(1), fpart[k]);
                let low = a < 0;
                a = if low { 0 } else { a };
                b = if low { 0 } else { b };
                w = if low { 0.0 } else { w };
                let high = a >= last;
                a = if high { last } else { a };
                b = if high { last } else { b };
                w = if high { 0.0 } else { w };
                l0[k] = a as u32;
                l1[k] = b as u32;
                // w ∈ (0, 1) when positive: its product's truncation is its floor.
                w8[k] = if w > 0.0 { floor_small(w * 256.0).max(0) as u32 } else { 0 };
            }
        }
    }
    let filter = sm.min_filter;
    let c0 = fast_level(f, filter, live, &l0, s, t);
    let mut blend = [false; FAST_LANES];
    for k in 0..FAST_LANES {
        blend[k] = live[k] && w8[k] > 0;
    }
    if !blend.contains(&true) {
        return c0;
    }
    let c1 = fast_level(f, filter, &blend, &l1, s, t);
    let mut out = [0u32; FAST_LANES];
    for k in 0..FAST_LANES {
        out[k] = lerp8_packed(w8[k], c0[k], c1[k]);
    }
    out
}

/// `lp_build_masklerp`: the weights of the texels whose comparison passed, summed.
#[inline]
fn masklerp(w: f32, m0: f32, m1: f32) -> f32 {
    let a = if m1 != 0.0 { w } else { 0.0 };
    let b = if m0 != 0.0 { 1.0 - w } else { 0.0 };
    a + b
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::enums::*;
    use crate::state::texture::{Target, TexFormat, TexImage, TexObject};
    use std::sync::Arc;

    fn rgba(w: u32, h: u32, f: impl Fn(u32, u32) -> [u8; 4]) -> Arc<TexImage> {
        let mut t = Vec::new();
        for y in 0..h {
            for x in 0..w {
                t.push(f(x, y));
            }
        }
        Arc::new(TexImage {
            width: w,
            height: h,
            depth: 1,
            border: 0,
            internal_format: GL_RGBA,
            format: TexFormat::Rgba8,
            texels: Texels::Unorm8(t),
            depth32: Vec::new(),
            compressed: None,
        })
    }

    fn sampler(img: Arc<TexImage>, min: u32, mag: u32, wrap: u32) -> Sampler {
        let mut obj = TexObject::new(1, Target::Tex2D);
        obj.images[0][0] = Some(img);
        obj.params.min_filter = min;
        obj.params.mag_filter = mag;
        obj.params.wrap = [wrap; 3];
        Sampler::new(&obj, 0.0).unwrap()
    }

    fn quad(s0: f32, t0: f32, ds: f32, dt: f32) -> [[f32; 4]; 4] {
        [[s0, t0, 0.0, 1.0], [s0 + ds, t0, 0.0, 1.0], [s0, t0 + dt, 0.0, 1.0], [s0 + ds, t0 + dt, 0.0, 1.0]]
    }

    #[test]
    fn packed_lerp_equals_lerp8() {
        for w in 0..256u32 {
            for a in 0..256u32 {
                for b in (0..256u32).step_by(5).chain([254, 255]) {
                    let (pa, pb) =
                        (a | (255 - a) << 8 | b << 16 | (a ^ b) << 24, b | (255 - b) << 8 | a << 16 | w << 24);
                    let want = lerp8x4(w as i32, pa.to_le_bytes(), pb.to_le_bytes());
                    assert_eq!(lerp8_packed(w, pa, pb).to_le_bytes(), want, "w {w} a {a} b {b}");
                }
            }
        }
    }

    #[test]
    fn lerp8_rounds_as_pmulhrsw() {
        assert_eq!(lerp8(128, 0, 255), 128); // (128·255 + 128) >> 8 = 128
        assert_eq!(lerp8(128, 255, 0), 128); // 255 + ((−32640 + 128) >> 8) = 255 − 127
        assert_eq!(lerp8(0, 7, 200), 7);
        assert_eq!(lerp8(255, 0, 255), 254); // never reaches the second value
        assert_eq!(lerp8(1, 0, 255), 1);
    }

    #[test]
    fn floor_and_rounding_without_library_calls() {
        let mut rng = 0x1234_5678u32;
        let special =
            [0.0, -0.0, 0.5, -0.5, 1.5, 2.5, -2.5, 8388607.5, -8388607.5, 4194303.5, 1e20, -1e20, f32::MIN_POSITIVE];
        for i in 0..200_000 {
            rng = rng.wrapping_mul(1664525).wrapping_add(1013904223);
            let x = if i < special.len() { special[i] } else { f32::from_bits(rng) };
            if x.is_nan() {
                assert!(floor(x).is_nan() && round_even(x).is_nan());
                continue;
            }
            assert_eq!(floor(x).to_bits(), x.floor().to_bits(), "floor({x:e})");
            assert_eq!(round_even(x), x.round_ties_even(), "round({x:e})");
        }
    }

    #[test]
    fn conversions_behave_as_x86() {
        assert_eq!(cvtt(f32::NAN), i32::MIN);
        assert_eq!(cvtt(3e9), i32::MIN);
        assert_eq!(cvtt(-2.7), -2);
        assert_eq!(cvt_round(2.5), 2);
        assert_eq!(cvt_round(3.5), 4);
        assert_eq!(ifloor(-0.5), -1);
        assert_eq!(fast_log2(8.0), 3.0);
        assert_eq!(fast_log2(12.0), 3.5, "linear between powers of two");
        assert_eq!(fract_safe(-1e-10), ONE_MINUS);
    }

    #[test]
    fn nearest_picks_the_texel_under_the_centre() {
        let img = rgba(4, 4, |x, y| [(x * 60) as u8, (y * 60) as u8, 0, 255]);
        for aos in [true, false] {
            let mut s = sampler(img.clone(), GL_NEAREST, GL_NEAREST, GL_REPEAT);
            s.aos = aos;
            let mut out = [[0.0; 4]; 4];
            sample_quad(&s, &quad(0.125, 0.375, 0.25, 0.25), &mut out);
            assert_eq!(out[0][0], 0.0);
            assert_eq!(out[0][1], 60.0 * INV_255);
            assert_eq!(out[3][0], 60.0 * INV_255);
            assert_eq!(out[3][1], 120.0 * INV_255);
            // REPEAT wraps 1.125 to texel 0, −0.125 to texel 3.
            sample_quad(&s, &quad(1.125, -0.125, 0.0, 0.0), &mut out);
            assert_eq!(out[0][0], 0.0);
            assert_eq!(out[0][1], 180.0 * INV_255);
        }
    }

    #[test]
    fn bilinear_fixed_point_and_float_paths() {
        let img = rgba(2, 1, |x, _| if x == 0 { [0, 0, 0, 0] } else { [255, 255, 255, 255] });
        // s = 0.5 is between the two texel centres: weight 128/256 in fixed point, 0.5 in float.
        let mut s = sampler(img.clone(), GL_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE);
        let mut out = [[0.0; 4]; 4];
        sample_quad(&s, &quad(0.5, 0.5, 0.0, 0.0), &mut out);
        assert_eq!(out[0][0], 128.0 * INV_255);
        s.aos = false;
        sample_quad(&s, &quad(0.5, 0.5, 0.0, 0.0), &mut out);
        assert_eq!(out[0][0], 0.5);
        // CLAMP_TO_BORDER with a red border: at s = 0 half the border blends in.
        let mut obj = TexObject::new(1, Target::Tex2D);
        obj.images[0][0] = Some(img);
        obj.params.min_filter = GL_LINEAR;
        obj.params.wrap = [GL_CLAMP_TO_BORDER; 3];
        obj.params.border_color = [1.0, 0.0, 0.0, 1.0];
        let s = Sampler::new(&obj, 0.0).unwrap();
        assert!(!s.aos);
        sample_quad(&s, &quad(0.0, 0.5, 0.0, 0.0), &mut out);
        assert_eq!(out[0], [0.5, 0.0, 0.0, 0.5], "half border (1, 0, 0, 1), half texel (0, 0, 0, 0)");
    }

    #[test]
    fn lod_selects_levels_per_quad() {
        let mut obj = TexObject::new(1, Target::Tex2D);
        obj.images[0][0] = Some(rgba(8, 8, |_, _| [255, 0, 0, 255]));
        obj.images[0][1] = Some(rgba(4, 4, |_, _| [0, 255, 0, 255]));
        obj.images[0][2] = Some(rgba(2, 2, |_, _| [0, 0, 255, 255]));
        obj.images[0][3] = Some(rgba(1, 1, |_, _| [0, 0, 0, 255]));
        obj.params.min_filter = GL_NEAREST_MIPMAP_NEAREST;
        obj.params.mag_filter = GL_NEAREST;
        let s = Sampler::new(&obj, 0.0).unwrap();
        let mut out = [[0.0; 4]; 4];
        // One texel per pixel: level 0; two: ρ = 2, level 1; four: level 2.
        for (step, want) in [(0.125, 0), (0.25, 1), (0.5, 2), (1.0, 3)] {
            sample_quad(&s, &quad(0.0, 0.0, step, step), &mut out);
            let c = out[0];
            let got = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]]
                .iter()
                .position(|v| v[..] == c[..3]);
            assert_eq!(got, Some(want), "step {step}");
        }
        // The boundary of NEAREST mipmapping is at ρ = 2^(k+½): 1.4 texels per pixel stays on level 0.
        sample_quad(&s, &quad(0.0, 0.0, 1.4 / 8.0, 0.0), &mut out);
        assert_eq!(out[0][0], 1.0);
        sample_quad(&s, &quad(0.0, 0.0, 1.42 / 8.0, 0.0), &mut out);
        assert_eq!(out[0][1], 1.0);
    }

    #[test]
    fn hostile_coordinates_never_panic() {
        let vals = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e30, -1e30, 0.0, -0.0, 1e-40, 0.5];
        for wrap in [GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT] {
            for (min, mag) in
                [(GL_NEAREST, GL_NEAREST), (GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR), (GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR)]
            {
                for w in [3u32, 4] {
                    let mut obj = TexObject::new(1, Target::Tex2D);
                    obj.images[0][0] = Some(rgba(w, w, |x, y| [x as u8, y as u8, 0, 255]));
                    let mut lw = w;
                    let mut l = 1;
                    while lw > 1 {
                        lw /= 2;
                        obj.images[0][l] = Some(rgba(lw, lw, |_, _| [9; 4]));
                        l += 1;
                    }
                    obj.params.min_filter = min;
                    obj.params.mag_filter = mag;
                    obj.params.wrap = [wrap; 3];
                    let s = Sampler::new(&obj, 0.0).unwrap();
                    let mut out = [[0.0; 4]; 4];
                    for &a in &vals {
                        for &b in &vals {
                            let c = [[a, b, a, 1.0], [b, a, 0.0, b], [a, a, b, 0.0], [b, b, a, a]];
                            sample_quad(&s, &c, &mut out);
                        }
                    }
                }
            }
        }
    }
}
