//! STUB (replaced by the environment engineer's module at merge): GL_OBJECT_LINEAR only.

use crate::state::texture::TexGen;
use glam::{Vec3, Vec4};

/// A unit's coordinate generation.
#[derive(Clone, Debug, PartialEq)]
pub struct TexGenPlan {
    gens: [TexGen; 4],
}

impl TexGenPlan {
    /// The plan for a unit's four coordinates; None when none is generated.
    pub fn new(gens: &[TexGen; 4]) -> Option<TexGenPlan> {
        gens.iter().any(|g| g.enabled).then(|| TexGenPlan { gens: *gens })
    }
}

/// The generated coordinates.
pub fn generate(plan: &TexGenPlan, object: Vec4, _eye: Vec4, _eye_normal: Vec3, current: Vec4) -> Vec4 {
    let mut c = current.to_array();
    for (i, g) in plan.gens.iter().enumerate() {
        if g.enabled {
            c[i] = Vec4::from_array(g.object_plane).dot(object);
        }
    }
    Vec4::from_array(c)
}
