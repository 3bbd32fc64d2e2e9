//! Framebuffer control (spec 4.2; table 6.20): the draw buffer, the writemasks and clear
//! values of the colour and index buffers (the framebuffer half of GL_COLOR_BUFFER_BIT), and
//! the accumulation clear value (GL_ACCUM_BUFFER_BIT). The depth and stencil writemasks and
//! clear values are in `fragment::{DepthState, StencilState}`, the read buffer in
//! `pixel::PixelModeState`, following their attribute groups.

use crate::enums::*;

/// The framebuffer half of GL_COLOR_BUFFER_BIT.
#[derive(Clone, Debug, PartialEq)]
pub struct ColorBufferCtl {
    /// GL_DRAW_BUFFER: GL_BACK if double-buffered, else GL_FRONT (set at first make-current).
    pub draw_buffer: u32,
    /// GL_INDEX_WRITEMASK: all ones.
    pub index_writemask: u32,
    /// GL_COLOR_WRITEMASK r, g, b, a: all true.
    pub color_writemask: [bool; 4],
    /// GL_COLOR_CLEAR_VALUE: 0,0,0,0 (clamped to [0,1]).
    pub clear_color: [f32; 4],
    /// GL_INDEX_CLEAR_VALUE: 0.
    pub clear_index: f32,
}

impl Default for ColorBufferCtl {
    fn default() -> Self {
        ColorBufferCtl {
            draw_buffer: GL_FRONT,
            index_writemask: u32::MAX,
            color_writemask: [true; 4],
            clear_color: [0.0; 4],
            clear_index: 0.0,
        }
    }
}

/// GL_ACCUM_BUFFER_BIT.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct AccumState {
    /// GL_ACCUM_CLEAR_VALUE: 0,0,0,0 (clamped to [-1,1]).
    pub clear: [f32; 4],
}
