//! GLX contexts in the C ABI's context registry (GLX 1.4 sections 3.3.7, 3.3.8), and their
//! window-system binding.
//!
//! A GLXContext is a `CapiContext` in `current`'s registry; `glx::context` keeps what GLX
//! adds to it (its config, display, deferred destruction) and decides what a call may do;
//! this module does it to the registry. Making a context current binds its `CapiContext` to
//! this thread (`current::set_current`, which refuses a context current on another thread:
//! BadAccess) and gives it a `glx::binding::Binding` as its [`Surface`]: the display and the
//! draw and read drawables, through which the context presents what it draws (see
//! `glx::binding` and `crate::surface`).
//!
//! Errors: see the module docs of `super`.

use ::glx::binding::Binding;
use ::glx::config::FbConfig;
use ::glx::context::{self, CopyError, Destroy, GlxContextInfo, MakeCurrentError};
use x11_dl::xlib::{Display, XID};

use crate::current::{self, with_context, with_current, CapiContext};
use crate::remote::{self, Remote};
use crate::surface::Surface;

/// The GLX binding as a context's surface: each call forwards to `glx::binding`.
impl Surface for Binding {
    fn bind(&mut self, gl: &mut gl::Context, remote: Option<&mut Remote>) {
        match remote {
            Some(r) => remote::glx::bind(r, gl, self, true),
            None => Binding::bind(self, gl, true),
        }
    }

    fn follow_size(&mut self, gl: &mut gl::Context, remote: Option<&mut Remote>) {
        match remote {
            Some(r) => remote::glx::bind(r, gl, self, false),
            None => Binding::bind(self, gl, false),
        }
    }

    fn present(&mut self, gl: &mut gl::Context, remote: Option<&mut Remote>) {
        match remote {
            Some(r) => remote::glx::present(r, gl, self),
            None => self.present_front(gl),
        }
    }

    fn swap(&mut self, gl: &mut gl::Context, remote: Option<&mut Remote>) {
        match remote {
            Some(r) => remote::glx::swap(r, gl, self),
            None => Binding::swap(self, gl),
        }
    }
}

/// Why a context could not be created.
pub enum CreateError {
    /// `share` is not a GLX context (GLXBadContext).
    BadShare,
    /// SOFTGL_SERVER names a server that cannot be reached (said on stderr; no X error).
    Unreachable,
}

/// Creates a context for `config` (in remote mode, with its link to the render server).
pub fn create(
    dpy: usize,
    config: FbConfig,
    visual: usize,
    render_type: i32,
    share: usize,
) -> Result<usize, CreateError> {
    let group = context::share_group_of(share).map_err(|_| CreateError::BadShare)?;
    let mut ctx = CapiContext::new(0, config.depth_bits, config.stencil_bits, config.accum_bits);
    if let Some(g) = group {
        ctx.gl = gl::Context::with_share_group(g);
    }
    let share_group = ctx.gl.share_group();
    ctx.remote = remote::new_context(&share_group).map_err(|_| CreateError::Unreachable)?;
    let id = current::register(ctx);
    context::insert(
        id,
        GlxContextInfo {
            config,
            visual,
            dpy,
            render_type,
            bound: false,
            destroyed: false,
            share_group,
        },
    );
    Ok(id)
}

/// glXCopyContext (section 3.3.7): the attribute groups of `mask` from `src` into `dst`, with
/// an implicit flush of `src` when it is current here.
pub fn copy(src: usize, dst: usize, mask: u32) -> Result<(), CopyError> {
    if context::check_copy(src, dst)? {
        return Ok(());
    }
    let copied = with_context(src, false, |s| {
        s.gl.finish();
        with_context(dst, false, |d| {
            d.gl.copy_state_from(&s.gl, mask);
            true
        })
    });
    copied.then_some(()).ok_or(CopyError::BadAccess)
}

/// glXDestroyContext: now, or when it stops being current. False for a bad handle.
pub fn destroy(id: usize) -> bool {
    match context::destroy(id) {
        Destroy::BadContext => false,
        Destroy::Deferred => true,
        Destroy::Now => {
            current::unregister(id);
            true
        }
    }
}

/// The GLX context current on this thread.
pub fn current_glx() -> Option<usize> {
    current::current_id().filter(|id| context::is_glx(*id))
}

/// Marks `id` no longer current, finishing a deferred destruction.
fn released(id: usize) {
    if context::released(id) {
        current::unregister(id);
    }
}

/// glXMakeContextCurrent. `ctx` 0 releases the current context (draw and read must be None).
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn make_current(
    dpy: *mut Display,
    draw: XID,
    read: XID,
    ctx: usize,
) -> Result<(), MakeCurrentError> {
    let old = current_glx();
    if ctx == 0 {
        if draw != 0 || read != 0 {
            return Err(MakeCurrentError::BadMatch);
        }
        if let Some(old) = old {
            with_current((), CapiContext::release_surface);
            with_current((), |c| c.surface = None);
            current::set_current(None);
            released(old);
        }
        return Ok(());
    }
    // SAFETY: `dpy` is open (caller).
    let binding = unsafe { context::prepare_binding(dpy, draw, read, ctx) }?;
    if old != Some(ctx) {
        with_current((), CapiContext::release_surface);
        if !current::set_current(Some(ctx)) {
            if current::thread_ending() {
                return Err(MakeCurrentError::ThreadEnding);
            }
            return Err(MakeCurrentError::BadAccess);
        }
        context::set_bound(ctx);
        if let Some(old) = old {
            released(old);
        }
    }
    with_current((), |c| c.set_surface(Box::new(binding)));
    Ok(())
}
