//! Shared vertices of a pre-batched display-list run (spec 5.4 allows any storage that
//! executes the same): a mesh compiled as independent points, lines or triangles names most
//! of its vertices several times (a closed triangle mesh about six times). At glEndList the
//! run's distinct vertices are found once (`vertex::Distinct`, the same search immediate
//! mode's `vertex::reuse` makes per batch), and the run is replayed as those vertices plus
//! indices, like glDrawElements, so each is transformed and lit once per call instead of
//! once per use. Mesa's display-list compiler merges identical vertices the same way.
//!
//! Exactness: two vertices are merged only when their positions and every attribute the run
//! sets are bitwise equal, and only in runs where each attribute is either set before the
//! first vertex or never set (then every vertex takes the same current value at replay).
//! The primitives, their order and their vertices are exactly those of the commands; only
//! independent primitives qualify (GL_QUADS of DrawElements split differently).

use crate::enums::*;
use crate::primitive::Batch;
use crate::vertex::{Distinct, DISTINCT_MAX_VERTICES};

/// A run's distinct vertices and the index of each vertex of the run among them.
#[derive(Clone, Debug)]
pub(crate) struct Shared {
    pub(crate) batch: Batch,
    pub(crate) idx: Vec<u32>,
}

/// Runs shorter than this are replayed as they are (merging saves too little).
const MIN_VERTICES: usize = 48;

/// The shared form of run `batch` of mode `mode`, when it qualifies (see the module docs)
/// and has at most three distinct vertices for every four. `set_first[k]` is whether
/// attribute slot `k` (prebatch's order) is set before the first vertex, `never[k]` whether
/// it is never set.
pub(crate) fn share(
    mode: u32,
    batch: &Batch,
    set_first: &[bool],
    never: &[bool],
) -> Option<Shared> {
    let n = batch.len();
    if !matches!(mode, GL_POINTS | GL_LINES | GL_TRIANGLES)
        || !(MIN_VERTICES..=DISTINCT_MAX_VERTICES).contains(&n)
    {
        return None;
    }
    if set_first.iter().zip(never).any(|(&s, &nv)| !s && !nv) {
        return None;
    }
    let mut distinct = Distinct::default();
    let mut idx = Vec::new();
    if !distinct.find(batch, &mut idx) {
        return None;
    }
    let mut out = Batch::default();
    out.gather(batch, &distinct.first)
        .then_some(Shared { batch: out, idx })
}
