//! Whole-framebuffer operations (GL 1.5 §4.2: glDrawBuffer, the masks, glClear and its clear values, glAccum),
//! the stencil test's state (§4.1.5), pixel storage (§4.3.1), glReadBuffer and glReadPixels (§4.3.2) and
//! glFinish (§5.5), as `Context` methods.

use super::*;
use crate::command::dirty;
use crate::framebuffer::Accum;

impl<C: ColorStorage> Context<C> {
    // ----- framebuffer operations (GL 1.5 §4.2) ------------------------------------------------------------------

    /// glClear: clears the colour, depth, stencil and accumulation buffers `mask` names inside the scissor box
    /// when it is enabled, honouring glColorMask, glDepthMask and glStencilMask (a buffer the context lacks is
    /// skipped; with glDrawBuffer(GL_NONE) no colour is cleared).
    ///
    /// ```
    /// use softgl::{ClearMask, Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig { stencil_bits: 8, ..Default::default() }, 4, 4);
    /// ctx.clear_color(glam::Vec4::new(1.0, 0.5, 0.0, 1.0)).unwrap();
    /// ctx.clear_stencil(0x1A5).unwrap();
    /// ctx.clear(ClearMask::COLOR | ClearMask::DEPTH | ClearMask::STENCIL).unwrap();
    /// assert_eq!((ctx.framebuffer().color[0], ctx.framebuffer().stencil[0]), ([255, 128, 0, 255], 0xA5));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn clear(&mut self, mask: ClearMask) -> Result<(), GlError> {
        self.query(|_| Ok(()))?;
        // In selection and feedback mode nothing is drawn (Mesa's _mesa_Clear clears only in GL_RENDER).
        if self.state.select.mode != crate::state::select::RenderMode::Render {
            return Ok(());
        }
        self.flush_raster();
        let Some(rect) = self.draw_rect() else {
            return Ok(());
        };
        let s = &self.state;
        let color = (mask.contains(ClearMask::COLOR) && !s.color_buffer.draw_buffer.is_none())
            .then(|| (pipeline::fragment::to_unorm8(s.color_buffer.clear_value), s.color_buffer.writemask));
        let max = self.fb.depth_max();
        let llvmpipe32 = self.fb.llvmpipe_depth32();
        let depth = (mask.contains(ClearMask::DEPTH) && s.depth.writemask).then(|| {
            if llvmpipe32 {
                // util_pack_z for Z32_UNORM: the clear depth times 2^32 − 1 in double, truncated.
                (s.depth.clear_value.clamp(0.0, 1.0) * u32::MAX as f64) as u32
            } else {
                pipeline::fragment::depth_to_fixed(s.depth.clear_value as f32, max)
            }
        });
        let (stencil, stencil_mask) = (s.stencil.clear_value as u8, s.stencil.writemask as u8);
        let accum = s.accum.clear_value.to_array().map(crate::framebuffer::float_to_short);
        self.fb.clear(rect, color, depth);
        if mask.contains(ClearMask::STENCIL) {
            self.fb.clear_stencil(rect, stencil, stencil_mask);
        }
        if mask.contains(ClearMask::ACCUM) {
            self.fb.clear_accum(rect, accum);
        }
        Ok(())
    }

    /// The pixels glClear and glAccum touch: the framebuffer, cut to the scissor box when the scissor test is
    /// on (x0, y0, x1, y1; exclusive ends); None when empty.
    fn draw_rect(&self) -> Option<[usize; 4]> {
        let s = &self.state;
        let (w, h) = (self.fb.width() as i32, self.fb.height() as i32);
        let mut rect = [0, 0, w, h];
        if s.scissor.test {
            let sc = s.scissor.scissor_box;
            rect =
                [sc.x.max(0), sc.y.max(0), sc.x.saturating_add(sc.width).min(w), sc.y.saturating_add(sc.height).min(h)];
        }
        (rect[0] < rect[2] && rect[1] < rect[3]).then(|| rect.map(|v| v as usize))
    }

    /// glAccum: `op` with `value` on the accumulation buffer inside the scissor box (`framebuffer::Accum` gives
    /// Mesa's arithmetic). GL_LOAD and GL_ACCUM read nothing with glReadBuffer(GL_NONE), GL_RETURN writes nothing
    /// with glDrawBuffer(GL_NONE) and only the channels glColorMask allows.
    ///
    /// ```
    /// use softgl::framebuffer::Accum;
    /// use softgl::{ClearMask, Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig { accum_bits: 16, ..Default::default() }, 2, 2);
    /// ctx.clear_color(glam::Vec4::new(1.0, 0.5, 0.0, 1.0)).unwrap();
    /// ctx.clear(ClearMask::COLOR).unwrap();
    /// ctx.accum(Accum::Load, 0.5).unwrap(); // half of the colour
    /// ctx.accum(Accum::Return, 1.0).unwrap();
    /// assert_eq!(ctx.framebuffer().color[0], [127, 64, 0, 127]); // 16383 / 32767 · 255 = 127.496
    /// let mut none = Context::with_size(ContextConfig::default(), 2, 2);
    /// assert_eq!(none.accum(Accum::Load, 1.0), Err(GlError::InvalidOperation)); // no accumulation buffer
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION without an accumulation buffer, or between glBegin and glEnd.
    pub fn accum(&mut self, op: Accum, value: f32) -> Result<(), GlError> {
        self.query(|c| if c.fb.accum_bits() == 0 { Err(GlError::InvalidOperation) } else { Ok(()) })?;
        // As glClear: nothing in selection and feedback mode (Mesa's _mesa_Accum works only in GL_RENDER).
        if self.state.select.mode != crate::state::select::RenderMode::Render {
            return Ok(());
        }
        self.flush_raster();
        let Some(rect) = self.draw_rect() else {
            return Ok(());
        };
        let s = &self.state;
        match op {
            Accum::Load | Accum::Accum if s.pixel_mode.read_buffer.is_none() => return Ok(()),
            Accum::Return if s.color_buffer.draw_buffer.is_none() => return Ok(()),
            _ => {}
        }
        let mask = s.color_buffer.writemask;
        self.fb.accum_op(rect, op, value, mask);
        Ok(())
    }

    /// glClearAccum: each component clamped to [−1, 1] (NaN becomes −1, as Mesa's CLAMP).
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.clear_accum(Vec4::new(2.0, -3.0, 0.5, f32::NAN)).unwrap();
    /// assert_eq!(ctx.state().accum.clear_value, Vec4::new(1.0, -1.0, 0.5, -1.0));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn clear_accum(&mut self, c: Vec4) -> Result<(), GlError> {
        self.command(Dirty::NONE, |ctx| {
            ctx.state.accum.clear_value = Vec4::from_array(c.to_array().map(clamp_signed));
            Ok(())
        })
    }

    /// glClearStencil: kept as given (glClear writes its low bits).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, enums::GL_STENCIL_CLEAR_VALUE};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.clear_stencil(300).unwrap();
    /// assert_eq!(ctx.get(GL_STENCIL_CLEAR_VALUE).unwrap().integers().next(), Some(300));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn clear_stencil(&mut self, s: i32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            c.state.stencil.clear_value = s;
            Ok(())
        })
    }

    /// glStencilFunc: the comparison, the reference (kept as given; clamped to the buffer's range when queried
    /// and used) and the mask.
    ///
    /// ```
    /// # use softgl::{CompareFunc, Context, ContextConfig, enums::GL_STENCIL_REF};
    /// let mut ctx = Context::with_size(ContextConfig { stencil_bits: 8, ..Default::default() }, 8, 8);
    /// ctx.stencil_func(CompareFunc::Equal, 300, 0x1234).unwrap();
    /// assert_eq!(ctx.get(GL_STENCIL_REF).unwrap().integers().next(), Some(255));
    /// assert_eq!(ctx.state().stencil.value_mask, 0x1234);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn stencil_func(&mut self, func: CompareFunc, reference: i32, mask: u32) -> Result<(), GlError> {
        self.command(dirty::STENCIL_FUNC, |c| {
            let s = &mut c.state.stencil;
            (s.func, s.reference, s.value_mask) = (func, reference, mask);
            Ok(())
        })
    }

    /// glStencilOp: the ops for stencil fail, depth fail and depth pass.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, state::StencilOp};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.stencil_op([StencilOp::IncrWrap, StencilOp::DecrWrap, StencilOp::Invert]).unwrap();
    /// assert_eq!(ctx.state().stencil.depth_pass, StencilOp::Invert);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn stencil_op(&mut self, ops: [StencilOp; 3]) -> Result<(), GlError> {
        self.command(dirty::STENCIL_OP, |c| {
            let s = &mut c.state.stencil;
            [s.fail, s.depth_fail, s.depth_pass] = ops;
            Ok(())
        })
    }

    /// glStencilMask: the bits of the stencil buffer that drawing and glClear may change (kept as given).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.stencil_mask(0x1F3).unwrap();
    /// assert_eq!(ctx.state().stencil.writemask, 0x1F3);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn stencil_mask(&mut self, mask: u32) -> Result<(), GlError> {
        self.command(dirty::STENCIL_MASK, |c| {
            c.state.stencil.writemask = mask;
            Ok(())
        })
    }

    /// glDrawBuffer: the colour buffer drawing and glClear write; GL_NONE writes none (fragments still go
    /// through the depth test and write depth).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError, state::BufferName, enums::{GL_AUX0, GL_BACK}};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.draw_buffer(BufferName::try_from(GL_BACK).unwrap()).unwrap(); // the one buffer, as in Mesa's OSMesa
    /// assert_eq!(ctx.draw_buffer(BufferName::try_from(GL_AUX0).unwrap()), Err(GlError::InvalidOperation));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION for a buffer the single-buffered surface lacks (right, auxiliary, attachments;
    /// `BufferName::on_single_buffer`), or between glBegin and glEnd.
    pub fn draw_buffer(&mut self, buffer: BufferName) -> Result<(), GlError> {
        self.command(dirty::DRAW_BUFFER, |c| {
            if !buffer.on_single_buffer() {
                return Err(GlError::InvalidOperation);
            }
            c.state.color_buffer.draw_buffer = buffer;
            Ok(())
        })
    }

    /// glReadBuffer: the colour buffer glReadPixels and glAccum read; with GL_NONE reading colours is
    /// GL_INVALID_OPERATION and GL_LOAD / GL_ACCUM do nothing.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError, state::BufferName, enums::{GL_RGBA, GL_UNSIGNED_BYTE}};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.read_buffer(BufferName::NONE).unwrap();
    /// let mut px = [0u8; 4];
    /// assert_eq!(ctx.read_pixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &mut px), Err(GlError::InvalidOperation));
    /// ```
    ///
    /// # Errors
    /// As `draw_buffer`.
    pub fn read_buffer(&mut self, buffer: BufferName) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            if !buffer.on_single_buffer() {
                return Err(GlError::InvalidOperation);
            }
            c.state.pixel_mode.read_buffer = buffer;
            Ok(())
        })
    }

    /// glClearIndex: stored truncated to an integer, as Mesa stores it (unused in RGBA).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.clear_index(3.7).unwrap();
    /// assert_eq!(ctx.state().color_buffer.clear_index, 3);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn clear_index(&mut self, c: f32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |ctx| {
            ctx.state.color_buffer.clear_index = index_from_float(c);
            Ok(())
        })
    }

    /// glIndexMask: stored (unused in RGBA).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.index_mask(0x1234).unwrap();
    /// assert_eq!(ctx.state().color_buffer.index_writemask, 0x1234);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn index_mask(&mut self, mask: u32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            c.state.color_buffer.index_writemask = mask;
            Ok(())
        })
    }

    /// glClearColor: each component clamped to [0, 1] (NaN becomes 0).
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.clear_color(Vec4::new(2.0, -1.0, f32::NAN, 0.5)).unwrap();
    /// assert_eq!(ctx.state().color_buffer.clear_value, Vec4::new(1.0, 0.0, 0.0, 0.5));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn clear_color(&mut self, c: Vec4) -> Result<(), GlError> {
        self.command(Dirty::NONE, |ctx| {
            ctx.state.color_buffer.clear_value = Vec4::from_array(c.to_array().map(|v| clamp01(v as f64) as f32));
            Ok(())
        })
    }

    /// glClearDepth, clamped to [0, 1].
    ///
    /// ```
    /// # use softgl::{ClearMask, Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 4, 4);
    /// ctx.clear(ClearMask::DEPTH).unwrap(); // the initial clear depth is 1
    /// assert_eq!(ctx.framebuffer().depth[0], 0xFF_FFFF);
    /// ctx.clear_depth(-3.0).unwrap(); // clamped to 0
    /// ctx.clear(ClearMask::DEPTH).unwrap();
    /// assert_eq!(ctx.framebuffer().depth[0], 0);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn clear_depth(&mut self, d: f64) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            c.state.depth.clear_value = clamp01(d);
            Ok(())
        })
    }

    /// glPixelStore: sets the pack (GL_PACK_*) or unpack (GL_UNPACK_*) parameter `pname`.
    ///
    /// ```
    /// # use softgl::enums::{GL_PACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH};
    /// # use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.pixel_store(GL_PACK_ALIGNMENT, 3), Err(GlError::InvalidValue));
    /// ctx.pixel_store(GL_PACK_ALIGNMENT, 1).unwrap();
    /// ctx.pixel_store(GL_UNPACK_ROW_LENGTH, 16).unwrap();
    /// assert_eq!((ctx.state().pixel_store.pack.alignment, ctx.state().pixel_store.unpack.row_length), (1, 16));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for an unknown pname; GL_INVALID_VALUE for a negative value or an alignment other than
    /// 1, 2, 4, 8; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn pixel_store(&mut self, pname: u32, value: i32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let images = match pname {
                GL_PACK_IMAGE_HEIGHT | GL_PACK_SKIP_IMAGES => Some(&mut c.state.pixel_store.pack),
                GL_UNPACK_IMAGE_HEIGHT | GL_UNPACK_SKIP_IMAGES => Some(&mut c.state.pixel_store.unpack),
                _ => None,
            };
            if let Some(store) = images {
                if value < 0 {
                    return Err(GlError::InvalidValue);
                }
                match pname {
                    GL_PACK_IMAGE_HEIGHT | GL_UNPACK_IMAGE_HEIGHT => store.image_height = value,
                    _ => store.skip_images = value,
                }
                return Ok(());
            }
            let (store, which) = match pname {
                GL_PACK_ALIGNMENT | GL_PACK_ROW_LENGTH | GL_PACK_SKIP_PIXELS | GL_PACK_SKIP_ROWS
                | GL_PACK_SWAP_BYTES | GL_PACK_LSB_FIRST => (&mut c.state.pixel_store.pack, pname - 0x0D00),
                GL_UNPACK_ALIGNMENT
                | GL_UNPACK_ROW_LENGTH
                | GL_UNPACK_SKIP_PIXELS
                | GL_UNPACK_SKIP_ROWS
                | GL_UNPACK_SWAP_BYTES
                | GL_UNPACK_LSB_FIRST => (&mut c.state.pixel_store.unpack, pname - 0x0CF0),
                _ => return Err(GlError::InvalidEnum),
            };
            // `which` is the pname's offset within its group: 0 swap, 1 lsb, 2 row length, 3 skip rows,
            // 4 skip pixels, 5 alignment.
            match which {
                0 => store.swap_bytes = value != 0,
                1 => store.lsb_first = value != 0,
                5 if matches!(value, 1 | 2 | 4 | 8) => store.alignment = value,
                5 => return Err(GlError::InvalidValue),
                _ if value < 0 => return Err(GlError::InvalidValue),
                2 => store.row_length = value,
                3 => store.skip_rows = value,
                _ => store.skip_pixels = value,
            }
            Ok(())
        })
    }

    /// glFlush / glFinish: softgl renders synchronously, so there is nothing left to do in the core; the C layer
    /// copies the colour buffer to the caller's buffer.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError, Primitive};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.finish().unwrap();
    /// ctx.begin(Primitive::Points).unwrap();
    /// assert_eq!(ctx.finish(), Err(GlError::InvalidOperation));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn finish(&mut self) -> Result<(), GlError> {
        self.query(|_| Ok(()))
    }

    /// glReadPixels into `out`, laid out by the pack parameters (`pack_size` gives the bytes needed).
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::enums::{GL_RGBA, GL_UNSIGNED_BYTE};
    /// # use softgl::{ClearMask, Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 4, 4);
    /// ctx.clear_color(Vec4::new(1.0, 0.0, 0.0, 1.0)).unwrap();
    /// ctx.clear(ClearMask::COLOR).unwrap();
    /// let mut px = [0u8; 4];
    /// ctx.read_pixels(2, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &mut px).unwrap();
    /// assert_eq!(px, [255, 0, 0, 255]);
    /// assert_eq!(ctx.read_pixels(0, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, &mut px), Err(GlError::InvalidValue));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE for a negative size; GL_INVALID_ENUM for an unknown format or type; GL_INVALID_OPERATION
    /// for GL_DEPTH_COMPONENT without a depth buffer, GL_STENCIL_INDEX without a stencil buffer, colours with
    /// glReadBuffer(GL_NONE), or between glBegin and glEnd. GL_INVALID_VALUE also when
    /// `out` is shorter than `pack_size` says (a caller bug the C API cannot see).
    #[allow(clippy::too_many_arguments)]
    pub fn read_pixels(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        format: u32,
        ty: u32,
        out: &mut [u8],
    ) -> Result<(), GlError> {
        if self.begin.is_none() {
            // Mesa validates its state (analysing the matrices) first, whatever the arguments.
            self.analyse_matrices();
            self.flush_raster();
        }
        self.query(|c| {
            let layout = crate::readback::PackLayout::new(&c.state.pixel_store.pack, width, height, format, ty)?;
            let missing = match format {
                GL_DEPTH_COMPONENT => c.fb.depth_bits() == 0,
                GL_STENCIL_INDEX => c.fb.stencil_bits() == 0,
                _ => c.state.pixel_mode.read_buffer.is_none(),
            };
            if missing {
                return Err(GlError::InvalidOperation);
            }
            if out.len() < layout.size() {
                return Err(GlError::InvalidValue);
            }
            let transfer = crate::readback::Transfer { mode: &c.state.pixel_mode, maps: &c.state.pixel_maps };
            crate::readback::read_with(&c.fb, &layout, x, y, Some(transfer), out);
            Ok(())
        })
    }

    /// The bytes glReadPixels writes for these arguments under the current pack parameters.
    ///
    /// ```
    /// # use softgl::enums::{GL_PACK_ALIGNMENT, GL_RGB, GL_UNSIGNED_BYTE};
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// // Rows of 3 RGB pixels (9 bytes) start 4-byte aligned: 12 + 9 bytes.
    /// assert_eq!(ctx.pack_size(3, 2, GL_RGB, GL_UNSIGNED_BYTE), Ok(21));
    /// ctx.pixel_store(GL_PACK_ALIGNMENT, 1).unwrap();
    /// assert_eq!(ctx.pack_size(3, 2, GL_RGB, GL_UNSIGNED_BYTE), Ok(18));
    /// ```
    ///
    /// # Errors
    /// As `read_pixels` for the size, format and type.
    pub fn pack_size(&self, width: i32, height: i32, format: u32, ty: u32) -> Result<usize, GlError> {
        crate::readback::PackLayout::new(&self.state.pixel_store.pack, width, height, format, ty).map(|l| l.size())
    }
}
