//! The texture environment's arithmetic (GL 1.5 §3.8.13): how the fragment stage applies each enabled unit's
//! `EnvStage` (derived in `plan::texenv`, which says how Mesa turns the legacy modes into COMBINE state).
//!
//! Mesa's `ff_fragment_shader.cpp` emits, per unit, in f32 (`EnvStage::apply`), with no fused multiply-add
//! (llvmpipe lowers ffma, and nothing fuses the separate multiply and add):
//!
//! ```text
//! operand   SRC_COLOR: s   ONE_MINUS_SRC_COLOR: 1 − s   SRC_ALPHA: s.a   ONE_MINUS_SRC_ALPHA: 1 − s.a
//! REPLACE a0        MODULATE a0·a1        ADD a0 + a1        ADD_SIGNED (a0 + a1) + (−0.5)
//! INTERPOLATE a0·a2 + a1·(1 − a2)         SUBTRACT a0 − a1
//! DOT3_RGB(A) (2·a0.r − 1)(2·a1.r − 1) + (… g) + (… b), summed r, g, b, in every channel (alpha too for _RGBA)
//! MODULATE_ADD_ATI a0·a2 + a1   MODULATE_SIGNED_ADD_ATI (a0·a2 + a1) + (−0.5)   MODULATE_SUBTRACT_ATI a0·a2 − a1
//! GL_COMBINE4_NV (the same state, a fourth source and operand): ADD a0·a1 + a2·a3, ADD_SIGNED
//! (a0·a1 + −0.5) + a2·a3 (NIR's reassociation again); the other functions as under GL_COMBINE
//! ```
//!
//! The result is clamped to [0, 1] (NaN to 0) when the function can leave the range (not after REPLACE,
//! MODULATE or INTERPOLATE) and, with a scale of 2 or 4, multiplied by the scale and clamped (so with a scale it
//! is clamped once, after the multiply; the EXT dot3 functions ignore the scales). Sources: GL_TEXTURE is the
//! unit's texel, GL_TEXTUREn unit n's texel ((0, 0, 0, 0) when unit n is not enabled: Mesa's `dummy_tex`),
//! GL_CONSTANT the unit's GL_TEXTURE_ENV_COLOR (clamped when set), GL_PRIMARY_COLOR the fragment's colour,
//! GL_PREVIOUS the previous enabled unit's result, GL_ZERO and GL_ONE (ATI_texture_env_combine3) 0 and 1.
//! Units that are disabled or whose texture is incomplete are skipped: the next unit's GL_PREVIOUS is the last
//! enabled unit's result.
//!
//! After the last unit the fragment stage adds the secondary colour's RGB (colour sum, unclamped; Mesa adds it
//! only when GL_COLOR_SUM is on or lighting is on with GL_SEPARATE_SPECULAR_COLOR), then applies fog, then the
//! framebuffer conversion clamps.

pub use crate::plan::texenv::*;

impl EnvStage {
    /// The stage's result for a fragment whose previous colour is `previous` (with `previous_products` from
    /// `products` of the stage before), primary colour `primary`, and whose units sampled `tex` (indexed by
    /// unit; (0, 0, 0, 0) for a unit that is not enabled or past the end).
    pub fn apply(
        &self,
        previous: [f32; 4],
        previous_products: [bool; 4],
        primary: [f32; 4],
        tex: &[[f32; 4]],
    ) -> [f32; 4] {
        // Whether an argument is, in the shader, a bare product (a channel of a previous MODULATE).
        let is_product = |a: &Arg, c: usize| {
            a.source == Source::Previous
                && match a.operand {
                    Operand::Color => previous_products[c],
                    Operand::Alpha => previous_products[3],
                    _ => false,
                }
        };
        let source = |s: Source| -> [f32; 4] {
            match s {
                Source::Texture(u) => tex.get(u).copied().unwrap_or([0.0; 4]),
                Source::Constant => self.constant,
                Source::Primary => primary,
                Source::Previous => previous,
                Source::Zero => [0.0; 4],
                Source::One => [1.0; 4],
            }
        };
        // The value of argument `a` in channel `c`.
        // The channel an argument takes of its source, and whether the argument is 1 − that channel.
        let channel = |a: &Arg, c: usize| -> (f32, bool) {
            let s = source(a.source);
            match a.operand {
                Operand::Color => (s[c], false),
                Operand::OneMinusColor => (s[c], true),
                Operand::Alpha => (s[3], false),
                Operand::OneMinusAlpha => (s[3], true),
            }
        };
        let value = |a: &Arg, c: usize| -> f32 {
            let (x, inverted) = channel(a, c);
            if inverted { 1.0 + -x } else { x }
        };
        let combine = |f: Func, args: &[Arg; 4], c: usize| -> f32 {
            let a = |i: usize| value(&args[i], c);
            match f {
                Func::Replace => a(0),
                Func::Modulate => a(0) * a(1),
                Func::Add => a(0) + a(1),
                // NIR moves the constant into one term, (a0 + −0.5) + a1 (and 1 − x + −0.5 is 0.5 − x), into a1
                // when a0 is a product and a1 is not ("moving out a multiplication" for a MAD).
                Func::AddSigned => {
                    if is_product(&args[0], c) && !is_product(&args[1], c) {
                        signed(channel(&args[1], c)) + a(0)
                    } else {
                        signed(channel(&args[0], c)) + a(1)
                    }
                }
                // NIR turns 1 − (1 − x) into x.
                Func::Interpolate => {
                    let (x, inverted) = channel(&args[2], c);
                    let (t, u) = if inverted { (1.0 + -x, x) } else { (x, 1.0 + -x) };
                    a(0) * t + a(1) * u
                }
                Func::Subtract => a(0) - a(1),
                Func::Dot3Rgb | Func::Dot3Rgba => {
                    let t = |i: usize, c: usize| value(&args[i], c) * 2.0 + -1.0;
                    // The three products summed from the last (NIR's reduction): (b + g) + r.
                    (t(0, 2) * t(1, 2) + t(0, 1) * t(1, 1)) + t(0, 0) * t(1, 0)
                }
                Func::ModulateAdd => a(0) * a(2) + a(1),
                Func::ModulateSignedAdd => (a(0) * a(2) + -0.5) + a(1),
                Func::ModulateSubtract => a(0) * a(2) - a(1),
                Func::AddProducts => a(0) * a(1) + a(2) * a(3),
                Func::AddProductsSigned => (a(0) * a(1) + -0.5) + a(2) * a(3),
            }
        };
        let (frgb, args_rgb) = &self.rgb;
        let (fa, args_a) = &self.alpha;
        let dot3_rgba = *frgb == Func::Dot3Rgba;
        // With a scale Mesa clamps every channel after the multiply (a clamp before it, when the function
        // needs one, changes nothing: the scales are powers of two); without, only after the functions that
        // can leave [0, 1].
        let scaled = self.scale != [1.0, 1.0];
        let mut out = [0.0; 4];
        for (c, o) in out.iter_mut().enumerate() {
            let (f, args) = if c < 3 || dot3_rgba { (*frgb, args_rgb) } else { (*fa, args_a) };
            let v = combine(f, args, c) * self.scale[(c == 3) as usize];
            *o = if scaled || f.saturates() { crate::pipeline::saturate(v) } else { v };
        }
        out
    }
}

/// x − 0.5 as NIR leaves it: (x + −0.5), or (0.5 + −y) when x is 1 − y.
#[inline]
fn signed((x, inverted): (f32, bool)) -> f32 {
    if inverted { 0.5 + -x } else { x + -0.5 }
}

/// Applies the enabled units' stages in order to a fragment: `primary` its primary colour (clamped, as the
/// fragment shader receives it), `tex[u]` unit u's sampled texel ((0, 0, 0, 0) for units that are not enabled,
/// which GL_TEXTUREn crossbar sources then read); returns the colour after the last stage (`primary` when there
/// is none).
pub fn apply(stages: &[EnvStage], primary: [f32; 4], tex: &[[f32; 4]]) -> [f32; 4] {
    let mut products = [false; 4];
    let mut colour = primary;
    for s in stages {
        colour = s.apply(colour, products, primary, tex);
        products = s.products(products);
    }
    colour
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::enums::*;
    use crate::state::texture::TexEnv;

    fn env(mode: u32) -> TexEnv {
        TexEnv { mode, color: [0.25, 0.5, 0.75, 1.0], ..TexEnv::default() }
    }

    const PRIMARY: [f32; 4] = [0.5, 0.25, 1.0, 0.5];
    const TEXEL: [f32; 4] = [0.5, 1.0, 0.0, 0.25];

    fn one(mode: u32, format: u32, texel: [f32; 4]) -> [f32; 4] {
        apply(&[EnvStage::new(0, &env(mode), format)], PRIMARY, &[texel])
    }

    #[test]
    fn legacy_modes_follow_table_3_22() {
        // RGBA: REPLACE Ct At; MODULATE Cf·Ct Af·At; DECAL Cf(1−At)+Ct·At Af; BLEND Cf(1−Ct)+Cc·Ct Af·At;
        // ADD Cf+Ct Af·At.
        assert_eq!(one(GL_REPLACE, GL_RGBA, TEXEL), TEXEL);
        assert_eq!(one(GL_MODULATE, GL_RGBA, TEXEL), [0.25, 0.25, 0.0, 0.125]);
        assert_eq!(one(GL_DECAL, GL_RGBA, TEXEL), [0.5, 0.4375, 0.75, 0.5]);
        assert_eq!(one(GL_BLEND, GL_RGBA, TEXEL), [0.375, 0.5, 1.0, 0.125]);
        assert_eq!(one(GL_ADD, GL_RGBA, TEXEL), [1.0, 1.0, 1.0, 0.125]);
        // RGB: alpha is the fragment's.
        let rgb = [0.5, 1.0, 0.0, 1.0];
        assert_eq!(one(GL_REPLACE, GL_RGB, rgb), [0.5, 1.0, 0.0, 0.5]);
        assert_eq!(one(GL_DECAL, GL_RGB, rgb), [0.5, 1.0, 0.0, 0.5]);
        // ALPHA: colour is the fragment's.
        let a = [0.0, 0.0, 0.0, 0.25];
        assert_eq!(one(GL_REPLACE, GL_ALPHA, a), [0.5, 0.25, 1.0, 0.25]);
        assert_eq!(one(GL_MODULATE, GL_ALPHA, a), [0.5, 0.25, 1.0, 0.125]);
        assert_eq!(one(GL_BLEND, GL_ALPHA, a), [0.5, 0.25, 1.0, 0.125]);
        assert_eq!(one(GL_ADD, GL_ALPHA, a), [0.5, 0.25, 1.0, 0.125]);
        // Mesa: DECAL on ALPHA, LUMINANCE and INTENSITY passes the fragment through.
        assert_eq!(one(GL_DECAL, GL_ALPHA, a), PRIMARY);
        assert_eq!(one(GL_DECAL, GL_INTENSITY, [0.5; 4]), PRIMARY);
        // INTENSITY: BLEND's alpha is Af(1−It)+Ac·It, ADD's Af+It.
        let i = [0.5; 4];
        assert_eq!(one(GL_BLEND, GL_INTENSITY, i), [0.375, 0.375, 0.875, 0.75]);
        assert_eq!(one(GL_ADD, GL_INTENSITY, i), [1.0, 0.75, 1.0, 1.0]);
        // LUMINANCE keeps the fragment's alpha; LUMINANCE_ALPHA modulates it.
        assert_eq!(one(GL_MODULATE, GL_LUMINANCE, [0.5, 0.5, 0.5, 1.0]), [0.25, 0.125, 0.5, 0.5]);
        assert_eq!(one(GL_MODULATE, GL_LUMINANCE_ALPHA, [0.5, 0.5, 0.5, 0.5]), [0.25, 0.125, 0.5, 0.25]);
    }

    fn combine(rgb: u32, alpha: u32, source: [[u32; 4]; 2], operand: [[u32; 4]; 2], scale: [f32; 2]) -> EnvStage {
        let e = TexEnv { mode: GL_COMBINE, combine: [rgb, alpha], source, operand, scale, ..env(GL_COMBINE) };
        EnvStage::new(0, &e, GL_RGBA)
    }

    const SRC: [[u32; 4]; 2] = [[GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT, GL_CONSTANT]; 2];
    const OPS: [[u32; 4]; 2] = [[GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA], [GL_SRC_ALPHA; 4]];

    #[test]
    fn combine_functions_scales_and_clamps() {
        let run = |s: EnvStage| apply(&[s], PRIMARY, &[TEXEL]);
        // ADD_SIGNED: t + p − 0.5, clamped; alpha 0.25 + 0.5 − 0.5.
        let s = combine(GL_ADD_SIGNED, GL_ADD_SIGNED, SRC, OPS, [1.0; 2]);
        assert_eq!(run(s), [0.5, 0.75, 0.5, 0.25]);
        // Scale 2 after the function, then clamped: (1, 1.5, 1) → 1; alpha scale 4: 1.0.
        let s = combine(GL_ADD_SIGNED, GL_ADD_SIGNED, SRC, OPS, [2.0, 4.0]);
        assert_eq!(run(s), [1.0, 1.0, 1.0, 1.0]);
        // SUBTRACT clamps at 0.
        let s = combine(GL_SUBTRACT, GL_SUBTRACT, SRC, OPS, [1.0; 2]);
        assert_eq!(run(s), [0.0, 0.75, 0.0, 0.0]);
        // INTERPOLATE t·c.a + p·(1 − c.a) with the constant's alpha 1: the texel.
        let s = combine(GL_INTERPOLATE, GL_INTERPOLATE, SRC, OPS, [1.0; 2]);
        assert_eq!(run(s), TEXEL);
        // DOT3_RGB: (0, 1, −1)·(0, −0.5, 1) = −1.5 → 0 in RGB; alpha from the alpha function (MODULATE).
        let s = combine(GL_DOT3_RGB, GL_MODULATE, SRC, OPS, [1.0; 2]);
        assert_eq!(run(s), [0.0, 0.0, 0.0, 0.125]);
        // DOT3_RGBA with the texel against itself: (0, 1, −1)·(0, 1, −1) = 2 → 1 everywhere.
        let same = [[GL_TEXTURE, GL_TEXTURE, GL_CONSTANT, GL_CONSTANT]; 2];
        assert_eq!(run(combine(GL_DOT3_RGBA, GL_REPLACE, same, OPS, [1.0; 2])), [1.0; 4]);
        // Operands: 1 − colour, alpha, 1 − alpha.
        let ops = [[GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA], [GL_ONE_MINUS_SRC_ALPHA; 4]];
        let s = combine(GL_MODULATE, GL_REPLACE, SRC, ops, [1.0; 2]);
        assert_eq!(run(s), [0.25, 0.0, 0.5, 0.75]);
    }

    #[test]
    fn combine4_adds_two_products() {
        let src = [[GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT, GL_ZERO]; 2];
        let ops = [[GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR], [GL_SRC_ALPHA; 4]];
        let e = |rgb: u32, alpha: u32| TexEnv {
            mode: GL_COMBINE4_NV,
            combine: [rgb, alpha],
            source: src,
            operand: ops,
            ..env(GL_COMBINE4_NV)
        };
        // t·p + c·(1 − 0): (0.25 + 0.25, 0.25 + 0.5, 0 + 0.75); alpha t·p + c·0.
        let s = EnvStage::new(0, &e(GL_ADD, GL_ADD), GL_RGBA);
        assert_eq!((s.rgb.0, s.texture_units()), (Func::AddProducts, 1));
        assert_eq!(apply(&[s], PRIMARY, &[TEXEL]), [0.5, 0.75, 0.75, 0.125]);
        // ADD_SIGNED: − 0.5, clamped; MODULATE stays a0·a1.
        let s = EnvStage::new(0, &e(GL_ADD_SIGNED, GL_MODULATE), GL_RGBA);
        assert_eq!(apply(&[s], PRIMARY, &[TEXEL]), [0.0, 0.25, 0.25, 0.125]);
    }

    #[test]
    fn units_chain_and_crossbar() {
        // Unit 0 MODULATE, unit 1 ADD: (p·t0) + t1.
        let s0 = EnvStage::new(0, &env(GL_MODULATE), GL_RGBA);
        let s1 = EnvStage::new(1, &env(GL_ADD), GL_RGBA);
        let t1 = [0.25, 0.0, 0.5, 0.5];
        assert_eq!(apply(&[s0, s1], PRIMARY, &[TEXEL, t1]), [0.5, 0.25, 0.5, 0.0625]);
        // Unit 1 reading unit 0's texel through GL_TEXTURE0, and a disabled unit 2 (zeros) through GL_TEXTURE2.
        let e = TexEnv {
            mode: GL_COMBINE,
            combine: [GL_ADD, GL_REPLACE],
            source: [[GL_TEXTURE0, GL_TEXTURE2, GL_CONSTANT, GL_CONSTANT], [GL_TEXTURE0; 4]],
            ..TexEnv::default()
        };
        let s = EnvStage::new(1, &e, GL_RGBA);
        assert_eq!(apply(&[s], PRIMARY, &[TEXEL, t1, [0.0; 4]]), TEXEL);
        // No stage: the primary colour.
        assert_eq!(apply(&[], PRIMARY, &[]), PRIMARY);
    }

    #[test]
    fn env_color_is_clamped() {
        let e = TexEnv { mode: GL_BLEND, color: [2.0, -1.0, f32::NAN, 0.5], ..TexEnv::default() };
        assert_eq!(EnvStage::new(0, &e, GL_RGB).constant, [1.0, 0.0, 0.0, 0.5]);
    }
}
