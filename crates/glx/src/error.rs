//! The X errors of the GLX spec, reported by a client-side GLX. Owner: glx helper.
//!
//! A server-side GLX's errors reach the application through Xlib's error handler (the
//! default one prints "X Error of failed request" and exits). softgl's GLX makes no GLX
//! requests, so it reports the errors the spec names (GLX 1.4 chapter 3; GLX_ARB_create_context
//! for GLXBadProfileARB) itself, the way Mesa's GLX does for the errors it detects on the
//! client side (`__glXSendError`): it builds the `XErrorEvent` the server would have sent and
//! calls the application's current error handler with it. The event carries the error code
//! (the server GLX extension's first error plus the GLX error number, or the core X error),
//! the GLX major opcode and the request's minor opcode (glxproto.h), and the bad resource.
//! So an application that installed a handler sees exactly what it would see with Mesa, and
//! one that did not exits on a bad call as it would with Mesa.
//!
//! The error codes of GLX's own errors (GLXBadContext, ...) are numbered from the X server's
//! GLX extension (`XQueryExtension("GLX")`, which glXQueryExtension returns as well). Against a
//! server without a GLX extension those errors have no number, so they are not reported; the
//! failing call still returns the NULL / False / None the spec says, which is all an
//! application can rely on anyway. Core errors (BadMatch, BadValue, ...) are always reported.

use std::ffi::c_int;

use x11_dl::xlib::{Display, XErrorEvent, XID};

use crate::xlib::xlib;

/// An error the GLX spec names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GlxError {
    BadValue,
    BadWindow,
    BadPixmap,
    BadFont,
    BadMatch,
    BadDrawable,
    BadAccess,
    BadAlloc,
    GlxBadContext,
    GlxBadContextState,
    GlxBadDrawable,
    GlxBadPixmap,
    GlxBadFbConfig,
    GlxBadPbuffer,
    GlxBadWindow,
    GlxBadProfileArb,
}

/// Either a core X error code or a GLX error number (glxproto.h), to add to the first error.
enum Code {
    Core(u8),
    Glx(c_int),
}

impl GlxError {
    fn code(self) -> Code {
        use GlxError::*;
        match self {
            BadValue => Code::Core(2),
            BadWindow => Code::Core(3),
            BadPixmap => Code::Core(4),
            BadFont => Code::Core(7),
            BadMatch => Code::Core(8),
            BadDrawable => Code::Core(9),
            BadAccess => Code::Core(10),
            BadAlloc => Code::Core(11),
            GlxBadContext => Code::Glx(0),
            GlxBadContextState => Code::Glx(1),
            GlxBadDrawable => Code::Glx(2),
            GlxBadPixmap => Code::Glx(3),
            GlxBadFbConfig => Code::Glx(9),
            GlxBadPbuffer => Code::Glx(10),
            GlxBadWindow => Code::Glx(12),
            GlxBadProfileArb => Code::Glx(13),
        }
    }
}

/// GLX request minor opcodes (glxproto.h), naming the call in the error.
pub mod request {
    pub const CREATE_CONTEXT: u8 = 3;
    pub const DESTROY_CONTEXT: u8 = 4;
    pub const MAKE_CURRENT: u8 = 5;
    pub const IS_DIRECT: u8 = 6;
    pub const COPY_CONTEXT: u8 = 10;
    pub const SWAP_BUFFERS: u8 = 11;
    pub const USE_X_FONT: u8 = 12;
    pub const CREATE_GLX_PIXMAP: u8 = 13;
    pub const DESTROY_GLX_PIXMAP: u8 = 15;
    pub const CREATE_PIXMAP: u8 = 22;
    pub const DESTROY_PIXMAP: u8 = 23;
    pub const CREATE_NEW_CONTEXT: u8 = 24;
    pub const QUERY_CONTEXT: u8 = 25;
    pub const MAKE_CONTEXT_CURRENT: u8 = 26;
    pub const CREATE_PBUFFER: u8 = 27;
    pub const DESTROY_PBUFFER: u8 = 28;
    pub const GET_DRAWABLE_ATTRIBUTES: u8 = 29;
    pub const CHANGE_DRAWABLE_ATTRIBUTES: u8 = 30;
    pub const CREATE_WINDOW: u8 = 31;
    pub const DESTROY_WINDOW: u8 = 32;
    pub const CREATE_CONTEXT_ATTRIBS_ARB: u8 = 34;
}

/// The server's GLX extension: (major opcode, first event, first error).
///
/// # Safety
/// `dpy` is null or an open display (what every glX entry point passes on).
unsafe fn glx_codes(dpy: *mut Display) -> Option<(c_int, c_int, c_int)> {
    let x = xlib()?;
    if dpy.is_null() {
        return None;
    }
    let (mut op, mut ev, mut err) = (0, 0, 0);
    // SAFETY: an open display (not null, caller), a NUL-terminated name and local
    // out-parameters.
    let present =
        unsafe { (x.XQueryExtension)(dpy, c"GLX".as_ptr(), &mut op, &mut ev, &mut err) } != 0;
    present.then_some((op, ev, err))
}

/// Reports `error` for request `minor` about `resource` to the application's error handler.
///
/// # Safety
/// `dpy` is null (nothing is reported) or the application's open display.
pub unsafe fn report(dpy: *mut Display, error: GlxError, resource: XID, minor: u8) {
    let Some(x) = xlib() else { return };
    if dpy.is_null() {
        return;
    }
    // SAFETY: not null, open (caller).
    let codes = unsafe { glx_codes(dpy) };
    let code = match (error.code(), codes) {
        (Code::Core(c), _) => c,
        (Code::Glx(n), Some((_, _, first))) => (first + n) as u8,
        (Code::Glx(_), None) => return,
    };
    let ev = XErrorEvent {
        type_: 0,
        display: dpy,
        resourceid: resource,
        // SAFETY: an open display (not null, caller).
        serial: unsafe { (x.XLastKnownRequestProcessed)(dpy) },
        error_code: code,
        request_code: codes.map_or(0, |c| c.0 as u8),
        minor_code: minor,
    };
    // XSetErrorHandler returns the handler in force (Xlib's default when the application set
    // none); installing it again right away leaves Xlib's state as it was.
    // SAFETY: plain Xlib calls with a handler Xlib gave us.
    let handler = unsafe {
        let h = (x.XSetErrorHandler)(None);
        (x.XSetErrorHandler)(h);
        h
    };
    if let Some(h) = handler {
        let mut ev = ev;
        // SAFETY: the application's (or Xlib's) error handler, called as Xlib calls it: with
        // the display and an error event that lives for the call.
        unsafe { h(dpy, &mut ev) };
    }
}
