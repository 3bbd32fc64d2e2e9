//! XPutImage presentation (core X protocol PutImage): the image lives in softgl's own memory
//! and its pixels travel in the request, so it works with any display, remote ones included;
//! Xlib has copied them out by the time the request is queued, so the image may be written
//! again right away.

use std::os::raw::{c_char, c_uint};
use std::ptr;

use x11_dl::xlib::{Display, Visual, Xlib, ZPixmap};

use super::layout::{image_layout, image_len};
use super::target::{Memory, Target};
use crate::xlib::{BAD_ALLOC, BAD_MATCH};

/// A new image of `w` x `h` for `visual` in softgl's memory. Err: BadMatch for a layout
/// softgl does not convert to, BadAlloc when memory ran out.
///
/// # Safety
/// `dpy` is an open display and `visual` one of its visuals, of depth `depth`.
pub(super) unsafe fn create(
    x: &Xlib,
    dpy: *mut Display,
    visual: *mut Visual,
    depth: i32,
    w: u32,
    h: u32,
) -> Result<Target, u8> {
    // SAFETY: `dpy`/`visual`/`depth` are valid (caller); a null data pointer asks Xlib
    // only to compute the layout (bytes_per_line, bits_per_pixel) for us.
    let image = unsafe {
        (x.XCreateImage)(
            dpy,
            visual,
            depth as c_uint,
            ZPixmap,
            0,
            ptr::null_mut(),
            w,
            h,
            32,
            0,
        )
    };
    if image.is_null() {
        return Err(BAD_ALLOC);
    }
    // SAFETY: XCreateImage returned a live image.
    let (len, layout) = unsafe { (image_len(image), image_layout(image)) };
    let mut data = Vec::new();
    let ok = layout.is_some() && data.try_reserve_exact(len).is_ok();
    if !ok {
        // SAFETY: the image is live and has no data.
        unsafe { (x.XDestroyImage)(image) };
        return Err(if layout.is_none() {
            BAD_MATCH
        } else {
            BAD_ALLOC
        });
    }
    data.resize(len, 0);
    // SAFETY: the image is live; `data` outlives it (both are owned by the Target, and
    // `free_local` clears the pointer before destroying the image).
    unsafe { (*image).data = data.as_mut_ptr() as *mut c_char };
    Ok(Target {
        image,
        width: w,
        height: h,
        layout: layout.expect("checked above"),
        memory: Memory::Heap(data),
        shown: Vec::new(),
    })
}

/// Puts all of `t` at the top-left of `drawable`.
///
/// # Safety
/// `dpy` is the open display `t` was made for, `drawable` an XID of it (checked by the
/// server) and `gc` a GC of it.
pub(super) unsafe fn put(x: &Xlib, dpy: *mut Display, drawable: u64, gc: usize, t: &Target) {
    // SAFETY: as this function's contract; `t.image` is live and its data holds the frame.
    unsafe {
        (x.XPutImage)(
            dpy, drawable, gc as _, t.image, 0, 0, 0, 0, t.width, t.height,
        )
    };
}
