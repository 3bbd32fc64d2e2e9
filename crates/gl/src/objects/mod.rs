//! Buffer objects (spec 2.9) and occlusion queries (spec 4.1.7), plus the name allocator that
//! texture objects share. Owner: objects (pixel engineer).

mod buffers;
mod cmds;
pub mod names;
mod queries;
#[cfg(test)]
mod tests;

pub use buffers::{Buffer, Buffers};
pub use names::Names;
pub use queries::{Queries, Query, QUERY_COUNTER_BITS};

#[derive(Debug, Default)]
pub struct Objects {
    pub(crate) buffer_names: Names,
    pub(crate) buffers: Buffers,
    pub(crate) query_names: Names,
    pub(crate) queries: Queries,
}

impl crate::context::Context {
    /// The contents of buffer object `name` (None: no such buffer), for vertex arrays and
    /// DrawElements sourced from buffer objects (owner: vertex reads it).
    #[allow(dead_code)] // until the vertex stage reads buffer-sourced arrays
    pub(crate) fn buffer_data(&self, name: u32) -> Option<&[u8]> {
        self.objects
            .buffers
            .objects
            .get(&name)
            .map(|b| b.data.as_slice())
    }
}
