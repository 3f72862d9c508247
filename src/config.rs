//! What a context is made with: its buffers and the precision of its vertex path (ContextConfig, Precision).
//! The C API sets these through OSMesaCreateContextExt / OSMesaCreateContextAttribs and, for unmodified
//! binaries, the environment (ffi/osmesa.rs).

/// What a context is created with (OSMesaCreateContextExt's buffers).
///
/// ```
/// # use softgl::{Context, ContextConfig};
/// assert_eq!(ContextConfig::default().depth_bits, 24);
/// // A request is rounded up to a size OSMesa offers.
/// let mut ctx = Context::with_size(ContextConfig { depth_bits: 20, ..Default::default() }, 4, 4);
/// assert_eq!(ctx.framebuffer().depth_bits(), 24);
/// // Stencil and accumulation buffers when asked for, sized as Mesa sizes them.
/// let config = ContextConfig { stencil_bits: 1, accum_bits: 8, ..Default::default() };
/// let mut ctx = Context::with_size(config, 4, 4);
/// assert_eq!((ctx.framebuffer().stencil_bits(), ctx.framebuffer().accum_bits()), (8, 16));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ContextConfig {
    /// Depth buffer bits: 0, 16, 24 or 32 (requests are rounded up as OSMesa does: 1..=16 → 16, 17..=24 → 24).
    pub depth_bits: u32,
    /// Stencil buffer bits: 0 for none; any other request gives Mesa's 8-bit stencil buffer.
    pub stencil_bits: u32,
    /// Accumulation buffer bits per channel: 0 for none; any other request gives Mesa's signed 16 bits per
    /// channel (RGBA).
    pub accum_bits: u32,
    /// The precision of the vertex path.
    pub precision: Precision,
}

impl Default for ContextConfig {
    fn default() -> Self {
        ContextConfig { depth_bits: 24, stencil_bits: 0, accum_bits: 0, precision: Precision::Single }
    }
}

/// The arithmetic of the vertex path: matrices, vertex positions, the transformation to eye and clip
/// coordinates, clipping, the perspective division and the viewport.
///
/// ```
/// use glam::{DVec3, DVec4};
/// use softgl::{ClearMask, Context, ContextConfig, Precision, Primitive};
/// // A unit triangle 1e8 units from the origin, and the camera moved there: f32 cannot hold 1e8 + 0.5.
/// let draw = |precision| {
///     let mut ctx = Context::with_size(ContextConfig { precision, ..Default::default() }, 16, 16);
///     ctx.clear(ClearMask::COLOR).unwrap();
///     ctx.translate(DVec3::new(-1e8, 0.0, 0.0)).unwrap();
///     ctx.begin(Primitive::Triangles).unwrap();
///     for (x, y) in [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5)] {
///         ctx.vertex(DVec4::new(1e8 + x, y, 0.0, 1.0));
///     }
///     ctx.end().unwrap();
///     ctx.framebuffer().color.iter().filter(|p| p[0] > 0).count()
/// };
/// assert_eq!(draw(Precision::Single), 0); // every vertex rounded to x = 1e8: no area
/// assert_eq!(draw(Precision::Double), 8 * 8 / 2 + 4); // the triangle, half of an 8x8 square and its diagonal
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Precision {
    /// f32 throughout, with Mesa's order of operations: the same pixels as Mesa (the default).
    #[default]
    Single,
    /// f64: the matrix stacks keep f64 copies changed by the commands' arguments as given, vertices keep
    /// glVertex*d's doubles, and the vertex path runs in f64 up to window coordinates, which are rounded to f32
    /// once (setup snaps them to 1/256 pixel). The lighting equation still runs in f32, on eye positions and
    /// normals computed in f64. On the benchmark scenes it costs 0–5% (BENCHMARKS.md); it buys correct positions
    /// for geometry far from the origin and for extreme depth ranges.
    Double,
}

/// The planes a context is made with: depth as `depth_bits_for`, stencil and accumulation present when asked.
pub(crate) fn planes_for(config: &ContextConfig) -> crate::framebuffer::Planes {
    crate::framebuffer::Planes {
        depth_bits: depth_bits_for(config),
        stencil_bits: config.stencil_bits,
        accum_bits: config.accum_bits,
    }
}

/// Depth bits as OSMesa rounds a request: 1..=16 → 16, 17..=24 → 24, more → 32 (softgl's extra).
pub(crate) fn depth_bits_for(config: &ContextConfig) -> u32 {
    match config.depth_bits {
        0 => 0,
        1..=16 => 16,
        17..=24 => 24,
        _ => 32,
    }
}
