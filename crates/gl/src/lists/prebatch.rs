//! Pre-batching of display lists (spec 5.4 allows any storage that executes the same): at
//! glEndList each run `Begin(mode) {Vertex, Color, Normal, TexCoord, ...} End` becomes a
//! ready-made vertex batch, so replaying it costs one copy instead of one command dispatch
//! per call. Values a run uses before setting them come from the current state at replay
//! time; the values it sets become current afterwards, exactly as the commands would do.

use super::dedup::{share, Shared};
use super::Item;
use crate::command::Command;
use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::raster::MAX_TEXTURE_UNITS;
use crate::vertex::{Batch, VertexAttribs, BATCH_CAP};

/// Attribute slots tracked per run: colour, secondary colour, normal, fog, edge flag, then
/// one per texture unit.
const SLOTS: usize = 5 + MAX_TEXTURE_UNITS;
const COLOR: usize = 0;
const SECONDARY: usize = 1;
const NORMAL: usize = 2;
const FOG: usize = 3;
const EDGE: usize = 4;
const TEX0: usize = 5;

/// A pre-batched Begin/End pair.
#[derive(Clone, Debug)]
pub(crate) struct PrimRun {
    mode: u32,
    batch: Batch,
    /// Per slot: the first vertex specified after the run set it (`usize::MAX`: never set);
    /// earlier vertices take the current value at replay.
    first_set: [usize; SLOTS],
    /// The values current at the run's End (for the slots it set).
    last: VertexAttribs,
    /// The last colour index set in the run.
    index: Option<f32>,
    /// The original commands, replayed instead when the run is called inside Begin/End
    /// (where its Begin is an error).
    cmds: Vec<Command>,
    /// The run's distinct vertices and indices, when it is a mesh that names its vertices
    /// several times (`lists::dedup`).
    shared: Option<Shared>,
}

/// Converts the Begin/End runs of `items` into `Item::Prim`.
pub(crate) fn prebatch(items: Vec<Item>) -> Vec<Item> {
    let mut out = Vec::with_capacity(items.len());
    let mut i = 0;
    while i < items.len() {
        if let Some((run, used)) = build_run(&items[i..]) {
            out.push(Item::Prim(Box::new(run)));
            i += used;
        } else {
            out.push(items[i].clone());
            i += 1;
        }
    }
    out
}

/// A run starting at `items[0]`, with the number of items it covers.
fn build_run(items: &[Item]) -> Option<(PrimRun, usize)> {
    let Some(Item::Cmd(Command::Begin { mode })) = items.first() else {
        return None;
    };
    if *mode > GL_POLYGON {
        return None;
    }
    let mut run = PrimRun {
        mode: *mode,
        batch: Batch::default(),
        first_set: [usize::MAX; SLOTS],
        last: VertexAttribs::default(),
        index: None,
        cmds: vec![Command::Begin { mode: *mode }],
        shared: None,
    };
    for (k, item) in items.iter().enumerate().skip(1) {
        let Item::Cmd(cmd) = item else {
            return None;
        };
        run.cmds.push(cmd.clone());
        let n = run.batch.len();
        let a = &mut run.last;
        let slot = match *cmd {
            Command::End => {
                let set_first = run.first_set.map(|f| f == 0);
                let never = run.first_set.map(|f| f == usize::MAX);
                run.shared = share(run.mode, &run.batch, &set_first, &never);
                return Some((run, k + 1));
            }
            Command::Vertex { v } => {
                if !run.batch.push(v, a) {
                    return None;
                }
                continue;
            }
            Command::Color { c } => {
                a.color = c;
                COLOR
            }
            Command::SecondaryColor { c } => {
                a.secondary = [c[0], c[1], c[2], 1.0];
                SECONDARY
            }
            Command::Normal { n } => {
                a.normal = n;
                NORMAL
            }
            Command::FogCoord { f } => {
                a.fog = f;
                FOG
            }
            Command::EdgeFlag { flag } => {
                a.edge = flag;
                EDGE
            }
            Command::TexCoord { unit, t } if (unit as usize) < MAX_TEXTURE_UNITS => {
                a.tex[unit as usize] = t;
                TEX0 + unit as usize
            }
            Command::MultiTexCoord { target, t }
                if (GL_TEXTURE0..GL_TEXTURE0 + MAX_TEXTURE_UNITS as u32).contains(&target) =>
            {
                let u = (target - GL_TEXTURE0) as usize;
                a.tex[u] = t;
                TEX0 + u
            }
            Command::Index { i } => {
                run.index = Some(i);
                continue;
            }
            _ => return None,
        };
        run.first_set[slot] = run.first_set[slot].min(n);
    }
    None
}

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

#[cfg(test)]
impl PrimRun {
    /// Whether the run is replayed through its distinct vertices.
    pub(crate) fn is_shared(&self) -> bool {
        self.shared.is_some()
    }
}
