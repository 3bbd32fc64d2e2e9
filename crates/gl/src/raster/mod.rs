//! The renderer: primitive setup, binning into tiles, tile workers (spec 3.3-3.6, 4.1).
//! Owner: raster.
//!
//! Contract with the vertex stage (owner: vertex) and the pixel module (owner: pixel):
//! primitives arrive already clipped, culled, offset (polygon offset is added to z), with flat
//! shading applied (all vertices carry the provoking vertex's colours), in window coordinates.
//! The renderer bins them; `Context::flush_rendering` (cmd_flush / cmd_finish / reads) draws them.
//!
//! Why binning: primitives are recorded in the bin of every 64x64 tile they touch, each with
//! its `Arc<RenderState>`; triangles with just their positions, colours and a conservative
//! box (`scene`), so the calling thread does little per triangle. A scene is drawn by drawing
//! all tiles in parallel (rayon), each tile setting up and running its bin in submission
//! order, so the image is the same for any number of threads. A scene
//! that grows past `SCENE_TRIS` triangles is queued for the render threads (`pipeline`), which
//! draw queued scenes tile by tile (the calling thread too, when it would wait), and binning
//! continues into the next scene while it is drawn. Readers of the framebuffer
//! (glReadPixels, glCopyPixels, occlusion query results, swaps) must call
//! `Context::flush_rendering` first, which waits for every scene.

mod cmds;
mod frags;
mod kernel;
mod kernel_ops;
mod kernel_tex;
mod line;
mod pipeline;
mod point;
mod prims;
mod scene;
pub mod setup;
mod snapshot;
mod tile_tri;
mod visit;

#[cfg(test)]
mod context_tests;
#[cfg(test)]
mod line_point_tests;
#[cfg(test)]
mod pipeline_tests;
#[cfg(test)]
mod tests;

use crate::fragment::Attrs;
use crate::framebuffer::{FramebufferConfig, SharedFramebuffer, TILE_SIZE};
use crate::limits::MAX_TEXTURE_UNITS;
#[cfg(test)]
use crate::render_state::{BlendState, FogState, TextureStage};
use crate::render_state::{RenderState, StencilState};
use frags::{FragRec, FragSink};
use pipeline::Pipeline;
pub(crate) use scene::BinEntry;
use scene::{Scene, StateInfo};
use std::sync::Arc;

/// Worker threads the renderer draws tiles with (rayon's pool: all cores by default,
/// RAYON_NUM_THREADS overrides).
pub fn threads() -> usize {
    rayon::current_num_threads()
}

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

/// Bin entries after which the scene is handed off whatever its triangle count.
const SCENE_LIMIT: usize = 1 << 20;

/// Triangles after which a scene is handed to the render threads (`pipeline`): large enough
/// that a hand-off costs little next to drawing the scene, small enough that rendering starts
/// early in a frame and the last scene, drawn while the calling thread waits, is short.
const SCENE_TRIS: usize = 2048;

/// Tiles a triangle must be binned into for its setup to be shared between them (made once,
/// copied by the others) rather than repeated by each: sharing costs a synchronised slot
/// and a copy per tile, about as much as a setup for two tiles.
const SHARE_TILES: u32 = 3;

#[derive(Debug)]
pub struct Renderer {
    scene: Scene,
    /// Emptied scenes for reuse (their allocations are kept).
    spare: Vec<Scene>,
    /// The render threads, once a scene was handed off.
    pipeline: Option<Pipeline>,
    /// Render threads to start (None: the cores but one, `pipeline`); 0 draws every scene
    /// on the calling thread.
    workers: Option<usize>,
    /// Triangles after which the scene is handed off (`SCENE_TRIS`; tests use others).
    scene_tris: usize,
    /// Samples (fragments) that passed the depth test since the renderer was created
    /// (spec 4.1.7), counted by the tile workers; occlusion queries (owner: objects) read
    /// differences of it after `Context::flush_rendering`.
    pub(crate) samples_passed: u64,
    /// The last snapshot, reused while the render state is clean.
    snapshot: Option<Arc<RenderState>>,
    /// The framebuffer and configuration the last snapshot was made with
    /// (`Context::bound_fb_config`).
    fb_config: Option<(SharedFramebuffer, FramebufferConfig)>,
}

impl Default for Renderer {
    fn default() -> Self {
        Renderer {
            scene: Scene::default(),
            spare: Vec::new(),
            pipeline: None,
            workers: None,
            scene_tris: SCENE_TRIS,
            samples_passed: 0,
            snapshot: None,
            fb_config: None,
        }
    }
}

impl Renderer {
    /// A renderer that hands scenes off after `n` triangles (at least 1), for tests.
    #[cfg(test)]
    pub(crate) fn with_scene_size(n: usize) -> Self {
        Renderer {
            scene_tris: n.max(1),
            ..Default::default()
        }
    }

    /// A renderer that hands scenes off after `n` triangles to `workers` render threads
    /// (0: draws them on the calling thread), for tests.
    #[cfg(test)]
    pub(crate) fn with_pipeline(n: usize, workers: usize) -> Self {
        Renderer {
            workers: Some(workers),
            ..Self::with_scene_size(n)
        }
    }

    /// Samples passed so far (see `samples_passed`); call `Context::flush_rendering` first.
    pub fn samples_passed(&self) -> u64 {
        self.samples_passed
    }

    /// Makes `st`'s framebuffer the scene's (handing off what was binned for another one
    /// first); returns the state's index in the scene, or None when there is nothing to
    /// draw into.
    fn bind_state(&mut self, st: &Arc<RenderState>) -> Option<u32> {
        let fb = st.fb.as_ref()?;
        let tiles_x = st.fb_width.div_ceil(TILE_SIZE as u32);
        let tiles_y = st.fb_height.div_ceil(TILE_SIZE as u32);
        let same_fb = self.scene.fb.as_ref().is_some_and(|f| Arc::ptr_eq(f, fb));
        if !same_fb || self.scene.tiles_x != tiles_x || self.scene.tiles_y != tiles_y {
            // Another framebuffer, or this one resized: what was binned before is drawn
            // before anything for the new one is (scenes in flight share one framebuffer
            // and grid; this happens at make-current, which flushes anyway).
            self.flush();
            self.scene.fb = Some(fb.clone());
            self.scene.tiles_x = tiles_x;
            self.scene.tiles_y = tiles_y;
            self.scene
                .bins
                .resize_with((tiles_x * tiles_y) as usize, Vec::new);
        } else if self.scene.entries >= SCENE_LIMIT {
            self.hand_off();
        }
        if let Some(last) = self.scene.states.last() {
            if Arc::ptr_eq(last, st) {
                return Some(self.scene.states.len() as u32 - 1);
            }
        }
        self.scene.states.push(st.clone());
        self.scene.info.push(StateInfo::new(st));
        Some(self.scene.states.len() as u32 - 1)
    }

    /// Bins a filled triangle (counter-clockwise or not: facing was decided by the vertex stage).
    /// Only a conservative box of its pixels is computed here; the setup into edge and plane
    /// equations runs when the scene is drawn, in the tiles that draw it.
    pub fn triangle(
        &mut self,
        st: &Arc<RenderState>,
        v0: &RasterVertex,
        v1: &RasterVertex,
        v2: &RasterVertex,
    ) {
        // The scene's last state was bound to this scene's framebuffer and size: the same
        // state needs no more checks while the scene is below its entry limit.
        let last = self.scene.states.len().wrapping_sub(1);
        let state = match self.scene.states.get(last) {
            Some(s) if Arc::ptr_eq(s, st) && self.scene.entries < SCENE_LIMIT => last as u32,
            _ => match self.bind_state(st) {
                Some(state) => state,
                None => return,
            },
        };
        let rect = self.scene.info[state as usize].setup.rect;
        let Some([x0, y0, x1, y1]) = setup::bin_box(rect, [v0, v1, v2]) else {
            return;
        };
        let scene = &mut self.scene;
        let idx = scene.triangles() as u32;
        // The box is within the framebuffer: non-negative, so unsigned division (a shift).
        let ts = TILE_SIZE as u32;
        let (x0, y0, x1, y1) = (x0 as u32, y0 as u32, x1 as u32, y1 as u32);
        let (tx0, ty0, tx1, ty1) = (x0 / ts, y0 / ts, (x1 - 1) / ts, (y1 - 1) / ts);
        let entry = BinEntry { state, item: idx };
        let tiles = (tx1 - tx0 + 1) * (ty1 - ty0 + 1);
        if tiles == 1 {
            // The common case for small triangles: one tile.
            let b = (ty0 * scene.tiles_x + tx0) as usize;
            let Some(bin) = scene.bins.get_mut(b) else {
                return;
            };
            bin.push(entry);
            scene.entries += 1;
            scene.record(state, [v0, v1, v2], false);
        } else {
            for ty in ty0..=ty1 {
                for tx in tx0..=tx1 {
                    let b = (ty * scene.tiles_x + tx) as usize;
                    if let Some(bin) = scene.bins.get_mut(b) {
                        bin.push(entry);
                        scene.entries += 1;
                    }
                }
            }
            // Set up once and shared when that is cheaper than setting it up in each tile.
            scene.record(state, [v0, v1, v2], tiles >= SHARE_TILES);
        }
        if scene.triangles() >= self.scene_tris {
            self.hand_off();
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
        let (rec, s) = line::record(st, v0, v1, stipple_counter);
        if let Some(rec) = rec {
            self.bin_line(st, rec, [v0, v1]);
        }
        s
    }

    /// Bins a point of size `v.point_size`.
    pub fn point(&mut self, st: &Arc<RenderState>, v: &RasterVertex) {
        if let Some(rec) = point::record(st, v) {
            self.bin_point(st, rec, v);
        }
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

    /// Hands the scene to the render threads (starting them if needed) and continues with
    /// an empty one for the same framebuffer; helps draw first while `MAX_IN_FLIGHT` scenes
    /// are queued. Without render threads the scene is drawn here.
    fn hand_off(&mut self) {
        if self.scene.entries == 0 {
            self.scene.reset();
            return;
        }
        if self.pipeline.is_none() {
            let workers = *self
                .workers
                .get_or_insert_with(|| threads().saturating_sub(1));
            if workers > 0 {
                self.pipeline = Pipeline::start(workers);
            }
            if self.pipeline.is_none() {
                self.workers = Some(0);
            }
        }
        let Some(p) = self.pipeline.as_mut() else {
            self.samples_passed += pipeline::draw_here(&mut self.scene);
            return;
        };
        let next = self.scene.same_target(self.spare.pop().unwrap_or_default());
        let full = std::mem::replace(&mut self.scene, next);
        self.samples_passed += p.send(full, &mut self.spare);
    }

    /// Draws everything binned so far: with scenes in flight, hands the current one off too
    /// and helps the render threads until all are drawn; else draws the current one (on the
    /// calling thread's behalf by rayon's workers).
    pub fn flush(&mut self) {
        match self.pipeline.as_mut() {
            Some(p) if p.in_flight() > 0 => {
                self.hand_off();
                if let Some(p) = self.pipeline.as_mut() {
                    self.samples_passed += p.finish(&mut self.spare);
                }
            }
            _ => self.samples_passed += pipeline::draw_here(&mut self.scene),
        }
    }
}

#[allow(dead_code)]
fn _assert_send_sync() {
    fn is<T: Send + Sync>() {}
    is::<RenderState>();
    is::<FragRec>();
}
