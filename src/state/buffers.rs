//! The state of the buffers beside colour and depth, and of buffer selection (GL 1.5 §4.1.5, §4.2, tables 6.19,
//! 6.20 and 6.23): the stencil group (GL_STENCIL_BUFFER_BIT), the accumulation group (GL_ACCUM_BUFFER_BIT) and
//! the read buffer (GL_PIXEL_MODE_BIT). The draw buffer, the clear index and the index mask are in the colour
//! buffer group (`ColorBufferAttrib`), as GL 1.5 table 6.21 puts them.
//!
//! Values as Mesa 22.3 keeps and returns them (checked against the installed OSMesa): the stencil reference is
//! stored as given and clamped to [0, 2^bits − 1] when queried or used; the masks are stored as given (32 bits)
//! and default to 0xFF; the clear index is truncated to an integer; the accumulation clear value is clamped to
//! [−1, 1] with NaN becoming −1.

use super::CompareFunc;
use crate::enums::*;
use crate::error::{GlError, gl_enum};
use glam::Vec4;

gl_enum! {
    /// What the stencil test does to a stored stencil index (glStencilOp), GL 1.5 §4.1.5 with GL 1.4's wrapping
    /// ops.
    ///
    /// ```
    /// # use softgl::{GlError, state::StencilOp, enums::GL_INCR_WRAP};
    /// assert_eq!(StencilOp::try_from(GL_INCR_WRAP), Ok(StencilOp::IncrWrap));
    /// assert_eq!(StencilOp::try_from(0), Ok(StencilOp::Zero)); // GL_ZERO
    /// assert_eq!(StencilOp::try_from(0x0200), Err(GlError::InvalidEnum)); // GL_NEVER is no op
    /// ```
    StencilOp {
        /// GL_KEEP
        Keep = GL_KEEP,
        /// GL_ZERO
        Zero = GL_ZERO,
        /// GL_REPLACE: the reference value.
        Replace = GL_REPLACE,
        /// GL_INCR: plus one, saturating at 2^bits − 1.
        Incr = GL_INCR,
        /// GL_DECR: minus one, saturating at 0.
        Decr = GL_DECR,
        /// GL_INVERT: the bits inverted.
        Invert = GL_INVERT,
        /// GL_INCR_WRAP: plus one, modulo 2^bits.
        IncrWrap = GL_INCR_WRAP,
        /// GL_DECR_WRAP: minus one, modulo 2^bits.
        DecrWrap = GL_DECR_WRAP,
    }
}

impl StencilOp {
    /// The new stencil index for the stored index `stored` and the (clamped) reference `reference`, before the
    /// write mask (`StencilAttrib::write`).
    ///
    /// ```
    /// # use softgl::state::StencilOp;
    /// assert_eq!((StencilOp::Incr.apply(255, 0), StencilOp::IncrWrap.apply(255, 0)), (255, 0));
    /// assert_eq!((StencilOp::Decr.apply(0, 0), StencilOp::DecrWrap.apply(0, 0)), (0, 255));
    /// assert_eq!((StencilOp::Replace.apply(3, 9), StencilOp::Invert.apply(0x0F, 0)), (9, 0xF0));
    /// ```
    #[inline]
    pub fn apply(self, stored: u8, reference: u8) -> u8 {
        match self {
            StencilOp::Keep => stored,
            StencilOp::Zero => 0,
            StencilOp::Replace => reference,
            StencilOp::Incr => stored.saturating_add(1),
            StencilOp::Decr => stored.saturating_sub(1),
            StencilOp::Invert => !stored,
            StencilOp::IncrWrap => stored.wrapping_add(1),
            StencilOp::DecrWrap => stored.wrapping_sub(1),
        }
    }
}

/// The stencil group (GL_STENCIL_BUFFER_BIT; GL 1.5 tables 6.17-6.18 and 6.20, "stencil-buffer" attribute), as
/// glGet returns it. The fragment stage applies the test (GL 1.5 §4.1.5) from its derived form in the plan
/// (`plan::StencilPlan`: the reference clamped, the masks cut to the buffer's 8 bits).
///
/// ```
/// # use softgl::state::{StencilAttrib, StencilOp};
/// # use softgl::CompareFunc;
/// let s = StencilAttrib::default();
/// assert_eq!((s.test, s.func, s.reference, s.value_mask, s.writemask), (false, CompareFunc::Always, 0, 0xFF, 0xFF));
/// assert_eq!((s.fail, s.depth_fail, s.depth_pass, s.clear_value), (StencilOp::Keep, StencilOp::Keep, StencilOp::Keep, 0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilAttrib {
    /// GL_STENCIL_TEST (glEnable).
    pub test: bool,
    /// GL_STENCIL_FUNC (glStencilFunc).
    pub func: CompareFunc,
    /// GL_STENCIL_REF as given to glStencilFunc (clamped when queried or used: `reference_for`).
    pub reference: i32,
    /// GL_STENCIL_VALUE_MASK (glStencilFunc), as given.
    pub value_mask: u32,
    /// GL_STENCIL_FAIL: the op when the stencil test fails.
    pub fail: StencilOp,
    /// GL_STENCIL_PASS_DEPTH_FAIL: the op when the stencil test passes and the depth test fails.
    pub depth_fail: StencilOp,
    /// GL_STENCIL_PASS_DEPTH_PASS: the op when both pass (or the depth test is off).
    pub depth_pass: StencilOp,
    /// GL_STENCIL_WRITEMASK (glStencilMask), as given.
    pub writemask: u32,
    /// GL_STENCIL_CLEAR_VALUE (glClearStencil), as given (glClear uses its low bits).
    pub clear_value: i32,
}

impl Default for StencilAttrib {
    fn default() -> Self {
        StencilAttrib {
            test: false,
            func: CompareFunc::Always,
            reference: 0,
            value_mask: 0xFF,
            fail: StencilOp::Keep,
            depth_fail: StencilOp::Keep,
            depth_pass: StencilOp::Keep,
            writemask: 0xFF,
            clear_value: 0,
        }
    }
}

impl StencilAttrib {
    /// The reference clamped to [0, 2^bits − 1], as Mesa queries and uses it (0 without a stencil buffer).
    ///
    /// ```
    /// # use softgl::state::StencilAttrib;
    /// let s = StencilAttrib { reference: 300, ..Default::default() };
    /// assert_eq!((s.reference_for(8), s.reference_for(0)), (255, 0));
    /// assert_eq!(StencilAttrib { reference: -5, ..Default::default() }.reference_for(8), 0);
    /// ```
    pub fn reference_for(&self, bits: u32) -> i32 {
        let max = if bits >= 31 { i32::MAX } else { (1i32 << bits) - 1 };
        self.reference.clamp(0, max)
    }
}

/// The accumulation-buffer group (GL_ACCUM_BUFFER_BIT; GL 1.5 table 6.20).
///
/// ```
/// # use softgl::state::AccumAttrib;
/// assert_eq!(AccumAttrib::default().clear_value, glam::Vec4::ZERO);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AccumAttrib {
    /// GL_ACCUM_CLEAR_VALUE (glClearAccum), each component in [−1, 1].
    pub clear_value: Vec4,
}

/// Mesa's CLAMP(x, −1, 1) of glClearAccum: NaN becomes −1.
///
/// ```
/// # use softgl::state::clamp_signed;
/// assert_eq!((clamp_signed(2.0), clamp_signed(-3.0), clamp_signed(f32::NAN), clamp_signed(0.5)), (1.0, -1.0, -1.0, 0.5));
/// ```
pub fn clamp_signed(x: f32) -> f32 {
    if x > -1.0 { x.min(1.0) } else { -1.0 }
}

/// The first GL_COLOR_ATTACHMENTi (GL 3.0; Mesa's compatibility profile knows the names, so glDrawBuffer gives
/// GL_INVALID_OPERATION for them on a window-system framebuffer rather than GL_INVALID_ENUM).
const COLOR_ATTACHMENT0: u32 = 0x8CE0;

/// A colour buffer name of glDrawBuffer and glReadBuffer: GL_NONE, GL_FRONT_LEFT … GL_AUX3, or one of Mesa's
/// GL_COLOR_ATTACHMENT0..31.
///
/// ```
/// # use softgl::{GlError, state::BufferName, enums::{GL_AUX3, GL_BACK, GL_FRONT_RIGHT}};
/// assert!(BufferName::try_from(GL_BACK).unwrap().on_single_buffer());
/// assert!(!BufferName::try_from(GL_FRONT_RIGHT).unwrap().on_single_buffer()); // a name, not here
/// assert!(!BufferName::try_from(GL_AUX3).unwrap().on_single_buffer());
/// assert_eq!(BufferName::try_from(0x040D), Err(GlError::InvalidEnum));
/// assert_eq!(u32::from(BufferName::FRONT), 0x0404);
/// ```
///
/// # Guarantees
/// The value is a name glDrawBuffer knows (`TryFrom<u32>` rejects others with GL_INVALID_ENUM).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct BufferName(u32);

impl BufferName {
    /// GL_FRONT, the initial draw and read buffer of a single-buffered context.
    pub const FRONT: BufferName = BufferName(GL_FRONT);
    /// GL_NONE.
    pub const NONE: BufferName = BufferName(GL_NONE);

    /// Whether the name selects a buffer of OSMesa's single-buffered surface, as Mesa's OSMesa accepts it:
    /// GL_NONE, GL_FRONT_LEFT, GL_BACK_LEFT, GL_FRONT, GL_BACK, GL_LEFT and GL_FRONT_AND_BACK (all of which,
    /// but GL_NONE, are its one colour buffer); the right, auxiliary and attachment names give
    /// GL_INVALID_OPERATION.
    pub fn on_single_buffer(self) -> bool {
        matches!(self.0, GL_NONE | GL_FRONT_LEFT | GL_BACK_LEFT | GL_FRONT | GL_BACK | GL_LEFT | GL_FRONT_AND_BACK)
    }

    /// Whether this is GL_NONE (no colour buffer: nothing drawn, or nothing to read).
    pub fn is_none(self) -> bool {
        self.0 == GL_NONE
    }
}

impl TryFrom<u32> for BufferName {
    type Error = GlError;
    fn try_from(v: u32) -> Result<Self, GlError> {
        match v {
            GL_NONE | GL_FRONT_LEFT..=GL_AUX3 => Ok(BufferName(v)),
            _ if (COLOR_ATTACHMENT0..COLOR_ATTACHMENT0 + 32).contains(&v) => Ok(BufferName(v)),
            _ => Err(GlError::InvalidEnum),
        }
    }
}

impl From<BufferName> for u32 {
    fn from(b: BufferName) -> u32 {
        b.0
    }
}

/// The pixel-mode group (GL_PIXEL_MODE_BIT; GL 1.5 tables 6.17-6.19): the read buffer, the pixel transfer modes
/// (glPixelTransfer: colour scales and biases, depth scale and bias, index shift and offset, GL_MAP_COLOR,
/// GL_MAP_STENCIL) and the pixel zoom (glPixelZoom). The pixel maps are in no group (`State::pixel_maps`).
///
/// ```
/// # use softgl::state::{BufferName, PixelModeAttrib};
/// let p = PixelModeAttrib::default();
/// assert_eq!((p.read_buffer, p.scale, p.bias, p.zoom), (BufferName::FRONT, [1.0; 4], [0.0; 4], [1.0; 2]));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelModeAttrib {
    /// GL_READ_BUFFER (glReadBuffer).
    pub read_buffer: BufferName,
    /// GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE.
    pub scale: [f32; 4],
    /// GL_RED_BIAS .. GL_ALPHA_BIAS.
    pub bias: [f32; 4],
    /// GL_DEPTH_SCALE.
    pub depth_scale: f32,
    /// GL_DEPTH_BIAS.
    pub depth_bias: f32,
    /// GL_INDEX_SHIFT.
    pub index_shift: i32,
    /// GL_INDEX_OFFSET.
    pub index_offset: i32,
    /// GL_MAP_COLOR.
    pub map_color: bool,
    /// GL_MAP_STENCIL.
    pub map_stencil: bool,
    /// GL_ZOOM_X, GL_ZOOM_Y (glPixelZoom).
    pub zoom: [f32; 2],
}

impl Default for PixelModeAttrib {
    fn default() -> Self {
        PixelModeAttrib {
            read_buffer: BufferName::FRONT,
            scale: [1.0; 4],
            bias: [0.0; 4],
            depth_scale: 1.0,
            depth_bias: 0.0,
            index_shift: 0,
            index_offset: 0,
            map_color: false,
            map_stencil: false,
            zoom: [1.0; 2],
        }
    }
}

/// GL_MAX_PIXEL_MAP_TABLE, as Mesa.
pub const MAX_PIXEL_MAP_TABLE: usize = 256;

/// The pixel maps (glPixelMap, GL 1.5 §3.6.3, table 6.18), GL_PIXEL_MAP_I_TO_I (index 0) to GL_PIXEL_MAP_A_TO_A
/// (index 9) in GLenum order; each starts with one entry, 0.
///
/// ```
/// # use softgl::state::PixelMaps;
/// let m = PixelMaps::default();
/// assert!(m.maps.iter().all(|v| v.as_slice() == [0.0]));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct PixelMaps {
    /// The tables, by GLenum − GL_PIXEL_MAP_I_TO_I.
    pub maps: [Vec<f32>; 10],
}

impl Default for PixelMaps {
    fn default() -> Self {
        PixelMaps { maps: std::array::from_fn(|_| vec![0.0]) }
    }
}

/// C's `(GLuint) f` of glClearIndex as gcc compiles it for x86-64 (a 64-bit truncation whose low 32 bits are
/// kept; NaN and values beyond ±2^63 give 0), read back as a signed integer.
///
/// ```
/// # use softgl::state::index_from_float;
/// assert_eq!((index_from_float(3.7), index_from_float(-2.5), index_from_float(f32::NAN)), (3, -2, 0));
/// ```
pub fn index_from_float(f: f32) -> i32 {
    if f.abs() < 9.223372e18 { f as i64 as i32 } else { 0 }
}
