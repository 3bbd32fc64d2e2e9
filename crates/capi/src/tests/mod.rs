//! Unit tests of the C ABI, calling the extern functions directly on an OSMesa context.

mod client_pointers;
mod conversions;
mod osmesa_api;
mod procs;
mod robustness;
mod server;

use std::ffi::c_void;
use std::ptr::null_mut;

use gl::{Command, GlError};

use crate::current::with_current;
use crate::osmesa::*;
use crate::osmesa_buffer::OSMESA_RGBA;

/// An OSMesa context current on this thread, rendering into `buf`; released on drop.
pub struct TestCtx {
    pub id: *mut c_void,
    pub buf: Vec<u8>,
}

impl TestCtx {
    pub fn new(w: i32, h: i32) -> TestCtx {
        let id = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, null_mut());
        assert!(!id.is_null());
        let mut buf = vec![0u8; (w * h * 4) as usize];
        // SAFETY: buf outlives the binding (released in drop).
        let ok = unsafe { OSMesaMakeCurrent(id, buf.as_mut_ptr() as *mut c_void, 0x1401, w, h) };
        assert_eq!(ok, 1);
        take_log();
        TestCtx { id, buf }
    }
}

impl Drop for TestCtx {
    fn drop(&mut self) {
        // SAFETY: releasing (NULL, NULL) touches no buffer.
        unsafe { OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0) };
        OSMesaDestroyContext(self.id);
    }
}

/// The commands executed since the last call.
pub fn take_log() -> Vec<Command> {
    with_current(Vec::new(), |c| std::mem::take(&mut c.log))
}

/// The errors the C ABI recorded since the last call.
pub fn take_errors() -> Vec<GlError> {
    with_current(Vec::new(), |c| std::mem::take(&mut c.errors))
}
