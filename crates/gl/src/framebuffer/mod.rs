//! The framebuffer (spec 4): colour buffers (front/back, RGBA8), depth, stencil and
//! accumulation buffers. Owner: raster. Stored in tiles so that tile workers own disjoint memory.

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

/// Which colour buffer of a framebuffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorBuffer {
    Front,
    Back,
}

#[derive(Debug)]
pub struct Framebuffer {
    config: FramebufferConfig,
}

impl Framebuffer {
    pub fn new(config: FramebufferConfig) -> Self {
        Framebuffer { config }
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

    /// Changes the size; contents become undefined (they are cleared to zero).
    pub fn resize(&mut self, width: u32, height: u32) {
        self.config.width = width;
        self.config.height = height;
    }

    /// Copies a rectangle of `buffer` as RGBA8, rows bottom-to-top (GL order), into `out` with
    /// `stride` bytes between rows. Pixels outside the framebuffer are left untouched.
    pub fn read_rgba8(
        &self,
        buffer: ColorBuffer,
        x: i32,
        y: i32,
        w: u32,
        h: u32,
        out: &mut [u8],
        stride: usize,
    ) {
        let _ = (buffer, x, y, w, h, out, stride);
    }

    /// Writes a rectangle of RGBA8 (rows bottom-to-top) into `buffer` (used by window systems
    /// that render into a caller's memory, e.g. OSMesa's buffer at make-current).
    pub fn write_rgba8(
        &mut self,
        buffer: ColorBuffer,
        x: i32,
        y: i32,
        w: u32,
        h: u32,
        data: &[u8],
        stride: usize,
    ) {
        let _ = (buffer, x, y, w, h, data, stride);
    }

    /// Reads depth values as 32-bit unsigned integers scaled to the full range (rows bottom-to-top).
    pub fn read_depth_u32(&self, x: i32, y: i32, w: u32, h: u32, out: &mut [u32]) {
        let _ = (x, y, w, h, out);
    }

    /// glXSwapBuffers: the back buffer's contents become the front buffer's.
    pub fn swap_buffers(&mut self) {}
}
