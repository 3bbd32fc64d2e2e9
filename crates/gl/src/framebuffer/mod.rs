//! The framebuffer (spec 4): colour buffers (front/back, RGBA8), depth, stencil and
//! accumulation buffers. Owner: raster.
//!
//! Why tiles: the renderer's workers each own one [`Tile`] (64x64 pixels of every buffer), so
//! they draw in parallel into disjoint memory with no locking and no unsafe code. Pixel
//! ownership (spec 4.1.1) is "every pixel inside the framebuffer".
//!
//! Storage: colour is packed RGBA8 in a `u32` (R in the low byte); depth is an unsigned
//! integer of `depth_bits` bits (spec 2.11.1: window z in [0,1] maps to [0, 2^n - 1]);
//! stencil is 8 bits; accumulation is signed 16 bits per channel holding values in [-1,1]
//! (spec 4.2.4). Coordinates are GL window coordinates: (0,0) is the lower-left pixel.

pub mod access;
pub mod accum;
pub mod clear;
#[cfg(test)]
mod gl_tests;
#[cfg(test)]
mod swap_tests;
mod tile;

pub use tile::{Pending, Run, Tile, TILE_SIZE};

use std::sync::{Arc, Mutex};

/// A framebuffer shared between the window-system binding and the contexts drawing into it.
pub type SharedFramebuffer = Arc<Mutex<Framebuffer>>;

/// What a drawable has: the window system's visual / FBConfig / OSMesa format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FramebufferConfig {
    pub width: u32,
    pub height: u32,
    /// 0, 16, 24 or 32.
    pub depth_bits: u8,
    /// 0 or 8.
    pub stencil_bits: u8,
    /// Bits per channel of the accumulation buffer: 0 or 16.
    pub accum_bits: u8,
    /// Bits of destination alpha: 0 or 8.
    pub alpha_bits: u8,
    pub double_buffered: bool,
}

impl Default for FramebufferConfig {
    fn default() -> Self {
        FramebufferConfig {
            width: 1,
            height: 1,
            depth_bits: 24,
            stencil_bits: 8,
            accum_bits: 16,
            alpha_bits: 8,
            double_buffered: false,
        }
    }
}

impl FramebufferConfig {
    /// The largest depth value: 2^depth_bits - 1 (0 without a depth buffer).
    pub fn depth_max(&self) -> u32 {
        match self.depth_bits {
            0 => 0,
            b if b >= 32 => u32::MAX,
            b => (1u32 << b) - 1,
        }
    }
}

/// Which colour buffer of a framebuffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorBuffer {
    Front,
    Back,
}

impl ColorBuffer {
    /// Index into [`Tile::color`].
    pub fn index(self) -> usize {
        match self {
            ColorBuffer::Front => 0,
            ColorBuffer::Back => 1,
        }
    }
}

pub struct Framebuffer {
    config: FramebufferConfig,
    tiles_x: u32,
    tiles_y: u32,
    tiles: Vec<Tile>,
    /// See `contents_epoch`.
    epoch: u64,
}

/// The next `Framebuffer::contents_epoch`.
static NEXT_EPOCH: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

impl std::fmt::Debug for Framebuffer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Framebuffer")
            .field("config", &self.config)
            .finish_non_exhaustive()
    }
}

impl Framebuffer {
    /// A framebuffer with every buffer cleared to zero. Sizes are clamped to at least 1x1
    /// (and at most 16384x16384, GL_MAX_VIEWPORT_DIMS).
    pub fn new(config: FramebufferConfig) -> Self {
        let mut fb = Framebuffer {
            config,
            tiles_x: 0,
            tiles_y: 0,
            tiles: Vec::new(),
            epoch: 0,
        };
        fb.resize(config.width, config.height);
        fb
    }

    pub fn shared(config: FramebufferConfig) -> SharedFramebuffer {
        Arc::new(Mutex::new(Self::new(config)))
    }

    pub fn config(&self) -> &FramebufferConfig {
        &self.config
    }

    pub fn width(&self) -> u32 {
        self.config.width
    }

    pub fn height(&self) -> u32 {
        self.config.height
    }

    /// Tiles across and down.
    pub fn tile_grid(&self) -> (u32, u32) {
        (self.tiles_x, self.tiles_y)
    }

    /// The tiles, row by row from the bottom. Their buffers may have deferred clears: read
    /// them through `Tile::color_run` and friends, or see `Tile::pending`.
    pub fn tiles(&self) -> &[Tile] {
        &self.tiles
    }

    /// The tiles with every deferred clear written, for code that reads or writes their
    /// buffers directly.
    pub fn tiles_mut(&mut self) -> &mut [Tile] {
        self.materialize();
        &mut self.tiles
    }

    /// The tiles as they are, deferred clears included: for the renderer, which calls
    /// `Tile::materialize` on each tile it draws into (and leaves the others cleared for free).
    pub fn tiles_mut_deferred(&mut self) -> &mut [Tile] {
        &mut self.tiles
    }

    /// Takes the tiles out, leaving none, for the renderer's pipeline: it draws them on its
    /// threads while one of them holds this framebuffer's lock, then gives them back with
    /// `return_tiles` before unlocking, so nobody else ever sees the framebuffer without them.
    pub fn lend_tiles(&mut self) -> Vec<Tile> {
        std::mem::take(&mut self.tiles)
    }

    /// Puts back the tiles `lend_tiles` took (all of them, in their order).
    pub fn return_tiles(&mut self, tiles: Vec<Tile>) {
        debug_assert_eq!(tiles.len(), (self.tiles_x * self.tiles_y) as usize);
        self.tiles = tiles;
        self.epoch = NEXT_EPOCH.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    }

    /// A number no other framebuffer has, renewed by every resize (after which the contents
    /// are new): a copy of the colour buffers taken at one epoch still matches them at the same
    /// epoch, as far as nothing was drawn since (what remote mode's frames rely on to write
    /// only the tiles that changed).
    pub fn contents_epoch(&self) -> u64 {
        self.epoch
    }

    /// Writes every deferred clear (in parallel).
    pub fn materialize(&mut self) {
        use rayon::prelude::*;
        if self.tiles.iter().any(|t| !t.pending().is_empty()) {
            self.tiles.par_iter_mut().for_each(Tile::materialize);
        }
    }

    /// Changes the size; contents become undefined (they are cleared to zero).
    pub fn resize(&mut self, width: u32, height: u32) {
        let width = width.clamp(1, 16384);
        let height = height.clamp(1, 16384);
        self.config.width = width;
        self.config.height = height;
        let ts = TILE_SIZE as u32;
        self.tiles_x = width.div_ceil(ts);
        self.tiles_y = height.div_ceil(ts);
        let mut tiles = Vec::with_capacity((self.tiles_x * self.tiles_y) as usize);
        for ty in 0..self.tiles_y {
            for tx in 0..self.tiles_x {
                let x0 = tx * ts;
                let y0 = ty * ts;
                tiles.push(Tile::new(
                    &self.config,
                    x0 as i32,
                    y0 as i32,
                    (width - x0).min(ts),
                    (height - y0).min(ts),
                ));
            }
        }
        self.tiles = tiles;
    }

    /// Whether `buffer` exists (the back buffer only when double-buffered).
    pub fn has_buffer(&self, buffer: ColorBuffer) -> bool {
        buffer == ColorBuffer::Front || self.config.double_buffered
    }

    /// glXSwapBuffers: the back buffer's contents become the front buffer's, and the back
    /// buffer keeps them, as Mesa's copy does (GLX 1.4 section 3.3.10 leaves the back buffer
    /// undefined; programs and piglit read it back). No pixel is copied: the buffers are
    /// exchanged and the back one marked as a copy of the front one, written only when it is
    /// drawn into before being cleared (see `tile`).
    pub fn swap_buffers(&mut self) {
        if !self.config.double_buffered {
            return;
        }
        for t in &mut self.tiles {
            t.swap_colors();
        }
    }
}
