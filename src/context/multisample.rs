//! Multisampling (GL 1.5 §3.2.1, ARB_multisample): glSampleCoverage and the multisample group's state. OSMesa's
//! buffers have no multisample buffer (GL_SAMPLE_BUFFERS is 0), so, as in Mesa, the state is kept and queried but
//! changes nothing that is drawn.

use super::*;

impl<C: ColorStorage> Context<C> {
    /// glSampleCoverage: GL_SAMPLE_COVERAGE_VALUE (clamped to [0, 1], NaN as 0, as Mesa's CLAMP) and
    /// GL_SAMPLE_COVERAGE_INVERT.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.sample_coverage(2.0, true).unwrap();
    /// assert_eq!((ctx.state().multisample.coverage_value, ctx.state().multisample.coverage_invert), (1.0, true));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn sample_coverage(&mut self, value: f32, invert: bool) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            c.state.multisample.coverage_value = clamp01(value as f64) as f32;
            c.state.multisample.coverage_invert = invert;
            Ok(())
        })
    }
}
