//! The renderer: primitive setup, binning into tiles, tile workers (spec 3.3-3.6, 4.1).
//! Owner: raster.
//!
//! Contract with the vertex stage (owner: vertex) and the pixel module (owner: pixel):
//! primitives arrive already clipped, culled, offset (polygon offset is added to z), with flat
//! shading applied (all vertices carry the provoking vertex's colours), in window coordinates.
//! The renderer bins them; `Context::flush_rendering` (cmd_flush / cmd_finish / reads) draws them.
//!
//! Why binning: primitives are recorded in the bin of every 64x64 tile they touch, each with
//! its `Arc<RenderState>`; triangles with just their vertices and a conservative box, so the
//! calling thread does little per triangle. A flush sets the binned triangles up in parallel,
//! then draws all tiles in parallel (rayon), each tile running its bin in submission order, so
//! the image is the same for any number of threads. The scene flushes itself when it grows large; readers of
//! the framebuffer (glReadPixels, glCopyPixels, occlusion query results, swaps) must call
//! `Context::flush_rendering` first.

mod cmds;
mod frags;
mod kernel;
mod line;
mod point;
pub mod setup;
mod state;
mod tile_tri;

#[cfg(test)]
mod context_tests;
#[cfg(test)]
mod tests;

pub use state::{BlendState, FogState, RenderState, StencilState, TextureStage};

use crate::fragment::Attrs;
use crate::framebuffer::{SharedFramebuffer, Tile, TILE_SIZE};
use frags::{FragBatch, FragRec, FragSink};
use rayon::prelude::*;
use setup::TriSetup;
use std::sync::Arc;

/// Worker threads the renderer draws tiles with (rayon's pool: all cores by default,
/// RAYON_NUM_THREADS overrides).
pub fn threads() -> usize {
    rayon::current_num_threads()
}

/// Texture units the context exposes (GL_MAX_TEXTURE_UNITS).
pub const MAX_TEXTURE_UNITS: usize = 4;

/// One vertex after the vertex stage, in window coordinates.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RasterVertex {
    /// x, y in pixels (lower-left origin), z in [0,1] after the depth range (plus polygon offset),
    /// w = 1/w_clip for perspective-correct interpolation (spec 3.5.1).
    pub win: [f32; 4],
    /// Primary colour (already chosen front/back, clamped to [0,1]).
    pub color: [f32; 4],
    /// Secondary colour (alpha unused).
    pub secondary: [f32; 4],
    /// Texture coordinates s, t, r, q per unit (not divided by q).
    pub tex: [[f32; 4]; MAX_TEXTURE_UNITS],
    /// Fog coordinate or eye distance, as the fog stage will use it.
    pub fog: f32,
    /// Derived point size (point parameters applied), for points.
    pub point_size: f32,
}

/// One fragment produced by a pixel operation (DrawPixels, Bitmap, CopyPixels): it goes through
/// the same per-fragment operations as rasterized primitives (spec 3.6.4, 3.7).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Fragment {
    pub x: i32,
    pub y: i32,
    pub z: f32,
    pub color: [f32; 4],
    pub tex: [f32; 4],
    pub fog: f32,
}

/// One primitive in a tile's bin: the index of its state in `Scene::states`, and of its
/// triangle in `Scene::tris` or (with `FRAGS` set) of its fragments in `Scene::frags`. Plain
/// words, so bins are cheap to fill and to clear.
#[derive(Clone, Copy, Debug)]
pub(crate) struct BinEntry {
    state: u32,
    pub(crate) item: u32,
}

/// A binned triangle's vertices and the index of its state.
#[derive(Debug)]
struct TriRecord {
    v: [RasterVertex; 3],
    state: u32,
}

/// `BinEntry::item`'s flag for fragment batches.
const FRAGS: u32 = 1 << 31;

/// Primitives binned since the last flush.
#[derive(Debug, Default)]
struct Scene {
    fb: Option<SharedFramebuffer>,
    tiles_x: u32,
    tiles_y: u32,
    states: Vec<Arc<RenderState>>,
    /// Each state's write rectangle (`RenderState::write_rect`), parallel to `states`.
    rects: Vec<[i32; 4]>,
    /// Triangles as binned; set up at the flush, in parallel, into `tris`.
    records: Vec<TriRecord>,
    tris: Vec<Option<TriSetup>>,
    frags: Vec<FragBatch>,
    bins: Vec<Vec<BinEntry>>,
    /// Bin entries recorded (the scene flushes itself past `SCENE_LIMIT`).
    entries: usize,
}

impl Scene {
    /// Empties the scene, keeping its allocations for the next frame.
    fn reset(&mut self) {
        self.bins.iter_mut().for_each(Vec::clear);
        self.records.clear();
        self.tris.clear();
        self.frags.clear();
        self.states.clear();
        self.rects.clear();
        self.entries = 0;
    }
}

impl Scene {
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

/// Bin entries after which the scene is drawn.
const SCENE_LIMIT: usize = 1 << 20;

#[derive(Debug, Default)]
pub struct Renderer {
    scene: Scene,
    /// Samples (fragments) that passed the depth test since the renderer was created
    /// (spec 4.1.7), counted by the tile workers; occlusion queries (owner: objects) read
    /// differences of it after `Context::flush_rendering`.
    pub(crate) samples_passed: u64,
    /// The last snapshot, reused while the render state is clean.
    snapshot: Option<Arc<RenderState>>,
}

impl Renderer {
    /// Samples passed so far (see `samples_passed`); call `Context::flush_rendering` first.
    pub fn samples_passed(&self) -> u64 {
        self.samples_passed
    }

    /// Makes `st`'s framebuffer the scene's (drawing what was binned for another one first);
    /// returns the state's index in the scene, or None when there is nothing to draw into.
    fn bind_state(&mut self, st: &Arc<RenderState>) -> Option<u32> {
        let fb = st.fb.as_ref()?;
        let tiles_x = st.fb_width.div_ceil(TILE_SIZE as u32);
        let tiles_y = st.fb_height.div_ceil(TILE_SIZE as u32);
        let same_fb = self.scene.fb.as_ref().is_some_and(|f| Arc::ptr_eq(f, fb));
        if !same_fb
            || self.scene.tiles_x != tiles_x
            || self.scene.tiles_y != tiles_y
            || self.scene.entries >= SCENE_LIMIT
        {
            self.flush();
            self.scene.fb = Some(fb.clone());
            self.scene.tiles_x = tiles_x;
            self.scene.tiles_y = tiles_y;
            self.scene
                .bins
                .resize_with((tiles_x * tiles_y) as usize, Vec::new);
        }
        if let Some(last) = self.scene.states.last() {
            if Arc::ptr_eq(last, st) {
                return Some(self.scene.states.len() as u32 - 1);
            }
        }
        self.scene.states.push(st.clone());
        self.scene.rects.push(st.write_rect());
        Some(self.scene.states.len() as u32 - 1)
    }

    /// Bins a filled triangle (counter-clockwise or not: facing was decided by the vertex stage).
    /// Only a conservative box of its pixels is computed here; the setup into edge and plane
    /// equations runs at the flush, for all binned triangles in parallel.
    pub fn triangle(
        &mut self,
        st: &Arc<RenderState>,
        v0: &RasterVertex,
        v1: &RasterVertex,
        v2: &RasterVertex,
    ) {
        let Some(state) = self.bind_state(st) else {
            return;
        };
        let rect = self.scene.rects[state as usize];
        let Some([x0, y0, x1, y1]) = setup::bin_box(rect, [v0, v1, v2]) else {
            return;
        };
        let idx = self.scene.records.len() as u32;
        let ts = TILE_SIZE as i32;
        for ty in y0 / ts..=(y1 - 1) / ts {
            for tx in x0 / ts..=(x1 - 1) / ts {
                let b = (ty as u32 * self.scene.tiles_x + tx as u32) as usize;
                if let Some(bin) = self.scene.bins.get_mut(b) {
                    bin.push(BinEntry { state, item: idx });
                    self.scene.entries += 1;
                }
            }
        }
        self.scene.records.push(TriRecord {
            v: [*v0, *v1, *v2],
            state,
        });
    }

    /// Bins the fragments a sink collected.
    fn bin_frags(&mut self, st: &Arc<RenderState>, per_tile: Vec<(u32, FragBatch)>) {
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
                    item: FRAGS | self.scene.frags.len() as u32,
                });
                self.scene.frags.push(batch);
            }
        }
    }

    /// Bins a line segment; `stipple_counter` is the line-stipple counter s at its first fragment
    /// (spec 3.4.2). Returns the counter after its last fragment.
    pub fn line(
        &mut self,
        st: &Arc<RenderState>,
        v0: &RasterVertex,
        v1: &RasterVertex,
        stipple_counter: u32,
    ) -> u32 {
        let mut sink = FragSink::new(st);
        let s = line::line(st, v0, v1, stipple_counter, &mut sink);
        let per_tile = sink.per_tile;
        self.bin_frags(st, per_tile);
        s
    }

    /// Bins a point of size `v.point_size`.
    pub fn point(&mut self, st: &Arc<RenderState>, v: &RasterVertex) {
        let mut sink = FragSink::new(st);
        point::point(st, v, &mut sink);
        let per_tile = sink.per_tile;
        self.bin_frags(st, per_tile);
    }

    /// Bins fragments of a pixel rectangle or bitmap (their `tex` is texture unit 0's).
    pub fn fragments(&mut self, st: &Arc<RenderState>, frags: Vec<Fragment>) {
        let mut sink = FragSink::new(st);
        let zmax = crate::framebuffer::FramebufferConfig {
            depth_bits: st.depth_bits,
            ..Default::default()
        }
        .depth_max();
        for f in &frags {
            let mut a = Attrs {
                color: f.color,
                fog: f.fog,
                ..Default::default()
            };
            a.tex[0] = f.tex;
            sink.push(
                f.x,
                f.y,
                crate::framebuffer::access::depth_to_fixed(f.z, zmax),
                &a,
            );
        }
        let per_tile = sink.per_tile;
        self.bin_frags(st, per_tile);
    }

    /// Draws everything binned so far into the scene's framebuffer.
    pub fn flush(&mut self) {
        let Some(fb) = self.scene.fb.clone() else {
            return;
        };
        if self.scene.entries == 0 {
            self.scene.reset();
            return;
        }
        let scene = &mut self.scene;
        let (states, records) = (&scene.states, &scene.records);
        scene.tris.par_extend(
            records
                .par_iter()
                .with_min_len(64)
                .map(|r| setup::setup(&states[r.state as usize], &r.v[0], &r.v[1], &r.v[2])),
        );
        let mut guard = fb.lock().unwrap_or_else(|e| e.into_inner());
        let (fbx, _) = guard.tile_grid();
        let scene_ref = &self.scene;
        let passed: u64 = guard
            .tiles_mut()
            .par_iter_mut()
            .enumerate()
            .map(|(i, t)| {
                let (tx, ty) = (i as u32 % fbx, i as u32 / fbx);
                if tx >= scene_ref.tiles_x || ty >= scene_ref.tiles_y {
                    return 0;
                }
                let bin = &scene_ref.bins[(ty * scene_ref.tiles_x + tx) as usize];
                scene_ref.draw_bin(bin, t)
            })
            .sum();
        self.samples_passed += passed;
        drop(guard);
        self.scene.reset();
    }
}

impl crate::context::Context {
    /// The render-state snapshot for the current GL state (rebuilt when dirty).
    pub(crate) fn render_state(&mut self) -> Arc<RenderState> {
        if !self.render_state_dirty {
            if let Some(s) = &self.renderer.snapshot {
                return s.clone();
            }
        }
        self.render_state_dirty = false;
        let mut st = RenderState::from_state(&self.state);
        st.set_framebuffer(self.fb.clone());
        let st = Arc::new(st);
        self.renderer.snapshot = Some(st.clone());
        st
    }

    /// Draws everything binned so far into the bound framebuffer.
    pub(crate) fn flush_rendering(&mut self) {
        self.renderer.flush();
    }
}

#[allow(dead_code)]
fn _assert_send_sync() {
    fn is<T: Send + Sync>() {}
    is::<RenderState>();
    is::<FragRec>();
}
