//! What several integration tests share: a deterministic random generator and a current OSMesa context.
//! Each test file that needs it says `mod support;` (every item may go unused in one of them).

#![allow(dead_code)]

use glam::Vec4;
use softgl::ffi::osmesa::*;
use softgl::ffi::types::GLsizei;
use softgl::state::lighting::LightParam;
use softgl::{Capability, ClearMask, Context, ContextConfig, Precision};
use std::ptr::null_mut;

/// A deterministic generator (splitmix64), so that random tests draw the same cases on every run.
pub struct Rng(pub u64);

impl Rng {
    /// The next 64 random bits.
    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A float in [−1, 1).
    pub fn f(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0
    }

    /// One of `v`.
    pub fn pick<T: Copy>(&mut self, v: &[T]) -> T {
        v[(self.next() % v.len() as u64) as usize]
    }

    /// True or false.
    pub fn coin(&mut self) -> bool {
        self.next() & 1 == 0
    }
}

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
