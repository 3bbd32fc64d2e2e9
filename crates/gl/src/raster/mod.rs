//! The renderer: primitive setup, binning into tiles, tile workers (spec 3.3-3.6, 4.1).
//! Owner: raster.

mod cmds;

#[derive(Debug, Default)]
pub struct Renderer {}
