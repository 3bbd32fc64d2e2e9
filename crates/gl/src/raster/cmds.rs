//! The `raster` commands: entry points called by `Context::dispatch`.

use crate::context::Context;
#[allow(unused_imports)]
use crate::types::*;

impl Context {
    pub(crate) fn cmd_clear(&mut self, mask: u32) {
        let _ = (mask,);
        // TODO(owner: raster)
    }
    pub(crate) fn cmd_accum(&mut self, op: u32, value: f32) {
        let _ = (op, value);
        // TODO(owner: raster)
    }
    pub(crate) fn cmd_flush(&mut self) {
        // TODO(owner: raster)
    }
    pub(crate) fn cmd_finish(&mut self) {
        // TODO(owner: raster)
    }
}
