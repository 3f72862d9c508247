//! Buffer objects (GL 1.5 §2.9) on `Context`: glGenBuffers, glBindBuffer, glBufferData, glBufferSubData,
//! glGetBufferSubData, glMapBuffer, glUnmapBuffer, glDeleteBuffers, glIsBuffer, glGetBufferParameteriv and
//! glGetBufferPointerv, with Mesa's errors and their order. A buffer's bytes are the context's own; vertex arrays
//! whose pointer was given while a buffer was bound to GL_ARRAY_BUFFER read from it at draw time (`arrays.rs`), as
//! do glDrawElements' indices from the GL_ELEMENT_ARRAY_BUFFER binding.
//!
//! Names are allocated after the largest ever used (Mesa's hash table), and a name becomes a buffer when it is
//! first bound (glGenBuffers only reserves it, so glIsBuffer is false until then; binding a name glGenBuffers never
//! returned also makes a buffer, as in the compatibility profile). Buffers are not shared between contexts.

use super::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::framebuffer::ColorStorage;
use crate::plan::Dirty;
use std::collections::HashMap;

/// The largest buffer glBufferData makes (GL_OUT_OF_MEMORY beyond): 2 GiB.
pub const MAX_BUFFER_BYTES: usize = 1 << 31;

/// A buffer object's data and state (GL 1.5 Table 2.6).
#[derive(Debug, Clone)]
pub struct BufferObject {
    /// The data store (GL_BUFFER_SIZE is its length).
    pub data: Vec<u8>,
    /// GL_BUFFER_USAGE.
    pub usage: u32,
    /// GL_BUFFER_ACCESS: that of the last glMapBuffer (GL_READ_WRITE at first).
    pub access: u32,
    /// GL_BUFFER_MAPPED.
    pub mapped: bool,
}

impl Default for BufferObject {
    fn default() -> Self {
        BufferObject { data: Vec::new(), usage: GL_STATIC_DRAW, access: GL_READ_WRITE, mapped: false }
    }
}

/// A context's buffer objects.
#[derive(Debug, Default)]
pub struct Buffers {
    table: HashMap<u32, BufferObject>,
    /// The largest name ever generated or bound.
    max_name: u32,
}

impl Buffers {
    /// The buffer called `name`, if it exists (0 never does).
    pub fn get(&self, name: u32) -> Option<&BufferObject> {
        self.table.get(&name)
    }
}

/// A buffer binding point (glBindBuffer's target).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BufferTarget {
    /// GL_ARRAY_BUFFER: where gl*Pointer take their buffer.
    Array,
    /// GL_ELEMENT_ARRAY_BUFFER: where glDrawElements takes its indices.
    ElementArray,
}

impl TryFrom<u32> for BufferTarget {
    type Error = GlError;
    fn try_from(v: u32) -> Result<Self, GlError> {
        match v {
            GL_ARRAY_BUFFER => Ok(BufferTarget::Array),
            GL_ELEMENT_ARRAY_BUFFER => Ok(BufferTarget::ElementArray),
            _ => Err(GlError::InvalidEnum),
        }
    }
}

/// Whether `usage` is one of glBufferData's nine usage hints.
fn valid_usage(usage: u32) -> bool {
    matches!(
        usage,
        GL_STREAM_DRAW
            | GL_STREAM_READ
            | GL_STREAM_COPY
            | GL_STATIC_DRAW
            | GL_STATIC_READ
            | GL_STATIC_COPY
            | GL_DYNAMIC_DRAW
            | GL_DYNAMIC_READ
            | GL_DYNAMIC_COPY
    )
}

/// The byte range [offset, offset + size) of a buffer of `len` bytes.
///
/// # Errors
/// GL_INVALID_VALUE when offset or size is negative or the range passes the end (Mesa's order).
fn range(offset: isize, size: isize, len: usize) -> Result<std::ops::Range<usize>, GlError> {
    if offset < 0 || size < 0 {
        return Err(GlError::InvalidValue);
    }
    let (o, s) = (offset as usize, size as usize);
    match o.checked_add(s) {
        Some(end) if end <= len => Ok(o..end),
        _ => Err(GlError::InvalidValue),
    }
}

impl<C: ColorStorage> Context<C> {
    /// The name bound to `target`.
    fn binding(&self, target: BufferTarget) -> u32 {
        match target {
            BufferTarget::Array => self.state.arrays.array_buffer,
            BufferTarget::ElementArray => self.state.arrays.element_array_buffer,
        }
    }

    /// The buffer bound to `target` (GL_INVALID_ENUM for another target, GL_INVALID_OPERATION when 0 is bound).
    fn bound_buffer(&mut self, target: u32) -> Result<&mut BufferObject, GlError> {
        let name = self.binding(BufferTarget::try_from(target)?);
        self.buffers.table.get_mut(&name).ok_or(GlError::InvalidOperation)
    }

    /// glGenBuffers: `n` unused names, each after the largest used so far (a range, so that asking for many costs
    /// nothing until they are written out).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.gen_buffers(2), Ok(1..3));
    /// assert!(!ctx.is_buffer(1).unwrap()); // a buffer once bound
    /// assert_eq!(ctx.gen_buffers(-1), Err(GlError::InvalidValue));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE for n < 0; GL_INVALID_OPERATION between glBegin and glEnd; GL_OUT_OF_MEMORY when the
    /// names run out.
    pub fn gen_buffers(&mut self, n: i32) -> Result<std::ops::Range<u32>, GlError> {
        self.command(Dirty::NONE, |c| {
            if n < 0 {
                return Err(GlError::InvalidValue);
            }
            let first = c.buffers.max_name.checked_add(1).ok_or(GlError::OutOfMemory)?;
            let end = first.checked_add(n as u32).ok_or(GlError::OutOfMemory)?;
            c.buffers.max_name = end - 1;
            Ok(first..end)
        })
    }

    /// glBindBuffer: binds buffer `name` (made on first use) to `target`; 0 unbinds.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a target other than GL_ARRAY_BUFFER and GL_ELEMENT_ARRAY_BUFFER; GL_INVALID_OPERATION
    /// between glBegin and glEnd.
    pub fn bind_buffer(&mut self, target: u32, name: u32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let target = BufferTarget::try_from(target)?;
            if name != 0 {
                c.buffers.table.entry(name).or_default();
                c.buffers.max_name = c.buffers.max_name.max(name);
            }
            let a = &mut c.state.arrays;
            match target {
                BufferTarget::Array => a.array_buffer = name,
                BufferTarget::ElementArray => a.element_array_buffer = name,
            }
            Ok(())
        })
    }

    /// glBufferData: gives the buffer bound to `target` a new store of `size` bytes, copied from `data` (which
    /// holds `size` bytes) or zero when it is None; unmaps it first if mapped (as Mesa).
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError, enums::*};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.buffer_data(GL_ARRAY_BUFFER, 4, None, GL_STATIC_DRAW), Err(GlError::InvalidOperation));
    /// ctx.bind_buffer(GL_ARRAY_BUFFER, 1).unwrap();
    /// ctx.buffer_data(GL_ARRAY_BUFFER, 4, Some(&[1, 2, 3, 4]), GL_STATIC_DRAW).unwrap();
    /// let mut out = [0u8; 2];
    /// ctx.get_buffer_sub_data(GL_ARRAY_BUFFER, 1, &mut out).unwrap();
    /// assert_eq!(out, [2, 3]);
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a bad target or usage; GL_INVALID_OPERATION when no buffer is bound (or between glBegin
    /// and glEnd); GL_INVALID_VALUE for a negative size; GL_OUT_OF_MEMORY past `MAX_BUFFER_BYTES`. In that order.
    pub fn buffer_data(&mut self, target: u32, size: isize, data: Option<&[u8]>, usage: u32) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let b = c.bound_buffer(target)?;
            if size < 0 {
                return Err(GlError::InvalidValue);
            }
            if !valid_usage(usage) {
                return Err(GlError::InvalidEnum);
            }
            let size = size as usize;
            if size > MAX_BUFFER_BYTES {
                return Err(GlError::OutOfMemory);
            }
            b.data = match data {
                Some(d) => d.get(..size).ok_or(GlError::InvalidValue)?.to_vec(),
                // Zeroed pages come from the allocator untouched until written.
                None => vec![0; size],
            };
            b.usage = usage;
            b.mapped = false;
            Ok(())
        })
    }

    /// glBufferSubData: replaces the bytes at `offset` with `data`.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a bad target; GL_INVALID_OPERATION when no buffer is bound or it is mapped;
    /// GL_INVALID_VALUE for a negative offset or size or a range past the end.
    pub fn buffer_sub_data(&mut self, target: u32, offset: isize, data: &[u8]) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let b = c.bound_buffer(target)?;
            let r = range(offset, data.len() as isize, b.data.len())?;
            if b.mapped {
                return Err(GlError::InvalidOperation);
            }
            b.data[r].copy_from_slice(data);
            Ok(())
        })
    }

    /// glGetBufferSubData: copies the bytes at `offset` into `out`.
    ///
    /// # Errors
    /// As `buffer_sub_data`.
    pub fn get_buffer_sub_data(&mut self, target: u32, offset: isize, out: &mut [u8]) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            let b = c.bound_buffer(target)?;
            let r = range(offset, out.len() as isize, b.data.len())?;
            if b.mapped {
                return Err(GlError::InvalidOperation);
            }
            out.copy_from_slice(&b.data[r]);
            Ok(())
        })
    }

    /// glMapBuffer: maps the buffer bound to `target` and returns the address of its data, which the program may
    /// read and write until glUnmapBuffer (softgl does not check the access it asked for). The address stays valid
    /// until the buffer is given a new store, unmapped or deleted.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a bad target or access; GL_INVALID_OPERATION when no buffer is bound or it is mapped
    /// already.
    pub fn map_buffer(&mut self, target: u32, access: u32) -> Result<usize, GlError> {
        self.command(Dirty::NONE, |c| {
            if !matches!(access, GL_READ_ONLY | GL_WRITE_ONLY | GL_READ_WRITE) {
                BufferTarget::try_from(target)?;
                return Err(GlError::InvalidEnum);
            }
            let b = c.bound_buffer(target)?;
            if b.mapped {
                return Err(GlError::InvalidOperation);
            }
            b.mapped = true;
            b.access = access;
            Ok(b.data.as_mut_ptr() as usize)
        })
    }

    /// glUnmapBuffer: ends the mapping; returns true (the data store is never lost).
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a bad target; GL_INVALID_OPERATION when no buffer is bound or it is not mapped.
    pub fn unmap_buffer(&mut self, target: u32) -> Result<bool, GlError> {
        self.command(Dirty::NONE, |c| {
            let b = c.bound_buffer(target)?;
            if !b.mapped {
                return Err(GlError::InvalidOperation);
            }
            b.mapped = false;
            Ok(true)
        })
    }

    /// glDeleteBuffers: deletes the named buffers (0 and names that are not buffers are ignored); their bindings,
    /// and the arrays that point into them, become 0.
    ///
    /// # Errors
    /// GL_INVALID_VALUE for n < 0 (the caller gives the names); GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn delete_buffers(&mut self, names: &[u32]) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            for &n in names {
                if n != 0 && c.buffers.table.remove(&n).is_some() {
                    c.state.arrays.unbind_buffer(n);
                    for saved in &mut c.state.client_attrib_stack {
                        if let Some(a) = &mut saved.arrays {
                            a.unbind_buffer(n);
                        }
                    }
                }
            }
            Ok(())
        })
    }

    /// glIsBuffer: whether `name` is a buffer (bound once and not deleted).
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn is_buffer(&mut self, name: u32) -> Result<bool, GlError> {
        self.query(|c| Ok(c.buffers.table.contains_key(&name)))
    }

    /// glGetBufferParameteriv: GL_BUFFER_SIZE, GL_BUFFER_USAGE, GL_BUFFER_ACCESS or GL_BUFFER_MAPPED of the buffer
    /// bound to `target`.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a bad target or pname; GL_INVALID_OPERATION when no buffer is bound.
    pub fn get_buffer_parameter(&mut self, target: u32, pname: u32) -> Result<i64, GlError> {
        self.command(Dirty::NONE, |c| {
            let b = c.bound_buffer(target)?;
            Ok(match pname {
                GL_BUFFER_SIZE => b.data.len() as i64,
                GL_BUFFER_USAGE => b.usage as i64,
                GL_BUFFER_ACCESS => b.access as i64,
                GL_BUFFER_MAPPED => b.mapped as i64,
                _ => return Err(GlError::InvalidEnum),
            })
        })
    }

    /// glGetBufferPointerv(GL_BUFFER_MAP_POINTER): the address glMapBuffer returned, 0 when not mapped.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a bad target or pname; GL_INVALID_OPERATION when no buffer is bound.
    pub fn get_buffer_pointer(&mut self, target: u32, pname: u32) -> Result<usize, GlError> {
        self.command(Dirty::NONE, |c| {
            if pname != GL_BUFFER_MAP_POINTER {
                BufferTarget::try_from(target)?;
                return Err(GlError::InvalidEnum);
            }
            let b = c.bound_buffer(target)?;
            Ok(if b.mapped { b.data.as_mut_ptr() as usize } else { 0 })
        })
    }
}
