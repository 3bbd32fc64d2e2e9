//! The `vertex` commands: entry points called by `Context::dispatch` (spec 2.6-2.10, 2.13,
//! 5.2, 5.3).

use super::setup_state::tex_unit;
use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::primitive::batch::{COLOR, EDGE, FOG, NORMAL, SECONDARY, TEX0};
use crate::primitive::feedback::valid_kind;
use crate::primitive::select::MAX_NAME_STACK_DEPTH;
use crate::types::*;

impl Context {
    pub(crate) fn cmd_begin(&mut self, mode: u32) {
        // Begin inside Begin/End is refused by `execute_now` (GL_INVALID_OPERATION).
        if mode > GL_POLYGON {
            self.set_error(GlError::InvalidEnum);
            return;
        }
        if mode == GL_QUADS && self.reopen_quads() {
            return;
        }
        self.refresh_setup();
        self.begin_primitive(mode);
    }
    pub(crate) fn cmd_end(&mut self) {
        if !self.vertex.in_begin_end() {
            self.set_error(GlError::InvalidOperation);
            return;
        }
        if self.keep_quads_open() {
            return;
        }
        self.end_primitive();
    }
    #[inline(always)]
    pub(crate) fn cmd_vertex(&mut self, v: [f32; 4]) {
        // Outside Begin/End a vertex has no effect (spec 2.6.3 leaves it undefined).
        if self.vertex.in_begin_end() {
            self.emit_vertex(v);
        }
    }
    /// `Context::execute`'s fast path for glVertex.
    #[inline]
    pub(crate) fn cmd_vertex_fast(&mut self, v: [f32; 4]) -> Reply {
        self.cmd_vertex(v);
        Reply::None
    }
    /// `Context::execute`'s fast path for glColor.
    #[inline]
    pub(crate) fn cmd_color_fast(&mut self, c: [f32; 4]) -> Reply {
        self.cmd_color(c);
        Reply::None
    }
    #[inline]
    pub(crate) fn cmd_color(&mut self, c: [f32; 4]) {
        self.state.current.color = c;
        self.vertex.batch.mark_stale(COLOR);
        self.state.track_color_material();
    }
    pub(crate) fn cmd_secondary_color(&mut self, c: [f32; 3]) {
        self.state.current.secondary_color = [c[0], c[1], c[2], 1.0];
        self.vertex.batch.mark_stale(SECONDARY);
    }
    pub(crate) fn cmd_normal(&mut self, n: [f32; 3]) {
        self.state.current.normal = n;
        self.vertex.batch.mark_stale(NORMAL);
    }
    pub(crate) fn cmd_tex_coord(&mut self, unit: u32, t: [f32; 4]) {
        match self.state.current.tex_coords.get_mut(unit as usize) {
            Some(tc) => {
                *tc = t;
                self.vertex.batch.mark_stale(TEX0 << unit);
            }
            None => self.set_error(GlError::InvalidEnum),
        }
    }
    pub(crate) fn cmd_multi_tex_coord(&mut self, target: u32, t: [f32; 4]) {
        match tex_unit(target) {
            Some(u) => {
                self.state.current.tex_coords[u] = t;
                self.vertex.batch.mark_stale(TEX0 << u);
            }
            None => self.set_error(GlError::InvalidEnum),
        }
    }
    pub(crate) fn cmd_fog_coord(&mut self, f: f32) {
        self.state.current.fog_coord = f;
        self.vertex.batch.mark_stale(FOG);
    }
    pub(crate) fn cmd_edge_flag(&mut self, flag: bool) {
        self.state.current.edge_flag = flag;
        self.vertex.batch.mark_stale(EDGE);
    }
    pub(crate) fn cmd_index(&mut self, i: f32) {
        self.state.current.index = i;
    }
    /// Spec 2.10: Rect is Begin(POLYGON), the four corners counter-clockwise, End.
    pub(crate) fn cmd_rect(&mut self, r: [f32; 4]) {
        let [x1, y1, x2, y2] = r;
        self.refresh_setup();
        self.begin_primitive(GL_POLYGON);
        for (x, y) in [(x1, y1), (x2, y1), (x2, y2), (x1, y2)] {
            self.emit_vertex([x, y, 0.0, 1.0]);
        }
        self.end_primitive();
    }
    pub(crate) fn cmd_draw_arrays(
        &mut self,
        mode: u32,
        first: i32,
        count: i32,
        arrays: ClientArrays,
    ) {
        if count < 0 || first < 0 {
            self.set_error(GlError::InvalidValue);
            return;
        }
        if mode > GL_POLYGON {
            self.set_error(GlError::InvalidEnum);
            return;
        }
        if !arrays.complete && self.sources_mapped_buffer(false) {
            self.set_error(GlError::InvalidOperation);
            return;
        }
        // Elements past the vertex array's data specify no vertex: stop there (this also
        // keeps huge counts from looping over nothing).
        let end = self.with_array_fetcher(&arrays, |f| f.vertex_end());
        let last = (first as u64 + count as u64).min(end) as u32;
        self.draw_array_span(mode, first as u32..last.max(first as u32), &arrays);
    }
    pub(crate) fn cmd_draw_elements(
        &mut self,
        mode: u32,
        count: i32,
        indices: Indices,
        arrays: ClientArrays,
    ) {
        if count < 0 {
            self.set_error(GlError::InvalidValue);
            return;
        }
        if mode > GL_POLYGON {
            self.set_error(GlError::InvalidEnum);
            return;
        }
        if !arrays.complete && self.sources_mapped_buffer(matches!(indices, Indices::Buffer { .. }))
        {
            self.set_error(GlError::InvalidOperation);
            return;
        }
        match indices {
            Indices::Client(idx) => {
                let n = (count as usize).min(idx.len());
                self.draw_elements_indexed(mode, &idx[..n], &arrays);
            }
            Indices::Buffer { ty, offset } => {
                let Some(idx) = self.element_buffer_indices(ty, offset, count as usize) else {
                    return;
                };
                self.draw_elements_indexed(mode, &idx, &arrays);
            }
        }
    }
    pub(crate) fn cmd_array_element(&mut self, i: i32, arrays: ClientArrays) {
        if i < 0 {
            self.set_error(GlError::InvalidValue);
            return;
        }
        if !arrays.complete && self.sources_mapped_buffer(false) {
            self.set_error(GlError::InvalidOperation);
            return;
        }
        self.array_element(i as u32, &arrays);
    }
    pub(crate) fn cmd_raster_pos(&mut self, v: [f32; 4]) {
        self.raster_pos(v);
    }
    pub(crate) fn cmd_window_pos(&mut self, v: [f32; 3]) {
        self.window_pos(v);
    }
    pub(crate) fn cmd_render_mode(&mut self, mode: u32) -> Reply {
        if !matches!(mode, GL_RENDER | GL_SELECT | GL_FEEDBACK) {
            self.set_error(GlError::InvalidEnum);
            return Reply::Int(0);
        }
        if (mode == GL_SELECT && !self.vertex.select.set)
            || (mode == GL_FEEDBACK && !self.vertex.feedback.set)
        {
            self.set_error(GlError::InvalidOperation);
            return Reply::Int(0);
        }
        let v = &mut self.vertex;
        let reply = match v.render_mode {
            GL_SELECT => {
                let (count, data) = v.select.end();
                Reply::Select { count, data }
            }
            GL_FEEDBACK => {
                let (count, data) = v.feedback.end();
                Reply::Feedback { count, data }
            }
            _ => Reply::Int(0),
        };
        match mode {
            GL_SELECT => v.select.begin(),
            GL_FEEDBACK => v.feedback.begin(),
            _ => {}
        }
        v.render_mode = mode;
        reply
    }
    pub(crate) fn cmd_select_buffer(&mut self, size: i32) {
        if self.vertex.render_mode == GL_SELECT {
            self.set_error(GlError::InvalidOperation);
            return;
        }
        if size < 0 {
            self.set_error(GlError::InvalidValue);
            return;
        }
        let s = &mut self.vertex.select;
        s.set = true;
        s.size = size as usize;
    }
    pub(crate) fn cmd_feedback_buffer(&mut self, size: i32, kind: u32) {
        if self.vertex.render_mode == GL_FEEDBACK {
            self.set_error(GlError::InvalidOperation);
            return;
        }
        if !valid_kind(kind) {
            self.set_error(GlError::InvalidEnum);
            return;
        }
        if size < 0 {
            self.set_error(GlError::InvalidValue);
            return;
        }
        let f = &mut self.vertex.feedback;
        f.set = true;
        f.size = size as usize;
        f.kind = kind;
    }
    pub(crate) fn cmd_init_names(&mut self) {
        if self.vertex.render_mode == GL_SELECT {
            self.vertex.select.flush_hit();
            self.vertex.select.names.clear();
        }
    }
    pub(crate) fn cmd_load_name(&mut self, name: u32) {
        if self.vertex.render_mode != GL_SELECT {
            return;
        }
        let s = &mut self.vertex.select;
        s.flush_hit();
        match s.names.last_mut() {
            Some(top) => *top = name,
            None => self.set_error(GlError::InvalidOperation),
        }
    }
    pub(crate) fn cmd_push_name(&mut self, name: u32) {
        if self.vertex.render_mode != GL_SELECT {
            return;
        }
        let s = &mut self.vertex.select;
        s.flush_hit();
        if s.names.len() >= MAX_NAME_STACK_DEPTH {
            self.set_error(GlError::StackOverflow);
        } else {
            s.names.push(name);
        }
    }
    pub(crate) fn cmd_pop_name(&mut self) {
        if self.vertex.render_mode != GL_SELECT {
            return;
        }
        let s = &mut self.vertex.select;
        s.flush_hit();
        if s.names.pop().is_none() {
            self.set_error(GlError::StackUnderflow);
        }
    }
    pub(crate) fn cmd_pass_through(&mut self, token: f32) {
        if self.vertex.render_mode == GL_FEEDBACK {
            let f = &mut self.vertex.feedback;
            f.token(GL_PASS_THROUGH_TOKEN);
            f.value(token);
        }
    }
}
