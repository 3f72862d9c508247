//! The vertex array state (GL 1.5 §2.8, table 6.6 "vertex-array"; client state, saved by
//! GL_CLIENT_VERTEX_ARRAY_BIT): one `ArrayPointer` per array (vertex, normal, colour, secondary colour, fog
//! coordinate, colour index, edge flag, and texture coordinates per client texture unit), the client active texture
//! unit, the buffer-object bindings of GL_ARRAY_BUFFER and GL_ELEMENT_ARRAY_BUFFER (GL 1.5 §2.9), and the range
//! glLockArraysEXT locked (GL_EXT_compiled_vertex_array).
//!
//! A pointer is kept as the number the program gave: an address in its memory, or, when a buffer object was bound
//! to GL_ARRAY_BUFFER at the call, an offset into that buffer (`ArrayPointer::buffer`). Nothing is read until a
//! draw (`context/arrays.rs`).

use super::MAX_TEXTURE_COORDS;
use crate::enums::*;
use crate::error::{GlError, gl_enum};

gl_enum! {
    /// The component type of a vertex array (GL 1.5 Table 2.4; GL_HALF_FLOAT and the packed types of
    /// ARB_vertex_type_2_10_10_10_rev as Mesa accepts them).
    ///
    /// ```
    /// # use softgl::state::arrays::ArrayType;
    /// # use softgl::enums::GL_SHORT;
    /// assert_eq!(ArrayType::try_from(GL_SHORT).map(ArrayType::bytes), Ok(2));
    /// ```
    ArrayType {
        /// GL_BYTE
        Byte = GL_BYTE,
        /// GL_UNSIGNED_BYTE
        UnsignedByte = GL_UNSIGNED_BYTE,
        /// GL_SHORT
        Short = GL_SHORT,
        /// GL_UNSIGNED_SHORT
        UnsignedShort = GL_UNSIGNED_SHORT,
        /// GL_INT
        Int = GL_INT,
        /// GL_UNSIGNED_INT
        UnsignedInt = GL_UNSIGNED_INT,
        /// GL_FLOAT
        Float = GL_FLOAT,
        /// GL_DOUBLE
        Double = GL_DOUBLE,
        /// GL_HALF_FLOAT (ARB_half_float_vertex, which Mesa exposes)
        HalfFloat = GL_HALF_FLOAT,
        /// GL_INT_2_10_10_10_REV: four signed components packed in 32 bits, x in the low 10 bits, w in the top 2
        /// (ARB_vertex_type_2_10_10_10_rev, which Mesa exposes; size 4 or GL_BGRA only)
        Int2101010Rev = GL_INT_2_10_10_10_REV,
        /// GL_UNSIGNED_INT_2_10_10_10_REV: as GL_INT_2_10_10_10_REV, unsigned
        UnsignedInt2101010Rev = GL_UNSIGNED_INT_2_10_10_10_REV,
    }
}

impl ArrayType {
    /// The size of one component in bytes (a packed type's: its whole word, which holds all four).
    pub fn bytes(self) -> usize {
        match self {
            ArrayType::Byte | ArrayType::UnsignedByte => 1,
            ArrayType::Short | ArrayType::UnsignedShort | ArrayType::HalfFloat => 2,
            ArrayType::Int | ArrayType::UnsignedInt | ArrayType::Float => 4,
            ArrayType::Int2101010Rev | ArrayType::UnsignedInt2101010Rev => 4,
            ArrayType::Double => 8,
        }
    }

    /// Whether the components are packed in one 32-bit word (the 2_10_10_10_REV types).
    pub fn packed(self) -> bool {
        matches!(self, ArrayType::Int2101010Rev | ArrayType::UnsignedInt2101010Rev)
    }

    /// The bytes of one element of `size` components.
    ///
    /// ```
    /// # use softgl::state::arrays::ArrayType;
    /// assert_eq!((ArrayType::Short.element_bytes(3), ArrayType::Int2101010Rev.element_bytes(4)), (6, 4));
    /// ```
    pub fn element_bytes(self, size: usize) -> usize {
        if self.packed() { 4 } else { size * self.bytes() }
    }
}

/// Which array (the `ArrayPointer`s of `ClientArrays`); texture coordinates name their unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ArrayKind {
    /// GL_VERTEX_ARRAY
    Vertex,
    /// GL_NORMAL_ARRAY
    Normal,
    /// GL_COLOR_ARRAY
    Color,
    /// GL_SECONDARY_COLOR_ARRAY
    SecondaryColor,
    /// GL_FOG_COORD_ARRAY
    FogCoord,
    /// GL_INDEX_ARRAY
    Index,
    /// GL_EDGE_FLAG_ARRAY
    EdgeFlag,
    /// GL_TEXTURE_COORD_ARRAY of a client texture unit (< 8)
    TexCoord(u8),
}

impl ArrayKind {
    /// The array a glEnableClientState capability names (GL_TEXTURE_COORD_ARRAY: the client active unit's).
    ///
    /// # Errors
    /// GL_INVALID_ENUM for any other value.
    pub fn from_cap(cap: u32, client_active: u8) -> Result<ArrayKind, GlError> {
        Ok(match cap {
            GL_VERTEX_ARRAY => ArrayKind::Vertex,
            GL_NORMAL_ARRAY => ArrayKind::Normal,
            GL_COLOR_ARRAY => ArrayKind::Color,
            GL_SECONDARY_COLOR_ARRAY => ArrayKind::SecondaryColor,
            GL_FOG_COORD_ARRAY => ArrayKind::FogCoord,
            GL_INDEX_ARRAY => ArrayKind::Index,
            GL_EDGE_FLAG_ARRAY => ArrayKind::EdgeFlag,
            GL_TEXTURE_COORD_ARRAY => ArrayKind::TexCoord(client_active),
            _ => return Err(GlError::InvalidEnum),
        })
    }

    /// Whether `ty` is a component type this array accepts (Mesa's legal types of each gl*Pointer; the packed
    /// types also for normals, whose size 3 then fails with GL_INVALID_OPERATION, as in Mesa).
    pub fn accepts(self, ty: ArrayType) -> bool {
        use ArrayType::*;
        match self {
            ArrayKind::Vertex | ArrayKind::TexCoord(_) => {
                matches!(ty, Short | Int | Float | Double | HalfFloat) || ty.packed()
            }
            ArrayKind::Normal => matches!(ty, Byte | Short | Int | Float | Double | HalfFloat) || ty.packed(),
            ArrayKind::Color | ArrayKind::SecondaryColor => true,
            ArrayKind::FogCoord => matches!(ty, Float | Double | HalfFloat),
            ArrayKind::Index => matches!(ty, UnsignedByte | Short | Int | Float | Double),
            ArrayKind::EdgeFlag => ty == UnsignedByte,
        }
    }

    /// The component counts this array accepts.
    pub fn sizes(self) -> std::ops::RangeInclusive<i32> {
        match self {
            ArrayKind::Vertex => 2..=4,
            ArrayKind::Normal => 3..=3,
            ArrayKind::Color | ArrayKind::SecondaryColor => 3..=4,
            ArrayKind::TexCoord(_) => 1..=4,
            ArrayKind::FogCoord | ArrayKind::Index | ArrayKind::EdgeFlag => 1..=1,
        }
    }

    /// Whether integer components map to [−1, 1] / [0, 1] (GL 1.5 Table 2.9): normals and colours.
    pub fn normalized(self) -> bool {
        matches!(self, ArrayKind::Normal | ArrayKind::Color | ArrayKind::SecondaryColor)
    }
}

/// One vertex array: what gl*Pointer set and whether it is enabled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArrayPointer {
    /// glEnableClientState.
    pub enabled: bool,
    /// Components per element (GL_*_ARRAY_SIZE; 4 for GL_BGRA).
    pub size: u8,
    /// GL_BGRA colour order (size GL_BGRA: GL_UNSIGNED_BYTE or a packed type, as Mesa's ARB_vertex_array_bgra).
    pub bgra: bool,
    /// GL_*_ARRAY_TYPE.
    pub ty: ArrayType,
    /// GL_*_ARRAY_STRIDE as given (0: the elements are packed).
    pub stride: i32,
    /// The pointer as given: an address, or an offset into `buffer`.
    pub pointer: usize,
    /// GL_*_ARRAY_BUFFER_BINDING: the buffer bound to GL_ARRAY_BUFFER when the pointer was given (0: client memory).
    pub buffer: u32,
}

impl ArrayPointer {
    /// An array's initial state (disabled, null pointer).
    pub const fn new(size: u8, ty: ArrayType) -> ArrayPointer {
        ArrayPointer { enabled: false, size, bgra: false, ty, stride: 0, pointer: 0, buffer: 0 }
    }

    /// The bytes of one element.
    pub fn element_bytes(&self) -> usize {
        self.ty.element_bytes(self.size as usize)
    }

    /// The distance between elements in bytes: the stride, or the element's size when the stride is 0.
    pub fn step(&self) -> usize {
        if self.stride == 0 { self.element_bytes() } else { self.stride as usize }
    }
}

/// The vertex array group (GL_CLIENT_VERTEX_ARRAY_BIT): every array, the client active texture unit and the
/// buffer bindings.
///
/// ```
/// # use softgl::state::arrays::{ArrayType, ClientArrays};
/// let a = ClientArrays::default();
/// assert_eq!((a.vertex.size, a.vertex.ty, a.color.size, a.secondary_color.size), (4, ArrayType::Float, 4, 3));
/// assert!(!a.vertex.enabled && a.array_buffer == 0);
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ClientArrays {
    /// GL_VERTEX_ARRAY.
    pub vertex: ArrayPointer,
    /// GL_NORMAL_ARRAY.
    pub normal: ArrayPointer,
    /// GL_COLOR_ARRAY.
    pub color: ArrayPointer,
    /// GL_SECONDARY_COLOR_ARRAY.
    pub secondary_color: ArrayPointer,
    /// GL_FOG_COORD_ARRAY.
    pub fog_coord: ArrayPointer,
    /// GL_INDEX_ARRAY.
    pub index: ArrayPointer,
    /// GL_EDGE_FLAG_ARRAY (one GLboolean per element).
    pub edge_flag: ArrayPointer,
    /// GL_TEXTURE_COORD_ARRAY of each client texture unit.
    pub tex_coord: [ArrayPointer; MAX_TEXTURE_COORDS],
    /// GL_CLIENT_ACTIVE_TEXTURE − GL_TEXTURE0 (glClientActiveTexture).
    pub client_active_texture: u8,
    /// GL_ARRAY_BUFFER_BINDING.
    pub array_buffer: u32,
    /// GL_ELEMENT_ARRAY_BUFFER_BINDING.
    pub element_array_buffer: u32,
}

impl Default for ClientArrays {
    fn default() -> Self {
        ClientArrays {
            vertex: ArrayPointer::new(4, ArrayType::Float),
            normal: ArrayPointer::new(3, ArrayType::Float),
            color: ArrayPointer::new(4, ArrayType::Float),
            secondary_color: ArrayPointer::new(3, ArrayType::Float),
            fog_coord: ArrayPointer::new(1, ArrayType::Float),
            index: ArrayPointer::new(1, ArrayType::Float),
            edge_flag: ArrayPointer::new(1, ArrayType::UnsignedByte),
            tex_coord: [ArrayPointer::new(4, ArrayType::Float); MAX_TEXTURE_COORDS],
            client_active_texture: 0,
            array_buffer: 0,
            element_array_buffer: 0,
        }
    }
}

impl ClientArrays {
    /// The array `kind` names.
    pub fn get(&self, kind: ArrayKind) -> &ArrayPointer {
        match kind {
            ArrayKind::Vertex => &self.vertex,
            ArrayKind::Normal => &self.normal,
            ArrayKind::Color => &self.color,
            ArrayKind::SecondaryColor => &self.secondary_color,
            ArrayKind::FogCoord => &self.fog_coord,
            ArrayKind::Index => &self.index,
            ArrayKind::EdgeFlag => &self.edge_flag,
            ArrayKind::TexCoord(u) => &self.tex_coord[u as usize % MAX_TEXTURE_COORDS],
        }
    }

    /// The array `kind` names, to change.
    pub fn get_mut(&mut self, kind: ArrayKind) -> &mut ArrayPointer {
        match kind {
            ArrayKind::Vertex => &mut self.vertex,
            ArrayKind::Normal => &mut self.normal,
            ArrayKind::Color => &mut self.color,
            ArrayKind::SecondaryColor => &mut self.secondary_color,
            ArrayKind::FogCoord => &mut self.fog_coord,
            ArrayKind::Index => &mut self.index,
            ArrayKind::EdgeFlag => &mut self.edge_flag,
            ArrayKind::TexCoord(u) => &mut self.tex_coord[u as usize % MAX_TEXTURE_COORDS],
        }
    }

    /// Every array with its kind, in a fixed order (vertex last, as glArrayElement issues it).
    pub fn all(&self) -> impl Iterator<Item = (ArrayKind, &ArrayPointer)> {
        [ArrayKind::EdgeFlag, ArrayKind::Normal, ArrayKind::Color, ArrayKind::SecondaryColor, ArrayKind::FogCoord]
            .into_iter()
            .chain([ArrayKind::Index])
            .chain((0..MAX_TEXTURE_COORDS as u8).map(ArrayKind::TexCoord))
            .chain([ArrayKind::Vertex])
            .map(|k| (k, self.get(k)))
    }

    /// Forgets buffer `name` (glDeleteBuffers): bindings to it become 0, as do the arrays that point into it (GL 1.5
    /// §2.9: deleting a bound buffer unbinds it).
    pub fn unbind_buffer(&mut self, name: u32) {
        if self.array_buffer == name {
            self.array_buffer = 0;
        }
        if self.element_array_buffer == name {
            self.element_array_buffer = 0;
        }
        for k in self.all().map(|(k, _)| k).collect::<Vec<_>>() {
            let a = self.get_mut(k);
            if a.buffer == name {
                a.buffer = 0;
            }
        }
    }
}

/// One of glInterleavedArrays' formats (GL 1.5 Table 2.5): which arrays it enables, their sizes and offsets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Interleaved {
    /// Texture coordinates: components (0: none).
    pub tex: u8,
    /// Colour: components (0: none) and whether they are bytes (GL_UNSIGNED_BYTE) rather than floats.
    pub color: u8,
    /// Whether the colour is 4 unsigned bytes.
    pub color_bytes: bool,
    /// Whether there is a normal (3 floats).
    pub normal: bool,
    /// Vertex components.
    pub vertex: u8,
}

impl Interleaved {
    /// The format `format` names.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a value that is not one of the 14 formats.
    pub fn decode(format: u32) -> Result<Interleaved, GlError> {
        let f = |tex, color, color_bytes, normal, vertex| Interleaved { tex, color, color_bytes, normal, vertex };
        Ok(match format {
            GL_V2F => f(0, 0, false, false, 2),
            GL_V3F => f(0, 0, false, false, 3),
            GL_C4UB_V2F => f(0, 4, true, false, 2),
            GL_C4UB_V3F => f(0, 4, true, false, 3),
            GL_C3F_V3F => f(0, 3, false, false, 3),
            GL_N3F_V3F => f(0, 0, false, true, 3),
            GL_C4F_N3F_V3F => f(0, 4, false, true, 3),
            GL_T2F_V3F => f(2, 0, false, false, 3),
            GL_T4F_V4F => f(4, 0, false, false, 4),
            GL_T2F_C4UB_V3F => f(2, 4, true, false, 3),
            GL_T2F_C3F_V3F => f(2, 3, false, false, 3),
            GL_T2F_N3F_V3F => f(2, 0, false, true, 3),
            GL_T2F_C4F_N3F_V3F => f(2, 4, false, true, 3),
            GL_T4F_C4F_N3F_V4F => f(4, 4, false, true, 4),
            _ => return Err(GlError::InvalidEnum),
        })
    }

    /// The byte offsets of the texture coordinates, colour, normal and vertex in an element, and the element's
    /// size (the stride when glInterleavedArrays' stride is 0), as Table 2.5 (f = sizeof(GLfloat),
    /// c = 4 unsigned bytes rounded up to a float's multiple).
    pub fn layout(&self) -> [usize; 5] {
        let f = 4;
        let tex = 0;
        let color = tex + self.tex as usize * f;
        let normal = color + if self.color_bytes { 4 } else { self.color as usize * f };
        let vertex = normal + if self.normal { 3 * f } else { 0 };
        [tex, color, normal, vertex, vertex + self.vertex as usize * f]
    }
}

/// GL_MAX_ELEMENTS_VERTICES and GL_MAX_ELEMENTS_INDICES (glDrawRangeElements' recommended limits), as Mesa.
pub const MAX_ELEMENTS: u32 = 3000;
