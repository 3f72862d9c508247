//! A unit's texture coordinate generation as the vertex stage applies it (GL 1.5 §2.11.4): which of S, T, R, Q
//! is generated and by which mode, derived from glTexGen's state (`state::texture::TexGen`). The arithmetic is
//! `pipeline::texgen::generate`.

use crate::enums::*;
use crate::state::texture::TexGen;
use glam::Vec4;

/// How one coordinate is generated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Gen {
    /// Not generated: the vertex's texture coordinate.
    Off,
    /// GL_OBJECT_LINEAR with the object plane.
    Object(Vec4),
    /// GL_EYE_LINEAR with the stored (eye-space) plane.
    Eye(Vec4),
    /// GL_SPHERE_MAP (S and T only).
    Sphere,
    /// GL_REFLECTION_MAP (S, T, R).
    Reflection,
    /// GL_NORMAL_MAP (S, T, R).
    Normal,
}

/// A unit's coordinate generation, built from its `TexGen` for S, T, R and Q.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexGenPlan {
    /// S, T, R, Q.
    pub coords: [Gen; 4],
}

impl TexGenPlan {
    /// The plan for `gens` (S, T, R, Q): disabled coordinates are `Gen::Off`.
    ///
    /// ```
    /// use glam::{Vec3, Vec4};
    /// use softgl::enums::*;
    /// use softgl::pipeline::texgen::{TexGenPlan, generate};
    /// use softgl::state::texture::TexUnit;
    /// let mut unit = TexUnit::default();
    /// unit.texgen[0].mode = GL_OBJECT_LINEAR;
    /// unit.texgen[0].enabled = true; // S = x (the initial object plane (1, 0, 0, 0))
    /// let plan = TexGenPlan::new(&unit.texgen);
    /// let object = Vec4::new(3.0, 4.0, 5.0, 1.0);
    /// let t = generate(&plan, object, object, Vec3::Z, Vec4::new(0.5, 0.25, 0.0, 1.0));
    /// assert_eq!(t, Vec4::new(3.0, 0.25, 0.0, 1.0));
    /// ```
    pub fn new(gens: &[TexGen; 4]) -> TexGenPlan {
        TexGenPlan {
            coords: gens.map(|g| {
                if !g.enabled {
                    return Gen::Off;
                }
                match g.mode {
                    GL_OBJECT_LINEAR => Gen::Object(Vec4::from_array(g.object_plane)),
                    GL_EYE_LINEAR => Gen::Eye(Vec4::from_array(g.eye_plane)),
                    GL_SPHERE_MAP => Gen::Sphere,
                    GL_REFLECTION_MAP => Gen::Reflection,
                    GL_NORMAL_MAP => Gen::Normal,
                    _ => Gen::Off,
                }
            }),
        }
    }

    /// Whether any coordinate is generated.
    pub fn active(&self) -> bool {
        self.coords.iter().any(|g| *g != Gen::Off)
    }

    /// Whether the generation reads the eye position (EYE_LINEAR, SPHERE_MAP, REFLECTION_MAP).
    pub fn needs_eye(&self) -> bool {
        self.coords.iter().any(|g| matches!(g, Gen::Eye(_) | Gen::Sphere | Gen::Reflection))
    }

    /// Whether it reads the eye-space normal (SPHERE_MAP, REFLECTION_MAP, NORMAL_MAP).
    pub fn needs_normal(&self) -> bool {
        self.coords.iter().any(|g| matches!(g, Gen::Sphere | Gen::Reflection | Gen::Normal))
    }
}
