//! The `vertex` commands: entry points called by `Context::dispatch`.

use crate::context::Context;
#[allow(unused_imports)]
use crate::types::*;

impl Context {
    pub(crate) fn cmd_begin(&mut self, mode: u32) {
        let _ = (mode,);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_end(&mut self) {
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_vertex(&mut self, v: [f32; 4]) {
        let _ = (v,);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_color(&mut self, c: [f32; 4]) {
        let _ = (c,);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_secondary_color(&mut self, c: [f32; 3]) {
        let _ = (c,);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_normal(&mut self, n: [f32; 3]) {
        let _ = (n,);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_tex_coord(&mut self, unit: u32, t: [f32; 4]) {
        let _ = (unit, t);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_multi_tex_coord(&mut self, target: u32, t: [f32; 4]) {
        let _ = (target, t);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_fog_coord(&mut self, f: f32) {
        let _ = (f,);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_edge_flag(&mut self, flag: bool) {
        let _ = (flag,);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_index(&mut self, i: f32) {
        let _ = (i,);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_rect(&mut self, r: [f32; 4]) {
        let _ = (r,);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_draw_arrays(
        &mut self,
        mode: u32,
        first: i32,
        count: i32,
        arrays: ClientArrays,
    ) {
        let _ = (mode, first, count, arrays);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_draw_elements(
        &mut self,
        mode: u32,
        count: i32,
        indices: Indices,
        arrays: ClientArrays,
    ) {
        let _ = (mode, count, indices, arrays);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_array_element(&mut self, i: i32, arrays: ClientArrays) {
        let _ = (i, arrays);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_raster_pos(&mut self, v: [f32; 4]) {
        let _ = (v,);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_window_pos(&mut self, v: [f32; 3]) {
        let _ = (v,);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_render_mode(&mut self, mode: u32) -> Reply {
        let _ = (mode,);
        // TODO(owner: vertex)
        Reply::None
    }
    pub(crate) fn cmd_select_buffer(&mut self, size: i32) {
        let _ = (size,);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_feedback_buffer(&mut self, size: i32, kind: u32) {
        let _ = (size, kind);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_init_names(&mut self) {
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_load_name(&mut self, name: u32) {
        let _ = (name,);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_push_name(&mut self, name: u32) {
        let _ = (name,);
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_pop_name(&mut self) {
        // TODO(owner: vertex)
    }
    pub(crate) fn cmd_pass_through(&mut self, token: f32) {
        let _ = (token,);
        // TODO(owner: vertex)
    }
}
