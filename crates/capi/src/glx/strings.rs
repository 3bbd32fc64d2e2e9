//! Versions and strings (GLX 1.4 sections 3.3.1, 3.3.2): glXQueryExtension,
//! glXQueryVersion, glXQueryExtensionsString, glXQueryServerString, glXGetClientString.

use std::ffi::{c_char, c_int, CStr};

use ::glx::config::{GLX_EXTENSIONS, GLX_VENDOR, GLX_VERSION};
use ::glx::visuals::screen_ok;
use ::glx::xlib::xlib;
use x11_dl::xlib::Display;

use super::{contain, out, Bool, FALSE, TRUE};

const VENDOR: &CStr = c"softgl";
const VERSION: &CStr = c"1.4";
const EXTENSIONS: &CStr = c"GLX_ARB_create_context GLX_ARB_create_context_profile GLX_ARB_get_proc_address GLX_EXT_visual_info GLX_SGI_make_current_read ";

#[no_mangle]
pub unsafe extern "C" fn glXQueryExtension(
    dpy: *mut Display,
    error_base: *mut c_int,
    event_base: *mut c_int,
) -> Bool {
    contain(FALSE, || {
        let Some(x) = xlib() else { return FALSE };
        if dpy.is_null() {
            return FALSE;
        }
        let (mut op, mut ev, mut err) = (0, 0, 0);
        // SAFETY: open display, NUL-terminated name, local out-parameters.
        unsafe { (x.XQueryExtension)(dpy, c"GLX".as_ptr(), &mut op, &mut ev, &mut err) };
        // SAFETY: null or writable (caller).
        unsafe {
            out(error_base, err);
            out(event_base, ev);
        }
        TRUE
    })
}

#[no_mangle]
pub unsafe extern "C" fn glXQueryVersion(
    dpy: *mut Display,
    major: *mut c_int,
    minor: *mut c_int,
) -> Bool {
    if dpy.is_null() {
        return FALSE;
    }
    // SAFETY: null or writable (caller).
    unsafe {
        out(major, 1);
        out(minor, 4);
    }
    TRUE
}

#[no_mangle]
pub unsafe extern "C" fn glXQueryExtensionsString(
    dpy: *mut Display,
    screen: c_int,
) -> *const c_char {
    contain(std::ptr::null(), || {
        // SAFETY: the application's display, open when not null (GLX's contract).
        if dpy.is_null() || !unsafe { screen_ok(dpy, screen) } {
            return std::ptr::null();
        }
        EXTENSIONS.as_ptr()
    })
}

fn string(name: c_int) -> *const c_char {
    match name {
        GLX_VENDOR => VENDOR.as_ptr(),
        GLX_VERSION => VERSION.as_ptr(),
        GLX_EXTENSIONS => EXTENSIONS.as_ptr(),
        _ => std::ptr::null(),
    }
}

#[no_mangle]
pub unsafe extern "C" fn glXQueryServerString(
    dpy: *mut Display,
    screen: c_int,
    name: c_int,
) -> *const c_char {
    contain(std::ptr::null(), || {
        // SAFETY: the application's display, open when not null (GLX's contract).
        if dpy.is_null() || !unsafe { screen_ok(dpy, screen) } {
            return std::ptr::null();
        }
        string(name)
    })
}

#[no_mangle]
pub extern "C" fn glXGetClientString(dpy: *mut Display, name: c_int) -> *const c_char {
    if dpy.is_null() {
        return std::ptr::null();
    }
    string(name)
}
