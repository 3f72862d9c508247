//! Texture objects and images (GL 1.5 §3.8.1–§3.8.12, §6.1.4): glGenTextures, glBindTexture, glDeleteTextures,
//! glIsTexture, glPrioritizeTextures, glAreTexturesResident, glTexParameter, glTexImage{1,2,3}D,
//! glTexSubImage{1,2,3}D, glCopyTexImage{1,2}D, glCopyTexSubImage{1,2,3}D, glGetTexImage,
//! glGetTexParameter and glGetTexLevelParameter, with Mesa 22's checks in Mesa's order (teximage.c,
//! texparam.c, texobj.c) and llvmpipe's limits.
//!
//! Objects live in the share group's `TextureNames` and are changed through `TextureNames::get_mut` (a new
//! generation; copy on write when a plan holds them); images are replaced by new `Arc`s, never written in place.
//! The pixel conversions are `crate::teximage`'s.

use super::Context;
use crate::command::dirty;
use crate::enums::*;
use crate::error::GlError;
use crate::framebuffer::ColorStorage;
use crate::plan::texture::{GL_MIRROR_CLAMP_EXT, GL_MIRROR_CLAMP_TO_BORDER_EXT, GL_MIRROR_CLAMP_TO_EDGE_EXT};
use crate::query::{Kind, Value};
use crate::state::texture::{MAX_TEXTURE_LEVELS, Target, TexImage, TexObject, TexParams};
use crate::teximage::{self, ClientLayout, Raw};
use std::sync::Arc;

/// glTexImage{1,2,3}D's arguments, with the pixels already read from client memory (tightly packed in the
/// given format and type, native byte order; None for a null pointer or a format/type that cannot be read), as
/// a display list keeps them.
#[derive(Clone, Debug, PartialEq)]
pub struct TexImageArgs {
    /// 1, 2 or 3: which entry point.
    pub dims: u8,
    /// The target as given.
    pub target: u32,
    /// The mipmap level.
    pub level: i32,
    /// The internal format as given.
    pub internal_format: i32,
    /// Width, height, depth (1 for the dimensions the entry point lacks).
    pub size: [i32; 3],
    /// The border width.
    pub border: i32,
    /// The client format and type.
    pub format: u32,
    /// See `format`.
    pub ty: u32,
    /// The pixels, tightly packed.
    pub pixels: Option<Arc<[u8]>>,
}

/// glTexSubImage{1,2,3}D's arguments (pixels as for `TexImageArgs`).
#[derive(Clone, Debug, PartialEq)]
pub struct TexSubImageArgs {
    /// 1, 2 or 3.
    pub dims: u8,
    /// The target as given.
    pub target: u32,
    /// The mipmap level.
    pub level: i32,
    /// x, y, z offsets.
    pub offset: [i32; 3],
    /// Width, height, depth.
    pub size: [i32; 3],
    /// The client format and type.
    pub format: u32,
    /// See `format`.
    pub ty: u32,
    /// The pixels, tightly packed.
    pub pixels: Option<Arc<[u8]>>,
}

/// glCopyTexImage{1,2}D's and glCopyTexSubImage{1,2,3}D's arguments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CopyTexArgs {
    /// 1, 2 or 3.
    pub dims: u8,
    /// The target as given.
    pub target: u32,
    /// The mipmap level.
    pub level: i32,
    /// glCopyTexImage's internal format (unused by the sub-image forms).
    pub internal_format: u32,
    /// The texel offsets (sub-image forms).
    pub offset: [i32; 3],
    /// The framebuffer rectangle's lower left corner.
    pub x: i32,
    /// See `x`.
    pub y: i32,
    /// The rectangle's width and height.
    pub width: i32,
    /// See `width`.
    pub height: i32,
    /// glCopyTexImage's border.
    pub border: i32,
}

/// A glTexParameter value as given: integers (the i forms) or floats (the f forms), one or four of them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TexParamValue {
    /// glTexParameteri / glTexParameteriv.
    Int([i32; 4]),
    /// glTexParameterf / glTexParameterfv.
    Float([f32; 4]),
}

/// The image an image command names: the object's target, the face, whether it is a proxy.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ImageTarget {
    target: Target,
    face: usize,
    proxy: bool,
}

/// The targets of glTexImage{dims}D (`with_proxy`), glTexSubImage and glCopyTex* (`!with_proxy`).
fn image_target(dims: u8, target: u32, with_proxy: bool) -> Option<ImageTarget> {
    let t = |target, face, proxy| Some(ImageTarget { target, face, proxy });
    match (dims, target) {
        (1, GL_TEXTURE_1D) => t(Target::Tex1D, 0, false),
        (2, GL_TEXTURE_2D) => t(Target::Tex2D, 0, false),
        (3, GL_TEXTURE_3D) => t(Target::Tex3D, 0, false),
        (2, f) if (GL_TEXTURE_CUBE_MAP_POSITIVE_X..GL_TEXTURE_CUBE_MAP_POSITIVE_X + 6).contains(&f) => {
            t(Target::Cube, (f - GL_TEXTURE_CUBE_MAP_POSITIVE_X) as usize, false)
        }
        (1, GL_PROXY_TEXTURE_1D) if with_proxy => t(Target::Tex1D, 0, true),
        (2, GL_PROXY_TEXTURE_2D) if with_proxy => t(Target::Tex2D, 0, true),
        (3, GL_PROXY_TEXTURE_3D) if with_proxy => t(Target::Tex3D, 0, true),
        (2, GL_PROXY_TEXTURE_CUBE_MAP) if with_proxy => t(Target::Cube, 0, true),
        _ => None,
    }
}

/// The target of glGetTexLevelParameter: any image target or proxy.
fn level_query_target(target: u32) -> Option<ImageTarget> {
    [1u8, 2, 3].iter().find_map(|&d| image_target(d, target, true))
}

/// The number of mipmap levels of a target (Mesa's `_mesa_max_texture_levels`).
fn max_levels(t: Target) -> i32 {
    if t == Target::Tex3D { 12 } else { MAX_TEXTURE_LEVELS as i32 }
}

/// The largest level-0 size of a target.
fn max_size(t: Target) -> i64 {
    (if t == Target::Tex3D { teximage::MAX_3D_TEXTURE_SIZE } else { teximage::MAX_TEXTURE_SIZE }) as i64
}

/// Mesa's `_mesa_legal_texture_dimensions`: each size within 2·border and 2·border + (max >> level); cube faces
/// square.
fn legal_dimensions(t: Target, dims: u8, level: i32, size: [i32; 3], border: i32) -> bool {
    let max = max_size(t) >> level.clamp(0, 31);
    let ok = |s: i32| (s as i64) >= 2 * border as i64 && (s as i64) <= 2 * border as i64 + max;
    if t == Target::Cube && size[0] != size[1] {
        return false;
    }
    (0..dims as usize).all(|i| ok(size[i]))
}

/// llvmpipe's `llvmpipe_can_create_resource` for a texture of `size` with a full mipmap chain (what Mesa's
/// `st_TestProxyTexImage` asks for: the proxy object's GL_NEAREST_MIPMAP_LINEAR minification filter): rows of
/// 4-aligned widths padded to 64 bytes, 4-aligned heights (1D: not), every level at most 2^31 bytes in total.
fn fits_llvmpipe(t: Target, fmt: crate::state::texture::TexFormat, size: [i32; 3]) -> bool {
    if size.contains(&0) {
        return true;
    }
    let [mut w, mut h, mut d] = size.map(|s| s.max(1) as u64);
    let slices_fixed = if t == Target::Cube { 6 } else { 0 };
    let levels = 64 - w.max(h).max(d).leading_zeros();
    let mut total = 0u64;
    for _ in 0..levels {
        let aw = w.div_ceil(4) * 4;
        let ah = if t == Target::Tex1D { h } else { h.div_ceil(4) * 4 };
        let row = (aw * fmt.bytes()).div_ceil(64) * 64;
        let slices = if slices_fixed > 0 { slices_fixed } else { d };
        total += (row * ah * slices).div_ceil(64) * 64;
        if total > 1 << 31 {
            return false;
        }
        w = (w / 2).max(1);
        h = (h / 2).max(1);
        d = (d / 2).max(1);
    }
    true
}

/// Whether a client format is a colour format (`_mesa_is_color_format`).
fn is_color_format(format: u32) -> bool {
    matches!(
        format,
        GL_RED
            | GL_GREEN
            | GL_BLUE
            | GL_ALPHA
            | GL_LUMINANCE
            | GL_LUMINANCE_ALPHA
            | GL_RGB
            | GL_BGR
            | GL_RGBA
            | GL_BGRA
    )
}

/// Mesa's `texture_formats_agree`: a colour internal format takes colour or colour-index data, a depth one depth
/// data.
fn formats_agree(fmt: crate::state::texture::TexFormat, format: u32) -> bool {
    let depth_internal = fmt.is_depth();
    if !depth_internal && !is_color_format(format) && format != GL_COLOR_INDEX {
        return false;
    }
    depth_internal == (format == GL_DEPTH_COMPONENT)
}

impl<C: ColorStorage> Context<C> {
    /// The name bound to `target` on the active unit.
    fn bound_name(&self, t: Target) -> u32 {
        self.state.texture.unit().bound[t.index()]
    }

    /// A copy of the object bound to `t` on the active unit (its default when the binding's object is gone).
    fn bound_object(&self, t: Target) -> Arc<TexObject> {
        let names = self.textures.lock().unwrap_or_else(|p| p.into_inner());
        let name = self.bound_name(t);
        names.get(t, name).unwrap_or(&names.defaults[t.index()]).clone()
    }

    /// Changes the object bound to `t` on the active unit.
    fn with_bound<R>(&mut self, t: Target, f: impl FnOnce(&mut TexObject) -> R) -> R {
        let name = self.bound_name(t);
        let mut names = self.textures.lock().unwrap_or_else(|p| p.into_inner());
        let name = if names.get(t, name).is_some() { name } else { 0 };
        let obj = names.get_mut(t, name).expect("the default object exists");
        f(obj)
    }

    /// glGenTextures: `n` new names, after the largest name ever used (Mesa does not reuse deleted names).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.gen_textures(3).unwrap(), vec![1, 2, 3]);
    /// assert_eq!(ctx.gen_textures(-1), Err(GlError::InvalidValue));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE for a negative `n`; GL_OUT_OF_MEMORY when the names run out; GL_INVALID_OPERATION
    /// between glBegin and glEnd.
    pub fn gen_textures(&mut self, n: i32) -> Result<Vec<u32>, GlError> {
        self.command(crate::state::Dirty::NONE, |c| {
            if n < 0 {
                return Err(GlError::InvalidValue);
            }
            let mut names = c.textures.lock().unwrap_or_else(|p| p.into_inner());
            let first = names.max_name as u64 + 1;
            if first + n as u64 > u32::MAX as u64 {
                return Err(GlError::OutOfMemory);
            }
            let out: Vec<u32> = (first..first + n as u64).map(|v| v as u32).collect();
            for &name in &out {
                names.objects.insert(name, None);
            }
            if let Some(&last) = out.last() {
                names.max_name = last;
            }
            Ok(out)
        })
    }

    /// glBindTexture: binds object `name` (0: the default) to `target` on the active unit; the first bind of a
    /// name fixes its target (a name never generated is created, as GL 1.x allows).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError, enums::*};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.bind_texture(GL_TEXTURE_2D, 5).unwrap();
    /// assert_eq!(ctx.bind_texture(GL_TEXTURE_1D, 5), Err(GlError::InvalidOperation));
    /// assert!(ctx.is_texture(5).unwrap());
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for an unknown target; GL_INVALID_OPERATION when the object has another target, or between
    /// glBegin and glEnd.
    pub fn bind_texture(&mut self, target: u32, name: u32) -> Result<(), GlError> {
        self.command(dirty::BIND_TEXTURE, |c| {
            let t = Target::from_gl(target).ok_or(GlError::InvalidEnum)?;
            if name != 0 {
                let mut names = c.textures.lock().unwrap_or_else(|p| p.into_inner());
                match names.objects.get(&name) {
                    Some(Some(o)) if o.target != t => return Err(GlError::InvalidOperation),
                    Some(Some(_)) => {}
                    _ => {
                        names.objects.insert(name, Some(Arc::new(TexObject::new(name, t))));
                        names.max_name = names.max_name.max(name);
                    }
                }
                names.generation += 1;
            }
            // Mesa's bind_texture_object returns early when the object is bound already and no other context
            // shares it; otherwise it counts the unit in NumCurrentTexUsed (see `TextureAttrib::units_used`).
            let unit = c.state.texture.unit_mut();
            let early = unit.bound[t.index()] == name && Arc::strong_count(&c.textures) == 1;
            unit.bound[t.index()] = name;
            if !early {
                let tex = &mut c.state.texture;
                tex.units_used = tex.units_used.max(tex.active + 1);
                tex.note_change(true);
            }
            Ok(())
        })
    }

    /// glDeleteTextures: deletes the named objects (0 and unused names are ignored); bindings to them in every
    /// unit of this context revert to 0.
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn delete_textures(&mut self, names: &[u32]) -> Result<(), GlError> {
        self.command(crate::state::Dirty::TEXTURE, |c| {
            let mut table = c.textures.lock().unwrap_or_else(|p| p.into_inner());
            for &name in names {
                if name == 0 || table.objects.remove(&name).is_none() {
                    continue;
                }
                let mut unbound = false;
                for unit in c.state.texture.units.iter_mut() {
                    for b in unit.bound.iter_mut() {
                        if *b == name {
                            *b = 0;
                            unbound = true;
                        }
                    }
                }
                c.state.texture.note_change(unbound);
            }
            table.generation += 1;
            Ok(())
        })
    }

    /// glIsTexture: whether `name` is an object that has been bound (a generated name that was never bound is
    /// not yet a texture, as in Mesa).
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn is_texture(&mut self, name: u32) -> Result<bool, GlError> {
        self.query(|c| {
            let names = c.textures.lock().unwrap_or_else(|p| p.into_inner());
            Ok(name != 0 && matches!(names.objects.get(&name), Some(Some(_))))
        })
    }

    /// glPrioritizeTextures: each named object's GL_TEXTURE_PRIORITY, clamped to [0, 1] (unknown names and 0 are
    /// skipped, as Mesa skips them).
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn prioritize_textures(&mut self, list: &[(u32, f32)]) -> Result<(), GlError> {
        self.command(crate::state::Dirty::NONE, |c| {
            let mut names = c.textures.lock().unwrap_or_else(|p| p.into_inner());
            for &(name, p) in list {
                if name == 0 {
                    continue;
                }
                let Some(Some(o)) = names.objects.get(&name) else { continue };
                let t = o.target;
                if let Some(o) = names.get_mut(t, name) {
                    o.params.priority = p.clamp(0.0, 1.0);
                }
            }
            Ok(())
        })
    }

    /// glAreTexturesResident: every texture is resident in llvmpipe, so GL_TRUE when every name is an object
    /// (generated names too; `residences` is left untouched, as Mesa leaves it).
    ///
    /// # Errors
    /// GL_INVALID_VALUE for a name 0 or one that is no texture (the result is then GL_FALSE);
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn are_textures_resident(&mut self, list: &[u32]) -> Result<bool, GlError> {
        self.query(|c| {
            let names = c.textures.lock().unwrap_or_else(|p| p.into_inner());
            for &n in list {
                if n == 0 || !names.objects.contains_key(&n) {
                    return Err(GlError::InvalidValue);
                }
            }
            Ok(true)
        })
    }

    /// glTexParameter{i,f}[v]: one parameter of the object bound to `target` on the active unit, with Mesa's
    /// checks (texparam.c): enum parameters from floats truncated to integers, float parameters from integers
    /// converted, the border colour from integers mapped to [−1, 1] and kept unclamped, the priority clamped.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError, enums::*, context::texture::TexParamValue};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, TexParamValue::Int([GL_LINEAR as i32, 0, 0, 0]), false).unwrap();
    /// let bad = TexParamValue::Int([GL_REPEAT as i32, 0, 0, 0]);
    /// assert_eq!(ctx.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, bad, false), Err(GlError::InvalidEnum));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for an unknown target or pname, or a value a pname does not take; GL_INVALID_VALUE for a
    /// negative base or maximum level; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn tex_parameter(&mut self, target: u32, pname: u32, v: TexParamValue, vector: bool) -> Result<(), GlError> {
        self.command(dirty::TEX_PARAMETER, |c| {
            let t = Target::from_gl(target).ok_or(GlError::InvalidEnum)?;
            let before = c.bound_object(t).params;
            let mut p = before;
            set_param(&mut p, pname, v, vector)?;
            c.with_bound(t, |o| o.params = p);
            c.state.texture.note_change(p != before);
            Ok(())
        })
    }

    /// glGetTexParameter{i,f}v: a parameter of the object bound to `target` on the active unit (GL_TEXTURE_RESIDENT
    /// is always true).
    ///
    /// # Errors
    /// GL_INVALID_ENUM for an unknown target or pname; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn get_tex_parameter(&mut self, target: u32, pname: u32) -> Result<Value, GlError> {
        self.query(|c| {
            let t = Target::from_gl(target).ok_or(GlError::InvalidEnum)?;
            let p = c.bound_object(t).params;
            let e = |v: u32| Ok(Value::new(Kind::Int, &[v as f64]));
            let f = |v: f32| Ok(Value::new(Kind::Float, &[v as f64]));
            match pname {
                GL_TEXTURE_MAG_FILTER => e(p.mag_filter),
                GL_TEXTURE_MIN_FILTER => e(p.min_filter),
                GL_TEXTURE_WRAP_S => e(p.wrap[0]),
                GL_TEXTURE_WRAP_T => e(p.wrap[1]),
                GL_TEXTURE_WRAP_R => e(p.wrap[2]),
                GL_TEXTURE_BORDER_COLOR => Ok(Value::new(Kind::Normalized, &p.border_color.map(|v| v as f64))),
                GL_TEXTURE_RESIDENT => e(1),
                GL_TEXTURE_PRIORITY => Ok(Value::new(Kind::Normalized, &[p.priority as f64])),
                GL_TEXTURE_MIN_LOD => f(p.min_lod),
                GL_TEXTURE_MAX_LOD => f(p.max_lod),
                GL_TEXTURE_BASE_LEVEL => Ok(Value::new(Kind::Int, &[p.base_level as f64])),
                GL_TEXTURE_MAX_LEVEL => Ok(Value::new(Kind::Int, &[p.max_level as f64])),
                GL_TEXTURE_LOD_BIAS => f(p.lod_bias),
                GL_TEXTURE_COMPARE_MODE => e(p.compare_mode),
                GL_TEXTURE_COMPARE_FUNC => e(p.compare_func),
                GL_DEPTH_TEXTURE_MODE => e(p.depth_mode),
                GL_GENERATE_MIPMAP => e(p.generate_mipmap as u32),
                _ => Err(GlError::InvalidEnum),
            }
        })
    }

    /// glGetTexLevelParameter{i,f}v: the size, border, internal format and component sizes of one image (a proxy's
    /// too); an image never specified gives 0 (GL_RGBA for the internal format) whatever the pname, as Mesa.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a target that names no image or an unknown pname; GL_INVALID_VALUE for a level
    /// outside the target's; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn get_tex_level_parameter(&mut self, target: u32, level: i32, pname: u32) -> Result<Value, GlError> {
        self.query(|c| {
            let it = level_query_target(target).ok_or(GlError::InvalidEnum)?;
            if level < 0 || level >= max_levels(it.target) {
                return Err(GlError::InvalidValue);
            }
            let img = if it.proxy {
                let names = c.textures.lock().unwrap_or_else(|p| p.into_inner());
                names.proxies[it.target.index()].images[0][level as usize].clone()
            } else {
                c.bound_object(it.target).images[it.face][level as usize].clone()
            };
            let int = |v: u32| Ok(Value::new(Kind::Int, &[v as f64]));
            if !matches!(
                pname,
                GL_TEXTURE_WIDTH
                    | GL_TEXTURE_HEIGHT
                    | GL_TEXTURE_DEPTH
                    | GL_TEXTURE_BORDER
                    | GL_TEXTURE_INTERNAL_FORMAT
                    | GL_TEXTURE_RED_SIZE
                    | GL_TEXTURE_GREEN_SIZE
                    | GL_TEXTURE_BLUE_SIZE
                    | GL_TEXTURE_ALPHA_SIZE
                    | GL_TEXTURE_LUMINANCE_SIZE
                    | GL_TEXTURE_INTENSITY_SIZE
                    | GL_TEXTURE_DEPTH_SIZE
                    | GL_TEXTURE_COMPRESSED
                    | GL_TEXTURE_COMPRESSED_IMAGE_SIZE
            ) {
                return Err(GlError::InvalidEnum);
            }
            // Mesa answers the compressed size of no proxy.
            if pname == GL_TEXTURE_COMPRESSED_IMAGE_SIZE && it.proxy {
                return Err(GlError::InvalidOperation);
            }
            let Some(img) = img else {
                return int(if pname == GL_TEXTURE_INTERNAL_FORMAT { GL_RGBA } else { 0 });
            };
            let sizes = img.compressed.as_ref().map_or_else(|| img.format.sizes(), |z| z.format.sizes());
            match pname {
                GL_TEXTURE_WIDTH => int(img.width),
                GL_TEXTURE_HEIGHT => int(img.height),
                GL_TEXTURE_DEPTH => int(img.depth),
                GL_TEXTURE_BORDER => int(img.border),
                GL_TEXTURE_INTERNAL_FORMAT => int(img.internal_format),
                GL_TEXTURE_RED_SIZE => int(sizes[0]),
                GL_TEXTURE_GREEN_SIZE => int(sizes[1]),
                GL_TEXTURE_BLUE_SIZE => int(sizes[2]),
                GL_TEXTURE_ALPHA_SIZE => int(sizes[3]),
                GL_TEXTURE_LUMINANCE_SIZE => int(sizes[4]),
                GL_TEXTURE_INTENSITY_SIZE => int(sizes[5]),
                GL_TEXTURE_DEPTH_SIZE => int(sizes[6]),
                GL_TEXTURE_COMPRESSED => int(img.compressed.is_some() as u32),
                GL_TEXTURE_COMPRESSED_IMAGE_SIZE => match &img.compressed {
                    Some(z) => int(z.format.image_bytes(img.width as usize, img.height as usize, 1) as u32),
                    None => Err(GlError::InvalidOperation),
                },
                _ => Err(GlError::InvalidEnum),
            }
        })
    }

    /// Submits a glTexImage: executed at once for a proxy target (never compiled, as Mesa's display lists do),
    /// otherwise executed or compiled as any recorded command.
    pub fn submit_tex_image(&mut self, args: TexImageArgs) {
        let proxy = image_target(args.dims, args.target, true).is_some_and(|t| t.proxy);
        if proxy {
            let _ = self.tex_image(&args);
        } else {
            self.submit_decoded(Ok(crate::command::Command::TexImage(Box::new(args))), false);
        }
    }

    // ----- images ------------------------------------------------------------------------------------------------

    /// glTexImage{1,2,3}D (`args.dims`): specifies image `level` of the bound object's face or of a proxy, with
    /// Mesa's checks in Mesa's order: target (GL_INVALID_ENUM), level, border and negative sizes
    /// (GL_INVALID_VALUE), the format and type (`teximage::check_format_type`), the internal format
    /// (GL_INVALID_VALUE), the format against the internal format and depth formats on 3D targets
    /// (GL_INVALID_OPERATION); then sizes beyond the level's maximum or non-square cube faces (GL_INVALID_VALUE)
    /// and textures llvmpipe cannot hold (GL_OUT_OF_MEMORY), which for a proxy clear its level instead.
    /// A border is stripped as Mesa strips it (the image keeps its interior; GL_TEXTURE_BORDER then reads 0).
    /// Null pixels give zero texels. With GL_GENERATE_MIPMAP on, a new base level regenerates the levels below it.
    ///
    /// # Errors
    /// As above; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn tex_image(&mut self, args: &TexImageArgs) -> Result<(), GlError> {
        self.command(dirty::TEX_IMAGE, |c| c.tex_image_inner(args))
    }

    fn tex_image_inner(&mut self, a: &TexImageArgs) -> Result<(), GlError> {
        let it = image_target(a.dims, a.target, true).ok_or(GlError::InvalidEnum)?;
        // A compressed internal format is stored uncompressed (softgl has no compressor; see `texcompress`).
        let internal = uncompressed_equivalent(a.internal_format as u32).map_or(a.internal_format, |e| e as i32);
        if a.level < 0 || a.level >= max_levels(it.target) {
            return Err(GlError::InvalidValue);
        }
        if a.border < 0 || a.border > 1 || a.size.iter().any(|&s| s < 0) {
            return Err(GlError::InvalidValue);
        }
        teximage::check_format_type(a.format, a.ty)?;
        let mut fmt = teximage::choose_format_for(internal, a.format, a.ty).ok_or(GlError::InvalidValue)?;
        if !formats_agree(fmt, a.format) || (fmt.is_depth() && it.target == Target::Tex3D) {
            return Err(GlError::InvalidOperation);
        }
        // Mesa keeps the previous level's format when its internal format is the same
        // (`_mesa_choose_texture_format`).
        if a.level > 0 {
            let prev = if it.proxy {
                let names = self.textures.lock().unwrap_or_else(|p| p.into_inner());
                names.proxies[it.target.index()].images[0][a.level as usize - 1].clone()
            } else {
                self.bound_object(it.target).images[it.face][a.level as usize - 1].clone()
            };
            if let Some(p) = prev.filter(|p| p.internal_format == internal as u32) {
                fmt = p.format;
            }
        }
        let dims_ok = legal_dimensions(it.target, a.dims, a.level, a.size, a.border);
        let size_ok = fits_llvmpipe(it.target, fmt, a.size);
        if it.proxy {
            let mut names = self.textures.lock().unwrap_or_else(|p| p.into_inner());
            let img = (dims_ok && size_ok).then(|| {
                Arc::new(TexImage {
                    width: a.size[0] as u32,
                    height: a.size[1] as u32,
                    depth: a.size[2] as u32,
                    border: a.border as u32,
                    internal_format: internal as u32,
                    format: fmt,
                    texels: teximage::texels(fmt, &[]),
                    depth32: Vec::new(),
                    compressed: None,
                })
            });
            names.proxies[it.target.index()].images[0][a.level as usize] = img;
            return Ok(());
        }
        if !dims_ok {
            return Err(GlError::InvalidValue);
        }
        if !size_ok {
            return Err(GlError::OutOfMemory);
        }
        // The border is stripped (Mesa's strip_texture_border): the interior, one texel in from each side of the
        // dimensions of at least 3.
        let full = a.size.map(|s| s as usize);
        let strip = |i: usize| a.border == 1 && (i == 0 || (full[i] >= 3 && (i as u8) < a.dims));
        let inner: [usize; 3] = [0, 1, 2].map(|i| if strip(i) { full[i] - 2 } else { full[i] });
        let n = inner.iter().product::<usize>();
        let raw: Option<Raw> = match &a.pixels {
            Some(p) if n > 0 => {
                let total = full.iter().product::<usize>();
                let all = teximage::store(fmt, a.format, a.ty, p, total)?;
                let lo = [0, 1, 2].map(|i| strip(i) as usize);
                let mut out = Vec::new();
                out.try_reserve_exact(n).map_err(|_| GlError::OutOfMemory)?;
                for z in 0..inner[2] {
                    for y in 0..inner[1] {
                        let start = ((z + lo[2]) * full[1] + y + lo[1]) * full[0] + lo[0];
                        out.extend_from_slice(&all[start..start + inner[0]]);
                    }
                }
                Some(out)
            }
            _ => None,
        };
        let img = Some({
            let (texels, depth32) = match &raw {
                Some(r) => (teximage::texels(fmt, r), teximage::depth32(fmt, r)),
                None => {
                    let zeros = if fmt == crate::state::texture::TexFormat::Z32 { vec![0; n] } else { Vec::new() };
                    (zero_texels(fmt, n)?, zeros)
                }
            };
            Arc::new(TexImage {
                width: inner[0] as u32,
                height: inner[1] as u32,
                depth: inner[2] as u32,
                border: 0,
                internal_format: internal as u32,
                format: fmt,
                texels,
                depth32,
                compressed: None,
            })
        });
        let level = a.level as usize;
        self.with_bound(it.target, |o| {
            o.images[it.face][level] = img;
            generate_if_base(o, it.face, level);
        });
        Ok(())
    }

    /// glTexSubImage{1,2,3}D: replaces a rectangle of an existing image with Mesa's checks (level, negative sizes,
    /// a missing image (GL_INVALID_OPERATION), the format and type, the format against the image's internal format,
    /// then the rectangle within the image (GL_INVALID_VALUE)).
    ///
    /// # Errors
    /// As above; GL_INVALID_ENUM for a target without images; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn tex_sub_image(&mut self, a: &TexSubImageArgs) -> Result<(), GlError> {
        self.command(dirty::TEX_SUB_IMAGE, |c| {
            let it = image_target(a.dims, a.target, false).ok_or(GlError::InvalidEnum)?;
            if a.level < 0 || a.level >= max_levels(it.target) {
                return Err(GlError::InvalidValue);
            }
            if a.size.iter().any(|&s| s < 0) {
                return Err(GlError::InvalidValue);
            }
            let obj = c.bound_object(it.target);
            let img = obj.images[it.face][a.level as usize].clone().ok_or(GlError::InvalidOperation)?;
            teximage::check_format_type(a.format, a.ty)?;
            if !formats_agree(img.format, a.format) {
                return Err(GlError::InvalidOperation);
            }
            // Mesa compresses the rectangle into the image's blocks; softgl has no compressor.
            if img.compressed.is_some() {
                return Err(GlError::InvalidOperation);
            }
            let dims = [img.width, img.height, img.depth].map(|v| v as i64);
            check_sub_rect(a.dims, a.offset, a.size, dims)?;
            let size = a.size.map(|s| s as usize);
            let n = size.iter().product::<usize>();
            if n == 0 {
                return Ok(());
            }
            let Some(p) = &a.pixels else {
                return Ok(());
            };
            let src = teximage::store(img.format, a.format, a.ty, p, n)?;
            let new = replace_rect(&img, a.offset, size, &src);
            let level = a.level as usize;
            c.with_bound(it.target, |o| {
                o.images[it.face][level] = Some(Arc::new(new));
                generate_if_base(o, it.face, level);
            });
            Ok(())
        })
    }

    /// glCopyTexImage{1,2}D: a new image from a framebuffer rectangle (the colour buffer read as RGBA bytes, or
    /// the depth buffer for depth formats), checked as glTexImage is (the border stripped the same way); pixels
    /// outside the framebuffer read as zero.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a target without images or an internal format that is not one (Mesa: GL_INVALID_VALUE
    /// for unknown internal formats); GL_INVALID_VALUE for the level, border or size; GL_INVALID_OPERATION for a
    /// depth format without a depth buffer, or between glBegin and glEnd.
    pub fn copy_tex_image(&mut self, a: &CopyTexArgs) -> Result<(), GlError> {
        if self.begin.is_none() {
            self.flush_raster();
        }
        self.command(dirty::COPY_TEX_IMAGE, |c| {
            let it = image_target(a.dims, a.target, false).ok_or(GlError::InvalidEnum)?;
            if a.level < 0 || a.level >= max_levels(it.target) {
                return Err(GlError::InvalidValue);
            }
            // GL 1.5 §3.8.2: not 1, 2, 3 or 4 (Mesa: GL_INVALID_ENUM, as for an unknown format). A compressed
            // internal format is stored uncompressed.
            let internal = uncompressed_equivalent(a.internal_format).unwrap_or(a.internal_format);
            let fmt = teximage::choose_format(internal as i32)
                .filter(|_| a.internal_format > 4)
                .ok_or(GlError::InvalidEnum)?;
            if a.border < 0 || a.border > 1 {
                return Err(GlError::InvalidValue);
            }
            if fmt.is_depth() && c.fb.depth_bits() == 0 {
                return Err(GlError::InvalidOperation);
            }
            let size = [a.width, if a.dims == 1 { 1 } else { a.height }, 1];
            if size[0] < 0 || size[1] < 0 || !legal_dimensions(it.target, a.dims, a.level, size, a.border) {
                return Err(GlError::InvalidValue);
            }
            if !fits_llvmpipe(it.target, fmt, size) {
                return Err(GlError::OutOfMemory);
            }
            let b = a.border;
            // The interior only: Mesa strips the border of the rectangle read.
            let (x, y) = (a.x + b, if a.dims == 1 { a.y } else { a.y + b });
            let w = size[0] - 2 * b;
            let h = if a.dims == 1 { 1 } else { size[1] - 2 * b };
            let img = Some({
                let raw = c.read_framebuffer(fmt, x, y, w as usize, h as usize);
                Arc::new(TexImage {
                    width: w as u32,
                    height: h as u32,
                    depth: 1,
                    border: 0,
                    internal_format: internal,
                    format: fmt,
                    texels: teximage::texels(fmt, &raw),
                    depth32: teximage::depth32(fmt, &raw),
                    compressed: None,
                })
            });
            let level = a.level as usize;
            c.with_bound(it.target, |o| {
                o.images[it.face][level] = img;
                generate_if_base(o, it.face, level);
            });
            Ok(())
        })
    }

    /// glCopyTexSubImage{1,2,3}D: replaces a rectangle of an existing image (of slice `offset[2]` for 3D) with
    /// framebuffer pixels.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a target without images; GL_INVALID_VALUE for the level or a rectangle outside the
    /// image; GL_INVALID_OPERATION for a missing image, a depth image without a depth buffer, or between glBegin
    /// and glEnd.
    pub fn copy_tex_sub_image(&mut self, a: &CopyTexArgs) -> Result<(), GlError> {
        if self.begin.is_none() {
            self.flush_raster();
        }
        self.command(dirty::COPY_TEX_SUB_IMAGE, |c| {
            let it = image_target(a.dims, a.target, false).ok_or(GlError::InvalidEnum)?;
            if a.level < 0 || a.level >= max_levels(it.target) {
                return Err(GlError::InvalidValue);
            }
            let obj = c.bound_object(it.target);
            let img = obj.images[it.face][a.level as usize].clone().ok_or(GlError::InvalidOperation)?;
            let size = [a.width, if a.dims == 1 { 1 } else { a.height }, 1];
            if size[0] < 0 || size[1] < 0 {
                return Err(GlError::InvalidValue);
            }
            let dims = [img.width, img.height, img.depth].map(|v| v as i64);
            check_sub_rect(a.dims, a.offset, size, dims)?;
            // Mesa compresses the rectangle into the image's blocks; softgl has no compressor.
            if img.compressed.is_some() {
                return Err(GlError::InvalidOperation);
            }
            if img.format.is_depth() && c.fb.depth_bits() == 0 {
                return Err(GlError::InvalidOperation);
            }
            let (w, h) = (size[0] as usize, size[1] as usize);
            if w == 0 || h == 0 {
                return Ok(());
            }
            let raw = c.read_framebuffer(img.format, a.x, a.y, w, h);
            let new = replace_rect(&img, a.offset, [w, h, 1], &raw);
            let level = a.level as usize;
            c.with_bound(it.target, |o| {
                o.images[it.face][level] = Some(Arc::new(new));
                generate_if_base(o, it.face, level);
            });
            Ok(())
        })
    }

    /// Raw stored values of a framebuffer rectangle in `fmt` (pixels outside the framebuffer read as zero).
    fn read_framebuffer(&self, fmt: crate::state::texture::TexFormat, x: i32, y: i32, w: usize, h: usize) -> Raw {
        let (fw, fh) = (self.fb.width() as i64, self.fb.height() as i64);
        let inside = |px: i64, py: i64| px >= 0 && py >= 0 && px < fw && py < fh;
        let mut out = Vec::with_capacity(w * h);
        if fmt.is_depth() {
            let mut z = Vec::with_capacity(w * h);
            for row in 0..h as i64 {
                for col in 0..w as i64 {
                    let (px, py) = (x as i64 + col, y as i64 + row);
                    z.push(if inside(px, py) { self.fb.depth[(py * fw + px) as usize] } else { 0 });
                }
            }
            out = teximage::store_depth(fmt, &z, self.fb.depth_bits() as u8);
        } else {
            let mut px8 = Vec::with_capacity(w * h);
            let pixels = self.fb.pixels();
            for row in 0..h as i64 {
                for col in 0..w as i64 {
                    let (px, py) = (x as i64 + col, y as i64 + row);
                    px8.push(if inside(px, py) { pixels[(py * fw + px) as usize] } else { [0; 4] });
                }
            }
            out.extend(teximage::store_rgba8(fmt, &px8));
        }
        out
    }

    /// The width, height and depth of image `level` of `target` (a face or a proxy) on the active unit, if it
    /// exists; a query that records no error (for callers sizing buffers, as the fuzz driver does).
    pub fn tex_level_size(&self, target: u32, level: i32) -> Option<[u32; 3]> {
        let it = level_query_target(target)?;
        if level < 0 || level >= max_levels(it.target) {
            return None;
        }
        let img = if it.proxy {
            let names = self.textures.lock().unwrap_or_else(|p| p.into_inner());
            names.proxies[it.target.index()].images[0][level as usize].clone()
        } else {
            self.bound_object(it.target).images[it.face][level as usize].clone()
        }?;
        Some([img.width, img.height, img.depth])
    }

    /// The bytes glGetTexImage writes for image `level` of `target` in `format` / `ty` under the pack parameters
    /// (0 when there is no image).
    ///
    /// # Errors
    /// As `get_tex_image`.
    pub fn get_tex_image_size(&mut self, target: u32, level: i32, format: u32, ty: u32) -> Result<usize, GlError> {
        let (_, layout) = self.get_tex_image_check(target, level, format, ty)?;
        Ok(layout.map_or(0, |l| l.extent))
    }

    fn get_tex_image_check(
        &mut self,
        target: u32,
        level: i32,
        format: u32,
        ty: u32,
    ) -> Result<(Option<Arc<TexImage>>, Option<ClientLayout>), GlError> {
        self.query(|c| {
            let it = [1u8, 2, 3].iter().find_map(|&d| image_target(d, target, false)).ok_or(GlError::InvalidEnum)?;
            if level < 0 || level >= max_levels(it.target) {
                return Err(GlError::InvalidValue);
            }
            teximage::check_format_type(format, ty)?;
            if matches!(format, GL_COLOR_INDEX | GL_STENCIL_INDEX) || ty == GL_BITMAP {
                return Err(if ty == GL_BITMAP { GlError::InvalidEnum } else { GlError::InvalidOperation });
            }
            let img = c.bound_object(it.target).images[it.face][level as usize].clone();
            let Some(img) = img else { return Ok((None, None)) };
            if img.format.is_depth() != (format == GL_DEPTH_COMPONENT) {
                return Err(GlError::InvalidOperation);
            }
            let dims = if it.target == Target::Tex3D { 3 } else { 2 };
            let size = [img.width, img.height, img.depth].map(|v| v as i32);
            let layout =
                ClientLayout::new(&c.state.pixel_store.pack, dims, size, format, ty).ok_or(GlError::InvalidValue)?;
            Ok((Some(img), Some(layout)))
        })
    }

    /// glGetTexImage: image `level` of `target` (a face for cube maps) into `out` as `format` / `ty` under the
    /// GL_PACK_* parameters (Mesa's conversions, `teximage::pack`); nothing when the image does not exist.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a target without images, an unknown format or type, GL_BITMAP; GL_INVALID_VALUE for
    /// the level, or when `out` is shorter than `get_tex_image_size` says; GL_INVALID_OPERATION for
    /// GL_COLOR_INDEX, GL_STENCIL_INDEX, a packed type of another format's size, depth data of a colour image or
    /// colour data of a depth one, or between glBegin and glEnd.
    pub fn get_tex_image(
        &mut self,
        target: u32,
        level: i32,
        format: u32,
        ty: u32,
        out: &mut [u8],
    ) -> Result<(), GlError> {
        let (img, layout) = self.get_tex_image_check(target, level, format, ty)?;
        let (Some(img), Some(layout)) = (img, layout) else { return Ok(()) };
        if out.len() < layout.extent {
            return self.record(Err(GlError::InvalidValue));
        }
        let raw = teximage::image_raw(&img);
        teximage::pack(img.format, &raw, format, ty, &layout, out);
        Ok(())
    }
}

/// An image's texels all zero (null pixels: Mesa's new storage is zeroed), with the format's swizzle.
fn zero_texels(fmt: crate::state::texture::TexFormat, n: usize) -> Result<crate::state::texture::Texels, GlError> {
    use crate::state::texture::Texels;
    let one = !matches!(fmt.base(), GL_RGBA | GL_ALPHA | GL_LUMINANCE_ALPHA | GL_INTENSITY);
    let oom = |_| GlError::OutOfMemory;
    Ok(if fmt.is_unorm8() {
        let mut v = Vec::new();
        v.try_reserve_exact(n).map_err(oom)?;
        v.resize(n, [0, 0, 0, if one { 255 } else { 0 }]);
        Texels::Unorm8(v)
    } else {
        let mut v = Vec::new();
        v.try_reserve_exact(n).map_err(oom)?;
        v.resize(n, [0.0, 0.0, 0.0, if one { 1.0 } else { 0.0 }]);
        Texels::Float(v)
    })
}

/// Mesa's `error_check_subtexture_dimensions`: offsets and sizes within the image (negative offsets only as far
/// as the border, which is 0 here).
fn check_sub_rect(dims: u8, offset: [i32; 3], size: [i32; 3], image: [i64; 3]) -> Result<(), GlError> {
    for i in 0..dims as usize {
        let (o, s) = (offset[i] as i64, size[i] as i64);
        if o < 0 || o + s > image[i] {
            return Err(GlError::InvalidValue);
        }
    }
    Ok(())
}

/// A copy of `img` with the `size` rectangle at `offset` replaced by `src` (raw values, x fastest).
fn replace_rect(img: &TexImage, offset: [i32; 3], size: [usize; 3], src: &[[u32; 4]]) -> TexImage {
    let mut raw = teximage::image_raw(img);
    let (w, h) = (img.width as usize, img.height as usize);
    let o = offset.map(|v| v.max(0) as usize);
    for z in 0..size[2] {
        for y in 0..size[1] {
            for x in 0..size[0] {
                let d = ((o[2] + z) * h + o[1] + y) * w + o[0] + x;
                if let (Some(dst), Some(s)) = (raw.get_mut(d), src.get((z * size[1] + y) * size[0] + x)) {
                    *dst = *s;
                }
            }
        }
    }
    TexImage { texels: teximage::texels(img.format, &raw), depth32: teximage::depth32(img.format, &raw), ..img.clone() }
}

/// GL_GENERATE_MIPMAP (Mesa's `check_gen_mipmap`): when the object has it on and `level` is its base level below
/// its maximum level, the levels after it are made again from it down to 1×1 (or the maximum level).
fn generate_if_base(o: &mut TexObject, face: usize, level: usize) {
    let p: TexParams = o.params;
    if !p.generate_mipmap || level as i32 != p.base_level || level as i32 >= p.max_level {
        return;
    }
    let Some(base) = o.images[face][level].clone() else { return };
    let mut size = [base.width as usize, base.height as usize, base.depth as usize];
    let mut raw = teximage::image_raw(&base);
    let max_dim = size.iter().copied().max().unwrap_or(1).max(1);
    let levels = (usize::BITS - max_dim.leading_zeros()) as usize - 1;
    let last = (level + levels).min(p.max_level.max(0) as usize).min(MAX_TEXTURE_LEVELS - 1);
    for l in level + 1..=last {
        let (next, nsize) = teximage::downsample(base.format, &raw, size);
        raw = next;
        size = nsize;
        o.images[face][l] = Some(Arc::new(TexImage {
            width: size[0] as u32,
            height: size[1] as u32,
            depth: size[2] as u32,
            border: 0,
            internal_format: base.internal_format,
            format: base.format,
            texels: teximage::texels(base.format, &raw),
            depth32: teximage::depth32(base.format, &raw),
            compressed: None,
        }));
    }
}

/// One glTexParameter into `p` (Mesa's `set_tex_parameteri` / `set_tex_parameterf`).
fn set_param(p: &mut TexParams, pname: u32, v: TexParamValue, vector: bool) -> Result<(), GlError> {
    // Enum and integer pnames take an int (floats truncated); float pnames a float (ints converted).
    let as_int = || match v {
        TexParamValue::Int(i) => i[0],
        // Rounded half away from zero, saturating (Mesa's conversion of a float parameter to an integer one).
        TexParamValue::Float(f) => {
            let f = f[0];
            if f.is_nan() {
                0
            } else if f > 0.0 {
                (f as f64 + 0.5) as i32
            } else {
                (f as f64 - 0.5) as i32
            }
        }
    };
    let as_float = || match v {
        TexParamValue::Int(i) => i[0] as f32,
        TexParamValue::Float(f) => f[0],
    };
    match pname {
        GL_TEXTURE_MIN_FILTER => {
            let f = as_int() as u32;
            if !matches!(
                f,
                GL_NEAREST
                    | GL_LINEAR
                    | GL_NEAREST_MIPMAP_NEAREST
                    | GL_LINEAR_MIPMAP_NEAREST
                    | GL_NEAREST_MIPMAP_LINEAR
                    | GL_LINEAR_MIPMAP_LINEAR
            ) {
                return Err(GlError::InvalidEnum);
            }
            p.min_filter = f;
        }
        GL_TEXTURE_MAG_FILTER => {
            let f = as_int() as u32;
            if !matches!(f, GL_NEAREST | GL_LINEAR) {
                return Err(GlError::InvalidEnum);
            }
            p.mag_filter = f;
        }
        GL_TEXTURE_WRAP_S | GL_TEXTURE_WRAP_T | GL_TEXTURE_WRAP_R => {
            let w = as_int() as u32;
            // EXT_texture_mirror_clamp's three modes too, which Mesa accepts for llvmpipe on every target.
            if !matches!(
                w,
                GL_CLAMP
                    | GL_REPEAT
                    | GL_CLAMP_TO_EDGE
                    | GL_CLAMP_TO_BORDER
                    | GL_MIRRORED_REPEAT
                    | GL_MIRROR_CLAMP_EXT
                    | GL_MIRROR_CLAMP_TO_EDGE_EXT
                    | GL_MIRROR_CLAMP_TO_BORDER_EXT
            ) {
                return Err(GlError::InvalidEnum);
            }
            let i = match pname {
                GL_TEXTURE_WRAP_S => 0,
                GL_TEXTURE_WRAP_T => 1,
                _ => 2,
            };
            p.wrap[i] = w;
        }
        GL_TEXTURE_BASE_LEVEL | GL_TEXTURE_MAX_LEVEL => {
            let l = as_int();
            if l < 0 {
                return Err(GlError::InvalidValue);
            }
            if pname == GL_TEXTURE_BASE_LEVEL {
                p.base_level = l;
            } else {
                p.max_level = l;
            }
        }
        GL_GENERATE_MIPMAP => p.generate_mipmap = as_int() != 0,
        GL_TEXTURE_COMPARE_MODE => {
            let m = as_int() as u32;
            if !matches!(m, GL_NONE | GL_COMPARE_R_TO_TEXTURE) {
                return Err(GlError::InvalidEnum);
            }
            p.compare_mode = m;
        }
        GL_TEXTURE_COMPARE_FUNC => {
            let f = as_int() as u32;
            if !(GL_NEVER..=GL_ALWAYS).contains(&f) {
                return Err(GlError::InvalidEnum);
            }
            p.compare_func = f;
        }
        GL_DEPTH_TEXTURE_MODE => {
            let m = as_int() as u32;
            if !matches!(m, GL_LUMINANCE | GL_INTENSITY | GL_ALPHA | GL_RED) {
                return Err(GlError::InvalidEnum);
            }
            p.depth_mode = m;
        }
        GL_TEXTURE_PRIORITY => p.priority = as_float().clamp(0.0, 1.0),
        GL_TEXTURE_MIN_LOD => p.min_lod = as_float(),
        GL_TEXTURE_MAX_LOD => p.max_lod = as_float(),
        GL_TEXTURE_LOD_BIAS => p.lod_bias = as_float(),
        GL_TEXTURE_BORDER_COLOR if vector => {
            // Clamped to [0, 1], as Mesa stores it for fixed-point textures.
            let c = match v {
                TexParamValue::Float(f) => f,
                TexParamValue::Int(i) => i.map(|c| ((2.0 * c as f64 + 1.0) / 4294967295.0) as f32),
            };
            p.border_color = c.map(|v| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) });
        }
        _ => return Err(GlError::InvalidEnum),
    }
    Ok(())
}

/// The uncompressed internal format softgl stores for a compressed one given to glTexImage or glCopyTexImage:
/// the generic formats' base formats (Mesa stores GL_COMPRESSED_ALPHA and _INTENSITY so, and compresses the
/// others) and S3TC's RGB / RGBA (Mesa compresses them); None for the other formats.
fn uncompressed_equivalent(internal: u32) -> Option<u32> {
    use crate::texcompress::*;
    Some(match internal {
        GL_COMPRESSED_ALPHA => GL_ALPHA,
        GL_COMPRESSED_LUMINANCE => GL_LUMINANCE,
        GL_COMPRESSED_LUMINANCE_ALPHA => GL_LUMINANCE_ALPHA,
        GL_COMPRESSED_INTENSITY => GL_INTENSITY,
        GL_COMPRESSED_RGB | GL_COMPRESSED_RGB_S3TC_DXT1_EXT => GL_RGB,
        GL_COMPRESSED_RGBA
        | GL_COMPRESSED_RGBA_S3TC_DXT1_EXT
        | GL_COMPRESSED_RGBA_S3TC_DXT3_EXT
        | GL_COMPRESSED_RGBA_S3TC_DXT5_EXT => GL_RGBA,
        _ => return None,
    })
}

/// glCompressedTexImage{1,2,3}D's and glCompressedTexSubImage{1,2,3}D's arguments, the blocks copied (as a display
/// list keeps them).
#[derive(Clone, Debug, PartialEq)]
pub struct CompressedTexArgs {
    /// 1, 2 or 3: which entry point.
    pub dims: u8,
    /// The target as given.
    pub target: u32,
    /// The mipmap level.
    pub level: i32,
    /// The internal format (glCompressedTexImage) or the format (glCompressedTexSubImage).
    pub format: u32,
    /// The sub-image's offsets (0 for glCompressedTexImage).
    pub offset: [i32; 3],
    /// Width, height, depth (1 for the dimensions the entry point lacks).
    pub size: [i32; 3],
    /// The border (glCompressedTexImage).
    pub border: i32,
    /// imageSize as given.
    pub image_size: i32,
    /// The `image_size` bytes, None for a null pointer (or a negative size).
    pub data: Option<Arc<[u8]>>,
}

/// The stored format of a compressed format's decoded texels: bytes (RGB, RGBA) or, for the signed formats, 16-bit
/// channels that the sampler reads as floats (the 11-bit EAC formats, which Mesa keeps in 16 bits, the signed
/// formats, and FXT1, which llvmpipe filters in floats).
fn decoded_format(b: crate::texcompress::Block) -> crate::state::texture::TexFormat {
    use crate::state::texture::TexFormat;
    use crate::texcompress::Block;
    match b {
        Block::Dxt1Rgba | Block::Dxt3 | Block::Dxt5 | Block::Etc2Rgb8A1 | Block::Etc2Rgba8 => TexFormat::Rgba8,
        Block::Dxt1Rgb | Block::Rgtc1 | Block::Rgtc2 | Block::Etc2Rgb8 => TexFormat::Rgb8,
        Block::Fxt1Rgba => TexFormat::Rgba16,
        Block::Fxt1Rgb => TexFormat::Rgb16,
        Block::SignedRgtc1 | Block::SignedRgtc2 | Block::R11 | Block::SignedR11 | Block::Rg11 | Block::SignedRg11 => {
            TexFormat::Rgb16
        }
    }
}

/// The 2D targets a compressed image may have: GL_TEXTURE_2D, the cube faces, their proxies (`with_proxy`). 1D and
/// 3D textures take no compressed format softgl has (Mesa: GL_INVALID_ENUM; its S3TC and RGTC 3D images are 2D
/// arrays, which GL 1.5 lacks).
fn compressed_target(dims: u8, target: u32, with_proxy: bool) -> Option<ImageTarget> {
    if dims != 2 {
        return None;
    }
    image_target(2, target, with_proxy)
}

impl<C: ColorStorage> Context<C> {
    /// Submits a glCompressedTexImage: executed at once for a proxy target (never compiled, as glTexImage's),
    /// otherwise executed or compiled as any recorded command.
    pub fn submit_compressed_tex_image(&mut self, args: CompressedTexArgs) {
        let proxy = image_target(args.dims, args.target, true).is_some_and(|t| t.proxy);
        if proxy {
            let _ = self.compressed_tex_image(&args);
        } else {
            self.submit_decoded(Ok(crate::command::Command::CompressedTexImage(Box::new(args))), false);
        }
    }

    /// glCompressedTexImage{1,2,3}D: image `level` of the bound object's face (or a proxy) from blocks of a
    /// compressed format (`texcompress::Block`), decoded as llvmpipe samples them; the blocks are kept for
    /// glGetCompressedTexImage. Null data gives zero blocks. Mesa's checks in Mesa's order: the target and then
    /// the format (GL_INVALID_ENUM; no 1D or 3D target takes a compressed format), a border (GL_INVALID_OPERATION),
    /// the level, `image_size` against the blocks the size needs, the size (GL_INVALID_VALUE; a proxy's level
    /// is cleared instead).
    ///
    /// ```
    /// # use softgl::context::texture::CompressedTexArgs;
    /// # use softgl::enums::*;
    /// # use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// let mut a = CompressedTexArgs {
    ///     dims: 2, target: GL_TEXTURE_2D, level: 0, format: 0x83F0, offset: [0; 3], size: [8, 4, 1], border: 0,
    ///     image_size: 16, data: Some(vec![0xFF; 16].into()),
    /// };
    /// ctx.compressed_tex_image(&a).unwrap();
    /// a.image_size = 15;
    /// assert_eq!(ctx.compressed_tex_image(&a), Err(GlError::InvalidValue));
    /// ```
    ///
    /// # Errors
    /// As above; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn compressed_tex_image(&mut self, a: &CompressedTexArgs) -> Result<(), GlError> {
        self.command(dirty::COMPRESSED_TEX_IMAGE, |c| {
            let it = compressed_target(a.dims, a.target, true).ok_or(GlError::InvalidEnum)?;
            let block = crate::texcompress::Block::from_gl(a.format).ok_or(GlError::InvalidEnum)?;
            if a.border != 0 {
                return Err(GlError::InvalidOperation);
            }
            if a.level < 0 || a.level >= max_levels(it.target) {
                return Err(GlError::InvalidValue);
            }
            let [w, h, _] = a.size;
            let expected = (w >= 0 && h >= 0).then(|| block.image_bytes(w as usize, h as usize, 1));
            if expected != Some(a.image_size as usize) || a.image_size < 0 {
                return Err(GlError::InvalidValue);
            }
            let size = [w, h, 1];
            let fmt = decoded_format(block);
            let ok = legal_dimensions(it.target, 2, a.level, size, 0);
            let fits = fits_llvmpipe(it.target, fmt, size);
            let level = a.level as usize;
            let blocks: Vec<u8> = match &a.data {
                Some(d) if !it.proxy => d.to_vec(),
                _ if !it.proxy && ok && fits => {
                    let mut v = Vec::new();
                    v.try_reserve_exact(a.image_size as usize).map_err(|_| GlError::OutOfMemory)?;
                    v.resize(a.image_size as usize, 0);
                    v
                }
                _ => Vec::new(),
            };
            let image = |blocks: Vec<u8>| -> Result<Arc<TexImage>, GlError> {
                let (w, h) = (w as usize, h as usize);
                let texels = if it.proxy {
                    teximage::texels(fmt, &[])
                } else {
                    block.decode(&blocks, w, h).ok_or(GlError::OutOfMemory)?
                };
                Ok(Arc::new(TexImage {
                    width: w as u32,
                    height: h as u32,
                    depth: 1,
                    border: 0,
                    internal_format: a.format,
                    format: fmt,
                    texels,
                    depth32: Vec::new(),
                    compressed: Some(crate::texcompress::Compressed { format: block, blocks: Arc::new(blocks) }),
                }))
            };
            if it.proxy {
                let img = if ok && fits { Some(image(blocks)?) } else { None };
                let mut names = c.textures.lock().unwrap_or_else(|p| p.into_inner());
                names.proxies[it.target.index()].images[0][level] = img;
                return Ok(());
            }
            if !ok {
                return Err(GlError::InvalidValue);
            }
            if !fits {
                return Err(GlError::OutOfMemory);
            }
            let img = Some(image(blocks)?);
            c.with_bound(it.target, |o| {
                o.images[it.face][level] = img;
                generate_if_base(o, it.face, level);
            });
            Ok(())
        })
    }

    /// glCompressedTexSubImage{1,2,3}D: replaces whole blocks of a compressed image, with Mesa's checks: the
    /// target (GL_INVALID_ENUM; GL_TEXTURE_3D: GL_INVALID_OPERATION, no 3D image is compressed), the level
    /// (GL_INVALID_VALUE), a missing or uncompressed image or another format (GL_INVALID_OPERATION), the rectangle
    /// within the image (GL_INVALID_VALUE), offsets on block boundaries and sizes of whole blocks unless they
    /// reach the image's edge (GL_INVALID_OPERATION), `image_size` (GL_INVALID_VALUE). Null data changes nothing.
    ///
    /// # Errors
    /// As above; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn compressed_tex_sub_image(&mut self, a: &CompressedTexArgs) -> Result<(), GlError> {
        self.command(dirty::COMPRESSED_TEX_SUB_IMAGE, |c| {
            if a.dims == 3 && a.target == GL_TEXTURE_3D {
                return Err(GlError::InvalidOperation);
            }
            let it = compressed_target(a.dims, a.target, false).ok_or(GlError::InvalidEnum)?;
            if a.level < 0 || a.level >= max_levels(it.target) {
                return Err(GlError::InvalidValue);
            }
            let level = a.level as usize;
            let img = c.bound_object(it.target).images[it.face][level].clone().ok_or(GlError::InvalidOperation)?;
            let z = img.compressed.as_ref().filter(|z| z.format.gl() == a.format).ok_or(GlError::InvalidOperation)?;
            let block = z.format;
            let [w, h, _] = a.size;
            if w < 0 || h < 0 {
                return Err(GlError::InvalidValue);
            }
            check_sub_rect(2, a.offset, a.size, [img.width as i64, img.height as i64, 1])?;
            let (bw, bh) = block.block_size();
            let [x, y, _] = a.offset;
            let aligned = |o: i32, s: i32, b: usize, full: u32| {
                (o as usize).is_multiple_of(b) && ((s as usize).is_multiple_of(b) || (o + s) as u32 == full)
            };
            if !aligned(x, w, bw, img.width) || !aligned(y, h, bh, img.height) {
                return Err(GlError::InvalidOperation);
            }
            if a.image_size < 0 || block.image_bytes(w as usize, h as usize, 1) != a.image_size as usize {
                return Err(GlError::InvalidValue);
            }
            let Some(data) = &a.data else { return Ok(()) };
            if w == 0 || h == 0 {
                return Ok(());
            }
            // Copy the blocks' rows into place, then decode the image again.
            let bb = block.block_bytes();
            let (per_row, sub_row) = ((img.width as usize).div_ceil(bw), (w as usize).div_ceil(bw));
            let (bx, by) = (x as usize / bw, y as usize / bh);
            let mut blocks = z.blocks.as_ref().clone();
            for r in 0..(h as usize).div_ceil(bh) {
                let dst = ((by + r) * per_row + bx) * bb;
                let src = r * sub_row * bb;
                if let (Some(d), Some(s)) = (blocks.get_mut(dst..dst + sub_row * bb), data.get(src..src + sub_row * bb))
                {
                    d.copy_from_slice(s);
                }
            }
            let texels = block.decode(&blocks, img.width as usize, img.height as usize).ok_or(GlError::OutOfMemory)?;
            let new = TexImage {
                texels,
                compressed: Some(crate::texcompress::Compressed { format: block, blocks: Arc::new(blocks) }),
                ..(*img).clone()
            };
            c.with_bound(it.target, |o| {
                o.images[it.face][level] = Some(Arc::new(new));
                generate_if_base(o, it.face, level);
            });
            Ok(())
        })
    }

    /// The blocks of compressed image `level` of `target` (glGetCompressedTexImage), as given.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a target without images (proxies and GL_TEXTURE_CUBE_MAP included); GL_INVALID_VALUE
    /// for the level or a missing image; GL_INVALID_OPERATION for an uncompressed image, or between glBegin and
    /// glEnd.
    pub fn get_compressed_tex_image(&mut self, target: u32, level: i32) -> Result<Arc<Vec<u8>>, GlError> {
        self.query(|c| {
            let it = [1u8, 2, 3].iter().find_map(|&d| image_target(d, target, false)).ok_or(GlError::InvalidEnum)?;
            if level < 0 || level >= max_levels(it.target) {
                return Err(GlError::InvalidValue);
            }
            let img = c.bound_object(it.target).images[it.face][level as usize].clone().ok_or(GlError::InvalidValue)?;
            img.compressed.as_ref().map(|z| z.blocks.clone()).ok_or(GlError::InvalidOperation)
        })
    }

    /// The bytes glGetCompressedTexImage writes for `target` and `level` (0 without a compressed image); a query
    /// that records no error (for callers sizing buffers, as the fuzz driver does).
    pub fn compressed_image_bytes(&self, target: u32, level: i32) -> usize {
        let Some(it) = [1u8, 2, 3].iter().find_map(|&d| image_target(d, target, false)) else { return 0 };
        if level < 0 || level >= max_levels(it.target) {
            return 0;
        }
        let img = self.bound_object(it.target).images[it.face][level as usize].clone();
        img.and_then(|i| i.compressed.as_ref().map(|z| z.blocks.len())).unwrap_or(0)
    }
}
