//! The vertex stage (spec 2.6-2.13): glBegin/glEnd batching of vertices with their current
//! values, vertex arrays, the raster position, and the render mode (selection and feedback,
//! spec 5.2-5.3). Batches are transformed, clipped and assembled by [`crate::primitive`].
//! Owner: vertex.

mod arrays;
mod cmds;
mod direct;
mod flush;
mod quad_run;
mod rasterpos;
mod reuse;
pub(crate) use reuse::{Distinct, MAX_VERTICES as DISTINCT_MAX_VERTICES};
mod setup_state;

#[cfg(test)]
mod quad_run_tests;
#[cfg(test)]
mod reuse_tests;
#[cfg(test)]
mod tests;

use crate::enums::*;
use crate::primitive::feedback::Feedback;
use crate::primitive::select::Select;
use crate::primitive::{Batch, Carry, Pipe, Setup};

/// Vertices per batch before a partial flush; a multiple of 2, 3 and 4 so that independent
/// primitives never straddle a flush.
pub(crate) const BATCH_CAP: usize = 480;

/// True for the commands outside Begin/End that change no state (drawing commands), so
/// neither the vertex stage's `Setup` snapshot nor the renderer's state snapshot need be
/// rebuilt after them.
pub(crate) fn keeps_setup(cmd: &crate::command::Command) -> bool {
    use crate::command::Command as C;
    matches!(
        cmd,
        C::Begin { .. } | C::DrawArrays { .. } | C::DrawElements { .. } | C::Rect { .. }
    )
}

/// The commands after which an open GL_QUADS run stays open: the next glBegin(GL_QUADS)
/// and the commands that only set current vertex attributes (Mesa's immediate mode does not
/// flush on them either). `quad_run` keeps the run open.
pub(crate) fn keeps_quads_open(cmd: &crate::command::Command) -> bool {
    use crate::command::Command as C;
    matches!(
        cmd,
        C::Begin { mode: GL_QUADS }
            | C::Vertex { .. }
            | C::Color { .. }
            | C::SecondaryColor { .. }
            | C::Normal { .. }
            | C::TexCoord { .. }
            | C::MultiTexCoord { .. }
            | C::FogCoord { .. }
            | C::EdgeFlag { .. }
            | C::Index { .. }
    )
}

#[derive(Debug)]
pub struct VertexStage {
    /// The Begin mode between glBegin and glEnd.
    pub(crate) begin_mode: Option<u32>,
    pub(crate) batch: Batch,
    pub(crate) pipe: Pipe,
    pub(crate) carry: Carry,
    /// Snapshot of the transformation state, rebuilt when `setup_dirty` is set.
    pub(crate) setup: Setup,
    pub(crate) setup_dirty: bool,
    /// GL_RENDER, GL_SELECT or GL_FEEDBACK.
    pub(crate) render_mode: u32,
    pub(crate) feedback: Feedback,
    pub(crate) select: Select,
    /// DrawElements: the indices rebased to the smallest one.
    pub(crate) index_scratch: Vec<u32>,
    /// A GL_QUADS Begin/End pair ended but not drawn yet, so that the next pair can join it
    /// (`quad_run`): its vertices are in `batch`.
    pub(crate) quads_open: bool,
    /// Distinct vertices of immediate-mode batches (`reuse`).
    pub(crate) reuse: reuse::Reuse,
    /// Records what reaches the renderer instead of rendering (unit tests).
    #[cfg(test)]
    pub(crate) probe: Option<crate::primitive::target::Probe>,
}

impl Default for VertexStage {
    fn default() -> Self {
        VertexStage {
            begin_mode: None,
            batch: Batch::default(),
            pipe: Pipe::default(),
            carry: Carry::default(),
            setup: Setup::default(),
            setup_dirty: true,
            render_mode: GL_RENDER,
            feedback: Feedback::default(),
            select: Select::default(),
            index_scratch: Vec::new(),
            quads_open: false,
            reuse: reuse::Reuse::default(),
            #[cfg(test)]
            probe: None,
        }
    }
}

impl VertexStage {
    /// True between glBegin and glEnd.
    pub(crate) fn in_begin_end(&self) -> bool {
        self.begin_mode.is_some()
    }

    /// The render mode (GL_RENDER, GL_SELECT or GL_FEEDBACK), for GL_RENDER_MODE queries and
    /// for the pixel commands, which only draw in GL_RENDER.
    pub fn render_mode(&self) -> u32 {
        self.render_mode
    }

    /// The name stack depth (GL_NAME_STACK_DEPTH).
    pub fn name_stack_depth(&self) -> usize {
        self.select.names.len()
    }

    /// glFeedbackBuffer's size and type (GL_FEEDBACK_BUFFER_SIZE / _TYPE).
    pub fn feedback_buffer(&self) -> (usize, u32) {
        (self.feedback.size, self.feedback.kind)
    }

    /// glSelectBuffer's size (GL_SELECTION_BUFFER_SIZE).
    pub fn select_buffer_size(&self) -> usize {
        self.select.size
    }
}
