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

use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::sync::{Arc, Mutex, MutexGuard, OnceLock};

use gl::framebuffer::ColorBuffer;
use gl::{Framebuffer, FramebufferConfig, SharedFramebuffer};
use x11_dl::xlib::{Display, Visual, XID};

use super::present::{Presenter, PutPath};
use super::xlib::{self, BAD_ALLOC, BAD_DRAWABLE, BAD_MATCH, BAD_PIXMAP, BAD_WINDOW};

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

    /// Follows the window's size: when XGetGeometry reports a size other than the
    /// framebuffer's, the framebuffer is resized (its contents become undefined; they are
    /// cleared) and true is returned. Pixmaps and pbuffers never change size. Call it with no
    /// rendering pending on the framebuffer (e.g. after a swap or at make-current).
    pub fn sync_size(&self) -> bool {
        let Kind::Window { window, .. } = self.kind else {
            return false;
        };
        if !self.is_live() {
            return false;
        }
        // SAFETY: a live drawable's display is open.
        let Some((w, h, _)) = (unsafe { geometry(self.dpy as *mut Display, window) }) else {
            return false;
        };
        self.follow_size((w, h))
    }

    /// Resizes the framebuffer to `size` (the window's, as the server reported it) when it
    /// differs; true when it did. As `sync_size`, with no rendering pending.
    pub fn follow_size(&self, (w, h): (u32, u32)) -> bool {
        let mut fb = self.lock_fb();
        if (fb.width(), fb.height()) == (w, h) {
            return false;
        }
        fb.resize(w, h);
        true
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

    /// glXSwapBuffers (GLX 1.4 section 3.3.10): the back buffer becomes the front buffer
    /// (`Framebuffer::swap_buffers`, which leaves the back buffer as it was, as Mesa does) and
    /// is presented. No effect on a single-buffered drawable or a pixmap (which are always
    /// single-buffered: GLX 1.4 section 3.3.5). Call it with the rendering finished.
    ///
    /// Returns the window's size (None for a pbuffer or without effect), for the caller to
    /// follow (`follow_size`) after the frame is shown. Asking for it first is the swap's one
    /// round trip to the server: it also completes the previous swap's put, so that this put
    /// is not waited for — the server copies the frame while the next one is drawn.
    pub fn swap_buffers(&self) -> Result<Option<(u32, u32)>, u8> {
        if !self.format.double_buffered || matches!(self.kind, Kind::Pixmap { .. }) {
            return Ok(None);
        }
        let mut fb = self.lock_fb();
        fb.swap_buffers();
        let Kind::Window { window, .. } = self.kind else {
            return Ok(None);
        };
        if !self.is_live() {
            return Err(BAD_DRAWABLE);
        }
        // SAFETY: a live drawable's display is open.
        let size = unsafe {
            self.presenter()
                .window_size(self.dpy as *mut Display, window)
        }?;
        self.put(&fb, false)?;
        Ok(Some(size))
    }

    /// glXSwapBuffers for the context drawing into this drawable: finishes its rendering
    /// (`gl`), then swaps and presents as `swap_buffers` does, converting the back buffer
    /// into the image tile by tile as the tiles are drawn (`gl::Context::finish_visiting`),
    /// so that the conversion reads pixels still in the cache and costs no pass of its own.
    /// The image converted into is the presenter's spare one (`Presenter::take_spare`): the
    /// server may still be reading the last frame's meanwhile. No lock is held while drawing.
    pub fn finish_and_swap(&self, gl: &mut gl::Context) -> Result<Option<(u32, u32)>, u8> {
        let Kind::Window { window, .. } = self.kind else {
            gl.finish();
            return self.swap_buffers();
        };
        if !self.format.double_buffered || !self.is_live() {
            gl.finish();
            return self.swap_buffers();
        }
        let dpy = self.dpy as *mut Display;
        let size = {
            let fb = self.lock_fb();
            (fb.width(), fb.height())
        };
        // SAFETY: a live drawable's display is open; `visual`/`x_depth` come from the
        // format, which `config` built from this display's visuals.
        let taken = unsafe {
            self.presenter().take_spare(
                dpy,
                self.format.visual as *mut Visual,
                self.format.x_depth,
                size,
            )
        };
        let Ok(mut target) = taken else {
            gl.finish();
            return self.swap_buffers();
        };
        // The back buffer is converted: after the swap it is the front one.
        let conversion = target.conversion(&self.lock_fb(), ColorBuffer::Back);
        let converted = match conversion {
            Some(c) => {
                gl.finish_visiting(&self.fb, &|i, t| c.convert(i, t));
                c.fits(&self.lock_fb())
            }
            None => {
                gl.finish();
                false
            }
        };
        let mut fb = self.lock_fb();
        fb.swap_buffers();
        let mut p = self.presenter();
        // SAFETY: as above; `target` came from this presenter's `take_spare` on `dpy`.
        unsafe {
            // The swap's one round trip, which also completes the last put.
            let win = match p.window_size(dpy, window) {
                Ok(win) => win,
                Err(e) => {
                    p.restore_spare(dpy, target);
                    return Err(e);
                }
            };
            if converted {
                p.put_target(dpy, window, target, false)?;
            } else {
                // The framebuffer changed size meanwhile: a present of its own.
                p.restore_spare(dpy, target);
                drop(p);
                self.put(&fb, false)?;
            }
            Ok(Some(win))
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

/// The GLXWindow of `window`, if it has one.
fn glx_window_of(reg: &Registry, dpy: usize, window: XID) -> Option<Arc<GlxDrawable>> {
    reg.values()
        .find(|d| {
            d.dpy == dpy
                && matches!(d.kind, Kind::Window { window: w, implicit: false } if w == window)
        })
        .cloned()
}

/// glXCreateWindow: a GLXWindow for X window `window`. Returns its new XID.
///
/// # Safety
/// `dpy` is null or an open display.
pub unsafe fn create_window(
    dpy: *mut Display,
    window: XID,
    fmt: SurfaceFormat,
) -> Result<XID, DrawableError> {
    // SAFETY: caller.
    unsafe { prepare(dpy)? };
    // SAFETY: `dpy` is open.
    let (w, h, _) = unsafe { check_x_drawable(dpy, window, &fmt, true)? };
    if glx_window_of(&registry(), dpy as usize, window).is_some() {
        return Err(DrawableError::BadAlloc);
    }
    // SAFETY: `dpy` is open.
    let xid = unsafe { xlib::alloc_id(dpy) }.ok_or(DrawableError::BadAlloc)?;
    let kind = Kind::Window {
        window,
        implicit: false,
    };
    register(GlxDrawable::new(dpy as usize, xid, kind, fmt, w, h));
    Ok(xid)
}

/// GLX 1.2 glXMakeCurrent on a plain X window: the window's drawable, created on first use
/// (or its GLXWindow's, when it has one).
///
/// # Safety
/// `dpy` is null or an open display.
pub unsafe fn implicit_window(
    dpy: *mut Display,
    window: XID,
    fmt: SurfaceFormat,
) -> Result<Arc<GlxDrawable>, DrawableError> {
    // SAFETY: caller.
    unsafe { prepare(dpy)? };
    {
        let reg = registry();
        if let Some(d) = reg.get(&(dpy as usize, window)) {
            return Ok(d.clone());
        }
        if let Some(d) = glx_window_of(&reg, dpy as usize, window) {
            return Ok(d);
        }
    }
    // SAFETY: `dpy` is open.
    let (w, h, _) = unsafe { check_x_drawable(dpy, window, &fmt, true)? };
    let kind = Kind::Window {
        window,
        implicit: true,
    };
    Ok(register(GlxDrawable::new(
        dpy as usize,
        window,
        kind,
        fmt,
        w,
        h,
    )))
}

/// glXCreatePixmap / glXCreateGLXPixmap: a GLXPixmap rendering into X pixmap `pixmap`.
/// Returns its new XID. Pixmaps are single-buffered (GLX 1.4 section 3.3.5): a double-buffered
/// format gets a single-buffered framebuffer.
///
/// # Safety
/// `dpy` is null or an open display.
pub unsafe fn create_pixmap(
    dpy: *mut Display,
    pixmap: XID,
    fmt: SurfaceFormat,
) -> Result<XID, DrawableError> {
    // SAFETY: caller.
    unsafe { prepare(dpy)? };
    // SAFETY: `dpy` is open.
    let (w, h, x_depth) = unsafe { check_x_drawable(dpy, pixmap, &fmt, false)? };
    // SAFETY: `dpy` is open.
    let xid = unsafe { xlib::alloc_id(dpy) }.ok_or(DrawableError::BadAlloc)?;
    let fmt = SurfaceFormat {
        double_buffered: false,
        x_depth,
        ..fmt
    };
    register(GlxDrawable::new(
        dpy as usize,
        xid,
        Kind::Pixmap { pixmap },
        fmt,
        w,
        h,
    ));
    Ok(xid)
}

/// glXCreatePbuffer: an offscreen drawable of `width` x `height`. Larger than
/// `MAX_PBUFFER_SIZE` (or `MAX_PBUFFER_PIXELS`) is BadAlloc, unless `largest` asks for the
/// largest pbuffer available instead (GLX 1.4 section 3.3.5). Returns its new XID.
///
/// # Safety
/// `dpy` is null or an open display.
pub unsafe fn create_pbuffer(
    dpy: *mut Display,
    fmt: SurfaceFormat,
    width: u32,
    height: u32,
    preserved: bool,
    largest: bool,
) -> Result<XID, DrawableError> {
    // SAFETY: caller.
    unsafe { prepare(dpy)? };
    let (w, h) = pbuffer_size(width, height, largest)?;
    // SAFETY: `dpy` is open.
    let xid = unsafe { xlib::alloc_id(dpy) }.ok_or(DrawableError::BadAlloc)?;
    let kind = Kind::Pbuffer { preserved, largest };
    register(GlxDrawable::new(dpy as usize, xid, kind, fmt, w, h));
    Ok(xid)
}

/// The size a pbuffer gets (see `create_pbuffer`). A zero side gets one pixel, as the
/// framebuffer's smallest size (GLX leaves 0x0 pbuffers to the implementation).
fn pbuffer_size(width: u32, height: u32, largest: bool) -> Result<(u32, u32), DrawableError> {
    let (mut w, mut h) = (width.max(1), height.max(1));
    let fits = |w: u32, h: u32| {
        w <= MAX_PBUFFER_SIZE
            && h <= MAX_PBUFFER_SIZE
            && w as u64 * h as u64 <= MAX_PBUFFER_PIXELS as u64
    };
    if !fits(w, h) {
        if !largest {
            return Err(DrawableError::BadAlloc);
        }
        w = w.min(MAX_PBUFFER_SIZE);
        h = h.min(MAX_PBUFFER_SIZE);
    }
    Ok((w, h))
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

/// Whether `xid` is a GLXWindow (from glXCreateWindow) whose X window no longer exists.
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn x_window_gone(dpy: *mut Display, xid: XID) -> bool {
    let Some(d) = lookup(dpy, xid) else {
        return false;
    };
    let Kind::Window {
        window,
        implicit: false,
    } = d.kind
    else {
        return false;
    };
    // SAFETY: caller.
    d.is_live() && unsafe { geometry(dpy, window) }.is_none()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pbuffer_sizes() {
        assert_eq!(pbuffer_size(0, 7, false), Ok((1, 7)));
        assert_eq!(pbuffer_size(4096, 4096, false), Ok((4096, 4096)));
        assert_eq!(pbuffer_size(4097, 10, false), Err(DrawableError::BadAlloc));
        assert_eq!(pbuffer_size(100_000, 10, true), Ok((4096, 10)));
        assert_eq!(DrawableError::BadMatch.x_code(), 8);
    }
}
