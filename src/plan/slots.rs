//! The per-vertex attributes as slots: each vertex after transformation carries N four-component values,
//! `ClipVertex::attrs` and `WindowVertex::attrs`, at the fixed indices below, and the plan says how many of them
//! a batch carries (`Slots`). Clipping interpolates, the viewport stage copies, the back-face swap exchanges and
//! setup fits planes to the slots by index instead of naming each attribute.
//!
//! The records come in the widths of `Width`, N = 4, 8 or 16 slots: each batch's vertices take the narrowest that
//! holds its layout (`Slots::width`), and the stages from the vertex stage to setup are generic over N, so that a
//! batch without texturing (or with a unit or two) copies only the slots it has room for.
//!
//! The indices are ordered so that every layout is a prefix `0..live`: the colour alone (no lighting), the
//! secondary colour after it (separate specular, or glSecondaryColor's under GL_COLOR_SUM without lighting), the
//! back colours after those (two-sided lighting), the fog coordinate (GL_FOG), Phong's eye position and normal,
//! and last the point size of distance-attenuated points (glPointParameter), which is only computed and carried
//! when the attenuation is not the default. The texturing units' coordinates follow, from `Plan::tex_base`.

/// How many slots the widest vertex record has room for: the eight above, then a texture unit's coordinates each.
pub const SLOTS: usize = 8 + crate::state::texture::MAX_TEXTURE_UNITS;

/// Front primary colour (GL 1.5 §2.14: the lit colour, or the current colour without lighting), clamped to
/// [0, 1] (§2.14.6).
pub const COLOR: usize = 0;
/// Front secondary colour (§2.14.1, GL_SEPARATE_SPECULAR_COLOR: the specular term; alpha 0; without lighting,
/// under GL_COLOR_SUM: the current secondary colour, §2.7), clamped.
pub const SPEC: usize = 1;
/// Back primary colour (two-sided lighting, §2.14.1; else the front one).
pub const BACK_COLOR: usize = 2;
/// Back secondary colour.
pub const BACK_SPEC: usize = 3;
/// The fog coordinate (x; y, z, w = 0) under GL_FOG (§3.10): as Mesa's fixed-function vertex program writes it,
/// |eye z| for GL_FRAGMENT_DEPTH, or the vertex's glFogCoord for GL_FOG_COORD.
pub const FOG: usize = 4;
/// Eye-space position (x, y, z; w = 0), for per-pixel lighting (GL_PHONG_WIN).
pub const EYE: usize = 5;
/// Eye-space normal (x, y, z; w = 0) as lighting uses it (§2.14.1: M⁻ᵀ, rescaled, normalized), for GL_PHONG_WIN.
pub const NORMAL: usize = 6;
/// The derived point size (x; y, z, w = 0) of GL 1.4 §3.3's distance attenuation, computed per vertex (and
/// interpolated by the clipper for the vertices it makes, which GL_POINT polygon mode draws as points).
pub const POINT_SIZE: usize = 7;

/// The slots that depend on the face drawn: front slot `s < FACED` has its back counterpart at `s + FACED`
/// (`WindowVertex::back` swaps them in).
pub const FACED: usize = 2;

// The back slots follow the front ones at `FACED`, and every slot fits.
const _: () =
    assert!(BACK_COLOR == COLOR + FACED && BACK_SPEC == SPEC + FACED && FOG > BACK_SPEC && POINT_SIZE < SLOTS);

/// The slots the vertex stage writes whatever the layout: the front and back colours (the back ones copied from
/// the front when not two-sided, and the secondary colours under lighting), so that no record is narrower.
pub const WRITTEN: usize = BACK_SPEC + 1;

/// The widths vertex records come in (`ClipVertex<N>`, `WindowVertex<N>`): the narrowest that holds a batch's
/// slots is chosen once per batch (`Slots::width`), and every stage after it is compiled for that N.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Width {
    /// 4 slots: the colours and back colours (`WRITTEN`): lit or unlit without fog, Phong or attenuated points,
    /// untextured, or unlit with up to three units (two under GL_COLOR_SUM).
    Four,
    /// 8 slots: any layout without texturing, or with the units that fit after it (lit: up to four).
    Eight,
    /// `SLOTS` slots: everything, up to all eight units after fog, Phong and attenuated points.
    Sixteen,
}

/// Which slots a batch carries: `0..live`. Slots past it hold values no stage reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Slots {
    /// The number of live slots, 1 to `SLOTS`.
    pub live: usize,
}

impl Slots {
    /// The layout for a batch: the colour always; the secondary colour when it is `separate` (lit with
    /// GL_SEPARATE_SPECULAR_COLOR, or GL_COLOR_SUM without lighting); the back colours for `two_side`d lighting;
    /// the fog coordinate under `fog`; eye position and normal for `phong`; the point size for `attenuated` points.
    pub fn new(separate: bool, two_side: bool, fog: bool, phong: bool, attenuated: bool) -> Slots {
        let live = if attenuated {
            POINT_SIZE + 1
        } else if phong {
            NORMAL + 1
        } else if fog {
            FOG + 1
        } else if two_side {
            BACK_SPEC + 1
        } else if separate {
            SPEC + 1
        } else {
            COLOR + 1
        };
        Slots { live }
    }

    /// The narrowest record width that holds the live slots and those the vertex stage always writes.
    pub fn width(self) -> Width {
        match self.live.max(WRITTEN) {
            ..=4 => Width::Four,
            5..=8 => Width::Eight,
            _ => Width::Sixteen,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layouts_are_prefixes_that_hold_what_they_need() {
        assert_eq!(Slots::new(false, false, false, false, false).live, 1);
        assert_eq!(Slots::new(true, false, false, false, false).live, 2);
        for sep in [false, true] {
            assert_eq!(Slots::new(sep, true, false, false, false).live, 4);
            assert_eq!(Slots::new(sep, true, true, false, false).live, FOG + 1);
            assert!(Slots::new(sep, false, false, true, false).live > NORMAL);
            assert!(Slots::new(sep, true, true, true, true).live > POINT_SIZE);
        }
    }

    #[test]
    fn widths_hold_the_live_slots() {
        assert_eq!(Slots { live: 1 }.width(), Width::Four);
        assert_eq!(Slots { live: WRITTEN }.width(), Width::Four);
        assert_eq!(Slots { live: WRITTEN + 1 }.width(), Width::Eight);
        assert_eq!(Slots::new(true, true, true, true, true).width(), Width::Eight);
        assert_eq!(Slots { live: 9 }.width(), Width::Sixteen);
        assert_eq!(Slots { live: SLOTS }.width(), Width::Sixteen);
    }
}
