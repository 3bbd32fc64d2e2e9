//! Shared vertices of a pre-batched display-list run (spec 5.4 allows any storage that
//! executes the same): a mesh compiled as independent points, lines or triangles names most
//! of its vertices several times (a closed triangle mesh about six times). At glEndList the
//! run's distinct vertices are found once, and the run is replayed as those vertices plus
//! indices, like glDrawElements, so each is transformed and lit once per call instead of
//! once per use. Mesa's display-list compiler merges identical vertices the same way.
//!
//! Exactness: two vertices are merged only when their positions and every attribute the run
//! sets are bitwise equal, and only in runs where each attribute is either set before the
//! first vertex or never set (then every vertex takes the same current value at replay).
//! The primitives, their order and their vertices are exactly those of the commands; only
//! independent primitives qualify (GL_QUADS of DrawElements split differently).

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use crate::enums::*;
use crate::raster::MAX_TEXTURE_UNITS;
use crate::vertex::{Batch, VertexAttribs};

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
        || !(MIN_VERTICES..=1 << 24).contains(&n)
    {
        return None;
    }
    if set_first.iter().zip(never).any(|(&s, &nv)| !s && !nv) {
        return None;
    }
    let mut seen: HashMap<Key, u32, BuildHasherDefault<WordHasher>> = HashMap::default();
    let mut first = Vec::new();
    let mut idx = Vec::with_capacity(n);
    for i in 0..n {
        let a = attribs(batch, i);
        let key = key(batch.obj[i], &a);
        let next = first.len() as u32;
        let k = *seen.entry(key).or_insert(next);
        if k == next {
            first.push(i);
        }
        idx.push(k);
    }
    if first.len() * 4 > n * 3 {
        return None;
    }
    let mut out = Batch::default();
    for &i in &first {
        if !out.push(batch.obj[i], &attribs(batch, i)) {
            return None;
        }
    }
    Some(Shared { batch: out, idx })
}

/// Vertex `i`'s attributes as the run's columns hold them.
fn attribs(b: &Batch, i: usize) -> VertexAttribs {
    VertexAttribs {
        color: b.color.get(i),
        secondary: b.secondary.get(i),
        normal: b.normal.get(i),
        tex: std::array::from_fn(|u| b.tex[u].get(i)),
        fog: b.fog.get(i),
        edge: b.edge.get(i),
    }
}

/// Words of a vertex key: position, colour, secondary colour, normal, texture
/// coordinates, fog coordinate, edge flag.
const KEY: usize = 17 + 4 * MAX_TEXTURE_UNITS;
type Key = [u32; KEY];

/// The bits that make two vertices the same vertex.
fn key(obj: [f32; 4], a: &VertexAttribs) -> Key {
    let mut k = [0; KEY];
    let put = |k: &mut [u32], v: &[f32]| {
        for (w, x) in k.iter_mut().zip(v) {
            *w = x.to_bits();
        }
    };
    put(&mut k[0..4], &obj);
    put(&mut k[4..8], &a.color);
    put(&mut k[8..12], &a.secondary);
    put(&mut k[12..15], &a.normal);
    for (u, t) in a.tex.iter().enumerate() {
        put(&mut k[15 + 4 * u..19 + 4 * u], t);
    }
    k[KEY - 2] = a.fog.to_bits();
    k[KEY - 1] = a.edge as u32;
    k
}

/// A fast hash for the keys (which the program chose, but only it pays for collisions):
/// 64-bit words folded by multiply and rotate, as rustc's FxHasher does, then mixed.
#[derive(Default)]
struct WordHasher(u64);

impl Hasher for WordHasher {
    fn write(&mut self, bytes: &[u8]) {
        let mut chunks = bytes.chunks_exact(8);
        for c in &mut chunks {
            let mut w = [0; 8];
            w.copy_from_slice(c);
            self.add(u64::from_le_bytes(w));
        }
        for &b in chunks.remainder() {
            self.add(b as u64);
        }
    }
    fn finish(&self) -> u64 {
        // MurmurHash3's finalizer: the table uses the low bits, which the folding leaves weak.
        let mut h = self.0;
        h ^= h >> 33;
        h = h.wrapping_mul(0xff51_afd7_ed55_8ccd);
        h ^= h >> 33;
        h = h.wrapping_mul(0xc4ce_b9fe_1a85_ec53);
        h ^ (h >> 33)
    }
}

impl WordHasher {
    #[inline]
    fn add(&mut self, w: u64) {
        self.0 = (self.0.rotate_left(5) ^ w).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
}
