//! A scene: the primitives binned into tiles between two hand-offs to the tile workers, and
//! how one is drawn (spec 3.5, 4.1: each tile runs its bin in submission order).
//!
//! Why compact records: the calling thread records every triangle once per scene, so the
//! record is what it copies per triangle. A triangle whose state reads only positions and
//! primary colours (no colour sum, fog or texturing: what `setup` reads then) is recorded as
//! those, 104 bytes instead of three whole `RasterVertex`es; other triangles keep their three
//! vertices in `Scene::full`.
//!
//! Why setup in the tiles: a scene is drawn in one parallel phase. Each tile sets up the
//! triangles of its bin itself, a chunk at a time into a per-thread scratch (in place: no
//! large record returned or copied per triangle), and draws the chunk at once, so there is
//! no separate parallel setup pass over the scene's triangles and no barrier between setting
//! up and drawing. Most small triangles touch one tile; a triangle binned into two is set up
//! by both, and one binned into more (`SHARE_TILES`) is set up once, by the first of its
//! tiles to reach it, into a shared slot (`OnceLock`) the others copy. Setup is a pure
//! function of the record and the state, compiled per SIMD level with the same bits at
//! every level, so which thread does it never changes a pixel.

use super::prims::Prims;
use super::setup::{self, SetupInput, SetupState, TriSetup};
use super::{kernel, kernel_ops, kernel_tex, tile_tri, RasterVertex, RenderState};
use crate::framebuffer::{SharedFramebuffer, Tile};
use rayon::prelude::*;
use std::cell::RefCell;
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::{Arc, OnceLock};

/// One primitive in a tile's bin: the index of its state in `Scene::states`, and of its
/// triangle in `Scene::tris` or (with `FRAGS` set) of its line, point or fragments in
/// `Scene::prims`. Plain
/// words, so bins are cheap to fill and to clear.
#[derive(Clone, Copy, Debug)]
pub(crate) struct BinEntry {
    pub(crate) state: u32,
    pub(crate) item: u32,
}

/// `BinEntry::item`'s flag for lines, points and fragment batches (`prims`).
pub(super) const FRAGS: u32 = 1 << 31;

/// `TriRecord::full` when the record's positions and colours are all the triangle needs, and
/// `TriRecord::shared` for a triangle binned into one tile only.
const NONE: u32 = u32::MAX;

/// Triangles set up and drawn together by one kernel call: enough that the call's overhead
/// is spread, few enough that their set-up records stay in the first-level cache.
const CHUNK: usize = 32;

/// A binned triangle (its state is in its bin entries): window positions and primary colours,
/// (`full`, an index into `Scene::full`) its whole vertices when the state reads more, and
/// (`shared`, an index into `Scene::shared`) the slot its setup is kept in when it was binned
/// into at least `SHARE_TILES` tiles.
#[derive(Clone, Copy, Debug)]
pub(super) struct TriRecord {
    win: [[f32; 4]; 3],
    color: [[f32; 4]; 3],
    full: u32,
    shared: u32,
}

/// What the scene keeps per state, parallel to `Scene::states`.
#[derive(Clone, Copy, Debug)]
pub(super) struct StateInfo {
    /// What setup reads of the state (its `rect` is `RenderState::write_rect`).
    pub(super) setup: SetupState,
}

impl StateInfo {
    pub(super) fn new(st: &RenderState) -> Self {
        StateInfo {
            setup: SetupState::new(st),
        }
    }
}

/// A worker's set-up triangles of the chunk it is drawing, and their bin entries (indices
/// into `tris`), as `kernel::draw_run` takes them. Kept per thread so that drawing does not
/// allocate.
#[derive(Default)]
struct Scratch {
    tris: Vec<Option<TriSetup>>,
    items: Vec<BinEntry>,
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = RefCell::default();
}

/// Primitives binned since the scene was last handed off.
#[derive(Debug, Default)]
pub(super) struct Scene {
    pub(super) fb: Option<SharedFramebuffer>,
    pub(super) tiles_x: u32,
    pub(super) tiles_y: u32,
    pub(super) states: Vec<Arc<RenderState>>,
    pub(super) info: Vec<StateInfo>,
    /// Triangles as binned; set up by the tiles that draw them.
    records: Vec<TriRecord>,
    /// The whole vertices of the records that need them.
    full: Vec<[RasterVertex; 3]>,
    /// The shared setups of triangles binned into many tiles, made by the first tile that
    /// draws one (None: it covers no pixel); `shared_len` of them are in use.
    shared: Vec<OnceLock<Option<TriSetup>>>,
    shared_len: usize,
    pub(super) prims: Prims,
    pub(super) bins: Vec<Vec<BinEntry>>,
    /// Bin entries recorded (the scene is handed off past `SCENE_LIMIT`).
    pub(super) entries: usize,
    /// Drawing a tile of this scene panics (tests of the pipeline's panic handling).
    #[cfg(test)]
    pub(super) poison: bool,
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

    /// Records a triangle of state `state` (already binned under index `triangles()`, into
    /// `SHARE_TILES` or more when `shared`).
    #[inline]
    pub(super) fn record(&mut self, state: u32, v: [&RasterVertex; 3], shared: bool) {
        let full = if self.info[state as usize].setup.extra {
            self.full.push([*v[0], *v[1], *v[2]]);
            self.full.len() as u32 - 1
        } else {
            NONE
        };
        let shared = if shared {
            if self.shared.len() == self.shared_len {
                self.shared.push(OnceLock::new());
            }
            self.shared_len += 1;
            self.shared_len as u32 - 1
        } else {
            NONE
        };
        self.records.push(TriRecord {
            win: [v[0].win, v[1].win, v[2].win],
            color: [v[0].color, v[1].color, v[2].color],
            full,
            shared,
        });
    }

    /// Empties the scene, keeping its allocations for the next one.
    pub(super) fn reset(&mut self) {
        self.bins.iter_mut().for_each(Vec::clear);
        self.records.clear();
        self.full.clear();
        self.shared[..self.shared_len]
            .iter_mut()
            .for_each(|s| drop(s.take()));
        self.shared_len = 0;
        self.prims.clear();
        self.states.clear();
        self.info.clear();
        self.entries = 0;
        #[cfg(test)]
        {
            self.poison = false;
        }
    }

    /// Draws every tile's bin into the scene's framebuffer (in parallel, on rayon's
    /// workers); returns the fragments that passed the depth test. Triangles are set up by
    /// the tiles that draw them (one phase per scene, no barrier between setup and drawing).
    pub(super) fn draw(&mut self) -> u64 {
        let Some(fb) = self.fb.clone() else {
            return 0;
        };
        if self.entries == 0 {
            return 0;
        }
        let mut guard = fb.lock().unwrap_or_else(|e| e.into_inner());
        let (fbx, _) = guard.tile_grid();
        let scene: &Scene = self;
        // A panic is resumed once the lock is released, so that it does not poison it.
        let drawn = catch_unwind(AssertUnwindSafe(|| {
            scene.draw_tiles(guard.tiles_mut_deferred(), fbx)
        }));
        drop(guard);
        drawn.unwrap_or_else(|p| resume_unwind(p))
    }

    /// Draws every tile's bin into `tiles` (a grid `fbx` tiles wide), in parallel.
    fn draw_tiles(&self, tiles: &mut [Tile], fbx: u32) -> u64 {
        let scene = self;
        tiles
            .par_iter_mut()
            .enumerate()
            .map(|(i, t)| {
                let (tx, ty) = (i as u32 % fbx, i as u32 / fbx);
                if tx >= scene.tiles_x || ty >= scene.tiles_y {
                    return 0;
                }
                scene.draw_tile((ty * scene.tiles_x + tx) as usize, t)
            })
            .sum()
    }

    /// Whether bin `b` has anything to draw.
    pub(super) fn has_work(&self, b: usize) -> bool {
        self.bins.get(b).is_some_and(|bin| !bin.is_empty())
    }

    /// Draws bin `b` into its tile `t`; returns the fragments that passed the depth test.
    pub(super) fn draw_tile(&self, b: usize, t: &mut Tile) -> u64 {
        let Some(bin) = self.bins.get(b).filter(|bin| !bin.is_empty()) else {
            return 0;
        };
        #[cfg(test)]
        assert!(!self.poison, "a poisoned scene");
        // A deferred glClear of this tile is written now, while the tile is drawn.
        t.materialize();
        SCRATCH.with_borrow_mut(|s| self.draw_bin(bin, t, s))
    }

    /// Sets triangle `item` up into `out`; false when it covers no pixel.
    #[inline(always)]
    fn setup_into(&self, ss: &SetupState, item: u32, out: &mut TriSetup) -> bool {
        let r = &self.records[item as usize];
        let input = SetupInput {
            win: &r.win,
            color: &r.color,
            full: self.full.get(r.full as usize),
        };
        setup::setup_into(ss, input, out)
    }

    /// The setup of a triangle binned into many tiles (`TriRecord::shared`) into `out`:
    /// made by the first tile that gets to it, copied by the others. Made here, in the
    /// caller's SIMD level, rather than in a `get_or_init` closure (a function of its own,
    /// compiled without the level's features); two tiles that get to it at once both make
    /// it, with the same bits, and one of them keeps it.
    #[inline(always)]
    fn shared_setup(
        &self,
        ss: &SetupState,
        item: u32,
        slot: &OnceLock<Option<TriSetup>>,
        out: &mut TriSetup,
    ) -> bool {
        match slot.get() {
            Some(Some(tri)) => {
                out.clone_from(tri);
                true
            }
            Some(None) => false,
            None => {
                let ok = self.setup_into(ss, item, out);
                let _ = slot.set(ok.then(|| out.clone()));
                ok
            }
        }
    }

    /// Draws one tile's bin in submission order; returns the fragments that passed the depth
    /// test. Consecutive triangles with the same state are set up and drawn in chunks, each
    /// by one fast-kernel call when the state allows one. A triangle binned into one tile
    /// or two is set up here; one binned into more is set up once, by the first tile that
    /// gets to it, and copied. Either way every tile sees the same setup.
    fn draw_bin(&self, bin: &[BinEntry], t: &mut Tile, s: &mut Scratch) -> u64 {
        let mut passed = 0;
        let mut i = 0;
        while i < bin.len() {
            let e = bin[i];
            let st = &self.states[e.state as usize];
            if e.item & FRAGS != 0 {
                let (n, p) = self.prims.draw_run(st, &bin[i..], t);
                passed += p;
                i += n;
                continue;
            }
            let run = bin[i..]
                .iter()
                .position(|n| n.state != e.state || n.item & FRAGS != 0)
                .unwrap_or(bin.len() - i);
            let ss = &self.info[e.state as usize].setup;
            let key = kernel::fast_key(st, t);
            let tkey = key.is_none().then(|| kernel_tex::tex_key(st, t)).flatten();
            let okey = (key.is_none() && tkey.is_none())
                .then(|| kernel_ops::ops_key(st, t))
                .flatten();
            for chunk in bin[i..i + run].chunks(CHUNK) {
                st.level.dispatch(SetupChunk {
                    scene: self,
                    ss,
                    chunk,
                    s,
                });
                match (key, tkey, okey) {
                    (Some(key), _, _) => passed += kernel::draw_run(st, key, &s.tris, &s.items, t),
                    (None, Some(k), _) => {
                        passed += kernel_tex::draw_run(st, k, &s.tris, &s.items, t)
                    }
                    (None, None, Some(k)) => {
                        passed += kernel_ops::draw_run(st, k, &s.tris, &s.items, t)
                    }
                    (None, None, None) => {
                        for n in &s.items {
                            if let Some(tri) = &s.tris[n.item as usize] {
                                passed += tile_tri::draw(st, tri, t);
                            }
                        }
                    }
                }
            }
            i += run;
        }
        passed
    }
}

/// Sets the triangles of a chunk of bin entries (all of one state) up into the scratch,
/// compiled per SIMD level (`setup::setup_into`).
struct SetupChunk<'a> {
    scene: &'a Scene,
    ss: &'a SetupState,
    chunk: &'a [BinEntry],
    s: &'a mut Scratch,
}

impl simd::Kernel for SetupChunk<'_> {
    type Output = ();

    #[inline(always)]
    fn run(self) {
        let SetupChunk {
            scene,
            ss,
            chunk,
            s,
        } = self;
        s.items.clear();
        for n in chunk {
            let k = s.items.len();
            if s.tris.len() == k {
                s.tris.push(Some(TriSetup::default()));
            }
            let out = s.tris[k].get_or_insert_with(TriSetup::default);
            let ok = match scene
                .shared
                .get(scene.records[n.item as usize].shared as usize)
            {
                None => scene.setup_into(ss, n.item, out),
                Some(slot) => scene.shared_setup(ss, n.item, slot, out),
            };
            if ok {
                s.items.push(BinEntry {
                    state: n.state,
                    item: k as u32,
                });
            }
        }
    }
}
