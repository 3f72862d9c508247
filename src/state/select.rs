//! Selection and feedback state (GL 1.5 §5.2, §5.3; Mesa's `gl_selection` and `gl_feedback`): the render mode,
//! the name stack, the hit flag with its depth range, and the two buffers' records. It belongs to no glPushAttrib
//! group.
//!
//! The records are kept here, at most as many as the buffer the program gave holds (`SelectBuffer::values`,
//! `FeedbackBuffer::values`), while the count goes on past it as Mesa's does (so that glRenderMode can answer −1);
//! the C boundary copies them into the program's memory when glRenderMode leaves the mode, and the safe API hands
//! them back from `Context::render_mode`.

use crate::enums::*;
use crate::error::gl_enum;
use glam::Vec4;

/// GL_MAX_NAME_STACK_DEPTH, as Mesa's MAX_NAME_STACK_DEPTH.
pub const MAX_NAME_STACK_DEPTH: usize = 64;

gl_enum! {
    /// glRenderMode.
    ///
    /// ```
    /// # use softgl::state::select::RenderMode;
    /// assert_eq!(RenderMode::try_from(softgl::enums::GL_SELECT), Ok(RenderMode::Select));
    /// ```
    RenderMode {
        /// GL_RENDER: primitives are rasterized.
        Render = GL_RENDER,
        /// GL_SELECT: primitives set the hit flag; hit records go to the selection buffer.
        Select = GL_SELECT,
        /// GL_FEEDBACK: primitives are written to the feedback buffer as tokens and vertices.
        Feedback = GL_FEEDBACK,
    }
}

gl_enum! {
    /// glFeedbackBuffer's type: what each feedback vertex holds (GL 1.5 Table 5.2).
    FeedbackType {
        /// x, y.
        TwoD = GL_2D,
        /// x, y, z.
        ThreeD = GL_3D,
        /// x, y, z, then r, g, b, a.
        ThreeDColor = GL_3D_COLOR,
        /// x, y, z, r, g, b, a, then s, t, r, q.
        ThreeDColorTexture = GL_3D_COLOR_TEXTURE,
        /// x, y, z, w, r, g, b, a, s, t, r, q.
        FourDColorTexture = GL_4D_COLOR_TEXTURE,
    }
}

impl FeedbackType {
    /// (z, w, colour, texture coordinates): which parts follow x and y.
    pub fn parts(self) -> (bool, bool, bool, bool) {
        match self {
            FeedbackType::TwoD => (false, false, false, false),
            FeedbackType::ThreeD => (true, false, false, false),
            FeedbackType::ThreeDColor => (true, false, true, false),
            FeedbackType::ThreeDColorTexture => (true, false, true, true),
            FeedbackType::FourDColorTexture => (true, true, true, true),
        }
    }
}

/// The selection buffer (glSelectBuffer) and what has been written to it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SelectBuffer {
    /// GL_SELECTION_BUFFER_SIZE.
    pub size: usize,
    /// GL_SELECTION_BUFFER_POINTER: the program's buffer, as an address (0: none, or a Rust caller's).
    pub address: usize,
    /// The values written since the buffer was given or the mode was last left, at most `size`.
    pub values: Vec<u32>,
    /// How many values have been written, counting those past the end (Mesa's BufferCount).
    pub count: usize,
    /// Hit records written (Mesa's Hits).
    pub hits: i32,
}

/// The feedback buffer (glFeedbackBuffer) and what has been written to it.
#[derive(Clone, Debug, PartialEq)]
pub struct FeedbackBuffer {
    /// GL_FEEDBACK_BUFFER_SIZE.
    pub size: usize,
    /// GL_FEEDBACK_BUFFER_TYPE.
    pub ty: FeedbackType,
    /// GL_FEEDBACK_BUFFER_POINTER: the program's buffer, as an address (0: none, or a Rust caller's).
    pub address: usize,
    /// The values written since the buffer was given or the mode was last left, at most `size`.
    pub values: Vec<f32>,
    /// How many values have been written, counting those past the end (Mesa's Feedback.Count).
    pub count: usize,
}

impl Default for FeedbackBuffer {
    fn default() -> Self {
        FeedbackBuffer { size: 0, ty: FeedbackType::TwoD, address: 0, values: Vec::new(), count: 0 }
    }
}

/// Selection and feedback (no attribute group).
#[derive(Clone, Debug, PartialEq)]
pub struct SelectState {
    /// GL_RENDER_MODE.
    pub mode: RenderMode,
    /// The name stack (GL_NAME_STACK_DEPTH is its length, at most `MAX_NAME_STACK_DEPTH`).
    pub names: Vec<u32>,
    /// Whether a primitive (or raster position) has been selected since the last hit record.
    pub hit: bool,
    /// The least window z of the hit's primitives (1 when none).
    pub hit_min: f32,
    /// The greatest window z of the hit's primitives.
    pub hit_max: f32,
    /// The selection buffer.
    pub select: SelectBuffer,
    /// The feedback buffer.
    pub feedback: FeedbackBuffer,
    /// A GL_LINE_RESET_TOKEN is due before the next line (Mesa's feedback stage's reset_stipple_counter flag,
    /// set by the unfilled stage when a polygon drawn as lines starts a new stipple; it outlives render modes,
    /// as the stage does).
    pub line_reset: bool,
}

impl Default for SelectState {
    fn default() -> Self {
        SelectState {
            mode: RenderMode::Render,
            names: Vec::new(),
            hit: false,
            hit_min: 1.0,
            hit_max: 0.0,
            select: SelectBuffer::default(),
            feedback: FeedbackBuffer::default(),
            line_reset: false,
        }
    }
}

/// Depth in [0, 1] as a hit record holds it: (GLuint)((GLfloat)0xffffffff · z) in Mesa's write_hit_record, the
/// product rounded to f32 (so 1.0 gives 2^32) and converted as x86-64's C compilers convert a float to an
/// unsigned int (through a 64-bit signed integer, keeping the low 32 bits): z = 1 gives 0.
pub fn hit_depth(z: f32) -> u32 {
    let p = u32::MAX as f32 * z;
    // `as i64` saturates where the C conversion is undefined (beyond ±2^63, NaN: 0); depths are in [0, 1].
    (p as i64) as u32
}

impl SelectState {
    /// Appends one value to the selection buffer (Mesa's write_record): stored while there is room, counted
    /// always.
    fn write_record(&mut self, v: u32) {
        let s = &mut self.select;
        if s.count < s.size {
            s.values.push(v);
        }
        s.count += 1;
    }

    /// Notes a selected primitive vertex or raster position at window depth `z` (Mesa's _mesa_update_hitflag).
    pub fn update_hit(&mut self, z: f32) {
        self.hit = true;
        if z < self.hit_min {
            self.hit_min = z;
        }
        if z > self.hit_max {
            self.hit_max = z;
        }
    }

    /// Writes the hit record (the name count, min and max depth, the names) and clears the hit (Mesa's
    /// write_hit_record).
    pub fn write_hit_record(&mut self) {
        let (zmin, zmax) = (hit_depth(self.hit_min), hit_depth(self.hit_max));
        self.write_record(self.names.len() as u32);
        self.write_record(zmin);
        self.write_record(zmax);
        for i in 0..self.names.len() {
            self.write_record(self.names[i]);
        }
        self.select.hits += 1;
        self.hit = false;
        self.hit_min = 1.0;
        self.hit_max = -1.0;
    }

    /// Writes the pending hit record, if there is a hit (before the name stack changes).
    pub fn flush_hit(&mut self) {
        if self.hit {
            self.write_hit_record();
        }
    }

    /// Appends one value to the feedback buffer (Mesa's _mesa_feedback_token): stored while there is room,
    /// counted always.
    pub fn feedback_token(&mut self, v: f32) {
        let f = &mut self.feedback;
        if f.count < f.size {
            f.values.push(v);
        }
        f.count += 1;
    }

    /// Appends one feedback vertex (Mesa's _mesa_feedback_vertex): window x, y (y up from the bottom row), then as
    /// the buffer's type asks z, w, the colour and the texture coordinates.
    pub fn feedback_vertex(&mut self, win: Vec4, color: Vec4, tex: Vec4) {
        let (z, w, c, t) = self.feedback.ty.parts();
        self.feedback_token(win.x);
        self.feedback_token(win.y);
        if z {
            self.feedback_token(win.z);
        }
        if w {
            self.feedback_token(win.w);
        }
        if c {
            color.to_array().into_iter().for_each(|v| self.feedback_token(v));
        }
        if t {
            tex.to_array().into_iter().for_each(|v| self.feedback_token(v));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Depths scale as Mesa's float product and unsigned conversion give them.
    #[test]
    fn hit_depths_scale_as_mesa() {
        assert_eq!(hit_depth(0.0), 0);
        assert_eq!(hit_depth(0.5), 0x8000_0000);
        // (float)0xffffffff is 2^32: depth 1 wraps to 0 as the C conversion does on x86-64.
        assert_eq!(hit_depth(1.0), 0);
        assert_eq!(hit_depth(0.25), 0x4000_0000);
    }

    /// Records past the buffer's end are counted but not stored.
    #[test]
    fn records_past_the_end_are_counted() {
        let mut s = SelectState::default();
        s.select.size = 4;
        s.names = vec![7, 8];
        s.update_hit(0.5);
        s.update_hit(0.25);
        s.write_hit_record();
        assert_eq!(s.select.values, vec![2, 0x4000_0000, 0x8000_0000, 7]);
        assert_eq!((s.select.count, s.select.hits, s.hit), (5, 1, false));
        s.feedback.size = 3;
        s.feedback.ty = FeedbackType::ThreeDColor;
        s.feedback_vertex(Vec4::new(1.0, 2.0, 0.5, 1.0), Vec4::ONE, Vec4::W);
        assert_eq!((s.feedback.values.clone(), s.feedback.count), (vec![1.0, 2.0, 0.5], 7));
    }
}
