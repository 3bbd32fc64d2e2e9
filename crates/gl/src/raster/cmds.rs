//! The `raster` commands: glClear (spec 4.2.3), glAccum (4.2.4), glFlush and glFinish (5.5).
//! Each first draws what is binned, so it happens after earlier primitives.

use crate::context::Context;
use crate::enums::*;
use crate::error::GlError;
use crate::fragment::{color_write_mask, pack};
use crate::framebuffer::access::depth_to_fixed;
use crate::framebuffer::accum::AccumOp;
use crate::framebuffer::clear::ClearValues;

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
