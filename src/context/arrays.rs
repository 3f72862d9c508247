//! Vertex arrays (GL 1.5 §2.8) on `Context`: the gl*Pointer commands, glEnableClientState, glClientActiveTexture,
//! glInterleavedArrays, glArrayElement, glDrawArrays, glDrawElements, glDrawRangeElements, glMultiDrawArrays,
//! glMultiDrawElements, glGetPointerv and GL_EXT_compiled_vertex_array's glLockArraysEXT / glUnlockArraysEXT,
//! with Mesa's errors in Mesa's order.
//!
//! The arrays are read when a draw needs them: from a buffer object's bytes (`buffers.rs`) when the pointer was
//! given with a buffer bound, otherwise from the program's memory through a `ClientMemory` (the C boundary's reads
//! the program's address space; the safe API's reads a byte slice). An array that cannot be read there (a null or
//! first-page address with no buffer, a range past a buffer's end) makes the draw a no-op, where Mesa would read
//! out of bounds.
//!
//! Drawing: the elements become the same vertex records glBegin/glVertex makes (`pipeline::Vertex`), with the
//! current values for disabled arrays, and go through the same batches. glDrawElements gathers the vertices an
//! index chunk refers to (the index range, or each distinct index once when the range is sparse) so that each is
//! transformed and lit once however often it is referenced (the vertex cache), and the primitives index them.
//! Drawing changes no current value (as Mesa); glArrayElement sets them as the attribute commands would. While a
//! display list is compiled, every array command that draws is compiled as the glBegin, attribute, glVertex and
//! glEnd commands of its elements, read at compile time (Mesa's vbo_save does the same).

use super::Context;
use super::draw::BATCH;
use crate::command::Command;
use crate::context::buffers::Buffers;
use crate::enums::*;
use crate::error::GlError;
use crate::framebuffer::ColorStorage;
use crate::pipeline::Vertex;
use crate::plan::Dirty;
use crate::state::arrays::{ArrayKind, ArrayPointer, ArrayType, ClientArrays, Interleaved};
use crate::state::{CurrentAttrib, MAX_TEXTURE_COORDS, Primitive};
use glam::{DVec4, Vec4};

/// The memory vertex array pointers and glDrawElements' index pointers point into when no buffer object holds
/// them.
pub trait ClientMemory {
    /// The `len` bytes `at` bytes past the pointer `base` (an array's pointer as the program gave it), or None when
    /// they cannot be read.
    fn bytes(&self, base: usize, at: usize, len: usize) -> Option<&[u8]>;
}

/// No client memory: only arrays in buffer objects can be drawn (every client pointer makes a draw a no-op).
#[derive(Clone, Copy, Debug, Default)]
pub struct NoClientMemory;

impl ClientMemory for NoClientMemory {
    fn bytes(&self, _: usize, _: usize, _: usize) -> Option<&[u8]> {
        None
    }
}

/// A byte slice as client memory: an array's pointer is an offset into it.
///
/// ```
/// # use softgl::context::arrays::{ClientMemory, SliceMemory};
/// let data = [1u8, 2, 3, 4];
/// assert_eq!(SliceMemory(&data).bytes(1, 0, 2), Some(&data[1..3]));
/// assert_eq!(SliceMemory(&data).bytes(1, 2, 2), None);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct SliceMemory<'a>(pub &'a [u8]);

impl ClientMemory for SliceMemory<'_> {
    fn bytes(&self, base: usize, at: usize, len: usize) -> Option<&[u8]> {
        let start = base.checked_add(at)?;
        self.0.get(start..start.checked_add(len)?)
    }
}

/// The element type of glDrawElements' indices.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IndexType {
    /// GL_UNSIGNED_BYTE
    UnsignedByte,
    /// GL_UNSIGNED_SHORT
    UnsignedShort,
    /// GL_UNSIGNED_INT
    UnsignedInt,
}

impl TryFrom<u32> for IndexType {
    type Error = GlError;
    fn try_from(v: u32) -> Result<Self, GlError> {
        match v {
            GL_UNSIGNED_BYTE => Ok(IndexType::UnsignedByte),
            GL_UNSIGNED_SHORT => Ok(IndexType::UnsignedShort),
            GL_UNSIGNED_INT => Ok(IndexType::UnsignedInt),
            _ => Err(GlError::InvalidEnum),
        }
    }
}

impl IndexType {
    /// Bytes per index.
    pub fn bytes(self) -> usize {
        match self {
            IndexType::UnsignedByte => 1,
            IndexType::UnsignedShort => 2,
            IndexType::UnsignedInt => 4,
        }
    }
}

/// One array ready to read for a draw: its bytes from element `lo` of the draw's range on.
#[derive(Clone, Copy)]
struct Fetch<'a> {
    bytes: &'a [u8],
    lo: usize,
    step: usize,
    ty: ArrayType,
    size: usize,
    unit: bool,
    bgra: bool,
}

/// A component of type `ty` at the start of `b`: its value as given (`plain`) and mapped as Table 2.9 maps
/// normalized integers (`unit`: unsigned c / (2ᵇ − 1), signed max(c / (2ᵇ⁻¹ − 1), −1), as gallium's UNORM and
/// SNORM vertex formats).
#[inline(always)]
fn component(b: &[u8], ty: ArrayType, unit: bool) -> f64 {
    macro_rules! read {
        ($t:ty) => {
            <$t>::from_ne_bytes(b[..std::mem::size_of::<$t>()].try_into().expect("sized"))
        };
    }
    match ty {
        ArrayType::Float => read!(f32) as f64,
        ArrayType::Double => read!(f64),
        ArrayType::HalfFloat => half_to_f32(read!(u16)) as f64,
        ArrayType::UnsignedByte if unit => (read!(u8) as f32 / 255.0) as f64,
        ArrayType::UnsignedByte => read!(u8) as f64,
        ArrayType::Byte if unit => (read!(i8) as f32 / 127.0).max(-1.0) as f64,
        ArrayType::Byte => read!(i8) as f64,
        ArrayType::UnsignedShort if unit => (read!(u16) as f32 / 65535.0) as f64,
        ArrayType::UnsignedShort => read!(u16) as f64,
        ArrayType::Short if unit => (read!(i16) as f32 / 32767.0).max(-1.0) as f64,
        ArrayType::Short => read!(i16) as f64,
        ArrayType::UnsignedInt if unit => (read!(u32) as f64 / 4294967295.0) as f32 as f64,
        ArrayType::UnsignedInt => read!(u32) as f64,
        ArrayType::Int if unit => ((read!(i32) as f64 / 2147483647.0) as f32).max(-1.0) as f64,
        ArrayType::Int => read!(i32) as f64,
        ArrayType::Int2101010Rev | ArrayType::UnsignedInt2101010Rev => packed(read!(u32), ty, unit)[0],
    }
}

/// The four components of a 2_10_10_10_REV word (x in the low 10 bits, w in the top 2): as given, or mapped as
/// llvmpipe's vertex fetch maps its R10G10B10A2 UNORM and SNORM formats (`unit`): unsigned c · (1/(2ᵇ − 1)),
/// signed max(c · (1/(2ᵇ⁻¹ − 1)), −1), products by the f32 reciprocal (measured bit for bit on Mesa 22's
/// feedback).
fn packed(word: u32, ty: ArrayType, unit: bool) -> [f64; 4] {
    let signed = ty == ArrayType::Int2101010Rev;
    let field = |shift: u32, bits: u32| -> f32 {
        let v = (word >> shift) & ((1 << bits) - 1);
        match (signed, unit) {
            // Sign extension: the field's top bit moved to bit 31, then shifted back arithmetically.
            (true, false) => (((v << (32 - bits)) as i32) >> (32 - bits)) as f32,
            (true, true) => {
                let c = ((v << (32 - bits)) as i32) >> (32 - bits);
                (c as f32 * (1.0 / ((1 << (bits - 1)) - 1) as f32)).max(-1.0)
            }
            (false, false) => v as f32,
            (false, true) => v as f32 * (1.0 / ((1 << bits) - 1) as f32),
        }
    };
    [field(0, 10), field(10, 10), field(20, 10), field(30, 2)].map(|c| c as f64)
}

/// An IEEE half-precision value as f32 (exact).
fn half_to_f32(h: u16) -> f32 {
    let sign = if h & 0x8000 != 0 { -1.0 } else { 1.0 };
    let (e, m) = ((h >> 10) & 0x1f, (h & 0x3ff) as f32);
    sign * match e {
        0 => m * (1.0 / 16_777_216.0),
        31 if m == 0.0 => f32::INFINITY,
        31 => f32::NAN,
        _ => (1.0 + m / 1024.0) * 2f32.powi(e as i32 - 15),
    }
}

impl Fetch<'_> {
    /// Element `i`'s bytes: its `size` components.
    #[inline(always)]
    fn element(&self, i: usize) -> &[u8] {
        let at = (i - self.lo) * self.step;
        &self.bytes[at..at + self.ty.element_bytes(self.size)]
    }

    /// Element `i`'s components, the missing ones from `fill`.
    #[inline(always)]
    fn get(&self, i: usize, fill: [f64; 4]) -> [f64; 4] {
        let b = self.element(i);
        let mut v = fill;
        if self.ty.packed() {
            // Size 4 (or GL_BGRA) only: the word holds every component.
            v = packed(u32::from_ne_bytes([b[0], b[1], b[2], b[3]]), self.ty, self.unit);
        } else {
            for (o, c) in v.iter_mut().zip(b.chunks_exact(self.ty.bytes())) {
                *o = component(c, self.ty, self.unit);
            }
        }
        if self.bgra {
            v.swap(0, 2);
        }
        v
    }

    /// `get` in f32 (the attribute's precision), with floats read directly: the common case.
    #[inline(always)]
    fn vec4(&self, i: usize, fill: [f32; 4]) -> Vec4 {
        if self.ty == ArrayType::Float {
            let mut v = fill;
            for (o, c) in v.iter_mut().zip(self.element(i).chunks_exact(4)) {
                *o = f32::from_ne_bytes([c[0], c[1], c[2], c[3]]);
            }
            return Vec4::from_array(v);
        }
        let v = self.get(i, fill.map(|f| f as f64));
        Vec4::new(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
    }
}

/// The enabled arrays of a draw over elements `lo..=hi`, ready to read.
struct Sources<'a> {
    vertex: Option<Fetch<'a>>,
    normal: Option<Fetch<'a>>,
    color: Option<Fetch<'a>>,
    secondary: Option<Fetch<'a>>,
    fog: Option<Fetch<'a>>,
    index: Option<Fetch<'a>>,
    edge: Option<Fetch<'a>>,
    tex: [Option<Fetch<'a>>; MAX_TEXTURE_COORDS],
}

/// The bytes of array `a` for elements `lo..=hi`: None when they cannot be read (see the module's doc).
fn resolve<'a>(
    a: &ArrayPointer,
    kind: ArrayKind,
    lo: usize,
    hi: usize,
    buffers: &'a Buffers,
    mem: &'a dyn ClientMemory,
) -> Option<Fetch<'a>> {
    let step = a.step();
    let len = (hi - lo).checked_mul(step)?.checked_add(a.element_bytes())?;
    let at = lo.checked_mul(step)?;
    let bytes = if a.buffer != 0 {
        let start = a.pointer.checked_add(at)?;
        buffers.get(a.buffer)?.data.get(start..start.checked_add(len)?)?
    } else {
        mem.bytes(a.pointer, at, len)?
    };
    Some(Fetch { bytes, lo, step, ty: a.ty, size: a.size as usize, unit: kind.normalized(), bgra: a.bgra })
}

impl<'a> Sources<'a> {
    /// The enabled arrays of `arrays` over `lo..=hi`; None when one cannot be read.
    fn new(
        arrays: &ClientArrays,
        lo: usize,
        hi: usize,
        buffers: &'a Buffers,
        mem: &'a dyn ClientMemory,
    ) -> Option<Sources<'a>> {
        let get = |kind: ArrayKind| -> Option<Option<Fetch<'a>>> {
            let a = arrays.get(kind);
            if !a.enabled {
                return Some(None);
            }
            resolve(a, kind, lo, hi, buffers, mem).map(Some)
        };
        let mut tex = [None; MAX_TEXTURE_COORDS];
        for (u, t) in tex.iter_mut().enumerate() {
            *t = get(ArrayKind::TexCoord(u as u8))?;
        }
        Some(Sources {
            vertex: get(ArrayKind::Vertex)?,
            normal: get(ArrayKind::Normal)?,
            color: get(ArrayKind::Color)?,
            secondary: get(ArrayKind::SecondaryColor)?,
            fog: get(ArrayKind::FogCoord)?,
            index: get(ArrayKind::Index)?,
            edge: get(ArrayKind::EdgeFlag)?,
            tex,
        })
    }

    /// The vertex record of element `i` (the current values where an array is disabled) and its position as
    /// given; None without a vertex array.
    #[inline(always)]
    fn vertex(&self, i: usize, cur: &CurrentAttrib) -> Option<(Vertex, DVec4)> {
        let v = self.vertex.as_ref()?;
        let p = if v.ty == ArrayType::Float {
            v.vec4(i, [0.0, 0.0, 0.0, 1.0]).as_dvec4()
        } else {
            DVec4::from_array(v.get(i, [0.0, 0.0, 0.0, 1.0]))
        };
        let color = self.color.as_ref().map_or(cur.color, |c| c.vec4(i, [0.0, 0.0, 0.0, 1.0]));
        let normal = self.normal.as_ref().map_or(cur.normal, |n| n.vec4(i, [0.0; 4]).truncate());
        let edge = self.edge.as_ref().map_or(cur.edge_flag, |e| e.element(i)[0] != 0);
        Some((Vertex { object: p.as_vec4(), color, normal, edge }, p))
    }

    /// Element `i`'s secondary colour, fog and texture coordinates: from their arrays when enabled, else the
    /// current ones.
    fn extra(&self, i: usize, cur: &CurrentAttrib) -> crate::pipeline::VertexExtra {
        let secondary = self.secondary.as_ref().map_or(cur.secondary_color, |c| c.vec4(i, [0.0, 0.0, 0.0, 1.0]));
        let fog = self.fog.as_ref().map_or(cur.fog_coord, |f| f.get(i, [0.0; 4])[0] as f32);
        let mut tex = cur.tex_coords;
        for (t, a) in tex.iter_mut().zip(&self.tex) {
            if let Some(a) = a {
                *t = a.vec4(i, [0.0, 0.0, 0.0, 1.0]);
            }
        }
        crate::pipeline::VertexExtra { secondary: secondary.truncate().extend(1.0), fog, tex }
    }

    /// The commands glArrayElement(i) issues: each enabled attribute, then glVertex (GL 1.5 §2.8).
    fn commands(&self, i: usize, out: &mut Vec<Command>) {
        if let Some(e) = &self.edge {
            out.push(Command::EdgeFlag(e.element(i)[0] != 0));
        }
        if let Some(n) = &self.normal {
            out.push(Command::Normal(n.vec4(i, [0.0; 4]).truncate()));
        }
        if let Some(c) = &self.color {
            out.push(Command::Color(c.vec4(i, [0.0, 0.0, 0.0, 1.0])));
        }
        if let Some(c) = &self.secondary {
            out.push(Command::SecondaryColor(c.vec4(i, [0.0, 0.0, 0.0, 1.0])));
        }
        if let Some(f) = &self.fog {
            out.push(Command::FogCoord(f.get(i, [0.0; 4])[0] as f32));
        }
        if let Some(x) = &self.index {
            out.push(Command::Index(x.get(i, [0.0; 4])[0] as f32));
        }
        for (u, t) in self.tex.iter().enumerate() {
            if let Some(t) = t {
                out.push(Command::TexCoord(u as u8, t.vec4(i, [0.0, 0.0, 0.0, 1.0])));
            }
        }
        if let Some(v) = &self.vertex {
            out.push(Command::Vertex(DVec4::from_array(v.get(i, [0.0, 0.0, 0.0, 1.0]))));
        }
    }
}

/// Appends element `i`'s vertex record to `verts` (and its position as given to `verts64` under
/// `Precision::Double`); `src` has a vertex array.
#[inline(always)]
fn push_vertex(
    src: &Sources,
    i: usize,
    cur: &CurrentAttrib,
    precision: crate::config::Precision,
    verts: &mut Vec<Vertex>,
    verts64: &mut Vec<DVec4>,
    extras: Option<&mut Vec<crate::pipeline::VertexExtra>>,
) {
    let (v, p) = src.vertex(i, cur).expect("a vertex array");
    verts.push(v);
    if precision == crate::config::Precision::Double {
        verts64.push(p);
    }
    if let Some(x) = extras {
        x.push(src.extra(i, cur));
    }
}

/// The smallest and the largest of `indices` (u32::MAX and 0 when there are none).
fn index_range(indices: &[u32]) -> (u32, u32) {
    indices.iter().fold((u32::MAX, 0), |(lo, hi), &i| (lo.min(i), hi.max(i)))
}

/// glDrawElements' indices read from `bytes`.
fn read_indices(bytes: &[u8], ty: IndexType, out: &mut Vec<u32>) {
    out.clear();
    match ty {
        IndexType::UnsignedByte => out.extend(bytes.iter().map(|&b| b as u32)),
        IndexType::UnsignedShort => out.extend(bytes.chunks_exact(2).map(|b| u16::from_ne_bytes([b[0], b[1]]) as u32)),
        IndexType::UnsignedInt => {
            out.extend(bytes.chunks_exact(4).map(|b| u32::from_ne_bytes([b[0], b[1], b[2], b[3]])))
        }
    }
}

impl<C: ColorStorage> Context<C> {
    // ----- array specification --------------------------------------------------------------------------------

    /// gl*Pointer: array `kind` takes `size` components of type `ty` every `stride` bytes (0: packed) from
    /// `pointer`, an address in client memory or, with a buffer bound to GL_ARRAY_BUFFER, an offset into it.
    /// `size` may be GL_BGRA for colours (GL_UNSIGNED_BYTE or a packed type), as Mesa's ARB_vertex_array_bgra;
    /// the packed types GL_INT_2_10_10_10_REV and GL_UNSIGNED_INT_2_10_10_10_REV (vertices, colours, secondary
    /// colours, texture coordinates) take size 4 or GL_BGRA only.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError, enums::*};
    /// # use softgl::state::arrays::ArrayKind;
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.array_pointer(ArrayKind::Vertex, 3, GL_FLOAT, 0, 64).unwrap();
    /// assert_eq!(ctx.state().arrays.vertex.size, 3);
    /// assert_eq!(ctx.array_pointer(ArrayKind::Vertex, 1, GL_FLOAT, 0, 0), Err(GlError::InvalidValue));
    /// assert_eq!(ctx.array_pointer(ArrayKind::Vertex, 2, GL_BYTE, 0, 0), Err(GlError::InvalidEnum));
    /// assert_eq!(ctx.array_pointer(ArrayKind::Vertex, 3, GL_INT_2_10_10_10_REV, 0, 0), Err(GlError::InvalidOperation));
    /// ```
    ///
    /// # Errors
    /// In Mesa's order: GL_INVALID_OPERATION between glBegin and glEnd; GL_INVALID_VALUE for a negative stride;
    /// GL_INVALID_ENUM for a type the array does not take; GL_INVALID_OPERATION for GL_BGRA with another type than
    /// GL_UNSIGNED_BYTE or a packed one; GL_INVALID_VALUE for a size it does not take; GL_INVALID_OPERATION for a
    /// packed type with a size other than 4 (so always for glNormalPointer, as Mesa 22).
    pub fn array_pointer(
        &mut self,
        kind: ArrayKind,
        size: i32,
        ty: u32,
        stride: i32,
        pointer: usize,
    ) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            if stride < 0 {
                return Err(GlError::InvalidValue);
            }
            let ty = ArrayType::try_from(ty).ok().filter(|&t| kind.accepts(t)).ok_or(GlError::InvalidEnum)?;
            let bgra = size == GL_BGRA as i32 && matches!(kind, ArrayKind::Color | ArrayKind::SecondaryColor);
            if bgra && ty != ArrayType::UnsignedByte && !ty.packed() {
                return Err(GlError::InvalidOperation);
            }
            if !bgra && !kind.sizes().contains(&size) {
                return Err(GlError::InvalidValue);
            }
            if ty.packed() && !bgra && size != 4 {
                return Err(GlError::InvalidOperation);
            }
            let buffer = c.state.arrays.array_buffer;
            let a = c.state.arrays.get_mut(kind);
            *a = ArrayPointer { size: if bgra { 4 } else { size as u8 }, bgra, ty, stride, pointer, buffer, ..*a };
            Ok(())
        })
    }

    /// glEnableClientState / glDisableClientState (and glEnable / glDisable of an array, which Mesa's
    /// compatibility profile accepts): GL_TEXTURE_COORD_ARRAY names the client active unit's.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a value that is not an array; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn enable_client_state(&mut self, cap: u32, on: bool) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let kind = ArrayKind::from_cap(cap, c.state.arrays.client_active_texture)?;
            c.state.arrays.get_mut(kind).enabled = on;
            Ok(())
        })
    }

    /// glClientActiveTexture: the unit glTexCoordPointer and GL_TEXTURE_COORD_ARRAY refer to.
    ///
    /// # Errors
    /// GL_INVALID_ENUM past GL_TEXTURE7; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn client_active_texture(&mut self, texture: u32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let unit = texture.wrapping_sub(GL_TEXTURE0) as usize;
            if unit >= MAX_TEXTURE_COORDS {
                return Err(GlError::InvalidEnum);
            }
            c.state.arrays.client_active_texture = unit as u8;
            Ok(())
        })
    }

    /// glInterleavedArrays: sets and enables the arrays `format` holds (GL 1.5 §2.8, Table 2.5) at `pointer`
    /// every `stride` bytes (0: the format's size), and disables the others it names; the edge flag and colour
    /// index arrays are disabled too, the secondary colour and fog arrays left as they are (as Mesa).
    ///
    /// # Errors
    /// GL_INVALID_VALUE for a negative stride, then GL_INVALID_ENUM for an unknown format; GL_INVALID_OPERATION
    /// between glBegin and glEnd.
    pub fn interleaved_arrays(&mut self, format: u32, stride: i32, pointer: usize) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            if stride < 0 {
                return Err(GlError::InvalidValue);
            }
            let f = Interleaved::decode(format)?;
            let [t, col, n, v, size] = f.layout();
            let stride = if stride == 0 { size as i32 } else { stride };
            let buffer = c.state.arrays.array_buffer;
            let unit = c.state.arrays.client_active_texture;
            let a = &mut c.state.arrays;
            a.edge_flag.enabled = false;
            a.index.enabled = false;
            let set = |a: &mut ArrayPointer, on: bool, size: u8, ty: ArrayType, at: usize| {
                a.enabled = on;
                if on {
                    *a = ArrayPointer { enabled: true, size, bgra: false, ty, stride, pointer: pointer + at, buffer };
                }
            };
            set(&mut a.tex_coord[unit as usize], f.tex > 0, f.tex, ArrayType::Float, t);
            let cty = if f.color_bytes { ArrayType::UnsignedByte } else { ArrayType::Float };
            set(&mut a.color, f.color > 0, f.color, cty, col);
            set(&mut a.normal, f.normal, 3, ArrayType::Float, n);
            set(&mut a.vertex, true, f.vertex, ArrayType::Float, v);
            Ok(())
        })
    }

    /// glGetPointerv for an array's pointer (GL_TEXTURE_COORD_ARRAY_POINTER: the client active unit's), as given.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for another pname.
    pub fn get_array_pointer(&mut self, pname: u32) -> Result<usize, GlError> {
        let a = &self.state.arrays;
        let kind = match pname {
            GL_VERTEX_ARRAY_POINTER => ArrayKind::Vertex,
            GL_NORMAL_ARRAY_POINTER => ArrayKind::Normal,
            GL_COLOR_ARRAY_POINTER => ArrayKind::Color,
            GL_SECONDARY_COLOR_ARRAY_POINTER => ArrayKind::SecondaryColor,
            GL_FOG_COORD_ARRAY_POINTER => ArrayKind::FogCoord,
            GL_INDEX_ARRAY_POINTER => ArrayKind::Index,
            GL_EDGE_FLAG_ARRAY_POINTER => ArrayKind::EdgeFlag,
            GL_TEXTURE_COORD_ARRAY_POINTER => ArrayKind::TexCoord(a.client_active_texture),
            _ => return self.record(Err(GlError::InvalidEnum)),
        };
        Ok(a.get(kind).pointer)
    }

    /// glLockArraysEXT: promises that the arrays' elements `first .. first + count` do not change until
    /// glUnlockArraysEXT (softgl reads them at each draw all the same).
    ///
    /// # Errors
    /// GL_INVALID_VALUE for first < 0 or count ≤ 0; GL_INVALID_OPERATION when already locked or between glBegin
    /// and glEnd.
    pub fn lock_arrays(&mut self, first: i32, count: i32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            if first < 0 || count <= 0 {
                return Err(GlError::InvalidValue);
            }
            if c.state.array_lock.is_some() {
                return Err(GlError::InvalidOperation);
            }
            c.state.array_lock = Some((first, count));
            Ok(())
        })
    }

    /// glUnlockArraysEXT.
    ///
    /// # Errors
    /// GL_INVALID_OPERATION when not locked or between glBegin and glEnd.
    pub fn unlock_arrays(&mut self) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| c.state.array_lock.take().map(|_| ()).ok_or(GlError::InvalidOperation))
    }

    // ----- drawing --------------------------------------------------------------------------------------------

    /// The commands of elements `indices` (glArrayElement each), all within `lo..=hi`, read from `mem`; None when
    /// an array cannot be read.
    fn element_commands(
        &self,
        lo: u32,
        hi: u32,
        indices: impl Iterator<Item = u32>,
        mem: &dyn ClientMemory,
    ) -> Option<Vec<Command>> {
        let src = Sources::new(&self.state.arrays, lo as usize, hi as usize, &self.buffers, mem)?;
        let mut out = Vec::new();
        for i in indices {
            src.commands(i as usize, &mut out);
        }
        Some(out)
    }

    /// Submits `cmds` to the list being compiled (executing them too under GL_COMPILE_AND_EXECUTE).
    fn submit_all(&mut self, cmds: impl IntoIterator<Item = Command>) {
        for c in cmds {
            let begin_ok = c.begin_ok();
            self.submit_decoded(Ok(c), begin_ok);
        }
    }

    /// glArrayElement: issues element `i` of every enabled array as the attribute commands would (current values
    /// change), glVertex last; outside glBegin/glEnd the vertex does nothing (as glVertex). Compiled into a display
    /// list as those commands.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Context, ContextConfig, enums::*};
    /// # use softgl::context::arrays::SliceMemory;
    /// # use softgl::state::arrays::ArrayKind;
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// let colors: Vec<u8> = [0.0f32, 0.5, 1.0, 1.0].iter().flat_map(|f| f.to_ne_bytes()).collect();
    /// ctx.array_pointer(ArrayKind::Color, 4, GL_FLOAT, 0, 0).unwrap();
    /// ctx.enable_client_state(GL_COLOR_ARRAY, true).unwrap();
    /// ctx.array_element(0, &SliceMemory(&colors)).unwrap();
    /// assert_eq!(ctx.state().current.color, Vec4::new(0.0, 0.5, 1.0, 1.0));
    /// ```
    ///
    /// # Errors
    /// None of its own (an unreadable array makes it a no-op); the commands' errors.
    pub fn array_element(&mut self, i: i32, mem: &dyn ClientMemory) -> Result<(), GlError> {
        if i < 0 {
            // Mesa reads before the arrays; softgl issues nothing.
            return Ok(());
        }
        let i = i as u32;
        let Some(cmds) = self.element_commands(i, i, std::iter::once(i), mem) else { return Ok(()) };
        if self.compiling_list() {
            self.submit_all(cmds);
            return Ok(());
        }
        for c in cmds {
            c.execute(self)?;
        }
        Ok(())
    }

    /// Compiles a draw of elements `indices` (within `lo..=hi`) as `mode` into the display list: glBegin, each
    /// element's commands, glEnd.
    fn compile_draw(
        &mut self,
        mode: Primitive,
        lo: u32,
        hi: u32,
        indices: impl Iterator<Item = u32>,
        mem: &dyn ClientMemory,
    ) {
        let cmds = if self.state.arrays.all().any(|(_, a)| a.enabled) {
            match self.element_commands(lo, hi, indices, mem) {
                Some(c) => c,
                None => return,
            }
        } else {
            Vec::new()
        };
        self.compile_array_draw(std::iter::once(Command::Begin(mode)).chain(cmds).chain([Command::End]).collect());
    }

    /// Draws the vertices of elements `lo..=hi` of the arrays (read from `mem`), the primitives taking them in the
    /// order `self.elements` gives (relative to `lo`; empty: in order). The caller has checked the arguments and
    /// that no list is compiled.
    fn draw_vertices(&mut self, mode: Primitive, lo: usize, hi: usize, mem: &dyn ClientMemory) {
        // An array draw is a batch of its own, begun under the current materials (a glMaterial just before it
        // applies, GL 1.5 §2.8).
        self.start_vertices();
        let Some(src) = Sources::new(&self.state.arrays, lo, hi, &self.buffers, mem) else { return };
        if src.vertex.is_none() {
            return;
        }
        let mut extras = self.keep_extras.then_some(&mut self.extras);
        for i in lo..=hi {
            let x = extras.as_deref_mut();
            push_vertex(&src, i, &self.state.current, self.precision, &mut self.verts, &mut self.verts64, x);
        }
        self.draw(mode);
        self.start_batch();
    }

    /// glDrawArrays: draws elements `first .. first + count` as `mode` (GL 1.5 §2.8), in batches as glBegin does.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, enums::*};
    /// # use softgl::context::arrays::SliceMemory;
    /// # use softgl::state::arrays::ArrayKind;
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// let quad: Vec<u8> = [-1.0f32, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0, 1.0].iter().flat_map(|f| f.to_ne_bytes()).collect();
    /// ctx.array_pointer(ArrayKind::Vertex, 2, GL_FLOAT, 0, 0).unwrap();
    /// ctx.enable_client_state(GL_VERTEX_ARRAY, true).unwrap();
    /// ctx.draw_arrays(GL_QUADS, 0, 4, &SliceMemory(&quad)).unwrap();
    /// assert!(ctx.framebuffer().color.iter().all(|&p| p == [255; 4]));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE for count < 0, then GL_INVALID_ENUM for a bad mode; GL_INVALID_OPERATION between glBegin
    /// and glEnd. A negative `first` draws nothing.
    pub fn draw_arrays(&mut self, mode: u32, first: i32, count: i32, mem: &dyn ClientMemory) -> Result<(), GlError> {
        // Mesa validates its state (analysing the matrices) before it checks the arguments.
        self.analyse_matrices();
        let r = self.check_draw(mode, count);
        let mode = match r {
            Ok(m) => m,
            Err(e) => return self.draw_error(e),
        };
        if count == 0 || first < 0 {
            return Ok(());
        }
        let (first, count) = (first as usize, count as usize);
        let Some(last) = first.checked_add(count - 1).filter(|&l| l <= u32::MAX as usize) else { return Ok(()) };
        if self.compiling_list() {
            self.compile_draw(mode, first as u32, last as u32, first as u32..=last as u32, mem);
            return Ok(());
        }
        // Nothing is drawn without a vertex array, or when an array cannot be read over the whole range (checked
        // once, so that a huge count costs nothing then).
        let readable = |c: &Self| Sources::new(&c.state.arrays, first, last, &c.buffers, mem).is_some();
        if !self.state.arrays.vertex.enabled || !readable(self) {
            return Ok(());
        }
        if mode.independent() {
            let mut at = first;
            while at <= last {
                let end = (at + BATCH - 1).min(last);
                self.draw_vertices(mode, at, end, mem);
                at = end + 1;
            }
        } else {
            self.draw_vertices(mode, first, last, mem);
        }
        Ok(())
    }

    /// The mode of a draw, checked as Mesa checks it: count first, then the mode, and not between glBegin and
    /// glEnd.
    fn check_draw(&self, mode: u32, count: i32) -> Result<Primitive, GlError> {
        if self.begin.is_some() && !self.compiling_list() {
            return Err(GlError::InvalidOperation);
        }
        if count < 0 {
            return Err(GlError::InvalidValue);
        }
        Primitive::try_from(mode)
    }

    /// Raises a draw's argument error, or compiles it into the list being compiled (as Mesa's vbo_save does).
    fn draw_error(&mut self, e: GlError) -> Result<(), GlError> {
        if self.compiling_list() {
            self.submit_decoded(Err(e), false);
            return Ok(());
        }
        self.record(Err(e))
    }

    /// The `count` indices of a glDrawElements at `indices` (an offset into the GL_ELEMENT_ARRAY_BUFFER binding,
    /// or an address in `mem`); None when they cannot be read.
    fn indices(&self, count: usize, ty: IndexType, indices: usize, mem: &dyn ClientMemory) -> Option<Vec<u32>> {
        let len = count.checked_mul(ty.bytes())?;
        let bytes = match self.state.arrays.element_array_buffer {
            0 => mem.bytes(indices, 0, len)?,
            b => self.buffers.get(b)?.data.get(indices..indices.checked_add(len)?)?,
        };
        let mut out = Vec::new();
        out.try_reserve_exact(count).ok()?;
        read_indices(bytes, ty, &mut out);
        Some(out)
    }

    /// glDrawElements: draws the elements `count` indices of type `ty` name, as `mode`. Each vertex a chunk of
    /// indices refers to is fetched, transformed and lit once (see the module's doc).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, enums::*};
    /// # use softgl::context::arrays::SliceMemory;
    /// # use softgl::state::arrays::ArrayKind;
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// let mut mem: Vec<u8> = [-1.0f32, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0, 1.0].iter().flat_map(|f| f.to_ne_bytes()).collect();
    /// mem.extend([0u8, 1, 2, 0, 2, 3]); // two triangles at offset 32
    /// ctx.array_pointer(ArrayKind::Vertex, 2, GL_FLOAT, 0, 0).unwrap();
    /// ctx.enable_client_state(GL_VERTEX_ARRAY, true).unwrap();
    /// ctx.draw_elements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, 32, &SliceMemory(&mem)).unwrap();
    /// assert!(ctx.framebuffer().color.iter().all(|&p| p == [255; 4]));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE for count < 0, then GL_INVALID_ENUM for a bad mode or type; GL_INVALID_OPERATION between
    /// glBegin and glEnd.
    pub fn draw_elements(
        &mut self,
        mode: u32,
        count: i32,
        ty: u32,
        indices: usize,
        mem: &dyn ClientMemory,
    ) -> Result<(), GlError> {
        // Mesa validates its state (analysing the matrices) before it checks the arguments.
        self.analyse_matrices();
        let checked = self.check_draw(mode, count).and_then(|m| Ok((m, IndexType::try_from(ty)?)));
        let (mode, ty) = match checked {
            Ok(v) => v,
            Err(e) => return self.draw_error(e),
        };
        if count == 0 {
            return Ok(());
        }
        let Some(list) = self.indices(count as usize, ty, indices, mem) else { return Ok(()) };
        if self.compiling_list() {
            let (lo, hi) = index_range(&list);
            self.compile_draw(mode, lo, hi, list.iter().copied(), mem);
            return Ok(());
        }
        let chunk = if mode.independent() { BATCH } else { list.len() };
        for part in list.chunks(chunk) {
            self.draw_indexed(mode, part, mem);
        }
        Ok(())
    }

    /// Draws one chunk of indices: the range of vertices they span when it is dense, else each distinct vertex
    /// once.
    fn draw_indexed(&mut self, mode: Primitive, part: &[u32], mem: &dyn ClientMemory) {
        let (lo, hi) = index_range(part);
        let span = (hi - lo) as usize + 1;
        if span <= 2 * part.len() + 64 {
            self.elements.clear();
            self.elements.extend(part.iter().map(|&i| i - lo));
            self.draw_vertices(mode, lo as usize, hi as usize, mem);
            // When the arrays could not be read nothing was drawn: the indices must not reach the next batch.
            self.elements.clear();
            return;
        }
        // Sparse: gather the distinct vertices (in order of first use) and index those.
        self.start_batch();
        let Some(src) = Sources::new(&self.state.arrays, lo as usize, hi as usize, &self.buffers, mem) else { return };
        if src.vertex.is_none() {
            return;
        }
        let mut slot = std::collections::HashMap::with_capacity(part.len());
        let mut extras = self.keep_extras.then_some(&mut self.extras);
        for &i in part {
            let n = *slot.entry(i).or_insert_with(|| {
                let (cur, x) = (&self.state.current, extras.as_deref_mut());
                push_vertex(&src, i as usize, cur, self.precision, &mut self.verts, &mut self.verts64, x);
                self.verts.len() as u32 - 1
            });
            self.elements.push(n);
        }
        self.draw(mode);
        self.start_batch();
    }

    /// glDrawRangeElements: glDrawElements with the promise that every index is in `range` (softgl does not
    /// rely on it).
    ///
    /// # Errors
    /// GL_INVALID_VALUE for end < start or count < 0; then as glDrawElements.
    pub fn draw_range_elements(
        &mut self,
        mode: u32,
        range: std::ops::RangeInclusive<u32>,
        count: i32,
        ty: u32,
        indices: usize,
        mem: &dyn ClientMemory,
    ) -> Result<(), GlError> {
        if range.end() < range.start() {
            return self.draw_error(GlError::InvalidValue);
        }
        self.draw_elements(mode, count, ty, indices, mem)
    }

    /// glMultiDrawArrays: glDrawArrays(mode, first[i], count[i]) for each i.
    ///
    /// # Errors
    /// GL_INVALID_VALUE when a count is negative (nothing is drawn); then as glDrawArrays.
    pub fn multi_draw_arrays(
        &mut self,
        mode: u32,
        first: &[i32],
        count: &[i32],
        mem: &dyn ClientMemory,
    ) -> Result<(), GlError> {
        if count.iter().any(|&c| c < 0) {
            return self.draw_error(GlError::InvalidValue);
        }
        for (&f, &c) in first.iter().zip(count) {
            self.draw_arrays(mode, f, c, mem)?;
        }
        Ok(())
    }

    /// glMultiDrawElements: glDrawElements(mode, count[i], ty, indices[i]) for each i.
    ///
    /// # Errors
    /// GL_INVALID_VALUE when a count is negative (nothing is drawn); then as glDrawElements.
    pub fn multi_draw_elements(
        &mut self,
        mode: u32,
        count: &[i32],
        ty: u32,
        indices: &[usize],
        mem: &dyn ClientMemory,
    ) -> Result<(), GlError> {
        if count.iter().any(|&c| c < 0) {
            return self.draw_error(GlError::InvalidValue);
        }
        for (&c, &p) in count.iter().zip(indices) {
            self.draw_elements(mode, c, ty, p, mem)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_floats_convert_exactly() {
        assert_eq!(half_to_f32(0x3C00), 1.0);
        assert_eq!(half_to_f32(0xC000), -2.0);
        assert_eq!(half_to_f32(0x0001), 2f32.powi(-24));
        assert_eq!(half_to_f32(0x7BFF), 65504.0);
        assert!(half_to_f32(0x7E00).is_nan());
    }

    #[test]
    fn normalized_components_map_as_gallium() {
        assert_eq!(component(&[255], ArrayType::UnsignedByte, true), 1.0);
        assert_eq!(component(&[0x80], ArrayType::Byte, true), -1.0); // −128 clamps
        assert_eq!(component(&[127], ArrayType::Byte, true), 1.0);
        assert_eq!(component(&(-5i16).to_ne_bytes(), ArrayType::Short, false), -5.0);
    }

    #[test]
    fn packed_words_decode_as_llvmpipe() {
        // x = -512 (0x200), y = 511, z = -1 (0x3ff), w = -2 (0b10).
        let word = 0x200 | 0x1ff << 10 | 0x3ff << 20 | 2 << 30;
        assert_eq!(packed(word, ArrayType::Int2101010Rev, false), [-512.0, 511.0, -1.0, -2.0]);
        assert_eq!(packed(word, ArrayType::UnsignedInt2101010Rev, false), [512.0, 511.0, 1023.0, 2.0]);
        let s = packed(word, ArrayType::Int2101010Rev, true);
        assert_eq!(s, [-1.0, 1.0, (-(1.0f32 / 511.0)) as f64, -1.0]);
        let u = packed(word, ArrayType::UnsignedInt2101010Rev, true);
        assert_eq!(
            u,
            [(512.0f32 * (1.0 / 1023.0)) as f64, (511.0f32 * (1.0 / 1023.0)) as f64, 1.0, (2.0f32 / 3.0) as f64]
        );
        // 100 · (1/511) in f32, as Mesa's feedback gives it (0.195694715), not (2·100 + 1)/1023.
        assert_eq!(packed(100, ArrayType::Int2101010Rev, true)[0] as f32, 0.195_694_72);
    }
}
