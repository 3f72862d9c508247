//! Dirty bits: which parts of the derived state (the plan) a change of the raw state leaves stale. Each recorded
//! command's bits are declared in the command table (`src/api.table`, generated as `command::dirty`); the
//! `Context` methods mark them, and the next draw re-derives only those parts (`Plan::update`).

/// Which parts of the plan a command leaves stale (llvmpipe's LP_NEW_* flags): each command marks what it
/// changes, and `Plan::update` re-derives only those parts at the next draw.
///
/// ```
/// # use softgl::state::Dirty;
/// let d = Dirty::FRAGMENT | Dirty::SCISSOR;
/// assert!(d.any(Dirty::SCISSOR) && !d.any(Dirty::LIGHTING) && Dirty::ALL.any(d));
/// assert!(!Dirty::NONE.any(Dirty::ALL));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Dirty(u8);

impl Dirty {
    /// Nothing derived changes (glMatrixMode, glClearColor, glPushAttrib, ...).
    pub const NONE: Dirty = Dirty(0);
    /// The modelview or projection matrix: mvp, the f64 path, the lighting plan's matrices.
    pub const TRANSFORM: Dirty = Dirty(1);
    /// The viewport and depth range: the viewport transform.
    pub const VIEWPORT: Dirty = Dirty(2);
    /// The scissor box or test: the pixel bounds.
    pub const SCISSOR: Dirty = Dirty(4);
    /// Rasterization state: culling, front face, polygon mode, shade model, point size, line width, hints.
    pub const RASTER: Dirty = Dirty(8);
    /// Per-fragment state: depth test, function and mask, colour mask.
    pub const FRAGMENT: Dirty = Dirty(16);
    /// Lighting state: lights, light model, colour material, GL_LIGHTING, GL_NORMALIZE, GL_RESCALE_NORMAL.
    pub const LIGHTING: Dirty = Dirty(32);
    /// Texturing state: the units' enables, bindings, environments, coordinate generation and matrices, and the
    /// texture objects they sample.
    pub const TEXTURE: Dirty = Dirty(64);
    /// Everything (a new framebuffer size, a glPopAttrib).
    pub const ALL: Dirty = Dirty(127);

    /// Both sets of parts (for the table's `dirty(A | B)`).
    pub const fn union(self, other: Dirty) -> Dirty {
        Dirty(self.0 | other.0)
    }

    /// Whether any part of `other` is marked.
    #[inline]
    pub fn any(self, other: Dirty) -> bool {
        self.0 & other.0 != 0
    }
}

impl std::ops::BitOr for Dirty {
    type Output = Dirty;
    fn bitor(self, o: Dirty) -> Dirty {
        Dirty(self.0 | o.0)
    }
}

impl std::ops::BitOrAssign for Dirty {
    fn bitor_assign(&mut self, o: Dirty) {
        self.0 |= o.0;
    }
}
