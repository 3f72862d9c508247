//! Vertex specification (GL 1.5 §2.7): the record glVertex makes from the current attributes.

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
