//! glClear's buffer writes (spec 4.2.3): every pixel of the rectangle (the scissor box when
//! scissoring, else the whole framebuffer) gets the clear value, under the colour
//! writemask, depth writemask and stencil writemask. Tiles are cleared in parallel.

use super::{Framebuffer, Tile, TILE_SIZE};
use rayon::prelude::*;

/// What a glClear writes; `None` leaves that buffer alone.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ClearValues {
    /// Packed RGBA8 colour, the writemask as bits of it, and the buffers (front, back).
    pub color: Option<(u32, u32, [bool; 2])>,
    /// Depth-buffer value.
    pub depth: Option<u32>,
    /// Stencil value and writemask.
    pub stencil: Option<(u8, u8)>,
    /// Accumulation value.
    pub accum: Option<[i16; 4]>,
}

impl Framebuffer {
    /// Runs `f(tile, x0, y0, x1, y1)` in parallel for every tile meeting the rectangle
    /// x0, y0, x1, y1 (exclusive, window coordinates), with the part inside the tile as
    /// tile-relative coordinates.
    pub fn par_tiles_in(
        &mut self,
        rect: [i32; 4],
        f: impl Fn(&mut Tile, usize, usize, usize, usize) + Sync + Send,
    ) {
        self.tiles.par_iter_mut().for_each(|t| {
            let x0 = rect[0].max(t.x0);
            let y0 = rect[1].max(t.y0);
            let x1 = rect[2].min(t.x0 + t.w as i32);
            let y1 = rect[3].min(t.y0 + t.h as i32);
            if x0 < x1 && y0 < y1 {
                let (tx, ty) = (t.x0, t.y0);
                f(
                    t,
                    (x0 - tx) as usize,
                    (y0 - ty) as usize,
                    (x1 - tx) as usize,
                    (y1 - ty) as usize,
                );
            }
        });
    }

    /// Clears `rect` (x0, y0, x1, y1 exclusive).
    pub fn clear(&mut self, rect: [i32; 4], v: &ClearValues) {
        let v = *v;
        self.par_tiles_in(rect, move |t, x0, y0, x1, y1| {
            for y in y0..y1 {
                let r = y * TILE_SIZE + x0..y * TILE_SIZE + x1;
                if let Some((c, mask, bufs)) = v.color {
                    for (b, on) in bufs.iter().enumerate() {
                        if *on && !t.color[b].is_empty() {
                            let row = &mut t.color[b][r.clone()];
                            if mask == !0 {
                                row.fill(c);
                            } else {
                                row.iter_mut().for_each(|p| *p = (*p & !mask) | (c & mask));
                            }
                        }
                    }
                }
                if let (Some(d), false) = (v.depth, t.depth.is_empty()) {
                    t.depth[r.clone()].fill(d);
                }
                if let (Some((s, m)), false) = (v.stencil, t.stencil.is_empty()) {
                    t.stencil[r.clone()]
                        .iter_mut()
                        .for_each(|p| *p = (*p & !m) | (s & m));
                }
                if let (Some(a), false) = (v.accum, t.accum.is_empty()) {
                    t.accum[r.clone()].fill(a);
                }
            }
        });
    }
}
