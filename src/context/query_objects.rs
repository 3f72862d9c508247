//! Occlusion queries (GL 1.5 §4.1.6.1, §6.1.12; ARB_occlusion_query, and ARB_occlusion_query2's
//! GL_ANY_SAMPLES_PASSED): query objects, glBeginQuery/glEndQuery around the primitives whose passing fragments
//! are counted, and the results, with Mesa 22.3's errors (probed on its OSMesa).
//!
//! Counting: glBeginQuery puts a fresh counter in the state (`State::occlusion`); the plan's fragment state
//! carries it, which sends the primitives drawn under it to the general fragment kernel, and that kernel adds the
//! fragments that pass the alpha, stencil and depth tests of each 8-pixel group (one sample per pixel: OSMesa has
//! no multisample buffer). Rasterization is deferred, so reading a result rasterizes the bins first; the count is
//! a sum, so it is the same for any number of threads.
//!
//! Mesa's rules kept here: the three occlusion targets share one binding (one of them active at a time);
//! glGenQueries hands out names after the largest ever used and makes objects that are not queries until first
//! begun (glIsQuery false, glGetQueryObject GL_INVALID_OPERATION); glBeginQuery on an unused name makes the object
//! (compatibility profile); an object keeps the target it was first begun with; deleting the active query ends
//! it silently. Deviations: the other query targets Mesa accepts (GL_TIME_ELAPSED, GL_PRIMITIVES_GENERATED, ...:
//! GL 3.x) give GL_INVALID_ENUM; GL_QUERY_RESULT_AVAILABLE is true as soon as the query has ended (softgl
//! rasterizes the bins to answer; llvmpipe answers false until its threads have finished).

use super::*;
use crate::state::SampleCounter;
use std::collections::BTreeMap;

/// GL_ANY_SAMPLES_PASSED (GL 3.3, ARB_occlusion_query2).
pub const GL_ANY_SAMPLES_PASSED: u32 = 0x8C2F;
/// GL_ANY_SAMPLES_PASSED_CONSERVATIVE (GL 4.3).
pub const GL_ANY_SAMPLES_PASSED_CONSERVATIVE: u32 = 0x8D6A;
/// GL_QUERY_TARGET (GL 4.5), a glGetQueryObject pname.
pub const GL_QUERY_TARGET: u32 = 0x82EA;
/// GL_QUERY_RESULT_NO_WAIT (GL 4.4), a glGetQueryObject pname.
pub const GL_QUERY_RESULT_NO_WAIT: u32 = 0x9194;

/// A query object.
#[derive(Debug, Default)]
struct QueryObject {
    /// The target it was first begun with (0: never begun, Mesa's !EverBound).
    target: u32,
    /// The counter of its last glBeginQuery.
    counter: SampleCounter,
}

/// The context's query objects (Mesa keeps them per context, not in the share group).
#[derive(Debug, Default)]
pub(crate) struct Queries {
    objects: BTreeMap<u32, QueryObject>,
    /// The largest name ever used (glGenQueries hands out the names after it).
    max_name: u32,
    /// The active occlusion query's name, if any.
    active: Option<u32>,
}

/// Whether `target` is an occlusion target (GL_INVALID_ENUM otherwise).
fn check_target(target: u32) -> Result<(), GlError> {
    match target {
        GL_SAMPLES_PASSED | GL_ANY_SAMPLES_PASSED | GL_ANY_SAMPLES_PASSED_CONSERVATIVE => Ok(()),
        _ => Err(GlError::InvalidEnum),
    }
}

impl<C: ColorStorage> Context<C> {
    /// glGenQueries: `n` unused names after the largest ever used; each names an object that becomes a query
    /// when first begun.
    ///
    /// ```
    /// # use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// assert_eq!(ctx.gen_queries(3).unwrap(), vec![1, 2, 3]);
    /// ctx.delete_queries(&[2]).unwrap();
    /// assert_eq!(ctx.gen_queries(1).unwrap(), vec![4]); // names are not reused
    /// assert!(!ctx.is_query(1).unwrap()); // not begun yet
    /// assert_eq!(ctx.gen_queries(-1), Err(GlError::InvalidValue));
    /// ```
    ///
    /// # Errors
    /// GL_INVALID_VALUE for n < 0; GL_OUT_OF_MEMORY past the last name; GL_INVALID_OPERATION between glBegin and
    /// glEnd.
    pub fn gen_queries(&mut self, n: i32) -> Result<Vec<u32>, GlError> {
        self.command(Dirty::NONE, |c| {
            if n < 0 {
                return Err(GlError::InvalidValue);
            }
            let first = c.queries.max_name as u64 + 1;
            if first + n as u64 > u32::MAX as u64 {
                return Err(GlError::OutOfMemory);
            }
            let out: Vec<u32> = (first..first + n as u64).map(|v| v as u32).collect();
            for &name in &out {
                c.queries.objects.insert(name, QueryObject::default());
            }
            if let Some(&last) = out.last() {
                c.queries.max_name = last;
            }
            Ok(out)
        })
    }

    /// glDeleteQueries: deletes the named objects (0 and unused names are ignored); deleting the active query
    /// ends it, without error (Mesa).
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn delete_queries(&mut self, names: &[u32]) -> Result<(), GlError> {
        self.command(Dirty::NONE, |c| {
            for &name in names {
                if name != 0 && c.queries.objects.remove(&name).is_some() && c.queries.active == Some(name) {
                    c.queries.active = None;
                    c.state.occlusion = None;
                    c.dirty |= Dirty::FRAGMENT;
                }
            }
            Ok(())
        })
    }

    /// glIsQuery: whether `name` is a query object that has been begun.
    ///
    /// # Errors
    /// GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn is_query(&mut self, name: u32) -> Result<bool, GlError> {
        self.query(|c| Ok(c.queries.objects.get(&name).is_some_and(|q| q.target != 0)))
    }

    /// glBeginQuery: starts counting the samples that pass into query `name` (made if unused, as Mesa's
    /// compatibility profile does).
    ///
    /// ```
    /// # use softgl::enums::GL_SAMPLES_PASSED;
    /// # use softgl::{Context, ContextConfig, GlError};
    /// let mut ctx = Context::with_size(ContextConfig::default(), 8, 8);
    /// ctx.begin_query(GL_SAMPLES_PASSED, 1).unwrap();
    /// ctx.rect([-1.0, -1.0, 0.0, 0.0]).unwrap(); // a quarter of the window
    /// ctx.end_query(GL_SAMPLES_PASSED).unwrap();
    /// assert_eq!(ctx.get_query_object(1, softgl::enums::GL_QUERY_RESULT), Ok(16));
    /// assert_eq!(ctx.begin_query(GL_SAMPLES_PASSED, 0), Err(GlError::InvalidOperation));
    /// ```
    ///
    /// # Errors
    /// In Mesa's order: GL_INVALID_ENUM for a target other than GL_SAMPLES_PASSED, GL_ANY_SAMPLES_PASSED(_
    /// CONSERVATIVE); GL_INVALID_OPERATION for name 0, while an occlusion query is active, or when `name` was
    /// begun before with another target; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn begin_query(&mut self, target: u32, name: u32) -> Result<(), GlError> {
        self.command(crate::command::dirty::BEGIN_QUERY, |c| {
            check_target(target)?;
            if name == 0 || c.queries.active.is_some() {
                return Err(GlError::InvalidOperation);
            }
            let q = c.queries.objects.entry(name).or_default();
            if q.target != 0 && q.target != target {
                return Err(GlError::InvalidOperation);
            }
            q.target = target;
            q.counter = SampleCounter::default();
            c.state.occlusion = Some(q.counter.clone());
            c.queries.active = Some(name);
            c.queries.max_name = c.queries.max_name.max(name);
            Ok(())
        })
    }

    /// glEndQuery: stops the active query of `target`.
    ///
    /// # Errors
    /// GL_INVALID_ENUM for a target that is not an occlusion target; GL_INVALID_OPERATION when no query of
    /// `target` is active, or between glBegin and glEnd.
    pub fn end_query(&mut self, target: u32) -> Result<(), GlError> {
        self.command(crate::command::dirty::END_QUERY, |c| {
            check_target(target)?;
            let active = c.queries.active.and_then(|n| c.queries.objects.get(&n));
            if active.is_none_or(|q| q.target != target) {
                return Err(GlError::InvalidOperation);
            }
            c.queries.active = None;
            c.state.occlusion = None;
            Ok(())
        })
    }

    /// glGetQueryiv: GL_CURRENT_QUERY (the active query's name when it has `target`, else 0) or
    /// GL_QUERY_COUNTER_BITS (64 for GL_SAMPLES_PASSED, 1 for the boolean targets, as llvmpipe).
    ///
    /// # Errors
    /// GL_INVALID_ENUM for another target or pname; GL_INVALID_OPERATION between glBegin and glEnd.
    pub fn get_query(&mut self, target: u32, pname: u32) -> Result<i32, GlError> {
        self.query(|c| {
            check_target(target)?;
            match pname {
                GL_CURRENT_QUERY => Ok(c
                    .queries
                    .active
                    .filter(|n| c.queries.objects.get(n).is_some_and(|q| q.target == target))
                    .map_or(0, |n| n as i32)),
                GL_QUERY_COUNTER_BITS => Ok(if target == GL_SAMPLES_PASSED { 64 } else { 1 }),
                _ => Err(GlError::InvalidEnum),
            }
        })
    }

    /// glGetQueryObject{i,ui}v: GL_QUERY_RESULT (the samples counted, or 0/1 for the boolean targets; the
    /// primitives drawn under the query are rasterized first), GL_QUERY_RESULT_AVAILABLE (1),
    /// GL_QUERY_RESULT_NO_WAIT (as GL_QUERY_RESULT) or GL_QUERY_TARGET of query `name`.
    ///
    /// # Errors
    /// GL_INVALID_OPERATION when `name` is no query, has never been begun or is active (checked before the
    /// pname), or between glBegin and glEnd; GL_INVALID_ENUM for another pname.
    pub fn get_query_object(&mut self, name: u32, pname: u32) -> Result<u64, GlError> {
        let r = self.query(|c| {
            let q = c.queries.objects.get(&name).filter(|q| q.target != 0 && c.queries.active != Some(name));
            let q = q.ok_or(GlError::InvalidOperation)?;
            match pname {
                GL_QUERY_RESULT | GL_QUERY_RESULT_NO_WAIT | GL_QUERY_RESULT_AVAILABLE => Ok(None),
                GL_QUERY_TARGET => Ok(Some(q.target as u64)),
                _ => Err(GlError::InvalidEnum),
            }
        })?;
        if let Some(v) = r {
            return Ok(v);
        }
        // The count is complete once the primitives drawn under the query are rasterized.
        self.flush_raster();
        if pname == GL_QUERY_RESULT_AVAILABLE {
            return Ok(1);
        }
        let q = &self.queries.objects[&name];
        let n = q.counter.get();
        Ok(if q.target == GL_SAMPLES_PASSED { n } else { (n > 0) as u64 })
    }
}
