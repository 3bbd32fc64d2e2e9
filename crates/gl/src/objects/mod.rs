//! Buffer objects (spec 2.9) and occlusion queries (spec 4.1.7), plus the name allocator that
//! texture objects share. Owner: objects (pixel engineer).
//!
//! Buffer objects and their names belong to the context's share group (`crate::share`;
//! ARB_vertex_buffer_object shares them like texture objects); query objects are per context.

mod buffers;
mod cmds;
pub mod names;
mod queries;
#[cfg(test)]
mod tests;

use std::sync::{Arc, RwLock};

use crate::share::read;

pub use buffers::{Buffer, Buffers};
pub use names::Names;
pub use queries::{Queries, Query, QUERY_COUNTER_BITS};

#[derive(Debug, Default)]
pub struct Objects {
    /// The share group's buffer objects.
    pub(crate) buffers: Arc<RwLock<Buffers>>,
    pub(crate) query_names: Names,
    pub(crate) queries: Queries,
}

impl Objects {
    /// The objects of a context in the group whose buffers are `buffers`.
    pub(crate) fn sharing(buffers: Arc<RwLock<Buffers>>) -> Objects {
        Objects {
            buffers,
            ..Objects::default()
        }
    }
}

impl crate::context::Context {
    /// Runs `f` on the contents of buffer object `name` (None: no such buffer), read-locked,
    /// for vertex arrays and DrawElements sourced from buffer objects (owner: vertex reads it).
    pub(crate) fn with_buffer_data<R>(&self, name: u32, f: impl FnOnce(Option<&[u8]>) -> R) -> R {
        let buffers = read(&self.objects.buffers);
        f(buffers.objects.get(&name).map(|b| b.data.as_slice()))
    }
}
