//! The exported glX* entry points (GLX 1.4 chapter 3), with the C signatures of
//! `/usr/include/GL/glx.h`. The window system itself (FBConfigs, drawables, presentation, X
//! errors) is the softgl-glx crate (`::glx`); this module converts the C arguments and calls
//! it.
//!
//! Each entry point contains panics (`contain`), checks its display for NULL, and looks every
//! handle up before using it: GLXContexts are `current`'s registry ids, GLXFBConfigs are
//! FBConfig ids (see `glx::config`), drawables are XIDs looked up in the drawable table. None
//! of them is ever dereferenced, so a bad handle cannot crash. Pointers the application
//! passes (attribute lists, XVisualInfo, out-parameters) are read and written here only.
//!
//! Errors: a failing call returns what the spec says (NULL / False / None, or the GLX_BAD_*
//! code of glXGetConfig, glXGetFBConfigAttrib and glXQueryContext) and changes nothing, and
//! the X error the spec names is reported to the application's error handler
//! (`glx::error`). A NULL display gives the failing return value only (there is nothing to
//! report to).
//!
//! Modules: `strings` (versions and strings, sections 3.3.1-3.3.2), `configs` (FBConfigs and
//! visuals, 3.3.3 and 3.4), `contexts` (3.3.7-3.3.8), `drawables` (3.3.4-3.3.6, 3.3.9-3.3.11),
//! `registry` (GLX contexts in the C ABI's context registry, and their window-system
//! binding), `procs` (the table glXGetProcAddress searches).
#![allow(non_snake_case)]

use std::ffi::{c_int, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};

use ::glx::error::GlxError;
use x11_dl::xlib::{Display, XID};

pub mod configs;
pub mod contexts;
pub mod drawables;
pub mod procs;
pub mod registry;
pub mod strings;
#[cfg(test)]
mod tests;

pub use configs::*;
pub use contexts::*;
pub use drawables::*;
pub use strings::*;

pub type Bool = c_int;
pub type GLXContext = *mut c_void;
pub type GLXFBConfig = *mut c_void;
pub type GLXDrawable = XID;

const TRUE: Bool = 1;
const FALSE: Bool = 0;
const SUCCESS: c_int = 0;

/// Runs `f` with panics contained (a panic must not unwind into C).
fn contain<R>(default: R, f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(default)
}

/// Writes `v` through `p` when it is not null.
///
/// # Safety
/// `p` is null or writable.
unsafe fn out<T>(p: *mut T, v: T) {
    if !p.is_null() {
        // SAFETY: non-null and writable (caller).
        unsafe { p.write_unaligned(v) };
    }
}

/// A None-terminated attribute list, at most 4096 ints (a list without its None is not read
/// past that).
///
/// # Safety
/// `list` is null or None-terminated.
unsafe fn read_list(list: *const c_int) -> Vec<c_int> {
    let mut v = Vec::new();
    if list.is_null() {
        return v;
    }
    for i in 0..4096 {
        // SAFETY: None-terminated (caller); we stop at the None.
        let a = unsafe { list.add(i).read_unaligned() };
        if a == 0 {
            break;
        }
        v.push(a);
    }
    v
}

/// A (name, value) attribute list ending with None.
///
/// # Safety
/// `list` is null or a None-terminated list of pairs.
unsafe fn read_pairs(list: *const c_int) -> Vec<(c_int, c_int)> {
    let mut v = Vec::new();
    if list.is_null() {
        return v;
    }
    for i in 0..2048 {
        // SAFETY: pairs ending with None (caller).
        let a = unsafe { list.add(2 * i).read_unaligned() };
        if a == 0 {
            break;
        }
        // SAFETY: a value follows every name (caller).
        let b = unsafe { list.add(2 * i + 1).read_unaligned() };
        v.push((a, b));
    }
    v
}

fn ctx_id(ctx: GLXContext) -> usize {
    ctx as usize
}

/// Reports `error` for request `minor` about `resource` to the application's error handler
/// (`glx::error::report`).
fn report(dpy: *mut Display, error: GlxError, resource: XID, minor: u8) {
    // SAFETY: every entry point passes on the display the application gave it, which GLX's
    // C API requires to be null (nothing is reported) or open.
    unsafe { ::glx::error::report(dpy, error, resource, minor) }
}
