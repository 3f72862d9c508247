//! STUB (replaced by the environment engineer's module at merge): GL_MODULATE and GL_REPLACE only.

use crate::enums::*;
use crate::state::texture::TexEnv;

/// One enabled unit's environment.
#[derive(Clone, Debug, PartialEq)]
pub struct EnvStage {
    mode: u32,
}

impl EnvStage {
    /// The stage for `env` on a texture of `base_format`.
    pub fn new(env: &TexEnv, _base_format: u32) -> EnvStage {
        EnvStage { mode: env.mode }
    }
}

/// Applies the stages in order.
pub fn apply(stages: &[EnvStage], primary: [f32; 4], tex: &[[f32; 4]]) -> [f32; 4] {
    let mut c = primary;
    for (s, t) in stages.iter().zip(tex) {
        c = match s.mode {
            GL_REPLACE => *t,
            _ => std::array::from_fn(|i| c[i] * t[i]),
        };
    }
    c
}
