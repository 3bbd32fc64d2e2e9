//! The scene's lines, points and pixel-fragment batches: their records, how the calling
//! thread bins them and how a tile draws a run of them (spec 3.3, 3.4, 3.6.4).
//!
//! Why records: the calling thread records a line or point once (`line::LineRec`,
//! `point::PointRec`; also its whole vertices when the state reads more than the primary
//! colour) and puts one bin entry into each tile it can reach; the tiles rasterize their part
//! in the scene's parallel phase, so the calling thread's work per primitive does not grow
//! with its pixels. A tile draws consecutive entries of one state as a run with one output
//! (`frags::Direct` when `kernel::fast_key` allows it, else `frags::Generic`), in bin order.

use super::frags::{self, Direct, FragBatch, Generic, Out};
use super::scene::FRAGS;
use super::{kernel, line, point, BinEntry, RasterVertex, RenderState, Renderer};
use crate::framebuffer::{Tile, TILE_SIZE};
use std::sync::Arc;

/// A record's `full` when its state reads only the primary colour.
pub(super) const NONE: u32 = u32::MAX;

/// `BinEntry::item` (with `FRAGS` set) holds the kind of primitive in these bits and the
/// index of its record below them.
const KIND: u32 = 3 << 29;
const INDEX: u32 = (1 << 29) - 1;
const KIND_FRAGS: u32 = 0;
const KIND_LINE: u32 = 1 << 29;
const KIND_POINT: u32 = 2 << 29;

/// The weights of a line and a point (for the pixels they usually have): a scene is handed
/// to the render thread when its lines and points weigh as much as `LINE_WEIGHT` times its
/// triangle limit (`Renderer::scene_tris`), so that drawing starts early in a frame of many.
const LINE_WEIGHT: usize = 4;
const POINT_WEIGHT: usize = 1;

/// The scene's primitives other than triangles.
#[derive(Debug, Default)]
pub(super) struct Prims {
    pub(super) frags: Vec<FragBatch>,
    lines: Vec<line::LineRec>,
    points: Vec<point::PointRec>,
    /// Whole vertices of the lines (two each) and points whose state reads them.
    verts: Vec<RasterVertex>,
    weight: usize,
}

impl Prims {
    /// Empties the store, keeping its allocations.
    pub(super) fn clear(&mut self) {
        self.frags.clear();
        self.lines.clear();
        self.points.clear();
        self.verts.clear();
        self.weight = 0;
    }

    /// Draws the run of non-triangle entries at the start of `bin` that share its first
    /// entry's state `st` into `t`; returns the entries drawn and the fragments that passed
    /// the depth test.
    pub(super) fn draw_run(
        &self,
        st: &RenderState,
        bin: &[BinEntry],
        t: &mut Tile,
    ) -> (usize, u64) {
        let state = bin[0].state;
        let n = bin
            .iter()
            .position(|e| e.state != state || e.item & FRAGS == 0)
            .unwrap_or(bin.len());
        let r = st.write_rect();
        let ts = TILE_SIZE as i32;
        let clip = [
            r[0].max(t.x0),
            r[1].max(t.y0),
            r[2].min(t.x0 + ts),
            r[3].min(t.y0 + ts),
        ];
        let mut passed = 0;
        let mut i = 0;
        while i < n {
            let e = bin[i];
            if e.item & KIND == KIND_FRAGS {
                passed += frags::draw(st, &self.frags[(e.item & INDEX) as usize], t);
                i += 1;
                continue;
            }
            let m = bin[i..n]
                .iter()
                .position(|e| e.item & KIND == KIND_FRAGS)
                .unwrap_or(n - i);
            let shapes = &bin[i..i + m];
            passed += match kernel::fast_key(st, t) {
                Some(key) => {
                    let mut o = Direct::new(key, t);
                    self.draw_shapes(st, shapes, clip, &mut o);
                    o.passed
                }
                None => {
                    let mut o = Generic::new(st, t);
                    self.draw_shapes(st, shapes, clip, &mut o);
                    o.passed
                }
            };
            i += m;
        }
        (n, passed)
    }

    /// Draws line and point entries inside `clip` into `out`.
    fn draw_shapes<O: Out>(&self, st: &RenderState, es: &[BinEntry], clip: [i32; 4], out: &mut O) {
        for e in es {
            let k = (e.item & INDEX) as usize;
            if e.item & KIND == KIND_LINE {
                let r = &self.lines[k];
                let full = self
                    .verts
                    .get(r.full as usize..(r.full as usize).wrapping_add(2))
                    .and_then(|v| v.try_into().ok());
                line::draw(st, r, full, clip, out);
            } else {
                let p = &self.points[k];
                point::draw(st, p, self.verts.get(p.full as usize), clip, out);
            }
        }
    }
}

impl Renderer {
    /// Bins a line record (`v`: its vertices, kept when the state reads more than colour).
    pub(super) fn bin_line(
        &mut self,
        st: &Arc<RenderState>,
        mut rec: line::LineRec,
        v: [&RasterVertex; 2],
    ) {
        let Some(state) = self.bind_state(st) else {
            return;
        };
        let scene = &mut self.scene;
        let item = KIND_LINE | FRAGS | scene.prims.lines.len() as u32;
        let (tiles_x, bins) = (scene.tiles_x, &mut scene.bins);
        let mut binned = 0;
        line::tiles(st, &rec, st.write_rect(), |tx, ty| {
            if let Some(bin) = bins.get_mut((ty as u32 * tiles_x + tx as u32) as usize) {
                bin.push(BinEntry { state, item });
                binned += 1;
            }
        });
        if binned == 0 {
            return;
        }
        scene.entries += binned;
        if frags::needs_attrs(st) {
            rec.full = scene.prims.verts.len() as u32;
            scene.prims.verts.extend([*v[0], *v[1]]);
        }
        scene.prims.lines.push(rec);
        scene.prims.weight += LINE_WEIGHT;
        if scene.prims.weight >= self.scene_tris * LINE_WEIGHT {
            self.hand_off();
        }
    }

    /// Bins a point record (`v`: its vertex, kept when the state reads more than colour).
    pub(super) fn bin_point(
        &mut self,
        st: &Arc<RenderState>,
        mut rec: point::PointRec,
        v: &RasterVertex,
    ) {
        let [x0, y0, x1, y1] = point::bounds(st, &rec, st.write_rect());
        if x0 >= x1 || y0 >= y1 {
            return;
        }
        let Some(state) = self.bind_state(st) else {
            return;
        };
        let scene = &mut self.scene;
        let item = KIND_POINT | FRAGS | scene.prims.points.len() as u32;
        let ts = TILE_SIZE as i32;
        for ty in y0 / ts..=(y1 - 1) / ts {
            for tx in x0 / ts..=(x1 - 1) / ts {
                let b = (ty as u32 * scene.tiles_x + tx as u32) as usize;
                if let Some(bin) = scene.bins.get_mut(b) {
                    bin.push(BinEntry { state, item });
                    scene.entries += 1;
                }
            }
        }
        if frags::needs_attrs(st) {
            rec.full = scene.prims.verts.len() as u32;
            scene.prims.verts.push(*v);
        }
        scene.prims.points.push(rec);
        scene.prims.weight += POINT_WEIGHT;
        if scene.prims.weight >= self.scene_tris * LINE_WEIGHT {
            self.hand_off();
        }
    }

    /// Bins the fragments a sink collected.
    pub(super) fn bin_frags(&mut self, st: &Arc<RenderState>, per_tile: Vec<(u32, FragBatch)>) {
        if per_tile.is_empty() {
            return;
        }
        let Some(state) = self.bind_state(st) else {
            return;
        };
        for (tile, batch) in per_tile {
            if let Some(bin) = self.scene.bins.get_mut(tile as usize) {
                self.scene.entries += 1 + batch.recs.len() / 64;
                bin.push(BinEntry {
                    state,
                    item: FRAGS | KIND_FRAGS | self.scene.prims.frags.len() as u32,
                });
                self.scene.prims.frags.push(batch);
            }
        }
    }
}
