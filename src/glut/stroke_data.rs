//! GLUT's stroke fonts as data (placeholder until scripts/glut_fonts.py generates them).

use super::fonts::{StrokeFont, StrokeGlyph};

/// GLUT_STROKE_ROMAN.
pub const ROMAN: StrokeFont = StrokeFont { name: "Roman", height: 119.05, glyphs: &[] };
/// GLUT_STROKE_MONO_ROMAN.
pub const MONO_ROMAN: StrokeFont = StrokeFont { name: "MonoRoman", height: 119.05, glyphs: &[] };
#[allow(dead_code)]
const _G: Option<StrokeGlyph> = None;
