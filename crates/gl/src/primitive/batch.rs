//! The immediate-mode batch (spec 2.6-2.7): a structure of arrays that glVertex appends to,
//! one entry per vertex with the current values at the time of the call. Kept across
//! Begin/End pairs so steady-state drawing does not allocate.
//!
//! Why columns: most programs change one or two current values per vertex (typically the
//! colour or the normal) and leave the others alone for a whole Begin/End pair. Each
//! attribute is therefore a [`Column`] that holds a single value while every vertex of the
//! batch shares it and becomes one value per vertex only once a vertex differs. The
//! attribute commands mark their column `stale` (the current value may now differ from the
//! column's); a vertex compares only stale shared columns with the current values, so
//! appending a vertex costs the position plus the attributes that actually vary.
//!
//! The vertex stage fills batches (and display lists and vertex arrays make them); the
//! primitive stage consumes them, so the type lives here, below `vertex`.

use crate::limits::MAX_TEXTURE_UNITS;
use crate::state::CurrentState;

/// The current values each vertex carries (spec 2.7).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct VertexAttribs {
    pub color: [f32; 4],
    pub secondary: [f32; 4],
    pub normal: [f32; 3],
    pub tex: [[f32; 4]; MAX_TEXTURE_UNITS],
    pub fog: f32,
    pub edge: bool,
}

impl Default for VertexAttribs {
    /// The initial current values (spec 2.7, table 6.5).
    fn default() -> Self {
        VertexAttribs {
            color: [1.0; 4],
            secondary: [0.0, 0.0, 0.0, 1.0],
            normal: [0.0, 0.0, 1.0],
            tex: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
            fog: 0.0,
            edge: true,
        }
    }
}

/// Column bits (for [`Batch::stale`]).
pub(crate) const COLOR: u32 = 1;
pub(crate) const SECONDARY: u32 = 1 << 1;
pub(crate) const NORMAL: u32 = 1 << 2;
pub(crate) const FOG: u32 = 1 << 3;
pub(crate) const EDGE: u32 = 1 << 4;
/// Texture unit `u`'s column is `TEX0 << u`.
pub(crate) const TEX0: u32 = 1 << 5;
pub(crate) const ALL: u32 = (TEX0 << MAX_TEXTURE_UNITS) - 1;

/// Where a vertex's attributes come from: the context's current values (glVertex) or an
/// assembled set (arrays, display lists).
pub(crate) trait AttribSource {
    fn color(&self) -> [f32; 4];
    fn secondary(&self) -> [f32; 4];
    fn normal(&self) -> [f32; 3];
    fn tex(&self, unit: usize) -> [f32; 4];
    fn fog(&self) -> f32;
    fn edge(&self) -> bool;
}

/// `AttribSource` for a struct that holds the attributes in fields, named in the trait's
/// order (colour, secondary colour, normal, texture coordinates per unit, fog coordinate,
/// edge flag).
macro_rules! attribs_in_fields {
    ($t:ty: $color:ident, $secondary:ident, $normal:ident, $tex:ident, $fog:ident, $edge:ident) => {
        impl AttribSource for $t {
            #[inline(always)]
            fn color(&self) -> [f32; 4] {
                self.$color
            }
            #[inline(always)]
            fn secondary(&self) -> [f32; 4] {
                self.$secondary
            }
            #[inline(always)]
            fn normal(&self) -> [f32; 3] {
                self.$normal
            }
            #[inline(always)]
            fn tex(&self, unit: usize) -> [f32; 4] {
                self.$tex[unit]
            }
            #[inline(always)]
            fn fog(&self) -> f32 {
                self.$fog
            }
            #[inline(always)]
            fn edge(&self) -> bool {
                self.$edge
            }
        }
    };
}

attribs_in_fields!(VertexAttribs: color, secondary, normal, tex, fog, edge);
attribs_in_fields!(CurrentState: color, secondary_color, normal, tex_coords, fog_coord, edge_flag);

/// Bitwise equality (so that -0.0 and 0.0, or two NaNs, are told apart exactly as stored).
pub(crate) trait Same: Copy {
    fn same(&self, other: &Self) -> bool;
}

impl<const N: usize> Same for [f32; N] {
    #[inline(always)]
    fn same(&self, other: &Self) -> bool {
        self.iter()
            .zip(other)
            .all(|(a, b)| a.to_bits() == b.to_bits())
    }
}

impl Same for f32 {
    #[inline(always)]
    fn same(&self, other: &Self) -> bool {
        self.to_bits() == other.to_bits()
    }
}

impl Same for bool {
    #[inline(always)]
    fn same(&self, other: &Self) -> bool {
        self == other
    }
}

/// One attribute of the batch: a value every vertex shares, or one value per vertex.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Column<T> {
    /// Every vertex's value while the column is shared.
    pub(crate) value: T,
    /// One value per vertex (as many as the batch has vertices) once the column varies.
    pub(crate) per_vertex: Vec<T>,
    pub(crate) varying: bool,
}

impl<T: Same> Column<T> {
    /// A shared column of `value`.
    pub(crate) fn shared(value: T) -> Self {
        Column {
            value,
            per_vertex: Vec::new(),
            varying: false,
        }
    }

    /// The value of vertex `i`.
    #[inline(always)]
    pub(crate) fn get(&self, i: usize) -> T {
        if self.varying {
            self.per_vertex[i]
        } else {
            self.value
        }
    }

    /// Vertex `n` (the batch holds `n` already) and later ones have `x`: switches to one
    /// value per vertex if `x` differs from the shared value. False when memory is exhausted.
    #[inline]
    fn absorb(&mut self, x: T, n: usize, cap: usize) -> bool {
        if self.varying {
            return true;
        }
        if n == 0 {
            self.value = x;
            return true;
        }
        if self.value.same(&x) {
            return true;
        }
        self.per_vertex.clear();
        if self.per_vertex.try_reserve(cap.max(n + 1)).is_err() {
            return false;
        }
        self.per_vertex.resize(n, self.value);
        self.varying = true;
        true
    }

    /// Switches to one value per vertex (the batch holds `n`) and lets `fill` append more,
    /// up to `cap` in all. False when memory is exhausted.
    pub(crate) fn append_with(
        &mut self,
        n: usize,
        cap: usize,
        fill: impl FnOnce(&mut Vec<T>),
    ) -> bool {
        if !self.varying {
            self.per_vertex.clear();
            if self.per_vertex.try_reserve(cap).is_err() {
                return false;
            }
            self.per_vertex.resize(n, self.value);
            self.varying = true;
        } else if self
            .per_vertex
            .try_reserve(cap.saturating_sub(self.per_vertex.len()))
            .is_err()
        {
            return false;
        }
        fill(&mut self.per_vertex);
        true
    }

    /// Appends vertex `x` (per-vertex columns only; capacity was reserved).
    #[inline(always)]
    fn push(&mut self, x: T) {
        if self.varying {
            self.per_vertex.push(x);
        }
    }

    /// Grows a per-vertex column to hold `cap` vertices.
    fn reserve_to(&mut self, cap: usize) -> bool {
        !self.varying
            || self
                .per_vertex
                .try_reserve(cap.saturating_sub(self.per_vertex.len()))
                .is_ok()
    }

    fn keep(&mut self, keep: &[usize]) {
        if self.varying {
            keep_at(&mut self.per_vertex, keep);
        }
    }

    fn clear(&mut self) {
        self.per_vertex.clear();
    }

    fn reset(&mut self) {
        self.per_vertex.clear();
        self.varying = false;
    }

    /// Appends vertices `lo..hi` of a display-list run after the `n` the batch holds (see
    /// `lists::prebatch`): `cur` for run vertices before `first_set`, `src`'s from there on.
    /// The column stays shared while every value equals its shared one. False when memory is
    /// exhausted.
    pub(crate) fn replay_range(
        &mut self,
        src: &Column<T>,
        (lo, hi): (usize, usize),
        n: usize,
        first_set: usize,
        cur: T,
    ) -> bool {
        let constant = if first_set >= hi {
            Some(cur)
        } else if first_set <= lo && !src.varying {
            Some(src.value)
        } else {
            None
        };
        let cap = n + (hi - lo);
        match constant {
            Some(x) => {
                if !self.absorb(x, n, cap) {
                    return false;
                }
                if self.varying {
                    if self.per_vertex.try_reserve(hi - lo).is_err() {
                        return false;
                    }
                    self.per_vertex.resize(cap, x);
                }
                true
            }
            None => self.append_with(n, cap, |v| {
                v.extend((lo..hi).map(|i| if i < first_set { cur } else { src.get(i) }));
            }),
        }
    }
}

/// Replaces `dst` with `src`'s elements at `at`; false when memory is exhausted.
fn gather_into<T: Copy>(dst: &mut Vec<T>, src: &[T], at: &[u32]) -> bool {
    dst.clear();
    if dst.try_reserve(at.len()).is_err() {
        return false;
    }
    dst.extend(at.iter().map(|&i| src[i as usize]));
    true
}

impl<T: Copy> Column<T> {
    /// `src` with only its values at `at` (in that order).
    fn gather(&mut self, src: &Column<T>, at: &[u32]) -> bool {
        self.value = src.value;
        self.varying = src.varying;
        if src.varying {
            gather_into(&mut self.per_vertex, &src.per_vertex, at)
        } else {
            self.per_vertex.clear();
            true
        }
    }
}

/// Keeps only the elements at `keep` (in that order).
fn keep_at<T: Copy>(v: &mut Vec<T>, keep: &[usize]) {
    for (dst, &src) in keep.iter().enumerate() {
        v[dst] = v[src];
    }
    v.truncate(keep.len());
}

/// Vertices of the current Begin/End pair, one column per attribute.
#[derive(Clone, Debug)]
pub struct Batch {
    pub(crate) obj: Vec<[f32; 4]>,
    pub(crate) color: Column<[f32; 4]>,
    pub(crate) secondary: Column<[f32; 4]>,
    pub(crate) normal: Column<[f32; 3]>,
    pub(crate) tex: [Column<[f32; 4]>; MAX_TEXTURE_UNITS],
    pub(crate) fog: Column<f32>,
    pub(crate) edge: Column<bool>,
    /// Shared columns whose value may differ from the current value (bits `COLOR`, ...):
    /// the attribute commands set their bit, the next vertex compares.
    pub(crate) stale: u32,
    /// Columns with one value per vertex.
    varying: u32,
    /// Lit colours (`[front, back]`, each primary and secondary) of the first `lit.len()`
    /// vertices, when the material changed between Begin and End after they were specified
    /// (spec 2.14.2: each vertex is lit with the material current at its glVertex; see
    /// `primitive::lighting_batch`).
    pub(crate) lit: Vec<[[[f32; 4]; 2]; 2]>,
}

impl Default for Batch {
    fn default() -> Self {
        let a = VertexAttribs::default();
        Batch {
            obj: Vec::new(),
            color: Column::shared(a.color),
            secondary: Column::shared(a.secondary),
            normal: Column::shared(a.normal),
            tex: a.tex.map(Column::shared),
            fog: Column::shared(a.fog),
            edge: Column::shared(a.edge),
            stale: ALL,
            varying: 0,
            lit: Vec::new(),
        }
    }
}

impl Batch {
    pub(crate) fn len(&self) -> usize {
        self.obj.len()
    }

    /// Removes the vertices; the columns keep their values and whether they vary (the
    /// current values they follow are still tracked by `stale`).
    pub(crate) fn clear(&mut self) {
        self.obj.clear();
        self.lit.clear();
        self.for_each_column(|c| c.clear());
    }

    /// Removes the vertices and forgets the columns (at glBegin: outside Begin/End the
    /// current values may have changed in any way).
    pub(crate) fn reset(&mut self) {
        self.obj.clear();
        self.lit.clear();
        self.for_each_column(|c| c.reset());
        self.varying = 0;
        self.stale = ALL;
    }

    /// Runs `f` on every column, as an untyped operation.
    fn for_each_column(&mut self, mut f: impl FnMut(&mut dyn ColumnOps)) {
        f(&mut self.color);
        f(&mut self.secondary);
        f(&mut self.normal);
        for t in &mut self.tex {
            f(t);
        }
        f(&mut self.fog);
        f(&mut self.edge);
    }

    /// Appends a vertex at object coordinates `v` with the attributes of `a` (compared with
    /// every shared column). False when memory is exhausted.
    pub(crate) fn push(&mut self, v: [f32; 4], a: &VertexAttribs) -> bool {
        self.stale = ALL;
        self.push_tracked(v, a)
    }

    /// Appends a vertex at object coordinates `v` with the attributes of `a`, where only the
    /// `stale` columns may differ from `a`. False when memory is exhausted.
    #[inline(always)]
    pub(crate) fn push_tracked(&mut self, v: [f32; 4], a: &impl AttribSource) -> bool {
        if self.obj.len() == self.obj.capacity() && !self.grow() {
            return false;
        }
        if self.stale & !self.varying != 0 && !self.absorb(a) {
            return false;
        }
        self.stale = 0;
        self.obj.push(v);
        if self.varying != 0 {
            self.push_varying(a);
        }
        true
    }

    /// An attribute command changed the current value of the `bits` columns: the shared
    /// ones among them are stale. A column already per vertex is left alone, so that the
    /// command does not write `stale` at all then: a narrow read-modify-write of it (the
    /// compiler makes `|=` of a low bit a byte store) followed by the next vertex's 32-bit
    /// load is a load the processor cannot forward from the store (a stall of a dozen
    /// cycles per vertex in immediate mode).
    #[inline(always)]
    pub(crate) fn mark_stale(&mut self, bits: u32) {
        if bits & !self.varying != 0 {
            self.stale |= bits;
        }
    }

    /// Makes every shared column hold `a`'s value (before vertices are appended column by
    /// column). False when memory is exhausted.
    pub(crate) fn sync(&mut self, a: &impl AttribSource) -> bool {
        self.stale = ALL;
        let ok = self.absorb(a);
        self.stale = 0;
        ok
    }

    /// Makes room for more vertices in the position and per-vertex columns.
    #[cold]
    fn grow(&mut self) -> bool {
        let add = self.obj.len().max(64);
        if self.obj.try_reserve(add).is_err() {
            return false;
        }
        let cap = self.obj.capacity();
        let mut ok = true;
        self.for_each_column(|c| ok &= c.reserve_to_dyn(cap));
        ok
    }

    /// Compares the stale shared columns with `a`, switching those that differ to per-vertex.
    #[inline(never)]
    fn absorb(&mut self, a: &impl AttribSource) -> bool {
        let (n, cap) = (self.obj.len(), self.obj.capacity());
        let s = self.stale & !self.varying;
        let mut ok = true;
        if s & COLOR != 0 {
            ok &= self.color.absorb(a.color(), n, cap);
        }
        if s & SECONDARY != 0 {
            ok &= self.secondary.absorb(a.secondary(), n, cap);
        }
        if s & NORMAL != 0 {
            ok &= self.normal.absorb(a.normal(), n, cap);
        }
        if s & FOG != 0 {
            ok &= self.fog.absorb(a.fog(), n, cap);
        }
        if s & EDGE != 0 {
            ok &= self.edge.absorb(a.edge(), n, cap);
        }
        for (u, t) in self.tex.iter_mut().enumerate() {
            if s & (TEX0 << u) != 0 {
                ok &= t.absorb(a.tex(u), n, cap);
            }
        }
        self.varying = self.varying_mask();
        ok
    }

    /// The bits of the per-vertex columns.
    fn varying_mask(&self) -> u32 {
        let bit = |b: u32, v: bool| if v { b } else { 0 };
        let mut m = bit(COLOR, self.color.varying)
            | bit(SECONDARY, self.secondary.varying)
            | bit(NORMAL, self.normal.varying)
            | bit(FOG, self.fog.varying)
            | bit(EDGE, self.edge.varying);
        for (u, t) in self.tex.iter().enumerate() {
            m |= bit(TEX0 << u, t.varying);
        }
        m
    }

    /// Appends the per-vertex columns' values of a vertex.
    #[inline(always)]
    fn push_varying(&mut self, a: &impl AttribSource) {
        let m = self.varying;
        // The common cases (the colour and/or the normal vary) test two bits.
        if m & COLOR != 0 {
            self.color.push(a.color());
        }
        if m & NORMAL != 0 {
            self.normal.push(a.normal());
        }
        if m & !(COLOR | NORMAL) == 0 {
            return;
        }
        if m & SECONDARY != 0 {
            self.secondary.push(a.secondary());
        }
        if m & FOG != 0 {
            self.fog.push(a.fog());
        }
        if m & EDGE != 0 {
            self.edge.push(a.edge());
        }
        for (u, t) in self.tex.iter_mut().enumerate() {
            if m & (TEX0 << u) != 0 {
                t.push(a.tex(u));
            }
        }
    }

    /// The columns with one value per vertex (bits `COLOR`, ...).
    pub(crate) fn varying_columns(&self) -> u32 {
        self.varying
    }

    /// Makes this batch hold `src`'s vertices at `at` (in that order), with `src`'s shared
    /// values and per-vertex columns (`vertex::reuse`). `src` must not carry lit colours.
    /// False when memory is exhausted.
    pub(crate) fn gather(&mut self, src: &Batch, at: &[u32]) -> bool {
        debug_assert!(src.lit.is_empty());
        let mut ok = gather_into(&mut self.obj, &src.obj, at);
        ok &= self.color.gather(&src.color, at);
        ok &= self.secondary.gather(&src.secondary, at);
        ok &= self.normal.gather(&src.normal, at);
        for (d, s) in self.tex.iter_mut().zip(&src.tex) {
            ok &= d.gather(s, at);
        }
        ok &= self.fog.gather(&src.fog, at);
        ok &= self.edge.gather(&src.edge, at);
        self.lit.clear();
        self.varying = src.varying;
        self.stale = ALL;
        ok
    }

    /// Keeps only the vertices at `keep` (in that order), e.g. the last two of a strip.
    pub(crate) fn keep(&mut self, keep: &[usize]) {
        keep_at(&mut self.obj, keep);
        // `keep` is increasing: the lit vertices kept are again the first ones.
        let lit = keep.iter().take_while(|&&k| k < self.lit.len()).count();
        keep_at(&mut self.lit, &keep[..lit]);
        self.for_each_column(|c| c.keep_dyn(keep));
    }

    /// After columns were replaced wholesale (display-list replay): recomputes which vary
    /// and marks every column stale.
    pub(crate) fn columns_replaced(&mut self) {
        self.varying = self.varying_mask();
        self.stale = ALL;
    }
}

/// The column operations that do not depend on the value type.
trait ColumnOps {
    fn clear(&mut self);
    fn reset(&mut self);
    fn reserve_to_dyn(&mut self, cap: usize) -> bool;
    fn keep_dyn(&mut self, keep: &[usize]);
}

impl<T: Same> ColumnOps for Column<T> {
    fn clear(&mut self) {
        Column::clear(self)
    }
    fn reset(&mut self) {
        Column::reset(self)
    }
    fn reserve_to_dyn(&mut self, cap: usize) -> bool {
        self.reserve_to(cap)
    }
    fn keep_dyn(&mut self, keep: &[usize]) {
        self.keep(keep)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn attribs(color: [f32; 4]) -> VertexAttribs {
        VertexAttribs {
            color,
            ..VertexAttribs::default()
        }
    }

    /// A column stays shared while its value does not change and holds one value per vertex
    /// from the first vertex that differs; `keep`, `clear` and `reset` keep it consistent.
    #[test]
    fn columns_share_until_a_value_differs() {
        let (red, green) = ([1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0]);
        let mut b = Batch::default();
        for _ in 0..3 {
            assert!(b.push_tracked([0.0; 4], &attribs(red)));
        }
        assert!(!b.color.varying);
        b.stale |= COLOR;
        assert!(b.push_tracked([1.0; 4], &attribs(green)));
        assert!(b.color.varying && !b.normal.varying);
        let colors: Vec<_> = (0..4).map(|i| b.color.get(i)).collect();
        assert_eq!(colors, [red, red, red, green]);
        assert_eq!(b.normal.get(3), [0.0, 0.0, 1.0]);
        b.keep(&[1, 3]);
        assert_eq!((b.len(), b.color.get(0), b.color.get(1)), (2, red, green));
        b.clear();
        assert!(b.color.varying && b.len() == 0);
        b.reset();
        assert!(!b.color.varying && b.stale == ALL);
        // -0.0 is not 0.0: the column records what was specified.
        let mut neg = attribs(red);
        neg.tex[2][1] = -0.0;
        assert!(b.push([0.0, 0.0, 0.0, 1.0], &attribs(red)));
        assert!(b.push([0.0; 4], &neg));
        assert!(b.tex[2].varying && b.tex[2].get(1)[1].is_sign_negative());
    }
}
