//! The imaging subset (GL 1.5 §3.6.3, ARB_imaging: colour tables, convolution, histogram, minmax, the colour
//! matrix) as Mesa 22.3 has it: not exposed (no GL_ARB_imaging in GL_EXTENSIONS), every entry point GL_INVALID_
//! OPERATION whatever its arguments (also while a display list is compiled: nothing is recorded), the
//! capabilities (GL_COLOR_TABLE, GL_CONVOLUTION_1D, GL_HISTOGRAM, ...) and queries (GL_MAX_CONVOLUTION_WIDTH,
//! GL_COLOR_MATRIX, GL_POST_CONVOLUTION_*_SCALE, ...) GL_INVALID_ENUM, glMatrixMode(GL_COLOR) GL_INVALID_ENUM.
//! GL_MIN / GL_MAX blending and glBlendColor, which ARB_imaging also names, are GL 1.4 core and work.

use super::*;

impl<C: ColorStorage> Context<C> {
    /// Any command of the imaging subset (glColorTable, glConvolutionFilter2D, glHistogram, glGetMinmax, ...): it
    /// does nothing, and its output parameters are left alone.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.imaging_subset(), Err(GlError::InvalidOperation));
    /// ```
    ///
    /// # Errors
    /// Always GL_INVALID_OPERATION, as Mesa 22.3.
    pub fn imaging_subset(&mut self) -> Result<(), GlError> {
        self.record(Err(GlError::InvalidOperation))
    }
}
