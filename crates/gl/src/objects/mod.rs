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

pub use buffers::{Buffer, Buffers};
pub use names::Names;
pub use queries::{Queries, Query};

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
