//! GLX drawables: windows, pixmaps and pbuffers (GLX 1.4 sections 3.3.4-3.3.6, 3.3.10) and
//! their framebuffers.
//!
//! Every GLX drawable is a [`GlxDrawable`]: a `gl::SharedFramebuffer` that contexts render
//! into, plus what it presents to. They live in one registry keyed by (Display address, XID):
//! - **GLXWindow** ([`create_window`], glXCreateWindow): its id is a new XID from `XAllocID`,
//!   distinct from the X window's (as with a server-side GLX, so destroying one never
//!   confuses it with the other); a second GLXWindow for the same window is BadAlloc.
//! - **Implicit window** ([`implicit_window`]): GLX 1.2's glXMakeCurrent on a plain X window.
//!   Keyed by the window's own id, created on first use and reused; when the window already
//!   has a GLXWindow, that one is used, so both names share one framebuffer.
//! - **GLXPixmap** ([`create_pixmap`], glXCreatePixmap and glXCreateGLXPixmap): a new XID;
//!   rendering lands in the X pixmap when the context presents at glFlush/glFinish/glXWaitGL
//!   ([`GlxDrawable::present_front`]).
//! - **GLXPbuffer** ([`create_pbuffer`]): offscreen only, a new XID.
//!
//! X ids from the application are validated with a trapped `XGetGeometry` (BadWindow /
//! BadPixmap, never a crash), and a drawable's depth must be its format's visual depth
//! (BadMatch). Window sizes are followed with [`GlxDrawable::sync_size`].
//!
//! X resources of a drawable (its GC and image, see `present`) are released at `destroy`,
//! when the application passes a display that is known to be open, and forgotten (released
//! by the server) when the display closes: the registry watches each display's
//! XCloseDisplay (`xlib::watch_display`) and drops that display's drawables first.
//!
//! Modules, one per kind: `window` (GLXWindows, implicit windows, resizes, glXSwapBuffers),
//! `pixmap`, `pbuffer`; this one has what they share (the drawable, its registry, the checks
//! of X ids). How a frame reaches the X drawable is `present`'s.

use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::sync::{Arc, Mutex, MutexGuard, OnceLock};

use gl::framebuffer::ColorBuffer;
use gl::{Framebuffer, FramebufferConfig, SharedFramebuffer};
use x11_dl::xlib::{Display, Visual, XID};

use crate::present::{Presenter, PutPath};
use crate::xlib::{self, BAD_ALLOC, BAD_DRAWABLE, BAD_MATCH, BAD_PIXMAP, BAD_WINDOW};

mod pbuffer;
mod pixmap;
mod window;

pub use pbuffer::create_pbuffer;
pub use pixmap::create_pixmap;
pub use window::{create_window, implicit_window, x_window_gone};

/// glXQueryDrawable attributes (GLX 1.4 table 3.5) and glXSelectEvent's one mask bit.
pub const GLX_FBCONFIG_ID: u32 = 0x8013;
pub const GLX_PRESERVED_CONTENTS: u32 = 0x801B;
pub const GLX_LARGEST_PBUFFER: u32 = 0x801C;
pub const GLX_WIDTH: u32 = 0x801D;
pub const GLX_HEIGHT: u32 = 0x801E;
pub const GLX_EVENT_MASK: u32 = 0x801F;
pub const GLX_PBUFFER_CLOBBER_MASK: u32 = 0x0800_0000;

/// The largest pbuffer side (what GLX_MAX_PBUFFER_WIDTH/HEIGHT should report); pbuffers are
/// limited to `MAX_PBUFFER_PIXELS` in all.
pub const MAX_PBUFFER_SIZE: u32 = 4096;
pub const MAX_PBUFFER_PIXELS: u32 = MAX_PBUFFER_SIZE * MAX_PBUFFER_SIZE;

/// What a drawable's FBConfig / visual says about its buffers (filled by `config`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SurfaceFormat {
    pub depth_bits: u8,
    pub stencil_bits: u8,
    pub accum_bits: u8,
    pub alpha_bits: u8,
    pub double_buffered: bool,
    /// The X `Visual*` of the FBConfig, as an address (0: none, e.g. a pbuffer-only config).
    pub visual: usize,
    /// The visual's depth (the depth of windows it draws to, and of pixmaps unless they have
    /// `buffer_size`). A GLXPixmap's format holds its X pixmap's depth.
    pub x_depth: i32,
    /// The config's GLX_BUFFER_SIZE: a pixmap may also have this depth (GLX 1.4 section 3.3.5
    /// asks for "an X Pixmap of the depth specified by the desired GLXFBConfig", and a config
    /// with destination alpha on a depth-24 visual has a buffer size of 32).
    pub buffer_size: i32,
    pub fbconfig_id: i32,
}

impl SurfaceFormat {
    fn framebuffer(&self, width: u32, height: u32) -> SharedFramebuffer {
        Framebuffer::shared(FramebufferConfig {
            width,
            height,
            depth_bits: self.depth_bits,
            stencil_bits: self.stencil_bits,
            accum_bits: self.accum_bits,
            alpha_bits: self.alpha_bits,
            double_buffered: self.double_buffered,
        })
    }
}

/// What kind of GLX drawable, and what it presents to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A GLXWindow or an implicit window: presents to X window `window`.
    Window { window: XID, implicit: bool },
    /// A GLXPixmap: presents to X pixmap `pixmap`.
    Pixmap { pixmap: XID },
    /// A GLXPbuffer: offscreen only.
    Pbuffer { preserved: bool, largest: bool },
}

/// Why creating a drawable failed: the X (or GLX) error the entry point reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DrawableError {
    /// libX11 could not be loaded, or the display is null.
    NoDisplay,
    /// The window id is not a window (BadWindow).
    BadWindow,
    /// The pixmap id is not a pixmap (BadPixmap).
    BadPixmap,
    /// Depth (or visual) of the X drawable does not match the format (BadMatch).
    BadMatch,
    /// The window already has a GLXWindow, or the pbuffer is too large (BadAlloc).
    BadAlloc,
}

impl DrawableError {
    /// The X protocol error code (0 for NoDisplay).
    pub fn x_code(self) -> u8 {
        match self {
            DrawableError::NoDisplay => 0,
            DrawableError::BadWindow => BAD_WINDOW,
            DrawableError::BadPixmap => BAD_PIXMAP,
            DrawableError::BadMatch => BAD_MATCH,
            DrawableError::BadAlloc => BAD_ALLOC,
        }
    }
}

/// One GLX drawable (see the module docs).
pub struct GlxDrawable {
    /// What contexts render into.
    pub fb: SharedFramebuffer,
    /// The display's address.
    pub dpy: usize,
    /// The GLX id (for an implicit window, the X window's id).
    pub xid: XID,
    pub kind: Kind,
    pub format: SurfaceFormat,
    /// glXSelectEvent's mask.
    event_mask: AtomicU32,
    /// False once destroyed or its display closed: nothing is sent to X any more.
    live: AtomicBool,
    presenter: Mutex<Presenter>,
}

impl std::fmt::Debug for GlxDrawable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GlxDrawable")
            .field("dpy", &self.dpy)
            .field("xid", &self.xid)
            .field("kind", &self.kind)
            .finish_non_exhaustive()
    }
}

impl GlxDrawable {
    fn new(dpy: usize, xid: XID, kind: Kind, format: SurfaceFormat, w: u32, h: u32) -> Self {
        GlxDrawable {
            fb: format.framebuffer(w, h),
            dpy,
            xid,
            kind,
            format,
            event_mask: AtomicU32::new(0),
            live: AtomicBool::new(true),
            presenter: Mutex::new(Presenter::default()),
        }
    }

    fn lock_fb(&self) -> MutexGuard<'_, Framebuffer> {
        self.fb.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn presenter(&self) -> MutexGuard<'_, Presenter> {
        self.presenter.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The X window or pixmap this drawable presents to (None for a pbuffer).
    pub fn x_drawable(&self) -> Option<XID> {
        match self.kind {
            Kind::Window { window, .. } => Some(window),
            Kind::Pixmap { pixmap } => Some(pixmap),
            Kind::Pbuffer { .. } => None,
        }
    }

    /// Whether the drawable is still registered and its display open.
    pub fn is_live(&self) -> bool {
        self.live.load(Ordering::Acquire)
    }

    /// glXSelectEvent.
    pub fn select_event(&self, mask: u32) {
        self.event_mask.store(mask, Ordering::Relaxed);
    }

    /// glXGetSelectedEvent.
    pub fn selected_event(&self) -> u32 {
        self.event_mask.load(Ordering::Relaxed)
    }

    /// Turns MIT-SHM off for this drawable (XPutImage from then on).
    pub fn disable_shm(&self) {
        let dpy = self.dpy as *mut Display;
        let mut p = self.presenter();
        if self.is_live() {
            // SAFETY: a live drawable's display is open (it is marked dead before closing).
            unsafe { p.release(dpy) };
        }
        p.disable_shm();
    }

    /// Which X request the last present used (None before the first).
    pub fn put_path(&self) -> Option<PutPath> {
        self.presenter().path()
    }

    /// Copies the front colour buffer into the X window or pixmap (nothing for a pbuffer),
    /// waiting for the server to have it. Call it with the rendering finished
    /// (`gl::Context::finish`). Err: the X error of the put (e.g. BadDrawable when the window
    /// was destroyed, or the drawable was).
    pub fn present_front(&self) -> Result<(), u8> {
        let fb = self.lock_fb();
        self.put(&fb, true)
    }

    /// Puts the front buffer of `fb` (this drawable's) into the X drawable (see
    /// `Presenter::present`; `wait`: for the server to have handled it).
    fn put(&self, fb: &Framebuffer, wait: bool) -> Result<(), u8> {
        let Some(target) = self.x_drawable() else {
            return Ok(());
        };
        if !self.is_live() {
            return Err(BAD_DRAWABLE);
        }
        let mut p = self.presenter();
        // SAFETY: a live drawable's display is open; `visual`/`x_depth` come from the
        // format, which `config` built from this display's visuals.
        unsafe {
            p.present(
                self.dpy as *mut Display,
                target,
                self.format.visual as *mut Visual,
                self.format.x_depth,
                fb,
                ColorBuffer::Front,
                wait,
            )
        }
    }

    /// glXQueryDrawable (GLX 1.4 section 3.3.6, table 3.5); None for other attributes.
    pub fn query(&self, attribute: u32) -> Option<u32> {
        let (w, h) = {
            let fb = self.lock_fb();
            (fb.width(), fb.height())
        };
        match attribute {
            GLX_WIDTH => Some(w),
            GLX_HEIGHT => Some(h),
            GLX_FBCONFIG_ID => Some(self.format.fbconfig_id as u32),
            GLX_EVENT_MASK => Some(self.selected_event()),
            GLX_PRESERVED_CONTENTS => Some(match self.kind {
                Kind::Pbuffer { preserved, .. } => preserved as u32,
                _ => 1,
            }),
            GLX_LARGEST_PBUFFER => Some(match self.kind {
                Kind::Pbuffer { largest, .. } => largest as u32,
                _ => 0,
            }),
            _ => None,
        }
    }

    /// Frees the drawable's X resources; nothing is sent to X afterwards.
    ///
    /// # Safety
    /// The drawable's display is open.
    unsafe fn release(&self) {
        if self.live.swap(false, Ordering::AcqRel) {
            // SAFETY: caller.
            unsafe { self.presenter().release(self.dpy as *mut Display) };
        }
    }
}

/// Width, height and depth of an X window or pixmap; None when `id` names neither.
///
/// # Safety
/// `dpy` is an open display.
unsafe fn geometry(dpy: *mut Display, id: XID) -> Option<(u32, u32, u32)> {
    if id == 0 {
        return None;
    }
    // SAFETY: `dpy` is open (caller).
    unsafe { xlib::geometry(dpy, id, 0) }.0
}

/// Whether `id` is a window (rather than a pixmap): windows have attributes.
///
/// # Safety
/// `dpy` is an open display.
unsafe fn is_window(dpy: *mut Display, id: XID) -> bool {
    // SAFETY: `dpy` is open (caller); XGetWindowAttributes on a pixmap is a trapped BadWindow.
    let (ok, err) = unsafe {
        xlib::trap(dpy, |xl| {
            let mut attrs = std::mem::zeroed();
            (xl.XGetWindowAttributes)(dpy, id, &mut attrs)
        })
    };
    ok != 0 && err.is_none()
}

type Registry = HashMap<(usize, XID), Arc<GlxDrawable>>;

fn registry() -> MutexGuard<'static, Registry> {
    static MAP: OnceLock<Mutex<Registry>> = OnceLock::new();
    MAP.get_or_init(|| Mutex::new(HashMap::new()))
        .lock()
        .unwrap_or_else(|e| e.into_inner())
}

/// Forgets every drawable of a display that is being closed (its X resources go with the
/// connection). Registered as a close-display hook.
fn display_closed(dpy: usize) {
    let gone: Vec<Arc<GlxDrawable>> = {
        let mut reg = registry();
        let keys: Vec<_> = reg.keys().filter(|k| k.0 == dpy).copied().collect();
        keys.into_iter().filter_map(|k| reg.remove(&k)).collect()
    };
    for d in gone {
        // No requests from a close hook: libXext has already dropped its per-display data
        // for MIT-SHM, and an XShmDetach now would bring back a stale copy of it.
        d.live.store(false, Ordering::Release);
        d.presenter().forget();
    }
}

/// Checks the display and starts watching it for XCloseDisplay.
///
/// # Safety
/// `dpy` is null or an open display.
unsafe fn prepare(dpy: *mut Display) -> Result<(), DrawableError> {
    if dpy.is_null() || xlib::xlib().is_none() {
        return Err(DrawableError::NoDisplay);
    }
    xlib::on_close_display(display_closed);
    // SAFETY: caller.
    unsafe { xlib::watch_display(dpy) };
    Ok(())
}

/// Checks that `id` is a window or pixmap (as `want_window` says) of the format's depth, and
/// returns its size.
///
/// # Safety
/// `dpy` is an open display.
unsafe fn check_x_drawable(
    dpy: *mut Display,
    id: XID,
    fmt: &SurfaceFormat,
    want_window: bool,
) -> Result<(u32, u32, i32), DrawableError> {
    let bad = if want_window {
        DrawableError::BadWindow
    } else {
        DrawableError::BadPixmap
    };
    // SAFETY: caller.
    let (w, h, depth) = unsafe { geometry(dpy, id) }.ok_or(bad)?;
    // SAFETY: caller.
    if unsafe { is_window(dpy, id) } != want_window {
        return Err(bad);
    }
    let depth = depth as i32;
    let pixmap_depth = !want_window && depth == fmt.buffer_size;
    if fmt.visual == 0 || (depth != fmt.x_depth && !pixmap_depth) {
        return Err(DrawableError::BadMatch);
    }
    Ok((w, h, depth))
}

fn register(d: GlxDrawable) -> Arc<GlxDrawable> {
    let d = Arc::new(d);
    registry().insert((d.dpy, d.xid), d.clone());
    d
}

/// The drawable registered as `xid` on `dpy` (GLXWindow, GLXPixmap, GLXPbuffer, or an implicit
/// window by its X window id).
pub fn lookup(dpy: *mut Display, xid: XID) -> Option<Arc<GlxDrawable>> {
    registry().get(&(dpy as usize, xid)).cloned()
}

/// glXDestroyWindow / glXDestroyPixmap / glXDestroyGLXPixmap / glXDestroyPbuffer: forgets the
/// drawable and frees its X resources. A context it is current to keeps the framebuffer
/// until it is made current elsewhere (GLX 1.4 section 3.3.4), but nothing reaches X any
/// more. False when `xid` is not a drawable of `dpy`.
///
/// # Safety
/// `dpy` is null or an open display.
pub unsafe fn destroy(dpy: *mut Display, xid: XID) -> bool {
    let Some(d) = registry().remove(&(dpy as usize, xid)) else {
        return false;
    };
    // SAFETY: the drawable is registered on `dpy`, which is therefore not null, and open
    // (caller).
    unsafe { d.release() };
    true
}
