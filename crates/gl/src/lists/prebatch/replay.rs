//! Replaying a pre-batched Begin/End run (`PrimRun`) of a display list: its columns are copied
//! into the vertex stage's batch a batch at a time, so that calling a compiled mesh costs no
//! per-vertex command. The command-layer half of `prebatch` (it drives the `Context`).

use super::{PrimRun, COLOR, EDGE, FOG, NORMAL, SECONDARY, SLOTS, TEX0};
use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::limits::MAX_TEXTURE_UNITS;
use crate::primitive::{Batch, VertexAttribs};
use crate::vertex::BATCH_CAP;

impl Context {
    /// Executes a pre-batched run: Begin, its vertices, End, copying the run's columns into
    /// the batch a batch at a time, so that replaying a compiled mesh costs no per-vertex
    /// command.
    pub(crate) fn replay_prim(&mut self, run: &PrimRun) {
        if self.vertex.in_begin_end() {
            for cmd in &run.cmds {
                self.execute_now(cmd.clone());
            }
            return;
        }
        self.refresh_setup();
        self.begin_primitive(run.mode);
        // Mesa draws a list's quads as indexed triangles (`Pipe::quad`).
        self.vertex.carry.split_13 = true;
        let cur = self.current_attribs();
        let f = &run.first_set;
        if let Some(sh) = &run.shared {
            // All distinct vertices in one batch, drawn through the indices.
            if self.append_run(&sh.batch, (0, sh.batch.len()), f, &cur) {
                self.draw_indexed(&sh.idx);
            }
        } else {
            let n = run.batch.len();
            // Batch-sized chunks, flushed like immediate mode's vertices (strips carry their
            // last vertices over): a whole mesh in one batch would not fit in the caches.
            let mut lo = 0;
            while lo < n {
                let have = self.vertex.batch.len();
                let room = if run.mode == GL_POLYGON {
                    n
                } else {
                    BATCH_CAP.saturating_sub(have).max(1)
                };
                let hi = n.min(lo + room);
                if !self.append_run(&run.batch, (lo, hi), f, &cur) {
                    break;
                }
                lo = hi;
                if lo < n && self.vertex.batch.len() >= BATCH_CAP {
                    self.flush_partial();
                }
            }
        }
        self.end_primitive();
        // The values the run set are current after it.
        let mut a = cur;
        let l = &run.last;
        let set = |k: usize| f[k] != usize::MAX;
        if set(COLOR) {
            a.color = l.color;
        }
        if set(SECONDARY) {
            a.secondary = l.secondary;
        }
        if set(NORMAL) {
            a.normal = l.normal;
        }
        if set(FOG) {
            a.fog = l.fog;
        }
        if set(EDGE) {
            a.edge = l.edge;
        }
        for u in 0..MAX_TEXTURE_UNITS {
            if set(TEX0 + u) {
                a.tex[u] = l.tex[u];
            }
        }
        self.set_current_attribs(&a);
        if let Some(i) = run.index {
            self.state.current.index = i;
        }
    }

    /// Appends vertices `lo..hi` of a run's columns `src` to the batch (values of slots not
    /// yet set by the run at a vertex come from `cur`). False, with GL_OUT_OF_MEMORY
    /// recorded and the batch emptied, when memory is exhausted.
    fn append_run(
        &mut self,
        src: &Batch,
        r: (usize, usize),
        f: &[usize; SLOTS],
        cur: &VertexAttribs,
    ) -> bool {
        let b = &mut self.vertex.batch;
        let have = b.len();
        let (lo, hi) = r;
        let mut ok = b.obj.try_reserve(hi - lo).is_ok();
        if ok {
            b.obj.extend_from_slice(&src.obj[lo..hi]);
            ok &= b
                .color
                .replay_range(&src.color, r, have, f[COLOR], cur.color);
            ok &= b
                .secondary
                .replay_range(&src.secondary, r, have, f[SECONDARY], cur.secondary);
            ok &= b
                .normal
                .replay_range(&src.normal, r, have, f[NORMAL], cur.normal);
            ok &= b.fog.replay_range(&src.fog, r, have, f[FOG], cur.fog);
            ok &= b.edge.replay_range(&src.edge, r, have, f[EDGE], cur.edge);
            for u in 0..MAX_TEXTURE_UNITS {
                ok &= b.tex[u].replay_range(&src.tex[u], r, have, f[TEX0 + u], cur.tex[u]);
            }
        }
        b.columns_replaced();
        if !ok {
            b.reset();
            self.set_error(GlError::OutOfMemory);
        }
        ok
    }
}
