//! One tile of the framebuffer: every buffer's pixels for a TILE_SIZE x TILE_SIZE square.
//! Tiles at the right and top edges are partly outside the framebuffer; only `w` x `h` of
//! their pixels are used. Rows inside a tile are always TILE_SIZE pixels apart.
//!
//! Deferred clears: a glClear that covers a whole tile with a full writemask (spec 4.2.3: every
//! pixel gets the clear value) only records the value in [`Pending`]; the pixels are written
//! by [`Tile::materialize`] when something draws into the tile, or never, when the tile is
//! cleared again or presented first (the presentation converts the value once). Whoever reads
//! or writes a buffer's pixels directly calls `materialize` first, or reads through
//! [`Tile::color_run`] / [`Tile::depth_run`] / [`Tile::stencil_run`], which see the pending
//! value. `Framebuffer::tiles_mut` materializes every tile; only the renderer takes tiles
//! without (`Framebuffer::tiles_mut_deferred`) and materializes the ones it draws into.
//!
//! Deferred copies: glXSwapBuffers exchanges the two colour buffers instead of copying the
//! back one into the front one, and marks the back buffer as a copy of the new front buffer
//! ([`Pending::back_is_front`]). The back buffer then reads as the front buffer, which is what
//! Mesa's swap (a copy) leaves, and the 16 KiB of the copy are only written when something
//! draws into or writes the tile before a full clear of the back buffer: a frame that starts
//! with glClear, as nearly every double-buffered program's does, never copies.

use super::FramebufferConfig;

/// Width and height of a tile in pixels.
pub const TILE_SIZE: usize = 64;
/// Pixels stored per tile.
pub const TILE_PIXELS: usize = TILE_SIZE * TILE_SIZE;

/// Clear values recorded for a whole tile and not yet written (see the module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Pending {
    /// Front and back colour.
    pub color: [Option<u32>; 2],
    pub depth: Option<u32>,
    pub stencil: Option<u8>,
    /// The back colour buffer holds a copy of the front one (its own pixels and
    /// `color[1]` are stale).
    pub back_is_front: bool,
}

impl Pending {
    pub fn is_empty(&self) -> bool {
        *self == Pending::default()
    }
}

#[derive(Clone, Debug)]
pub struct Tile {
    /// Window coordinates of the tile's lower-left pixel.
    pub x0: i32,
    pub y0: i32,
    /// Pixels of the tile inside the framebuffer.
    pub w: u32,
    pub h: u32,
    /// Front and back colour, RGBA8 packed with R in the low byte (back empty when the
    /// framebuffer is single-buffered).
    pub color: [Vec<u32>; 2],
    /// Depth as unsigned integers of `depth_bits` bits (empty without a depth buffer).
    pub depth: Vec<u32>,
    /// Stencil (empty without a stencil buffer).
    pub stencil: Vec<u8>,
    /// Accumulation RGBA, signed 16-bit fixed point: 32767 is 1.0 (empty without one).
    pub accum: Vec<[i16; 4]>,
    /// Clears not yet written into `color`, `depth`, `stencil`.
    pending: Pending,
}

/// A run of one buffer's pixels: stored values, or `n` copies of a pending clear value.
#[derive(Clone, Copy, Debug)]
pub enum Run<'a, T> {
    Data(&'a [T]),
    Fill(T, usize),
}

impl<'a, T: Copy> Run<'a, T> {
    fn of(data: &'a [T], pending: Option<T>, i: usize, n: usize) -> Self {
        match pending {
            Some(v) => Run::Fill(v, n),
            None => Run::Data(&data[i..i + n]),
        }
    }

    /// Calls `f` on each value of the run, in order.
    #[inline]
    pub fn for_each(self, f: impl FnMut(T)) {
        match self {
            Run::Data(d) => d.iter().copied().for_each(f),
            Run::Fill(v, n) => std::iter::repeat_n(v, n).for_each(f),
        }
    }
}

impl Tile {
    pub(super) fn new(config: &FramebufferConfig, x0: i32, y0: i32, w: u32, h: u32) -> Tile {
        let sized = |present: bool| if present { TILE_PIXELS } else { 0 };
        Tile {
            x0,
            y0,
            w,
            h,
            color: [vec![0; TILE_PIXELS], vec![0; sized(config.double_buffered)]],
            depth: vec![0; sized(config.depth_bits > 0)],
            stencil: vec![0; sized(config.stencil_bits > 0)],
            accum: vec![[0; 4]; sized(config.accum_bits > 0)],
            pending: Pending::default(),
        }
    }

    /// Index of window pixel (x, y), which must lie in this tile.
    #[inline]
    pub fn index(&self, x: i32, y: i32) -> usize {
        (y - self.y0) as usize * TILE_SIZE + (x - self.x0) as usize
    }

    /// The clears recorded for this tile and not yet written.
    pub fn pending(&self) -> &Pending {
        &self.pending
    }

    /// Writes the pending clears and copies into the buffers (before anything reads or writes
    /// them directly).
    #[inline]
    pub fn materialize(&mut self) {
        if !self.pending.is_empty() {
            self.write_pending();
        }
    }

    #[inline(never)]
    fn write_pending(&mut self) {
        let p = std::mem::take(&mut self.pending);
        for (b, c) in p.color.iter().enumerate() {
            if let Some(v) = c {
                simd::fill_u32(&mut self.color[b], *v);
            }
        }
        if p.back_is_front {
            let (front, back) = self.color.split_at_mut(1);
            back[0].copy_from_slice(&front[0]);
        }
        if let Some(d) = p.depth {
            simd::fill_u32(&mut self.depth, d);
        }
        if let Some(s) = p.stencil {
            self.stencil.fill(s);
        }
    }

    /// Records a clear of colour buffer `b` (0 front, 1 back) for the whole tile.
    pub(super) fn defer_color(&mut self, b: usize, v: u32) {
        if b == 0 && self.pending.back_is_front {
            // The back buffer keeps the front buffer's contents from before this clear.
            self.resolve_back();
        }
        if b == 1 {
            self.pending.back_is_front = false;
        }
        self.pending.color[b] = Some(v);
    }

    /// Ends `back_is_front`: the back buffer gets the front buffer's contents (its pending
    /// clear value, or a copy of its pixels).
    fn resolve_back(&mut self) {
        if !std::mem::take(&mut self.pending.back_is_front) {
            return;
        }
        match self.pending.color[0] {
            Some(v) => self.pending.color[1] = Some(v),
            None => {
                self.pending.color[1] = None;
                let (front, back) = self.color.split_at_mut(1);
                back[0].copy_from_slice(&front[0]);
            }
        }
    }

    pub(super) fn defer_depth(&mut self, v: u32) {
        self.pending.depth = Some(v);
    }

    pub(super) fn defer_stencil(&mut self, v: u8) {
        self.pending.stencil = Some(v);
    }

    /// glXSwapBuffers on a double-buffered tile: the front buffer gets the back buffer's
    /// contents and the back buffer keeps them (as after a copy), by exchanging the two
    /// buffers (with their pending clears) and marking the back one as a copy of the front.
    pub(super) fn swap_colors(&mut self) {
        if self.pending.back_is_front {
            // Both buffers already hold the same contents.
            return;
        }
        self.color.swap(0, 1);
        self.pending.color.swap(0, 1);
        match self.pending.color[0] {
            // A cleared front buffer: the back one is the same clear.
            Some(v) => self.pending.color[1] = Some(v),
            None => {
                self.pending.color[1] = None;
                self.pending.back_is_front = true;
            }
        }
    }

    /// Which colour buffer's storage holds buffer `b`'s contents.
    #[inline]
    fn color_source(&self, b: usize) -> usize {
        if b == 1 && self.pending.back_is_front {
            0
        } else {
            b
        }
    }

    /// Colour buffer `b`'s pixels `i..i + n`.
    #[inline]
    pub fn color_run(&self, b: usize, i: usize, n: usize) -> Run<'_, u32> {
        let s = self.color_source(b);
        Run::of(&self.color[s], self.pending.color[s], i, n)
    }

    /// Colour buffer `b`'s whole storage (`TILE_PIXELS` words, rows `TILE_SIZE` apart), or its
    /// pending clear value.
    #[inline]
    pub fn color_view(&self, b: usize) -> Run<'_, u32> {
        let s = self.color_source(b);
        let n = self.color[s].len();
        Run::of(&self.color[s], self.pending.color[s], 0, n)
    }

    /// Depth pixels `i..i + n`.
    #[inline]
    pub fn depth_run(&self, i: usize, n: usize) -> Run<'_, u32> {
        Run::of(&self.depth, self.pending.depth, i, n)
    }

    /// Stencil pixels `i..i + n`.
    #[inline]
    pub fn stencil_run(&self, i: usize, n: usize) -> Run<'_, u8> {
        Run::of(&self.stencil, self.pending.stencil, i, n)
    }
}
