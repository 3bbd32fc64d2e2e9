//! GLXPbuffers (glXCreatePbuffer, GLX 1.4 section 3.3.5): offscreen framebuffers that
//! present nowhere, limited to `MAX_PBUFFER_SIZE` a side and `MAX_PBUFFER_PIXELS` in all.

use x11_dl::xlib::{Display, XID};

use super::{
    prepare, register, DrawableError, GlxDrawable, Kind, SurfaceFormat, MAX_PBUFFER_PIXELS,
    MAX_PBUFFER_SIZE,
};
use crate::xlib;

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
