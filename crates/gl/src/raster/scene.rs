//! A scene: the primitives binned into tiles between two hand-offs to the tile workers, and
//! how one is drawn (spec 3.5, 4.1: each tile runs its bin in submission order).
//!
//! Why compact records: the calling thread records every triangle once per scene, so the
//! record is what it copies per triangle. A triangle whose state reads only positions and
//! primary colours (no colour sum, fog or texturing: what `setup` reads then) is recorded as
//! those, 104 bytes instead of three whole `RasterVertex`es; other triangles keep their three
//! vertices in `Scene::full`. Setup, which runs on the workers, rebuilds the vertices.

use super::frags::{self, FragBatch};
use super::setup::{self, TriSetup};
use super::{kernel, tile_tri, RasterVertex, RenderState};
use crate::framebuffer::{SharedFramebuffer, Tile};
use rayon::prelude::*;
use std::sync::Arc;

/// One primitive in a tile's bin: the index of its state in `Scene::states`, and of its
/// triangle in `Scene::tris` or (with `FRAGS` set) of its fragments in `Scene::frags`. Plain
/// words, so bins are cheap to fill and to clear.
#[derive(Clone, Copy, Debug)]
pub(crate) struct BinEntry {
    pub(crate) state: u32,
    pub(crate) item: u32,
}

/// `BinEntry::item`'s flag for fragment batches.
pub(super) const FRAGS: u32 = 1 << 31;

/// `TriRecord::full` when the record's positions and colours are all the triangle needs.
const NO_FULL: u32 = u32::MAX;

/// A binned triangle: window positions and primary colours of its vertices, its state, and
/// (`full`, an index into `Scene::full`) its whole vertices when the state reads more.
#[derive(Clone, Copy, Debug)]
pub(super) struct TriRecord {
    win: [[f32; 4]; 3],
    color: [[f32; 4]; 3],
    state: u32,
    full: u32,
}

/// What the scene keeps per state, parallel to `Scene::states`.
#[derive(Clone, Copy, Debug)]
pub(super) struct StateInfo {
    /// `RenderState::write_rect`.
    pub(super) rect: [i32; 4],
    /// Whether setup reads attributes beyond position and primary colour (colour sum, fog
    /// and texture coordinates, see `setup::setup`).
    full: bool,
}

impl StateInfo {
    pub(super) fn new(st: &RenderState) -> Self {
        StateInfo {
            rect: st.write_rect(),
            full: st.color_sum || st.fog.is_some() || st.tex_units != 0,
        }
    }
}

/// Primitives binned since the scene was last handed off.
#[derive(Debug, Default)]
pub(super) struct Scene {
    pub(super) fb: Option<SharedFramebuffer>,
    pub(super) tiles_x: u32,
    pub(super) tiles_y: u32,
    pub(super) states: Vec<Arc<RenderState>>,
    pub(super) info: Vec<StateInfo>,
    /// Triangles as binned; set up when the scene is drawn, in parallel, into `tris`.
    records: Vec<TriRecord>,
    /// The whole vertices of the records that need them.
    full: Vec<[RasterVertex; 3]>,
    tris: Vec<Option<TriSetup>>,
    pub(super) frags: Vec<FragBatch>,
    pub(super) bins: Vec<Vec<BinEntry>>,
    /// Bin entries recorded (the scene is handed off past `SCENE_LIMIT`).
    pub(super) entries: usize,
}

impl Scene {
    /// An empty scene binning into the same framebuffer and tile grid as `self`.
    pub(super) fn same_target(&self, mut spare: Scene) -> Scene {
        spare.fb = self.fb.clone();
        spare.tiles_x = self.tiles_x;
        spare.tiles_y = self.tiles_y;
        spare
            .bins
            .resize_with((self.tiles_x * self.tiles_y) as usize, Vec::new);
        spare
    }

    /// Triangles recorded so far.
    pub(super) fn triangles(&self) -> usize {
        self.records.len()
    }

    /// Records a triangle of state `state` (already binned under index `triangles()`).
    #[inline]
    pub(super) fn record(&mut self, state: u32, v: [&RasterVertex; 3]) {
        let full = if self.info[state as usize].full {
            self.full.push([*v[0], *v[1], *v[2]]);
            self.full.len() as u32 - 1
        } else {
            NO_FULL
        };
        self.records.push(TriRecord {
            win: [v[0].win, v[1].win, v[2].win],
            color: [v[0].color, v[1].color, v[2].color],
            state,
            full,
        });
    }

    /// Empties the scene, keeping its allocations for the next one.
    pub(super) fn reset(&mut self) {
        self.bins.iter_mut().for_each(Vec::clear);
        self.records.clear();
        self.full.clear();
        self.tris.clear();
        self.frags.clear();
        self.states.clear();
        self.info.clear();
        self.entries = 0;
    }

    /// Sets the recorded triangles up (in parallel) and draws every tile's bin into the
    /// scene's framebuffer (in parallel, on rayon's workers); returns the fragments that
    /// passed the depth test.
    pub(super) fn draw(&mut self) -> u64 {
        let Some(fb) = self.fb.clone() else {
            return 0;
        };
        if self.entries == 0 {
            return 0;
        }
        let (states, records, full) = (&self.states, &self.records, &self.full);
        self.tris
            .par_extend(records.par_iter().with_min_len(64).map(|r| {
                let st = &states[r.state as usize];
                match full.get(r.full as usize) {
                    Some(v) => setup::setup(st, &v[0], &v[1], &v[2]),
                    None => {
                        let v = [0, 1, 2].map(|i| RasterVertex {
                            win: r.win[i],
                            color: r.color[i],
                            ..Default::default()
                        });
                        setup::setup(st, &v[0], &v[1], &v[2])
                    }
                }
            }));
        let mut guard = fb.lock().unwrap_or_else(|e| e.into_inner());
        let (fbx, _) = guard.tile_grid();
        let scene: &Scene = self;
        guard
            .tiles_mut_deferred()
            .par_iter_mut()
            .enumerate()
            .map(|(i, t)| {
                let (tx, ty) = (i as u32 % fbx, i as u32 / fbx);
                if tx >= scene.tiles_x || ty >= scene.tiles_y {
                    return 0;
                }
                let bin = &scene.bins[(ty * scene.tiles_x + tx) as usize];
                if bin.is_empty() {
                    return 0;
                }
                // A deferred glClear of this tile is written now, while the tile is drawn.
                t.materialize();
                scene.draw_bin(bin, t)
            })
            .sum()
    }

    /// Draws one tile's bin in submission order; returns the fragments that passed the depth
    /// test. Consecutive triangles with the same state go to one fast-kernel run when the
    /// state allows one.
    fn draw_bin(&self, bin: &[BinEntry], t: &mut Tile) -> u64 {
        let mut passed = 0;
        let mut i = 0;
        while i < bin.len() {
            let e = bin[i];
            let st = &self.states[e.state as usize];
            if e.item & FRAGS != 0 {
                passed += frags::draw(st, &self.frags[(e.item & !FRAGS) as usize], t);
                i += 1;
                continue;
            }
            let run = bin[i..]
                .iter()
                .position(|n| n.state != e.state || n.item & FRAGS != 0)
                .unwrap_or(bin.len() - i);
            let items = &bin[i..i + run];
            match kernel::fast_key(st, t) {
                Some(key) => passed += kernel::draw_run(st, key, &self.tris, items, t),
                None => {
                    for n in items {
                        if let Some(tri) = &self.tris[n.item as usize] {
                            passed += tile_tri::draw(st, tri, t);
                        }
                    }
                }
            }
            i += run;
        }
        passed
    }
}
