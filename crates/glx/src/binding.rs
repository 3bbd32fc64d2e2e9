//! What a current GLX context is bound to, and how it presents through it (GLX 1.4 sections
//! 3.3.7 make-current, 3.3.9 synchronisation, 3.3.10 swap), as Mesa's Xlib driver does:
//! - glFlush / glFinish / glXWaitGL with the front buffer as draw buffer (or on a
//!   single-buffered drawable) copy the front buffer to the X drawable
//!   ([`Binding::present_front`], `GlxDrawable::present_front`);
//! - make-current, glViewport and glXSwapBuffers compare the drawables' framebuffers with
//!   the X windows' sizes and resize them ([`Binding::bind`], `GlxDrawable::sync_size`):
//!   that is how a window resize is noticed without listening to X events.
//!
//! Everything here works on a `gl::Context` and this crate's drawables only: the C ABI's
//! context reaches it through its window-system trait, whose GLX implementation forwards to
//! these methods.

use std::sync::Arc;

use gl::enums::*;
use gl::{Command, Reply};
use x11_dl::xlib::XID;

use crate::drawable::GlxDrawable;

/// The display and the draw and read drawables of a current GLX context.
#[derive(Clone, Debug)]
pub struct Binding {
    /// The `Display*` the context was made current on, as an address.
    pub dpy: usize,
    /// The drawables' ids as the application named them (glXGetCurrentDrawable).
    pub draw_id: XID,
    pub read_id: XID,
    pub draw: Arc<GlxDrawable>,
    pub read: Arc<GlxDrawable>,
}

impl Binding {
    /// (Re)binds `gl` to the drawables' framebuffers, after syncing their sizes with the X
    /// drawables (`force`: even when no size changed; at make-current).
    pub fn bind(&self, gl: &mut gl::Context, force: bool) {
        self.follow(gl, None, force);
    }

    /// `bind`, with the draw window's size when it is known already (`draw_size`).
    fn follow(&self, gl: &mut gl::Context, draw_size: Option<(u32, u32)>, force: bool) {
        let draw = match draw_size {
            Some(size) => self.draw.follow_size(size),
            None => self.draw.sync_size(),
        };
        let resized = draw | (!Arc::ptr_eq(&self.draw, &self.read) && self.read.sync_size());
        if force || resized {
            gl.make_current_rw(Some(self.draw.fb.clone()), Some(self.read.fb.clone()));
        }
    }

    /// Syncs the drawables' framebuffer sizes with the X drawables; true when one changed.
    pub fn sync_sizes(&self) -> bool {
        let draw = self.draw.sync_size();
        draw | (!Arc::ptr_eq(&self.draw, &self.read) && self.read.sync_size())
    }

    /// Whether `gl` draws into the front buffer, which a glFlush / glFinish then shows: the
    /// draw buffer is a front one, or the drawable is single-buffered.
    pub fn draws_front(&self, gl: &mut gl::Context) -> bool {
        let front = int_reply(gl.execute(Command::GetIntegerv {
            pname: GL_DRAW_BUFFER,
        }))
        .is_some_and(|b| {
            matches!(
                b as u32,
                GL_FRONT | GL_FRONT_AND_BACK | GL_FRONT_LEFT | GL_LEFT
            )
        });
        front || !self.draw.format.double_buffered
    }

    /// After glFlush / glFinish with rendering since the last present (and before the
    /// context is released): presents the front buffer when it is being drawn to.
    pub fn present_front(&self, gl: &mut gl::Context) {
        if self.draws_front(gl) {
            gl.finish();
            // A failed put (the window is gone) has no GL error; the next make-current or
            // swap reports the bad drawable.
            let _ = self.draw.present_front();
        }
    }

    /// glXSwapBuffers on the draw drawable: implicit glFlush (the rendering is finished
    /// while the frame is converted: `GlxDrawable::finish_and_swap`), swap, resize check.
    pub fn swap(&self, gl: &mut gl::Context) {
        // The swap asks for the window's size (None: it did not).
        let size = self.draw.finish_and_swap(gl).ok().flatten();
        self.follow(gl, size, false);
    }
}

/// The integer a glGetIntegerv reply holds (None when the query failed, e.g. between Begin
/// and End: the server has then recorded the error).
pub(crate) fn int_reply(r: Reply) -> Option<i32> {
    match r {
        Reply::Ints(v) => v.first().copied(),
        Reply::None => None,
        r => Some(r.as_int()),
    }
}
