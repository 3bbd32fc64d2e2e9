//! Pre-batching of display lists (spec 5.4 allows any storage that executes the same): at
//! glEndList each run `Begin(mode) {Vertex, Color, Normal, TexCoord, ...} End` becomes a
//! ready-made vertex batch, so replaying it costs one copy instead of one command dispatch
//! per call. Values a run uses before setting them come from the current state at replay
//! time; the values it sets become current afterwards, exactly as the commands would do.

use super::dedup::{share, Shared};
use super::Item;
use crate::command::Command;
use crate::enums::*;
use crate::limits::MAX_TEXTURE_UNITS;
use crate::primitive::{Batch, VertexAttribs};

mod replay;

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

#[cfg(test)]
impl PrimRun {
    /// Whether the run is replayed through its distinct vertices.
    pub(crate) fn is_shared(&self) -> bool {
        self.shared.is_some()
    }
}
