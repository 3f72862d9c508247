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

use super::*;
use crate::pipeline::setup::{self, PixelData, PixelRect};
use crate::pipeline::transform::clamp_color;
use crate::pipeline::{lighting, texgen};
use crate::plan::texgen::TexGenPlan;
use crate::state::RasterPos;
use crate::state::texture::MAX_TEXTURE_UNITS;

/// `m · v` as Mesa's TRANSFORM_POINT writes it: each row summed left to right, in f32 without fused operations.
fn transform(m: &Mat4, v: Vec4) -> Vec4 {
    crate::pipeline::transform::transform_point(m, v)
}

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
        let eye = transform(m.modelview.top(), v);
        let clip = transform(m.projection.top(), eye);
        // The view volume: z first, then x and y (Mesa's order; a NaN passes, as in Mesa).
        if clip.z < -clip.w || clip.z > clip.w {
            return None;
        }
        if clip.x > clip.w || clip.x < -clip.w || clip.y > clip.w || clip.y < -clip.w {
            return None;
        }
        let plan = self.plan.as_ref().expect("updated");
        let u = &plan.user_clip;
        for (i, p) in u.planes.iter().enumerate() {
            if u.mask & (1 << i) != 0 && clip.x * p.x + clip.y * p.y + clip.z * p.z + clip.w * p.w < 0.0 {
                return None;
            }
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
        let mut tex_coords = cur.tex_coords;
        for (unit, tc) in tex_coords.iter_mut().enumerate().take(MAX_TEXTURE_UNITS) {
            let plan_gen = TexGenPlan::new(&s.texture.units[unit].texgen);
            if plan_gen.active() {
                let inv = m.modelview.current_inverse();
                let rescale =
                    crate::plan::lighting::rescale_factor(s.transform.rescale_normal, &glam::Mat3::from_mat4(inv));
                let n = texgen::eye_normal(&inv, cur.normal, s.transform.normalize, rescale);
                *tc = texgen::generate(&plan_gen, v, eye, n, *tc);
            }
            *tc = transform(m.texture[unit].top(), *tc);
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
            if let (true, Some(bits)) = (w > 0 && h > 0, &b.bits) {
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
        let bbox = [x0 as i32, j0 as i32, x1 as i32, j1 as i32];
        let z = r.position.z;
        let Some(s) = setup::pixel_rect(&params, bbox, z, r.color, r.secondary, r.distance, &tex, pixels) else {
            return;
        };
        let bins = &mut self.scratch.bins;
        let start = bins.len();
        bins.setups().push(s);
        bins.commit_general(start, &plan.frag);
        if bins.full() {
            bins.flush(&mut self.fb);
        }
    }
}
