//! The raster position and the pixel rectangles (GL 1.5 §2.13, §3.6, §3.7, §4.3): glRasterPos, glWindowPos,
//! glBitmap, glDrawPixels, glCopyPixels, glPixelZoom, glPixelTransfer and glPixelMap.
//!
//! The raster position is computed as Mesa's `_mesa_RasterPos` computes it (which Mesa 22.3's state tracker
//! uses for fixed-function vertex processing): the position through the modelview and projection in f32, summed
//! row by row left to right, clipped against the view volume and the enabled user clip planes (the valid bit),
//! divided by w and mapped by the viewport as `_mesa_get_viewport_xform` gives it; the distance for fog is the
//! eye distance √(x² + y² + z²). Unlike Mesa, the raster colour is lit as a vertex is lit (the pipeline's
//! lighting, with the eye position and GL_NORMALIZE / GL_RESCALE_NORMAL, GL 1.5 §2.13: "as if it were a
//! vertex"), where Mesa's `shade_rastpos` takes the object position for the eye position and ignores the
//! normal's rescaling; the two agree whenever the modelview is the identity for local lights.

use super::select::RasterToken;
use super::*;
use crate::pipeline::setup::{self, PixelData, PixelRect};
use crate::pipeline::transform::{clamp_color, transform_point};
use crate::pipeline::{lighting, texgen};
use crate::plan::texgen::TexGenPlan;
use crate::state::RasterPos;
use crate::state::select::RenderMode;
use crate::state::texture::MAX_TEXTURE_UNITS;

impl<C: ColorStorage> Context<C> {
    /// glRasterPos: the current raster position becomes the object position `v` transformed, clipped, lit and
    /// textured as a vertex would be (GL 1.5 §2.13); outside the view volume or a user clip plane it becomes
    /// invalid, and the pixel commands then draw nothing.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.raster_pos(Vec4::new(0.0, 0.0, 0.0, 1.0)).unwrap();
    /// let r = ctx.state().current.raster;
    /// assert!(r.valid && r.position == Vec4::new(4.0, 4.0, 0.5, 1.0));
    /// ctx.raster_pos(Vec4::new(2.0, 0.0, 0.0, 1.0)).unwrap(); // right of the view volume
    /// assert!(!ctx.state().current.raster.valid);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn raster_pos(&mut self, v: Vec4) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            c.update_plan();
            if let Some(r) = c.compute_raster_pos(v) {
                c.state.current.raster = r;
                c.select_raster(r.position.z);
            } else {
                c.state.current.raster.valid = false;
            }
            Ok(())
        })
    }

    /// The raster position of object position `v` (`raster_pos`), None when it is clipped.
    fn compute_raster_pos(&self, v: Vec4) -> Option<RasterPos> {
        let s = &self.state;
        let m = &s.matrices;
        // As Mesa's TRANSFORM_POINT: each row summed left to right, in f32 without fused operations.
        let eye = transform_point(m.modelview.top(), v);
        let clip = transform_point(m.projection.top(), eye);
        // The view volume: z first, then x and y (Mesa's order; a NaN passes, as in Mesa).
        if clip.z < -clip.w || clip.z > clip.w {
            return None;
        }
        if clip.x > clip.w || clip.x < -clip.w || clip.y > clip.w || clip.y < -clip.w {
            return None;
        }
        let plan = self.plan.as_ref().expect("updated");
        // The user planes as the clipper tests vertices (plane · clip < 0, summed left to right, as Mesa's).
        if crate::pipeline::clip::user_outcode(clip, &plan.user_clip) != 0 {
            return None;
        }
        let d = if clip.w == 0.0 { 1.0 } else { 1.0 / clip.w };
        let ndc = clip.truncate() * d;
        let vp = &s.viewport.viewport;
        let (hw, hh) = (0.5 * vp.width as f32, 0.5 * vp.height as f32);
        let [n, f] = s.viewport.depth_range.map(|x| x as f64);
        let scale = Vec3::new(hw, hh, (0.5 * (f - n)) as f32);
        let translate = Vec3::new(hw + vp.x as f32, hh + vp.y as f32, (0.5 * (n + f)) as f32);
        let window = ndc * scale + translate;
        let cur = &s.current;
        let distance = if s.fog.coord_src_is_coord {
            cur.fog_coord
        } else {
            (eye.x * eye.x + eye.y * eye.y + eye.z * eye.z).sqrt()
        };
        let (color, secondary) = match &plan.lighting {
            Some(lp) => {
                let e = eye.truncate() / eye.w;
                let (pri, sec) = lighting::shade_vertex(lp, &s.lighting.materials, cur.color, cur.normal, e);
                // The secondary colour's alpha is 1, as Mesa's (the vertex stage leaves it 0, unused).
                (pri, sec.truncate().extend(1.0))
            }
            None => (clamp_color(cur.color), clamp_color(cur.secondary_color)),
        };
        // The eye-space normal texture generation reads, formed once for every unit that generates.
        let mut normal = None;
        let mut tex_coords = cur.tex_coords;
        for (unit, tc) in tex_coords.iter_mut().enumerate().take(MAX_TEXTURE_UNITS) {
            let plan_gen = TexGenPlan::new(&s.texture.units[unit].texgen);
            if plan_gen.active() {
                let n = *normal.get_or_insert_with(|| {
                    let inv = m.modelview.current_inverse();
                    let rescale =
                        crate::plan::lighting::rescale_factor(s.transform.rescale_normal, &glam::Mat3::from_mat4(inv));
                    texgen::eye_normal(&inv, cur.normal, s.transform.normalize, rescale)
                });
                *tc = texgen::generate(&plan_gen, v, eye, n, *tc);
            }
            *tc = transform_point(m.texture[unit].top(), *tc);
        }
        Some(RasterPos {
            position: window.extend(clip.w),
            valid: true,
            color,
            secondary,
            tex_coords,
            distance,
            index: cur.index,
        })
    }

    /// glWindowPos (GL 1.4): the raster position at window coordinates (x, y), z mapped from [0, 1] into the depth
    /// range, w = 1, always valid; the colours are the current ones (clamped), the texture coordinates the current
    /// ones untransformed, the distance the fog coordinate when it is the fog source and 0 otherwise (as Mesa).
    ///
    /// ```
    /// # use glam::{Vec3, Vec4};
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.window_pos(Vec3::new(3.0, 20.0, 2.0)).unwrap(); // outside the window: still valid
    /// let r = ctx.state().current.raster;
    /// assert!(r.valid && r.position == Vec4::new(3.0, 20.0, 1.0, 1.0));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn window_pos(&mut self, v: Vec3) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let s = &c.state;
            let [n, f] = s.viewport.depth_range;
            let z = v.z.clamp(0.0, 1.0) * (f - n) + n;
            let cur = &s.current;
            c.state.current.raster = RasterPos {
                position: Vec4::new(v.x, v.y, z, 1.0),
                valid: true,
                color: clamp_color(cur.color),
                secondary: clamp_color(cur.secondary_color),
                tex_coords: cur.tex_coords,
                distance: if s.fog.coord_src_is_coord { cur.fog_coord } else { 0.0 },
                index: cur.index,
            };
            c.select_raster(z);
            Ok(())
        })
    }
}

/// glBitmap's arguments, its bits unpacked from client memory (as a display list keeps them).
#[derive(Clone, Debug, PartialEq)]
pub struct BitmapArgs {
    /// Width and height in pixels.
    pub size: [i32; 2],
    /// The origin (xorig, yorig): the raster position's place in the bitmap.
    pub origin: [f32; 2],
    /// How far the raster position moves (xmove, ymove).
    pub moves: [f32; 2],
    /// The bits, bottom row first (`pixels::unpack_bitmap`); None when the program passed none (the raster
    /// position still moves).
    pub bits: Option<std::sync::Arc<[bool]>>,
}

impl<C: ColorStorage> Context<C> {
    /// glBitmap (GL 1.5 §3.7): draws the set bits of the bitmap with its origin at the raster position, each a
    /// fragment with the raster position's depth, colours, texture coordinates and fog distance, through the whole
    /// fragment pipeline; then moves the raster position by `moves`. With an invalid raster position it does
    /// nothing (not even the move). The bitmap's corner is floor(raster position + 10⁻⁴ − origin), Mesa's
    /// rounding (its epsilon keeps a raster position a rounding error below a whole pixel on that pixel).
    ///
    /// ```
    /// # use glam::Vec3;
    /// # use softgl::{Context, ContextConfig, context::pixels::BitmapArgs};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.window_pos(Vec3::new(2.0, 3.0, 0.0)).unwrap();
    /// let bits = vec![true, false, false, true]; // 2 × 2, bottom row first
    /// ctx.bitmap(&BitmapArgs { size: [2, 2], origin: [0.0; 2], moves: [5.0, 0.0], bits: Some(bits.into()) }).unwrap();
    /// let fb = ctx.framebuffer();
    /// assert_eq!((fb.color[3 * 8 + 2], fb.color[3 * 8 + 3], fb.color[4 * 8 + 3]), ([255; 4], [0; 4], [255; 4]));
    /// assert_eq!(ctx.state().current.raster.position.x, 7.0);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE for a negative size; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn bitmap(&mut self, b: &BitmapArgs) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let [w, h] = b.size;
            if w < 0 || h < 0 {
                return Err(GlError::InvalidValue);
            }
            let r = c.state.current.raster;
            if !r.valid {
                return Ok(());
            }
            // Feedback mode writes the raster position instead of drawing; selection mode draws nothing.
            let mode = c.state.select.mode;
            if mode == RenderMode::Feedback {
                c.feedback_raster(RasterToken::Bitmap, r.position, r.color, r.tex_coords[0]);
            }
            if let (RenderMode::Render, true, Some(bits)) = (mode, w > 0 && h > 0, &b.bits) {
                // (Clamped far outside any window, so that the rectangle's far corner cannot overflow.)
                let corner = |p: f32, o: f32| (((p + 1e-4) - o).floor() as i64).clamp(-1 << 40, 1 << 40);
                let (x, y) = (corner(r.position.x, b.origin[0]), corner(r.position.y, b.origin[1]));
                let cols = |box_x: i64| (box_x - x) as u32;
                let rows = |gl_y: i64| (gl_y - y) as u32;
                let data = PixelData::Mask(bits.clone());
                c.draw_pixel_rect([x, y, x + w as i64, y + h as i64], cols, rows, w as usize, data, &r);
            }
            let p = &mut c.state.current.raster.position;
            p.x += b.moves[0];
            p.y += b.moves[1];
            Ok(())
        })
    }

    /// Queues a pixel rectangle's fragments for the bins: the window pixels of `rect` ([x0, y0, x1, y1) in GL
    /// window coordinates, y up) inside the plan's bounds, the pixel at column x and row y taking source pixel
    /// (`cols(x)`, `rows(y)`) of `data` (rows `width` pixels long), the raster position `r`'s depth, colours,
    /// texture coordinates and distance. The maps are built only over the visible part.
    fn draw_pixel_rect(
        &mut self,
        rect: [i64; 4],
        cols: impl Fn(i64) -> u32,
        rows: impl Fn(i64) -> u32,
        width: usize,
        data: PixelData,
        r: &RasterPos,
    ) {
        self.update_plan();
        self.draw_queue();
        let plan = self.plan.clone().expect("updated");
        let fb_h = self.fb.height() as i64;
        // In y-down rows, cut to the plan's bounds.
        let b = plan.bounds.map(|v| v as i64);
        let (x0, x1) = (rect[0].max(b[0]), rect[2].min(b[2]));
        let (j0, j1) = ((fb_h - rect[3]).max(b[1]), (fb_h - rect[1]).min(b[3]));
        if x0 >= x1 || j0 >= j1 {
            return;
        }
        let col_map: Arc<[u32]> = (x0..x1).map(cols).collect();
        let row_map: Arc<[u32]> = (j0..j1).map(|j| rows(fb_h - 1 - j)).collect();
        let pixels = PixelRect { origin: [x0 as i32, j0 as i32], cols: col_map, rows: row_map, width, data };
        let tex: Vec<Vec4> =
            plan.texture.as_ref().map_or(Vec::new(), |t| t.units.iter().map(|u| r.tex_coords[u.unit]).collect());
        let params = crate::pipeline::setup::Params::of(&plan);
        let (s, vary) = setup::pixel_rect(&params, pixels, r.position.z, r.color, r.secondary, r.distance, &tex);
        let bins = &mut self.scratch.bins;
        let start = bins.len();
        bins.setups().push(s, vary);
        bins.commit_general(start, &plan.frag);
        if bins.full() {
            bins.flush(&mut self.fb);
        }
    }
}

/// glDrawPixels' arguments, the image read out of client memory tightly packed (as a display list keeps it;
/// GL_BITMAP images one byte per pixel, 0 or 1, with `ty` GL_BITMAP).
#[derive(Clone, Debug, PartialEq)]
pub struct DrawPixelsArgs {
    /// Width and height.
    pub size: [i32; 2],
    /// The format.
    pub format: u32,
    /// The type.
    pub ty: u32,
    /// The pixels; None when the program passed none (nothing is drawn).
    pub pixels: Option<Arc<[u8]>>,
}

impl<C: ColorStorage> Context<C> {
    /// glPixelTransfer (GL 1.5 §3.6.3): GL_MAP_COLOR and GL_MAP_STENCIL (non-zero: on), GL_INDEX_SHIFT and
    /// GL_INDEX_OFFSET (truncated to integers, as Mesa), the colour and depth scales and biases.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for another pname (the imaging subset's post-convolution and colour-matrix scales and
    /// biases included, as Mesa 22.3); GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn pixel_transfer(&mut self, pname: u32, param: f32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let m = &mut c.state.pixel_mode;
            match pname {
                GL_MAP_COLOR => m.map_color = param != 0.0,
                GL_MAP_STENCIL => m.map_stencil = param != 0.0,
                GL_INDEX_SHIFT => m.index_shift = param as i32,
                GL_INDEX_OFFSET => m.index_offset = param as i32,
                GL_RED_SCALE => m.scale[0] = param,
                GL_GREEN_SCALE => m.scale[1] = param,
                GL_BLUE_SCALE => m.scale[2] = param,
                GL_ALPHA_SCALE => m.scale[3] = param,
                GL_RED_BIAS => m.bias[0] = param,
                GL_GREEN_BIAS => m.bias[1] = param,
                GL_BLUE_BIAS => m.bias[2] = param,
                GL_ALPHA_BIAS => m.bias[3] = param,
                GL_DEPTH_SCALE => m.depth_scale = param,
                GL_DEPTH_BIAS => m.depth_bias = param,
                _ => return Err(GlError::InvalidEnum),
            }
            Ok(())
        })
    }

    /// glPixelZoom (GL 1.5 §3.6.5): the zoom factors of glDrawPixels and glCopyPixels.
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn pixel_zoom(&mut self, x: f32, y: f32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            c.state.pixel_mode.zoom = [x, y];
            Ok(())
        })
    }

    /// glPixelMap (GL 1.5 §3.6.3): map `map` (GL_PIXEL_MAP_I_TO_I .. GL_PIXEL_MAP_A_TO_A) takes `values`, as
    /// Mesa stores them: S_TO_S rounded to integers (half away from zero), I_TO_I as given, the colour maps
    /// clamped to [0, 1].
    ///
    /// # Errors
    /// As Mesa, in its order: GL_INVALID_VALUE for a size outside [1, GL_MAX_PIXEL_MAP_TABLE], or one that is not
    /// a power of two for S_TO_S and the I_TO_R .. I_TO_A maps (not I_TO_I); then GL_INVALID_ENUM for another
    /// map; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn pixel_map(&mut self, map: u32, values: &[f32]) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let n = values.len();
            if !(1..=crate::state::MAX_PIXEL_MAP_TABLE).contains(&n) {
                return Err(GlError::InvalidValue);
            }
            if (GL_PIXEL_MAP_S_TO_S..=GL_PIXEL_MAP_I_TO_A).contains(&map) && !n.is_power_of_two() {
                return Err(GlError::InvalidValue);
            }
            let k = pixel_map_index(map)?;
            c.state.pixel_maps.maps[k] = values
                .iter()
                .map(|&v| match map {
                    GL_PIXEL_MAP_S_TO_S => v.round(),
                    GL_PIXEL_MAP_I_TO_I => v,
                    _ => v.clamp(0.0, 1.0),
                })
                .collect();
            Ok(())
        })
    }

    /// glGetPixelMap: the values of map `map`.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for another map; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn get_pixel_map(&mut self, map: u32) -> Result<Vec<f32>, GlError> {
        self.query(|c| Ok(c.state.pixel_maps.maps[pixel_map_index(map)?].clone()))
    }

    /// glDrawPixels (GL 1.5 §3.6.4, §3.6.5): the image drawn at the raster position (rounded to the nearest
    /// pixel, as Mesa) through the pixel transfer and zoom, each pixel a fragment with the raster position's
    /// depth (colour formats; GL_DEPTH_COMPONENT gives its depth and takes the raster colour) through the whole
    /// fragment pipeline; GL_STENCIL_INDEX writes the stencil buffer directly (the scissor box and the stencil
    /// writemask apply, as Mesa draws it with the stencil test always passing and colour writes off).
    ///
    /// # Errors
    /// As Mesa: GL_INVALID_VALUE for a negative size; the format and type's errors (`teximage::check_format_type`);
    /// GL_INVALID_OPERATION for depth or stencil without that buffer; GL_OUT_OF_MEMORY for a null image with a
    /// valid raster position (Mesa's texture of it fails); GL_INVALID_OPERATION between glBegin and glEnd.
    /// Nothing is drawn with an invalid raster position.
    pub fn draw_pixels(&mut self, a: &DrawPixelsArgs) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let [w, h] = a.size;
            if w < 0 || h < 0 {
                return Err(GlError::InvalidValue);
            }
            crate::teximage::check_format_type(a.format, a.ty)?;
            let missing = match a.format {
                GL_DEPTH_COMPONENT => c.fb.depth_bits() == 0,
                GL_STENCIL_INDEX => c.fb.stencil_bits() == 0,
                _ => false,
            };
            if missing {
                return Err(GlError::InvalidOperation);
            }
            let r = c.state.current.raster;
            if !r.valid || !c.rendering(RasterToken::DrawPixel, &r) || w == 0 || h == 0 {
                return Ok(());
            }
            // Mesa cannot make its texture of a null image: GL_OUT_OF_MEMORY.
            let Some(tight) = a.pixels.as_deref() else {
                return Err(GlError::OutOfMemory);
            };
            let (x, y) = (r.position.x.round() as i64, r.position.y.round() as i64);
            let n = (w as usize) * (h as usize);
            let mode = c.state.pixel_mode;
            let data = match a.format {
                GL_STENCIL_INDEX => {
                    let idx = crate::pixels::image_indices(a.ty, tight, n);
                    let st = crate::pixels::transfer_stencil(&mode, &c.state.pixel_maps, &idx);
                    c.write_stencil_rect(x, y, w as usize, h as usize, &st, false);
                    return Ok(());
                }
                GL_DEPTH_COMPONENT => {
                    let mut d = crate::pixels::image_depths(a.ty, tight, n);
                    crate::pixels::transfer_depths(&mode, &mut d);
                    PixelData::Depth(d.into())
                }
                GL_COLOR_INDEX => {
                    let idx = crate::pixels::image_indices(a.ty, tight, n);
                    PixelData::Color(crate::pixels::index_colors(&mode, &c.state.pixel_maps, &idx).into())
                }
                _ => {
                    let mut v = crate::pixels::image_colors(a.format, a.ty, tight, n)?;
                    crate::pixels::transfer_colors(&mode, &c.state.pixel_maps, &mut v, true);
                    PixelData::Color(v.into())
                }
            };
            c.draw_zoomed(x, y, w as usize, h as usize, data, &r, false);
            Ok(())
        })
    }

    /// glCopyPixels (GL 1.5 §4.3.3): the `width` × `height` rectangle at window (x, y) of the read buffer
    /// (GL_COLOR), the depth buffer (GL_DEPTH) or the stencil buffer (GL_STENCIL) drawn at the raster position
    /// as glDrawPixels draws an image of it: read whole before anything is written (so source and destination may
    /// overlap), through the pixel transfer and zoom, colours and depths as fragments, stencil indices written
    /// directly. Source pixels outside the framebuffer read as zero (GL leaves them undefined).
    ///
    /// # Errors
    /// As Mesa: GL_INVALID_VALUE for a negative size, GL_INVALID_ENUM for another `type`, GL_INVALID_OPERATION
    /// when the source buffer is missing (GL_COLOR with glReadBuffer(GL_NONE), depth or stencil without that
    /// buffer); GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn copy_pixels(&mut self, x: i32, y: i32, width: i32, height: i32, ty: u32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            if width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            let missing = match ty {
                // (Mesa checks no draw buffer: with glDrawBuffer(GL_NONE) the copy writes no colour.)
                GL_COLOR => c.state.pixel_mode.read_buffer.is_none(),
                GL_DEPTH => c.fb.depth_bits() == 0,
                GL_STENCIL => c.fb.stencil_bits() == 0,
                _ => return Err(GlError::InvalidEnum),
            };
            if missing {
                return Err(GlError::InvalidOperation);
            }
            let r = c.state.current.raster;
            if !r.valid || !c.rendering(RasterToken::CopyPixel, &r) || width == 0 || height == 0 {
                return Ok(());
            }
            let (w, h) = (width as usize, height as usize);
            if w.saturating_mul(h) > 1 << 28 {
                return Err(GlError::OutOfMemory);
            }
            c.flush_raster();
            let (dx, dy) = (r.position.x.round() as i64, r.position.y.round() as i64);
            let (fw, fh) = (c.fb.width() as i64, c.fb.height() as i64);
            // The source pixel at (col, row) of the rectangle: its framebuffer index, None outside.
            let at = |k: usize| {
                let (sx, sy) = (x as i64 + (k % w) as i64, y as i64 + (k / w) as i64);
                (sx >= 0 && sy >= 0 && sx < fw && sy < fh).then(|| (sy * fw + sx) as usize)
            };
            let mode = c.state.pixel_mode;
            let data = match ty {
                GL_STENCIL => {
                    let idx: Vec<i64> = (0..w * h).map(|k| at(k).map_or(0, |i| c.fb.stencil[i] as i64)).collect();
                    let st = crate::pixels::transfer_stencil(&mode, &c.state.pixel_maps, &idx);
                    c.write_stencil_rect(dx, dy, w, h, &st, true);
                    return Ok(());
                }
                GL_DEPTH => {
                    let max = c.fb.depth_max().max(1) as f64;
                    let mut d: Vec<f32> =
                        (0..w * h).map(|k| at(k).map_or(0.0, |i| (c.fb.depth[i] as f64 / max) as f32)).collect();
                    crate::pixels::transfer_depths(&mode, &mut d);
                    PixelData::Depth(d.into())
                }
                _ => {
                    let px = c.fb.pixels();
                    let f = |b: u8| crate::teximage::unorm_to_float(b as u32, 8);
                    let mut v: Vec<[f32; 4]> = (0..w * h).map(|k| at(k).map_or([0.0; 4], |i| px[i].map(f))).collect();
                    crate::pixels::transfer_colors(&mode, &c.state.pixel_maps, &mut v, true);
                    PixelData::Color(v.into())
                }
            };
            c.draw_zoomed(dx, dy, w, h, data, &r, true);
            Ok(())
        })
    }

    /// Whether a pixel command draws (GL_RENDER); in feedback mode it writes `token` and the raster position `r`
    /// instead, in selection mode nothing (Mesa's drawpix.c).
    fn rendering(&mut self, token: RasterToken, r: &RasterPos) -> bool {
        match self.state.select.mode {
            RenderMode::Render => true,
            RenderMode::Feedback => {
                self.feedback_raster(token, r.position, r.color, r.tex_coords[0]);
                false
            }
            RenderMode::Select => false,
        }
    }

    /// Where a `w` × `h` image drawn at window pixel (x, y) lands under the pixel zoom, as Mesa's state tracker
    /// draws it (a quad from (x, y) to (x + w · zoom_x, y + h · zoom_y)): the box of window pixels it covers
    /// inside the plan's bounds (y-down rows) and each pixel's source index, row by row. Whole zoom factors give
    /// each pixel the source pixel whose zoomed rectangle holds its centre (`pixels::zoom_map`); fractional ones
    /// take the texel llvmpipe samples there (`setup::quad_samples`: its interpolation puts centres that fall
    /// exactly between two source pixels on either side, as llvmpipe's arithmetic rounds).
    fn zoomed(&mut self, x: i64, y: i64, w: usize, h: usize, invert: bool) -> Option<([i32; 4], Vec<u32>)> {
        self.update_plan();
        let b = self.plan.as_ref().expect("updated").bounds;
        let [zx, zy] = self.state.pixel_mode.zoom;
        let (fw, fh) = (self.fb.width(), self.fb.height());
        if zx.fract() != 0.0 || zy.fract() != 0.0 {
            let (x, y) = (x as f32, y as f32);
            let corners = [x, y, x + w as f32 * zx, y + h as f32 * zy];
            return setup::quad_samples(corners, [fw, fh], [w, h], b, invert);
        }
        let fh = fh as i64;
        // (The maps stay inside the plan's bounds, so inside the framebuffer.)
        let (x0, cols) = crate::pixels::zoom_map(x as f64, zx as f64, w, b[0] as i64, b[2] as i64);
        let (gy0, rows) = crate::pixels::zoom_map(y as f64, zy as f64, h, fh - b[3] as i64, fh - b[1] as i64);
        if cols.is_empty() || rows.is_empty() {
            return None;
        }
        let (j0, j1) = (fh - (gy0 + rows.len() as i64), fh - gy0);
        let mut index = Vec::with_capacity(cols.len() * rows.len());
        for j in j0..j1 {
            let r = rows[(fh - 1 - j - gy0) as usize] as usize;
            index.extend(cols.iter().map(|&c| (r * w + c as usize) as u32));
        }
        Some(([x0 as i32, j0 as i32, (x0 + cols.len() as i64) as i32, j1 as i32], index))
    }

    /// Draws a `w` × `h` source image `data` at window pixel (x, y) under the pixel zoom (`zoomed`; `invert`
    /// for glCopyPixels' texture).
    #[allow(clippy::too_many_arguments)]
    fn draw_zoomed(&mut self, x: i64, y: i64, w: usize, h: usize, data: PixelData, r: &RasterPos, invert: bool) {
        let Some((bbox, index)) = self.zoomed(x, y, w, h, invert) else { return };
        let fh = self.fb.height() as i64;
        let bw = (bbox[2] - bbox[0]) as usize;
        let data = data.resample(&index);
        let rect = [bbox[0] as i64, fh - bbox[3] as i64, bbox[2] as i64, fh - bbox[1] as i64];
        let cols = |px: i64| (px - bbox[0] as i64) as u32;
        let rows = |gl_y: i64| (fh - 1 - gl_y - bbox[1] as i64) as u32;
        self.draw_pixel_rect(rect, cols, rows, bw, data, r);
    }

    /// Writes stencil indices `st` (a `w` × `h` image) at window pixel (x, y) under the pixel zoom (`zoomed`):
    /// inside the scissor box, through the stencil writemask, after everything drawn before (the bins are drawn
    /// first).
    fn write_stencil_rect(&mut self, x: i64, y: i64, w: usize, h: usize, st: &[u8], invert: bool) {
        let Some((bbox, index)) = self.zoomed(x, y, w, h, invert) else { return };
        self.flush_raster();
        let mask = self.state.stencil.writemask as u8;
        let (width, fh) = (self.fb.width(), self.fb.height());
        let bw = (bbox[2] - bbox[0]) as usize;
        for (k, &src) in index.iter().enumerate() {
            let Some(&v) = st.get(src as usize) else { continue };
            let (i, j) = (bbox[0] as usize + k % bw, bbox[1] as usize + k / bw);
            let p = &mut self.fb.stencil[(fh - 1 - j) * width + i];
            *p = (*p & !mask) | (v & mask);
        }
    }
}

/// The index of a pixel map's GLenum in `PixelMaps::maps`.
fn pixel_map_index(map: u32) -> Result<usize, GlError> {
    if (GL_PIXEL_MAP_I_TO_I..=GL_PIXEL_MAP_A_TO_A).contains(&map) {
        Ok((map - GL_PIXEL_MAP_I_TO_I) as usize)
    } else {
        Err(GlError::InvalidEnum)
    }
}
