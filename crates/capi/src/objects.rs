//! Object names (spec 3.8.12, 2.9, 4.1.6.1): glGen*/glDelete* of textures, buffers and
//! queries, glAreTexturesResident and glPrioritizeTextures. Arrays are copied from or written
//! to client memory; a negative count is GL_INVALID_VALUE (the man pages' Errors), checked here
//! because the count does not survive into the copied `Vec`.
#![allow(non_snake_case)]

use gl::{Command, GlError, Reply};

use crate::convert::read_slice;
use crate::current::{with_current, CapiContext};
use crate::gets::write_out;

/// Executes a glGen* command and writes the names.
///
/// # Safety
/// `out` is null or has room for `n` names.
unsafe fn gen(n: i32, out: *mut u32, cmd: Command) {
    with_current((), |cx| {
        if n > 0 && out.is_null() {
            return cx.null_pointer();
        }
        if let Reply::Uints(names) = cx.execute(cmd) {
            let k = names.len().min(n.max(0) as usize);
            // SAFETY: room for n names (caller's contract).
            unsafe { write_out(cx, &names[..k], out) };
        }
    })
}

/// The `n` names at `p`, or the error to record.
///
/// # Safety
/// `p` is null or points to `n` names.
pub unsafe fn names(cx: &mut CapiContext, n: i32, p: *const u32) -> Option<Vec<u32>> {
    if n < 0 {
        cx.error(GlError::InvalidValue);
        return None;
    }
    // SAFETY: n readable names (caller's contract).
    let v = unsafe { read_slice(p, n as usize) };
    if v.is_none() {
        cx.null_pointer();
    }
    v
}

/// # Safety
/// `textures` has room for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenTextures(n: i32, textures: *mut u32) {
    // SAFETY: caller's contract.
    unsafe { gen(n, textures, Command::GenTextures { n }) }
}

/// # Safety
/// `buffers` has room for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenBuffers(n: i32, buffers: *mut u32) {
    // SAFETY: caller's contract.
    unsafe { gen(n, buffers, Command::GenBuffers { n }) }
}

/// # Safety
/// `ids` has room for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenQueries(n: i32, ids: *mut u32) {
    // SAFETY: caller's contract.
    unsafe { gen(n, ids, Command::GenQueries { n }) }
}

/// # Safety
/// `textures` holds `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteTextures(n: i32, textures: *const u32) {
    with_current((), |cx| {
        // SAFETY: caller's contract.
        if let Some(textures) = unsafe { names(cx, n, textures) } {
            cx.execute(Command::DeleteTextures { textures });
        }
    })
}

/// Deleting a mapped buffer unmaps it (spec 2.9): its client copy goes too.
///
/// # Safety
/// `buffers` holds `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteBuffers(n: i32, buffers: *const u32) {
    with_current((), |cx| {
        // SAFETY: caller's contract.
        if let Some(buffers) = unsafe { names(cx, n, buffers) } {
            for b in &buffers {
                cx.mapped.remove(b);
            }
            cx.execute(Command::DeleteBuffers { buffers });
        }
    })
}

/// # Safety
/// `ids` holds `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteQueries(n: i32, ids: *const u32) {
    with_current((), |cx| {
        // SAFETY: caller's contract.
        if let Some(ids) = unsafe { names(cx, n, ids) } {
            cx.execute(Command::DeleteQueries { ids });
        }
    })
}

/// TRUE when all are resident (then `residences` is untouched); otherwise each texture's
/// residence is written (spec 3.8.12).
///
/// # Safety
/// `textures` holds `n` names, `residences` has room for `n` booleans.
#[no_mangle]
pub unsafe extern "C" fn glAreTexturesResident(
    n: i32,
    textures: *const u32,
    residences: *mut u8,
) -> u8 {
    with_current(0, |cx| {
        // SAFETY: caller's contract.
        let Some(textures) = (unsafe { names(cx, n, textures) }) else {
            return 0;
        };
        match cx.execute(Command::AreTexturesResident { textures }) {
            Reply::Bool(b) => b as u8,
            Reply::Bools(v) if v.iter().all(|b| *b) => 1,
            Reply::Bools(v) => {
                let out: Vec<u8> = v.iter().map(|b| *b as u8).collect();
                // SAFETY: room for n booleans (caller's contract).
                unsafe { write_out(cx, &out, residences) };
                0
            }
            _ => 0,
        }
    })
}

/// # Safety
/// `textures` and `priorities` hold `n` values.
#[no_mangle]
pub unsafe extern "C" fn glPrioritizeTextures(
    n: i32,
    textures: *const u32,
    priorities: *const f32,
) {
    with_current((), |cx| {
        // SAFETY: caller's contract.
        let Some(textures) = (unsafe { names(cx, n, textures) }) else {
            return;
        };
        // SAFETY: caller's contract.
        let Some(priorities) = (unsafe { read_slice(priorities, n as usize) }) else {
            return cx.null_pointer();
        };
        cx.execute(Command::PrioritizeTextures {
            textures: textures.into(),
            priorities: priorities.into(),
        });
    })
}
