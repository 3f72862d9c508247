//! GLUT's geometric shapes (glutSolid*/glutWire* Sphere, Cube, Cone, Torus, the platonic solids, the rhombic
//! dodecahedron, the Sierpinski sponge, the cylinder and the teaset), drawn as freeglut 3.4.0 draws them on its
//! OpenGL 1.1 path (`src/fg_geometry.c`, `src/fg_teapot.c`; learned from their behaviour, not copied).
//!
//! Input: a [`Shape`] and solid or wire. Output: the GL commands freeglut issues, through the [`Context`]'s
//! client-array entry points, so that a display list being compiled records them as Mesa records freeglut's
//! calls (array draws compiled as vertices read at compile time, `context/arrays.rs`):
//! glEnableClientState(GL_VERTEX_ARRAY, GL_NORMAL_ARRAY[, GL_TEXTURE_COORD_ARRAY]), glVertexPointer(3, GL_FLOAT, 0),
//! glNormalPointer(GL_FLOAT, 0)[, glTexCoordPointer(2, GL_FLOAT, 0)], the draws, then glDisableClientState of the
//! same arrays. So, as with freeglut: those arrays are left disabled (also when they were enabled before), the
//! current normal and texture coordinate are unchanged by the draw (array draws do not change them in Mesa; nor
//! does a list holding them when called, while GL_COMPILE_AND_EXECUTE sets them as the elements' commands would,
//! as Mesa), the pointers' size, type and stride are left as freeglut sets them, and nothing else changes (no
//! matrix, no enable, no glFrontFace: freeglut 3.4's teapot sets none of them). Other client arrays the program
//! left enabled (a colour array, ...) are read by the draws as freeglut's read them, from the memory given to
//! [`draw_with`] (GLUT's C entry points give the program's).
//!
//! How freeglut computes the geometry, which this module follows operation by operation:
//! * Vertices and normals are f32. A circle table of `n` samples (`fghCircleTable`; a negative `n` runs the circle
//!   backwards) has the f32 step `(1 or 2)·(f32)π / (f32)n`, entry `i` the f64 `sin`/`cos` (the C library's, which
//!   Rust's `f64::sin` calls) of the f32 product `step·i`, rounded to f32; entry 0 is (0, 1) and entry `|n|` is
//!   a copy of entry 0 (or (0, −1) for a half circle). Every product and sum after that is f32, except the
//!   cone's normal factors `height / sqrt(height² + base²)` (the quotient in f64) and the sponge's offsets (f64).
//! * Sphere, cone, cylinder and torus are drawn solid as triangle strips through glDrawElements (one per stack,
//!   or per side of the torus), wire as line strips / lines plus line loops; the polyhedra solid as glDrawArrays
//!   of triangles (tetrahedron, octahedron, icosahedron, sponge) or glDrawElements of the faces cut into triangles
//!   (quads as 0 1 2, 0 2 3; pentagons as 0 1 2, 0 2 4, 4 2 3), wire as one GL_LINE_LOOP glDrawArrays per face.
//! * Indices are GLushort, as freeglut's: with more than 65535 vertices they wrap modulo 65536, as freeglut's do.
//! * The teaset is freeglut's 8×8 (solid) or 10×10 (wire) evaluation of each cubic Bézier patch from the
//!   Bernstein polynomials in f32, its normals the normalised cross product of the two tangents (the first row
//!   of the teapot's lid-top and bottom-centre patches replaced by ±y), with texture coordinates (u, v) in
//!   [0, 1] per patch for the solid ones. freeglut computes the normals once per process (per object, solid and
//!   wire apart), from the control points scaled by the size of that first call, and later only re-evaluates
//!   the vertices: this module keeps that first scale per object too, so that the normals are the same bits.
//!
//! Degenerate arguments do what freeglut does where freeglut's behaviour is defined: nothing for a sphere with
//! slices == 0 or stacks < 2, a cone or cylinder with slices == 0 or stacks < 1, a torus with sides or rings < 2, a
//! sponge with levels < 0; zero sizes draw the degenerate primitives freeglut draws. Where freeglut's is not
//! (negative slices: it under-allocates and writes past its buffers) or would exhaust memory, softgl draws
//! nothing: negative slices, more than [`MAX_VERTICES`] vertices, [`MAX_INDICES`] indices or [`MAX_DRAWS`] draw
//! calls in one shape, and a sponge deeper than [`MAX_SPONGE_LEVELS`] (freeglut's vertex count overflows `int`
//! from level 14 on).
//!
//! Deviation: freeglut passes its client pointers even when a buffer object is bound to GL_ARRAY_BUFFER or
//! GL_ELEMENT_ARRAY_BUFFER, so that the driver reads the bound buffer at those addresses; softgl unbinds them
//! around its draws (and restores them), drawing the shape; the pointers are left null (freeglut's point at its
//! freed or static arrays), recorded with the buffer bound at the time as freeglut's are. freeglut's
//! glutSetOption(GLUT_GEOMETRY_VISUALIZE_NORMALS) and its GL 2.0 attribute path (glutSetVertexAttribCoord3 ...)
//! are not part of this interface.
//!
//! Checked by `tests/glut_shapes.rs` against freeglut itself (`glut_tests/shapes_check/shapes_check.c`) on Mesa's
//! llvmpipe (GLX under Xvfb and OSMesa) and on libsoftgl: every shape, solid and wire, in eight modes.

// The polyhedra's tables keep freeglut's decimals, which Rust rounds to f32 as freeglut's C compiler does.
#![allow(clippy::excessive_precision)]

use super::teaset;
use crate::context::Context;
use crate::context::arrays::{ClientMemory, NoClientMemory};
use crate::enums::*;
use crate::framebuffer::ColorStorage;
use crate::state::arrays::ArrayKind;
use std::sync::OnceLock;

/// The largest vertex count softgl draws in one shape (freeglut has no bound); a larger shape draws nothing.
pub const MAX_VERTICES: i64 = 1 << 20;
/// The largest index count softgl draws in one shape; a larger shape draws nothing.
pub const MAX_INDICES: i64 = 1 << 22;
/// The most draw calls (glDrawArrays / glDrawElements) softgl makes for one shape; a shape that needs more draws
/// nothing (the deepest sponge's wire form makes 4^8·4 = 262 144).
pub const MAX_DRAWS: i64 = 1 << 18;
/// The deepest Sierpinski sponge softgl draws (4^8 tetrahedra, 786 432 vertices); a deeper one draws nothing.
pub const MAX_SPONGE_LEVELS: i32 = 8;

/// One GLUT shape with its arguments (freeglut's, as f64 where GLUT takes doubles; they are rounded to f32 as
/// freeglut rounds them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// glutSolidSphere / glutWireSphere: centred at the origin, the poles on z.
    Sphere {
        /// The radius.
        radius: f64,
        /// Subdivisions around z.
        slices: i32,
        /// Subdivisions along z.
        stacks: i32,
    },
    /// glutSolidCube / glutWireCube: edges `size` long, centred at the origin.
    Cube {
        /// The edge length.
        size: f64,
    },
    /// glutSolidCone / glutWireCone: the base (radius `base`) at z = 0, the apex at z = `height`.
    Cone {
        /// The base's radius.
        base: f64,
        /// The height.
        height: f64,
        /// Subdivisions around z.
        slices: i32,
        /// Subdivisions along z.
        stacks: i32,
    },
    /// glutSolidTorus / glutWireTorus: around z.
    Torus {
        /// The tube's radius.
        inner: f64,
        /// The distance from the centre to the tube's axis.
        outer: f64,
        /// Subdivisions around the tube.
        sides: i32,
        /// Subdivisions around z.
        rings: i32,
    },
    /// glutSolidDodecahedron / glutWireDodecahedron: radius √3.
    Dodecahedron,
    /// glutSolidOctahedron / glutWireOctahedron: radius 1.
    Octahedron,
    /// glutSolidTetrahedron / glutWireTetrahedron: radius 1.
    Tetrahedron,
    /// glutSolidIcosahedron / glutWireIcosahedron: radius 1.
    Icosahedron,
    /// glutSolidRhombicDodecahedron / glutWireRhombicDodecahedron.
    RhombicDodecahedron,
    /// glutSolidSierpinskiSponge / glutWireSierpinskiSponge: 4^levels tetrahedra.
    SierpinskiSponge {
        /// The recursion depth (< 0: nothing).
        levels: i32,
        /// The centre.
        offset: [f64; 3],
        /// The radius of the whole.
        scale: f64,
    },
    /// glutSolidCylinder / glutWireCylinder: from z = 0 to z = `height`, closed at both ends.
    Cylinder {
        /// The radius.
        radius: f64,
        /// The height.
        height: f64,
        /// Subdivisions around z.
        slices: i32,
        /// Subdivisions along z.
        stacks: i32,
    },
    /// glutSolidTeapot / glutWireTeapot.
    Teapot {
        /// The size (1: the classic GLUT teapot).
        size: f64,
    },
    /// glutSolidTeacup / glutWireTeacup.
    Teacup {
        /// The size.
        size: f64,
    },
    /// glutSolidTeaspoon / glutWireTeaspoon.
    Teaspoon {
        /// The size.
        size: f64,
    },
}

/// Draws `shape`, filled (`solid`) or as lines, with the GL calls freeglut 3.4 makes (see the module's doc).
/// Errors are GL's, recorded in the context as freeglut's calls would record them (GL_INVALID_OPERATION between
/// glBegin and glEnd).
///
/// ```
/// use softgl::glut::shapes::{Shape, draw};
/// use softgl::{Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 16, 16);
/// draw(&mut ctx, &Shape::Sphere { radius: 0.9, slices: 8, stacks: 6 }, true);
/// assert!(ctx.framebuffer().color.iter().any(|&p| p == [255; 4])); // white where the sphere covers
/// draw(&mut ctx, &Shape::Sphere { radius: 0.9, slices: 0, stacks: 6 }, true); // nothing, as freeglut
/// ```
///
/// Client arrays the program left enabled besides freeglut's (colours, secondary colours, fog coordinates, another
/// unit's texture coordinates, ...) are read, as freeglut's draws read them, from no memory: the draw then draws
/// nothing, unless they are in buffer objects. [`draw_with`] reads them from the program's memory.
pub fn draw<C: ColorStorage>(ctx: &mut Context<C>, shape: &Shape, solid: bool) {
    draw_with(ctx, shape, solid, &NoClientMemory);
}

/// [`draw`], reading any other client array the program left enabled from `memory`, as freeglut's draws read
/// them (GLUT's C entry points pass `softgl::ffi::ProgramMemory`, so that such an array colours the shape as it
/// does with freeglut).
pub fn draw_with<C: ColorStorage>(ctx: &mut Context<C>, shape: &Shape, solid: bool, memory: &dyn ClientMemory) {
    if let Some(g) = geometry(shape, solid) {
        emit(ctx, &g, memory);
    }
}

/// The memory of a shape's draws: its own arrays (at the address of `bytes`), and the program's (`other`) for
/// every other pointer.
struct ShapeMemory<'a> {
    bytes: &'a [u8],
    other: &'a dyn ClientMemory,
}

impl ClientMemory for ShapeMemory<'_> {
    fn bytes(&self, base: usize, at: usize, len: usize) -> Option<&[u8]> {
        let own = self.bytes.as_ptr() as usize;
        if (own..own + self.bytes.len()).contains(&base) {
            let start = (base - own).checked_add(at)?;
            return self.bytes.get(start..start.checked_add(len)?);
        }
        self.other.bytes(base, at, len)
    }
}

/// How freeglut draws a shape's arrays.
#[derive(Clone, Debug, PartialEq)]
pub enum Draws {
    /// glDrawArrays(GL_TRIANGLES, 0, every vertex).
    Triangles,
    /// `parts` glDrawArrays(mode, i·per_part, per_part).
    ArrayParts {
        /// The primitive.
        mode: u32,
        /// How many draws.
        parts: usize,
        /// Vertices per draw.
        per_part: usize,
    },
    /// glDrawElements(mode, per_part, GL_UNSIGNED_SHORT, indices + i·per_part) for each of the `indices.len() /
    /// per_part` parts, then (wire shapes) the same for `loops` as GL_LINE_LOOPs.
    Elements {
        /// The primitive.
        mode: u32,
        /// The indices.
        indices: Vec<u16>,
        /// Indices per draw.
        per_part: usize,
        /// The second set, drawn as line loops: indices and indices per loop.
        loops: Option<(Vec<u16>, usize)>,
    },
}

/// A shape as freeglut hands it to GL: the arrays and the draws.
#[derive(Clone, Debug, PartialEq)]
pub struct Geometry {
    /// x, y, z per vertex.
    pub vertices: Vec<f32>,
    /// x, y, z per vertex.
    pub normals: Vec<f32>,
    /// s, t per vertex (the solid teaset only).
    pub texcoords: Option<Vec<f32>>,
    /// The draws.
    pub draws: Draws,
}

/// The arrays and draws freeglut makes for `shape`, or None when it draws nothing (see the module's doc).
pub fn geometry(shape: &Shape, solid: bool) -> Option<Geometry> {
    match *shape {
        Shape::Sphere { radius, slices, stacks } => sphere(radius as f32, slices, stacks, solid),
        Shape::Cube { size } => {
            let mut g = polyhedron(&CUBE, solid);
            let s = size as f32;
            g.vertices.iter_mut().for_each(|v| *v *= s);
            Some(g)
        }
        Shape::Cone { base, height, slices, stacks } => cone(base as f32, height as f32, slices, stacks, solid),
        Shape::Cylinder { radius, height, slices, stacks } => {
            cylinder(radius as f32, height as f32, slices, stacks, solid)
        }
        Shape::Torus { inner, outer, sides, rings } => torus(inner as f32, outer as f32, sides, rings, solid),
        Shape::Dodecahedron => Some(polyhedron(&DODECAHEDRON, solid)),
        Shape::Octahedron => Some(polyhedron(&OCTAHEDRON, solid)),
        Shape::Tetrahedron => Some(polyhedron(&TETRAHEDRON, solid)),
        Shape::Icosahedron => Some(polyhedron(&ICOSAHEDRON, solid)),
        Shape::RhombicDodecahedron => Some(polyhedron(&RHOMBIC_DODECAHEDRON, solid)),
        Shape::SierpinskiSponge { levels, offset, scale } => sponge(levels, offset, scale as f32, solid),
        Shape::Teapot { size } => Some(teaset(&TEAPOT, size as f32, solid)),
        Shape::Teacup { size } => Some(teaset(&TEACUP, size as f32 / 2.5, solid)),
        Shape::Teaspoon { size } => Some(teaset(&TEASPOON, size as f32 / 2.5, solid)),
    }
}

/// Draws a [`Geometry`] with the client-array calls of freeglut's `fghDrawGeometrySolid11` /
/// `fghDrawGeometryWire11` (what [`draw_with`] does with the shape's); other enabled arrays are read from `memory`.
pub fn emit<C: ColorStorage>(ctx: &mut Context<C>, g: &Geometry, memory: &dyn ClientMemory) {
    // One block of client memory: vertices, normals, texture coordinates, then the indices.
    let floats = g.vertices.len() + g.normals.len() + g.texcoords.as_ref().map_or(0, Vec::len);
    let (indices, loops): (&[u16], &[u16]) = match &g.draws {
        Draws::Elements { indices, loops, .. } => (indices, loops.as_ref().map_or(&[][..], |l| &l.0[..])),
        _ => (&[], &[]),
    };
    let mut mem = Vec::with_capacity(floats * 4 + (indices.len() + loops.len()) * 2);
    let vertex_at = mem.len();
    mem.extend(g.vertices.iter().flat_map(|f| f.to_ne_bytes()));
    let normal_at = mem.len();
    mem.extend(g.normals.iter().flat_map(|f| f.to_ne_bytes()));
    let texcoord_at = mem.len();
    if let Some(t) = &g.texcoords {
        mem.extend(t.iter().flat_map(|f| f.to_ne_bytes()));
    }
    let indices_at = mem.len();
    mem.extend(indices.iter().flat_map(|i| i.to_ne_bytes()));
    let loops_at = mem.len();
    mem.extend(loops.iter().flat_map(|i| i.to_ne_bytes()));
    // The pointers are the addresses of the arrays, which no other array of the program can have.
    let own = mem.as_ptr() as usize;
    let [vertex_at, normal_at, texcoord_at, indices_at, loops_at] =
        [vertex_at, normal_at, texcoord_at, indices_at, loops_at].map(|a| own + a);
    let mem = ShapeMemory { bytes: &mem, other: memory };

    // The pointers must name this memory, not a bound buffer object (see the module's doc).
    let (array_buffer, element_buffer) = {
        let a = &ctx.state().arrays;
        (a.array_buffer, a.element_array_buffer)
    };
    if array_buffer != 0 {
        let _ = ctx.bind_buffer(GL_ARRAY_BUFFER, 0);
    }
    if element_buffer != 0 {
        let _ = ctx.bind_buffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    }
    let unit = ctx.state().arrays.client_active_texture;
    let _ = ctx.enable_client_state(GL_VERTEX_ARRAY, true);
    let _ = ctx.enable_client_state(GL_NORMAL_ARRAY, true);
    let _ = ctx.array_pointer(ArrayKind::Vertex, 3, GL_FLOAT, 0, vertex_at);
    let _ = ctx.array_pointer(ArrayKind::Normal, 3, GL_FLOAT, 0, normal_at);
    if g.texcoords.is_some() {
        let _ = ctx.enable_client_state(GL_TEXTURE_COORD_ARRAY, true);
        let _ = ctx.array_pointer(ArrayKind::TexCoord(unit), 2, GL_FLOAT, 0, texcoord_at);
    }
    let count = g.vertices.len() / 3;
    match &g.draws {
        Draws::Triangles => {
            let _ = ctx.draw_arrays(GL_TRIANGLES, 0, count as i32, &mem);
        }
        &Draws::ArrayParts { mode, parts, per_part } => {
            for i in 0..parts {
                let _ = ctx.draw_arrays(mode, (i * per_part) as i32, per_part as i32, &mem);
            }
        }
        Draws::Elements { mode, indices, per_part, loops } => {
            let per_part = (*per_part).max(1);
            for i in 0..indices.len() / per_part {
                let at = indices_at + 2 * i * per_part;
                let _ = ctx.draw_elements(*mode, per_part as i32, GL_UNSIGNED_SHORT, at, &mem);
            }
            if let Some((l, per)) = loops {
                let per = (*per).max(1);
                for i in 0..l.len() / per {
                    let at = loops_at + 2 * i * per;
                    let _ = ctx.draw_elements(GL_LINE_LOOP, per as i32, GL_UNSIGNED_SHORT, at, &mem);
                }
            }
        }
    }
    let _ = ctx.enable_client_state(GL_VERTEX_ARRAY, false);
    let _ = ctx.enable_client_state(GL_NORMAL_ARRAY, false);
    if g.texcoords.is_some() {
        let _ = ctx.enable_client_state(GL_TEXTURE_COORD_ARRAY, false);
    }
    if array_buffer != 0 {
        let _ = ctx.bind_buffer(GL_ARRAY_BUFFER, array_buffer);
    }
    if element_buffer != 0 {
        let _ = ctx.bind_buffer(GL_ELEMENT_ARRAY_BUFFER, element_buffer);
    }
    // freeglut's pointers stay behind, into memory it has freed or static arrays: softgl's become null offsets
    // (a later draw from them draws nothing), with freeglut's size, type and stride.
    let _ = ctx.array_pointer(ArrayKind::Vertex, 3, GL_FLOAT, 0, 0);
    let _ = ctx.array_pointer(ArrayKind::Normal, 3, GL_FLOAT, 0, 0);
    if g.texcoords.is_some() {
        let _ = ctx.array_pointer(ArrayKind::TexCoord(unit), 2, GL_FLOAT, 0, 0);
    }
}

/// Whether a shape of `vertices` vertices, `indices` indices and `draws` draw calls is within softgl's bounds.
fn bounded(vertices: i64, indices: i64, draws: i64) -> bool {
    vertices <= MAX_VERTICES && indices <= MAX_INDICES && draws <= MAX_DRAWS
}

/// freeglut's `fghCircleTable`: `|n| + 1` sines and cosines (see the module's doc).
fn circle_table(n: i32, half: bool) -> (Vec<f32>, Vec<f32>) {
    let size = n.unsigned_abs() as usize;
    let step = if half { 1.0f32 } else { 2.0 } * std::f64::consts::PI as f32 / (if n == 0 { 1 } else { n }) as f32;
    let mut sin = Vec::with_capacity(size + 1);
    let mut cos = Vec::with_capacity(size + 1);
    sin.push(0.0f32);
    cos.push(1.0f32);
    for i in 1..size {
        let a = (step * i as f32) as f64;
        sin.push(a.sin() as f32);
        cos.push(a.cos() as f32);
    }
    if half {
        sin.push(0.0);
        cos.push(-1.0);
    } else {
        sin.push(sin[0]);
        cos.push(cos[0]);
    }
    (sin, cos)
}

/// Appends a vertex and its normal.
fn put(v: &mut Vec<f32>, n: &mut Vec<f32>, p: [f32; 3], q: [f32; 3]) {
    v.extend(p);
    n.extend(q);
}

/// freeglut's GLushort index of an `int` expression (wrapping modulo 65536).
fn ix(i: i64) -> u16 {
    i as u16
}

fn sphere(radius: f32, slices: i32, stacks: i32, solid: bool) -> Option<Geometry> {
    if slices == 0 || stacks < 2 || slices < 0 {
        return None;
    }
    let (sl, st) = (slices as i64, stacks as i64);
    let n_vert = sl * (st - 1) + 2;
    let n_idx = if solid { (sl + 1) * 2 * st } else { sl * (st + 1) + sl * (st - 1) };
    if !bounded(n_vert, n_idx, if solid { st } else { sl + st - 1 }) {
        return None;
    }
    let (sin1, cos1) = circle_table(-slices, false);
    let (sin2, cos2) = circle_table(stacks, true);
    let mut v = Vec::with_capacity(n_vert as usize * 3);
    let mut n = Vec::with_capacity(n_vert as usize * 3);
    put(&mut v, &mut n, [0.0, 0.0, radius], [0.0, 0.0, 1.0]);
    for i in 1..stacks as usize {
        for j in 0..slices as usize {
            let x = cos1[j] * sin2[i];
            let y = sin1[j] * sin2[i];
            let z = cos2[i];
            put(&mut v, &mut n, [x * radius, y * radius, z * radius], [x, y, z]);
        }
    }
    put(&mut v, &mut n, [0.0, 0.0, -radius], [0.0, 0.0, -1.0]);
    let last = n_vert - 1;
    let draws = if solid {
        let mut s = Vec::with_capacity(n_idx as usize);
        for j in 0..sl {
            s.extend([ix(j + 1), 0]);
        }
        s.extend([1, 0]);
        for i in 0..st - 2 {
            let off = 1 + i * sl;
            for j in 0..sl {
                s.extend([ix(off + j + sl), ix(off + j)]);
            }
            s.extend([ix(off + sl), ix(off)]);
        }
        let off = 1 + (st - 2) * sl;
        for j in 0..sl {
            s.extend([ix(last), ix(off + j)]);
        }
        s.extend([ix(last), ix(off)]);
        Draws::Elements { mode: GL_TRIANGLE_STRIP, indices: s, per_part: (slices as usize + 1) * 2, loops: None }
    } else {
        let mut stack = Vec::with_capacity((sl * (st - 1)) as usize);
        for i in 0..st - 1 {
            let off = 1 + i * sl;
            stack.extend((0..sl).map(|j| ix(off + j)));
        }
        let mut slice = Vec::with_capacity((sl * (st + 1)) as usize);
        for i in 0..sl {
            slice.push(0);
            slice.extend((0..st - 1).map(|j| ix(1 + i + j * sl)));
            slice.push(ix(last));
        }
        Draws::Elements {
            mode: GL_LINE_STRIP,
            indices: slice,
            per_part: stacks as usize + 1,
            loops: Some((stack, slices as usize)),
        }
    };
    Some(Geometry { vertices: v, normals: n, texcoords: None, draws })
}

/// The line and strip indices the cone and the cylinder share: `rings` rings of `slices` vertices from vertex
/// `1 + slices` on (the cone's `stacks + 1`, the cylinder's too), the side strips between them.
fn side_strips(s: &mut Vec<u16>, sl: i64, stacks: i64) {
    for i in 0..stacks {
        let off = 1 + (i + 1) * sl;
        for j in 0..sl {
            s.extend([ix(off + j), ix(off + j + sl)]);
        }
        s.extend([ix(off), ix(off + sl)]);
    }
}

/// The wire cone's and cylinder's lines (one per slice, from ring 1 to ring `stacks + 1`... as freeglut) and
/// `loops` line loops of the rings from vertex `1 + slices` on.
fn wire_sides(sl: i64, stacks: i64, loops: i64, slices: usize) -> Draws {
    let mut stack = Vec::with_capacity((sl * loops) as usize);
    for i in 0..loops {
        let off = 1 + (i + 1) * sl;
        stack.extend((0..sl).map(|j| ix(off + j)));
    }
    let mut slice = Vec::with_capacity((sl * 2) as usize);
    for i in 0..sl {
        slice.extend([ix(1 + i + sl), ix(1 + i + (stacks + 1) * sl)]);
    }
    Draws::Elements { mode: GL_LINES, indices: slice, per_part: slices * 2, loops: Some((stack, slices)) }
}

fn cone(base: f32, height: f32, slices: i32, stacks: i32, solid: bool) -> Option<Geometry> {
    let z_step = height / (if stacks > 0 { stacks } else { 1 }) as f32;
    let r_step = base / (if stacks > 0 { stacks } else { 1 }) as f32;
    let hyp = ((height * height + base * base) as f64).sqrt();
    let cosn = (height as f64 / hyp) as f32;
    let sinn = (base as f64 / hyp) as f32;
    if slices == 0 || stacks < 1 || slices < 0 {
        return None;
    }
    let (sl, st) = (slices as i64, stacks as i64);
    let n_vert = sl * (st + 2) + 1;
    let n_idx = if solid { (sl + 1) * 2 * (st + 1) } else { sl * st + sl * 2 };
    if !bounded(n_vert, n_idx, st + 1) {
        return None;
    }
    let (sin, cos) = circle_table(-slices, false);
    let mut v = Vec::with_capacity(n_vert as usize * 3);
    let mut n = Vec::with_capacity(n_vert as usize * 3);
    let (mut z, mut r) = (0.0f32, base);
    put(&mut v, &mut n, [0.0, 0.0, z], [0.0, 0.0, -1.0]);
    for j in 0..slices as usize {
        put(&mut v, &mut n, [cos[j] * r, sin[j] * r, z], [0.0, 0.0, -1.0]);
    }
    for _ in 0..=stacks {
        for j in 0..slices as usize {
            put(&mut v, &mut n, [cos[j] * r, sin[j] * r, z], [cos[j] * cosn, sin[j] * cosn, sinn]);
        }
        z += z_step;
        r -= r_step;
    }
    let draws = if solid {
        let mut s = Vec::with_capacity(n_idx as usize);
        for j in 0..sl {
            s.extend([0, ix(j + 1)]);
        }
        s.extend([0, 1]);
        side_strips(&mut s, sl, st);
        Draws::Elements { mode: GL_TRIANGLE_STRIP, indices: s, per_part: (slices as usize + 1) * 2, loops: None }
    } else {
        wire_sides(sl, st, st, slices as usize)
    };
    Some(Geometry { vertices: v, normals: n, texcoords: None, draws })
}

fn cylinder(radius: f32, height: f32, slices: i32, stacks: i32, solid: bool) -> Option<Geometry> {
    let z_step = height / (if stacks > 0 { stacks } else { 1 }) as f32;
    if slices == 0 || stacks < 1 || slices < 0 {
        return None;
    }
    let (sl, st) = (slices as i64, stacks as i64);
    let n_vert = sl * (st + 3) + 2;
    let n_idx = if solid { (sl + 1) * 2 * (st + 2) } else { sl * (st + 1) + sl * 2 };
    if !bounded(n_vert, n_idx, st + 2) {
        return None;
    }
    let (sin, cos) = circle_table(-slices, false);
    let mut v = Vec::with_capacity(n_vert as usize * 3);
    let mut n = Vec::with_capacity(n_vert as usize * 3);
    let mut z = 0.0f32;
    put(&mut v, &mut n, [0.0, 0.0, 0.0], [0.0, 0.0, -1.0]);
    for j in 0..slices as usize {
        put(&mut v, &mut n, [cos[j] * radius, sin[j] * radius, z], [0.0, 0.0, -1.0]);
    }
    for _ in 0..=stacks {
        for j in 0..slices as usize {
            put(&mut v, &mut n, [cos[j] * radius, sin[j] * radius, z], [cos[j], sin[j], 0.0]);
        }
        z += z_step;
    }
    z -= z_step;
    for j in 0..slices as usize {
        put(&mut v, &mut n, [cos[j] * radius, sin[j] * radius, z], [0.0, 0.0, 1.0]);
    }
    put(&mut v, &mut n, [0.0, 0.0, height], [0.0, 0.0, 1.0]);
    let last = n_vert - 1;
    let draws = if solid {
        let mut s = Vec::with_capacity(n_idx as usize);
        for j in 0..sl {
            s.extend([0, ix(j + 1)]);
        }
        s.extend([0, 1]);
        side_strips(&mut s, sl, st);
        let off = 1 + (st + 2) * sl;
        for j in 0..sl {
            s.extend([ix(off + j), ix(last)]);
        }
        s.extend([ix(off), ix(last)]);
        Draws::Elements { mode: GL_TRIANGLE_STRIP, indices: s, per_part: (slices as usize + 1) * 2, loops: None }
    } else {
        wire_sides(sl, st, st + 1, slices as usize)
    };
    Some(Geometry { vertices: v, normals: n, texcoords: None, draws })
}

fn torus(inner: f32, outer: f32, sides: i32, rings: i32, solid: bool) -> Option<Geometry> {
    if sides < 2 || rings < 2 {
        return None;
    }
    let (si, ri) = (sides as i64, rings as i64);
    let n_vert = si * ri;
    let n_idx = if solid { (ri + 1) * 2 * si } else { 2 * si * ri };
    if !bounded(n_vert, n_idx, if solid { si } else { ri + si }) {
        return None;
    }
    let (spsi, cpsi) = circle_table(rings, false);
    let (sphi, cphi) = circle_table(-sides, false);
    let mut v = Vec::with_capacity(n_vert as usize * 3);
    let mut n = Vec::with_capacity(n_vert as usize * 3);
    for j in 0..rings as usize {
        for i in 0..sides as usize {
            let d = outer + cphi[i] * inner;
            put(
                &mut v,
                &mut n,
                [cpsi[j] * d, spsi[j] * d, sphi[i] * inner],
                [cpsi[j] * cphi[i], spsi[j] * cphi[i], sphi[i]],
            );
        }
    }
    let draws = if solid {
        let mut s = Vec::with_capacity(n_idx as usize);
        for i in 0..si {
            let ioff = if i == si - 1 { -i } else { 1 };
            for j in 0..ri {
                let off = j * si + i;
                s.extend([ix(off), ix(off + ioff)]);
            }
            s.extend([ix(i), ix(i + ioff)]);
        }
        Draws::Elements { mode: GL_TRIANGLE_STRIP, indices: s, per_part: (rings as usize + 1) * 2, loops: None }
    } else {
        let ring: Vec<u16> = (0..ri).flat_map(|j| (0..si).map(move |i| ix(j * si + i))).collect();
        let side: Vec<u16> = (0..si).flat_map(|i| (0..ri).map(move |j| ix(j * si + i))).collect();
        Draws::Elements {
            mode: GL_LINE_LOOP,
            indices: ring,
            per_part: sides as usize,
            loops: Some((side, rings as usize)),
        }
    };
    Some(Geometry { vertices: v, normals: n, texcoords: None, draws })
}

/// A polyhedron as freeglut tabulates it: vertices, one normal per face, and each face's vertex indices.
struct Polyhedron {
    vertices: &'static [[f32; 3]],
    normals: &'static [[f32; 3]],
    /// `edges` indices per face.
    faces: &'static [u8],
    edges: usize,
}

/// freeglut's `fghGenerateGeometryWithIndexArray` and its draws: each face's vertices with the face's normal,
/// and (for quads and pentagons) the triangles that cut them up.
fn polyhedron(p: &Polyhedron, solid: bool) -> Geometry {
    let mut v = Vec::with_capacity(p.faces.len() * 3);
    let mut n = Vec::with_capacity(p.faces.len() * 3);
    for (f, face) in p.faces.chunks(p.edges).enumerate() {
        for &i in face {
            put(&mut v, &mut n, p.vertices[i as usize], p.normals[f]);
        }
    }
    let faces = p.faces.len() / p.edges;
    let draws = match (solid, p.edges) {
        (false, _) => Draws::ArrayParts { mode: GL_LINE_LOOP, parts: faces, per_part: p.edges },
        (true, 3) => Draws::Triangles,
        (true, e) => {
            let cut: &[u16] = if e == 4 { &[0, 1, 2, 0, 2, 3] } else { &[0, 1, 2, 0, 2, 4, 4, 2, 3] };
            let indices: Vec<u16> = (0..faces).flat_map(|f| cut.iter().map(move |&c| (f * e) as u16 + c)).collect();
            let per_part = indices.len();
            Draws::Elements { mode: GL_TRIANGLES, indices, per_part, loops: None }
        }
    };
    Geometry { vertices: v, normals: n, texcoords: None, draws }
}

/// freeglut's `fghSierpinskiSpongeGenerate`: 4^levels tetrahedra, each half the size of its parent, at the
/// parent's vertices (offsets in f64, scales in f32).
fn sponge_tetrahedra(levels: i32, offset: [f64; 3], scale: f32, v: &mut Vec<f32>, n: &mut Vec<f32>) {
    if levels == 0 {
        for (f, face) in TETRAHEDRON_FACES.chunks(3).enumerate() {
            for &i in face {
                let p = TETRAHEDRON_VERTICES[i as usize];
                let q = [0, 1, 2].map(|k| offset[k] as f32 + scale * p[k]);
                put(v, n, q, TETRAHEDRON_NORMALS[f]);
            }
        }
    } else if levels > 0 {
        let scale = (scale as f64 / 2.0) as f32;
        for p in TETRAHEDRON_VERTICES {
            let local = [0, 1, 2].map(|k| offset[k] + (scale * p[k]) as f64);
            sponge_tetrahedra(levels - 1, local, scale, v, n);
        }
    }
}

fn sponge(levels: i32, offset: [f64; 3], scale: f32, solid: bool) -> Option<Geometry> {
    if !(0..=MAX_SPONGE_LEVELS).contains(&levels) {
        return None;
    }
    let tetrahedra = 4usize.pow(levels as u32);
    let mut v = Vec::with_capacity(tetrahedra * 36);
    let mut n = Vec::with_capacity(tetrahedra * 36);
    sponge_tetrahedra(levels, offset, scale, &mut v, &mut n);
    let draws = if solid {
        Draws::Triangles
    } else {
        Draws::ArrayParts { mode: GL_LINE_LOOP, parts: tetrahedra * 4, per_part: 3 }
    };
    Some(Geometry { vertices: v, normals: n, texcoords: None, draws })
}

/// One object of the teaset as freeglut's `fghTeaset` is called for it.
struct Teaset {
    patches: &'static [[u8; 16]],
    points: &'static [[f32; 3]],
    /// The teapot's lid-top and bottom-centre normals are replaced (patches 3 and 5).
    normal_fix: bool,
    /// The first six patches are rotated into the four quadrants and the others mirrored (teapot, teacup).
    rot_flip: bool,
    /// Subtracted from the data's z before the rotation to y up.
    z_offset: f32,
    /// The scale of the first call of this process, solid and wire (whose normals freeglut keeps).
    first_scale: [&'static OnceLock<f32>; 2],
}

static TEAPOT_SCALE: [OnceLock<f32>; 2] = [OnceLock::new(), OnceLock::new()];
static TEACUP_SCALE: [OnceLock<f32>; 2] = [OnceLock::new(), OnceLock::new()];
static TEASPOON_SCALE: [OnceLock<f32>; 2] = [OnceLock::new(), OnceLock::new()];

const TEAPOT: Teaset = Teaset {
    patches: &teaset::TEAPOT_PATCHES,
    points: &teaset::TEAPOT_POINTS,
    normal_fix: true,
    rot_flip: true,
    z_offset: 1.575,
    first_scale: [&TEAPOT_SCALE[0], &TEAPOT_SCALE[1]],
};
const TEACUP: Teaset = Teaset {
    patches: &teaset::TEACUP_PATCHES,
    points: &teaset::TEACUP_POINTS,
    normal_fix: false,
    rot_flip: true,
    z_offset: 1.5121,
    first_scale: [&TEACUP_SCALE[0], &TEACUP_SCALE[1]],
};
const TEASPOON: Teaset = Teaset {
    patches: &teaset::TEASPOON_PATCHES,
    points: &teaset::TEASPOON_POINTS,
    normal_fix: false,
    rot_flip: false,
    z_offset: -0.0315,
    first_scale: [&TEASPOON_SCALE[0], &TEASPOON_SCALE[1]],
};

/// freeglut's cubic Bernstein polynomials and their derivatives at `n` evenly spaced points of [0, 1], in f32.
fn bernstein(n: usize) -> (Vec<[f32; 4]>, Vec<[f32; 4]>) {
    let mut b0 = Vec::with_capacity(n);
    let mut b1 = Vec::with_capacity(n);
    for s in 0..n {
        let x = s as f32 / (n as f32 - 1.0);
        let inv = 1.0 - x;
        let (ii, xx) = (inv * inv, x * x);
        b0.push([inv * ii, 3.0 * x * ii, 3.0 * xx * inv, x * xx]);
        b1.push([-3.0 * ii, 3.0 * ii - 6.0 * x * inv, 6.0 * x * inv - 3.0 * xx, 3.0 * xx]);
    }
    (b0, b1)
}

/// freeglut's `rotOrReflect`: appends the patch's three rotated copies (`copies == 4`) or its mirror image with
/// the rows reversed (`copies == 2`) to `vals`, whose last `n·n` points are the patch.
fn rot_or_reflect(copies: usize, n: usize, vals: &mut Vec<[f32; 3]>) {
    let start = vals.len() - n * n;
    if copies == 4 {
        let turns: [fn([f32; 3]) -> [f32; 3]; 3] =
            [|p| [p[2], p[1], -p[0]], |p| [-p[0], p[1], -p[2]], |p| [-p[2], p[1], p[0]]];
        for f in turns {
            for o in 0..n * n {
                let p = vals[start + o];
                vals.push(f(p));
            }
        }
    } else if copies == 2 {
        for u in 0..n {
            let row = start + (n - u - 1) * n;
            for i in 0..n {
                let p = vals[row + i];
                vals.push([p[0], p[1], -p[2]]);
            }
        }
    }
}

/// Evaluates every patch of `t` at `scale` on an `n`×`n` grid: the vertices, and (`normals`) the normals.
fn eval_teaset(t: &Teaset, scale: f32, n: usize, normals: bool) -> (Vec<[f32; 3]>, Vec<[f32; 3]>) {
    let (b0, b1) = bernstein(n);
    let mut verts = Vec::new();
    let mut norms = Vec::new();
    for (p, patch) in t.patches.iter().enumerate() {
        let copies = if !t.rot_flip {
            1
        } else if p < 6 {
            4
        } else {
            2
        };
        let fix = if !t.normal_fix {
            0
        } else if p == 3 {
            1
        } else if p == 5 {
            2
        } else {
            0
        };
        let mut cp = [[[0.0f32; 3]; 4]; 4];
        for (i, &k) in patch.iter().enumerate() {
            let d = t.points[k as usize];
            cp[i / 4][i % 4] = [d[0] * scale / 2.0, (d[2] - t.z_offset) * scale / 2.0, -d[1] * scale / 2.0];
        }
        for u in 0..n {
            for v in 0..n {
                let (mut vert, mut tan1, mut tan2) = ([0.0f32; 3], [0.0f32; 3], [0.0f32; 3]);
                for i in 0..4 {
                    let (mut v0, mut v1) = ([0.0f32; 3], [0.0f32; 3]);
                    for j in 0..4 {
                        for k in 0..3 {
                            v0[k] += b0[v][j] * cp[i][j][k];
                            v1[k] += b1[v][j] * cp[i][j][k];
                        }
                    }
                    for k in 0..3 {
                        vert[k] += b0[u][i] * v0[k];
                        tan1[k] += b0[u][i] * v1[k];
                        tan2[k] += b1[u][i] * v0[k];
                    }
                }
                verts.push(vert);
                if normals {
                    let mut m = [
                        tan1[1] * tan2[2] - tan1[2] * tan2[1],
                        tan1[2] * tan2[0] - tan1[0] * tan2[2],
                        tan1[0] * tan2[1] - tan1[1] * tan2[0],
                    ];
                    let len = ((m[0] * m[0] + m[1] * m[1] + m[2] * m[2]) as f64).sqrt() as f32;
                    m.iter_mut().for_each(|c| *c /= len);
                    if fix != 0 && u == 0 {
                        m = [0.0, if fix == 1 { 1.0 } else { -1.0 }, 0.0];
                    }
                    norms.push(m);
                }
            }
        }
        rot_or_reflect(copies, n, &mut verts);
        if normals {
            rot_or_reflect(copies, n, &mut norms);
        }
    }
    (verts, norms)
}

/// freeglut's `fghTeaset`: the patches evaluated 8×8 (solid: triangles, with texture coordinates) or 10×10 (wire:
/// line strips along u, then along v, for every patch).
fn teaset(t: &Teaset, scale: f32, solid: bool) -> Geometry {
    let n = if solid { 8 } else { 10 };
    let first = *t.first_scale[solid as usize].get_or_init(|| scale);
    let (verts, norms) = if first.to_bits() == scale.to_bits() {
        eval_teaset(t, scale, n, true)
    } else {
        (eval_teaset(t, scale, n, false).0, eval_teaset(t, first, n, true).1)
    };
    let patches = verts.len() / (n * n);
    let grid = n * n;
    let (texcoords, draws) = if solid {
        let mut tex = Vec::with_capacity(verts.len() * 2);
        for _ in 0..patches {
            for r in 0..n {
                for c in 0..n {
                    tex.extend([r as f32 / (n as f32 - 1.0), c as f32 / (n as f32 - 1.0)]);
                }
            }
        }
        let mut idx = Vec::with_capacity(patches * (n - 1) * (n - 1) * 6);
        for p in 0..patches {
            for r in 0..n - 1 {
                for c in 0..n - 1 {
                    let row1 = (grid * p + r * n + c) as u16;
                    let row2 = row1 + n as u16;
                    idx.extend([row1, row2, row2 + 1, row1, row2 + 1, row1 + 1]);
                }
            }
        }
        let per_part = idx.len();
        (Some(tex), Draws::Elements { mode: GL_TRIANGLES, indices: idx, per_part, loops: None })
    } else {
        let mut idx = Vec::with_capacity(patches * grid * 2);
        for p in 0..patches {
            for c in 0..n {
                idx.extend((0..n).map(|r| (grid * p + r * n + c) as u16));
            }
        }
        for p in 0..patches {
            idx.extend((0..grid).map(|k| (grid * p + k) as u16));
        }
        (None, Draws::Elements { mode: GL_LINE_STRIP, indices: idx, per_part: n, loops: None })
    };
    Geometry {
        vertices: verts.into_iter().flatten().collect(),
        normals: norms.into_iter().flatten().collect(),
        texcoords,
        draws,
    }
}

// The polyhedra's tables: freeglut 3.4's numbers (fg_geometry.c), as f32.

const CUBE: Polyhedron = Polyhedron {
    vertices: &[
        [0.5, 0.5, 0.5],
        [-0.5, 0.5, 0.5],
        [-0.5, -0.5, 0.5],
        [0.5, -0.5, 0.5],
        [0.5, -0.5, -0.5],
        [0.5, 0.5, -0.5],
        [-0.5, 0.5, -0.5],
        [-0.5, -0.5, -0.5],
    ],
    normals: &[[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]],
    faces: &[0, 1, 2, 3, 0, 3, 4, 5, 0, 5, 6, 1, 1, 6, 7, 2, 7, 4, 3, 2, 4, 7, 6, 5],
    edges: 4,
};

/// The golden ratio's φ − 1 and φ, as freeglut writes them.
const DX: f32 = 0.618_033_988_75;
const DZ: f32 = 1.618_033_988_75;
const DN0: f32 = 0.525_731_112_119;
const DN1: f32 = 0.850_650_808_354;

const DODECAHEDRON: Polyhedron = Polyhedron {
    vertices: &[
        [0.0, DZ, DX],
        [-1.0, 1.0, 1.0],
        [-DX, 0.0, DZ],
        [DX, 0.0, DZ],
        [1.0, 1.0, 1.0],
        [0.0, DZ, -DX],
        [1.0, 1.0, -1.0],
        [DX, 0.0, -DZ],
        [-DX, 0.0, -DZ],
        [-1.0, 1.0, -1.0],
        [0.0, -DZ, DX],
        [1.0, -1.0, 1.0],
        [-1.0, -1.0, 1.0],
        [0.0, -DZ, -DX],
        [-1.0, -1.0, -1.0],
        [1.0, -1.0, -1.0],
        [DZ, -DX, 0.0],
        [DZ, DX, 0.0],
        [-DZ, DX, 0.0],
        [-DZ, -DX, 0.0],
    ],
    normals: &[
        [0.0, DN0, DN1],
        [0.0, DN0, -DN1],
        [0.0, -DN0, DN1],
        [0.0, -DN0, -DN1],
        [DN1, 0.0, DN0],
        [-DN1, 0.0, DN0],
        [DN1, 0.0, -DN0],
        [-DN1, 0.0, -DN0],
        [DN0, DN1, 0.0],
        [DN0, -DN1, 0.0],
        [-DN0, DN1, 0.0],
        [-DN0, -DN1, 0.0],
    ],
    faces: &[
        0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 3, 2, 12, 13, 14, 8, 7, 15, 3, 11, 16, 17, 4, 2, 1, 18, 19, 12, 7, 6, 17,
        16, 15, 8, 14, 19, 18, 9, 17, 6, 5, 0, 4, 16, 11, 10, 13, 15, 18, 1, 0, 5, 9, 19, 14, 13, 10, 12,
    ],
    edges: 5,
};

const ICOSAHEDRON: Polyhedron = Polyhedron {
    vertices: &[
        [1.0, 0.0, 0.0],
        [0.447_213_595_500, 0.894_427_191_000, 0.0],
        [0.447_213_595_500, 0.276_393_202_252, 0.850_650_808_354],
        [0.447_213_595_500, -0.723_606_797_748, 0.525_731_112_119],
        [0.447_213_595_500, -0.723_606_797_748, -0.525_731_112_119],
        [0.447_213_595_500, 0.276_393_202_252, -0.850_650_808_354],
        [-0.447_213_595_500, -0.894_427_191_000, 0.0],
        [-0.447_213_595_500, -0.276_393_202_252, 0.850_650_808_354],
        [-0.447_213_595_500, 0.723_606_797_748, 0.525_731_112_119],
        [-0.447_213_595_500, 0.723_606_797_748, -0.525_731_112_119],
        [-0.447_213_595_500, -0.276_393_202_252, -0.850_650_808_354],
        [-1.0, 0.0, 0.0],
    ],
    normals: &[
        [0.760_845_213_037_948, 0.470_228_201_835_026, 0.341_640_786_498_800],
        [0.760_845_213_036_861, -0.179_611_190_632_978, 0.552_786_404_500_000],
        [0.760_845_213_033_849, -0.581_234_022_404_097, 0.0],
        [0.760_845_213_036_861, -0.179_611_190_632_978, -0.552_786_404_500_000],
        [0.760_845_213_037_948, 0.470_228_201_835_026, -0.341_640_786_498_800],
        [0.179_611_190_628_666, 0.760_845_213_037_948, 0.552_786_404_498_399],
        [0.179_611_190_634_277, -0.290_617_011_204_044, 0.894_427_191_000_000],
        [0.179_611_190_633_958, -0.940_456_403_667_806, 0.0],
        [0.179_611_190_634_278, -0.290_617_011_204_044, -0.894_427_191_000_000],
        [0.179_611_190_628_666, 0.760_845_213_037_948, -0.552_786_404_498_399],
        [-0.179_611_190_633_958, 0.940_456_403_667_806, 0.0],
        [-0.179_611_190_634_277, 0.290_617_011_204_044, 0.894_427_191_000_000],
        [-0.179_611_190_628_666, -0.760_845_213_037_948, 0.552_786_404_498_399],
        [-0.179_611_190_628_666, -0.760_845_213_037_948, -0.552_786_404_498_399],
        [-0.179_611_190_634_277, 0.290_617_011_204_044, -0.894_427_191_000_000],
        [-0.760_845_213_036_861, 0.179_611_190_632_978, -0.552_786_404_500_000],
        [-0.760_845_213_033_849, 0.581_234_022_404_097, 0.0],
        [-0.760_845_213_036_861, 0.179_611_190_632_978, 0.552_786_404_500_000],
        [-0.760_845_213_037_948, -0.470_228_201_835_026, 0.341_640_786_498_800],
        [-0.760_845_213_037_948, -0.470_228_201_835_026, -0.341_640_786_498_800],
    ],
    faces: &[
        0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 1, 1, 8, 2, 2, 7, 3, 3, 6, 4, 4, 10, 5, 5, 9, 1, 1, 9, 8, 2, 8, 7, 3,
        7, 6, 4, 6, 10, 5, 10, 9, 11, 9, 10, 11, 8, 9, 11, 7, 8, 11, 6, 7, 11, 10, 6,
    ],
    edges: 3,
};

/// √(1/3), as freeglut writes it.
const R3: f32 = 0.577_350_269_189;

const OCTAHEDRON: Polyhedron = Polyhedron {
    vertices: &[
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, -1.0],
    ],
    normals: &[
        [R3, R3, R3],
        [R3, R3, -R3],
        [R3, -R3, R3],
        [R3, -R3, -R3],
        [-R3, R3, R3],
        [-R3, R3, -R3],
        [-R3, -R3, R3],
        [-R3, -R3, -R3],
    ],
    faces: &[0, 1, 2, 0, 5, 1, 0, 2, 4, 0, 4, 5, 3, 2, 1, 3, 1, 5, 3, 4, 2, 3, 5, 4],
    edges: 3,
};

/// √2/2 and √2/4, as freeglut writes them.
#[allow(clippy::approx_constant)] // freeglut's decimal, kept as written
const S2: f32 = 0.707_106_781_187;
const S4: f32 = 0.353_553_390_594;

const RHOMBIC_DODECAHEDRON: Polyhedron = Polyhedron {
    vertices: &[
        [0.0, 0.0, 1.0],
        [S2, 0.0, 0.5],
        [0.0, S2, 0.5],
        [-S2, 0.0, 0.5],
        [0.0, -S2, 0.5],
        [S2, S2, 0.0],
        [-S2, S2, 0.0],
        [-S2, -S2, 0.0],
        [S2, -S2, 0.0],
        [S2, 0.0, -0.5],
        [0.0, S2, -0.5],
        [-S2, 0.0, -0.5],
        [0.0, -S2, -0.5],
        [0.0, 0.0, -1.0],
    ],
    normals: &[
        [S4, S4, 0.5],
        [-S4, S4, 0.5],
        [-S4, -S4, 0.5],
        [S4, -S4, 0.5],
        [0.0, 1.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [1.0, 0.0, 0.0],
        [S4, S4, -0.5],
        [-S4, S4, -0.5],
        [-S4, -S4, -0.5],
        [S4, -S4, -0.5],
    ],
    faces: &[
        0, 1, 5, 2, 0, 2, 6, 3, 0, 3, 7, 4, 0, 4, 8, 1, 5, 10, 6, 2, 6, 11, 7, 3, 7, 12, 8, 4, 8, 9, 5, 1, 5, 9, 13,
        10, 6, 10, 13, 11, 7, 11, 13, 12, 8, 12, 13, 9,
    ],
    edges: 4,
};

/// 1/3, 2√2/3, √2/3 and √6/3, as freeglut writes them.
const T1: f32 = 0.333_333_333_333;
const T2: f32 = 0.942_809_041_582;
const T3: f32 = 0.471_404_520_791;
const T4: f32 = 0.816_496_580_928;

const TETRAHEDRON_VERTICES: [[f32; 3]; 4] = [[1.0, 0.0, 0.0], [-T1, T2, 0.0], [-T1, -T3, T4], [-T1, -T3, -T4]];
const TETRAHEDRON_NORMALS: [[f32; 3]; 4] = [[-1.0, 0.0, 0.0], [T1, -T2, 0.0], [T1, T3, -T4], [T1, T3, T4]];
const TETRAHEDRON_FACES: [u8; 12] = [1, 3, 2, 0, 2, 3, 0, 3, 1, 0, 1, 2];

const TETRAHEDRON: Polyhedron =
    Polyhedron { vertices: &TETRAHEDRON_VERTICES, normals: &TETRAHEDRON_NORMALS, faces: &TETRAHEDRON_FACES, edges: 3 };

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circle_table_matches_freeglut_rules() {
        let (s, c) = circle_table(4, false);
        assert_eq!(s.len(), 5);
        assert_eq!((s[0], c[0]), (0.0, 1.0));
        assert_eq!((s[4], c[4]), (0.0, 1.0)); // the copy of the first
        assert_eq!(s[1], ((2.0 * std::f64::consts::PI as f32 / 4.0) as f64).sin() as f32);
        let (s, c) = circle_table(3, true);
        assert_eq!((s[3], c[3]), (0.0, -1.0));
        let (s, _) = circle_table(-4, false);
        assert!(s[1] < 0.0); // backwards
    }

    #[test]
    fn degenerate_arguments_draw_nothing_or_what_freeglut_draws() {
        assert!(geometry(&Shape::Sphere { radius: 1.0, slices: 0, stacks: 4 }, true).is_none());
        assert!(geometry(&Shape::Sphere { radius: 1.0, slices: 4, stacks: 1 }, true).is_none());
        assert!(geometry(&Shape::Sphere { radius: 1.0, slices: -3, stacks: 4 }, false).is_none());
        assert!(geometry(&Shape::Sphere { radius: 1.0, slices: 100_000, stacks: 100_000 }, true).is_none());
        assert!(geometry(&Shape::Cone { base: 1.0, height: 1.0, slices: 4, stacks: 0 }, true).is_none());
        assert!(geometry(&Shape::Cylinder { radius: 1.0, height: 1.0, slices: i32::MAX, stacks: 2 }, true).is_none());
        assert!(geometry(&Shape::Torus { inner: 1.0, outer: 2.0, sides: 1, rings: 4 }, true).is_none());
        // Few vertices, but a million strips (and loops): past the draw-call bound.
        assert!(geometry(&Shape::Sphere { radius: 1.0, slices: 1, stacks: 1_000_000 }, true).is_none());
        assert!(geometry(&Shape::Sphere { radius: 1.0, slices: 1, stacks: 1_000_000 }, false).is_none());
        assert!(geometry(&Shape::Sphere { radius: 1.0, slices: 1, stacks: 100_000 }, true).is_some());
        let s = |levels| Shape::SierpinskiSponge { levels, offset: [0.0; 3], scale: 1.0 };
        assert!(geometry(&s(-1), true).is_none());
        assert!(geometry(&s(MAX_SPONGE_LEVELS + 1), true).is_none());
        assert_eq!(geometry(&s(2), true).unwrap().vertices.len(), 16 * 12 * 3);
        // slices 1 is drawn (degenerate), as freeglut draws it.
        let g = geometry(&Shape::Sphere { radius: 1.0, slices: 1, stacks: 3 }, true).unwrap();
        assert_eq!(g.vertices.len(), 4 * 3);
        // A zero cube is drawn, every vertex at the origin.
        assert!(geometry(&Shape::Cube { size: 0.0 }, true).unwrap().vertices.iter().all(|&v| v == 0.0));
    }

    #[test]
    fn sphere_strips_and_lines_have_freeglut_counts() {
        let g = geometry(&Shape::Sphere { radius: 2.0, slices: 5, stacks: 4 }, true).unwrap();
        assert_eq!(g.vertices.len(), (5 * 3 + 2) * 3);
        assert_eq!(&g.vertices[..3], &[0.0, 0.0, 2.0]);
        let Draws::Elements { mode, indices, per_part, .. } = g.draws else { panic!() };
        assert_eq!((mode, per_part, indices.len()), (GL_TRIANGLE_STRIP, 12, 12 * 4));
        assert_eq!(&indices[..4], &[1, 0, 2, 0]);
        let g = geometry(&Shape::Sphere { radius: 2.0, slices: 5, stacks: 4 }, false).unwrap();
        let Draws::Elements { mode, per_part, loops, .. } = g.draws else { panic!() };
        assert_eq!((mode, per_part), (GL_LINE_STRIP, 5));
        assert_eq!(loops.unwrap().0.len(), 5 * 3);
    }

    #[test]
    fn indices_wrap_as_glushort() {
        // 300 × 300 sphere: 89 702 vertices, more than a GLushort can name.
        let g = geometry(&Shape::Sphere { radius: 1.0, slices: 300, stacks: 300 }, true).unwrap();
        let Draws::Elements { indices, .. } = g.draws else { panic!() };
        let last = (300 * 299 + 2 - 1) as u32;
        assert_eq!(*indices.last().unwrap() as u32, (1 + 298 * 300) % 65536);
        assert_eq!(indices[indices.len() - 2] as u32, last % 65536);
    }

    #[test]
    fn teaset_sizes_and_normals() {
        let g = geometry(&Shape::Teapot { size: 1.0 }, true).unwrap();
        assert_eq!(g.vertices.len(), 8 * 8 * 32 * 3);
        assert_eq!(g.texcoords.as_ref().unwrap().len(), 8 * 8 * 32 * 2);
        for n in g.normals.chunks(3) {
            let l = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
            assert!((l - 1.0).abs() < 1e-5, "{n:?}");
        }
        let g = geometry(&Shape::Teacup { size: 1.0 }, false).unwrap();
        assert_eq!(g.vertices.len(), 10 * 10 * 26 * 3);
        let g = geometry(&Shape::Teaspoon { size: 1.0 }, true).unwrap();
        assert_eq!(g.vertices.len(), 8 * 8 * 16 * 3);
    }
}
