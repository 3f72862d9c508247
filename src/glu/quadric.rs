//! GLU 1.3's quadrics (GLU 1.3 §6): spheres, cylinders (cones when a radius is 0), disks and partial disks, issued
//! as the GL calls Mesa's GLU 9.0.2 makes (its `src/libutil/quad.c`, learned from its behaviour): the same
//! primitives in the same order, with the same vertices, normals and texture coordinates to the bit.
//!
//! How GLU computes them, which this module follows operation by operation:
//! * Angles are computed in f64 (`2π·i/slices`, `π·j/stacks`, a partial disk's `start/180·π + (π·sweep/180)·i/slices`)
//!   and stored as f32; their sines and cosines are the f64 `sin`/`cos` of that f32 angle (the C library's, which
//!   Rust's `f64::sin` also calls), stored in f32 tables of at most 240 entries, the last entry a copy of the first
//!   on a closed loop. Radii, heights and texture coordinates mix f32 and f64 as C's promotions do (`radius·sin`
//!   of a sphere in f64 then f32, `base − Δ·(j/stacks)` with the product in f32 and the difference in f64, and
//!   so on); each helper says which.
//! * Slices are clamped to 239 (GLU's table size less one), and a sphere's stacks too. A cylinder's stacks and a
//!   disk's loops, which GLU leaves unbounded, are clamped by softgl to `239² / slices`, so that one call draws no
//!   more than the largest sphere (about 115 000 vertices): a call with 2^31 stacks returns in a few milliseconds
//!   instead of hours, and every grid of at most 239 × 239 is drawn as GLU draws it.
//! * Where GLU reads a table it never filled (GLU_FLAT normals under GLU_POINT, or under a sphere's and a
//!   cylinder's GLU_SILHOUETTE; a sphere's south-pole normal when stacks > slices), its normals are stack garbage;
//!   softgl fills every table and issues the smooth normals those entries would hold.
//! * Invalid arguments (slices < 2, stacks or loops < 1, a negative radius or height, a cylinder of zero length, a
//!   disk's outer radius <= 0 or below the inner one) make no GL call and return GLU_INVALID_VALUE, which the
//!   caller hands to the quadric's error callback, as GLU does.
//!
//! The GL calls go to a [`GlCalls`]: a [`Context`] takes them as recorded commands (so that a display list being
//! compiled records them as it would record Mesa's GLU's glBegin/glNormal3f/glTexCoord2f/glVertex3f calls), and a
//! `Vec<GlCall>` records them.
//!
//! ```
//! use softgl::glu::quadric::{DrawStyle, GlCall, Quadric};
//! use softgl::Primitive;
//! let mut q = Quadric::default();
//! q.draw_style = DrawStyle::Point;
//! let mut calls = Vec::new();
//! q.disk(&mut calls, 0.5, 1.0, 4, 1).unwrap();
//! assert_eq!(calls[0], GlCall::Normal([0.0, 0.0, 1.0])); // GLU_SMOOTH, GLU_OUTSIDE: +z
//! assert_eq!(calls[1], GlCall::Begin(Primitive::Points));
//! assert_eq!(calls[2], GlCall::Vertex([0.0, 1.0, 0.0])); // the first slice (angle 0) on the outer radius
//! assert_eq!(calls.len(), 1 + 1 + 4 * 2 + 1); // 4 slices × 2 radii of points, then glEnd
//! assert!(q.disk(&mut calls, 1.0, 0.5, 4, 1).is_err()); // inner > outer: GLU_INVALID_VALUE, no GL call
//! ```

use super::enums::*;
use crate::command::Command;
use crate::context::Context;
use crate::framebuffer::ColorStorage;
use crate::state::Primitive;
use glam::{DVec4, Vec3, Vec4};
use std::f64::consts::PI;

/// GLU's table size: slices (and a sphere's stacks) are clamped to `CACHE_SIZE − 1`.
const CACHE_SIZE: usize = 240;
/// The largest slices (and sphere stacks) GLU draws.
const MAX_SLICES: i32 = CACHE_SIZE as i32 - 1;
/// softgl's bound on slices × stacks for a cylinder and slices × loops for a disk (GLU has none): the largest
/// sphere's grid.
const MAX_GRID: i32 = MAX_SLICES * MAX_SLICES;

/// gluQuadricDrawStyle's styles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DrawStyle {
    /// GLU_FILL: quad strips and triangle fans.
    Fill,
    /// GLU_LINE: line strips along the grid.
    Line,
    /// GLU_SILHOUETTE: the outline (a sphere draws its grid, as GLU_LINE; a cylinder its two rims and the slice
    /// lines; a disk its rims and, when partial, its two radial edges).
    Silhouette,
    /// GLU_POINT: the grid's vertices as points.
    Point,
}

/// gluQuadricNormals's modes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Normals {
    /// GLU_NONE: no glNormal call.
    None,
    /// GLU_FLAT: one normal per face.
    Flat,
    /// GLU_SMOOTH: one normal per vertex.
    Smooth,
}

/// gluQuadricOrientation's orientations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Orientation {
    /// GLU_OUTSIDE: normals point away from the axis (+z for disks), faces wind counter-clockwise seen from there.
    Outside,
    /// GLU_INSIDE: normals negated and the winding reversed.
    Inside,
}

/// The error a quadric call reports to the quadric's error callback (GLU 1.3 §6.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QuadricError {
    /// GLU_INVALID_ENUM: a bad enum to gluQuadricDrawStyle, gluQuadricNormals, gluQuadricOrientation or
    /// gluQuadricCallback.
    InvalidEnum,
    /// GLU_INVALID_VALUE: a bad size to gluSphere, gluCylinder, gluDisk or gluPartialDisk.
    InvalidValue,
}

impl QuadricError {
    /// The GLU error code (GLU_INVALID_ENUM or GLU_INVALID_VALUE).
    pub fn code(self) -> u32 {
        match self {
            QuadricError::InvalidEnum => GLU_INVALID_ENUM,
            QuadricError::InvalidValue => GLU_INVALID_VALUE,
        }
    }
}

impl TryFrom<u32> for DrawStyle {
    type Error = QuadricError;
    fn try_from(v: u32) -> Result<Self, QuadricError> {
        Ok(match v {
            GLU_FILL => DrawStyle::Fill,
            GLU_LINE => DrawStyle::Line,
            GLU_SILHOUETTE => DrawStyle::Silhouette,
            GLU_POINT => DrawStyle::Point,
            _ => return Err(QuadricError::InvalidEnum),
        })
    }
}

impl TryFrom<u32> for Normals {
    type Error = QuadricError;
    fn try_from(v: u32) -> Result<Self, QuadricError> {
        Ok(match v {
            GLU_NONE => Normals::None,
            GLU_FLAT => Normals::Flat,
            GLU_SMOOTH => Normals::Smooth,
            _ => return Err(QuadricError::InvalidEnum),
        })
    }
}

impl TryFrom<u32> for Orientation {
    type Error = QuadricError;
    fn try_from(v: u32) -> Result<Self, QuadricError> {
        Ok(match v {
            GLU_OUTSIDE => Orientation::Outside,
            GLU_INSIDE => Orientation::Inside,
            _ => return Err(QuadricError::InvalidEnum),
        })
    }
}

/// One GL call of a quadric, as [`GlCalls`] receives it (the recorded form, for tests and inspection).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GlCall {
    /// glBegin(mode).
    Begin(Primitive),
    /// glEnd().
    End,
    /// glVertex3f(x, y, z).
    Vertex([f32; 3]),
    /// glNormal3f(x, y, z).
    Normal([f32; 3]),
    /// glTexCoord2f(s, t).
    TexCoord([f32; 2]),
}

/// The GL calls a quadric makes, in GLU's forms (glVertex3f, glNormal3f, glTexCoord2f).
pub trait GlCalls {
    /// glBegin(mode).
    fn begin(&mut self, mode: Primitive);
    /// glEnd().
    fn end(&mut self);
    /// glVertex3f.
    fn vertex(&mut self, x: f32, y: f32, z: f32);
    /// glNormal3f.
    fn normal(&mut self, x: f32, y: f32, z: f32);
    /// glTexCoord2f.
    fn tex_coord(&mut self, s: f32, t: f32);
}

/// The calls as recorded commands: executed, or put in the display list being compiled, as the C entry points'
/// would be; each call's GL error (glBegin inside glBegin, ...) is recorded as that call's.
impl<C: ColorStorage> GlCalls for Context<C> {
    fn begin(&mut self, mode: Primitive) {
        let _ = self.submit(Command::Begin(mode));
    }
    fn end(&mut self) {
        let _ = self.submit(Command::End);
    }
    fn vertex(&mut self, x: f32, y: f32, z: f32) {
        let _ = self.submit(Command::Vertex(DVec4::new(x as f64, y as f64, z as f64, 1.0)));
    }
    fn normal(&mut self, x: f32, y: f32, z: f32) {
        let _ = self.submit(Command::Normal(Vec3::new(x, y, z)));
    }
    fn tex_coord(&mut self, s: f32, t: f32) {
        let _ = self.submit(Command::TexCoord(0, Vec4::new(s, t, 0.0, 1.0)));
    }
}

/// The calls recorded in order.
impl GlCalls for Vec<GlCall> {
    fn begin(&mut self, mode: Primitive) {
        self.push(GlCall::Begin(mode));
    }
    fn end(&mut self) {
        self.push(GlCall::End);
    }
    fn vertex(&mut self, x: f32, y: f32, z: f32) {
        self.push(GlCall::Vertex([x, y, z]));
    }
    fn normal(&mut self, x: f32, y: f32, z: f32) {
        self.push(GlCall::Normal([x, y, z]));
    }
    fn tex_coord(&mut self, s: f32, t: f32) {
        self.push(GlCall::TexCoord([s, t]));
    }
}

/// Drops every call (GLU without a current context: its GL calls do nothing, its errors are still reported).
pub struct Discard;

impl GlCalls for Discard {
    fn begin(&mut self, _: Primitive) {}
    fn end(&mut self) {}
    fn vertex(&mut self, _: f32, _: f32, _: f32) {}
    fn normal(&mut self, _: f32, _: f32, _: f32) {}
    fn tex_coord(&mut self, _: f32, _: f32) {}
}

/// A quadric object's state (gluNewQuadric's defaults: GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, no texture coordinates).
/// The error callback belongs to the C object (`ffi::glu::GLUquadric`); here errors are returned.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Quadric {
    /// gluQuadricDrawStyle.
    pub draw_style: DrawStyle,
    /// gluQuadricNormals.
    pub normals: Normals,
    /// gluQuadricOrientation.
    pub orientation: Orientation,
    /// gluQuadricTexture: whether texture coordinates are issued.
    pub texture: bool,
}

impl Default for Quadric {
    fn default() -> Quadric {
        Quadric {
            draw_style: DrawStyle::Fill,
            normals: Normals::Smooth,
            orientation: Orientation::Outside,
            texture: false,
        }
    }
}

/// An f32 table of GLU's size.
type Table = [f32; CACHE_SIZE];

/// `sin` and `cos` of an f32 angle, in f64 (C's `sin(angle)` of a float argument).
fn sin_cos(angle: f32) -> (f64, f64) {
    let a = angle as f64;
    (a.sin(), a.cos())
}

/// The f32 angle `2π·k/n` (computed in f64).
fn turn(k: f64, n: i32) -> f32 {
    (2.0 * PI * k / n as f64) as f32
}

/// The f32 angle `π·k/n` (computed in f64).
fn half_turn(k: f64, n: i32) -> f32 {
    (PI * k / n as f64) as f32
}

/// `(float) k / n` in f32.
fn ratio(k: i32, n: i32) -> f32 {
    k as f32 / n as f32
}

/// A radius `r0 − Δ·(k/n)`: the product in f32, the difference in f64 (`r0` is the caller's double), as GLU.
fn radius_at(r0: f64, delta: f32, k: i32, n: i32) -> f32 {
    (r0 - (delta * ratio(k, n)) as f64) as f32
}

/// A texture coordinate `a·b + 0.5`: the product in f32, the sum in f64 (0.5 is a double constant in GLU).
fn tex_half(a: f32, b: f32) -> f32 {
    ((a * b) as f64 + 0.5) as f32
}

/// `i` from `from` down to 0 when `down`, else from 0 up to `from` (inclusive both ways).
fn sweep_range(from: i32, down: bool) -> impl Iterator<Item = i32> {
    let up = 0..=from;
    let n = from;
    up.map(move |i| if down { n - i } else { i })
}

impl Quadric {
    fn normals_on(&self) -> bool {
        self.normals != Normals::None
    }

    fn inside(&self) -> bool {
        self.orientation == Orientation::Inside
    }

    /// gluSphere: a sphere of `radius` about the origin, `slices` around the z axis (from +y towards +x) and
    /// `stacks` from +z to −z.
    ///
    /// ```
    /// use softgl::glu::quadric::{GlCall, Quadric};
    /// let mut calls = Vec::new();
    /// Quadric::default().sphere(&mut calls, 2.0, 8, 4).unwrap();
    /// // Without texture coordinates the poles are triangle fans: the north pole's apex comes first.
    /// assert_eq!(calls[0], GlCall::Normal([0.0, 0.0, 1.0]));
    /// assert_eq!(calls[2], GlCall::Vertex([0.0, 0.0, 2.0]));
    /// assert!(Quadric::default().sphere(&mut calls, -1.0, 8, 4).is_err()); // a negative radius
    /// ```
    ///
    /// # Errors
    /// [`QuadricError::InvalidValue`] (and no GL call) when slices < 2, stacks < 1 or radius < 0.
    pub fn sphere<G: GlCalls + ?Sized>(
        &self,
        gl: &mut G,
        radius: f64,
        slices: i32,
        stacks: i32,
    ) -> Result<(), QuadricError> {
        let slices = slices.min(MAX_SLICES);
        let stacks = stacks.min(MAX_SLICES);
        if slices < 2 || stacks < 1 || radius < 0.0 {
            return Err(QuadricError::InvalidValue);
        }
        let (ns, nt) = (slices as usize, stacks as usize);
        let (inside, smooth, flat) = (self.inside(), self.normals == Normals::Smooth, self.normals == Normals::Flat);
        let sign = |v: f64| if inside { -v } else { v };
        // 1: vertex tables (a: around, b: down, times the radius); 2: vertex normals; 3: face normals (half a step
        // back). GLU fills the 2 and 3 tables only when it means to read them; softgl fills them always (GLU's
        // unfilled entries are garbage, see the module doc), and table 2a over its whole length.
        let (mut s1a, mut c1a, mut s2a, mut c2a, mut s3a, mut c3a): (Table, Table, Table, Table, Table, Table) = (
            [0.0; CACHE_SIZE],
            [0.0; CACHE_SIZE],
            [0.0; CACHE_SIZE],
            [0.0; CACHE_SIZE],
            [0.0; CACHE_SIZE],
            [0.0; CACHE_SIZE],
        );
        let (mut s1b, mut c1b, mut s2b, mut c2b, mut s3b, mut c3b): (Table, Table, Table, Table, Table, Table) = (
            [0.0; CACHE_SIZE],
            [0.0; CACHE_SIZE],
            [0.0; CACHE_SIZE],
            [0.0; CACHE_SIZE],
            [0.0; CACHE_SIZE],
            [0.0; CACHE_SIZE],
        );
        for i in 0..CACHE_SIZE {
            let (s, c) = sin_cos(turn(i as f64, slices));
            (s2a[i], c2a[i]) = (s as f32, c as f32);
            if i < ns {
                (s1a[i], c1a[i]) = (s as f32, c as f32);
                let (s, c) = sin_cos(turn(i as f64 - 0.5, slices));
                (s3a[i], c3a[i]) = (s as f32, c as f32);
            }
        }
        for j in 0..=nt {
            let (s, c) = sin_cos(half_turn(j as f64, stacks));
            (s2b[j], c2b[j]) = (sign(s) as f32, sign(c) as f32);
            (s1b[j], c1b[j]) = ((radius * s) as f32, (radius * c) as f32);
            let (s, c) = sin_cos(half_turn(j as f64 - 0.5, stacks));
            (s3b[j], c3b[j]) = (sign(s) as f32, sign(c) as f32);
        }
        // The poles come to a point.
        s1b[0] = 0.0;
        s1b[nt] = 0.0;
        for t in [&mut s1a, &mut c1a, &mut s2a, &mut c2a, &mut s3a, &mut c3a] {
            t[ns] = t[0];
        }
        let tex_s = |i: usize| 1.0 - ratio(i as i32, slices);
        let tex_t = |j: usize| 1.0 - ratio(j as i32, stacks);

        match self.draw_style {
            DrawStyle::Fill => {
                // The poles are triangle fans unless texture coordinates are on (the apex's s differs per slice).
                let (start, finish) = if self.texture { (0, nt) } else { (1, nt - 1) };
                if !self.texture {
                    // The north pole (the j == 0 band).
                    let (st2, z_high) = (s1b[1], c1b[1]);
                    let (mut st3, mut ct3) = (0.0, 0.0);
                    if flat {
                        (st3, ct3) = (s3b[1], c3b[1]);
                    } else if smooth {
                        (st3, ct3) = (s2b[1], c2b[1]);
                        gl.normal(s2a[0] * s2b[0], c2a[0] * s2b[0], c2b[0]);
                    }
                    gl.begin(Primitive::TriangleFan);
                    gl.vertex(0.0, 0.0, radius as f32);
                    for i in sweep_range(slices, !inside).map(|i| i as usize) {
                        if smooth {
                            gl.normal(s2a[i] * st3, c2a[i] * st3, ct3);
                        } else if flat {
                            if !inside && i != ns {
                                gl.normal(s3a[i + 1] * st3, c3a[i + 1] * st3, ct3);
                            } else if inside {
                                gl.normal(s3a[i] * st3, c3a[i] * st3, ct3);
                            }
                        }
                        gl.vertex(st2 * s1a[i], st2 * c1a[i], z_high);
                    }
                    gl.end();
                    // The south pole (the j == stacks − 1 band).
                    let (st2, z_high) = (s1b[nt - 1], c1b[nt - 1]);
                    if flat {
                        (st3, ct3) = (s3b[nt], c3b[nt]);
                    } else if smooth {
                        (st3, ct3) = (s2b[nt - 1], c2b[nt - 1]);
                        gl.normal(s2a[nt] * s2b[nt], c2a[nt] * s2b[nt], c2b[nt]);
                    }
                    gl.begin(Primitive::TriangleFan);
                    gl.vertex(0.0, 0.0, -radius as f32);
                    for i in sweep_range(slices, inside).map(|i| i as usize) {
                        if smooth {
                            gl.normal(s2a[i] * st3, c2a[i] * st3, ct3);
                        } else if flat {
                            if inside && i != ns {
                                gl.normal(s3a[i + 1] * st3, c3a[i + 1] * st3, ct3);
                            } else if !inside {
                                gl.normal(s3a[i] * st3, c3a[i] * st3, ct3);
                            }
                        }
                        gl.vertex(st2 * s1a[i], st2 * c1a[i], z_high);
                    }
                    gl.end();
                }
                for j in start..finish {
                    let (z_low, z_high) = (c1b[j], c1b[j + 1]);
                    let (st1, st2) = (s1b[j], s1b[j + 1]);
                    let (mut st3, mut ct3, mut st4, mut ct4) = (0.0, 0.0, 0.0, 0.0);
                    if flat {
                        (st4, ct4) = (s3b[j + 1], c3b[j + 1]);
                    } else if smooth {
                        let (a, b) = if inside { (j, j + 1) } else { (j + 1, j) };
                        (st3, ct3, st4, ct4) = (s2b[a], c2b[a], s2b[b], c2b[b]);
                    }
                    gl.begin(Primitive::QuadStrip);
                    for i in 0..=ns {
                        if smooth {
                            gl.normal(s2a[i] * st3, c2a[i] * st3, ct3);
                        }
                        // Outside: the lower-z (j + 1) vertex first; inside: the upper.
                        let (first, second) = if inside { (j, j + 1) } else { (j + 1, j) };
                        let (sf, zf) = if inside { (st1, z_low) } else { (st2, z_high) };
                        if self.texture {
                            gl.tex_coord(tex_s(i), tex_t(first));
                        }
                        gl.vertex(sf * s1a[i], sf * c1a[i], zf);
                        if smooth {
                            gl.normal(s2a[i] * st4, c2a[i] * st4, ct4);
                        } else if flat {
                            gl.normal(s3a[i] * st4, c3a[i] * st4, ct4);
                        }
                        let (ss, zs) = if inside { (st2, z_high) } else { (st1, z_low) };
                        if self.texture {
                            gl.tex_coord(tex_s(i), tex_t(second));
                        }
                        gl.vertex(ss * s1a[i], ss * c1a[i], zs);
                    }
                    gl.end();
                }
            }
            DrawStyle::Point => {
                gl.begin(Primitive::Points);
                for j in 0..=nt {
                    let (st1, ct1) = (s1b[j], c1b[j]);
                    let (st2, ct2) = (s2b[j], c2b[j]);
                    for i in 0..ns {
                        if self.normals_on() {
                            gl.normal(s2a[i] * st2, c2a[i] * st2, ct2);
                        }
                        if self.texture {
                            gl.tex_coord(tex_s(i), tex_t(j));
                        }
                        gl.vertex(st1 * s1a[i], st1 * c1a[i], ct1);
                    }
                }
                gl.end();
            }
            DrawStyle::Line | DrawStyle::Silhouette => {
                // Rings of latitude (not the poles), then meridians.
                for j in 1..nt {
                    let (st1, ct1) = (s1b[j], c1b[j]);
                    let (st2, ct2) = (s2b[j], c2b[j]);
                    gl.begin(Primitive::LineStrip);
                    for i in 0..=ns {
                        if flat {
                            gl.normal(s3a[i] * st2, c3a[i] * st2, ct2);
                        } else if smooth {
                            gl.normal(s2a[i] * st2, c2a[i] * st2, ct2);
                        }
                        if self.texture {
                            gl.tex_coord(tex_s(i), tex_t(j));
                        }
                        gl.vertex(st1 * s1a[i], st1 * c1a[i], ct1);
                    }
                    gl.end();
                }
                for i in 0..ns {
                    let (st1, ct1) = (s1a[i], c1a[i]);
                    let (st2, ct2) = (s2a[i], c2a[i]);
                    gl.begin(Primitive::LineStrip);
                    for j in 0..=nt {
                        if flat {
                            gl.normal(st2 * s3b[j], ct2 * s3b[j], c3b[j]);
                        } else if smooth {
                            gl.normal(st2 * s2b[j], ct2 * s2b[j], c2b[j]);
                        }
                        if self.texture {
                            gl.tex_coord(tex_s(i), tex_t(j));
                        }
                        gl.vertex(st1 * s1b[j], ct1 * s1b[j], c1b[j]);
                    }
                    gl.end();
                }
            }
        }
        Ok(())
    }

    /// gluCylinder: a cylinder along +z from z = 0 (radius `base`) to z = `height` (radius `top`); a cone when
    /// a radius is 0. No caps.
    ///
    /// ```
    /// use softgl::glu::quadric::{GlCall, Quadric};
    /// use softgl::Primitive;
    /// let mut calls = Vec::new();
    /// Quadric::default().cylinder(&mut calls, 1.0, 0.0, 2.0, 4, 1).unwrap(); // a cone
    /// assert_eq!(calls[0], GlCall::Begin(Primitive::QuadStrip));
    /// // Per slice: the normal, then the base vertex and the apex (outside; inside swaps them).
    /// assert!(matches!(calls[1], GlCall::Normal(_)));
    /// assert_eq!(calls[2], GlCall::Vertex([0.0, 1.0, 0.0]));
    /// assert_eq!(calls[3], GlCall::Vertex([0.0, 0.0, 2.0]));
    /// ```
    ///
    /// # Errors
    /// [`QuadricError::InvalidValue`] (and no GL call) when slices < 2, stacks < 1, a radius or the height is
    /// negative, or base == top and height == 0 (no length).
    #[allow(clippy::too_many_arguments)]
    pub fn cylinder<G: GlCalls + ?Sized>(
        &self,
        gl: &mut G,
        base: f64,
        top: f64,
        height: f64,
        slices: i32,
        stacks: i32,
    ) -> Result<(), QuadricError> {
        let slices = slices.min(MAX_SLICES);
        if slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0 {
            return Err(QuadricError::InvalidValue);
        }
        // The slant length, for the normals: Δ² in f32, height² and the sum in f64.
        let delta = (base - top) as f32;
        let length = (((delta * delta) as f64) + height * height).sqrt() as f32;
        if length == 0.0 {
            return Err(QuadricError::InvalidValue);
        }
        let stacks = stacks.min(MAX_GRID / slices);
        let ns = slices as usize;
        let (inside, smooth, flat) = (self.inside(), self.normals == Normals::Smooth, self.normals == Normals::Flat);
        let z_normal = delta / length;
        let xy_ratio = (height / length as f64) as f32;
        let xy = if inside { -xy_ratio } else { xy_ratio } as f64;
        // Vertex directions, vertex normals (2) and face normals (3, half a slice back), scaled by the xy ratio.
        let (mut s, mut c, mut s2, mut c2, mut s3, mut c3): (Table, Table, Table, Table, Table, Table) = (
            [0.0; CACHE_SIZE],
            [0.0; CACHE_SIZE],
            [0.0; CACHE_SIZE],
            [0.0; CACHE_SIZE],
            [0.0; CACHE_SIZE],
            [0.0; CACHE_SIZE],
        );
        for i in 0..ns {
            let (si, ci) = sin_cos(turn(i as f64, slices));
            (s[i], c[i]) = (si as f32, ci as f32);
            (s2[i], c2[i]) = ((xy * si) as f32, (xy * ci) as f32);
            let (si, ci) = sin_cos(turn(i as f64 - 0.5, slices));
            (s3[i], c3[i]) = ((xy * si) as f32, (xy * ci) as f32);
        }
        for t in [&mut s, &mut c, &mut s2, &mut c2, &mut s3, &mut c3] {
            t[ns] = t[0];
        }
        let z_at = |j: i32| (j as f64 * height / stacks as f64) as f32;
        let r_at = |j: i32| radius_at(base, delta, j, stacks);
        let tex_s = |i: usize| 1.0 - ratio(i as i32, slices);
        let tex_t = |j: i32| ratio(j, stacks);
        let face_normal = |gl: &mut G, i: usize| {
            if flat {
                gl.normal(s3[i], c3[i], z_normal);
            } else if smooth {
                gl.normal(s2[i], c2[i], z_normal);
            }
        };
        // A ring at stack j (GLU_LINE's rings and both styles' rims).
        let ring = |gl: &mut G, j: i32| {
            let (z, r) = (z_at(j), r_at(j));
            gl.begin(Primitive::LineStrip);
            for i in 0..=ns {
                face_normal(gl, i);
                if self.texture {
                    gl.tex_coord(tex_s(i), tex_t(j));
                }
                gl.vertex(r * s[i], r * c[i], z);
            }
            gl.end();
        };
        match self.draw_style {
            DrawStyle::Fill => {
                for j in 0..stacks {
                    let (z_low, z_high) = (z_at(j), z_at(j + 1));
                    let (r_low, r_high) = (r_at(j), r_at(j + 1));
                    gl.begin(Primitive::QuadStrip);
                    for i in 0..=ns {
                        face_normal(gl, i);
                        let order = if inside {
                            [(j + 1, r_high, z_high), (j, r_low, z_low)]
                        } else {
                            [(j, r_low, z_low), (j + 1, r_high, z_high)]
                        };
                        for (k, r, z) in order {
                            if self.texture {
                                gl.tex_coord(tex_s(i), tex_t(k));
                            }
                            gl.vertex(r * s[i], r * c[i], z);
                        }
                    }
                    gl.end();
                }
            }
            DrawStyle::Point => {
                gl.begin(Primitive::Points);
                for i in 0..ns {
                    if self.normals_on() {
                        gl.normal(s2[i], c2[i], z_normal);
                    }
                    for j in 0..=stacks {
                        let (z, r) = (z_at(j), r_at(j));
                        if self.texture {
                            gl.tex_coord(tex_s(i), tex_t(j));
                        }
                        gl.vertex(r * s[i], r * c[i], z);
                    }
                }
                gl.end();
            }
            DrawStyle::Line | DrawStyle::Silhouette => {
                if self.draw_style == DrawStyle::Line {
                    for j in 1..stacks {
                        ring(gl, j);
                    }
                }
                ring(gl, 0);
                ring(gl, stacks);
                // The slice lines, each with its vertex normal flattened into the xy plane.
                for i in 0..ns {
                    if self.normals_on() {
                        gl.normal(s2[i], c2[i], 0.0);
                    }
                    gl.begin(Primitive::LineStrip);
                    for j in 0..=stacks {
                        let (z, r) = (z_at(j), r_at(j));
                        if self.texture {
                            gl.tex_coord(tex_s(i), tex_t(j));
                        }
                        gl.vertex(r * s[i], r * c[i], z);
                    }
                    gl.end();
                }
            }
        }
        Ok(())
    }

    /// gluDisk: a disk in the plane z = 0 from radius `inner` to `outer`: gluPartialDisk over 0°..360°.
    ///
    /// # Errors
    /// As [`Quadric::partial_disk`].
    pub fn disk<G: GlCalls + ?Sized>(
        &self,
        gl: &mut G,
        inner: f64,
        outer: f64,
        slices: i32,
        loops: i32,
    ) -> Result<(), QuadricError> {
        self.partial_disk(gl, inner, outer, slices, loops, 0.0, 360.0)
    }

    /// gluPartialDisk: the part of a disk from angle `start` (degrees, clockwise from +y) over `sweep` degrees.
    /// A sweep past ±360° is 360° (below −360° too, as GLU); a negative sweep starts at start + sweep.
    ///
    /// ```
    /// use softgl::glu::quadric::{DrawStyle, GlCall, Quadric};
    /// let q = Quadric { draw_style: DrawStyle::Silhouette, ..Quadric::default() };
    /// let mut calls = Vec::new();
    /// q.partial_disk(&mut calls, 0.0, 1.0, 4, 2, 0.0, 90.0).unwrap();
    /// // A partial silhouette: the two radial edges, then the inner (a point at radius 0) and outer rims.
    /// let strips = calls.iter().filter(|c| matches!(c, GlCall::End)).count();
    /// assert_eq!(strips, 4);
    /// ```
    ///
    /// # Errors
    /// [`QuadricError::InvalidValue`] (and no GL call) when slices < 2, loops < 1, outer <= 0, inner < 0 or
    /// inner > outer.
    #[allow(clippy::too_many_arguments)]
    pub fn partial_disk<G: GlCalls + ?Sized>(
        &self,
        gl: &mut G,
        inner: f64,
        outer: f64,
        slices: i32,
        loops: i32,
        start: f64,
        sweep: f64,
    ) -> Result<(), QuadricError> {
        let slices = slices.min(MAX_SLICES);
        if slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer {
            return Err(QuadricError::InvalidValue);
        }
        let loops = loops.min(MAX_GRID / slices);
        let (mut start, mut sweep) = (start, sweep);
        // Below −360° becomes +360° too (GLU's two tests; a NaN sweep passes both).
        if sweep < -360.0 {
            sweep = 360.0;
        }
        if sweep > 360.0 {
            sweep = 360.0;
        }
        if sweep < 0.0 {
            start += sweep;
            sweep = -sweep;
        }
        let full = sweep == 360.0;
        let ns = slices as usize;
        // Slices' edges: a full disk has `slices` of them, a partial one `slices + 1`.
        let edges = if full { ns } else { ns + 1 };
        let delta = (outer - inner) as f32;
        let offset = (start / 180.0 * PI) as f32;
        let (mut s, mut c): (Table, Table) = ([0.0; CACHE_SIZE], [0.0; CACHE_SIZE]);
        for i in 0..=ns {
            let angle = (offset as f64 + ((PI * sweep) / 180.0) * i as f64 / slices as f64) as f32;
            let (si, ci) = sin_cos(angle);
            (s[i], c[i]) = (si as f32, ci as f32);
        }
        if full {
            (s[ns], c[ns]) = (s[0], c[0]);
        }
        if self.normals_on() {
            gl.normal(0.0, 0.0, if self.inside() { -1.0 } else { 1.0 });
        }
        let r_at = |j: i32| radius_at(outer, delta, j, loops);
        // The texture coordinate scale at radius r: r / outer / 2 in f64, stored as f32.
        let tex_scale = |r: f32| (r as f64 / outer / 2.0) as f32;
        // One vertex at radius r (texture scale t) on slice edge i.
        let point = |gl: &mut G, r: f32, t: f32, i: usize| {
            if self.texture {
                gl.tex_coord(tex_half(t, s[i]), tex_half(t, c[i]));
            }
            gl.vertex(r * s[i], r * c[i], 0.0);
        };
        // A loop at ring j (rims and GLU_LINE's loops), around all slices.
        let around = |gl: &mut G, j: i32| {
            let r = r_at(j);
            let t = tex_scale(r);
            gl.begin(Primitive::LineStrip);
            for i in 0..=ns {
                point(gl, r, t, i);
            }
            gl.end();
        };
        // A radial line on slice edge i, from the outer rim in.
        let radial = |gl: &mut G, i: usize| {
            gl.begin(Primitive::LineStrip);
            for j in 0..=loops {
                let r = r_at(j);
                point(gl, r, tex_scale(r), i);
            }
            gl.end();
        };
        match self.draw_style {
            DrawStyle::Fill => {
                let finish = if inner == 0.0 {
                    // The innermost ring is a triangle fan about the centre.
                    gl.begin(Primitive::TriangleFan);
                    if self.texture {
                        gl.tex_coord(0.5, 0.5);
                    }
                    gl.vertex(0.0, 0.0, 0.0);
                    let r = r_at(loops - 1);
                    let t = tex_scale(r);
                    for i in sweep_range(slices, !self.inside()) {
                        point(gl, r, t, i as usize);
                    }
                    gl.end();
                    loops - 1
                } else {
                    loops
                };
                for j in 0..finish {
                    let (r_low, r_high) = (r_at(j), r_at(j + 1));
                    let (t_low, t_high) = (tex_scale(r_low), tex_scale(r_high));
                    gl.begin(Primitive::QuadStrip);
                    for i in 0..=ns {
                        if self.inside() {
                            point(gl, r_high, t_high, i);
                            point(gl, r_low, t_low, i);
                        } else {
                            point(gl, r_low, t_low, i);
                            point(gl, r_high, t_high, i);
                        }
                    }
                    gl.end();
                }
            }
            DrawStyle::Point => {
                gl.begin(Primitive::Points);
                for i in 0..edges {
                    for j in 0..=loops {
                        let r = r_at(j);
                        point(gl, r, tex_scale(r), i);
                    }
                }
                gl.end();
            }
            DrawStyle::Line if inner == outer => {
                // A zero-width ring: one loop at the inner radius (the f64 radius times the f32 table, in f64; the
                // texture coordinates sin/2 in f32 plus 0.5 in f64).
                gl.begin(Primitive::LineStrip);
                for i in 0..=ns {
                    if self.texture {
                        gl.tex_coord(((s[i] / 2.0) as f64 + 0.5) as f32, ((c[i] / 2.0) as f64 + 0.5) as f32);
                    }
                    gl.vertex((inner * s[i] as f64) as f32, (inner * c[i] as f64) as f32, 0.0);
                }
                gl.end();
            }
            DrawStyle::Line => {
                for j in 0..=loops {
                    around(gl, j);
                }
                for i in 0..edges {
                    radial(gl, i);
                }
            }
            DrawStyle::Silhouette => {
                if sweep < 360.0 {
                    radial(gl, 0);
                    radial(gl, ns);
                }
                around(gl, 0);
                if inner != outer {
                    around(gl, loops);
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn count(calls: &[GlCall], f: impl Fn(&GlCall) -> bool) -> usize {
        calls.iter().filter(|c| f(c)).count()
    }

    #[test]
    fn huge_grids_are_bounded() {
        let mut calls = Vec::new();
        let q = Quadric { texture: true, ..Quadric::default() };
        q.cylinder(&mut calls, 1.0, 1.0, 1.0, i32::MAX, i32::MAX).unwrap();
        let vertices = count(&calls, |c| matches!(c, GlCall::Vertex(_)));
        assert_eq!(vertices, (MAX_GRID / MAX_SLICES) as usize * (CACHE_SIZE * 2));
        calls.clear();
        q.partial_disk(&mut calls, 0.5, 1.0, i32::MAX, i32::MAX, 0.0, 360.0).unwrap();
        assert!(count(&calls, |c| matches!(c, GlCall::Vertex(_))) <= 2 * CACHE_SIZE * CACHE_SIZE);
        calls.clear();
        q.sphere(&mut calls, 1.0, i32::MAX, i32::MAX).unwrap();
        assert!(count(&calls, |c| matches!(c, GlCall::Vertex(_))) <= 2 * CACHE_SIZE * CACHE_SIZE);
    }

    #[test]
    fn invalid_values_make_no_call() {
        let mut calls = Vec::new();
        let q = Quadric::default();
        assert_eq!(q.sphere(&mut calls, 1.0, 1, 4), Err(QuadricError::InvalidValue));
        assert_eq!(q.sphere(&mut calls, 1.0, 4, 0), Err(QuadricError::InvalidValue));
        assert_eq!(q.cylinder(&mut calls, 1.0, 1.0, 0.0, 4, 1), Err(QuadricError::InvalidValue));
        assert_eq!(q.cylinder(&mut calls, 1.0, -1.0, 1.0, 4, 1), Err(QuadricError::InvalidValue));
        assert_eq!(q.disk(&mut calls, 0.0, 0.0, 4, 1), Err(QuadricError::InvalidValue));
        assert_eq!(q.partial_disk(&mut calls, 0.0, 1.0, 4, 0, 0.0, 90.0), Err(QuadricError::InvalidValue));
        assert!(calls.is_empty());
        // NaN sizes pass GLU's checks (every comparison is false) and draw NaN vertices without trouble.
        q.sphere(&mut calls, f64::NAN, 4, 2).unwrap();
        q.partial_disk(&mut calls, 0.0, 1.0, 4, 2, f64::NAN, f64::NAN).unwrap();
        assert!(!calls.is_empty());
    }

    #[test]
    fn inside_reverses_the_fill_winding() {
        let (mut out, mut inside) = (Vec::new(), Vec::new());
        let q = Quadric { normals: Normals::None, ..Quadric::default() };
        q.cylinder(&mut out, 1.0, 1.0, 1.0, 3, 1).unwrap();
        Quadric { orientation: Orientation::Inside, ..q }.cylinder(&mut inside, 1.0, 1.0, 1.0, 3, 1).unwrap();
        // Each pair of the strip is swapped.
        assert_eq!(out[1], inside[2]);
        assert_eq!(out[2], inside[1]);
    }
}
