//! Fragments produced on the calling thread (points, lines, pixel rectangles) and binned per
//! tile: each tile receives only its own fragments, in order, and runs them through the
//! generic fragment path.

use super::RenderState;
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
