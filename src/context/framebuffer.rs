//! Whole-framebuffer operations (GL 1.5 §4.2: glClear and its clear values), pixel storage (§4.3.1),
//! glReadPixels (§4.3.2) and glFinish (§5.5), as `Context` methods.

use super::*;

impl<C: ColorStorage> Context<C> {
    // ----- framebuffer operations (GL 1.5 §4.2) ------------------------------------------------------------------

    /// glClear: clears the colour buffer and/or the depth buffer inside the scissor box when it is enabled,
    /// honouring glColorMask and glDepthMask. Stencil and accumulation bits are accepted and do nothing, since
    /// softgl has neither buffer yet.
    ///
    /// ```
    /// use softgl::{ClearMask, Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 4, 4);
    /// ctx.clear_color(glam::Vec4::new(1.0, 0.5, 0.0, 1.0)).unwrap();
    /// ctx.clear(ClearMask::COLOR | ClearMask::DEPTH).unwrap();
    /// assert_eq!(ctx.framebuffer().color[0], [255, 128, 0, 255]);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn clear(&mut self, mask: ClearMask) -> Result<(), GlError> {
        self.query(|_| Ok(()))?;
        self.flush_raster();
        let s = &self.state;
        let (w, h) = (self.fb.width() as i32, self.fb.height() as i32);
        let mut rect = [0, 0, w, h];
        if s.scissor.test {
            let sc = s.scissor.scissor_box;
            rect =
                [sc.x.max(0), sc.y.max(0), sc.x.saturating_add(sc.width).min(w), sc.y.saturating_add(sc.height).min(h)];
        }
        if rect[0] >= rect[2] || rect[1] >= rect[3] {
            return Ok(());
        }
        let rect = rect.map(|v| v as usize);
        let color = mask
            .contains(ClearMask::COLOR)
            .then(|| (pipeline::fragment::to_unorm8(s.color_buffer.clear_value), s.color_buffer.writemask));
        let max = self.fb.depth_max();
        let depth = (mask.contains(ClearMask::DEPTH) && s.depth.writemask)
            .then(|| pipeline::fragment::depth_to_fixed(s.depth.clear_value as f32, max));
        self.fb.clear(rect, color, depth);
        Ok(())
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
    /// for GL_DEPTH_COMPONENT without a depth buffer, or between glBegin and glEnd. GL_INVALID_VALUE also when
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
            self.flush_raster();
        }
        self.query(|c| {
            let layout = crate::readback::PackLayout::new(&c.state.pixel_store.pack, width, height, format, ty)?;
            if format == GL_DEPTH_COMPONENT && c.fb.depth_bits() == 0 {
                return Err(GlError::InvalidOperation);
            }
            if out.len() < layout.size() {
                return Err(GlError::InvalidValue);
            }
            crate::readback::read(&c.fb, &layout, x, y, out);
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
