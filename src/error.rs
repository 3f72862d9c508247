//! GL errors (GL 1.5 §2.5) and the enum decoding that produces them.

use crate::enums::*;

/// A GL error, as glGetError reports it.
///
/// ```
/// # use softgl::{Context, ContextConfig, GlError};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// let e = ctx.line_width(0.0).unwrap_err();
/// assert_eq!(e, GlError::InvalidValue);
/// assert_eq!(e.to_string(), "invalid value"); // gluErrorString's wording
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GlError {
    /// GL_INVALID_ENUM: an enumerated argument is out of range.
    InvalidEnum,
    /// GL_INVALID_VALUE: a numeric argument is out of range.
    InvalidValue,
    /// GL_INVALID_OPERATION: the command is not allowed in the current state (e.g. between glBegin and glEnd).
    InvalidOperation,
    /// GL_STACK_OVERFLOW: a push onto a full stack.
    StackOverflow,
    /// GL_STACK_UNDERFLOW: a pop from a stack holding one entry.
    StackUnderflow,
    /// GL_OUT_OF_MEMORY: an allocation failed, or an internal panic was caught at the C boundary.
    OutOfMemory,
}

impl GlError {
    /// The GLenum that glGetError returns for this error.
    ///
    /// ```
    /// # use softgl::GlError;
    /// assert_eq!(GlError::InvalidEnum.code(), 0x0500);
    /// assert_eq!(GlError::StackOverflow.code(), softgl::enums::GL_STACK_OVERFLOW);
    /// ```
    pub fn code(self) -> u32 {
        match self {
            GlError::InvalidEnum => GL_INVALID_ENUM,
            GlError::InvalidValue => GL_INVALID_VALUE,
            GlError::InvalidOperation => GL_INVALID_OPERATION,
            GlError::StackOverflow => GL_STACK_OVERFLOW,
            GlError::StackUnderflow => GL_STACK_UNDERFLOW,
            GlError::OutOfMemory => GL_OUT_OF_MEMORY,
        }
    }
}

impl std::fmt::Display for GlError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let s = match self {
            GlError::InvalidEnum => "invalid enumerant",
            GlError::InvalidValue => "invalid value",
            GlError::InvalidOperation => "invalid operation",
            GlError::StackOverflow => "stack overflow",
            GlError::StackUnderflow => "stack underflow",
            GlError::OutOfMemory => "out of memory",
        };
        f.write_str(s)
    }
}

impl std::error::Error for GlError {}

/// Declares a typed GL enum with its GLenum values and a `TryFrom<u32>` that fails with GL_INVALID_ENUM.
macro_rules! gl_enum {
    ($(#[$meta:meta])* $name:ident { $($(#[$vmeta:meta])* $variant:ident = $value:expr),+ $(,)? }) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name { $($(#[$vmeta])* $variant),+ }

        impl TryFrom<u32> for $name {
            type Error = $crate::error::GlError;
            fn try_from(v: u32) -> Result<Self, Self::Error> {
                $(if v == $value { return Ok($name::$variant); })+
                Err($crate::error::GlError::InvalidEnum)
            }
        }

        impl From<$name> for u32 {
            fn from(v: $name) -> u32 {
                match v { $($name::$variant => $value),+ }
            }
        }
    };
}
pub(crate) use gl_enum;
