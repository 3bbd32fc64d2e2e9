//! MIT-SHM presentation (the MIT-SHM extension, `XShmCreateImage` / `XShmAttach` /
//! `XShmPutImage`): the image lives in a System V shared-memory segment that the server
//! attaches, so a put sends no pixels, the server reads them straight from the segment. Only
//! a local display can attach it; where the server has no MIT-SHM or attaching fails, the
//! presenter falls back to `put_image` for good. The server reads the segment during the
//! put, which is why the presenter completes a put before the image is written again.

use std::os::raw::{c_char, c_uint};
use std::ptr;

use x11_dl::xlib::{Display, Visual, XImage, Xlib, ZPixmap};
use x11_dl::xshm::{XShmSegmentInfo, Xext};

use super::layout::{image_layout, image_len};
use super::target::{Memory, Target};
use crate::xlib;

/// An image in a shared-memory segment attached by the server; None when the server has
/// no MIT-SHM or cannot attach it (a remote display), or the segment cannot be made.
///
/// # Safety
/// `dpy` is an open display and `visual` one of its visuals, of depth `depth`.
pub(super) unsafe fn create(
    dpy: *mut Display,
    visual: *mut Visual,
    depth: i32,
    w: u32,
    h: u32,
) -> Option<Target> {
    let x = xlib::xlib()?;
    let xe = xlib::xext()?;
    // SAFETY: `dpy` is open (caller).
    unsafe { keep_libxext_alive(x, xe, dpy) };
    // SAFETY: `dpy` is open (caller).
    if unsafe { (xe.XShmQueryExtension)(dpy) } == 0 {
        return None;
    }
    let mut info = Box::new(XShmSegmentInfo {
        shmseg: 0,
        shmid: -1,
        shmaddr: ptr::null_mut(),
        readOnly: 0,
    });
    // SAFETY: valid display and visual (caller); `info` is boxed, so the pointer Xlib keeps
    // in the image's obdata stays valid for the image's life (the Target owns both).
    let image = unsafe {
        (xe.XShmCreateImage)(
            dpy,
            visual,
            depth as c_uint,
            ZPixmap,
            ptr::null_mut(),
            &mut *info,
            w,
            h,
        )
    };
    if image.is_null() {
        return None;
    }
    // SAFETY: the image is live.
    let (len, layout) = unsafe { (image_len(image), image_layout(image)) };
    let destroy = |image: *mut XImage| {
        // SAFETY: the image is live and its data is not ours to free by Xlib.
        unsafe {
            (*image).data = ptr::null_mut();
            (x.XDestroyImage)(image);
        }
    };
    let Some(layout) = layout else {
        destroy(image);
        return None;
    };
    // SAFETY: plain System V calls; the segment is private to this process until the server
    // attaches it, and is marked for removal right after, so it cannot leak.
    unsafe {
        let id = libc::shmget(libc::IPC_PRIVATE, len.max(1), libc::IPC_CREAT | 0o600);
        if id < 0 {
            destroy(image);
            return None;
        }
        let addr = libc::shmat(id, ptr::null(), 0);
        if addr as isize == -1 {
            libc::shmctl(id, libc::IPC_RMID, ptr::null_mut());
            destroy(image);
            return None;
        }
        info.shmid = id;
        info.shmaddr = addr as *mut c_char;
        (*image).data = addr as *mut c_char;
        let info_ptr: *mut XShmSegmentInfo = &mut *info;
        let (ok, err) = xlib::trap(dpy, |_| (xe.XShmAttach)(dpy, info_ptr));
        libc::shmctl(id, libc::IPC_RMID, ptr::null_mut());
        if ok == 0 || err.is_some() {
            libc::shmdt(addr);
            destroy(image);
            return None;
        }
    }
    Some(Target {
        image,
        width: w,
        height: h,
        layout,
        memory: Memory::Shm(info),
        shown: Vec::new(),
    })
}

/// A display connection of softgl's own, opened once before the first MIT-SHM call and
/// never closed (its address; 0 when it could not be opened).
static KEEPER: std::sync::OnceLock<usize> = std::sync::OnceLock::new();

/// Works around a race in libXext. Its first use of an extension on a display (MIT-SHM here)
/// also registers the display with libXext's Generic Event bookkeeping, and XCloseDisplay
/// frees that bookkeeping once the last registered display is closed, with an unlocked
/// check. So two threads closing their displays at once both free it: a double free, seen
/// as heap corruption in piglit-like programs with one display per thread
/// (`tests/x11/glx_threads.c`: 9 of 100 runs under AddressSanitizer, "attempting
/// double-free" in XCloseDisplay). Mesa's GLX does not use libXext. A display of softgl's
/// own that is registered first and never closed keeps the count above zero, and, being set
/// up once on one thread before any other MIT-SHM use, also settles libXext's unlocked
/// lazy initialisation of that bookkeeping.
///
/// # Safety
/// `dpy` is an open display.
unsafe fn keep_libxext_alive(x: &Xlib, xe: &Xext, dpy: *mut Display) {
    KEEPER.get_or_init(|| {
        // SAFETY: `dpy` is open (caller); its display string is a NUL-terminated string
        // Xlib owns, read by XOpenDisplay before returning.
        unsafe {
            let keeper = (x.XOpenDisplay)((x.XDisplayString)(dpy));
            if !keeper.is_null() {
                (xe.XShmQueryExtension)(keeper);
            }
            keeper as usize
        }
    });
}

/// Puts all of `t` (an image in an attached segment) at the top-left of `drawable`, sending
/// no completion event.
///
/// # Safety
/// `dpy` is the open display `t` was made and attached on, `drawable` an XID of it (checked
/// by the server) and `gc` a GC of it.
pub(super) unsafe fn put(xe: &Xext, dpy: *mut Display, drawable: u64, gc: usize, t: &Target) {
    let image: *mut XImage = t.image;
    // SAFETY: as this function's contract; `image` is live and its data is the segment.
    unsafe {
        (xe.XShmPutImage)(
            dpy, drawable, gc as _, image, 0, 0, 0, 0, t.width, t.height, 0,
        )
    };
}

/// Has the server detach the segment (it stays mapped here until `unmap`).
///
/// # Safety
/// `dpy` is the open display the segment was attached on.
pub(super) unsafe fn detach(dpy: *mut Display, info: &mut XShmSegmentInfo) {
    if let Some(xe) = xlib::xext() {
        // SAFETY: the segment was attached on `dpy` (open, per the caller).
        unsafe { (xe.XShmDetach)(dpy, info) };
    }
}

/// Unmaps the segment from this process.
///
/// # Safety
/// The segment is mapped at `info.shmaddr` (or that is null) and nothing reads or writes it
/// afterwards (the image pointing into it is being destroyed).
pub(super) unsafe fn unmap(info: &mut XShmSegmentInfo) {
    if !info.shmaddr.is_null() {
        // SAFETY: mapped by `shmat` in `create` and detached only here (the caller).
        unsafe { libc::shmdt(info.shmaddr as *const libc::c_void) };
        info.shmaddr = ptr::null_mut();
    }
}
