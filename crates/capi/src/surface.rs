//! The window-system trait: how a context reaches what it presents to (a GLX window, pixmap
//! or pbuffer) without the C ABI's context type knowing any window system's types.
//!
//! Why a trait object owned by the context, and why here: the context type
//! ([`CapiContext`]) belongs to the C ABI, so the interface it calls through belongs to the C
//! ABI too, and the window system (softgl-glx) depends on nothing of the C ABI: its
//! `glx::binding::Binding` works on a `gl::Context` alone, and the C ABI's GLX module
//! implements this trait for it by forwarding. The context holds `Option<Box<dyn Surface>>`:
//! None for OSMesa contexts and GLX contexts not current, so the GL commands' path is the
//! same None check as before, and the virtual calls happen only where GLX already did window
//! work — at make-current, before glViewport, after glFlush / glFinish, and at
//! glXSwapBuffers — never per vertex or per command.
//!
//! The calls (GLX 1.4 sections 3.3.7, 3.3.9, 3.3.10; Mesa's Xlib driver does the same):
//! - [`Surface::bind`]: at make-current, bind the GL context to the drawables' framebuffers,
//!   after querying the drawables' sizes;
//! - [`Surface::follow_size`]: before glViewport, query the drawable's size and resize its
//!   framebuffer when the window was resized (how a resize is noticed without X events);
//! - [`Surface::present`]: after glFlush / glFinish (or glXWaitGL, or release) with commands
//!   run since the last present, show the front buffer when it is drawn to;
//! - [`Surface::swap`]: glXSwapBuffers on the context's draw drawable.

use std::any::Any;

use crate::current::CapiContext;
use crate::remote::Remote;

/// A context's window-system binding (see the module docs). `Any`: the window system's own
/// entry points (glXGetCurrentDrawable, ...) read their binding back by downcasting.
///
/// `remote`: the context's server-side context in remote mode (`crate::remote`), where the
/// drawing happens on the server and these calls bring its frames back.
pub trait Surface: Any + Send {
    /// At make-current: (re)binds `gl` to the drawables, after syncing their sizes.
    fn bind(&mut self, gl: &mut gl::Context, remote: Option<&mut Remote>);
    /// Before glViewport: follows the drawable's size, rebinding `gl` when it changed.
    fn follow_size(&mut self, gl: &mut gl::Context, remote: Option<&mut Remote>);
    /// After glFlush / glFinish with rendering since the last present: presents the front
    /// buffer when it is drawn to.
    fn present(&mut self, gl: &mut gl::Context, remote: Option<&mut Remote>);
    /// Swaps the draw drawable's buffers (with an implicit glFlush) and presents.
    fn swap(&mut self, gl: &mut gl::Context, remote: Option<&mut Remote>);
}

impl CapiContext {
    /// Makes `surface` what the context presents to, and binds the GL context to it.
    pub fn set_surface(&mut self, surface: Box<dyn Surface>) {
        self.surface
            .insert(surface)
            .bind(&mut self.gl, self.remote.as_mut());
    }

    /// The context's surface, as the window system's type `T` (None: another or none).
    pub fn surface_as<T: Surface>(&self) -> Option<&T> {
        let s: &dyn Any = self.surface.as_deref()?;
        s.downcast_ref()
    }

    /// After glFlush / glFinish (and before the context is released): presents through the
    /// surface when commands ran since the last present.
    pub fn present(&mut self) {
        if let Some(s) = &mut self.surface {
            if std::mem::take(&mut self.rendered) {
                if let Some(t) = &mut self.trace {
                    if !double_buffered(&self.gl) {
                        crate::trace::frame(
                            t,
                            &self.gl,
                            self.remote.as_ref().and_then(|r| r.drawable()),
                            wire::FrameBuffer::Front,
                        );
                    }
                }
                s.present(&mut self.gl, self.remote.as_mut());
            }
        }
    }

    /// Before the context stops being current on this thread: its rendering is finished (so
    /// that another context drawing to or reading from the same drawable sees it: piglit's
    /// glx-multi-context-single-window) and a front buffer is presented.
    pub fn release_surface(&mut self) {
        self.present();
        self.gl.finish();
        if let Some(r) = &mut self.remote {
            crate::remote::flush(r);
            crate::remote::complete_swaps();
        }
    }

    /// glXSwapBuffers on the context's draw drawable (just the implicit glFlush's finish
    /// without a surface).
    pub fn swap(&mut self) {
        self.rendered = false;
        if let Some(t) = &mut self.trace {
            let buffer = if double_buffered(&self.gl) {
                wire::FrameBuffer::Back
            } else {
                wire::FrameBuffer::Front
            };
            crate::trace::frame(
                t,
                &self.gl,
                self.remote.as_ref().and_then(|r| r.drawable()),
                buffer,
            );
        }
        match &mut self.surface {
            Some(s) => s.swap(&mut self.gl, self.remote.as_mut()),
            None => self.gl.finish(),
        }
    }
}

/// Whether `gl` draws into a double-buffered framebuffer.
fn double_buffered(gl: &gl::Context) -> bool {
    gl.framebuffer().is_some_and(|fb| {
        fb.lock()
            .unwrap_or_else(|e| e.into_inner())
            .config()
            .double_buffered
    })
}
