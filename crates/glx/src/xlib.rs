//! libX11 and libXext loaded at run time (x11-dl), X error trapping, and display-close hooks.
//!
//! Why at run time: softgl's `libGL.so.1` must load (and OSMesa must work) on machines without
//! X libraries, and building it needs no X development files. The libraries are opened once,
//! on the first GLX call that needs them ([`xlib`], [`xext`]); `None` when they are missing.
//!
//! Why error trapping: a client-side GLX issues X requests that may fail for reasons that are
//! not the application's fault or that GLX turns into its own errors (GLX 1.4 section 3.3.4:
//! glXCreateWindow with an invalid window is BadWindow; MIT-SHM attaching fails on a remote
//! display). Xlib reports errors asynchronously to one process-global handler, whose default
//! exits the program. [`trap`] serialises trapping with a mutex, installs its own handler,
//! runs the requests, `XSync`s (so every reply or error of those requests has arrived; not
//! needed when the last request has a reply, [`trap_with`]) and restores the previous handler. Errors of *other* requests (earlier ones on the same
//! display, or any on another display) are passed on to the previous handler unchanged, so
//! trapping never swallows an application's own errors.
//!
//! Why close hooks: GLX drawables keep X resources of a display (a GC, a shared-memory
//! segment). Touching a display after the application's `XCloseDisplay` would be a use after
//! free, so per-display state is dropped from an Xlib close-display callback
//! (`XESetCloseDisplay`, as Mesa's Xlib GLX does), see [`watch_display`].

use std::collections::HashSet;
use std::os::raw::{c_int, c_ulong};
use std::sync::atomic::{AtomicU8, AtomicUsize, Ordering};
use std::sync::{Mutex, OnceLock};

use x11_dl::xlib::{Display, XErrorEvent, XExtCodes, Xlib, XID};
use x11_dl::xshm::Xext;

/// X protocol error codes (X11 protocol, chapter "Errors") that GLX drawables produce.
pub const BAD_WINDOW: u8 = 3;
pub const BAD_PIXMAP: u8 = 4;
pub const BAD_MATCH: u8 = 8;
pub const BAD_DRAWABLE: u8 = 9;
pub const BAD_ALLOC: u8 = 11;
pub const BAD_FONT: u8 = 7;

/// The Xlib functions x11-dl does not bind: `XNextRequest` (the serial of the next request,
/// to tell the trapped requests' errors from earlier ones) and `_XAllocID` (what the
/// `XAllocID` macro calls by default: a fresh XID of this client's range).
struct Extra {
    next_request: unsafe extern "C" fn(*mut Display) -> c_ulong,
    alloc_id: unsafe extern "C" fn(*mut Display) -> XID,
}

/// The whole of libX11 as softgl uses it.
pub struct Libs {
    pub xlib: Xlib,
    extra: Extra,
}

fn libs() -> Option<&'static Libs> {
    static LIBS: OnceLock<Option<Libs>> = OnceLock::new();
    LIBS.get_or_init(|| {
        let xlib = Xlib::open().ok()?;
        // SAFETY: x11-dl has just loaded libX11.so.6, so RTLD_NOLOAD finds the same object and
        // takes a reference that is never released (the library stays loaded for the process,
        // as x11-dl's own handle does). The names are NUL-terminated literals.
        let handle =
            unsafe { libc::dlopen(c"libX11.so.6".as_ptr(), libc::RTLD_LAZY | libc::RTLD_NOLOAD) };
        if handle.is_null() {
            return None;
        }
        // SAFETY: as above; dlsym on a valid handle with NUL-terminated names.
        let (next, alloc) = unsafe {
            (
                libc::dlsym(handle, c"XNextRequest".as_ptr()),
                libc::dlsym(handle, c"_XAllocID".as_ptr()),
            )
        };
        if next.is_null() || alloc.is_null() {
            return None;
        }
        // SAFETY: both symbols are libX11 functions with exactly these C signatures
        // (Xlib.h: `unsigned long XNextRequest(Display*)`; Xlibint.h: `XID _XAllocID(Display*)`).
        let extra = unsafe {
            Extra {
                next_request: std::mem::transmute::<
                    *mut libc::c_void,
                    unsafe extern "C" fn(*mut Display) -> c_ulong,
                >(next),
                alloc_id: std::mem::transmute::<
                    *mut libc::c_void,
                    unsafe extern "C" fn(*mut Display) -> XID,
                >(alloc),
            }
        };
        Some(Libs { xlib, extra })
    })
    .as_ref()
}

/// libX11, opened on first use; None when it is not installed.
pub fn xlib() -> Option<&'static Xlib> {
    libs().map(|l| &l.xlib)
}

/// libXext (MIT-SHM), opened on first use; None when it is not installed.
pub fn xext() -> Option<&'static Xext> {
    static XEXT: OnceLock<Option<Xext>> = OnceLock::new();
    XEXT.get_or_init(|| Xext::open().ok()).as_ref()
}

/// A new XID from the client's range of `dpy` (Xlib's `XAllocID`), for GLX drawables that
/// exist only on the client side (GLXWindow, GLXPixmap, GLXPbuffer ids).
///
/// Xlib's XCB-based `_XAllocID` hands out one pre-fetched id and fetches the next one when
/// the display is next locked (with XInitThreads) or at the end of the next request: the call
/// is made under `XLockDisplay`, as Xlib's own requests make it, and followed by an `XNoOp`
/// request so that the next id is ready for the next call.
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn alloc_id(dpy: *mut Display) -> Option<XID> {
    let l = libs()?;
    // SAFETY: the caller guarantees an open display; the lock makes the allocation atomic
    // with respect to other threads using the display, and XNoOp refills the next id.
    Some(unsafe {
        (l.xlib.XLockDisplay)(dpy);
        let id = (l.extra.alloc_id)(dpy);
        (l.xlib.XUnlockDisplay)(dpy);
        (l.xlib.XNoOp)(dpy);
        id
    })
}

/// The display being trapped (0: none), the serial of its first trapped request, the serial
/// of one earlier request that is trapped too (0: none, see [`trap_with`]), the first trapped
/// error code (0: none) and the handler that was installed before.
static TRAP_DISPLAY: AtomicUsize = AtomicUsize::new(0);
static TRAP_SERIAL: AtomicUsize = AtomicUsize::new(0);
static TRAP_ALSO: AtomicUsize = AtomicUsize::new(0);
static TRAP_CODE: AtomicU8 = AtomicU8::new(0);
type ErrorHandler = unsafe extern "C" fn(*mut Display, *mut XErrorEvent) -> c_int;
static PREVIOUS: Mutex<Option<ErrorHandler>> = Mutex::new(None);

/// The handler installed while trapping: records errors of the trapped requests and passes
/// every other error on to the previous handler. It never panics (atomics and a mutex that is
/// only held for copying a function pointer).
unsafe extern "C" fn trap_handler(dpy: *mut Display, ev: *mut XErrorEvent) -> c_int {
    if ev.is_null() {
        return 0;
    }
    // SAFETY: Xlib passes a valid event for the duration of the call.
    let e = unsafe { *ev };
    let serial = e.serial as usize;
    if dpy as usize == TRAP_DISPLAY.load(Ordering::Acquire)
        && (serial >= TRAP_SERIAL.load(Ordering::Acquire)
            || (serial != 0 && serial == TRAP_ALSO.load(Ordering::Acquire)))
    {
        let _ = TRAP_CODE.compare_exchange(0, e.error_code, Ordering::AcqRel, Ordering::Relaxed);
        return 0;
    }
    let prev = *PREVIOUS.lock().unwrap_or_else(|p| p.into_inner());
    match prev {
        // SAFETY: the previous handler was installed by the application (or is Xlib's
        // default) for exactly this kind of call.
        Some(h) => unsafe { h(dpy, ev) },
        None => 0,
    }
}

/// Runs X requests on `dpy` with their errors trapped: returns `f`'s result and the first X
/// error code of the requests `f` made (None: they all succeeded). Trapping is serialised
/// process-wide; `f` must not call `trap` itself.
///
/// # Safety
/// `dpy` is an open display, and `f` only makes requests that are sound on it.
pub unsafe fn trap<R>(dpy: *mut Display, f: impl FnOnce(&Xlib) -> R) -> (R, Option<u8>) {
    // SAFETY: as this function's contract.
    unsafe { trap_with(dpy, true, 0, f) }
}

/// [`trap`], with a choice of how the errors are collected, and one more request trapped.
/// `sync`: `XSync` after `f` (else `f`'s last request must be one with a reply, which Xlib
/// waits for: every error of the requests before it has arrived by then, since the server
/// handles a client's requests in order, and the round trip of an `XSync` is saved). `also`:
/// the serial of one earlier request of ours whose error may still be unread (a put that was
/// not waited for, see `present`), trapped too (0: none).
///
/// # Safety
/// As [`trap`]; without `sync`, `f`'s last request is one that waits for its reply.
pub unsafe fn trap_with<R>(
    dpy: *mut Display,
    sync: bool,
    also: c_ulong,
    f: impl FnOnce(&Xlib) -> R,
) -> (R, Option<u8>) {
    static LOCK: Mutex<()> = Mutex::new(());
    let l = libs().expect("trap is only called with libX11 loaded");
    let _guard = LOCK.lock().unwrap_or_else(|p| p.into_inner());
    TRAP_CODE.store(0, Ordering::Release);
    // SAFETY: `dpy` is open (caller).
    let serial = unsafe { (l.extra.next_request)(dpy) };
    TRAP_SERIAL.store(serial as usize, Ordering::Release);
    TRAP_ALSO.store(also as usize, Ordering::Release);
    TRAP_DISPLAY.store(dpy as usize, Ordering::Release);
    // SAFETY: installing a handler with the signature Xlib expects; it stays valid forever.
    let prev = unsafe { (l.xlib.XSetErrorHandler)(Some(trap_handler)) };
    *PREVIOUS.lock().unwrap_or_else(|p| p.into_inner()) = prev;
    let r = f(&l.xlib);
    if sync {
        // SAFETY: `dpy` is open; XSync makes every error of the requests above arrive now.
        unsafe { (l.xlib.XSync)(dpy, 0) };
    }
    // SAFETY: restores the handler that was installed before.
    unsafe { (l.xlib.XSetErrorHandler)(prev) };
    TRAP_DISPLAY.store(0, Ordering::Release);
    TRAP_ALSO.store(0, Ordering::Release);
    let code = TRAP_CODE.swap(0, Ordering::AcqRel);
    (r, (code != 0).then_some(code))
}

/// The width, height and depth of window or pixmap `id` (XGetGeometry, trapped, in one round
/// trip), and the trapped error (of it, or of the earlier request `also`, see [`trap_with`]).
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn geometry(
    dpy: *mut Display,
    id: XID,
    also: c_ulong,
) -> (Option<(u32, u32, u32)>, Option<u8>) {
    let (mut root, mut x, mut y, mut w, mut h, mut border, mut depth) = (0, 0, 0, 0, 0, 0, 0);
    // SAFETY: `dpy` is open (caller); XGetGeometry waits for its reply, as `trap_with`
    // requires without XSync; errors of a bad id are trapped.
    let (ok, err) = unsafe {
        trap_with(dpy, false, also, |xl| {
            (xl.XGetGeometry)(
                dpy,
                id,
                &mut root,
                &mut x,
                &mut y,
                &mut w,
                &mut h,
                &mut border,
                &mut depth,
            )
        })
    };
    ((ok != 0 && err.is_none()).then_some((w, h, depth)), err)
}

/// The serial of the next request on `dpy` (Xlib's `XNextRequest`).
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn next_request(dpy: *mut Display) -> c_ulong {
    let Some(l) = libs() else { return 0 };
    // SAFETY: `dpy` is open (caller).
    unsafe { (l.extra.next_request)(dpy) }
}

/// Functions called with a display's address just before Xlib closes it.
static CLOSE_HOOKS: Mutex<Vec<fn(usize)>> = Mutex::new(Vec::new());
/// Displays whose closing is watched.
static WATCHED: Mutex<Option<HashSet<usize>>> = Mutex::new(None);

/// Adds `hook`, called with a display's address when the application closes it (once per
/// hook, however often it is added).
pub fn on_close_display(hook: fn(usize)) {
    let mut hooks = CLOSE_HOOKS.lock().unwrap_or_else(|p| p.into_inner());
    if !hooks.iter().any(|h| std::ptr::fn_addr_eq(*h, hook)) {
        hooks.push(hook);
    }
}

unsafe extern "C" fn close_display(dpy: *mut Display, _codes: *mut XExtCodes) -> c_int {
    let addr = dpy as usize;
    let hooks = CLOSE_HOOKS
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .clone();
    // A panicking hook must not unwind into Xlib.
    let _ = std::panic::catch_unwind(|| {
        for h in hooks {
            h(addr);
        }
    });
    if let Some(w) = WATCHED.lock().unwrap_or_else(|p| p.into_inner()).as_mut() {
        w.remove(&addr);
    }
    0
}

/// Makes the close hooks run when `dpy` is closed (idempotent per display).
///
/// # Safety
/// `dpy` is an open display.
pub unsafe fn watch_display(dpy: *mut Display) {
    let Some(x) = xlib() else { return };
    let mut watched = WATCHED.lock().unwrap_or_else(|p| p.into_inner());
    if !watched
        .get_or_insert_with(HashSet::new)
        .insert(dpy as usize)
    {
        return;
    }
    // SAFETY: `dpy` is open; XAddExtension allocates per-display extension codes that Xlib
    // owns and frees at XCloseDisplay, after calling the close hook registered on them.
    unsafe {
        let codes = (x.XAddExtension)(dpy);
        if !codes.is_null() {
            (x.XESetCloseDisplay)(dpy, (*codes).extension, Some(close_display));
        }
    }
}
