//! The blending, logic-op and alpha-test state of the colour-buffer group (GL 1.5 §4.1.4, §4.1.8, §4.1.10;
//! tables 6.21): the factors of glBlendFunc and glBlendFuncSeparate, the equations of glBlendEquation and
//! glBlendEquationSeparate, and the sixteen logic ops, as GLenum-checked types.
//!
//! Mesa 22.3 accepts every factor as source and as destination (GL_SRC_ALPHA_SATURATE too, since llvmpipe has
//! ARB_blend_func_extended, and that extension's GL_SRC1_* factors); the equations are GL_FUNC_ADD,
//! GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN and GL_MAX.

use crate::enums::*;
use crate::error::gl_enum;

gl_enum! {
    /// A blend factor (glBlendFunc, glBlendFuncSeparate; GL 1.5 table 4.2).
    ///
    /// ```
    /// # use softgl::{GlError, state::BlendFactor, enums::GL_SRC_ALPHA_SATURATE};
    /// assert_eq!(BlendFactor::try_from(GL_SRC_ALPHA_SATURATE), Ok(BlendFactor::SrcAlphaSaturate));
    /// assert_eq!(BlendFactor::try_from(1), Ok(BlendFactor::One));
    /// assert_eq!(BlendFactor::try_from(2), Err(GlError::InvalidEnum));
    /// ```
    BlendFactor {
        /// GL_ZERO
        Zero = GL_ZERO,
        /// GL_ONE
        One = GL_ONE,
        /// GL_SRC_COLOR
        SrcColor = GL_SRC_COLOR,
        /// GL_ONE_MINUS_SRC_COLOR
        OneMinusSrcColor = GL_ONE_MINUS_SRC_COLOR,
        /// GL_SRC_ALPHA
        SrcAlpha = GL_SRC_ALPHA,
        /// GL_ONE_MINUS_SRC_ALPHA
        OneMinusSrcAlpha = GL_ONE_MINUS_SRC_ALPHA,
        /// GL_DST_ALPHA
        DstAlpha = GL_DST_ALPHA,
        /// GL_ONE_MINUS_DST_ALPHA
        OneMinusDstAlpha = GL_ONE_MINUS_DST_ALPHA,
        /// GL_DST_COLOR
        DstColor = GL_DST_COLOR,
        /// GL_ONE_MINUS_DST_COLOR
        OneMinusDstColor = GL_ONE_MINUS_DST_COLOR,
        /// GL_SRC_ALPHA_SATURATE: min(As, 1 − Ad) for colour, 1 for alpha.
        SrcAlphaSaturate = GL_SRC_ALPHA_SATURATE,
        /// GL_CONSTANT_COLOR (glBlendColor)
        ConstantColor = GL_CONSTANT_COLOR,
        /// GL_ONE_MINUS_CONSTANT_COLOR
        OneMinusConstantColor = GL_ONE_MINUS_CONSTANT_COLOR,
        /// GL_CONSTANT_ALPHA
        ConstantAlpha = GL_CONSTANT_ALPHA,
        /// GL_ONE_MINUS_CONSTANT_ALPHA
        OneMinusConstantAlpha = GL_ONE_MINUS_CONSTANT_ALPHA,
        /// GL_SRC1_COLOR (accepted as Mesa does; fixed function has no second colour output: softgl blends it as
        /// zero, where llvmpipe reads an undefined value)
        Src1Color = GL_SRC1_COLOR,
        /// GL_ONE_MINUS_SRC1_COLOR (as GL_SRC1_COLOR: one)
        OneMinusSrc1Color = GL_ONE_MINUS_SRC1_COLOR,
        /// GL_SRC1_ALPHA (as GL_SRC1_COLOR: zero)
        Src1Alpha = GL_SRC1_ALPHA,
        /// GL_ONE_MINUS_SRC1_ALPHA (as GL_SRC1_COLOR: one)
        OneMinusSrc1Alpha = GL_ONE_MINUS_SRC1_ALPHA,
    }
}

gl_enum! {
    /// A blend equation (glBlendEquation, glBlendEquationSeparate; GL 1.5 §4.1.8).
    ///
    /// ```
    /// # use softgl::{GlError, state::BlendEquation, enums::{GL_FUNC_ADD, GL_LOGIC_OP}};
    /// assert_eq!(BlendEquation::try_from(GL_FUNC_ADD), Ok(BlendEquation::Add));
    /// assert_eq!(BlendEquation::try_from(GL_LOGIC_OP), Err(GlError::InvalidEnum)); // as Mesa 22
    /// ```
    BlendEquation {
        /// GL_FUNC_ADD
        Add = GL_FUNC_ADD,
        /// GL_FUNC_SUBTRACT: source minus destination.
        Subtract = GL_FUNC_SUBTRACT,
        /// GL_FUNC_REVERSE_SUBTRACT: destination minus source.
        ReverseSubtract = GL_FUNC_REVERSE_SUBTRACT,
        /// GL_MIN (the factors are not used)
        Min = GL_MIN,
        /// GL_MAX (the factors are not used)
        Max = GL_MAX,
    }
}

gl_enum! {
    /// A logic op (glLogicOp; GL 1.5 table 4.5): s is the fragment's colour, d the stored one.
    ///
    /// ```
    /// # use softgl::{GlError, state::LogicOp, enums::GL_XOR};
    /// assert_eq!(LogicOp::try_from(GL_XOR), Ok(LogicOp::Xor));
    /// assert_eq!(LogicOp::Xor.apply(0b1100, 0b1010), 0b0110);
    /// assert_eq!(LogicOp::OrInverted.apply(0, 0), u32::MAX);
    /// ```
    LogicOp {
        /// GL_CLEAR: 0
        Clear = GL_CLEAR,
        /// GL_AND: s ∧ d
        And = GL_AND,
        /// GL_AND_REVERSE: s ∧ ¬d
        AndReverse = GL_AND_REVERSE,
        /// GL_COPY: s
        Copy = GL_COPY,
        /// GL_AND_INVERTED: ¬s ∧ d
        AndInverted = GL_AND_INVERTED,
        /// GL_NOOP: d
        Noop = GL_NOOP,
        /// GL_XOR: s ⊕ d
        Xor = GL_XOR,
        /// GL_OR: s ∨ d
        Or = GL_OR,
        /// GL_NOR: ¬(s ∨ d)
        Nor = GL_NOR,
        /// GL_EQUIV: ¬(s ⊕ d)
        Equiv = GL_EQUIV,
        /// GL_INVERT: ¬d
        Invert = GL_INVERT,
        /// GL_OR_REVERSE: s ∨ ¬d
        OrReverse = GL_OR_REVERSE,
        /// GL_COPY_INVERTED: ¬s
        CopyInverted = GL_COPY_INVERTED,
        /// GL_OR_INVERTED: ¬s ∨ d
        OrInverted = GL_OR_INVERTED,
        /// GL_NAND: ¬(s ∧ d)
        Nand = GL_NAND,
        /// GL_SET: all ones
        Set = GL_SET,
    }
}

impl LogicOp {
    /// The op on packed pixels (any width: it is bitwise).
    #[inline(always)]
    pub fn apply(self, s: u32, d: u32) -> u32 {
        match self {
            LogicOp::Clear => 0,
            LogicOp::And => s & d,
            LogicOp::AndReverse => s & !d,
            LogicOp::Copy => s,
            LogicOp::AndInverted => !s & d,
            LogicOp::Noop => d,
            LogicOp::Xor => s ^ d,
            LogicOp::Or => s | d,
            LogicOp::Nor => !(s | d),
            LogicOp::Equiv => !(s ^ d),
            LogicOp::Invert => !d,
            LogicOp::OrReverse => s | !d,
            LogicOp::CopyInverted => !s,
            LogicOp::OrInverted => !s | d,
            LogicOp::Nand => !(s & d),
            LogicOp::Set => u32::MAX,
        }
    }
}
