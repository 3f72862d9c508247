//! What several integration tests share: a deterministic random generator and a current OSMesa context.
//! Each test file that needs it says `mod support;` (every item may go unused in one of them).

#![allow(dead_code)]

use glam::Vec4;
use softgl::ffi::osmesa::*;
use softgl::ffi::types::GLsizei;
use softgl::state::lighting::LightParam;
use softgl::{Capability, ClearMask, Context, ContextConfig, Precision};
use std::ptr::null_mut;

#[path = "../../src/test_rng.rs"]
mod test_rng;
#[allow(unused_imports)]
pub use test_rng::Rng;

/// An RGBA context current on this thread, drawing into a buffer of its own; destroyed on drop.
pub struct Current {
    pub ctx: OSMesaContext,
    pub buf: Vec<u8>,
}

impl Current {
    /// A `w` x `h` context with a 24-bit depth buffer, made current.
    pub fn new(w: GLsizei, h: GLsizei) -> Current {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, null_mut());
        assert!(!ctx.is_null());
        let mut buf = vec![0u8; (w * h * 4) as usize];
        assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), softgl::enums::GL_UNSIGNED_BYTE, w, h), 1);
        Current { ctx, buf }
    }
}

impl Drop for Current {
    fn drop(&mut self) {
        OSMesaDestroyContext(self.ctx);
    }
}

/// A `w` x `h` safe-API context with the depth test on, optionally lit by one positional light (at `light`) and
/// with GL_COLOR_MATERIAL.
pub fn lit_context(w: usize, h: usize, precision: Precision, light: Option<Vec4>, color_material: bool) -> Context {
    let mut c = Context::with_size(ContextConfig { precision, ..Default::default() }, w, h);
    c.set_enabled(Capability::DepthTest, true).unwrap();
    c.clear(ClearMask::DEPTH).unwrap();
    if let Some(p) = light {
        c.set_enabled(Capability::Lighting, true).unwrap();
        c.set_enabled(Capability::Light(0), true).unwrap();
        c.light(0, LightParam::Position(p)).unwrap();
    }
    c.set_enabled(Capability::ColorMaterial, color_material).unwrap();
    c
}
