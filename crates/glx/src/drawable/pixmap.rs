//! GLXPixmaps (glXCreatePixmap, glXCreateGLXPixmap, GLX 1.4 sections 3.3.5 and 3.4.2): a
//! framebuffer whose front buffer is put into an X pixmap when the context presents
//! (glFlush / glFinish / glXWaitGL, `GlxDrawable::present_front`), as into a window.

use x11_dl::xlib::{Display, XID};

use super::{check_x_drawable, prepare, register, DrawableError, GlxDrawable, Kind, SurfaceFormat};
use crate::xlib;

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
