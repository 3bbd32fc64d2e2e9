//! Pixel state of the state module (spec 3.6; tables 6.20, 6.22): the pixel zoom and the read
//! buffer, which GL_PIXEL_MODE_BIT saves together with the transfer modes and maps.
//!
//! The pixel store modes (`State::pack`, `State::unpack`, GL_CLIENT_PIXEL_STORE_BIT), the
//! transfer modes (`State::pixel_transfer`) and the pixel maps (`State::pixel_maps`) are
//! fields of `State` whose types and setters live in `crate::pixel` (owner: pixel), so every
//! command moving pixels shares one implementation.

use crate::enums::*;

/// GL_READ_BUFFER and GL_ZOOM_X/Y: the part of GL_PIXEL_MODE_BIT defined here.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelModeState {
    /// GL_READ_BUFFER: GL_BACK if double-buffered, else GL_FRONT (set at first make-current).
    pub read_buffer: u32,
    /// GL_ZOOM_X: 1.
    pub zoom_x: f32,
    /// GL_ZOOM_Y: 1.
    pub zoom_y: f32,
}

impl Default for PixelModeState {
    fn default() -> Self {
        PixelModeState {
            read_buffer: GL_FRONT,
            zoom_x: 1.0,
            zoom_y: 1.0,
        }
    }
}
