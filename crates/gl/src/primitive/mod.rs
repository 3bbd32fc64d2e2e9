//! Primitive processing between the vertex stage and the rasterizer (spec 2.11-2.14, 3.3-3.5):
//! transformation to clip and window coordinates, clipping, primitive assembly for the ten
//! Begin modes, facing, culling, polygon mode, polygon offset and flat shading. Owner: vertex.
//!
//! The vertex stage hands a structure-of-arrays batch ([`Batch`], `batch.rs`) and a
//! [`Setup`] snapshot of the transformation state to [`Pipe::run`], which transforms the whole
//! batch in tight loops, assembles primitives and sends them to a [`Target`]: the renderer,
//! the feedback buffer or the selection hit recorder (spec 5.2, 5.3).

mod assemble;
pub(crate) mod batch;
mod clip;
pub(crate) mod feedback;
pub(crate) mod lighting;
pub(crate) mod lighting_batch;
mod polygon;
pub(crate) mod select;
pub(crate) mod setup;
pub(crate) mod target;
pub(crate) mod texgen;
pub(crate) mod transform;

#[cfg(test)]
mod lighting_tests;
#[cfg(test)]
pub(crate) mod tests;
#[cfg(test)]
mod texgen_tests;

pub(crate) use assemble::Carry;
pub use batch::Batch;
pub(crate) use batch::VertexAttribs;
pub(crate) use setup::Setup;
pub(crate) use target::Target;

use crate::raster::RasterVertex;

/// A vertex in clip coordinates with everything clipping interpolates (spec 2.12, 2.14.8).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct ClipVertex {
    pub clip: [f32; 4],
    /// Eye coordinates: user clip planes are evaluated on them (spec 2.12).
    pub eye: [f32; 4],
    /// Attributes (colours, texture coordinates, fog, point size); `win` is filled after
    /// projection.
    pub rv: RasterVertex,
    /// Edge flag: the edge starting at this vertex is a boundary edge (spec 2.6.2).
    pub edge: bool,
    /// Back-face primary and secondary colours (two-sided lighting).
    pub back: [[f32; 4]; 2],
}

/// Scratch buffers of the primitive pipeline, kept between batches so that steady-state
/// drawing does not allocate.
#[derive(Debug, Default)]
pub(crate) struct Pipe {
    pub(crate) eye: Vec<[f32; 4]>,
    pub(crate) clip: Vec<[f32; 4]>,
    pub(crate) codes: Vec<u32>,
    /// 1 / w_clip per vertex (see `Pipe::transform`).
    pub(crate) inv_w: Vec<f32>,
    pub(crate) rv: Vec<RasterVertex>,
    /// Back-face colours per vertex, with two-sided lighting only.
    pub(crate) back: Vec<[[f32; 4]; 2]>,
    /// Front-face lit colours per vertex, with lighting only.
    pub(crate) lit: Vec<[[f32; 4]; 2]>,
    poly_a: Vec<ClipVertex>,
    poly_b: Vec<ClipVertex>,
    win: Vec<RasterVertex>,
    win_edges: Vec<bool>,
    win_back: Vec<[[f32; 4]; 2]>,
    idx: Vec<usize>,
    /// Line-stipple counter carried along a strip across batch flushes (spec 3.4.2).
    pub(crate) stipple: u32,
}
