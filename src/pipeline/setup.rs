//! Primitive setup (GL 1.5 §3.3-3.5): edge functions in fixed point and attribute planes, as llvmpipe computes
//! them, so that coverage and interpolated values match it bit for bit.
//!
//! Coordinates are llvmpipe's window coordinates (y down, see `viewport`). Positions are snapped to 1/256 pixel
//! (SUBPIXEL_BITS = 8, round half to even) after moving the origin to the centre of pixel (0, 0), so that pixel
//! (i, j) samples at (256·i, 256·j). A pixel is inside an edge when its edge function is positive; edges that own
//! the pixel centres lying exactly on them get +1 (GL's rule as llvmpipe applies it: left edges and bottom edges,
//! in GL's y-up terms, own them; right and top edges do not).
//!
//! Attributes are planes a(i, j) = fma(dady, j, fma(dadx, i, a00)) over pixel indices, set up in f32 from the
//! unsnapped positions; colours are interpolated perspective-correctly (c/w and 1/w are planes, c = (c/w)·(1/(1/w)))
//! unless the perspective hint is GL_FASTEST; depth is linear in window space.
//!
//! Lines and points are set up as convex quads that go through the same edge test. Lines follow GL's diamond-exit
//! rule (§3.4.1) as llvmpipe approximates it, with wide lines as parallelograms offset along the minor axis
//! (§3.4.2); points are squares of the rounded size (§3.3).

use super::SUBPIXEL_BITS;
use super::viewport::WindowVertex;
use crate::plan::slots::{COLOR, EYE, FOG, NORMAL, SPEC};
use glam::{Vec3, Vec4};

const ONE: i64 = 1 << SUBPIXEL_BITS;
const ONE_F: f32 = ONE as f32;

/// An edge function E(i, j) = dx·i + dy·j + c over pixel indices; the pixel is inside when E > 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Edge {
    /// E(i+1, j) − E(i, j).
    pub dx: i64,
    /// E(i, j+1) − E(i, j).
    pub dy: i64,
    /// E(0, 0), with +1 folded in for edges that own the pixels lying exactly on them.
    pub c: i64,
}

/// A linear function of pixel indices: value(i, j) = fma(dady, j, fma(dadx, i, a00)).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Plane {
    /// Value at pixel (0, 0).
    pub a00: f32,
    /// Change per pixel in x.
    pub dadx: f32,
    /// Change per pixel in y.
    pub dady: f32,
}

impl Plane {
    /// A constant.
    pub fn constant(v: f32) -> Plane {
        Plane { a00: v, dadx: 0.0, dady: 0.0 }
    }

    /// The value at pixel (i, j).
    #[inline(always)]
    pub fn at(&self, i: f32, j: f32) -> f32 {
        self.dady.mul_add(j, self.dadx.mul_add(i, self.a00))
    }
}

/// Everything the rasterizer needs for one convex primitive.
#[derive(Clone, Debug, Default)]
pub struct Setup {
    /// The edges (3 for triangles, 4 for line and point quads).
    pub edges: [Edge; 4],
    /// How many of `edges` are used.
    pub n_edges: u8,
    /// Candidate pixels [x0, y0, x1, y1), already inside the plan's bounds.
    pub bbox: [i32; 4],
    /// Window z.
    pub z: Plane,
    /// 1/w when colours are interpolated perspective-correctly (their planes then hold colour·(1/w)).
    pub oow: Option<Plane>,
    /// R, G, B, A.
    pub color: [Plane; 4],
    /// R, G, B of the secondary colour, added per fragment (GL_SEPARATE_SPECULAR_COLOR).
    pub spec: Option<[Plane; 3]>,
    /// Window z in f64, for a 32-bit depth buffer (replaces `z` there).
    pub z64: Option<Plane64>,
    /// What the fragments compute beyond the colour planes: per-pixel lighting, or the coverage of a smooth point
    /// or line. Boxed, as few primitives have it.
    pub extra: Option<Box<Extra>>,
    /// The fog and texture coordinates' planes under GL_FOG (`FragState::fog`) or texturing
    /// (`FragState::texture`): their index in the list's `Setups::vary` (beside the records, so that other
    /// primitives pay a few bytes for them, and those that have them no allocation of their own).
    pub vary: Option<u32>,
    /// The polygon offset added to each fragment's depth when the fragment state says so (`FragState::offset`;
    /// 0 for lines and points).
    pub z_offset: f32,
    /// A filled triangle: the polygon stipple applies (`FragState::stipple`).
    pub filled: bool,
}

// The record every primitive's setup writes and the bins keep: 288 bytes (280 before the generics' index; the offset,
// stipple and coverage fields took the room `n_edges` gave up).
const _: () = assert!(std::mem::size_of::<Setup>() == 288);

/// Set-up primitives in order, and the generic planes (`Varyings`) that those with any refer to by index
/// (`Setup::vary`): the list the sinks set up into and the bins keep as a segment. Its two vectors' memory is
/// kept from list to list, so that setting up a primitive allocates nothing.
#[derive(Debug, Default)]
pub struct Setups {
    /// The primitives.
    pub prims: Vec<Setup>,
    /// The generic planes of the primitives that have them.
    pub vary: Vec<Varyings>,
}

impl Setups {
    /// How many primitives.
    #[inline]
    pub fn len(&self) -> usize {
        self.prims.len()
    }

    /// Whether there is none.
    pub fn is_empty(&self) -> bool {
        self.prims.is_empty()
    }

    /// Empties the list, keeping its memory.
    pub fn clear(&mut self) {
        self.prims.clear();
        self.vary.clear();
    }

    /// Appends `s` with its generic planes `vary` and returns it (inlined, so that `s` is built in place).
    #[inline(always)]
    pub fn push(&mut self, mut s: Setup, vary: Option<Varyings>) -> &mut Setup {
        s.vary = vary.map(|v| {
            self.vary.push(v);
            (self.vary.len() - 1) as u32
        });
        self.prims.push(s);
        self.prims.last_mut().expect("just pushed")
    }

    /// The generic planes of `s`, one of this list's primitives.
    #[inline(always)]
    pub fn varyings(&self, s: &Setup) -> Option<&Varyings> {
        s.vary.and_then(|k| self.vary.get(k as usize))
    }

    /// Moves the primitives of `other` onto the end of this list (their generic planes with them), leaving it
    /// empty.
    pub fn append(&mut self, other: &mut Setups) {
        if other.vary.is_empty() {
            return self.prims.append(&mut other.prims);
        }
        let base = self.vary.len() as u32;
        self.prims.extend(other.prims.drain(..).map(|mut s| {
            s.vary = s.vary.map(|k| k + base);
            s
        }));
        self.vary.append(&mut other.vary);
    }
}

/// Which generic attributes a primitive's fragments interpolate beyond the colours: the fog coordinate (GL_FOG)
/// and the texture coordinates of the texturing units (`plan::texturing::TexturePlan`: `tex` units from slot
/// `tex_base`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Generics {
    /// The fog coordinate (slot `FOG`).
    pub fog: bool,
    /// The slot of the first unit's texture coordinates.
    pub tex_base: u8,
    /// How many units' coordinates (s, t, r, q each).
    pub tex: u8,
}

impl Generics {
    /// Whether there is any.
    pub fn any(self) -> bool {
        self.fog || self.tex > 0
    }

    /// These generics when there is any, as the setup functions take them (decided once per batch, so that a
    /// primitive without any pays one test of an `Option`).
    pub fn live(self) -> Option<Generics> {
        self.any().then_some(self)
    }
}

/// The generic attributes of a primitive's fragments (`Generics`), interpolated as llvmpipe interpolates generic
/// varyings: perspective-correctly (value·(1/w) and 1/w planes, value = plane · (1 / (1/w)) per fragment) unless
/// the colours are interpolated affinely (GL_PERSPECTIVE_CORRECTION_HINT = GL_FASTEST), whatever the shade model.
#[derive(Clone, Debug)]
pub struct Varyings {
    /// 1/w, when perspective-correct.
    pub oow: Option<Plane>,
    /// The fog coordinate (times 1/w when perspective-correct), under GL_FOG (GL 1.5 §3.10).
    pub fog: Plane,
    /// How many texturing units' coordinates there are (`tex0` and then `more`).
    pub units: u8,
    /// The first unit's s, t, r, q (times 1/w when perspective-correct; GL 1.5 §3.8), kept inline so that one
    /// texturing unit costs no allocation.
    pub tex0: [Plane; 4],
    /// The other units' (multitexturing).
    pub more: Vec<[Plane; 4]>,
}

impl Varyings {
    /// Varyings with the texture coordinates' planes `tex` (one array per unit).
    fn new(oow: Option<Plane>, fog: Plane, mut tex: impl Iterator<Item = [Plane; 4]>) -> Varyings {
        let tex0 = tex.next();
        let more: Vec<[Plane; 4]> = tex.collect();
        let units = tex0.map_or(0, |_| 1 + more.len() as u8);
        Varyings { oow, fog, units, tex0: tex0.unwrap_or_default(), more }
    }

    /// Unit `k`'s planes, when it has coordinates.
    #[inline(always)]
    pub fn unit(&self, k: usize) -> Option<&[Plane; 4]> {
        match k {
            _ if k >= self.units as usize => None,
            0 => Some(&self.tex0),
            _ => self.more.get(k - 1),
        }
    }

    /// 1 / (1/w) at pixel (i, j), or 1 when affine.
    #[inline(always)]
    pub fn w_at(&self, i: f32, j: f32) -> f32 {
        match &self.oow {
            Some(w) => 1.0 / w.at(i, j),
            None => 1.0,
        }
    }

    /// The interpolated fog coordinate at pixel (i, j).
    #[inline(always)]
    pub fn fog_at(&self, i: f32, j: f32) -> f32 {
        let c = self.fog.at(i, j);
        match &self.oow {
            Some(w) => c * (1.0 / w.at(i, j)),
            None => c,
        }
    }

    /// Unit `k`'s interpolated (s, t, r, q) at pixel (i, j), with `w` = `w_at(i, j)`.
    #[inline(always)]
    pub fn tex_at(&self, k: usize, i: f32, j: f32, w: f32) -> [f32; 4] {
        let Some(p) = self.unit(k) else { return [0.0, 0.0, 0.0, 1.0] };
        if self.oow.is_some() {
            std::array::from_fn(|c| p[c].at(i, j) * w)
        } else {
            std::array::from_fn(|c| p[c].at(i, j))
        }
    }
}

/// The generic planes `g` of a primitive from a plane-fitting function over (value at v0, at v1…); None when it
/// has none.
fn varyings<const V: usize, const N: usize>(
    v: [&WindowVertex<N>; V],
    perspective: bool,
    g: Option<Generics>,
    plane: impl Fn([f32; V]) -> Plane,
) -> Option<Varyings> {
    let g = g?;
    let w: [f32; V] = std::array::from_fn(|k| if perspective { v[k].oow } else { 1.0 });
    let fit = |slot: usize, c: usize| plane(std::array::from_fn(|k| v[k].attrs[slot][c] * w[k]));
    let fog = if g.fog { fit(FOG, 0) } else { Plane::default() };
    let tex = (0..g.tex as usize).map(|k| std::array::from_fn(|c| fit(g.tex_base as usize + k, c)));
    Some(Varyings::new(perspective.then(|| plane(w)), fog, tex))
}

/// What a primitive's fragments compute beyond the colour planes (`Setup::extra`).
#[derive(Clone, Debug)]
#[allow(clippy::large_enum_variant)] // boxed whole in `Setup::extra`
pub enum Extra {
    /// Per-pixel lighting (GL_PHONG_WIN), replacing the colour planes.
    Phong(PhongSetup),
    /// A triangle of a smooth point or line: its fragments' alpha is scaled by their coverage.
    Coverage(Coverage),
    /// A pixel rectangle (glBitmap, glDrawPixels, glCopyPixels): which pixels it draws and with what.
    Pixels(PixelRect),
}

/// The fragments of a pixel rectangle (GL 1.5 §3.6.5, §3.7): the rectangle's pixels (the primitive's `bbox`)
/// each take one pixel of a source image, by column and row maps (the pixel zoom; the identity for bitmaps).
#[derive(Clone, Debug)]
pub struct PixelRect {
    /// The first column and (y-down) row of the primitive's bounding box, where `cols` and `rows` start.
    pub origin: [i32; 2],
    /// For each column of the box from `origin`, the source column its pixels take.
    pub cols: std::sync::Arc<[u32]>,
    /// For each row of the box from `origin`, the source row.
    pub rows: std::sync::Arc<[u32]>,
    /// The source image's width.
    pub width: usize,
    /// The source pixels.
    pub data: PixelData,
}

/// What each source pixel of a pixel rectangle gives its fragment.
#[derive(Clone, Debug)]
pub enum PixelData {
    /// glBitmap: a fragment (with the raster position's colour) where the bit is set, none where it is clear.
    Mask(std::sync::Arc<[bool]>),
    /// glDrawPixels and glCopyPixels of colours: the fragment's colour (RGBA in [0, 1]), replacing the primary
    /// colour.
    Color(std::sync::Arc<[[f32; 4]]>),
    /// glDrawPixels and glCopyPixels of depth: the fragment's window z (in [0, 1]), with the raster colour.
    Depth(std::sync::Arc<[f32]>),
}

impl PixelData {
    /// The source pixels at `index` (`u32::MAX`: none, a clear bit or a zero value), in that order.
    pub fn resample(&self, index: &[u32]) -> PixelData {
        fn pick<T: Copy>(v: &[T], index: &[u32], none: T) -> std::sync::Arc<[T]> {
            index.iter().map(|&k| v.get(k as usize).copied().unwrap_or(none)).collect()
        }
        match self {
            PixelData::Mask(m) => PixelData::Mask(pick(m, index, false)),
            PixelData::Color(c) => PixelData::Color(pick(c, index, [0.0; 4])),
            PixelData::Depth(d) => PixelData::Depth(pick(d, index, 0.0)),
        }
    }
}

impl PixelRect {
    /// The index into the source image of the pixel at column `i`, y-down row `j` of the box.
    #[inline(always)]
    pub fn index(&self, i: i32, j: i32) -> usize {
        let c = self.cols[(i - self.origin[0]) as usize] as usize;
        self.rows[(j - self.origin[1]) as usize] as usize * self.width + c
    }
}

/// A pixel rectangle's primitive: the pixels `pixels` covers (its box: `origin` and the maps' lengths, inside the
/// plan's bounds), each fragment at window depth `z` (the raster position's, through the [−1, 1] clip depth of
/// Mesa's quad), with the raster position's `color` and `secondary` colour, fog coordinate `distance` and
/// texture coordinates `tex` (of each unit, constant over the rectangle).
pub fn pixel_rect(
    params: &Params,
    pixels: PixelRect,
    z: f32,
    color: Vec4,
    secondary: Vec4,
    distance: f32,
    tex: &[Vec4],
) -> (Setup, Option<Varyings>) {
    let [x0, y0] = pixels.origin;
    let bbox = [x0, y0, x0 + pixels.cols.len() as i32, y0 + pixels.rows.len() as i32];
    let z = (z * 2.0 - 1.0) * 0.5 + 0.5;
    let c = Plane::constant;
    let vary = params.vary.map(|g| {
        let tex = (0..g.tex as usize).map(|k| tex.get(k).copied().unwrap_or(Vec4::W).to_array().map(c));
        Varyings::new(None, c(distance), tex)
    });
    let s = Setup {
        edges: [Edge::default(); 4],
        n_edges: 0,
        bbox,
        z: c(z),
        oow: None,
        color: color.to_array().map(c),
        spec: params.separate.then(|| [c(secondary.x), c(secondary.y), c(secondary.z)]),
        z64: params.precise.then_some(Plane64 { a00: z as f64, dadx: 0.0, dady: 0.0 }),
        extra: Some(Box::new(Extra::Pixels(pixels))),
        vary: None,
        z_offset: 0.0,
        filled: false,
    };
    (s, vary)
}

/// Which of gallium's draw-module antialiasing shaders a triangle's fragments run (the stage appended to the
/// fragment shader, `nir_lower_aapoint_fs` and `nir_lower_aaline_fs`), over the varying (v0, v1, v2, v3) that the
/// stage's vertices carry.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CoverageKind {
    /// draw_pipe_aapoint.c: v = (x, y, k, 1), x and y from −1 to 1 across the point's square and k = (1 − 1/r)²
    /// for radius r. With d = x² + y², a fragment with v3 < d is discarded, and the alpha of the others is
    /// multiplied by (v3 − d) · (1 / (v3 − k)) where k ≥ d, else by v3. (The NIR pass selects the two the other
    /// way round from its own comment and from the TGSI shader it replaced: the ring between √k and 1 keeps its
    /// alpha and the inside is brightened, by up to 1/(1 − k). Mesa 22.3 draws them so, and so does softgl.)
    Point,
    /// draw_pipe_aaline.c: v = (±hw, hw, ±hl, hl), hw the half width plus a half pixel and hl the half length
    /// plus a half pixel (twice the half length for segments shorter than a pixel), across and along the line's
    /// rectangle. The alpha is multiplied by sat(v1 − |v0|) · sat(v3 − |v2|).
    Line,
}

/// The coverage varying of a smooth point's or line's triangle (`CoverageKind`), interpolated perspective-correctly
/// as llvmpipe interpolates generic varyings: planes of v·(1/w) and of 1/w, v = plane · (1 / (1/w)) per fragment.
#[derive(Clone, Copy, Debug)]
pub struct Coverage {
    /// Point or line.
    pub kind: CoverageKind,
    /// The four components, times 1/w.
    pub v: [Plane; 4],
    /// 1/w.
    pub oow: Plane,
}

impl Coverage {
    /// The factor the alpha of the fragment at pixel (i, j) is multiplied by, and whether the fragment is kept, in
    /// f32 as llvmpipe compiles the stage (no fused operations; a division for the reciprocal).
    #[inline(always)]
    pub fn at(&self, i: f32, j: f32) -> (f32, bool) {
        let w = 1.0 / self.oow.at(i, j);
        let v = self.v.map(|p| p.at(i, j) * w);
        match self.kind {
            CoverageKind::Point => {
                let d = v[0] * v[0] + v[1] * v[1];
                let coverage = (1.0 / (v[3] + -v[2])) * (v[3] + -d);
                // Discarded where v3 < d (so a NaN distance keeps the fragment, as the shader's compare does).
                let discarded = v[3] < d;
                (if v[2] >= d { coverage } else { v[3] }, !discarded)
            }
            CoverageKind::Line => {
                let across = super::saturate(v[1] + -v[0].abs());
                let along = super::saturate(v[3] + -v[2].abs());
                (across * along, true)
            }
        }
    }
}

/// What a fragment needs to be lit per pixel: interpolated eye position and normal (planes over pixels, holding
/// value·(1/w) when perspective-correct, like the colours), the lights and the face's material products.
#[derive(Clone, Debug)]
pub struct PhongSetup {
    /// The lighting plan.
    pub light: std::sync::Arc<super::lighting::LightPlan>,
    /// The material products of the face drawn.
    pub products: super::lighting::Products,
    /// Back face of two-sided lighting: the normal is flipped.
    pub flip: bool,
    /// Eye x, y, z.
    pub eye: [Plane; 3],
    /// Normal x, y, z.
    pub normal: [Plane; 3],
}

/// Attaches per-pixel lighting to a triangle set up from `v`: planes of the `EYE` and `NORMAL` slots.
pub fn attach_phong<const N: usize>(
    s: &mut Setup,
    v: [&WindowVertex<N>; 3],
    light: std::sync::Arc<super::lighting::LightPlan>,
    products: super::lighting::Products,
    flip: bool,
) {
    let tp = TriPlanes::new(v);
    let w = s.oow.is_some().then(|| v.map(|x| x.oow));
    let plane = |a| tp.plane(a);
    let eye = slot_planes(v, EYE, w.as_ref(), &plane);
    let normal = slot_planes(v, NORMAL, w.as_ref(), &plane);
    s.extra = Some(Box::new(Extra::Phong(PhongSetup { light, products, flip, eye, normal })));
}

/// A linear function of pixel indices in f64: value(i, j) = a00 + dadx·i + dady·j.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Plane64 {
    /// Value at pixel (0, 0).
    pub a00: f64,
    /// Change per pixel in x.
    pub dadx: f64,
    /// Change per pixel in y.
    pub dady: f64,
}

impl Plane64 {
    /// The value at pixel (i, j).
    #[inline(always)]
    pub fn at(&self, i: f64, j: f64) -> f64 {
        self.a00 + self.dadx * i + self.dady * j
    }

    /// The plane through the values `z` at the window positions of `v` (pixel centres at i + 0.5).
    fn through<const N: usize>(v: [&WindowVertex<N>; 3]) -> Plane64 {
        let p = v.map(|w| (w.window.x as f64 - 0.5, w.window.y as f64 - 0.5, w.z64));
        let (dx01, dy01, dx20, dy20) = (p[0].0 - p[1].0, p[0].1 - p[1].1, p[2].0 - p[0].0, p[2].1 - p[0].1);
        let ooa = 1.0 / (dx01 * dy20 - dy01 * dx20);
        let (dz01, dz20) = (p[0].2 - p[1].2, p[2].2 - p[0].2);
        let dadx = (dz01 * dy20 - dz20 * dy01) * ooa;
        let dady = (dz20 * dx01 - dz01 * dx20) * ooa;
        Plane64 { a00: p[0].2 - dadx * p[0].0 - dady * p[0].1, dadx, dady }
    }
}

/// The constant colours of a flat-shaded primitive: primary and secondary.
pub type FlatColors = (Vec4, Vec4);

/// The planes of the first `C` components of slot `slot` of the `V` vertices `v`, from a plane-fitting function
/// over (value at v0, at v1, ...), each value times `w[k]` (1/w) when interpolated perspective-correctly. Plain loops
/// over fixed-size arrays rather than `array::from_fn` or `map`: this runs for every triangle, and LLVM stops
/// inlining `from_fn`'s closures once the caller grows (which cost the lit scenes some 150 instructions a
/// triangle).
#[inline(always)]
fn slot_planes<const V: usize, const C: usize, const N: usize>(
    v: [&WindowVertex<N>; V],
    slot: usize,
    w: Option<&[f32; V]>,
    plane: &impl Fn([f32; V]) -> Plane,
) -> [Plane; C] {
    let mut out = [Plane::default(); C];
    for (i, o) in out.iter_mut().enumerate() {
        let mut a = [0.0f32; V];
        for k in 0..V {
            let value = v[k].attrs[slot][i];
            a[k] = match w {
                Some(w) => value * w[k],
                None => value,
            };
        }
        *o = plane(a);
    }
    out
}

/// The colour planes of a primitive (slot `COLOR`, and `SPEC` when the secondary colour is `separate`) from a
/// plane-fitting function over (value at v0, at v1…), with the 1/w plane when `perspective`.
fn color_planes<const V: usize, const N: usize>(
    v: [&WindowVertex<N>; V],
    perspective: bool,
    flat: Option<FlatColors>,
    separate: bool,
    plane: impl Fn([f32; V]) -> Plane,
) -> (Option<Plane>, [Plane; 4], Option<[Plane; 3]>) {
    if let Some((c, sc)) = flat {
        let spec = separate.then(|| [0, 1, 2].map(|i| Plane::constant(sc[i])));
        return (None, c.to_array().map(Plane::constant), spec);
    }
    let mut w = [1.0f32; V];
    if perspective {
        for k in 0..V {
            w[k] = v[k].oow;
        }
    }
    let ww = perspective.then_some(&w);
    let color = slot_planes(v, COLOR, ww, &plane);
    let spec = separate.then(|| slot_planes(v, SPEC, ww, &plane));
    (perspective.then(|| plane(w)), color, spec)
}

/// Fixed-point coordinates stay below 2^30 in magnitude (4 million pixels), so that edge functions cannot
/// overflow i64. Clipping keeps every real primitive far inside this.
const LIMIT: f32 = (1u64 << 30) as f32;

/// Snaps a window coordinate to fixed point with pixel centres at integers (round half to even).
/// Non-finite or huge values give None.
#[inline]
fn snap(v: f32) -> Option<i64> {
    let f = (v - 0.5) * ONE_F;
    // Below 2^30 (where f32s are integers already, so rounding first would not change the test), adding 1.5·2^52
    // in f64 rounds f to an integer, ties to even, and leaves it in the low mantissa bits: no library rint and
    // no saturating conversion.
    if f.abs() < LIMIT { Some((f as f64 + 6_755_399_441_055_744.0).to_bits() as u32 as i32 as i64) } else { None }
}

/// Round half away from zero to an integer (gallium's iround), None when not finite or huge.
#[inline]
fn iround(v: f32) -> Option<i64> {
    let r = v.round();
    if r.abs() < LIMIT { Some(r as i64) } else { None }
}

/// Edge functions of the polygon `p` (fixed point), whose interior is on the positive side of each edge
/// k → k+1.
fn edges_of(p: &[(i64, i64)], out: &mut [Edge; 4]) {
    let n = p.len();
    for k in 0..n {
        let (a, b) = (p[k], p[(k + 1) % n]);
        let da = a.1 - b.1; // dcdx in llvmpipe's terms
        let db = a.0 - b.0; // dcdy
        let mut c = da * a.0 - db * a.1;
        if da < 0 || (da == 0 && db < 0) {
            c += 1;
        }
        out[k] = Edge { dx: -da * ONE, dy: db * ONE, c };
    }
}

/// The candidate pixel range of fixed-point points `p`, intersected with `bounds` (llvmpipe's rounding, which
/// agrees with the edge rule at the extremes).
fn bbox_of(p: &[(i64, i64)], bounds: [i32; 4]) -> Option<[i32; 4]> {
    let (mut x0, mut y0, mut x1, mut y1) = (i64::MAX, i64::MAX, i64::MIN, i64::MIN);
    for &(x, y) in p {
        x0 = x0.min(x);
        y0 = y0.min(y);
        x1 = x1.max(x);
        y1 = y1.max(y);
    }
    let b = [
        ((x0 + ONE - 1) >> SUBPIXEL_BITS).max(bounds[0] as i64),
        ((y0 + ONE) >> SUBPIXEL_BITS).max(bounds[1] as i64),
        ((x1 + ONE - 1) >> SUBPIXEL_BITS).min(bounds[2] as i64),
        ((y1 + ONE) >> SUBPIXEL_BITS).min(bounds[3] as i64),
    ];
    if b[0] >= b[2] || b[1] >= b[3] {
        return None;
    }
    Some(b.map(|v| v as i32))
}

/// Whether a triangle whose candidate pixels `bbox` are few covers any of them: each pixel tested against the
/// edges as the rasterizer tests it (`rasterize::row_span`: every edge function > 0), so that a tiny triangle
/// that covers no pixel centre (most of a distant dense mesh's) costs no planes, no bin entry and no kernel call.
/// Larger boxes answer true without testing: they almost always cover pixels, and the rasterizer finds out.
#[inline]
fn covers_a_pixel(edges: &[Edge], bbox: [i32; 4]) -> bool {
    let [x0, y0, x1, y1] = bbox;
    if (x1 - x0) as i64 * (y1 - y0) as i64 > 16 {
        return true;
    }
    (y0..y1).any(|j| (x0..x1).any(|i| edges.iter().all(|e| e.dx * i as i64 + e.dy * j as i64 + e.c > 0)))
}

/// The result of snapping a triangle: fixed-point positions and twice the signed area (> 0: counter-clockwise
/// in GL's window coordinates).
pub struct Snapped {
    p: [(i64, i64); 3],
    /// Twice the signed fixed-point area.
    pub area: i64,
}

/// Snaps a triangle's positions. None for non-finite positions.
pub fn snap_triangle<const N: usize>(v: [&WindowVertex<N>; 3]) -> Option<Snapped> {
    let mut p = [(0i64, 0i64); 3];
    for k in 0..3 {
        p[k] = (snap(v[k].window.x)?, snap(v[k].window.y)?);
    }
    let area = (p[0].0 - p[1].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[0].1 - p[1].1);
    Some(Snapped { p, area })
}

/// Planes for attributes of a triangle (a[0] at v0, ...), set up as llvmpipe's setup code does.
struct TriPlanes {
    x0c: f32,
    y0c: f32,
    dy20o: f32,
    dy01o: f32,
    dx20o: f32,
    dx01o: f32,
}

impl TriPlanes {
    fn new<const N: usize>(v: [&WindowVertex<N>; 3]) -> TriPlanes {
        let (p0, p1, p2) = (v[0].window, v[1].window, v[2].window);
        let dx01 = p0.x - p1.x;
        let dy01 = p0.y - p1.y;
        let dx20 = p2.x - p0.x;
        let dy20 = p2.y - p0.y;
        let ooa = 1.0 / (dx01 * dy20 - dy01 * dx20);
        TriPlanes {
            x0c: p0.x - 0.5,
            y0c: p0.y - 0.5,
            dy20o: dy20 * ooa,
            dy01o: dy01 * ooa,
            dx20o: dx20 * ooa,
            dx01o: dx01 * ooa,
        }
    }

    fn plane(&self, a: [f32; 3]) -> Plane {
        let da01 = a[0] - a[1];
        let da20 = a[2] - a[0];
        let dadx = da01 * self.dy20o - da20 * self.dy01o;
        let dady = da20 * self.dx01o - da01 * self.dx20o;
        Plane { a00: a[0] - (dadx * self.x0c + dady * self.y0c), dadx, dady }
    }
}

/// What the primitives of a batch are set up with, gathered from its plan once (`Params::of`) rather than
/// passed one by one to every triangle's setup (lines and points take its fields).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// The pixels that may be drawn (`Plan::bounds`).
    pub bounds: [i32; 4],
    /// Colours and generics interpolated perspective-correctly (`Plan::perspective`).
    pub perspective: bool,
    /// The secondary colour's planes (`Plan::secondary`).
    pub separate: bool,
    /// The generic attributes, when there are any (`Plan::generics`).
    pub vary: Option<Generics>,
    /// Window z in f64 too (`Plan::precise`).
    pub precise: bool,
}

impl Params {
    /// The parameters of `plan`.
    pub fn of(plan: &crate::plan::Plan) -> Params {
        Params {
            bounds: plan.bounds,
            perspective: plan.perspective,
            separate: plan.secondary,
            vary: plan.generics().live(),
            precise: plan.precise.is_some(),
        }
    }
}

/// Sets up a filled triangle from its snapped positions onto the end of `out` (built there, not moved) and
/// returns it; None when it covers no candidate pixel. `flat` gives the constant colour of flat shading.
pub fn triangle<'o, const N: usize>(
    s: &Snapped,
    v: [&WindowVertex<N>; 3],
    flat: Option<FlatColors>,
    params: &Params,
    out: &'o mut Setups,
) -> Option<&'o mut Setup> {
    let Params { bounds, perspective, separate, vary, precise } = *params;
    let (mut p, mut v) = (s.p, v);
    if s.area < 0 {
        p.swap(0, 1);
        v.swap(0, 1);
    }
    let bbox = bbox_of(&p, bounds)?;
    let mut edges = [Edge::default(); 4];
    edges_of(&p, &mut edges);
    if !covers_a_pixel(&edges[..3], bbox) {
        return None;
    }
    let tp = TriPlanes::new(v);
    let z = tp.plane([v[0].window.z, v[1].window.z, v[2].window.z]);
    let (oow, color, spec) = color_planes(v, perspective, flat, separate, |a| tp.plane(a));
    let z64 = precise.then(|| Plane64::through(v));
    let extra = None;
    let vary_planes = varyings(v, perspective, vary, |a| tp.plane(a));
    let s = Setup { edges, n_edges: 3, bbox, z, oow, color, spec, z64, extra, vary: None, z_offset: 0.0, filled: true };
    Some(out.push(s, vary_planes))
}

/// Sets up one triangle of a smooth point's or line's rectangle (`pipeline::smooth`) onto the end of `out`, as
/// llvmpipe draws the triangles gallium's draw module makes of them: like any filled triangle, but with the
/// rasterizer state the draw module binds for them (no culling, offset or polygon stipple), and with the coverage
/// varying `tex` at the vertices.
pub fn coverage_triangle<const N: usize>(
    v: [&WindowVertex<N>; 3],
    tex: [Vec4; 3],
    kind: CoverageKind,
    flat: Option<FlatColors>,
    params: &Params,
    out: &mut Setups,
) {
    let Some(s) = snap_triangle(v) else { return };
    if s.area == 0 {
        return;
    }
    let Some(t) = triangle(&s, v, flat, params, out) else { return };
    t.filled = false;
    // The planes in the vertex order `triangle` fitted them (v0 and v1 swapped for a clockwise triangle).
    let (v, tex) = if s.area < 0 { ([v[1], v[0], v[2]], [tex[1], tex[0], tex[2]]) } else { (v, tex) };
    let tp = TriPlanes::new(v);
    let w = v.map(|x| x.oow);
    let planes = std::array::from_fn(|c| tp.plane(std::array::from_fn(|k| tex[k][c] * w[k])));
    t.extra = Some(Box::new(Extra::Coverage(Coverage { kind, v: planes, oow: tp.plane(w) })));
}

/// The polygon offset of a filled triangle as llvmpipe's setup computes it (lp_state_setup.c, in f32 without fused
/// operations): with d01 = v0 − v1 and d20 = v2 − v0 in window coordinates and ooa = 1 / (dx01·dy20 − dy01·dx20),
/// ∂z/∂x = |(dz20·dy01 − dy20·dz01)·ooa|, ∂z/∂y = |(dx20·dz01 − dz20·dx01)·ooa|, and the offset is
/// units + factor · max (the larger, or ∂z/∂y unless ∂z/∂x is greater or either is NaN: an unordered compare).
/// The vertices are taken in the order `triangle` sets them up in (v0 and v1 swapped for a clockwise `s`), so
/// that the offset is computed apart from the common setup (`Setup::z_offset`), only for scenes that use it.
pub fn fragment_offset<const N: usize>(s: &Snapped, v: [&WindowVertex<N>; 3], o: &crate::plan::OffsetPlan) -> f32 {
    let v = if s.area < 0 { [v[1], v[0], v[2]] } else { v };
    let (p0, p1, p2) = (v[0].window, v[1].window, v[2].window);
    let d01 = p0 - p1;
    let d20 = p2 - p0;
    let ooa = 1.0 / (d01.x * d20.y - d01.y * d20.x);
    let dzdx = ((d20.z * d01.y - d20.y * d01.z) * ooa).abs();
    let dzdy = ((d20.x * d01.z - d20.z * d01.x) * ooa).abs();
    // An unordered greater-than (LLVMRealUGT): NaN picks ∂z/∂x.
    let max = if dzdx > dzdy || dzdx.is_nan() || dzdy.is_nan() { dzdx } else { dzdy };
    o.units + max * o.factor
}

/// The polygon offset of a triangle as gallium's draw module computes it for the triangles it handles
/// (draw_pipe_offset.c, f32 without fused operations): with e = v0 − v2, f = v1 − v2, det = ex·fy − ey·fx,
/// ∂z/∂x = |(ey·fz − ez·fy) / det|, ∂z/∂y = |(ez·fx − ex·fz) / det| (as products with 1/det), and the offset is
/// units + max(∂z/∂x, ∂z/∂y) · factor.
pub fn vertex_offset<const N: usize>(v: [&WindowVertex<N>; 3], o: &crate::plan::OffsetPlan) -> f32 {
    let (v0, v1, v2) = (v[0].window, v[1].window, v[2].window);
    let e = v0 - v2;
    let f = v1 - v2;
    let det = e.x * f.y - e.y * f.x;
    let inv_det = 1.0 / det;
    let a = e.y * f.z - e.z * f.y;
    let b = e.z * f.x - e.x * f.z;
    let dzdx = (a * inv_det).abs();
    let dzdy = (b * inv_det).abs();
    let max = if dzdx > dzdy { dzdx } else { dzdy };
    o.units + max * o.factor
}

#[inline]
fn nonneg(t: f32) -> bool {
    t >= 0.0
}

#[inline]
fn frac(t: f32) -> f32 {
    t - t.floor()
}

/// Sets up a line segment from `a` to `b` of `width` pixels (rounded to a whole number, at least 1), with the
/// diamond-exit endpoint rules; None when it has no length or covers no candidate pixel.
#[allow(clippy::too_many_arguments)]
pub fn line<const N: usize>(
    a: &WindowVertex<N>,
    b: &WindowVertex<N>,
    width: f32,
    bounds: [i32; 4],
    perspective: bool,
    flat: Option<FlatColors>,
    separate: bool,
    vary: Option<Generics>,
    precise: bool,
) -> Option<(Setup, Option<Varyings>)> {
    let (x1, y1, x2, y2) = (a.window.x, a.window.y, b.window.x, b.window.y);
    let dx = x1 - x2;
    let dy = y1 - y2;
    let len2 = dx * dx + dy * dy;
    if len2 == 0.0 || !len2.is_finite() {
        return None;
    }
    let fw = iround(width.clamp(1.0, crate::state::MAX_POINT_LINE_SIZE))? * ONE;
    let half = fw / 2;
    let x1d = x1 - x1.floor() - 0.5;
    let y1d = y1 - y1.floor() - 0.5;
    let x2d = x2 - x2.floor() - 0.5;
    let mut y2d = y2 - y2.floor() - 0.5;
    let (mut xo, mut yo, mut xe, mut ye) = (0.0f32, 0.0f32, 0.0f32, 0.0f32);
    let (mut ax, mut ay, mut bx, mut by) = (x1, y1, x2, y2);
    let x_major = dx.abs() >= dy.abs();
    let corners: [(i64, i64); 4];
    if x_major {
        let m = dy / dx;
        if y2d == -0.5 && dy < 0.0 {
            y2d = 0.5;
        }
        let ds = if x1d.abs() + y1d.abs() < 0.5 {
            true
        } else if nonneg(x1d) == nonneg(-dx) {
            false
        } else if nonneg(-y1d) != nonneg(dy) {
            true
        } else {
            let yi = frac(y1) + x1d * m;
            yi < 1.0 && yi > 0.0
        };
        let de = if x2d.abs() + y2d.abs() < 0.5 || nonneg(x2d) != nonneg(-dx) {
            false
        } else if nonneg(-y2d) == nonneg(dy) {
            true
        } else {
            let yi = frac(y2) + x2d * m;
            yi < 1.0 && yi > 0.0
        };
        let ws = nonneg(-x1d) != nonneg(dx);
        let we = nonneg(x2d) == nonneg(-dx) || x2d == 0.0;
        if dx < 0.0 {
            (ax, ay, bx, by) = (x2, y2, x1, y1);
            if ws != ds {
                xe = -x1d - 0.5;
                ye = xe * m;
            }
            if we != de {
                xo = -x2d - 0.5;
                yo = xo * m;
            }
        } else {
            if ws != ds {
                xo = -x1d + 0.5;
                yo = xo * m;
            }
            if we != de {
                xe = -x2d + 0.5;
                ye = xe * m;
            }
        }
        let p0x = iround(ONE_F * (ax + xo - 0.5))?;
        let p1x = iround(ONE_F * (bx + xe - 0.5))?;
        let p0y = iround(ONE_F * (ay + yo - 0.5))?;
        let p1y = iround(ONE_F * (by + ye - 0.5))?;
        corners = [(p0x, p0y - half), (p1x, p1y - half), (p1x, p1y + half), (p0x, p0y + half)];
    } else {
        let m = dx / dy;
        let mut x2d = x2d;
        if x2d == -0.5 && dx < 0.0 {
            x2d = 0.5;
        }
        let ds = if x1d.abs() + y1d.abs() < 0.5 {
            true
        } else if nonneg(-y1d) == nonneg(dy) {
            false
        } else if nonneg(x1d) != nonneg(-dx) {
            true
        } else {
            let xi = frac(x1) + y1d * m;
            xi < 1.0 && xi > 0.0
        };
        let de = if x2d.abs() + y2d.abs() < 0.5 || nonneg(-y2d) != nonneg(dy) {
            false
        } else if nonneg(x2d) == nonneg(-dx) {
            true
        } else {
            let xi = frac(x2) + y2d * m;
            (0.0..1.0).contains(&xi)
        };
        let ws = nonneg(y1d) == nonneg(dy);
        let we = nonneg(-y2d) == nonneg(dy) || y2d == 0.0;
        if dy > 0.0 {
            (ax, ay, bx, by) = (x2, y2, x1, y1);
            if ws != ds {
                ye = -y1d + 0.5;
                xe = ye * m;
            }
            if we != de {
                yo = -y2d + 0.5;
                xo = yo * m;
            }
        } else {
            if ws != ds {
                yo = -y1d - 0.5;
                xo = yo * m;
            }
            if we != de {
                ye = -y2d - 0.5;
                xe = ye * m;
            }
        }
        let p0x = iround(ONE_F * (ax + xo - 0.5))?;
        let p1x = iround(ONE_F * (bx + xe - 0.5))?;
        let p0y = iround(ONE_F * (ay + yo - 0.5))?;
        let p1y = iround(ONE_F * (by + ye - 0.5))?;
        corners = [(p0x - half, p0y), (p1x - half, p1y), (p1x + half, p1y), (p0x + half, p0y)];
    }
    let bbox = bbox_of(&corners, bounds)?;
    let mut edges = [Edge::default(); 4];
    edges_of(&corners, &mut edges);

    // Attributes vary along the major axis only: d/dx = Δa/Δx for x-major lines (written as llvmpipe does).
    let ooa = 1.0 / len2;
    let (kx, ky) = if x_major {
        let m = dy / dx;
        (dx * (1.0 + m * m), 0.0)
    } else {
        let m = dx / dy;
        (0.0, dy * (1.0 + m * m))
    };
    let plane = |a1: f32, a2: f32| {
        let da = a1 - a2;
        let dadx = (da * kx) * ooa;
        let dady = (da * ky) * ooa;
        Plane { a00: a1 - (dadx * (x1 - 0.5) + dady * (y1 - 0.5)), dadx, dady }
    };
    let z = plane(a.window.z, b.window.z);
    let (oow, color, spec) = color_planes([a, b], perspective, flat, separate, |v| plane(v[0], v[1]));
    // Depth varies along the major axis only, as `plane` sets it up, in f64.
    let z64 = precise.then(|| {
        let (k, (x0, y0)) =
            if x_major { (1.0 / dx as f64, (x1 as f64 - 0.5, 0.0)) } else { (1.0 / dy as f64, (0.0, y1 as f64 - 0.5)) };
        let dz = (a.z64 - b.z64) * k;
        let (dadx, dady) = if x_major { (dz, 0.0) } else { (0.0, dz) };
        Plane64 { a00: a.z64 - dadx * x0 - dady * y0, dadx, dady }
    });
    let vary = varyings([a, b], perspective, vary, |v| plane(v[0], v[1]));
    let s = Setup {
        edges,
        n_edges: 4,
        bbox,
        z,
        oow,
        color,
        spec,
        z64,
        extra: None,
        vary: None,
        z_offset: 0.0,
        filled: false,
    };
    Some((s, vary))
}

/// Sets up a point of `size` pixels as the square of the rounded size (llvmpipe's legacy points: the size rounds
/// to the nearest whole number, halves down, at least 1).
pub fn point<const N: usize>(
    v: &WindowVertex<N>,
    size: f32,
    bounds: [i32; 4],
    separate: bool,
    vary: Option<Generics>,
    precise: bool,
    perspective: bool,
) -> Option<(Setup, Option<Varyings>)> {
    let size = size.min(crate::state::MAX_POINT_LINE_SIZE);
    let w = ((iround(size * ONE_F)? + 127) >> SUBPIXEL_BITS).max(1);
    let x = iround(v.window.x * ONE_F)?;
    let y = iround(v.window.y * ONE_F)? - 1;
    let start = |c: i64| {
        if w % 2 == 1 { (c >> SUBPIXEL_BITS) - (w - 1) / 2 } else { ((c + ONE / 2) >> SUBPIXEL_BITS) - w / 2 }
    };
    let (x0, y0) = (start(x), start(y));
    let b = [
        x0.max(bounds[0] as i64),
        y0.max(bounds[1] as i64),
        (x0 + w).min(bounds[2] as i64),
        (y0 + w).min(bounds[3] as i64),
    ];
    if b[0] >= b[2] || b[1] >= b[3] {
        return None;
    }
    // Perspective-correct colours are set up as c/w and multiplied back by w per fragment, as llvmpipe's
    // point setup and fragment shader do (the round trip can move a colour by one step).
    let w = if perspective { v.oow } else { 1.0 };
    let s = Setup {
        edges: [Edge::default(); 4],
        n_edges: 0,
        bbox: b.map(|v| v as i32),
        z: Plane::constant(v.window.z),
        oow: perspective.then(|| Plane::constant(v.oow)),
        color: (v.attrs[COLOR] * w).to_array().map(Plane::constant),
        spec: separate.then(|| [0, 1, 2].map(|i| Plane::constant(v.attrs[SPEC][i] * w))),
        z64: precise.then_some(Plane64 { a00: v.z64, dadx: 0.0, dady: 0.0 }),
        extra: None,
        vary: None,
        z_offset: 0.0,
        filled: false,
    };
    Some((s, varyings([v], perspective, vary, |a| Plane::constant(a[0]))))
}

/// The colour at pixel (i, j): the primary colour, plus the secondary one when it is separate (the colour sum
/// of GL 1.5 §3.9, clamped later by the conversion to bytes).
#[inline(always)]
pub fn color_at(s: &Setup, i: f32, j: f32) -> Vec4 {
    let mut c = Vec4::new(s.color[0].at(i, j), s.color[1].at(i, j), s.color[2].at(i, j), s.color[3].at(i, j));
    let oow = s.oow.as_ref().map(|w| 1.0 / w.at(i, j));
    if let Some(w) = oow {
        c *= w;
    }
    if let Some(sp) = &s.spec {
        let mut sc = Vec4::new(sp[0].at(i, j), sp[1].at(i, j), sp[2].at(i, j), 0.0);
        if let Some(w) = oow {
            sc *= w;
        }
        c += sc;
    }
    c
}

/// The source pixel of each window pixel of a `size` image drawn as Mesa's state tracker draws glDrawPixels'
/// quad: the window rectangle from (x0, y0) to (x1, y1) (GL window coordinates, y up; x1 = x0 + width · zoom_x,
/// y1 = y0 + height · zoom_y) through clip coordinates (x / fb · 2 − 1, in f32 as the state tracker computes
/// them) and llvmpipe's inverted viewport, drawn as a fan of two triangles with texture coordinates (0, 1),
/// (1, 1), (1, 0), (0, 0) at (x0, y1), (x1, y1), (x1, y0), (x0, y0) (t the other way round, `invert`, for
/// glCopyPixels, whose texture Mesa copies from the y-down framebuffer top row first), clipped to the view volume
/// where it reaches past the window (as gallium's draw module clips it), set up and interpolated as llvmpipe does
/// (`triangle`), each covered pixel taking texel (⌊s · width⌋, ⌊t · height⌋) clamped to the image
/// (nearest filtering, CLAMP_TO_EDGE; the texel row counted from the top when inverted). Returns the covered pixels' box within `bounds` (y-down) and, for each pixel of it,
/// row by row, its source pixel's index (row · width + column), `u32::MAX` where no triangle covers it.
pub fn quad_samples(
    corners: [f32; 4],
    fb: [usize; 2],
    size: [usize; 2],
    bounds: [i32; 4],
    invert: bool,
) -> Option<([i32; 4], Vec<u32>)> {
    let [x0, y0, x1, y1] = corners;
    let (fw, fh) = (fb[0] as f32, fb[1] as f32);
    let vertex = |x: f32, y: f32, s: f32, t: f32| {
        let (cx, cy) = (x / fw * 2.0 - 1.0, y / fh * 2.0 - 1.0);
        let window = Vec3::new(cx.mul_add(fw * 0.5, fw * 0.5), cy.mul_add(fh * -0.5, fh * 0.5), 0.0);
        WindowVertex::<4> {
            window,
            oow: 1.0,
            attrs: [Vec4::new(s, t, 0.0, 1.0), Vec4::ZERO, Vec4::ZERO, Vec4::ZERO],
            z64: 0.0,
        }
    };
    let (top, bottom) = if invert { (0.0, 1.0) } else { (1.0, 0.0) };
    let v =
        [vertex(x0, y1, 0.0, top), vertex(x1, y1, 1.0, top), vertex(x1, y0, 1.0, bottom), vertex(x0, y0, 0.0, bottom)];
    let params = Params {
        bounds,
        perspective: false,
        separate: false,
        vary: Some(Generics { fog: false, tex_base: 0, tex: 1 }),
        precise: false,
    };
    let mut setups = Setups::default();
    // A quad reaching past the window: gallium's draw module clips it to the view volume (as `clip.rs` clips the
    // pipeline's triangles: the clipper's new vertices mapped to the window with separate multiplies and adds)
    // and draws each clipped triangle as a fan around its first vertex.
    let corner = |k: usize| {
        let [cx, cy] = [[x0, y1], [x1, y1], [x1, y0], [x0, y0]][k];
        let clip = Vec4::new(cx / fw * 2.0 - 1.0, cy / fh * 2.0 - 1.0, 0.0, 1.0);
        super::clip::ClipVertex { clip, win: v[k], code: super::clip::outcode(clip) as u16, ..Default::default() }
    };
    let clipped: [super::clip::ClipVertex<4>; 4] = std::array::from_fn(corner);
    let (mut verts, mut out, mut tmp) = (Vec::new(), Vec::new(), Vec::new());
    for t in [[0usize, 1, 2], [0, 2, 3]] {
        let mask = t.iter().fold(0u16, |m, &k| m | clipped[k].code);
        if mask == 0 {
            let tri = [&v[t[0]], &v[t[1]], &v[t[2]]];
            if let Some(s) = snap_triangle(tri).filter(|s| s.area != 0) {
                triangle(&s, tri, None, &params, &mut setups);
            }
            continue;
        }
        verts.clear();
        verts.extend(t.iter().map(|&k| clipped[k]));
        let input = [(0, true), (1, true), (2, true)];
        let user = crate::plan::UserClip::default();
        let slots = crate::plan::slots::Slots { live: 1 };
        let precision = crate::config::Precision::Single;
        if !super::clip::clip_polygon(&mut verts, &input, mask, &user, precision, slots, &mut out, &mut tmp) {
            continue;
        }
        let window = |i: u32| {
            let cv = &verts[i as usize];
            if i < 3 {
                return cv.win;
            }
            let oow = 1.0 / cv.clip.w;
            let (x, y) = ((cv.clip.x * oow) * (fw * 0.5) + fw * 0.5, (cv.clip.y * oow) * (fh * -0.5) + fh * 0.5);
            WindowVertex { window: Vec3::new(x, y, 0.0), oow, ..cv.win }
        };
        for k in 2..out.len() {
            let w = [window(out[k - 1].0), window(out[k].0), window(out[0].0)];
            let tri = [&w[0], &w[1], &w[2]];
            if let Some(s) = snap_triangle(tri).filter(|s| s.area != 0) {
                triangle(&s, tri, None, &params, &mut setups);
            }
        }
    }
    let mut bbox = [i32::MAX, i32::MAX, i32::MIN, i32::MIN];
    for s in &setups.prims {
        bbox = [bbox[0].min(s.bbox[0]), bbox[1].min(s.bbox[1]), bbox[2].max(s.bbox[2]), bbox[3].max(s.bbox[3])];
    }
    if bbox[0] >= bbox[2] || bbox[1] >= bbox[3] {
        return None;
    }
    let bw = (bbox[2] - bbox[0]) as usize;
    let mut index = vec![u32::MAX; bw * (bbox[3] - bbox[1]) as usize];
    let texel = |c: f32, n: usize| ((c * n as f32).floor().max(0.0) as usize).min(n - 1);
    for s in &setups.prims {
        let vary = setups.varyings(s)?;
        for (j, i0, i1) in super::rasterize::Cover::new(s, bbox[1], bbox[3]) {
            for i in i0..i1 {
                let [sc, tc, _, _] = vary.tex_at(0, i as f32, j as f32, 1.0);
                let row = if invert { size[1] - 1 - texel(tc, size[1]) } else { texel(tc, size[1]) };
                let k = row * size[0] + texel(sc, size[0]);
                index[(j - bbox[1]) as usize * bw + (i - bbox[0]) as usize] = k as u32;
            }
        }
    }
    Some((bbox, index))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn snap_rounds_half_to_even() {
        let mut rng = crate::test_rng::Rng(7);
        let specials = [0.5f32, 0.5 + 1.0 / 512.0, 0.5 - 1.0 / 512.0, 0.5 + 3.0 / 512.0, -4.5, 1e6 + 0.25, 4194303.5];
        let randoms = (0..100_000).map(|k| {
            let bits = rng.next() as u32;
            // Every exponent, and many odd multiples of half a sub-pixel step.
            if k % 2 == 0 { f32::from_bits(bits) } else { (bits as i32 >> 8) as f32 / 512.0 }
        });
        for v in specials.into_iter().chain(randoms).chain([f32::NAN, f32::INFINITY, 4.2e6, -4.2e6, 1e30]) {
            let f = ((v - 0.5) * ONE_F).round_ties_even();
            let want = if f.abs() < LIMIT { Some(f as i64) } else { None };
            assert_eq!(snap(v), want, "{v:e}");
        }
    }

    use glam::Vec3;

    fn wv(x: f32, y: f32) -> WindowVertex<8> {
        let color = Vec4::new(x / 10.0, y / 10.0, 0.0, 1.0);
        let mut attrs = [Vec4::ZERO; 8];
        (attrs[COLOR], attrs[crate::plan::slots::BACK_COLOR], attrs[NORMAL]) = (color, color, Vec4::Z);
        WindowVertex { window: Vec3::new(x, y, 0.5), oow: 1.0, attrs, z64: 0.5 }
    }

    /// Appending a list moves its primitives' generic planes with them: each primitive still finds its own, in
    /// a list that had some before (copied, the indices rebased) and in one without.
    #[test]
    fn appended_primitives_keep_their_varyings() {
        let fogged = |fog: f32| {
            let s = Setup { bbox: [0, 0, 1, 1], ..Default::default() };
            (s, Some(Varyings::new(None, Plane::constant(fog), [[Plane::constant(fog + 0.5); 4]].into_iter())))
        };
        let mut a = Setups::default();
        for (s, v) in [fogged(1.0), (Setup::default(), None), fogged(2.0)] {
            a.push(s, v);
        }
        let mut b = Setups::default();
        for (s, v) in [fogged(3.0), (Setup::default(), None), fogged(4.0)] {
            b.push(s, v);
        }
        let mut plain = Setups::default();
        plain.push(Setup::default(), None);
        a.append(&mut b);
        a.append(&mut plain);
        assert!(b.is_empty() && b.vary.is_empty() && plain.is_empty());
        let fogs: Vec<Option<f32>> = a.prims.iter().map(|s| a.varyings(s).map(|v| v.fog.a00)).collect();
        assert_eq!(fogs, [Some(1.0), None, Some(2.0), Some(3.0), None, Some(4.0), None]);
        let t: Vec<f32> = a.prims.iter().filter_map(|s| a.varyings(s)).map(|v| v.tex_at(0, 0.0, 0.0, 1.0)[0]).collect();
        assert_eq!(t, [1.5, 2.5, 3.5, 4.5]);
        assert!(a.varyings(&a.prims[0]).unwrap().unit(1).is_none());
    }

    #[test]
    fn planes_reproduce_vertex_values() {
        let (a, b, c) = (wv(1.0, 1.0), wv(9.0, 2.0), wv(3.0, 8.0));
        let s = snap_triangle([&a, &b, &c]).unwrap();
        let mut out = Setups::default();
        let params = Params { bounds: [0, 0, 16, 16], perspective: true, separate: false, vary: None, precise: false };
        let t = triangle(&s, [&a, &b, &c], None, &params, &mut out).unwrap();
        for v in [a, b, c] {
            // Pixel index i samples at window x = i + 0.5.
            let col = color_at(t, v.window.x - 0.5, v.window.y - 0.5);
            assert!((col - v.attrs[COLOR]).abs().max_element() < 1e-5);
        }
    }

    #[test]
    fn degenerate_and_nan_triangles_are_dropped() {
        let (a, b, c) = (wv(1.0, 1.0), wv(2.0, 2.0), wv(3.0, 3.0));
        assert_eq!(snap_triangle([&a, &b, &c]).unwrap().area, 0);
        let n = wv(f32::NAN, 1.0);
        assert!(snap_triangle([&a, &b, &n]).is_none());
    }

    #[test]
    fn point_sizes_round_like_llvmpipe() {
        let v = wv(5.0, 5.0);
        assert_eq!(point(&v, 1.0, [0, 0, 16, 16], false, None, false, false).unwrap().0.bbox, [5, 4, 6, 5]);
        assert_eq!(point(&v, 2.0, [0, 0, 16, 16], false, None, false, false).unwrap().0.bbox, [4, 4, 6, 6]);
        // 2.5 rounds down to 2, 3 is odd-sized around the centre pixel.
        assert_eq!(point(&v, 2.5, [0, 0, 16, 16], false, None, false, false).unwrap().0.bbox, [4, 4, 6, 6]);
        assert_eq!(point(&v, 3.0, [0, 0, 16, 16], false, None, false, false).unwrap().0.bbox, [4, 3, 7, 6]);
    }
}
