//! Display-list calls that need client memory (spec 5.4): glGenLists and glCallLists, whose
//! list names come in one of ten types, converted here to the u32 offsets the server adds to
//! the list base (GL_2_BYTES .. GL_4_BYTES are big-endian byte groups).
#![allow(non_snake_case)]

use std::ffi::c_void;

use gl::enums::*;
use gl::{Command, GlError, Reply};

use crate::convert::read_slice;
use crate::current::{with_current, CapiContext};

#[no_mangle]
pub extern "C" fn glGenLists(range: i32) -> u32 {
    with_current(0, |cx| match cx.execute(Command::GenLists { range }) {
        Reply::Uint(u) => u,
        r => r.as_int() as u32,
    })
}

/// The `n` list names at `p` of type `ty`, or the error to record.
///
/// # Safety
/// `p` is null or points to `n` values of `ty`.
unsafe fn list_names(n: usize, ty: u32, p: *const c_void) -> Result<Vec<u32>, GlError> {
    fn conv<T: Copy>(v: Option<Vec<T>>, f: impl Fn(T) -> u32) -> Result<Vec<u32>, GlError> {
        v.map(|v| v.into_iter().map(f).collect())
            .ok_or(GlError::InvalidValue)
    }
    fn groups(v: Option<Vec<u8>>, k: usize) -> Result<Vec<u32>, GlError> {
        let v = v.ok_or(GlError::InvalidValue)?;
        Ok(v.chunks_exact(k)
            .map(|g| g.iter().fold(0u32, |acc, b| (acc << 8) | *b as u32))
            .collect())
    }
    // SAFETY: every arm reads `n` values of the type `ty` names at `p`, which is what the
    // caller guarantees `p` points to (or null, which read_slice turns into None).
    unsafe {
        match ty {
            GL_BYTE => conv(read_slice(p as *const i8, n), |x| x as i32 as u32),
            GL_UNSIGNED_BYTE => conv(read_slice(p as *const u8, n), |x| x as u32),
            GL_SHORT => conv(read_slice(p as *const i16, n), |x| x as i32 as u32),
            GL_UNSIGNED_SHORT => conv(read_slice(p as *const u16, n), |x| x as u32),
            GL_INT => conv(read_slice(p as *const i32, n), |x| x as u32),
            GL_UNSIGNED_INT => conv(read_slice(p as *const u32, n), |x| x),
            GL_FLOAT => conv(read_slice(p as *const f32, n), |x| x as i64 as u32),
            GL_2_BYTES => groups(read_slice(p as *const u8, n * 2), 2),
            GL_3_BYTES => groups(read_slice(p as *const u8, n * 3), 3),
            GL_4_BYTES => groups(read_slice(p as *const u8, n * 4), 4),
            _ => Err(GlError::InvalidEnum),
        }
    }
}

/// # Safety
/// `lists` points to `n` values of type `ty`.
#[no_mangle]
pub unsafe extern "C" fn glCallLists(n: i32, ty: u32, lists: *const c_void) {
    with_current((), |cx: &mut CapiContext| {
        // Errors go through the server as a command, so that they are compiled (spec 5.4).
        let cmd = if n < 0 {
            Command::CallListsError {
                error: GlError::InvalidValue,
            }
        } else {
            // SAFETY: caller's contract.
            match unsafe { list_names(n as usize, ty, lists) } {
                Ok(lists) => Command::CallLists {
                    lists: lists.into(),
                },
                Err(error) => Command::CallListsError { error },
            }
        };
        cx.execute(cmd);
    })
}
