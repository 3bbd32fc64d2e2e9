//! glBegin/glEnd batching (spec 2.6): appending vertices, and handing full batches (or the
//! whole batch at glEnd) to the primitive pipeline, keeping the vertices that primitives
//! still being assembled need (strips, fans, loops).

use super::BATCH_CAP;
use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::primitive::VertexAttribs;
use crate::primitive::{Carry, Target};

impl Context {
    /// glBegin's work once the mode is known to be valid.
    pub(crate) fn begin_primitive(&mut self, mode: u32) {
        self.close_quads();
        self.vertex.begin_mode = Some(mode);
        self.vertex.batch.reset();
        self.vertex.carry = Carry {
            reset: true,
            ..Carry::default()
        };
    }

    /// Appends a vertex with the current values (between Begin and End).
    ///
    /// Always inlined, into glVertex's entry points in the end: passed to a function, the
    /// position would be written to the stack in pieces (the caller's three coordinates and
    /// w) and read back as one 16-byte value, a load the processor cannot forward from
    /// those stores (a store-forwarding stall of a dozen cycles per vertex).
    #[inline(always)]
    pub(crate) fn emit_vertex(&mut self, v: [f32; 4]) {
        if !self.vertex.batch.push_tracked(v, &self.state.current) {
            self.set_error(GlError::OutOfMemory);
            return;
        }
        if self.vertex.batch.len() >= BATCH_CAP {
            self.flush_full();
        }
    }

    /// `flush_partial` out of line, so that appending a vertex keeps few registers live.
    #[cold]
    #[inline(never)]
    fn flush_full(&mut self) {
        self.flush_partial();
    }

    /// Appends a vertex with attributes of its own that do not become current (evaluators,
    /// spec 5.1): every column is compared with the current values again at the next vertex.
    pub(crate) fn emit_vertex_with(&mut self, v: [f32; 4], a: &VertexAttribs) {
        let b = &mut self.vertex.batch;
        let ok = b.push(v, a);
        b.stale = crate::primitive::batch::ALL;
        if !ok {
            self.set_error(GlError::OutOfMemory);
            return;
        }
        if self.vertex.batch.len() >= BATCH_CAP {
            self.flush_partial();
        }
    }

    /// Draws what the full batch can already draw and keeps the vertices later primitives
    /// of the same Begin/End pair share.
    pub(crate) fn flush_partial(&mut self) {
        let Some(mode) = self.vertex.begin_mode else {
            return;
        };
        let n = self.vertex.batch.len();
        if mode == GL_POLYGON {
            return; // A polygon is drawn whole at glEnd.
        }
        self.draw_batch(false);
        let v = &mut self.vertex;
        match mode {
            GL_LINE_STRIP => v.batch.keep(&[n - 1]),
            GL_LINE_LOOP => {
                v.batch.keep(&[0, n - 1]);
                v.carry.loop_carried = true;
            }
            GL_TRIANGLE_STRIP => {
                v.carry.odd ^= (n - 2) % 2 == 1;
                v.batch.keep(&[n - 2, n - 1]);
            }
            GL_TRIANGLE_FAN => v.batch.keep(&[0, n - 1]),
            GL_QUAD_STRIP => v.batch.keep(&[n - 2, n - 1]),
            _ => v.batch.clear(),
        }
    }

    /// glEnd's work: draws the rest of the batch.
    pub(crate) fn end_primitive(&mut self) {
        self.draw_batch(true);
        self.vertex.batch.clear();
        self.vertex.begin_mode = None;
    }

    /// Runs the batch through the primitive pipeline into the current render-mode target:
    /// independent points, lines and triangles that name vertices several times as their
    /// distinct vertices plus indices (`reuse`).
    fn draw_batch(&mut self, last: bool) {
        if self.replica && self.vertex.render_mode == GL_RENDER {
            return;
        }
        let v = &mut self.vertex;
        let independent = matches!(v.begin_mode, Some(GL_POINTS | GL_LINES | GL_TRIANGLES));
        if independent && v.render_mode == GL_RENDER && v.reuse.share(&v.batch) {
            // The shared batch stands in for the batch while it is drawn; the batch's
            // columns keep tracking the current values.
            std::mem::swap(&mut v.batch, &mut v.reuse.batch);
            let idx = std::mem::take(&mut v.reuse.idx);
            self.draw_batch_indexed(Some(&idx), last);
            let v = &mut self.vertex;
            v.reuse.idx = idx;
            std::mem::swap(&mut v.batch, &mut v.reuse.batch);
        } else {
            self.draw_batch_indexed(None, last);
        }
    }

    /// After `begin_primitive` and filling the batch directly: draws the primitives whose
    /// vertices are the batch's vertices at `idx` (DrawElements), then ends the primitive.
    pub(crate) fn draw_indexed(&mut self, idx: &[u32]) {
        self.draw_batch_indexed(Some(idx), true);
        self.vertex.batch.clear();
        self.vertex.begin_mode = None;
    }

    fn draw_batch_indexed(&mut self, idx: Option<&[u32]>, last: bool) {
        let Some(mode) = self.vertex.begin_mode else {
            return;
        };
        if self.vertex.batch.len() == 0 || (self.replica && self.vertex.render_mode == GL_RENDER) {
            return;
        }
        self.refresh_setup();
        let st = (self.vertex.render_mode == GL_RENDER).then(|| self.render_state());
        let v = &mut self.vertex;
        let mut target = match (&st, v.render_mode) {
            (_, GL_FEEDBACK) => Target::Feedback(&mut v.feedback),
            (_, GL_SELECT) => Target::Select(&mut v.select),
            (Some(st), _) => Target::Render {
                r: &mut self.renderer,
                st,
            },
            (None, _) => return,
        };
        #[cfg(test)]
        if let Some(p) = v.probe.as_mut() {
            if v.render_mode == GL_RENDER {
                target = Target::Probe(p);
            }
        }
        v.pipe.run(
            &v.setup,
            &v.batch,
            idx,
            mode,
            &mut v.carry,
            last,
            &mut target,
        );
    }

    /// Rebuilds the pipeline's state snapshot if a state change may have touched it.
    pub(crate) fn refresh_setup(&mut self) {
        if self.vertex.setup_dirty {
            self.vertex.setup = self.build_setup();
            self.vertex.setup_dirty = false;
        }
    }
}
