//! Consecutive glBegin(GL_QUADS)/glEnd pairs drawn as one draw, as Mesa draws them.
//!
//! How a quad is split into two triangles decides the colours inside a smooth-shaded quad,
//! and spec 2.6.1 leaves it to the implementation. Mesa's llvmpipe splits the quads of a
//! draw along q1-q3 when any vertex of the draw lies outside the clip volume, else along q0-q2
//! (`Pipe::quad`), and its immediate mode merges consecutive Begin/End pairs of GL_QUADS with
//! no state change between them into one draw. So that softgl's images match Mesa's, a
//! GL_QUADS pair ended by glEnd is kept open (in GL_RENDER mode, when it holds whole quads):
//! a following glBegin(GL_QUADS) appends to the same batch, and any other command (except
//! the current-attribute commands, which Mesa does not flush on either), every flush of the
//! rendering (glFinish, swaps, reads, make-current) and every other Begin/End or array draw
//! draws it first. Nothing can observe the delay: every command that could see the quads'
//! pixels or depend on their order draws them first.

use crate::context::Context;
use crate::enums::*;

impl Context {
    /// glEnd of a GL_QUADS pair: true when the pair was kept open to merge with the next one
    /// (GL_RENDER mode, whole quads only: leftover vertices are dropped at glEnd).
    pub(crate) fn keep_quads_open(&mut self) -> bool {
        let v = &mut self.vertex;
        let n = v.batch.len();
        if v.begin_mode != Some(GL_QUADS)
            || v.render_mode != GL_RENDER
            || n == 0
            || !n.is_multiple_of(4)
        {
            return false;
        }
        v.begin_mode = None;
        v.quads_open = true;
        true
    }

    /// glBegin(GL_QUADS) right after an open run: the run continues in the same batch. The
    /// current values may have changed since glEnd, so every column is compared again.
    pub(crate) fn reopen_quads(&mut self) -> bool {
        if !std::mem::take(&mut self.vertex.quads_open) {
            return false;
        }
        self.vertex.begin_mode = Some(GL_QUADS);
        self.vertex.batch.stale = crate::primitive::batch::ALL;
        true
    }

    /// Draws an open GL_QUADS run, if there is one.
    #[inline]
    pub(crate) fn close_quads(&mut self) {
        if self.vertex.quads_open {
            self.close_quads_now();
        }
    }

    #[cold]
    fn close_quads_now(&mut self) {
        self.vertex.quads_open = false;
        self.vertex.begin_mode = Some(GL_QUADS);
        self.end_primitive();
    }
}
