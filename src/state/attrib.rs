//! The attribute stacks (GL 1.5 §6.1.14): glPushAttrib saves a clone of each group its mask names, glPopAttrib
//! restores exactly those; glPushClientAttrib / glPopClientAttrib do the same for the client groups. A stack entry
//! is the mask and the saved group structs.
//!
//! Choices where the spec leaves room, checked against Mesa's `main/attrib.c` and the installed OSMesa:
//! * Every bit is accepted, also those of groups softgl has no state for yet (texture, ...), which
//!   save nothing; so are unknown bits, and a mask of 0 still pushes an entry (Mesa pushes a dummy node).
//! * GL_ENABLE_BIT saves the flag of every capability in the table (`Capability::all`), gathered from the groups
//!   as Mesa's `gl_enable_attrib` gathers them.
//! * Light positions and spot directions come back as stored, in eye coordinates, not transformed again by the
//!   modelview current at the pop (Mesa restores `EyePosition` directly).
//! * Each unit's GL_COORD_REPLACE is in the point group (`PointAttrib::coord_replace`), as Mesa's
//!   `gl_point_attrib::CoordReplace`: GL_POINT_BIT saves it, GL_TEXTURE_BIT does not.
//! * The matrices and their stacks, the pixel store modes (client state) and the stacks themselves are in no server
//!   group and are left alone.
//! * With GL_COLOR_MATERIAL enabled after a pop of GL_CURRENT_BIT, GL_LIGHTING_BIT or GL_ENABLE_BIT, the tracked
//!   material attributes take the current colour, as GL 1.5 §2.14.3 says they always do while tracking. (Mesa 22.3
//!   copies the saved materials back last and its results here depend on its vertex-buffer caching: after popping
//!   GL_CURRENT_BIT alone it keeps drawing with the colour set before the pop, and popping GL_ENABLE_BIT together
//!   with GL_CURRENT_BIT can leave the current colour unrestored; softgl follows the spec, not those.)

use crate::enums::*;
use crate::error::GlError;
use crate::state::*;

/// GL_MAX_ATTRIB_STACK_DEPTH.
pub const MAX_ATTRIB_STACK_DEPTH: usize = 16;
/// GL_MAX_CLIENT_ATTRIB_STACK_DEPTH.
pub const MAX_CLIENT_ATTRIB_STACK_DEPTH: usize = 16;

/// The enable group (GL_ENABLE_BIT; every capability marked "enable" in GL 1.5 tables 6.5-6.31): the flag of each
/// capability of the table, in `Capability::all` order.
///
/// ```
/// # use softgl::state::{EnableAttrib, State};
/// # use softgl::Capability;
/// let mut s = State::new(8, 8);
/// let saved = EnableAttrib::gather(&s);
/// s.depth.test = true;
/// s.lighting.lights[3].enabled = true;
/// saved.restore(&mut s);
/// assert_eq!((s.is_enabled(Capability::DepthTest), s.is_enabled(Capability::Light(3))), (Some(false), Some(false)));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EnableAttrib {
    /// The flags, in `Capability::all` order.
    pub flags: [bool; Capability::COUNT],
    /// Every texture unit's target enables and S, T, R, Q generation enables (the capability flags hold only the
    /// active unit's; Mesa's GL_ENABLE_BIT saves all units').
    pub units: [[bool; 8]; super::texture::MAX_TEXTURE_UNITS + 1],
}

impl EnableAttrib {
    /// The enable flags of every group of `s`.
    ///
    /// ```
    /// # use softgl::state::{EnableAttrib, State};
    /// let e = EnableAttrib::gather(&State::new(8, 8));
    /// assert_eq!(e.flags.iter().filter(|&&on| on).count(), 2); // only GL_DITHER and GL_MULTISAMPLE are on initially
    /// ```
    pub fn gather(s: &State) -> EnableAttrib {
        let mut flags = [false; Capability::COUNT];
        for (f, cap) in flags.iter_mut().zip(Capability::all()) {
            *f = s.is_enabled(cap).expect("every capability of the table has a flag");
        }
        let units = s.texture.units.map(|u| {
            let g = u.texgen.map(|g| g.enabled);
            let e = u.enabled;
            [e[0], e[1], e[2], e[3], g[0], g[1], g[2], g[3]]
        });
        EnableAttrib { flags, units }
    }

    /// Writes the flags back into the groups of `s`.
    ///
    /// ```
    /// # use softgl::state::{EnableAttrib, State};
    /// let mut s = State::new(8, 8);
    /// let e = EnableAttrib::gather(&s);
    /// s.color_buffer.dither = false;
    /// e.restore(&mut s);
    /// assert!(s.color_buffer.dither);
    /// ```
    pub fn restore(&self, s: &mut State) {
        for (&f, cap) in self.flags.iter().zip(Capability::all()) {
            *s.enable_flag(cap).expect("every capability of the table has a flag") = f;
        }
        for (u, saved) in s.texture.units.iter_mut().zip(&self.units) {
            u.enabled.copy_from_slice(&saved[..4]);
            for (g, &on) in u.texgen.iter_mut().zip(&saved[4..]) {
                g.enabled = on;
            }
        }
    }
}

/// The server groups that are saved as a clone of their struct: `GL_*_BIT => State field: type`. A group that
/// softgl comes to keep is one row here (and its bit already in `push_attrib`'s list of accepted bits).
macro_rules! server_groups {
    ($( $bit:ident => $field:ident: $ty:ty, )*) => {
        /// One entry of the server attribute stack: the mask given to glPushAttrib and a clone of each group it
        /// names (None for the others).
        ///
        /// ```
        /// # use softgl::enums::{GL_DEPTH_BUFFER_BIT, GL_POINT_BIT};
        /// # use softgl::{Context, ContextConfig};
        /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
        /// ctx.push_attrib(GL_DEPTH_BUFFER_BIT).unwrap();
        /// let top = ctx.state().attrib_stack.last().unwrap();
        /// assert_eq!(top.mask, GL_DEPTH_BUFFER_BIT);
        /// assert!(top.depth.is_some() && top.point.is_none() && top.enable.is_none());
        /// ```
        #[derive(Clone, Debug, Default, PartialEq)]
        pub struct SavedAttrib {
            /// The mask given to glPushAttrib.
            pub mask: u32,
            $(
                #[doc = concat!("The group of ", stringify!($bit), ", when the mask names it.")]
                pub $field: Option<$ty>,
            )*
            /// The enable flags of every group (GL_ENABLE_BIT), when the mask names it.
            pub enable: Option<EnableAttrib>,
            /// Under GL_TEXTURE_BIT, the parameters of the objects bound to the units' targets then, as (name,
            /// target, parameters): the objects live in the share group, so `Context::push_attrib` fills this and
            /// `Context::pop_attrib` restores it (Mesa's attrib.c saves them with the texture group).
            pub texture_objects: Option<Vec<(u32, super::texture::Target, super::texture::TexParams)>>,
        }

        impl SavedAttrib {
            /// The groups of `s` that `mask` names.
            fn save(s: &State, mask: u32) -> SavedAttrib {
                SavedAttrib {
                    mask,
                    $( $field: (mask & $bit != 0).then(|| s.$field.clone()), )*
                    enable: (mask & GL_ENABLE_BIT != 0).then(|| EnableAttrib::gather(s)),
                    texture_objects: None,
                }
            }

            /// Writes the saved groups back into `s`.
            fn restore(self, s: &mut State) {
                $( if let Some(g) = self.$field { s.$field = g; } )*
                if let Some(e) = self.enable {
                    e.restore(s);
                }
            }
        }
    };
}

server_groups! {
    GL_CURRENT_BIT => current: CurrentAttrib,
    GL_POINT_BIT => point: PointAttrib,
    GL_LINE_BIT => line: LineAttrib,
    GL_POLYGON_BIT => polygon: PolygonAttrib,
    GL_POLYGON_STIPPLE_BIT => polygon_stipple: PolygonStippleAttrib,
    GL_LIGHTING_BIT => lighting: LightingAttrib,
    GL_DEPTH_BUFFER_BIT => depth: DepthAttrib,
    GL_VIEWPORT_BIT => viewport: ViewportAttrib,
    GL_TRANSFORM_BIT => transform: TransformAttrib,
    GL_COLOR_BUFFER_BIT => color_buffer: ColorBufferAttrib,
    GL_HINT_BIT => hint: HintAttrib,
    GL_SCISSOR_BIT => scissor: ScissorAttrib,
    GL_LIST_BIT => list: ListAttrib,
    GL_EVAL_BIT => eval: EvalAttrib,
    GL_STENCIL_BUFFER_BIT => stencil: StencilAttrib,
    GL_ACCUM_BUFFER_BIT => accum: AccumAttrib,
    GL_PIXEL_MODE_BIT => pixel_mode: PixelModeAttrib,
    GL_FOG_BIT => fog: FogAttrib,
    GL_TEXTURE_BIT => texture: super::texture::TextureAttrib,
    GL_MULTISAMPLE_BIT => multisample: MultisampleAttrib,
}

/// One entry of the client attribute stack: the mask given to glPushClientAttrib and the client groups it names.
/// GL_CLIENT_VERTEX_ARRAY_BIT saves the vertex arrays with the GL_ARRAY_BUFFER and GL_ELEMENT_ARRAY_BUFFER bindings
/// (as Mesa); a buffer deleted meanwhile is restored as 0.
///
/// ```
/// # use softgl::enums::GL_CLIENT_PIXEL_STORE_BIT;
/// # use softgl::{Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.push_client_attrib(GL_CLIENT_PIXEL_STORE_BIT).unwrap();
/// assert!(ctx.state().client_attrib_stack[0].pixel_store.is_some());
/// ```
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct SavedClientAttrib {
    /// The mask given to glPushClientAttrib.
    pub mask: u32,
    /// The pixel store modes (GL_CLIENT_PIXEL_STORE_BIT), when the mask names them.
    pub pixel_store: Option<PixelStoreAttrib>,
    /// The vertex arrays and buffer bindings (GL_CLIENT_VERTEX_ARRAY_BIT), when the mask names them.
    pub arrays: Option<super::arrays::ClientArrays>,
}

impl State {
    /// glPushAttrib: saves the groups `mask` names on the server attribute stack. Any mask is accepted
    /// (GL_ALL_ATTRIB_BITS, bits of groups softgl does not keep yet, 0).
    ///
    /// ```
    /// # use softgl::enums::GL_ALL_ATTRIB_BITS;
    /// # use softgl::{GlError, state::State};
    /// let mut s = State::new(8, 8);
    /// for _ in 0..16 {
    ///     s.push_attrib(GL_ALL_ATTRIB_BITS).unwrap();
    /// }
    /// assert_eq!(s.push_attrib(0), Err(GlError::StackOverflow));
    /// assert_eq!(s.attrib_stack.len(), 16);
    /// ```
    ///
    /// # Errors
    /// GL_STACK_OVERFLOW when the stack holds GL_MAX_ATTRIB_STACK_DEPTH entries (nothing changes).
    pub fn push_attrib(&mut self, mask: u32) -> Result<(), GlError> {
        if self.attrib_stack.len() >= MAX_ATTRIB_STACK_DEPTH {
            return Err(GlError::StackOverflow);
        }
        let saved = SavedAttrib::save(self, mask);
        self.attrib_stack.push(saved);
        Ok(())
    }

    /// glPopAttrib: restores the groups the top entry saved, and only those.
    ///
    /// ```
    /// # use softgl::enums::GL_POINT_BIT;
    /// # use softgl::{GlError, state::State};
    /// let mut s = State::new(8, 8);
    /// s.push_attrib(GL_POINT_BIT).unwrap();
    /// (s.point.size, s.line.width) = (5.0, 5.0);
    /// s.pop_attrib().unwrap();
    /// assert_eq!((s.point.size, s.line.width), (1.0, 5.0)); // the line group was not saved
    /// assert_eq!(s.pop_attrib(), Err(GlError::StackUnderflow));
    /// ```
    ///
    /// # Errors
    /// GL_STACK_UNDERFLOW when the stack is empty (nothing changes).
    pub fn pop_attrib(&mut self) -> Result<(), GlError> {
        let saved = self.attrib_stack.pop().ok_or(GlError::StackUnderflow)?;
        let retrack = saved.mask & (GL_CURRENT_BIT | GL_LIGHTING_BIT | GL_ENABLE_BIT) != 0;
        // Mesa 22.3 restores GL_COLOR_SUM with neither GL_FOG_BIT nor GL_ENABLE_BIT, nor GL_FOG_COORD_SRC with
        // GL_FOG_BIT (c_tests/fog_state.c): those two stay as they are.
        let (color_sum, coord_src) = (self.fog.color_sum, self.fog.coord_src_is_coord);
        saved.restore(self);
        self.fog.color_sum = color_sum;
        self.fog.coord_src_is_coord = coord_src;
        if retrack {
            self.track_color_material();
        }
        Ok(())
    }

    /// glPushClientAttrib: saves the client groups `mask` names.
    ///
    /// ```
    /// # use softgl::enums::GL_CLIENT_ALL_ATTRIB_BITS;
    /// # use softgl::{GlError, state::State};
    /// let mut s = State::new(8, 8);
    /// for _ in 0..16 {
    ///     s.push_client_attrib(GL_CLIENT_ALL_ATTRIB_BITS).unwrap();
    /// }
    /// assert_eq!(s.push_client_attrib(0), Err(GlError::StackOverflow));
    /// ```
    ///
    /// # Errors
    /// GL_STACK_OVERFLOW when the stack holds GL_MAX_CLIENT_ATTRIB_STACK_DEPTH entries (nothing changes).
    pub fn push_client_attrib(&mut self, mask: u32) -> Result<(), GlError> {
        if self.client_attrib_stack.len() >= MAX_CLIENT_ATTRIB_STACK_DEPTH {
            return Err(GlError::StackOverflow);
        }
        let pixel_store = (mask & GL_CLIENT_PIXEL_STORE_BIT != 0).then_some(self.pixel_store);
        let arrays = (mask & GL_CLIENT_VERTEX_ARRAY_BIT != 0).then(|| self.arrays.clone());
        self.client_attrib_stack.push(SavedClientAttrib { mask, pixel_store, arrays });
        Ok(())
    }

    /// glPopClientAttrib: restores the client groups the top entry saved.
    ///
    /// ```
    /// # use softgl::enums::GL_CLIENT_PIXEL_STORE_BIT;
    /// # use softgl::{GlError, state::State};
    /// let mut s = State::new(8, 8);
    /// s.push_client_attrib(GL_CLIENT_PIXEL_STORE_BIT).unwrap();
    /// s.pixel_store.unpack.alignment = 1;
    /// s.pop_client_attrib().unwrap();
    /// assert_eq!(s.pixel_store.unpack.alignment, 4);
    /// assert_eq!(s.pop_client_attrib(), Err(GlError::StackUnderflow));
    /// ```
    ///
    /// # Errors
    /// GL_STACK_UNDERFLOW when the stack is empty (nothing changes).
    pub fn pop_client_attrib(&mut self) -> Result<(), GlError> {
        let saved = self.client_attrib_stack.pop().ok_or(GlError::StackUnderflow)?;
        if let Some(p) = saved.pixel_store {
            self.pixel_store = p;
        }
        if let Some(a) = saved.arrays {
            self.arrays = a;
        }
        Ok(())
    }
}
