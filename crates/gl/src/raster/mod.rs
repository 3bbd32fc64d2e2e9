//! The renderer: primitive setup, binning into tiles, tile workers (spec 3.3-3.6, 4.1).
//! Owner: raster.
//!
//! Contract with the vertex stage (owner: vertex) and the pixel module (owner: pixel):
//! primitives arrive already clipped, culled, offset (polygon offset is added to z), with flat
//! shading applied (all vertices carry the provoking vertex's colours), in window coordinates.
//! The renderer bins them; `Context::flush_rendering` (cmd_flush / cmd_finish / reads) draws them.

mod cmds;

use std::sync::Arc;

/// Texture units the context exposes (GL_MAX_TEXTURE_UNITS).
pub const MAX_TEXTURE_UNITS: usize = 4;

/// One vertex after the vertex stage, in window coordinates.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RasterVertex {
    /// x, y in pixels (lower-left origin), z in [0,1] after the depth range (plus polygon offset),
    /// w = 1/w_clip for perspective-correct interpolation (spec 3.5.1).
    pub win: [f32; 4],
    /// Primary colour (already chosen front/back, clamped to [0,1]).
    pub color: [f32; 4],
    /// Secondary colour (alpha unused).
    pub secondary: [f32; 4],
    /// Texture coordinates s, t, r, q per unit (not divided by q).
    pub tex: [[f32; 4]; MAX_TEXTURE_UNITS],
    /// Fog coordinate or eye distance, as the fog stage will use it.
    pub fog: f32,
    /// Derived point size (point parameters applied), for points.
    pub point_size: f32,
}

/// One fragment produced by a pixel operation (DrawPixels, Bitmap, CopyPixels): it goes through
/// the same per-fragment operations as rasterized primitives (spec 3.6.4, 3.7).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Fragment {
    pub x: i32,
    pub y: i32,
    pub z: f32,
    pub color: [f32; 4],
    pub tex: [f32; 4],
    pub fog: f32,
}

/// Snapshot of everything rasterization and the fragment stage read from GL state. Built from
/// `State` when `Context::render_state_dirty` is set; shared by all binned primitives.
#[derive(Clone, Debug, Default)]
pub struct RenderState {}

#[derive(Debug, Default)]
pub struct Renderer {
    /// Samples that passed the depth test since the renderer was created (spec 4.1.7; 1 per
    /// fragment without multisampling). Added by pixel for occlusion queries: the fragment
    /// stage adds to it as tiles are drawn (owner: raster).
    pub(crate) samples_passed: u64,
}

impl Renderer {
    /// The samples-passed count (see the field); complete after `Context::flush_rendering`.
    pub(crate) fn samples_passed(&self) -> u64 {
        self.samples_passed
    }

    /// Bins a filled triangle (counter-clockwise or not: facing was decided by the vertex stage).
    pub(crate) fn triangle(
        &mut self,
        st: &Arc<RenderState>,
        v0: &RasterVertex,
        v1: &RasterVertex,
        v2: &RasterVertex,
    ) {
        let _ = (st, v0, v1, v2);
    }

    /// Bins a line segment; `stipple_counter` is the line-stipple counter s at its first fragment
    /// (spec 3.4.2). Returns the counter after its last fragment.
    pub(crate) fn line(
        &mut self,
        st: &Arc<RenderState>,
        v0: &RasterVertex,
        v1: &RasterVertex,
        stipple_counter: u32,
    ) -> u32 {
        let _ = (st, v0, v1);
        stipple_counter
    }

    /// Bins a point of size `v.point_size`.
    pub(crate) fn point(&mut self, st: &Arc<RenderState>, v: &RasterVertex) {
        let _ = (st, v);
    }

    /// Bins fragments of a pixel rectangle or bitmap.
    pub(crate) fn fragments(&mut self, st: &Arc<RenderState>, frags: Vec<Fragment>) {
        let _ = (st, frags);
    }
}

impl crate::context::Context {
    /// The render-state snapshot for the current GL state (rebuilt when dirty).
    pub(crate) fn render_state(&mut self) -> Arc<RenderState> {
        self.render_state_dirty = false;
        Arc::new(RenderState::default())
    }

    /// Draws everything binned so far into the bound framebuffer.
    pub(crate) fn flush_rendering(&mut self) {}
}
