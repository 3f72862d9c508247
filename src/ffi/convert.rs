//! How the entry points in `gl.rs` turn C arguments into a command's payload: the type variants of the vertex
//! attribute commands (GL 1.5 §2.7, Tables 2.2 and 2.9), light and material parameter vectors, and glCallLists'
//! name arrays. Everything here reads caller memory only through pointers the table's rows pass in.

use super::read_array;
use super::types::*;
use crate::enums::*;
use crate::error::GlError;
use crate::state::PolygonMode;
use crate::state::eval::{Coord, Map1, Map2, MapKind, check_map1, check_map2};
use crate::state::lighting::{LightModelParam, LightParam, MAX_LIGHTS, MaterialParam};
use glam::{DVec4, Vec3, Vec4};

/// A component type of the vertex attribute commands: its value as given (glVertex) and mapped to [−1, 1] or
/// [0, 1] (glColor, glNormal), as GL 1.5 Table 2.9 and Mesa compute them.
pub trait Component: Copy {
    /// The value, converted exactly (every C component type fits in f64).
    fn plain(self) -> f64;
    /// The value mapped as a colour or normal component: signed integers (2c+1)/(2ᵇ−1), unsigned c/(2ᵇ−1),
    /// floating point rounded to f32.
    fn unit(self) -> f32;
}

impl Component for i8 {
    fn plain(self) -> f64 {
        self as f64
    }
    fn unit(self) -> f32 {
        (2.0 * self as f32 + 1.0) * (1.0 / 255.0)
    }
}
impl Component for i16 {
    fn plain(self) -> f64 {
        self as f64
    }
    fn unit(self) -> f32 {
        (2.0 * self as f32 + 1.0) * (1.0 / 65535.0)
    }
}
impl Component for i32 {
    fn plain(self) -> f64 {
        self as f64
    }
    fn unit(self) -> f32 {
        ((2.0 * self as f64 + 1.0) * (1.0 / 4294967295.0)) as f32
    }
}
impl Component for u8 {
    fn plain(self) -> f64 {
        self as f64
    }
    fn unit(self) -> f32 {
        self as f32 / 255.0
    }
}
impl Component for u16 {
    fn plain(self) -> f64 {
        self as f64
    }
    fn unit(self) -> f32 {
        self as f32 * (1.0 / 65535.0)
    }
}
impl Component for u32 {
    fn plain(self) -> f64 {
        self as f64
    }
    fn unit(self) -> f32 {
        (self as f64 * (1.0 / 4294967295.0)) as f32
    }
}
impl Component for f32 {
    fn plain(self) -> f64 {
        self as f64
    }
    fn unit(self) -> f32 {
        self
    }
}
impl Component for f64 {
    fn plain(self) -> f64 {
        self
    }
    fn unit(self) -> f32 {
        self as f32
    }
}

/// glVertex's position: the components given, then z = 0 and w = 1 (GL 1.5 §2.7).
#[inline(always)]
pub fn vertex<T: Component, const N: usize>(v: [T; N]) -> DVec4 {
    let mut p = [0.0, 0.0, 0.0, 1.0];
    for (o, c) in p.iter_mut().zip(v) {
        *o = c.plain();
    }
    DVec4::from_array(p)
}

/// glColor's colour: the components mapped (Table 2.9), alpha 1 when not given.
#[inline(always)]
pub fn color<T: Component, const N: usize>(v: [T; N]) -> Vec4 {
    let mut c = [1.0f32; 4];
    for (o, x) in c.iter_mut().zip(v) {
        *o = x.unit();
    }
    Vec4::from_array(c)
}

/// glNormal's normal: the components mapped (Table 2.9).
#[inline(always)]
pub fn normal<T: Component>(v: [T; 3]) -> Vec3 {
    Vec3::new(v[0].unit(), v[1].unit(), v[2].unit())
}

/// glTexCoord's coordinates: the components given, rounded to f32 (Mesa stores float attributes), then t = 0,
/// r = 0 and q = 1 (GL 1.5 §2.7). Also the one component of glFogCoord and glIndex.
#[inline(always)]
pub fn tex_coord<T: Component, const N: usize>(v: [T; N]) -> Vec4 {
    let mut c = [0.0, 0.0, 0.0, 1.0f32];
    for (o, x) in c.iter_mut().zip(v) {
        *o = x.plain() as f32;
    }
    Vec4::from_array(c)
}

/// The texture unit of glMultiTexCoord's `target`: as Mesa, its low three bits (GL_TEXTURE0 is 0x84C0), so every
/// target names one of the eight units and none is an error.
#[inline(always)]
pub fn tex_unit(target: GLenum) -> u8 {
    (target & 7) as u8
}

/// glRect's corners (x1, y1, x2, y2) as given.
pub fn rect<T: Component>(v: [T; 4]) -> [f64; 4] {
    v.map(Component::plain)
}

/// The four values of glRect*v's two corner pointers (null: GL_INVALID_VALUE).
///
/// # Safety
/// `a` and `b` must be null or point to 2 readable values each.
pub unsafe fn corners<T: Copy + Default>(a: *const T, b: *const T) -> Result<[T; 4], GlError> {
    // SAFETY: the caller provides 2 values behind each pointer, or null.
    let (a, b) = unsafe { (read_array::<T, 2>(a)?, read_array::<T, 2>(b)?) };
    Ok([a[0], a[1], b[0], b[1]])
}

/// The 0-based light of a GL_LIGHTi enum (GL_INVALID_ENUM past GL_MAX_LIGHTS).
pub fn light_index(light: GLenum) -> Result<usize, GlError> {
    let i = light.wrapping_sub(GL_LIGHT0) as usize;
    if i < MAX_LIGHTS { Ok(i) } else { Err(GlError::InvalidEnum) }
}

/// Reads the `count(pname)` values of a light, material or light-model pname, converting with `conv`.
///
/// # Safety
/// `p` must be null or hold as many values as the pname takes.
unsafe fn read_params<T: Copy>(
    count: Option<usize>,
    p: *const T,
    conv: impl Fn(T, usize) -> f32,
) -> Result<[f32; 4], GlError> {
    let n = count.ok_or(GlError::InvalidEnum)?;
    if p.is_null() {
        return Err(GlError::InvalidValue);
    }
    let mut v = [0.0f32; 4];
    for (i, o) in v.iter_mut().enumerate().take(n) {
        // SAFETY: the caller provides `n` values.
        *o = conv(unsafe { p.add(i).read_unaligned() }, n);
    }
    Ok(v)
}

/// Integer light and material parameters: colours (4 values) map as GL 1.5 Table 2.9, the rest convert directly.
pub fn int_param(colour: bool) -> impl Fn(GLint, usize) -> f32 {
    move |v, _| if colour { v.unit() } else { v as f32 }
}

/// glLight*'s parameter: the pname's values read from `p` and decoded (GL_INVALID_ENUM, GL_INVALID_VALUE).
///
/// # Safety
/// `p` must be null or hold as many values as the pname takes (at most 4).
pub unsafe fn light_param<T: Copy>(
    pname: GLenum,
    p: *const T,
    conv: impl Fn(T, usize) -> f32,
) -> Result<LightParam, GlError> {
    // SAFETY: as the caller guarantees.
    LightParam::decode(pname, &unsafe { read_params(LightParam::count(pname), p, conv) }?)
}

/// glMaterial*'s parameter, as `light_param`.
///
/// # Safety
/// As `light_param`.
pub unsafe fn material_param<T: Copy>(
    pname: GLenum,
    p: *const T,
    conv: impl Fn(T, usize) -> f32,
) -> Result<MaterialParam, GlError> {
    // SAFETY: as the caller guarantees.
    MaterialParam::decode(pname, &unsafe { read_params(MaterialParam::count(pname), p, conv) }?)
}

/// glLightModel*'s parameter, as `light_param`.
///
/// # Safety
/// As `light_param`.
pub unsafe fn light_model_param<T: Copy>(
    pname: GLenum,
    p: *const T,
    conv: impl Fn(T, usize) -> f32,
) -> Result<LightModelParam, GlError> {
    // SAFETY: as the caller guarantees.
    LightModelParam::decode(pname, &unsafe { read_params(LightModelParam::count(pname), p, conv) }?)
}

/// glMaterialf's one scalar parameter: GL_SHININESS only (a vector pname gives GL_INVALID_ENUM; Mesa reads past
/// the scalar there).
pub fn shininess(pname: GLenum, v: f32) -> Result<MaterialParam, GlError> {
    if pname != GL_SHININESS {
        return Err(GlError::InvalidEnum);
    }
    MaterialParam::decode(pname, &[v])
}

/// glCallLists' offsets: `n` values of `ty` read from `p` (GL 1.5 §5.4: GL_BYTE … GL_FLOAT, and GL_2_BYTES,
/// GL_3_BYTES, GL_4_BYTES as big-endian byte groups); signed and float values wrap to unsigned as Mesa adds them
/// to the list base. GL_INVALID_VALUE for n < 0, GL_INVALID_ENUM for another type, GL_INVALID_VALUE for a null
/// `p` with n > 0.
///
/// # Safety
/// `p` must be null or hold `n` values of `ty`.
pub unsafe fn list_offsets(n: GLsizei, ty: GLenum, p: *const libc::c_void) -> Result<Box<[u32]>, GlError> {
    // The type first, then the count, as Mesa checks them.
    let size = match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT | GL_2_BYTES => 2,
        GL_3_BYTES => 3,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT | GL_4_BYTES => 4,
        _ => return Err(GlError::InvalidEnum),
    };
    if n < 0 {
        return Err(GlError::InvalidValue);
    }
    if n == 0 {
        return Ok(Box::new([]));
    }
    if p.is_null() {
        return Err(GlError::InvalidValue);
    }
    let n = n as usize;
    let mut out = Vec::new();
    out.try_reserve_exact(n).map_err(|_| GlError::OutOfMemory)?;
    let p = p as *const u8;
    for i in 0..n {
        // SAFETY: the caller provides n values of `size` bytes.
        let b = |k: usize| unsafe { p.add(i * size + k).read() };
        let v = match ty {
            GL_BYTE => b(0) as i8 as u32,
            GL_UNSIGNED_BYTE => b(0) as u32,
            // SAFETY: as above, the i-th value.
            GL_SHORT => (unsafe { (p as *const i16).add(i).read_unaligned() }) as u32,
            GL_UNSIGNED_SHORT => (unsafe { (p as *const u16).add(i).read_unaligned() }) as u32,
            GL_INT => (unsafe { (p as *const i32).add(i).read_unaligned() }) as u32,
            GL_UNSIGNED_INT => unsafe { (p as *const u32).add(i).read_unaligned() },
            GL_FLOAT => (unsafe { (p as *const f32).add(i).read_unaligned() }) as i32 as u32,
            GL_2_BYTES => (b(0) as u32) << 8 | b(1) as u32,
            GL_3_BYTES => (b(0) as u32) << 16 | (b(1) as u32) << 8 | b(2) as u32,
            _ => (b(0) as u32) << 24 | (b(1) as u32) << 16 | (b(2) as u32) << 8 | b(3) as u32,
        };
        out.push(v);
    }
    Ok(out.into_boxed_slice())
}

/// glPointParameter's pname: GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX, GL_POINT_FADE_THRESHOLD_SIZE or
/// GL_POINT_DISTANCE_ATTENUATION (the scalar forms accept it too, with (v, 0, 0), as Mesa's do); GL_INVALID_ENUM
/// otherwise.
pub fn point_pname(pname: u32, _vector: bool) -> Result<u32, GlError> {
    match pname {
        GL_POINT_SIZE_MIN | GL_POINT_SIZE_MAX | GL_POINT_FADE_THRESHOLD_SIZE | GL_POINT_DISTANCE_ATTENUATION => {
            Ok(pname)
        }
        _ => Err(GlError::InvalidEnum),
    }
}

/// The values of glPointParameter{f,i}v: three for GL_POINT_DISTANCE_ATTENUATION, one (then 0, 0) otherwise.
///
/// # Safety
/// `p` must be null or hold the pname's count of values.
pub unsafe fn point_values<T: Copy + Default>(
    pname: u32,
    p: *const T,
    conv: impl Fn(T) -> f32,
) -> Result<[f32; 3], GlError> {
    if pname == GL_POINT_DISTANCE_ATTENUATION {
        // SAFETY: the caller provides three values.
        Ok(unsafe { read_array::<T, 3>(p) }?.map(conv))
    } else {
        // SAFETY: the caller provides one value.
        let [v] = unsafe { read_array::<T, 1>(p) }?;
        Ok([conv(v), 0.0, 0.0])
    }
}

/// The values of glFog{f,i}v: four for GL_FOG_COLOR, one (then 0, 0, 0) otherwise.
///
/// # Safety
/// `p` must be null or hold the pname's count of values.
pub unsafe fn fog_values<T: Copy>(
    pname: u32,
    p: *const T,
    conv: impl Fn(T, usize) -> f32,
) -> Result<[f32; 4], GlError> {
    let n = if pname == GL_FOG_COLOR { 4 } else { 1 };
    // SAFETY: as the caller guarantees.
    unsafe { read_params(Some(n), p, conv) }
}

/// Where row `row` of a 32-pixel-wide bitmap starts under `store` (GL 1.5 §3.6.4 for GL_BITMAP, as Mesa's
/// `_mesa_image_address`): its byte offset and the bit offset of its first pixel.
fn bitmap_row(store: &crate::state::PixelStore, row: usize) -> (usize, u32) {
    let pixels = if store.row_length > 0 { store.row_length as usize } else { 32 };
    let a = store.alignment.max(1) as usize;
    let bytes_per_row = a * pixels.div_ceil(8 * a);
    let skip = store.skip_pixels.max(0) as usize;
    ((store.skip_rows.max(0) as usize + row) * bytes_per_row + skip / 8, (skip % 8) as u32)
}

/// Reads glPolygonStipple's 32×32 bitmap under the unpack modes `store` into rows of words (bit 31 = column 0),
/// as Mesa's `_mesa_unpack_polygon_stipple`; None for a null pointer.
///
/// # Safety
/// `p` must be null or hold the bitmap `store` describes.
pub unsafe fn read_stipple(p: *const u8, store: &crate::state::PixelStore) -> Option<[u32; 32]> {
    if p.is_null() {
        return None;
    }
    let mut out = [0u32; 32];
    for (row, word) in out.iter_mut().enumerate() {
        let (start, bit) = bitmap_row(store, row);
        for x in 0..32u32 {
            let pos = bit + x;
            // SAFETY: the caller provides the bitmap's bytes.
            let byte = unsafe { p.add(start + (pos / 8) as usize).read() };
            let shift = if store.lsb_first { pos % 8 } else { 7 - pos % 8 };
            if byte >> shift & 1 != 0 {
                *word |= 1 << (31 - x);
            }
        }
    }
    Some(out)
}

/// Writes the stipple `pattern` to `p` under the pack modes `store`, as Mesa's `_mesa_pack_bitmap` (which writes
/// whole bytes: the bits of a row's first byte before the skipped pixels become 0); nothing for a null pointer.
///
/// # Safety
/// `p` must be null or have room for the bitmap `store` describes.
pub unsafe fn write_stipple(p: *mut u8, store: &crate::state::PixelStore, pattern: &[u32; 32]) {
    if p.is_null() {
        return;
    }
    for (row, &word) in pattern.iter().enumerate() {
        let (start, bit) = bitmap_row(store, row);
        let bytes = (bit as usize + 32).div_ceil(8);
        for b in 0..bytes {
            // Whole bytes: Mesa clears the partial first and last bytes before setting their pixels.
            let mut v = 0u8;
            for k in 0..8u32 {
                let pos = b as u32 * 8 + k;
                if pos < bit || pos >= bit + 32 {
                    continue;
                }
                let x = pos - bit;
                if word >> (31 - x) & 1 != 0 {
                    v |= if store.lsb_first { 1 << k } else { 0x80 >> k };
                }
            }
            // SAFETY: the caller provides room for the bitmap's bytes.
            unsafe { p.add(start + b).write(v) };
        }
    }
}

/// glMap1's map from its arguments: Mesa's checks in Mesa's order (`check_map1`), then the `order` control points
/// read `stride` values apart and rounded to f32 (the double form's domain is rounded by the caller first).
///
/// # Safety
/// `points` must be null or hold `(order − 1)·stride + components` values when the checks pass.
pub unsafe fn map1_arg<T: Component>(
    target: GLenum,
    u1: f32,
    u2: f32,
    stride: GLint,
    order: GLint,
    points: *const T,
) -> Result<(MapKind, Map1), GlError> {
    let kind = check_map1(target, u1, u2, stride, order, !points.is_null())?;
    // SAFETY: the checks passed, so the caller provides every offset this reads.
    let read = |i: usize| unsafe { points.add(i).read_unaligned() }.plain() as f32;
    Ok((kind, Map1::from_fn(kind, u1, u2, stride as usize, order as u32, read)))
}

/// glMap2's map from its arguments: `check_map2`, then the `uorder` × `vorder` control points, point (i, j) at
/// `i·ustride + j·vstride`, rounded to f32.
///
/// # Safety
/// `points` must be null or hold `(uorder − 1)·ustride + (vorder − 1)·vstride + components` values when the
/// checks pass.
pub unsafe fn map2_arg<T: Component>(
    target: GLenum,
    domain: [f32; 4],
    strides: [GLint; 2],
    orders: [GLint; 2],
    points: *const T,
) -> Result<(MapKind, Map2), GlError> {
    let kind = check_map2(target, domain, strides, orders, !points.is_null())?;
    // SAFETY: the checks passed, so the caller provides every offset this reads.
    let read = |i: usize| unsafe { points.add(i).read_unaligned() }.plain() as f32;
    let (s, o) = (strides.map(|s| s as usize), orders.map(|o| o as u32));
    Ok((kind, Map2::from_fn(kind, domain, s, o, read)))
}

/// glEvalCoord's coordinates: one (u) or two (u, v), rounded to f32.
#[inline(always)]
pub fn eval_coord<T: Component, const N: usize>(v: [T; N]) -> Coord {
    if N == 1 { Coord::U(v[0].plain() as f32) } else { Coord::Uv(v[0].plain() as f32, v[1].plain() as f32) }
}

/// glEvalMesh's mode: GL_POINT, GL_LINE, and for glEvalMesh2 GL_FILL; GL_INVALID_ENUM otherwise.
pub fn mesh_mode(mode: GLenum, fill: bool) -> Result<PolygonMode, GlError> {
    match PolygonMode::try_from(mode)? {
        PolygonMode::Fill if !fill => Err(GlError::InvalidEnum),
        m => Ok(m),
    }
}
