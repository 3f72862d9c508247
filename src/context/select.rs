//! Selection and feedback (GL 1.5 §5.2, §5.3) as Mesa 22.3 implements them (main/feedback.c, with the state
//! tracker's draw-module stages of st_cb_feedback.c taking the primitives: `pipeline::feedback`): glRenderMode,
//! glSelectBuffer, the name stack, glFeedbackBuffer and glPassThrough. State in `state::select`.
//!
//! The C boundary hands over the program's buffers as addresses; the records are kept here (at most the buffer's
//! size) and given back when glRenderMode leaves the mode (`RenderModeEnd`), which the C entry point copies into
//! the program's memory. Mesa writes each value into the buffer as it is made, so the only difference a program
//! could see is reading the buffer before glRenderMode returns from the mode, which the spec leaves undefined.
//!
//! Deviation: glSelectBuffer with a NULL buffer and a size > 0 is accepted as in Mesa, but the records then go
//! nowhere (Mesa would write through the NULL pointer).

use super::*;
use crate::state::select::{FeedbackType, MAX_NAME_STACK_DEPTH, RenderMode};

/// The records a render mode leaves behind (glRenderMode's return value and what is in the buffer).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RenderModeEnd {
    /// glRenderMode's value: 0 leaving GL_RENDER; the number of hit records leaving GL_SELECT, or the number of
    /// values written leaving GL_FEEDBACK; −1 when the buffer overflowed.
    pub value: i32,
    /// The values written to the buffer of the mode left.
    pub records: Records,
}

/// The values a mode wrote to its buffer, at most the buffer's size.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum Records {
    /// GL_RENDER writes nothing.
    #[default]
    None,
    /// The selection buffer's hit records, for the buffer at `address` (glSelectBuffer's pointer; 0 for none).
    Select {
        /// The buffer's address.
        address: usize,
        /// The values, from the buffer's start.
        values: Vec<u32>,
    },
    /// The feedback buffer's tokens and vertices, for the buffer at `address` (glFeedbackBuffer's pointer).
    Feedback {
        /// The buffer's address.
        address: usize,
        /// The values, from the buffer's start.
        values: Vec<f32>,
    },
}

/// The token glBitmap, glDrawPixels and glCopyPixels write in feedback mode before the raster position's vertex.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RasterToken {
    /// GL_BITMAP_TOKEN.
    Bitmap,
    /// GL_DRAW_PIXEL_TOKEN.
    DrawPixel,
    /// GL_COPY_PIXEL_TOKEN.
    CopyPixel,
}

impl RasterToken {
    fn value(self) -> u32 {
        match self {
            RasterToken::Bitmap => GL_BITMAP_TOKEN,
            RasterToken::DrawPixel => GL_DRAW_PIXEL_TOKEN,
            RasterToken::CopyPixel => GL_COPY_PIXEL_TOKEN,
        }
    }
}

impl<C: ColorStorage> Context<C> {
    /// glRenderMode: leaves the current mode (writing the pending hit record, returning the records and the
    /// count, resetting the buffer's count and the name stack) and enters `mode`.
    ///
    /// ```
    /// # use glam::{DVec4, Vec4};
    /// # use softgl::{Context, ContextConfig, Primitive};
    /// # use softgl::context::select::Records;
    /// # use softgl::state::select::RenderMode;
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.select_buffer(16).unwrap();
    /// ctx.render_mode(RenderMode::Select).unwrap();
    /// ctx.init_names().unwrap();
    /// ctx.push_name(7).unwrap();
    /// ctx.begin(Primitive::Points).unwrap();
    /// ctx.vertex(DVec4::new(0.0, 0.0, 0.0, 1.0));
    /// ctx.end().unwrap();
    /// let end = ctx.render_mode(RenderMode::Render).unwrap();
    /// assert_eq!(end.value, 1);
    /// assert_eq!(end.records, Records::Select { address: 0, values: vec![1, 0x8000_0000, 0x8000_0000, 7] });
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd (nothing changes). Entering GL_SELECT or GL_FEEDBACK
    /// without a buffer records GL_INVALID_OPERATION but enters the mode all the same, as Mesa does.
    pub fn render_mode(&mut self, mode: RenderMode) -> Result<RenderModeEnd, GlError> {
        self.render_mode_gl(u32::from(mode))
    }

    /// glRenderMode with the mode as given: an unknown one records GL_INVALID_ENUM and returns 0 after the current
    /// mode has been left as for any other (its records are returned and its buffer's count reset), the mode
    /// staying what it was, as in Mesa's _mesa_RenderMode.
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    #[doc(hidden)]
    pub fn render_mode_gl(&mut self, mode: u32) -> Result<RenderModeEnd, GlError> {
        if self.in_begin() {
            return self.record(Err(GlError::InvalidOperation));
        }
        // Mesa's FLUSH_VERTICES: what is waiting is drawn in the mode it was specified in.
        self.flush_queue();
        let s = &mut self.state.select;
        let mut end = match s.mode {
            RenderMode::Render => RenderModeEnd::default(),
            RenderMode::Select => {
                s.flush_hit();
                let b = &mut s.select;
                let value = if b.count > b.size { -1 } else { b.hits };
                let values = std::mem::take(&mut b.values);
                (b.count, b.hits) = (0, 0);
                s.names.clear();
                RenderModeEnd { value, records: Records::Select { address: b.address, values } }
            }
            RenderMode::Feedback => {
                let b = &mut s.feedback;
                let value = if b.count > b.size { -1 } else { b.count.min(i32::MAX as usize) as i32 };
                let values = std::mem::take(&mut b.values);
                b.count = 0;
                RenderModeEnd { value, records: Records::Feedback { address: b.address, values } }
            }
        };
        let new = match RenderMode::try_from(mode) {
            Ok(m) => m,
            Err(e) => {
                self.record_error(e);
                end.value = 0;
                return Ok(end);
            }
        };
        let missing = match new {
            RenderMode::Render => false,
            RenderMode::Select => s.select.size == 0,
            RenderMode::Feedback => s.feedback.size == 0,
        };
        if missing {
            self.record_error(GlError::InvalidOperation);
        }
        self.state.select.mode = new;
        // Feedback carries the texture coordinates of unit 0 whether or not it textures.
        self.dirty |= Dirty::ALL;
        Ok(end)
    }

    /// glSelectBuffer for a Rust caller: `size` values of hit records, returned by `render_mode` when it leaves
    /// GL_SELECT.
    ///
    /// # Errors
    /// As `select_buffer_at`.
    pub fn select_buffer(&mut self, size: i32) -> Result<(), GlError> {
        self.select_buffer_at(size, 0)
    }

    /// glSelectBuffer: the program's buffer of `size` values at `address` (GL_SELECTION_BUFFER_POINTER; the C
    /// boundary copies the records there when glRenderMode leaves GL_SELECT). Resets the count and the hit.
    ///
    /// # Errors
    /// GL_INVALID_VALUE for size < 0; GL_INVALID_OPERATION in GL_SELECT mode or between glBegin and glEnd.
    pub fn select_buffer_at(&mut self, size: i32, address: usize) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            if size < 0 {
                return Err(GlError::InvalidValue);
            }
            let s = &mut c.state.select;
            if s.mode == RenderMode::Select {
                return Err(GlError::InvalidOperation);
            }
            s.select.size = size as usize;
            s.select.address = address;
            s.select.values.clear();
            s.select.count = 0;
            (s.hit, s.hit_min, s.hit_max) = (false, 1.0, 0.0);
            Ok(())
        })
    }

    /// glFeedbackBuffer for a Rust caller: `size` values of type `ty`, returned by `render_mode` when it leaves
    /// GL_FEEDBACK.
    ///
    /// # Errors
    /// As `feedback_buffer_at`.
    pub fn feedback_buffer(&mut self, size: i32, ty: FeedbackType) -> Result<(), GlError> {
        self.set_feedback_buffer(size, u32::from(ty), 0, false)
    }

    /// glFeedbackBuffer: the program's buffer of `size` floats at `address` (0: NULL), vertices of type `ty`
    /// (GL_2D … GL_4D_COLOR_TEXTURE). Resets the count.
    ///
    /// # Errors
    /// In Mesa's order: GL_INVALID_OPERATION in GL_FEEDBACK mode (or between glBegin and glEnd); GL_INVALID_VALUE
    /// for size < 0, and for a NULL buffer with size > 0 (which also sets GL_FEEDBACK_BUFFER_SIZE to 0, as Mesa
    /// does); GL_INVALID_ENUM for another type.
    pub fn feedback_buffer_at(&mut self, size: i32, ty: u32, address: usize) -> Result<(), GlError> {
        self.set_feedback_buffer(size, ty, address, true)
    }

    fn set_feedback_buffer(&mut self, size: i32, ty: u32, address: usize, pointer: bool) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let s = &mut c.state.select;
            if s.mode == RenderMode::Feedback {
                return Err(GlError::InvalidOperation);
            }
            if size < 0 {
                return Err(GlError::InvalidValue);
            }
            if pointer && address == 0 && size > 0 {
                s.feedback.size = 0;
                return Err(GlError::InvalidValue);
            }
            let ty = FeedbackType::try_from(ty)?;
            let f = &mut s.feedback;
            (f.ty, f.size, f.address, f.count) = (ty, size as usize, address, 0);
            f.values.clear();
            Ok(())
        })
    }

    /// glInitNames: empties the name stack (in GL_SELECT mode after writing the pending hit record).
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn init_names(&mut self) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let s = &mut c.state.select;
            if s.mode == RenderMode::Select {
                s.flush_hit();
            }
            s.names.clear();
            (s.hit, s.hit_min, s.hit_max) = (false, 1.0, 0.0);
            Ok(())
        })
    }

    /// glLoadName: replaces the top of the name stack (after writing the pending hit record); ignored outside
    /// GL_SELECT mode.
    ///
    /// # Errors
    /// GL_INVALID_OPERATION when the stack is empty (in GL_SELECT mode) or between glBegin and glEnd.
    pub fn load_name(&mut self, name: u32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let s = &mut c.state.select;
            if s.mode != RenderMode::Select {
                return Ok(());
            }
            let Some(top) = s.names.len().checked_sub(1) else {
                return Err(GlError::InvalidOperation);
            };
            s.flush_hit();
            s.names[top] = name;
            Ok(())
        })
    }

    /// glPushName: writes the pending hit record, then pushes `name`; ignored outside GL_SELECT mode.
    ///
    /// # Errors
    /// GL_STACK_OVERFLOW when the stack holds GL_MAX_NAME_STACK_DEPTH (64) names (the hit record is written all
    /// the same, as in Mesa); GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn push_name(&mut self, name: u32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let s = &mut c.state.select;
            if s.mode != RenderMode::Select {
                return Ok(());
            }
            s.flush_hit();
            if s.names.len() >= MAX_NAME_STACK_DEPTH {
                return Err(GlError::StackOverflow);
            }
            s.names.push(name);
            Ok(())
        })
    }

    /// glPopName: writes the pending hit record, then pops a name; ignored outside GL_SELECT mode.
    ///
    /// # Errors
    /// GL_STACK_UNDERFLOW when the stack is empty (after writing the hit record); GL_INVALID_OPERATION between
    /// glBegin and glEnd.
    pub fn pop_name(&mut self) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let s = &mut c.state.select;
            if s.mode != RenderMode::Select {
                return Ok(());
            }
            s.flush_hit();
            s.names.pop().map(|_| ()).ok_or(GlError::StackUnderflow)
        })
    }

    /// glPassThrough: in GL_FEEDBACK mode, writes GL_PASS_THROUGH_TOKEN and `token`; nothing otherwise.
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn pass_through(&mut self, token: f32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let s = &mut c.state.select;
            if s.mode == RenderMode::Feedback {
                s.feedback_token(GL_PASS_THROUGH_TOKEN as f32);
                s.feedback_token(token);
            }
            Ok(())
        })
    }

    /// For glBitmap, glDrawPixels and glCopyPixels in GL_FEEDBACK mode (Mesa's drawpix.c: with a valid raster
    /// position, instead of drawing): writes `token` and one feedback vertex of the current raster position:
    /// `win` is GL_CURRENT_RASTER_POSITION as stored (window x, y with y up from the bottom row, z, w), `color`
    /// GL_CURRENT_RASTER_COLOR and `tex` GL_CURRENT_RASTER_TEXTURE_COORDS (unit 0), each written as the feedback
    /// buffer's type asks. Does nothing in another mode (in GL_SELECT mode these commands do nothing at all:
    /// the hit flag is set by glRasterPos, `select_raster`). The caller checks the raster position's validity and
    /// moves it after a bitmap.
    pub fn feedback_raster(&mut self, token: RasterToken, win: Vec4, color: Vec4, tex: Vec4) {
        let s = &mut self.state.select;
        if s.mode == RenderMode::Feedback {
            s.feedback_token(token.value() as f32);
            s.feedback_vertex(win, color, tex);
        }
    }

    /// For glRasterPos and glWindowPos in GL_SELECT mode: records a hit at window depth `z` (the raster
    /// position's z), as Mesa's rastpos.c does with _mesa_update_hitflag(ctx, ctx->Current.RasterPos[2]) at the
    /// end of a glRasterPos whose position is valid (a clipped one returns before it). Does nothing in another
    /// mode. glBitmap, glDrawPixels and glCopyPixels set no hit (drawpix.c: "Do nothing. See OpenGL Spec,
    /// Appendix B, Corollary 6.").
    pub fn select_raster(&mut self, z: f32) {
        let s = &mut self.state.select;
        if s.mode == RenderMode::Select {
            s.update_hit(z);
        }
    }

    /// GL_SELECTION_BUFFER_POINTER or GL_FEEDBACK_BUFFER_POINTER (glGetPointerv): the buffer's address as given
    /// (0 before one is given); None for another pname.
    pub fn select_pointer(&self, pname: u32) -> Option<usize> {
        match pname {
            GL_SELECTION_BUFFER_POINTER => Some(self.state.select.select.address),
            GL_FEEDBACK_BUFFER_POINTER => Some(self.state.select.feedback.address),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ctx() -> Context {
        Context::with_size(ContextConfig::default(), 8, 8)
    }

    /// The name stack's errors, and its commands ignored outside GL_SELECT.
    #[test]
    fn name_stack_errors_follow_mesa() {
        let mut c = ctx();
        assert_eq!(c.push_name(1), Ok(()));
        assert!(c.state.select.names.is_empty());
        c.render_mode(RenderMode::Select).unwrap();
        assert_eq!(c.get_error(), Some(GlError::InvalidOperation)); // no buffer: entered anyway
        assert_eq!(c.state.select.mode, RenderMode::Select);
        assert_eq!(c.load_name(1), Err(GlError::InvalidOperation));
        assert_eq!(c.pop_name(), Err(GlError::StackUnderflow));
        for i in 0..64 {
            c.push_name(i).unwrap();
        }
        c.get_error();
        assert_eq!(c.push_name(64), Err(GlError::StackOverflow));
        assert_eq!(c.state.select.names.len(), 64);
        let end = c.render_mode(RenderMode::Render).unwrap();
        assert_eq!((end.value, c.state.select.names.len()), (0, 0));
    }

    /// Overflowing buffers make glRenderMode return −1, with the buffer filled to its size.
    #[test]
    fn overflow_returns_minus_one() {
        let mut c = ctx();
        c.feedback_buffer(3, FeedbackType::TwoD).unwrap();
        c.render_mode(RenderMode::Feedback).unwrap();
        c.pass_through(1.0).unwrap();
        c.pass_through(2.0).unwrap();
        let end = c.render_mode(RenderMode::Render).unwrap();
        let pt = GL_PASS_THROUGH_TOKEN as f32;
        assert_eq!(
            end,
            RenderModeEnd { value: -1, records: Records::Feedback { address: 0, values: vec![pt, 1.0, pt] } }
        );
        assert_eq!(c.feedback_buffer_at(4, GL_2D, 0), Err(GlError::InvalidValue));
        assert_eq!(c.state.select.feedback.size, 0);
        c.get_error();
        assert_eq!(c.feedback_buffer_at(4, 0x1234, 16), Err(GlError::InvalidEnum));
    }
}
