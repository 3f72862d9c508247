//! glGet (GL 1.5 §6.1.2): every piece of state a GL 1.x program may ask for, with GL's conversion rules for
//! glGetBooleanv, glGetIntegerv, glGetFloatv and glGetDoublev.

use crate::enums::*;
use crate::error::GlError;
use crate::state::lighting::MAX_LIGHTS;
use crate::state::{Capability, Face, MatrixMode, State, attrib, matrix};

/// How a value converts between the four glGet types.
///
/// ```
/// # use softgl::enums::{GL_DEPTH_RANGE, GL_POINT_SIZE, GL_VIEWPORT};
/// # use softgl::query::Kind;
/// # use softgl::{Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// assert_eq!(ctx.get(GL_VIEWPORT).unwrap().kind, Kind::Int);
/// assert_eq!(ctx.get(GL_POINT_SIZE).unwrap().kind, Kind::Float);
/// let range = ctx.get(GL_DEPTH_RANGE).unwrap();
/// assert_eq!(range.kind, Kind::Normalized);
/// assert_eq!(range.integers().collect::<Vec<_>>(), vec![0, i32::MAX]); // 1.0 maps to the largest integer
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A boolean: 0 or 1.
    Bool,
    /// An integer or enum.
    Int,
    /// A float; to integer it rounds half away from zero (Mesa's IROUND).
    Float,
    /// A normalized value (colour, depth range); to integer it maps [-1, 1] linearly onto the integer range
    /// (Mesa's FLOAT_TO_INT: trunc(v * (2^31 - 1))).
    Normalized,
    /// A float that glGetLightiv converts to integer by truncation, as Mesa's C cast does.
    Truncated,
}

/// A queried value: up to 16 numbers of one kind.
///
/// ```
/// # use softgl::{Context, ContextConfig, enums::GL_COLOR_WRITEMASK};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.color_mask([true, false, true, false]).unwrap();
/// let v = ctx.get(GL_COLOR_WRITEMASK).unwrap();
/// assert_eq!(v.booleans().collect::<Vec<_>>(), vec![true, false, true, false]);
/// assert_eq!(v.integers().collect::<Vec<_>>(), vec![1, 0, 1, 0]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Value {
    /// The conversion kind.
    pub kind: Kind,
    data: [f64; 16],
    len: usize,
}

impl Value {
    pub(crate) fn new(kind: Kind, v: &[f64]) -> Value {
        let mut data = [0.0; 16];
        data[..v.len()].copy_from_slice(v);
        Value { kind, data, len: v.len() }
    }

    /// The numbers as stored.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, enums::GL_DEPTH_RANGE};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.depth_range(0.25, 0.5).unwrap();
    /// assert_eq!(ctx.get(GL_DEPTH_RANGE).unwrap().raw(), &[0.25, 0.5]);
    /// ```
    pub fn raw(&self) -> &[f64] {
        &self.data[..self.len]
    }

    /// As glGetBooleanv: non-zero is true.
    ///
    /// ```
    /// # use softgl::{Capability, Context, ContextConfig, enums::{GL_DEPTH_TEST, GL_LINE_WIDTH}};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.get(GL_DEPTH_TEST).unwrap().booleans().next(), Some(false));
    /// ctx.set_enabled(Capability::DepthTest, true).unwrap();
    /// assert_eq!(ctx.get(GL_DEPTH_TEST).unwrap().booleans().next(), Some(true));
    /// assert_eq!(ctx.get(GL_LINE_WIDTH).unwrap().booleans().next(), Some(true)); // 1.0 is non-zero
    /// ```
    pub fn booleans(&self) -> impl Iterator<Item = bool> + '_ {
        self.raw().iter().map(|&v| v != 0.0)
    }

    /// As glGetIntegerv.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Context, ContextConfig, enums::{GL_COLOR_CLEAR_VALUE, GL_POINT_SIZE}};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.point_size(2.5).unwrap();
    /// assert_eq!(ctx.get(GL_POINT_SIZE).unwrap().integers().next(), Some(3)); // half away from zero
    /// ctx.clear_color(Vec4::new(0.5, 1.0, 0.0, 0.0)).unwrap();
    /// let c: Vec<i32> = ctx.get(GL_COLOR_CLEAR_VALUE).unwrap().integers().collect();
    /// assert_eq!(c, vec![1073741823, 2147483647, 0, 0]); // normalized: trunc(v * (2^31 - 1))
    /// ```
    pub fn integers(&self) -> impl Iterator<Item = i32> + '_ {
        self.raw().iter().map(move |&v| match self.kind {
            Kind::Bool | Kind::Int => v as i32,
            Kind::Float => {
                let f = v as f32;
                (if f >= 0.0 { f + 0.5 } else { f - 0.5 }) as i32
            }
            Kind::Normalized => (v * 2147483647.0) as i32,
            Kind::Truncated => v as f32 as i32,
        })
    }

    /// As glGetFloatv.
    ///
    /// ```
    /// # use glam::Vec3;
    /// # use softgl::{Context, ContextConfig, enums::GL_MODELVIEW_MATRIX};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.translate(Vec3::new(0.0, 0.0, -5.0)).unwrap();
    /// let m: Vec<f32> = ctx.get(GL_MODELVIEW_MATRIX).unwrap().floats().collect();
    /// assert_eq!((m.len(), m[14], m[15]), (16, -5.0, 1.0));
    /// ```
    pub fn floats(&self) -> impl Iterator<Item = f32> + '_ {
        self.raw().iter().map(|&v| v as f32)
    }

    /// As glGetDoublev.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, enums::GL_DEPTH_CLEAR_VALUE};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.clear_depth(0.1).unwrap();
    /// // glClearDepth keeps the double: 0.1 is not rounded to f32.
    /// assert_eq!(ctx.get(GL_DEPTH_CLEAR_VALUE).unwrap().doubles().next(), Some(0.1));
    /// ```
    pub fn doubles(&self) -> impl Iterator<Item = f64> + '_ {
        self.raw().iter().copied()
    }
}

fn b(v: bool) -> f64 {
    if v { 1.0 } else { 0.0 }
}

/// What glGet reads besides the raw state: facts of the context's framebuffer and display lists, which are
/// not state of an attribute group.
#[derive(Clone, Copy, Debug)]
pub struct Source<'a> {
    /// The raw state.
    pub state: &'a State,
    /// GL_DEPTH_BITS.
    pub depth_bits: u32,
    /// GL_STENCIL_BITS.
    pub stencil_bits: u32,
    /// GL_ACCUM_RED_BITS (and green, blue, alpha).
    pub accum_bits: u32,
    /// GL_LIST_INDEX.
    pub list_index: u32,
    /// GL_LIST_MODE.
    pub list_mode: u32,
}

/// glGet of the vertex array state (GL 1.5 table 6.6: each array's size, type, stride and buffer binding; the
/// client active unit, the buffer bindings, glLockArraysEXT's range); None for another pname.
fn array_value(s: &State, pname: u32) -> Option<Value> {
    use crate::state::arrays::{ArrayKind, MAX_ELEMENTS};
    let a = &s.arrays;
    let int = |v: f64| Some(Value::new(Kind::Int, &[v]));
    // (kind, its SIZE, TYPE, STRIDE and BUFFER_BINDING pnames; 0 where it has none).
    let rows = [
        (
            ArrayKind::Vertex,
            GL_VERTEX_ARRAY_SIZE,
            GL_VERTEX_ARRAY_TYPE,
            GL_VERTEX_ARRAY_STRIDE,
            GL_VERTEX_ARRAY_BUFFER_BINDING,
        ),
        (ArrayKind::Normal, 0, GL_NORMAL_ARRAY_TYPE, GL_NORMAL_ARRAY_STRIDE, GL_NORMAL_ARRAY_BUFFER_BINDING),
        (
            ArrayKind::Color,
            GL_COLOR_ARRAY_SIZE,
            GL_COLOR_ARRAY_TYPE,
            GL_COLOR_ARRAY_STRIDE,
            GL_COLOR_ARRAY_BUFFER_BINDING,
        ),
        (
            ArrayKind::SecondaryColor,
            GL_SECONDARY_COLOR_ARRAY_SIZE,
            GL_SECONDARY_COLOR_ARRAY_TYPE,
            GL_SECONDARY_COLOR_ARRAY_STRIDE,
            GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING,
        ),
        (ArrayKind::FogCoord, 0, GL_FOG_COORD_ARRAY_TYPE, GL_FOG_COORD_ARRAY_STRIDE, GL_FOG_COORD_ARRAY_BUFFER_BINDING),
        (ArrayKind::Index, 0, GL_INDEX_ARRAY_TYPE, GL_INDEX_ARRAY_STRIDE, GL_INDEX_ARRAY_BUFFER_BINDING),
        (ArrayKind::EdgeFlag, 0, 0, GL_EDGE_FLAG_ARRAY_STRIDE, GL_EDGE_FLAG_ARRAY_BUFFER_BINDING),
        (
            ArrayKind::TexCoord(a.client_active_texture),
            GL_TEXTURE_COORD_ARRAY_SIZE,
            GL_TEXTURE_COORD_ARRAY_TYPE,
            GL_TEXTURE_COORD_ARRAY_STRIDE,
            GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING,
        ),
    ];
    for (kind, size, ty, stride, binding) in rows {
        let p = a.get(kind);
        match pname {
            0 => return None,
            _ if pname == size => return int(if p.bgra { GL_BGRA as f64 } else { p.size as f64 }),
            _ if pname == ty => return int(u32::from(p.ty) as f64),
            _ if pname == stride => return int(p.stride as f64),
            _ if pname == binding => return int(p.buffer as f64),
            _ => {}
        }
    }
    match pname {
        GL_CLIENT_ACTIVE_TEXTURE => int((GL_TEXTURE0 + a.client_active_texture as u32) as f64),
        GL_ARRAY_BUFFER_BINDING => int(a.array_buffer as f64),
        GL_ELEMENT_ARRAY_BUFFER_BINDING => int(a.element_array_buffer as f64),
        GL_MAX_ELEMENTS_VERTICES | GL_MAX_ELEMENTS_INDICES => int(MAX_ELEMENTS as f64),
        GL_ARRAY_ELEMENT_LOCK_FIRST_EXT => int(s.array_lock.map_or(0, |l| l.0) as f64),
        GL_ARRAY_ELEMENT_LOCK_COUNT_EXT => int(s.array_lock.map_or(0, |l| l.1) as f64),
        // EXT_vertex_array's counts: 0 whatever gl*PointerEXT was given, as Mesa 22 answers them.
        GL_VERTEX_ARRAY_COUNT_EXT
        | GL_NORMAL_ARRAY_COUNT_EXT
        | GL_COLOR_ARRAY_COUNT_EXT
        | GL_INDEX_ARRAY_COUNT_EXT
        | GL_TEXTURE_COORD_ARRAY_COUNT_EXT
        | GL_EDGE_FLAG_ARRAY_COUNT_EXT => int(0.0),
        _ => None,
    }
}

/// The value of `pname`.
pub(crate) fn get(src: Source, pname: u32) -> Result<Value, GlError> {
    use Kind::*;
    let s = src.state;
    let int = |v: &[f64]| Ok(Value::new(Int, v));
    let float = |v: &[f64]| Ok(Value::new(Float, v));
    let boolean = |v: bool| Ok(Value::new(Bool, &[b(v)]));
    let mat = |mode: MatrixMode| {
        // Under Precision::Double the f64 matrix is the state (glGetDoublev returns it unrounded).
        let stack = s.matrices.stack(mode, s.texture.active);
        let m: Vec<f64> = match stack.top64() {
            Some(m) => m.to_cols_array().to_vec(),
            None => stack.top().to_cols_array().iter().map(|&v| v as f64).collect(),
        };
        Ok(Value::new(Float, &m))
    };
    let e = |v: u32| v as f64;
    // glGet of every capability (GL_DEPTH_TEST, GL_LIGHT3, ...) comes from the capability table in `state/mod.rs`.
    if let Some(on) = Capability::try_from(pname).ok().and_then(|cap| s.is_enabled(cap)) {
        return boolean(on);
    }
    if let Some(v) = array_value(s, pname) {
        return Ok(v);
    }
    match pname {
        GL_MATRIX_MODE => int(&[e(s.transform.matrix_mode.into())]),
        GL_MODELVIEW_MATRIX => mat(MatrixMode::ModelView),
        GL_PROJECTION_MATRIX => mat(MatrixMode::Projection),
        GL_TEXTURE_MATRIX if !s.texture.fixed_function() => Err(GlError::InvalidOperation),
        GL_TEXTURE_MATRIX => mat(MatrixMode::Texture),
        GL_MODELVIEW_STACK_DEPTH => int(&[s.matrices.modelview.depth() as f64]),
        GL_PROJECTION_STACK_DEPTH => int(&[s.matrices.projection.depth() as f64]),
        GL_TEXTURE_STACK_DEPTH if !s.texture.fixed_function() => Err(GlError::InvalidOperation),
        GL_TEXTURE_STACK_DEPTH => int(&[s.matrices.texture[s.texture.active].depth() as f64]),
        GL_MAX_MODELVIEW_STACK_DEPTH => int(&[matrix::MAX_MODELVIEW_DEPTH as f64]),
        GL_MAX_PROJECTION_STACK_DEPTH => int(&[matrix::MAX_PROJECTION_DEPTH as f64]),
        GL_MAX_TEXTURE_STACK_DEPTH => int(&[matrix::MAX_TEXTURE_DEPTH as f64]),
        GL_VIEWPORT => {
            let v = s.viewport.viewport;
            int(&[v.x as f64, v.y as f64, v.width as f64, v.height as f64])
        }
        GL_MAX_VIEWPORT_DIMS => int(&[16384.0, 16384.0]),
        GL_DEPTH_RANGE => Ok(Value::new(Normalized, &s.viewport.depth_range.map(|v| v as f64))),
        GL_SCISSOR_BOX => {
            let v = s.scissor.scissor_box;
            int(&[v.x as f64, v.y as f64, v.width as f64, v.height as f64])
        }
        GL_COLOR_CLEAR_VALUE => Ok(Value::new(Normalized, &s.color_buffer.clear_value.to_array().map(|v| v as f64))),
        GL_DEPTH_CLEAR_VALUE => Ok(Value::new(Normalized, &[s.depth.clear_value])),
        GL_DEPTH_FUNC => int(&[e(s.depth.func.into())]),
        GL_DEPTH_WRITEMASK => boolean(s.depth.writemask),
        GL_COLOR_WRITEMASK => Ok(Value::new(Bool, &s.color_buffer.writemask.map(b))),
        GL_ALPHA_TEST_FUNC => int(&[e(s.color_buffer.alpha_func.into())]),
        GL_ALPHA_TEST_REF => Ok(Value::new(Normalized, &[s.color_buffer.alpha_ref as f64])),
        GL_BLEND_SRC | GL_BLEND_SRC_RGB => int(&[e(s.color_buffer.blend_func[0].into())]),
        GL_BLEND_DST | GL_BLEND_DST_RGB => int(&[e(s.color_buffer.blend_func[1].into())]),
        GL_BLEND_SRC_ALPHA => int(&[e(s.color_buffer.blend_func[2].into())]),
        GL_BLEND_DST_ALPHA => int(&[e(s.color_buffer.blend_func[3].into())]),
        GL_BLEND_EQUATION => int(&[e(s.color_buffer.blend_equation[0].into())]),
        GL_BLEND_EQUATION_ALPHA => int(&[e(s.color_buffer.blend_equation[1].into())]),
        GL_BLEND_COLOR => Ok(Value::new(Normalized, &s.color_buffer.blend_color.to_array().map(|v| v as f64))),
        GL_LOGIC_OP_MODE => int(&[e(s.color_buffer.logic_op.into())]),
        GL_CULL_FACE_MODE => int(&[e(s.polygon.cull_face_mode.into())]),
        GL_FRONT_FACE => int(&[e(s.polygon.front_face.into())]),
        GL_SHADE_MODEL => int(&[e(s.lighting.shade_model.into())]),
        GL_POLYGON_MODE => int(&[e(s.polygon.polygon_mode[0].into()), e(s.polygon.polygon_mode[1].into())]),
        GL_POINT_SIZE => float(&[s.point.size as f64]),
        GL_LINE_WIDTH => float(&[s.line.width as f64]),
        GL_POINT_SIZE_RANGE | GL_LINE_WIDTH_RANGE | GL_ALIASED_POINT_SIZE_RANGE | GL_ALIASED_LINE_WIDTH_RANGE => {
            float(&[1.0, crate::state::MAX_POINT_LINE_SIZE as f64])
        }
        GL_POINT_SIZE_GRANULARITY | GL_LINE_WIDTH_GRANULARITY => float(&[0.1f32 as f64]),
        GL_POINT_SIZE_MIN => float(&[s.point.size_min as f64]),
        GL_POINT_SIZE_MAX => float(&[s.point.size_max as f64]),
        GL_POINT_FADE_THRESHOLD_SIZE => float(&[s.point.fade_threshold as f64]),
        GL_POINT_DISTANCE_ATTENUATION => float(&s.point.distance_attenuation.map(|v| v as f64)),
        GL_POLYGON_OFFSET_FACTOR => float(&[s.polygon.offset_factor as f64]),
        GL_POLYGON_OFFSET_UNITS => float(&[s.polygon.offset_units as f64]),
        GL_LINE_STIPPLE_PATTERN => int(&[s.line.stipple_pattern as f64]),
        GL_LINE_STIPPLE_REPEAT => int(&[s.line.stipple_repeat as f64]),
        GL_PERSPECTIVE_CORRECTION_HINT => int(&[e(s.hint.perspective_correction.into())]),
        GL_POINT_SMOOTH_HINT => int(&[e(s.hint.point_smooth.into())]),
        GL_LINE_SMOOTH_HINT => int(&[e(s.hint.line_smooth.into())]),
        GL_POLYGON_SMOOTH_HINT => int(&[e(s.hint.polygon_smooth.into())]),
        GL_FOG_HINT => int(&[e(s.hint.fog.into())]),
        GL_FOG_MODE => int(&[e(s.fog.mode.into())]),
        GL_FOG_DENSITY => float(&[s.fog.density as f64]),
        GL_FOG_START => float(&[s.fog.start as f64]),
        GL_FOG_END => float(&[s.fog.end as f64]),
        GL_FOG_INDEX => float(&[s.fog.index as f64]),
        GL_FOG_COLOR => Ok(Value::new(Normalized, &s.fog.color.to_array().map(|v| v as f64))),
        GL_FOG_COORD_SRC => int(&[e(if s.fog.coord_src_is_coord { GL_FOG_COORD } else { GL_FRAGMENT_DEPTH })]),
        GL_PHONG_HINT_WIN => int(&[e(s.hint.phong.into())]),
        GL_CURRENT_COLOR => Ok(Value::new(Normalized, &s.current.color.to_array().map(|v| v as f64))),
        GL_CURRENT_NORMAL => Ok(Value::new(Normalized, &s.current.normal.to_array().map(|v| v as f64))),
        GL_PACK_ALIGNMENT => int(&[s.pixel_store.pack.alignment as f64]),
        GL_PACK_ROW_LENGTH => int(&[s.pixel_store.pack.row_length as f64]),
        GL_PACK_SKIP_PIXELS => int(&[s.pixel_store.pack.skip_pixels as f64]),
        GL_PACK_SKIP_ROWS => int(&[s.pixel_store.pack.skip_rows as f64]),
        GL_PACK_SWAP_BYTES => boolean(s.pixel_store.pack.swap_bytes),
        GL_PACK_LSB_FIRST => boolean(s.pixel_store.pack.lsb_first),
        GL_UNPACK_ALIGNMENT => int(&[s.pixel_store.unpack.alignment as f64]),
        GL_UNPACK_ROW_LENGTH => int(&[s.pixel_store.unpack.row_length as f64]),
        GL_UNPACK_SKIP_PIXELS => int(&[s.pixel_store.unpack.skip_pixels as f64]),
        GL_UNPACK_SKIP_ROWS => int(&[s.pixel_store.unpack.skip_rows as f64]),
        GL_UNPACK_SWAP_BYTES => boolean(s.pixel_store.unpack.swap_bytes),
        GL_UNPACK_LSB_FIRST => boolean(s.pixel_store.unpack.lsb_first),
        GL_PACK_IMAGE_HEIGHT => int(&[s.pixel_store.pack.image_height as f64]),
        GL_PACK_SKIP_IMAGES => int(&[s.pixel_store.pack.skip_images as f64]),
        GL_UNPACK_IMAGE_HEIGHT => int(&[s.pixel_store.unpack.image_height as f64]),
        GL_UNPACK_SKIP_IMAGES => int(&[s.pixel_store.unpack.skip_images as f64]),
        GL_TEXTURE_BINDING_1D | GL_TEXTURE_BINDING_2D | GL_TEXTURE_BINDING_3D | GL_TEXTURE_BINDING_CUBE_MAP => {
            let t = match pname {
                GL_TEXTURE_BINDING_1D => crate::state::texture::Target::Tex1D,
                GL_TEXTURE_BINDING_2D => crate::state::texture::Target::Tex2D,
                GL_TEXTURE_BINDING_3D => crate::state::texture::Target::Tex3D,
                _ => crate::state::texture::Target::Cube,
            };
            int(&[s.texture.unit().bound[t.index()] as f64])
        }
        GL_MAX_TEXTURE_SIZE | GL_MAX_CUBE_MAP_TEXTURE_SIZE => int(&[crate::teximage::MAX_TEXTURE_SIZE as f64]),
        GL_MAX_3D_TEXTURE_SIZE => int(&[crate::teximage::MAX_3D_TEXTURE_SIZE as f64]),
        GL_MAX_LIGHTS => int(&[MAX_LIGHTS as f64]),
        GL_MAX_CLIP_PLANES => int(&[crate::state::MAX_CLIP_PLANES as f64]),
        GL_COLOR_MATERIAL_FACE => int(&[e(s.lighting.color_material.face.into())]),
        GL_COLOR_MATERIAL_PARAMETER => int(&[e(s.lighting.color_material.mode.into())]),
        GL_LIGHT_MODEL_AMBIENT => Ok(Value::new(Normalized, &s.lighting.model.ambient.to_array().map(|v| v as f64))),
        GL_LIGHT_MODEL_LOCAL_VIEWER => boolean(s.lighting.model.local_viewer),
        GL_LIGHT_MODEL_TWO_SIDE => boolean(s.lighting.model.two_side),
        GL_LIGHT_MODEL_COLOR_CONTROL => {
            int(&[e(if s.lighting.model.separate_specular { GL_SEPARATE_SPECULAR_COLOR } else { GL_SINGLE_COLOR })])
        }
        GL_ATTRIB_STACK_DEPTH => int(&[s.attrib_stack.len() as f64]),
        GL_MAX_ATTRIB_STACK_DEPTH => int(&[attrib::MAX_ATTRIB_STACK_DEPTH as f64]),
        GL_CLIENT_ATTRIB_STACK_DEPTH => int(&[s.client_attrib_stack.len() as f64]),
        GL_MAX_CLIENT_ATTRIB_STACK_DEPTH => int(&[attrib::MAX_CLIENT_ATTRIB_STACK_DEPTH as f64]),
        GL_RED_BITS | GL_GREEN_BITS | GL_BLUE_BITS | GL_ALPHA_BITS => int(&[8.0]),
        GL_DEPTH_BITS => int(&[src.depth_bits as f64]),
        GL_STENCIL_BITS => int(&[src.stencil_bits as f64]),
        GL_ACCUM_RED_BITS | GL_ACCUM_GREEN_BITS | GL_ACCUM_BLUE_BITS | GL_ACCUM_ALPHA_BITS => {
            int(&[src.accum_bits as f64])
        }
        GL_INDEX_BITS | GL_AUX_BUFFERS => int(&[0.0]),
        GL_STENCIL_FUNC => int(&[e(s.stencil.func.into())]),
        // The reference clamped to the buffer's range, the masks as stored (Mesa's TYPE_UINT: glGetIntegerv
        // saturates 0xFFFFFFFF to INT_MAX, as `Int`'s conversion does).
        GL_STENCIL_REF => int(&[s.stencil.reference_for(src.stencil_bits) as f64]),
        GL_STENCIL_VALUE_MASK => int(&[s.stencil.value_mask as f64]),
        GL_STENCIL_WRITEMASK => int(&[s.stencil.writemask as f64]),
        GL_STENCIL_FAIL => int(&[e(s.stencil.fail.into())]),
        GL_STENCIL_PASS_DEPTH_FAIL => int(&[e(s.stencil.depth_fail.into())]),
        GL_STENCIL_PASS_DEPTH_PASS => int(&[e(s.stencil.depth_pass.into())]),
        GL_STENCIL_CLEAR_VALUE => int(&[s.stencil.clear_value as f64]),
        GL_ACCUM_CLEAR_VALUE => Ok(Value::new(Normalized, &s.accum.clear_value.to_array().map(|v| v as f64))),
        GL_DRAW_BUFFER => int(&[e(s.color_buffer.draw_buffer.into())]),
        GL_READ_BUFFER => int(&[e(s.pixel_mode.read_buffer.into())]),
        GL_INDEX_CLEAR_VALUE => int(&[s.color_buffer.clear_index as f64]),
        // Mesa returns the unsigned mask through a signed cast (all ones: -1).
        GL_INDEX_WRITEMASK => int(&[s.color_buffer.index_writemask as i32 as f64]),
        GL_SUBPIXEL_BITS => int(&[crate::pipeline::SUBPIXEL_BITS as f64]),
        GL_RGBA_MODE => boolean(true),
        GL_INDEX_MODE | GL_DOUBLEBUFFER | GL_STEREO => boolean(false),
        GL_EDGE_FLAG => boolean(s.current.edge_flag),
        // The active unit's (GL_INVALID_OPERATION past the fixed-function units, as Mesa).
        GL_CURRENT_TEXTURE_COORDS if !s.texture.fixed_function() => Err(GlError::InvalidOperation),
        GL_CURRENT_TEXTURE_COORDS => float(&s.current.tex_coords[s.texture.active].to_array().map(|v| v as f64)),
        GL_ACTIVE_TEXTURE => int(&[(GL_TEXTURE0 as usize + s.texture.active) as f64]),
        GL_MAX_TEXTURE_COORDS => int(&[crate::state::MAX_TEXTURE_COORDS as f64]),
        GL_MAX_TEXTURE_IMAGE_UNITS => int(&[32.0]),
        GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS => int(&[crate::state::texture::MAX_COMBINED_TEXTURE_UNITS as f64]),
        GL_CURRENT_SECONDARY_COLOR => {
            Ok(Value::new(Normalized, &s.current.secondary_color.to_array().map(|v| v as f64)))
        }
        GL_CURRENT_FOG_COORD => float(&[s.current.fog_coord as f64]),
        GL_CURRENT_INDEX => float(&[s.current.index as f64]),
        GL_MAP_COLOR => boolean(s.pixel_mode.map_color),
        GL_MAP_STENCIL => boolean(s.pixel_mode.map_stencil),
        GL_INDEX_SHIFT => int(&[s.pixel_mode.index_shift as f64]),
        GL_INDEX_OFFSET => int(&[s.pixel_mode.index_offset as f64]),
        GL_RED_SCALE | GL_GREEN_SCALE | GL_BLUE_SCALE | GL_ALPHA_SCALE => {
            let k = [GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE].iter().position(|&e| e == pname);
            float(&[s.pixel_mode.scale[k.unwrap_or(0)] as f64])
        }
        GL_RED_BIAS | GL_GREEN_BIAS | GL_BLUE_BIAS | GL_ALPHA_BIAS => {
            let k = [GL_RED_BIAS, GL_GREEN_BIAS, GL_BLUE_BIAS, GL_ALPHA_BIAS].iter().position(|&e| e == pname);
            float(&[s.pixel_mode.bias[k.unwrap_or(0)] as f64])
        }
        GL_DEPTH_SCALE => float(&[s.pixel_mode.depth_scale as f64]),
        GL_DEPTH_BIAS => float(&[s.pixel_mode.depth_bias as f64]),
        GL_ZOOM_X => float(&[s.pixel_mode.zoom[0] as f64]),
        GL_ZOOM_Y => float(&[s.pixel_mode.zoom[1] as f64]),
        GL_MAX_PIXEL_MAP_TABLE => int(&[crate::state::MAX_PIXEL_MAP_TABLE as f64]),
        GL_PIXEL_MAP_I_TO_I_SIZE..=GL_PIXEL_MAP_A_TO_A_SIZE => {
            int(&[s.pixel_maps.maps[(pname - GL_PIXEL_MAP_I_TO_I_SIZE) as usize].len() as f64])
        }
        GL_CURRENT_RASTER_POSITION => float(&s.current.raster.position.to_array().map(|v| v as f64)),
        GL_CURRENT_RASTER_POSITION_VALID => boolean(s.current.raster.valid),
        GL_CURRENT_RASTER_COLOR => Ok(Value::new(Normalized, &s.current.raster.color.to_array().map(|v| v as f64))),
        GL_CURRENT_RASTER_SECONDARY_COLOR => {
            Ok(Value::new(Normalized, &s.current.raster.secondary.to_array().map(|v| v as f64)))
        }
        GL_CURRENT_RASTER_TEXTURE_COORDS if !s.texture.fixed_function() => Err(GlError::InvalidOperation),
        GL_CURRENT_RASTER_TEXTURE_COORDS => {
            float(&s.current.raster.tex_coords[s.texture.active].to_array().map(|v| v as f64))
        }
        GL_CURRENT_RASTER_DISTANCE => float(&[s.current.raster.distance as f64]),
        GL_CURRENT_RASTER_INDEX => float(&[s.current.raster.index as f64]),
        GL_MAX_TEXTURE_UNITS => int(&[crate::state::MAX_TEXTURE_COORDS as f64]),
        GL_LIST_INDEX => int(&[src.list_index as f64]),
        GL_LIST_MODE => int(&[e(src.list_mode)]),
        // Mesa returns the unsigned base through a signed cast.
        GL_LIST_BASE => int(&[s.list.base as i32 as f64]),
        GL_MAX_LIST_NESTING => int(&[crate::state::MAX_LIST_NESTING as f64]),
        GL_MAX_EVAL_ORDER => int(&[crate::state::eval::MAX_EVAL_ORDER as f64]),
        GL_MAP1_GRID_DOMAIN => float(&[s.eval.grid1.u1 as f64, s.eval.grid1.u2 as f64]),
        GL_MAP1_GRID_SEGMENTS => int(&[s.eval.grid1.un as f64]),
        GL_MAP2_GRID_DOMAIN => {
            let g = s.eval.grid2;
            float(&[g.u1, g.u2, g.v1, g.v2].map(|v| v as f64))
        }
        GL_MAP2_GRID_SEGMENTS => int(&[s.eval.grid2.un as f64, s.eval.grid2.vn as f64]),
        _ => Err(GlError::InvalidEnum),
    }
}

/// glGetLight's value of `pname` for light `light`.
pub(crate) fn light(s: &State, light: usize, pname: u32) -> Result<Value, GlError> {
    use Kind::*;
    let l = s.lighting.lights.get(light).ok_or(GlError::InvalidEnum)?;
    let color = |v: glam::Vec4| Ok(Value::new(Normalized, &v.to_array().map(|x| x as f64)));
    let t = |v: &[f32]| Ok(Value::new(Truncated, &v.iter().map(|&x| x as f64).collect::<Vec<_>>()));
    match pname {
        GL_AMBIENT => color(l.ambient),
        GL_DIFFUSE => color(l.diffuse),
        GL_SPECULAR => color(l.specular),
        GL_POSITION => t(&l.position.to_array()),
        GL_SPOT_DIRECTION => t(&l.spot_direction.to_array()),
        GL_SPOT_EXPONENT => t(&[l.spot_exponent]),
        GL_SPOT_CUTOFF => t(&[l.spot_cutoff]),
        GL_CONSTANT_ATTENUATION => t(&[l.attenuation[0]]),
        GL_LINEAR_ATTENUATION => t(&[l.attenuation[1]]),
        GL_QUADRATIC_ATTENUATION => t(&[l.attenuation[2]]),
        _ => Err(GlError::InvalidEnum),
    }
}

/// glGetMaterial's value of `pname` for `face`.
pub(crate) fn material(s: &State, face: Face, pname: u32) -> Result<Value, GlError> {
    use Kind::*;
    let m = match face {
        Face::Front => &s.lighting.materials[0],
        Face::Back => &s.lighting.materials[1],
        Face::FrontAndBack => return Err(GlError::InvalidEnum),
    };
    let color = |v: glam::Vec4| Ok(Value::new(Normalized, &v.to_array().map(|x| x as f64)));
    match pname {
        GL_AMBIENT => color(m.ambient),
        GL_DIFFUSE => color(m.diffuse),
        GL_SPECULAR => color(m.specular),
        GL_EMISSION => color(m.emission),
        GL_SHININESS => Ok(Value::new(Float, &[m.shininess as f64])),
        _ => Err(GlError::InvalidEnum),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::ContextConfig;
    use crate::context::Context;

    #[test]
    fn conversions_follow_mesa() {
        let v = Value::new(Kind::Normalized, &[0.5, 1.0, -1.0, 0.0]);
        assert_eq!(v.integers().collect::<Vec<_>>(), vec![1073741823, 2147483647, -2147483647, 0]);
        let v = Value::new(Kind::Float, &[12.5, -12.5, 0.49]);
        assert_eq!(v.integers().collect::<Vec<_>>(), vec![13, -13, 0]);
        assert_eq!(v.booleans().collect::<Vec<_>>(), vec![true, true, true]);
    }

    #[test]
    fn viewport_follows_first_size() {
        let mut c = Context::with_size(ContextConfig::default(), 40, 30);
        let v = c.get(GL_VIEWPORT).unwrap();
        assert_eq!(v.integers().collect::<Vec<_>>(), vec![0, 0, 40, 30]);
        assert_eq!(c.get(0xFFFF), Err(GlError::InvalidEnum));
        assert_eq!(c.get_error(), Some(GlError::InvalidEnum));
        assert_eq!(c.get_error(), None);
    }
}
