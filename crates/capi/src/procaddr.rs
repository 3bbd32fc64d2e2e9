//! Entry-point lookup by name (glXGetProcAddress[ARB], OSMesaGetProcAddress): a binary search
//! in the generated sorted table of every exported GL function, then the window-system
//! functions (OSMesa, then every glX function of `glx::procs`). Unknown names give NULL.
#![allow(non_snake_case)]

use std::ffi::{c_char, CStr};

use crate::generated::proc_table::{Proc, PROCS};
use crate::glx::procs::GLX_PROCS;
use crate::osmesa::*;

/// What GetProcAddress returns: a nullable `void (*)(void)`.
pub type ProcFn = unsafe extern "C" fn();

/// `[(name, Proc(address)), ...]` of the functions listed, named by their own identifiers:
/// the name tables that GetProcAddress searches besides the generated one.
macro_rules! named_procs {
    ($($f:ident),* $(,)?) => {
        [$((stringify!($f), $crate::generated::proc_table::Proc($f as *const ()))),*]
    };
}
pub(crate) use named_procs;

/// The OSMesa and GLX functions, also found by name (as Mesa's OSMesaGetProcAddress does).
static WINDOW_SYSTEM: [(&str, Proc); 14] = named_procs![
    OSMesaColorClamp,
    OSMesaCreateContext,
    OSMesaCreateContextAttribs,
    OSMesaCreateContextExt,
    OSMesaDestroyContext,
    OSMesaGetColorBuffer,
    OSMesaGetCurrentContext,
    OSMesaGetDepthBuffer,
    OSMesaGetIntegerv,
    OSMesaGetProcAddress,
    OSMesaMakeCurrent,
    OSMesaPixelStore,
    glXGetProcAddress,
    glXGetProcAddressARB,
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
