//! Buffer objects (spec 2.9): data upload/download and mapping. The server owns the buffer
//! store; glMapBuffer gives the application a Rust-owned copy of the contents (one per mapped
//! buffer, kept until unmapped) and glUnmapBuffer writes it back (`Command::WriteMappedBuffer`)
//! when the access allows writing, then unmaps. The server's MapBuffer replies
//! `Reply::Bytes(contents)` on success, UnmapBuffer `Reply::Bool`.
#![allow(non_snake_case)]

use std::ffi::c_void;

use gl::enums::*;
use gl::{Command, Reply};

use crate::convert::copy_bytes;
use crate::current::{with_current, CapiContext, Mapping};
use crate::gets::write_out;
use crate::image::{negative_size, reply_out};

/// The name of the buffer bound to `target` (0: none or not a buffer target).
fn bound_buffer(cx: &mut CapiContext, target: u32) -> u32 {
    let pname = match target {
        GL_ARRAY_BUFFER => GL_ARRAY_BUFFER_BINDING,
        GL_ELEMENT_ARRAY_BUFFER => GL_ELEMENT_ARRAY_BUFFER_BINDING,
        _ => return 0,
    };
    cx.get_int(pname) as u32
}

/// # Safety
/// `data` is null or holds `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glBufferData(target: u32, size: isize, data: *const c_void, usage: u32) {
    with_current((), |cx| {
        let bytes = if data.is_null() || size < 0 {
            None
        } else {
            // SAFETY: size bytes at data (caller's contract).
            match unsafe { copy_bytes(data as *const u8, size as usize) } {
                Ok(v) => Some(v),
                Err(e) => return cx.error(e),
            }
        };
        // Respecifying a mapped buffer's store unmaps it (spec 2.9.1).
        let name = bound_buffer(cx, target);
        cx.mapped.remove(&name);
        cx.execute(Command::BufferData {
            target,
            size: size as i64,
            data: bytes,
            usage,
        });
    })
}

/// # Safety
/// `data` holds `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glBufferSubData(
    target: u32,
    offset: isize,
    size: isize,
    data: *const c_void,
) {
    with_current((), |cx| {
        if size < 0 {
            // A 0-byte write changes nothing but lets the server report a missing binding
            // first (as Mesa); then the size error.
            let data = Vec::new();
            cx.execute(Command::BufferSubData {
                target,
                offset: offset as i64,
                data,
            });
            return negative_size(cx, size as i64);
        }
        if size > 0 && data.is_null() {
            return cx.null_pointer();
        }
        // SAFETY: size bytes at data (caller's contract).
        match unsafe { copy_bytes(data as *const u8, size as usize) } {
            Ok(data) => {
                cx.execute(Command::BufferSubData {
                    target,
                    offset: offset as i64,
                    data,
                });
            }
            Err(e) => cx.error(e),
        }
    })
}

/// # Safety
/// `data` has room for `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferSubData(
    target: u32,
    offset: isize,
    size: isize,
    data: *mut c_void,
) {
    with_current((), |cx| {
        if size > 0 && data.is_null() {
            return cx.null_pointer();
        }
        let r = cx.execute(Command::GetBufferSubData {
            target,
            offset: offset as i64,
            size: size as i64,
        });
        // SAFETY: room for size bytes (caller's contract).
        unsafe { reply_out(&r, data, size.max(0) as usize) };
    })
}

/// The address of the client copy of the buffer bound to `target` (NULL on error).
#[no_mangle]
pub extern "C" fn glMapBuffer(target: u32, access: u32) -> *mut c_void {
    with_current(std::ptr::null_mut(), |cx| {
        let name = bound_buffer(cx, target);
        let Reply::Bytes(data) = cx.execute(Command::MapBuffer { target, access }) else {
            return std::ptr::null_mut();
        };
        let m = cx.mapped.entry(name).or_insert(Mapping {
            target,
            access,
            data: Vec::new(),
        });
        *m = Mapping {
            target,
            access,
            data,
        };
        if m.data.is_empty() {
            // A zero-sized store still maps to a non-NULL address.
            return std::ptr::NonNull::<u8>::dangling().as_ptr() as *mut c_void;
        }
        m.data.as_mut_ptr() as *mut c_void
    })
}

#[no_mangle]
pub extern "C" fn glUnmapBuffer(target: u32) -> u8 {
    with_current(0, |cx| {
        let name = bound_buffer(cx, target);
        if let Some(m) = cx.mapped.remove(&name) {
            if m.access != GL_READ_ONLY && m.target == target {
                cx.execute(Command::WriteMappedBuffer {
                    target,
                    data: m.data,
                });
            }
        }
        cx.execute(Command::UnmapBuffer { target }).as_int() as u8
    })
}

/// GL_BUFFER_MAP_POINTER is the client copy's address (NULL when not mapped).
///
/// # Safety
/// `params` points to one writable pointer.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferPointerv(target: u32, pname: u32, params: *mut *mut c_void) {
    with_current((), |cx| {
        let r = cx.execute(Command::GetBufferPointer { target, pname });
        if r == Reply::None {
            return;
        }
        let name = bound_buffer(cx, target);
        let p = cx
            .mapped
            .get_mut(&name)
            .filter(|m| !m.data.is_empty())
            .map_or(std::ptr::null_mut(), |m| m.data.as_mut_ptr() as *mut c_void);
        // SAFETY: one writable pointer (caller's contract).
        unsafe { write_out(cx, &[p], params) };
    })
}
