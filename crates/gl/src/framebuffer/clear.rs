//! glClear's buffer writes (spec 4.2.3): every pixel of the rectangle (the scissor box when
//! scissoring, else the whole framebuffer) gets the clear value, under the colour
//! writemask, depth writemask and stencil writemask. Tiles are cleared in parallel.
//!
//! A buffer of a tile that the rectangle covers entirely, cleared with a full writemask, is
//! not written: the value is recorded as a deferred clear (see `tile`), so a frame's clear
//! costs nothing in the tiles it then draws nothing into.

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
    /// tile-relative coordinates. The tiles' deferred clears are written first.
    pub fn par_tiles_in(
        &mut self,
        rect: [i32; 4],
        f: impl Fn(&mut Tile, usize, usize, usize, usize) + Sync + Send,
    ) {
        self.par_tiles_in_deferred(rect, |t, x0, y0, x1, y1| {
            t.materialize();
            f(t, x0, y0, x1, y1)
        });
    }

    /// `par_tiles_in` without writing the deferred clears.
    fn par_tiles_in_deferred(
        &mut self,
        rect: [i32; 4],
        f: impl Fn(&mut Tile, usize, usize, usize, usize) + Sync + Send,
    ) {
        self.tiles.par_iter_mut().for_each(|t| {
            if let Some((x0, y0, x1, y1)) = part(t, rect) {
                f(t, x0, y0, x1, y1);
            }
        });
    }

    /// Clears `rect` (x0, y0, x1, y1 exclusive).
    pub fn clear(&mut self, rect: [i32; 4], v: &ClearValues) {
        let v = *v;
        // First, in one cheap pass on this thread, the whole tiles' deferred clears; the
        // parallel pass (which defers them again, to the same values) only when something is
        // left to write: a frame's full clear never wakes the workers.
        let mut rest = false;
        for t in &mut self.tiles {
            if let Some(p) = part(t, rect) {
                rest |= !whole(t, p) || defer(t, v) != ClearValues::default();
            }
        }
        if !rest {
            return;
        }
        self.par_tiles_in_deferred(rect, move |t, x0, y0, x1, y1| {
            let v = if whole(t, (x0, y0, x1, y1)) {
                defer(t, v)
            } else {
                v
            };
            if v == ClearValues::default() {
                return;
            }
            t.materialize();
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

/// The part of `rect` (window coordinates, exclusive) inside tile `t`, in tile coordinates.
fn part(t: &Tile, rect: [i32; 4]) -> Option<(usize, usize, usize, usize)> {
    let x0 = rect[0].max(t.x0);
    let y0 = rect[1].max(t.y0);
    let x1 = rect[2].min(t.x0 + t.w as i32);
    let y1 = rect[3].min(t.y0 + t.h as i32);
    (x0 < x1 && y0 < y1).then(|| {
        (
            (x0 - t.x0) as usize,
            (y0 - t.y0) as usize,
            (x1 - t.x0) as usize,
            (y1 - t.y0) as usize,
        )
    })
}

/// Whether `part` (tile coordinates) is all of tile `t`.
fn whole(t: &Tile, part: (usize, usize, usize, usize)) -> bool {
    part == (0, 0, t.w as usize, t.h as usize)
}

/// Records the clears of `v` that cover the whole tile `t` with a full writemask as deferred,
/// and returns what is left to write.
fn defer(t: &mut Tile, mut v: ClearValues) -> ClearValues {
    if let Some((c, mask, bufs)) = v.color {
        if mask == !0 {
            // The back buffer first: a back buffer that is a copy of the front one is then
            // cleared, not copied, when both are.
            for (b, on) in bufs.iter().enumerate().rev() {
                if *on && !t.color[b].is_empty() {
                    t.defer_color(b, c);
                }
            }
            v.color = None;
        }
    }
    if let Some(d) = v.depth {
        if !t.depth.is_empty() {
            t.defer_depth(d);
        }
        v.depth = None;
    }
    if let Some((s, 0xff)) = v.stencil {
        if !t.stencil.is_empty() {
            t.defer_stencil(s);
        }
        v.stencil = None;
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::access::pack_rgba8;
    use crate::framebuffer::{ColorBuffer, FramebufferConfig};

    fn fb() -> Framebuffer {
        Framebuffer::new(FramebufferConfig {
            width: 100,
            height: 70,
            double_buffered: true,
            ..Default::default()
        })
    }

    fn color(f: &Framebuffer, b: ColorBuffer, x: i32, y: i32) -> [u8; 4] {
        let mut p = [0u8; 4];
        f.read_rgba8(b, x, y, 1, 1, &mut p, 4);
        p
    }

    fn all(c: [u8; 4], d: u32, s: u8) -> ClearValues {
        ClearValues {
            color: Some((pack_rgba8(c), !0, [false, true])),
            depth: Some(d),
            stencil: Some((s, 0xff)),
            accum: None,
        }
    }

    #[test]
    fn whole_tiles_are_deferred_and_read_as_cleared() {
        let mut f = fb();
        f.clear([0, 0, 100, 70], &all([1, 2, 3, 4], 77, 5));
        // Every tile lies inside the rectangle: nothing was written, all is pending.
        assert!(f
            .tiles()
            .iter()
            .all(|t| t.pending().color[1] == Some(pack_rgba8([1, 2, 3, 4]))
                && t.pending().depth == Some(77)
                && t.pending().stencil == Some(5)
                && t.pending().color[0].is_none()));
        assert_eq!(color(&f, ColorBuffer::Back, 99, 69), [1, 2, 3, 4]);
        assert_eq!(color(&f, ColorBuffer::Front, 99, 69), [0, 0, 0, 0]);
        let mut d = [0u32; 3];
        f.read_depth_u32(63, 10, 3, 1, &mut d);
        assert_eq!(d, [widen(77); 3]);
        let mut s = [0u8; 2];
        f.read_stencil(0, 0, 2, 1, &mut s);
        assert_eq!(s, [5, 5]);
        // A partial clear over pending values writes them first.
        f.clear([10, 10, 20, 20], &all([9, 9, 9, 9], 1, 2));
        assert!(f.tiles()[0].pending().is_empty());
        assert_eq!(color(&f, ColorBuffer::Back, 15, 15), [9, 9, 9, 9]);
        assert_eq!(color(&f, ColorBuffer::Back, 25, 25), [1, 2, 3, 4]);
        f.read_depth_u32(5, 5, 1, 1, &mut d[..1]);
        assert_eq!(d[0], widen(77));
        // A masked clear of a whole tile is written under its mask.
        let masked = ClearValues {
            color: Some((pack_rgba8([200, 200, 200, 200]), 0xff, [false, true])),
            stencil: Some((0xfa, 0x0f)),
            ..Default::default()
        };
        f.clear([64, 0, 100, 64], &masked);
        assert_eq!(color(&f, ColorBuffer::Back, 70, 5), [200, 2, 3, 4]);
        f.read_stencil(70, 5, 1, 1, &mut s[..1]);
        assert_eq!(s[0], 0x0a);
        // Direct access writes every pending clear; swap exchanges pending values too.
        f.clear([0, 0, 100, 70], &all([7, 7, 7, 7], 3, 3));
        f.swap_buffers();
        assert_eq!(color(&f, ColorBuffer::Front, 50, 50), [7, 7, 7, 7]);
        let t = &mut f.tiles_mut()[0];
        assert!(t.pending().is_empty());
        assert_eq!(t.color[0][0], pack_rgba8([7, 7, 7, 7]));
        assert_eq!((t.depth[4095], t.stencil[0]), (3, 3));
    }

    fn widen(d: u32) -> u32 {
        crate::framebuffer::access::widen_depth(d, 24)
    }
}
