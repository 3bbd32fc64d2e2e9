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
//! Pipelined swaps: with one remote context in the process, glXSwapBuffers sends the swap and
//! returns without its frame, which stays pending (`Pending`); the next swap reads and shows
//! it once its own swap is sent, so the server draws frame N+1 while this thread shows frame
//! N (the two halves of a frame no longer wait for each other: glxgears about 1.6 times as
//! fast). Every other answer read first completes the pending frame (answers come in order),
//! and so do glFinish, glXWaitGL and release, so that what the spec orders stays ordered
//! (GLX 1.4 section 3.3.9: X rendering after glXWaitGL sees the frame). A frame the
//! application does not come back for within `LATE` (it drew, swapped and sleeps in its event
//! loop) is shown by a thread of softgl's through an X connection of its own
//! (`glx::present::side`), as it may not touch the application's display. With several
//! contexts (which threads may drive at once), swaps wait for their frames, as before.
//!
//! A drawable's surface is destroyed on the server when the drawable is gone here (its entry
//! holds it weakly; dead entries are swept at every binding).

use std::sync::{Arc, Condvar, Mutex, OnceLock, Weak};
use std::time::Duration;

use ::glx::binding::Binding;
use ::glx::drawable::GlxDrawable;
use ::glx::present::side::SideTarget;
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

/// How long a pending frame waits for the application before softgl's own thread shows it.
const LATE: Duration = Duration::from_millis(10);

/// A swap sent to the server whose frame is still to be read (see the module doc).
#[derive(Debug)]
pub(super) struct Pending {
    id: u32,
    seq: u32,
    drawable: Arc<GlxDrawable>,
    /// Whether the window answered the swap's size query (the frame is shown only then).
    shown: bool,
    /// Where softgl's own thread shows it (None: it cannot).
    side: Option<SideTarget>,
    /// Which pending swap this is, for the watch thread.
    generation: u64,
}

/// Where a completed frame is shown from.
#[derive(Clone, Copy, PartialEq, Eq)]
enum ShowFrom {
    /// The application's thread, through its display (the presenter's MIT-SHM path).
    Application,
    /// softgl's watch thread, through the side connection.
    Side,
}

impl Link {
    /// Reads and shows the pending swap's frame, if any (on the application's thread).
    pub(super) fn complete_swap(&mut self) {
        self.finish_pending(ShowFrom::Application);
    }

    fn finish_pending(&mut self, from: ShowFrom) {
        let Some(p) = self.pending.take() else { return };
        match self.conn.swap_answer(p.id, p.seq) {
            Ok(frame) if p.shown => write_front(
                &p.drawable.fb,
                &frame,
                epoch_of(&mut self.surfaces, p.id, &mut 0),
            ),
            Ok(_) => return,
            Err(e) => self.lost(e),
        }
        // A failed put (the window is gone) has no GL error; the next make-current reports
        // it.
        match (from, &p.side) {
            (ShowFrom::Application, _) => {
                let _ = p.drawable.show_swapped();
            }
            (ShowFrom::Side, Some(t)) => {
                if let Err(e) = p.drawable.present_front_side(t) {
                    side_failed(&e);
                }
            }
            (ShowFrom::Side, None) => {}
        }
    }
}

/// Says once that the side connection does not work (frames the application leaves pending
/// then show at its next swap or GL call that waits).
fn side_failed(why: &str) {
    static SAID: std::sync::Once = std::sync::Once::new();
    SAID.call_once(|| {
        eprintln!("softgl: cannot show a late remote frame from softgl's own X connection: {why}")
    });
}

/// The watch thread's state: the generation of the newest pending swap.
struct Watch {
    newest: Mutex<u64>,
    wake: Condvar,
}

static WATCH: OnceLock<Option<Arc<Watch>>> = OnceLock::new();

/// Tells the watch thread (started at the first pipelined swap) of pending swap `generation`.
/// False when there is no watch thread (it could not be started): the swap then waits.
fn watch(generation: u64) -> bool {
    let w = WATCH.get_or_init(|| {
        let w = Arc::new(Watch {
            newest: Mutex::new(0),
            wake: Condvar::new(),
        });
        let theirs = w.clone();
        std::thread::Builder::new()
            .name("softgl-frames".into())
            .spawn(move || watch_loop(&theirs))
            .ok()
            .map(|_| w)
    });
    let Some(w) = w else { return false };
    *w.newest.lock().unwrap_or_else(|e| e.into_inner()) = generation;
    w.wake.notify_one();
    true
}

/// Shows a pending frame that is still pending `LATE` after its swap. Wakes at most once per
/// `LATE` while swaps keep coming.
fn watch_loop(w: &Watch) {
    let mut seen = 0;
    loop {
        let newest = {
            let g = w.newest.lock().unwrap_or_else(|e| e.into_inner());
            *w.wake
                .wait_while(g, |g| *g == seen)
                .unwrap_or_else(|e| e.into_inner())
        };
        seen = newest;
        std::thread::sleep(LATE);
        // Never unwinds out of the thread: a panic here would only lose this frame's show.
        let _ = std::panic::catch_unwind(|| {
            let mut l = link();
            if l.pending.as_ref().is_some_and(|p| p.generation == newest) {
                l.finish_pending(ShowFrom::Side);
            }
        });
    }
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
        l.complete_swap();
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
/// process) and shows its new front buffer, or leaves it pending (see the module doc); the
/// window's size (asked for while the server draws).
fn swap_surface(l: &mut Link, id: u32, d: &Arc<GlxDrawable>) -> Option<(u32, u32)> {
    if !swaps(d) {
        return None;
    }
    l.frames += 1;
    let seq = l.conn.send_swap_surface(id).unwrap_or_else(|e| l.lost(e));
    // X's round trip while the server draws. A failed one or a failed put (the window is
    // gone) has no GL error; the next make-current reports it.
    let win = d.swap_round_trip().ok().flatten();
    // The last swap's frame, which came before this one's (and is shown before it).
    l.complete_swap();
    let generation = l.frames;
    let pending = Pending {
        id,
        seq,
        drawable: d.clone(),
        shown: win.is_some(),
        side: d.side_target(),
        generation,
    };
    if l.live == 1 && watch(generation) {
        l.pending = Some(pending);
    } else {
        l.pending = Some(pending);
        l.complete_swap();
    }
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
