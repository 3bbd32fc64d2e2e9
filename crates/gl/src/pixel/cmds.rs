//! The `pixel` commands: entry points called by `Context::dispatch`.

use crate::context::Context;
#[allow(unused_imports)]
use crate::types::*;

impl Context {
    pub(crate) fn cmd_bitmap(
        &mut self,
        w: i32,
        h: i32,
        xorig: f32,
        yorig: f32,
        xmove: f32,
        ymove: f32,
        data: Option<Vec<u8>>,
    ) {
        let _ = (w, h, xorig, yorig, xmove, ymove, data);
        // TODO(owner: pixel)
    }
    pub(crate) fn cmd_draw_pixels(
        &mut self,
        w: i32,
        h: i32,
        format: u32,
        ty: u32,
        data: Option<Vec<u8>>,
    ) {
        let _ = (w, h, format, ty, data);
        // TODO(owner: pixel)
    }
    pub(crate) fn cmd_copy_pixels(&mut self, x: i32, y: i32, w: i32, h: i32, ty: u32) {
        let _ = (x, y, w, h, ty);
        // TODO(owner: pixel)
    }
    pub(crate) fn cmd_read_pixels(
        &mut self,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        format: u32,
        ty: u32,
        dest: Vec<u8>,
    ) -> Reply {
        let _ = (x, y, w, h, format, ty, dest);
        // TODO(owner: pixel)
        Reply::None
    }
}
