//! Raw GL state: exactly what glGet returns, one struct per glPushAttrib group (GL 1.5 tables 6.5-6.31, the
//! "attribute" column; Mesa's `gl_context` keeps `Depth`, `Polygon`, `Light`, ... the same way). Each glEnable flag
//! lives in its group's struct, and one capability table (`capabilities!` below) maps GLenums to those flags for
//! glEnable, glIsEnabled, glGet and GL_ENABLE_BIT. Entry points in `context/` validate arguments and write here;
//! `plan/` derives what the pipeline reads; `attrib.rs` pushes and pops the groups.

pub mod dirty;
pub use dirty::Dirty;
pub mod arrays;
pub mod attrib;
pub mod blend;
pub mod buffers;
pub mod eval;
pub mod lighting;
pub mod matrix;
pub mod select;
pub mod texture;

use crate::enums::*;
use crate::error::gl_enum;
use glam::{Vec3, Vec4};

pub use attrib::{EnableAttrib, SavedAttrib, SavedClientAttrib};
pub use blend::{BlendEquation, BlendFactor, LogicOp};
pub use buffers::{
    AccumAttrib, BufferName, MAX_PIXEL_MAP_TABLE, PixelMaps, PixelModeAttrib, StencilAttrib, StencilOp, clamp_signed,
    index_from_float,
};
pub use eval::{EvalAttrib, EvalMaps};
pub use lighting::LightingAttrib;
pub use matrix::{Matrices, MatrixArg, MatrixMode};

gl_enum! {
    /// The primitive of glBegin (GL 1.5 §2.6.1).
    ///
    /// ```
    /// # use softgl::{GlError, Primitive, enums::GL_TRIANGLE_FAN};
    /// assert_eq!(Primitive::try_from(GL_TRIANGLE_FAN), Ok(Primitive::TriangleFan));
    /// assert_eq!(u32::from(Primitive::Polygon), 0x9);
    /// // GL 1.x has no primitive past GL_POLYGON.
    /// assert_eq!(Primitive::try_from(0xA), Err(GlError::InvalidEnum));
    /// ```
    Primitive {
        /// GL_POINTS
        Points = GL_POINTS,
        /// GL_LINES
        Lines = GL_LINES,
        /// GL_LINE_LOOP
        LineLoop = GL_LINE_LOOP,
        /// GL_LINE_STRIP
        LineStrip = GL_LINE_STRIP,
        /// GL_TRIANGLES
        Triangles = GL_TRIANGLES,
        /// GL_TRIANGLE_STRIP
        TriangleStrip = GL_TRIANGLE_STRIP,
        /// GL_TRIANGLE_FAN
        TriangleFan = GL_TRIANGLE_FAN,
        /// GL_QUADS
        Quads = GL_QUADS,
        /// GL_QUAD_STRIP
        QuadStrip = GL_QUAD_STRIP,
        /// GL_POLYGON
        Polygon = GL_POLYGON,
    }
}

impl Primitive {
    /// Whether the primitive's parts are independent of one another (points, lines, triangles, quads), so that
    /// a long run of vertices can be drawn in batches cut at a multiple of 1, 2, 3 and 4 vertices.
    ///
    /// ```
    /// # use softgl::Primitive;
    /// assert!(Primitive::Quads.independent() && !Primitive::TriangleStrip.independent());
    /// ```
    pub fn independent(self) -> bool {
        matches!(self, Primitive::Points | Primitive::Lines | Primitive::Triangles | Primitive::Quads)
    }
}

gl_enum! {
    /// A depth comparison (glDepthFunc).
    ///
    /// ```
    /// # use softgl::{CompareFunc, GlError, enums::GL_LEQUAL};
    /// assert_eq!(CompareFunc::try_from(GL_LEQUAL), Ok(CompareFunc::LessEqual));
    /// assert_eq!(u32::from(CompareFunc::Always), 0x0207);
    /// assert_eq!(CompareFunc::try_from(0x0208), Err(GlError::InvalidEnum));
    /// ```
    CompareFunc {
        /// GL_NEVER
        Never = GL_NEVER,
        /// GL_LESS
        Less = GL_LESS,
        /// GL_EQUAL
        Equal = GL_EQUAL,
        /// GL_LEQUAL
        LessEqual = GL_LEQUAL,
        /// GL_GREATER
        Greater = GL_GREATER,
        /// GL_NOTEQUAL
        NotEqual = GL_NOTEQUAL,
        /// GL_GEQUAL
        GreaterEqual = GL_GEQUAL,
        /// GL_ALWAYS
        Always = GL_ALWAYS,
    }
}

impl CompareFunc {
    /// Whether a fragment with depth `incoming` passes against the stored depth `stored`.
    ///
    /// ```
    /// # use softgl::CompareFunc;
    /// assert!(CompareFunc::Less.passes(3, 4) && !CompareFunc::Less.passes(4, 4));
    /// assert!(CompareFunc::GreaterEqual.passes(4, 4));
    /// assert!(!CompareFunc::Never.passes(0, u32::MAX));
    /// ```
    #[inline]
    pub fn passes(self, incoming: u32, stored: u32) -> bool {
        match self {
            CompareFunc::Never => false,
            CompareFunc::Less => incoming < stored,
            CompareFunc::Equal => incoming == stored,
            CompareFunc::LessEqual => incoming <= stored,
            CompareFunc::Greater => incoming > stored,
            CompareFunc::NotEqual => incoming != stored,
            CompareFunc::GreaterEqual => incoming >= stored,
            CompareFunc::Always => true,
        }
    }
}

gl_enum! {
    /// A polygon face selector (glCullFace, glPolygonMode, glMaterial).
    ///
    /// ```
    /// # use softgl::{Face, GlError, enums::{GL_BACK, GL_FRONT_AND_BACK}};
    /// assert_eq!(Face::try_from(GL_BACK), Ok(Face::Back));
    /// assert_eq!(u32::from(Face::FrontAndBack), GL_FRONT_AND_BACK);
    /// assert_eq!(Face::try_from(0), Err(GlError::InvalidEnum));
    /// ```
    Face {
        /// GL_FRONT
        Front = GL_FRONT,
        /// GL_BACK
        Back = GL_BACK,
        /// GL_FRONT_AND_BACK
        FrontAndBack = GL_FRONT_AND_BACK,
    }
}

gl_enum! {
    /// The winding that makes a polygon front-facing (glFrontFace).
    ///
    /// ```
    /// # use softgl::{FrontFace, GlError, enums::GL_CW};
    /// assert_eq!(FrontFace::try_from(GL_CW), Ok(FrontFace::Clockwise));
    /// assert_eq!(u32::from(FrontFace::CounterClockwise), 0x0901);
    /// assert_eq!(FrontFace::try_from(0x0902), Err(GlError::InvalidEnum));
    /// ```
    FrontFace {
        /// GL_CW
        Clockwise = GL_CW,
        /// GL_CCW
        CounterClockwise = GL_CCW,
    }
}

gl_enum! {
    /// glShadeModel.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, ShadeModel, enums::{GL_FLAT, GL_SHADE_MODEL}};
    /// assert_eq!(ShadeModel::try_from(GL_FLAT), Ok(ShadeModel::Flat));
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.shade_model(ShadeModel::Phong).unwrap();
    /// let v = ctx.get(GL_SHADE_MODEL).unwrap().integers().next().unwrap();
    /// assert_eq!(v as u32, u32::from(ShadeModel::Phong));
    /// ```
    ShadeModel {
        /// GL_FLAT: the provoking vertex's colour for the whole primitive.
        Flat = GL_FLAT,
        /// GL_SMOOTH: colours interpolated across the primitive.
        Smooth = GL_SMOOTH,
        /// GL_PHONG_WIN (GL_WIN_phong_shading): with lighting, the normal and eye position are interpolated and
        /// the lighting equation is evaluated per fragment; without lighting, as GL_SMOOTH.
        Phong = GL_PHONG_WIN,
    }
}

gl_enum! {
    /// How polygons are rasterized (glPolygonMode).
    ///
    /// ```
    /// # use softgl::{GlError, PolygonMode, enums::GL_LINE};
    /// assert_eq!(PolygonMode::try_from(GL_LINE), Ok(PolygonMode::Line));
    /// assert_eq!(u32::from(PolygonMode::Fill), 0x1B02);
    /// assert_eq!(PolygonMode::try_from(0x1B03), Err(GlError::InvalidEnum));
    /// ```
    PolygonMode {
        /// GL_POINT: the vertices as points.
        Point = GL_POINT,
        /// GL_LINE: the boundary edges as lines.
        Line = GL_LINE,
        /// GL_FILL: the interior.
        Fill = GL_FILL,
    }
}

gl_enum! {
    /// The target of glHint.
    ///
    /// ```
    /// # use softgl::{GlError, HintTarget, enums::GL_FOG_HINT};
    /// assert_eq!(HintTarget::try_from(GL_FOG_HINT), Ok(HintTarget::Fog));
    /// assert_eq!(u32::from(HintTarget::PerspectiveCorrection), 0x0C50);
    /// assert_eq!(HintTarget::try_from(0x0C49), Err(GlError::InvalidEnum));
    /// ```
    HintTarget {
        /// GL_PERSPECTIVE_CORRECTION_HINT
        PerspectiveCorrection = GL_PERSPECTIVE_CORRECTION_HINT,
        /// GL_POINT_SMOOTH_HINT
        PointSmooth = GL_POINT_SMOOTH_HINT,
        /// GL_LINE_SMOOTH_HINT
        LineSmooth = GL_LINE_SMOOTH_HINT,
        /// GL_POLYGON_SMOOTH_HINT
        PolygonSmooth = GL_POLYGON_SMOOTH_HINT,
        /// GL_FOG_HINT
        Fog = GL_FOG_HINT,
        /// GL_PHONG_HINT_WIN (stored; softgl always evaluates the full equation per fragment)
        Phong = GL_PHONG_HINT_WIN,
        /// GL_TEXTURE_COMPRESSION_HINT (stored; softgl compresses nothing)
        TextureCompression = GL_TEXTURE_COMPRESSION_HINT,
    }
}

gl_enum! {
    /// The value of a hint.
    ///
    /// ```
    /// # use softgl::{GlError, HintMode, enums::GL_DONT_CARE};
    /// assert_eq!(HintMode::try_from(GL_DONT_CARE), Ok(HintMode::DontCare));
    /// assert_eq!(u32::from(HintMode::Nicest), 0x1102);
    /// assert_eq!(HintMode::try_from(0x1103), Err(GlError::InvalidEnum));
    /// ```
    HintMode {
        /// GL_FASTEST
        Fastest = GL_FASTEST,
        /// GL_NICEST
        Nicest = GL_NICEST,
        /// GL_DONT_CARE
        DontCare = GL_DONT_CARE,
    }
}

/// The capability table: generates `Capability` (with its GLenum conversions, `COUNT` and `all`) and
/// `State::enable_flag` / `State::is_enabled`; `query.rs` answers glGet of every capability through it and
/// GL_ENABLE_BIT saves every flag it lists. A row is `Name = GL_ENUM => place of the flag in `$s``; an indexed
/// row `Name(count) = GL_FIRST => place using `$i``. Adding a capability is adding one row.
macro_rules! capabilities {
    (
        state: $s:ident, index: $i:ident;
        plain { $( $(#[$doc:meta])* $name:ident = $gl:ident => $place:expr, $dirty:ident; )* }
        indexed { $( $(#[$idoc:meta])* $iname:ident($count:expr) = $igl:ident => $iplace:expr, $idirty:ident; )* }
        client { $( $(#[$cdoc:meta])* $cname:ident = $cgl:ident => $cplace:expr; )* }
    ) => {
        /// A capability of glEnable / glDisable / glIsEnabled that softgl keeps. Each flag lives in its attribute
        /// group's struct (as Mesa's `Depth.Test`); the table in `state/mod.rs` says where.
        ///
        /// ```
        /// # use softgl::{Capability, GlError, enums::{GL_DEPTH_TEST, GL_LIGHT0}};
        /// assert_eq!(Capability::try_from(GL_LIGHT0 + 2), Ok(Capability::Light(2)));
        /// assert_eq!(u32::from(Capability::DepthTest), GL_DEPTH_TEST);
        /// // GL_MAX_LIGHTS is 8: GL_LIGHT0 + 8 is not a capability.
        /// assert_eq!(Capability::try_from(GL_LIGHT0 + 8), Err(GlError::InvalidEnum));
        /// ```
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum Capability {
            $( $(#[$doc])* $name, )*
            $( $(#[$idoc])* $iname(u8), )*
            $( $(#[$cdoc])* $cname, )*
        }

        impl Capability {
            /// What enabling or disabling the capability leaves stale in the plan (the table's last column).
            ///
            /// ```
            /// # use softgl::{Capability, state::Dirty};
            /// assert_eq!(Capability::DepthTest.dirty(), Dirty::FRAGMENT);
            /// assert_eq!(Capability::Light(3).dirty(), Dirty::LIGHTING);
            /// ```
            pub fn dirty(self) -> Dirty {
                match self {
                    $( Capability::$name => Dirty::$dirty, )*
                    $( Capability::$iname(_) => Dirty::$idirty, )*
                    $( Capability::$cname => Dirty::NONE, )*
                }
            }

            /// How many capabilities there are (an indexed one counts once per index).
            ///
            /// ```
            /// # use softgl::Capability;
            /// assert_eq!(Capability::all().count(), Capability::COUNT);
            /// ```
            pub const COUNT: usize = [$(stringify!($name)),*].len() $(+ $count)*;

            /// Every capability, in table order (indexed ones expanded: GL_LIGHT0 .. GL_LIGHT7, GL_CLIP_PLANE0 ..
            /// GL_CLIP_PLANE7, GL_MAP1_COLOR_4 .. GL_MAP1_VERTEX_4, GL_MAP2_COLOR_4 .. GL_MAP2_VERTEX_4).
            ///
            /// ```
            /// # use softgl::Capability;
            /// assert_eq!(Capability::all().next(), Some(Capability::DepthTest));
            /// assert_eq!(Capability::all().last(), Some(Capability::Map2(8)));
            /// ```
            pub fn all() -> impl Iterator<Item = Capability> {
                [$(Capability::$name),*].into_iter()
                    $( .chain((0..$count).map(|n| Capability::$iname(n as u8))) )*
            }
        }

        impl TryFrom<u32> for Capability {
            type Error = crate::GlError;
            fn try_from(v: u32) -> Result<Self, Self::Error> {
                match v {
                    $( $gl => return Ok(Capability::$name), )*
                    $( $cgl => return Ok(Capability::$cname), )*
                    _ => {}
                }
                $(
                    if v >= $igl && v - $igl < $count as u32 {
                        return Ok(Capability::$iname((v - $igl) as u8));
                    }
                )*
                Err(crate::GlError::InvalidEnum)
            }
        }

        impl From<Capability> for u32 {
            fn from(c: Capability) -> u32 {
                match c {
                    $( Capability::$name => $gl, )*
                    $( Capability::$iname(n) => $igl + n as u32, )*
                    $( Capability::$cname => $cgl, )*
                }
            }
        }

        impl State {
            /// The flag behind `cap`, in its group's struct; None for an index past the table's count (GL_LIGHT0 + 8:
            /// GL_INVALID_ENUM for the caller).
            ///
            /// ```
            /// # use softgl::{Capability, state::State};
            /// let mut s = State::new(8, 8);
            /// *s.enable_flag(Capability::Light(7)).unwrap() = true;
            /// assert!(s.lighting.lights[7].enabled);
            /// *s.enable_flag(Capability::Dither).unwrap() = false;
            /// assert!(!s.color_buffer.dither);
            /// assert!(s.enable_flag(Capability::Light(8)).is_none());
            /// ```
            pub fn enable_flag(&mut self, cap: Capability) -> Option<&mut bool> {
                let $s = self;
                Some(match cap {
                    $( Capability::$name => &mut $place, )*
                    $( Capability::$cname => &mut $cplace, )*
                    $(
                        Capability::$iname(n) => {
                            let $i = n as usize;
                            if $i >= $count {
                                return None;
                            }
                            &mut $iplace
                        }
                    )*
                })
            }

            /// Whether `cap` is enabled; None for an index past the table's count.
            ///
            /// ```
            /// # use softgl::{Capability, state::State};
            /// let mut s = State::new(8, 8);
            /// assert!(s.is_enabled(Capability::Dither) == Some(true) && s.is_enabled(Capability::Lighting) == Some(false));
            /// s.lighting.color_material.enabled = true;
            /// assert_eq!(s.is_enabled(Capability::ColorMaterial), Some(true));
            /// assert_eq!(s.is_enabled(Capability::Light(200)), None);
            /// ```
            pub fn is_enabled(&self, cap: Capability) -> Option<bool> {
                let $s = self;
                Some(match cap {
                    $( Capability::$name => $place, )*
                    $( Capability::$cname => $cplace, )*
                    $(
                        Capability::$iname(n) => {
                            let $i = n as usize;
                            if $i >= $count {
                                return None;
                            }
                            $iplace
                        }
                    )*
                })
            }
        }
    };
}

capabilities! {
    state: s, index: i;
    plain {
        /// GL_DEPTH_TEST (depth-buffer group)
        DepthTest = GL_DEPTH_TEST => s.depth.test, FRAGMENT;
        /// GL_CULL_FACE (polygon group)
        CullFace = GL_CULL_FACE => s.polygon.cull_face, RASTER;
        /// GL_NORMALIZE (transform group)
        Normalize = GL_NORMALIZE => s.transform.normalize, LIGHTING;
        /// GL_RESCALE_NORMAL (transform group)
        RescaleNormal = GL_RESCALE_NORMAL => s.transform.rescale_normal, LIGHTING;
        /// GL_DITHER (colour-buffer group; stored, softgl never dithers, as Mesa's llvmpipe)
        Dither = GL_DITHER => s.color_buffer.dither, NONE;
        /// GL_ALPHA_TEST (colour-buffer group)
        AlphaTest = GL_ALPHA_TEST => s.color_buffer.alpha_test, FRAGMENT;
        /// GL_BLEND (colour-buffer group)
        Blend = GL_BLEND => s.color_buffer.blend, FRAGMENT;
        /// GL_COLOR_LOGIC_OP (colour-buffer group)
        ColorLogicOp = GL_COLOR_LOGIC_OP => s.color_buffer.color_logic_op, FRAGMENT;
        /// GL_INDEX_LOGIC_OP = GL_LOGIC_OP (colour-buffer group; stored, unused in RGBA)
        IndexLogicOp = GL_INDEX_LOGIC_OP => s.color_buffer.index_logic_op, NONE;
        /// GL_SCISSOR_TEST (scissor group)
        ScissorTest = GL_SCISSOR_TEST => s.scissor.test, SCISSOR;
        /// GL_LIGHTING (lighting group)
        Lighting = GL_LIGHTING => s.lighting.enabled, LIGHTING;
        /// GL_COLOR_MATERIAL (lighting group)
        ColorMaterial = GL_COLOR_MATERIAL => s.lighting.color_material.enabled, LIGHTING;
        /// GL_POLYGON_OFFSET_FILL (polygon group)
        PolygonOffsetFill = GL_POLYGON_OFFSET_FILL => s.polygon.offset_fill, RASTER;
        /// GL_POLYGON_OFFSET_LINE (polygon group)
        PolygonOffsetLine = GL_POLYGON_OFFSET_LINE => s.polygon.offset_line, RASTER;
        /// GL_POLYGON_OFFSET_POINT (polygon group)
        PolygonOffsetPoint = GL_POLYGON_OFFSET_POINT => s.polygon.offset_point, RASTER;
        /// GL_POLYGON_STIPPLE (polygon group)
        PolygonStipple = GL_POLYGON_STIPPLE => s.polygon.stipple, RASTER;
        /// GL_POLYGON_SMOOTH (polygon group; stored, and like llvmpipe softgl draws polygons unsmoothed)
        PolygonSmooth = GL_POLYGON_SMOOTH => s.polygon.smooth, NONE;
        /// GL_LINE_STIPPLE (line group)
        LineStipple = GL_LINE_STIPPLE => s.line.stipple, RASTER;
        /// GL_POINT_SMOOTH (point group)
        PointSmooth = GL_POINT_SMOOTH => s.point.smooth, RASTER;
        /// GL_LINE_SMOOTH (line group)
        LineSmooth = GL_LINE_SMOOTH => s.line.smooth, RASTER;
        /// GL_AUTO_NORMAL (eval group)
        AutoNormal = GL_AUTO_NORMAL => s.eval.auto_normal, NONE;
        /// GL_STENCIL_TEST (stencil group)
        StencilTest = GL_STENCIL_TEST => s.stencil.test, FRAGMENT;
        /// GL_FOG (fog group)
        Fog = GL_FOG => s.fog.enabled, RASTER;
        /// GL_COLOR_SUM (fog group; glPopAttrib leaves it as it is, as Mesa 22.3)
        ColorSum = GL_COLOR_SUM => s.fog.color_sum, RASTER;
        /// GL_MULTISAMPLE (multisample group; default on, as Mesa; no effect: OSMesa has no multisample buffer)
        Multisample = GL_MULTISAMPLE => s.multisample.enabled, NONE;
        /// GL_SAMPLE_ALPHA_TO_COVERAGE (multisample group; no effect without a multisample buffer)
        SampleAlphaToCoverage = GL_SAMPLE_ALPHA_TO_COVERAGE => s.multisample.alpha_to_coverage, NONE;
        /// GL_SAMPLE_ALPHA_TO_ONE (multisample group; no effect without a multisample buffer)
        SampleAlphaToOne = GL_SAMPLE_ALPHA_TO_ONE => s.multisample.alpha_to_one, NONE;
        /// GL_SAMPLE_COVERAGE (multisample group; no effect without a multisample buffer)
        SampleCoverage = GL_SAMPLE_COVERAGE => s.multisample.sample_coverage, NONE;
        /// GL_TEXTURE_1D of the active texture unit (texture group)
        Texture1D = GL_TEXTURE_1D => s.texture.units[s.texture.active_index()].enabled[0], TEXTURE;
        /// GL_TEXTURE_2D of the active texture unit
        Texture2D = GL_TEXTURE_2D => s.texture.units[s.texture.active_index()].enabled[1], TEXTURE;
        /// GL_TEXTURE_3D of the active texture unit (GL 1.2)
        Texture3D = GL_TEXTURE_3D => s.texture.units[s.texture.active_index()].enabled[2], TEXTURE;
        /// GL_TEXTURE_CUBE_MAP of the active texture unit (GL 1.3)
        TextureCubeMap = GL_TEXTURE_CUBE_MAP => s.texture.units[s.texture.active_index()].enabled[3], TEXTURE;
        /// GL_TEXTURE_GEN_S of the active texture unit (texture group)
        TextureGenS = GL_TEXTURE_GEN_S => s.texture.units[s.texture.active_index()].texgen[0].enabled, TEXTURE;
        /// GL_TEXTURE_GEN_T of the active texture unit
        TextureGenT = GL_TEXTURE_GEN_T => s.texture.units[s.texture.active_index()].texgen[1].enabled, TEXTURE;
        /// GL_TEXTURE_GEN_R of the active texture unit
        TextureGenR = GL_TEXTURE_GEN_R => s.texture.units[s.texture.active_index()].texgen[2].enabled, TEXTURE;
        /// GL_TEXTURE_GEN_Q of the active texture unit
        TextureGenQ = GL_TEXTURE_GEN_Q => s.texture.units[s.texture.active_index()].texgen[3].enabled, TEXTURE;
    }
    indexed {
        /// GL_LIGHT0 + i, i < GL_MAX_LIGHTS (lighting group)
        Light(lighting::MAX_LIGHTS) = GL_LIGHT0 => s.lighting.lights[i].enabled, LIGHTING;
        /// GL_CLIP_PLANE0 + i, i < GL_MAX_CLIP_PLANES (transform group)
        ClipPlane(MAX_CLIP_PLANES) = GL_CLIP_PLANE0 => s.transform.clip_plane_enabled[i], TRANSFORM;
        /// GL_MAP1_COLOR_4 + i, GL_MAP1_COLOR_4 … GL_MAP1_VERTEX_4 by `eval::MapKind` (eval group)
        Map1(eval::MAP_KINDS) = GL_MAP1_COLOR_4 => s.eval.map1[i], NONE;
        /// GL_MAP2_COLOR_4 + i, GL_MAP2_COLOR_4 … GL_MAP2_VERTEX_4 by `eval::MapKind` (eval group)
        Map2(eval::MAP_KINDS) = GL_MAP2_COLOR_4 => s.eval.map2[i], NONE;
    }
    // The vertex arrays, which Mesa's compatibility profile also lets glEnable, glDisable and glIsEnabled name:
    // client state, not saved by GL_ENABLE_BIT (not in `Capability::all`), and nothing derived depends on them.
    client {
        /// GL_VERTEX_ARRAY (vertex-array group)
        VertexArray = GL_VERTEX_ARRAY => s.arrays.vertex.enabled;
        /// GL_NORMAL_ARRAY
        NormalArray = GL_NORMAL_ARRAY => s.arrays.normal.enabled;
        /// GL_COLOR_ARRAY
        ColorArray = GL_COLOR_ARRAY => s.arrays.color.enabled;
        /// GL_SECONDARY_COLOR_ARRAY
        SecondaryColorArray = GL_SECONDARY_COLOR_ARRAY => s.arrays.secondary_color.enabled;
        /// GL_FOG_COORD_ARRAY
        FogCoordArray = GL_FOG_COORD_ARRAY => s.arrays.fog_coord.enabled;
        /// GL_INDEX_ARRAY
        IndexArray = GL_INDEX_ARRAY => s.arrays.index.enabled;
        /// GL_EDGE_FLAG_ARRAY
        EdgeFlagArray = GL_EDGE_FLAG_ARRAY => s.arrays.edge_flag.enabled;
        /// GL_TEXTURE_COORD_ARRAY of the client active texture unit
        TexCoordArray = GL_TEXTURE_COORD_ARRAY =>
            s.arrays.tex_coord[s.arrays.client_active_texture as usize % MAX_TEXTURE_COORDS].enabled;
    }
}

/// The buffers glClear clears: any union of `COLOR`, `DEPTH`, `STENCIL` and `ACCUM`.
///
/// ```
/// # use softgl::{ClearMask, GlError, enums::{GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT}};
/// let both = ClearMask::try_from(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
/// assert_eq!(both, ClearMask::COLOR | ClearMask::DEPTH);
/// assert_eq!(ClearMask::try_from(0x1), Err(GlError::InvalidValue)); // not a buffer bit
/// ```
///
/// # Guarantees
/// Only the four buffer bits are ever set (`TryFrom<u32>` rejects others with GL_INVALID_VALUE).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct ClearMask(u32);

impl ClearMask {
    /// GL_COLOR_BUFFER_BIT.
    pub const COLOR: ClearMask = ClearMask(GL_COLOR_BUFFER_BIT);
    /// GL_DEPTH_BUFFER_BIT.
    pub const DEPTH: ClearMask = ClearMask(GL_DEPTH_BUFFER_BIT);
    /// GL_STENCIL_BUFFER_BIT (nothing without a stencil buffer).
    pub const STENCIL: ClearMask = ClearMask(GL_STENCIL_BUFFER_BIT);
    /// GL_ACCUM_BUFFER_BIT (nothing without an accumulation buffer).
    pub const ACCUM: ClearMask = ClearMask(GL_ACCUM_BUFFER_BIT);

    /// Whether every bit of `other` is set.
    ///
    /// ```
    /// # use softgl::ClearMask;
    /// let mask = ClearMask::COLOR | ClearMask::DEPTH;
    /// assert!(mask.contains(ClearMask::DEPTH));
    /// assert!(!ClearMask::COLOR.contains(mask));
    /// assert!(mask.contains(ClearMask::default())); // the empty mask
    /// ```
    pub fn contains(self, other: ClearMask) -> bool {
        self.0 & other.0 == other.0
    }
}

impl std::ops::BitOr for ClearMask {
    type Output = ClearMask;
    fn bitor(self, rhs: ClearMask) -> ClearMask {
        ClearMask(self.0 | rhs.0)
    }
}

impl TryFrom<u32> for ClearMask {
    type Error = crate::GlError;
    fn try_from(v: u32) -> Result<Self, Self::Error> {
        let all = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
        if v & !all != 0 { Err(crate::GlError::InvalidValue) } else { Ok(ClearMask(v)) }
    }
}

/// The viewport (glViewport), already clamped as Mesa clamps it.
///
/// ```
/// # use softgl::state::Viewport;
/// # use softgl::{Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 6);
/// assert_eq!(ctx.state().viewport.viewport, Viewport { x: 0, y: 0, width: 8, height: 6 });
/// ctx.viewport(2, 2, 20_000, 4).unwrap();
/// assert_eq!(ctx.state().viewport.viewport.width, 16384); // GL_MAX_VIEWPORT_DIMS
/// ```
///
/// # Guarantees
/// `-32768 <= x, y <= 32767` and `0 <= width, height <= 16384`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Viewport {
    /// Left edge in window pixels.
    pub x: i32,
    /// Bottom edge in window pixels.
    pub y: i32,
    /// Width in pixels.
    pub width: i32,
    /// Height in pixels.
    pub height: i32,
}

/// GL_MAX_VIEWPORT_DIMS (both dimensions).
pub const MAX_VIEWPORT_DIM: i32 = 16384;
/// The largest window size a context accepts (OSMesa's MAX_WIDTH / MAX_HEIGHT).
pub const MAX_FRAMEBUFFER_DIM: i32 = 16384;

impl Viewport {
    /// A viewport clamped by Mesa's rules: position to [-32768, 32767], size to [0, 16384].
    ///
    /// ```
    /// # use softgl::{GlError, state::Viewport};
    /// let v = Viewport::new(-40_000, 5, 20_000, 10).unwrap();
    /// assert_eq!(v, Viewport { x: -32768, y: 5, width: 16384, height: 10 });
    /// assert_eq!(Viewport::new(0, 0, 8, -1), Err(GlError::InvalidValue));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE when `width` or `height` is negative.
    pub fn new(x: i32, y: i32, width: i32, height: i32) -> Result<Self, crate::GlError> {
        if width < 0 || height < 0 {
            return Err(crate::GlError::InvalidValue);
        }
        Ok(Viewport {
            x: x.clamp(-32768, 32767),
            y: y.clamp(-32768, 32767),
            width: width.min(MAX_VIEWPORT_DIM),
            height: height.min(MAX_VIEWPORT_DIM),
        })
    }
}

/// Pixel storage modes of glPixelStore for one direction (pack or unpack).
///
/// ```
/// # use softgl::state::PixelStore;
/// # use softgl::{Context, ContextConfig, enums::GL_UNPACK_SKIP_ROWS};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// assert_eq!(ctx.state().pixel_store.pack, PixelStore::default());
/// assert_eq!(ctx.state().pixel_store.pack.alignment, 4);
/// ctx.pixel_store(GL_UNPACK_SKIP_ROWS, 3).unwrap();
/// assert_eq!(ctx.state().pixel_store.unpack.skip_rows, 3);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelStore {
    /// GL_*_ALIGNMENT: 1, 2, 4 or 8.
    pub alignment: i32,
    /// GL_*_ROW_LENGTH: 0 means the image width.
    pub row_length: i32,
    /// GL_*_SKIP_PIXELS.
    pub skip_pixels: i32,
    /// GL_*_SKIP_ROWS.
    pub skip_rows: i32,
    /// GL_*_SWAP_BYTES.
    pub swap_bytes: bool,
    /// GL_*_LSB_FIRST.
    pub lsb_first: bool,
    /// GL_*_IMAGE_HEIGHT (GL 1.2; 3D images): 0 means the image height.
    pub image_height: i32,
    /// GL_*_SKIP_IMAGES (GL 1.2; 3D images).
    pub skip_images: i32,
}

impl Default for PixelStore {
    fn default() -> Self {
        PixelStore {
            alignment: 4,
            row_length: 0,
            skip_pixels: 0,
            skip_rows: 0,
            swap_bytes: false,
            lsb_first: false,
            image_height: 0,
            skip_images: 0,
        }
    }
}

/// The scissor box (glScissor).
///
/// ```
/// # use softgl::state::Scissor;
/// # use softgl::{Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// assert_eq!(ctx.state().scissor.scissor_box, Scissor { x: 0, y: 0, width: 8, height: 8 });
/// ctx.scissor(-2, 1, 3, 4).unwrap(); // stored as given; glClear clips it
/// assert_eq!(ctx.state().scissor.scissor_box, Scissor { x: -2, y: 1, width: 3, height: 4 });
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Scissor {
    /// Left edge.
    pub x: i32,
    /// Bottom edge.
    pub y: i32,
    /// Width.
    pub width: i32,
    /// Height.
    pub height: i32,
}

/// The current group (GL_CURRENT_BIT; GL 1.5 table 6.5, "current" attribute): the current vertex attributes
/// (§2.7): colour, secondary colour, normal, texture coordinates of each unit, fog coordinate, colour index and
/// edge flag, and the current raster position (§2.13, `RasterPos`).
///
/// ```
/// # use glam::{Vec3, Vec4};
/// # use softgl::state::CurrentAttrib;
/// # use softgl::{Context, ContextConfig};
/// let c = CurrentAttrib::default();
/// assert_eq!((c.color, c.normal, c.edge_flag, c.tex_coords[7], c.index), (Vec4::ONE, Vec3::Z, true, Vec4::W, 1.0));
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.normal(Vec3::new(0.0, 2.0, 0.0));
/// assert_eq!(ctx.state().current.normal, Vec3::new(0.0, 2.0, 0.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurrentAttrib {
    /// GL_CURRENT_COLOR, unclamped as given.
    pub color: Vec4,
    /// GL_CURRENT_NORMAL, unnormalized as given.
    pub normal: Vec3,
    /// GL_EDGE_FLAG (glEdgeFlag): whether the vertices that follow start boundary edges (GL 1.5 §2.6.2).
    pub edge_flag: bool,
    /// GL_CURRENT_TEXTURE_COORDS of each texture unit (glTexCoord, glMultiTexCoord), (0, 0, 0, 1) at first.
    pub tex_coords: [Vec4; MAX_TEXTURE_COORDS],
    /// GL_CURRENT_SECONDARY_COLOR (glSecondaryColor), (0, 0, 0, 1) at first.
    pub secondary_color: Vec4,
    /// GL_CURRENT_FOG_COORD (glFogCoord).
    pub fog_coord: f32,
    /// GL_CURRENT_INDEX (glIndex; no effect in RGBA mode).
    pub index: f32,
    /// The current raster position and what glRasterPos derived with it (GL 1.5 §2.13).
    pub raster: RasterPos,
}

/// The current raster position (GL 1.5 §2.13): where glBitmap, glDrawPixels and glCopyPixels draw, with the
/// colour, texture coordinates and distance their fragments take. Part of the current group.
///
/// ```
/// # use glam::Vec4;
/// # use softgl::state::RasterPos;
/// let r = RasterPos::default();
/// assert_eq!((r.position, r.valid, r.color, r.distance), (Vec4::W, true, Vec4::ONE, 0.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterPos {
    /// GL_CURRENT_RASTER_POSITION: window x, y (GL's, y up from the bottom row), z in the depth range, and the
    /// clip w.
    pub position: Vec4,
    /// GL_CURRENT_RASTER_POSITION_VALID.
    pub valid: bool,
    /// GL_CURRENT_RASTER_COLOR (clamped; lit when lighting is on).
    pub color: Vec4,
    /// GL_CURRENT_RASTER_SECONDARY_COLOR.
    pub secondary: Vec4,
    /// GL_CURRENT_RASTER_TEXTURE_COORDS of each unit (generated and transformed by the texture matrix).
    pub tex_coords: [Vec4; MAX_TEXTURE_COORDS],
    /// GL_CURRENT_RASTER_DISTANCE: the eye distance √(x² + y² + z²) (or the fog coordinate when it is the fog
    /// source), what fog uses for the pixels drawn there.
    pub distance: f32,
    /// GL_CURRENT_RASTER_INDEX (no effect in RGBA mode).
    pub index: f32,
}

impl Default for RasterPos {
    fn default() -> Self {
        RasterPos {
            position: Vec4::W,
            valid: true,
            color: Vec4::ONE,
            secondary: Vec4::W,
            tex_coords: [Vec4::W; MAX_TEXTURE_COORDS],
            distance: 0.0,
            index: 1.0,
        }
    }
}

/// Texture coordinate sets and fixed-function texture units (GL_MAX_TEXTURE_UNITS), as llvmpipe.
pub const MAX_TEXTURE_COORDS: usize = 8;

impl Default for CurrentAttrib {
    fn default() -> Self {
        CurrentAttrib {
            color: Vec4::ONE,
            normal: Vec3::Z,
            edge_flag: true,
            tex_coords: [Vec4::W; MAX_TEXTURE_COORDS],
            secondary_color: Vec4::W,
            fog_coord: 0.0,
            index: 1.0,
            raster: RasterPos::default(),
        }
    }
}

/// The transform group (GL_TRANSFORM_BIT; GL 1.5 table 6.7, "transform" attribute): the matrix mode and the
/// normal enables. The matrices and their stacks are in no group (`State::matrices`); clip planes join this group
/// when softgl has them.
///
/// ```
/// # use softgl::state::TransformAttrib;
/// # use softgl::{Capability, Context, ContextConfig, MatrixMode};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// assert_eq!(ctx.state().transform, TransformAttrib::default());
/// ctx.matrix_mode(MatrixMode::Texture).unwrap();
/// ctx.set_enabled(Capability::Normalize, true).unwrap();
/// let t = ctx.state().transform;
/// assert_eq!((t.matrix_mode, t.normalize, t.rescale_normal), (MatrixMode::Texture, true, false));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TransformAttrib {
    /// GL_MATRIX_MODE.
    pub matrix_mode: MatrixMode,
    /// GL_NORMALIZE (glEnable).
    pub normalize: bool,
    /// GL_RESCALE_NORMAL (glEnable).
    pub rescale_normal: bool,
    /// glClipPlane's planes in eye coordinates (the equation times the inverse of the modelview current at the
    /// call), in f32 as Mesa keeps them.
    pub clip_planes: [[f32; 4]; MAX_CLIP_PLANES],
    /// GL_CLIP_PLANE0 + i (glEnable).
    pub clip_plane_enabled: [bool; MAX_CLIP_PLANES],
}

/// GL_MAX_CLIP_PLANES, as Mesa's llvmpipe reports it.
pub const MAX_CLIP_PLANES: usize = 8;

/// The largest point size and line width (GL_ALIASED_POINT_SIZE_RANGE's upper end, GL_POINT_SIZE_MAX's initial
/// value), as llvmpipe: a limit of the state that the plan clamps to and setup draws at most.
pub const MAX_POINT_LINE_SIZE: f32 = 255.0;

impl Default for TransformAttrib {
    fn default() -> Self {
        TransformAttrib {
            matrix_mode: MatrixMode::ModelView,
            normalize: false,
            rescale_normal: false,
            clip_planes: [[0.0; 4]; MAX_CLIP_PLANES],
            clip_plane_enabled: [false; MAX_CLIP_PLANES],
        }
    }
}

/// The viewport group (GL_VIEWPORT_BIT; GL 1.5 table 6.7, "viewport" attribute).
///
/// ```
/// # use softgl::{Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 6);
/// ctx.depth_range(0.25, 0.5).unwrap();
/// let v = ctx.state().viewport;
/// assert_eq!((v.viewport.width, v.viewport.height, v.depth_range), (8, 6, [0.25, 0.5]));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewportAttrib {
    /// GL_VIEWPORT (glViewport).
    pub viewport: Viewport,
    /// GL_DEPTH_RANGE (glDepthRange), clamped to [0, 1] (NaN stored as 0) and kept in f32, as Mesa keeps it.
    pub depth_range: [f32; 2],
}

/// The polygon group (GL_POLYGON_BIT; GL 1.5 table 6.10, "polygon" attribute).
///
/// ```
/// # use softgl::state::PolygonAttrib;
/// # use softgl::{Context, ContextConfig, Face, FrontFace, PolygonMode};
/// let p = PolygonAttrib::default();
/// assert_eq!((p.cull_face, p.cull_face_mode, p.front_face), (false, Face::Back, FrontFace::CounterClockwise));
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.polygon_mode(Face::Back, PolygonMode::Line).unwrap();
/// assert_eq!(ctx.state().polygon.polygon_mode, [PolygonMode::Fill, PolygonMode::Line]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolygonAttrib {
    /// GL_CULL_FACE (glEnable).
    pub cull_face: bool,
    /// GL_CULL_FACE_MODE (glCullFace).
    pub cull_face_mode: Face,
    /// GL_FRONT_FACE (glFrontFace).
    pub front_face: FrontFace,
    /// GL_POLYGON_MODE (glPolygonMode), [front, back].
    pub polygon_mode: [PolygonMode; 2],
    /// GL_POLYGON_OFFSET_FACTOR (glPolygonOffset).
    pub offset_factor: f32,
    /// GL_POLYGON_OFFSET_UNITS (glPolygonOffset), as given (the plan scales it by the depth buffer's resolution).
    pub offset_units: f32,
    /// GL_POLYGON_OFFSET_FILL (glEnable).
    pub offset_fill: bool,
    /// GL_POLYGON_OFFSET_LINE (glEnable).
    pub offset_line: bool,
    /// GL_POLYGON_OFFSET_POINT (glEnable).
    pub offset_point: bool,
    /// GL_POLYGON_STIPPLE (glEnable).
    pub stipple: bool,
    /// GL_POLYGON_SMOOTH (glEnable).
    pub smooth: bool,
}

impl Default for PolygonAttrib {
    fn default() -> Self {
        PolygonAttrib {
            cull_face: false,
            cull_face_mode: Face::Back,
            front_face: FrontFace::CounterClockwise,
            polygon_mode: [PolygonMode::Fill; 2],
            offset_factor: 0.0,
            offset_units: 0.0,
            offset_fill: false,
            offset_line: false,
            offset_point: false,
            stipple: false,
            smooth: false,
        }
    }
}

/// The polygon-stipple group (GL_POLYGON_STIPPLE_BIT; GL 1.5 table 6.11): glPolygonStipple's 32×32 pattern, row 0
/// at the bottom, each row a word whose bit 31 is column 0 (Mesa's layout).
///
/// ```
/// # use softgl::state::PolygonStippleAttrib;
/// assert_eq!(PolygonStippleAttrib::default().pattern, [u32::MAX; 32]); // all ones initially
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PolygonStippleAttrib {
    /// The rows, bottom first.
    pub pattern: [u32; 32],
}

impl Default for PolygonStippleAttrib {
    fn default() -> Self {
        PolygonStippleAttrib { pattern: [u32::MAX; 32] }
    }
}

/// The point group (GL_POINT_BIT; GL 1.5 table 6.9, "point" attribute, with GL 1.4's point parameters).
///
/// ```
/// # use softgl::{Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// assert_eq!(ctx.state().point.size, 1.0);
/// ctx.point_size(4.0).unwrap();
/// assert_eq!(ctx.state().point.size, 4.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointAttrib {
    /// GL_POINT_SIZE (glPointSize).
    pub size: f32,
    /// GL_POINT_SIZE_MIN (glPointParameter).
    pub size_min: f32,
    /// GL_POINT_SIZE_MAX (glPointParameter; initially the largest aliased size).
    pub size_max: f32,
    /// GL_POINT_FADE_THRESHOLD_SIZE (glPointParameter).
    pub fade_threshold: f32,
    /// GL_POINT_DISTANCE_ATTENUATION (glPointParameter): the constant, linear and quadratic coefficients.
    pub distance_attenuation: [f32; 3],
    /// GL_POINT_SMOOTH (glEnable).
    pub smooth: bool,
    /// Each fixed-function unit's GL_COORD_REPLACE (glTexEnv(GL_POINT_SPRITE, ...), ARB_point_sprite; false): set
    /// through the texture environment, but state of the point group, as Mesa's `gl_point_attrib::CoordReplace`.
    pub coord_replace: [bool; texture::MAX_TEXTURE_UNITS],
}

impl Default for PointAttrib {
    fn default() -> Self {
        PointAttrib {
            size: 1.0,
            size_min: 0.0,
            size_max: MAX_POINT_LINE_SIZE,
            fade_threshold: 1.0,
            distance_attenuation: [1.0, 0.0, 0.0],
            smooth: false,
            coord_replace: [false; texture::MAX_TEXTURE_UNITS],
        }
    }
}

/// The line group (GL_LINE_BIT; GL 1.5 table 6.9, "line" attribute).
///
/// ```
/// # use softgl::{Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.line_width(3.0).unwrap();
/// assert_eq!(ctx.state().line.width, 3.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineAttrib {
    /// GL_LINE_WIDTH (glLineWidth).
    pub width: f32,
    /// GL_LINE_STIPPLE (glEnable).
    pub stipple: bool,
    /// GL_LINE_STIPPLE_PATTERN (glLineStipple).
    pub stipple_pattern: u16,
    /// GL_LINE_STIPPLE_REPEAT (glLineStipple), clamped to [1, 256].
    pub stipple_repeat: i32,
    /// GL_LINE_SMOOTH (glEnable).
    pub smooth: bool,
}

impl Default for LineAttrib {
    fn default() -> Self {
        LineAttrib { width: 1.0, stipple: false, stipple_pattern: 0xFFFF, stipple_repeat: 1, smooth: false }
    }
}

/// The depth-buffer group (GL_DEPTH_BUFFER_BIT; GL 1.5 tables 6.17 and 6.18, "depth-buffer" attribute).
///
/// ```
/// # use softgl::state::DepthAttrib;
/// # use softgl::{CompareFunc, Context, ContextConfig};
/// let d = DepthAttrib::default();
/// assert_eq!((d.test, d.func, d.writemask, d.clear_value), (false, CompareFunc::Less, true, 1.0));
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.depth_mask(false).unwrap();
/// assert!(!ctx.state().depth.writemask);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthAttrib {
    /// GL_DEPTH_TEST (glEnable).
    pub test: bool,
    /// GL_DEPTH_FUNC (glDepthFunc).
    pub func: CompareFunc,
    /// GL_DEPTH_WRITEMASK (glDepthMask).
    pub writemask: bool,
    /// GL_DEPTH_CLEAR_VALUE (glClearDepth), clamped to [0, 1].
    pub clear_value: f64,
}

impl Default for DepthAttrib {
    fn default() -> Self {
        DepthAttrib { test: false, func: CompareFunc::Less, writemask: true, clear_value: 1.0 }
    }
}

/// The colour-buffer group (GL_COLOR_BUFFER_BIT; GL 1.5 tables 6.17, 6.18 and 6.21, "color-buffer" attribute).
/// The alpha test, blending and the logic op (`blend.rs`'s types) are in it, as in Mesa's `gl_colorbuffer_attrib`.
///
/// ```
/// # use glam::Vec4;
/// # use softgl::state::ColorBufferAttrib;
/// # use softgl::{Context, ContextConfig};
/// let c = ColorBufferAttrib::default();
/// assert_eq!((c.clear_value, c.writemask, c.dither), (Vec4::ZERO, [true; 4], true));
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.color_mask([true, false, true, true]).unwrap();
/// assert_eq!(ctx.state().color_buffer.writemask, [true, false, true, true]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColorBufferAttrib {
    /// GL_COLOR_CLEAR_VALUE (glClearColor), clamped to [0, 1].
    pub clear_value: Vec4,
    /// GL_COLOR_WRITEMASK (glColorMask), (r, g, b, a).
    pub writemask: [bool; 4],
    /// GL_DITHER (glEnable; default on).
    pub dither: bool,
    /// GL_DRAW_BUFFER (glDrawBuffer): GL_NONE draws nothing into the colour buffer.
    pub draw_buffer: BufferName,
    /// GL_INDEX_CLEAR_VALUE (glClearIndex, truncated as Mesa stores it; unused in RGBA).
    pub clear_index: i32,
    /// GL_INDEX_WRITEMASK (glIndexMask; unused in RGBA).
    pub index_writemask: u32,
    /// GL_ALPHA_TEST (glEnable).
    pub alpha_test: bool,
    /// GL_ALPHA_TEST_FUNC (glAlphaFunc).
    pub alpha_func: CompareFunc,
    /// GL_ALPHA_TEST_REF (glAlphaFunc), clamped to [0, 1] when set, as Mesa stores it.
    pub alpha_ref: f32,
    /// GL_BLEND (glEnable).
    pub blend: bool,
    /// GL_BLEND_SRC_RGB, GL_BLEND_DST_RGB, GL_BLEND_SRC_ALPHA, GL_BLEND_DST_ALPHA (glBlendFuncSeparate).
    pub blend_func: [BlendFactor; 4],
    /// GL_BLEND_EQUATION_RGB and GL_BLEND_EQUATION_ALPHA (glBlendEquationSeparate).
    pub blend_equation: [BlendEquation; 2],
    /// GL_BLEND_COLOR (glBlendColor), clamped to [0, 1] (Mesa's clamped copy, which it returns and uses with a
    /// fixed-point colour buffer).
    pub blend_color: Vec4,
    /// GL_COLOR_LOGIC_OP (glEnable): the logic op replaces blending.
    pub color_logic_op: bool,
    /// GL_INDEX_LOGIC_OP, also named GL_LOGIC_OP (glEnable; stored, unused in RGBA).
    pub index_logic_op: bool,
    /// GL_LOGIC_OP_MODE (glLogicOp).
    pub logic_op: LogicOp,
}

impl Default for ColorBufferAttrib {
    fn default() -> Self {
        ColorBufferAttrib {
            clear_value: Vec4::ZERO,
            writemask: [true; 4],
            dither: true,
            draw_buffer: BufferName::FRONT,
            clear_index: 0,
            index_writemask: u32::MAX,
            alpha_test: false,
            alpha_func: CompareFunc::Always,
            alpha_ref: 0.0,
            blend: false,
            blend_func: [BlendFactor::One, BlendFactor::Zero, BlendFactor::One, BlendFactor::Zero],
            blend_equation: [BlendEquation::Add; 2],
            blend_color: Vec4::ZERO,
            color_logic_op: false,
            index_logic_op: false,
            logic_op: LogicOp::Copy,
        }
    }
}

/// The hint group (GL_HINT_BIT; GL 1.5 table 6.28, "hint" attribute). softgl reads only the perspective-correction
/// hint.
///
/// ```
/// # use softgl::state::HintAttrib;
/// # use softgl::{Context, ContextConfig, HintMode, HintTarget};
/// assert_eq!(HintAttrib::default().fog, HintMode::DontCare);
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.hint(HintTarget::Fog, HintMode::Fastest).unwrap();
/// assert_eq!(ctx.state().hint.fog, HintMode::Fastest);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct HintAttrib {
    /// GL_PERSPECTIVE_CORRECTION_HINT
    pub perspective_correction: HintMode,
    /// GL_POINT_SMOOTH_HINT
    pub point_smooth: HintMode,
    /// GL_LINE_SMOOTH_HINT
    pub line_smooth: HintMode,
    /// GL_POLYGON_SMOOTH_HINT
    pub polygon_smooth: HintMode,
    /// GL_FOG_HINT
    pub fog: HintMode,
    /// GL_PHONG_HINT_WIN
    pub phong: HintMode,
    /// GL_TEXTURE_COMPRESSION_HINT
    pub texture_compression: HintMode,
}

impl Default for HintAttrib {
    fn default() -> Self {
        let d = HintMode::DontCare;
        HintAttrib {
            perspective_correction: d,
            point_smooth: d,
            line_smooth: d,
            polygon_smooth: d,
            fog: d,
            phong: d,
            texture_compression: d,
        }
    }
}

impl HintAttrib {
    /// The hint for `target`.
    ///
    /// ```
    /// # use softgl::state::HintAttrib;
    /// # use softgl::{HintMode, HintTarget};
    /// let mut h = HintAttrib::default();
    /// *h.get_mut(HintTarget::LineSmooth) = HintMode::Nicest;
    /// assert_eq!(h.line_smooth, HintMode::Nicest);
    /// assert_eq!(h.point_smooth, HintMode::DontCare);
    /// ```
    pub fn get_mut(&mut self, target: HintTarget) -> &mut HintMode {
        match target {
            HintTarget::PerspectiveCorrection => &mut self.perspective_correction,
            HintTarget::PointSmooth => &mut self.point_smooth,
            HintTarget::LineSmooth => &mut self.line_smooth,
            HintTarget::PolygonSmooth => &mut self.polygon_smooth,
            HintTarget::Fog => &mut self.fog,
            HintTarget::Phong => &mut self.phong,
            HintTarget::TextureCompression => &mut self.texture_compression,
        }
    }
}

/// The scissor group (GL_SCISSOR_BIT; GL 1.5 table 6.17, "scissor" attribute).
///
/// ```
/// # use softgl::state::Scissor;
/// # use softgl::{Capability, Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.set_enabled(Capability::ScissorTest, true).unwrap();
/// ctx.scissor(1, 2, 3, 4).unwrap();
/// let s = ctx.state().scissor;
/// assert_eq!((s.test, s.scissor_box), (true, Scissor { x: 1, y: 2, width: 3, height: 4 }));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ScissorAttrib {
    /// GL_SCISSOR_TEST (glEnable).
    pub test: bool,
    /// GL_SCISSOR_BOX (glScissor).
    pub scissor_box: Scissor,
}

/// GL_MAX_LIST_NESTING: how deep display lists may call lists.
pub const MAX_LIST_NESTING: u32 = 64;

/// The list group (GL_LIST_BIT; GL 1.5 table 6.31, "list" attribute): the offset glCallLists adds.
///
/// ```
/// # use softgl::{Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.list_base(7).unwrap();
/// assert_eq!(ctx.state().list.base, 7);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ListAttrib {
    /// GL_LIST_BASE (glListBase).
    pub base: u32,
}

/// The pixel-store client group (GL_CLIENT_PIXEL_STORE_BIT; GL 1.5 table 6.20, "pixel-store" attribute), saved by
/// glPushClientAttrib only.
///
/// ```
/// # use softgl::state::PixelStoreAttrib;
/// # use softgl::{Context, ContextConfig, enums::GL_PACK_ALIGNMENT};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// assert_eq!(ctx.state().pixel_store, PixelStoreAttrib::default());
/// ctx.pixel_store(GL_PACK_ALIGNMENT, 1).unwrap();
/// assert_eq!(ctx.state().pixel_store.pack.alignment, 1);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PixelStoreAttrib {
    /// The GL_PACK_* modes (glReadPixels).
    pub pack: PixelStore,
    /// The GL_UNPACK_* modes.
    pub unpack: PixelStore,
}

/// All raw state of a context that glGet can return, one struct per glPushAttrib group (GL 1.5 tables 6.5-6.31,
/// the "attribute" column), as Mesa's `gl_context` keeps it; the matrix stacks and the attribute stacks are in no
/// group.
///
/// ```
/// # use softgl::state::State;
/// # use softgl::{Context, ContextConfig};
/// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
/// ctx.depth_mask(false).unwrap();
/// let s: &State = ctx.state();
/// assert!(!s.depth.writemask && s.color_buffer.writemask == [true; 4]);
/// assert_eq!((s.depth.clear_value, s.point.size), (1.0, 1.0));
/// ```
#[derive(Clone, Debug)]
pub struct State {
    /// Matrix stacks (no group).
    pub matrices: Matrices,
    /// GL_CURRENT_BIT.
    pub current: CurrentAttrib,
    /// GL_TRANSFORM_BIT.
    pub transform: TransformAttrib,
    /// GL_VIEWPORT_BIT.
    pub viewport: ViewportAttrib,
    /// GL_POLYGON_BIT.
    pub polygon: PolygonAttrib,
    /// GL_POINT_BIT.
    pub point: PointAttrib,
    /// GL_LINE_BIT.
    pub line: LineAttrib,
    /// GL_POLYGON_STIPPLE_BIT.
    pub polygon_stipple: PolygonStippleAttrib,
    /// GL_DEPTH_BUFFER_BIT.
    pub depth: DepthAttrib,
    /// GL_COLOR_BUFFER_BIT.
    pub color_buffer: ColorBufferAttrib,
    /// GL_LIGHTING_BIT.
    pub lighting: LightingAttrib,
    /// GL_HINT_BIT.
    pub hint: HintAttrib,
    /// GL_SCISSOR_BIT.
    pub scissor: ScissorAttrib,
    /// GL_LIST_BIT.
    pub list: ListAttrib,
    /// GL_EVAL_BIT.
    pub eval: EvalAttrib,
    /// GL_STENCIL_BUFFER_BIT.
    pub stencil: StencilAttrib,
    /// GL_ACCUM_BUFFER_BIT.
    pub accum: AccumAttrib,
    /// GL_PIXEL_MODE_BIT.
    pub pixel_mode: PixelModeAttrib,
    /// The pixel maps (glPixelMap; in no attribute group).
    pub pixel_maps: PixelMaps,
    /// GL_FOG_BIT.
    pub fog: FogAttrib,
    /// GL_TEXTURE_BIT: the texture units (the objects themselves are the share group's, `Context::textures`).
    pub texture: texture::TextureAttrib,
    /// The evaluator maps of glMap1 and glMap2 (no group).
    pub eval_maps: EvalMaps,
    /// GL_CLIENT_PIXEL_STORE_BIT (client).
    pub pixel_store: PixelStoreAttrib,
    /// GL_CLIENT_VERTEX_ARRAY_BIT (client): the vertex arrays and buffer bindings.
    pub arrays: arrays::ClientArrays,
    /// GL_ARRAY_ELEMENT_LOCK_FIRST_EXT / _COUNT_EXT (glLockArraysEXT; no group), None when unlocked.
    pub array_lock: Option<(i32, i32)>,
    /// The server attribute stack (glPushAttrib; no group).
    pub attrib_stack: Vec<attrib::SavedAttrib>,
    /// The client attribute stack (glPushClientAttrib; no group).
    pub client_attrib_stack: Vec<attrib::SavedClientAttrib>,
    /// Selection and feedback (glRenderMode, the name stack, the buffers; no group).
    pub select: select::SelectState,
    /// The counter of the active occlusion query (glBeginQuery(GL_SAMPLES_PASSED); no group), None when none is
    /// active: the fragments drawn while it is set add the ones that pass the depth and stencil tests.
    pub occlusion: Option<SampleCounter>,
    /// GL_MULTISAMPLE_BIT.
    pub multisample: MultisampleAttrib,
}

/// The samples-passed counter of one glBeginQuery … glEndQuery (GL 1.5 §4.1.6.1): the fragment stage adds to it
/// the fragments (one sample per pixel) that pass the alpha, stencil and depth tests, from any band's thread.
/// Equal only to itself (each glBeginQuery makes a new one), so that the bins start a new run of primitives with
/// it.
#[derive(Clone, Debug, Default)]
pub struct SampleCounter(pub std::sync::Arc<std::sync::atomic::AtomicU64>);

impl SampleCounter {
    /// Adds `n` passed samples.
    #[inline]
    pub fn add(&self, n: u64) {
        self.0.fetch_add(n, std::sync::atomic::Ordering::Relaxed);
    }

    /// The samples counted so far.
    pub fn get(&self) -> u64 {
        self.0.load(std::sync::atomic::Ordering::Relaxed)
    }
}

impl PartialEq for SampleCounter {
    fn eq(&self, other: &Self) -> bool {
        std::sync::Arc::ptr_eq(&self.0, &other.0)
    }
}

impl State {
    /// The initial state for a window of `width` x `height` (viewport and scissor cover it).
    ///
    /// ```
    /// # use softgl::state::State;
    /// # use softgl::{CompareFunc, MatrixMode};
    /// let s = State::new(40, 30);
    /// assert_eq!((s.viewport.viewport.width, s.scissor.scissor_box.height), (40, 30));
    /// assert_eq!((s.depth.func, s.transform.matrix_mode), (CompareFunc::Less, MatrixMode::ModelView));
    /// assert_eq!(s.viewport.depth_range, [0.0, 1.0]);
    /// ```
    pub fn new(width: i32, height: i32) -> Self {
        State {
            matrices: Matrices::default(),
            current: CurrentAttrib::default(),
            transform: TransformAttrib::default(),
            viewport: ViewportAttrib { viewport: Viewport { x: 0, y: 0, width, height }, depth_range: [0.0, 1.0] },
            polygon: PolygonAttrib::default(),
            point: PointAttrib::default(),
            line: LineAttrib::default(),
            polygon_stipple: PolygonStippleAttrib::default(),
            depth: DepthAttrib::default(),
            color_buffer: ColorBufferAttrib::default(),
            lighting: LightingAttrib::default(),
            hint: HintAttrib::default(),
            scissor: ScissorAttrib { test: false, scissor_box: Scissor { x: 0, y: 0, width, height } },
            list: ListAttrib::default(),
            eval: EvalAttrib::default(),
            stencil: StencilAttrib::default(),
            accum: AccumAttrib::default(),
            pixel_mode: PixelModeAttrib::default(),
            pixel_maps: PixelMaps::default(),
            fog: FogAttrib::default(),
            texture: texture::TextureAttrib::default(),
            eval_maps: EvalMaps::default(),
            pixel_store: PixelStoreAttrib::default(),
            arrays: arrays::ClientArrays::default(),
            array_lock: None,
            attrib_stack: Vec::new(),
            client_attrib_stack: Vec::new(),
            select: select::SelectState::default(),
            occlusion: None,
            multisample: MultisampleAttrib::default(),
        }
    }

    /// The matrix stack glMatrixMode selects (GL_MATRIX_MODE, in the transform group).
    ///
    /// ```
    /// # use softgl::{MatrixMode, state::State};
    /// let mut s = State::new(8, 8);
    /// s.transform.matrix_mode = MatrixMode::Projection;
    /// s.current_matrix().push().unwrap();
    /// assert_eq!((s.matrices.projection.depth(), s.matrices.modelview.depth()), (2, 1));
    /// ```
    pub fn current_matrix(&mut self) -> &mut matrix::MatrixStack {
        self.matrices.stack_mut(self.transform.matrix_mode, self.texture.active_index())
    }

    /// glEnable / glDisable of `cap`: sets its flag; enabling GL_COLOR_MATERIAL copies the current colour into the
    /// tracked material attributes at once (GL 1.5 §2.14.3).
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::{Capability, GlError, state::State};
    /// let mut s = State::new(8, 8);
    /// s.current.color = Vec4::new(1.0, 0.0, 0.0, 1.0);
    /// s.set_enabled(Capability::ColorMaterial, true).unwrap();
    /// assert_eq!(s.lighting.materials[0].diffuse, Vec4::new(1.0, 0.0, 0.0, 1.0));
    /// assert_eq!(s.set_enabled(Capability::Light(8), true), Err(GlError::InvalidEnum));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for an index past the table's count.
    pub fn set_enabled(&mut self, cap: Capability, on: bool) -> Result<(), crate::GlError> {
        *self.enable_flag(cap).ok_or(crate::GlError::InvalidEnum)? = on;
        if cap == Capability::ColorMaterial && on {
            self.track_color_material();
        }
        Ok(())
    }

    /// With GL_COLOR_MATERIAL enabled, writes the current colour into the tracked material attributes.
    ///
    /// ```
    /// # use glam::Vec4;
    /// # use softgl::state::State;
    /// let mut s = State::new(8, 8);
    /// s.current.color = Vec4::ZERO;
    /// s.track_color_material(); // disabled: nothing happens
    /// assert_eq!(s.lighting.materials[0].diffuse, Vec4::new(0.8, 0.8, 0.8, 1.0));
    /// s.lighting.color_material.enabled = true;
    /// s.track_color_material();
    /// assert_eq!(s.lighting.materials[1].ambient, Vec4::ZERO);
    /// ```
    pub fn track_color_material(&mut self) {
        let l = &mut self.lighting;
        if l.color_material.enabled {
            l.color_material.track(self.current.color, &mut l.materials);
        }
    }
}

/// GL_FOG_MODE (glFog): the fog factor's equation (GL 1.5 §3.10).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FogMode {
    /// GL_LINEAR: f = (end − c) / (end − start).
    Linear,
    /// GL_EXP: f = exp(−density · c).
    Exp,
    /// GL_EXP2: f = exp(−(density · c)²).
    Exp2,
}

impl TryFrom<u32> for FogMode {
    type Error = crate::GlError;
    fn try_from(v: u32) -> Result<Self, Self::Error> {
        match v {
            GL_LINEAR => Ok(FogMode::Linear),
            GL_EXP => Ok(FogMode::Exp),
            GL_EXP2 => Ok(FogMode::Exp2),
            _ => Err(crate::GlError::InvalidEnum),
        }
    }
}

impl From<FogMode> for u32 {
    fn from(m: FogMode) -> u32 {
        match m {
            FogMode::Linear => GL_LINEAR,
            FogMode::Exp => GL_EXP,
            FogMode::Exp2 => GL_EXP2,
        }
    }
}

/// The multisample group (GL_MULTISAMPLE_BIT, GL 1.5 table 6.16): its enables and glSampleCoverage's value and
/// invert flag. Stored and queried only: OSMesa's buffers have one sample per pixel (GL_SAMPLE_BUFFERS 0), so
/// none of it changes what is drawn (GL 1.5 §3.2.1), as in Mesa.
///
/// ```
/// # use softgl::state::MultisampleAttrib;
/// let m = MultisampleAttrib::default();
/// assert_eq!((m.enabled, m.sample_coverage, m.coverage_value, m.coverage_invert), (true, false, 1.0, false));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MultisampleAttrib {
    /// GL_MULTISAMPLE (initially on).
    pub enabled: bool,
    /// GL_SAMPLE_ALPHA_TO_COVERAGE.
    pub alpha_to_coverage: bool,
    /// GL_SAMPLE_ALPHA_TO_ONE.
    pub alpha_to_one: bool,
    /// GL_SAMPLE_COVERAGE.
    pub sample_coverage: bool,
    /// GL_SAMPLE_COVERAGE_VALUE, clamped to [0, 1] (initially 1).
    pub coverage_value: f32,
    /// GL_SAMPLE_COVERAGE_INVERT.
    pub coverage_invert: bool,
}

impl Default for MultisampleAttrib {
    fn default() -> Self {
        MultisampleAttrib {
            enabled: true,
            alpha_to_coverage: false,
            alpha_to_one: false,
            sample_coverage: false,
            coverage_value: 1.0,
            coverage_invert: false,
        }
    }
}

/// The fog group (GL_FOG_BIT, GL 1.5 table 6.9): glFog's parameters, GL_FOG and GL_COLOR_SUM.
///
/// ```
/// # use softgl::state::{FogAttrib, FogMode};
/// let f = FogAttrib::default();
/// assert_eq!((f.mode, f.density, f.start, f.end, f.coord_src_is_coord), (FogMode::Exp, 1.0, 0.0, 1.0, false));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogAttrib {
    /// GL_FOG.
    pub enabled: bool,
    /// GL_COLOR_SUM (GL 1.4 §3.9): the secondary colour is added when lighting is off. Mesa 22.3's glPopAttrib
    /// leaves it as it is, for GL_FOG_BIT and GL_ENABLE_BIT alike (`State::pop_attrib`).
    pub color_sum: bool,
    /// GL_FOG_MODE.
    pub mode: FogMode,
    /// GL_FOG_DENSITY, ≥ 0.
    pub density: f32,
    /// GL_FOG_START.
    pub start: f32,
    /// GL_FOG_END.
    pub end: f32,
    /// GL_FOG_COLOR, clamped to [0, 1] as Mesa stores it (and as glGet returns it).
    pub color: Vec4,
    /// GL_FOG_INDEX.
    pub index: f32,
    /// GL_FOG_COORD_SRC is GL_FOG_COORD (else GL_FRAGMENT_DEPTH: the eye-space |z|). Not restored by
    /// glPopAttrib(GL_FOG_BIT), as Mesa 22.3.
    pub coord_src_is_coord: bool,
}

impl Default for FogAttrib {
    fn default() -> Self {
        FogAttrib {
            enabled: false,
            color_sum: false,
            mode: FogMode::Exp,
            density: 1.0,
            start: 0.0,
            end: 1.0,
            color: Vec4::ZERO,
            index: 0.0,
            coord_src_is_coord: false,
        }
    }
}
