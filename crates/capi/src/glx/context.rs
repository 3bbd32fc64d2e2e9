//! GLX contexts and make-current (GLX 1.4 sections 3.3.7, 3.3.8). Owner: glx helper.
//!
//! A GLXContext is a `CapiContext` in `current`'s registry: its handle is the registry id
//! (a small integer handed to C as a pointer, looked up, never dereferenced), and this module
//! keeps what GLX adds to it: the FBConfig it was made for, its display and screen, and
//! whether glXDestroyContext was called while it was current (section 3.3.7: the context is
//! then destroyed when it stops being current; until then its handle stays valid).
//!
//! Making a context current binds its `CapiContext` to this thread (`current::set_current`,
//! which refuses a context current on another thread: BadAccess) and records a
//! [`GlxBinding`]: the display and the draw and read drawables. Through that binding the
//! context presents what it draws, as Mesa's Xlib driver does:
//! - glFlush / glFinish with the front buffer as draw buffer (or a single-buffered drawable)
//!   copy the front buffer to the X drawable (`GlxDrawable::present_front`);
//! - glViewport, make-current and glXSwapBuffers compare the drawable's framebuffer with the
//!   X window's size and resize it (`GlxDrawable::sync_size`): that is how a window resize is
//!   noticed without listening to X events.
//!
//! Errors: see `entry`'s module docs.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, MutexGuard, OnceLock};

use gl::enums::*;

use super::config::FbConfig;
use x11_dl::xlib::{Display, XID};

use super::drawable::{self, DrawableError, GlxDrawable, SurfaceFormat};
use crate::current::{self, with_context, with_current, CapiContext};

/// What GLX knows of a context besides its GL state.
#[derive(Clone, Debug)]
pub struct GlxContextInfo {
    pub config: FbConfig,
    /// The config's X Visual (a `Visual*` of `dpy`).
    pub visual: usize,
    pub dpy: usize,
    pub render_type: i32,
    /// Current on some thread (set at make-current, cleared at release).
    pub bound: bool,
    /// glXDestroyContext was called while it was current.
    pub destroyed: bool,
    /// The display lists and objects it shares (a later context's share list gets them).
    pub share_group: gl::ShareGroup,
}

/// The GLX contexts by registry id.
fn contexts() -> MutexGuard<'static, HashMap<usize, GlxContextInfo>> {
    static MAP: OnceLock<Mutex<HashMap<usize, GlxContextInfo>>> = OnceLock::new();
    MAP.get_or_init(|| Mutex::new(HashMap::new()))
        .lock()
        .unwrap_or_else(|e| e.into_inner())
}

/// A GLX context's info, None when `id` is not a GLX context (GLXBadContext). A context
/// destroyed while current stays valid until it is released (as with Mesa: piglit's
/// glx-destroycontext-3 makes it current again and destroys it twice).
pub fn info(id: usize) -> Option<GlxContextInfo> {
    contexts().get(&id).cloned()
}

/// What a current GLX context is bound to.
pub struct GlxBinding {
    pub dpy: usize,
    pub draw_id: XID,
    pub read_id: XID,
    pub draw: Arc<GlxDrawable>,
    pub read: Arc<GlxDrawable>,
}

/// Why glXMakeContextCurrent failed (the X error the spec names).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MakeCurrentError {
    BadContext,
    /// GLXBadDrawable, for this drawable.
    BadDrawable(XID),
    BadMatch,
    BadAccess,
    /// The calling thread is ending (see `current::thread_ending`): no context can become
    /// current, and there is no one left to report an error to.
    ThreadEnding,
}

/// What a drawable made for `config` (whose X visual is `visual`) holds.
pub fn surface_format(config: &FbConfig, visual: usize) -> SurfaceFormat {
    SurfaceFormat {
        depth_bits: config.depth_bits,
        stencil_bits: config.stencil_bits,
        accum_bits: config.accum_bits,
        alpha_bits: config.alpha_bits,
        double_buffered: config.double_buffered,
        visual,
        x_depth: config.visual.depth,
        buffer_size: config.attrib(super::config::GLX_BUFFER_SIZE).unwrap_or(0),
        fbconfig_id: config.id(),
    }
}

/// The GLX drawable `xid` names on `dpy`; a plain X window gets its implicit drawable, made
/// for `format`.
fn drawable_for(
    dpy: usize,
    xid: XID,
    format: SurfaceFormat,
) -> Result<Arc<GlxDrawable>, MakeCurrentError> {
    let d = dpy as *mut Display;
    if let Some(s) = drawable::lookup(d, xid) {
        return Ok(s);
    }
    // SAFETY: `dpy` is the application's open display (non-null: checked by the entry point).
    unsafe { drawable::implicit_window(d, xid, format) }.map_err(|e| match e {
        // A window of another depth than the context's visual (section 3.3.7).
        DrawableError::BadMatch => MakeCurrentError::BadMatch,
        _ => MakeCurrentError::BadDrawable(xid),
    })
}

/// Creates a context for `config` (None when `share` is given but is not a GLX context).
pub fn create(
    dpy: usize,
    config: FbConfig,
    visual: usize,
    render_type: i32,
    share: usize,
) -> Option<usize> {
    let group = match share {
        0 => None,
        s => Some(info(s)?.share_group),
    };
    let mut ctx = CapiContext::new(0, config.depth_bits, config.stencil_bits, config.accum_bits);
    if let Some(g) = group {
        ctx.gl = gl::Context::with_share_group(g);
    }
    let share_group = ctx.gl.share_group();
    let id = current::register(ctx);
    contexts().insert(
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
    Some(id)
}

/// Why glXCopyContext failed (the X error the spec names).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CopyError {
    /// GLXBadContext, for this handle.
    BadContext(usize),
    /// `dst` is current to some thread, or `src` is current to another thread than the
    /// caller (its state cannot be read while that thread may change it).
    BadAccess,
    /// The contexts are of different displays or screens.
    BadMatch,
}

/// glXCopyContext (section 3.3.7): the attribute groups of `mask` from `src` into `dst`, with
/// an implicit flush of `src` when it is current here.
pub fn copy(src: usize, dst: usize, mask: u32) -> Result<(), CopyError> {
    let s = info(src).ok_or(CopyError::BadContext(src))?;
    let d = info(dst).ok_or(CopyError::BadContext(dst))?;
    if d.bound {
        return Err(CopyError::BadAccess);
    }
    if s.dpy != d.dpy || s.config.visual.screen != d.config.visual.screen {
        return Err(CopyError::BadMatch);
    }
    if src == dst {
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
    let mut map = contexts();
    let Some(i) = map.get_mut(&id) else {
        return false;
    };
    if i.bound {
        i.destroyed = true;
    } else {
        map.remove(&id);
        drop(map);
        current::unregister(id);
    }
    true
}

/// The GLX context current on this thread.
pub fn current_glx() -> Option<usize> {
    current::current_id().filter(|id| contexts().contains_key(id))
}

/// Marks `id` no longer current, finishing a deferred destruction.
fn released(id: usize) {
    let mut map = contexts();
    let Some(i) = map.get_mut(&id) else { return };
    i.bound = false;
    if i.destroyed {
        map.remove(&id);
        drop(map);
        current::unregister(id);
    }
}

/// glXMakeContextCurrent. `ctx` 0 releases the current context (draw and read must be None).
pub fn make_current(dpy: usize, draw: XID, read: XID, ctx: usize) -> Result<(), MakeCurrentError> {
    let old = current_glx();
    if ctx == 0 {
        if draw != 0 || read != 0 {
            return Err(MakeCurrentError::BadMatch);
        }
        if let Some(old) = old {
            with_current((), CapiContext::glx_release);
            with_current((), |c| c.glx = None);
            current::set_current(None);
            released(old);
        }
        return Ok(());
    }
    let info = info(ctx).ok_or(MakeCurrentError::BadContext)?;
    if draw == 0 || read == 0 {
        return Err(MakeCurrentError::BadMatch);
    }
    let format = surface_format(&info.config, info.visual);
    let draw_s = drawable_for(dpy, draw, format)?;
    let read_s = if read == draw {
        draw_s.clone()
    } else {
        drawable_for(dpy, read, format)?
    };
    if old != Some(ctx) {
        with_current((), CapiContext::glx_release);
        if !current::set_current(Some(ctx)) {
            if current::thread_ending() {
                return Err(MakeCurrentError::ThreadEnding);
            }
            return Err(MakeCurrentError::BadAccess);
        }
        if let Some(i) = contexts().get_mut(&ctx) {
            i.bound = true;
        }
        if let Some(old) = old {
            released(old);
        }
    }
    with_current((), |c| {
        c.glx = Some(GlxBinding {
            dpy,
            draw_id: draw,
            read_id: read,
            draw: draw_s,
            read: read_s,
        });
        c.glx_bind(true);
    });
    Ok(())
}

impl CapiContext {
    /// (Re)binds the GL context to its drawables' framebuffers, after syncing their sizes
    /// with the X drawables (`force`: even when the size did not change).
    pub fn glx_bind(&mut self, force: bool) {
        self.glx_follow(None, force);
    }

    /// `glx_bind`, with the draw window's size when it is known already (`draw_size`).
    fn glx_follow(&mut self, draw_size: Option<(u32, u32)>, force: bool) {
        let Some(b) = &self.glx else { return };
        let draw = match draw_size {
            Some(size) => b.draw.follow_size(size),
            None => b.draw.sync_size(),
        };
        let resized = draw | (!Arc::ptr_eq(&b.draw, &b.read) && b.read.sync_size());
        if force || resized {
            let (draw, read) = (b.draw.fb.clone(), b.read.fb.clone());
            self.gl.make_current_rw(Some(draw), Some(read));
        }
    }

    /// Before glViewport: notices a window resize.
    pub fn glx_viewport(&mut self) {
        if self.glx.is_some() {
            self.glx_bind(false);
        }
    }

    /// After glFlush / glFinish (and before the context is released): presents the front
    /// buffer when it is being drawn to.
    pub fn glx_flush(&mut self) {
        if self.glx.is_none() || !std::mem::take(&mut self.rendered) {
            return;
        }
        let front = match self.query_int(GL_DRAW_BUFFER) {
            Some(b) => matches!(
                b as u32,
                GL_FRONT | GL_FRONT_AND_BACK | GL_FRONT_LEFT | GL_LEFT
            ),
            None => false,
        };
        let Some(b) = &self.glx else { return };
        if front || !b.draw.format.double_buffered {
            self.gl.finish();
            // A failed put (the window is gone) has no GL error; the next make-current or
            // swap reports the bad drawable.
            let _ = b.draw.present_front();
        }
    }

    /// Before the context stops being current on this thread: its rendering is finished (so
    /// that another context drawing to or reading from the same drawable sees it: piglit's
    /// glx-multi-context-single-window) and a front buffer is presented.
    pub fn glx_release(&mut self) {
        self.glx_flush();
        self.gl.finish();
    }

    /// glXSwapBuffers on the current context's draw drawable: implicit glFlush (the
    /// rendering is finished while the frame is converted: `finish_and_swap`), swap,
    /// resize check.
    pub fn glx_swap(&mut self) {
        self.rendered = false;
        let Some(b) = &self.glx else {
            self.gl.finish();
            return;
        };
        let draw = b.draw.clone();
        // The swap asks for the window's size (None: it did not).
        let size = draw.finish_and_swap(&mut self.gl).ok().flatten();
        self.glx_follow(size, false);
    }
}
