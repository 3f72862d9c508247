//! Display lists (GL 1.5 §5.4) and the submission of recorded commands.
//!
//! Every recordable command reaches the core as a [`Command`] (`Context::submit`): while a list is compiled it
//! is appended to the list (and executed too under GL_COMPILE_AND_EXECUTE), otherwise it is executed. An error
//! found while decoding a command's arguments is compiled as `Command::Error` and raised when the list executes,
//! as Mesa does. Commands that GL executes at once even while compiling (glGet*, glIsList, glGenLists,
//! glDeleteLists, glFinish, glFlush, glPixelStore, glReadPixels, client state, ...) are not commands: they call the
//! context directly. A list is shared by reference (`Arc`), so a list that redefines or deletes a list it is
//! called from (or itself) runs to its end as it was.
//!
//! Lists call lists up to GL_MAX_LIST_NESTING (64) deep; deeper calls do nothing, as in Mesa. A name that is not
//! a list is skipped by glCallList and glCallLists.

use super::Context;
use crate::command::Command;
use crate::enums::*;
use crate::error::GlError;
use crate::framebuffer::ColorStorage;
use crate::pipeline::vertex::EXTRA_ATTRS;
use crate::pipeline::{Vertex, VertexExtra};
use crate::state::{CurrentAttrib, MAX_TEXTURE_COORDS, Primitive};
use glam::{DVec4, Vec3, Vec4};
use std::collections::{BTreeMap, HashMap};
use std::sync::Arc;

pub use crate::state::MAX_LIST_NESTING;

/// The most list calls one outermost glCallList or glCallLists may make, nested calls and names that are not
/// lists included: lists that call themselves through glCallLists with n offsets would otherwise run n^64 lists
/// (a hang in Mesa too).
/// Past it the remaining calls are skipped and GL_OUT_OF_MEMORY is recorded (CONFORMANCE.md).
pub const MAX_LIST_CALLS: u64 = 1 << 22;

/// glNewList's mode.
///
/// ```
/// # use softgl::context::lists::ListMode;
/// # use softgl::enums::*;
/// assert_eq!(ListMode::try_from(GL_COMPILE), Ok(ListMode::Compile));
/// assert_eq!(u32::from(ListMode::CompileAndExecute), GL_COMPILE_AND_EXECUTE);
/// assert!(ListMode::try_from(GL_FLOAT).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ListMode {
    /// GL_COMPILE: commands are recorded, not executed.
    Compile,
    /// GL_COMPILE_AND_EXECUTE: commands are recorded and executed.
    CompileAndExecute,
}

impl TryFrom<u32> for ListMode {
    type Error = GlError;
    fn try_from(v: u32) -> Result<Self, GlError> {
        match v {
            GL_COMPILE => Ok(ListMode::Compile),
            GL_COMPILE_AND_EXECUTE => Ok(ListMode::CompileAndExecute),
            _ => Err(GlError::InvalidEnum),
        }
    }
}

impl From<ListMode> for u32 {
    fn from(m: ListMode) -> u32 {
        match m {
            ListMode::Compile => GL_COMPILE,
            ListMode::CompileAndExecute => GL_COMPILE_AND_EXECUTE,
        }
    }
}

/// A glBegin … glEnd run of a display list that holds only glVertex and the vertex attributes (glColor,
/// glNormal, glTexCoord, glMultiTexCoord, glSecondaryColor, glFogCoord), compiled at its glEnd into the vertex
/// records the commands would make, so that it replays as one append instead of a command per attribute.
// Hidden from the docs: made by list compilation only, public because `Command::Block` carries it.
#[doc(hidden)]
#[derive(Debug, PartialEq)]
pub struct VertexBlock {
    mode: Primitive,
    /// The vertex records; those before `own_color` take the colour current when the block runs (no glColor in
    /// the block precedes them), likewise for normals.
    verts: Vec<Vertex>,
    /// The positions as given (the f64 vertex path), or empty when every one is exactly its f32 record's
    /// (glVertex*f, and most glVertex*d): 32 bytes a vertex saved, with the same positions on replay.
    pos64: Vec<DVec4>,
    own_color: usize,
    own_normal: usize,
    /// The colour and normal the block leaves current (its last glColor / glNormal), if it sets them.
    last_color: Option<Vec4>,
    last_normal: Option<Vec3>,
    /// The secondary colours, fog and texture coordinates, if the block sets any (`Batch::extras`).
    extras: Option<Box<BlockExtras>>,
    /// The block is an array draw's (glDrawArrays, glDrawElements, ... compiled): it leaves every current value
    /// as it was, as Mesa's vbo_save replays compiled array draws (`no_current_update`).
    keep_current: bool,
}

/// A vertex block's `VertexExtra` records: what its glSecondaryColor, glFogCoord, glTexCoord and glMultiTexCoord
/// commands make. Each attribute (numbered as `EXTRA_ATTRS` says) is the block's own from the first vertex that
/// follows a command setting it; the vertices before take the value current when the block runs.
#[derive(Debug, PartialEq)]
pub(crate) struct BlockExtras {
    /// One per vertex; attribute a of the vertices before `own[a]` holds `VertexExtra::default()`'s value, which
    /// `append` replaces by the current one.
    recs: Vec<VertexExtra>,
    /// Per attribute, the first vertex after a command in the block setting it (the vertex count if none does).
    own: [usize; EXTRA_ATTRS],
    /// Bit a: the block sets attribute a, and leaves `last`'s value current.
    sets: u16,
    last: VertexExtra,
}

impl BlockExtras {
    /// Appends the records of the block's vertices `range` to `out`, as glVertex calls would have made them:
    /// the attributes the block has not set yet at a vertex take `cur`'s values.
    pub(crate) fn append(&self, range: std::ops::Range<usize>, cur: &VertexExtra, out: &mut Vec<VertexExtra>) {
        let start = out.len();
        out.extend_from_slice(&self.recs[range.clone()]);
        let placeholder = VertexExtra::default();
        for a in 0..EXTRA_ATTRS {
            let end = self.own[a].min(range.end);
            // Nothing to replace when the current value is the placeholder's (the common case: units the block
            // does not use keep (0, 0, 0, 1)).
            if end <= range.start || cur.same_attr(&placeholder, a) {
                continue;
            }
            for x in &mut out[start..start + (end - range.start)] {
                x.copy_attr(cur, a);
            }
        }
    }

    /// Leaves current in `cur` the values the block's last commands set.
    fn leave_current(&self, cur: &mut CurrentAttrib) {
        for a in (0..EXTRA_ATTRS).filter(|a| self.sets & (1 << a) != 0) {
            self.last.store_attr(cur, a);
        }
    }
}

impl VertexBlock {
    /// How many vertices the block holds.
    pub(crate) fn len(&self) -> usize {
        self.verts.len()
    }

    /// Vertex `i`'s position as given.
    fn position64(&self, i: usize) -> DVec4 {
        self.pos64.get(i).copied().unwrap_or_else(|| self.verts[i].object.as_dvec4())
    }

    /// Appends the records of the block's vertices `range` as glVertex calls would make them, the attributes
    /// the block has not set yet at a vertex taking the values current in `cur`: to `verts`, their positions as
    /// given to `verts64` (the f64 vertex path) and their extras to `extras` (a batch that records them).
    pub(crate) fn append(
        &self,
        range: std::ops::Range<usize>,
        cur: &CurrentAttrib,
        verts: &mut Vec<Vertex>,
        verts64: Option<&mut Vec<DVec4>>,
        extras: Option<&mut Vec<VertexExtra>>,
    ) {
        let start = verts.len();
        verts.extend_from_slice(&self.verts[range.clone()]);
        // The vertices before the block's first glColor (glNormal) take the current colour (normal).
        let own = |o: usize| start..start + o.clamp(range.start, range.end) - range.start;
        for v in &mut verts[own(self.own_color)] {
            v.color = cur.color;
        }
        for v in &mut verts[own(self.own_normal)] {
            v.normal = cur.normal;
        }
        if let Some(p) = verts64 {
            if self.pos64.is_empty() {
                p.extend(self.verts[range.clone()].iter().map(|v| v.object.as_dvec4()));
            } else {
                p.extend_from_slice(&self.pos64[range.clone()]);
            }
        }
        if let Some(out) = extras {
            let cur = VertexExtra::current(cur);
            match &self.extras {
                Some(x) => x.append(range, &cur, out),
                None => out.resize(out.len() + range.len(), cur),
            }
        }
    }
}

/// Whether a `VertexBlock` can hold `c` between its glBegin and glEnd.
fn block_command(c: &Command) -> bool {
    matches!(
        c,
        Command::Vertex(_)
            | Command::Color(_)
            | Command::Normal(_)
            | Command::TexCoord(..)
            | Command::SecondaryColor(_)
            | Command::FogCoord(_)
    )
}

impl VertexBlock {
    /// The block of `cmds` if they are Begin, then only vertices and the attributes `block_command` accepts,
    /// then End.
    fn compile(cmds: &[Command]) -> Option<VertexBlock> {
        let (Command::Begin(mode), Some(Command::End)) = (cmds.first()?, cmds.last()) else {
            return None;
        };
        // The records are allocated once at their final size: a list holds them for its lifetime.
        let count = cmds.iter().filter(|c| matches!(c, Command::Vertex(_))).count();
        let mut b = VertexBlock {
            mode: *mode,
            verts: Vec::with_capacity(count),
            pos64: Vec::new(),
            own_color: usize::MAX,
            own_normal: usize::MAX,
            last_color: None,
            last_normal: None,
            extras: None,
            keep_current: false,
        };
        let (mut color, mut normal) = (Vec4::ONE, Vec3::Z);
        // The extras' records and the f64 positions are made only once a command needs them (the vertices before
        // take the placeholder, and their f32 positions), so that a block without them allocates and writes
        // nothing for them while it is compiled.
        let mut x =
            BlockExtras { recs: Vec::new(), own: [usize::MAX; EXTRA_ATTRS], sets: 0, last: VertexExtra::default() };
        let set = |x: &mut BlockExtras, a: usize, n: usize| {
            if x.sets == 0 {
                x.recs.reserve_exact(count);
                x.recs.resize(n, VertexExtra::default());
            }
            x.sets |= 1 << a;
            x.own[a] = x.own[a].min(n);
        };
        for c in &cmds[1..cmds.len() - 1] {
            let n = b.verts.len();
            match c {
                Command::Color(v) => {
                    color = *v;
                    b.last_color = Some(*v);
                    b.own_color = b.own_color.min(n);
                }
                Command::Normal(v) => {
                    normal = *v;
                    b.last_normal = Some(*v);
                    b.own_normal = b.own_normal.min(n);
                }
                // As `Context::tex_coord`, `secondary_color` and `fog_coord` store them.
                Command::TexCoord(u, t) => {
                    let u = *u as usize % MAX_TEXTURE_COORDS;
                    x.last.tex[u] = *t;
                    set(&mut x, 2 + u, n);
                }
                Command::SecondaryColor(v) => {
                    x.last.secondary = v.truncate().extend(1.0);
                    set(&mut x, 0, n);
                }
                Command::FogCoord(f) => {
                    x.last.fog = *f;
                    set(&mut x, 1, n);
                }
                Command::Vertex(p) => {
                    let object = p.as_vec4();
                    if !b.pos64.is_empty() || object.as_dvec4() != *p {
                        if b.pos64.is_empty() {
                            b.pos64.reserve_exact(count);
                            b.pos64.extend(b.verts.iter().map(|v| v.object.as_dvec4()));
                        }
                        b.pos64.push(*p);
                    }
                    b.verts.push(Vertex { object, color, normal, edge: true });
                    if x.sets != 0 {
                        x.recs.push(x.last);
                    }
                }
                _ => return None,
            }
        }
        let n = b.verts.len();
        b.own_color = b.own_color.min(n);
        b.own_normal = b.own_normal.min(n);
        if x.sets != 0 {
            x.own = x.own.map(|o| o.min(n));
            b.extras = Some(Box::new(x));
        }
        Some(b)
    }
}

impl VertexBlock {
    /// The block of an array draw compiled as `cmds` (Begin, the elements' attribute and vertex commands, End),
    /// which leaves the current values unchanged when it runs; None when a block cannot hold them.
    pub(crate) fn compile_array_draw(cmds: &[Command]) -> Option<VertexBlock> {
        let mut b = VertexBlock::compile(cmds)?;
        b.keep_current = true;
        Some(b)
    }
}

/// The list being compiled.
#[derive(Debug)]
struct Compiling {
    name: u32,
    mode: ListMode,
    commands: Vec<Command>,
    /// Where the open glBegin … glEnd run that a `VertexBlock` may hold starts in `commands` (its glBegin),
    /// while only `block_command`s have followed it.
    open: Option<usize>,
}

impl Compiling {
    /// Appends `cmd` (room for it is reserved): a glEnd closing a run that a `VertexBlock` can hold (of at
    /// least three vertices) replaces the run by the block there and then, so that a list never holds more
    /// than one run as commands.
    fn push(&mut self, cmd: Command) {
        let (begin, end, block) = (matches!(cmd, Command::Begin(_)), matches!(cmd, Command::End), block_command(&cmd));
        self.commands.push(cmd);
        if begin {
            self.open = Some(self.commands.len() - 1);
        } else if !block {
            let open = self.open.take();
            if end
                && let Some(i) = open
                && let Some(b) = VertexBlock::compile(&self.commands[i..])
                && b.verts.len() >= 3
            {
                self.commands.truncate(i);
                self.commands.push(Command::Block(Arc::new(b)));
            }
        }
    }
}

/// A context's display lists.
#[derive(Debug, Default)]
pub struct Lists {
    /// The defined lists by name.
    table: HashMap<u32, Arc<[Command]>>,
    /// Names reserved by glGenLists as empty lists, as disjoint runs first → last (inclusive), so that reserving
    /// or deleting a range costs the runs it touches, not its length. A name here may also be in `table` once
    /// it is defined.
    reserved: BTreeMap<u32, u32>,
    compiling: Option<Compiling>,
    /// The largest name ever made a list (Mesa's hash table's MaxKey: deleting lists does not lower it).
    max_name: u32,
    /// How deep glCallList calls are nested now.
    depth: u32,
    /// List calls (of lists and of names that are not lists) since the outermost call began, against
    /// `MAX_LIST_CALLS`.
    calls: u64,
}

impl Lists {
    /// Whether a display list is executing (glCallList), whose primitives Mesa 22 draws from the list's vertex
    /// buffer with an index buffer.
    pub fn replaying(&self) -> bool {
        self.depth > 0
    }

    /// GL_LIST_INDEX: the name of the list being compiled, 0 if none.
    pub fn index(&self) -> u32 {
        self.compiling.as_ref().map_or(0, |c| c.name)
    }

    /// GL_LIST_MODE: the mode of the list being compiled, 0 if none.
    pub fn mode(&self) -> u32 {
        self.compiling.as_ref().map_or(0, |c| c.mode.into())
    }
}

impl<C: ColorStorage> Context<C> {
    /// Executes `cmd`, or records it in the display list being compiled (and executes it too under
    /// GL_COMPILE_AND_EXECUTE): what every recordable C entry point does. GLU's matrix functions submit their
    /// matrices this way, so that they are recorded as Mesa's GLU records its glMultMatrix calls.
    ///
    /// ```
    /// use glam::DVec3;
    /// use softgl::command::Command;
    /// use softgl::context::lists::ListMode;
    /// use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.new_list(1, ListMode::Compile).unwrap();
    /// ctx.submit(Command::Translate(DVec3::new(2.0, 0.0, 0.0))).unwrap(); // recorded, not executed
    /// ctx.end_list().unwrap();
    /// assert_eq!(ctx.state().matrices.modelview.top().w_axis.x, 0.0);
    /// ctx.call_list(1).unwrap();
    /// assert_eq!(ctx.state().matrices.modelview.top().w_axis.x, 2.0);
    /// ```
    ///
    /// # Errors
    /// The command's error when it executes; GL_OUT_OF_MEMORY when the list cannot grow.
    pub fn submit(&mut self, cmd: Command) -> Result<(), GlError> {
        let begin_ok = cmd.begin_ok();
        let r = self.submit_inner(Ok(cmd), begin_ok);
        self.record(r)
    }

    /// `submit` for a command the C boundary decoded: `Err` is the decoding's error, raised as the command's
    /// (or compiled as `Command::Error` while a list is compiled); `begin_ok` whether the command is legal between
    /// glBegin and glEnd.
    pub fn submit_decoded(&mut self, decoded: Result<Command, GlError>, begin_ok: bool) {
        let r = self.submit_inner(decoded, begin_ok);
        let _ = self.record(r);
    }

    #[inline(always)]
    fn submit_inner(&mut self, decoded: Result<Command, GlError>, begin_ok: bool) -> Result<(), GlError> {
        if let Some(c) = &mut self.lists.compiling {
            let cmd = decoded.unwrap_or_else(|e| Command::Error(e, begin_ok));
            c.commands.try_reserve(1).map_err(|_| GlError::OutOfMemory)?;
            if c.mode == ListMode::Compile {
                c.push(cmd);
                return Ok(());
            }
            c.push(cmd.clone());
            return cmd.execute(self);
        }
        if !begin_ok && self.begin.is_some() {
            return Err(GlError::InvalidOperation);
        }
        decoded?.execute(self)
    }

    /// Whether a display list is being compiled (glNewList … glEndList).
    #[inline]
    pub fn compiling_list(&self) -> bool {
        self.lists.compiling.is_some()
    }

    /// Executes a compiled `Command::Error`: raises `e`, or GL_INVALID_OPERATION between glBegin and glEnd for a
    /// command that is illegal there.
    pub(crate) fn compiled_error(&mut self, e: GlError, begin_ok: bool) -> Result<(), GlError> {
        Err(if !begin_ok && self.begin.is_some() { GlError::InvalidOperation } else { e })
    }

    /// glNewList: starts compiling list `name`.
    ///
    /// ```
    /// use softgl::context::lists::ListMode;
    /// use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.new_list(0, ListMode::Compile), Err(GlError::InvalidValue));
    /// ctx.new_list(5, ListMode::Compile).unwrap();
    /// assert_eq!(ctx.new_list(6, ListMode::Compile), Err(GlError::InvalidOperation)); // one at a time
    /// ctx.end_list().unwrap();
    /// assert!(ctx.is_list(5));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE for name 0; GL_INVALID_OPERATION while a list is compiled or between glBegin and glEnd.
    pub fn new_list(&mut self, name: u32, mode: ListMode) -> Result<(), GlError> {
        // Mesa's order: glBegin open, then the name, then the mode (decoded by the caller), then a list open.
        let r = if self.begin.is_some() {
            Err(GlError::InvalidOperation)
        } else if name == 0 {
            Err(GlError::InvalidValue)
        } else if self.lists.compiling.is_some() {
            Err(GlError::InvalidOperation)
        } else {
            self.lists.compiling = Some(Compiling { name, mode, commands: Vec::new(), open: None });
            Ok(())
        };
        self.record(r)
    }

    /// glEndList: the list compiled since glNewList replaces the list of its name.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.end_list(), Err(GlError::InvalidOperation)); // no glNewList
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION when no list is compiled, or between glBegin and glEnd.
    pub fn end_list(&mut self) -> Result<(), GlError> {
        if self.begin.is_some() {
            return self.record(Err(GlError::InvalidOperation));
        }
        let Some(c) = self.lists.compiling.take() else {
            return self.record(Err(GlError::InvalidOperation));
        };
        self.lists.table.insert(c.name, c.commands.into());
        self.lists.max_name = self.lists.max_name.max(c.name);
        Ok(())
    }

    /// glCallList: executes list `name`'s commands in order (nothing for a name that is not a list, or deeper
    /// than GL_MAX_LIST_NESTING; GL_INVALID_VALUE for 0, as Mesa).
    ///
    /// ```
    /// use glam::DVec3;
    /// use softgl::command::Command;
    /// use softgl::context::lists::ListMode;
    /// use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.new_list(1, ListMode::Compile).unwrap();
    /// ctx.submit(Command::Scale(DVec3::splat(2.0))).unwrap();
    /// ctx.submit(Command::CallList(1)).unwrap(); // calls itself: stops at the nesting limit
    /// ctx.end_list().unwrap();
    /// ctx.call_list(1).unwrap();
    /// assert_eq!(ctx.state().matrices.modelview.top().x_axis.x, 2f32.powi(64));
    /// ctx.call_list(99).unwrap(); // not a list: nothing
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE for name 0 (Mesa's check); the errors of the commands it executes are recorded as they
    /// run.
    pub fn call_list(&mut self, name: u32) -> Result<(), GlError> {
        if name == 0 {
            return self.record(Err(GlError::InvalidValue));
        }
        if self.lists.depth == 0 {
            self.lists.calls = 0;
        }
        self.execute_list(name);
        Ok(())
    }

    /// Executes list `name` (nothing for a name that is not a list, or deeper than GL_MAX_LIST_NESTING).
    fn execute_list(&mut self, name: u32) {
        if self.lists.depth >= MAX_LIST_NESTING {
            return;
        }
        // Every call counts, of a list or of a name that is not one, so that the work is bounded by the count.
        self.lists.calls += 1;
        if self.lists.calls > MAX_LIST_CALLS {
            if self.lists.calls == MAX_LIST_CALLS + 1 {
                self.record_error(GlError::OutOfMemory);
            }
            return;
        }
        let Some(list) = self.lists.table.get(&name).cloned() else {
            return;
        };
        self.lists.depth += 1;
        for cmd in list.iter() {
            if let Err(e) = cmd.execute(self) {
                self.record_error(e);
            }
        }
        self.lists.depth -= 1;
    }

    /// glCallLists: executes the lists GL_LIST_BASE + offset for each offset, in order (the C entry point reads
    /// the offsets as their type says).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.call_lists(&[1, 2, 3]).unwrap(); // none is a list: nothing happens
    /// ```
    ///
    /// # Errors
    /// None of its own, as `call_list`.
    pub fn call_lists(&mut self, offsets: &[u32]) -> Result<(), GlError> {
        if self.lists.depth == 0 {
            self.lists.calls = 0;
        }
        for &o in offsets {
            if self.lists.calls > MAX_LIST_CALLS {
                break;
            }
            self.execute_list(self.state.list.base.wrapping_add(o));
        }
        Ok(())
    }

    /// glListBase.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, enums::GL_LIST_BASE};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.list_base(10).unwrap();
    /// assert_eq!(ctx.get(GL_LIST_BASE).unwrap().integers().next(), Some(10));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn list_base(&mut self, base: u32) -> Result<(), GlError> {
        let r = if self.begin.is_some() { Err(GlError::InvalidOperation) } else { Ok(()) };
        self.record(r)?;
        self.state.list.base = base;
        Ok(())
    }

    /// glGenLists: the first of `range` consecutive names that are not lists, each now an empty list: those after
    /// the largest name in use when they fit (as Mesa), else the first gap that holds them; 0 for a range of 0 or
    /// when no such run is left.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.gen_lists(3), Ok(1));
    /// assert_eq!(ctx.gen_lists(2), Ok(4));
    /// assert!(ctx.is_list(5));
    /// assert_eq!(ctx.gen_lists(0), Ok(0));
    /// assert_eq!(ctx.gen_lists(-1), Err(GlError::InvalidValue));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE for a negative range; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn gen_lists(&mut self, range: i32) -> Result<u32, GlError> {
        self.check_range(range)?;
        if range == 0 {
            return Ok(0);
        }
        let range = range as u32;
        // As Mesa's hash table: the names after the largest ever used when they fit, else the first gap that does
        // (names in use are the defined lists and the reserved runs, sorted by their start).
        let max = self.lists.max_name;
        let first = if u32::MAX - max >= range {
            max + 1
        } else {
            let mut used: Vec<(u32, u32)> = self.lists.table.keys().map(|&k| (k, k)).collect();
            used.extend(self.lists.reserved.iter().map(|(&a, &b)| (a, b)));
            used.sort_unstable();
            let mut start = 1u32;
            let mut found = None;
            for &(a, b) in &used {
                if a >= start && a - start >= range {
                    found = Some(start);
                    break;
                }
                start = start.max(b.saturating_add(1));
            }
            match found {
                Some(f) => f,
                None if start != u32::MAX && u32::MAX - start >= range - 1 => start,
                None => return Ok(0),
            }
        };
        // Reserved as one run (glGenLists(INT_MAX) must not insert two billion names).
        self.lists.reserved.insert(first, first + (range - 1));
        self.lists.max_name = self.lists.max_name.max(first + (range - 1));
        Ok(first)
    }

    /// The checks glGenLists and glDeleteLists share: GL_INVALID_OPERATION between glBegin and glEnd, then
    /// GL_INVALID_VALUE for a negative range (recorded).
    fn check_range(&mut self, range: i32) -> Result<(), GlError> {
        let r = if self.begin.is_some() {
            Err(GlError::InvalidOperation)
        } else if range < 0 {
            Err(GlError::InvalidValue)
        } else {
            Ok(())
        };
        self.record(r)
    }

    /// glDeleteLists: deletes the lists `first` … `first + range − 1` (names that are not lists are skipped).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// let first = ctx.gen_lists(4).unwrap();
    /// ctx.delete_lists(first + 1, 2).unwrap();
    /// assert!(ctx.is_list(first) && !ctx.is_list(first + 1) && !ctx.is_list(first + 2) && ctx.is_list(first + 3));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE for a negative range; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn delete_lists(&mut self, first: u32, range: i32) -> Result<(), GlError> {
        self.check_range(range)?;
        if range == 0 {
            return Ok(());
        }
        let last = first.saturating_add(range as u32 - 1);
        // A range larger than the table: walk the table instead of the range.
        if (range as usize) > self.lists.table.len() {
            self.lists.table.retain(|&n, _| n < first || n > last);
        } else {
            for n in first..=last {
                self.lists.table.remove(&n);
            }
        }
        // The reserved runs that meet first..=last (disjoint, so sorted by their ends too), cut to what is left.
        let hit: Vec<(u32, u32)> =
            self.lists.reserved.range(..=last).rev().take_while(|&(_, &b)| b >= first).map(|(&a, &b)| (a, b)).collect();
        for (a, b) in hit {
            self.lists.reserved.remove(&a);
            if a < first {
                self.lists.reserved.insert(a, first - 1);
            }
            if b > last {
                self.lists.reserved.insert(last + 1, b);
            }
        }
        Ok(())
    }

    /// glIsList: whether `name` is a list (defined, or reserved by glGenLists).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig};
    /// let ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert!(!ctx.is_list(1));
    /// ```
    pub fn is_list(&self, name: u32) -> bool {
        self.lists.table.contains_key(&name)
            || self.lists.reserved.range(..=name).next_back().is_some_and(|(_, &b)| b >= name)
    }

    /// Compiles an array draw made into `cmds` (Begin, the elements' attribute and vertex commands, End) into
    /// the list being compiled: as a vertex block that leaves the current values alone when the list runs (Mesa's
    /// vbo_save compiles array draws so), or as the commands when a block cannot hold them. Under
    /// GL_COMPILE_AND_EXECUTE the commands also run now, one by one, setting the current values as Mesa's
    /// execution of the compiled elements does.
    pub(crate) fn compile_array_draw(&mut self, cmds: Vec<Command>) {
        let Some(mode) = self.lists.compiling.as_ref().map(|c| c.mode) else { return };
        match VertexBlock::compile_array_draw(&cmds) {
            Some(b) => {
                let Some(c) = &mut self.lists.compiling else { return };
                if c.commands.try_reserve(1).is_err() {
                    let _ = self.record::<()>(Err(GlError::OutOfMemory));
                    return;
                }
                c.push(Command::Block(Arc::new(b)));
                if mode == ListMode::CompileAndExecute {
                    for cmd in cmds {
                        let r = cmd.execute(self);
                        let _ = self.record(r);
                    }
                }
            }
            None => {
                for cmd in cmds {
                    let begin_ok = cmd.begin_ok();
                    self.submit_decoded(Ok(cmd), begin_ok);
                }
            }
        }
    }

    /// Replays a vertex block: the records are appended as they are (the attributes the block has not set yet at
    /// a vertex being the current ones, `VertexBlock::append`) when nothing can tell them from the commands they
    /// came from: no glBegin open, the current edge flag true, no colour material tracking the block's colours.
    /// Otherwise the commands are replayed one by one.
    pub(crate) fn replay_block(&mut self, b: &VertexBlock) -> Result<(), GlError> {
        let saved = b.keep_current.then_some(self.state.current);
        let fast = self.begin.is_none()
            && self.state.current.edge_flag
            && !(self.state.lighting.color_material.enabled && b.last_color.is_some());
        if !fast {
            let _ = self.begin(b.mode);
            for (i, v) in b.verts.iter().enumerate() {
                if i >= b.own_color {
                    self.color(v.color);
                }
                if i >= b.own_normal {
                    self.normal(v.normal);
                }
                if let Some(x) = &b.extras {
                    for a in (0..EXTRA_ATTRS).filter(|&a| i >= x.own[a]) {
                        x.recs[i].store_attr(&mut self.state.current, a);
                    }
                }
                self.vertex(b.position64(i));
            }
        } else {
            self.begin(b.mode)?;
            self.append_block(b);
        }
        if let Some(saved) = saved {
            let r = self.end();
            self.state.current = saved;
            return r;
        }
        if let Some(c) = b.last_color {
            self.color(c);
        }
        if let Some(n) = b.last_normal {
            self.normal(n);
        }
        if let Some(x) = &b.extras {
            x.leave_current(&mut self.state.current);
        }
        self.end()
    }

    /// The display lists (GL_LIST_INDEX, GL_LIST_MODE).
    pub fn lists(&self) -> &Lists {
        &self.lists
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ContextConfig;
    use crate::config::Precision;
    use crate::state::Capability;
    use glam::DVec4;

    /// A glBegin … glEnd run from `seed`: each vertex preceded by a random choice of attribute commands, some
    /// attributes first set only after a few vertices (or never, or only after the last vertex).
    fn run(seed: u64, mode: Primitive) -> Vec<Command> {
        let mut r = seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
        let mut next = move || {
            r ^= r << 13;
            r ^= r >> 7;
            r ^= r << 17;
            r
        };
        let f = |next: &mut dyn FnMut() -> u64| (next() % 1000) as f32 / 250.0 - 2.0;
        let mut cmds = vec![Command::Begin(mode)];
        let n = 3 + (next() % 14) as usize;
        let first: Vec<u64> = (0..12).map(|_| next() % (n as u64 + 2)).collect();
        for i in 0..=n {
            let mut attrs = Vec::new();
            let on = |k: usize, next: &mut dyn FnMut() -> u64| i as u64 >= first[k] && !next().is_multiple_of(3);
            if on(0, &mut next) {
                attrs.push(Command::Color(Vec4::new(f(&mut next), f(&mut next), 0.5, 1.0)));
            }
            if on(1, &mut next) {
                attrs.push(Command::Normal(Vec3::new(f(&mut next), 0.0, f(&mut next))));
            }
            if on(2, &mut next) {
                attrs.push(Command::SecondaryColor(Vec4::new(f(&mut next), 0.25, f(&mut next), f(&mut next))));
            }
            if on(3, &mut next) {
                attrs.push(Command::FogCoord(f(&mut next)));
            }
            for u in 0..MAX_TEXTURE_COORDS as u8 {
                if on(4 + u as usize, &mut next) {
                    attrs.push(Command::TexCoord(u, Vec4::new(f(&mut next), f(&mut next), 0.0, 1.0)));
                }
            }
            // Shuffled: the order of attribute commands before a vertex does not matter.
            for k in (1..attrs.len()).rev() {
                attrs.swap(k, (next() % (k as u64 + 1)) as usize);
            }
            cmds.extend(attrs);
            if i < n {
                // Odd seeds give positions that f32 does not hold (the block keeps them in f64), even seeds
                // positions it holds exactly (the block keeps its f32 records only).
                let nudge = if seed % 2 == 1 && i == n / 2 { 1e-9 } else { 0.0 };
                cmds.push(Command::Vertex(DVec4::new(f(&mut next) as f64 + nudge, f(&mut next) as f64, 0.0, 1.0)));
            }
        }
        cmds.push(Command::End);
        cmds
    }

    /// A queued batch: its primitive, vertices, f64 positions, extras and whether it is indexed.
    type Batch = (Primitive, Vec<Vertex>, Vec<DVec4>, Vec<VertexExtra>, bool);

    /// What a context's queued batches and current attributes hold.
    fn outcome(ctx: &Context) -> (Vec<Batch>, CurrentAttrib) {
        let batches =
            ctx.queue.iter().map(|q| (q.mode, q.verts.clone(), q.verts64.clone(), q.extras.clone(), q.indexed));
        (batches.collect(), ctx.state.current)
    }

    /// A context in the given state, with current attributes that differ from the defaults in some tests.
    fn context(precision: Precision, texturing: bool, fog: bool, color_material: bool, odd_current: bool) -> Context {
        let mut ctx = Context::with_size(ContextConfig { precision, ..ContextConfig::default() }, 16, 16);
        if texturing {
            ctx.active_texture(GL_TEXTURE1).unwrap();
            ctx.set_enabled(Capability::Texture2D, true).unwrap();
            ctx.active_texture(GL_TEXTURE0).unwrap();
        }
        ctx.set_enabled(Capability::Fog, fog).unwrap();
        ctx.set_enabled(Capability::ColorMaterial, color_material).unwrap();
        if odd_current {
            ctx.tex_coord(1, Vec4::new(0.5, -0.25, 2.0, 1.0));
            ctx.tex_coord(7, Vec4::new(-0.0, 0.0, 0.0, 1.0));
            ctx.secondary_color(Vec4::new(0.75, 0.5, 0.25, 1.0));
            ctx.fog_coord(3.5);
            ctx.color(Vec4::new(0.25, 0.5, 0.75, 1.0));
            ctx.normal(Vec3::new(0.0, 1.0, 0.0));
        }
        ctx
    }

    #[test]
    fn blocks_make_the_records_of_the_commands() {
        let modes = [Primitive::TriangleStrip, Primitive::Triangles, Primitive::Quads, Primitive::Polygon];
        let (mut blocks, mut with_extras) = (0, 0);
        for seed in 0..400u64 {
            let cmds = run(seed, modes[seed as usize % modes.len()]);
            let b = VertexBlock::compile(&cmds).expect("a run of vertex commands compiles");
            assert_eq!(b.pos64.is_empty(), seed % 2 == 0, "seed {seed}");
            blocks += 1;
            with_extras += b.extras.is_some() as u32;
            for state in 0..32u32 {
                let precision = if state & 1 != 0 { Precision::Double } else { Precision::Single };
                let make = || context(precision, state & 2 != 0, state & 4 != 0, state & 8 != 0, state & 16 != 0);
                // The list as compilation makes it (a block), and the same commands replayed one by one.
                let (mut fast, mut slow) = (make(), make());
                fast.new_list(1, ListMode::Compile).unwrap();
                for c in &cmds {
                    fast.submit(c.clone()).unwrap();
                }
                fast.end_list().unwrap();
                assert!(matches!(fast.lists.table[&1][..], [Command::Block(_)]), "seed {seed}");
                slow.lists.table.insert(1, cmds.clone().into());
                for _ in 0..2 {
                    fast.call_list(1).unwrap();
                    slow.call_list(1).unwrap();
                }
                assert_eq!(fast.error, None);
                assert_eq!(outcome(&fast), outcome(&slow), "seed {seed}, state {state:05b}");
            }
        }
        assert!(with_extras > blocks * 9 / 10, "{with_extras} of {blocks} blocks carry extras");
    }

    #[test]
    fn a_block_inside_an_open_primitive_replays_command_by_command() {
        let cmds = run(7, Primitive::Triangles);
        let (mut fast, mut slow) =
            (context(Precision::Single, true, true, false, true), context(Precision::Single, true, true, false, true));
        fast.new_list(1, ListMode::Compile).unwrap();
        for c in &cmds {
            fast.submit(c.clone()).unwrap();
        }
        fast.end_list().unwrap();
        slow.lists.table.insert(1, cmds.into());
        for ctx in [&mut fast, &mut slow] {
            ctx.begin(Primitive::Triangles).unwrap();
            ctx.vertex(DVec4::new(0.0, 0.0, 0.0, 1.0));
            ctx.call_list(1).unwrap();
            assert_eq!(ctx.error.take(), Some(GlError::InvalidOperation)); // the list's glBegin
        }
        assert_eq!(outcome(&fast), outcome(&slow));
        assert_eq!(fast.verts, slow.verts);
        assert_eq!(fast.extras, slow.extras);
    }
}
