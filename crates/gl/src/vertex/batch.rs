//! The immediate-mode batch (spec 2.6-2.7): a structure of arrays that glVertex appends to,
//! one entry per vertex with the current values at the time of the call. Kept across
//! Begin/End pairs so steady-state drawing does not allocate.

use crate::raster::MAX_TEXTURE_UNITS;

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

/// Vertices of the current Begin/End pair, one array per attribute.
#[derive(Clone, Debug, Default)]
pub struct Batch {
    pub(crate) obj: Vec<[f32; 4]>,
    pub(crate) color: Vec<[f32; 4]>,
    pub(crate) secondary: Vec<[f32; 4]>,
    pub(crate) normal: Vec<[f32; 3]>,
    pub(crate) tex: Vec<[[f32; 4]; MAX_TEXTURE_UNITS]>,
    pub(crate) fog: Vec<f32>,
    pub(crate) edge: Vec<bool>,
}

impl Batch {
    pub(crate) fn len(&self) -> usize {
        self.obj.len()
    }

    pub(crate) fn clear(&mut self) {
        self.obj.clear();
        self.color.clear();
        self.secondary.clear();
        self.normal.clear();
        self.tex.clear();
        self.fog.clear();
        self.edge.clear();
    }

    /// Makes room for one more vertex; false when memory is exhausted.
    pub(crate) fn reserve_one(&mut self) -> bool {
        if self.obj.len() < self.obj.capacity() {
            return true;
        }
        let n = self.obj.len().max(64);
        self.obj.try_reserve(n).is_ok()
            && self.color.try_reserve(n).is_ok()
            && self.secondary.try_reserve(n).is_ok()
            && self.normal.try_reserve(n).is_ok()
            && self.tex.try_reserve(n).is_ok()
            && self.fog.try_reserve(n).is_ok()
            && self.edge.try_reserve(n).is_ok()
    }

    /// Appends a vertex at object coordinates `v` with attributes `a`.
    #[inline]
    pub(crate) fn push(&mut self, v: [f32; 4], a: &VertexAttribs) {
        self.obj.push(v);
        self.color.push(a.color);
        self.secondary.push(a.secondary);
        self.normal.push(a.normal);
        self.tex.push(a.tex);
        self.fog.push(a.fog);
        self.edge.push(a.edge);
    }

    /// Keeps only the vertices at `keep` (in that order), e.g. the last two of a strip.
    pub(crate) fn keep(&mut self, keep: &[usize]) {
        fn k<T: Copy>(v: &mut Vec<T>, keep: &[usize]) {
            for (dst, &src) in keep.iter().enumerate() {
                v[dst] = v[src];
            }
            v.truncate(keep.len());
        }
        k(&mut self.obj, keep);
        k(&mut self.color, keep);
        k(&mut self.secondary, keep);
        k(&mut self.normal, keep);
        k(&mut self.tex, keep);
        k(&mut self.fog, keep);
        k(&mut self.edge, keep);
    }
}
