//! Vertex specification (GL 1.5 §2.7): the record glVertex makes from the current attributes.

use crate::state::{CurrentAttrib, MAX_TEXTURE_COORDS};
use glam::{Vec3, Vec4};

/// One vertex as issued: its object-space position and the current attributes at the glVertex call.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vertex {
    /// Object coordinates (x, y, z, w).
    pub object: Vec4,
    /// The current colour, unclamped.
    pub color: Vec4,
    /// The current normal, as given.
    pub normal: Vec3,
    /// The current edge flag (GL 1.5 §2.6.2): whether the polygon edge that starts here is a boundary edge.
    pub edge: bool,
}

/// The attributes a vertex carries only in batches begun while something reads them (GL_FOG, GL_COLOR_SUM, a
/// texture unit enabled), kept beside the batch's `Vertex` records (`Batch::extras`), so that a plain batch's
/// records stay as small as before.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VertexExtra {
    /// The current secondary colour (glSecondaryColor), unclamped.
    pub secondary: Vec4,
    /// The current fog coordinate (glFogCoord).
    pub fog: f32,
    /// The current texture coordinates of each unit (glTexCoord, glMultiTexCoord).
    pub tex: [Vec4; MAX_TEXTURE_COORDS],
}

impl Default for VertexExtra {
    fn default() -> Self {
        VertexExtra { secondary: Vec4::W, fog: 0.0, tex: [Vec4::W; MAX_TEXTURE_COORDS] }
    }
}

/// How many attributes a `VertexExtra` holds, numbered for the code that treats them alike (a display list's
/// vertex block records which of them it sets): 0 the secondary colour, 1 the fog coordinate, 2 + u the texture
/// coordinates of unit u.
pub const EXTRA_ATTRS: usize = 2 + MAX_TEXTURE_COORDS;

impl VertexExtra {
    /// The current values of `cur`.
    #[inline(always)]
    pub fn current(cur: &CurrentAttrib) -> VertexExtra {
        VertexExtra { secondary: cur.secondary_color, fog: cur.fog_coord, tex: cur.tex_coords }
    }

    /// Sets attribute `a` (numbered as `EXTRA_ATTRS` says) to `from`'s.
    #[inline]
    pub fn copy_attr(&mut self, from: &VertexExtra, a: usize) {
        match a {
            0 => self.secondary = from.secondary,
            1 => self.fog = from.fog,
            _ => self.tex[a - 2] = from.tex[a - 2],
        }
    }

    /// Whether attribute `a` has the same bits in `self` and `other` (so that copying it changes nothing; NaNs
    /// and signed zeros compare by their bits).
    #[inline]
    pub fn same_attr(&self, other: &VertexExtra, a: usize) -> bool {
        let bits = |v: Vec4| v.to_array().map(f32::to_bits);
        match a {
            0 => bits(self.secondary) == bits(other.secondary),
            1 => self.fog.to_bits() == other.fog.to_bits(),
            _ => bits(self.tex[a - 2]) == bits(other.tex[a - 2]),
        }
    }

    /// Makes attribute `a` of `self` current in `cur`, as the command that sets it would.
    #[inline]
    pub fn store_attr(&self, cur: &mut CurrentAttrib, a: usize) {
        match a {
            0 => cur.secondary_color = self.secondary,
            1 => cur.fog_coord = self.fog,
            _ => cur.tex_coords[a - 2] = self.tex[a - 2],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn attributes_copy_compare_and_store_one_at_a_time() {
        let mut x = VertexExtra::default();
        let y = VertexExtra {
            secondary: Vec4::new(0.5, 0.25, 0.125, 1.0),
            fog: -0.0,
            tex: std::array::from_fn(|u| Vec4::splat(u as f32 + 1.0)),
        };
        for a in 0..EXTRA_ATTRS {
            assert!(!x.same_attr(&y, a), "attribute {a}");
            x.copy_attr(&y, a);
            assert!(x.same_attr(&y, a), "attribute {a}");
            // The later attributes are untouched.
            assert!((a + 1..EXTRA_ATTRS).all(|b| x.same_attr(&VertexExtra::default(), b)));
        }
        assert_eq!(x, y);
        let mut cur = CurrentAttrib::default();
        for a in 0..EXTRA_ATTRS {
            y.store_attr(&mut cur, a);
        }
        assert_eq!(VertexExtra::current(&cur), y);
    }
}
