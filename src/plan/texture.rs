//! STUB (replaced by the sampler engineer's module at merge): a complete texture object as a unit samples it.

use crate::state::texture::{TexImage, TexObject};
use std::sync::Arc;

/// A complete texture object's images and parameters as one unit samples them.
#[derive(Clone, Debug)]
pub struct Sampler {
    /// Level 0.
    pub image: Arc<TexImage>,
}

impl Sampler {
    /// None when the object is not complete.
    pub fn new(obj: &TexObject, _unit_lod_bias: f32) -> Option<Sampler> {
        Some(Sampler { image: obj.images[0][0].clone()? })
    }
}
