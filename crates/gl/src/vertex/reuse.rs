//! Shared vertices of a batch (spec 2.6: only the vertices and their order define the
//! primitives, so any evaluation that gives each vertex the same result is allowed). A mesh
//! drawn as independent triangles names most of its vertices several times (a closed
//! triangle mesh about six times, a grid row of triangles three times within one batch): its
//! batch is drawn as its distinct vertices plus indices, like glDrawElements, so each
//! distinct vertex is transformed, lit and converted to a raster vertex once per batch
//! instead of once per use. This is the post-transform vertex cache of hardware
//! implementations. `Distinct` finds the distinct vertices for both users: `Reuse` here, for
//! immediate-mode batches between glBegin and glEnd, and `lists::dedup`, for display-list
//! runs at compile time (each with its own policy of which batches to try).
//!
//! Exactness: two vertices are merged only when their positions and every per-vertex column
//! of the batch are bitwise equal (a shared column is the same for all vertices), every
//! vertex stage is a function of exactly those values and the state, and the primitives,
//! their order and their provoking vertices are unchanged. Batches with colours lit at their
//! glVertex (glMaterial inside Begin/End) are drawn as they are. Distinct vertices are
//! numbered in the order of their first use, so the result does not depend on the hashing.
//!
//! Cost: one hash and one probe of an open-addressed table per vertex. Immediate-mode
//! batches with few repeats (strips drawn as triangles, particle systems) would pay it for
//! nothing, so after a batch with more than three distinct vertices in four the next `SKIP`
//! batches are drawn as they are.

use crate::limits::MAX_TEXTURE_UNITS;
use crate::primitive::batch::{Batch, COLOR, EDGE, FOG, NORMAL, SECONDARY, TEX0};

/// Batches drawn as they are after one with too few repeats.
const SKIP: u32 = 15;
/// Batches shorter than this are drawn as they are.
const MIN_VERTICES: usize = 12;
/// The most vertices `Distinct` takes (its table holds 24-bit vertex numbers).
pub(crate) const MAX_VERTICES: usize = 1 << 24;
/// Bits of a vertex number in a table slot.
const NUM_BITS: u32 = 24;
const NUM_MASK: u64 = (1 << NUM_BITS) - 1;

/// The table and the shared batch, kept across batches so steady-state drawing does not
/// allocate.
#[derive(Debug, Default)]
pub(crate) struct Reuse {
    distinct: Distinct,
    /// The distinct vertices of the last shared batch.
    pub(crate) batch: Batch,
    /// The index among them of every vertex of the last shared batch.
    pub(crate) idx: Vec<u32>,
    /// Batches left to draw as they are.
    skip: u32,
    /// Disables sharing (tests compare both ways).
    #[cfg(test)]
    pub(crate) off: bool,
}

impl Reuse {
    /// Finds `b`'s distinct vertices into `self.batch` and `self.idx`; false when `b` is to
    /// be drawn as it is (too short, lit at glVertex, few repeats, or out of memory).
    pub(crate) fn share(&mut self, b: &Batch) -> bool {
        #[cfg(test)]
        if self.off {
            return false;
        }
        let n = b.len();
        if n < MIN_VERTICES || !b.lit.is_empty() || n >= 1 << 16 {
            return false;
        }
        if self.skip > 0 {
            self.skip -= 1;
            return false;
        }
        if !self.distinct.find(b, &mut self.idx) {
            self.skip = SKIP;
            return false;
        }
        self.batch.gather(b, &self.distinct.first)
    }
}

/// Finds the distinct vertices of batches: an open-addressed table kept between calls.
#[derive(Debug, Default)]
pub(crate) struct Distinct {
    /// `stamp << 48 | first use << 24 | distinct index`, valid when the stamp is `stamp`.
    slots: Vec<u64>,
    stamp: u16,
    /// The batch vertex where each distinct vertex first occurs.
    pub(crate) first: Vec<u32>,
}

impl Distinct {
    /// Finds the distinct vertices of `b` (at most `MAX_VERTICES`, none lit at glVertex):
    /// `first` gets the vertex where each first occurs, `idx` every vertex's index among
    /// them. False when more than three vertices in four are distinct (sharing would save
    /// too little) or memory is exhausted.
    pub(crate) fn find(&mut self, b: &Batch, idx: &mut Vec<u32>) -> bool {
        let n = b.len();
        debug_assert!(n <= MAX_VERTICES && b.lit.is_empty());
        let m = b.varying_columns();
        let obj = &b.obj[..n];
        let same_obj = |i: usize, j: usize| same(&obj[i], &obj[j]);
        let found = if m == 0 {
            self.find_by(obj, idx, same_obj)
        } else if m == NORMAL {
            let nv = &b.normal.per_vertex[..n];
            self.find_by(obj, idx, |i, j| same_obj(i, j) & same(&nv[i], &nv[j]))
        } else if m == COLOR {
            let cv = &b.color.per_vertex[..n];
            self.find_by(obj, idx, |i, j| same_obj(i, j) & same(&cv[i], &cv[j]))
        } else {
            self.find_by(obj, idx, |i, j| same_obj(i, j) && same_all(b, m, i, j))
        };
        found && self.first.len() * 4 <= n * 3
    }

    /// Fills `first` and `idx` for the vertices at `obj` (hashed by position), where
    /// vertices `j` and `i` are the same when `same(j, i)`; false when memory is exhausted.
    #[inline(always)]
    fn find_by(
        &mut self,
        obj: &[[f32; 4]],
        idx: &mut Vec<u32>,
        same: impl Fn(usize, usize) -> bool,
    ) -> bool {
        let n = obj.len();
        let bits = (2 * n).next_power_of_two().trailing_zeros().max(10);
        let size = 1usize << bits;
        if self.slots.len() != size {
            self.slots.clear();
            if self.slots.try_reserve(size).is_err() {
                return false;
            }
            self.slots.resize(size, 0);
            self.stamp = 0;
        }
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.slots.fill(0);
            self.stamp = 1;
        }
        for v in [&mut self.first, idx] {
            v.clear();
            if v.try_reserve(n).is_err() {
                return false;
            }
            v.resize(n, 0);
        }
        let (first, idx) = (&mut self.first[..n], &mut idx[..n]);
        let slots = &mut self.slots[..size];
        let stamp = self.stamp;
        let (mask, shift) = (size - 1, 64 - bits);
        let mut count = 0;
        for (i, o) in obj.iter().enumerate() {
            let mut s = (hash(o) >> shift) as usize;
            idx[i] = loop {
                let e = slots[s & mask];
                if (e >> 48) as u16 != stamp {
                    slots[s & mask] = (stamp as u64) << 48 | (i as u64) << NUM_BITS | count as u64;
                    first[count] = i as u32;
                    count += 1;
                    break count as u32 - 1;
                }
                if same((e >> NUM_BITS & NUM_MASK) as usize, i) {
                    break (e & NUM_MASK) as u32;
                }
                s += 1;
            };
        }
        self.first.truncate(count);
        true
    }
}

/// Whether vertices `i` and `j` have the same values in the per-vertex columns `m`.
fn same_all(b: &Batch, m: u32, i: usize, j: usize) -> bool {
    let col = |bit: u32, eq: &dyn Fn() -> bool| m & bit == 0 || eq();
    let tex = (0..MAX_TEXTURE_UNITS).all(|u| {
        let t = &b.tex[u].per_vertex;
        col(TEX0 << u, &|| same(&t[i], &t[j]))
    });
    tex && col(COLOR, &|| {
        same(&b.color.per_vertex[i], &b.color.per_vertex[j])
    }) && col(SECONDARY, &|| {
        same(&b.secondary.per_vertex[i], &b.secondary.per_vertex[j])
    }) && col(NORMAL, &|| {
        same(&b.normal.per_vertex[i], &b.normal.per_vertex[j])
    }) && col(FOG, &|| {
        same(&[b.fog.per_vertex[i]], &[b.fog.per_vertex[j]])
    }) && col(EDGE, &|| b.edge.per_vertex[i] == b.edge.per_vertex[j])
}

/// The table position of a position's bits: its two halves multiplied by odd constants
/// (independent multiplications), the top bits taken (the best mixed).
#[inline(always)]
fn hash(o: &[f32; 4]) -> u64 {
    let w = o.map(|x| x.to_bits() as u64);
    let (lo, hi) = (w[0] | w[1] << 32, w[2] | w[3] << 32);
    lo.wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ hi.rotate_left(29).wrapping_mul(0xc2b2_ae3d_27d4_eb4f)
}

/// Bitwise equality as a fold (an array `==` can compile to a `bcmp` call).
#[inline(always)]
fn same<const N: usize>(a: &[f32; N], b: &[f32; N]) -> bool {
    a.iter()
        .zip(b)
        .fold(0, |acc, (x, y)| acc | (x.to_bits() ^ y.to_bits()))
        == 0
}
