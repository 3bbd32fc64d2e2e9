//! Entry-point lookup by name (glXGetProcAddress[ARB], OSMesaGetProcAddress): a binary search
//! in the generated sorted table of every exported GL function, then the window-system
//! functions (OSMesa, then every glX function of `glx::entry`). Unknown names give NULL.
#![allow(non_snake_case)]

use std::ffi::{c_char, CStr};

use crate::generated::proc_table::{Proc, PROCS};
use crate::glx::entry::GLX_PROCS;
use crate::osmesa::*;

/// What GetProcAddress returns: a nullable `void (*)(void)`.
pub type ProcFn = unsafe extern "C" fn();

/// The OSMesa and GLX functions, also found by name (as Mesa's OSMesaGetProcAddress does).
static WINDOW_SYSTEM: [(&str, Proc); 14] = [
    ("OSMesaColorClamp", Proc(OSMesaColorClamp as *const ())),
    (
        "OSMesaCreateContext",
        Proc(OSMesaCreateContext as *const ()),
    ),
    (
        "OSMesaCreateContextAttribs",
        Proc(OSMesaCreateContextAttribs as *const ()),
    ),
    (
        "OSMesaCreateContextExt",
        Proc(OSMesaCreateContextExt as *const ()),
    ),
    (
        "OSMesaDestroyContext",
        Proc(OSMesaDestroyContext as *const ()),
    ),
    (
        "OSMesaGetColorBuffer",
        Proc(OSMesaGetColorBuffer as *const ()),
    ),
    (
        "OSMesaGetCurrentContext",
        Proc(OSMesaGetCurrentContext as *const ()),
    ),
    (
        "OSMesaGetDepthBuffer",
        Proc(OSMesaGetDepthBuffer as *const ()),
    ),
    ("OSMesaGetIntegerv", Proc(OSMesaGetIntegerv as *const ())),
    (
        "OSMesaGetProcAddress",
        Proc(OSMesaGetProcAddress as *const ()),
    ),
    ("OSMesaMakeCurrent", Proc(OSMesaMakeCurrent as *const ())),
    ("OSMesaPixelStore", Proc(OSMesaPixelStore as *const ())),
    ("glXGetProcAddress", Proc(glXGetProcAddress as *const ())),
    (
        "glXGetProcAddressARB",
        Proc(glXGetProcAddressARB as *const ()),
    ),
];

/// The address of the entry point called `name`.
pub fn lookup_proc(name: &[u8]) -> Option<ProcFn> {
    let p = match PROCS.binary_search_by(|(n, _)| n.as_bytes().cmp(name)) {
        Ok(i) => PROCS[i].1 .0,
        Err(_) => {
            WINDOW_SYSTEM
                .iter()
                .chain(GLX_PROCS)
                .find(|(n, _)| n.as_bytes() == name)?
                .1
                 .0
        }
    };
    // SAFETY: `p` is the address of one of softgl's extern "C" functions; C casts it back to
    // the function's real type before calling it, as GetProcAddress's contract says.
    Some(unsafe { std::mem::transmute::<*const (), ProcFn>(p) })
}

/// # Safety
/// `name` is null or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glXGetProcAddress(name: *const u8) -> Option<ProcFn> {
    if name.is_null() {
        return None;
    }
    // SAFETY: NUL-terminated (caller's contract).
    let name = unsafe { CStr::from_ptr(name as *const c_char) };
    std::panic::catch_unwind(|| lookup_proc(name.to_bytes())).unwrap_or(None)
}

/// # Safety
/// `name` is null or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glXGetProcAddressARB(name: *const u8) -> Option<ProcFn> {
    // SAFETY: same contract.
    unsafe { glXGetProcAddress(name) }
}
