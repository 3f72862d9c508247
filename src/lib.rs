//! softgl: a software OpenGL 1.x with OSMesa's C ABI and a safe Rust API over the same core.
//!
//! The C library (`libsoftgl.so`) exports the standard `gl*`, `glu*` and `OSMesa*` symbols, so a program written
//! for Mesa's OSMesa (removed from Mesa in 25.1) builds and runs against it unchanged. Rust code uses
//! [`Context`] directly.
//!
//! ```
//! use softgl::{Context, ContextConfig, Primitive};
//! use glam::Vec4;
//!
//! let mut ctx = Context::with_size(ContextConfig::default(), 32, 32);
//! ctx.clear_color(Vec4::new(0.0, 0.0, 0.0, 1.0)).unwrap();
//! ctx.clear(softgl::ClearMask::COLOR).unwrap();
//! ctx.begin(Primitive::Triangles).unwrap();
//! ctx.color(Vec4::new(1.0, 0.0, 0.0, 1.0));
//! for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (0.0, 1.0)] {
//!     ctx.vertex(Vec4::new(x, y, 0.0, 1.0));
//! }
//! ctx.end().unwrap();
//! // The pixel at the centre (row 16, column 16; row 0 is the bottom) is red.
//! assert_eq!(ctx.framebuffer().color[16 * 32 + 16], [255, 0, 0, 255]);
//! ```

#![deny(unsafe_code)]
#![warn(missing_docs)]

// Generated from the command table (build/api.rs), not formatted by rustfmt.
#[rustfmt::skip]
pub mod command;
pub mod config;
pub mod context;
pub mod enums;
pub mod error;
pub mod framebuffer;
pub mod glu;
pub mod glut;
pub mod image;
// Hidden from the docs: an internal, public only for the integration tests and benchmarks.
#[doc(hidden)]
pub mod pipeline;
pub mod pixel_rect;
pub mod pixels;
// Hidden from the docs: an internal, public only for the integration tests and benchmarks.
#[doc(hidden)]
pub mod plan;
pub mod query;
pub mod readback;
pub(crate) mod simd;
pub mod state;
#[cfg(test)]
mod test_rng;
pub mod texcompress;
pub mod teximage;

/// The C ABI (`gl*`, `glu*`, `OSMesa*`), also callable from Rust (as `unsafe` calls with C's contracts).
// Hidden from the docs: C users read the generated headers include/GL/*.h, and Rust code uses `Context`.
#[doc(hidden)]
pub mod ffi;

/// GL_VERSION: the GL version softgl targets, then its own version (CONFORMANCE.md lists what of GL 1.1 is
/// still missing).
pub const VERSION_STRING: &std::ffi::CStr = c"1.5 softgl 0.1.0";

/// GL_EXTENSIONS: the extensions softgl implements, each listed only once every entry point of it that Mesa's
/// libOSMesa exports is exported (glActiveTextureARB and the rest for GL_ARB_multitexture): generated from the
/// `extension` rows of `src/api.table` and the list of Mesa's exports (`build/mesa_api.txt`), in Mesa's order.
/// Besides softgl's own GL_WIN_phong_shading, they are extensions of GL 1.1–1.5 features under the names Mesa's
/// llvmpipe lists them by.
pub const EXTENSIONS_STRING: &std::ffi::CStr = ffi::procs::EXTENSIONS;

pub use config::{ContextConfig, Precision};
pub use context::Context;
pub use context::select::{RasterToken, Records, RenderModeEnd};
pub use error::GlError;
pub use state::select::{FeedbackType, RenderMode};
pub use state::{
    Capability, ClearMask, CompareFunc, Face, FrontFace, HintMode, HintTarget, MatrixMode, PolygonMode, Primitive,
    ShadeModel,
};
