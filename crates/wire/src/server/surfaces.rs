//! One client's surfaces: drawables of their own, as GLX has them (GLX 1.4 sections 3.3.4 to
//! 3.3.7, 3.3.10). A context created with `CreateContext` draws into a framebuffer of its own,
//! which is all OSMesa needs; a GLX drawable outlives its contexts, is drawn into by several
//! contexts (piglit's glx-multi-context-single-window) and a context draws into several
//! drawables in turn, so the drawable is its own object here, bound with `BindSurfaces`.
//! A surface's frames are diffed against the last frame sent for that surface.

use gl::{Framebuffer, SharedFramebuffer};

use super::contexts::{bad, Contexts, Refusal};
use super::frames::{FrameState, Outgoing};
use crate::message::{check_size, error_code, ContextConfig, FrameBuffer};

pub(crate) struct Surface {
    pub(super) fb: SharedFramebuffer,
    config: ContextConfig,
    frames: FrameState,
}

fn unknown(id: u32) -> Refusal {
    (error_code::UNKNOWN_SURFACE, format!("no surface {id}"))
}

type Answer = Result<Option<Outgoing>, Refusal>;

impl Contexts {
    fn surface(&mut self, id: u32) -> Result<&mut Surface, Refusal> {
        self.surfaces.get_mut(&id).ok_or_else(|| unknown(id))
    }

    pub(super) fn create_surface(
        &mut self,
        id: u32,
        width: u32,
        height: u32,
        config: ContextConfig,
    ) -> Answer {
        if self.surfaces.contains_key(&id) {
            return Err((error_code::SURFACE_EXISTS, format!("surface {id} exists")));
        }
        self.check_count(self.surfaces.len(), "surfaces")?;
        let cfg = config.framebuffer(width, height).map_err(bad)?;
        self.check_framebuffer(0, &cfg)?;
        let surface = Surface {
            fb: Framebuffer::shared(cfg),
            config,
            frames: FrameState::default(),
        };
        self.surfaces.insert(id, surface);
        Ok(None)
    }

    pub(super) fn resize_surface(&mut self, id: u32, width: u32, height: u32) -> Answer {
        check_size(width, height).map_err(bad)?;
        let fb = self.surface(id)?.fb.clone();
        if size_of(&fb) == (width, height) {
            return Ok(None);
        }
        {
            let (old, mut cfg) = {
                let f = fb.lock().unwrap_or_else(|e| e.into_inner());
                (super::contexts::framebuffer_bytes(f.config()), *f.config())
            };
            cfg.width = width;
            cfg.height = height;
            self.check_framebuffer(old, &cfg)?;
        }
        // With nothing pending for the old size, as the C libraries resize a drawable.
        self.finish_drawing(&fb);
        fb.lock()
            .unwrap_or_else(|e| e.into_inner())
            .resize(width, height);
        self.surface(id)?.frames.reset();
        // Rebound so that they notice the new size (as glx::binding does after a resize).
        for c in self.map.values_mut() {
            if let Some((draw, read)) = c.surfaces {
                if draw == id || read == id {
                    let read_fb = c.gl.read_framebuffer().cloned();
                    c.gl.make_current_rw(Some(c.fb.clone()), read_fb);
                }
            }
        }
        Ok(None)
    }

    pub(super) fn destroy_surface(&mut self, id: u32) -> Answer {
        self.surfaces.remove(&id).ok_or_else(|| unknown(id))?;
        Ok(None)
    }

    pub(super) fn bind_surfaces(&mut self, ctx: u32, draw: u32, read: u32) -> Answer {
        let draw_fb = self.surface(draw)?.fb.clone();
        let read_fb = self.surface(read)?.fb.clone();
        let c = self.get(ctx)?;
        if c.surfaces != Some((draw, read)) || !std::sync::Arc::ptr_eq(&c.fb, &draw_fb) {
            c.gl.make_current_rw(Some(draw_fb.clone()), Some(read_fb));
            c.fb = draw_fb;
            c.surfaces = Some((draw, read));
            c.frames.reset();
        }
        Ok(None)
    }

    pub(super) fn read_surface(&mut self, id: u32, seq: u32, buffer: FrameBuffer) -> Answer {
        let s = self.surface(id)?;
        if buffer == FrameBuffer::Back && !s.config.double_buffered {
            return Err(bad(format!("surface {id} has no back buffer")));
        }
        let fb = s.fb.clone();
        self.finish_drawing(&fb);
        let raw = self.raw_tiles;
        self.surface(id)?.frame(seq, buffer, raw).map(Some)
    }

    pub(super) fn swap_surface(&mut self, id: u32, seq: u32) -> Answer {
        let fb = self.surface(id)?.fb.clone();
        self.finish_drawing(&fb);
        let raw = self.raw_tiles;
        let s = self.surface(id)?;
        if s.config.double_buffered {
            fb.lock().unwrap_or_else(|e| e.into_inner()).swap_buffers();
        }
        s.frame(seq, FrameBuffer::Front, raw).map(Some)
    }

    /// Finishes the rendering of every context drawing into `fb`.
    fn finish_drawing(&mut self, fb: &SharedFramebuffer) {
        for c in self.map.values_mut() {
            if std::sync::Arc::ptr_eq(&c.fb, fb) {
                c.gl.finish();
            }
        }
    }
}

impl Surface {
    /// The frame of `buffer` (rendering finished), as changed tiles.
    fn frame(&mut self, seq: u32, buffer: FrameBuffer, raw: bool) -> Result<Outgoing, Refusal> {
        self.frames.next(&self.fb, buffer, seq, raw)
    }
}

fn size_of(fb: &SharedFramebuffer) -> (u32, u32) {
    let f = fb.lock().unwrap_or_else(|e| e.into_inner());
    (f.width(), f.height())
}
