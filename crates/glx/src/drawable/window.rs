//! Windows: GLXWindows (glXCreateWindow, GLX 1.4 section 3.3.4) and GLX 1.2's implicit
//! drawables of plain X windows (glXMakeCurrent), following the X window's size, and
//! glXSwapBuffers (section 3.3.10), which only windows have an effect on.

use std::sync::Arc;

use gl::framebuffer::ColorBuffer;
use x11_dl::xlib::{Display, Visual, XID};

use super::{
    check_x_drawable, geometry, lookup, prepare, register, registry, DrawableError, GlxDrawable,
    Kind, Registry, SurfaceFormat,
};
use crate::xlib::{self, BAD_DRAWABLE};

impl GlxDrawable {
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

    /// The presenter's spare image, at the framebuffer's size (see `Presenter::take_spare`).
    /// Call it on a live window.
    fn take_spare(&self) -> Result<crate::present::Target, u8> {
        let size = {
            let fb = self.lock_fb();
            (fb.width(), fb.height())
        };
        // SAFETY: a live drawable's display is open; `visual`/`x_depth` come from the
        // format, which `config` built from this display's visuals.
        unsafe {
            self.presenter().take_spare(
                self.dpy as *mut Display,
                self.format.visual as *mut Visual,
                self.format.x_depth,
                size,
            )
        }
    }

    /// The first half of a glXSwapBuffers whose new front buffer comes from elsewhere
    /// (remote mode: the render server swaps, and its frame is written into the front
    /// buffer): the swap's one round trip to X, asking for the window's size, which also
    /// completes the last put. Done while the render server draws the frame. None for a
    /// pbuffer, a pixmap or a single-buffered drawable, where a swap shows nothing.
    pub fn swap_round_trip(&self) -> Result<Option<(u32, u32)>, u8> {
        let Kind::Window { window, .. } = self.kind else {
            return Ok(None);
        };
        if !self.format.double_buffered || !self.is_live() {
            return Ok(None);
        }
        // SAFETY: a live drawable's display is open.
        unsafe {
            self.presenter()
                .window_size(self.dpy as *mut Display, window)
                .map(Some)
        }
    }

    /// Where a put from another thread goes (`present::side`): None but for a live window.
    /// Call it on the application's thread (it reads the display's name).
    pub fn side_target(&self) -> Option<crate::present::side::SideTarget> {
        let Kind::Window { window, .. } = self.kind else {
            return None;
        };
        let x = crate::xlib::xlib()?;
        if !self.is_live() || self.format.visual == 0 {
            return None;
        }
        // SAFETY: a live drawable's display is open; XDisplayString gives its NUL-terminated
        // name, owned by the display; `visual` is a Visual of this display (`config`).
        let (display, visual) = unsafe {
            let name = (x.XDisplayString)(self.dpy as *mut Display);
            if name.is_null() {
                return None;
            }
            let name = std::ffi::CStr::from_ptr(name)
                .to_string_lossy()
                .into_owned();
            (name, (*(self.format.visual as *mut Visual)).visualid)
        };
        Some(crate::present::side::SideTarget {
            display,
            window: window as u32,
            visual: visual as u32,
        })
    }

    /// Shows the front buffer through the side connection (`present::side`), from a thread
    /// that is not the application's. Err: why not.
    pub fn present_front_side(&self, t: &crate::present::side::SideTarget) -> Result<(), String> {
        if !self.is_live() {
            return Ok(());
        }
        let fb = self.lock_fb();
        crate::present::side::put_front(t, &fb)
    }

    /// The second half, once the frame is in the front buffer: shows it as
    /// `finish_and_swap` does, converted into the spare image, the put not waited for.
    pub fn show_swapped(&self) -> Result<(), u8> {
        let Kind::Window { window, .. } = self.kind else {
            return Ok(());
        };
        if !self.is_live() {
            return Ok(());
        }
        let Ok(mut target) = self.take_spare() else {
            return self.present_front();
        };
        let fb = self.lock_fb();
        target.convert(&fb, ColorBuffer::Front);
        // SAFETY: as above; `target` came from this presenter's `take_spare` on this display.
        unsafe {
            self.presenter()
                .put_target(self.dpy as *mut Display, window, target, false)
        }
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
        let taken = self.take_spare();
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
