//! The `raster` commands: glClear (spec 4.2.3), glAccum (4.2.4), glFlush and glFinish (5.5).
//! Each first draws what is binned, so it happens after earlier primitives.

use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::fragment::{color_write_mask, pack};
use crate::framebuffer::access::depth_to_fixed;
use crate::framebuffer::accum::AccumOp;
use crate::framebuffer::clear::ClearValues;
use crate::framebuffer::FramebufferConfig;
use crate::render_state::RenderState;
use std::sync::{Arc, TryLockError};

impl Context {
    pub(crate) fn cmd_clear(&mut self, mask: u32) {
        let all =
            GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
        if mask & !all != 0 {
            self.set_error(GlError::InvalidValue);
            return;
        }
        let st = self.render_state();
        let Some(fb) = st.fb.clone() else {
            return;
        };
        self.flush_rendering();
        let s = &self.state;
        let wmask = color_write_mask(&st);
        let v = ClearValues {
            color: (mask & GL_COLOR_BUFFER_BIT != 0 && wmask != 0).then(|| {
                (
                    pack(s.color_buffer.clear_color),
                    wmask,
                    [st.draw_front, st.draw_back],
                )
            }),
            depth: (mask & GL_DEPTH_BUFFER_BIT != 0 && st.depth_mask).then(|| {
                let max = crate::framebuffer::FramebufferConfig {
                    depth_bits: st.depth_bits,
                    ..Default::default()
                }
                .depth_max();
                depth_to_fixed(s.depth.clear as f32, max)
            }),
            stencil: (mask & GL_STENCIL_BUFFER_BIT != 0)
                .then_some(((s.stencil.clear & 0xff) as u8, s.stencil.writemask as u8)),
            accum: (mask & GL_ACCUM_BUFFER_BIT != 0).then(|| {
                s.accum
                    .clear
                    .map(|c| (c.clamp(-1.0, 1.0) * 32767.0).round() as i16)
            }),
        };
        let rect = st.write_rect();
        fb.lock().unwrap_or_else(|e| e.into_inner()).clear(rect, &v);
    }

    pub(crate) fn cmd_accum(&mut self, op: u32, value: f32) {
        let read = match self.state.pixel_mode.read_buffer {
            GL_BACK | GL_BACK_LEFT => 1,
            _ => 0,
        };
        let st = self.render_state();
        let op = match op {
            GL_ACCUM => AccumOp::Accum(read),
            GL_LOAD => AccumOp::Load(read),
            GL_MULT => AccumOp::Mult,
            GL_ADD => AccumOp::Add,
            GL_RETURN => AccumOp::Return([st.draw_front, st.draw_back], color_write_mask(&st)),
            _ => {
                self.set_error(GlError::InvalidEnum);
                return;
            }
        };
        // GLX 1.4 section 3.3.7: accumulation "not allowed unless draw is identical to read"
        // (INVALID_OPERATION, as Mesa).
        if self.read_differs() {
            return self.set_error(GlError::InvalidOperation);
        }
        let Some(fb) = st.fb.clone() else {
            self.set_error(GlError::InvalidOperation);
            return;
        };
        let mut g = fb.lock().unwrap_or_else(|e| e.into_inner());
        if g.config().accum_bits == 0 {
            self.set_error(GlError::InvalidOperation);
            return;
        }
        drop(g);
        self.flush_rendering();
        g = fb.lock().unwrap_or_else(|e| e.into_inner());
        g.accum(st.write_rect(), op, value);
    }

    pub(crate) fn cmd_flush(&mut self) {
        self.flush_rendering();
    }

    pub(crate) fn cmd_finish(&mut self) {
        self.flush_rendering();
    }
}

impl crate::context::Context {
    /// The render-state snapshot for the current GL state (rebuilt when dirty).
    pub(crate) fn render_state(&mut self) -> Arc<RenderState> {
        if !self.render_state_dirty
            && self.textures.stage_generation == crate::texture::generation()
        {
            if let Some(s) = &self.renderer.snapshot {
                return s.clone();
            }
        }
        self.render_state_dirty = false;
        let mut st = RenderState::from_state(&self.state);
        self.textures.stage_generation = crate::texture::generation();
        (st.texture, st.tex_units) = self.texture_stage();
        let config = self.bound_fb_config();
        self.renderer.fb_config = self.fb.clone().zip(config);
        st.set_framebuffer_with(self.renderer.fb_config.clone());
        let st = Arc::new(st);
        self.renderer.snapshot = Some(st.clone());
        st
    }

    /// The bound framebuffer's configuration (size, buffer depths). While scenes are in
    /// flight and the framebuffer is locked (by the render threads drawing them), it is the one
    /// the last render-state snapshot read: the snapshots of the scenes in flight were made
    /// with it, and a resize through this context (make-current) first waits for every scene.
    /// So a state change between primitives does not wait for the scene being drawn.
    pub(crate) fn bound_fb_config(&self) -> Option<FramebufferConfig> {
        let fb = self.fb.as_ref()?;
        let busy = self
            .renderer
            .pipeline
            .as_ref()
            .is_some_and(|p| p.in_flight() > 0);
        let cached = match &self.renderer.fb_config {
            Some((f, c)) if busy && Arc::ptr_eq(f, fb) => Some(*c),
            _ => None,
        };
        Some(match fb.try_lock() {
            Ok(g) => *g.config(),
            Err(TryLockError::Poisoned(e)) => *e.into_inner().config(),
            Err(TryLockError::WouldBlock) => match cached {
                Some(c) => c,
                None => *fb.lock().unwrap_or_else(|e| e.into_inner()).config(),
            },
        })
    }

    /// Forgets the current render-state snapshot (rebuilt at the next draw): called before
    /// texels change in place, so that only images binned primitives still sample are
    /// copied on write.
    pub(crate) fn forget_render_state(&mut self) {
        self.renderer.snapshot = None;
        self.render_state_dirty = true;
    }

    /// Draws everything binned so far into the bound framebuffer.
    pub(crate) fn flush_rendering(&mut self) {
        self.close_quads();
        self.renderer.flush();
    }
}
