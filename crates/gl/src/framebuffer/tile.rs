//! One tile of the framebuffer: every buffer's pixels for a TILE_SIZE x TILE_SIZE square.
//! Tiles at the right and top edges are partly outside the framebuffer; only `w` x `h` of
//! their pixels are used. Rows inside a tile are always TILE_SIZE pixels apart.

use super::FramebufferConfig;

/// Width and height of a tile in pixels.
pub const TILE_SIZE: usize = 64;
/// Pixels stored per tile.
pub const TILE_PIXELS: usize = TILE_SIZE * TILE_SIZE;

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
        }
    }

    /// Index of window pixel (x, y), which must lie in this tile.
    #[inline]
    pub fn index(&self, x: i32, y: i32) -> usize {
        (y - self.y0) as usize * TILE_SIZE + (x - self.x0) as usize
    }
}
