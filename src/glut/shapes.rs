//! GLUT's geometric shapes (glutSolid* / glutWire*): a stub that draws nothing. Helper "shapes" writes the real
//! module with this interface; the lead takes its file at merge.

use crate::Context;
use crate::framebuffer::ColorStorage;

/// A GLUT shape and its parameters, as the glutSolid*/glutWire* entry points take them.
#[derive(Clone, Debug, PartialEq)]
#[allow(missing_docs)]
pub enum Shape {
    Sphere { radius: f64, slices: i32, stacks: i32 },
    Cube { size: f64 },
    Cone { base: f64, height: f64, slices: i32, stacks: i32 },
    Torus { inner: f64, outer: f64, sides: i32, rings: i32 },
    Dodecahedron,
    Octahedron,
    Tetrahedron,
    Icosahedron,
    RhombicDodecahedron,
    SierpinskiSponge { levels: i32, offset: [f64; 3], scale: f64 },
    Cylinder { radius: f64, height: f64, slices: i32, stacks: i32 },
    Teapot { size: f64 },
    Teacup { size: f64 },
    Teaspoon { size: f64 },
}

/// Emits the shape's GL commands through ctx.submit(Command::...) so display-list compilation records them.
/// (Stub: draws nothing.)
pub fn draw<C: ColorStorage>(ctx: &mut Context<C>, shape: &Shape, solid: bool) {
    let _ = (ctx, shape, solid);
}
