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

impl VertexExtra {
    /// The current values of `cur`.
    #[inline(always)]
    pub fn current(cur: &CurrentAttrib) -> VertexExtra {
        VertexExtra { secondary: cur.secondary_color, fog: cur.fog_coord, tex: cur.tex_coords }
    }
}
