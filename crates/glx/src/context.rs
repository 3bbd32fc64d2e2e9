//! What GLX knows of its contexts (GLX 1.4 sections 3.3.7, 3.3.8), besides their GL state.
//!
//! A GLXContext is a context of the C ABI's registry: its handle is the registry id (a small
//! integer handed to C as a pointer, looked up, never dereferenced). This module keeps what
//! GLX adds to it, by that id: the FBConfig it was made for, its display, whether it is
//! current, and whether glXDestroyContext was called while it was current (section 3.3.7:
//! the context is then destroyed when it stops being current; until then its handle stays
//! valid). The C ABI owns the registry and the current-context slot; it asks this module
//! what a call may do ([`destroy`], [`released`], [`check_copy`]) and for the drawables a
//! context is to be bound to ([`prepare_binding`]).

use std::collections::HashMap;
use std::sync::{Arc, Mutex, MutexGuard, OnceLock};

use x11_dl::xlib::{Display, XID};

use crate::binding::Binding;
use crate::config::{FbConfig, GLX_BUFFER_SIZE};
use crate::drawable::{self, DrawableError, GlxDrawable, SurfaceFormat};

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

/// Whether `id` is a GLX context.
pub fn is_glx(id: usize) -> bool {
    contexts().contains_key(&id)
}

/// Records the new context `id` (not current yet).
pub fn insert(id: usize, info: GlxContextInfo) {
    contexts().insert(id, info);
}

/// A share list that is not a GLX context (GLXBadContext).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BadShareList;

/// The share group a new context gets from share list `share` (0: none, Ok(None)).
pub fn share_group_of(share: usize) -> Result<Option<gl::ShareGroup>, BadShareList> {
    match share {
        0 => Ok(None),
        s => info(s).map(|i| Some(i.share_group)).ok_or(BadShareList),
    }
}

/// What glXDestroyContext does to a context.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Destroy {
    /// Not a GLX context: GLXBadContext.
    BadContext,
    /// Forgotten here: the caller destroys it now.
    Now,
    /// It is current: destroyed when it is released ([`released`]).
    Deferred,
}

/// glXDestroyContext on `id` (see [`Destroy`]).
pub fn destroy(id: usize) -> Destroy {
    let mut map = contexts();
    let Some(i) = map.get_mut(&id) else {
        return Destroy::BadContext;
    };
    if i.bound {
        i.destroyed = true;
        Destroy::Deferred
    } else {
        map.remove(&id);
        Destroy::Now
    }
}

/// Marks `id` current on some thread.
pub fn set_bound(id: usize) {
    if let Some(i) = contexts().get_mut(&id) {
        i.bound = true;
    }
}

/// Marks `id` no longer current; true when a deferred destruction is due (it is forgotten
/// here, the caller destroys it).
pub fn released(id: usize) -> bool {
    let mut map = contexts();
    let Some(i) = map.get_mut(&id) else {
        return false;
    };
    i.bound = false;
    if i.destroyed {
        map.remove(&id);
        return true;
    }
    false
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

/// The checks of glXCopyContext (section 3.3.7) that GLX makes; Ok(true) when `src` is
/// `dst` (nothing to copy).
pub fn check_copy(src: usize, dst: usize) -> Result<bool, CopyError> {
    let s = info(src).ok_or(CopyError::BadContext(src))?;
    let d = info(dst).ok_or(CopyError::BadContext(dst))?;
    if d.bound {
        return Err(CopyError::BadAccess);
    }
    if s.dpy != d.dpy || s.config.visual.screen != d.config.visual.screen {
        return Err(CopyError::BadMatch);
    }
    Ok(src == dst)
}

/// Why glXMakeContextCurrent failed (the X error the spec names).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MakeCurrentError {
    BadContext,
    /// GLXBadDrawable, for this drawable.
    BadDrawable(XID),
    BadMatch,
    BadAccess,
    /// The calling thread is ending: no context can become current, and there is no one
    /// left to report an error to.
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
        buffer_size: config.attrib(GLX_BUFFER_SIZE).unwrap_or(0),
        fbconfig_id: config.id(),
    }
}

/// The GLX drawable `xid` names on `dpy`; a plain X window gets its implicit drawable, made
/// for `format`.
///
/// # Safety
/// `dpy` is an open display.
unsafe fn drawable_for(
    dpy: usize,
    xid: XID,
    format: SurfaceFormat,
) -> Result<Arc<GlxDrawable>, MakeCurrentError> {
    let d = dpy as *mut Display;
    if let Some(s) = drawable::lookup(d, xid) {
        return Ok(s);
    }
    // SAFETY: `dpy` is open (caller).
    unsafe { drawable::implicit_window(d, xid, format) }.map_err(|e| match e {
        // A window of another depth than the context's visual (section 3.3.7).
        DrawableError::BadMatch => MakeCurrentError::BadMatch,
        _ => MakeCurrentError::BadDrawable(xid),
    })
}

/// The checks of glXMakeContextCurrent with context `ctx` (not 0) that GLX makes, and the
/// binding it gets: `ctx` must be a GLX context, `draw` and `read` drawables of `dpy` (a plain
/// X window gets its implicit drawable).
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn prepare_binding(
    dpy: *mut Display,
    draw: XID,
    read: XID,
    ctx: usize,
) -> Result<Binding, MakeCurrentError> {
    let info = info(ctx).ok_or(MakeCurrentError::BadContext)?;
    if draw == 0 || read == 0 {
        return Err(MakeCurrentError::BadMatch);
    }
    let dpy = dpy as usize;
    let format = surface_format(&info.config, info.visual);
    // SAFETY: `dpy` is open (caller).
    let draw_s = unsafe { drawable_for(dpy, draw, format) }?;
    let read_s = if read == draw {
        draw_s.clone()
    } else {
        // SAFETY: as above.
        unsafe { drawable_for(dpy, read, format) }?
    };
    Ok(Binding {
        dpy,
        draw_id: draw,
        read_id: read,
        draw: draw_s,
        read: read_s,
    })
}
