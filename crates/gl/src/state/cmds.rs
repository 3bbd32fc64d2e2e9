//! The `state` commands: entry points called by `Context::dispatch`.

use crate::context::Context;
#[allow(unused_imports)]
use crate::types::*;

impl Context {
    pub(crate) fn cmd_enable(&mut self, cap: u32) {
        let _ = (cap,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_disable(&mut self, cap: u32) {
        let _ = (cap,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_enable_client_state(&mut self, array: u32) {
        let _ = (array,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_disable_client_state(&mut self, array: u32) {
        let _ = (array,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_matrix_mode(&mut self, mode: u32) {
        let _ = (mode,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_load_identity(&mut self) {
        // TODO(owner: state)
    }
    pub(crate) fn cmd_load_matrix(&mut self, m: [f32; 16]) {
        let _ = (m,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_mult_matrix(&mut self, m: [f32; 16]) {
        let _ = (m,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_load_transpose_matrix(&mut self, m: [f32; 16]) {
        let _ = (m,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_mult_transpose_matrix(&mut self, m: [f32; 16]) {
        let _ = (m,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_rotate(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        let _ = (angle, x, y, z);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_translate(&mut self, x: f32, y: f32, z: f32) {
        let _ = (x, y, z);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_scale(&mut self, x: f32, y: f32, z: f32) {
        let _ = (x, y, z);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        let _ = (l, r, b, t, n, f);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        let _ = (l, r, b, t, n, f);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_push_matrix(&mut self) {
        // TODO(owner: state)
    }
    pub(crate) fn cmd_pop_matrix(&mut self) {
        // TODO(owner: state)
    }
    pub(crate) fn cmd_active_texture(&mut self, texture: u32) {
        let _ = (texture,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_client_active_texture(&mut self, texture: u32) {
        let _ = (texture,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_viewport(&mut self, x: i32, y: i32, w: i32, h: i32) {
        let _ = (x, y, w, h);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_depth_range(&mut self, near: f64, far: f64) {
        let _ = (near, far);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_clip_plane(&mut self, plane: u32, eq: [f64; 4]) {
        let _ = (plane, eq);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_shade_model(&mut self, mode: u32) {
        let _ = (mode,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_front_face(&mut self, mode: u32) {
        let _ = (mode,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_cull_face(&mut self, mode: u32) {
        let _ = (mode,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_polygon_mode(&mut self, face: u32, mode: u32) {
        let _ = (face, mode);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_polygon_offset(&mut self, factor: f32, units: f32) {
        let _ = (factor, units);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_polygon_stipple(&mut self, pattern: Vec<u8>) {
        let _ = (pattern,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_line_width(&mut self, width: f32) {
        let _ = (width,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_line_stipple(&mut self, factor: i32, pattern: u16) {
        let _ = (factor, pattern);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_point_size(&mut self, size: f32) {
        let _ = (size,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_point_parameter(&mut self, pname: u32, params: Params) {
        let _ = (pname, params);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_light(&mut self, light: u32, pname: u32, params: Params) {
        let _ = (light, pname, params);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_light_model(&mut self, pname: u32, params: Params) {
        let _ = (pname, params);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_material(&mut self, face: u32, pname: u32, params: Params) {
        let _ = (face, pname, params);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_color_material(&mut self, face: u32, mode: u32) {
        let _ = (face, mode);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_fog(&mut self, pname: u32, params: Params) {
        let _ = (pname, params);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_hint(&mut self, target: u32, mode: u32) {
        let _ = (target, mode);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_tex_env(&mut self, target: u32, pname: u32, params: Params) {
        let _ = (target, pname, params);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_tex_gen(&mut self, coord: u32, pname: u32, params: Params) {
        let _ = (coord, pname, params);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_scissor(&mut self, x: i32, y: i32, w: i32, h: i32) {
        let _ = (x, y, w, h);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_alpha_func(&mut self, func: u32, reference: f32) {
        let _ = (func, reference);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_stencil_func(&mut self, func: u32, reference: i32, mask: u32) {
        let _ = (func, reference, mask);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_stencil_op(&mut self, sfail: u32, dpfail: u32, dppass: u32) {
        let _ = (sfail, dpfail, dppass);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_stencil_mask(&mut self, mask: u32) {
        let _ = (mask,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_depth_func(&mut self, func: u32) {
        let _ = (func,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_depth_mask(&mut self, flag: bool) {
        let _ = (flag,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_blend_func(&mut self, src: u32, dst: u32) {
        let _ = (src, dst);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_blend_func_separate(
        &mut self,
        src_rgb: u32,
        dst_rgb: u32,
        src_alpha: u32,
        dst_alpha: u32,
    ) {
        let _ = (src_rgb, dst_rgb, src_alpha, dst_alpha);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_blend_equation(&mut self, mode: u32) {
        let _ = (mode,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_blend_color(&mut self, c: [f32; 4]) {
        let _ = (c,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_logic_op(&mut self, op: u32) {
        let _ = (op,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_color_mask(&mut self, r: bool, g: bool, b: bool, a: bool) {
        let _ = (r, g, b, a);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_index_mask(&mut self, mask: u32) {
        let _ = (mask,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_clear_color(&mut self, c: [f32; 4]) {
        let _ = (c,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_clear_depth(&mut self, d: f64) {
        let _ = (d,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_clear_stencil(&mut self, s: i32) {
        let _ = (s,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_clear_index(&mut self, i: f32) {
        let _ = (i,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_clear_accum(&mut self, c: [f32; 4]) {
        let _ = (c,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_draw_buffer(&mut self, buf: u32) {
        let _ = (buf,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_read_buffer(&mut self, buf: u32) {
        let _ = (buf,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_sample_coverage(&mut self, value: f32, invert: bool) {
        let _ = (value, invert);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_push_attrib(&mut self, mask: u32) {
        let _ = (mask,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_pop_attrib(&mut self) {
        // TODO(owner: state)
    }
    pub(crate) fn cmd_push_client_attrib(&mut self, mask: u32) {
        let _ = (mask,);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_pop_client_attrib(&mut self) {
        // TODO(owner: state)
    }
    pub(crate) fn cmd_pixel_store(&mut self, pname: u32, param: f32) {
        let _ = (pname, param);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_pixel_transfer(&mut self, pname: u32, param: f32) {
        let _ = (pname, param);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_pixel_zoom(&mut self, x: f32, y: f32) {
        let _ = (x, y);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_pixel_map(&mut self, map: u32, values: Vec<f32>) {
        let _ = (map, values);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_vertex_pointer(&mut self, size: i32, ty: u32, stride: i32, ptr: usize) {
        let _ = (size, ty, stride, ptr);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_normal_pointer(&mut self, ty: u32, stride: i32, ptr: usize) {
        let _ = (ty, stride, ptr);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_color_pointer(&mut self, size: i32, ty: u32, stride: i32, ptr: usize) {
        let _ = (size, ty, stride, ptr);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_secondary_color_pointer(
        &mut self,
        size: i32,
        ty: u32,
        stride: i32,
        ptr: usize,
    ) {
        let _ = (size, ty, stride, ptr);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_index_pointer(&mut self, ty: u32, stride: i32, ptr: usize) {
        let _ = (ty, stride, ptr);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_tex_coord_pointer(&mut self, size: i32, ty: u32, stride: i32, ptr: usize) {
        let _ = (size, ty, stride, ptr);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_fog_coord_pointer(&mut self, ty: u32, stride: i32, ptr: usize) {
        let _ = (ty, stride, ptr);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_edge_flag_pointer(&mut self, stride: i32, ptr: usize) {
        let _ = (stride, ptr);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_interleaved_arrays(&mut self, format: u32, stride: i32, ptr: usize) {
        let _ = (format, stride, ptr);
        // TODO(owner: state)
    }
    pub(crate) fn cmd_get_error(&mut self) -> Reply {
        // TODO(owner: state)
        Reply::None
    }
    pub(crate) fn cmd_get_string(&mut self, name: u32) -> Reply {
        let _ = (name,);
        // TODO(owner: state)
        Reply::None
    }
    pub(crate) fn cmd_get_booleanv(&mut self, pname: u32) -> Reply {
        let _ = (pname,);
        // TODO(owner: state)
        Reply::None
    }
    pub(crate) fn cmd_get_integerv(&mut self, pname: u32) -> Reply {
        let _ = (pname,);
        // TODO(owner: state)
        Reply::None
    }
    pub(crate) fn cmd_get_floatv(&mut self, pname: u32) -> Reply {
        let _ = (pname,);
        // TODO(owner: state)
        Reply::None
    }
    pub(crate) fn cmd_get_doublev(&mut self, pname: u32) -> Reply {
        let _ = (pname,);
        // TODO(owner: state)
        Reply::None
    }
    pub(crate) fn cmd_is_enabled(&mut self, cap: u32) -> Reply {
        let _ = (cap,);
        // TODO(owner: state)
        Reply::None
    }
    pub(crate) fn cmd_get_light(&mut self, light: u32, pname: u32) -> Reply {
        let _ = (light, pname);
        // TODO(owner: state)
        Reply::None
    }
    pub(crate) fn cmd_get_material(&mut self, face: u32, pname: u32) -> Reply {
        let _ = (face, pname);
        // TODO(owner: state)
        Reply::None
    }
    pub(crate) fn cmd_get_clip_plane(&mut self, plane: u32) -> Reply {
        let _ = (plane,);
        // TODO(owner: state)
        Reply::None
    }
    pub(crate) fn cmd_get_tex_env(&mut self, target: u32, pname: u32) -> Reply {
        let _ = (target, pname);
        // TODO(owner: state)
        Reply::None
    }
    pub(crate) fn cmd_get_tex_gen(&mut self, coord: u32, pname: u32) -> Reply {
        let _ = (coord, pname);
        // TODO(owner: state)
        Reply::None
    }
    pub(crate) fn cmd_get_pixel_map(&mut self, map: u32) -> Reply {
        let _ = (map,);
        // TODO(owner: state)
        Reply::None
    }
    pub(crate) fn cmd_get_polygon_stipple(&mut self, dest: Vec<u8>) -> Reply {
        let _ = (dest,);
        // TODO(owner: state)
        Reply::None
    }
    pub(crate) fn cmd_get_pointerv(&mut self, pname: u32) -> Reply {
        let _ = (pname,);
        // TODO(owner: state)
        Reply::None
    }
}
