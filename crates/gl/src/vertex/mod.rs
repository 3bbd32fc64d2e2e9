//! The vertex stage: glBegin/glEnd batching, current values, vertex arrays, transformation,
//! clipping and primitive assembly (spec 2.6-2.13). Owner: vertex.

mod cmds;

#[derive(Debug, Default)]
pub struct VertexStage {}

impl VertexStage {
    /// True between glBegin and glEnd.
    pub(crate) fn in_begin_end(&self) -> bool {
        false
    }
}
