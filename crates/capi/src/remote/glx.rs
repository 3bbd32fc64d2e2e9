//! Remote mode for GLX contexts: each GLX drawable a context draws into is a server surface
//! (`ClientMessage::CreateSurface`, docs/WIRE.md), so that several contexts can draw into one
//! drawable and a context into several, as in process. The drawable's own framebuffer stays
//! the one X presentation reads (`glx::drawable`); nothing renders into it here: frames from
//! the server are written into its front buffer and shown as in-process frames are.
//!
//! - make-current and glViewport (`bind`): the drawables' sizes are synced with X, the
//!   server's context is created on the first binding (at the draw drawable's size, which
//!   sets its viewport), its surfaces created or resized, and bound;
//! - glFlush / glFinish drawing into the front buffer (`present`): `ReadSurface` of the front
//!   buffer, one round trip, then the usual present;
//! - glXSwapBuffers (`swap`): `SwapSurface`, one round trip: the server finishes, swaps and
//!   answers with the tiles of the new front buffer that changed.
//!
//! A drawable's surface is destroyed on the server when the drawable is gone here (its entry
//! holds it weakly; dead entries are swept at every binding).

use std::sync::{Arc, Weak};

use ::glx::binding::Binding;
use ::glx::drawable::GlxDrawable;
use wire::{ContextConfig, FrameBuffer};

use super::{bind_replica, link, write_front, Link, Remote};

/// A GLX drawable's server surface.
#[derive(Debug)]
pub(super) struct SurfaceEntry {
    drawable: Weak<GlxDrawable>,
    id: u32,
    size: (u32, u32),
    /// The contents epoch of the drawable's framebuffer at the last frame written into it
    /// (`write_front`).
    front_epoch: u64,
}

/// The size and buffers of a drawable's framebuffer.
fn shape(d: &GlxDrawable) -> ((u32, u32), ContextConfig) {
    let fb = d.fb.lock().unwrap_or_else(|e| e.into_inner());
    ((fb.width(), fb.height()), ContextConfig::of(fb.config()))
}

impl Link {
    /// The id of `d`'s server surface, created or resized to match it.
    fn surface_of(&mut self, d: &Arc<GlxDrawable>) -> wire::Result<u32> {
        let mut dead = Vec::new();
        self.surfaces.retain(|e| {
            let live = e.drawable.strong_count() > 0;
            if !live {
                dead.push(e.id);
            }
            live
        });
        for id in dead {
            self.conn.destroy_surface(id)?;
        }
        let ((w, h), config) = shape(d);
        let found = self
            .surfaces
            .iter_mut()
            .find(|e| std::ptr::eq(e.drawable.as_ptr(), Arc::as_ptr(d)));
        if let Some(e) = found {
            if e.size != (w, h) {
                self.conn.resize_surface(e.id, w, h)?;
                e.size = (w, h);
            }
            return Ok(e.id);
        }
        let id = self.next_surface;
        self.next_surface += 1;
        self.conn.create_surface(id, w, h, config)?;
        self.surfaces.push(SurfaceEntry {
            drawable: Arc::downgrade(d),
            id,
            size: (w, h),
            front_epoch: 0,
        });
        Ok(id)
    }

    /// The id of `d`'s surface, if it has one.
    fn known_surface(&self, d: &Arc<GlxDrawable>) -> Option<u32> {
        self.surfaces
            .iter()
            .find(|e| std::ptr::eq(e.drawable.as_ptr(), Arc::as_ptr(d)))
            .map(|e| e.id)
    }
}

/// Where surface `id`'s front epoch is kept: its entry's, or `scratch` for a surface not
/// listed (frames are only asked for listed ones; a scratch 0 writes the whole frame).
fn epoch_of<'a>(surfaces: &'a mut [SurfaceEntry], id: u32, scratch: &'a mut u64) -> &'a mut u64 {
    match surfaces.iter_mut().find(|e| e.id == id) {
        Some(e) => &mut e.front_epoch,
        None => scratch,
    }
}

/// Binds the context to `b`'s drawables on the server (`force`: at make-current; otherwise,
/// before glViewport, only when a drawable's size changed).
pub fn bind(r: &mut Remote, gl: &mut gl::Context, b: &Binding, force: bool) {
    let resized = b.sync_sizes();
    rebind(r, gl, b, force || resized);
}

/// The binding steps of `bind`, when `needed`.
fn rebind(r: &mut Remote, gl: &mut gl::Context, b: &Binding, needed: bool) {
    if !needed {
        return;
    }
    let ((w, h), config) = shape(&b.draw);
    r.set_drawable(b.draw.fb.clone());
    let first = bind_replica(r, gl, w, h, config);
    let mut l = link();
    l.flush(r);
    let sent = (|| {
        if first {
            l.create_context(r, gl, w, h, config)?;
        }
        let draw = l.surface_of(&b.draw)?;
        let read = l.surface_of(&b.read)?;
        l.conn.bind_surfaces(r.id, draw, read)?;
        Ok(draw)
    })();
    match sent {
        Ok(draw) => r.draw_surface = Some(draw),
        Err(e) => l.lost(e),
    }
    r.bound = Some((w, h));
}

/// After glFlush / glFinish with rendering: shows the front buffer when it is drawn to.
pub fn present(r: &mut Remote, gl: &mut gl::Context, b: &Binding) {
    let Some(id) = r.draw_surface else { return };
    if !b.draws_front(gl) || b.draw.x_drawable().is_none() {
        return;
    }
    {
        let mut guard = link();
        let l = &mut *guard;
        l.queue(r);
        l.frames += 1;
        match l.conn.read_surface(id, FrameBuffer::Front) {
            Ok(frame) => write_front(&b.draw.fb, &frame, epoch_of(&mut l.surfaces, id, &mut 0)),
            Err(e) => l.lost(e),
        }
    }
    // A failed put (the window is gone) has no GL error; the next make-current or swap
    // reports the bad drawable.
    let _ = b.draw.present_front();
}

/// glXSwapBuffers on the context's draw drawable: swapped on the server, the new front
/// buffer shown here; then the window's size is followed (known from the swap's round trip
/// to X when it showed a frame, as in process).
pub fn swap(r: &mut Remote, gl: &mut gl::Context, b: &Binding) {
    let mut shown = None;
    if let Some(id) = r.draw_surface {
        let mut l = link();
        if swaps(&b.draw) {
            l.queue(r);
        } else {
            l.flush(r);
        }
        shown = swap_surface(&mut l, id, &b.draw);
    }
    let resized = match shown {
        Some(size) => {
            let draw = b.draw.follow_size(size);
            draw | (!Arc::ptr_eq(&b.draw, &b.read) && b.read.sync_size())
        }
        None => b.sync_sizes(),
    };
    rebind(r, gl, b, resized);
}

/// Whether glXSwapBuffers swaps `d`: not a single-buffered drawable or a pixmap (GLX 1.4
/// section 3.3.10).
fn swaps(d: &GlxDrawable) -> bool {
    d.format.double_buffered && !matches!(d.kind, ::glx::drawable::Kind::Pixmap { .. })
}

/// Swaps surface `id` of drawable `d` (single-buffered drawables and pixmaps: nothing, as in
/// process) and shows its new front buffer; the window's size when it was shown (asked for
/// while the server draws).
fn swap_surface(l: &mut Link, id: u32, d: &GlxDrawable) -> Option<(u32, u32)> {
    if !swaps(d) {
        return None;
    }
    l.frames += 1;
    let seq = l.conn.send_swap_surface(id).unwrap_or_else(|e| l.lost(e));
    // X's round trip while the server draws. A failed one or a failed put (the window is
    // gone) has no GL error; the next make-current reports it.
    let win = d.swap_round_trip().ok().flatten();
    match l.conn.swap_answer(id, seq) {
        Ok(frame) if win.is_some() => {
            write_front(&d.fb, &frame, epoch_of(&mut l.surfaces, id, &mut 0))
        }
        Ok(_) => return None,
        Err(e) => l.lost(e),
    }
    let _ = d.show_swapped();
    win
}

/// glXSwapBuffers on a drawable that is not the current context's: when it has a server
/// surface, swapped there (after `current`'s queued commands) and shown. False when the
/// drawable has no surface (it is swapped in process).
pub fn swap_other(current: Option<&mut Remote>, d: &Arc<GlxDrawable>) -> bool {
    if super::LINK.get().and_then(Option::as_ref).is_none() {
        return false;
    }
    let mut l = link();
    let Some(id) = l.known_surface(d) else {
        return false;
    };
    if let Some(r) = current {
        l.flush(r);
    }
    if let Some(size) = swap_surface(&mut l, id, d) {
        d.follow_size(size);
    }
    true
}
