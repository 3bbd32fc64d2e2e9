//! Vertex arrays (spec 2.8): ArrayElement, DrawArrays and DrawElements decode each enabled
//! array, of any size and type, from the client memory copied by the C ABI (`ClientArrays`,
//! blocks starting at element `first`) or from a buffer object's data (spec 2.9). Colours
//! and normals of integer types are normalized as table 2.9 says; other arrays are not.

use super::BATCH_CAP;
use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::limits::MAX_TEXTURE_UNITS;
use crate::locks::read;
use crate::objects::Buffers;
use crate::primitive::batch::{ALL, COLOR, EDGE, FOG, NORMAL, SECONDARY, TEX0};
use crate::primitive::VertexAttribs;
use crate::state::arrays::type_size;
use crate::state::{ArrayPointer, ArrayState};
use crate::types::{ArrayKind, ClientArrays};

use std::ops::Range;

use super::Batch;

/// Indices per piece of a long DrawElements of independent primitives (a multiple of 2 and
/// 3; `draw_elements_indexed`): 2048 triangles, a scene's worth (`raster::SCENE_TRIS`).
const ELEMENT_PIECE: usize = 6144;

/// One enabled array: its bytes and where element `i` lives in them.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Source<'a> {
    bytes: &'a [u8],
    /// Byte offset of element 0 (may be "negative" for client blocks starting at `first`:
    /// then `first_elem` is subtracted instead).
    offset: usize,
    first_elem: u32,
    stride: usize,
    size: usize,
    ty: u32,
    normalize: bool,
}

/// Table 2.9: integer colour/normal components mapped to [-1,1] or [0,1].
#[inline]
fn component(b: &[u8], ty: u32, normalize: bool) -> f32 {
    match ty {
        GL_FLOAT => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
        GL_DOUBLE => f64::from_ne_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]]) as f32,
        GL_UNSIGNED_BYTE => {
            let v = b[0] as f32;
            if normalize {
                v / 255.0
            } else {
                v
            }
        }
        GL_BYTE => {
            let v = b[0] as i8 as f32;
            if normalize {
                (2.0 * v + 1.0) / 255.0
            } else {
                v
            }
        }
        GL_UNSIGNED_SHORT => {
            let v = u16::from_ne_bytes([b[0], b[1]]) as f32;
            if normalize {
                v / 65535.0
            } else {
                v
            }
        }
        GL_SHORT => {
            let v = i16::from_ne_bytes([b[0], b[1]]) as f32;
            if normalize {
                (2.0 * v + 1.0) / 65535.0
            } else {
                v
            }
        }
        GL_UNSIGNED_INT => {
            let v = u32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as f64;
            if normalize {
                (v / 4_294_967_295.0) as f32
            } else {
                v as f32
            }
        }
        GL_INT => {
            let v = i32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as f64;
            if normalize {
                ((2.0 * v + 1.0) / 4_294_967_295.0) as f32
            } else {
                v as f32
            }
        }
        _ => 0.0,
    }
}

impl Source<'_> {
    /// One past the last element index with data.
    pub(crate) fn end(&self) -> u64 {
        let elem = (self.size * type_size(self.ty)) as u64;
        let avail = (self.bytes.len() as u64).saturating_sub(self.offset as u64);
        if avail < elem {
            return self.first_elem as u64;
        }
        let n = if self.stride == 0 {
            u32::MAX as u64
        } else {
            (avail - elem) / self.stride as u64 + 1
        };
        self.first_elem as u64 + n
    }

    /// Element `i` with missing components from `default`; None when out of the data.
    #[inline]
    pub(crate) fn get(&self, i: u32, default: [f32; 4]) -> Option<[f32; 4]> {
        let rel = i.checked_sub(self.first_elem)? as usize;
        let start = self.offset.checked_add(rel.checked_mul(self.stride)?)?;
        let cs = type_size(self.ty);
        let len = self.size * cs;
        let e = self.bytes.get(start..start.checked_add(len)?)?;
        let mut out = default;
        for (k, o) in out.iter_mut().enumerate().take(self.size.min(4)) {
            *o = component(&e[k * cs..], self.ty, self.normalize);
        }
        Some(out)
    }
}

impl Source<'_> {
    /// Calls `out` with elements `lo..hi` in order (every one within the data: `hi <=
    /// self.end()`), missing components from `default`: one loop per component type.
    #[inline]
    fn decode_range(&self, lo: u32, hi: u32, default: [f32; 4], mut out: impl FnMut([f32; 4])) {
        let cs = type_size(self.ty);
        let size = self.size.min(4);
        let len = self.size * cs;
        let start = self.offset + (lo - self.first_elem) as usize * self.stride;
        let elems = (0..(hi - lo) as usize).map(|k| &self.bytes[start + k * self.stride..][..len]);
        match (self.ty, self.normalize) {
            (GL_FLOAT, _) => {
                for e in elems {
                    let mut o = default;
                    for (o, b) in o.iter_mut().zip(e.chunks_exact(4)) {
                        *o = f32::from_ne_bytes([b[0], b[1], b[2], b[3]]);
                    }
                    out(o);
                }
            }
            (GL_UNSIGNED_BYTE, true) => {
                for e in elems {
                    let mut o = default;
                    for (o, &b) in o.iter_mut().zip(e) {
                        *o = b as f32 / 255.0;
                    }
                    out(o);
                }
            }
            (ty, normalize) => {
                for e in elems {
                    let mut o = default;
                    for (c, o) in o.iter_mut().enumerate().take(size) {
                        *o = component(&e[c * cs..], ty, normalize);
                    }
                    out(o);
                }
            }
        }
    }
}

/// The enabled arrays of a draw call.
#[derive(Clone, Debug, Default)]
pub(crate) struct Fetcher<'a> {
    vertex: Option<Source<'a>>,
    normal: Option<Source<'a>>,
    color: Option<Source<'a>>,
    secondary: Option<Source<'a>>,
    index: Option<Source<'a>>,
    fog: Option<Source<'a>>,
    edge: Option<Source<'a>>,
    tex: [Option<Source<'a>>; MAX_TEXTURE_UNITS],
}

impl Fetcher<'_> {
    /// The batch columns (`batch::COLOR`, ...) that the enabled arrays set.
    pub(crate) fn columns(&self) -> u32 {
        let bit = |b: u32, s: &Option<Source>| if s.is_some() { b } else { 0 };
        let mut m = bit(COLOR, &self.color)
            | bit(SECONDARY, &self.secondary)
            | bit(NORMAL, &self.normal)
            | bit(FOG, &self.fog)
            | bit(EDGE, &self.edge);
        for (u, t) in self.tex.iter().enumerate() {
            m |= bit(TEX0 << u, t);
        }
        m
    }

    /// One past the last element index the vertex array has data for (0 when disabled).
    pub(crate) fn vertex_end(&self) -> u64 {
        self.vertex.as_ref().map_or(0, Source::end)
    }

    /// True when every enabled array holds the elements `lo..hi`.
    fn covers(&self, lo: u32, hi: u32) -> bool {
        let fixed = [
            &self.vertex,
            &self.normal,
            &self.color,
            &self.secondary,
            &self.index,
            &self.fog,
            &self.edge,
        ];
        fixed
            .into_iter()
            .chain(&self.tex)
            .flatten()
            .all(|s| s.first_elem <= lo && s.end() >= hi as u64)
    }

    /// Appends elements `lo..hi` to the batch, one array at a time (the caller checked
    /// `covers`); the disabled arrays' columns keep their shared values. False when
    /// memory is exhausted.
    fn append_range(&self, b: &mut Batch, lo: u32, hi: u32) -> bool {
        let Some(vertex) = &self.vertex else {
            return true;
        };
        let add = (hi - lo) as usize;
        let n = b.len();
        if b.obj.try_reserve(add).is_err() {
            return false;
        }
        let cap = n + add;
        vertex.decode_range(lo, hi, [0.0, 0.0, 0.0, 1.0], |v| b.obj.push(v));
        let unit = [0.0, 0.0, 0.0, 1.0];
        let mut ok = true;
        let mut fill = |src: &Option<Source>, col: &mut dyn FnMut(&Source) -> bool| {
            if let Some(s) = src {
                ok &= col(s);
            }
        };
        fill(&self.color, &mut |s| {
            b.color.append_with(n, cap, |out| {
                s.decode_range(lo, hi, unit, |c| out.push(c));
            })
        });
        fill(&self.secondary, &mut |s| {
            b.secondary.append_with(n, cap, |out| {
                s.decode_range(lo, hi, unit, |c| out.push([c[0], c[1], c[2], 1.0]));
            })
        });
        fill(&self.normal, &mut |s| {
            b.normal.append_with(n, cap, |out| {
                s.decode_range(lo, hi, unit, |c| out.push([c[0], c[1], c[2]]));
            })
        });
        fill(&self.fog, &mut |s| {
            b.fog.append_with(n, cap, |out| {
                s.decode_range(lo, hi, [0.0; 4], |c| out.push(c[0]));
            })
        });
        fill(&self.edge, &mut |s| {
            b.edge.append_with(n, cap, |out| {
                s.decode_range(lo, hi, [0.0; 4], |c| out.push(c[0] != 0.0));
            })
        });
        for (u, src) in self.tex.iter().enumerate() {
            fill(src, &mut |s| {
                b.tex[u].append_with(n, cap, |out| {
                    s.decode_range(lo, hi, unit, |c| out.push(c));
                })
            });
        }
        b.columns_replaced();
        ok
    }

    /// Applies element `i` of every enabled array to `a` (spec 2.8: like the gl* commands);
    /// returns the vertex, if the vertex array is enabled, and the colour index.
    #[inline]
    pub(crate) fn element(
        &self,
        i: u32,
        a: &mut VertexAttribs,
        index: &mut f32,
    ) -> Option<[f32; 4]> {
        if let Some(s) = &self.normal {
            if let Some(n) = s.get(i, [0.0, 0.0, 0.0, 1.0]) {
                a.normal = [n[0], n[1], n[2]];
            }
        }
        if let Some(s) = &self.color {
            if let Some(c) = s.get(i, [0.0, 0.0, 0.0, 1.0]) {
                a.color = c;
            }
        }
        if let Some(s) = &self.secondary {
            if let Some(c) = s.get(i, [0.0, 0.0, 0.0, 1.0]) {
                a.secondary = [c[0], c[1], c[2], 1.0];
            }
        }
        if let Some(s) = &self.index {
            if let Some(c) = s.get(i, [0.0; 4]) {
                *index = c[0];
            }
        }
        if let Some(s) = &self.fog {
            if let Some(c) = s.get(i, [0.0; 4]) {
                a.fog = c[0];
            }
        }
        if let Some(s) = &self.edge {
            if let Some(c) = s.get(i, [0.0; 4]) {
                a.edge = c[0] != 0.0;
            }
        }
        for (u, s) in self.tex.iter().enumerate() {
            if let Some(s) = s {
                if let Some(t) = s.get(i, [0.0, 0.0, 0.0, 1.0]) {
                    a.tex[u] = t;
                }
            }
        }
        self.vertex.as_ref()?.get(i, [0.0, 0.0, 0.0, 1.0])
    }
}

/// The source of one enabled array: the block the command holds for it (client memory, or
/// any array of a display list's compiled draw), else the buffer object its pointer named.
/// Disabled arrays, and with a `complete` command every array without a block, have none.
fn array_source<'a>(
    buffers: &'a Buffers,
    kind: ArrayKind,
    p: &ArrayPointer,
    arrays: &'a ClientArrays,
) -> Option<Source<'a>> {
    let block = arrays.block(kind);
    if arrays.complete {
        block?;
    } else if !p.enabled {
        return None;
    }
    let (size, ty, stride) = match block {
        Some(b) => (b.size, b.ty, b.stride as i32),
        None if p.buffer != 0 => (p.size, p.ty, p.stride),
        None => return None,
    };
    let (size, ty) = if kind == ArrayKind::EdgeFlag {
        (1, GL_UNSIGNED_BYTE)
    } else {
        (size.clamp(1, 4) as usize, ty)
    };
    if type_size(ty) == 0 {
        return None;
    }
    let normalize = matches!(
        kind,
        ArrayKind::Color | ArrayKind::SecondaryColor | ArrayKind::Normal
    );
    let stride = if stride == 0 {
        size * type_size(ty)
    } else {
        stride.max(0) as usize
    };
    let (bytes, offset, first_elem) = match block {
        Some(b) => (&*b.bytes, 0, arrays.first.max(0) as u32),
        None => {
            let buf = buffers.objects.get(&p.buffer)?;
            (buf.data.as_slice(), usize::try_from(p.offset).ok()?, 0)
        }
    };
    Some(Source {
        bytes,
        offset,
        first_elem,
        stride,
        size,
        ty,
        normalize,
    })
}

/// The enabled arrays of a draw call (a free function so that the batch, another field of
/// the context, can be filled while it is borrowed).
fn fetcher<'a>(st: &'a ArrayState, buffers: &'a Buffers, arrays: &'a ClientArrays) -> Fetcher<'a> {
    let src = |kind, p| array_source(buffers, kind, p, arrays);
    Fetcher {
        vertex: src(ArrayKind::Vertex, &st.vertex),
        normal: src(ArrayKind::Normal, &st.normal),
        color: src(ArrayKind::Color, &st.color),
        secondary: src(ArrayKind::SecondaryColor, &st.secondary_color),
        index: src(ArrayKind::Index, &st.index),
        fog: src(ArrayKind::FogCoord, &st.fog_coord),
        edge: src(ArrayKind::EdgeFlag, &st.edge_flag),
        tex: std::array::from_fn(|u| src(ArrayKind::TexCoord(u as u8), &st.tex_coord[u])),
    }
}

impl Context {
    /// Runs `f` with the enabled arrays of a draw call (the share group's buffer objects
    /// read-locked meanwhile).
    pub(crate) fn with_array_fetcher<R>(
        &self,
        arrays: &ClientArrays,
        f: impl FnOnce(&Fetcher) -> R,
    ) -> R {
        let buffers = read(&self.objects.buffers);
        f(&fetcher(&self.state.arrays, &buffers, arrays))
    }

    /// Spec 2.9.1: "Attempts to source data from a currently mapped buffer object will
    /// generate an INVALID_OPERATION error": true if an enabled array (or, with `elements`,
    /// the element array) is sourced from a mapped buffer.
    pub(crate) fn sources_mapped_buffer(&self, elements: bool) -> bool {
        let st = &self.state.arrays;
        let fixed = [
            &st.vertex,
            &st.normal,
            &st.color,
            &st.secondary_color,
            &st.index,
            &st.fog_coord,
            &st.edge_flag,
        ];
        let sourced = || {
            fixed
                .into_iter()
                .chain(st.tex_coord.iter())
                .filter(|p| p.enabled && p.buffer != 0)
                .map(|p| p.buffer)
                .chain(
                    (elements && st.element_array_buffer != 0).then_some(st.element_array_buffer),
                )
        };
        // Client arrays only (the common case): no need to lock the share group's buffers.
        if sourced().next().is_none() {
            return false;
        }
        let buffers = read(&self.objects.buffers);
        sourced().any(|name| buffers.objects.get(&name).is_some_and(|b| b.mapped))
    }

    /// glArrayElement: sets the current values from the enabled arrays and, inside
    /// Begin/End, specifies a vertex (spec 2.8).
    pub(crate) fn array_element(&mut self, i: u32, arrays: &ClientArrays) {
        let mut a = self.current_attribs();
        let mut index = self.state.current.index;
        let v = self.with_array_fetcher(arrays, |f| f.element(i, &mut a, &mut index));
        self.set_current_attribs(&a);
        self.state.current.index = index;
        if let Some(v) = v {
            if self.vertex.in_begin_end() {
                self.emit_vertex(v);
            }
        }
    }

    /// Whether a draw has a vertex array: the state's enable, or for a compiled draw
    /// (`ClientArrays::complete`) the block it holds.
    fn has_vertex_array(&self, arrays: &ClientArrays) -> bool {
        if arrays.complete {
            arrays.block(ArrayKind::Vertex).is_some()
        } else {
            self.state.arrays.vertex.enabled
        }
    }

    /// DrawArrays of the elements `range`: as `draw_array_range`, decoding each enabled
    /// array a batch at a time in one loop when every array holds the whole range.
    pub(crate) fn draw_array_span(&mut self, mode: u32, range: Range<u32>, arrays: &ClientArrays) {
        if !self.has_vertex_array(arrays) {
            return;
        }
        if !self.with_array_fetcher(arrays, |f| f.covers(range.start, range.end)) {
            return self.draw_array_range(mode, range, arrays);
        }
        self.refresh_setup();
        self.begin_primitive(mode);
        if !self.vertex.batch.sync(&self.state.current) {
            self.set_error(GlError::OutOfMemory);
            return self.end_primitive();
        }
        let mut i = range.start;
        while i < range.end {
            let buffers = read(&self.objects.buffers);
            let f = fetcher(&self.state.arrays, &buffers, arrays);
            let b = &mut self.vertex.batch;
            // A polygon is drawn whole at End: it takes everything at once.
            let room = if mode == GL_POLYGON {
                range.len()
            } else {
                BATCH_CAP.saturating_sub(b.len()).max(1)
            };
            let hi = range.end.min(i.saturating_add(room as u32));
            let ok = f.append_range(b, i, hi);
            drop(buffers);
            if !ok {
                self.vertex.batch.clear();
                self.set_error(GlError::OutOfMemory);
                break;
            }
            i = hi;
            if self.vertex.batch.len() >= BATCH_CAP && i < range.end {
                self.flush_partial();
            }
        }
        self.end_primitive();
    }

    /// DrawArrays / DrawElements: Begin(mode), one ArrayElement per index, End. As in Mesa,
    /// the current values are left as they were. Elements are decoded a batch at a time.
    pub(crate) fn draw_array_range(
        &mut self,
        mode: u32,
        mut idx: impl Iterator<Item = u32>,
        arrays: &ClientArrays,
    ) {
        if !self.has_vertex_array(arrays) {
            return;
        }
        let mut a = self.current_attribs();
        let mut index = 0.0;
        self.refresh_setup();
        self.begin_primitive(mode);
        // A polygon is drawn whole at End: its batch is never flushed early.
        let cap = if mode == GL_POLYGON {
            usize::MAX
        } else {
            BATCH_CAP
        };
        loop {
            // Decode straight into the batch until it is full, then flush it.
            let buffers = read(&self.objects.buffers);
            let f = fetcher(&self.state.arrays, &buffers, arrays);
            let b = &mut self.vertex.batch;
            let columns = f.columns();
            // The first vertex compares every column with `a`; later ones only those
            // the arrays set.
            b.stale = ALL;
            let mut more = false;
            let mut oom = false;
            while b.len() < cap {
                let Some(i) = idx.next() else { break };
                if let Some(v) = f.element(i, &mut a, &mut index) {
                    b.stale |= columns;
                    if !b.push_tracked(v, &a) {
                        oom = true;
                        break;
                    }
                }
                more = b.len() >= cap;
            }
            drop(buffers);
            if oom {
                self.set_error(GlError::OutOfMemory);
                break;
            }
            if !more {
                break;
            }
            self.flush_partial();
        }
        self.end_primitive();
    }

    /// DrawElements: decodes the vertices from the smallest to the largest index once and
    /// draws them indexed, so shared vertices are transformed once. Sparse or huge index
    /// ranges go through `draw_array_range` instead.
    ///
    /// Independent points, lines and triangles are drawn in pieces of `ELEMENT_PIECE`
    /// indices (whole primitives, in order, so the same primitives as one draw): the first
    /// piece's triangles reach the render threads after its own vertices are transformed,
    /// instead of after all of the draw's, so rasterization starts early in the draw. A
    /// vertex used by two pieces is transformed by each (a mesh row per piece).
    pub(crate) fn draw_elements_indexed(&mut self, mode: u32, idx: &[u32], arrays: &ClientArrays) {
        if matches!(mode, GL_POINTS | GL_LINES | GL_TRIANGLES) && idx.len() > ELEMENT_PIECE {
            for piece in idx.chunks(ELEMENT_PIECE) {
                self.draw_elements_piece(mode, piece, arrays);
            }
        } else {
            self.draw_elements_piece(mode, idx, arrays);
        }
    }

    /// `draw_elements_indexed` of one piece.
    fn draw_elements_piece(&mut self, mode: u32, idx: &[u32], arrays: &ClientArrays) {
        if !self.has_vertex_array(arrays) || idx.is_empty() {
            return;
        }
        let (lo, hi) = idx
            .iter()
            .fold((u32::MAX, 0), |(lo, hi), &i| (lo.min(i), hi.max(i)));
        let range = (hi - lo) as usize + 1;
        if range > idx.len().saturating_mul(2).max(BATCH_CAP) || range > 1 << 20 {
            return self.draw_array_range(mode, idx.iter().copied(), arrays);
        }
        let mut local = std::mem::take(&mut self.vertex.index_scratch);
        local.clear();
        if local.try_reserve(idx.len()).is_err() {
            return self.set_error(GlError::OutOfMemory);
        }
        local.extend(idx.iter().map(|&i| i - lo));
        self.refresh_setup();
        self.begin_primitive(mode);
        let mut batch = std::mem::take(&mut self.vertex.batch);
        let mut ok = true;
        let buffers = read(&self.objects.buffers);
        let f = fetcher(&self.state.arrays, &buffers, arrays);
        if hi < u32::MAX && f.covers(lo, hi + 1) {
            ok = batch.sync(&self.state.current) && f.append_range(&mut batch, lo, hi + 1);
        } else {
            let mut a = self.current_attribs();
            let mut index = 0.0;
            let columns = f.columns();
            batch.stale = ALL;
            for i in lo..=hi {
                let v = f.element(i, &mut a, &mut index);
                batch.stale |= columns;
                if !batch.push_tracked(v.unwrap_or([0.0, 0.0, 0.0, 1.0]), &a) {
                    ok = false;
                    break;
                }
            }
        }
        drop(buffers);
        self.vertex.batch = batch;
        if ok {
            self.draw_indexed(&local);
        } else {
            self.vertex.batch.clear();
            self.set_error(GlError::OutOfMemory);
        }
        self.end_primitive();
        self.vertex.index_scratch = local;
    }

    /// The indices of a DrawElements call read from the bound element array buffer (an
    /// invalid type is INVALID_ENUM, exhausted memory OUT_OF_MEMORY).
    pub(crate) fn element_buffer_indices(
        &mut self,
        ty: u32,
        offset: u64,
        count: usize,
    ) -> Option<Vec<u32>> {
        let r = self.read_buffer_indices(ty, offset, count);
        r.map_err(|e| self.set_error(e)).ok()
    }

    /// `count` indices of type `ty` at `offset` in the bound element array buffer (fewer when
    /// the buffer ends first), or the error reading them raises.
    pub(crate) fn read_buffer_indices(
        &self,
        ty: u32,
        offset: u64,
        count: usize,
    ) -> Result<Vec<u32>, GlError> {
        let offset = usize::try_from(offset).unwrap_or(usize::MAX);
        let size = match ty {
            GL_UNSIGNED_BYTE => 1,
            GL_UNSIGNED_SHORT => 2,
            GL_UNSIGNED_INT => 4,
            _ => return Err(GlError::InvalidEnum),
        };
        let buf = self.state.arrays.element_array_buffer;
        self.with_buffer_data(buf, |data| {
            let data = data.unwrap_or(&[]);
            let n = count.min(data.len().saturating_sub(offset) / size);
            let mut out = Vec::new();
            out.try_reserve(n).map_err(|_| GlError::OutOfMemory)?;
            for k in 0..n {
                let b = &data[offset + k * size..];
                out.push(match size {
                    1 => b[0] as u32,
                    2 => u16::from_ne_bytes([b[0], b[1]]) as u32,
                    _ => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
                });
            }
            Ok(out)
        })
    }
}
