//! The C type names of `<GL/gl.h>`. The generated headers declare them with the same typedefs.

#![allow(non_camel_case_types, missing_docs, dead_code)]

pub type GLenum = u32;
pub type GLboolean = u8;
pub type GLbitfield = u32;
pub type GLvoid = libc::c_void;
pub type GLbyte = i8;
pub type GLshort = i16;
pub type GLint = i32;
pub type GLubyte = u8;
pub type GLushort = u16;
pub type GLuint = u32;
pub type GLsizei = i32;
pub type GLfloat = f32;
pub type GLclampf = f32;
pub type GLdouble = f64;
pub type GLclampd = f64;
/// GLsizeiptr (GL 1.5): a size in bytes as wide as a pointer.
pub type GLsizeiptr = isize;
/// GLintptr (GL 1.5): an offset in bytes as wide as a pointer.
pub type GLintptr = isize;
