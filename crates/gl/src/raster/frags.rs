//! Fragments: those of pixel rectangles and bitmaps, produced on the calling thread and
//! binned per tile (each tile receives only its own fragments, in order, and runs them
//! through the generic fragment path), and where the tiles put the fragments of lines and
//! points (`Out`): straight into the tile's colour and depth buffers (`Direct`) for the
//! states the fast kernels handle (`kernel::fast_key`: no texturing, colour sum, fog, alpha or
//! stencil test, blending, logic op or colour mask), else through `fragment::process`
//! (`Generic`). Both give the same pixels: for those states `process` does the depth test and
//! writes the packed colour, which is what `Direct` does.

use super::kernel::FastKey;
use super::RenderState;
use crate::compare::compare;
use crate::fragment::{self, Attrs};
use crate::framebuffer::{Tile, TILE_SIZE};

/// One fragment with its depth-buffer value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FragRec {
    pub x: i32,
    pub y: i32,
    pub z: u32,
    pub color: [f32; 4],
    /// Antialiasing coverage (spec 3.12), multiplied into the alpha after texturing, colour
    /// sum and fog; 1 for aliased primitives.
    pub cov: f32,
}

/// Fragments of one primitive inside one tile. `attrs` is empty when the state needs nothing
/// but the colour (no texture, colour sum or fog), else parallel to `recs`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FragBatch {
    pub recs: Vec<FragRec>,
    pub attrs: Vec<Attrs>,
}

/// Whether fragments of this state need their full attributes.
pub fn needs_attrs(st: &RenderState) -> bool {
    st.texture.is_some() || st.color_sum || st.fog.is_some()
}

/// Collects fragments and splits them by tile (tile grid `tiles_x` across).
pub struct FragSink {
    pub rect: [i32; 4],
    pub full: bool,
    pub tiles_x: u32,
    pub per_tile: Vec<(u32, FragBatch)>,
}

impl FragSink {
    pub fn new(st: &RenderState) -> FragSink {
        FragSink {
            rect: st.write_rect(),
            full: needs_attrs(st),
            tiles_x: st.fb_width.div_ceil(TILE_SIZE as u32),
            per_tile: Vec::new(),
        }
    }

    /// Adds a fragment at window (x, y); fragments outside the write rectangle are dropped.
    pub fn push(&mut self, x: i32, y: i32, z: u32, a: &Attrs) {
        self.push_covered(x, y, z, a, 1.0);
    }

    /// Adds a fragment of an antialiased primitive covering `cov` of its pixel.
    pub fn push_covered(&mut self, x: i32, y: i32, z: u32, a: &Attrs, cov: f32) {
        let r = self.rect;
        if x < r[0] || y < r[1] || x >= r[2] || y >= r[3] {
            return;
        }
        let tile = (y as u32 / TILE_SIZE as u32) * self.tiles_x + x as u32 / TILE_SIZE as u32;
        let batch = match self.per_tile.iter_mut().rev().find(|(t, _)| *t == tile) {
            Some((_, b)) => b,
            None => {
                self.per_tile.push((tile, FragBatch::default()));
                &mut self.per_tile.last_mut().expect("just pushed").1
            }
        };
        let mut color = a.color;
        if !self.full {
            color[3] *= cov;
        }
        batch.recs.push(FragRec {
            x,
            y,
            z,
            color,
            cov,
        });
        if self.full {
            batch.attrs.push(*a);
        }
    }
}

/// Runs a tile's fragments through the fragment stage; returns how many passed.
pub fn draw(st: &RenderState, b: &FragBatch, t: &mut Tile) -> u64 {
    let mut passed = 0;
    for (i, r) in b.recs.iter().enumerate() {
        if r.x < t.x0 || r.y < t.y0 || r.x >= t.x0 + t.w as i32 || r.y >= t.y0 + t.h as i32 {
            continue;
        }
        let c = match b.attrs.get(i) {
            Some(a) => {
                let mut c = fragment::shade(st, a);
                c[3] *= r.cov;
                c
            }
            None => r.color,
        };
        if fragment::process(st, t, r.x, r.y, r.z, c) {
            passed += 1;
        }
    }
    passed
}

/// Where a tile's line and point fragments go.
pub(super) trait Out {
    /// Whether the state reads the fragments' whole attributes (texturing, colour sum or fog,
    /// `needs_attrs`): the rasterizer then shades them (`fragment::shade`) before `put`.
    fn full(&self) -> bool;
    /// Whether `put` reads the depth value.
    fn needs_z(&self) -> bool;
    /// A fragment at window (x, y) inside the tile with depth-buffer value `z` and colour
    /// `c` (after shading and coverage), `packed` being `fragment::pack(c)`.
    fn put(&mut self, x: i32, y: i32, z: u32, c: [f32; 4], packed: u32);
}

/// Direct writes for the states `kernel::fast_key` allows: the depth test and the packed
/// colour into the one colour buffer drawn.
pub(super) struct Direct<'a> {
    color: &'a mut [u32],
    depth: &'a mut [u32],
    /// The depth function (None: no test) and whether depth is written.
    depth_func: Option<u32>,
    depth_write: bool,
    x0: i32,
    y0: i32,
    /// Fragments that passed the depth test.
    pub(super) passed: u64,
}

impl<'a> Direct<'a> {
    pub(super) fn new(key: FastKey, t: &'a mut Tile) -> Direct<'a> {
        let (x0, y0) = (t.x0, t.y0);
        let Tile { color, depth, .. } = t;
        Direct {
            color: &mut color[key.buf],
            depth,
            // `fast_key`'s depth function 0: no test.
            depth_func: (key.df != 0).then_some(key.df),
            depth_write: key.dw,
            x0,
            y0,
            passed: 0,
        }
    }
}

impl Out for Direct<'_> {
    fn full(&self) -> bool {
        false
    }

    fn needs_z(&self) -> bool {
        self.depth_func.is_some()
    }

    #[inline]
    fn put(&mut self, x: i32, y: i32, z: u32, _c: [f32; 4], packed: u32) {
        let i = (y - self.y0) as usize * TILE_SIZE + (x - self.x0) as usize;
        if let Some(f) = self.depth_func {
            if !compare(f, z, self.depth[i]) {
                return;
            }
            if self.depth_write {
                self.depth[i] = z;
            }
        }
        self.color[i] = packed;
        self.passed += 1;
    }
}

/// The generic fragment path (`fragment::process`), for every state.
pub(super) struct Generic<'a> {
    st: &'a RenderState,
    t: &'a mut Tile,
    full: bool,
    /// Fragments that passed the depth test.
    pub(super) passed: u64,
}

impl<'a> Generic<'a> {
    pub(super) fn new(st: &'a RenderState, t: &'a mut Tile) -> Generic<'a> {
        Generic {
            st,
            t,
            full: needs_attrs(st),
            passed: 0,
        }
    }
}

impl Out for Generic<'_> {
    fn full(&self) -> bool {
        self.full
    }

    fn needs_z(&self) -> bool {
        true
    }

    fn put(&mut self, x: i32, y: i32, z: u32, c: [f32; 4], _packed: u32) {
        if fragment::process(self.st, self.t, x, y, z, c) {
            self.passed += 1;
        }
    }
}
